"""Intervals for study reports: Clopper-Pearson for episode rates, an episode-clustered interval for coverage.

The two special functions they need (the inverse regularised incomplete beta function and the Student t
quantile) are computed here, in double precision, instead of imported from scipy.special: its import costs
0.17-0.27 s of CPU, serial on every study's report and on `cosim report` (tests/statistical checks them against
scipy to 1e-12).

Steps within one closed-loop episode are strongly correlated (design effects of 2.6-70x were measured), so a
coverage pooled over steps gets its interval from the episodes (a delete-one-episode jackknife of the ratio
estimator, on the logit scale), not from a per-step binomial. Both are checked by simulation in tests/statistical.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

_TINY = 1e-300
_EPS = 1e-16
LARGE_DF = 1e6
"""From this many degrees of freedom on, `t_quantile` uses its large-df expansion."""


def _beta_cf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz), converging for x < (a+1)/(a+b+2)."""
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > _TINY else _TINY)
    h = d
    for m in range(1, 20_000):
        m2 = 2 * m
        for aa in (
            m * (b - m) * x / ((qam + m2) * (a + m2)),
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
        ):
            d = 1.0 + aa * d
            d = 1.0 / (d if abs(d) > _TINY else _TINY)
            c = 1.0 + aa / c
            c = c if abs(c) > _TINY else _TINY
            delta = d * c
            h *= delta
        if abs(delta - 1.0) < _EPS:
            return h
    raise ArithmeticError(f"incomplete beta: no convergence for a={a}, b={b}, x={x}")  # pragma: no cover


def _log_beta_pdf(a: float, b: float, x: float) -> float:
    """log of x^(a-1) (1-x)^(b-1) / B(a, b), for 0 < x < 1."""
    return (
        math.lgamma(a + b)
        - math.lgamma(a)
        - math.lgamma(b)
        + (a - 1.0) * math.log(x)
        + (b - 1.0) * math.log1p(-x)
    )


def betainc(a: float, b: float, x: float) -> float:
    """Regularised incomplete beta function I_x(a, b) for a, b > 0 and 0 <= x <= 1."""
    if not (a > 0 and b > 0 and 0.0 <= x <= 1.0):
        raise ValueError(f"betainc needs a, b > 0 and 0 <= x <= 1 (got a={a}, b={b}, x={x})")
    if x == 0.0 or x == 1.0:
        return x
    front = math.exp(
        math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    )
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _beta_cf(a, b, x) / a
    return 1.0 - front * _beta_cf(b, a, 1.0 - x) / b


def betaincinv(a: float, b: float, p: float) -> float:
    """The x in [0, 1] with I_x(a, b) = p: Newton's method on the bracket [lo, hi], bisection where a step
    would leave it or shrinks too slowly (I_x is increasing in x, so the bracket always holds the root).

    The bisection is geometric while the bracket spans orders of magnitude: a root like 1e-150 (a = 2, p = 1e-300)
    is then reached in tens of steps, where halving stopped near 1e-121; and Newton's steps toward a root of x^a
    with a large a shrink by only 1 - 1/a per step (a = 1e4, p = 1e-300 ran out of steps 3 % off), so a step that
    is not at most half the one before it is a bisection instead (Numerical Recipes' rtsafe). Above betainc's
    switch point the upper tail is solved for, so p near 1 keeps its digits too."""
    if not (a > 0 and b > 0 and 0.0 <= p <= 1.0):
        raise ValueError(f"betaincinv needs a, b > 0 and 0 <= p <= 1 (got a={a}, b={b}, p={p})")
    if p == 0.0 or p == 1.0:
        return p
    lo, hi = 0.0, 1.0
    x = min(max(a / (a + b), 1e-3), 1.0 - 1e-3)  # the mean: a start inside the bracket
    step_before = step = 2.0  # the last two step lengths (none yet: larger than the bracket)
    q, switch = 1.0 - p, (a + 1.0) / (a + b + 2.0)  # q exact for p > 0.5 (Sterbenz)
    for _ in range(2000):
        # I_x - p from the side betainc sums directly: above its switch the upper tail I_{1-x}(b, a) against
        # 1 - p, as 1 - I_x(a, b) lost the digits of a tail of 1e-15 to cancellation (x 1e-3 off at p = 1 - 1e-15)
        f = betainc(a, b, x) - p if x < switch else q - betainc(b, a, 1.0 - x)
        if f == 0.0:
            return x
        if f < 0.0:
            lo = x
        else:
            hi = x
        log_pdf = _log_beta_pdf(a, b, x)
        nxt = x - f / math.exp(log_pdf) if -700.0 < log_pdf < 700.0 else math.nan
        if not lo < nxt < hi or abs(nxt - x) > 0.5 * step_before:  # also NaN: a flat or overflowing density
            floor = max(lo, _TINY)
            nxt = math.sqrt(floor) * math.sqrt(hi) if hi > 4.0 * floor else 0.5 * (lo + hi)
        if abs(nxt - x) <= 4 * _EPS * max(nxt, _TINY) or hi - lo <= 4 * _EPS * max(hi, _TINY):
            return nxt
        step_before, step = step, abs(nxt - x)
        x = nxt
    return x  # pragma: no cover - bisection at worst: the bracket's width or its order of magnitude halves


