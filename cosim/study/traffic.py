"""Traffic metrics of an episode with background traffic: mean speed, flow, and string stability of the egos.

- ``traffic_mean_speed_mps``: mean over steps of the mean speed of every vehicle in the simulation.
- ``traffic_flow_vph``: vehicles crossing a fixed point (the median start position of all vehicles) per hour, over
  all lanes; ``traffic_flow_vph_per_lane`` divides it by the lane count at the start edge.
- String stability: for every ego that followed another ego (the same leader on >= 90 % of its steps), the ratio of
  its speed's standard deviation to its leader's. Below 1 a disturbance shrinks from one equipped car to the next;
  ``string_gain_median`` / ``string_gain_max`` over those pairs, ``string_pairs`` their count.
"""

from __future__ import annotations

import statistics
from collections.abc import Mapping, Sequence
from typing import Any


def monitor_for(scenario: Any) -> TrafficMonitor | None:
    """The traffic monitor of a scenario with background traffic (sampled each step), else None."""
    if scenario.traffic.vehicles <= 0:
        return None
    return TrafficMonitor(scenario.net.edges[scenario.route[0]].lanes, scenario.step_s)


def traffic_extra(monitor: TrafficMonitor | None, records: Sequence[Any], n_egos: int) -> dict[str, Any]:
    """What an episode adds to the metrics of its records: the traffic metrics with background traffic, string
    stability with several egos (`cosim run` and a study episode alike, so a rerun gives the same metrics)."""
    return {
        **(monitor.metrics() if monitor is not None else {}),
        **(string_stability(records) if n_egos > 1 else {}),
    }


class TrafficMonitor:
    def __init__(self, lanes: int, step_s: float) -> None:
        self.lanes = max(1, lanes)
        self.step_s = step_s
        self.point: float | None = None
        self.prev: dict[str, float] = {}
        self.crossings = 0
        self.mean_speeds: list[float] = []
        self.steps = 0

    def sample(self, states: Mapping[str, tuple[float, float]]) -> None:
        if not states:
            return
        if self.point is None:
            self.point = statistics.median(x for x, _ in states.values())
        for vid, (x, _) in states.items():
            p = self.prev.get(vid)
            if p is not None and p < self.point <= x:
                self.crossings += 1
        self.prev = {vid: x for vid, (x, _) in states.items()}
        self.mean_speeds.append(statistics.fmean(v for _, v in states.values()))
        self.steps += 1

    def metrics(self) -> dict[str, Any]:
        hours = self.steps * self.step_s / 3600.0
        flow = self.crossings / hours if hours > 0 else None
        return {
            "traffic_mean_speed_mps": statistics.fmean(self.mean_speeds) if self.mean_speeds else None,
            "traffic_flow_vph": flow,
            "traffic_flow_vph_per_lane": flow / self.lanes if flow is not None else None,
        }


def string_stability(records: Sequence[Any]) -> dict[str, Any]:
    speeds: dict[str, list[float]] = {}
    leaders: dict[str, list[str | None]] = {}
    for r in records:
        speeds.setdefault(r.ego_id, []).append(float(r.truth.ego_speed_mps))
        leaders.setdefault(r.ego_id, []).append(r.truth.lead_id)
    gains = []
    for ego, ls in leaders.items():
        if not ls:
            continue
        top = max(set(ls), key=lambda x: ls.count(x))
        if top is None or top not in speeds or ls.count(top) < 0.9 * len(ls):
            continue
        mine, theirs = speeds[ego], speeds[top]
        if len(mine) < 3 or len(theirs) < 3:
            continue
        s_lead = statistics.pstdev(theirs)
        if s_lead > 1e-6:
            gains.append(statistics.pstdev(mine) / s_lead)
    return {
        "string_pairs": len(gains),
        "string_gain_median": statistics.median(gains) if gains else None,
        "string_gain_max": max(gains) if gains else None,
    }


TRAFFIC_KEYS = (
    "traffic_mean_speed_mps",
    "traffic_flow_vph",
    "traffic_flow_vph_per_lane",
    "string_pairs",
    "string_gain_median",
    "string_gain_max",
)
