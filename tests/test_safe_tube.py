"""The default controller ``safe_tube``: its QP against an independent reference (the problem rebuilt by simulating
the plant and a braking lead, solved by scipy), comfort limits and their exact-penalty slack, the standstill status,
and closed-loop physics: emergency stops of a braking lead, steady following at a time gap."""

from __future__ import annotations

import math

import numpy as np
import pytest

from control import (
    CONTROLLERS,
    ConformalTubeMPC,
    Controller,
    MPCSettings,
    PlanStatus,
    SafeTubeMPC,
    SafeTubeSettings,
    lead_stop_shortfall,
    make_controller,
    settings_class,
)
from control.registry import coerce_settings

SCORES = np.sort(np.abs(np.random.default_rng(123).standard_t(4, 2000)))
HALF_NORMAL = np.sort(np.abs(np.random.default_rng(5).standard_normal(10_000)))


# ---- independent reference: the QP written from the plant, the lead's worst case and the settings' docstrings ----


def lead_travel(v_lead, brake, t):
    """Distance a lead at v_lead covers in t s braking at `brake` and then standing, by fine time stepping."""
    n = 2000
    h = t / n
    x, v = 0.0, max(v_lead, 0.0)
    for _ in range(n):
        v_next = max(0.0, v + brake * h)
        x += 0.5 * (v + v_next) * h  # exact for piecewise-linear speed (up to the step that stops)
        v = v_next
    return x


def backup_terms(s: SafeTubeSettings, x0, r0, brake=None):
    """The documented linearisation of the backup stop (docs/controller.md): coefficients of
    a_0 and qhat and the right-hand side of  coef_a a_0 + coef_q qhat <= rhs."""
    d0, dv0, v0 = x0
    rd, rdv, _ = r0
    tc = s.control_period_s
    b = -(s.lead_brake_mps2 if brake is None else brake)
    be = -s.backup_brake_mps2
    floor = conformal_floor(s)
    v_t = max(0.0, v0 + dv0 - max(0.0, floor) * rdv)
    v_lo = max(0.0, v0 + s.a_min_mps2 * tc)
    v_hi = max(v_lo, v0 + s.comfort_accel_max_mps2 * tc)
    coef_a = tc * tc / 2 + (v_lo + v_hi) * tc / (2 * be)
    coef_q = rd + v_t / b * rdv
    rhs = d0 - s.stop_distance_m + v_t**2 / (2 * b) + v_t / b * (v0 + dv0 - v_t) - v0 * tc
    rhs -= ((v_lo + v_hi) * v0 - v_lo * v_hi) / (2 * be)
    return coef_a, coef_q, rhs


def conformal_floor(s, scores=None):
    scores = SCORES if scores is None else scores
    return scores[math.ceil((scores.size + 1) * (1 - s.alpha_floor)) - 1]


def ref_problem(s: SafeTubeSettings, x0, r0, a_prev, q_hi, scores, nominal=None):
    """f(z), g(z) <= 0 for z = (a_0..a_N, qhat, s_brake, s_up, g_2..g_{N+1}, s_q), written from the module
    docstring by stepping the plant: a first step of control_period_s, then N steps of dt. The cost and the
    time-gap rows step the point estimate ``nominal`` (default x0), the hard rows the box centre x0."""
    N, dt, tc = s.horizon_steps, s.dt_s, s.control_period_s
    K = N + 1
    steps = [tc] + [dt] * N
    d0, dv0, v0 = x0
    rd, rdv, rv = r0
    times = np.cumsum(steps)
    floor = conformal_floor(s, scores)
    coef_a, coef_q, rhs = backup_terms(s, x0, r0)

    def states(a, x=x0):
        d, dv, v = x
        out = []
        for ai, h in zip(a, steps):
            d += h * dv - 0.5 * h * h * ai
            dv -= h * ai
            v += h * ai
            out.append((d, dv, v))
        return out  # nodes 1..K

    def split(z):
        z = np.asarray(z, dtype=float)
        return z[:K], z[K], z[K + 1], z[K + 2], z[K + 3 : K + 3 + N], z[K + 3 + N]

    def f(z):
        a, q, sb, su, g, sq = split(z)
        w = np.array(steps) / dt
        prev = np.concatenate([[a_prev], a[:-1]])
        J = np.sum(s.r1 * w * a**2 + s.r2 * (a - prev) ** 2)
        xn = states(a, x0 if nominal is None else nominal)
        J += sum(wk * (s.q1 * x[1] ** 2 + s.q2 * (x[2] - s.v_set_mps) ** 2) for wk, x in zip(w, xn))
        J += s.slack_weight * (sb + su) + 0.5e-6 * s.slack_weight * (sb * sb + su * su)
        J += s.gap_weight * np.sum(g) + 0.1 * s.gap_weight * np.sum(g * g)
        return J - s.rho * q + s.floor_weight * sq

    # The lead at the box's lower corner, v + dv - q sigma', brakes at lead_brake from now on and stops (it does
    # not reverse). Its travel to t (by fine time stepping) is convex in its speed: the rows take the tangent at
    # the floor's lower corner u_t (slope min(u_t / |b|, t)), a lower bound for every q, in place of eq. (2)'s
    # constant-speed lead (v + dv) t - q sigma' t.
    v_lc = v0 + dv0
    b = -s.lead_brake_mps2
    u_t = max(0.0, v_lc - max(0.0, floor) * rdv)
    slopes = [min(u_t / b, t) for t in times]
    travel0 = [lead_travel(u_t, s.lead_brake_mps2, t) + sl * (v_lc - u_t) for t, sl in zip(times, slopes)]

    def g(z):
        a, q, sb, su, gs, sq = split(z)
        rows = []
        xn = states(a, x0 if nominal is None else nominal)
        for k, (d, _, v) in enumerate(states(a)):
            lead = (
                travel0[k] - q * slopes[k] * rdv
            )  # replaces the constant-speed lead's v_lc t - q rdv t in d
            rows.append(s.stop_distance_m + q * rd - (d - v_lc * times[k] + lead))
            rows.append(v + q * rv - s.v_max_mps)
            rows.append(s.v_min_mps - v + q * rv)
            if k >= 1:
                rows.append(s.stop_distance_m + s.time_gap_s * xn[k][2] - xn[k][0] - gs[k - 1])
        rows.append(coef_a * a[0] + coef_q * q - rhs)
        rows.extend(s.comfort_brake_mps2 - a - sb)
        rows.append(a_prev - s.jerk_max_mps3 * tc - a[0] - sb)
        rows.append(a[0] - a_prev - s.jerk_max_mps3 * tc - su)
        rows.extend(s.a_min_mps2 - a)
        rows.extend(a - s.comfort_accel_max_mps2)
        rows.extend([q - q_hi, -sb, -su, *(-gs), -sq, floor - q - sq])
        return np.array(rows)

    return f, g, K + 4 + N


