"""Evaluation metrics for the deep-ensemble headway estimator (paper section 5.2).

Pure functions on arrays: MAE per headway bin, split-conformal interval coverage and width, the interval size a
test set would need for a given coverage, an exact coverage test, and FGSM attacks on both stereo images.
numpy and torch only; the caller renders the images and writes the files.

Conventions: headways ``d`` and means ``mu`` in metres, ``sigma`` the ensemble standard deviation in metres
(sqrt of the mixture variance of eq. 7), ``level`` a coverage rate 1 - alpha. Intervals are the ones of
Prop. 1, ``[mu - q sigma, mu + q sigma]`` with ``q`` the conformal quantile of the normalised scores.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any, Literal

import numpy as np
import torch
from numpy.typing import ArrayLike, NDArray

from perception.conformal import conformal_quantile, conformal_rank

__all__ = [
    "COVERAGE_LEVELS",
    "FGSM_EPSILONS",
    "HEADWAY_BINS_M",
    "TARGET_BINS_M",
    "BinMAE",
    "CoverageTest",
    "FGSMRecord",
    "IntervalStats",
    "RequiredInterval",
    "conditional_coverage",
    "coverage_test",
    "evaluate_predictions",
    "fgsm_perturb",
    "fgsm_predict",
    "fgsm_sweep",
    "gaussian_nll",
    "interval_stats",
    "mae",
    "mae_by_bin",
    "mixture",
    "mixture_torch",
    "required_interval",
    "to_unit_tensor",
    "unit_forward",
]

HEADWAY_BINS_M: tuple[tuple[float, float], ...] = ((0.0, 10.0), (10.0, 20.0), (20.0, 40.0), (40.0, 60.0))
"""Headway bins of the evaluation table (issue section 4), metres."""
TARGET_BINS_M: tuple[tuple[float, float], ...] = ((2.0, 20.0), (20.0, 40.0), (40.0, 60.0))
"""Bins the MAE targets are stated for (0.5 / 1.0 / 1.5 m), metres."""
COVERAGE_LEVELS: tuple[float, ...] = (0.8, 0.9, 0.95)
"""Coverage rates 1 - alpha evaluated."""
FGSM_EPSILONS: tuple[float, ...] = (0.0, 1 / 255, 2 / 255, 4 / 255, 8 / 255, 16 / 255)
"""FGSM step sizes on images scaled to [0, 1]."""

FloatArray = NDArray[np.float64]
# (left, right) images in [0, 1] -> (mu_paths (B, m), var_paths (B, m)); differentiable in both images.
ForwardFn = Callable[[torch.Tensor, torch.Tensor], tuple[torch.Tensor, torch.Tensor]]


def _as_1d(name: str, x: ArrayLike) -> FloatArray:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {a.shape}")
    return a


def _check_same_length(**arrays: FloatArray) -> int:
    lengths = {k: len(v) for k, v in arrays.items()}
    if len(set(lengths.values())) != 1:
        raise ValueError(f"arrays must have the same length, got {lengths}")
    n = next(iter(lengths.values()))
    if n == 0:
        raise ValueError(f"arrays must not be empty: {sorted(lengths)}")
    return n


def _check_level(level: float) -> float:
    if not 0.0 < float(level) < 1.0:
        raise ValueError(f"coverage level must be in (0, 1), got {level!r}")
    return float(level)


def _check_sigma(sigma: FloatArray) -> None:
    if not np.all(np.isfinite(sigma)) or np.any(sigma <= 0.0):
        bad = sigma[~(np.isfinite(sigma) & (sigma > 0.0))][:3]
        raise ValueError(f"sigma must be finite and > 0, got e.g. {bad.tolist()}")


# --------------------------------------------------------------------------------------------- mixture, loss
def mixture(mu_paths: ArrayLike, var_paths: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Gaussian mixture of eq. 7 over the last axis: (mu, var) with var = mean(var_i + mu_i^2) - mu^2."""
    mu_p = np.asarray(mu_paths, dtype=np.float64)
    var_p = np.asarray(var_paths, dtype=np.float64)
    if mu_p.shape != var_p.shape or mu_p.ndim != 2:
        raise ValueError(f"mu_paths and var_paths must both be (B, m), got {mu_p.shape} and {var_p.shape}")
    mu = mu_p.mean(axis=1)
    # Written as mean variance + spread about the mean: same value as eq. 7, no cancellation at 60 m.
    var = var_p.mean(axis=1) + ((mu_p - mu[:, None]) ** 2).mean(axis=1)
    return mu, var


