"""Run outputs: trace.csv / trace.parquet, metrics.json, status.json, fig8.png (the paper's Fig. 8 panels), the MP4.

Everything is computed from the loop's `StepRecord`s. The trace streams to disk while the run goes (`TraceWriter`:
buffered, flushed at least once per simulated second), so a run killed with `kill -9` leaves a valid partial
trace.csv; trace.parquet (pyarrow, with the settings needed to read it in its schema metadata) is written when the
trace is closed, because a Parquet file is readable only once its footer is. metrics.json and the final status.json
are written atomically (temporary file + rename) at the very end, so nothing claims `completed: true` before then.
Trace floats are written with repr() so that every column except the timing ones (names ending in _ms or _us) is
bit-identical for the same seed.

Conventions:
- The reported interval and box use miscoverage alpha = 0.1 (`cosim.loop.REPORT_ALPHA`): interval
  ``mu -+ q(0.1) sigma`` (guarantee >= 0.9), box ``xbar -+ q(0.1) r`` (Prop. 2 guarantee >= 0.8).
- `interval_coverage` / `box_coverage` count only steps with a lead within the provider's range and no fault.
- `fault_steps`: steps whose perception was not trusted (the `fault` column: the estimator raised, returned a
  non-finite or negative variance, or the camera frame was frozen or blank); the loop braked at a_min there
  (status `fault`, a contingency step).
- `speed_tracking_rmse` is the RMS of (ego speed - v_set) over all steps (following a slower lead counts as error).
- `rms_jerk` is the RMS of the change of applied acceleration per SUMO step, divided by step_s (m/s^3).
- `min_gap_after_start_m`: the smallest true gap from `START_S` (the first lag, 1 s) on; `min_gap_m` includes t = 0.
- `contingency_steps_moving`: contingency steps while the ego moves (> `MOVING_MPS`); standing still behind a
  stopped lead is not counted there.
- `bound_share_at_target`: share of planned steps whose bound 1 - 2 alpha_hat is >= 1 - 2 `REPORT_ALPHA` (0.8).
- `plan_claim_rate`: the open-loop check of the claim. For each solved step with the whole horizon ahead in the
  trace (same lead), the ego is moved as planned (eq. (2), accelerations held plan_dt_s) against the lead's
  *realised* motion (each planned acceleration held its step, `plan.steps_s` or plan_dt_s); the claim holds when
  the gap stays >= d_s + T_s v at every knot i = 0..N, with the T_s of the hard rows the bound is about
  (`Plan.claim_time_gap_s`: 0 for safe_tube, whose time gap is soft). Compare it with
  `plan_claim_bound_mean`, the mean of Prop. 5's bound 1 - 2 alpha_hat over the same steps. safe_tube's
  headway rows keep d_s behind a lead braking as hard as its `lead_brake_mps2` over the horizon, so its claim
  holds whenever the box holds at qhat and the lead brakes no harder; the paper's controllers assume the lead
  keeps its speed (eq. (2)), so a lead that brakes within the horizon can break their claim without any
  miscoverage.
- `backup_claim_rate`: the check of what safe_tube's bound covers whatever the lead does (braking no harder than
  `lead_brake_mps2`): from each solved step with the whole stop in the trace (same lead), the ego applies a_0
  for the control period, then brakes at `Plan.backup_brake_mps2` to a stop, against the lead's realised
  motion; it holds when the gap stays >= d_s at every SUMO step. `backup_claim_bound_mean`: the mean bound over
  those steps; both null for controllers without a backup.
- `live_lane_stop_max_s`: the longest stretch, s, with the ego below `LIVE_STOP_MPS` (1 m/s) while the lead
  drives above `LIVE_LEAD_MPS` (5 m/s) or no lead is in range (issue 8: no stop in a live lane; target <= 5 s).
- `jerk_max_abs` (m/s^3), `time_below_service_brake_s` (applied acceleration below -3.5 m/s^2, s),
  `steady_time_gap_s`: median gap / ego speed over steady following (lead in range, |dv| < 0.5 m/s,
  |a| < 0.3 m/s^2, ego above 5 m/s, after `START_S`).
- `box_coverage_lead_changing` / `_steady`: box coverage on the steps where the lead's speed changed by more than
  `LEAD_CHANGE_MPS` over the last `START_S` (the lag window) / did not.
- `ood_alarm_rate` is the share of scored steps (ego-steps whose frame the perception's OOD monitor scored) with
  an alarm; null when the perception has no monitor. `takeover_steps` counts ego-steps under the OOD fallback
  (take-over requested), `takeover_requests` the separate requests (onsets), `driver_steps` the ego-steps the
  driver drove once a request had stood for the take-over time (`cosim.loop.OODFallback.driver_takeover_s`).
- `min_ttc_s` is the smallest time-to-collision d / (v_ego - v_lead) over closing steps (null when never closing);
  SUMO's SSM device values, where the session has them, sit beside it as `ssm_min_ttc_s`, `ssm_max_drac_mps2`.
"""

from __future__ import annotations

import csv
import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from cosim.figures import five_panel_figure
from cosim.loop import StepRecord
from perception.jsonio import dumps, to_json_value, write_json

