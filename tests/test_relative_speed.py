"""The lead-aware state box, the windowed relative speed, its calibration and the plausibility gate (issue 8)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.providers import NoisyProvider, Odometry, TruthView, make_provider
from perception.conformal import conformal_quantile, state_box, state_box_lead_aware
from perception.relative_speed import (
    BoxSettings,
    HeadwayGate,
    WindowedRelativeSpeed,
    clip_dv,
    dv_box,
    dv_scale_factor,
    ego_travel,
    lead_margin,
    relative_speed_score,
    simulate_calibration_windows,
    window_slope,
)


def _lead_history(rng: np.random.Generator, n: int, h: float, b_lo: float, b_hi: float) -> np.ndarray:
    """Lead speeds at n + 1 frames with an arbitrary acceleration history inside [b_lo, b_hi], never reversing."""
    v = [float(rng.uniform(0.0, 25.0))]
    for _ in range(n):
        v.append(max(0.0, v[-1] + float(rng.uniform(b_lo, b_hi)) * h))
    return np.array(v)


def test_lead_aware_two_frame_box_is_exact_for_any_bounded_acceleration() -> None:
    """Noise-free estimates: the lead-aware dv interval holds the current dv for every acceleration history in
    the bounds (the lead's positions advance as SUMO's Euler rule), while Prop. 2's centre misses it."""
    rng = np.random.default_rng(1)
    h, n = 0.1, 10
    s = BoxSettings(lead_accel_min_mps2=-8.0, lead_accel_max_mps2=3.0)
    misses_prop2 = 0
    for _ in range(300):
        vl = _lead_history(rng, n, h, s.lead_accel_min_mps2, s.lead_accel_max_mps2)
        ve0 = float(rng.uniform(0.0, 25.0))
        ae = rng.uniform(-3.0, 2.0, n)
        ve = np.maximum(ve0 + np.concatenate([[0.0], np.cumsum(ae * h)]), 0.0)
        ae = np.diff(ve) / h
        d = 30.0 + np.concatenate([[0.0], np.cumsum((vl[1:] - ve[1:]) * h)])
        dv_true = vl[-1] - ve[-1]
        xbar, r, m = state_box_lead_aware(
            d[-1],
            0.0,
            d[0],
            0.0,
            ve[-1],
            ae,
            h,
            lead_accel_min_mps2=-8.0,
            lead_accel_max_mps2=3.0,
            integration="euler",
        )
        assert r[1] == 0.0
        assert xbar[1] - m[1] - 1e-9 <= dv_true <= xbar[1] + m[1] + 1e-9
        xb0, _ = state_box(d[-1], 0.0, d[0], 0.0, ve[-1], ae, h, integration="euler")
        misses_prop2 += abs(xb0[1] - dv_true) > 0.5
        # the windowed least-squares box too
        box = dv_box(d, np.zeros(n + 1), ve[-1], ae, h, s, "windowed", "euler")
        assert box.dv_centre - box.dv_margin - 1e-9 <= dv_true <= box.dv_centre + box.dv_margin + 1e-9
    assert misses_prop2 > 50  # the histories do change the lead's speed: the test could fail


def test_zero_bounds_give_prop_2_exactly() -> None:
    args = (31.0, 0.4, 35.0, 0.5, 12.0, [0.5] * 10, 0.1)
    xb, r = state_box(*args, integration="euler")
    xb2, r2, m = state_box_lead_aware(
        *args, lead_accel_min_mps2=0.0, lead_accel_max_mps2=0.0, integration="euler"
    )
    np.testing.assert_array_equal(xb, xb2)
    np.testing.assert_array_equal(r, r2)
    assert not m.any()
    with pytest.raises(ValueError, match="lead_accel_min_mps2 <= 0"):
        state_box_lead_aware(*args, lead_accel_min_mps2=1.0, lead_accel_max_mps2=2.0)


