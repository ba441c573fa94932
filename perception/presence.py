"""Lead presence: is there a lead within range at all? A calibrated free-road decision on the ensemble's own
outputs, so that an empty lane reads as free road (``range_m``) instead of a phantom lead.

The headway nets are regressors trained with free road labelled ``range_m``; on an empty lane they often answer
with a phantom lead at 25-55 m (issue 9: the all-conditions model read free road in about 56 % of free-road
scenes). This module adds a separate, small decision on what the nets already compute:

- features (:func:`presence_features`): the concatenated path embeddings z the heads read, plus the per-path
  means (over ``range_m``), log standard deviations and their spread;
- :class:`LeadPresence`: a logistic regression on the standardised features (L2, L-BFGS; numpy + scipy),
  fitted on scenes of the model's training families with the generator's labels (has a lead within range or not);
- a threshold calibrated on *separate* scenes with a lead within range, so that a lead is missed (reported as
  free road) rarely, with a stated guarantee. Safety first: reading free road while a lead is in range is far
  worse than a phantom lead, so the threshold is the largest of
  - the split-conformal quantile of the lead scenes' free scores at ``miss_rate``: for a new lead scene
    exchangeable with the calibration scenes, P(missed) <= ``miss_rate`` (the order statistic of rank
    ceil((n + 1)(1 - miss_rate)); it needs n >= 1 / miss_rate - 1 lead scenes), and
  - the largest free score of any calibration lead closer than ``close_range_m`` (none of them is missed).

A frame is free road when its free score exceeds the threshold; the estimator then reports ``range_m`` (its
variance is kept). The presence decision never overrides the loop's plausibility rule: a tracked close lead that
suddenly reads as free road is still held by `perception.relative_speed.HeadwayGate`.

It is stored next to the weights (`PRESENCE_FILE`, .npz without pickle) with the checksum of the weights it was
fitted for (a file made for other weights is refused); ``python -m cosim.presence_calibration`` makes it.

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> def data(n, free):
...     z = rng.normal(size=(n, 6)) + (2.0 if free else 0.0)
...     mus = np.full((n, 3), 70.0 if free else 30.0) + rng.normal(size=(n, 3))
...     return z, mus, np.ones((n, 3))
>>> zf, mf, vf = data(300, True)
>>> zl, ml, vl = data(2000, False)
>>> pres = LeadPresence(PresenceSettings(miss_rate=0.01)).fit(
...     np.vstack([zf, zl]), np.vstack([mf, ml]), np.vstack([vf, vl]), np.r_[np.ones(300), np.zeros(2000)] > 0,
...     range_m=70.0)
>>> zc, mc, vc = data(2000, False)
>>> pres = pres.calibrate(zc, mc, vc, headway_m=np.full(2000, 30.0))
>>> bool(pres.is_free(*data(1, True))[0]), bool(pres.is_free(*data(1, False))[0])
(True, False)
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "FREE_ROAD_TOLERANCE_M",
    "PRESENCE_FILE",
    "PresenceSettings",
    "PresenceNotReadyError",
    "LeadPresence",
    "presence_features",
    "apply_presence",
    "load_presence",
    "clopper_pearson_upper",
]

FREE_ROAD_TOLERANCE_M = 5.0
"""An estimate at or beyond ``range_m`` - this (m) reads free road (issue 9's criterion); a lead closer than that
read so is a missed lead. Used by the presence decision, `cosim.condition_eval` and the loop's metrics."""
PRESENCE_FILE = "lead_presence.npz"
"""File name of a model's calibrated lead-presence decision, in its weights directory."""
FORMAT_VERSION = 1


class PresenceNotReadyError(RuntimeError):
    """Method called out of order (score before fit, is_free before calibrate)."""


@dataclass(frozen=True)
class PresenceSettings:
    """How the free-road decision is fitted and calibrated."""

    miss_rate: float = 0.001
    """Target P(a lead within range is reported as free road), certified by the split-conformal threshold."""
    far_tolerance_m: float = FREE_ROAD_TOLERANCE_M
    """Leads farther than ``range_m - far_tolerance_m`` are neither fitted as leads nor counted as missed:
    reporting ``range_m`` for them is within the free-road reading tolerance (issue 9: >= range_m - 5 m)."""
    close_range_m: float = 40.0
    """Calibration leads closer than this (m) must all stay leads: the threshold is at least their largest
    free score."""
    l2: float = 1e-2
    """L2 penalty of the logistic regression (on standardised features, per sample)."""
    free_weight: float = 1.0
    """Weight of a free-road sample in the fit relative to a lead sample (free road is about 10 % of scenes)."""
    max_iter: int = 500
    """L-BFGS iterations of the fit."""

    def __post_init__(self) -> None:
        if not 0.0 < self.miss_rate < 1.0:
            raise ValueError(f"PresenceSettings.miss_rate must be in (0, 1) (got {self.miss_rate!r})")
        if not self.far_tolerance_m >= 0.0:
            raise ValueError(f"PresenceSettings.far_tolerance_m must be >= 0 (got {self.far_tolerance_m!r})")
        if not self.close_range_m >= 0.0:
            raise ValueError(f"PresenceSettings.close_range_m must be >= 0 (got {self.close_range_m!r})")
        if not self.l2 >= 0.0:
            raise ValueError(f"PresenceSettings.l2 must be >= 0 (got {self.l2!r})")
        if not self.free_weight > 0.0:
            raise ValueError(f"PresenceSettings.free_weight must be > 0 (got {self.free_weight!r})")
        if isinstance(self.max_iter, bool) or not isinstance(self.max_iter, int) or self.max_iter < 1:
            raise ValueError(f"PresenceSettings.max_iter must be an integer >= 1 (got {self.max_iter!r})")


def presence_features(
    z: NDArray[Any], mus: NDArray[Any], vars_: NDArray[Any], range_m: float
) -> NDArray[np.float64]:
    """(B, E + 2 m + 3) features: embeddings z (B, E), per-path mu / range_m and log sigma (B, m) each, the
    mixture mean over range_m, the spread of the path means over range_m and the mean log sigma."""
    a = np.asarray(z, dtype=np.float64)
    mu = np.asarray(mus, dtype=np.float64)
    var = np.asarray(vars_, dtype=np.float64)
    if a.ndim != 2 or mu.ndim != 2 or mu.shape != var.shape or len(a) != len(mu):
        raise ValueError(
            f"presence_features: need z (B, E) and per-path mu, var (B, m) (got {a.shape}, {mu.shape}, {var.shape})"
        )
    log_sigma = 0.5 * np.log(np.maximum(var, 1e-12))
    m = mu / range_m
    extra = np.stack([m.mean(axis=1), m.std(axis=1), log_sigma.mean(axis=1)], axis=1)
    return np.hstack([a, m, log_sigma, extra])


def clopper_pearson_upper(k: int, n: int, confidence: float = 0.95) -> float:
    """One-sided Clopper-Pearson upper bound on a rate with k events in n trials."""
    from scipy.stats import beta

    if n <= 0:
        return 1.0
    if k >= n:
        return 1.0
    return float(beta.ppf(confidence, k + 1, n - k))


class LeadPresence:
    """Free-road decision on the ensemble's embeddings and outputs. Call order: `fit`, `calibrate`, then
    `free_score` / `is_free`; out of order raises `PresenceNotReadyError`."""

    def __init__(self, settings: PresenceSettings | None = None) -> None:
        self.settings = settings or PresenceSettings()
        self.range_m = math.nan
        self.mean: NDArray[np.float64] | None = None
        self.scale: NDArray[np.float64] | None = None
        self.weights: NDArray[np.float64] | None = None
        """(F + 1,): the last entry is the bias; free score = sigmoid(features @ w)."""
        self.threshold = math.nan
        """Free score above which a frame is free road."""
        self.calibration_scores: NDArray[np.float64] = np.zeros(0)
        """Sorted free scores of the calibration lead scenes."""
        self.info: dict[str, Any] = {}
        """Provenance and the calibration figures (saved with the decision)."""

    @property
    def lead_limit_m(self) -> float:
        """Leads closer than this (m) count: a free-road read of one is a missed lead."""
        return self.range_m - self.settings.far_tolerance_m

    def calibration_leads(self, headway_m: NDArray[Any], has_lead: NDArray[Any]) -> NDArray[np.bool_]:
        """Which scenes `calibrate` takes: a lead closer than `lead_limit_m`."""
        d = np.asarray(headway_m, dtype=np.float64)
        out: NDArray[np.bool_] = np.asarray(has_lead, dtype=bool) & (d < self.lead_limit_m)
        return out

    @property
    def fitted(self) -> bool:
        return self.weights is not None

    @property
    def calibrated(self) -> bool:
        return math.isfinite(self.threshold)

    def _standardised(self, f: NDArray[np.float64]) -> NDArray[np.float64]:
        assert self.mean is not None and self.scale is not None
        return np.hstack([(f - self.mean) / self.scale, np.ones((len(f), 1))])

    def fit(
        self,
        z: NDArray[Any],
        mus: NDArray[Any],
        vars_: NDArray[Any],
        free: NDArray[np.bool_],
        range_m: float,
        headway_m: NDArray[Any] | None = None,
    ) -> LeadPresence:
        """Fit the logistic regression: ``free`` (B,) is True where no lead is within range (generator labels).
        With ``headway_m``, lead samples beyond ``range_m - far_tolerance_m`` are left out of the fit (neither
        answer is wrong for them, and they would blur the boundary that matters)."""
        from scipy.optimize import minimize

        if not (math.isfinite(range_m) and range_m > 0):
            raise ValueError(f"LeadPresence.fit: range_m must be > 0 (got {range_m!r})")
        f = presence_features(z, mus, vars_, range_m)
        y = np.asarray(free, dtype=bool).reshape(-1)
        if len(y) != len(f):
            raise ValueError(f"LeadPresence.fit: {len(f)} samples but {len(y)} labels")
        if headway_m is not None:
            d = np.asarray(headway_m, dtype=np.float64).reshape(-1)
            keep = y | (d < range_m - self.settings.far_tolerance_m)
            f, y = f[keep], y[keep]
        if y.all() or not y.any():
            raise ValueError("LeadPresence.fit needs both free-road and lead samples")
        if not np.all(np.isfinite(f)):
            raise ValueError("LeadPresence.fit: non-finite features")
        self.range_m = float(range_m)
        self.mean = f.mean(axis=0)
        self.scale = f.std(axis=0) + 1e-6
        x = self._standardised(f)
        t = y.astype(np.float64)
        sw = np.where(y, self.settings.free_weight, 1.0)
        sw = sw / sw.sum()
        l2 = self.settings.l2

        def loss(w: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
            a = x @ w
            # log(1 + e^a) - t a, stably
            nll = np.logaddexp(0.0, a) - t * a
            p = 0.5 * (1.0 + np.tanh(0.5 * a))
            g = x.T @ (sw * (p - t))
            reg = w.copy()
            reg[-1] = 0.0
            return float(sw @ nll + 0.5 * l2 * reg @ reg), g + l2 * reg

        res = minimize(
            loss,
            np.zeros(x.shape[1]),
            jac=True,
            method="L-BFGS-B",
            options={"maxiter": self.settings.max_iter},
        )
        self.weights = np.asarray(res.x, dtype=np.float64)
        self.threshold = math.nan
        p = self._proba(f)
        self.info["fit"] = {
            "n": int(len(y)),
            "n_free": int(y.sum()),
            "features": int(f.shape[1]),
            "converged": bool(res.success),
            "train_free_recall_at_0.5": float(np.mean(p[y] > 0.5)),
            "train_lead_false_free_at_0.5": float(np.mean(p[~y] > 0.5)),
        }
        return self

    def _proba(self, f: NDArray[np.float64]) -> NDArray[np.float64]:
        assert self.weights is not None
        a = self._standardised(f) @ self.weights
        out: NDArray[np.float64] = 0.5 * (1.0 + np.tanh(0.5 * a))
        return out

    def free_score(self, z: NDArray[Any], mus: NDArray[Any], vars_: NDArray[Any]) -> NDArray[np.float64]:
        """P(free road) of the logistic model per frame (B,); higher means more likely free road."""
        if not self.fitted:
            raise PresenceNotReadyError("LeadPresence: call fit before free_score")
        f = presence_features(z, mus, vars_, self.range_m)
        if self.mean is not None and f.shape[1] != self.mean.shape[0]:
            raise ValueError(
                f"LeadPresence: {f.shape[1]} features but the decision was fitted on {self.mean.shape[0]}"
            )
        return self._proba(f)

    def calibrate(
        self,
        z: NDArray[Any],
        mus: NDArray[Any],
        vars_: NDArray[Any],
        headway_m: NDArray[Any],
    ) -> LeadPresence:
        """Set the threshold from calibration scenes that all have a lead closer than ``range_m -
        far_tolerance_m`` (headway_m (B,), true bumper-to-bumper), disjoint from the fit scenes (module
        docstring); select them with `calibration_leads`."""
        d = np.asarray(headway_m, dtype=np.float64).reshape(-1)
        s = self.free_score(z, mus, vars_)
        if len(d) != len(s):
            raise ValueError(f"LeadPresence.calibrate: {len(s)} frames but {len(d)} headways")
        if not np.all(d < self.lead_limit_m):
            raise ValueError(
                "LeadPresence.calibrate: every calibration scene must have a lead closer than "
                f"range_m - far_tolerance_m = {self.lead_limit_m:g} m"
            )
        n = len(s)
        eps = self.settings.miss_rate
        rank = math.ceil((n + 1) * (1.0 - eps))
        if rank > n:
            raise ValueError(
                f"LeadPresence.calibrate: {n} lead scenes cannot certify a miss rate of {eps} "
                f"(need >= {math.ceil(1.0 / eps) - 1})"
            )
        srt = np.sort(s)
        t = float(srt[rank - 1])
        close = d < self.settings.close_range_m
        if close.any():
            t = max(t, float(s[close].max()))
        self.threshold = t
        self.calibration_scores = srt
        missed = s > t
        self.info["calibration"] = {
            "n_lead": n,
            "miss_rate_target": eps,
            "conformal_rank": rank,
            "threshold": t,
            "missed": int(missed.sum()),
            "missed_within_close_range": int(missed[close].sum()),
            "n_within_close_range": int(close.sum()),
            "miss_rate_cp95_upper": clopper_pearson_upper(int(missed.sum()), n),
            "conformal_miss_bound": 1.0 - rank / (n + 1),
        }
        return self

    def is_free(self, z: NDArray[Any], mus: NDArray[Any], vars_: NDArray[Any]) -> NDArray[np.bool_]:
        """True where the frame is free road (no lead within range)."""
        if not self.calibrated:
            raise PresenceNotReadyError("LeadPresence: call calibrate before is_free")
        out: NDArray[np.bool_] = self.free_score(z, mus, vars_) > self.threshold
        return out

    def save(self, path: str | Path, ensemble_checksum: str = "") -> Path:
        if not self.calibrated:
            raise PresenceNotReadyError("LeadPresence: calibrate before save")
        assert self.mean is not None and self.scale is not None and self.weights is not None
        meta = {
            "format": FORMAT_VERSION,
            "settings": asdict(self.settings),
            "range_m": self.range_m,
            "threshold": self.threshold,
            "ensemble_sha256": ensemble_checksum,
            "info": self.info,
        }
        path = Path(path)
        with open(path, "wb") as fh:
            np.savez_compressed(
                fh,
                meta=np.array(json.dumps(meta)),
                mean=self.mean,
                scale=self.scale,
                weights=self.weights,
                calibration_scores=self.calibration_scores,
            )
        return path

    @classmethod
    def load(cls, path: str | Path, ensemble_checksum: str | None = None) -> LeadPresence:
        """Read a saved decision; with ``ensemble_checksum``, refuse one fitted for other weights."""
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as f:
                meta = json.loads(str(f["meta"]))
                if meta.get("format") != FORMAT_VERSION:
                    raise ValueError(f"format {meta.get('format')!r} is not the supported {FORMAT_VERSION}")
                pres = cls(PresenceSettings(**meta["settings"]))
                pres.mean = np.asarray(f["mean"], dtype=np.float64)
                pres.scale = np.asarray(f["scale"], dtype=np.float64)
                pres.weights = np.asarray(f["weights"], dtype=np.float64)
                pres.calibration_scores = np.asarray(f["calibration_scores"], dtype=np.float64)
            pres.range_m = float(meta["range_m"])
            pres.threshold = float(meta["threshold"])
            pres.info = dict(meta.get("info", {}))
            if pres.weights.shape != (pres.mean.shape[0] + 1,):
                raise ValueError(
                    f"weights shape {pres.weights.shape} does not fit {pres.mean.shape[0]} features"
                )
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ValueError(f"{path}: not a valid lead-presence file ({exc})") from exc
        if ensemble_checksum is not None and meta.get("ensemble_sha256") != ensemble_checksum:
            raise ValueError(
                f"{path}: ensemble_sha256 does not match the weights next to it; regenerate it with "
                "python -m cosim.presence_calibration --model DIR"
            )
        return pres


def apply_presence(mu: NDArray[np.float64], free: NDArray[np.bool_], range_m: float) -> NDArray[np.float64]:
    """The headway with free-road frames reported as ``range_m`` (the model's free-road answer)."""
    out: NDArray[np.float64] = np.where(
        np.asarray(free, dtype=bool), float(range_m), np.asarray(mu, np.float64)
    )
    return out


def load_presence(weights_dir: str | Path) -> LeadPresence | None:
    """The calibrated lead-presence decision stored next to a model's weights, or None when it has none; a file
    fitted for other weights raises ValueError."""
    from perception.ensemble.relative_speed_calibration import ensemble_checksum

    d = Path(weights_dir)
    p = d / PRESENCE_FILE
    if not p.is_file():
        return None
    return LeadPresence.load(p, ensemble_checksum(d))
