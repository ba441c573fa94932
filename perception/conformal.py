"""Split conformal prediction for headway estimates and the conformal state box (paper Alg. 1, Props. 1-2).

Pure numpy. The score is the normalised residual |mu - d| / sigma (Prop. 1); the conformal quantile q(alpha) turns
the ensemble's heuristic sigma into an interval with a finite-sample coverage guarantee. ``miscoverage`` is the
inverse map used by the conformal tube MPC (Prop. 5): the coverage that a given quantile qhat certifies.

Example:
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> d = rng.uniform(5.0, 50.0, 999)
    >>> sigma = 0.1 * d
    >>> mu = d + sigma * rng.standard_normal(999)
    >>> cal = SplitConformalCalibrator().calibrate(mu, sigma, d)
    >>> lo, hi = cal.interval(np.array([20.0]), np.array([2.0]), alpha=0.1)
    >>> bool(lo[0] < 20.0 < hi[0])
    True
    >>> round(cal.miscoverage(cal.quantile(0.1)), 3)
    0.1
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from perception.jsonio import write_json

__all__ = [
    "NotCalibratedError",
    "SortedScores",
    "SplitConformalCalibrator",
    "conformal_quantile",
    "conformal_rank",
    "empirical_coverage",
    "miscoverage",
    "normalized_score",
    "state_box",
    "state_box_lead_aware",
]

FloatArray = NDArray[np.float64]

# (n+1)(1-alpha) is rounded to this many decimals before the ceiling, so that alpha = k/(n+1) written in floating
# point gives rank n+1-k and not n+2-k.
_RANK_DECIMALS = 9


class NotCalibratedError(RuntimeError):
    """A calibrator method that needs calibration scores was called before ``calibrate``/``load``."""


def _scores_1d(scores: ArrayLike, name: str = "scores") -> FloatArray:
    s = np.asarray(scores, dtype=np.float64)
    if s.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got shape {s.shape}")
    if s.size == 0:
        raise ValueError(f"{name} must not be empty")
    if np.isnan(s).any():
        raise ValueError(f"{name} contains NaN at index {int(np.flatnonzero(np.isnan(s))[0])}")
    return s


def _check_alpha(alpha: float) -> float:
    a = float(alpha)
    if not 0.0 <= a <= 1.0:
        raise ValueError(f"alpha must be in [0, 1], got {alpha!r}")
    return a


def conformal_rank(n: int, alpha: float) -> int:
    """Rank ceil((n+1)(1-alpha)) of the conformal quantile among n scores (1-based; n+1 means infinity)."""
    a = _check_alpha(alpha)
    return int(math.ceil(round((n + 1) * (1.0 - a), _RANK_DECIMALS)))


def conformal_quantile(scores: ArrayLike, alpha: float) -> float:
    """Conformal quantile q(alpha) of Algorithm 1, line 4.

    The ceil((n+1)(1-alpha))-th smallest score; ``inf`` when alpha < 1/(n+1) (too few scores to certify that
    coverage) and ``-inf`` for alpha = 1 (every q certifies zero coverage). Scores need not be sorted (O(n)).
    """
    s = _scores_1d(scores)
    n = s.size
    k = conformal_rank(n, alpha)
    if k > n:
        return math.inf
    if k <= 0:
        return -math.inf
    return float(np.partition(s, k - 1)[k - 1])


class SortedScores:
    """Calibration scores sorted ascending and read-only: the form in which `miscoverage` is O(log n).

    Built from scores in any order (sorted once here); the array cannot be written afterwards, so the order cannot
    be broken. ``np.asarray(s)`` and ``s.values`` give the sorted array (read-only, no copy).

        >>> s = SortedScores([3.0, 1.0, 2.0])
        >>> s.values
        array([1., 2., 3.])
        >>> miscoverage(s, 2.0)  # 2 of 3 scores <= 2: 1 - 2/4
        0.5
    """

    __slots__ = ("_values",)

    def __init__(self, scores: ArrayLike | SortedScores) -> None:
        if isinstance(scores, SortedScores):
            self._values: FloatArray = scores._values
            return
        v = np.sort(_scores_1d(scores, "calibration scores"))
        v.flags.writeable = False
        self._values = v

    @property
    def values(self) -> FloatArray:
        """The scores, ascending (read-only)."""
        return self._values

    @property
    def n(self) -> int:
        return int(self._values.size)

    def __len__(self) -> int:
        return int(self._values.size)

    def __array__(self, dtype: object = None, copy: bool | None = None) -> FloatArray:
        v = self._values if dtype is None else self._values.astype(dtype, copy=False)  # type: ignore[call-overload]
        return np.array(v, copy=True) if copy else v

    def __repr__(self) -> str:
        return f"SortedScores(n={self.n})"


def miscoverage(scores: SortedScores | ArrayLike, qhat: float) -> float:
    """Miscoverage alpha_hat = 1 - n_hat/(n+1), n_hat = #{scores <= qhat}, that qhat certifies (Prop. 5).

    O(log n) for `SortedScores` (what the calibrator and the controllers hold; build it once, outside a loop).
    Scores in any other form are sorted first (O(n log n)), so an unsorted array gives the right answer too.
    A NaN qhat certifies nothing: 1.0.
    """
    s = scores._values if type(scores) is SortedScores else SortedScores(scores)._values
    if not qhat >= -math.inf:  # NaN: searchsorted would count it as +inf
        return 1.0
    n_hat = int(np.searchsorted(s, qhat, side="right"))
    return 1.0 - n_hat / (s.shape[0] + 1)


def normalized_score(mu: ArrayLike, sigma: ArrayLike, d: ArrayLike) -> FloatArray:
    """Nonconformity score |mu - d| / sigma of Prop. 1 (negatively oriented: small is good)."""
    m = np.asarray(mu, dtype=np.float64)
    s = np.asarray(sigma, dtype=np.float64)
    t = np.asarray(d, dtype=np.float64)
    try:
        m, s, t = np.broadcast_arrays(m, s, t)
    except ValueError as exc:
        raise ValueError(f"mu {m.shape}, sigma {s.shape} and d {t.shape} must have the same shape") from exc
    bad = ~(s > 0.0)
    if bad.any():
        i = int(np.flatnonzero(bad.ravel())[0])
        raise ValueError(f"sigma must be > 0, got sigma[{i}] = {float(s.ravel()[i])!r}")
    return np.abs(m - t) / s


def empirical_coverage(lo: ArrayLike, hi: ArrayLike, d: ArrayLike) -> float:
    """Fraction of true values d that lie in [lo, hi]."""
    lo_a, hi_a, d_a = np.broadcast_arrays(
        np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64), np.asarray(d, dtype=np.float64)
    )
    if d_a.size == 0:
        raise ValueError("empirical_coverage needs at least one value")
    return float(np.mean((lo_a <= d_a) & (d_a <= hi_a)))


class SplitConformalCalibrator:
    """Split conformal calibration of (mu, sigma) headway estimates with the normalised score (Prop. 1).

    Call order: ``calibrate(mu, sigma, d)`` (or ``from_scores`` / ``load``) first, then ``quantile``,
    ``interval``, ``miscoverage`` and ``save``; calling them earlier raises ``NotCalibratedError``.

    Example:
        >>> cal = SplitConformalCalibrator.from_scores([0.5, 1.0, 1.5, 2.0])
        >>> cal.quantile(0.2)          # ceil(5 * 0.8) = 4th smallest score
        2.0
        >>> cal.interval(10.0, 1.0, 0.2)
        (8.0, 12.0)
        >>> SplitConformalCalibrator().quantile(0.1)
        Traceback (most recent call last):
        ...
        perception.conformal.NotCalibratedError: call calibrate(mu, sigma, d), from_scores(...) or load(path) before quantile()
    """

    score_name = "abs_residual_over_sigma"

    def __init__(self) -> None:
        self._sorted: SortedScores | None = None

    # -- construction ------------------------------------------------------------------------------------------
    def calibrate(self, mu: ArrayLike, sigma: ArrayLike, d: ArrayLike) -> SplitConformalCalibrator:
        """Compute and store the sorted scores of a calibration set of (mu, sigma, d) triples; returns self."""
        self._sorted = SortedScores(normalized_score(mu, sigma, d).ravel())
        return self

    @classmethod
    def from_scores(cls, scores: ArrayLike) -> SplitConformalCalibrator:
        """A calibrator from precomputed nonconformity scores (any order)."""
        cal = cls()
        cal._sorted = SortedScores(scores)
        return cal

    # -- queries -------------------------------------------------------------------------------------------------
    def _require_sorted(self, what: str) -> SortedScores:
        if self._sorted is None:
            raise NotCalibratedError(
                f"call calibrate(mu, sigma, d), from_scores(...) or load(path) before {what}()"
            )
        return self._sorted

    def _require(self, what: str) -> FloatArray:
        return self._require_sorted(what).values

    @property
    def is_calibrated(self) -> bool:
        return self._sorted is not None

    @property
    def scores(self) -> FloatArray:
        """Calibration scores, sorted ascending (read-only)."""
        return self._require("scores")

    @property
    def sorted_scores(self) -> SortedScores:
        """The scores as `SortedScores` (for `miscoverage` in a control loop)."""
        return self._require_sorted("sorted_scores")

    @property
    def n(self) -> int:
        """Number of calibration scores."""
        return int(self._require("n").size)

    def quantile(self, alpha: float) -> float:
        """Conformal quantile q(alpha): intervals mu +- q sigma cover with probability >= 1 - alpha."""
        s = self._require("quantile")
        k = conformal_rank(s.size, alpha)
        if k > s.size:
            return math.inf
        if k <= 0:
            return -math.inf
        return float(s[k - 1])

    def interval(self, mu: ArrayLike, sigma: ArrayLike, alpha: float) -> tuple[FloatArray, FloatArray]:
        """Prediction interval [mu - q(alpha) sigma, mu + q(alpha) sigma] (arrays, or floats for scalar input)."""
        q = self.quantile(alpha)
        m = np.asarray(mu, dtype=np.float64)
        s = np.asarray(sigma, dtype=np.float64)
        if (s < 0).any():
            raise ValueError("sigma must be >= 0")
        half = q * s if math.isfinite(q) else np.where(s > 0, q, 0.0)
        lo, hi = m - half, m + half
        if lo.ndim == 0:
            return float(lo), float(hi)  # type: ignore[return-value]
        return lo, hi

    def miscoverage(self, qhat: float) -> float:
        """alpha_hat certified by the quantile qhat (Prop. 5), O(log n)."""
        return miscoverage(self._require_sorted("miscoverage"), qhat)

    # -- persistence (no pickle) -----------------------------------------------------------------------------------
    def save(self, path: str | Path) -> Path:
        """Write the scores to ``path``: ``.npz`` (numpy, no pickle) or ``.json``; returns the path."""
        s = self._require("save")
        p = Path(path)
        if p.suffix == ".npz":
            np.savez(p, scores=s, score_name=np.array(self.score_name))
        elif p.suffix == ".json":
            write_json(p, {"score_name": self.score_name, "n": int(s.size), "scores": s}, indent=None)
        else:
            raise ValueError(f"calibration file must end in .npz or .json, got {str(p)!r}")
        return p

    @classmethod
    def load(cls, path: str | Path) -> SplitConformalCalibrator:
        """Read scores written by ``save`` (``.npz`` loaded with allow_pickle=False, or ``.json``)."""
        p = Path(path)
        if p.suffix == ".npz":
            with np.load(p, allow_pickle=False) as z:
                if "scores" not in z.files:
                    raise ValueError(f"{p}: missing array 'scores'")
                name = str(z["score_name"]) if "score_name" in z.files else cls.score_name
                scores = np.asarray(z["scores"], dtype=np.float64)
        elif p.suffix == ".json":
            data = json.loads(p.read_text())
            if not isinstance(data, dict) or "scores" not in data:
                raise ValueError(f"{p}: expected a JSON object with key 'scores'")
            name = str(data.get("score_name", cls.score_name))
            scores = np.asarray(data["scores"], dtype=np.float64)
            if "n" in data and int(data["n"]) != scores.size:
                raise ValueError(f"{p}: n = {data['n']} but {scores.size} scores")
        else:
            raise ValueError(f"calibration file must end in .npz or .json, got {str(p)!r}")
        if name != cls.score_name:
            raise ValueError(f"{p}: score_name {name!r} is not {cls.score_name!r}")
        try:
            return cls.from_scores(scores)
        except ValueError as exc:
            raise ValueError(f"{p}: {exc}") from exc


# ---- state box (Prop. 2); the tube over the horizon (Prop. 3) is the plant's: control.plant ---------------------


def state_box(
    mu: float,
    sigma: float,
    mu_prev: float,
    sigma_prev: float,
    v_now: float,
    accels: ArrayLike,
    step_s: float,
    *,
    integration: str = "ballistic",
) -> tuple[FloatArray, FloatArray]:
    """Centre xbar = [mu, mu', v] and unit half-size r = [sigma, sigma', 0] of the state box of Prop. 2.

    ``mu_prev, sigma_prev`` is the estimate taken lag = len(accels) * step_s seconds before ``mu, sigma``;
    ``accels`` are the ego's realised accelerations over that window (oldest first, each held ``step_s``; pass 0
    while the ego is held at standstill). Under the paper's assumption that the lead keeps a constant speed over
    the lag, d_k - d_{k-1} = v_lead * lag - s_ego, where the ego's travel s_ego comes from odometry (v_now and the
    accelerations), so the relative speed is exact for any acceleration history:

        mu' = (mu - mu_prev + s_ego) / lag - v_now,    sigma' = (sigma + sigma_prev) / lag.

    For a constant acceleration a this is the paper's eq. (8), mu' = (mu - mu_prev)/lag - a lag / 2.
    ``integration`` says how the ego's position advanced within a step: "ballistic" (exact, x += v dt + a dt^2/2,
    the paper's model) or "euler" (x += v_next dt, SUMO's default). Non-finite estimates propagate (the MPC turns
    them into its fail-safe); structural errors raise ValueError.
    """
    a = np.asarray(accels, dtype=np.float64).ravel()
    if a.size == 0:
        raise ValueError("accels must hold at least one acceleration (the lag window)")
    if not step_s > 0.0 or not math.isfinite(step_s):
        raise ValueError(f"step_s must be a finite number > 0, got {step_s!r}")
    if sigma < 0.0 or sigma_prev < 0.0:
        raise ValueError(f"sigma and sigma_prev must be >= 0, got sigma={sigma!r}, sigma_prev={sigma_prev!r}")
    lag = a.size * step_s
    # Speeds at the start of each held step, reconstructed backwards from the current speed.
    v_end = v_now - step_s * (np.cumsum(a[::-1])[::-1] - a)  # speed at the end of step j
    v_start = v_end - a * step_s
    if integration == "ballistic":
        s_ego = float(np.sum(v_start * step_s + 0.5 * a * step_s * step_s))
    elif integration == "euler":
        s_ego = float(np.sum(v_end * step_s))
    else:
        raise ValueError(f"integration must be 'ballistic' or 'euler', got {integration!r}")
    dv = (mu - mu_prev + s_ego) / lag - v_now
    xbar = np.array([mu, dv, v_now], dtype=np.float64)
    r = np.array([sigma, (sigma + sigma_prev) / lag, 0.0], dtype=np.float64)
    return xbar, r


def state_box_lead_aware(
    mu: float,
    sigma: float,
    mu_prev: float,
    sigma_prev: float,
    v_now: float,
    accels: ArrayLike,
    step_s: float,
    *,
    lead_accel_min_mps2: float,
    lead_accel_max_mps2: float,
    integration: str = "ballistic",
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Prop. 2 extended with a bound on the lead's acceleration over the lag: (xbar, r, margin), box
    ``xbar -+ (q r + margin)`` (docs/lead_aware_box.md).

    Prop. 2's mu' measures the lead's mean speed over the lag, i.e. its speed lag/2 ago; with the lead's
    acceleration in [b_min, b_max] the current relative speed lies in [mu' + b_min lag/2, mu' + b_max lag/2]. The
    centre moves by (b_min + b_max) lag / 4, the dv half-width grows by the deterministic margin (b_max - b_min)
    lag / 4 (independent of q). Coverage >= 1 - 2 alpha under the bound, as Prop. 2 under a constant lead speed;
    b_min = b_max = 0 gives Prop. 2 exactly (margin 0).
    """
    if not lead_accel_min_mps2 <= 0.0 <= lead_accel_max_mps2:
        raise ValueError(
            f"need lead_accel_min_mps2 <= 0 <= lead_accel_max_mps2 (got {lead_accel_min_mps2!r}, "
            f"{lead_accel_max_mps2!r})"
        )
    xbar, r = state_box(mu, sigma, mu_prev, sigma_prev, v_now, accels, step_s, integration=integration)
    lag = np.asarray(accels, dtype=np.float64).size * step_s
    xbar[1] += 0.25 * (lead_accel_min_mps2 + lead_accel_max_mps2) * lag
    margin = np.array([0.0, 0.25 * (lead_accel_max_mps2 - lead_accel_min_mps2) * lag, 0.0])
    return xbar, r, margin
