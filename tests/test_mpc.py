"""Conformal tube MPC: optimum against an independent exhaustive active-set KKT solver and scipy, statuses, tube safety."""

from __future__ import annotations

import itertools
import math
from types import SimpleNamespace

import numpy as np
import piqp
import pytest

from control import (
    CONTROLLER_NAMES,
    ConformalTubeMPC,
    Controller,
    FixedAlphaTubeMPC,
    MPCSettings,
    NominalMPC,
    PlanStatus,
    make_controller,
    settings_class,
)

SCORES = np.sort(np.abs(np.random.default_rng(123).standard_t(4, 2000)))


# ---- an independent reference: the QP rebuilt by simulating the paper's model, solved by active-set enumeration ----


def simulate(x0, r0, a, dt):
    """States and tube half-sizes along the horizon, written directly from eq. (2) and Prop. 3."""
    d, dv, v = x0
    rd, rdv, rv = r0
    xs, rs = [(d, dv, v)], [(rd, rdv, rv)]
    for ai in a:
        d = d + dt * dv - 0.5 * dt * dt * ai
        dv = dv - dt * ai
        v = v + dt * ai
        rd = rd + dt * rdv
        xs.append((d, dv, v))
        rs.append((rd, rdv, rv))
    return np.array(xs), np.array(rs)


def ref_qhat_bounds(s: MPCSettings, scores=SCORES):
    """(floor, cap) on qhat written from the settings' docstrings: q(alpha_floor) (Algorithm 1's rank) and max score."""
    srt = sorted(scores)
    cap = math.inf if s.qhat_cap is None else srt[-1] if s.qhat_cap == "max_score" else float(s.qhat_cap)
    floor = None
    if s.alpha_floor is not None:
        floor = srt[math.ceil((len(srt) + 1) * (1.0 - s.alpha_floor)) - 1]
    return floor, cap


def ref_problem(s: MPCSettings, x0, r0, a_prev, q_fixed=None, q_lo=-math.inf, q_hi=math.inf):
    """Objective f(z) and constraint rows g(z) <= 0 as plain functions of z = (a..., [q]); q_lo <= q <= q_hi."""
    N = s.horizon_steps
    nz = N if q_fixed is not None else N + 1
    lead_short = np.zeros(N + 1)
    if s.lead_accel_min_mps2 is not None:
        lead_short = 0.5 * abs(s.lead_accel_min_mps2) * (s.dt_s * np.arange(N + 1)) ** 2

    def split(z):
        z = np.asarray(z, dtype=float)
        return z[:N], (q_fixed if q_fixed is not None else z[N])

    def f(z):
        a, q = split(z)
        xs, _ = simulate(x0, r0, a, s.dt_s)
        prev = np.concatenate([[a_prev], a[:-1]])
        J = np.sum(s.r1 * a**2 + s.r2 * (a - prev) ** 2)
        J += np.sum(s.q1 * xs[1:, 1] ** 2 + s.q2 * (xs[1:, 2] - s.v_set_mps) ** 2)
        if q_fixed is None:
            J -= s.rho * q
        return J

    def g(z):
        a, q = split(z)
        xs, rs = simulate(x0, r0, a, s.dt_s)
        rows = []
        for i in range(N + 1):
            d, _, v = xs[i]
            rd, _, rv = rs[i]
            rows.append(
                -(d - lead_short[i]) + s.time_gap_s * v + q * (rd + s.time_gap_s * rv) + s.stop_distance_m
            )
            rows.append(v + q * rv - s.v_max_mps)
            rows.append(-v + q * rv + s.v_min_mps)
        rows.extend(s.a_min_mps2 - a)
        rows.extend(a - s.a_max_mps2)
        if q_fixed is None and q_hi < math.inf:
            rows.append(q - q_hi)
        if q_fixed is None and q_lo > -math.inf:
            rows.append(q_lo - q)
        return np.array(rows)

    return f, g, nz


def quadratic_form(f, nz):
    """Exact Hessian/gradient/constant of a quadratic function from evaluations at unit points."""
    E = np.eye(nz)
    f0 = f(np.zeros(nz))
    H = np.empty((nz, nz))
    gr = np.array([(f(E[j]) - f(-E[j])) / 2 for j in range(nz)])
    for j in range(nz):
        for k in range(nz):
            H[j, k] = f(E[j] + E[k]) - f(E[j]) - f(E[k]) + f0
    return 0.5 * (H + H.T), gr, f0


def affine_form(g, nz):
    E = np.eye(nz)
    g0 = g(np.zeros(nz))
    return np.column_stack([g(E[j]) - g0 for j in range(nz)]), -g0  # rows: M z <= h