METRIC_KEYS = (
    "collision",
    "min_gap_m",
    "min_ttc_s",
    "steps",
    "sim_time_s",
    "wall_s",
    "realtime_factor",
    "interval_coverage",
    "box_coverage",
    "min_safety_lower_bound",
    "contingency_steps",
    "rms_jerk",
    "speed_tracking_rmse",
    "perception_ms_median",
    "control_us_median",
    "render_ms_median",
    "min_gap_after_start_m",
    "contingency_steps_moving",
    "bound_share_at_target",
    "plan_claim_rate",
    "plan_claim_bound_mean",
    "plan_claim_steps",
    "backup_claim_rate",
    "backup_claim_bound_mean",
    "backup_claim_steps",
    "live_lane_stop_max_s",
    "jerk_max_abs",
    "time_below_service_brake_s",
    "steady_time_gap_s",
    "box_coverage_lead_changing",
    "box_coverage_lead_steady",
    "ood_alarm_rate",
)
"""Keys that metrics.json always holds (pooled over egos; `egos` holds the same per ego)."""

PLAN_COLUMNS = 3
"""Planned accelerations written per row (the paper's horizon N = 3; longer plans are cut, shorter padded empty)."""

TRACE_COLUMNS = (
    "time_s",
    "step",
    "ego_id",
    "lead_id",
    "headway_true_m",
    "rel_speed_true_mps",
    "ego_speed_mps",
    "lead_speed_mps",
    "lead_in_range",
    "mu_m",
    "sigma_m",
    "interval_lo_m",
    "interval_hi_m",
    "box_d_m",
    "box_dv_mps",
    "box_v_mps",
    "box_half_d_m",
    "box_half_dv_mps",
    "box_half_v_mps",
    *(f"plan_a{i}_mps2" for i in range(PLAN_COLUMNS)),
    "command_mps2",
    "applied_mps2",
    "qhat",
    "alpha_hat",
    "safety_lower_bound",
    "status",
    "min_ttc_s",
    "collided",
    "ood",
    "ood_score",
    "takeover_request",
    "driver",
    "fault",
    "render_ms",
    "perception_ms",
    "control_us",
    "sumo_ms",
    "step_ms",
    "plausibility",
    "box_margin_dv_mps",
    "stop_distance_m",
    "time_gap_s",
    "plan_dt_s",
    "plan_tube_clearance_m",
)

START_S = 1.0
"""Start of the metrics that skip the start-up (s): one lag of frames (the paper's lag)."""
MOVING_MPS = 0.1
"""An ego faster than this is moving (m/s)."""
SERVICE_BRAKE_MPS2 = -3.5
"""Service braking limit in the spirit of ISO 15622 (m/s^2)."""
LIVE_STOP_MPS = 1.0
"""Below this ego speed, m/s, with the lead driving on (or none in range), the ego stands in a live lane."""
LIVE_LEAD_MPS = 5.0
"""A lead above this speed, m/s, is driving: an ego standing behind it blocks a live lane."""
LEAD_CHANGE_MPS = 0.5
"""A lead whose speed changed by more than this over the lag window is 'changing' (m/s)."""
TARGET_ALPHA = 0.1
"""`bound_share_at_target` counts bounds >= 1 - 2 TARGET_ALPHA."""

NON_CONTINGENCY_STATUSES = frozenset({"solved", "external", "standstill", "driver"})
"""Every other status is a contingency step: the MPC found no safe tube (qhat < 0) or no solution, and braked at
a_min (`control.PlanStatus`). ``standstill`` (safe_tube: holding at rest without a safe tube, e.g. behind a stopped
lead) is not a contingency; `standstill_steps` counts it. ``driver``: the driver drove after a take-over request
(`cosim.loop.OODFallback`); `driver_steps` counts it."""


_INT_COLUMNS = frozenset({"step"})
_BOOL_COLUMNS = frozenset({"lead_in_range", "collided", "ood", "takeover_request", "driver"})
_STR_COLUMNS = frozenset({"ego_id", "lead_id", "status", "fault", "plausibility"})
TRACE_UNITS = {
    c: u
    for c in TRACE_COLUMNS
    for suffix, u in (
        ("_s", "s"),
        ("_m", "m"),
        ("_mps", "m/s"),
        ("_mps2", "m/s^2"),
        ("_ms", "ms"),
        ("_us", "us"),
    )
    if c.endswith(suffix)
}
"""Unit of each trace column whose name carries one (written into the Parquet schema's field metadata)."""


def _num(x: Any) -> float | None:
    """Float, or None for None/NaN (a missing value: empty in the CSV, null in Parquet)."""
    if x is None:
        return None
    x = float(x)
    return None if math.isnan(x) else x


def _f(x: Any) -> str:
    """Float as repr (round-trips bit-exactly); None/NaN as empty."""
    v = _num(x)
    return "" if v is None else repr(v)


