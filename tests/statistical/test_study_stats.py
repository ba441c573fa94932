"""The study report's intervals, checked against scipy and by simulation.

- The report's own special functions (inverse incomplete beta, Student t quantile) equal scipy.special's.
- Clopper-Pearson equals scipy's exact binomial interval, and its exact coverage (summed over the binomial pmf) is
  >= 95 % at every p.
- The episode-clustered coverage interval holds its 95 % on correlated (beta-binomial) episodes, where the per-step
  binomial interval is far too narrow: the reason the report clusters by episode.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import special, stats

from cosim.study.stats import betainc, betaincinv, clopper_pearson, clustered_rate, ecdf, t_quantile

ROOT = Path(__file__).resolve().parents[2]
SHAPES = [0.5, 1.0, 2.0, 3.0, 7.0, 30.0, 101.0, 999.0, 5000.0]
LEVELS = [1e-6, 1e-3, 0.025, 0.1, 0.5, 0.9, 0.975, 0.999, 1 - 1e-6]


@pytest.mark.parametrize("a", SHAPES)
def test_incomplete_beta_and_its_inverse_match_scipy(a: float) -> None:
    for b in SHAPES:
        for p in LEVELS:
            ref = float(special.betaincinv(a, b, p))
            x = betaincinv(a, b, p)
            assert x == pytest.approx(ref, rel=1e-10, abs=1e-13), (a, b, p)
            for xx in (ref, 0.3, 0.999):
                assert betainc(a, b, xx) == pytest.approx(float(special.betainc(a, b, xx)), abs=5e-11), (
                    a,
                    b,
                    xx,
                )
    assert betaincinv(a, 2.0, 0.0) == 0.0 and betaincinv(a, 2.0, 1.0) == 1.0
    with pytest.raises(ValueError, match="betaincinv needs"):
        betaincinv(a, -1.0, 0.5)


def test_t_quantile_matches_scipy() -> None:
    for df in (1, 2, 3, 5, 10, 29, 100, 1000, 10_000):
        for p in (0.0005, 0.025, 0.1, 0.4, 0.6, 0.9, 0.95, 0.975, 0.995, 0.9995):
            assert t_quantile(df, p) == pytest.approx(float(special.stdtrit(df, p)), rel=1e-10), (df, p)
        assert t_quantile(df, 0.5) == 0.0
    # huge df (the large-df expansion): the incomplete beta lost 1e-4 relative at df = 1e12
    for df in (1e6, 1e8, 1e12, 1e300):
        for p in (1e-12, 0.025, 0.3, 0.7, 0.975, 1 - 1e-12):
            assert t_quantile(df, p) == pytest.approx(float(special.stdtrit(df, p)), rel=1e-13), (df, p)
    with pytest.raises(ValueError, match="t_quantile needs"):
        t_quantile(3, 1.0)


def test_the_report_statistics_import_no_scipy() -> None:
    """scipy.special costs 0.17-0.27 s of CPU to import, serial on a study's report: the intervals do without."""
    code = (
        "import sys; from cosim.study.stats import clopper_pearson, clustered_rate; "
        "clopper_pearson(3, 10); clustered_rate([8.0, 9.0, 7.0], [10.0, 10.0, 10.0]); "
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


@pytest.mark.parametrize("n", [1, 7, 30, 100])
def test_clopper_pearson_matches_scipy(n: int) -> None:
    for k in range(n + 1):
        ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="exact")
        lo, hi = clopper_pearson(k, n)
        assert lo == pytest.approx(ci.low, abs=1e-12) and hi == pytest.approx(ci.high, abs=1e-12)
    assert clopper_pearson(0, 0) == (0.0, 1.0)
    with pytest.raises(ValueError, match="0 <= k <= n"):
        clopper_pearson(3, 2)


@pytest.mark.parametrize("n", [10, 40])
def test_clopper_pearson_exact_coverage_is_at_least_95_percent(n: int) -> None:
    ks = np.arange(n + 1)
    bounds = [clopper_pearson(int(k), n) for k in ks]
    for p in np.linspace(0.005, 0.995, 67):
        pmf = stats.binom.pmf(ks, n, p)
        cover = sum(w for w, (lo, hi) in zip(pmf, bounds) if lo <= p <= hi)
        assert cover >= 0.95 - 1e-9, (p, cover)


def _episodes(rng: np.random.Generator, m: int, p: float, rho: float) -> tuple[np.ndarray, np.ndarray]:
    """m episodes with 50-300 steps each; the steps of one episode share a Beta-distributed rate (ICC rho)."""
    n = rng.integers(50, 300, size=m)
    a = p * (1 - rho) / rho
    b = (1 - p) * (1 - rho) / rho
    rates = rng.beta(a, b, size=m)
    return rng.binomial(n, rates).astype(float), n.astype(float)


def test_clustered_interval_holds_95_percent_where_the_binomial_one_fails() -> None:
    rng = np.random.default_rng(7)
    p, reps, m = 0.9, 2000, 40
    hit_cluster = hit_binom = 0
    deffs = []
    for _ in range(reps):
        y, n = _episodes(rng, m, p, rho=0.1)
        cr = clustered_rate(y, n)
        hit_cluster += cr.lo <= p <= cr.hi
        deffs.append(cr.design_effect)
        r, total = y.sum() / n.sum(), n.sum()
        half = 1.96 * math.sqrt(r * (1 - r) / total)
        hit_binom += r - half <= p <= r + half
    # 2000 replications: the simulation's own standard error is 0.005; the jackknife measured 0.935 here
    assert 0.92 <= hit_cluster / reps <= 0.975, hit_cluster / reps
    assert hit_binom / reps < 0.6, hit_binom / reps
    assert np.median(deffs) > 5  # steps within an episode are far from independent


def test_clustered_interval_on_independent_steps_is_the_binomial_one() -> None:
    rng = np.random.default_rng(3)
    n = np.full(200, 100.0)
    y = rng.binomial(100, 0.8, size=200).astype(float)
    cr = clustered_rate(y, n)
    assert 0.6 < cr.design_effect < 1.6
    assert cr.estimate == pytest.approx(y.sum() / n.sum())
    # edge cases: no steps, one episode
    assert math.isnan(clustered_rate([], []).estimate)
    one = clustered_rate([5.0], [10.0])
    assert one.estimate == 0.5 and (one.lo, one.hi) == (0.0, 1.0)
    full = clustered_rate([10.0, 20.0, 30.0], [10.0, 20.0, 30.0])  # every step covered: CP over 3 episodes
    assert full.estimate == 1.0 and full.hi == 1.0 and full.lo == pytest.approx(clopper_pearson(3, 3)[0])


def test_ecdf() -> None:
    xs, ys = ecdf([3.0, 1.0, math.inf, 2.0, None])  # type: ignore[list-item]
    assert xs == [1.0, 2.0, 3.0] and ys == pytest.approx([1 / 3, 2 / 3, 1.0])