def active_set_reference(s, x0, r0, a_prev, q_fixed=None, q_lo=-math.inf, q_hi=math.inf):
    """Global optimum of the convex QP by enumerating active sets and checking the KKT conditions."""
    f, g, nz = ref_problem(s, x0, r0, a_prev, q_fixed, q_lo, q_hi)
    H, gr, f0 = quadratic_form(f, nz)
    M, h = affine_form(g, nz)
    const = np.all(np.abs(M) < 1e-12, axis=1)
    if np.any(h[const] < -1e-12):
        return None  # a row no decision enters is violated
    Mv, hv = M[~const], h[~const]
    m = Mv.shape[0]
    best = None
    # Every active set of up to nz rows, solved as one batch of KKT systems per size.
    for k in range(nz + 1):
        combos = list(itertools.combinations(range(m), k))
        W = np.array(combos, dtype=int).reshape(len(combos), k)
        MW = Mv[W]  # (B, k, nz)
        K = np.zeros((len(W), nz + k, nz + k))
        K[:, :nz, :nz] = H
        K[:, :nz, nz:] = MW.transpose(0, 2, 1)
        K[:, nz:, :nz] = MW
        rhs = np.concatenate([np.broadcast_to(-gr, (len(W), nz)), hv[W]], axis=1)
        ok = np.abs(np.linalg.det(K)) > 1e-9
        if not ok.any():
            continue
        sol = np.linalg.solve(K[ok], rhs[ok][..., None])[..., 0]
        z, lam = sol[:, :nz], sol[:, nz:]
        good = np.all(z @ Mv.T <= hv + 1e-7, axis=1) & np.all(lam >= -1e-7, axis=1)
        for zi in z[good]:
            val = 0.5 * zi @ H @ zi + gr @ zi + f0
            if best is None or val < best[1] - 1e-9:
                best = (zi, val)
    return best, f


def tube_reference(s, x0, r0, a_prev):
    """The conformal tube MPC's optimum as the settings document it: the floor QP (q(alpha_floor) <= qhat <= cap)
    when it is feasible, else the QP with qhat <= cap only. Returns ((z, value), f, floor_held)."""
    floor, cap = ref_qhat_bounds(s)
    if floor is not None:
        best, f = active_set_reference(s, x0, r0, a_prev, q_lo=floor, q_hi=cap)
        if best is not None:
            return best, f, True
    best, f = active_set_reference(s, x0, r0, a_prev, q_hi=cap)
    return best, f, False


def random_state(rng, small_sigma=False):
    x0 = np.array([rng.uniform(0.0, 80.0), rng.uniform(-10.0, 10.0), rng.uniform(0.0, 20.0)])
    if small_sigma:
        # log-uniform from 0.02 (oracle-like) so that the qhat cap binds. Not used without a cap: qhat then
        # reaches the hundreds and PIQP's optimum is off by ~2e-4 (one reason for the cap).
        r0 = np.array([math.exp(rng.uniform(math.log(0.02), math.log(3.0))) for _ in range(2)] + [0.0])
    else:
        r0 = np.array([rng.uniform(0.05, 3.0), rng.uniform(0.05, 3.0), 0.0])
    return x0, r0, rng.uniform(-6.0, 6.0)


PAPER = {"qhat_cap": None, "alpha_floor": None}  # the paper's exact Prop. 5 QP
SETTINGS_CASES = [
    MPCSettings(**PAPER),
    MPCSettings(time_gap_s=1.2, v_set_mps=15.0, stop_distance_m=5.0, **PAPER),
    MPCSettings(lead_accel_min_mps2=-3.0, rho=20.0, **PAPER),
    MPCSettings(),
    MPCSettings(time_gap_s=1.2, v_set_mps=15.0, stop_distance_m=5.0),
    MPCSettings(alpha_floor=None),
    MPCSettings(qhat_cap=None, alpha_floor=0.2, lead_accel_min_mps2=-1.0),
    MPCSettings(qhat_cap=3.5, alpha_floor=0.1),
]
CASE_IDS = [
    "paper",
    "time_gap",
    "lead_accel",
    "default",
    "default_time_gap",
    "cap_only",
    "floor_only",
    "cap_3.5",
]


