"""The product's default controller ``safe_tube``: the conformal tube MPC of Prop. 5 with a braking-lead backup
plan, comfort limits and a constant time gap. A departure from the paper, on purpose (docs/controller.md).

One QP, set up once and updated every step:

- **a_0**, applied for one control period T_c (the caller's step, 0.1 s): within the comfort limits
  (``comfort_brake_mps2`` <= a_0 <= ``comfort_accel_max_mps2``) and the jerk limit |a_0 - a_prev| <= j T_c; the
  lower limits are soft (slack at ``slack_weight`` per m/s^2), so a_0 brakes harder or faster only when no
  comfortable first move leaves a safe tube.
- **Nominal plan** a_1..a_N (dt each): the paper's tube and cost, the tube's headway rows about a lead at the
  box's lower corner that brakes at ``lead_brake_mps2`` from now on and stops, and never reverses (in place of
  eq. (2)'s lead at constant speed; its travel bounded by a tangent, `_lead_terms`: data, so still the same QP):
  the plan as planned keeps d_s whenever the box holds at qhat and the lead brakes no harder, so Prop. 5's bound
  is the bound of that claim. The same comfort limits, plus a
  constant-time-gap policy: the point estimate should keep d >= d_s + T_s v
  (``time_gap_s``), a soft row per node whose violation costs ``gap_weight`` per m. Soft, because a gap shorter
  than the policy (a cut-in, the start) is a reason to open it comfortably, not an emergency. The cost and these
  rows are about the point estimate (``nominal_xbar0``), every hard row about the box.
- **Backup** (one row): after a_0 the ego must be able to brake at ``backup_brake_mps2`` to a stop at least
  d_s (plus the tube's margin) behind a lead that brakes at ``lead_brake_mps2`` from now on and stops (it does
  not reverse), at the worst corner of the conformal box. The stopping distances are linearised (tangent / chord:
  conservative), so the row is data and the problem stays a QP. Never applied as such, but its feasibility at
  every step means the ego can always stop behind a lead that brakes as hard as allowed: RSS's safe longitudinal
  distance with response time T_c, on the conformal box (docs/controller.md derives it and compares).
- **Safety floor** as an exact penalty (``floor_weight``): one solve, qhat below q(alpha_floor) only where no
  tube at the floor exists; qhat < 0 is the paper's a_min contingency.
- **Standstill** is its own status: an ego at rest (v <= ``standstill_speed_mps``) without a safe tube holds, with
  status ``standstill``, not a contingency.

Solved fast: a small QP (a_0..a_N, qhat; the paper QP's size) or the comfortable QP (slacks at 0) decides a
step when its optimum is provably the full QP's (`_init_comfort_qps`); emergencies go to the full QP, which a
certified KKT solve of a recently optimal active set decides where it can (`_active_set_solve`), PIQP otherwise.

Plan contract as `ConformalTubeMPC`: ``plan.accel`` is the nominal plan [a_0, a_1..a_N] with durations
``plan.steps_s`` = (T_c, dt, ..., dt); every non-solved status commands a_min, except ``standstill``, which holds
the ego at rest with max(a_min, -v / T_c).
"""

from __future__ import annotations

import math
import operator
import time
from bisect import bisect_right
from dataclasses import dataclass
from typing import Any

import numpy as np
import piqp
from numpy.typing import ArrayLike, NDArray

from control.plant import prediction_matrices
from control.settings import MPCSettings
from control.tube_mpc import _PIQP_STATUS, Plan, PlanStatus, _sorted_scores
from perception.conformal import conformal_quantile, miscoverage

__all__ = ["SafeTubeMPC", "SafeTubeSettings"]

FloatArray = NDArray[np.float64]
_INF = math.inf
_now_ns = time.perf_counter_ns
_mul = operator.mul
_SOLVED = piqp.PIQP_SOLVED
_SOLVED_STATUS = PlanStatus.SOLVED
_SNAP = 1e-7
_AT_LIMIT = 1e-9
"""m/s^2: a planned acceleration this close to the comfort braking limit is on it (`SafeTubeMPC.solve`)."""
_FLOOR_FALLBACK = "no tube at q(alpha_floor): qhat below the floor (exact penalty)"
_NV = 10
"""Length of the per-step number vector v = [d, dv, v, rd, rdv, rv, a_prev, 1, m_d, m_dv] (`SafeTubeMPC`)."""
_HOLD_STATUSES = frozenset(
    {PlanStatus.CONTINGENCY_QHAT_NEGATIVE, PlanStatus.INFEASIBLE, PlanStatus.INFEASIBLE_CURRENT_STATE}
)


@dataclass(frozen=True)
class SafeTubeSettings(MPCSettings):
    """Settings of ``safe_tube``: every `MPCSettings` field (defaults changed where noted) plus the comfort,
    braking-lead and standstill fields. Validated on construction (ValueError names the field)."""

    dt_s: float = 0.9
    """Duration of each planned step after the first control period, s (the paper: 1.0). With ``horizon_steps``
    it sets the horizon's end t_N = T_c + N dt = 1.9 s (see there)."""
    horizon_steps: int = 2
    """Steps N of dt after the first control period (the paper: 3 x 1 s). The nominal tube's headway rows keep
    d_s behind a lead braking at ``lead_brake_mps2`` up to t_N, so steady following needs at least
    d_s + e(t_N) + the tube's margin (e: the braking lead's shortfall against eq. (2)). With 3 x 1 s (3.1 s)
    e alone is 37 m at 20 m/s and 32 m at 15 m/s: 2.35 s and 2.8 s, outside ISO 15622's 2.2 s; with
    2 x 0.9 s (1.9 s) it is 14.4 m and the time-gap policy sets the gap. The backup row covers the whole
    stop, so the horizon need not (docs/controller.md, "The open-loop claim")."""
    time_gap_s: float = 1.4
    """Time-gap policy T_s of the nominal branch, s (paper: 0, as a hard row): the point estimate keeps
    d >= d_s + T_s v, softly (``gap_weight``); the hard rows stay the paper's d >= d_s + qhat sigma. Following a
    lead below the set speed the ego settles at d_s + T_s v, or where the backup row needs more: (d_s + T_s v) / v
    is inside ISO 15622's 0.8-2.2 s above 12.5 m/s (2.07 s at 15 m/s, 1.9 s at 20 m/s); below that the standstill
    distance d_s dominates. (1.5 s put 15 m/s at 2.17 s, on the band's edge.)"""
    gap_weight: float = 200.0
    """Cost per m (per node) of a tube centre closer than d_s + T_s v; a tenth of it per m^2 on top."""
    lead_brake_mps2: float = -8.0
    """Hardest braking of the lead in the backup branch, m/s^2 (< 0): a hard emergency stop on dry asphalt (the
    ABS limit is about -9)."""
    backup_brake_mps2: float = -5.0
    """Braking of the ego in the backup, m/s^2 (in [max(a_min, lead_brake), 0)): less than a_min on purpose, so
    the ego starts braking beyond comfort while a_min still has a reserve (for perception lag and the jerk of
    getting there) instead of jumping to a_min late."""
    comfort_accel_max_mps2: float = 2.0
    """Highest acceleration, m/s^2 (hard; ISO 15622: 2 m/s^2 above 20 m/s)."""
    comfort_brake_mps2: float = -3.5
    """Service braking limit of a_0 and the nominal branch, m/s^2 (< 0; soft: beyond it down to a_min only when
    the safety rows need it)."""
    jerk_max_mps3: float = 2.5
    """Largest rate of change of the applied acceleration, m/s^3 (braking side soft, like the braking limit)."""
    control_period_s: float = 0.1
    """How long a_0 is applied before the next solve, s (the SUMO step): the first step of the horizon."""
    floor_weight: float = 1.0e5
    """Cost per unit of qhat below the safety floor q(alpha_floor) (an exact penalty, above ``slack_weight``:
    the QP gives up comfort before it gives up the floor). One solve replaces ConformalTubeMPC's two-stage floor:
    qhat < floor only where no tube at the floor exists (or it would cost more than this per unit)."""
    slack_weight: float = 1.0e4
    """Cost per m/s^2 of braking beyond the comfort limit or of exceeding the jerk limit: an exact penalty, large
    against the reward rho qhat, so the slack is zero whenever a comfortable plan keeps the tube safe."""
    standstill_speed_mps: float = 0.1
    """At or below this ego speed a step without a safe tube is a standstill hold, not a contingency, m/s."""

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("lead_brake_mps2", "comfort_brake_mps2"):
            v = getattr(self, name)
            if not v < 0.0:
                raise ValueError(f"SafeTubeSettings.{name} must be < 0, got {v!r}")
        for name in ("jerk_max_mps3", "control_period_s", "slack_weight", "gap_weight", "floor_weight"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"SafeTubeSettings.{name} must be > 0, got {getattr(self, name)!r}")
        if self.standstill_speed_mps < 0.0:
            raise ValueError(
                f"SafeTubeSettings.standstill_speed_mps must be >= 0, got {self.standstill_speed_mps!r}"
            )
        if not max(self.a_min_mps2, self.lead_brake_mps2) <= self.backup_brake_mps2 < 0.0:
            raise ValueError(
                "SafeTubeSettings.backup_brake_mps2 must be in [max(a_min_mps2, lead_brake_mps2), 0) (the backup "
                f"brakes no harder than the lead may: docs/controller.md), got {self.backup_brake_mps2!r}"
            )
        if self.v_min_mps < 0.0:
            raise ValueError(
                f"SafeTubeSettings.v_min_mps must be >= 0 (the ego does not reverse), got {self.v_min_mps!r}"
            )
        if not self.a_min_mps2 <= self.comfort_brake_mps2:
            raise ValueError(
                "SafeTubeSettings.comfort_brake_mps2 must be >= a_min_mps2 (braking beyond comfort stops at "
                f"a_min), got {self.comfort_brake_mps2!r} < {self.a_min_mps2!r}"
            )
        if not 0.0 <= self.comfort_accel_max_mps2 <= self.a_max_mps2:
            raise ValueError(
                "SafeTubeSettings.comfort_accel_max_mps2 must be in [0, a_max_mps2], "
                f"got {self.comfort_accel_max_mps2!r} (a_max_mps2 = {self.a_max_mps2!r})"
            )
        if self.qhat_cap is None:
            raise ValueError(
                "SafeTubeSettings.qhat_cap must not be None: the braking-lead rows are evaluated at the largest "
                "qhat allowed, which must be finite"
            )
        if self.lead_accel_min_mps2 is not None:
            raise ValueError(
                "SafeTubeSettings.lead_accel_min_mps2 must be None: safe_tube bounds the lead by lead_brake_mps2 "
                f"(a lead that stops), got {self.lead_accel_min_mps2!r}"
            )