def test_window_slope_and_travel_reference() -> None:
    w = window_slope(6, 0.1)
    t = np.arange(6) * 0.1
    assert math.isclose(float(w @ t), 1.0) and abs(float(w.sum())) < 1e-12
    # against numpy's polyfit
    p = np.random.default_rng(0).normal(size=6)
    assert math.isclose(float(w @ p), float(np.polyfit(t, p, 1)[0]), rel_tol=1e-12)
    # ballistic travel of a constant acceleration is exact
    s = ego_travel(10.0, [1.0] * 5, 0.1, "ballistic")
    tt = np.arange(6) * 0.1
    v0 = 10.0 - 0.5
    np.testing.assert_allclose(s, v0 * tt + 0.5 * tt**2, atol=1e-12)
    assert lead_margin(BoxSettings(), 0.25) == pytest.approx(((-9.81 + 3) * 0.125, (3 + 9.81) * 0.125))


def test_settings_are_validated() -> None:
    with pytest.raises(ValueError, match="lead_accel_min_mps2 must be <= 0"):
        BoxSettings(lead_accel_min_mps2=1.0)
    with pytest.raises(ValueError, match=r"window_s must be in \(0, 5\] s"):
        BoxSettings(window_s=0.0)
    with pytest.raises(ValueError, match=r"window_s must be in \(0, 5\] s and finite \(got 60.0\)"):
        BoxSettings(window_s=60.0)  # it had no upper limit
    with pytest.raises(ValueError, match="unknown perception box 'nope'"):
        make_provider("noisy", n_egos=1, step_s=0.1, seed=0, box="nope")
    with pytest.raises(ValueError, match="perception.box_settings"):
        make_provider("noisy", n_egos=1, step_s=0.1, seed=0, box_settings={"bogus": 1})


def test_dv_scale_factor_covers_every_certified_level() -> None:
    rng = np.random.default_rng(3)
    dv = np.sort(np.abs(rng.standard_t(3, 4000)))
    d = np.sort(np.abs(rng.normal(size=4000)))
    k = dv_scale_factor(dv, d)
    for a in np.linspace(0.01, 0.5, 50):
        assert k * conformal_quantile(d, a) >= conformal_quantile(dv, a) - 1e-12


def test_clip_to_physics() -> None:
    s = BoxSettings(lead_speed_max_mps=40.0)
    assert clip_dv(-100.0, 100.0, 20.0, s) == (-20.0, 20.0)
    assert clip_dv(-3.0, 1.0, 20.0, s) == (-3.0, 1.0)
    assert clip_dv(-50.0, -30.0, 20.0, s) == (-20.0, 20.0)  # wholly impossible: unknown, not a point


def test_startup_has_no_phantom_half_widths() -> None:
    """Before a lag of frames exists the dv box stays within the physical range (the paper's box gave 99-119 m/s
    at the ensemble's free-road sigma) and shrinks as frames come in."""
    p = make_provider("noisy", n_egos=1, step_s=0.1, seed=4, noisy={"base_scale_m": 3.0})
    halves = []
    for k in range(8):
        e = p.perceive(None, None, [Odometry(20.0, 0.0)], [TruthView(60.0, 0.0)])[0]
        q = conformal_quantile(p.calibration_scores, 0.1)
        half = q * e.r[1] + e.margin[1]
        lo, hi = e.xbar[1] - half, e.xbar[1] + half
        assert lo >= -20.0 - 1e-9 and hi <= 30.0 + 1e-9
        halves.append(half)
        if k == 0:
            assert e.plausibility == "startup"
    paper = make_provider("noisy", n_egos=1, step_s=0.1, seed=4, noisy={"base_scale_m": 3.0}, box="two_frame")
    e0 = paper.perceive(None, None, [Odometry(20.0, 0.0)], [TruthView(60.0, 0.0)])[0]
    assert e0.r[1] * conformal_quantile(paper.calibration_scores, 0.1) > 50.0  # what the paper's box does
    assert halves[-1] == pytest.approx(
        25.0
    )  # sigma 4.8 m at 60 m: the slope knows nothing, physics bounds it
    good = make_provider("noisy", n_egos=1, step_s=0.1, seed=4)
    h = [good.perceive(None, None, [Odometry(20.0, 0.0)], [TruthView(20.0, 0.0)])[0] for _ in range(8)]
    assert h[-1].r[1] * conformal_quantile(good.calibration_scores, 0.1) + h[-1].margin[1] < 10.0