@pytest.mark.parametrize("s", SETTINGS_CASES, ids=CASE_IDS)
def test_conformal_tube_matches_active_set_reference_before_and_after_update(s):
    rng = np.random.default_rng(7)
    long_lived = ConformalTubeMPC(s, SCORES)  # every solve after the first is an `update`
    floor, cap = ref_qhat_bounds(s)
    branches = set()
    n_capped = 0
    for _ in range(60):
        x0, r0, a_prev = random_state(rng, small_sigma=cap < math.inf)
        (z_ref, val_ref), f, floor_held = tube_reference(s, x0, r0, a_prev)
        branches.add(floor_held)
        fresh = ConformalTubeMPC(s, SCORES)  # first solve = `setup`
        for mpc in (fresh, long_lived):
            plan = mpc.solve(x0, r0, a_prev)
            z = np.append(plan.accel, plan.qhat)
            assert plan.floor_active is floor_held
            assert plan.solves in (1, 2) and (plan.solves == 2) <= (floor is not None and not floor_held)
            if z_ref[-1] >= 0:
                assert plan.status is PlanStatus.SOLVED
                np.testing.assert_allclose(z, z_ref, atol=1e-5, rtol=1e-6)
                assert f(z) == pytest.approx(val_ref, abs=1e-4, rel=1e-7)
                assert plan.command == plan.accel[0]
                assert plan.qhat <= cap and (not floor_held or plan.qhat >= floor)
                n_capped += plan.qhat == cap
                assert plan.alpha_hat == 1.0 - np.sum(SCORES <= plan.qhat) / (SCORES.size + 1)
            else:
                assert plan.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE
                assert plan.qhat == pytest.approx(z_ref[-1], abs=1e-5)
                assert plan.command == s.a_min_mps2
    if floor is not None:
        assert branches == {True, False}  # both branches of the floor logic were exercised
    assert (n_capped > 0) is (cap < math.inf)  # the cap binds in some of these states (none without a cap)


@pytest.mark.parametrize("paper", [True, False], ids=["paper", "default"])
def test_conformal_tube_matches_scipy_trust_constr_longer_horizon(paper):
    """Independent of the active-set code: HiGHS (linprog) decides whether the floor QP is feasible, trust-constr
    finds the optimum of the QP so chosen."""
    from scipy.optimize import LinearConstraint, linprog, minimize

    s = MPCSettings(horizon_steps=5, time_gap_s=0.5, **(PAPER if paper else {}))
    floor, cap = ref_qhat_bounds(s)
    rng = np.random.default_rng(11)
    mpc = ConformalTubeMPC(s, SCORES)
    checked, branches = 0, set()
    for _ in range(30):
        x0, r0, a_prev = random_state(rng, small_sigma=not paper)
        plan = mpc.solve(x0, r0, a_prev)
        floor_held = False
        if floor is not None:
            f, g, nz = ref_problem(s, x0, r0, a_prev, q_lo=floor, q_hi=cap)
            M, h = affine_form(g, nz)
            lp = linprog(np.zeros(nz), A_ub=M, b_ub=h, bounds=[(None, None)] * nz, method="highs")
            floor_held = lp.status == 0
        assert plan.floor_active is floor_held
        branches.add(floor_held)
        if plan.status is not PlanStatus.SOLVED:
            continue
        f, g, nz = ref_problem(s, x0, r0, a_prev, q_lo=floor if floor_held else -math.inf, q_hi=cap)
        H, gr, _ = quadratic_form(f, nz)
        M, h = affine_form(g, nz)
        z0 = np.zeros(nz)
        z0[-1] = -200.0  # a = 0 with a very negative qhat is feasible without the floor
        res = minimize(
            f,
            z0,
            jac=lambda z, H=H, gr=gr: H @ z + gr,
            hess=lambda z, H=H: H,
            method="trust-constr",
            constraints=[LinearConstraint(M, -np.inf, h)],
            options={"gtol": 1e-10, "xtol": 1e-12, "maxiter": 5000},
        )
        assert res.success, res.message
        z = np.append(plan.accel, plan.qhat)
        assert np.all(g(z) <= 1e-6)
        assert f(z) <= res.fun + 1e-6
        np.testing.assert_allclose(z, res.x, atol=1e-4)
        checked += 1
    assert checked >= 5
    assert branches == ({False} if paper else {True, False})


@pytest.mark.parametrize("alpha", [0.05, 0.2])
def test_fixed_alpha_matches_reference(alpha):
    s = MPCSettings()
    rng = np.random.default_rng(5)
    mpc = FixedAlphaTubeMPC(s, SCORES, alpha)
    q = mpc.quantile
    n_solved = n_infeasible = 0
    for _ in range(60):
        x0, r0, a_prev = random_state(rng)
        out = active_set_reference(s, x0, r0, a_prev, q_fixed=q)
        plan = mpc.solve(x0, r0, a_prev)
        if out is None:
            assert plan.status is PlanStatus.INFEASIBLE_CURRENT_STATE
            n_infeasible += 1
            continue
        ref, f = out
        if ref is None:
            assert plan.status is PlanStatus.INFEASIBLE
            n_infeasible += 1
        else:
            assert plan.status is PlanStatus.SOLVED
            np.testing.assert_allclose(plan.accel, ref[0], atol=1e-5)
            assert plan.qhat == q
            n_solved += 1
        if plan.status is not PlanStatus.SOLVED:
            assert plan.command == s.a_min_mps2
    assert n_solved >= 5 and n_infeasible >= 3


