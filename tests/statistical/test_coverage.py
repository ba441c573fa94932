"""Coverage validity of split conformal prediction over repeated random splits (in the spirit of MAPIE's
test_coverage_validity), the Prop. 5 certificate alpha_hat, and the 1 - 2 alpha coverage of the Prop. 2 box.

Each check compares a mean over R independent repetitions with its exact bounds, widened by z standard errors,
where z is a Bonferroni-corrected normal quantile for all the checks in this file together.
"""

from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np
import pytest

from perception.conformal import SplitConformalCalibrator, miscoverage, state_box
from perception.synthetic import HeteroscedasticErrorModel

CASES = [(n, alpha) for n in (19, 99, 499) for alpha in (0.05, 0.1, 0.3)]
N_CHECKS = len(CASES) + 3
FAMILY_ERROR = 1e-3
Z = NormalDist().inv_cdf(1 - FAMILY_ERROR / (2 * N_CHECKS))  # Bonferroni over all checks in this file
R, M = 400, 200  # repetitions, test points per repetition


def _se(n: int, k: int) -> float:
    """Standard error of the mean coverage: Beta(k, n+1-k) spread of the conditional coverage + test noise."""
    p = k / (n + 1)
    var_beta = k * (n + 1 - k) / ((n + 1) ** 2 * (n + 2))
    return math.sqrt((var_beta + p * (1 - p) / M) / R)


@pytest.mark.parametrize("n, alpha", CASES)
def test_split_conformal_coverage_validity(n, alpha):
    model = HeteroscedasticErrorModel()
    rng = np.random.default_rng(1000 * n + int(100 * alpha))
    cover = np.empty(R)
    for j in range(R):
        cal = SplitConformalCalibrator().calibrate(*model.calibration_set(n, rng))
        mu, sigma, d = model.calibration_set(M, rng)
        lo, hi = cal.interval(mu, sigma, alpha)
        cover[j] = np.mean((lo <= d) & (d <= hi))
    k = math.ceil((n + 1) * (1 - alpha))
    lower, upper = 1 - alpha, 1 - alpha + 1 / (n + 1)
    se = _se(n, k)
    assert lower - Z * se <= cover.mean() <= upper + Z * se, (cover.mean(), lower, upper, se)


def test_alpha_hat_certificate_holds_for_any_qhat():
    """P(score <= qhat) >= 1 - alpha_hat(qhat) for qhat chosen independently of the test point (Prop. 5)."""
    model = HeteroscedasticErrorModel()
    rng = np.random.default_rng(7)
    n = 99
    gaps = np.empty(R)
    for j in range(R):
        scores = model.calibration_scores(n, rng)
        qhat = rng.uniform(0.0, 4.0)
        test = model.calibration_scores(M, rng)
        gaps[j] = np.mean(test <= qhat) - (1 - miscoverage(scores, qhat))
    assert gaps.mean() >= -Z * gaps.std(ddof=1) / math.sqrt(R)


def test_state_box_covers_true_state_with_probability_one_minus_two_alpha():
    """Prop. 2: x_k in [xbar - q r, xbar + q r] with probability >= 1 - 2 alpha (lead at constant speed)."""
    model = HeteroscedasticErrorModel()
    rng = np.random.default_rng(8)
    cal = SplitConformalCalibrator.from_scores(model.calibration_scores(999, rng))
    alpha = 0.1
    q = cal.quantile(alpha)
    step, n_steps = 0.1, 10
    hits = np.empty(R * 10)
    for j in range(hits.size):
        accels = rng.uniform(-3, 3, n_steps)
        v_lead, v_now = rng.uniform(5, 20), rng.uniform(8, 20)
        v_start = v_now - step * accels.sum()
        s_ego = np.sum((v_start + step * (np.cumsum(accels) - accels)) * step + 0.5 * accels * step**2)
        d_prev = rng.uniform(5, 60)
        d_now = d_prev + v_lead * n_steps * step - s_ego
        (mu, mu_prev), (sig, sig_prev) = model.measure(np.array([d_now, d_prev]), rng)
        xbar, r = state_box(mu, sig, mu_prev, sig_prev, v_now, accels, step)
        x_true = np.array([d_now, v_lead - v_now, v_now])
        hits[j] = np.all(np.abs(x_true - xbar) <= q * r + 1e-9)
    se = math.sqrt(0.25 / hits.size)
    assert hits.mean() >= 1 - 2 * alpha - Z * se
