"""Synthetic headway estimation errors: heteroscedastic, heavy-tailed, growing with distance.

A stand-in for the deep ensemble where images are not rendered (the `noisy` perception provider and the kinematic
closed-loop check). The estimate is mu = d + s(d) * t, t ~ Student-t(dof), with scale s(d) = base + growth * d; the
reported sigma is the scale seen through a biased, noisy uncertainty head: sigma = bias * s(d) * exp(log_sd * z).

Because mu - d and sigma share the factor s(d), the normalised score |mu - d| / sigma = |t| / (bias * exp(log_sd z))
does not depend on d: calibration scores drawn at any distances are exchangeable with the scores met in closed loop,
so split-conformal coverage holds at every headway (as the paper assumes for its calibration set).

Example:
    >>> import numpy as np
    >>> model = HeteroscedasticErrorModel()
    >>> mu, sigma = model.measure(np.array([10.0, 50.0]), np.random.default_rng(0))
    >>> bool(sigma[1] > sigma[0])
    True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from perception.conformal import normalized_score

__all__ = ["HeteroscedasticErrorModel"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class HeteroscedasticErrorModel:
    """Parameters of the synthetic headway error model (all distances in metres)."""

    base_scale_m: float = 0.3
    """Error scale s(0) at zero headway, m."""
    scale_growth_per_m: float = 0.03
    """Growth of the error scale per metre of headway (s(d) = base + growth * d), m/m."""
    dof: float = 4.0
    """Degrees of freedom of the Student-t error (heavy tails; smaller = heavier; inf = Gaussian)."""
    sigma_bias: float = 0.8
    """Ratio of the reported sigma to the true error scale (< 1: the head is over-confident), dimensionless."""
    sigma_log_sd: float = 0.25
    """Standard deviation of the log-normal noise on the reported sigma (a mis-ranking uncertainty head)."""
    calibration_range_m: tuple[float, float] = (1.0, 80.0)
    """Uniform headway range (lo, hi) of the calibration set, m."""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.base_scale_m) and self.base_scale_m > 0.0):
            raise ValueError(f"base_scale_m must be > 0 (got {self.base_scale_m!r})")
        if not (math.isfinite(self.scale_growth_per_m) and self.scale_growth_per_m >= 0.0):
            raise ValueError(f"scale_growth_per_m must be >= 0 (got {self.scale_growth_per_m!r})")
        if not self.dof > 0.0:
            raise ValueError(f"dof must be > 0, inf for Gaussian (got {self.dof!r})")
        if not (math.isfinite(self.sigma_bias) and self.sigma_bias > 0.0):
            raise ValueError(f"sigma_bias must be > 0 (got {self.sigma_bias!r})")
        if not (math.isfinite(self.sigma_log_sd) and self.sigma_log_sd >= 0.0):
            raise ValueError(f"sigma_log_sd must be >= 0 (got {self.sigma_log_sd!r})")
        lo, hi = self.calibration_range_m
        if not (0.0 <= lo < hi and math.isfinite(hi)):
            raise ValueError(
                f"calibration_range_m must satisfy 0 <= lo < hi (got {self.calibration_range_m!r})"
            )

    def scale(self, d_true: ArrayLike) -> FloatArray:
        """True error scale s(d), m."""
        return self.base_scale_m + self.scale_growth_per_m * np.abs(np.asarray(d_true, dtype=np.float64))

    def _t(self, rng: np.random.Generator, shape: tuple[int, ...]) -> FloatArray:
        if math.isinf(self.dof):
            return rng.standard_normal(shape)
        return rng.standard_t(self.dof, shape)

    def measure(self, d_true: ArrayLike, rng: np.random.Generator) -> tuple[FloatArray, FloatArray]:
        """One noisy estimate (mu, sigma) per true headway d_true (same shape as d_true), m."""
        d = np.asarray(d_true, dtype=np.float64)
        s = self.scale(d)
        t = self._t(rng, d.shape)
        z = rng.standard_normal(d.shape)
        mu = d + s * t
        sigma = self.sigma_bias * s * np.exp(self.sigma_log_sd * z)
        return mu, sigma

    def calibration_set(self, n: int, rng: np.random.Generator) -> tuple[FloatArray, FloatArray, FloatArray]:
        """n calibration triples (mu, sigma, d) with d uniform on ``calibration_range_m``."""
        if int(n) != n or n < 1:
            raise ValueError(f"n must be a positive integer (got {n!r})")
        lo, hi = self.calibration_range_m
        d = rng.uniform(lo, hi, int(n))
        mu, sigma = self.measure(d, rng)
        return mu, sigma, d

    def calibration_scores(self, n: int, rng: np.random.Generator) -> FloatArray:
        """n normalised scores |mu - d| / sigma from the same model, sorted ascending."""
        mu, sigma, d = self.calibration_set(n, rng)
        return np.sort(normalized_score(mu, sigma, d))
