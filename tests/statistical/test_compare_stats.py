"""`cosim compare`'s paired tests: exact binomial p-values against scipy, and the coverage of the order-statistic
interval for a median checked exactly and by simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from cosim.study.compare import binomial_two_sided_p, median_interval


@pytest.mark.parametrize("n", [1, 2, 5, 12, 31, 60])
def test_binomial_p_matches_scipy(n: int) -> None:
    for k in range(n + 1):
        assert binomial_two_sided_p(k, n) == pytest.approx(
            stats.binomtest(k, n, 0.5).pvalue, rel=1e-9, abs=1e-12
        )
    assert binomial_two_sided_p(0, 0) == 1.0
    with pytest.raises(ValueError, match="0 <= k <= n"):
        binomial_two_sided_p(3, 2)


@pytest.mark.parametrize("n", [6, 10, 25, 80])
def test_median_interval_has_its_exact_coverage(n: int) -> None:
    """The interval (x_(j), x_(n+1-j)) covers the median with probability 1 - 2 P(Bin(n, 1/2) < j), for any
    continuous distribution: at least 95 %, and j the largest such (j + 1 would fall below)."""
    xs = list(range(n))
    lo, hi = median_interval([float(x) for x in xs])
    j = int(lo) + 1
    assert hi == n - j
    cover = 1 - 2 * stats.binom.cdf(j - 1, n, 0.5)
    assert cover >= 0.95 - 1e-12
    assert 1 - 2 * stats.binom.cdf(j, n, 0.5) < 0.95
    assert median_interval([1.0] * 5) == (-math.inf, math.inf)  # n < 6: no finite 95 % interval


def test_median_interval_covers_a_skewed_median_95_percent() -> None:
    rng = np.random.default_rng(11)
    true = math.log(2.0)  # median of Exp(1)
    reps, n = 4000, 15
    hits = sum(
        lo <= true <= hi
        for lo, hi in (median_interval(rng.exponential(size=n).tolist()) for _ in range(reps))
    )
    # exact coverage at n = 15: 1 - 2 P(Bin(15, 1/2) <= 3) = 0.9648; the simulation's standard error is 0.003
    assert 0.955 <= hits / reps <= 0.975, hits / reps