def _values(r: StepRecord) -> tuple[Any, ...]:
    """One trace row as typed values in `TRACE_COLUMNS` order (float | None, int, bool, str | None)."""
    t, est, plan = r.truth, r.estimate, r.plan
    accel: Sequence[float] = [] if plan is None else [float(a) for a in plan.accel]
    plan_cols = [_num(accel[i]) if i < len(accel) else None for i in range(PLAN_COLUMNS)]
    lead_id = getattr(t, "lead_id", None)
    return (
        _num(r.time_s),
        int(r.step),
        r.ego_id,
        None if lead_id is None else str(lead_id),
        _num(t.headway_m),
        _num(t.relative_speed_mps),
        _num(t.ego_speed_mps),
        _num(t.lead_speed_mps),
        bool(r.lead_in_range),
        _num(est.mu_m),
        _num(est.sigma_m),
        _num(r.interval[0]),
        _num(r.interval[1]),
        *(_num(x) for x in est.xbar),
        *(_num(x) for x in r.box_half),
        *plan_cols,
        _num(r.command_mps2),
        _num(r.applied_mps2),
        None if plan is None else _num(plan.qhat),
        None if plan is None else _num(plan.alpha_hat),
        None if plan is None else _num(plan.safety_lower_bound),
        r.status,
        _num(r.min_ttc_s),
        bool(r.collided),
        bool(r.ood_alarm),
        _num(r.ood_score),
        bool(r.takeover_request),
        bool(getattr(r, "driver", False)),
        # no fault: missing (empty in the CSV, null in Parquet), as every other missing value
        r.fault or None,
        _num(r.timings.render_ms),
        _num(r.timings.perception_ms),
        _num(r.timings.control_us),
        _num(r.timings.sumo_ms),
        _num(r.timings.step_ms),
        str(getattr(est, "plausibility", "ok")),
        _num(float(getattr(est, "margin", np.zeros(3))[1])),
        _num(r.stop_distance_m),
        _num(r.time_gap_s),
        None if plan is None else _num(getattr(plan, "dt_s", None)),
        _num(plan_tube_clearance(r)),
    )


def _cell_float(v: float | None) -> str:
    return "" if v is None else repr(v)


def _cell_bool(v: bool) -> str:
    return "1" if v else "0"


def _cell_str(v: Any) -> str:
    return "" if v is None else str(v)


_CELL = tuple(
    str
    if c in _INT_COLUMNS
    else _cell_bool
    if c in _BOOL_COLUMNS
    else _cell_str
    if c in _STR_COLUMNS
    else _cell_float
    for c in TRACE_COLUMNS
)
"""One formatter per column (no per-cell type dispatch: this runs in the loop for every row)."""


def _row(r: StepRecord) -> list[str]:
    return [f(v) for f, v in zip(_CELL, _values(r))]


def write_trace(path: Path, records: Iterable[StepRecord]) -> None:
    """trace.csv: one row per ego per step (`TRACE_COLUMNS`)."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(TRACE_COLUMNS)
        w.writerows(_row(r) for r in records)


def _parquet_table(rows: Sequence[tuple[Any, ...]], metadata: Mapping[str, Any] | None) -> Any:
    import pyarrow as pa

    fields, arrays = [], []
    for j, name in enumerate(TRACE_COLUMNS):
        col = [row[j] for row in rows]
        if name in _INT_COLUMNS:
            typ = pa.int64()
        elif name in _BOOL_COLUMNS:
            typ = pa.bool_()
        elif name in _STR_COLUMNS:
            typ = pa.string()
        else:
            typ = pa.float64()
        unit = TRACE_UNITS.get(name)
        fields.append(pa.field(name, typ, metadata={"unit": unit} if unit else None))
        arrays.append(pa.array(col, type=typ))
    meta = {"cosim.columns": dumps(list(TRACE_COLUMNS), indent=None)}
    for k, v in (metadata or {}).items():
        meta[f"cosim.{k}"] = dumps(v, indent=None)
    meta["cosim.settings"] = dumps(dict(metadata or {}), indent=None)
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields, metadata=meta))


def write_parquet(
    path: Path, records: Iterable[StepRecord], metadata: Mapping[str, Any] | None = None
) -> None:
    """trace.parquet: the trace.csv columns, typed (missing values null), with `metadata` in the schema."""
    _write_parquet_rows(path, [_values(r) for r in records], metadata)


def _write_parquet_rows(
    path: Path, rows: Sequence[tuple[Any, ...]], metadata: Mapping[str, Any] | None
) -> None:
    import pyarrow.parquet as pq

    tmp = path.with_name(path.name + ".tmp")
    pq.write_table(_parquet_table(rows, metadata), tmp, compression="zstd")
    os.replace(tmp, path)


def read_trace_metadata(path: Path) -> dict[str, Any]:
    """The settings written into a trace.parquet's schema (`TraceWriter` metadata), decoded from JSON."""
    import pyarrow.parquet as pq

    meta = pq.read_schema(path).metadata or {}
    raw = meta.get(b"cosim.settings")
    return {} if raw is None else dict(json.loads(raw))