def affine(fun, nz):
    E = np.eye(nz)
    g0 = fun(np.zeros(nz))
    return np.column_stack([fun(E[j]) - g0 for j in range(nz)]), -g0


def quadratic(f, nz):
    E = np.eye(nz)
    f0 = f(np.zeros(nz))
    gr = np.array([(f(E[j]) - f(-E[j])) / 2 for j in range(nz)])
    H = np.array([[f(E[j] + E[k]) - f(E[j]) - f(E[k]) + f0 for k in range(nz)] for j in range(nz)])
    return 0.5 * (H + H.T), gr


def q_bounds(s, x0, r0, scores):
    """The i = 0 rows (d >= d_s, v limits) and the cap bound qhat from above."""
    cap = scores[-1]
    d0, _, v0 = x0
    rd, _, rv = r0
    q_hi = min(cap, (d0 - s.stop_distance_m) / rd)
    if rv > 0:
        q_hi = min(q_hi, (s.v_max_mps - v0) / rv, (v0 - s.v_min_mps) / rv)
    return q_hi


def random_point(rng, x0):
    """A point estimate above the box centre, as the lead-aware box gives one (its margin folded in)."""
    return x0 + np.array([rng.uniform(0.0, 1.0) * (rng.random() < 0.3), rng.uniform(0.0, 3.0), 0.0])


def random_state(rng):
    x0 = np.array([rng.uniform(5.0, 90.0), rng.uniform(-8.0, 6.0), rng.uniform(0.0, 20.0)])
    r0 = np.array([math.exp(rng.uniform(math.log(0.05), math.log(2.0))) for _ in range(2)] + [0.0])
    return x0, r0, rng.uniform(-6.0, 2.0)


@pytest.mark.parametrize(
    "s",
    [
        SafeTubeSettings(),
        SafeTubeSettings(
            horizon_steps=3, time_gap_s=1.8, lead_brake_mps2=-5.0, v_set_mps=15.0, gap_weight=50.0
        ),
    ],
    ids=["default", "short_horizon"],
)
def test_safe_tube_matches_scipy_reference(s):
    from scipy.optimize import LinearConstraint, minimize

    rng = np.random.default_rng(3)
    mpc = SafeTubeMPC(s, SCORES)
    K = s.horizon_steps + 1
    checked, floors, slacked = 0, set(), 0
    for i in range(40):
        x0, r0, a_prev = random_state(rng)
        nominal = None if i % 2 else random_point(rng, x0)
        plan = mpc.solve(x0, r0, a_prev, nominal_xbar0=nominal)
        q_hi = q_bounds(s, x0, r0, SCORES)
        if q_hi < 0:
            assert plan.status in (PlanStatus.CONTINGENCY_QHAT_NEGATIVE, PlanStatus.STANDSTILL)
            continue
        f, g, nz = ref_problem(s, x0, r0, a_prev, q_hi, SCORES, nominal)
        M, h = affine(g, nz)
        H, gr = quadratic(f, nz)
        z0 = np.zeros(nz)
        z0[:K] = s.a_min_mps2
        z0[K] = -300.0
        z0[K + 1 : K + 3] = 8.0
        z0[K + 3 :] = 400.0  # braking hard, a very negative qhat, full slack: feasible
        res = minimize(
            f,
            z0,
            jac=lambda z, H=H, gr=gr: H @ z + gr,
            hess=lambda z, H=H: H,
            method="trust-constr",
            constraints=[LinearConstraint(M, -np.inf, h)],
            options={"gtol": 1e-10, "xtol": 1e-12, "maxiter": 8000},
        )
        assert res.success, res.message
        z = np.asarray(res.x)
        if z[K] < 0:
            assert plan.status in (PlanStatus.CONTINGENCY_QHAT_NEGATIVE, PlanStatus.STANDSTILL)
            assert plan.status is PlanStatus.STANDSTILL or plan.qhat == pytest.approx(z[K], abs=2e-3)
            continue
        assert plan.status is PlanStatus.SOLVED
        a, jt = plan.accel, s.jerk_max_mps3 * s.control_period_s
        np.testing.assert_allclose(a, z[:K], atol=2e-3)
        assert plan.qhat == pytest.approx(z[K], abs=2e-3)
        assert plan.floor_active is bool(plan.qhat >= conformal_floor(s))
        floors.add(plan.floor_active)
        # our whole solution (slacks from the controller) is feasible and as good as the reference
        ours = mpc.last_solution()
        ours[:K], ours[K] = a, plan.qhat
        assert np.all(g(ours) <= 1e-5)
        assert f(ours) <= res.fun + 1e-5 * (1.0 + abs(res.fun))  # the slack weights make f large
        assert mpc.last_backup_margin_m >= -1e-6
        slacked += max(s.comfort_brake_mps2 - a.min(), a_prev - jt - a[0], a[0] - a_prev - jt) > 1e-3
        checked += 1
    assert checked >= 15 and floors == {True, False} and slacked >= 1


