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
from bisect import bisect_right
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
_ZERO3 = (0.0, 0.0, 0.0)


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
    xbar0: tuple[float, float, float] | None = field(default=None, repr=False)
    """The state box centre this plan was computed from (None for invalid input)."""
    r0: tuple[float, float, float] | None = field(default=None, repr=False)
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
        self._Kx, self._ka, self._kc = Kx, ka, kc
        self._Paa = 2.0 * H

        nz = N + 1 if self._qhat_is_decision else N
        self._nz = nz
        P = np.zeros((nz, nz))
        P[:N, :N] = self._Paa
        self._P = np.asfortranarray(P)
        # Every number that changes per step is one affine map of v = [d, dv, v, rd, rdv, rv, a_prev, 1]:
        # buf = M v = [c (nz); h_u (3N); qhat column of G (3N, tube MPC only)]. One matmul per step.
        self._v = np.zeros(8)
        self._v[7] = 1.0
        self._M = self._affine_map(N, nz)
        self._buf = np.zeros(self._M.shape[0])
        self._c = self._buf[:nz]
        self._h = self._buf[nz : nz + 3 * N]
        self._gq = self._buf[nz + 3 * N :]
        G = np.zeros((3 * N, nz))
        G[:, :N] = self._Ga
        self._G = np.asfortranarray(G)
        self._xl = np.full(nz, s.a_min_mps2)
        self._xu = np.full(nz, s.a_max_mps2)
        if self._qhat_is_decision:
            self._xl[N] = -_INF
            self._xu[N] = _INF
        self._a_lo, self._a_hi = s.a_min_mps2, s.a_max_mps2
        self._fail_accel = np.full(N, s.a_min_mps2)
        self._fail_accel.flags.writeable = False

        self._solver = piqp.DenseSolver()
        ps = self._solver.settings
        ps.max_iter = s.solver_max_iter
        ps.eps_abs = s.solver_eps_abs
        ps.eps_rel = s.solver_eps_rel
        ps.preconditioner_iter = s.solver_preconditioner_iter
        ps.verbose = False
        self._is_setup = False

    # -- helpers ---------------------------------------------------------------------------------------------------
    def _affine_map(self, N: int, nz: int) -> FloatArray:
        """Rows of M for c and h_u (both variants); the tube MPC appends the qhat column rows."""
        M = np.zeros((nz + 3 * N, 8))
        M[:N, 0:3] = self._Kx
        M[:N, 6] = self._ka
        M[:N, 7] = self._kc
        if self._qhat_is_decision:
            M[N, 7] = -self.settings.rho
        M[nz:, 0:3] = -self._Hx
        M[nz:, 7] = self._bb
        return M

    def _load_inputs(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> list[float] | None:
        """Copy the inputs into v and return them as floats; None when any is non-finite. Bad shapes raise."""
        v = self._v
        try:
            if len(xbar0) != 3 or len(r0) != 3:  # type: ignore[arg-type]
                raise ValueError
            v[0:3] = xbar0
            v[3:6] = r0
        except (TypeError, ValueError):
            raise ValueError(
                f"xbar0 and r0 must have shape (3,), got {np.shape(xbar0)} and {np.shape(r0)}"
            ) from None
        v[6] = a_prev
        vals: list[float] = v.tolist()
        total = sum(vals)
        if total - total != 0.0:  # NaN or inf somewhere (or a sum beyond 1e308): not a usable state
            return None
        return vals

    def _failsafe(
        self,
        status: PlanStatus,
        detail: str,
        t0: int,
        x: tuple[float, float, float] | None,
        r: tuple[float, float, float] | None,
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

    def _run_solver(self) -> tuple[Any, int, FloatArray]:
        solver = self._solver
        if self._is_setup:
            solver.update(c=self._c, G=self._G, h_u=self._h, x_u=self._xu)
        else:
            solver.setup(P=self._P, c=self._c, G=self._G, h_u=self._h, x_l=self._xl, x_u=self._xu)
            self._is_setup = True
        status = solver.solve()
        res = solver.result
        return status, res.info.iter, res.x

    def _clip(self, zx: FloatArray, z: list[float]) -> tuple[FloatArray, float]:
        """Planned accelerations inside [a_min, a_max] (PIQP meets bounds only to its tolerance) and a_0."""
        N, lo, hi = self._N, self._a_lo, self._a_hi
        a = zx[:N].copy()  # PIQP's result.x is a view of solver memory that the next solve overwrites
        if min(z[:N]) < lo or max(z[:N]) > hi:
            a = np.clip(a, lo, hi)
        return a, float(a[0])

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
        self._scores_list = self.calibration_scores.tolist()
        self._n_plus_1 = float(self.calibration_scores.size + 1)
        # The tube MPC's map also yields the qhat column of G.
        M = self._M
        self._M = np.zeros((M.shape[0] + 3 * self._N, 8))
        self._M[: M.shape[0]] = M
        self._M[M.shape[0] :, 3:6] = self._Rq
        self._buf = np.zeros(self._M.shape[0])
        nz, n3 = self._nz, 3 * self._N
        self._c, self._h, self._gq = self._buf[:nz], self._buf[nz : nz + n3], self._buf[nz + n3 :]

    def solve(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> Plan:
        """One MPC step from the state box centre xbar0 = [mu, mu', v] and half-size r0 = [sigma, sigma', 0]."""
        # Written with Python floats and one matmul: this runs every 0.1 s for every ego, and the per-call
        # overhead of small numpy operations would otherwise exceed the solve itself.
        t0 = time.perf_counter_ns()
        vals = self._load_inputs(xbar0, r0, a_prev)
        if vals is None:
            return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite xbar0, r0 or a_prev", t0, None, None)
        d0, _, v0, rd, rdv, rv, _, _ = vals
        x, r = (vals[0], vals[1], vals[2]), (rd, rdv, rv)
        if rd < 0.0 or rdv < 0.0 or rv < 0.0:
            return self._failsafe(PlanStatus.INVALID_INPUT, f"negative half-size r0={list(r)}", t0, x, r)

        # i = 0 rows: each bounds qhat from above (|C| r0 > 0) or is a fixed check (|C| r0 = 0).
        s = self.settings
        q_ub = _INF
        slack = d0 - s.time_gap_s * v0 - s.stop_distance_m
        coef = rd + s.time_gap_s * rv
        if coef > 0.0:
            q_ub = slack / coef
        elif slack < 0.0:
            return self._failsafe(
                PlanStatus.INFEASIBLE_CURRENT_STATE, f"current headway row violated by {-slack:.3g}", t0, x, r
            )
        if rv > 0.0:
            q_ub = min(q_ub, (s.v_max_mps - v0) / rv, (v0 - s.v_min_mps) / rv)
        elif not s.v_min_mps <= v0 <= s.v_max_mps:
            return self._failsafe(
                PlanStatus.INFEASIBLE_CURRENT_STATE,
                f"current speed {v0:.4g} m/s outside [v_min, v_max] = [{s.v_min_mps:g}, {s.v_max_mps:g}]",
                t0,
                x,
                r,
            )

        N = self._N
        np.dot(self._M, self._v, out=self._buf)
        self._G[:, N] = self._gq
        self._xu[N] = q_ub
        status, it, zx = self._run_solver()
        if status != piqp.PIQP_SOLVED:
            st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
            return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it)
        z = zx.tolist()
        total = sum(z)
        if total - total != 0.0:
            return self._failsafe(PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it)
        qhat = z[N]
        if qhat < 0.0:
            plan = self._failsafe(
                PlanStatus.CONTINGENCY_QHAT_NEGATIVE, f"qhat = {qhat:.4g} < 0: no safe tube", t0, x, r, it
            )
            plan.qhat = qhat
            return plan
        accel = zx[:N].copy()  # PIQP's result.x is a view of solver memory that the next solve overwrites
        if min(z[:N]) < self._a_lo or max(z[:N]) > self._a_hi:  # PIQP meets bounds to its tolerance only
            accel = np.clip(accel, self._a_lo, self._a_hi)
        command = float(accel[0])
        # alpha_hat of Prop. 5 by bisection on the sorted scores (the same count as `miscoverage`).
        alpha_hat = 1.0 - bisect_right(self._scores_list, qhat) / self._n_plus_1
        return Plan(
            accel,
            qhat,
            alpha_hat,
            max(0.0, 1.0 - 2.0 * alpha_hat),
            command,
            PlanStatus.SOLVED,
            (time.perf_counter_ns() - t0) * 1e-3,
            it,
            "",
            x,
            r,
            s.dt_s,
        )


class _FixedQuantileMPC(_CondensedTubeMPC):
    """Tube MPC with a given quantile q (Prop. 4); q = 0 with r ignored is the nominal MPC."""

    _qhat_is_decision = False

    def __init__(
        self, settings: MPCSettings, q: float, sorted_scores: FloatArray | None, uses_r: bool
    ) -> None:
        super().__init__(settings)
        self._q = float(q)
        self._scores = sorted_scores
        self._alpha_hat = 1.0 if sorted_scores is None else miscoverage(sorted_scores, self._q)
        self._uses_r = uses_r
        if uses_r:
            self._M[self._nz :, 3:6] = -self._q * self._Rq  # h_u = bb - Hx x0 - q Rq r0

    @property
    def quantile(self) -> float:
        return self._q

    def solve(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> Plan:
        """One MPC step; the tube xbar_i +- q r_i must satisfy C x <= b for i = 0..N, else contingency (a_min)."""
        t0 = time.perf_counter_ns()
        vals = self._load_inputs(xbar0, r0 if self._uses_r else _ZERO3, a_prev)
        if vals is None:
            return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite xbar0, r0 or a_prev", t0, None, None)
        d0, _, v0, rd, rdv, rv, _, _ = vals
        x, r = (vals[0], vals[1], vals[2]), (rd, rdv, rv)
        if rd < 0.0 or rdv < 0.0 or rv < 0.0:
            return self._failsafe(PlanStatus.INVALID_INPUT, f"negative half-size r0={list(r)}", t0, x, r)
        s, q = self.settings, self._q
        for slack, name in (
            (d0 - s.time_gap_s * v0 - s.stop_distance_m - q * (rd + s.time_gap_s * rv), "headway"),
            (s.v_max_mps - v0 - q * rv, "v_max"),
            (v0 - s.v_min_mps - q * rv, "v_min"),
        ):
            if slack < 0.0:
                return self._failsafe(
                    PlanStatus.INFEASIBLE_CURRENT_STATE,
                    f"current {name} row violated by {-slack:.3g} at q = {q:.4g}",
                    t0,
                    x,
                    r,
                )
        np.dot(self._M, self._v, out=self._buf)
        status, it, zx = self._run_solver()
        if status != piqp.PIQP_SOLVED:
            st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
            return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it)
        z = zx.tolist()
        total = sum(z)
        if total - total != 0.0:
            return self._failsafe(PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it)
        accel, command = self._clip(zx, z)
        a_hat = self._alpha_hat
        return Plan(
            accel=accel,
            qhat=q,
            alpha_hat=a_hat,
            safety_lower_bound=max(0.0, 1.0 - 2.0 * a_hat),
            command=command,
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
        super().__init__(settings, q, scores, uses_r=True)
        self.alpha = float(alpha)


class NominalMPC(_FixedQuantileMPC):
    """Certainty-equivalent MPC: uses mu only (r ignored), the baseline that ignores perception uncertainty.

    ``alpha_hat`` is that of qhat = 0 on the calibration scores when given, else 1.0 (nothing certified).
    """

    def __init__(self, settings: MPCSettings, calibration_scores: ArrayLike | None = None) -> None:
        scores = None if calibration_scores is None else _sorted_scores(calibration_scores, "NominalMPC")
        super().__init__(settings, 0.0, scores, uses_r=False)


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