def test_two_frame_box_is_the_papers() -> None:
    """box = two_frame reproduces the paper's provider exactly (the regression suite's conformal_tube runs)."""
    p = NoisyProvider(1, 0.1, seed=9, box="two_frame")
    rng = np.random.default_rng(0)
    mus = []
    for k in range(15):
        e = p.perceive(None, None, [Odometry(15.0, 0.0)], [TruthView(30.0 - 0.2 * k, -2.0)])[0]
        mus.append((e.mu_m, e.sigma_m))
        assert not e.margin.any()
    xb, r = state_box(*mus[-1], *mus[-11], 15.0, [0.0] * 10, 0.1, integration="euler")
    np.testing.assert_array_equal(e.xbar, xb)
    np.testing.assert_array_equal(e.r, r)
    del rng


def test_gate_holds_a_close_lead_that_turns_into_free_road() -> None:
    s = BoxSettings()
    g = HeadwayGate(s, 0.1)
    assert g.check(1.0, 1.4, 0.5, 0.0)[2] == "ok"
    g.set_lead_speed(0.0, 0.5)
    statuses = []
    for _ in range(30):  # 3 s of "free road" while the ego creeps
        lo, hi, st = g.check(66.0, 74.0, 0.0, 0.0)
        statuses.append(st)
        assert hi < 20.0  # never released to free road: the lead cannot have driven away that far
    assert set(statuses) == {"close_range"}
    # a nearer reading (cut-in, or the lead seen again) is always accepted
    assert g.check(1.1, 1.3, 0.0, 0.0)[2] == "ok"


def test_gate_releases_a_far_jump_after_hold_max_outside_close_range() -> None:
    s = BoxSettings(hold_max_s=0.5)
    g = HeadwayGate(s, 0.1)
    g.check(29.0, 31.0, 20.0, 0.0)
    g.set_lead_speed(19.0, 21.0)
    sts = [g.check(66.0, 74.0, 20.0, 0.0)[2] for _ in range(8)]
    assert sts[:5] == ["held"] * 5 and sts[5] == "ok"


def test_gate_accepts_physically_possible_motion() -> None:
    g = HeadwayGate(BoxSettings(), 0.1)
    g.check(19.5, 20.5, 10.0, 0.0)
    g.set_lead_speed(14.0, 16.0)  # the lead is faster: the gap opens by ~0.5 m per step
    for k in range(1, 20):
        assert g.check(19.5 + 0.5 * k, 20.5 + 0.5 * k, 10.0, 0.0)[2] == "ok"
        g.set_lead_speed(14.0, 16.0)