def test_backup_row_is_conservative_against_a_simulated_joint_stop():
    """Where the linearised backup row holds, the simulated joint stop (ego: a_0 for T_c then backup braking;
    lead: braking as hard as allowed from now, at the box's worst corner) keeps at least d_s at every instant."""
    s = SafeTubeSettings()
    rng = np.random.default_rng(9)
    held = 0
    for _ in range(400):
        x0 = np.array([rng.uniform(5, 80), rng.uniform(-10, 5), rng.uniform(0, 20)])
        r0 = np.array([rng.uniform(0.02, 1.5), rng.uniform(0.02, 1.5), 0.0])
        q = rng.uniform(0, 3)
        a0 = rng.uniform(s.a_min_mps2, s.comfort_accel_max_mps2)
        coef_a, coef_q, rhs = backup_terms(s, x0, r0)
        if coef_a * a0 + coef_q * q > rhs:
            continue
        held += 1
        d, vl = x0[0] - q * r0[0], max(0.0, x0[2] + x0[1] - q * r0[1])
        ve, h = x0[2], 1e-3
        t = 0.0
        while ve > 0 or vl > 0:
            ae = a0 if t < s.control_period_s else s.backup_brake_mps2
            vl_n = max(0.0, vl + s.lead_brake_mps2 * h)
            ve_n = max(0.0, ve + ae * h)
            d += 0.5 * (vl + vl_n) * h - 0.5 * (ve + ve_n) * h
            vl, ve, t = vl_n, ve_n, t + h
            if t > s.control_period_s:  # from T_c on (the node-1 and i = 0 rows cover the first period)
                assert d >= s.stop_distance_m - 1e-2, (x0, r0, q, a0, t, d)
    assert held > 100


def test_shortfall_matches_a_simulated_braking_lead_and_is_monotone():
    for v in (0.0, 3.0, 12.0, 20.0, 33.0):
        for b in (-2.0, -6.0, -9.5):
            es = [lead_stop_shortfall(v, b, t) for t in np.linspace(0.0, 6.0, 25)]
            for t, e in zip(np.linspace(0.0, 6.0, 25), es):
                assert e == pytest.approx(v * t - lead_travel(v, b, t), abs=1e-4)
            assert all(e2 >= e1 - 1e-12 for e1, e2 in zip(es, es[1:]))  # non-decreasing in t
    for t in (0.5, 2.0, 5.0):
        es = [lead_stop_shortfall(v, -6.0, t) for v in np.linspace(-2.0, 30.0, 40)]
        assert all(e2 >= e1 - 1e-12 for e1, e2 in zip(es, es[1:]))  # non-decreasing in v: evaluate at v_hi
    with pytest.raises(ValueError, match="brake_mps2"):
        lead_stop_shortfall(10.0, 0.0, 1.0)


# ---- comfort, standstill, settings --------------------------------------------------------------------------------


def test_comfort_limits_hold_when_no_safety_row_needs_more():
    mpc = SafeTubeMPC(SafeTubeSettings(), HALF_NORMAL)
    # far behind a slow lead: the ego wants to speed up (tracking) and later to brake, within comfort
    for x0, a_prev in (([80.0, 0.0, 5.0], 0.0), ([90.0, -2.0, 16.0], 0.0), ([55.0, 0.0, 10.0], 1.9)):
        plan = mpc.solve(x0, [0.05, 0.1, 0.0], a_prev)
        assert plan.ok
        assert -3.5 - 1e-6 <= plan.command <= 2.0 + 1e-6
        assert abs(plan.command - a_prev) <= 2.5 * 0.1 + 1e-6
        assert np.all(plan.accel >= -3.5 - 1e-6) and np.all(plan.accel <= 2.0 + 1e-6)
        assert "beyond comfort" not in plan.detail


def test_emergency_brakes_beyond_comfort_down_to_a_min():
    mpc = SafeTubeMPC(SafeTubeSettings(), HALF_NORMAL)
    # 20 m/s, 36 m behind a lead 4 m/s slower: the comfortable first move (jerk-limited) leaves no safe tube
    plan = mpc.solve([36.0, -4.0, 20.0], [0.05, 0.1, 0.0], 0.0)
    assert plan.ok and plan.command < -2.5 * 0.1 - 0.5  # beyond the jerk limit
    assert "beyond comfort" in plan.detail and plan.accel.min() >= -6.0 - 1e-9  # the slack, down to a_min
    # 4 m further back the comfortable move suffices
    assert mpc.solve([40.0, -4.0, 20.0], [0.05, 0.1, 0.0], 0.0).command == pytest.approx(-0.25)
    # 3 m closer not even the backup stop (ego at -5 m/s^2, lead at -8) exists: the paper's contingency, a_min
    harsh = mpc.solve([33.0, -4.0, 20.0], [0.05, 0.1, 0.0], 0.0)
    assert harsh.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE and harsh.command == -6.0


