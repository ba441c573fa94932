"""Conformal layer: quantile and miscoverage against brute force, calibrator call order and persistence,
the Prop. 2 state box against simulated kinematics, the synthetic error model (the Prop. 3 tube: test_plant.py)."""

from __future__ import annotations

import doctest
import json
import math
from fractions import Fraction

import numpy as np
import pytest

import perception.conformal as conformal
import perception.synthetic as synthetic
from perception.conformal import (
    NotCalibratedError,
    SortedScores,
    SplitConformalCalibrator,
    conformal_quantile,
    empirical_coverage,
    miscoverage,
    normalized_score,
    state_box,
)
from perception.synthetic import HeteroscedasticErrorModel


def brute_quantile(scores, alpha_exact: Fraction) -> float:
    """inf{q : #{s <= q} >= ceil((n+1)(1-alpha))}, by trying every score as q."""
    n = len(scores)
    need = math.ceil((n + 1) * (1 - alpha_exact))
    candidates = [q for q in sorted(scores) if sum(s <= q for s in scores) >= need]
    if need <= 0:
        return -math.inf
    return candidates[0] if candidates else math.inf


@pytest.mark.parametrize("n", [1, 2, 7, 50])
def test_conformal_quantile_matches_brute_force(n):
    rng = np.random.default_rng(n)
    for trial in range(30):
        scores = rng.exponential(size=n)
        if trial % 3 == 0:
            scores = np.round(scores, 1)  # ties
        alphas = [(Fraction(a), a) for a in rng.uniform(0, 1, 5)]
        alphas += [(Fraction(j, n + 1), j / (n + 1)) for j in range(0, n + 2)]  # every rank boundary, exactly
        alphas += [(Fraction(1), 1.0), (Fraction(0), 0.0)]
        for exact, a in alphas:
            assert conformal_quantile(scores, a) == brute_quantile(list(scores), exact), (n, a)


def test_conformal_quantile_edge_cases():
    s = [3.0, 1.0, 2.0]
    assert conformal_quantile(s, 0.2) == math.inf  # alpha < 1/(n+1) = 0.25
    assert conformal_quantile(s, 0.25) == 3.0
    assert conformal_quantile(s, 0.5) == 2.0
    for bad in (-0.1, 1.5, math.nan):
        with pytest.raises(ValueError, match="alpha must be in"):
            conformal_quantile(s, bad)
    with pytest.raises(ValueError, match="must not be empty"):
        conformal_quantile([], 0.1)
    with pytest.raises(ValueError, match="NaN at index 1"):
        conformal_quantile([1.0, math.nan], 0.1)
    with pytest.raises(ValueError, match="1-D"):
        conformal_quantile(np.ones((2, 2)), 0.1)


def test_miscoverage_matches_brute_force():
    rng = np.random.default_rng(0)
    for n in (1, 5, 100):
        scores = np.sort(np.round(rng.exponential(size=n), 1))
        qs = list(rng.uniform(-1, 5, 20)) + list(scores) + [math.inf, -math.inf, 0.0]
        for q in qs:
            n_hat = sum(1 for s in scores if s <= q)
            assert miscoverage(scores, q) == pytest.approx(1 - n_hat / (n + 1), abs=1e-15)
    assert miscoverage(np.array([1.0, 2.0]), math.nan) == 1.0


def test_miscoverage_is_right_for_unsorted_scores_too():
    # The sorted-scores contract cannot be broken: plain arrays in any order are sorted first, SortedScores are
    # sorted once and read-only, and both give the brute-force count.
    rng = np.random.default_rng(5)
    scores = rng.exponential(size=200)  # unsorted
    sorted_once = SortedScores(scores)
    for q in [*rng.uniform(0.0, 4.0, 30), math.inf, -1.0]:
        want = 1 - np.sum(scores <= q) / 201
        assert miscoverage(scores, q) == pytest.approx(want, abs=1e-15)
        assert miscoverage(sorted_once, q) == pytest.approx(want, abs=1e-15)
        assert miscoverage(list(scores), q) == pytest.approx(want, abs=1e-15)
    with pytest.raises(ValueError, match="read-only"):
        sorted_once.values[0] = 99.0
    with pytest.raises(ValueError, match="read-only"):
        np.asarray(sorted_once)[0] = 99.0
    assert np.all(np.diff(sorted_once.values) >= 0) and len(sorted_once) == 200
    assert SortedScores(sorted_once).values is sorted_once.values  # no second sort, no copy
    with pytest.raises(ValueError, match="NaN"):
        SortedScores([1.0, math.nan])
    cal = SplitConformalCalibrator.from_scores(scores)
    assert cal.sorted_scores.values is cal.scores and cal.miscoverage(1.0) == miscoverage(scores, 1.0)