def test_nominal_ignores_uncertainty_and_matches_reference():
    s = MPCSettings()
    rng = np.random.default_rng(9)
    mpc = NominalMPC(s)
    for _ in range(15):
        x0, r0, a_prev = random_state(rng)
        x0[0] = rng.uniform(12.0, 80.0)
        out = active_set_reference(s, x0, np.zeros(3), a_prev, q_fixed=0.0)
        plan = mpc.solve(x0, r0, a_prev)
        plan_other_r = mpc.solve(x0, 10 * r0, a_prev)
        ref, _ = out
        if ref is None:
            assert plan.status is PlanStatus.INFEASIBLE
        else:
            np.testing.assert_allclose(plan.accel, ref[0], atol=1e-5)
            np.testing.assert_allclose(plan_other_r.accel, plan.accel, atol=1e-9)
            assert plan.qhat == 0.0 and plan.safety_lower_bound == 0.0


def _box_corners(xbar, r, q):
    return np.array([xbar + q * r * np.array(sgn) for sgn in itertools.product((-1.0, 1.0), repeat=3)])


@pytest.mark.parametrize("s", SETTINGS_CASES[:2], ids=["paper", "time_gap"])
def test_every_box_of_planned_tube_satisfies_constraints(s):
    C = np.array([[-1.0, 0.0, s.time_gap_s], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])
    b = np.array([-s.stop_distance_m, s.v_max_mps, -s.v_min_mps])
    rng = np.random.default_rng(3)
    mpc = ConformalTubeMPC(s, SCORES)
    n_solved = 0
    for _ in range(200):
        x0, r0, a_prev = random_state(rng)
        plan = mpc.solve(x0, r0, a_prev)
        if plan.status is not PlanStatus.SOLVED:
            continue
        n_solved += 1
        assert plan.qhat >= 0
        xbars, rs = plan.tube()
        assert xbars.shape == rs.shape == (s.horizon_steps + 1, 3)
        for i in range(s.horizon_steps + 1):
            corners = _box_corners(xbars[i], rs[i], plan.qhat)
            assert np.all(corners @ C.T <= b + 1e-6), (i, plan)
        assert 0.0 <= plan.alpha_hat <= 1.0
        assert plan.safety_lower_bound == max(0.0, 1.0 - 2.0 * plan.alpha_hat)
    assert n_solved > 100


# ---- the safety floor and the qhat cap ------------------------------------------------------------------------------


def test_floor_holds_where_the_paper_qp_trades_qhat_for_speed():
    # Lead at the ego's speed 20 m ahead, v_s far above: the paper's QP gives qhat away for speed tracking,
    # goes below 0 and brakes at a_min; a tube at q(0.05) exists, and the floor QP keeps it.
    x0, r0 = [20.0, 0.0, 12.0], [0.5, 0.7, 0.0]
    paper = ConformalTubeMPC(MPCSettings(**PAPER), SCORES).solve(x0, r0, 0.0)
    assert paper.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE and paper.command == -6.0
    mpc = ConformalTubeMPC(MPCSettings(), SCORES)
    floor, _ = ref_qhat_bounds(MPCSettings())
    assert mpc.floor_quantile == floor
    plan = mpc.solve(x0, r0, 0.0)
    assert plan.ok and plan.floor_active and plan.solves == 1 and plan.detail == ""
    assert plan.qhat == pytest.approx(floor, abs=1e-6) and plan.qhat >= floor
    assert plan.safety_lower_bound >= 1.0 - 2 * 0.05 and plan.command > -1.0
    (z_ref, _), _, held = tube_reference(MPCSettings(), np.array(x0), np.array(r0), 0.0)
    assert held
    np.testing.assert_allclose(np.append(plan.accel, plan.qhat), z_ref, atol=1e-5)