def test_standstill_behind_a_stopped_lead_is_its_own_status():
    mpc = SafeTubeMPC(SafeTubeSettings(), HALF_NORMAL)
    # stopped 8 m behind a stopped lead (d < d_s): no safe tube, but the ego stands
    plan = mpc.solve([8.0, 0.0, 0.0], [0.05, 0.1, 0.0], 0.0)
    assert plan.status is PlanStatus.STANDSTILL and plan.command == 0.0 and not plan.ok
    assert plan.safety_lower_bound == 0.0
    creeping = mpc.solve([8.0, -0.05, 0.05], [0.05, 0.1, 0.0], 0.0)
    assert creeping.status is PlanStatus.STANDSTILL and creeping.command == pytest.approx(-0.5)
    # the same state while moving is a contingency at a_min
    moving = mpc.solve([8.0, -5.0, 5.0], [0.05, 0.1, 0.0], 0.0)
    assert moving.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE and moving.command == -6.0
    # the paper's controller reports the stopped case as a contingency (unchanged)
    paper = ConformalTubeMPC(MPCSettings(), HALF_NORMAL).solve([8.0, 0.0, 0.0], [0.05, 0.1, 0.0], 0.0)
    assert paper.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE


def test_at_rest_behind_a_slow_box_the_ego_starts_when_a_standing_lead_leaves_room():
    """A lead cannot reverse. At rest behind a slow, wide box (its lower corner at the floor would drive
    backwards: v + dv - q(alpha_floor) sigma' < 0), with at least 5 m beyond d_s to a lead standing at the box's
    near corner, the ego starts, at the floor. Eq. (2)'s constant-speed lower corner held such an ego at a = 0 for
    ever (the junction-grid phantom of docs/controller.md: [41.44, 4.04, 0] +- [14.82, 3.17, 0])."""
    s = SafeTubeSettings()
    mpc = SafeTubeMPC(s, HALF_NORMAL)
    floor = conformal_floor(s, HALF_NORMAL)
    rng = np.random.default_rng(8)
    states = [([41.44, 4.04, 0.0], [14.82, 3.17, 0.0])]
    for _ in range(60):
        rd, rdv = rng.uniform(0.3, 15.0), rng.uniform(0.3, 4.0)
        x0 = [s.stop_distance_m + floor * rd + rng.uniform(5.0, 30.0), rng.uniform(-0.5, floor * rdv), 0.0]
        states.append((x0, [rd, rdv, 0.0]))
    for x0, r0 in states:
        assert x0[1] - floor * r0[1] < 0.0
        plan = mpc.solve(x0, r0, a_prev=0.0)
        assert plan.status is PlanStatus.SOLVED and plan.floor_active, (x0, r0, plan.detail)
        assert plan.command > 0.0 and max(plan.accel) > 1.0, (x0, r0, plan.accel)


def test_lead_accel_keyword_only_tightens():
    mpc = SafeTubeMPC(SafeTubeSettings(lead_brake_mps2=-5.0), HALF_NORMAL)
    state = ([30.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0)
    base = mpc.solve(*state)
    m_base = mpc.last_backup_margin_m
    harder = mpc.solve(*state, lead_accel_lo_mps2=-9.0)
    assert base.ok and harder.ok and mpc.last_backup_margin_m < m_base  # the lead may stop shorter
    softer = mpc.solve(*state, lead_accel_lo_mps2=-1.0)
    assert softer.command == pytest.approx(base.command, abs=1e-6)  # a milder perceived bound changes nothing
    assert mpc.last_backup_margin_m == pytest.approx(m_base, abs=1e-6)
    assert mpc.solve(*state, lead_accel_lo_mps2=math.nan).status is PlanStatus.INVALID_INPUT
    # the paper's controllers accept and ignore it
    paper = ConformalTubeMPC(MPCSettings(), HALF_NORMAL)
    p1 = paper.solve(*state)
    p2 = paper.solve(*state, lead_accel_lo_mps2=-8.0)
    np.testing.assert_allclose(p1.accel, p2.accel, atol=1e-9)  # (warm start: equal to rounding)


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"lead_brake_mps2": 0.0}, "lead_brake_mps2 must be < 0"),
        ({"lead_brake_mps2": -4.0}, "backup_brake_mps2 must be in"),
        ({"v_min_mps": -1.0}, "v_min_mps must be >= 0"),
        ({"comfort_brake_mps2": -7.0}, "comfort_brake_mps2 must be >= a_min_mps2"),
        ({"comfort_accel_max_mps2": 7.0}, "comfort_accel_max_mps2 must be in"),
        ({"jerk_max_mps3": 0.0}, "jerk_max_mps3 must be > 0"),
        ({"control_period_s": -0.1}, "control_period_s must be > 0"),
        ({"qhat_cap": None}, "qhat_cap must not be None"),
        ({"lead_accel_min_mps2": -3.0}, "lead_accel_min_mps2 must be None"),
        ({"standstill_speed_mps": -1.0}, "standstill_speed_mps must be >= 0"),
        ({"time_gap_s": -1.0}, "time_gap_s must be >= 0"),
    ],
)
def test_settings_validation_names_the_field(kw, match):
    with pytest.raises(ValueError, match=match):
        SafeTubeSettings(**kw)


