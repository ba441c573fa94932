"""The libsumo session: one scenario in SUMO, in-process and headless, stepped by the co-simulation loop.

SUMO drives the lead (scripted profile, Krauss / EIDM with driver imperfection, or whoever is ahead in traffic) and
the background traffic; the egos are driven from outside with ``setAcceleration`` (SUMO's safety checks and lane
changes off), or by SUMO's own ACC car-following model for the ``sumo_acc`` baseline. Collisions are real contact
(``--collision.mingap-factor 0``), reported, never teleported away. libsumo allows one simulation per process, so
only one session may be open at a time; always close it (use ``with``).

    >>> with SumoSession(load_scenario("sumo_scenarios/paper_experiment.toml")) as sim:  # doctest: +SKIP
    ...     truth = sim.ground_truth("ego0")
    ...     sim.apply_acceleration("ego0", -2.0)
    ...     sim.step()
"""

from __future__ import annotations

import bisect
import math
import os
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any
from xml.sax.saxutils import quoteattr

from cosim.placement import PlannedVehicle, cutter_speed, plan_vehicles
from cosim.scenario import (
    TRUCK_HEIGHT_M,
    TRUCK_LENGTH_M,
    TRUCK_WIDTH_M,
    VEHICLE_HEIGHT_M,
    VEHICLE_LENGTH_M,
    VEHICLE_WIDTH_M,
    Scenario,
)

if TYPE_CHECKING:
    from cosim.render import RoadGeometry, VehiclePose

EGO_SPEED_MODE = 32
"""All of SUMO's speed checks off (safe speed, accel/decel limits, right of way): the controller decides."""
DRIVER_SPEED_MODE = 31
"""SUMO's default speed checks: the driver model (`SumoSession.set_driver`) keeps a safe speed itself."""
DRIVER_ACCEL_MPS2 = 2.6
"""Acceleration of the driver model (SUMO's passenger-car default): while the driver drives, the ego's own type
limits (the controller's a_max / a_min, e.g. +-6 m/s^2) would make a human who accelerates at 6 m/s^2."""
DRIVER_DECEL_MPS2 = 4.5
"""Ordinary braking of the driver model (SUMO's passenger-car default); emergencies still reach the type's
emergencyDecel (9 m/s^2) through SUMO's safety checks."""
TRUTH_RANGE_M = 250.0
"""Leader search distance for the ground truth; no leader within it means headway = +inf."""
MAX_ROUTE_SPEED_MPS = 40.0
"""Used to size how many laps of a loop route a vehicle is given."""


RUN_FILES = {
    "routes": "scenario.rou.xml",
    "replay_routes": "replay.rou.xml",
    "replay_types": "replay.add.xml",
    "replay_fcd": "replay.fcd.xml",
    "fcd": "fcd.xml",
    "ssm": "ssm.xml",
    "collisions": "collisions.xml",
    "sumocfg": "run.sumocfg",
}
"""The files a session with an ``output_dir`` writes there (SUMO-native run folder)."""


class SessionError(RuntimeError):
    """The simulation cannot go on as the scenario says (an ego did not appear, left the network, ...)."""


@dataclass(frozen=True)
class EgoTruth:
    """Ground truth of one ego at the current time."""

    headway_m: float
    """Bumper-to-bumper distance to the vehicle directly ahead in the ego's lane, +inf if none within range."""
    lead_id: str | None
    """That vehicle (after a cut-in: the cutter), None if none within range."""
    ego_speed_mps: float
    lead_speed_mps: float
    """nan when there is no leader in range."""
    relative_speed_mps: float
    """v_lead - v_ego, nan when there is no leader in range."""
    ego_accel_mps2: float
    """The acceleration SUMO applied over the last step."""


_active: SumoProcess | None = None
"""The libsumo simulation open in this process (libsumo runs one at a time)."""


def sumo_tool(name: str) -> str:
    """Path of a SUMO program (``sumo``, ``netconvert``) of the eclipse-sumo package (PATH as a fallback)."""
    try:
        import sumo

        candidate = os.path.join(sumo.SUMO_HOME, "bin", name)
        if os.path.exists(candidate):
            return candidate
    except ImportError:
        pass
    found = shutil.which(name)
    if found is None:
        raise SessionError(f"the {name} binary was not found: install the eclipse-sumo package")
    return found


def sumo_binary() -> str:
    """The `sumo` binary of the eclipse-sumo package."""
    return sumo_tool("sumo")