def mixture_torch(mu_paths: torch.Tensor, var_paths: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Torch version of :func:`mixture` (differentiable), inputs (B, m)."""
    mu = mu_paths.mean(dim=1)
    var = var_paths.mean(dim=1) + ((mu_paths - mu[:, None]) ** 2).mean(dim=1)
    return mu, var


def gaussian_nll(d: torch.Tensor, mu: torch.Tensor, var: torch.Tensor) -> torch.Tensor:
    """Per-sample NLL of eq. 6, log var + (d - mu)^2 / var (no constant, no 1/2), any broadcastable shapes."""
    return torch.log(var) + (d - mu) ** 2 / var


# ------------------------------------------------------------------------------------------------------ MAE
@dataclass(frozen=True)
class BinMAE:
    """MAE of the headway estimate over one headway bin [lo_m, hi_m)."""

    lo_m: float
    hi_m: float
    n: int
    """Samples whose true headway falls in the bin."""
    mae_m: float
    """Mean absolute error in metres; NaN when the bin is empty."""

    @property
    def label(self) -> str:
        return f"{self.lo_m:g}-{self.hi_m:g} m"


def mae(mu: ArrayLike, d: ArrayLike) -> float:
    """Mean absolute error E|mu - d| in metres."""
    mu_a, d_a = _as_1d("mu", mu), _as_1d("d", d)
    _check_same_length(mu=mu_a, d=d_a)
    return float(np.mean(np.abs(mu_a - d_a)))


def _bin_mask(d: FloatArray, lo: float, hi: float, top: float) -> NDArray[np.bool_]:
    # Half-open bins; the upper edge of the highest bin is included so that d = 60 m is counted.
    mask = (d >= lo) & (d < hi)
    if hi == top:
        mask |= d == hi
    return mask


def mae_by_bin(
    mu: ArrayLike, d: ArrayLike, bins: Sequence[tuple[float, float]] = HEADWAY_BINS_M
) -> list[BinMAE]:
    """MAE per true-headway bin. Bins are [lo, hi); the highest upper edge is closed. Samples outside every
    bin (e.g. free road reported at the range limit) are not counted in any bin."""
    mu_a, d_a = _as_1d("mu", mu), _as_1d("d", d)
    _check_same_length(mu=mu_a, d=d_a)
    if not bins:
        raise ValueError("bins must not be empty")
    for lo, hi in bins:
        if not hi > lo:
            raise ValueError(f"bin ({lo}, {hi}) must have hi > lo")
    top = max(hi for _, hi in bins)
    err = np.abs(mu_a - d_a)
    out = []
    for lo, hi in bins:
        m = _bin_mask(d_a, lo, hi, top)
        n = int(m.sum())
        out.append(BinMAE(float(lo), float(hi), n, float(err[m].mean()) if n else float("nan")))
    return out


# ------------------------------------------------------------------------------------------------ intervals
@dataclass(frozen=True)
class IntervalStats:
    """Split-conformal intervals [mu - q sigma, mu + q sigma] at one coverage level, on one test set."""

    level: float
    """Target coverage 1 - alpha."""
    q: float
    """Conformal quantile of the calibration scores (inf when alpha < 1/(n_cal + 1))."""
    coverage: float
    """Fraction of test samples whose true headway lies in its interval."""
    n_covered: int
    n: int
    mean_width_m: float
    """Mean interval width 2 q sigma, metres."""
    median_width_m: float


def interval_stats(
    mu: ArrayLike,
    sigma: ArrayLike,
    d: ArrayLike,
    calibration_scores: ArrayLike,
    levels: Iterable[float] = COVERAGE_LEVELS,
) -> list[IntervalStats]:
    """Coverage and width of the conformal intervals of Prop. 1 on a test set, one entry per level."""
    mu_a, s_a, d_a = _as_1d("mu", mu), _as_1d("sigma", sigma), _as_1d("d", d)
    n = _check_same_length(mu=mu_a, sigma=s_a, d=d_a)
    _check_sigma(s_a)
    scores = np.sort(_as_1d("calibration_scores", calibration_scores))
    if scores.size == 0:
        raise ValueError("calibration_scores must not be empty")
    out = []
    for level in levels:
        lv = _check_level(level)
        q = float(conformal_quantile(scores, 1.0 - lv))
        covered = np.abs(mu_a - d_a) <= q * s_a
        width = 2.0 * q * s_a
        out.append(
            IntervalStats(
                level=lv,
                q=q,
                coverage=float(covered.mean()),
                n_covered=int(covered.sum()),
                n=n,
                mean_width_m=float(width.mean()),
                median_width_m=float(np.median(width)),
            )
        )
    return out


@dataclass(frozen=True)
class RequiredInterval:
    """The interval a test set itself needs to reach a coverage level (the paper's Fig. 5f)."""

    level: float
    q_needed: float
    """Smallest multiplier q with empirical coverage >= level of [mu - q sigma, mu + q sigma]."""
    mean_width_m: float
    """Mean width 2 q_needed sigma of those intervals, metres."""
    halfwidth_abs_m: float
    """Smallest constant half-width h with coverage >= level of [mu - h, mu + h] (sigma ignored), metres."""


def _empirical_quantile_up(x: FloatArray, level: float) -> float:
    # Smallest value t in x with mean(x <= t) >= level (no interpolation, so the coverage is reached exactly).
    xs = np.sort(x)
    k = math.ceil(level * xs.size - 1e-9)
    return float(xs[max(k, 1) - 1])


def required_interval(
    mu: ArrayLike, sigma: ArrayLike, d: ArrayLike, levels: Iterable[float] = COVERAGE_LEVELS
) -> list[RequiredInterval]:
    """Interval size needed on this test set for each coverage level, in sigma units and in metres."""
    mu_a, s_a, d_a = _as_1d("mu", mu), _as_1d("sigma", sigma), _as_1d("d", d)
    _check_same_length(mu=mu_a, sigma=s_a, d=d_a)
    _check_sigma(s_a)
    err = np.abs(mu_a - d_a)
    scores = err / s_a
    out = []
    for level in levels:
        lv = _check_level(level)
        q = _empirical_quantile_up(scores, lv)
        out.append(RequiredInterval(lv, q, float(np.mean(2.0 * q * s_a)), _empirical_quantile_up(err, lv)))
    return out


# ---------------------------------------------------------------------------------------------- coverage test
@dataclass(frozen=True)
class CoverageTest:
    """Exact test of split-conformal coverage on an independent test set.

    With n_cal exchangeable calibration scores, the conditional coverage of the level-(1 - alpha) interval is
    Beta(k, n_cal + 1 - k) distributed, k = ceil((n_cal + 1)(1 - alpha)) (Vovk 2012); the number of covered
    points among n_test fresh test points is then beta-binomial. p_low small means coverage is lower than
    exchangeability allows, p_high small that it is higher.
    """

    level: float
    n_covered: int
    n_test: int
    n_cal: int
    p_low: float
    """P(X <= n_covered) under the beta-binomial law."""
    p_high: float
    """P(X >= n_covered) under the beta-binomial law."""


def _log_beta(a: float, b: float) -> float:
    return math.lgamma(a) + math.lgamma(b) - math.lgamma(a + b)


def _betabinom_pmf(n: int, a: float, b: float) -> FloatArray:
    ks = np.arange(n + 1)
    log_choose = np.array([math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1) for k in ks])
    log_b = np.array([_log_beta(k + a, n - k + b) for k in ks]) - _log_beta(a, b)
    pmf = np.exp(log_choose + log_b)
    return pmf / pmf.sum()


def coverage_test(n_covered: int, n_test: int, n_cal: int, level: float) -> CoverageTest:
    """Exact beta-binomial tail probabilities of observing ``n_covered`` of ``n_test`` (see CoverageTest)."""
    lv = _check_level(level)
    if n_cal < 1 or n_test < 1:
        raise ValueError(f"n_cal and n_test must be >= 1, got n_cal={n_cal}, n_test={n_test}")
    if not 0 <= n_covered <= n_test:
        raise ValueError(f"n_covered must be in [0, n_test={n_test}], got {n_covered}")
    k = conformal_rank(n_cal, 1.0 - lv)
    if k > n_cal:
        raise ValueError(f"n_cal={n_cal} is too small for level {lv}: the conformal quantile is infinite")
    pmf = _betabinom_pmf(n_test, float(k), float(n_cal + 1 - k))
    return CoverageTest(
        level=lv,
        n_covered=int(n_covered),
        n_test=int(n_test),
        n_cal=int(n_cal),
        p_low=float(min(1.0, pmf[: n_covered + 1].sum())),
        p_high=float(min(1.0, pmf[n_covered:].sum())),
    )


# ------------------------------------------------------------------------------------------------ evaluation
def evaluate_predictions(
    mu_paths: ArrayLike,
    var_paths: ArrayLike,
    d: ArrayLike,
    calibration_scores: ArrayLike,
    path_names: Sequence[str],
    bins: Sequence[tuple[float, float]] = HEADWAY_BINS_M,
    target_bins: Sequence[tuple[float, float]] = TARGET_BINS_M,
    levels: Iterable[float] = COVERAGE_LEVELS,
    groups: Mapping[str, ArrayLike] | None = None,
) -> dict[str, Any]:
    """All in-distribution / OOD metrics of one test set as a JSON-ready dict.

    Per path and for the ensemble: MAE overall, per bin and per target bin, mean sigma; for the ensemble also
    the conformal intervals per level, the interval the set would need, and (with ``groups``, name -> boolean
    mask) the coverage conditional on each group (conformal prediction guarantees only the marginal one).
    """
    mu_p = np.asarray(mu_paths, dtype=np.float64)
    var_p = np.asarray(var_paths, dtype=np.float64)
    d_a = _as_1d("d", d)
    if mu_p.ndim != 2 or mu_p.shape[0] != d_a.size:
        raise ValueError(f"mu_paths must be (B={d_a.size}, m), got {mu_p.shape}")
    if len(path_names) != mu_p.shape[1]:
        raise ValueError(f"path_names has {len(path_names)} names for {mu_p.shape[1]} paths")
    mu, var = mixture(mu_p, var_p)
    sigma = np.sqrt(var)
    levels = tuple(levels)

    def point(m: FloatArray, s: FloatArray) -> dict[str, Any]:
        return {
            "mae_m": mae(m, d_a),
            "mae_by_bin": [asdict(b) for b in mae_by_bin(m, d_a, bins)],
            "mae_by_target_bin": [asdict(b) for b in mae_by_bin(m, d_a, target_bins)],
            "mean_sigma_m": float(np.mean(s)),
        }

    paths = {name: point(mu_p[:, i], np.sqrt(var_p[:, i])) for i, name in enumerate(path_names)}
    ens = point(mu, sigma)
    ens["intervals"] = [asdict(s) for s in interval_stats(mu, sigma, d_a, calibration_scores, levels)]
    ens["required"] = [asdict(r) for r in required_interval(mu, sigma, d_a, levels)]
    if groups:
        ens["conditional"] = {
            k: [asdict(st) for st in v]
            for k, v in conditional_coverage(mu, sigma, d_a, calibration_scores, groups, levels).items()
        }
    return {"n": int(d_a.size), "paths": paths, "ensemble": ens}


def conditional_coverage(
    mu: ArrayLike,
    sigma: ArrayLike,
    d: ArrayLike,
    calibration_scores: ArrayLike,
    groups: Mapping[str, ArrayLike],
    levels: Iterable[float] = COVERAGE_LEVELS,
) -> dict[str, list[IntervalStats]]:
    """:func:`interval_stats` restricted to each group (name -> boolean mask over the samples); empty groups
    are left out."""
    mu_a, s_a, d_a = _as_1d("mu", mu), _as_1d("sigma", sigma), _as_1d("d", d)
    n = _check_same_length(mu=mu_a, sigma=s_a, d=d_a)
    levels = tuple(levels)
    out = {}
    for name, mask in groups.items():
        m = np.asarray(mask, dtype=bool)
        if m.shape != (n,):
            raise ValueError(f"group {name!r}: mask must have shape ({n},), got {m.shape}")
        if m.any():
            out[name] = interval_stats(mu_a[m], s_a[m], d_a[m], calibration_scores, levels)
    return out


# ------------------------------------------------------------------------------------------------------ FGSM
Objective = Literal["mixture", "paths"]


def to_unit_tensor(images_u8: NDArray[np.uint8]) -> torch.Tensor:
    """uint8 (B, H, W, 3) images -> float32 (B, 3, H, W) in [0, 1], the space FGSM's epsilon is defined in."""
    a = np.asarray(images_u8)
    if a.dtype != np.uint8 or a.ndim != 4 or a.shape[-1] != 3:
        raise ValueError(f"images must be uint8 of shape (B, H, W, 3), got {a.dtype} {a.shape}")
    return torch.from_numpy(np.ascontiguousarray(a)).permute(0, 3, 1, 2).float().div_(255.0)


def unit_forward(
    forward_tensors: ForwardFn, pixel_mean: float | Sequence[float], pixel_std: float | Sequence[float]
) -> ForwardFn:
    """Wrap a model's ``forward_tensors`` (normalised inputs) so that it takes images in [0, 1].

    The model normalises x -> (x - pixel_mean) / pixel_std (x in [0, 1]); scalars or one value per channel.
    """
    mean = torch.as_tensor(pixel_mean, dtype=torch.float32).reshape(-1, 1, 1)
    std = torch.as_tensor(pixel_std, dtype=torch.float32).reshape(-1, 1, 1)
    if torch.any(std <= 0):
        raise ValueError(f"pixel_std must be > 0, got {pixel_std!r}")

    def forward(left: torch.Tensor, right: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return forward_tensors((left - mean) / std, (right - mean) / std)

    return forward


def _attack_loss(forward: ForwardFn, left: torch.Tensor, right: torch.Tensor, d: torch.Tensor, obj: str):
    mu_p, var_p = forward(left, right)
    if obj == "mixture":
        mu, var = mixture_torch(mu_p, var_p)
        return gaussian_nll(d, mu, var).sum()
    return gaussian_nll(d[:, None], mu_p, var_p).sum()


def fgsm_perturb(
    forward: ForwardFn,
    left: torch.Tensor,
    right: torch.Tensor,
    d: torch.Tensor,
    epsilon: float,
    objective: Objective = "mixture",
) -> tuple[torch.Tensor, torch.Tensor]:
    """One FGSM step on BOTH images: x + epsilon sign(grad_x NLL), clipped to [0, 1].

    ``left``/``right`` are float images in [0, 1] in whatever layout ``forward`` takes; ``d`` (B,) true
    headways in metres. ``objective`` "mixture" attacks the NLL of the ensemble's Gaussian mixture (eq. 7),
    "paths" the sum of each path's NLL (eq. 6). Only the inputs get gradients; model parameters are untouched.
    """
    if objective not in ("mixture", "paths"):
        raise ValueError(f"objective must be 'mixture' or 'paths', got {objective!r}")
    if not (math.isfinite(epsilon) and epsilon >= 0.0):
        raise ValueError(f"epsilon must be finite and >= 0, got {epsilon!r}")
    if left.shape != right.shape:
        raise ValueError(
            f"left and right must have the same shape, got {tuple(left.shape)}, {tuple(right.shape)}"
        )
    lo, hi = float(torch.min(torch.minimum(left, right))), float(torch.max(torch.maximum(left, right)))
    if lo < 0.0 or hi > 1.0:
        raise ValueError(f"images must be scaled to [0, 1], got values in [{lo:.3g}, {hi:.3g}]")
    if epsilon == 0.0:
        return left.detach().clone(), right.detach().clone()
    lt = left.detach().clone().requires_grad_(True)
    rt = right.detach().clone().requires_grad_(True)
    with torch.enable_grad():
        loss = _attack_loss(forward, lt, rt, d.detach().to(lt.dtype), objective)
        g_l, g_r = torch.autograd.grad(loss, (lt, rt))
    adv_l = (left + epsilon * g_l.sign()).clamp_(0.0, 1.0)
    adv_r = (right + epsilon * g_r.sign()).clamp_(0.0, 1.0)
    return adv_l.detach(), adv_r.detach()


@dataclass(frozen=True)
class FGSMRecord:
    """Metrics on the test set attacked with one epsilon."""

    epsilon: float
    mae_m: float
    mean_sigma_m: float
    mean_nll: float
    """Mean mixture NLL (eq. 6 applied to the mixture) on the attacked images."""
    intervals: list[IntervalStats]
    required: list[RequiredInterval]


def fgsm_predict(
    forward: ForwardFn,
    left: torch.Tensor,
    right: torch.Tensor,
    d: ArrayLike,
    epsilon: float,
    objective: Objective = "mixture",
    batch_size: int = 64,
    progress: Callable[[int], Any] | None = None,
) -> tuple[FloatArray, FloatArray]:
    """Attack the set batch by batch and return the paths' (mu (B, m), var (B, m)) on the attacked images.

    ``progress(n)`` is called with the batch size after each batch (e.g. a tqdm ``update``)."""
    if batch_size < 1:
        raise ValueError(f"batch_size must be >= 1, got {batch_size}")
    d_t = torch.as_tensor(np.asarray(d, dtype=np.float64), dtype=left.dtype)
    if d_t.ndim != 1 or d_t.shape[0] != left.shape[0]:
        raise ValueError(f"d must be ({left.shape[0]},), got {tuple(d_t.shape)}")
    mus, vars_ = [], []
    for i in range(0, left.shape[0], batch_size):
        sl = slice(i, i + batch_size)
        al, ar = fgsm_perturb(forward, left[sl], right[sl], d_t[sl], epsilon, objective)
        with torch.no_grad():
            mu_p, var_p = forward(al, ar)
        mus.append(mu_p.detach().double().cpu().numpy())
        vars_.append(var_p.detach().double().cpu().numpy())
        if progress is not None:
            progress(int(al.shape[0]))
    return np.concatenate(mus), np.concatenate(vars_)


def fgsm_sweep(
    forward: ForwardFn,
    left: torch.Tensor,
    right: torch.Tensor,
    d: ArrayLike,
    calibration_scores: ArrayLike,
    epsilons: Iterable[float] = FGSM_EPSILONS,
    levels: Iterable[float] = COVERAGE_LEVELS,
    objective: Objective = "mixture",
    batch_size: int = 64,
    progress: Callable[[int], Any] | None = None,
) -> list[FGSMRecord]:
    """Coverage, width and needed interval size versus FGSM epsilon (the paper's Fig. 5c-f).

    The conformal quantile stays the one calibrated on clean data, as in the loop. ``progress(n)`` is called
    with the number of samples done after each batch (e.g. a tqdm ``update``), len(epsilons) * B in all.
    """
    d_a = _as_1d("d", d)
    levels = tuple(levels)
    out = []
    for eps in epsilons:
        mu_p, var_p = fgsm_predict(forward, left, right, d_a, float(eps), objective, batch_size, progress)
        mu, var = mixture(mu_p, var_p)
        sigma = np.sqrt(var)
        nll = np.log(var) + (d_a - mu) ** 2 / var
        out.append(
            FGSMRecord(
                epsilon=float(eps),
                mae_m=mae(mu, d_a),
                mean_sigma_m=float(sigma.mean()),
                mean_nll=float(nll.mean()),
                intervals=interval_stats(mu, sigma, d_a, calibration_scores, levels),
                required=required_interval(mu, sigma, d_a, levels),
            )
        )
    return out