def test_infeasible_floor_falls_back_to_the_paper_qp():
    paper = ConformalTubeMPC(MPCSettings(**PAPER), SCORES)
    mpc = ConformalTubeMPC(MPCSettings(), SCORES)
    # Closing at 12 m/s from 25 m: no tube at q(0.05) (the i = 0 row alone would allow qhat = 30).
    x0, r0 = [25.0, -12.0, 20.0], [0.5, 0.7, 0.0]
    ref = paper.solve(x0, r0, 0.0)
    plan = mpc.solve(x0, r0, 0.0)
    assert plan.status is ref.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE
    assert plan.solves == 2 and not plan.floor_active and plan.qhat == pytest.approx(ref.qhat, abs=1e-6)
    # Fallback to a solved paper plan (rare: the largest feasible qhat lies in [0, q(0.05))).
    x0, r0 = [14.0, -2.0, 20.0], [0.5, 1.4, 0.0]
    ref = paper.solve(x0, r0, 0.0)
    plan = mpc.solve(x0, r0, 0.0)
    assert ref.ok and 0.0 <= ref.qhat < mpc.floor_quantile
    assert plan.ok and plan.solves == 2 and not plan.floor_active and "alpha_floor" in plan.detail
    np.testing.assert_allclose(np.append(plan.accel, plan.qhat), np.append(ref.accel, ref.qhat), atol=1e-6)
    # The i = 0 row alone rules the floor out: one solve, the paper's plan.
    x0, r0 = [11.0, 0.0, 10.0], [0.5, 0.7, 0.0]
    plan, ref = mpc.solve(x0, r0, 0.0), paper.solve(x0, r0, 0.0)
    assert plan.solves == 1 and not plan.floor_active and plan.qhat == pytest.approx(ref.qhat, abs=1e-6)
    # ... and the next step gets the floor back.
    again = mpc.solve([20.0, 0.0, 12.0], [0.5, 0.7, 0.0], 0.0)
    assert again.floor_active and again.qhat >= mpc.floor_quantile


def test_floor_needs_enough_scores_and_cap_above_floor():
    with pytest.raises(ValueError, match=r"alpha_floor=0.05 gives an infinite quantile .*\(need n >= 19"):
        ConformalTubeMPC(MPCSettings(), SCORES[:10])
    assert ConformalTubeMPC(MPCSettings(alpha_floor=None), SCORES[:10]).floor_quantile is None
    with pytest.raises(ValueError, match="qhat_cap=1.0 is below the floor"):
        ConformalTubeMPC(MPCSettings(qhat_cap=1.0), SCORES)


def _half_normal(n):
    from statistics import NormalDist

    return np.array([NormalDist().inv_cdf(0.5 + 0.5 * (i + 0.5) / n) for i in range(n)])


@pytest.mark.parametrize("v", [10.0, 15.0])
def test_tiny_tube_no_longer_rewards_opening_the_gap(v):
    # Oracle-like perception: sigma = 0.05 m, sigma' = 0.1 m/s, a lead at the ego's speed 30 m ahead.
    scores = _half_normal(10_000)
    x0, r0 = [30.0, 0.0, v], [0.05, 0.1, 0.0]
    paper = ConformalTubeMPC(MPCSettings(**PAPER), scores).solve(x0, r0, 0.0)
    assert paper.ok and paper.command < -2.0 and paper.qhat > 60  # the measured problem: brake to earn qhat
    plan = ConformalTubeMPC(MPCSettings(), scores).solve(x0, r0, 0.0)
    assert plan.ok and plan.command > 0.0 and plan.qhat == scores[-1]
    assert plan.safety_lower_bound == pytest.approx(1.0 - 2.0 / (scores.size + 1))


def test_safety_bound_matches_miscoverage_of_scores():
    mpc = ConformalTubeMPC(MPCSettings(), SCORES)
    plan = mpc.solve([25.0, -1.0, 12.0], [0.4, 0.5, 0.0], 0.0)
    assert plan.ok
    n_hat = np.sum(SCORES <= plan.qhat)
    assert plan.alpha_hat == pytest.approx(1 - n_hat / (SCORES.size + 1))


# ---- statuses and fail-safe --------------------------------------------------------------------------------------


def _assert_failsafe(plan, s, status):
    assert plan.status is status, plan
    assert plan.command == s.a_min_mps2
    np.testing.assert_array_equal(plan.accel, np.full(s.horizon_steps, s.a_min_mps2))
    assert plan.safety_lower_bound == 0.0 and plan.alpha_hat == 1.0
    assert not plan.ok and plan.detail


def test_contingency_when_current_headway_is_unsafe():
    s = MPCSettings()
    mpc = ConformalTubeMPC(s, SCORES)
    plan = mpc.solve([7.0, 0.0, 15.0], [0.5, 0.6, 0.0], 1.0)
    _assert_failsafe(plan, s, PlanStatus.CONTINGENCY_QHAT_NEGATIVE)
    # The i = 0 row bounds qhat: (d0 - d_s) / sigma0 = -6.
    assert plan.qhat == pytest.approx(-6.0, abs=1e-6)