def test_registry_default_and_settings_classes():
    assert CONTROLLERS.default == "safe_tube"
    assert settings_class("safe_tube") is SafeTubeSettings and settings_class("conformal_tube") is MPCSettings
    mpc = make_controller("safe_tube", None, SCORES)
    assert isinstance(mpc, SafeTubeMPC) and isinstance(mpc, Controller)
    with pytest.raises(ValueError, match="needs settings of type SafeTubeSettings"):
        make_controller("safe_tube", MPCSettings(), SCORES)
    with pytest.raises(ValueError, match="takes no options"):
        make_controller("safe_tube", None, SCORES, alpha=0.1)
    with pytest.raises(ValueError, match=r"valid: .*safe_tube"):
        settings_class("lqr")
    lifted = coerce_settings("safe_tube", MPCSettings(v_set_mps=12.0))
    assert isinstance(lifted, SafeTubeSettings) and lifted.v_set_mps == 12.0 and lifted.time_gap_s == 1.4
    # the paper's defaults are untouched by the subclass
    assert MPCSettings().horizon_steps == 3 and MPCSettings().time_gap_s == 0.0


def test_docstring_examples():
    import doctest

    import control.registry
    import control.safe_tube

    for mod in (control.safe_tube, control.registry):
        result = doctest.testmod(mod)
        assert result.failed == 0 and result.attempted > 0


# ---- closed-loop physics on the exact kinematics (no SUMO): oracle-like perception ---------------------------------


def closed_loop(v0, gap0, lead_brake, t_brake=3.0, duration=30.0, sigma=0.05, s=None, v_lead0=None):
    """Ego behind a lead that brakes at `lead_brake` from t_brake to a stop; perception = truth with the oracle's
    nominal sigma; controller re-solved every 0.1 s. Returns the true headway, ego speed and commands."""
    s = s or SafeTubeSettings()
    mpc = SafeTubeMPC(s, HALF_NORMAL)
    h = 0.1
    d, v, vl = gap0, v0, v0 if v_lead0 is None else v_lead0
    a_prev = 0.0
    ds, vs, cmds, statuses = [], [], [], []
    for k in range(int(duration / h)):
        t = k * h
        al = lead_brake if t >= t_brake and vl > 0 else 0.0
        plan = mpc.solve([d, vl - v, v], [sigma, 2 * sigma, 0.0], a_prev)
        a = plan.command
        ds.append(d)
        vs.append(v)
        cmds.append(a)
        statuses.append(plan.status.value)
        # exact motion, both speeds clamped at 0
        vl_new = max(0.0, vl + al * h)
        xl = (vl + vl_new) / 2 * h if vl + al * h >= 0 else vl * vl / (2 * -al)
        v_new = max(0.0, v + a * h)
        xe = (v + v_new) / 2 * h if v + a * h >= 0 else v * v / (2 * -a)
        d += xl - xe
        v, vl, a_prev = v_new, vl_new, a
        if d <= 0:
            break
    return np.array(ds), np.array(vs), np.array(cmds), statuses


@pytest.mark.parametrize("v0", [15.0, 20.0])
@pytest.mark.parametrize("brake", [-4.0, -6.0, -8.0])
def test_emergency_stop_at_two_second_gap_ends_at_least_d_s_behind(v0, brake):
    ds, vs, cmds, statuses = closed_loop(v0, 2.0 * v0, brake)
    assert ds.min() > 0
    assert vs[-1] < 1e-3
    assert ds[-1] >= 10.0  # d_s
    assert statuses[-1] in ("solved", "standstill")
    if brake >= -4.0:  # a lead braking near service level: no emergency
        assert "contingency_qhat_negative" not in statuses
        if v0 <= 15.0:  # and, from 15 m/s, a comfortable stop (from 20 m/s, a 1.9 s policy gap behind a lead
            # braking harder than -3.5 needs more for a while: docs/controller.md, "Steady following")
            assert cmds.min() >= -3.5 - 1e-6


def test_steady_following_at_20_mps_lands_in_the_iso_time_gap_band():
    # the set speed above the lead's (else the ego cruises at its set speed and a gap is no target)
    s = SafeTubeSettings(v_set_mps=25.0, v_max_mps=30.0)
    for gap0 in (30.0, 70.0):
        ds, vs, cmds, st = closed_loop(20.0, gap0, -1.0, t_brake=1e9, duration=60.0, s=s)
        gap_s = ds[-100:] / vs[-100:]
        assert np.all((gap_s >= 0.8) & (gap_s <= 2.2)), gap_s[[0, -1]]
        assert gap_s[-1] == pytest.approx(
            (10.0 + s.time_gap_s * 20.0) / 20.0, abs=0.05
        )  # by design: (d_s + T_s v) / v
        assert set(st) == {"solved"}
    jerk = np.diff(cmds) / 0.1
    assert np.abs(jerk).max() <= 2.5 + 1e-6


