"""Intervals for study reports: Clopper-Pearson for episode rates, an episode-clustered interval for coverage.

Steps within one closed-loop episode are strongly correlated (design effects of 2.6-70x were measured), so a
coverage pooled over steps gets its interval from the episodes (a delete-one-episode jackknife of the ratio
estimator, on the logit scale), not from a per-step binomial. Both are checked by simulation in tests/statistical.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Exact (conservative) binomial interval for k successes in n trials; (0, 1) when n = 0."""
    # scipy.special, not scipy.stats: the same inverse regularised incomplete beta (beta.ppf calls it), without
    # scipy.stats' ~2 s import, which was the largest fixed cost of a small study's report
    from scipy.special import betaincinv

    if not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n (got k={k}, n={n})")
    if n == 0:
        return 0.0, 1.0
    a = 1.0 - confidence
    lo = 0.0 if k == 0 else float(betaincinv(k, n - k + 1, a / 2))
    hi = 1.0 if k == n else float(betaincinv(k + 1, n - k, 1 - a / 2))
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
    """Ratio estimate sum(hits) / sum(trials) with an interval that treats the episode (cluster) as the unit.

    The interval is a delete-one-episode jackknife on the logit scale with a t quantile on m - 1 degrees of
    freedom: the plain linearised (sandwich) interval undercovered to 87-92 % near 0.9 with 10-40 skewed episodes
    in simulation, this one holds 93-95 % (tests/statistical/test_study_stats.py). When every step (or none) is
    covered the logit is infinite: the Clopper-Pearson interval over episodes is used instead (conservative).
    Clusters with no trials are dropped. The design effect is the linearised cluster variance over the per-step
    binomial one.
    """
    import numpy as np
    from scipy.special import stdtrit  # Student t quantile (scipy.stats.t.ppf without its import cost)

    pairs = [(float(y), float(n)) for y, n in zip(hits, trials) if n > 0]
    m = len(pairs)
    total = sum(n for _, n in pairs)
    if m == 0 or total <= 0:
        return ClusteredRate(math.nan, 0.0, 1.0, m, 0, math.nan)
    y = np.array([p[0] for p in pairs])
    n = np.array([p[1] for p in pairs])
    r = float(y.sum() / total)
    if m == 1:
        return ClusteredRate(r, 0.0, 1.0, 1, int(total), math.nan)
    var = m / (m - 1) * float(((y - r * n) ** 2).sum()) / total**2
    binom = r * (1 - r) / total
    deff = var / binom if binom > 0 else math.nan
    if r <= 0.0 or r >= 1.0:
        k = m if r >= 1.0 else 0
        lo, hi = clopper_pearson(k, m, confidence)
        return ClusteredRate(r, lo if r >= 1.0 else 0.0, 1.0 if r >= 1.0 else hi, m, int(total), deff)
    loo = (y.sum() - y) / np.maximum(total - n, 1e-300)
    loo = np.clip(loo, 1e-12, 1 - 1e-12)
    logits = np.log(loo / (1 - loo))
    se = math.sqrt((m - 1) / m * float(((logits - logits.mean()) ** 2).sum()))
    q = float(stdtrit(m - 1, 0.5 + confidence / 2))
    centre = math.log(r / (1 - r))
    lo = 1.0 / (1.0 + math.exp(-(centre - q * se)))
    hi = 1.0 / (1.0 + math.exp(-(centre + q * se)))
    return ClusteredRate(r, lo, hi, m, int(total), deff)


def ecdf(values: Sequence[float]) -> tuple[list[float], list[float]]:
    """Sorted finite values and their empirical CDF heights (i / n)."""
    xs = sorted(v for v in values if v is not None and math.isfinite(v))
    n = len(xs)
    return xs, [(i + 1) / n for i in range(n)]
