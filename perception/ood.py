"""A calibrated out-of-distribution monitor on the ensemble's path embeddings, with a stated false-alarm rate.

Score: a density model of the in-distribution embeddings z (the concatenated path embeddings the heads read,
`ServedEnsemble.run` / `serving.torch_run`): PCA to `OODSettings.components` directions, then

    score(z) = (Mahalanobis^2 in the kept directions) / k + (squared residual outside them) / mean residual,

each term about 1 on in-distribution frames. A frame whose embedding lies far from everything the ensemble was
trained on (rain, night, fog, an unseen lead for a clear-only model) scores high, whatever the headway it reads.

Threshold: split-conformal on a separate in-distribution calibration set: ``threshold`` is the
ceil((n + 1)(1 - far)) / n empirical quantile of its scores, so for a new exchangeable in-distribution frame
P(score > threshold) <= far (the stated false-alarm rate `OODSettings.false_alarm_rate`). Fit and calibration
sets must be disjoint (the fit set's own scores are optimistically small).

The monitor is per model: thresholds live next to the weights (`OOD_FILE` in the weights directory, .npz,
no pickle), written by ``python -m cosim.ood_calibration`` which draws and renders the in-distribution scenes.

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> mon = OODMonitor(OODSettings(components=4, false_alarm_rate=0.01)).fit(rng.normal(size=(500, 8)))
>>> mon = mon.calibrate(rng.normal(size=(500, 8)))
>>> bool(mon.alarm(rng.normal(size=(1, 8)) + 10.0)[0])
True
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

OOD_FILE = "ood_monitor.npz"
"""File name of a model's calibrated monitor, in its weights directory."""
FORMAT_VERSION = 1


class OODNotReadyError(RuntimeError):
    """Method called out of order (score before fit, alarm before calibrate)."""


@dataclass(frozen=True)
class OODSettings:
    """How the monitor is built."""

    components: int = 32
    """PCA directions kept for the Mahalanobis term (the rest enters as the residual energy)."""
    false_alarm_rate: float = 0.002
    """Target P(alarm) on in-distribution frames; the threshold is its split-conformal quantile. Kept well
    below the 1 % budget because closed-loop frames are correlated and not exactly the calibration scenes."""
    ridge: float = 1e-6
    """Added to the kept eigenvalues (relative to the largest) so that a flat direction cannot divide by ~0."""

    def __post_init__(self) -> None:
        if isinstance(self.components, bool) or not isinstance(self.components, int) or self.components < 1:
            raise ValueError(f"OODSettings.components must be an integer >= 1 (got {self.components!r})")
        if not 0.0 < self.false_alarm_rate < 1.0:
            raise ValueError(f"OODSettings.false_alarm_rate must be in (0, 1) (got {self.false_alarm_rate!r})")
        if not self.ridge >= 0.0:
            raise ValueError(f"OODSettings.ridge must be >= 0 (got {self.ridge!r})")