def test_the_smaller_qps_decide_only_with_the_full_qps_plan():
    """The small and the comfortable QP decide a step only when their optimum is the full QP's (relaxation
    feasible, slack multipliers within their weights): the same plans as the full QP alone, on states from
    comfortable driving to emergencies, with each of the three QPs deciding some of them."""
    rng, rng_point = np.random.default_rng(11), np.random.default_rng(12)
    fast = SafeTubeMPC(SafeTubeSettings(), SCORES)
    full = SafeTubeMPC(SafeTubeSettings(), SCORES)
    decided = {0: 0, 1: 0, 2: 0}
    a_prev = 0.0
    for i in range(400):
        x0, r0, a_rand = random_state(rng)
        ap = a_rand if i % 3 == 0 else a_prev  # mostly the controller's own last command, as in the loop
        nominal = random_point(rng_point, x0) if i % 2 else None
        full._level, full._wait = 2, 10**9  # the full QP only
        if i % 2:  # every other step from the small QP up (else the recent steps choose: only a speed-up)
            fast._level = 0
        p, q = fast.solve(x0, r0, ap, nominal_xbar0=nominal), full.solve(x0, r0, ap, nominal_xbar0=nominal)
        assert full._decided_by == 2
        decided[fast._decided_by] += 1
        assert p.status is q.status, (x0, r0, ap)
        if p.ok:
            np.testing.assert_allclose(p.accel, q.accel, atol=1e-3)
            assert p.qhat == pytest.approx(q.qhat, rel=1e-4, abs=1e-4)
            assert p.floor_active is q.floor_active
            assert fast.last_backup_margin_m == pytest.approx(full.last_backup_margin_m, abs=1e-3)
            assert ("beyond comfort" in p.detail) is ("beyond comfort" in q.detail)
            z = fast.last_solution()
            data = fast.qp_data()
            assert np.all(data["G"] @ z <= data["h_u"] + 1e-6)  # a feasible point of the full QP
        a_prev = p.command
    assert min(decided.values()) >= 20, decided


def test_the_plan_keeps_d_s_at_its_knots_behind_a_lead_braking_as_hard_as_allowed():
    """The open-loop claim (the nominal plan as planned keeps d_s) holds at qhat against a lead at the box's lower
    corner that brakes at lead_brake_mps2 from now on and stops (simulated by fine time steps), or harder when
    perception says so: the headway rows are tightened by that lead's shortfall, so Prop. 5's bound is the
    claim's. Some plans sit within 1 m of that edge (the test sees the rows bind)."""
    s = SafeTubeSettings()
    mpc = SafeTubeMPC(s, SCORES)
    rng = np.random.default_rng(21)
    checked = binding = 0
    for i in range(300):
        x0, r0, a_prev = random_state(rng)
        brake = -9.5 if i % 4 == 0 else None
        plan = mpc.solve(x0, r0, a_prev, lead_accel_lo_mps2=brake)
        if not plan.ok:
            continue
        b = s.lead_brake_mps2 if brake is None else brake
        d0, dv0, v0 = x0
        t = x = 0.0
        v = v0
        rooms = []
        for a, h in zip(plan.accel, plan.steps_s):
            x += v * h + 0.5 * a * h * h
            v += a * h
            t += h
            v_lo = v0 + dv0 - plan.qhat * r0[1]  # the lowest lead speed in the box at qhat
            rooms.append(d0 - plan.qhat * r0[0] + lead_travel(v_lo, b, t) - x - s.stop_distance_m)
        assert min(rooms) >= -1e-4, (x0, r0, a_prev, rooms)
        checked += 1
        binding += min(rooms) < 1.0  # m: near the edge
    assert checked >= 150 and binding >= 10, (checked, binding)


def _fresh_piqp(s: SafeTubeSettings, data):
    """The full QP of ``data`` (`SafeTubeMPC.qp_data`) solved from scratch by a new PIQP solver, same settings."""
    import piqp

    solver = piqp.DenseSolver()
    ps = solver.settings
    ps.verbose = False
    ps.eps_abs, ps.eps_rel, ps.max_iter = s.solver_eps_abs, s.solver_eps_rel, s.solver_max_iter
    solver.setup(P=data["P"], c=data["c"], G=data["G"], h_u=data["h_u"], x_l=data["x_l"], x_u=data["x_u"])
    status = solver.solve()
    return status, solver.result.x.copy()


def _walk(rng, n):
    """Correlated states (a random walk, as consecutive control steps are) in the ACC envelope, from open road to
    emergencies: small gaps, fast closing, wide boxes, a_prev anywhere in [a_min, a_max] (slacks needed)."""
    x0, r0, a_prev = np.array([20.0, -2.0, 12.0]), np.array([0.8, 1.2, 0.0]), 0.0
    out = []
    for _ in range(n):
        x0 = x0 + 0.03 * (np.array([25.0, -2.0, 12.0]) - x0) + rng.normal(0.0, [1.5, 0.4, 0.4])
        x0[0], x0[1], x0[2] = np.clip(x0[0], 8.0, 40.0), np.clip(x0[1], -7.0, 3.0), np.clip(x0[2], 0.0, 20.0)
        r0 = np.clip(r0 * np.exp(rng.normal(0.0, 0.12, 3)), [0.2, 0.3, 0.0], [3.0, 5.0, 0.0])
        a_prev = float(np.clip(a_prev + rng.normal(0.0, 0.6), -6.0, 6.0))
        out.append((x0.copy(), r0.copy(), a_prev))
    return out