class TraceWriter:
    """Streams the trace while the run goes: trace.csv appended row by row and flushed at least every
    `flush_every_s` of simulated time (buffered in between, so the loop does not slow down); trace.parquet written
    from the same rows at `close` (with `metadata`, e.g. d_s, time gap, horizon, step, in its schema).

    A process killed at any point leaves trace.csv with every row up to the last flush (a valid CSV: rows are
    written whole). Use as a context manager or call `close`."""

    def __init__(
        self,
        out_dir: Path,
        *,
        metadata: Mapping[str, Any] | None = None,
        flush_every_s: float = 1.0,
        parquet: bool = True,
    ) -> None:
        if not flush_every_s > 0:
            raise ValueError(f"flush_every_s must be > 0 (got {flush_every_s})")
        self.csv_path = Path(out_dir) / "trace.csv"
        self.parquet_path = Path(out_dir) / "trace.parquet"
        self.metadata = dict(metadata or {})
        self.flush_every_s = float(flush_every_s)
        self.parquet = parquet
        self._fh = open(self.csv_path, "w", newline="", buffering=1 << 16)
        self._csv = csv.writer(self._fh)
        self._csv.writerow(TRACE_COLUMNS)
        self._fh.flush()
        # the records themselves are kept (references, no copy): trace.parquet is built from them at `close`,
        # outside the loop
        self._records: list[StepRecord] = []
        self._last_flush_s = -math.inf
        self.closed = False

    @property
    def rows(self) -> int:
        return len(self._records)

    def add(self, records: Sequence[StepRecord]) -> None:
        """Append one step's records; flushes when a simulated second has passed since the last flush."""
        self._records.extend(records)
        self._csv.writerows([_row(r) for r in records])
        if records:
            t = float(records[-1].time_s)
            if t - self._last_flush_s >= self.flush_every_s - 1e-9:
                self._fh.flush()
                self._last_flush_s = t

    def close(self, metadata: Mapping[str, Any] | None = None) -> None:
        """Flush and close trace.csv, then write trace.parquet (`metadata` updates the constructor's)."""
        if self.closed:
            return
        self.closed = True
        self._fh.close()
        if metadata:
            self.metadata.update(metadata)
        if self.parquet:
            _write_parquet_rows(self.parquet_path, [_values(r) for r in self._records], self.metadata)

    def __enter__(self) -> TraceWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _json_safe(x: Any) -> Any:
    """NaN/inf -> None, numpy scalars -> Python, recursively (metrics.json must be strict JSON)."""
    return to_json_value(x)


def _median(xs: Sequence[float]) -> float | None:
    return float(np.median(xs)) if len(xs) else None


def _in_box(r: StepRecord, tol: float = 1e-9) -> bool:
    t = r.truth
    x = (float(t.headway_m), float(t.relative_speed_mps), float(t.ego_speed_mps))
    return all(abs(x[j] - float(r.estimate.xbar[j])) <= float(r.box_half[j]) + tol for j in range(3))


def plan_tube_clearance(r: StepRecord) -> float | None:
    """min over the planned tube's knots of (lower headway edge at qhat - d_s - T_s v): >= 0 when the tube, as
    planned, keeps the constraint (None without a solved plan or d_s)."""
    plan = r.plan
    if plan is None or str(getattr(plan.status, "value", plan.status)) != "solved":
        return None
    if not math.isfinite(r.stop_distance_m) or getattr(plan, "xbar0", None) is None:
        return None
    try:
        xs, rs = plan.tube()
    except (ValueError, AttributeError):
        return None
    t_s = _claim_time_gap(r)
    lo = xs[:, 0] - float(plan.qhat) * rs[:, 0] - r.stop_distance_m - t_s * xs[:, 2]
    return float(np.min(lo))


def _claim_time_gap(r: StepRecord) -> float:
    """T_s of the hard headway rows the plan's bound is about: the plan's own (safe_tube: 0, its time gap is a
    soft policy), else the controller's time gap."""
    t_s = getattr(r.plan, "claim_time_gap_s", None)
    if t_s is None:
        t_s = r.time_gap_s
    return float(t_s) if math.isfinite(t_s) else 0.0


def _claim_steps(
    rs: Sequence[StepRecord], step_s: float, integration: str = "euler"
) -> tuple[NDArray[np.float64], NDArray[np.float64], list[int]]:
    """What both open-loop checks replay against: the ego's speeds v, its realised travel x since the first record
    (by SUMO's position update, `SumoSession.integration`: Euler x += v_next dt, ballistic x += (v + v_next) dt / 2),
    and the records whose plan solved with d_s and the headway known."""
    v = np.array([float(r.truth.ego_speed_mps) for r in rs])
    if integration == "euler":
        steps = v[1:] * step_s
    elif integration == "ballistic":
        steps = 0.5 * (v[:-1] + v[1:]) * step_s
    else:
        raise ValueError(f"integration must be 'ballistic' or 'euler', got {integration!r}")
    x = np.concatenate([[0.0], np.cumsum(steps)])
    ks = [
        k
        for k, r in enumerate(rs)
        if r.plan is not None
        and str(getattr(r.plan.status, "value", r.plan.status)) == "solved"
        and math.isfinite(r.stop_distance_m)
        and _finite(r.truth.headway_m)
    ]
    return v, x, ks


def _same_lead(r: StepRecord, future: Sequence[StepRecord]) -> bool:
    """The lead of `r` is still the one ahead, at a known headway, in every record of `future` (a claim is about
    that lead: another one, or none, ends it)."""
    lead = getattr(r.truth, "lead_id", None)
    return all(getattr(f.truth, "lead_id", None) == lead and _finite(f.truth.headway_m) for f in future)


def _open_loop_claims(
    rs: Sequence[StepRecord], step_s: float, integration: str = "euler"
) -> tuple[list[bool], list[float]]:
    """The open-loop check of one ego's records (see the module docstring): (held per checked step, bounds)."""
    held: list[bool] = []
    bounds: list[float] = []
    n = len(rs)
    v, x, ks = _claim_steps(rs, step_s, integration)
    for k in ks:
        r = rs[k]
        plan = r.plan
        accel = [float(a) for a in plan.accel]
        steps = getattr(plan, "steps_s", None)  # safe_tube: a short first step (the control period)
        durations = [float(getattr(plan, "dt_s", 1.0))] * len(accel) if steps is None else list(steps)
        # knot i of the plan lies offs[i] records ahead (durations are whole multiples of the SUMO step)
        offs = [0]
        for d in durations:
            offs.append(offs[-1] + round(d / step_s))
        if k + offs[-1] >= n or len(durations) != len(accel) or any(b <= a for a, b in zip(offs, offs[1:])):
            continue
        knots = [rs[k + o] for o in offs]
        if not _same_lead(r, knots):
            continue
        t_s = _claim_time_gap(r)
        ok, vp, xp = True, v[k], 0.0
        for i, fut in enumerate(knots):
            gap = float(fut.truth.headway_m) + (x[k + offs[i]] - x[k]) - xp
            ok = ok and gap >= r.stop_distance_m + t_s * vp - 1e-6
            if i < len(accel):
                dt = durations[i]
                xp += vp * dt + 0.5 * accel[i] * dt * dt
                vp += accel[i] * dt
        held.append(ok)
        bounds.append(float(plan.safety_lower_bound))  # Prop. 5's bound, 1 - 2 alpha_hat
    return held, bounds


