"""Settings of the conformal tube MPC (paper section 5.3 defaults)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

__all__ = ["MPCSettings"]


@dataclass(frozen=True)
class MPCSettings:
    """MPC problem data. Numeric defaults are the paper's (section 5.3); validated on construction (ValueError).

    Two fields depart from the paper on purpose and are on by default: ``qhat_cap`` and ``alpha_floor`` (see
    their docstrings); ``MPCSettings(qhat_cap=None, alpha_floor=None)`` is the paper's exact Prop. 5 QP.
    """

    horizon_steps: int = 3
    """Prediction horizon N (number of planned accelerations)."""
    dt_s: float = 1.0
    """Prediction step of the MPC model, s (the control period is the caller's, e.g. 0.1 s)."""
    stop_distance_m: float = 10.0
    """Stopping distance d_s: the headway must stay >= d_s + T_s v, m."""
    time_gap_s: float = 0.0
    """Constant time headway T_s, s."""
    v_min_mps: float = 0.0
    """Lowest allowed ego speed, m/s."""
    v_max_mps: float = 20.0
    """Highest allowed ego speed, m/s."""
    a_min_mps2: float = -6.0
    """Strongest braking, m/s^2; also the contingency command."""
    a_max_mps2: float = 6.0
    """Strongest acceleration, m/s^2."""
    v_set_mps: float = 20.0
    """Driver-set speed v_s that the MPC tracks, m/s."""
    r1: float = 1.0
    """Weight on acceleration a^2 (fuel)."""
    r2: float = 5.0
    """Weight on acceleration change (a_i - a_{i-1})^2 (comfort)."""
    q1: float = 1.0
    """Weight on relative speed dv^2 (follow the lead)."""
    q2: float = 10.0
    """Weight on speed error (v - v_s)^2 (speed tracking)."""
    rho: float = 100.0
    """Reward per unit of conformal quantile qhat (Prop. 5), > 0."""
    lead_accel_min_mps2: float | None = None
    """Optional lower bound on the lead's acceleration over the horizon, m/s^2 (<= 0). None (default) keeps the
    paper's constant-lead-speed tube. A value b tightens headway row i by |b| (i dt)^2 / 2: the most the lead can
    fall short of its constant-speed path (conservative: the lead stopping early is not credited)."""
    qhat_cap: str | float | None = "max_score"
    """Upper bound on the tube quantile qhat of the conformal tube MPC (combined with the i = 0 bound by min).
    ``"max_score"`` (default): the largest calibration score; a float > 0: that value; ``None``: no cap, the
    paper's exact Prop. 5 QP. A deliberate departure from the paper: alpha_hat(qhat) = 1 - n_hat/(n+1) stops
    falling once qhat reaches the largest score, so a larger qhat certifies nothing more, yet the reward
    rho qhat keeps growing; with a tiny tube (e.g. sigma = 0.05 m) it paid the ego to brake and open the gap
    without limit. The cap also bounds the QP when sigma = sigma' = 0 (without it: status ``unbounded``)."""
    alpha_floor: float | None = 0.05
    """Safety floor of the conformal tube MPC, a miscoverage in (0, 0.5). The QP is first solved with
    qhat >= q(alpha_floor) (the conformal quantile of the calibration scores), so every plan it applies certifies
    at least 1 - 2 alpha_floor; when no tube at that level exists (that QP is infeasible) it is solved again
    without the floor (the paper's Prop. 5 QP; qhat < 0 there -> a_min contingency). ``None``: the paper's exact
    form (qhat free). A deliberate departure from the paper: its remark reserves qhat < 0 for "no safe
    trajectory exists", but with qhat free the optimiser also gave qhat away for speed tracking (v_s far above
    the lead's speed), which triggered the contingency by choice and a +a_max / a_min chatter."""
    solver_max_iter: int = 200
    """PIQP iteration limit per solve."""
    solver_eps_abs: float = 1e-8
    """PIQP absolute tolerance."""
    solver_eps_rel: float = 1e-9
    """PIQP relative tolerance."""
    solver_preconditioner_iter: int = 1
    """PIQP Ruiz equilibration passes per update (PIQP's default is 10). 1 is ~2 us (~12 %) faster per step
    than 10 and passes every reference test at the same tolerances; 0 (faster still) put one reference case's
    a_2 2e-5 m/s^2 off (> the 1e-5 tolerance, also with eps 1e-10 / 1e-11) and 2 missed a reference objective.
    On the QP benchmark's random walks 1 and 10 agree in every status, in qhat to 2e-6 (relative) and in a to
    ~1e-4 m/s^2 (a weakly determined direction: both differ from DAQP's active-set optimum by ~2e-4)."""

    solver_preconditioner_reuse: bool = False
    """PIQP's ``preconditioner_reuse_on_update``: keep the setup's Ruiz scaling on every ``update`` instead of
    recomputing it (issue 10 section 5; measured in benchmarks/qp.py, see docs/controller.md)."""

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name in ("lead_accel_min_mps2", "alpha_floor", "qhat_cap") and v is None:
                continue
            if f.name == "solver_preconditioner_reuse":
                if not isinstance(v, bool):
                    raise ValueError(
                        f"MPCSettings.solver_preconditioner_reuse must be true or false, got {v!r}"
                    )
                continue
            if f.name == "qhat_cap" and isinstance(v, str):
                if v != "max_score":
                    raise ValueError(
                        f'MPCSettings.qhat_cap must be "max_score", a number > 0 or None, got {v!r}'
                    )
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"MPCSettings.{f.name} must be a finite number, got {v!r}")
        for name in ("horizon_steps", "solver_max_iter"):
            v = getattr(self, name)
            if int(v) != v or v < 1:
                raise ValueError(f"MPCSettings.{name} must be an integer >= 1, got {v!r}")
        v = self.solver_preconditioner_iter
        if int(v) != v or v < 0:
            raise ValueError(f"MPCSettings.solver_preconditioner_iter must be an integer >= 0, got {v!r}")
        for name in ("dt_s", "rho", "solver_eps_abs"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"MPCSettings.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("stop_distance_m", "time_gap_s", "r1", "r2", "q1", "q2", "solver_eps_rel"):
            if getattr(self, name) < 0.0:
                raise ValueError(f"MPCSettings.{name} must be >= 0, got {getattr(self, name)!r}")
        if not self.v_min_mps < self.v_max_mps:
            raise ValueError(
                f"MPCSettings.v_min_mps must be < v_max_mps, got {self.v_min_mps!r} >= {self.v_max_mps!r}"
            )
        if not self.a_min_mps2 < 0.0 <= self.a_max_mps2:
            raise ValueError(
                "MPCSettings needs a_min_mps2 < 0 <= a_max_mps2 (a_min is the braking fail-safe), "
                f"got a_min_mps2={self.a_min_mps2!r}, a_max_mps2={self.a_max_mps2!r}"
            )
        if self.qhat_cap is not None and not isinstance(self.qhat_cap, str) and not self.qhat_cap > 0.0:
            raise ValueError(
                f'MPCSettings.qhat_cap must be "max_score", a number > 0 or None, got {self.qhat_cap!r}'
            )
        if self.alpha_floor is not None and not 0.0 < self.alpha_floor < 0.5:
            raise ValueError(
                f"MPCSettings.alpha_floor must be in (0, 0.5) (1 - 2 alpha_floor > 0) or None, got {self.alpha_floor!r}"
            )
        if self.lead_accel_min_mps2 is not None and self.lead_accel_min_mps2 > 0.0:
            raise ValueError(
                f"MPCSettings.lead_accel_min_mps2 must be <= 0 or None, got {self.lead_accel_min_mps2!r}"
            )