@pytest.mark.parametrize(
    "tries, kw, seed, min_reduced",
    [
        (2, {}, 31, 0),
        (8, {}, 31, 0),
        (2, {"alpha_floor": None}, 31, 0),
        (2, {"horizon_steps": 3, "dt_s": 0.6}, 31, 0),
        (2, {}, 38, 20),  # a walk through degenerate vertices: sets reduced to their independent rows decide
    ],
    ids=["2_tries", "8_tries", "no_floor", "3_steps", "degenerate"],
)
def test_the_active_set_solve_decides_only_with_the_full_qps_optimum(tries, kw, seed, min_reduced):
    """Where the certified active-set solve decides a full-QP step (a recent active set's KKT point, checked on
    the full QP's numbers), its plan is the optimum of a fresh PIQP solve of the same QP: same status (qhat's
    sign), a and qhat within PIQP's accuracy, feasible for every row and bound, and an objective no worse than
    PIQP's. With 8 tries most guesses are wrong sets first: the certificate must reject each of them."""
    s = SafeTubeSettings(**kw)
    mpc = SafeTubeMPC(s, SCORES)
    mpc.active_set_tries = tries
    rng, rng_point = np.random.default_rng(seed), np.random.default_rng(seed + 1)
    hits = emergencies = negative = reduced = 0
    for i, (x0, r0, a_prev) in enumerate(_walk(rng, 700)):
        nominal = random_point(rng_point, x0) if i % 2 else None
        brake = -9.0 if i % 7 == 0 else None
        plan = mpc.solve(x0, r0, a_prev, nominal_xbar0=nominal, lead_accel_lo_mps2=brake)
        if not (mpc._decided_by == 2 and mpc._by_active_set):
            continue
        hits += 1
        reduced += mpc._act_recent[0][-1] in mpc._act_reduced
        data = mpc.qp_data()
        z = mpc.last_solution()
        status, zp = _fresh_piqp(s, data)
        assert status == __import__("piqp").PIQP_SOLVED
        K, iq = s.horizon_steps + 1, s.horizon_steps + 1
        assert np.all(data["G"] @ z <= data["h_u"] + 1e-8)
        assert np.all(z >= data["x_l"] - 1e-8) and np.all(z <= data["x_u"] + 1e-8)

        def cost(u, d=data):
            return 0.5 * u @ d["P"] @ u + d["c"] @ u

        # the optimum: no worse than PIQP's, up to what PIQP's own infeasibility (within its tolerance) buys
        piqp_excess = max(0.0, float(np.max(data["G"] @ zp - data["h_u"])), float(np.max(data["x_l"] - zp)))
        allowance = 1e-9 * (1.0 + abs(cost(zp))) + max(s.floor_weight, s.slack_weight) * piqp_excess
        assert cost(z) <= cost(zp) + allowance
        np.testing.assert_allclose(z[:K], zp[:K], atol=2e-3)  # PIQP's own accuracy (weights up to 1e5)
        # qhat to PIQP's accuracy in a: a headway row's qhat coefficient can be as small as sigma + sigma' u_t / |b|
        # (a slow lower corner), so a's 1e-3 moves qhat by up to a few 1e-4
        assert z[iq] == pytest.approx(zp[iq], abs=1e-3)
        if zp[iq] < 0.0:
            negative += 1
            assert plan.status in (PlanStatus.CONTINGENCY_QHAT_NEGATIVE, PlanStatus.STANDSTILL)
            if plan.status is PlanStatus.CONTINGENCY_QHAT_NEGATIVE:
                assert plan.qhat == pytest.approx(zp[iq], abs=1e-4)
        else:
            assert plan.status is PlanStatus.SOLVED
            np.testing.assert_allclose(plan.accel, np.clip(zp[:K], s.a_min_mps2, None), atol=2e-3)
            assert mpc.last_backup_margin_m >= -1e-6
        emergencies += bool(z[K + 1] > 1e-6 or z[K + 2] > 1e-6 or zp[iq] < 0.0)
    assert hits >= 150 and emergencies >= 50 and negative >= 10, (hits, emergencies, negative)
    assert reduced >= min_reduced, reduced


def test_without_the_active_set_solve_the_plans_are_the_same():
    """active_set_tries = 0 turns the active-set solve off (PIQP solves every full QP): the same plans."""
    fast, plain = SafeTubeMPC(SafeTubeSettings(), SCORES), SafeTubeMPC(SafeTubeSettings(), SCORES)
    plain.active_set_tries = 0
    for x0, r0, a_prev in _walk(np.random.default_rng(41), 300):
        p, q = fast.solve(x0, r0, a_prev), plain.solve(x0, r0, a_prev)
        assert not plain._by_active_set
        assert p.status is q.status
        if p.ok:
            np.testing.assert_allclose(p.accel, q.accel, atol=2e-3)
            assert p.qhat == pytest.approx(q.qhat, abs=1e-4)
            assert p.floor_active is q.floor_active
    assert fast.active_set_hits >= 100 and plain.active_set_hits == 0, fast.active_set_hits


def test_the_active_set_certificate_rejects_another_states_active_set():
    """A remembered active set that is not optimal for this step (an emergency's, offered on an open road) fails
    its certificate: PIQP decides, with the full QP's plan; the step's own set then certifies the same state."""
    s = SafeTubeSettings()
    mpc = SafeTubeMPC(s, SCORES)
    mpc._level, mpc._wait = 2, 10**9  # the full QP only
    emergency = ([14.0, -6.0, 18.0], [0.8, 1.2, 0.0], 1.5)
    open_road = ([60.0, 0.0, 15.0], [0.5, 0.7, 0.0], 0.0)
    mpc.solve(*emergency)
    assert not mpc._by_active_set and len(mpc._act_recent) == 1
    wrong = mpc._act_recent[0]
    p = mpc.solve(*open_road)
    assert not mpc._by_active_set  # the emergency's set was offered first and rejected
    assert mpc._act_recent[0] is not wrong
    ref = SafeTubeMPC(s, SCORES)
    ref.active_set_tries = 0
    q = ref.solve(*open_road)
    np.testing.assert_allclose(p.accel, q.accel, atol=1e-6)
    again = mpc.solve(*open_road)
    assert mpc._by_active_set and again.status is q.status
    np.testing.assert_allclose(again.accel, q.accel, atol=2e-3)
    assert again.qhat == pytest.approx(q.qhat, abs=1e-4)