def test_miscoverage_inverts_quantile():
    scores = np.sort(np.random.default_rng(1).exponential(size=999))
    for alpha in (0.01, 0.05, 0.1, 0.3, 0.9):
        a_hat = miscoverage(scores, conformal_quantile(scores, alpha))
        assert a_hat <= alpha + 1e-12 and a_hat > alpha - 1 / 1000


def test_normalized_score_and_validation():
    np.testing.assert_allclose(normalized_score([10.0, 5.0], [2.0, 0.5], [11.0, 4.0]), [0.5, 2.0])
    with pytest.raises(ValueError, match=r"sigma\[1\] = 0.0"):
        normalized_score([1.0, 1.0], [1.0, 0.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="same shape"):
        normalized_score([1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0])


# ---- calibrator ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "call",
    [
        lambda c: c.quantile(0.1),
        lambda c: c.interval(1.0, 1.0, 0.1),
        lambda c: c.miscoverage(1.0),
        lambda c: c.save("x.npz"),
        lambda c: c.scores,
        lambda c: c.n,
    ],
)
def test_calibrator_out_of_order_calls_raise(call):
    with pytest.raises(NotCalibratedError, match=r"call calibrate\(mu, sigma, d\).* before"):
        call(SplitConformalCalibrator())


def test_calibrator_intervals_and_quantiles():
    rng = np.random.default_rng(2)
    model = HeteroscedasticErrorModel()
    mu, sigma, d = model.calibration_set(500, rng)
    cal = SplitConformalCalibrator().calibrate(mu, sigma, d)
    assert cal.is_calibrated and cal.n == 500
    assert np.all(np.diff(cal.scores) >= 0)
    with pytest.raises(ValueError):
        cal.scores[0] = 1.0  # read-only view
    q = cal.quantile(0.1)
    assert q == conformal_quantile(normalized_score(mu, sigma, d), 0.1)
    lo, hi = cal.interval(np.array([10.0, 20.0]), np.array([1.0, 2.0]), 0.1)
    np.testing.assert_allclose(lo, [10.0 - q, 20.0 - 2 * q])
    np.testing.assert_allclose(hi, [10.0 + q, 20.0 + 2 * q])
    assert cal.miscoverage(q) <= 0.1
    lo_inf, hi_inf = cal.interval(10.0, 1.0, 0.001)
    assert lo_inf == -math.inf and hi_inf == math.inf
    assert empirical_coverage([0.0, 0.0], [1.0, 1.0], [0.5, 2.0]) == 0.5


@pytest.mark.parametrize("suffix", [".npz", ".json"])
def test_calibrator_save_load_round_trip(tmp_path, suffix):
    cal = SplitConformalCalibrator.from_scores(np.random.default_rng(3).exponential(size=257))
    path = cal.save(tmp_path / f"cal{suffix}")
    back = SplitConformalCalibrator.load(path)
    np.testing.assert_array_equal(back.scores, cal.scores)
    assert back.quantile(0.05) == cal.quantile(0.05)


def test_calibrator_load_errors(tmp_path):
    cal = SplitConformalCalibrator.from_scores([1.0, 2.0])
    with pytest.raises(ValueError, match=r"must end in .npz or .json"):
        cal.save(tmp_path / "cal.pkl")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"score_name": "abs_residual_over_sigma", "n": 3, "scores": [1.0, 2.0]}))
    with pytest.raises(ValueError, match="n = 3 but 2 scores"):
        SplitConformalCalibrator.load(bad)
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"score_name": "cqr", "scores": [1.0]}))
    with pytest.raises(ValueError, match="score_name 'cqr'"):
        SplitConformalCalibrator.load(other)
    nan = tmp_path / "nan.npz"
    np.savez(nan, scores=np.array([1.0, np.nan]))
    with pytest.raises(ValueError, match="NaN"):
        SplitConformalCalibrator.load(nan)


# ---- state box (Prop. 2) -----------------------------------------------------------------------------------------


def simulate_ego_lead(d0, v_ego0, v_lead, accels, step, integration="ballistic"):
    """Ego under piecewise-constant accelerations, lead at constant speed; returns final headway and ego speed."""
    x_ego, v, x_lead = 0.0, v_ego0, d0
    for a in accels:
        if integration == "ballistic":
            x_ego += v * step + 0.5 * a * step * step
            v += a * step
        else:
            v += a * step
            x_ego += v * step
        x_lead += v_lead * step
    return x_lead - x_ego, v


def test_state_box_reduces_to_paper_eq8_for_constant_acceleration():
    for a in (-6.0, -1.3, 0.0, 2.5):
        mu, mu_prev, v_now, lag = 23.0, 20.0, 12.0, 1.0
        xbar, r = state_box(mu, 0.4, mu_prev, 0.3, v_now, [a] * 10, 0.1)
        paper = (mu - mu_prev) / lag - 0.5 * a * lag
        assert xbar[1] == pytest.approx(paper, abs=1e-12)
        np.testing.assert_allclose(r, [0.4, 0.7, 0.0])
        assert xbar[0] == mu and xbar[2] == v_now