def _backup_claims(
    rs: Sequence[StepRecord], step_s: float, integration: str = "euler"
) -> tuple[list[bool], list[float]]:
    """The open-loop check of safe_tube's backup (see the module docstring): (held per checked step, bounds)."""
    held: list[bool] = []
    bounds: list[float] = []
    n = len(rs)
    v, x, ks = _claim_steps(rs, step_s, integration)
    for k in ks:
        r = rs[k]
        plan = r.plan
        beta = getattr(plan, "backup_brake_mps2", None)
        if beta is None:
            continue
        steps = getattr(plan, "steps_s", None)
        tc = float(steps[0]) if steps else float(getattr(plan, "dt_s", step_s))
        a0, b = float(plan.accel[0]), float(beta)
        v0 = float(v[k])
        # the ego's planned backup: a_0 for tc (it cannot reverse), then b to a stop
        t_c = min(tc, v0 / -a0) if a0 < 0.0 else tc
        p_c = v0 * t_c + 0.5 * a0 * t_c * t_c
        v1 = max(0.0, v0 + a0 * tc)
        j_end = round(tc / step_s) + math.ceil(v1 / -b / step_s) + 1
        if k + j_end >= n:
            continue
        fut = rs[k : k + j_end + 1]
        if not _same_lead(r, fut):
            continue
        ok = True
        for j in range(j_end + 1):
            t = j * step_s
            if t <= tc:
                tt = min(t, t_c)
                p = v0 * tt + 0.5 * a0 * tt * tt
            else:
                tau = min(t - tc, v1 / -b)
                p = p_c + v1 * tau + 0.5 * b * tau * tau
            if float(fut[j].truth.headway_m) + (x[k + j] - x[k]) - p < r.stop_distance_m - 1e-6:
                ok = False
                break
        held.append(ok)
        bounds.append(float(plan.safety_lower_bound))
    return held, bounds


def _live_lane_stop_max_s(rs: Sequence[StepRecord], step_s: float) -> float:
    """Longest stretch of one ego's records below LIVE_STOP_MPS while the lead is out of range or drives above
    LIVE_LEAD_MPS, s."""
    best = run = 0
    for r in rs:
        t = r.truth
        lead_v = getattr(t, "lead_speed_mps", None)
        live = not r.lead_in_range or (
            lead_v is not None and _finite(lead_v) and float(lead_v) > LIVE_LEAD_MPS
        )
        run = run + 1 if live and float(t.ego_speed_mps) < LIVE_STOP_MPS else 0
        best = max(best, run)
    return best * step_s


def _lead_changing(rs: Sequence[StepRecord], step_s: float) -> list[bool | None]:
    """Per record: the lead's speed changed by more than LEAD_CHANGE_MPS over the last START_S (None: unknown)."""
    lag = max(1, round(START_S / step_s))
    out: list[bool | None] = []
    for k, r in enumerate(rs):
        if k < lag or not r.lead_in_range:
            out.append(None)
            continue
        a, b = rs[k - lag].truth, r.truth
        if getattr(a, "lead_id", None) != getattr(b, "lead_id", None):
            out.append(None)
            continue
        va, vb = float(a.lead_speed_mps), float(b.lead_speed_mps)
        out.append(abs(vb - va) > LEAD_CHANGE_MPS if math.isfinite(va) and math.isfinite(vb) else None)
    return out