def test_current_row_bounds_qhat_even_when_future_is_safe():
    # Lead far faster than the ego: the future boxes are roomy, the current one is the binding row.
    s = MPCSettings()
    plan = ConformalTubeMPC(s, SCORES).solve([12.0, 8.0, 10.0], [1.0, 0.1, 0.0], 0.0)
    assert plan.ok and plan.qhat == pytest.approx(2.0, abs=1e-6)


def test_unbounded_when_tube_has_zero_size_without_cap():
    for kw in (PAPER, {"qhat_cap": None}):  # with the floor: both solves are unbounded
        s = MPCSettings(**kw)
        plan = ConformalTubeMPC(s, SCORES).solve([40.0, 0.0, 15.0], [0.0, 0.0, 0.0], 0.0)
        _assert_failsafe(plan, s, PlanStatus.UNBOUNDED)
        assert plan.solves == (1 if kw is PAPER else 2)


def test_cap_bounds_qhat_at_largest_score_and_zero_tube_is_solved():
    s = MPCSettings()
    mpc = ConformalTubeMPC(s, SCORES)
    assert mpc.qhat_cap == SCORES.max()
    plan = mpc.solve([40.0, 0.0, 15.0], [0.0, 0.0, 0.0], 0.0)
    # Zero tube: every qhat is safe; the cap stops the reward where alpha_hat stops falling.
    assert plan.ok and plan.qhat == SCORES.max()
    assert plan.alpha_hat == pytest.approx(1.0 / (SCORES.size + 1))
    # The i = 0 bound, when lower, still wins (min of the two).
    plan = mpc.solve([12.0, 8.0, 10.0], [1.0, 0.1, 0.0], 0.0)
    assert plan.ok and plan.qhat == pytest.approx(2.0, abs=1e-6)
    fixed = ConformalTubeMPC(MPCSettings(qhat_cap=3.0, alpha_floor=None), SCORES)
    assert fixed.qhat_cap == 3.0 and fixed.solve([40.0, 0.0, 15.0], [0.05, 0.1, 0.0], 0.0).qhat == 3.0


def test_infeasible_current_state_rows():
    s = MPCSettings()
    mpc = ConformalTubeMPC(s, SCORES)
    _assert_failsafe(
        mpc.solve([40.0, 0.0, 21.0], [0.5, 0.5, 0.0], 0.0), s, PlanStatus.INFEASIBLE_CURRENT_STATE
    )
    _assert_failsafe(
        mpc.solve([40.0, 0.0, -0.5], [0.5, 0.5, 0.0], 0.0), s, PlanStatus.INFEASIBLE_CURRENT_STATE
    )
    # Perfectly known headway below d_s: no qhat can help.
    _assert_failsafe(
        mpc.solve([8.0, 0.0, 10.0], [0.0, 0.5, 0.0], 0.0), s, PlanStatus.INFEASIBLE_CURRENT_STATE
    )
    assert mpc.solve([40.0, 0.0, 15.0], [0.5, 0.5, 0.0], 0.0).ok  # and it recovers


def test_fixed_alpha_infeasible_is_contingency():
    s = MPCSettings()
    mpc = FixedAlphaTubeMPC(s, SCORES, 0.05)
    # Closing at 10 m/s from 25 m: even full braking cannot keep the q(0.05) tube beyond d_s.
    _assert_failsafe(mpc.solve([25.0, -10.0, 20.0], [1.0, 1.0, 0.0], 0.0), s, PlanStatus.INFEASIBLE)


def test_max_iter_status():
    s = MPCSettings(solver_max_iter=1)
    _assert_failsafe(
        ConformalTubeMPC(s, SCORES).solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0), s, PlanStatus.MAX_ITER
    )