class SumoProcess:
    """This process's one libsumo simulation: started with the house's base options, closed exactly once.

    libsumo runs one simulation per process, so every in-process SUMO run goes through this class: `SumoSession`
    (a scenario stepped by the co-simulation loop) and `cosim.dataset` (poses sampled from traffic on generated
    networks). Base options: the network, the route files, the seed, the step, no step log and no warnings; the
    caller adds what its run needs (collision handling, outputs, begin/end). ``traci`` is the libsumo module to
    drive it with.
    """

    def __init__(
        self,
        net: str | os.PathLike[str],
        routes: Sequence[str | os.PathLike[str]],
        *,
        seed: int,
        step_s: float,
        options: Sequence[str] = (),
    ) -> None:
        global _active
        require_free_process()
        import libsumo

        self.traci: Any = libsumo
        self.command = [
            sumo_binary(),
            "--net-file",
            str(net),
            "--route-files",
            ",".join(str(r) for r in routes),
            "--seed",
            str(int(seed)),
            "--step-length",
            repr(float(step_s)),
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            *options,
        ]
        self._closed = False
        libsumo.start(self.command)
        _active = self

    def close(self) -> None:
        """End the simulation (safe to call twice)."""
        global _active
        if self._closed:
            return
        self._closed = True
        if _active is self:
            try:
                self.traci.close()
            finally:
                _active = None

    def __enter__(self) -> SumoProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def require_free_process() -> None:
    """Raise `SessionError` when a libsumo simulation is already open in this process."""
    if _active is not None:
        raise SessionError(
            "another SUMO simulation is open in this process (libsumo runs one): close it first"
        )


