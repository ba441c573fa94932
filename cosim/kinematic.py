"""Closed-loop check without SUMO: the paper's section 5.3 experiment on its kinematic model.

The ego starts at an unsafe headway and brakes; after about 2 s the lead decelerates to a lower speed; the ego then
follows it. Headway estimates come from `perception.synthetic.HeteroscedasticErrorModel` (heavy-tailed,
heteroscedastic, growing with distance), the calibration scores from the same model; the Prop. 2 box is built
from estimates ``lag_s`` apart with the ego's odometry, and the controller (default: the conformal tube MPC) is
re-solved every 0.1 s control step. Outputs: a five-panel figure like the paper's Fig. 8 and a small metrics.json.

Both vehicles move exactly (piecewise-constant acceleration, speeds clamped at 0); no SUMO, no images.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from control import MPCSettings, PlanStatus, make_controller
from control.registry import coerce_settings
from cosim.figures import five_panel_figure
from perception.conformal import state_box
from perception.jsonio import write_json
from perception.synthetic import HeteroscedasticErrorModel

__all__ = ["KinematicScenario", "KinematicResult", "run_kinematic_check", "write_outputs"]


@dataclass(frozen=True)
class KinematicScenario:
    """The experiment (times in s, speeds in m/s, accelerations in m/s^2, distances in m)."""

    duration_s: float = 25.0
    """Simulated time."""
    control_step_s: float = 0.1
    """Control period: the MPC is re-solved and the command held this long (the paper's 0.1 s)."""
    lag_s: float = 1.0
    """Time between the two estimates of the Prop. 2 box."""
    initial_headway_m: float = 6.0
    """Starting headway, below the stop distance (10 m): the ego must brake first."""
    ego_speed0_mps: float = 15.0
    lead_speed0_mps: float = 15.0
    lead_brake_start_s: float = 2.0
    """When the lead starts decelerating."""
    lead_brake_mps2: float = -2.0
    """Lead deceleration (< 0)."""
    lead_final_speed_mps: float = 8.0
    """Lead speed after braking, held to the end."""
    n_calibration: int = 2000
    """Calibration scores drawn from the error model."""
    controller: str = "conformal_tube"
    """Controller name for `control.make_controller`."""
    alpha: float | None = None
    """Miscoverage for "fixed_alpha_tube"."""
    settle_window_s: float = 5.0
    """The final window over which the settled headway is averaged."""
    mpc: MPCSettings = field(default_factory=MPCSettings)
    errors: HeteroscedasticErrorModel = field(default_factory=HeteroscedasticErrorModel)

    def __post_init__(self) -> None:
        for name in ("duration_s", "control_step_s", "lag_s", "settle_window_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"KinematicScenario.{name} must be > 0 (got {v!r})")
        if not self.lead_brake_mps2 < 0:
            raise ValueError(f"KinematicScenario.lead_brake_mps2 must be < 0 (got {self.lead_brake_mps2!r})")
        for name in ("initial_headway_m", "ego_speed0_mps", "lead_speed0_mps", "lead_final_speed_mps"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"KinematicScenario.{name} must be >= 0 (got {getattr(self, name)!r})")
        if self.n_calibration < 1:
            raise ValueError(f"KinematicScenario.n_calibration must be >= 1 (got {self.n_calibration!r})")


@dataclass
class KinematicResult:
    """Per-step traces (arrays of equal length) and summary metrics."""

    scenario: KinematicScenario
    seed: int
    trace: dict[str, NDArray[Any]]
    metrics: dict[str, Any]


def _advance(v: float, a: float, dt: float) -> tuple[float, float, float]:
    """Exact motion under constant a with the speed clamped at 0: (distance, new speed, realised accel)."""
    v_new = v + a * dt
    if v_new >= 0.0:
        return v * dt + 0.5 * a * dt * dt, v_new, a
    # stops within the step (a < 0 here)
    return 0.5 * v * v / -a, 0.0, -v / dt


def _lead_accel(sc: KinematicScenario, t: float, v_lead: float) -> float:
    if t < sc.lead_brake_start_s or v_lead <= sc.lead_final_speed_mps:
        return 0.0
    # brake, but not below the final speed within this step
    return max(sc.lead_brake_mps2, (sc.lead_final_speed_mps - v_lead) / sc.control_step_s)


def run_kinematic_check(scenario: KinematicScenario | None = None, seed: int = 0) -> KinematicResult:
    """Run the closed loop; stops early at a collision (true headway <= 0)."""
    sc = scenario or KinematicScenario()
    dt = sc.control_step_s
    lag_steps = max(1, round(sc.lag_s / dt))
    cal_seq, run_seq = np.random.SeedSequence(seed).spawn(2)
    scores = sc.errors.calibration_scores(sc.n_calibration, np.random.default_rng(cal_seq))
    rng = np.random.default_rng(run_seq)
    kw = {"alpha": sc.alpha} if sc.controller == "fixed_alpha_tube" else {}
    # a controller with its own settings class (safe_tube) keeps the scenario's departures from the defaults
    ctrl = make_controller(sc.controller, coerce_settings(sc.controller, sc.mpc), scores, **kw)

    d, v, v_lead = sc.initial_headway_m, sc.ego_speed0_mps, sc.lead_speed0_mps
    # History before t = 0: both cars cruising at their initial speeds for one lag.
    est: deque[tuple[float, float]] = deque(maxlen=lag_steps + 1)
    acc: deque[float] = deque(maxlen=lag_steps)
    for j in range(lag_steps, 0, -1):
        d_past = d - (v_lead - v) * j * dt
        mu_p, sig_p = sc.errors.measure(np.array(d_past), rng)
        est.append((float(mu_p), float(sig_p)))
        acc.append(0.0)

    n_steps = int(round(sc.duration_s / dt))
    keys = (
        "t_s d_true_m mu_m sigma_m dv_true_mps mu_dv_mps sigma_dv_mps qhat alpha_hat safety_lower_bound "
        "v_ego_mps v_lead_mps a_cmd_mps2 a_ego_mps2 a_lead_mps2 solve_time_us"
    ).split()
    rows: dict[str, list[float]] = {k: [] for k in keys}
    statuses: list[str] = []
    floor_active: list[bool] = []
    solves: list[int] = []
    a_prev = 0.0
    collided = False
    for k in range(n_steps):
        t = k * dt
        mu_a, sig_a = sc.errors.measure(np.array(d), rng)
        mu, sig = float(mu_a), float(sig_a)
        est.append((mu, sig))
        mu_prev, sig_prev = est[0]
        xbar, r = state_box(mu, sig, mu_prev, sig_prev, v, list(acc), dt)
        plan = ctrl.solve(xbar, r, a_prev)
        a_cmd = plan.command
        a_l = _lead_accel(sc, t, v_lead)
        s_ego, v_new, a_real = _advance(v, a_cmd, dt)
        s_lead, v_lead_new, a_l_real = _advance(v_lead, a_l, dt)
        for key, val in zip(
            keys,
            (
                t,
                d,
                mu,
                sig,
                v_lead - v,
                xbar[1],
                r[1],
                plan.qhat,
                plan.alpha_hat,
                plan.safety_lower_bound,
                v,
                v_lead,
                a_cmd,
                a_real,
                a_l_real,
                plan.solve_time_us,
            ),
        ):
            rows[key].append(float(val))
        statuses.append(plan.status.value)
        floor_active.append(plan.floor_active)
        solves.append(plan.solves)
        d += s_lead - s_ego
        v, v_lead = v_new, v_lead_new
        acc.append(a_real)
        a_prev = a_cmd
        if d <= 0.0:
            collided = True
            break

    trace: dict[str, NDArray[Any]] = {k: np.asarray(vals) for k, vals in rows.items()}
    trace["status"] = np.asarray(statuses)
    trace["floor_active"] = np.asarray(floor_active, dtype=bool)
    trace["solves"] = np.asarray(solves, dtype=np.int64)
    return KinematicResult(sc, seed, trace, _metrics(sc, trace, collided, d))


def _metrics(
    sc: KinematicScenario, tr: dict[str, NDArray[Any]], collided: bool, d_end: float
) -> dict[str, Any]:
    t, d = tr["t_s"], tr["d_true_m"]
    ds = sc.mpc.stop_distance_m
    settle = t >= t[-1] - sc.settle_window_s
    qhat = tr["qhat"]
    has_tube = np.isfinite(qhat) & (qhat >= 0)
    inside = np.abs(tr["mu_m"] - d) <= np.where(has_tube, qhat, 0.0) * tr["sigma_m"]
    status_counts = {s: int(np.sum(tr["status"] == s)) for s in sorted(set(tr["status"].tolist()))}
    after_recovery = t >= sc.lead_brake_start_s
    solve = tr["solve_time_us"]
    contingency = tr["status"] != PlanStatus.SOLVED.value
    recovered = int(np.argmax(~contingency)) if (~contingency).any() else t.size
    a = tr["a_cmd_mps2"]
    jerk = np.diff(tr["a_ego_mps2"]) / sc.control_step_s  # applied (realised) acceleration, as `cosim run`
    bound = tr["safety_lower_bound"]
    at_max, at_min = a >= sc.mpc.a_max_mps2 - 1e-6, a <= sc.mpc.a_min_mps2 + 1e-6
    return {
        "controller": sc.controller,
        "collision": bool(collided),
        "stop_distance_m": ds,
        "initial_gap_m": sc.initial_headway_m,
        "min_gap_m": float(min(d.min(), d_end)),
        "min_gap_after_recovery_m": float(d[after_recovery].min()) if after_recovery.any() else None,
        "final_gap_m": float(d_end),
        "settled_gap_m": float(d[settle].mean()),
        "settled_at_or_beyond_stop_distance": bool(d[settle].min() >= ds),
        "settled_speed_error_mps": float(np.abs(tr["v_ego_mps"][settle] - tr["v_lead_mps"][settle]).mean()),
        "contingency_steps": int(np.sum(contingency)),
        "contingency_steps_after_recovery": int(np.sum(contingency[recovered:])),
        "a_min_steps": int(np.sum(at_min)),
        "rms_jerk": float(np.sqrt(np.mean(np.square(jerk)))) if jerk.size else None,
        "bang_bang_switches": int(np.sum((at_max[:-1] & at_min[1:]) | (at_min[:-1] & at_max[1:]))),
        "floor_active_steps": int(np.sum(tr["floor_active"])),
        "two_solve_steps": int(np.sum(tr["solves"] == 2)),
        "status_counts": status_counts,
        "mean_safety_lower_bound": float(tr["safety_lower_bound"].mean()),
        "min_safety_lower_bound": float(bound.min()),
        "min_safety_lower_bound_after_recovery": (
            float(tr["safety_lower_bound"][after_recovery].min()) if after_recovery.any() else None
        ),
        "tube_coverage": float(inside[has_tube].mean()) if has_tube.any() else None,
        "control_us_median": float(np.median(solve)),
        "control_us_p99": float(np.percentile(solve, 99)),
        "control_us_p99_two_solves": (
            float(np.percentile(solve[tr["solves"] == 2], 99)) if np.any(tr["solves"] == 2) else None
        ),
        "steps": int(t.size),
    }


def write_outputs(result: KinematicResult, out_dir: str | Path) -> tuple[Path, Path]:
    """Write fig8.png (five panels) and metrics.json into out_dir; returns their paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    tr, sc = result.trace, result.scenario
    qhat = tr["qhat"]
    band = np.where(np.isfinite(qhat) & (qhat >= 0), qhat, np.nan) * tr["sigma_m"]
    fig_path = out / "fig8.png"
    five_panel_figure(
        fig_path,
        tr["t_s"],
        mu=tr["mu_m"],
        lo=tr["mu_m"] - band,
        hi=tr["mu_m"] + band,
        truth=tr["d_true_m"],
        qhat=qhat,
        speeds={"ego": tr["v_ego_mps"], "lead": tr["v_lead_mps"]},
        accels={"ego command": tr["a_cmd_mps2"], "lead": tr["a_lead_mps2"]},
        bound=tr["safety_lower_bound"],
        d_s_m=sc.mpc.stop_distance_m,
        v_set_mps=sc.mpc.v_set_mps,
        band_label=r"conformal band $\mu \pm \hat q\,\sigma$",
        title=f"Kinematic closed-loop check: {sc.controller}, seed {result.seed}",
    )
    metrics = dict(result.metrics)
    metrics["seed"] = result.seed
    metrics["scenario"] = asdict(sc)
    metrics_path = out / "metrics.json"
    write_json(metrics_path, metrics)
    return fig_path, metrics_path