def _lead_terms(
    v_lead: float, rdv: float, q_t: float, bl: float, times: tuple[float, ...]
) -> tuple[list[float], list[float]]:
    """How the nominal tube's headway rows at ``times`` depart from eq. (2)'s constant-speed lead: per node, the
    change of the row's right-hand side (m) and of its qhat coefficient (m per unit of qhat).

    The lead at the box's lower corner drives at u(q) = v_lead - q rdv (v_lead: the box centre's lead speed), brakes
    at -bl from now on and stops; it does not reverse. Its travel T(u) = u t - e(u, t) (e:
    `control.plant.lead_stop_shortfall`) is convex and non-decreasing in u, so the tangent at u_t = max(0,
    v_lead - q_t rdv) bounds it from below for every q (and by 0 for u < 0): a row linear in qhat, exact at q_t
    (the floor, where plans sit) and, wherever u_t >= bl t, exact for every q (the lead still brakes at t: the
    slope is t, eq. (2)'s). Where the lower corner's lead would stand or reverse, the row has it stand; eq. (2)'s
    slope t there modelled a lead driving backwards (a stop without end behind a slow phantom: docs/controller.md).
    Inlined arithmetic: it runs every step."""
    u = v_lead - q_t * rdv
    if u < 0.0:
        u = 0.0
    dh: list[float] = []
    dq: list[float] = []
    for t in times:
        if u >= bl * t:  # still braking at t: T is linear in u here, the row is eq. (2)'s less |b| t^2 / 2
            dh.append(-0.5 * bl * t * t)
            dq.append(0.0)
        else:  # T(u) = u^2 / (2 bl), slope u / bl
            s = u / bl
            dh.append(0.5 * u * u / bl + s * (v_lead - u) - v_lead * t)
            dq.append(rdv * (s - t))
    return dh, dq