@pytest.mark.parametrize(
    "bad", [(math.nan, 0, 0, 0.5, 0.5, 0), (40, 0, 15, math.inf, 0.5, 0), (40, 0, 15, 0.5, 0.5, math.nan)]
)
def test_non_finite_inputs_fail_safe_and_recover(bad):
    s = MPCSettings()
    mpc = ConformalTubeMPC(s, SCORES)
    good = mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0)
    plan = mpc.solve(bad[:3], bad[3:5] + (0.0,), bad[5])
    _assert_failsafe(plan, s, PlanStatus.INVALID_INPUT)
    again = mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0)
    np.testing.assert_allclose(again.accel, good.accel, atol=1e-9)
    for other in (FixedAlphaTubeMPC(s, SCORES, 0.1), NominalMPC(s)):
        _assert_failsafe(
            other.solve([math.nan, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0), s, PlanStatus.INVALID_INPUT
        )


def test_negative_half_size_is_invalid_input():
    s = MPCSettings()
    plan = ConformalTubeMPC(s, SCORES).solve([40.0, 0.0, 15.0], [-0.5, 0.7, 0.0], 0.0)
    _assert_failsafe(plan, s, PlanStatus.INVALID_INPUT)


def test_wrong_shapes_raise():
    mpc = ConformalTubeMPC(MPCSettings(), SCORES)
    for bad_x, bad_r in (([40.0, 0.0], [0.5, 0.7, 0.0]), ([40.0, 0.0, 15.0], [0.5, 0.7]), (40.0, [0, 0, 0])):
        with pytest.raises(ValueError, match=r"xbar0 and r0 must have shape \(3,\)"):
            mpc.solve(bad_x, bad_r, 0.0)
    with pytest.raises(ValueError, match=r"must have shape"):
        mpc.solve(np.zeros((3, 1)), [0.5, 0.7, 0.0], 0.0)


class _FaultySolver:
    """Wraps a real PIQP solver and forces a status: fault injection for the statuses PIQP rarely produces."""

    def __init__(self, real, status, x=None):
        self._real, self._status, self._x = real, status, x
        self.settings = real.settings

    def setup(self, **kw):
        self._real.setup(**kw)

    def update(self, *args, **kw):
        self._real.update(*args, **kw)

    def solve(self):
        self._real.solve()
        return self._status

    @property
    def result(self):
        real = self._real.result
        return SimpleNamespace(x=real.x if self._x is None else self._x, info=real.info)


@pytest.mark.parametrize(
    "status, x, expected",
    [
        (piqp.PIQP_NUMERICS, None, PlanStatus.NUMERICS),
        (piqp.PIQP_UNSOLVED, None, PlanStatus.SOLVER_ERROR),
        (piqp.PIQP_INVALID_SETTINGS, None, PlanStatus.SOLVER_ERROR),
        (piqp.PIQP_PRIMAL_INFEASIBLE, None, PlanStatus.INFEASIBLE),
        (piqp.PIQP_SOLVED, np.array([1.0, math.nan, 0.0, 2.0]), PlanStatus.NUMERICS),
    ],
)
def test_injected_solver_faults_never_leak_junk(status, x, expected):
    s = MPCSettings()
    mpc = ConformalTubeMPC(s, SCORES)
    mpc._solver = _FaultySolver(mpc._solver, status, x)
    _assert_failsafe(mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0), s, expected)


# ---- settings, lead-acceleration option, factory -----------------------------------------------------------------


def test_paper_defaults():
    s = MPCSettings()
    assert (s.horizon_steps, s.dt_s, s.stop_distance_m, s.time_gap_s) == (3, 1.0, 10.0, 0.0)
    assert (s.v_min_mps, s.v_max_mps, s.a_min_mps2, s.a_max_mps2) == (0.0, 20.0, -6.0, 6.0)
    assert (s.r1, s.r2, s.q1, s.q2, s.rho) == (1.0, 5.0, 1.0, 10.0, 100.0)
    # The two deliberate departures from the paper, on by default; None restores the paper's QP.
    assert (s.qhat_cap, s.alpha_floor) == ("max_score", 0.05)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"horizon_steps": 0}, "horizon_steps"),
        ({"dt_s": 0.0}, "dt_s"),
        ({"v_min_mps": 20.0}, "v_min_mps"),
        ({"a_min_mps2": 1.0}, "a_min_mps2"),
        ({"rho": -1.0}, "rho"),
        ({"q2": math.nan}, "q2"),
        ({"lead_accel_min_mps2": 2.0}, "lead_accel_min_mps2"),
        ({"stop_distance_m": -1.0}, "stop_distance_m"),
        ({"solver_preconditioner_iter": -1}, "solver_preconditioner_iter"),
        ({"solver_max_iter": 2.5}, "solver_max_iter"),
        ({"qhat_cap": "max"}, "qhat_cap"),
        ({"qhat_cap": 0.0}, "qhat_cap"),
        ({"qhat_cap": math.inf}, "qhat_cap"),
        ({"qhat_cap": True}, "qhat_cap"),
        ({"alpha_floor": 0.0}, "alpha_floor"),
        ({"alpha_floor": 0.5}, "alpha_floor"),
        ({"alpha_floor": math.nan}, "alpha_floor"),
    ],
)
def test_settings_validation_names_the_field(kw, match):
    with pytest.raises(ValueError, match=match):
        MPCSettings(**kw)


