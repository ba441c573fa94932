"""Settings of the conformal tube MPC (paper section 5.3 defaults)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

__all__ = ["MPCSettings"]


@dataclass(frozen=True)
class MPCSettings:
    """MPC problem data. Defaults are the paper's (section 5.3); validated on construction (ValueError)."""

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
    solver_max_iter: int = 200
    """PIQP iteration limit per solve."""
    solver_eps_abs: float = 1e-8
    """PIQP absolute tolerance."""
    solver_eps_rel: float = 1e-9
    """PIQP relative tolerance."""
    solver_preconditioner_iter: int = 10
    """PIQP Ruiz equilibration passes per update (PIQP's default 10; 0 skips it: ~25 % faster on this tiny,
    well-scaled QP, planned accelerations within ~1e-4 m/s^2)."""

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "lead_accel_min_mps2" and v is None:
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
        if self.lead_accel_min_mps2 is not None and self.lead_accel_min_mps2 > 0.0:
            raise ValueError(
                f"MPCSettings.lead_accel_min_mps2 must be <= 0 or None, got {self.lead_accel_min_mps2!r}"
            )
