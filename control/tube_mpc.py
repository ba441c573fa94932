"""Conformal tube MPC (paper Prop. 5) and its baselines (Prop. 4 fixed-alpha tube, nominal MPC), solved with PIQP.

The tube's half-sizes r_{k+i} = |A|^i r_k depend on perception only, so the tube constraint
C xbar_{k+i} + qhat |C| r_{k+i} <= b is linear in the decisions (a_0..a_{N-1}, qhat): a QP. It is condensed to those
N + 1 variables (xbar eliminated through the dynamics), built once with ``piqp.DenseSolver.setup`` and afterwards
only ``update``d: the Hessian is constant, the cost vector, the qhat column of G, h and the qhat bound change.

Rows that no decision enters are checked in numpy, not handed to the solver (Prop. 5 covers i = 0..N):
- i = 0 rows C x_k + qhat |C| r_k <= b: where |C| r_k > 0 the row only bounds qhat from above,
  qhat <= (b - C x_k) / (|C| r_k); that bound is passed as the solver's upper bound on qhat, so the optimum is that
  of the full problem and a current headway below d_s + qhat sigma shows up as a small or negative qhat. A row with
  |C| r_k = 0 that is violated (e.g. v_k > v_max, or sigma_k = 0 and d_k < d_s) cannot be repaired by any decision:
  status ``infeasible_current_state``.
- Fail-safe: every outcome other than ``solved`` commands a_min (the paper's contingency) with a status naming the
  cause; ``accel`` is then a_min over the horizon, never the solver's iterate.
- Non-finite inputs or negative half-sizes (a perception glitch at run time) give the same fail-safe with status
  ``invalid_input``, so a control loop never stops on bad data; wrong shapes are programming errors: ValueError.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from enum import Enum
from typing import Any, Protocol, runtime_checkable

import numpy as np
import piqp
from numpy.typing import ArrayLike, NDArray

from control.settings import MPCSettings
from perception.conformal import conformal_quantile, kinematic_matrices, miscoverage, propagate_tube

__all__ = [
    "CONTROLLER_NAMES",
    "ConformalTubeMPC",
    "Controller",
    "FixedAlphaTubeMPC",
    "NominalMPC",
    "Plan",
    "PlanStatus",
    "make_controller",
]

FloatArray = NDArray[np.float64]
_INF = math.inf


class PlanStatus(str, Enum):
    """Outcome of one MPC step. Only ``SOLVED`` applies the planned acceleration; all others command a_min."""

    SOLVED = "solved"
    CONTINGENCY_QHAT_NEGATIVE = "contingency_qhat_negative"
    """The QP solved but qhat < 0: no acceleration sequence keeps even the tube centre safe (paper remark)."""
    INFEASIBLE_CURRENT_STATE = "infeasible_current_state"
    """A current-time (i = 0) row that no decision can change is violated."""
    INFEASIBLE = "infeasible"
    """PIQP: primal infeasible (e.g. the fixed-alpha tube cannot be made safe)."""
    UNBOUNDED = "unbounded"
    """PIQP: dual infeasible (qhat unbounded: zero tube size, sigma = sigma' = 0)."""
    MAX_ITER = "max_iter"
    NUMERICS = "numerics"
    SOLVER_ERROR = "solver_error"
    INVALID_INPUT = "invalid_input"
    """Non-finite inputs or negative half-sizes."""


_PIQP_STATUS = {
    piqp.PIQP_PRIMAL_INFEASIBLE: PlanStatus.INFEASIBLE,
    piqp.PIQP_DUAL_INFEASIBLE: PlanStatus.UNBOUNDED,
    piqp.PIQP_MAX_ITER_REACHED: PlanStatus.MAX_ITER,
    piqp.PIQP_NUMERICS: PlanStatus.NUMERICS,
}


@dataclass(slots=True)
class Plan:
    """Result of one MPC step."""

    accel: FloatArray
    """Planned accelerations a_k..a_{k+N-1}, m/s^2 (a_min everywhere unless solved)."""
    qhat: float
    """Conformal quantile of the planned tube (the tube is xbar_i +- qhat r_i); NaN when no QP optimum exists."""
    alpha_hat: float
    """Miscoverage certified by qhat (Prop. 5); 1.0 when nothing is certified."""
    safety_lower_bound: float
    """max(0, 1 - 2 alpha_hat): lower bound on P(all constraints hold over i = 0..N)."""
    command: float
    """Acceleration to apply now, m/s^2."""
    status: PlanStatus
    solve_time_us: float
    """Wall time of the whole step (build numbers, update, solve, alpha_hat), microseconds."""
    iterations: int = 0
    """PIQP iterations (0 when the solver was not called)."""
    detail: str = ""
    """Human-readable cause for a non-solved status."""
    xbar0: FloatArray | None = field(default=None, repr=False)
    r0: FloatArray | None = field(default=None, repr=False)
    dt_s: float = 1.0

    @property
    def ok(self) -> bool:
        return self.status is PlanStatus.SOLVED

    def tube(self) -> tuple[FloatArray, FloatArray]:
        """Centres xbars (N+1, 3) and unit half-sizes rs (N+1, 3) of the planned tube (box: xbars +- qhat rs)."""
        if self.xbar0 is None or self.r0 is None:
            raise ValueError("this plan carries no initial state (invalid input)")
        return propagate_tube(self.xbar0, self.r0, self.accel, self.dt_s)


@runtime_checkable
class Controller(Protocol):
    """Anything that turns a state box into a plan."""

    def solve(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> Plan: ...


def _sorted_scores(calibration_scores: ArrayLike | None, who: str) -> FloatArray:
    if calibration_scores is None:
        raise ValueError(f"{who} needs calibration_scores (the conformal scores of the estimator)")
    s = np.asarray(getattr(calibration_scores, "scores", calibration_scores), dtype=np.float64)
    if s.ndim != 1 or s.size == 0:
        raise ValueError(f"{who}: calibration_scores must be a non-empty 1-D array, got shape {s.shape}")
    if np.isnan(s).any():
        raise ValueError(f"{who}: calibration_scores contain NaN")
    return np.sort(s)


class _CondensedTubeMPC:
    """Shared prediction matrices and PIQP plumbing; subclasses choose whether qhat is a decision."""

    _qhat_is_decision = True

    def __init__(self, settings: MPCSettings) -> None:
        if not isinstance(settings, MPCSettings):
            raise ValueError(f"settings must be an MPCSettings, got {type(settings).__name__}")
        self.settings = s = settings
        N, dt = s.horizon_steps, s.dt_s
        self._N = N
        A, B = kinematic_matrices(dt)
        absA = np.abs(A)
        C = np.array([[-1.0, 0.0, s.time_gap_s], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
        b = np.array([-s.stop_distance_m, s.v_max_mps, -s.v_min_mps])
        self._C, self._absC, self._b = C, np.abs(C), b

        # x_i = Phi_i x0 + Gam_i a, i = 0..N.
        Phi = np.empty((N + 1, 3, 3))
        Gam = np.zeros((N + 1, 3, N))
        Phi[0] = np.eye(3)
        for i in range(1, N + 1):
            Phi[i] = A @ Phi[i - 1]
            Gam[i] = A @ Gam[i - 1]
            Gam[i][:, i - 1] = B
        absPow = np.empty((N + 1, 3, 3))
        absPow[0] = np.eye(3)
        for i in range(1, N + 1):
            absPow[i] = absA @ absPow[i - 1]

        # Constraint rows i = 1..N stacked (3 per step): Ga a + qhat (Rq r0) <= bb - Hx x0.
        self._Ga = np.vstack([C @ Gam[i] for i in range(1, N + 1)])
        self._Hx = np.vstack([C @ Phi[i] for i in range(1, N + 1)])
        self._Rq = np.vstack([self._absC @ absPow[i] for i in range(1, N + 1)])
        bb = np.tile(b, N)
        if s.lead_accel_min_mps2 is not None:
            # The lead may fall |a_L| t^2 / 2 short of its constant-speed path by time t = i dt.
            bb[0::3] -= 0.5 * abs(s.lead_accel_min_mps2) * (dt * np.arange(1, N + 1)) ** 2
        self._bb = bb
        self._h = np.array(bb)

        # Cost: sum r1 a_i^2 + r2 (a_i - a_{i-1})^2 + sum_{i>=1} (x_i - xs)' Q (x_i - xs), as 1/2 a'Pa + c'a.
        Q = np.diag([0.0, s.q1, s.q2])
        xs = np.array([0.0, 0.0, s.v_set_mps])
        D = np.eye(N) - np.eye(N, k=-1)
        H = s.r1 * np.eye(N) + s.r2 * D.T @ D
        Kx = np.zeros((N, 3))
        kc = np.zeros(N)
        for i in range(1, N + 1):
            H += Gam[i].T @ Q @ Gam[i]
            Kx += 2.0 * Gam[i].T @ Q @ Phi[i]
            kc -= 2.0 * Gam[i].T @ Q @ xs
        ka = np.zeros(N)
        ka[0] = -2.0 * s.r2
        # c_a = K @ [d, dv, v, a_prev, 1].
        self._K = np.column_stack([Kx, ka, kc])
        self._Paa = 2.0 * H

        nz = N + 1 if self._qhat_is_decision else N
        self._nz = nz
        P = np.zeros((nz, nz))
        P[:N, :N] = self._Paa
        self._P = np.asfortranarray(P)
        self._c = np.zeros(nz)
        if self._qhat_is_decision:
            self._c[N] = -s.rho
        G = np.zeros((3 * N, nz))
        G[:, :N] = self._Ga
        self._G = np.asfortranarray(G)
        self._xl = np.full(nz, s.a_min_mps2)
        self._xu = np.full(nz, s.a_max_mps2)
        if self._qhat_is_decision:
            self._xl[N] = -_INF
            self._xu[N] = _INF
        self._xvec = np.empty(5)
        self._xvec[4] = 1.0
        self._fail_accel = np.full(N, s.a_min_mps2)
        self._fail_accel.flags.writeable = False

        self._solver = piqp.DenseSolver()
        ps = self._solver.settings
        ps.max_iter = s.solver_max_iter
        ps.eps_abs = s.solver_eps_abs
        ps.eps_rel = s.solver_eps_rel
        ps.verbose = False
        self._is_setup = False

    # -- helpers ---------------------------------------------------------------------------------------------------
    @staticmethod
    def _vec3(v: ArrayLike, name: str) -> FloatArray:
        a = np.asarray(v, dtype=np.float64)
        if a.shape != (3,):
            raise ValueError(f"{name} must have shape (3,), got {a.shape}")
        return a

    def _failsafe(
        self,
        status: PlanStatus,
        detail: str,
        t0: int,
        x: FloatArray | None,
        r: FloatArray | None,
        it: int = 0,
    ) -> Plan:
        return Plan(
            accel=self._fail_accel,
            qhat=math.nan,
            alpha_hat=1.0,
            safety_lower_bound=0.0,
            command=self.settings.a_min_mps2,
            status=status,
            solve_time_us=(time.perf_counter_ns() - t0) * 1e-3,
            iterations=it,
            detail=detail,
            xbar0=x,
            r0=r,
            dt_s=self.settings.dt_s,
        )

    def _run_solver(self) -> tuple[Any, int]:
        solver = self._solver
        if self._is_setup:
            solver.update(c=self._c, G=self._G, h_u=self._h, x_u=self._xu)
        else:
            solver.setup(P=self._P, c=self._c, G=self._G, h_u=self._h, x_l=self._xl, x_u=self._xu)
            self._is_setup = True
        status = solver.solve()
        return status, int(solver.result.info.iter)

    def qp_data(self) -> dict[str, FloatArray]:
        """Copies of the QP numbers of the last ``solve`` (min 1/2 z'Pz + c'z s.t. G z <= h_u, x_l <= z <= x_u)."""
        return {
            "P": self._P.copy(),
            "c": self._c.copy(),
            "G": self._G.copy(),
            "h_u": self._h.copy(),
            "x_l": self._xl.copy(),
            "x_u": self._xu.copy(),
        }


class ConformalTubeMPC(_CondensedTubeMPC):
    """Conformal tube MPC of Prop. 5: maximises the tube's quantile qhat jointly with the ACC cost.

    Example:
        >>> import numpy as np
        >>> scores = np.sort(np.abs(np.random.default_rng(0).standard_normal(1000)))
        >>> mpc = ConformalTubeMPC(MPCSettings(), scores)
        >>> plan = mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], a_prev=0.0)
        >>> plan.status.value, plan.qhat > 0, 0.0 <= plan.safety_lower_bound <= 1.0
        ('solved', True, True)
    """

    _qhat_is_decision = True

    def __init__(self, settings: MPCSettings, calibration_scores: ArrayLike) -> None:
        super().__init__(settings)
        self.calibration_scores = _sorted_scores(calibration_scores, "ConformalTubeMPC")

    def solve(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> Plan:
        """One MPC step from the state box centre xbar0 = [mu, mu', v] and half-size r0 = [sigma, sigma', 0]."""
        t0 = time.perf_counter_ns()
        x = self._vec3(xbar0, "xbar0")
        r = self._vec3(r0, "r0")
        s = self.settings
        a_prev = float(a_prev)
        if not (np.isfinite(x).all() and np.isfinite(r).all() and math.isfinite(a_prev)):
            return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite xbar0, r0 or a_prev", t0, None, None)
        if r[0] < 0.0 or r[1] < 0.0 or r[2] < 0.0:
            return self._failsafe(PlanStatus.INVALID_INPUT, f"negative half-size r0={r.tolist()}", t0, x, r)

        # i = 0 rows: each bounds qhat from above (|C| r0 > 0) or is a fixed check (|C| r0 = 0).
        d0, v0 = float(x[0]), float(x[2])
        rd, rv = float(r[0]) + s.time_gap_s * float(r[2]), float(r[2])
        q_ub = _INF
        for slack, coef, name in (
            (d0 - s.time_gap_s * v0 - s.stop_distance_m, rd, "headway"),
            (s.v_max_mps - v0, rv, "v_max"),
            (v0 - s.v_min_mps, rv, "v_min"),
        ):
            if coef > 0.0:
                q_ub = min(q_ub, slack / coef)
            elif slack < 0.0:
                return self._failsafe(
                    PlanStatus.INFEASIBLE_CURRENT_STATE,
                    f"current {name} row violated by {-slack:.3g}",
                    t0,
                    x,
                    r,
                )

        N = self._N
        xv = self._xvec
        xv[:3] = x
        xv[3] = a_prev
        np.dot(self._K, xv, out=self._c[:N])
        np.dot(self._Rq, r, out=self._G[:, N])
        np.subtract(self._bb, self._Hx @ x, out=self._h)
        self._xu[N] = q_ub

        status, it = self._run_solver()
        if status != piqp.PIQP_SOLVED:
            st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
            return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it)
        z = self._solver.result.x
        if not np.isfinite(z).all():
            return self._failsafe(PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it)
        qhat = float(z[N])
        if qhat < 0.0:
            plan = self._failsafe(
                PlanStatus.CONTINGENCY_QHAT_NEGATIVE, f"qhat = {qhat:.4g} < 0: no safe tube", t0, x, r, it
            )
            plan.qhat = qhat
            return plan
        accel = np.minimum(np.maximum(z[:N], s.a_min_mps2), s.a_max_mps2)
        alpha_hat = miscoverage(self.calibration_scores, qhat)
        return Plan(
            accel=accel,
            qhat=qhat,
            alpha_hat=alpha_hat,
            safety_lower_bound=max(0.0, 1.0 - 2.0 * alpha_hat),
            command=float(accel[0]),
            status=PlanStatus.SOLVED,
            solve_time_us=(time.perf_counter_ns() - t0) * 1e-3,
            iterations=it,
            xbar0=x,
            r0=r,
            dt_s=s.dt_s,
        )


class _FixedQuantileMPC(_CondensedTubeMPC):
    """Tube MPC with a given quantile q (Prop. 4); q = 0 with r ignored is the nominal MPC."""

    _qhat_is_decision = False

    def __init__(self, settings: MPCSettings, q: float, sorted_scores: FloatArray | None) -> None:
        super().__init__(settings)
        self._q = float(q)
        self._scores = sorted_scores
        self._alpha_hat = 1.0 if sorted_scores is None else miscoverage(sorted_scores, self._q)
        self._uses_r = True

    @property
    def quantile(self) -> float:
        return self._q

    def solve(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> Plan:
        """One MPC step; the tube xbar_i +- q r_i must satisfy C x <= b for i = 0..N, else contingency (a_min)."""
        t0 = time.perf_counter_ns()
        x = self._vec3(xbar0, "xbar0")
        s = self.settings
        a_prev = float(a_prev)
        if self._uses_r:
            r = self._vec3(r0, "r0")
            if not np.isfinite(r).all():
                return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite r0", t0, None, None)
            if r[0] < 0.0 or r[1] < 0.0 or r[2] < 0.0:
                return self._failsafe(
                    PlanStatus.INVALID_INPUT, f"negative half-size r0={r.tolist()}", t0, x, r
                )
        else:
            r = np.zeros(3)
        if not (np.isfinite(x).all() and math.isfinite(a_prev)):
            return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite xbar0 or a_prev", t0, None, None)

        q = self._q
        slack0 = self._b - self._C @ x - q * (self._absC @ r)
        if (slack0 < 0.0).any():
            j = int(np.argmin(slack0))
            name = ("headway", "v_max", "v_min")[j]
            return self._failsafe(
                PlanStatus.INFEASIBLE_CURRENT_STATE,
                f"current {name} row violated by {-slack0[j]:.3g} at q = {q:.4g}",
                t0,
                x,
                r,
            )
        xv = self._xvec
        xv[:3] = x
        xv[3] = a_prev
        np.dot(self._K, xv, out=self._c)
        h = self._bb - self._Hx @ x
        if q != 0.0:
            h -= q * (self._Rq @ r)
        self._h[:] = h

        status, it = self._run_solver()
        if status != piqp.PIQP_SOLVED:
            st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
            return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it)
        z = self._solver.result.x
        if not np.isfinite(z).all():
            return self._failsafe(PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it)
        accel = np.minimum(np.maximum(z, s.a_min_mps2), s.a_max_mps2)
        a = self._alpha_hat
        return Plan(
            accel=accel,
            qhat=q,
            alpha_hat=a,
            safety_lower_bound=max(0.0, 1.0 - 2.0 * a),
            command=float(accel[0]),
            status=PlanStatus.SOLVED,
            solve_time_us=(time.perf_counter_ns() - t0) * 1e-3,
            iterations=it,
            xbar0=x,
            r0=r,
            dt_s=s.dt_s,
        )


class FixedAlphaTubeMPC(_FixedQuantileMPC):
    """Tube MPC of Prop. 4 with the fixed conformal quantile q(alpha); infeasible tube -> contingency (a_min).

    Example:
        >>> import numpy as np
        >>> scores = np.sort(np.abs(np.random.default_rng(0).standard_normal(1000)))
        >>> mpc = FixedAlphaTubeMPC(MPCSettings(), scores, alpha=0.1)
        >>> round(mpc.quantile, 2), mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0).status.value
        (1.56, 'solved')
    """

    def __init__(self, settings: MPCSettings, calibration_scores: ArrayLike, alpha: float) -> None:
        scores = _sorted_scores(calibration_scores, "FixedAlphaTubeMPC")
        q = conformal_quantile(scores, alpha)
        if not math.isfinite(q):
            raise ValueError(
                f"FixedAlphaTubeMPC: alpha={alpha!r} gives an infinite quantile with n={scores.size} scores "
                f"(need alpha >= 1/(n+1) = {1.0 / (scores.size + 1):.3g})"
            )
        if q < 0.0:
            raise ValueError(f"FixedAlphaTubeMPC: quantile q(alpha={alpha!r}) = {q!r} is negative")
        super().__init__(settings, q, scores)
        self.alpha = float(alpha)


class NominalMPC(_FixedQuantileMPC):
    """Certainty-equivalent MPC: uses mu only (r ignored), the baseline that ignores perception uncertainty.

    ``alpha_hat`` is that of qhat = 0 on the calibration scores when given, else 1.0 (nothing certified).
    """

    def __init__(self, settings: MPCSettings, calibration_scores: ArrayLike | None = None) -> None:
        scores = None if calibration_scores is None else _sorted_scores(calibration_scores, "NominalMPC")
        super().__init__(settings, 0.0, scores)
        self._uses_r = False


CONTROLLER_NAMES = ("conformal_tube", "fixed_alpha_tube", "nominal")


def make_controller(
    name: str, settings: MPCSettings, calibration_scores: ArrayLike | None = None, **kw: Any
) -> Controller:
    """Controller by name: "conformal_tube", "fixed_alpha_tube" (needs alpha=...), or "nominal"."""
    if name == "conformal_tube":
        if kw:
            raise ValueError(f"conformal_tube takes no options, got {sorted(kw)}")
        return ConformalTubeMPC(settings, _sorted_scores(calibration_scores, "conformal_tube"))
    if name == "fixed_alpha_tube":
        if set(kw) != {"alpha"}:
            raise ValueError(f"fixed_alpha_tube needs exactly the option alpha=..., got {sorted(kw)}")
        return FixedAlphaTubeMPC(
            settings, _sorted_scores(calibration_scores, "fixed_alpha_tube"), kw["alpha"]
        )
    if name == "nominal":
        if kw:
            raise ValueError(f"nominal takes no options, got {sorted(kw)}")
        return NominalMPC(settings, calibration_scores)
    raise ValueError(f"unknown controller {name!r}; valid names: {', '.join(CONTROLLER_NAMES)}")