def test_lead_accel_bound_is_off_by_default_and_tightens_when_set():
    assert MPCSettings(**PAPER).lead_accel_min_mps2 is None
    x0, r0 = [30.0, 0.0, 15.0], [0.5, 0.5, 0.0]
    base = ConformalTubeMPC(MPCSettings(**PAPER), SCORES)
    explicit_paper = active_set_reference(MPCSettings(**PAPER), np.array(x0), np.array(r0), 0.0)[0]
    p0 = base.solve(x0, r0, 0.0)
    np.testing.assert_allclose(np.append(p0.accel, p0.qhat), explicit_paper[0], atol=1e-5)
    tight = ConformalTubeMPC(MPCSettings(lead_accel_min_mps2=-2.0, **PAPER), SCORES).solve(x0, r0, 0.0)
    # The binding row is i = 3: it moves by |a_L| (3 dt)^2 / 2 = 9 m; its qhat coefficient is sigma + 3 sigma' = 2.
    # (qhat enters the cost linearly, so a constant shift of the binding row only moves qhat.)
    assert tight.ok and tight.qhat == pytest.approx(p0.qhat - 9.0 / 2.0, abs=1e-6)
    assert tight.alpha_hat > p0.alpha_hat
    harsh = ConformalTubeMPC(MPCSettings(lead_accel_min_mps2=-5.0, **PAPER), SCORES).solve(x0, r0, 0.0)
    assert harsh.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE


def test_make_controller():
    s = MPCSettings()
    assert isinstance(make_controller("conformal_tube", s, SCORES), ConformalTubeMPC)
    fixed = make_controller("fixed_alpha_tube", s, SCORES, alpha=0.1)
    assert isinstance(fixed, FixedAlphaTubeMPC) and fixed.alpha == 0.1
    assert isinstance(make_controller("nominal", s), NominalMPC)
    for name in CONTROLLER_NAMES:
        kw = {"alpha": 0.1} if name == "fixed_alpha_tube" else {}
        assert isinstance(make_controller(name, settings_class(name)(), SCORES, **kw), Controller)
    with pytest.raises(
        ValueError,
        match=r"unknown controller .* \(valid: conformal_tube, fixed_alpha_tube, nominal, safe_tube",
    ):
        make_controller("lqr", s, SCORES)
    with pytest.raises(ValueError, match="needs calibration_scores"):
        make_controller("conformal_tube", s)
    with pytest.raises(ValueError, match="alpha"):
        make_controller("fixed_alpha_tube", s, SCORES)
    with pytest.raises(ValueError, match="infinite quantile"):
        FixedAlphaTubeMPC(s, SCORES[:10], alpha=0.01)


def test_docstring_examples():
    import doctest

    import control.tube_mpc

    result = doctest.testmod(control.tube_mpc)
    assert result.failed == 0 and result.attempted > 0


@pytest.mark.parametrize("name", CONTROLLER_NAMES)
def test_plans_are_not_overwritten_by_later_solves(name):
    kw = {"alpha": 0.1} if name == "fixed_alpha_tube" else {}
    mpc = make_controller(name, None, SCORES, **kw)
    first = mpc.solve([40.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0)
    kept = first.accel.copy()
    second = mpc.solve([50.0, -2.0, 12.0], [0.5, 0.7, 0.0], 1.0)
    assert first.ok and second.ok and not np.allclose(second.accel, kept)
    np.testing.assert_array_equal(first.accel, kept)


def test_recovers_after_failure_statuses():
    s = MPCSettings(**PAPER)
    good = ([35.0, -1.0, 14.0], [0.6, 0.9, 0.0], 0.5)
    reference = ConformalTubeMPC(s, SCORES).solve(*good)
    mpc = ConformalTubeMPC(s, SCORES)
    for bad in (
        ([40.0, 0.0, 15.0], [0.0, 0.0, 0.0], 0.0),  # unbounded
        ([7.0, 0.0, 15.0], [0.5, 0.6, 0.0], 0.0),  # contingency
        ([40.0, 0.0, 25.0], [0.5, 0.6, 0.0], 0.0),  # infeasible current state
    ):
        assert not mpc.solve(*bad).ok
        np.testing.assert_allclose(mpc.solve(*good).accel, reference.accel, atol=1e-9)


def test_first_call_invalid_then_solves_like_a_fresh_controller():
    good = ([35.0, -1.0, 14.0], [0.6, 0.9, 0.0], 0.5)
    reference = ConformalTubeMPC(MPCSettings(), SCORES).solve(*good)
    for bad in (([math.nan, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0), ([40.0, 0.0, 25.0], [0.5, 0.6, 0.0], 0.0)):
        mpc = ConformalTubeMPC(MPCSettings(), SCORES)
        assert not mpc.solve(*bad).ok  # the first call sets PIQP up, even with unusable numbers
        plan = mpc.solve(*good)
        assert plan.ok and plan.floor_active == reference.floor_active
        np.testing.assert_allclose(plan.accel, reference.accel, atol=1e-9)