class SafeTubeMPC:
    """The default controller (see the module docstring): one PIQP problem set up once, updated every step.

    Decisions z = [a_0, a_1..a_N, qhat, s_brake, s_up, g_2..g_{N+1}, s_q]. Nodes k = 0..N+1 at t = 0, T_c,
    T_c + dt, ... Rows: nominal tube rows (headway d >= d_s, v_max, v_min, each with qhat's margin) at
    k = 1..N+1, the headway rows about the braking lead at the box's lower corner (`_lead_terms`); one backup
    row; time-gap rows on the point estimate d_k - T_s v_k >= d_s - g_k; a_i + s_brake >= comfort_brake (i = 0..N);
    a_0 - a_prev >= -j T_c - s_brake; a_0 - a_prev <= j T_c + s_up; qhat + s_q >= q(alpha_floor).

    Example:
        >>> import numpy as np
        >>> scores = np.sort(np.abs(np.random.default_rng(0).standard_normal(1000)))
        >>> mpc = SafeTubeMPC(SafeTubeSettings(), scores)
        >>> plan = mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], a_prev=0.0)
        >>> plan.status.value, plan.qhat > 0, abs(plan.command) <= 0.25 + 1e-9, plan.steps_s
        ('solved', True, True, (0.1, 0.9, 0.9))
    """

    plans_on_point_estimate = True
    """``solve`` takes ``nominal_xbar0``: its nominal branch plans on the best point estimate, its hard rows on
    the box (the loop passes `cosim.providers.Perception.point`)."""

    def __init__(self, settings: SafeTubeSettings, calibration_scores: ArrayLike) -> None:
        if not isinstance(settings, SafeTubeSettings):
            raise ValueError(f"settings must be a SafeTubeSettings, got {type(settings).__name__}")
        self.settings = s = settings
        # scipy.linalg costs 0.2-0.3 s to import: only a process that builds this controller pays it (a study's
        # parent, which only validates scenario files, does not); numpy's solve costs 5-8 us more per call
        from scipy.linalg.lapack import dgesv

        self._dgesv = dgesv
        scores = _sorted_scores(calibration_scores, "SafeTubeMPC")
        self.calibration_scores = scores
        self._scores_list = scores.tolist()
        self._n1 = float(scores.size + 1)
        cap = float(scores[-1]) if s.qhat_cap == "max_score" else float(s.qhat_cap)  # type: ignore[arg-type]
        self.qhat_cap = cap
        self.floor_quantile: float | None = None
        if s.alpha_floor is not None:
            qf = conformal_quantile(scores, s.alpha_floor)
            if not math.isfinite(qf):
                raise ValueError(
                    f"SafeTubeMPC: alpha_floor={s.alpha_floor!r} gives an infinite quantile with n={scores.size} "
                    f"calibration scores (need n >= {math.ceil(1.0 / s.alpha_floor) - 1}, or alpha_floor=None)"
                )
            if qf > cap:
                raise ValueError(
                    f"SafeTubeMPC: qhat_cap={cap!r} is below q(alpha_floor={s.alpha_floor!r}) = {qf!r}"
                )
            self.floor_quantile = qf
        self._q_floor = _INF if self.floor_quantile is None else self.floor_quantile
        self._q_tangent = 0.0 if self.floor_quantile is None else max(0.0, self.floor_quantile)
        """qhat at which the lead's stopping distance is linearised (the floor: where plans usually sit)."""
        self._alpha_floor_hat = miscoverage(scores, self._q_floor)
        self._alpha_cap_hat = miscoverage(scores, cap)

        N, dt, tc = s.horizon_steps, s.dt_s, s.control_period_s
        self._N = N
        self.steps_s = (tc,) + (dt,) * N
        """Durations of the planned steps, s: the control period, then N steps of dt."""
        K = N + 1  # steps per branch; nodes 0..K
        self._node_times = (tc,) + tuple(tc + k * dt for k in range(1, N + 1))
        """t_k of nodes 1..K, s: where the nominal tube's headway rows are tightened by the braking lead."""
        Phi, Gam, absPow = prediction_matrices(self.steps_s)
        # Variable layout: z = [a_0..a_N, qhat, s_brake, s_up, g_2..g_K, s_q].
        iq = K
        isb, isu = iq + 1, iq + 2
        ig = iq + 3  # g_2..g_K: time-gap slacks per node (node 1 is one control period ahead: not a target)
        isq = ig + N  # s_q: how far qhat lies below the floor q(alpha_floor)
        nz = isq + 1
        has_floor = self.floor_quantile is not None
        self._nz, self._iq, self._isb, self._isu, self._isq = nz, iq, isb, isu, isq
        sel = np.zeros((K, nz))
        sel[:, :K] = np.eye(K)
        Gn = [Gam[k] @ sel for k in range(K + 1)]  # (3, nz) per node

        C = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])  # hard rows: the paper's T_s = 0
        b = np.array([-s.stop_distance_m, s.v_max_mps, -s.v_min_mps])
        absC = np.abs(C)
        rows_G, rows_R, rows_H, rows_b = [], [], [], []  # G z + qhat R r0 <= b - H x0
        for k in range(1, K + 1):  # nominal tube rows
            rows_G.append(C @ Gn[k])
            rows_R.append(absC @ absPow[k])
            rows_H.append(C @ Phi[k])
            rows_b.append(b)
        # The backup row (one): written per step from the state (`_backup_row`); a placeholder here.
        self._row_backup = sum(g.shape[0] for g in rows_G)
        rows_G.append(np.zeros((1, nz)))
        rows_R.append(np.zeros((1, 3)))
        rows_H.append(np.zeros((1, 3)))
        rows_b.append(np.zeros(1))
        cg = np.array([[-1.0, 0.0, s.time_gap_s]])  # time-gap policy on the tube centre, soft: - g_k
        for k in range(2, K + 1):
            gk = cg @ Gn[k]
            gk[0, ig + k - 2] = -1.0
            rows_G.append(gk)
            rows_R.append(np.zeros((1, 3)))
            rows_H.append(cg @ Phi[k])
            rows_b.append(np.array([-s.stop_distance_m]))
        Gt, Rq, Hx, bt = np.vstack(rows_G), np.vstack(rows_R), np.vstack(rows_H), np.concatenate(rows_b)
        nt = Gt.shape[0]
        # comfort rows: -a_i - s_brake <= -comfort_brake (i = 0..N); jerk rows on a_0; floor row -qhat - s_q
        Gc = np.zeros((K + 2 + has_floor, nz))
        Gc[:K, :K] = -np.eye(K)
        Gc[:K, isb] = -1.0
        Gc[K, 0], Gc[K, isb] = -1.0, -1.0  # -(a_0 - a_prev) - s_brake <= j T_c
        Gc[K + 1, 0], Gc[K + 1, isu] = 1.0, -1.0  # a_0 - a_prev - s_up <= j T_c
        if has_floor:
            Gc[K + 2, iq], Gc[K + 2, isq] = -1.0, -1.0  # qhat + s_q >= q(alpha_floor)
        G = np.vstack([Gt, Gc])
        m = G.shape[0]
        self._m, self._nt = m, nt
        self._G = np.asfortranarray(G)
        self._gq = self._G[:nt, iq]  # a view into G's qhat column (Fortran order: contiguous)

        # Cost (nominal branch): sum_i w_i (r1 a_i^2 + r2 (a_i - a_{i-1})^2) + sum_k w_k x_k' Q x_k terms, with
        # w = step / dt (the short first step weighs T_c / dt), - rho qhat, + slack_weight (s_b + s_u) + tiny s^2.
        Q = np.diag([0.0, s.q1, s.q2])
        xs = np.array([0.0, 0.0, s.v_set_mps])
        w = np.array(self.steps_s) / dt
        D = np.eye(K) - np.eye(K, k=-1)
        Hn = s.r1 * np.diag(w) + s.r2 * D.T @ D
        Kx = np.zeros((K, 3))
        kc = np.zeros(K)
        for k in range(1, K + 1):
            Gk = Gam[k]
            Hn += w[k - 1] * Gk.T @ Q @ Gk
            Kx += 2.0 * w[k - 1] * Gk.T @ Q @ Phi[k]
            kc -= 2.0 * w[k - 1] * Gk.T @ Q @ xs
        P = np.zeros((nz, nz))
        P[:K, :K] = 2.0 * Hn
        P[isb, isb] = P[isu, isu] = 1e-6 * s.slack_weight
        P[ig:isq, ig:isq] = 0.2 * s.gap_weight * np.eye(N)
        self._P = np.asfortranarray(P)

        # Per-step numbers as affine maps of v = [d, dv, v, rd, rdv, rv, a_prev, 1, m_d, m_dv]: (d, dv) the box
        # centre (the hard rows' state), (m_d, m_dv) how far the point estimate lies from it: the nominal branch
        # (cost, time-gap rows) plans on the point estimate (d + m_d, dv + m_dv).
        self._v = np.zeros(_NV)
        self._v[7] = 1.0
        Mg = np.zeros((nt, _NV))
        Mg[:, 3:6] = Rq
        Mc = np.zeros((nz, _NV))
        Mc[:K, 0:3] = Kx
        Mc[:K, 8:10] = Kx[:, 0:2]
        Mc[0, 6] = -2.0 * s.r2
        Mc[:K, 7] = kc
        Mc[iq, 7] = -s.rho
        Mc[isb, 7] = Mc[isu, 7] = s.slack_weight
        Mc[ig:isq, 7] = s.gap_weight
        Mc[isq, 7] = s.floor_weight
        Mh = np.zeros((m, _NV))
        Mh[:nt, 0:3] = -Hx
        Mh[:nt, 7] = bt
        gr = slice(self._row_backup + 1, nt)  # the time-gap rows: on the point estimate
        Mh[gr, 8:10] = -Hx[gr, 0:2]
        Mh[nt : nt + K, 7] = -s.comfort_brake_mps2
        jt = s.jerk_max_mps3 * tc
        Mh[nt + K, 6], Mh[nt + K, 7] = -1.0, jt
        Mh[nt + K + 1, 6], Mh[nt + K + 1, 7] = 1.0, jt
        if has_floor:
            Mh[nt + K + 2, 7] = -self._q_floor
        self._Mg, self._Mc, self._Mh = Mg, Mc, Mh
        self._c = np.zeros(nz)
        self._h = np.zeros(m)
        self._xl = np.array([s.a_min_mps2] * K + [-_INF, 0.0, 0.0] + [0.0] * (N + 1))
        slack_max = s.comfort_accel_max_mps2 - s.a_min_mps2
        self._xu = np.array(
            [s.comfort_accel_max_mps2] * K
            + [cap, slack_max, slack_max]
            + [_INF] * N
            + [_INF if has_floor else 0.0]
        )
        self._fail_accel = np.full(K, s.a_min_mps2)
        self._fail_accel.flags.writeable = False

        self._solver = self._new_solver()
        self._is_setup = False
        self._init_comfort_qps(Phi, Gn, absPow, Hn, Kx, kc)
        self._init_active_sets()
        self.last_backup_margin_m = math.nan
        """Headway left at the end of the backup stop of the last solved plan (lead braking as hard as allowed, the
        ego braking at backup_brake after a_0), minus d_s and the tube's margin, m (>= 0: the backup is safe)."""

    def _new_solver(self) -> Any:
        s = self.settings
        solver = piqp.DenseSolver()
        ps = solver.settings
        ps.max_iter = s.solver_max_iter
        ps.eps_abs = s.solver_eps_abs
        ps.eps_rel = s.solver_eps_rel
        ps.preconditioner_iter = s.solver_preconditioner_iter
        ps.preconditioner_reuse_on_update = s.solver_preconditioner_reuse
        ps.verbose = False
        return solver

    def _init_comfort_qps(
        self, Phi: Any, Gn: list[FloatArray], absPow: Any, Hn: FloatArray,
        Kx: FloatArray, kc: FloatArray,
    ) -> None:  # fmt: skip
        """The comfortable QPs: the full QP with its three exact-penalty slacks (s_brake, s_up, s_q) at 0.

        Every row a slack enters is then a bound (a_i >= comfort_brake, a_0 within the jerk limits of a_prev,
        qhat >= q(alpha_floor)), and the node-1 speed rows are bounds on a_0 too. The *comfortable* QP keeps
        the other rows: 2N + 2 variables z1 = [a_0..a_N, g_2..g_K, qhat] and 4N + 2 rows (headway k = 1..K,
        speed k = 2..K, backup, time gap) instead of 3N + 5 and 6N + 5. The *small* QP also leaves out the
        backup and time-gap rows (and the g_k): N + 2 variables [a_0..a_N, qhat], 3N + 1 rows, the size of the
        paper's QP. Most steps outside emergencies need no slack, and most steps keep the backup and the time
        gap with room to spare. There the small QP's optimum, if it satisfies the rows it left out, is the
        comfortable QP's (with g = 0: a relaxation whose optimum is feasible is optimal), and the comfortable
        QP's optimum with its bound multipliers is a KKT point of the full QP whenever each slack's multipliers
        stay within its weight (`_comfort`): then it is the full QP's optimum. Otherwise the next larger QP
        decides. Exact: the plan is the full QP's (to the solver's tolerance) whichever QP decided."""
        self._qp_arrays = [
            self._build_comfort_qp(Phi, Gn, absPow, Hn, Kx, kc, small) for small in (True, False)
        ]
        self._hot: tuple[Any, ...] | None = None
        self._level = 0
        self._wait = 0
        self._backoff = 1
        self._it = 0
        self._decided_by = -1
        """Which QP decided the last step: 0 the small, 1 the comfortable, 2 the full QP (-1: none yet)."""
        self._last_z: list[float] | None = None
        self._z_full = np.zeros(self._nz)
        self._last: tuple[float, ...] | None = None
        """(d, dv, v, rd, rdv, rv, a_prev, brake, m_d, m_dv) of the last step, for `qp_data`."""

    def _build_comfort_qp(
        self, Phi: Any, Gn: list[FloatArray], absPow: Any, Hn: FloatArray,
        Kx: FloatArray, kc: FloatArray, small: bool,
    ) -> dict[str, Any]:  # fmt: skip
        s = self.settings
        N = self._N
        K = N + 1
        n_g = 0 if small else N
        n = K + n_g + 1  # qhat last: its column of G sits right before c in memory (one matmul writes both)
        rows_G, rows_R, rows_H, rows_b = [], [], [], []
        cd = np.array([[-1.0, 0.0, 0.0]])
        for k in range(1, K + 1):  # headway tube rows
            rows_G.append(cd @ Gn[k][:, :K])
            rows_R.append(np.abs(cd) @ absPow[k])
            rows_H.append(cd @ Phi[k])
            rows_b.append([-s.stop_distance_m])
        cv = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
        for k in range(2, K + 1):  # speed rows from node 2 on (node 1: bounds on a_0)
            rows_G.append(cv @ Gn[k][:, :K])
            rows_R.append(np.abs(cv) @ absPow[k])
            rows_H.append(cv @ Phi[k])
            rows_b.append([s.v_max_mps, -s.v_min_mps])
        rb = -1
        if not small:
            rb = sum(g.shape[0] for g in rows_G)
            rows_G.append(np.zeros((1, K)))  # the backup row: written per step
            rows_R.append(np.zeros((1, 3)))
            rows_H.append(np.zeros((1, 3)))
            rows_b.append([0.0])
        cg = np.array([[-1.0, 0.0, s.time_gap_s]])
        gap_G = [cg @ Gn[k][:, :K] for k in range(2, K + 1)]
        gap_H = [cg @ Phi[k] for k in range(2, K + 1)]
        if not small:
            rows_G += gap_G
            rows_R += [np.zeros((1, 3))] * N
            rows_H += gap_H
            rows_b += [[-s.stop_distance_m]] * N
        Ga, Rq, Hx = np.vstack(rows_G), np.vstack(rows_R), np.vstack(rows_H)
        bt = np.concatenate([np.asarray(b, dtype=np.float64) for b in rows_b])
        m = Ga.shape[0]
        n_extra = N if small else 0  # the small QP: the time-gap rows' right-hand sides, for the check
        # memory: [G column-major (m x n) | c (n) | h (m) | extra]; M v writes [qhat column | c | h | extra]
        mem = np.zeros(m * n + n + m + n_extra)
        G = mem[: m * n].reshape(n, m).T
        G[:, :K] = Ga
        if not small:
            for j in range(N):  # time-gap rows: - g_k
                G[rb + 1 + j, K + j] = -1.0
        M = np.zeros((m + n + m + n_extra, _NV))
        M[:m, 3:6] = Rq
        M[m : m + K, 0:3] = Kx
        M[m : m + K, 8:10] = Kx[:, 0:2]  # the cost: on the point estimate (see SafeTubeMPC.__init__)
        M[m, 6] = -2.0 * s.r2
        M[m : m + K, 7] = kc
        M[m + K : m + K + n_g, 7] = s.gap_weight
        M[m + n - 1, 7] = -s.rho
        M[m + n : m + n + m, 0:3] = -Hx
        M[m + n : m + n + m, 7] = bt
        if small:
            M[m + n + m :, 0:3] = -np.vstack(gap_H)
            M[m + n + m :, 7] = -s.stop_distance_m
            M[m + n + m :, 8:10] = -np.vstack(gap_H)[:, 0:2]
        else:
            M[m + n + rb + 1 : m + n + m, 8:10] = -np.vstack(gap_H)[:, 0:2]
        P = np.zeros((n, n))
        P[:K, :K] = 2.0 * Hn
        P[K : K + n_g, K : K + n_g] = 0.2 * s.gap_weight * np.eye(n_g)
        q_lo = -_INF if self.floor_quantile is None else self.floor_quantile  # the floor: a bound, slack at 0
        return {
            "mem": mem,
            "G": G,
            "c": mem[m * n : m * n + n],
            "h": mem[m * n + n : m * n + n + m],
            "out": mem[m * (n - 1) :],
            "M": M,
            "P": np.asfortranarray(P),
            "xl": np.array([s.comfort_brake_mps2] * K + [0.0] * n_g + [q_lo]),
            "xu": np.array([s.comfort_accel_max_mps2] * K + [_INF] * n_g + [_INF]),
            "m": m,
            "n": n,
            "rb": rb,
            "gap_rows": [g[0].tolist() for g in gap_G] if small else None,
            "solver": self._new_solver(),
        }

    def _init_active_sets(self) -> None:
        """The active-set solve of the full QP (`_active_set_solve`): its bounds written as rows, G_a = [G; I; -I]
        and h_a = [h; x_u; -x_l], the KKT matrix J = [[P, G_a'], [G_a, 0]] of all rows, and the recently optimal
        active sets (most recent first)."""
        nz, m = self._nz, self._m
        ma = m + 2 * nz
        nj = nz + ma
        Ga = np.vstack([self._G, np.eye(nz), -np.eye(nz)])
        J = np.zeros((nj, nj), order="F")  # column-major: G's qhat column is contiguous (written by one dot)
        J[:nz, :nz] = self._P
        J[nz:, :nz] = Ga
        J[:nz, nz:] = Ga.T
        self._J = J
        self._J_flat = J.reshape(-1, order="F")  # a view; J is symmetric, so either order indexes it alike
        nt, iq = self._nt, self._iq
        self._J_qcol = J[nz : nz + nt, iq]
        self._J_qrow = J[iq, nz : nz + nt]
        self._Mc_neg = -self._Mc
        self._nj = nj
        # base = [-c; h; x_u; -x_l]: the KKT right-hand sides of every row (h and x_u[qhat] change per step)
        self._base = base = np.zeros(nj)
        base[nz + m : nz + m + nz] = self._xu
        base[nz + m + nz :] = -self._xl
        self._negc = base[:nz]
        base[nz : nz + m] = self._h
        self._h = base[nz : nz + m]  # the full QP's h lives in base (PIQP gets this view)
        self._iq_base = nz + m + self._iq
        self._fixed_vars = frozenset(int(j) for j in np.flatnonzero(self._xl == self._xu))
        """Variables fixed by equal bounds (s_q without a floor): their bound rows enter once, multiplier of
        either sign."""
        s = self.settings
        self._tol_p = s.solver_eps_abs
        """Primal tolerance of the active-set certificate: every row and bound within it, m or m/s^2 (PIQP's
        eps_abs alone: tighter than PIQP's own eps_abs + eps_rel |h|)."""
        self._tol_d = s.solver_eps_abs + s.solver_eps_rel * max(
            s.floor_weight, s.slack_weight, s.gap_weight, s.rho, float(np.abs(self._P).max())
        )
        """Dual tolerance: stationarity residual and multiplier signs, PIQP's eps_abs + eps_rel times the cost's
        scale (its weights, up to floor_weight), as PIQP's own dual-residual test."""
        self._act_sets: dict[tuple[int, ...], tuple[Any, ...]] = {}
        self._act_recent: list[tuple[Any, ...]] = []
        self._act_failed: list[tuple[int, ...]] = []
        """The sets offered in the last active-set solve that failed (by the binding rows they came from)."""
        self._act_reduced: set[tuple[int, ...]] = set()
        """Sets already reduced to rows with independent gradients (`_independent`)."""
        self.active_set_tries = 2
        """Recent active sets tried (most recent first) before PIQP solves the full QP; 0 turns it off."""
        self.active_set_hits = 0
        """Steps whose full QP the active-set solve decided (with its certificate)."""
        self._by_active_set = False
        """Whether the last step's full QP was solved by the active-set solve (else by PIQP)."""

    def _independent(self, key: tuple[int, ...], lam: FloatArray) -> tuple[int, ...]:
        """A subset of the rows ``key`` of G_a with linearly independent gradients, the largest multipliers first
        (at a degenerate vertex, e.g. a_1 = a_2 = a_min and both comfort rows binding at the same slack, the KKT
        matrix of all binding rows is singular; one of the dependent rows carries the multiplier alone)."""
        nz = self._nz
        A = self._J[nz + np.asarray(key, dtype=np.intp), :nz]
        chosen: list[int] = []
        basis = np.zeros((0, nz))  # orthonormal rows spanning the chosen gradients (Gram-Schmidt, twice)
        for i in np.argsort(-lam, kind="stable").tolist():
            a = A[i]
            for _ in range(2):
                a = a - basis.T @ (basis @ a)
            norm = float(np.linalg.norm(a))
            if norm > 1e-9 * (1.0 + float(np.linalg.norm(A[i]))):
                basis = np.vstack([basis, a / norm])
                chosen.append(i)
        return tuple(sorted(key[i] for i in chosen))

    def _prepare_active_set(self, key: tuple[int, ...], name: tuple[int, ...]) -> tuple[Any, ...]:
        """The gather indices of one active set (rows ``key`` of G_a; ``name``: the binding rows it came from):
        its KKT matrix [[P, A'], [A, 0]] as a take from J (into its own buffer), its right-hand side [-c; h_A] as
        a take from base, its own y = [z; multipliers of G_a] (zero outside the set), and the certificate's scales."""
        nz, nj, m = self._nz, self._nj, self._m
        act = np.asarray(key, dtype=np.intp)
        cols = np.concatenate([np.arange(nz, dtype=np.intp), nz + act])
        n = int(cols.size)
        idx = (cols[:, None] * nj + cols[None, :]).reshape(-1)
        kbuf = np.zeros(n * n)
        # symmetric: the gather's row-major order is its column-major one (dgesv wants the latter)
        kmat = kbuf.reshape(n, n, order="F")
        rbuf = np.zeros(n)
        # The certificate in one max: |stationarity| / tol_d, (G_a z - h_a) / tol_p on the rows not in the set,
        # -lam / tol_d on the rows in it (a fixed variable's bound multiplier has either sign): all <= 1.
        scale = np.full(nj, 1.0 / self._tol_d)
        scale[nz:] = 1.0 / self._tol_p
        scale[nz + act] = 0.0
        lam_scale = np.zeros(nj)
        lam_scale[nz + act] = 1.0 / self._tol_d
        for r in key:
            if m <= r < m + 2 * nz and (r - m) % nz in self._fixed_vars:
                lam_scale[nz + r] = 0.0
        res = np.zeros(nj)
        # a_0's comfort row binds and s_brake sits at 0: a_0 = comfort_brake
        on_limit = self._nt in name and m + nz + self._isb in name
        return (
            idx,
            cols,
            kbuf,
            kmat,
            rbuf,
            scale,
            lam_scale,
            np.zeros(nj),
            res,
            res[:nz],
            np.zeros(nj),
            on_limit,
            name,
        )

    def _active_set_solve(self) -> FloatArray | None:
        """The full QP's optimum from a recently optimal active set, when it certifies (else None: PIQP decides).

        For an active set A (rows of G_a) the KKT system [[P, A'], [A, 0]] [z; lam] = [-c; h_A] is solved
        (LAPACK dgesv); z is the full QP's optimum when the KKT conditions hold on the full QP's numbers:
        stationarity P z + c + G_a' lam = 0 (residual within the dual tolerance), every row and bound feasible
        (within the primal tolerance) and lam >= 0 (within the dual tolerance): a convex QP's KKT point is its
        minimiser, so the plan is the full QP's to the solver's tolerance whichever way it was found. Consecutive
        steps mostly keep their active set (which rows bind, which slacks are needed), so the first or second
        guess usually certifies; the fallback is PIQP, whose optimum's active set is then remembered."""
        J, Jf, base, nz = self._J, self._J_flat, self._base, self._nz
        recent = self._act_recent
        failed = self._act_failed
        failed.clear()
        absolute, multiply, subtract, dgesv = np.abs, np.multiply, np.subtract, self._dgesv
        for i in range(min(self.active_set_tries, len(recent))):
            idx, cols, kbuf, kmat, rbuf, scale, lam_scale, y, res, head, tmp, on_limit, name = recent[i]
            # A set whose rows put a_0 on the service-braking limit: PIQP decides such steps (`solve`).
            if on_limit:
                continue
            failed.append(name)
            Jf.take(idx, None, kbuf)  # positional arguments: numpy and f2py parse keywords slower
            base.take(cols, None, rbuf)
            sol, info = dgesv(kmat, rbuf, 1, 1)[2:]
            if info != 0:
                continue
            y.put(cols, sol)  # y is this set's own: zero outside cols
            J.dot(y, res)
            subtract(res, base, res)
            absolute(head, head)  # stationarity: two-sided
            multiply(res, scale, res)
            multiply(y, lam_scale, tmp)
            subtract(res, tmp, res)
            if not res.max() <= 1.0:  # also False on NaN
                continue
            failed.pop()
            if i:
                recent.insert(0, recent.pop(i))
            return y[:nz]
        return None

    def _remember_active_set(self, res: Any) -> None:
        """Put the active set of PIQP's optimum ``res`` (a row or bound binds where its multiplier exceeds its
        slack: complementarity makes one of them vanish) first among the recent ones (a bound pair of a fixed
        variable counts once)."""
        m, nz = self._m, self._nz
        act = (
            np.concatenate([res.z_u > res.s_u, res.z_bu > res.s_bu, res.z_bl > res.s_bl])
            .nonzero()[0]
            .tolist()
        )
        fixed = self._fixed_vars
        key = tuple(r for r in act if not (r >= m + nz and (r - m - nz) in fixed)) if fixed else tuple(act)
        prep = self._act_sets.get(key)
        recent = self._act_recent
        if prep is not None:
            for j, p in enumerate(recent):
                if p[-1] == key:
                    del recent[j]
                    break
        if prep is None or (key in self._act_failed and key not in self._act_reduced):
            # New, or offered this step and failed although PIQP's optimum binds exactly these rows: a degenerate
            # vertex (dependent rows, a singular KKT matrix); then the rows with independent gradients.
            if len(self._act_sets) >= 128:  # a bound on memory (3-4 kB a set): start over
                self._act_sets.clear()
                self._act_reduced.clear()
            rows = key
            if prep is not None:
                self._act_reduced.add(key)
                rows = self._independent(key, np.concatenate([res.z_u, res.z_bu, res.z_bl])[list(key)])
            prep = self._act_sets[key] = self._prepare_active_set(rows, key)
        recent.insert(0, prep)
        del recent[8:]

    # -- per step ----------------------------------------------------------------------------------------------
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
        s = self.settings
        command = s.a_min_mps2
        if x is not None and status in _HOLD_STATUSES and x[2] <= s.standstill_speed_mps:
            # At rest with no safe tube: hold (stop exactly within one control period), not a contingency.
            detail = f"standstill hold ({status.value}: {detail})"
            status = PlanStatus.STANDSTILL
            command = max(s.a_min_mps2, -x[2] / s.control_period_s)
        return Plan(
            accel=self._fail_accel if command == s.a_min_mps2 else np.full(self._N + 1, command),
            qhat=math.nan,
            alpha_hat=1.0,
            safety_lower_bound=0.0,
            command=command,
            status=status,
            solve_time_us=(time.perf_counter_ns() - t0) * 1e-3,
            iterations=it,
            detail=detail,
            xbar0=x,
            r0=r,
            dt_s=s.dt_s,
            solves=solves,
            steps_s=self.steps_s,
        )

    def last_solution(self) -> FloatArray:
        """The full QP's solution z of the last solved step (a copy; the slacks, and the time-gap slacks where the
        small QP decided, are 0 where a comfortable QP decided), in the layout of ``qp_data``."""
        z = self._last_z
        if z is not None:
            K, N = self._N + 1, self._N
            zf = self._z_full
            zf[:] = 0.0
            zf[:K] = z[:K]
            zf[self._iq] = z[-1]
            if len(z) == K + N + 1:
                zf[self._iq + 3 : self._iq + 3 + N] = z[K : K + N]
        return self._z_full.copy()

    def qp_data(self) -> dict[str, FloatArray]:
        """Copies of the full QP's numbers of the last ``solve`` (min 1/2 z'Pz + c'z s.t. G z <= h_u,
        x_l <= z <= x_u), also where the comfortable QP decided (its optimum is this QP's)."""
        if self._last is not None:
            self._full_numbers(*self._last)
        return {
            "P": self._P.copy(),
            "c": self._c.copy(),
            "G": self._G.copy(),
            "h_u": self._h.copy(),
            "x_l": self._xl.copy(),
            "x_u": self._xu.copy(),
        }

    def solve(
        self,
        xbar0: ArrayLike,
        r0: ArrayLike,
        a_prev: float,
        *,
        lead_accel_lo_mps2: float | None = None,
        nominal_xbar0: ArrayLike | None = None,
    ) -> Plan:
        """One step from the box centre xbar0 = [mu, mu', v] and half-size r0 = [sigma, sigma', 0].

        ``lead_accel_lo_mps2`` (optional): a lower bound on the lead's acceleration from perception (e.g. a
        lead-acceleration box); the backup branch then assumes the harder of it and ``lead_brake_mps2``.

        ``nominal_xbar0`` (optional, [d, dv, v] with xbar0's v): the best point estimate of the state, on which the
        nominal branch (cost and time-gap policy) plans; the hard rows keep the box xbar0 -+ q r, whose centre
        may lie below it (`cosim.providers.Perception.control_box` folds the lead-acceleration margin into
        xbar0 so that the lower ends are exact). Without it the nominal branch plans on xbar0: behind a lead at
        constant speed it then assumes a lead braking at the box's worst case (2.5 m/s slower with the shipped
        ensemble's windowed box) and opened the steady-following gap by that times the horizon
        (docs/controller.md).

        The comfortable QP decides when its optimum is certified optimal for the full QP (`_init_comfort_qp`);
        otherwise the full QP is solved (``plan.solves`` counts the PIQP solves of the step).
        """
        # Python floats, one matmul and no helper calls on the usual path (as ConformalTubeMPC.solve): the
        # per-call overhead of small numpy operations would otherwise rival the solve.
        t0 = _now_ns()
        hot = self._hot
        if hot is None:
            hot = self._hot = self._hot_state()
        (v, v_x, v_r, ds, v_min, v_max, tc, jt, cb, ca, a_min, lead_brake, be, q_t, cap, q_lo, has_floor,
         q_floor, K, backup_tc2, cap_alpha, floor_alpha, scores, n_scores1, dt, steps, beta, node_t) = hot  # fmt: skip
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
        d0, dv0, v0, rd, rdv, rv, ap, _, md, mdv = v.tolist()
        md = mdv = 0.0
        if nominal_xbar0 is not None:
            try:
                nd, ndv, nv = (float(u) for u in nominal_xbar0)  # type: ignore[union-attr, arg-type]
            except (TypeError, ValueError):
                raise ValueError(
                    f"nominal_xbar0 must have shape (3,), got {np.shape(nominal_xbar0)}"
                ) from None
            if nv != v0 and nv - nv == 0.0:
                raise ValueError(f"nominal_xbar0's ego speed {nv!r} differs from xbar0's {v0!r}")
            md, mdv = nd - d0, ndv - dv0
        v[8], v[9] = md, mdv
        total = d0 + dv0 + v0 + rd + rdv + rv + ap + md + mdv
        if total - total != 0.0:  # NaN or inf somewhere
            return self._failsafe(
                PlanStatus.INVALID_INPUT, "non-finite xbar0, r0, a_prev or nominal_xbar0", t0, None, None
            )
        x, r = (d0, dv0, v0), (rd, rdv, rv)
        if rd < 0.0 or rdv < 0.0 or rv < 0.0:
            return self._failsafe(PlanStatus.INVALID_INPUT, f"negative half-size r0={list(r)}", t0, x, r)
        brake = lead_brake
        if lead_accel_lo_mps2 is not None:
            if not math.isfinite(lead_accel_lo_mps2):
                return self._failsafe(PlanStatus.INVALID_INPUT, "non-finite lead_accel_lo_mps2", t0, x, r)
            if lead_accel_lo_mps2 < brake:
                brake = lead_accel_lo_mps2

        # i = 0 rows bound qhat from above (or are fixed checks), as in ConformalTubeMPC.
        q_hi = cap
        slack0 = d0 - ds
        if rd > 0.0:
            if slack0 < q_hi * rd:
                q_hi = slack0 / rd
        elif slack0 < 0.0:
            return self._failsafe(
                PlanStatus.INFEASIBLE_CURRENT_STATE,
                f"current headway row violated by {-slack0:.3g}",
                t0,
                x,
                r,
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
        self._last = (d0, dv0, v0, rd, rdv, rv, ap, brake, md, mdv)

        # The backup row's numbers (`_backup_row` derives them).
        bl = -brake
        v_lc = v0 + dv0
        lead_h, lead_q = _lead_terms(v_lc, rdv, q_t, bl, node_t)
        v_t = v_lc - q_t * rdv
        if v_t < 0.0:
            v_t = 0.0
        v_lo = v0 + a_min * tc
        if v_lo < 0.0:
            v_lo = 0.0
        v_hi = v0 + ca * tc
        if v_hi < v_lo:
            v_hi = v_lo
        coef_a = backup_tc2 + (v_lo + v_hi) * tc / (2.0 * be)
        coef_q = rd + v_t / bl * rdv
        rhs = (
            d0 - ds + 0.5 * v_t * v_t / bl + v_t / bl * (v_lc - v_t) - v0 * tc
            - ((v_lo + v_hi) * v0 - v_lo * v_hi) / (2.0 * be)
        )  # fmt: skip

        # The comfortable QP (slacks at 0). a_0's bounds: comfort / jerk (slack-coupled in the full QP) and the
        # node-1 speed rows (hard there; with rv > 0 taken at q_hi, a restriction the certificate checks).
        lo_c = cb if cb > ap - jt else ap - jt
        lo_v = (v_min + q_hi * rv - v0) / tc
        hi_j = ap + jt
        hi_v = (v_max - q_hi * rv - v0) / tc
        lo = lo_c if lo_c >= lo_v else lo_v
        hi = ca if ca <= hi_j else hi_j
        if hi_v < hi:
            hi = hi_v
        z: list[float] | None = None
        it = solves = 0
        start = self._level
        decided = 2
        if lo <= hi and q_lo <= q_hi:
            if start == 0:
                z = self._comfort(
                    self._qp0, lo, lo_c, lo_v, hi, hi_j, hi_v, q_hi, rv, coef_a, coef_q, rhs, lead_h, lead_q
                )  # fmt: skip
                it, solves, decided = self._it, 1, 0
            if z is None and start <= 1:
                z = self._comfort(
                    self._qp1, lo, lo_c, lo_v, hi, hi_j, hi_v, q_hi, rv, coef_a, coef_q, rhs, lead_h, lead_q
                )  # fmt: skip
                it, solves, decided = it + self._it, solves + 1, 1
        # Which QP to try first next step (any certified one gives the same optimum, so this only saves time):
        # where a larger QP had to decide, start there for a while (doubling), then try the smaller one again.
        if z is None:
            decided = 2
        if decided > start:
            self._level, self._wait = decided, self._backoff
            self._backoff = min(2 * self._backoff, 32)
        elif start > 0:
            self._wait -= 1
            if self._wait <= 0:
                self._level = start - 1
        else:
            self._backoff = 1
        self._decided_by = decided
        if z is not None:
            self._by_active_set = False
            qhat = z[-1]
            margin = rhs - coef_a * z[0] - coef_q * qhat
            self._last_z = z
        if z is None:  # the full QP: a slack is needed, or the comfortable QP has no (certified) optimum
            self._decided_by = 2
            self._write_full(coef_a, coef_q, rhs, lead_h, lead_q, q_hi)
            zx = self._active_set_solve() if self.active_set_tries > 0 else None
            if zx is not None:
                zf = zx.tolist()
                if -_AT_LIMIT <= zf[0] - cb <= _AT_LIMIT:
                    # a_0 on the service-braking limit: exact here means the limit +- a few ulp, either side of
                    # it; PIQP's interior-point optimum lies on its inner side, and the regression references
                    # (metrics that count applied accelerations below -3.5) were recorded so. PIQP decides.
                    zx = None
            self._by_active_set = zx is not None
            if zx is None:
                self._piqp_numbers()
                status, it_full = self._run()
                it += it_full
                solves += 1
                if status != _SOLVED:
                    st = _PIQP_STATUS.get(status, PlanStatus.SOLVER_ERROR)
                    return self._failsafe(st, f"PIQP status {status.name}", t0, x, r, it, solves)
                zx = self._solver.result.x
                zf = zx.tolist()
                if not math.isfinite(sum(zf)):
                    return self._failsafe(
                        PlanStatus.NUMERICS, "PIQP returned non-finite x", t0, x, r, it, solves
                    )
                if self.active_set_tries > 0:
                    self._remember_active_set(self._solver.result)
            else:
                self.active_set_hits += 1
            self._z_full[:] = zx
            self._last_z = None
            qhat = zf[self._iq]
            margin = rhs - coef_a * zf[0] - coef_q * qhat
            z = zf[:K]
            sb, su = zf[self._isb], zf[self._isu]
        else:
            sb = su = 0.0

        if q_hi - qhat < _SNAP * (1.0 + (q_hi if q_hi > 0.0 else -q_hi)):
            qhat = q_hi
        elif abs(qhat - q_floor) < _SNAP * (1.0 + abs(q_floor)):
            qhat = q_floor
        floor_active = qhat >= q_floor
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
            if plan.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE:
                plan.qhat = qhat
            return plan
        accel = z[:K]
        for ai in accel:  # PIQP meets bounds to its tolerance only
            if ai < a_min or ai > ca:
                accel = [a_min if ai < a_min else ca if ai > ca else ai for ai in accel]
                break
        self.last_backup_margin_m = margin
        if qhat == q_floor:
            alpha_hat = floor_alpha
        elif qhat == cap:
            alpha_hat = cap_alpha
        else:
            alpha_hat = 1.0 - bisect_right(scores, qhat) / n_scores1
        bound = 1.0 - 2.0 * alpha_hat
        detail = "" if floor_active or not has_floor else _FLOOR_FALLBACK
        if sb > 1e-6 or su > 1e-6:
            detail = (detail + "; " if detail else "") + f"beyond comfort by {max(sb, su):.3g} m/s^2"
        return Plan(
            accel,
            qhat,
            alpha_hat,
            bound if bound > 0.0 else 0.0,
            accel[0],
            _SOLVED_STATUS,
            (_now_ns() - t0) * 1e-3,
            it,
            detail,
            x,
            r,
            dt,
            floor_active,
            solves,
            steps,
            0.0,  # the bound is about the hard rows d >= d_s + qhat sigma (T_s = 0); the time gap is soft
            beta,
        )

    def _comfort(
        self, qp: tuple[Any, ...], lo: float, lo_c: float, lo_v: float, hi: float, hi_j: float, hi_v: float,
        q_hi: float, rv: float, coef_a: float, coef_q: float, rhs: float, lead_h: list[float], lead_q: list[float],
    ) -> list[float] | None:  # fmt: skip
        """Solve one comfortable QP (`_init_comfort_qps`) with this step's numbers (the state is in ``self._v``);
        its solution [a_0..a_N, (g_2..g_K,) qhat] when certified optimal for the full QP, else None."""
        (mdot, out, mem, G, c, h, xl, xu, solver, res_x, res_zbl, res_zbu, info, m, n, rb, gap_rows, K,
         ca, w_slack, w_floor, has_floor, v) = qp  # fmt: skip
        mdot(v, out)  # G's qhat column, c, h (and, for the small QP, the time-gap rows' right-hand sides)
        for j, (dh, dq) in enumerate(zip(lead_h, lead_q)):  # headway rows k = 1..K: the braking lead
            out[j] += dq
            out[m + n + j] += dh
        if rb >= 0:  # the backup row is in this QP
            mem[rb] = coef_a  # G[rb, 0]
            out[rb] = coef_q  # G[rb, qhat]
            out[m + n + rb] = rhs  # h[rb]
        xl[0], xu[0], xu[n - 1] = lo, hi, q_hi
        solver.update(None, c, None, None, G, None, h, xl, xu)
        status = solver.solve()
        self._it = info.iter
        if status != _SOLVED:
            return None
        z = res_x.tolist()
        total = sum(z)
        if total - total != 0.0:
            return None
        zbl = res_zbl.tolist()
        # KKT of the full QP at the slacks' zero: each slack's bound multiplier is its weight minus the
        # multipliers of the rows it enters (here: bounds), which must not be negative.
        sb = sum(zbl[1:K])
        if lo == lo_c and lo_c > lo_v:
            sb += zbl[0]  # a_0 on its comfort / jerk bound
        elif rv > 0.0 and zbl[0] > 1e-9 * w_slack:
            return None  # on the node-1 speed bound taken at q_hi: not the full QP's row
        if sb > w_slack or (has_floor and zbl[n - 1] > w_floor):
            return None
        if hi < ca or hi < hi_j:
            zbu0 = res_zbu[0]
            if hi == hi_j and hi_j < hi_v:
                if zbu0 > w_slack:
                    return None
            elif rv > 0.0 and zbu0 > 1e-9 * w_slack:
                return None
        if gap_rows is not None:
            # The small QP leaves out the backup and time-gap rows: its optimum is the larger QP's (with g = 0)
            # when it satisfies them (a relaxation whose optimum is feasible is optimal). Tolerance: 1e-9 m.
            if coef_a * z[0] + coef_q * z[-1] > rhs + 1e-9:
                return None
            for row, hj in zip(gap_rows, out[m + n + m :].tolist()):
                if sum(map(_mul, row, z)) > hj + 1e-9:
                    return None
        return z

    def _hot_state(self) -> tuple[Any, ...]:
        """Everything `solve` reads, in one tuple (one attribute load instead of ~40 lookups); sets the
        comfortable QPs' solvers up (with zeros; every update brings the numbers) and keeps their result views
        (solver memory, never reallocated)."""
        s = self.settings
        tc = s.control_period_s
        qps = []
        for q in self._qp_arrays:
            solver = q["solver"]
            solver.setup(P=q["P"], c=q["c"], G=q["G"], h_u=q["h"], x_l=q["xl"], x_u=q["xu"])
            res = solver.result
            qps.append(
                (q["M"].dot, q["out"], q["mem"], q["G"], q["c"], q["h"], q["xl"], q["xu"], solver, res.x, res.z_bl,
                 res.z_bu, res.info, q["m"], q["n"], q["rb"], q["gap_rows"], self._N + 1,
                 s.comfort_accel_max_mps2, s.slack_weight, s.floor_weight, self.floor_quantile is not None,
                 self._v)
            )  # fmt: skip
        self._qp0, self._qp1 = qps
        return (
            self._v,
            self._v[0:3],
            self._v[3:6],
            s.stop_distance_m,
            s.v_min_mps,
            s.v_max_mps,
            tc,
            s.jerk_max_mps3 * tc,
            s.comfort_brake_mps2,
            s.comfort_accel_max_mps2,
            s.a_min_mps2,
            s.lead_brake_mps2,
            -s.backup_brake_mps2,
            self._q_tangent,
            self.qhat_cap,
            self._q_floor if self.floor_quantile is not None else -_INF,
            self.floor_quantile is not None,
            self._q_floor,
            self._N + 1,
            0.5 * tc * tc,
            self._alpha_cap_hat,
            self._alpha_floor_hat,
            self._scores_list,
            self._n1,
            s.dt_s,
            self.steps_s,
            s.backup_brake_mps2,
            self._node_times,
        )

    def _full_numbers(
        self, d0: float, dv0: float, v0: float, rd: float, rdv: float, rv: float, ap: float, brake: float,
        md: float = 0.0, mdv: float = 0.0,
    ) -> None:  # fmt: skip
        """Write the full QP's per-step numbers (c, the qhat column of G, h, the backup row) for this state."""
        v = self._v
        v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[8], v[9] = d0, dv0, v0, rd, rdv, rv, ap, md, mdv
        np.dot(self._Mg, v, out=self._gq)
        np.dot(self._Mc, v, out=self._c)
        np.dot(self._Mh, v, out=self._h)
        self._backup_row(d0, dv0, v0, rd, rdv, brake)

    def _write_full(
        self, coef_a: float, coef_q: float, rhs: float, lead_h: list[float], lead_q: list[float], q_hi: float
    ) -> None:
        """The full QP's per-step numbers for the state already in ``self._v`` (`_full_numbers`, with the backup
        row's numbers that `solve` has computed: the same expressions as `_backup_row`), into the active-set
        solve's J and base; `_piqp_numbers` copies them to PIQP's arrays when PIQP solves."""
        v, h, J, nz, iq, rb = self._v, self._h, self._J, self._nz, self._iq, self._row_backup
        col = self._J_qcol  # G's qhat column (rows of the tube, backup and time gap) inside J
        np.dot(self._Mg, v, out=col)
        np.dot(self._Mc_neg, v, out=self._negc)
        np.dot(self._Mh, v, out=h)
        col[rb] = coef_q
        for k, (dh, dq) in enumerate(zip(lead_h, lead_q)):  # headway rows k = 1..K: the braking lead
            col[3 * k] += dq
            h[3 * k] += dh
        self._J_qrow[:] = col
        J[nz + rb, 0] = J[0, nz + rb] = coef_a
        h[rb] = rhs
        self._xu[iq] = q_hi
        self._base[self._iq_base] = q_hi

    def _piqp_numbers(self) -> None:
        """PIQP's c and G from `_write_full`'s numbers (h is shared; c = -(-c) exactly)."""
        np.negative(self._negc, out=self._c)
        self._gq[:] = self._J_qcol
        self._G[self._row_backup, 0] = self._J[self._nz + self._row_backup, 0]

    def _backup_row(self, d0: float, dv0: float, v0: float, rd: float, rdv: float, brake: float) -> None:
        """Write the backup row of this state into G and h (docs/controller.md derives it).

        Backup: the ego applies a_0 for T_c, then brakes at beta = backup_brake to a stop; the lead brakes at
        b = ``brake`` from now to a stop. With |beta| <= |b| the smallest headway of that joint stop is at t = 0,
        t = T_c or at the end, so (with the i = 0 and node-1 rows) one row suffices:
            d - q rd + S_L(v_L - q rdv) - S_E(a_0) >= d_s,  S_L(v) = v^2 / (2|b|),
            S_E = v0 T_c + a_0 T_c^2 / 2 + v1^2 / (2|beta|),  v1 = v0 + a_0 T_c,
        made linear by the tangent of S_L at v_t (a lower bound) and the chord of v1^2 over v1's range (an upper
        bound, exact to (v_hi - v_lo)^2 / (8 |beta|) = a few cm).
        """
        s = self.settings
        tc, bl, be = s.control_period_s, -brake, -s.backup_brake_mps2
        v_lc = v0 + dv0
        q_t = self._q_tangent
        v_t = v_lc - q_t * rdv
        if v_t < 0.0:
            v_t = 0.0
        v_lo = v0 + s.a_min_mps2 * tc
        if v_lo < 0.0:
            v_lo = 0.0
        v_hi = v0 + s.comfort_accel_max_mps2 * tc
        if v_hi < v_lo:
            v_hi = v_lo
        row = self._row_backup
        G = self._G
        G[row, 0] = 0.5 * tc * tc + (v_lo + v_hi) * tc / (2.0 * be)
        G[row, self._iq] = rd + v_t / bl * rdv
        self._h[row] = (
            d0
            - s.stop_distance_m
            + 0.5 * v_t * v_t / bl
            + v_t / bl * (v_lc - v_t)
            - v0 * tc
            - ((v_lo + v_hi) * v0 - v_lo * v_hi) / (2.0 * be)
        )
        # the headway rows k = 1..K: the braking lead (`_lead_terms`)
        for k, (dh, dq) in enumerate(zip(*_lead_terms(v_lc, rdv, q_t, bl, self._node_times))):
            self._h[3 * k] += dh
            G[3 * k, self._iq] += dq

    def _run(self) -> tuple[Any, int]:
        solver = self._solver
        if not self._is_setup:
            solver.setup(P=self._P, c=self._c, G=self._G, h_u=self._h, x_l=self._xl, x_u=self._xu)
            self._is_setup = True
        else:
            # positional: update(P, c, A, b, G, h_l, h_u, x_l, x_u) (pybind parses keywords slower)
            solver.update(None, self._c, None, None, self._G, None, self._h, None, self._xu)
        status = solver.solve()
        return status, solver.result.info.iter
