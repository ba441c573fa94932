"""Where every vehicle of a scenario starts: the lead, the egos, the cut-in vehicle and the background traffic.

The plan is a pure function of the scenario (its network, route, seed and traffic settings): it needs no SUMO, so
`cosim run` and `cosim study` check it before a run folder is made, and `SumoSession` inserts what it returns.
Background vehicles go round-robin over the lanes, at random or evenly spaced positions clear of the egos and
the lead (``traffic.min_gap_m`` apart); a share of them can be equipped egos (``traffic.equipped_fraction``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cosim.scenario import TRUCK_LENGTH_M, VEHICLE_LENGTH_M, Scenario, ScenarioError


@dataclass(frozen=True)
class PlannedVehicle:
    """A vehicle to insert at t = 0."""

    id: str
    type: str
    """SUMO vType id: lead_t, ego_t / ego_acc_t, cutter_t, bg_car, bg_truck."""
    front_m: float
    """Route coordinate of the front bumper."""
    lane: int
    speed_mps: float


@dataclass
class VehiclePlan:
    vehicles: list[PlannedVehicle]
    ego_ids: list[str] = field(default_factory=list)
    """The scenario's egos, then the equipped background vehicles (eq0 the furthest ahead)."""


def plan_vehicles(scenario: Scenario, *, sumo_acc: bool = False) -> VehiclePlan:
    """Every vehicle's start; raises ScenarioError (file and key) when the traffic cannot be placed.

    ``sumo_acc``: the egos are SUMO's ACC (their vType differs, not their place)."""
    return _Planner(scenario, sumo_acc).plan()


def cutter_speed(scenario: Scenario) -> float:
    """Speed of the cut-in vehicle (m/s): ``traffic.cut_in.speed_mps``, else its target ego's start speed."""
    c = scenario.traffic.cut_in
    if c is None:
        raise ValueError(f"{scenario.path}: the scenario has no traffic.cut_in")
    if c.speed_mps is not None:
        return c.speed_mps
    target = c.ego or scenario.ego_ids[0]
    return next(e.speed_mps for e in scenario.egos if e.id == target)


class _Planner:
    def __init__(self, scenario: Scenario, sumo_acc: bool) -> None:
        self.scenario = scenario
        self.sumo_acc = sumo_acc
        self.ego_ids: list[str] = list(scenario.ego_ids)
        self.lead_id: str | None = scenario.lead.id if scenario.lead.behaviour != "traffic" else None
        self._net = scenario.net
        self._route_len = self._net.route_length_m(scenario.route)
        self._loop = self._net.is_loop(scenario.route)

    def plan(self) -> VehiclePlan:
        s = self.scenario
        placed = s.placements()
        out: list[PlannedVehicle] = []
        if self.lead_id is not None:
            front, lane = placed[self.lead_id]
            out.append(PlannedVehicle(self.lead_id, "lead_t", front, lane, s.lead.speed_mps))
        for e in s.egos:
            front, lane = placed[e.id]
            out.append(
                PlannedVehicle(e.id, "ego_acc_t" if self.sumo_acc else "ego_t", front, lane, e.speed_mps)
            )
        c = s.traffic.cut_in
        if c is not None:
            target = c.ego or self.ego_ids[0]
            front = placed[target][0] + c.ahead_m + VEHICLE_LENGTH_M
            out.append(PlannedVehicle(c.vehicle, "cutter_t", front, c.from_lane, cutter_speed(s)))
        out += self._equip(self._plan_traffic(out))
        return VehiclePlan(out, self.ego_ids)

    def _equip(self, traffic: list[PlannedVehicle]) -> list[PlannedVehicle]:
        """traffic.equipped_fraction: that share of the background vehicles (cars only) become egos ``eq<k>``
        (camera + the scenario's controller; eq0 the furthest ahead), each following whoever is ahead of it."""
        f = self.scenario.traffic.equipped_fraction
        if f <= 0.0 or not traffic:
            return traffic
        cars = [i for i, v in enumerate(traffic) if v.type == "bg_car"]
        n = min(len(cars), equipped_count(f, len(traffic)))
        rng = np.random.default_rng([self.scenario.seed, 1])  # its own stream: the placement stays the same
        chosen = sorted(
            (cars[int(i)] for i in rng.choice(len(cars), size=n, replace=False)),
            key=lambda i: -traffic[i].front_m,
        )
        ego_type = "ego_acc_t" if self.sumo_acc else "ego_t"
        out = list(traffic)
        for k, i in enumerate(chosen):
            v = traffic[i]
            out[i] = PlannedVehicle(f"eq{k}", ego_type, v.front_m, v.lane, v.speed_mps)
            self.ego_ids.append(f"eq{k}")
        return out

    def _plan_traffic(self, fixed: list[PlannedVehicle]) -> list[PlannedVehicle]:
        """Background vehicles from the seed: lanes round-robin, positions random or even, clear of the egos."""
        s = self.scenario
        t = s.traffic
        if t.vehicles == 0:
            return []
        rng = np.random.default_rng(s.seed)
        length = self._route_len
        lanes = t.lanes if t.lanes is not None else tuple(range(self._net.edges[s.route[0]].lanes))
        if t.region_m is not None:
            lo, hi = t.region_m
        elif self._loop:
            lo, hi = 0.0, length
        else:
            lead_front = max(v.front_m for v in fixed)
            lo, hi = 0.0, min(length, lead_front + 400.0)
        trucks = rng.random(t.vehicles) < t.truck_fraction
        if not self._loop:
            lo, hi = max(lo, TRUCK_LENGTH_M if trucks.any() else VEHICLE_LENGTH_M), min(hi, length)
        per_lane: dict[int, list[bool]] = {ln: [] for ln in lanes}
        for k in range(t.vehicles):
            per_lane[lanes[k % len(lanes)]].append(bool(trucks[k]))
        ego_lanes = {v.lane for v in fixed if v.id in self.ego_ids or v.id == self.lead_id}
        platoon = [v for v in fixed if v.id in self.ego_ids or v.id == self.lead_id]
        out: list[PlannedVehicle] = []
        idx = 0
        for lane, kinds in per_lane.items():
            if not kinds:
                continue
            # forbidden front positions: the fixed vehicles' extents, and the ego-lead gap (keep_clear)
            blocked: list[tuple[float, float]] = []
            for v in fixed:
                if v.lane == lane:
                    blocked.append(
                        (v.front_m - VEHICLE_LENGTH_M - t.min_gap_m, v.front_m + TRUCK_LENGTH_M + t.min_gap_m)
                    )
            if t.keep_clear and lane in ego_lanes and platoon and self.lead_id is not None:
                rear = min(v.front_m for v in platoon) - VEHICLE_LENGTH_M
                front = max(v.front_m for v in platoon)
                blocked.append((rear - t.min_gap_m, front + TRUCK_LENGTH_M + t.min_gap_m))
            free = _free_intervals(lo, hi, blocked, length if self._loop else None)
            need = max(TRUCK_LENGTH_M if k else VEHICLE_LENGTH_M for k in kinds) + t.min_gap_m
            fronts = (
                _even(free, len(kinds), need)
                if t.placement == "even"
                else _random(free, len(kinds), need, rng, length if self._loop else None)
            )
            if fronts is None:
                raise ScenarioError(
                    f"{s.path}: traffic.vehicles cannot place {len(kinds)} vehicles on lane {lane} with "
                    f"min_gap_m = {t.min_gap_m:g} in the free {sum(b - a for a, b in free):.0f} m (got {t.vehicles})"
                )
            for front, truck in zip(sorted(fronts), kinds):
                speed = t.speed_mps + rng.uniform(-t.speed_spread_mps, t.speed_spread_mps)
                vid = f"bg{idx}"
                idx += 1
                out.append(
                    PlannedVehicle(vid, "bg_truck" if truck else "bg_car", front, lane, max(0.0, speed))
                )
        return out