def _separating_metrics(
    records: Sequence[StepRecord], by_ego: Mapping[str, list[StepRecord]], step_s: float, integration: str
) -> dict[str, Any]:
    """The metrics of issue 8, item 7 (see the module docstring)."""
    late = [r for r in records if r.time_s >= START_S - 1e-9 and _finite(r.truth.headway_m)]
    bounds = [float(r.plan.safety_lower_bound) for r in records if r.plan is not None]
    held: list[bool] = []
    claim_bounds: list[float] = []
    jerks: list[float] = []
    changing: list[bool] = []
    steady: list[bool] = []
    live_stop = 0.0
    backup_held: list[bool] = []
    backup_bounds: list[float] = []
    for rs in by_ego.values():
        live_stop = max(live_stop, _live_lane_stop_max_s(rs, step_s))
        h, b = _open_loop_claims(rs, step_s, integration)
        held += h
        claim_bounds += b
        h, b = _backup_claims(rs, step_s, integration)
        backup_held += h
        backup_bounds += b
        a = np.array([r.applied_mps2 for r in rs])
        jerks += (np.diff(a) / step_s).tolist()
        for r, ch in zip(rs, _lead_changing(rs, step_s)):
            if ch is None:
                continue
            (changing if ch else steady).append(_in_box(r))
    gaps = [
        float(r.truth.headway_m) / float(r.truth.ego_speed_mps)
        for r in records
        if r.time_s >= START_S - 1e-9
        and r.lead_in_range
        and _finite(r.truth.relative_speed_mps)
        and abs(float(r.truth.relative_speed_mps)) < 0.5
        and abs(r.applied_mps2) < 0.3
        and float(r.truth.ego_speed_mps) > 5.0
    ]
    target = 1.0 - 2.0 * TARGET_ALPHA
    return {
        "min_gap_after_start_m": min((float(r.truth.headway_m) for r in late), default=None),
        "contingency_steps_moving": sum(
            r.status not in NON_CONTINGENCY_STATUSES and float(r.truth.ego_speed_mps) > MOVING_MPS
            for r in records
        ),
        "bound_share_at_target": float(np.mean([b >= target - 1e-12 for b in bounds])) if bounds else None,
        "plan_claim_rate": float(np.mean(held)) if held else None,
        "plan_claim_bound_mean": float(np.mean(claim_bounds)) if claim_bounds else None,
        "plan_claim_steps": len(held),
        "backup_claim_rate": float(np.mean(backup_held)) if backup_held else None,
        "backup_claim_bound_mean": float(np.mean(backup_bounds)) if backup_bounds else None,
        "backup_claim_steps": len(backup_held),
        "live_lane_stop_max_s": live_stop,
        "jerk_max_abs": float(np.max(np.abs(jerks))) if jerks else None,
        "time_below_service_brake_s": step_s * sum(r.applied_mps2 < SERVICE_BRAKE_MPS2 for r in records),
        "steady_time_gap_s": float(np.median(gaps)) if gaps else None,
        "box_coverage_lead_changing": float(np.mean(changing)) if changing else None,
        "box_coverage_lead_changing_steps": len(changing),
        "box_coverage_lead_steady": float(np.mean(steady)) if steady else None,
    }


def episode_metrics(
    records: Sequence[StepRecord],
    *,
    step_s: float,
    v_set_mps: float | None,
    wall_s: float,
    collision: bool,
    integration: str = "euler",
) -> dict[str, Any]:
    """The metrics of one ego's (or all egos' pooled) records; see the module docstring for definitions.
    `integration`: SUMO's position update in the run (`cosim.session.SumoSession.integration`), by which the
    open-loop claim checks reconstruct the ego's travel."""
    steps = len({r.step for r in records})
    gaps = [float(r.truth.headway_m) for r in records if _finite(r.truth.headway_m)]
    # a faulted step (estimator error, invalid estimate, frozen / blank frame) has no interval to cover with
    in_range = [r for r in records if r.lead_in_range and not r.fault]
    covered = [r.interval[0] <= float(r.truth.headway_m) <= r.interval[1] for r in in_range]
    boxed = [_in_box(r) for r in in_range]
    bounds = [float(r.plan.safety_lower_bound) for r in records if r.plan is not None]
    ttc = min((r.min_ttc_s for r in records), default=math.inf)
    jerks: list[float] = []
    by_ego: dict[str, list[StepRecord]] = {}
    for r in records:
        by_ego.setdefault(r.ego_id, []).append(r)
    for rs in by_ego.values():
        a = np.array([r.applied_mps2 for r in rs])
        jerks.extend((np.diff(a) / step_s).tolist())
    speed_err = [float(r.truth.ego_speed_mps) - v_set_mps for r in records] if v_set_mps is not None else []
    sim_time_s = steps * step_s
    render = [r.timings.render_ms for r in records if r.timings.render_ms > 0]
    # perception runs once per step for all egos (batched): the batch time counts once per step, and the
    # per-ego figure is that time shared over the egos perceived in the step
    per_step = {r.step: r.timings.perception_ms for r in records}
    egos_per_step: dict[int, int] = {}
    for r in records:
        egos_per_step[r.step] = egos_per_step.get(r.step, 0) + 1
    # OOD: only steps whose frame was scored count (no monitor: the rate is null, never a silent 0)
    scored = [r for r in records if _finite(r.ood_score)]
    # free road: the steps with no lead within range (StepRecord.free_road is None on the others)
    free = [r for r in records if r.free_road is not None]
    takeover = {e: [r.takeover_request for r in rs] for e, rs in by_ego.items()}
    return {
        "collision": bool(collision),
        "min_gap_m": min(gaps) if gaps else None,
        "final_gap_m": gaps[-1] if gaps else None,
        "min_ttc_s": ttc,
        "steps": steps,
        "sim_time_s": sim_time_s,
        "wall_s": wall_s,
        "realtime_factor": sim_time_s / wall_s if wall_s > 0 else None,
        "interval_coverage": float(np.mean(covered)) if covered else None,
        "box_coverage": float(np.mean(boxed)) if boxed else None,
        "coverage_steps": len(in_range),
        "free_road_read": float(np.mean([bool(r.free_road) for r in free])) if free else None,
        "free_road_steps": len(free),
        "free_road_min_estimate_m": min(float(r.estimate.mu_m) for r in free) if free else None,
        "min_safety_lower_bound": min(bounds) if bounds else None,
        "contingency_steps": sum(r.status not in NON_CONTINGENCY_STATUSES for r in records),
        "standstill_steps": sum(r.status == "standstill" for r in records),
        "fault_steps": sum(bool(r.fault) for r in records),
        "rms_jerk": float(np.sqrt(np.mean(np.square(jerks)))) if jerks else None,
        "speed_tracking_rmse": float(np.sqrt(np.mean(np.square(speed_err)))) if speed_err else None,
        "perception_ms_median": _median([ms / egos_per_step[k] for k, ms in per_step.items()]),
        "perception_batch_ms_median": _median(list(per_step.values())),
        "control_us_median": _median([r.timings.control_us for r in records if r.plan is not None]),
        "render_ms_median": _median(render),
        **_separating_metrics(records, by_ego, step_s, integration),
        "ood_alarm_rate": float(np.mean([r.ood_alarm for r in scored])) if scored else None,
        "ood_score_median": _median([float(r.ood_score) for r in scored]),
        "takeover_steps": sum(r.takeover_request for r in records),
        "driver_steps": sum(bool(getattr(r, "driver", False)) for r in records),
        "takeover_requests": sum(
            int(on and (j == 0 or not seq[j - 1])) for seq in takeover.values() for j, on in enumerate(seq)
        ),
    }