class OODMonitor:
    """Embedding density score with a split-conformal threshold. Call order: `fit`, `calibrate`, then
    `score` / `alarm`; out of order raises `OODNotReadyError`."""

    def __init__(self, settings: OODSettings | None = None) -> None:
        self.settings = settings or OODSettings()
        self.mean: NDArray[np.float64] | None = None
        self.basis: NDArray[np.float64] | None = None
        """(E, k) orthonormal PCA directions."""
        self.eigvals: NDArray[np.float64] | None = None
        self.residual_mean: float = math.nan
        self.threshold: float = math.nan
        self.calibration_scores: NDArray[np.float64] = np.zeros(0)
        """Sorted scores of the calibration set."""
        self.info: dict[str, Any] = {}
        """Free-form provenance (what data fitted and calibrated it), saved with the monitor."""

    @property
    def fitted(self) -> bool:
        return self.mean is not None

    @property
    def calibrated(self) -> bool:
        return math.isfinite(self.threshold)

    def fit(self, z: NDArray[Any]) -> OODMonitor:
        """Fit the density model on in-distribution embeddings (n, E), n > components."""
        z = self._as_2d(z, "fit")
        k = self.settings.components
        if len(z) <= k or z.shape[1] < k:
            raise ValueError(f"OODMonitor.fit needs more than {k} samples of dim >= {k} (got {z.shape})")
        # stored as float32: round now so that the saved monitor scores exactly as the calibrated one
        self.mean = z.mean(axis=0).astype(np.float32).astype(np.float64)
        x = z - self.mean
        # SVD of the centred data: right singular vectors are the covariance's eigenvectors
        _, s, vt = np.linalg.svd(x, full_matrices=False)
        ev = s**2 / (len(z) - 1)
        self.basis = vt[:k].T.astype(np.float32).astype(np.float64)
        self.eigvals = ev[:k] + self.settings.ridge * ev[0]
        res = self._residual(x)
        self.residual_mean = float(max(res.mean(), 1e-12))
        self.threshold = math.nan
        return self

    def _as_2d(self, z: NDArray[Any], what: str) -> NDArray[np.float64]:
        a = np.asarray(z, dtype=np.float64)
        if a.ndim != 2 or not np.all(np.isfinite(a)):
            raise ValueError(f"OODMonitor.{what}: embeddings must be a finite (n, E) array (got {a.shape})")
        if self.mean is not None and a.shape[1] != self.mean.shape[0]:
            raise ValueError(
                f"OODMonitor.{what}: embedding dim {a.shape[1]} differs from the fitted {self.mean.shape[0]}"
            )
        return a

    def _residual(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        assert self.basis is not None
        proj = x @ self.basis
        return np.maximum((x * x).sum(axis=1) - (proj * proj).sum(axis=1), 0.0)

    def score(self, z: NDArray[Any]) -> NDArray[np.float64]:
        """OOD score per row of z (n, E): about 1 in distribution, large far from it."""
        if self.mean is None or self.basis is None or self.eigvals is None:
            raise OODNotReadyError("OODMonitor: call fit before score")
        x = self._as_2d(z, "score") - self.mean
        proj = x @ self.basis
        maha = (proj * proj / self.eigvals).sum(axis=1) / len(self.eigvals)
        return maha + self._residual(x) / self.residual_mean

    def calibrate(self, z: NDArray[Any]) -> OODMonitor:
        """Set the threshold from in-distribution embeddings disjoint from the fit set."""
        scores = np.sort(self.score(z))
        n = len(scores)
        rank = math.ceil((n + 1) * (1.0 - self.settings.false_alarm_rate))
        if rank > n:
            raise ValueError(
                f"OODMonitor.calibrate: {n} samples cannot certify a false-alarm rate of "
                f"{self.settings.false_alarm_rate} (need >= {math.ceil(1 / self.settings.false_alarm_rate) - 1})"
            )
        self.calibration_scores = scores
        self.threshold = float(scores[rank - 1])
        return self

    def alarm(self, z: NDArray[Any]) -> NDArray[np.bool_]:
        if not self.calibrated:
            raise OODNotReadyError("OODMonitor: call calibrate before alarm")
        return self.score(z) > self.threshold

    def false_alarm_bound(self) -> float:
        """The certified false-alarm rate of the threshold: 1 - rank / (n + 1) (<= the settings' rate)."""
        n = len(self.calibration_scores)
        rank = int(np.searchsorted(self.calibration_scores, self.threshold, side="right"))
        return 1.0 - rank / (n + 1)

    def save(self, path: str | Path) -> Path:
        if not self.calibrated or self.mean is None or self.basis is None or self.eigvals is None:
            raise OODNotReadyError("OODMonitor: calibrate before save")
        path = Path(path)
        meta = {
            "format": FORMAT_VERSION,
            "settings": asdict(self.settings),
            "threshold": self.threshold,
            "residual_mean": self.residual_mean,
            "info": self.info,
        }
        with open(path, "wb") as fh:
            np.savez_compressed(
                fh,
                meta=np.array(json.dumps(meta)),
                mean=self.mean.astype(np.float32),
                basis=self.basis.astype(np.float32),
                eigvals=self.eigvals,
                calibration_scores=self.calibration_scores,
            )
        return path

    @classmethod
    def load(cls, path: str | Path) -> OODMonitor:
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as f:
                meta = json.loads(str(f["meta"]))
                arrays = {k: f[k] for k in ("mean", "basis", "eigvals", "calibration_scores")}
        except (OSError, ValueError, KeyError) as exc:
            raise ValueError(f"{path}: not a valid OOD monitor file ({exc})") from exc
        if meta.get("format") != FORMAT_VERSION:
            raise ValueError(f"{path}: format {meta.get('format')!r} is not the supported {FORMAT_VERSION}")
        mon = cls(OODSettings(**meta["settings"]))
        mon.mean = arrays["mean"].astype(np.float64)
        mon.basis = arrays["basis"].astype(np.float64)
        mon.eigvals = arrays["eigvals"].astype(np.float64)
        mon.calibration_scores = arrays["calibration_scores"].astype(np.float64)
        mon.residual_mean = float(meta["residual_mean"])
        mon.threshold = float(meta["threshold"])
        mon.info = dict(meta.get("info", {}))
        return mon


def load_monitor(weights_dir: str | Path) -> OODMonitor | None:
    """The calibrated monitor stored next to a model's weights, or None when it has none."""
    p = Path(weights_dir) / OOD_FILE
    return OODMonitor.load(p) if p.is_file() else None
