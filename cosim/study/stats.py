"""Intervals for study reports: Clopper-Pearson for episode rates, an episode-clustered interval for coverage.

Steps within one closed-loop episode are strongly correlated (design effects of 2.6-70x were measured), so a
coverage pooled over steps gets its interval from the ratio estimator's cluster (linearisation) variance with the
episode as the cluster, not from a per-step binomial. Both are checked by simulation in tests/statistical.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Exact (conservative) binomial interval for k successes in n trials; (0, 1) when n = 0."""
    from scipy.stats import beta

    if not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n (got k={k}, n={n})")
    if n == 0:
        return 0.0, 1.0
    a = 1.0 - confidence
    lo = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    return lo, hi


@dataclass(frozen=True)
class ClusteredRate:
    """A rate pooled over clusters (episodes) of correlated trials (steps)."""

    estimate: float
    lo: float
    hi: float
    clusters: int
    trials: int
    design_effect: float
    """Cluster variance over the per-trial binomial variance (1 = independent steps); NaN when undefined."""


def clustered_rate(hits: Sequence[float], trials: Sequence[float], confidence: float = 0.95) -> ClusteredRate:
    """Ratio estimate sum(hits) / sum(trials) with an interval from the between-cluster variance.

    Var(R) ~ m / (m - 1) * sum((y_i - R n_i)^2) / (sum n_i)^2 (linearisation of the ratio estimator), with a t
    quantile on m - 1 degrees of freedom; clusters with no trials are dropped. Clipped to [0, 1].
    """
    from scipy.stats import t as student_t

    pairs = [(float(y), float(n)) for y, n in zip(hits, trials) if n > 0]
    m = len(pairs)
    total = sum(n for _, n in pairs)
    if m == 0 or total <= 0:
        return ClusteredRate(math.nan, 0.0, 1.0, m, 0, math.nan)
    r = sum(y for y, _ in pairs) / total
    if m == 1:
        return ClusteredRate(r, 0.0, 1.0, 1, int(total), math.nan)
    var = m / (m - 1) * sum((y - r * n) ** 2 for y, n in pairs) / total**2
    half = float(student_t.ppf(0.5 + confidence / 2, m - 1)) * math.sqrt(var)
    binom = r * (1 - r) / total
    deff = var / binom if binom > 0 else math.nan
    return ClusteredRate(r, max(0.0, r - half), min(1.0, r + half), m, int(total), deff)


def ecdf(values: Sequence[float]) -> tuple[list[float], list[float]]:
    """Sorted finite values and their empirical CDF heights (i / n)."""
    xs = sorted(v for v in values if v is not None and math.isfinite(v))
    n = len(xs)
    return xs, [(i + 1) / n for i in range(n)]