def _finite(x: Any) -> bool:
    return x is not None and math.isfinite(float(x))


def run_metrics(
    records: Sequence[StepRecord],
    *,
    step_s: float,
    v_set_mps: float | None,
    wall_s: float,
    collision: Mapping[str, Any] | None,
    extra: Mapping[str, Any] | None = None,
    per_ego_extra: Mapping[str, Mapping[str, Any]] | None = None,
    integration: str = "euler",
) -> dict[str, Any]:
    """Pooled metrics over egos plus an `egos` breakdown; JSON-safe (no NaN/inf: null). `integration`: SUMO's
    position update in the run (`episode_metrics`)."""
    collided = set(collision["egos"]) if collision else set()
    out = episode_metrics(
        records,
        step_s=step_s,
        v_set_mps=v_set_mps,
        wall_s=wall_s,
        collision=bool(collided),
        integration=integration,
    )
    out["collision_info"] = dict(collision) if collision else None
    egos: dict[str, Any] = {}
    for ego in dict.fromkeys(r.ego_id for r in records):
        rs = [r for r in records if r.ego_id == ego]
        m = episode_metrics(
            rs,
            step_s=step_s,
            v_set_mps=v_set_mps,
            wall_s=wall_s,
            collision=ego in collided,
            integration=integration,
        )
        m.update((per_ego_extra or {}).get(ego, {}))
        egos[ego] = m
    out["egos"] = egos
    out.update(extra or {})
    return _json_safe(out)


def write_metrics(path: Path, metrics: Mapping[str, Any]) -> None:
    write_json(path, metrics)


def _series(records: Sequence[StepRecord], fn: Any) -> NDArray[np.float64]:
    return np.array([np.nan if (v := fn(r)) is None else float(v) for r in records], dtype=np.float64)


def write_figure(
    path: Path, records: Sequence[StepRecord], *, title: str = "", d_s_m: float | None = None
) -> None:
    """Five panels like the paper's Fig. 8 for one ego: (a) headway estimate, conformal band, truth; (b) qhat;
    (c) ego and lead speed; (d) acceleration; (e) probabilistic safety lower bound 1 - 2 alpha_hat."""

    def plan_value(fn: Any) -> NDArray[np.float64]:
        return _series(records, lambda r: None if r.plan is None else fn(r.plan))

    five_panel_figure(
        path,
        _series(records, lambda r: r.time_s),
        mu=_series(records, lambda r: r.estimate.mu_m),
        lo=_series(records, lambda r: r.interval[0]),
        hi=_series(records, lambda r: r.interval[1]),
        truth=_series(records, lambda r: r.truth.headway_m),
        qhat=plan_value(lambda p: p.qhat),
        speeds={
            "ego": _series(records, lambda r: r.truth.ego_speed_mps),
            "lead": _series(records, lambda r: r.truth.lead_speed_mps),
        },
        accels={
            "applied": _series(records, lambda r: r.applied_mps2),
            "command": _series(records, lambda r: r.command_mps2),
        },
        bound=plan_value(lambda p: p.safety_lower_bound),
        d_s_m=d_s_m,
        band_label="conformal interval (90 %)",
        title=title,
    )


