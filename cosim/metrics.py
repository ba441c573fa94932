"""The metrics vocabulary: every key that a metrics.json holds, with its unit and meaning, defined once.

`cosim run` (`cosim.recording.run_metrics`) and `cosim kinematic` (`cosim.kinematic`) use these names, so the same
quantity has the same name everywhere (a collision is ``collision``, the smallest bumper-to-bumper distance is
``min_gap_m``, the controller's step time is ``control_us_*``); docs/metrics.md is generated from this table
(``python -m cosim.metrics > docs/metrics.md``) and a test fails when it is stale, or when either command writes a
key that is not defined here. Add a metric here first, then compute it.

Kinds: ``metric`` (a measured outcome), ``timing`` (wall-clock figures: machine-dependent, excluded from regression
references), ``context`` (what the run was: names, settings, status).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

__all__ = ["METRICS", "Metric", "markdown_table", "unknown_keys"]

Producer = Literal["run", "kinematic"]
Kind = Literal["metric", "timing", "context"]


@dataclass(frozen=True)
class Metric:
    """One metrics.json key."""

    name: str
    unit: str
    """SI unit or one of: ``bool``, ``count``, ``fraction`` (in [0, 1]), ``text``, ``mapping``, ``x`` (ratio)."""
    description: str
    producers: tuple[Producer, ...]
    """The commands whose metrics.json holds the key."""
    kind: Kind = "metric"


_B: tuple[Producer, ...] = ("run", "kinematic")
_R: tuple[Producer, ...] = ("run",)
_K: tuple[Producer, ...] = ("kinematic",)

_ALL = (
    # ------------------------------------------------------------------------------------------- safety, both
    Metric(
        "collision",
        "bool",
        "an ego was in a collision, with its lead or any other vehicle (SUMO's collision record: a cutter alongside "
        "it, a car from behind; `collision_info` names the contacts, so min_gap_m may stay above 0; kinematic: gap "
        "<= 0)",
        _B,
    ),
    Metric("min_gap_m", "m", "smallest true bumper-to-bumper gap to the lead over the episode", _B),
    Metric("final_gap_m", "m", "true gap at the last step", _B),
    Metric("steps", "count", "control steps run", _B),
    Metric(
        "contingency_steps", "count", "steps whose plan was not `solved` (the controller commanded a_min)", _B
    ),
    Metric(
        "min_safety_lower_bound",
        "fraction",
        "smallest reported bound 1 - 2 alpha_hat over the steps with a plan (0 after any contingency step)",
        _B,
    ),
    Metric(
        "rms_jerk", "m/s^3", "root mean square of the applied acceleration's step-to-step change / step", _B
    ),
    Metric(
        "control_us_median",
        "us",
        "median wall time of one controller step (update + solve + alpha_hat)",
        _B,
        "timing",
    ),
    Metric("controller", "text", "controller name", _B, "context"),
    Metric("scenario", "text", "scenario name (kinematic: the KinematicScenario's fields)", _B, "context"),
    Metric("seed", "count", "random seed of the episode", _B, "context"),
    # ------------------------------------------------------------------------------------------------- run
    Metric(
        "standstill_steps",
        "count",
        "steps with status `standstill` (safe_tube holding at rest without a safe tube; not contingencies)",
        _R,
    ),
    Metric(
        "min_ttc_s",
        "s",
        "smallest time to collision gap / closing speed over closing steps (inf: never "
        "closing, written as null)",
        _R,
    ),
    Metric("sim_time_s", "s", "simulated time", _R),
    Metric("wall_s", "s", "wall time of the step loop", _R, "timing"),
    Metric("total_wall_s", "s", "wall time of the whole command (set-up and writing included)", _R, "timing"),
    Metric("realtime_factor", "x", "sim_time_s / wall_s", _R, "timing"),
    Metric(
        "interval_coverage",
        "fraction",
        "share of steps with a lead in range whose true gap lies in the "
        "reported conformal interval (alpha = report_alpha)",
        _R,
    ),
    Metric(
        "box_coverage",
        "fraction",
        "share of steps with a lead in range whose true state lies in the Prop. 2 state box",
        _R,
    ),
    Metric(
        "coverage_steps",
        "count",
        "steps with a lead in range and no perception fault (the denominator of the coverages)",
        _R,
    ),
    Metric(
        "free_road_read",
        "fraction",
        "of the steps with no lead within the perception's range (and no perception fault): the share whose "
        "headway estimate read free road, >= range_m - 5 m (issue 9's criterion; below it is a phantom lead)",
        _R,
    ),
    Metric("free_road_steps", "count", "steps with no lead within range and no fault (free_road_read's)", _R),
    Metric(
        "free_road_min_estimate_m",
        "m",
        "smallest headway estimate over those steps (the closest phantom lead when below range_m - 5 m)",
        _R,
    ),
    Metric(
        "fault_steps",
        "count",
        "steps whose perception was not trusted (trace column `fault`: estimator error, invalid estimate, "
        "frozen or blank frame); the loop commanded a_min there",
        _R,
    ),
    Metric("speed_tracking_rmse", "m/s", "rms of ego speed - v_set", _R),
    Metric(
        "perception_ms_median",
        "ms",
        "median perception time per ego and step (a batch shared over egos)",
        _R,
        "timing",
    ),
    Metric("perception_batch_ms_median", "ms", "median perception time of one step's batch", _R, "timing"),
    Metric("render_ms_median", "ms", "median render time of one stereo pair", _R, "timing"),
    Metric(
        "ssm_min_ttc_s",
        "s",
        "SUMO's SSM device: minimum TTC (per ego) over every encounter of the ego within 100 m, as follower or as "
        "leader: a car closing on it from behind counts, so it can lie below min_ttc_s (the ego's own, to its lead; "
        "null there when the ego never closed); ssm.xml logs only the conflicts below SUMO's thresholds (TTC < 3 s, "
        "DRAC > 3 m/s^2)",
        _R,
    ),
    Metric(
        "ssm_max_drac_mps2",
        "m/s^2",
        "SUMO's SSM device: maximum DRAC (per ego), over the same encounters as ssm_min_ttc_s",
        _R,
    ),
    Metric(
        "collision_info",
        "mapping",
        "the first collision: time_s and the egos involved (null: none)",
        _R,
        "context",
    ),
    Metric("egos", "mapping", "the same metrics per ego id", _R, "context"),
    # ------------------------------------------ run: traffic scale (cosim.study.traffic; study episodes alike)
    Metric(
        "traffic_mean_speed_mps",
        "m/s",
        "mean over steps of the mean speed of every vehicle (only with background traffic)",
        _R,
    ),
    Metric(
        "traffic_flow_vph",
        "1/h",
        "vehicles crossing the median start position per hour, all lanes (only with background traffic)",
        _R,
    ),
    Metric("traffic_flow_vph_per_lane", "1/h", "traffic_flow_vph over the lanes of the start edge", _R),
    Metric(
        "string_pairs",
        "count",
        "egos that followed another ego on >= 90 % of their steps (only with several egos)",
        _R,
    ),
    Metric(
        "string_gain_median",
        "x",
        "median over those pairs of the follower's speed spread over its leader's (< 1: disturbances shrink)",
        _R,
    ),
    Metric("string_gain_max", "x", "the largest such ratio (string stability's worst pair)", _R),
    Metric("egos_n", "count", "equipped egos", _R, "context"),
    Metric("perception", "text", "perception provider", _R, "context"),
    Metric("weather", "text", "weather kind", _R, "context"),
    Metric("render", "bool", "images were rendered", _R, "context"),
    Metric(
        "inference",
        "text",
        "what ran the ensemble, e.g. `onnx fp32 < 8 pairs <= openvino bf16` (bf16 only on CPUs with it: the same "
        "scenario's numbers differ between such CPUs; never compared by `cosim regress`); null without an ensemble",
        _R,
        "context",
    ),
    Metric("report_alpha", "fraction", "miscoverage of the reported interval and box", _R, "context"),
    Metric("q_report", "1", "conformal quantile q(report_alpha) of the estimator's scores", _R, "context"),
    Metric(
        "completed",
        "bool",
        "the episode ran to its end, its first collision or an ego's end of the road (written only at the end)",
        _R,
        "context",
    ),
    Metric("error", "text", "why the run failed midway (null: it did not)", _R, "context"),
    Metric(
        "end_reason",
        "text",
        "why a completed episode ended: duration, collision, ego_left_network (null: not completed)",
        _R,
        "context",
    ),
    Metric(
        "left_network",
        "mapping",
        "{time_s, egos} when an ego reached the end of its route and left SUMO (the episode ends there)",
        _R,
        "context",
    ),
    Metric(
        "perception_errors",
        "mapping",
        "{provider_steps, estimator_steps, first}: steps at which perception raised (null: none)",
        _R,
        "context",
    ),
    # ------------------------------------------------- run: metrics that separate (issue 8; docs/lead_aware_box.md)
    Metric(
        "min_gap_after_start_m",
        "m",
        "smallest true gap from t = 1 s on (one lag: min_gap_m includes t = 0)",
        _R,
    ),
    Metric("contingency_steps_moving", "count", "contingency steps while the ego moves (> 0.1 m/s)", _R),
    Metric(
        "bound_share_at_target", "fraction", "share of planned steps whose bound 1 - 2 alpha_hat >= 0.8", _R
    ),
    Metric(
        "plan_claim_rate",
        "fraction",
        "open-loop check: share of solved plans that, replayed as planned against the lead's realised motion, keep "
        "the gap >= d_s + T_s v at every knot, T_s of the hard rows the bound is about (safe_tube: 0); compare with "
        "plan_claim_bound_mean",
        _R,
    ),
    Metric(
        "plan_claim_bound_mean",
        "fraction",
        "mean of Prop. 5's bound 1 - 2 alpha_hat over the steps of plan_claim_rate (safe_tube's rows cover a lead "
        "braking no harder than lead_brake_mps2 over the horizon; the paper's assume a lead at constant speed)",
        _R,
    ),
    Metric("plan_claim_steps", "count", "solved plans with the whole horizon (same lead) in the trace", _R),
    Metric(
        "backup_claim_rate",
        "fraction",
        "safe_tube: share of solved plans whose backup (a_0 for the control period, then backup_brake to a stop), "
        "replayed against the lead's realised motion, keeps the gap >= d_s throughout (null: no backup)",
        _R,
    ),
    Metric(
        "backup_claim_bound_mean",
        "fraction",
        "mean reported bound over the plans the backup check covers",
        _R,
    ),
    Metric(
        "backup_claim_steps",
        "count",
        "solved safe_tube plans whose backup stop (same lead) is in the trace",
        _R,
    ),
    Metric(
        "live_lane_stop_max_s",
        "s",
        "longest time the ego spent below 1 m/s while the lead drove above 5 m/s or no lead was in range (a stop "
        "in a live lane; target <= 5 s)",
        _R,
    ),
    Metric("jerk_max_abs", "m/s^3", "largest |change of applied acceleration| / step", _R),
    Metric("time_below_service_brake_s", "s", "time with applied acceleration below -3.5 m/s^2", _R),
    Metric(
        "steady_time_gap_s",
        "s",
        "median gap / ego speed in steady following (|dv| < 0.5 m/s, |a| < 0.3 m/s^2, v > 5 m/s, t >= 1 s)",
        _R,
    ),
    Metric(
        "box_coverage_lead_changing",
        "fraction",
        "box coverage on steps where the lead's speed changed by > 0.5 m/s over the last 1 s",
        _R,
    ),
    Metric("box_coverage_lead_changing_steps", "count", "the steps box_coverage_lead_changing counts", _R),
    Metric(
        "box_coverage_lead_steady", "fraction", "box coverage on the other steps with a lead in range", _R
    ),
    # ------------------------------------------------------------------------------------------- OOD monitor
    Metric(
        "ood_alarm_rate",
        "fraction",
        "share of ego-steps whose frame the OOD monitor flagged (`perception.ood`; null: no monitor scored them)",
        _R,
    ),
    Metric("ood_score_median", "x", "median OOD score (> 1 is an alarm; null without a monitor)", _R),
    Metric("takeover_steps", "count", "ego-steps under the OOD fallback (take-over requested)", _R),
    Metric("takeover_requests", "count", "separate take-over requests (onsets of the OOD fallback)", _R),
    Metric(
        "driver_steps",
        "count",
        "ego-steps driven by the driver after a take-over request stood for the take-over time (no plan)",
        _R,
    ),
    # ------------------------------------------------------------------------------------------- kinematic
    Metric("stop_distance_m", "m", "the controller's d_s", _K, "context"),
    Metric("initial_gap_m", "m", "true gap at t = 0", _K, "context"),
    Metric("min_gap_after_recovery_m", "m", "smallest true gap once the lead starts braking", _K),
    Metric("settled_gap_m", "m", "mean true gap over the settle window at the end", _K),
    Metric("settled_at_or_beyond_stop_distance", "bool", "the gap stayed >= d_s over the settle window", _K),
    Metric("settled_speed_error_mps", "m/s", "mean |v_ego - v_lead| over the settle window", _K),
    Metric("contingency_steps_after_recovery", "count", "contingency steps after the first solved one", _K),
    Metric("a_min_steps", "count", "steps commanding a_min", _K),
    Metric("bang_bang_switches", "count", "a_max <-> a_min in consecutive steps", _K),
    Metric("floor_active_steps", "count", "steps whose plan keeps qhat >= q(alpha_floor)", _K),
    Metric("two_solve_steps", "count", "steps that needed the second (floor fallback) solve", _K),
    Metric("status_counts", "mapping", "plan status -> steps", _K),
    Metric("mean_safety_lower_bound", "fraction", "mean reported bound 1 - 2 alpha_hat", _K),
    Metric("min_safety_lower_bound_after_recovery", "fraction", "smallest bound once the lead brakes", _K),
    Metric(
        "tube_coverage",
        "fraction",
        "share of steps with a tube (qhat >= 0) whose true gap lies in mu +- qhat sigma",
        _K,
    ),
    Metric("control_us_p99", "us", "99th percentile of the controller step time", _K, "timing"),
    Metric("control_us_p99_two_solves", "us", "99th percentile over the two-solve steps", _K, "timing"),
)

METRICS: dict[str, Metric] = {m.name: m for m in _ALL}
"""Every metrics.json key, by name."""
if len(METRICS) != len(_ALL):  # a name defined twice would silently keep the last definition
    raise RuntimeError("cosim.metrics: a metric name is defined twice")


def unknown_keys(metrics: dict[str, object], producer: Producer) -> list[str]:
    """Keys of a metrics dict that the vocabulary does not define for ``producer`` (for tests and checks)."""
    return sorted(k for k in metrics if k not in METRICS or producer not in METRICS[k].producers)


def markdown_table() -> str:
    """docs/metrics.md: one table of every key, grouped by kind."""
    out = [
        "# Metrics: one vocabulary for `cosim run` and `cosim kinematic`",
        "",
        "Generated from `cosim/metrics.py` by `python -m cosim.metrics > docs/metrics.md` (a test fails when this "
        "file is stale). Non-finite values are written as `null` (strict JSON, `perception.jsonio`).",
        "",
    ]
    for kind, title in (
        ("metric", "Outcomes"),
        ("timing", "Timings (machine-dependent)"),
        ("context", "Context"),
    ):
        out += [f"## {title}", "", "| key | unit | written by | meaning |", "| --- | --- | --- | --- |"]
        out += [
            f"| `{m.name}` | {m.unit} | {', '.join(m.producers)} | {m.description} |"
            for m in _ALL
            if m.kind == kind
        ]
        out.append("")
    return "\n".join(out)


if __name__ == "__main__":
    print(markdown_table(), end="")