def _free_intervals(
    lo: float, hi: float, blocked: list[tuple[float, float]], loop: float | None
) -> list[tuple[float, float]]:
    """[lo, hi] minus the blocked intervals (each wrapped modulo the loop length when loop is given)."""
    spans: list[tuple[float, float]] = []
    for a, b in blocked:
        if loop is None:
            spans.append((a, b))
        else:
            for shift in (-loop, 0.0, loop):
                spans.append((a + shift, b + shift))
    spans.sort()
    free: list[tuple[float, float]] = []
    cur = lo
    for a, b in spans:
        if b <= cur:
            continue
        if a > cur:
            free.append((cur, min(a, hi)))
        cur = max(cur, b)
        if cur >= hi:
            break
    if cur < hi:
        free.append((cur, hi))
    return [(a, b) for a, b in free if b > a]


def _even(free: list[tuple[float, float]], n: int, spacing: float) -> list[float] | None:
    """n fronts spread evenly over the concatenated free intervals (None if they would be closer than spacing)."""
    total = sum(b - a for a, b in free)
    if n == 0:
        return []
    step = total / n
    if step < spacing:
        return None
    out = []
    for k in range(n):
        s = (k + 0.5) * step
        for a, b in free:
            if s <= b - a:
                out.append(a + s)
                break
            s -= b - a
    return out


def _random(
    free: list[tuple[float, float]],
    n: int,
    spacing: float,
    rng: np.random.Generator,
    loop: float | None = None,
) -> list[float] | None:
    """n uniform fronts in the free intervals, pairwise at least spacing apart (around the loop if given)."""
    lengths = np.array([b - a for a, b in free])
    if n == 0:
        return []
    if lengths.sum() <= 0:
        return None
    out: list[float] = []
    for _ in range(200 * n):
        i = int(rng.choice(len(free), p=lengths / lengths.sum()))
        x = float(rng.uniform(free[i][0], free[i][1]))
        if all(_dist(x, y, loop) >= spacing for y in out):
            out.append(x)
            if len(out) == n:
                return out
    return None


def _dist(x: float, y: float, loop: float | None) -> float:
    d = abs(x - y)
    return d if loop is None else min(d, loop - d)


def equipped_count(fraction: float, vehicles: int) -> int:
    """How many background vehicles ``traffic.equipped_fraction`` equips at most (rounded; capped at the cars)."""
    return int(round(fraction * vehicles))
