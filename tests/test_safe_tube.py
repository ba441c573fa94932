"""The default controller ``safe_tube``: its QP against an independent reference (the problem rebuilt by simulating
the plant and a braking lead, solved by scipy), comfort limits and their exact-penalty slack, the standstill status,
and closed-loop physics: emergency stops of a braking lead, steady following at a time gap."""

from __future__ import annotations

import math

import numpy as np
import pytest

from control import (
    CONTROLLERS,
    DEFAULT_CONTROLLER,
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


def ref_problem(s: SafeTubeSettings, x0, r0, a_prev, q_lo, q_hi, scores):
    """f(z), g(z) <= 0 for z = (a_0..a_N, b_1..b_N, qhat, s_brake, s_up, g_1..g_{N+1}), written from the module
    docstring by stepping the plant: a first step of control_period_s, then N steps of dt."""
    N, dt, tc = s.horizon_steps, s.dt_s, s.control_period_s
    K = N + 1
    steps = [tc] + [dt] * N
    d0, dv0, v0 = x0
    rd, rdv, rv = r0
    # a negative tube speed counts as a standing lead (documented: no credit for a lead that reverses)
    v_lead_hi = max(0.0, v0 + dv0 + max(q_hi, 0.0) * rdv)
    times = np.cumsum(steps)
    # shortfall against the constant-speed path, from the lead simulated at its highest tube speed
    short = [v_lead_hi * t - lead_travel(v_lead_hi, s.lead_brake_mps2, t) for t in times]

    def states(a):
        d, dv, v = d0, dv0, v0
        out = []
        for ai, h in zip(a, steps):
            d += h * dv - 0.5 * h * h * ai
            dv -= h * ai
            v += h * ai
            out.append((d, dv, v))
        return out  # nodes 1..K

    def split(z):
        z = np.asarray(z, dtype=float)
        a, bk = z[:K], z[K : K + N]
        q, sb, su = z[K + N], z[K + N + 1], z[K + N + 2]
        return a, bk, q, sb, su, z[K + N + 3 :]

    def f(z):
        a, bk, q, sb, su, g = split(z)
        w = np.array(steps) / dt
        prev = np.concatenate([[a_prev], a[:-1]])
        J = np.sum(s.r1 * w * a**2 + s.r2 * (a - prev) ** 2)
        J += sum(wk * (s.q1 * x[1] ** 2 + s.q2 * (x[2] - s.v_set_mps) ** 2) for wk, x in zip(w, states(a)))
        J += 1e-3 * np.sum(bk**2)
        J += s.slack_weight * (sb + su) + 0.5e-6 * s.slack_weight * (sb * sb + su * su)
        J += s.gap_weight * np.sum(g) + 0.1 * s.gap_weight * np.sum(g * g)
        return J - s.rho * q

    def g(z):
        a, bk, q, sb, su, gs = split(z)
        rows = []
        for k, (d, _, v) in enumerate(states(a)):
            rd_k = rd + times[k] * rdv
            rows.append(s.stop_distance_m + q * rd_k - d)
            rows.append(v + q * rv - s.v_max_mps)
            rows.append(s.v_min_mps - v + q * rv)
            rows.append(s.stop_distance_m + s.time_gap_s * v - d - gs[k])
        for k, (d, _, v) in enumerate(states(np.concatenate([a[:1], bk]))):
            rows.append(s.stop_distance_m + q * (rd + times[k] * rdv) - (d - short[k]))
            rows.append(s.v_min_mps - v + q * rv)
        rows.extend(s.comfort_brake_mps2 - a - sb)
        rows.append(a_prev - s.jerk_max_mps3 * tc - a[0] - sb)
        rows.append(a[0] - a_prev - s.jerk_max_mps3 * tc - su)
        rows.extend(s.a_min_mps2 - a)
        rows.extend(a - s.comfort_accel_max_mps2)
        rows.extend(s.backup_brake_mps2 - bk)
        rows.extend(bk)
        rows.extend([q - q_hi, -sb, -su, *(-gs)])
        if q_lo > -math.inf:
            rows.append(q_lo - q)
        return np.array(rows)

    return f, g, 2 * N + 4 + K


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
    """The i = 0 rows (d >= d_s, v limits) and the cap bound qhat from above; floor q(alpha_floor)."""
    cap = scores[-1]
    d0, _, v0 = x0
    rd, _, rv = r0
    q_hi = min(cap, (d0 - s.stop_distance_m) / rd)
    if rv > 0:
        q_hi = min(q_hi, (s.v_max_mps - v0) / rv, (v0 - s.v_min_mps) / rv)
    floor = scores[math.ceil((scores.size + 1) * (1 - s.alpha_floor)) - 1]
    return floor, q_hi


def random_state(rng):
    x0 = np.array([rng.uniform(5.0, 90.0), rng.uniform(-8.0, 6.0), rng.uniform(0.0, 20.0)])
    r0 = np.array([math.exp(rng.uniform(math.log(0.05), math.log(2.0))) for _ in range(2)] + [0.0])
    return x0, r0, rng.uniform(-6.0, 2.0)


@pytest.mark.parametrize(
    "s",
    [
        SafeTubeSettings(),
        SafeTubeSettings(horizon_steps=3, time_gap_s=1.8, lead_brake_mps2=-5.0, v_set_mps=15.0, gap_weight=50.0),
    ],
    ids=["default", "short_horizon"],
)
def test_safe_tube_matches_scipy_reference(s):
    from scipy.optimize import LinearConstraint, linprog, minimize

    rng = np.random.default_rng(3)
    mpc = SafeTubeMPC(s, SCORES)
    checked, floors, slacked = 0, set(), 0
    for _ in range(40):
        x0, r0, a_prev = random_state(rng)
        plan = mpc.solve(x0, r0, a_prev)
        floor, q_hi = q_bounds(s, x0, r0, SCORES)
        if q_hi < 0:
            assert plan.status in (PlanStatus.CONTINGENCY_QHAT_NEGATIVE, PlanStatus.STANDSTILL, PlanStatus.INFEASIBLE)
            continue
        q_lo = floor if floor <= q_hi else -math.inf
        f, g, nz = ref_problem(s, x0, r0, a_prev, q_lo, q_hi, SCORES)
        M, h = affine(g, nz)
        lp = linprog(np.zeros(nz), A_ub=M, b_ub=h, bounds=[(None, None)] * nz, method="highs")
        floor_held = q_lo > -math.inf and lp.status == 0
        if not floor_held:
            f, g, nz = ref_problem(s, x0, r0, a_prev, -math.inf, q_hi, SCORES)
            M, h = affine(g, nz)
        assert plan.floor_active is floor_held
        floors.add(floor_held)
        if plan.status is not PlanStatus.SOLVED:
            continue
        H, gr = quadratic(f, nz)
        N, K = s.horizon_steps, s.horizon_steps + 1
        z0 = np.zeros(nz)
        z0[:K] = s.a_min_mps2
        z0[K : K + N] = s.backup_brake_mps2
        z0[K + N] = -300.0
        z0[K + N + 1 : K + N + 3] = 8.0
        z0[K + N + 3 :] = 100.0  # braking hard, a very negative qhat, full slack: feasible where the state allows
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
        a, jt = plan.accel, s.jerk_max_mps3 * s.control_period_s
        np.testing.assert_allclose(a, z[:K], atol=2e-3)
        assert plan.qhat == pytest.approx(z[K + N], abs=2e-3)
        # our whole solution (backup and slacks from the controller) is feasible and as good as the reference
        ours = np.asarray(mpc._solver.result.x).copy()
        ours[:K], ours[K + N] = a, plan.qhat
        assert np.all(g(ours) <= 1e-5)
        assert f(ours) <= res.fun + 1e-5 * (1.0 + abs(res.fun))  # the slack weight makes f large
        assert mpc.last_backup == pytest.approx(tuple(ours[K : K + N]))
        slacked += max(s.comfort_brake_mps2 - a.min(), a_prev - jt - a[0], a[0] - a_prev - jt) > 1e-3
        checked += 1
    assert checked >= 15 and floors == {True, False} and slacked >= 1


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
    # 20 m/s, 40 m behind a lead that is 6 m/s slower: a comfortable first move leaves no safe backup
    plan = mpc.solve([40.0, -6.0, 20.0], [0.05, 0.1, 0.0], 0.0)
    assert plan.ok and plan.command < -3.5  # faster than the jerk limit and beyond service braking
    assert plan.accel.min() >= -6.0 - 1e-9
    assert "beyond comfort" in plan.detail
    # 5 m further back the comfortable move suffices
    assert mpc.solve([45.0, -6.0, 20.0], [0.05, 0.1, 0.0], 0.0).command == pytest.approx(-0.25)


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


def test_lead_accel_keyword_only_tightens():
    mpc = SafeTubeMPC(SafeTubeSettings(lead_brake_mps2=-4.0), HALF_NORMAL)
    base = mpc.solve([45.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0)
    e_base = mpc.last_shortfall_m
    harder = mpc.solve([45.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0, lead_accel_lo_mps2=-8.0)
    assert all(h >= b for h, b in zip(mpc.last_shortfall_m, e_base)) and mpc.last_shortfall_m != e_base
    assert harder.command < base.command
    softer = mpc.solve([45.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0, lead_accel_lo_mps2=-1.0)
    assert softer.command == pytest.approx(base.command, abs=1e-6)  # a milder perceived bound changes nothing
    assert mpc.solve([45.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0, lead_accel_lo_mps2=math.nan).status is (
        PlanStatus.INVALID_INPUT
    )
    # the paper's controllers accept and ignore it
    paper = ConformalTubeMPC(MPCSettings(), HALF_NORMAL)
    p1 = paper.solve([45.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0)
    p2 = paper.solve([45.0, 0.0, 20.0], [0.05, 0.1, 0.0], 0.0, lead_accel_lo_mps2=-8.0)
    np.testing.assert_allclose(p1.accel, p2.accel, atol=1e-9)  # (warm start: equal to rounding)


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"lead_brake_mps2": 0.0}, "lead_brake_mps2 must be < 0"),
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
    assert DEFAULT_CONTROLLER == "safe_tube" and DEFAULT_CONTROLLER in CONTROLLERS
    assert settings_class("safe_tube") is SafeTubeSettings and settings_class("conformal_tube") is MPCSettings
    mpc = make_controller("safe_tube", None, SCORES)
    assert isinstance(mpc, SafeTubeMPC) and isinstance(mpc, Controller)
    with pytest.raises(ValueError, match="needs settings of type SafeTubeSettings"):
        make_controller("safe_tube", MPCSettings(), SCORES)
    with pytest.raises(ValueError, match="takes no options"):
        make_controller("safe_tube", None, SCORES, alpha=0.1)
    with pytest.raises(ValueError, match="valid names: .*safe_tube"):
        settings_class("lqr")
    lifted = coerce_settings("safe_tube", MPCSettings(v_set_mps=12.0))
    assert isinstance(lifted, SafeTubeSettings) and lifted.v_set_mps == 12.0 and lifted.horizon_steps == 4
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
    if brake >= -4.0:  # a lead braking at service level: a comfortable stop, no emergency
        assert "contingency_qhat_negative" not in statuses and cmds.min() >= -3.5 - 1e-6


def test_steady_following_at_20_mps_lands_in_the_iso_time_gap_band():
    # the set speed above the lead's (else the ego cruises at its set speed and a gap is no target)
    s = SafeTubeSettings(v_set_mps=25.0, v_max_mps=30.0)
    for gap0 in (30.0, 70.0):
        ds, vs, cmds, st = closed_loop(20.0, gap0, -1.0, t_brake=1e9, duration=60.0, s=s)
        gap_s = ds[-100:] / vs[-100:]
        assert np.all((gap_s >= 0.8) & (gap_s <= 2.2)), gap_s[[0, -1]]
        assert gap_s[-1] == pytest.approx((10.0 + 1.5 * 20.0) / 20.0, abs=0.05)  # by design: (d_s + T_s v) / v
        assert set(st) == {"solved"}
    jerk = np.diff(cmds) / 0.1
    assert np.abs(jerk).max() <= 2.5 + 1e-6