def t_quantile(df: float, p: float) -> float:
    """Quantile of Student's t distribution with df > 0 degrees of freedom at 0 < p < 1.

    P(|T| > t) = I_{df / (df + t^2)}(df / 2, 1 / 2), so t follows from the inverse incomplete beta."""
    if not (df > 0 and 0.0 < p < 1.0):
        raise ValueError(f"t_quantile needs df > 0 and 0 < p < 1 (got df={df}, p={p})")
    if p == 0.5:
        return 0.0
    if df >= LARGE_DF:
        # the incomplete beta with b = df / 2 this large loses digits (1e-4 relative at df = 1e12): Cornish-Fisher
        # around the normal quantile instead, its error O(z^9 / df^4) (< 1e-14 relative here)
        from statistics import NormalDist

        z, g = NormalDist().inv_cdf(p), 1.0 / df
        z2 = z * z
        return z * (
            1.0
            + g * (z2 + 1.0) / 4.0
            + g * g * ((5.0 * z2 + 16.0) * z2 + 3.0) / 96.0
            + g**3 * (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) / 384.0
        )
    tail = 2.0 * min(p, 1.0 - p)
    if tail > 0.5:
        # a small t (x near 1): y = 1 - x from its own equation I_y(1/2, df/2) = 1 - tail (1 - 2p exact here),
        # as 1 - x lost digits to cancellation (2.9e-8 relative at df = 1e8)
        y = betaincinv(0.5, 0.5 * df, abs(1.0 - 2.0 * p))
        return math.copysign(math.sqrt(df * y / (1.0 - y)), p - 0.5)
    x = betaincinv(0.5 * df, 0.5, tail)
    t = math.sqrt(df * (1.0 - x) / x) if x > 0 else math.inf
    return t if p > 0.5 else -t


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Exact (conservative) binomial interval for k successes in n trials; (0, 1) when n = 0."""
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
    q = t_quantile(m - 1, 0.5 + confidence / 2)
    centre = math.log(r / (1 - r))
    lo = 1.0 / (1.0 + math.exp(-(centre - q * se)))
    hi = 1.0 / (1.0 + math.exp(-(centre + q * se)))
    return ClusteredRate(r, lo, hi, m, int(total), deff)


def ecdf(values: Sequence[float]) -> tuple[list[float], list[float]]:
    """Sorted finite values and their empirical CDF heights (i / n)."""
    xs = sorted(v for v in values if v is not None and math.isfinite(v))
    n = len(xs)
    return xs, [(i + 1) / n for i in range(n)]