# ---- the braking lead's headway rows, as each of the three QPs writes them ---------------------------------------


def _stop_travel(u, b, t):
    """A lead at u (standing if u <= 0) braking at -b from now on and then standing: its travel to t, m."""
    u = max(u, 0.0)
    return u * t - 0.5 * b * t * t if u >= b * t else 0.5 * u * u / b


@pytest.mark.parametrize(
    "kw",
    [
        {},
        {"alpha_floor": None},
        {"horizon_steps": 1},
        {"horizon_steps": 3, "dt_s": 0.6},
        {"lead_brake_mps2": -5.0},
    ],
    ids=["default", "no_floor", "1_step", "3_steps_dt", "lead_brake"],
)
def test_the_three_qps_write_the_same_braking_lead_rows(kw):
    """The headway rows k = 1..K about the braking lead (`_lead_terms`), read from the QP that decided the step
    (the small or the comfortable QP's G and h, the full QP's active-set numbers) and from `qp_data`, equal rows
    rebuilt here: the tangent of the lead's stopping travel (slope by a central difference) at the lower corner
    at q_t = max(0, q(alpha_floor)) (0 without a floor), for the harder of lead_brake and lead_accel_lo, also
    for a lead estimate below zero and sigma' = 0. Each row's lead is a lower bound of the standing-not-reversing
    lead's travel for every q and exact at q_t."""
    s = SafeTubeSettings(**kw)
    mpc = SafeTubeMPC(s, SCORES)
    K, iq, nz = s.horizon_steps + 1, mpc._iq, mpc._nz
    times = np.cumsum([s.control_period_s] + [s.dt_s] * s.horizon_steps)
    q_t = 0.0 if s.alpha_floor is None else max(0.0, conformal_floor(s))
    rng = np.random.default_rng(31)
    decided = {0: 0, 1: 0, 2: 0}
    for i in range(240):
        x0, r0, a_prev = random_state(rng)
        if i % 5 == 1:
            x0[1] = -x0[2] - rng.uniform(0.0, 3.0)  # the lead's estimate v + dv below zero
        if i % 7 == 2:
            r0[1] = 0.0
        lo = -9.5 if i % 4 == 0 else (-1.0 if i % 4 == 1 else None)  # harder / softer than lead_brake
        if i % 2:
            mpc._level = 0
        plan = mpc.solve(x0, r0, a_prev, lead_accel_lo_mps2=lo)
        if mpc._last is None or mpc._decided_by < 0 or plan.status is PlanStatus.INVALID_INPUT:
            continue
        by = mpc._decided_by
        if by in (0, 1):
            qp = mpc._qp0 if by == 0 else mpc._qp1
            G, h = qp[3], qp[5]
            got = [(G[j, :K].copy(), G[j, -1], h[j]) for j in range(K)]
        else:
            got = [(mpc._G[3 * j, :K].copy(), mpc._J_qcol[3 * j], mpc._h[3 * j]) for j in range(K)]
        data = mpc.qp_data()
        decided[by] += 1
        b = -min(s.lead_brake_mps2, s.lead_brake_mps2 if lo is None else lo)
        d0, dv0, v0 = x0
        rd, rdv, _ = r0
        v_lc = v0 + dv0
        u_t = max(0.0, v_lc - q_t * rdv)
        for j, t in enumerate(times):
            eps = 1e-6
            slope = (_stop_travel(u_t + eps, b, t) - _stop_travel(u_t - eps, b, t)) / (2 * eps)
            lead0 = _stop_travel(u_t, b, t) + slope * (v_lc - u_t)  # lead(q) = lead0 - q slope rdv
            # d_s - (d0 - q rd + lead(q) - ego travel) <= 0, ego travel = v0 t + (a's terms in G)
            q_ref, h_ref = rd + slope * rdv, d0 - s.stop_distance_m - v0 * t + lead0
            np.testing.assert_allclose(got[j][0], data["G"][3 * j, :K], atol=1e-12)  # the same a coefficients
            assert got[j][1] == pytest.approx(q_ref, abs=1e-5), (by, i, j)
            assert got[j][2] == pytest.approx(h_ref, abs=1e-5), (by, i, j)
            assert data["G"][3 * j, iq] == pytest.approx(q_ref, abs=1e-5), (i, j)
            assert data["h_u"][3 * j] == pytest.approx(h_ref, abs=1e-5), (i, j)
            for q in (-1.0, 0.0, q_t, 0.5 * q_t, 2.0 * q_t + 0.3, 6.0):
                assert lead0 - q * slope * rdv <= _stop_travel(v_lc - q * rdv, b, t) + 1e-6
            assert lead0 - q_t * slope * rdv == pytest.approx(_stop_travel(v_lc - q_t * rdv, b, t), abs=1e-6)
        assert data["G"].shape == (mpc._m, nz)
    assert min(decided.values()) >= 5, decided