@pytest.mark.parametrize("integration", ["ballistic", "euler"])
def test_state_box_relative_speed_exact_for_any_acceleration_history(integration):
    rng = np.random.default_rng(4)
    for _ in range(50):
        accels = rng.uniform(-6, 6, rng.integers(1, 15))
        step = rng.choice([0.05, 0.1, 0.2])
        v0, v_lead = rng.uniform(5, 20), rng.uniform(0, 25)
        d_prev = rng.uniform(5, 60)
        d_now, v_now = simulate_ego_lead(d_prev, v0, v_lead, accels, step, integration)
        xbar, _ = state_box(d_now, 0.5, d_prev, 0.5, v_now, accels, step, integration=integration)
        assert xbar[1] == pytest.approx(v_lead - v_now, abs=1e-9)
    # The constant-acceleration formula is off when the acceleration changes within the lag.
    accels = [-6.0] * 5 + [3.0] * 5
    d_now, v_now = simulate_ego_lead(30.0, 15.0, 15.0, accels, 0.1)
    xbar, _ = state_box(d_now, 0.5, 30.0, 0.5, v_now, accels, 0.1)
    paper_last_a = (d_now - 30.0) / 1.0 - 0.5 * 3.0 * 1.0
    assert abs(paper_last_a - (15.0 - v_now)) > 1.0 and xbar[1] == pytest.approx(15.0 - v_now)


def test_state_box_validation():
    with pytest.raises(ValueError, match="at least one acceleration"):
        state_box(1.0, 1.0, 1.0, 1.0, 1.0, [], 0.1)
    with pytest.raises(ValueError, match="step_s"):
        state_box(1.0, 1.0, 1.0, 1.0, 1.0, [0.0], 0.0)
    with pytest.raises(ValueError, match="sigma"):
        state_box(1.0, -1.0, 1.0, 1.0, 1.0, [0.0], 0.1)
    with pytest.raises(ValueError, match="integration"):
        state_box(1.0, 1.0, 1.0, 1.0, 1.0, [0.0], 0.1, integration="rk4")
    xbar, _ = state_box(math.nan, 1.0, 1.0, 1.0, 1.0, [0.0], 0.1)
    assert math.isnan(xbar[0])  # propagates: the MPC fails safe on it


# ---- synthetic error model ---------------------------------------------------------------------------------------


def test_synthetic_model_heteroscedastic_heavy_tailed_and_d_independent_scores():
    model = HeteroscedasticErrorModel()
    rng = np.random.default_rng(6)
    near, far = np.full(20000, 5.0), np.full(20000, 60.0)
    mu_n, s_n = model.measure(near, rng)
    mu_f, s_f = model.measure(far, rng)
    assert np.std(mu_f - far) > 3 * np.std(mu_n - near)  # error grows with distance
    assert np.median(s_f) > 3 * np.median(s_n)
    e = (mu_n - near) / model.scale(near)
    kurt = np.mean((e - e.mean()) ** 4) / np.var(e) ** 2
    assert kurt > 4.0  # heavier tails than a Gaussian (3)
    q_near = np.quantile(normalized_score(mu_n, s_n, near), [0.5, 0.9, 0.99])
    q_far = np.quantile(normalized_score(mu_f, s_f, far), [0.5, 0.9, 0.99])
    np.testing.assert_allclose(q_near, q_far, rtol=0.1)
    scores = model.calibration_scores(1000, np.random.default_rng(0))
    assert scores.shape == (1000,) and np.all(np.diff(scores) >= 0)
    np.testing.assert_array_equal(scores, model.calibration_scores(1000, np.random.default_rng(0)))


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"base_scale_m": 0.0}, "base_scale_m"),
        ({"dof": -1.0}, "dof"),
        ({"sigma_bias": 0.0}, "sigma_bias"),
        ({"calibration_range_m": (10.0, 5.0)}, "calibration_range_m"),
    ],
)
def test_synthetic_model_validation(kw, match):
    with pytest.raises(ValueError, match=match):
        HeteroscedasticErrorModel(**kw)


def test_synthetic_gaussian_limit():
    model = HeteroscedasticErrorModel(dof=math.inf, sigma_log_sd=0.0, sigma_bias=1.0, scale_growth_per_m=0.0)
    mu, sigma, d = model.calibration_set(20000, np.random.default_rng(0))
    assert np.std(mu - d) == pytest.approx(0.3, rel=0.03)
    np.testing.assert_allclose(sigma, 0.3)


@pytest.mark.parametrize("module", [conformal, synthetic])
def test_docstring_examples(module):
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 0