def test_provider_held_estimate_brakes_not_accelerates() -> None:
    """A close lead read as free road: the provider reports the held reachable set, not 70 m."""
    p = make_provider("noisy", n_egos=1, step_s=0.1, seed=2)
    for _ in range(15):
        p.perceive(None, None, [Odometry(1.0, -1.0)], [TruthView(3.0, -1.0)])

    class _FreeRoad:  # fault injection: the estimator reads free road for one frame
        def measure(self, d: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
            return np.full_like(d, 79.0), np.full_like(d, 0.5)

    real, p.model = p.model, _FreeRoad()  # type: ignore[assignment]
    e = p.perceive(None, None, [Odometry(0.9, -1.0)], [TruthView(2.9, -1.0)])[0]
    p.model = real
    assert e.plausibility in ("held", "close_range")
    assert e.mu_m < 10.0
    xb, r = e.control_box()
    assert xb[1] <= 0.5  # the lead is not assumed to drive away


def test_windowed_score_calibration_covers_fresh_windows() -> None:
    """Split conformal on simulated calibration windows: the dv interval covers fresh windows at 1 - alpha."""
    from perception.relative_speed import calibration_scores
    from perception.synthetic import HeteroscedasticErrorModel

    m = HeteroscedasticErrorModel()
    s = BoxSettings()
    rng = np.random.default_rng(11)

    def scores(n: int) -> np.ndarray:
        w = simulate_calibration_windows(n, rng, frames=6, step_s=0.1)
        mu, sig = m.measure(w["headway_m"], rng)
        return calibration_scores(w, mu, sig, s, 0.1)

    cal = scores(1500)
    test = np.random.default_rng(12).permutation(scores(1500))
    q = conformal_quantile(cal, 0.1)
    cover = float(np.mean(test <= q))
    # coverage of one calibration set is Beta-distributed around 0.9; 1500 test points: sd ~ 0.011
    assert 0.86 <= cover <= 0.94
    assert relative_speed_score(1.0, 0.0, 1.0, 0.5) == pytest.approx(0.5)


def test_windowed_estimator_reacts_within_a_few_frames() -> None:
    """A lead that starts braking at -6 m/s^2: the windowed box's lower end follows within 0.5 s, where Prop. 2's
    two-frame centre trails by a second."""
    s = BoxSettings()
    est = WindowedRelativeSpeed(s, 0.1)
    h = 0.1
    vl, ve, d = 20.0, 20.0, 40.0
    lows = []
    for k in range(25):
        a = -6.0 if k >= 10 else 0.0
        vl = max(0.0, vl + a * h)
        d += (vl - ve) * h
        box = est.update(d, 0.0, ve, 0.0)
        lows.append((box.dv_centre - box.dv_margin, vl - ve))
    for lo, true in lows[10:]:
        assert lo <= true + 1e-9
    assert lows[15][0] < -2.0  # the braking shows half a second after it began


def test_close_range_never_accelerates_into_a_lost_target() -> None:
    """Ego creeping up to a stopped lead at 1.5 m; the estimator then overestimates several-fold (as the ensemble
    does below 2 m) or reads free road. The provider holds the track, and the real conformal tube MPC given that
    box never commands an acceleration."""
    from control import MPCSettings, make_controller

    p = make_provider("noisy", n_egos=1, step_s=0.1, seed=5)
    mpc = make_controller("conformal_tube", MPCSettings(), p.calibration_scores)
    d, v = 4.0, 1.0
    for _ in range(25):  # approach at 1 m/s down to 1.5 m
        p.perceive(None, None, [Odometry(v, 0.0)], [TruthView(d, -v)])
        d -= v * 0.1
    v = 0.0

    class _Over:  # fault injection: readings 3-40x too far, small sigma
        def __init__(self, reading: float) -> None:
            self.reading = reading

        def measure(self, dd: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
            return np.full_like(dd, self.reading), np.full_like(dd, 0.3)

    real = p.model
    # free road (70 m) for 3 s: never accepted (the lead cannot have driven off that far), held, no acceleration
    p.model = _Over(70.0)  # type: ignore[assignment]
    for _ in range(30):
        e = p.perceive(None, None, [Odometry(v, 0.0)], [TruthView(1.5, 0.0)])[0]
        assert e.plausibility == "close_range"
        assert e.mu_m + 2.0 * e.sigma_m < 30.0
        xb, r = e.control_box()
        assert mpc.solve(xb, r, 0.0).command <= 0.0
    # a several-fold overestimate (5 m for 1.5 m) may become physically consistent, but stays below d_s: no
    # acceleration either
    p.model = _Over(5.0)  # type: ignore[assignment]
    for _ in range(30):
        e = p.perceive(None, None, [Odometry(v, 0.0)], [TruthView(1.5, 0.0)])[0]
        xb, r = e.control_box()
        assert mpc.solve(xb, r, 0.0).command <= 0.0
    p.model = real


def test_point_estimate_is_the_measured_relative_speed_inside_the_box() -> None:
    """`Perception.point` (what safe_tube's nominal branch plans on): behind a lead at constant speed the box's dv
    centre leans towards braking (the lead may brake harder than it may accelerate), the point estimate does not;
    both lie inside the box, and the box's lower end stays where the hard rows need it."""
    p = make_provider("noisy", n_egos=1, step_s=0.1, seed=4)
    shifts, errs = [], []
    for k in range(80):
        e = p.perceive(None, None, [Odometry(15.0, 0.0)], [TruthView(30.0, 0.0)])[0]
        if e.plausibility != "ok" or k < 10:  # a full window
            continue
        lo = e.xbar[1] - e.margin[1] - e.r[1] * 2.0
        hi = e.xbar[1] + e.margin[1] + e.r[1] * 2.0
        assert lo <= e.point[1] <= hi
        assert e.point[0] == e.xbar[0] and e.point[2] == e.xbar[2]
        assert np.array_equal(e.nominal_state(), e.point)
        shifts.append(e.xbar[1])
        errs.append(e.point[1])
    assert len(errs) > 50
    assert np.mean(shifts) < -0.5  # the box centre: the lead-acceleration shift, (-9.81 + 3) lag_eff / 2
    assert abs(np.mean(errs)) < 0.3  # the point estimate: the measured relative speed (true 0)
