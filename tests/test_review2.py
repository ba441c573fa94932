"""review2: regression tests for what probing the session's new features found (study dry-run, retry, regress
--case/--keep, cosim compare, the pure-Python special functions)."""

from __future__ import annotations

import math

import pytest

from cosim.study.compare import binomial_two_sided_p, median_interval
from cosim.study.stats import betainc, betaincinv, t_quantile


@pytest.mark.parametrize("n", [1024, 1100, 5000])
def test_paired_tests_past_1023_pairs(n: int) -> None:
    """2.0**n overflowed from n = 1024 (an OverflowError in the report of a cell with that many episodes)."""
    from scipy import stats

    k = n // 2 - 30
    assert binomial_two_sided_p(k, n) == pytest.approx(stats.binomtest(k, n, 0.5).pvalue, rel=1e-12)
    lo, hi = median_interval([float(i) for i in range(n)])
    j = int(lo) + 1  # order statistics cut from each end
    assert int(hi) == n - j
    # the largest j whose coverage 1 - 2 P(Bin(n, 1/2) <= j - 1) is at least 95 %
    assert 1 - 2 * stats.binom.cdf(j - 1, n, 0.5) >= 0.95 > 1 - 2 * stats.binom.cdf(j, n, 0.5)


@pytest.mark.parametrize(
    "a, b, p, x",
    [
        (1e4, 1.0, 1e-300, 10.0**-0.03),  # x^a = p: Newton's slow steps ran out (0.9598, 3 % off)
        (2.0, 1.0, 1e-300, 1e-150),  # x^2 = p: halving stopped near 1e-121
        (1.0, 1.0, 1e-300, 1e-300),
        (1e5, 1.0, 0.5, 0.5**1e-5),
    ],
)
def test_betaincinv_extreme_p_closed_form(a: float, b: float, p: float, x: float) -> None:
    assert betaincinv(a, b, p) == pytest.approx(x, rel=1e-12)


@pytest.mark.parametrize("a, b", [(0.5, 10.0), (1.0, 100.0), (2.5, 1e3), (10.0, 1e4), (1e5, 1e5), (1.0, 1e5)])
def test_betaincinv_p_near_one(a: float, b: float) -> None:
    """I_x - p near p = 1 is now taken from the upper tail: 1 - I_x cancelled a tail of 1e-15 to 1e-3 in x."""
    from scipy import special

    p = 1.0 - 1e-15
    x = betaincinv(a, b, p)
    assert x == pytest.approx(float(special.betaincinv(a, b, p)), rel=1e-9)
    assert 1.0 - betainc(a, b, x) == pytest.approx(1.0 - p, rel=1e-6)


@pytest.mark.parametrize("df", [1.0, 3.0, 1e3, 1e6])
@pytest.mark.parametrize("p", [1e-12, 0.3, 0.5 + 1e-9, 0.975, 1 - 1e-10])
def test_t_quantile_extremes(df: float, p: float) -> None:
    from scipy import stats

    assert t_quantile(df, p) == pytest.approx(float(stats.t.ppf(p, df)), rel=1e-9)
    # df = 1 is the Cauchy distribution: tan(pi (p - 1/2)) = -cot(pi p), in the tail that keeps the digits
    if df == 1.0:
        cauchy = math.copysign(1.0 / math.tan(math.pi * min(p, 1.0 - p)), p - 0.5)
        assert t_quantile(df, p) == pytest.approx(cauchy, rel=1e-9)