class SumoSession:
    """One running SUMO simulation of a scenario (see the module docstring).

    ``sumo_acc`` (default: the scenario's controller is ``sumo_acc``) lets SUMO's ACC car-following model drive the
    egos with the MPC settings' limits (a_min, a_max, v_set), stopping distance d_s as minGap and time gap T_s;
    `apply_acceleration` is then refused. ``extra_args`` are appended to SUMO's command line.

    ``output_dir`` (a run folder) makes the session SUMO-native: SUMO's own files go there instead of a temporary
    folder or /dev/null (`RUN_FILES`): the routes it ran (``scenario.rou.xml``), SSM and collision output, the
    trajectories of the vehicles driven from outside (``replay.fcd.xml``, or every vehicle in ``fcd.xml`` with
    ``fcd=True``) and ``run.sumocfg``, which ``sumo -c`` / ``sumo-gui -c`` run standalone: the externally driven
    vehicles (egos, the dedicated lead, cutter) replayed as recorded by SUMO's fcd-replay device, the others driven by
    SUMO as in the run (``replay.rou.xml``, same seed).
    """

    def __init__(
        self,
        scenario: Scenario,
        *,
        sumo_acc: bool | None = None,
        truth_range_m: float = TRUTH_RANGE_M,
        extra_args: Sequence[str] = (),
        output_dir: Path | None = None,
        fcd: bool = False,
    ) -> None:
        require_free_process()  # before any file is written
        self.scenario = scenario
        self.step_s = scenario.step_s
        self.sumo_acc = scenario.controller.name == "sumo_acc" if sumo_acc is None else bool(sumo_acc)
        self.truth_range_m = float(truth_range_m)
        self.ego_ids: list[str] = list(scenario.ego_ids)
        self.lead_id: str | None = scenario.lead.id if scenario.lead.behaviour != "traffic" else None
        self._net = scenario.net
        self._route_len = self._net.route_length_m(scenario.route)
        self._loop = self._net.is_loop(scenario.route)
        self._vehicles = self._plan_vehicles()  # may raise ScenarioError: before SUMO starts
        self._commands: dict[str, float] = {}
        self._driven: set[str] = set()
        """Egos the driver drives (`set_driver`): no acceleration is applied to them."""
        self._own_limits: dict[str, tuple[float, float]] = {}
        """Per driven ego: its type's (accel, decel), restored when the controller takes back."""
        self._collisions: list[Any] = []
        self._collided: set[str] = set()
        self._dims: dict[str, tuple[float, float, float]] = {}
        self._context_range: dict[str, float] = {}
        self._poses: dict[str, Any] = {}
        """Each vehicle's pose at `_poses_at` (SUMO's clock): a vehicle in the context of many egos (a platoon)
        is built once per step, not once per ego."""
        self._poses_at = math.nan
        self._cut_in_done = False
        self.cut_in_landed: bool | None = None if scenario.traffic.cut_in is None else False
        """After the cut-in time: whether the cutter became the target ego's leader."""
        self._arrived: set[str] = set()
        self.output_dir = None if output_dir is None else Path(output_dir)
        self.fcd = bool(fcd)
        # with a run folder nothing goes to a temporary folder, so even `kill -9` leaks none
        self._tmp = (
            self.output_dir if self.output_dir is not None else Path(tempfile.mkdtemp(prefix="cosim_sumo_"))
        )
        self._owns_tmp = self.output_dir is None
        self._closed = False
        self._process: SumoProcess | None = None
        self._t0 = 0.0
        try:
            routes = self._write_routes(self._tmp / RUN_FILES["routes"])
            if self.output_dir is not None:
                self._write_replay_config(self.output_dir)
            route_files = [routes] + ([scenario.routes] if scenario.routes is not None else [])
            self._process = SumoProcess(
                scenario.network,
                route_files,
                seed=scenario.seed,
                step_s=scenario.step_s,
                options=self._options(extra_args),
            )
            self._ts = self._process.traci
            self._setup()
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------------ set-up

    def _options(self, extra_args: Sequence[str]) -> list[str]:
        """SUMO options of a scenario run beyond `SumoProcess`'s base ones."""
        cmd = [
            "--collision.action",
            "warn",
            "--collision.mingap-factor",
            "0",
            "--collision.check-junctions",
            "true",
            "--time-to-teleport",
            "-1",  # a stop-and-go jam must stay a jam, not be teleported away
            "--duration-log.disable",
            "true",
            # which vehicles carry the SSM (egos) and FCD (replayed) devices is a vehicle parameter in the routes
            # file: libsumo keeps the first run's --device.*.explicit list for every later start in the process
            # (measured: a second in-process run silently equipped the first run's ids)
            "--device.ssm.probability",
            "0",
            "--device.ssm.measures",
            "TTC DRAC",
            "--device.ssm.range",
            "100",
            "--device.ssm.file",
            os.devnull if self.output_dir is None else str(self.output_dir / RUN_FILES["ssm"]),
            "--device.ssm.trajectories",
            "false",
            *self._behaviour_args(),
        ]
        if self.output_dir is not None:
            cmd += ["--collision-output", str(self.output_dir / RUN_FILES["collisions"])]
            if self.fcd:
                cmd += ["--fcd-output", str(self.output_dir / RUN_FILES["fcd"])]
            else:
                # only the vehicles driven from outside: what the standalone replay needs, cheap to write
                cmd += ["--fcd-output", str(self.output_dir / RUN_FILES["replay_fcd"])]
                # the replayed vehicles carry has.fcd.device in the routes file
                cmd += ["--device.fcd.probability", "0"]
        return cmd + list(extra_args)

    @property
    def integration(self) -> str:
        """How SUMO advances positions in this run: ``"ballistic"`` (x += v dt + a dt^2 / 2) with drivers'
        reaction times (`traffic.reaction_time_s` > 0: SUMO requires it with action steps), else ``"euler"``
        (SUMO's default, x += v_new dt). The perception boxes' odometry must use the same rule."""
        return "ballistic" if self.scenario.traffic.reaction_time_s > 0 else "euler"

    def _behaviour_args(self) -> list[str]:
        """Options that change how vehicles move (shared by the live run and the standalone replay)."""
        s = self.scenario
        args: list[str] = []
        if self.integration == "ballistic":
            # SUMO requires ballistic position updates with action steps (it would switch silently otherwise)
            args += ["--step-method.ballistic", "true"]
        if s.traffic.lane_change_duration_s > 0:
            args += ["--lanechange.duration", repr(s.traffic.lane_change_duration_s)]
        return args

    @property
    def replayed_ids(self) -> list[str]:
        """Vehicles the co-simulation drives from outside (egos, the dedicated lead: scripted, or a krauss / eidm
        driver whose lane changes the run turned off, cutter): the replay plays them back from their recorded
        trajectories; SUMO drives every other vehicle itself."""
        ids = list(self.ego_ids)
        if self.lead_id is not None:
            ids.append(self.lead_id)
        if self.scenario.traffic.cut_in is not None:
            ids.append(self.scenario.traffic.cut_in.vehicle)
        return ids

    def _write_replay_config(self, out: Path) -> None:
        """run.sumocfg: SUMO's own configuration that replays this run standalone (`sumo -c`, `sumo-gui -c`).

        Files of the run folder are referenced relative to it (SUMO resolves them against the .sumocfg), the
        network and an extra routes file by absolute path. Written at the start, so a killed run has one too."""
        s = self.scenario
        routes = [RUN_FILES["replay_routes"]] + (
            [str(Path(s.routes).resolve())] if s.routes is not None else []
        )
        # SUMO's clock: the insertion step at 0, the scenario's t = 0 one step later (see `time_s`)
        end = s.duration_s + 2 * s.step_s
        opts: list[tuple[str, str]] = [
            ("net-file", str(Path(s.network).resolve())),
            ("additional-files", RUN_FILES["replay_types"]),
            ("route-files", ",".join(routes)),
            ("device.fcd-replay.files", RUN_FILES["replay_fcd"]),
            ("begin", "0"),
            ("end", repr(end)),
            ("step-length", repr(s.step_s)),
            ("seed", str(s.seed)),
            ("collision.action", "warn"),
            ("collision.mingap-factor", "0"),
            ("collision.check-junctions", "true"),
            ("time-to-teleport", "-1"),
        ]
        extra = self._behaviour_args()
        opts += [(extra[i].lstrip("-"), extra[i + 1]) for i in range(0, len(extra), 2)]
        lines = [
            '<?xml version="1.0" encoding="UTF-8"?>',
            f"<!-- cosim run {quoteattr(s.name)[1:-1]}: replays the recorded run; run it with `sumo -c "
            f"{RUN_FILES['sumocfg']}` or open it in sumo-gui. The egos, the lead and a cutter follow "
            "their recorded trajectories (fcd-replay); SUMO drives the other vehicles as in the run. -->",
            "<configuration>",
        ]
        for key, value in opts:
            lines.append(f"    <{key} value={quoteattr(value)}/>")
        lines.append("</configuration>")
        (out / RUN_FILES["sumocfg"]).write_text("\n".join(lines) + "\n")

    def _setup(self) -> None:
        ts = self._ts
        s = self.scenario
        if s.road_speed_limit_mps is not None:
            for e in s.route:
                ts.edge.setMaxSpeed(e, s.road_speed_limit_mps)
        ts.simulationStep()  # the insertion step: vehicles appear at their departPos, not yet moved
        self._t0 = ts.simulation.getTime()
        present = set(ts.vehicle.getIDList())
        expected = list(self.ego_ids) + [v.id for v in self._vehicles if v.id not in self.ego_ids]
        missing = [vid for vid in expected if vid not in present]
        if missing:
            egos = [m for m in missing if m in self.ego_ids]
            what = f"ego(s) {egos}" if egos else f"vehicle(s) {missing[:5]}"
            raise SessionError(
                f"{s.path}: {what} not in the simulation after the first step (SUMO refused or delayed the "
                "insertion: check start positions, lanes and the route)"
            )
        for e in self.ego_ids:
            ts.vehicle.setLaneChangeMode(e, 0)
            if not self.sumo_acc:
                ts.vehicle.setSpeedMode(e, EGO_SPEED_MODE)
            self._commands[e] = 0.0
        if self.lead_id is not None:
            ts.vehicle.setLaneChangeMode(self.lead_id, 0)  # the lead stays the lead unless something cuts in
            if s.lead.behaviour == "profile":
                ts.vehicle.setSpeedMode(self.lead_id, EGO_SPEED_MODE)
        c = s.traffic.cut_in
        if c is not None:
            ts.vehicle.setLaneChangeMode(c.vehicle, 0)
            ts.vehicle.setSpeed(c.vehicle, cutter_speed(s))
        if s.traffic.lane_change == "off":
            for v in self._vehicles:
                if v.type.startswith("bg_"):
                    ts.vehicle.setLaneChangeMode(v.id, 0)
        self._collect_collisions()

    def _plan_vehicles(self) -> list[PlannedVehicle]:
        plan = plan_vehicles(self.scenario, sumo_acc=self.sumo_acc)
        self.ego_ids = plan.ego_ids  # with the equipped background vehicles
        return plan.vehicles

    def vehicle_states(self) -> dict[str, tuple[float, float]]:
        """(route coordinate of the front bumper m, unwrapped on a loop; speed m/s) of every vehicle now: the
        start position plus the distance driven (traffic metrics: flow across a point, mean speed)."""
        v = self._ts.vehicle
        start = {x.id: x.front_m for x in self._vehicles}
        return {vid: (start.get(vid, 0.0) + v.getDistance(vid), v.getSpeed(vid)) for vid in v.getIDList()}

    def _vehicle_route(self, front_m: float) -> tuple[list[str], float]:
        """Edges from the vehicle's start edge on (laps of a loop), and its position on the first one."""
        route = list(self.scenario.route)
        if self._loop:
            front_m %= self._route_len
        i, pos = self._net.locate(route, front_m)
        if not self._loop:
            return route[i:], pos
        laps = int(math.ceil(self.scenario.duration_s * MAX_ROUTE_SPEED_MPS / self._route_len)) + 2
        rotated = route[i:] + route[:i]
        return rotated * laps, pos

    def _write_routes(self, path: Path) -> Path:
        s = self.scenario
        t = s.traffic
        lead = s.lead
        lines = ["<routes>"]
        car = f'length="{VEHICLE_LENGTH_M}" width="{VEHICLE_WIDTH_M}" height="{VEHICLE_HEIGHT_M}"'
        ego_v = max(MAX_ROUTE_SPEED_MPS, max(e.speed_mps for e in s.egos))
        m = _mpc_settings(s.controller.settings, s.controller.name)
        # speed mode 32 lets setAcceleration exceed these; they matter to the others: SUMO's lane-change model
        # judges a gap in front of an ego by the ego's decel, so it must be the controller's real limit
        lines.append(
            f'  <vType id="ego_t" {car} minGap="2.5" accel="{m["a_max_mps2"]}" '
            f'decel="{-m["a_min_mps2"]}" emergencyDecel="{max(9.0, -m["a_min_mps2"])}" '
            f'sigma="0" maxSpeed="{ego_v}" speedFactor="1" speedDev="0" color="0,0,1"/>'
        )
        if self.sumo_acc:
            # SUMO needs tau > 0: the paper's T_s = 0 becomes one step, the smallest gap SUMO can honour
            tau = max(float(m["time_gap_s"]), self.step_s)
            lines.append(
                f'  <vType id="ego_acc_t" {car} carFollowModel="ACC" minGap="{m["stop_distance_m"]}" '
                f'accel="{m["a_max_mps2"]}" decel="{-m["a_min_mps2"]}" '
                f'emergencyDecel="{-m["a_min_mps2"]}" tau="{tau}" sigma="0" '
                f'maxSpeed="{min(m["v_set_mps"], m["v_max_mps"])}" speedFactor="1" '
                'speedDev="0" color="0,1,1"/>'
            )
        lead_model = {"profile": "Krauss", "krauss": "Krauss", "eidm": "EIDM", "traffic": "Krauss"}[
            lead.behaviour
        ]
        lead_speed = (
            lead.desired_speed_mps if lead.desired_speed_mps is not None else max(lead.speed_mps, 1.0)
        )
        if lead.behaviour == "profile":
            lead_speed = max(MAX_ROUTE_SPEED_MPS, max(lead.speed_profile(s.duration_s + 1.0)[1]))
        accel = lead.max_accel_mps2 if lead.max_accel_mps2 is not None else 2.6
        decel = lead.max_decel_mps2 if lead.max_decel_mps2 is not None else 4.5
        lines.append(
            f'  <vType id="lead_t" {car} carFollowModel="{lead_model}" {_imperfection(lead_model, lead.sigma)} '
            f'accel="{accel}" decel="{decel}" emergencyDecel="{max(decel, 9.0)}" maxSpeed="{lead_speed}" '
            'speedFactor="1" speedDev="0" color="1,0,0"/>'
        )
        lines.append(
            f'  <vType id="cutter_t" {car} accel="2.6" decel="4.5" sigma="0" maxSpeed="{MAX_ROUTE_SPEED_MPS}" '
            'speedFactor="1" speedDev="0" color="1,0.5,0"/>'
        )
        model = {"krauss": "Krauss", "eidm": "EIDM", "idm": "IDM"}[t.model]
        lc = {
            "default": "",
            "off": 'lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"',
            "eager": 'lcSpeedGain="3" lcKeepRight="0.5" lcAssertive="1.5"',
        }[t.lane_change]
        common = (
            f'carFollowModel="{model}" {_imperfection(model, t.sigma)} tau="{t.tau_s}" accel="{t.accel_mps2}" '
            f'decel="{t.decel_mps2}" speedFactor="{t.speed_factor}" speedDev="{t.speed_factor_dev}" {lc}'
        )
        if t.min_speed_mps > 0:
            common += f' minSpeed="{t.min_speed_mps}"'
        if t.reaction_time_s > 0:
            steps = max(1, round(t.reaction_time_s / s.step_s))
            common += f' actionStepLength="{steps * s.step_s}"'
        lines.append(f'  <vType id="bg_car" {car} {common}/>')
        lines.append(
            f'  <vType id="bg_truck" vClass="truck" length="{TRUCK_LENGTH_M}" width="{TRUCK_WIDTH_M}" '
            f'height="{TRUCK_HEIGHT_M}" {common} maxSpeed="25"/>'
        )
        replayed = set(self.replayed_ids)
        egos = set(self.ego_ids)
        fcd_param = self.output_dir is not None and not self.fcd
        # fcd-replay reads its trajectories before the route files: the types go to an additional file
        type_lines = ["<additional>", *lines[1:], "</additional>"]
        replay_lines = ["<routes>"]
        for v in self._vehicles:
            edges, pos = self._vehicle_route(v.front_m)
            vehicle = [
                f'  <vehicle id={quoteattr(v.id)} type="{v.type}" depart="0" departPos="{pos:.6f}" '
                f'departLane="{v.lane}" departSpeed="{v.speed_mps:.6f}" insertionChecks="none">',
                f'    <route edges="{" ".join(edges)}"/>',
            ]
            devices = []
            if v.id in egos:
                devices.append('    <param key="has.ssm.device" value="true"/>')
            if fcd_param and v.id in replayed:
                devices.append('    <param key="has.fcd.device" value="true"/>')
            lines += [*vehicle, *devices, "  </vehicle>"]
            if v.id not in replayed:
                replay_lines += [*vehicle, "  </vehicle>"]
        lines.append("</routes>")
        path.write_text("\n".join(lines) + "\n")
        if self.output_dir is not None:
            # the standalone replay: the same types and SUMO-driven vehicles; the replayed ones come from FCD
            replay_lines.append("</routes>")
            (path.parent / RUN_FILES["replay_routes"]).write_text("\n".join(replay_lines) + "\n")
            (path.parent / RUN_FILES["replay_types"]).write_text("\n".join(type_lines) + "\n")
        return path

    # ------------------------------------------------------------------ state

    @property
    def time_s(self) -> float:
        """Scenario time: 0 at the start state (SUMO's own clock is one insertion step ahead)."""
        return self._ts.simulation.getTime() - self._t0

    @cached_property
    def road(self) -> RoadGeometry:
        """Lane polygons and markings of the network, built once."""
        from cosim.render import RoadGeometry

        return RoadGeometry.from_net_file(self.scenario.network)

    def _require(self, vid: str) -> None:
        if vid not in self._ts.vehicle.getIDList():
            raise SessionError(f"vehicle {vid!r} is not in the simulation at t = {self.time_s:.2f} s")

    def ground_truth(self, ego_id: str) -> EgoTruth:
        """Headway (bumper to bumper), the leader and the speeds of one ego, now."""
        v = self._ts.vehicle
        try:
            speed = v.getSpeed(ego_id)
        except self._ts.TraCIException:
            self._require(ego_id)
            raise
        accel = v.getAcceleration(ego_id)
        leader = v.getLeader(ego_id, self.truth_range_m)
        if leader is None or not leader[0]:
            return EgoTruth(math.inf, None, speed, math.nan, math.nan, accel)
        lid, gap = leader
        headway = gap + v.getMinGap(ego_id)  # getLeader reports the gap minus the follower's minGap
        if headway > self.truth_range_m:
            return EgoTruth(math.inf, None, speed, math.nan, math.nan, accel)
        lead_speed = v.getSpeed(lid)
        return EgoTruth(headway, lid, speed, lead_speed, lead_speed - speed, accel)

    def leader(self, ego_id: str) -> str | None:
        """The vehicle directly ahead of the ego in its lane within the truth range (None if none)."""
        leader = self._ts.vehicle.getLeader(ego_id, self.truth_range_m)
        return leader[0] if leader is not None and leader[0] else None

    def _dimensions(self, vid: str) -> tuple[float, float, float]:
        vt = self._ts.vehicle.getTypeID(vid)
        dims = self._dims.get(vt)
        if dims is None:
            t = self._ts.vehicletype
            dims = (t.getLength(vt), t.getWidth(vt), t.getHeight(vt))
            self._dims[vt] = dims
        return dims

    def scene(self, ego_id: str, range_m: float) -> tuple[VehiclePose, list[VehiclePose]]:
        """The ego's pose and the pose of every other vehicle whose front is within range_m of the ego's front."""
        from cosim.render import VehiclePose

        ts = self._ts
        if self._context_range.get(ego_id) != range_m:
            self._require(ego_id)
            ts.vehicle.subscribeContext(
                ego_id,
                ts.constants.CMD_GET_VEHICLE_VARIABLE,
                float(range_m),
                [ts.constants.VAR_POSITION, ts.constants.VAR_ANGLE],
            )
            self._context_range[ego_id] = range_m
        ctx = ts.vehicle.getContextSubscriptionResults(ego_id)
        if ego_id not in ctx:
            self._require(ego_id)
        lead = self.leader(ego_id)
        pos_k, ang_k = ts.constants.VAR_POSITION, ts.constants.VAR_ANGLE
        ego_pose = None
        others: list[VehiclePose] = []
        now = ts.simulation.getTime()
        if now != self._poses_at:
            self._poses, self._poses_at = {}, now
        poses = self._poses
        for vid, val in ctx.items():
            pose = poses.get(vid)
            if pose is None:
                try:
                    length, width, height = self._dimensions(vid)
                except ts.TraCIException:
                    continue  # removed since the last step (the context still lists it): not on the road any more
                yaw = math.radians(90.0 - val[ang_k])
                fx, fy = val[pos_k]
                pose = poses[vid] = VehiclePose(
                    vid=vid,
                    x=fx - 0.5 * length * math.cos(yaw),
                    y=fy - 0.5 * length * math.sin(yaw),
                    yaw_rad=yaw,
                    length_m=length,
                    width_m=width,
                    height_m=height,
                )
            if vid == lead:
                pose = replace(pose, is_lead=True)
            if vid == ego_id:
                ego_pose = pose
            else:
                others.append(pose)
        if ego_pose is None:
            raise SessionError(f"ego {ego_id!r} missing from its own context at t = {self.time_s:.2f} s")
        return ego_pose, others

    # ------------------------------------------------------------------ control

    def apply_acceleration(self, ego_id: str, accel_mps2: float) -> None:
        """Command the ego's acceleration over the coming step (re-issued every step until changed)."""
        if ego_id not in self._commands:
            raise ValueError(f"unknown ego {ego_id!r} (egos: {', '.join(self.ego_ids)})")
        if self.sumo_acc:
            raise SessionError(
                f"ego {ego_id!r} is driven by SUMO's ACC model (sumo_acc): no acceleration applies"
            )
        a = float(accel_mps2)
        if not math.isfinite(a):
            raise ValueError(f"acceleration for {ego_id!r} must be finite (got {accel_mps2!r})")
        self._commands[ego_id] = a

    def set_driver(self, ego_id: str, on: bool) -> None:
        """Hand the ego to the driver (``on``: SUMO's car-following model of its type drives it, with SUMO's
        safety checks) or back to the controller (its accelerations are applied again, checks off)."""
        if ego_id not in self.ego_ids:
            raise ValueError(f"unknown ego {ego_id!r} (egos: {', '.join(self.ego_ids)})")
        if self.sumo_acc or ego_id in self._arrived:
            return
        veh = self._ts.vehicle
        if on:
            if ego_id not in self._driven:
                self._own_limits[ego_id] = (veh.getAccel(ego_id), veh.getDecel(ego_id))
                veh.setAccel(ego_id, DRIVER_ACCEL_MPS2)
                veh.setDecel(ego_id, DRIVER_DECEL_MPS2)
            self._driven.add(ego_id)
            veh.setSpeedMode(ego_id, DRIVER_SPEED_MODE)
        else:
            self._driven.discard(ego_id)
            limits = self._own_limits.pop(ego_id, None)
            if limits is not None:  # the controller's limits again (lane changers judge gaps by its decel)
                veh.setAccel(ego_id, limits[0])
                veh.setDecel(ego_id, limits[1])
            veh.setSpeedMode(ego_id, EGO_SPEED_MODE)

    def _lead_step(self, t_next: float) -> None:
        """Scripted lead: the profile speed at the end of the coming step, within its accel / decel caps."""
        lead = self.scenario.lead
        if self.lead_id is None or lead.behaviour != "profile":
            return
        if not self._present(self.lead_id):
            return  # the lead left the network or was removed: "no lead" from now on, nothing to script
        ts, vs = self._profile
        v_target = _interp(ts, vs, t_next)
        v_now = self._ts.vehicle.getSpeed(self.lead_id)
        if lead.max_decel_mps2 is not None:
            v_target = max(v_target, v_now - lead.max_decel_mps2 * self.step_s)
        if lead.max_accel_mps2 is not None:
            v_target = min(v_target, v_now + lead.max_accel_mps2 * self.step_s)
        self._ts.vehicle.setSpeed(self.lead_id, max(0.0, v_target))

    @cached_property
    def _profile(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        return self.scenario.lead.speed_profile(self.scenario.duration_s + 1.0)

    def _cut_in_step(self, t_now: float) -> None:
        c = self.scenario.traffic.cut_in
        if c is None:
            return
        target = c.ego or self.ego_ids[0]
        if not (self._present(c.vehicle) and self._present(target)):
            return  # the cutter (or its target) has left the network: no cut-in to perform or watch
        if not self._cut_in_done and t_now + 1e-9 >= c.at_s:
            lane = self._ts.vehicle.getLaneIndex(target)
            # the request holds for the rest of the run; mode 0 makes SUMO execute it without courtesy checks
            self._ts.vehicle.changeLane(c.vehicle, lane, self.scenario.duration_s + 10.0)
            self._cut_in_done = True
        elif self._cut_in_done and not self.cut_in_landed:
            self.cut_in_landed = self.leader(target) == c.vehicle

    def step(self) -> None:
        """Advance one SUMO step: lead behaviour, cut-in, ego commands, then simulationStep."""
        ts = self._ts
        t_now = self.time_s
        self._lead_step(t_now + self.step_s)
        self._cut_in_step(t_now)
        if not self.sumo_acc:
            for e, a in self._commands.items():
                if e in self._driven:
                    continue
                try:
                    ts.vehicle.setAcceleration(e, a, self.step_s)
                except ts.TraCIException:
                    self._require(e)
                    raise
        ts.simulationStep()
        self._collect_collisions()
        arrived = ts.simulation.getArrivedIDList()
        if arrived:
            self._arrived.update(e for e in arrived if e in self.ego_ids)
            for e in self._arrived:
                self._commands.pop(e, None)

    def _present(self, vid: str) -> bool:
        return vid in self._ts.vehicle.getIDList()

    def arrived_egos(self) -> set[str]:
        """Egos that reached the end of their route and left the simulation (SUMO removes them there)."""
        return set(self._arrived)

    def _collect_collisions(self) -> None:
        egos = set(self.ego_ids)
        for c in self._ts.simulation.getCollisions():
            self._collisions.append(c)
            for vid in (c.collider, c.victim):
                if vid in egos:
                    self._collided.add(vid)

    def collided_egos(self) -> set[str]:
        """Egos involved in any collision (real contact) so far."""
        return set(self._collided)

    @property
    def collisions(self) -> list[Any]:
        """SUMO's collision records so far (collider, victim, type, lane, pos, speeds)."""
        return list(self._collisions)

    def ssm(self, ego_id: str) -> dict[str, float]:
        """Live SSM-device values of an ego: the minimum TTC (s, inf if none) and maximum DRAC (m/s^2) so far."""
        v = self._ts.vehicle

        def num(key: str, default: float) -> float:
            try:
                return float(v.getParameter(ego_id, f"device.ssm.{key}"))
            except (ValueError, self._ts.TraCIException):
                return default

        return {"min_ttc_s": num("minTTC", math.inf), "max_drac_mps2": num("maxDRAC", 0.0)}

    # ------------------------------------------------------------------ lifetime

    def close(self) -> None:
        """End the simulation and remove its temporary files (safe to call twice)."""
        if self._closed:
            return
        self._closed = True
        if self._process is not None:
            self._process.close()
        if self._owns_tmp:
            shutil.rmtree(self._tmp, ignore_errors=True)
        elif self.fcd and self.output_dir is not None:
            _extract_vehicles(
                self.output_dir / RUN_FILES["fcd"],
                self.output_dir / RUN_FILES["replay_fcd"],
                self.replayed_ids,
            )

    def __enter__(self) -> SumoSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# ---------------------------------------------------------------------------------------------------------------


def _extract_vehicles(src: Path, dst: Path, ids: Sequence[str]) -> None:
    """Copy an FCD file keeping only the named vehicles (SUMO writes one ``<vehicle .../>`` element per line)."""
    keys = tuple(f"<vehicle id={quoteattr(i)}" for i in ids)
    try:
        with open(src) as fin, open(dst, "w") as fout:
            for line in fin:
                stripped = line.lstrip()
                if not stripped.startswith("<vehicle ") or stripped.startswith(keys):
                    fout.write(line)
    except OSError:
        pass  # the replay file is a convenience; a missing full FCD file (a failed start) is not an error here


def _imperfection(model: str, sigma: float) -> str:
    """Driver imperfection attributes: Krauss' sigma; EIDM's estimation and reaction errors scaled by sigma."""
    if model == "Krauss":
        return f'sigma="{sigma}" sigmaStep="1"'
    if model == "EIDM":
        # EIDM has no sigma: its perception / action errors play that role (0 = a perfect driver)
        return f'sigmaleader="{0.5 * sigma}" sigmagap="{0.5 * sigma}" sigmaerror="{0.3 * sigma}"'
    return ""


def _mpc_settings(overrides: dict[str, Any], name: str = "conformal_tube") -> dict[str, Any]:
    """Controller ``name``'s settings (`control.MPCSettings` or its subclass for safe_tube) with the scenario's
    overrides, as a plain dict: the one source of the MPC defaults (the route writer must not repeat them)."""
    import dataclasses

    from cosim.controllers import settings_class

    return dataclasses.asdict(dataclasses.replace(settings_class(name)(), **overrides))


def _interp(ts: Sequence[float], vs: Sequence[float], t: float) -> float:
    """Piecewise-linear interpolation, held constant outside the knots."""
    if t <= ts[0]:
        return vs[0]
    if t >= ts[-1]:
        return vs[-1]
    i = bisect.bisect_right(ts, t)
    t0, t1, v0, v1 = ts[i - 1], ts[i], vs[i - 1], vs[i]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)