class VideoWriter:
    """MP4 (mp4v) of the stereo view, upscaled, with the estimate, its conformal interval and the truth drawn on it.

    With the rendering `camera` (a `cosim.render.CameraSpec`) the interval is also drawn on the road in both
    images: a band between the ground rows of its ends (pinhole, zero pitch: row = cy + f h / Z), the estimate as
    a line. Frames are written as they come, so a long run does not hold its images in memory."""

    def __init__(
        self, path: Path, *, fps: float, scale: int = 4, range_m: float = 80.0, camera: Any | None = None
    ) -> None:
        self.path = Path(path)
        self.fps = fps
        self.scale = scale
        self.range_m = range_m
        self.camera = camera
        self._writer: Any = None
        self.frames = 0

    def _draw_on_road(self, img: NDArray[Any], record: StepRecord, x_off_px: int, side: float) -> None:
        """Interval band and estimate line on the ego's lane of one upscaled image (side: +1 left camera)."""
        import cv2

        cam: Any = self.camera
        s = self.scale
        f, cx, cy = cam.fx_px * s, (cam.cx_px + 0.5) * s, (cam.cy_px + 0.5) * s
        h_cam, lateral = cam.mount_height_m, side * 0.5 * cam.baseline_m  # lane centre seen from this camera
        near = cam.near_m + 0.5

        def quad(d_near: float, d_far: float) -> NDArray[np.int32]:
            pts = []
            for d, sgn in ((d_near, -1), (d_far, -1), (d_far, 1), (d_near, 1)):
                z = max(d - cam.mount_forward_m, near)
                pts.append((x_off_px + cx + f * (lateral + sgn * 1.6) / z, cy + f * h_cam / z))
            return np.round(np.array(pts)).astype(np.int32)

        lo, hi = record.interval
        if not (math.isfinite(lo) and math.isfinite(hi)) or hi <= 0:
            return
        overlay = img.copy()
        cv2.fillPoly(overlay, [quad(max(lo, 0.0), hi)], (220, 150, 40))
        cv2.addWeighted(overlay, 0.45, img, 0.55, 0.0, dst=img)
        q = quad(record.estimate.mu_m, record.estimate.mu_m)
        cv2.line(img, tuple(q[0]), tuple(q[3]), (40, 200, 255), 2, cv2.LINE_AA)

    def add(self, left: NDArray[np.uint8], right: NDArray[np.uint8], record: StepRecord) -> None:
        import cv2

        s = self.scale
        pair = np.concatenate([left, right], axis=1)
        img = cv2.resize(pair, (pair.shape[1] * s, pair.shape[0] * s), interpolation=cv2.INTER_NEAREST)
        img = cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2BGR)
        h, w = img.shape[:2]
        if self.camera is not None:
            self._draw_on_road(img, record, 0, 1.0)
            self._draw_on_road(img, record, left.shape[1] * s, -1.0)
        bar = np.full((64, w, 3), 30, np.uint8)
        # headway gauge: conformal interval as a band, estimate as a tick, truth as a white tick
        x0, x1 = 10, w - 10

        def px(d: float) -> int:
            return int(round(x0 + (x1 - x0) * min(max(d, 0.0), self.range_m) / self.range_m))

        lo, hi = record.interval
        if _finite(lo) and _finite(hi) and _finite(record.estimate.mu_m):  # a fault step has no estimate
            cv2.rectangle(bar, (px(lo), 8), (px(hi), 28), (200, 140, 40), -1)
            cv2.line(bar, (px(record.estimate.mu_m), 4), (px(record.estimate.mu_m), 32), (40, 200, 255), 2)
        d = record.truth.headway_m
        if _finite(d):
            cv2.line(bar, (px(float(d)), 4), (px(float(d)), 32), (255, 255, 255), 1)
        truth = f"{float(d):5.1f}" if _finite(d) else "  -  "
        txt = (
            f"t={record.time_s:5.1f}s  d^={record.estimate.mu_m:5.1f} m  90% [{lo:5.1f}, {hi:5.1f}]  "
            f"true {truth}  a={record.command_mps2:+.1f}  {record.status}"
            + (f" ({record.fault})" if record.fault else "")
        )
        cv2.putText(bar, txt, (10, 52), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (230, 230, 230), 1, cv2.LINE_AA)
        frame = np.concatenate([img, bar], axis=0)
        if self._writer is None:
            fourcc = cv2.VideoWriter_fourcc(*"mp4v")  # type: ignore[attr-defined]
            self._writer = cv2.VideoWriter(str(self.path), fourcc, self.fps, (frame.shape[1], frame.shape[0]))
            if not self._writer.isOpened():
                raise RuntimeError(f"cannot open video writer for {self.path}")
        self._writer.write(frame)
        self.frames += 1

    def close(self) -> None:
        if self._writer is not None:
            self._writer.release()
            self._writer = None


FIGURE_EGOS = 4
"""`write_run` draws a five-panel figure per ego up to this many egos (beyond: ego 0 and egos.png) unless
all_figures is set (`cosim run --all-figures`)."""


def write_run(
    out_dir: Path,
    records: Sequence[StepRecord],
    metrics: Mapping[str, Any],
    *,
    figure: bool = True,
    title: str = "",
    d_s_m: float | None = None,
    all_figures: bool = False,
    trace: TraceWriter | None = None,
    trace_metadata: Mapping[str, Any] | None = None,
) -> dict[str, Path]:
    """trace.csv + trace.parquet, fig8.png (ego 0; fig8_<ego>.png for the others) and, last, metrics.json into
    `out_dir`. With a streaming `trace` the trace is only closed (it already holds the rows)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {
        "trace": out_dir / "trace.csv",
        "trace_parquet": out_dir / "trace.parquet",
        "metrics": out_dir / "metrics.json",
    }
    if trace is not None:
        trace.close(trace_metadata)
    else:
        write_trace(paths["trace"], records)
        write_parquet(paths["trace_parquet"], records, trace_metadata)
    try:
        if figure and records:
            egos = list(dict.fromkeys(r.ego_id for r in records))
            if len(egos) > FIGURE_EGOS and not all_figures:
                # 200 egos took 211 s of PNG writing: the first ego's panels and one figure of them all
                from cosim.figures import egos_summary_figure

                paths["egos_figure"] = out_dir / "egos.png"
                egos_summary_figure(paths["egos_figure"], records, title=title, d_s_m=d_s_m)
                egos = egos[:1]
            for i, ego in enumerate(egos):
                p = out_dir / ("fig8.png" if i == 0 else f"fig8_{ego}.png")
                write_figure(
                    p, [r for r in records if r.ego_id == ego], title=f"{title} ({ego})", d_s_m=d_s_m
                )
                paths.setdefault("figure", p)
    finally:
        # last, and also when a figure fails: metrics.json marks the end of a run
        write_metrics(paths["metrics"], metrics)
    return paths
