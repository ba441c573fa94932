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

Two deliberate departures from Prop. 5, on by default (``MPCSettings.qhat_cap``, ``MPCSettings.alpha_floor``;
both None = the paper's exact QP): qhat <= the largest calibration score (beyond it alpha_hat certifies nothing
more, so rewarding qhat there only bought a needlessly large gap), and a first solve with qhat >= q(alpha_floor)
that falls back to the free-qhat QP only when no tube at that level exists: the paper's remark reserves qhat < 0
(the a_min contingency) for "no acceleration trajectory can safely regulate the system", not for a trade of
safety against speed tracking.
"""

from __future__ import annotations

import math
import time
from bisect import bisect_right
from enum import Enum
from typing import Any, Protocol, runtime_checkable

import numpy as np
import piqp
from numpy.typing import ArrayLike, NDArray

from control.plant import prediction_matrices, propagate_tube
from control.settings import MPCSettings
from perception.conformal import conformal_quantile, miscoverage

__all__ = [
    "ConformalTubeMPC",
    "Controller",
    "FixedAlphaTubeMPC",
    "NominalMPC",
    "Plan",
    "PlanStatus",
]

FloatArray = NDArray[np.float64]
_INF = math.inf
_ZERO3 = (0.0, 0.0, 0.0)
_SOLVED = piqp.PIQP_SOLVED
_now_ns = time.perf_counter_ns
_SNAP = 1e-7  # relative distance within which a solved qhat counts as at its upper bound
_FLOOR_FALLBACK = "no tube at q(alpha_floor): solved again with qhat free (paper QP)"


class PlanStatus(str, Enum):
    """Outcome of one MPC step. Only ``SOLVED`` applies the planned acceleration; all others command a_min
    (``STANDSTILL``: a hold at rest, max(a_min, -v / control period))."""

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
    STANDSTILL = "standstill"
    """``safe_tube`` only: the ego stands (v <= standstill_speed_mps) and no safe tube exists, e.g. behind a
    stopped lead closer than d_s: it holds at rest. Not a contingency (the ego is not moving into danger)."""


_SOLVED_STATUS = PlanStatus.SOLVED
_PIQP_STATUS = {
    piqp.PIQP_PRIMAL_INFEASIBLE: PlanStatus.INFEASIBLE,
    piqp.PIQP_DUAL_INFEASIBLE: PlanStatus.UNBOUNDED,
    piqp.PIQP_MAX_ITER_REACHED: PlanStatus.MAX_ITER,
    piqp.PIQP_NUMERICS: PlanStatus.NUMERICS,
}


class Plan:
    """Result of one MPC step.

    A plain ``__slots__`` class rather than a dataclass, so that ``accel`` can be built lazily: the solved path
    hands over its (already copied) Python list and the numpy array is made on first read, which keeps a
    numpy call off the per-step critical path.
    """

    __slots__ = (
        "_accel",
        "qhat",
        "alpha_hat",
        "safety_lower_bound",
        "command",
        "status",
        "solve_time_us",
        "iterations",
        "detail",
        "xbar0",
        "r0",
        "dt_s",
        "floor_active",
        "solves",
        "steps_s",
        "claim_time_gap_s",
        "backup_brake_mps2",
    )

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
    iterations: int
    """PIQP iterations (0 when the solver was not called)."""
    detail: str
    """Human-readable cause for a non-solved status."""
    xbar0: tuple[float, float, float] | None
    """The state box centre this plan was computed from (None for invalid input)."""
    r0: tuple[float, float, float] | None
    dt_s: float
    floor_active: bool
    """True when the plan satisfies the safety floor qhat >= q(alpha_floor) (conformal tube MPC with
    ``alpha_floor`` set); False when the floor is off, or no tube at that level existed and the paper's QP
    (qhat free) decided."""
    solves: int
    """PIQP solves in this step: 1, or 2 when the floor QP had no solution and the paper QP was solved too."""
    steps_s: tuple[float, ...] | None
    """Duration of each planned step, s, when the horizon is not uniform (``safe_tube``: a short first step);
    None: every step is ``dt_s``."""
    claim_time_gap_s: float | None
    """T_s of the hard headway rows d >= d_s + T_s v that the bound 1 - 2 alpha_hat is about, s (``safe_tube``:
    0, the paper's rows; its time gap is a soft policy, not claimed); None: the controller's
    ``settings.time_gap_s`` (the paper's controllers, where the time gap is a hard row)."""
    backup_brake_mps2: float | None
    """``safe_tube``: the backup the bound also covers (a_0 for the first step, then braking at this rate to a stop
    keeps d >= d_s behind any lead braking no harder than ``lead_brake_mps2``, on the box at qhat), m/s^2; None:
    the plan claims no backup (the paper's controllers)."""

    def __init__(
        self,
        accel: ArrayLike,
        qhat: float,
        alpha_hat: float,
        safety_lower_bound: float,
        command: float,
        status: PlanStatus,
        solve_time_us: float,
        iterations: int = 0,
        detail: str = "",
        xbar0: tuple[float, float, float] | None = None,
        r0: tuple[float, float, float] | None = None,
        dt_s: float = 1.0,
        floor_active: bool = False,
        solves: int = 0,
        steps_s: tuple[float, ...] | None = None,
        claim_time_gap_s: float | None = None,
        backup_brake_mps2: float | None = None,
    ) -> None:
        self._accel = accel  # an ndarray, or a list/tuple turned into one on first read of `accel`
        self.qhat = qhat
        self.alpha_hat = alpha_hat
        self.safety_lower_bound = safety_lower_bound
        self.command = command
        self.status = status
        self.solve_time_us = solve_time_us
        self.iterations = iterations
        self.detail = detail
        self.xbar0 = xbar0
        self.r0 = r0
        self.dt_s = dt_s
        self.floor_active = floor_active
        self.solves = solves
        self.steps_s = steps_s
        self.claim_time_gap_s = claim_time_gap_s
        self.backup_brake_mps2 = backup_brake_mps2

    @property
    def accel(self) -> FloatArray:
        """Planned accelerations a_k..a_{k+N-1}, m/s^2 (a_min everywhere unless solved), shape (N,)."""
        a = self._accel
        if type(a) is not np.ndarray:
            a = self._accel = np.array(a, dtype=np.float64)
        return a  # type: ignore[return-value]

    @accel.setter
    def accel(self, value: ArrayLike) -> None:
        self._accel = value

    def __repr__(self) -> str:
        return (
            f"Plan(accel={self.accel!r}, qhat={self.qhat!r}, alpha_hat={self.alpha_hat!r}, "
            f"safety_lower_bound={self.safety_lower_bound!r}, command={self.command!r}, status={self.status!r}, "
            f"solve_time_us={self.solve_time_us!r}, iterations={self.iterations!r}, detail={self.detail!r}, "
            f"dt_s={self.dt_s!r}, floor_active={self.floor_active!r}, solves={self.solves!r})"
        )

    @property
    def ok(self) -> bool:
        return self.status is PlanStatus.SOLVED

    def tube(self) -> tuple[FloatArray, FloatArray]:
        """Centres xbars (N+1, 3) and unit half-sizes rs (N+1, 3) of the planned tube (box: xbars +- qhat rs)."""
        if self.xbar0 is None or self.r0 is None:
            raise ValueError("this plan carries no initial state (invalid input)")
        return propagate_tube(
            self.xbar0, self.r0, self.accel, self.dt_s if self.steps_s is None else self.steps_s
        )


@runtime_checkable
class Controller(Protocol):
    """Anything that turns a state box into a plan.

    ``lead_accel_lo_mps2`` (keyword, optional): a lower bound on the lead's current acceleration from perception
    (e.g. a lead-acceleration box), m/s^2. ``safe_tube`` assumes the harder of it and its own lead braking bound;
    the paper's controllers ignore it (their tube assumes a constant lead speed, Prop. 3).
    """

    def solve(
        self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float, *, lead_accel_lo_mps2: float | None = None
    ) -> Plan: ...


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
        C = np.array([[-1.0, 0.0, s.time_gap_s], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
        b = np.array([-s.stop_distance_m, s.v_max_mps, -s.v_min_mps])
        self._C, self._absC, self._b = C, np.abs(C), b

        # x_i = Phi_i x0 + Gam_i a, r_i = absPow_i r0, i = 0..N (eq. (2), Prop. 3).
        Phi, Gam, absPow = prediction_matrices([dt] * N)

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
        n3 = 3 * N
        self._nz = nz
        P = np.zeros((nz, nz))
        P[:N, :N] = self._Paa
        self._P = np.asfortranarray(P)
        # Every number that changes per step is one affine map of v = [d, dv, v, rd, rdv, rv, a_prev, 1], written
        # by one matmul straight into solver-ready memory: mem = [G column-major (3N nz) | c (nz) | h_u (3N)].
        # G's last column (the qhat column of the tube MPC) is contiguous there, so M's rows are ordered
        # [qhat column (3N, tube MPC only); c; h_u] and the matmul writes mem[3N N:] without any copy.
        self._v = np.zeros(8)
        self._v[7] = 1.0
        # Views kept, not sliced per step: `view[...] = x` skips making a slice and a view (~0.25 us cold each).
        self._v_x, self._v_r = self._v[0:3], self._v[3:6]
        self._mem = np.zeros(n3 * nz + nz + n3)
        self._G = self._mem[: n3 * nz].reshape(nz, n3).T  # Fortran-ordered view, as PIQP wants
        self._G[:, :N] = self._Ga
        self._c = self._mem[n3 * nz : n3 * nz + nz]
        self._h = self._mem[n3 * nz + nz :]
        self._out = self._mem[n3 * N :]
        n_g = n3 if self._qhat_is_decision else 0
        M = np.zeros((n_g + nz + n3, 8))
        if self._qhat_is_decision:
            M[:n3, 3:6] = self._Rq
            M[n3 + N, 7] = -s.rho
        M[n_g : n_g + N, 0:3] = self._Kx
        M[n_g : n_g + N, 6] = self._ka
        M[n_g : n_g + N, 7] = self._kc
        self._h_rows = slice(n_g + nz, n_g + nz + n3)
        M[self._h_rows, 0:3] = -self._Hx
        M[self._h_rows, 7] = self._bb
        self._M = M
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
        ps.preconditioner_reuse_on_update = s.solver_preconditioner_reuse
        ps.verbose = False
        self._is_setup = False

    # -- helpers ---------------------------------------------------------------------------------------------------
    def _load_inputs(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float) -> list[float] | None:
        """Copy the inputs into v and return them as floats; None when any is non-finite. Bad shapes raise."""
        v = self._v
        try:
            if len(xbar0) != 3 or len(r0) != 3:  # type: ignore[arg-type]
                raise ValueError
            self._v_x[...] = xbar0
            self._v_r[...] = r0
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
        solves: int = 0,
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
            solves=solves,
        )

    def _run_solver(self) -> tuple[Any, int, FloatArray]:
        solver = self._solver
        if self._is_setup:
            solver.update(c=self._c, h_u=self._h)  # G and the bounds are constant here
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

    By default with the qhat cap and the safety floor of `MPCSettings` (see the module docstring); at most two
    PIQP solves per step (the second only when the floor QP has no solution), the problem set up once.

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
        s = settings
        scores = _sorted_scores(calibration_scores, "ConformalTubeMPC")
        self.calibration_scores = scores
        self._scores_list = scores.tolist()
        self._n_plus_1 = float(scores.size + 1)
        if s.qhat_cap is None:
            cap = _INF
        elif s.qhat_cap == "max_score":
            cap = float(scores[-1])
        else:
            cap = float(s.qhat_cap)
        self.qhat_cap = cap
        """Upper bound on qhat from ``settings.qhat_cap`` (inf when None)."""
        self.floor_quantile: float | None = None
        """q(alpha_floor), the lower bound on qhat of the first solve; None when ``settings.alpha_floor`` is None."""
        if s.alpha_floor is not None:
            qf = conformal_quantile(scores, s.alpha_floor)
            if not math.isfinite(qf):
                raise ValueError(
                    f"ConformalTubeMPC: alpha_floor={s.alpha_floor!r} gives an infinite quantile with "
                    f"n={scores.size} calibration scores (need n >= {math.ceil(1.0 / s.alpha_floor) - 1}, "
                    "or alpha_floor=None)"
                )
            if qf > cap:
                raise ValueError(
                    f"ConformalTubeMPC: qhat_cap={cap!r} is below the floor q(alpha_floor={s.alpha_floor!r}) = {qf!r}"
                )
            self.floor_quantile = qf
        self._has_floor = self.floor_quantile is not None
        self._q_floor = _INF if self.floor_quantile is None else self.floor_quantile
        self._alpha_floor_hat = miscoverage(scores, self._q_floor)
        self._alpha_cap_hat = miscoverage(scores, cap)
        self._lo_loaded = math.nan  # the qhat lower bound that the solver holds (NaN: none yet)
        self._hot: tuple[Any, ...] | None = None

    def _hot_state(self) -> tuple[Any, ...]:
        """Everything `solve` reads, in one tuple: one attribute load and an unpack instead of ~25 instance-dict
        lookups, which cost most when the caches are cold (the control loop runs rendering and perception
        between two steps). Built at the first solve (after ``setup``, for PIQP's result views)."""
        s, solver = self.settings, self._solver
        res = solver.result
        return (
            self._v,
            self._v_x,
            self._v_r,
            self._M.dot,
            self._out,
            self._xl,
            self._xu,
            self._c,
            self._G,
            self._h,
            self._N,
            solver,
            res.x,  # live views of solver memory (set up once, never reallocated): read after every solve
            res.info,
            (s.time_gap_s, s.stop_distance_m, s.v_max_mps, s.v_min_mps),
            self.qhat_cap,
            self._has_floor,
            self._q_floor,
            self._a_lo,
            self._a_hi,
            self._scores_list,
            self._n_plus_1,
            self._alpha_floor_hat,
            self._alpha_cap_hat,
            s.dt_s,
        )

    def solve(
        self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float, *, lead_accel_lo_mps2: float | None = None
    ) -> Plan:
        """One MPC step from the state box centre xbar0 = [mu, mu', v] and half-size r0 = [sigma, sigma', 0].

        With ``alpha_floor`` set, the QP is first solved with qhat >= q(alpha_floor) and, only when that is
        infeasible (or the i = 0 rows already bound qhat below the floor), again with qhat free (Prop. 5);
        ``plan.floor_active`` says whether the floor held, ``plan.solves`` how many PIQP solves the step took.
        ``lead_accel_lo_mps2`` is ignored (the paper's tube assumes a constant lead speed).
        """
        # Written with Python floats, one matmul and no helper calls on the solved path: this runs every 0.1 s
        # for every ego, and the per-call overhead of small numpy operations would otherwise rival the solve.
        t0 = _now_ns()
        hot = self._hot
        if hot is None:  # first call: PIQP `setup` (the tube numbers of this first state), then the hot tuple
            return self._first_solve(xbar0, r0, a_prev, t0)
        (v, v_x, v_r, mdot, out, xl, xu, c, G, h, N, solver, res_x, info, row0, cap, has_floor, q_floor, a_lo,
         a_hi, scores, n1, alpha_floor_hat, alpha_cap_hat, dt) = hot  # fmt: skip
        try:
            if len(xbar0) != 3 or len(r0) != 3:  # type: ignore[arg-type]
                raise ValueError
            v_x[...] = xbar0
            v_r[...] = r0
        except (TypeError, ValueError):
            raise ValueError(
                f"xbar0 and r0 must have shape (3,), got {np.shape(xbar0)} and {np.shape(r0)}"
            ) from None
        v[6] = a_prev
        d0, dv0, v0, rd, rdv, rv, ap, _ = v.tolist()
        total = d0 + dv0 + v0 + rd + rdv + rv + ap
        if total - total != 0.0:  # NaN or inf somewhere (or a sum beyond 1e308): not a usable state
            return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite xbar0, r0 or a_prev", t0, None, None)
        x, r = (d0, dv0, v0), (rd, rdv, rv)
        if rd < 0.0 or rdv < 0.0 or rv < 0.0:
            return self._failsafe(PlanStatus.INVALID_INPUT, f"negative half-size r0={list(r)}", t0, x, r)

        # i = 0 rows: each bounds qhat from above (|C| r0 > 0) or is a fixed check (|C| r0 = 0). q_hi starts at
        # the cap (inf without one).
        q_hi = cap
        ts, ds, v_max, v_min = row0
        slack = d0 - ts * v0 - ds
        coef = rd + ts * rv
        if coef > 0.0:
            if slack < q_hi * coef:
                q_hi = slack / coef
        elif slack < 0.0:
            return self._failsafe(
                PlanStatus.INFEASIBLE_CURRENT_STATE, f"current headway row violated by {-slack:.3g}", t0, x, r
            )
        if rv > 0.0:
            q_hi = min(q_hi, (v_max - v0) / rv, (v0 - v_min) / rv)
        elif not v_min <= v0 <= v_max:
            return self._failsafe(
                PlanStatus.INFEASIBLE_CURRENT_STATE,
                f"current speed {v0:.4g} m/s outside [v_min, v_max] = [{v_min:g}, {v_max:g}]",
                t0,
                x,
                r,
            )

        mdot(v, out)  # the qhat column of G, c and h_u, in place
        xu[N] = q_hi
        # The floor is tried unless the i = 0 rows already rule it out (no solve needed to see that).
        floor_active = has_floor and q_floor <= q_hi
        lo = q_floor if floor_active else -_INF
        # update(P, c, A, b, G, h_l, h_u, x_l, x_u) positionally: pybind parses keywords ~0.5 us slower.
        if lo != self._lo_loaded:
            xl[N] = self._lo_loaded = lo
            solver.update(None, c, None, None, G, None, h, xl, xu)
        else:
            solver.update(None, c, None, None, G, None, h, None, xu)
        status = solver.solve()
        solves = 1
        if status != _SOLVED:
            if floor_active:
                # No tube at the floor's level (or the solver could not find one): the paper's QP, qhat free.
                it0 = info.iter
                floor_active, lo = False, -_INF
                xl[N] = self._lo_loaded = lo
                solver.update(x_l=xl)
                status = solver.solve()
                solves = 2
                it = it0 + info.iter
            else:
                it = info.iter
            if status != _SOLVED:
                st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
                return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it, solves)
        else:
            it = info.iter
        z = res_x.tolist()
        total = sum(z)
        if total - total != 0.0:
            return self._failsafe(PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it, solves)
        # qhat inside its bounds: PIQP meets them to its tolerance only, and alpha_hat is a step function of
        # qhat (a qhat 1e-12 below a cap at the largest score would lose that score).
        qhat = z[N]
        # |q| written out: a builtin call per step costs more than the branch when the caches are cold. The
        # first test is also true above q_hi and false for q_hi = inf.
        if q_hi - qhat < _SNAP * (1.0 + (q_hi if q_hi > 0.0 else -q_hi)):
            qhat = q_hi
        elif qhat - lo < _SNAP * (1.0 + (lo if lo > 0.0 else -lo)):  # also true below lo; false for lo = -inf
            qhat = lo
        if qhat < 0.0:
            plan = self._failsafe(
                PlanStatus.CONTINGENCY_QHAT_NEGATIVE,
                f"qhat = {qhat:.4g} < 0: no safe tube",
                t0,
                x,
                r,
                it,
                solves,
            )
            plan.qhat = qhat
            return plan
        del z[N]
        for ai in z:  # PIQP meets bounds to its tolerance only (z is finite here)
            if ai < a_lo or ai > a_hi:
                z = [a_lo if ai < a_lo else a_hi if ai > a_hi else ai for ai in z]
                break
        # alpha_hat of Prop. 5: the same count as `miscoverage`, known in advance at the floor and at the cap
        # (where most plans sit), else by bisection on the sorted scores.
        if qhat == q_floor:
            alpha_hat = alpha_floor_hat
        elif qhat == cap:
            alpha_hat = alpha_cap_hat
        else:
            alpha_hat = 1.0 - bisect_right(scores, qhat) / n1
        bound = 1.0 - 2.0 * alpha_hat
        return Plan(
            z,  # a list copied out of PIQP's result.x (solver memory); `Plan.accel` makes the array on first read
            qhat,
            alpha_hat,
            bound if bound > 0.0 else 0.0,
            z[0],
            _SOLVED_STATUS,
            (_now_ns() - t0) * 1e-3,
            it,
            "" if solves == 1 else _FLOOR_FALLBACK,
            x,
            r,
            dt,
            floor_active,
            solves,
        )

    def _first_solve(self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float, t0: int) -> Plan:
        """PIQP `setup` with this state's numbers (zeros for an unusable state), then the regular step."""
        vals = self._load_inputs(xbar0, r0, a_prev)  # raises on bad shapes, like `solve`
        if vals is not None:
            self._M.dot(self._v, self._out)
        self._xu[self._N] = self.qhat_cap
        self._xl[self._N] = self._lo_loaded = -_INF
        self._solver.setup(P=self._P, c=self._c, G=self._G, h_u=self._h, x_l=self._xl, x_u=self._xu)
        self._is_setup = True
        self._hot = self._hot_state()
        plan = self.solve(xbar0, r0, a_prev)
        plan.solve_time_us = (_now_ns() - t0) * 1e-3
        return plan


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
            self._M[self._h_rows, 3:6] = -self._q * self._Rq  # h_u = bb - Hx x0 - q Rq r0

    @property
    def quantile(self) -> float:
        return self._q

    def solve(
        self, xbar0: ArrayLike, r0: ArrayLike, a_prev: float, *, lead_accel_lo_mps2: float | None = None
    ) -> Plan:
        """One MPC step; the tube xbar_i +- q r_i must satisfy C x <= b for i = 0..N, else contingency (a_min).
        ``lead_accel_lo_mps2`` is ignored (constant-lead-speed tube)."""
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
        np.dot(self._M, self._v, out=self._out)
        status, it, zx = self._run_solver()
        if status != piqp.PIQP_SOLVED:
            st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
            return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it, 1)
        z = zx.tolist()
        total = sum(z)
        if total - total != 0.0:
            return self._failsafe(PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it, 1)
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
            solves=1,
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
