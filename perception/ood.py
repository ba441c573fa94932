"""A calibrated out-of-distribution monitor with a stated false-alarm rate: two density scores, one on the
ensemble's path embeddings and one on image statistics, each with a split-conformal threshold.

Scores (each a Gaussian density model of in-distribution data, about 1 on in-distribution frames):

- embedding: the concatenated path embeddings z the heads read (`ServedEnsemble.run` / `serving.torch_run`),
  PCA to `OODSettings.components` directions; score = Mahalanobis^2 in them / k + squared residual outside
  them / its mean. Catches what changes the network's internal representation (an unseen lead, a new effect).
- image: `image_features` (per-channel mean and spread, top/bottom brightness, gradient energy of both images, on
  a 4x subsampled grid); score = Mahalanobis^2 / dim. Catches global changes of the picture (rain, night, fog)
  sharply: measured on the paper model's clear-only data, rain and night at intensity 0.3 already score beyond
  every clear calibration frame.
  With ``OODSettings(image_kind="bands", image_groups=True)`` (the all-conditions model's monitor) the image part
  reads `band_features` (the condition classifier's statistics plus per-band brightness, contrast, saturation,
  dark channel and gradients) and fits one density per training condition group, a frame scoring by its nearest
  group: one density over clear, rain and night together is so broad that fog passes as one of them.

Thresholds: split-conformal on a separate in-distribution calibration set. Each score gets half the budget,
``threshold`` = the ceil((n + 1)(1 - far / 2)) / n empirical quantile of its calibration scores, so for a new
exchangeable in-distribution frame P(either score above its threshold) <= far (the stated false-alarm rate
`OODSettings.false_alarm_rate`, union bound). Fit and calibration sets must be disjoint (the fit set's own scores
are optimistically small). The reported score is max(score_z / threshold_z, score_img / threshold_img): > 1 is
an alarm.

The monitor is per model: it lives next to the weights (`OOD_FILE` in the weights directory, .npz, no pickle),
written by ``python -m cosim.ood_calibration``, which draws and renders the in-distribution scenes.

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> def frames(n, shade=0):
...     img = np.clip(rng.normal(120, 30, (n, 16, 32, 3)) - shade, 0, 255).astype(np.uint8)
...     return img, img
>>> def data(n, shift=0.0, shade=0):
...     return rng.normal(size=(n, 8)) + shift, image_features(*frames(n, shade))
>>> mon = OODMonitor(OODSettings(components=4, false_alarm_rate=0.01)).fit(*data(500)).calibrate(*data(500))
>>> bool(mon.alarm(*data(1, shade=60))[0]), bool(mon.alarm(*data(1, shift=10.0))[0])
(True, True)
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from perception.mondrian import FEATURE_CHUNK  # one chunk size for every image statistic

OOD_FILE = "ood_monitor.npz"
"""File name of a model's calibrated monitor, in its weights directory."""
FORMAT_VERSION = 3
"""3 added `OODSettings.image_kind` / `image_groups`; format 2 files (their defaults) still load."""
IMAGE_FEATURES = 20
"""Length of `image_features` per stereo pair."""
BAND_ROWS = (0.0, 0.35, 0.55, 0.75, 1.0)
"""Row fractions bounding the horizontal bands of `band_features` (sky, horizon, middle, near road)."""
IMAGE_KINDS = ("global", "bands")


class OODNotReadyError(RuntimeError):
    """Method called out of order (score before fit, alarm before calibrate)."""


@dataclass(frozen=True)
class OODSettings:
    """How the monitor is built."""

    components: int = 32
    """PCA directions kept for the embedding's Mahalanobis term (the rest enters as the residual energy)."""
    false_alarm_rate: float = 0.002
    """Target P(alarm) on in-distribution frames, split over the two scores. Kept well below the issue's 1 %
    because closed-loop frames are correlated and not exactly the calibration scenes."""
    ridge: float = 1e-6
    """Added to the kept eigenvalues (relative to the largest) so that a flat direction cannot divide by ~0."""
    image_kind: str = "global"
    """Image statistics read: ``global`` (`image_features`, 20 per pair) or ``bands`` (`band_features`: the
    condition classifier's statistics plus brightness, contrast, saturation, dark channel and gradients per
    horizontal band of the left image; fog lifts the dark channel and flattens the contrast of the far bands)."""
    image_groups: bool = False
    """Fit one image-statistics density per condition group (the labels passed to `OODMonitor.fit`) and score
    a frame by its nearest group (the smallest score); False: one density over all training conditions, which
    for a model trained on clear, rain and night together is too broad to see fog."""

    def __post_init__(self) -> None:
        if isinstance(self.components, bool) or not isinstance(self.components, int) or self.components < 1:
            raise ValueError(f"OODSettings.components must be an integer >= 1 (got {self.components!r})")
        if not 0.0 < self.false_alarm_rate < 1.0:
            raise ValueError(
                f"OODSettings.false_alarm_rate must be in (0, 1) (got {self.false_alarm_rate!r})"
            )
        if not self.ridge >= 0.0:
            raise ValueError(f"OODSettings.ridge must be >= 0 (got {self.ridge!r})")
        if self.image_kind not in IMAGE_KINDS:
            raise ValueError(f"OODSettings.image_kind must be one of {IMAGE_KINDS} (got {self.image_kind!r})")
        if not isinstance(self.image_groups, bool):
            raise ValueError(f"OODSettings.image_groups must be a bool (got {self.image_groups!r})")


def image_features(left: NDArray[np.uint8], right: NDArray[np.uint8]) -> NDArray[np.float64]:
    """(B, IMAGE_FEATURES) statistics of uint8 stereo batches (B, H, W, 3): per image, per-channel mean and
    standard deviation, mean grey of the top and bottom halves, mean |horizontal| and |vertical| grey gradient;
    on every 4th pixel (cheap: about 20 us per pair)."""
    out = []
    for img in (left, right):
        a = np.asarray(img)
        if a.dtype != np.uint8 or a.ndim != 4 or a.shape[-1] != 3:
            raise ValueError(f"image_features: need uint8 (B, H, W, 3) batches (got {a.dtype} {a.shape})")
        x = a[:, ::4, ::4].astype(np.float32) * (1.0 / 255.0)
        g = x.mean(axis=-1)
        h = g.shape[1] // 2
        out += [
            x.mean(axis=(1, 2)),
            x.std(axis=(1, 2)),
            g[:, :h].mean(axis=(1, 2))[:, None],
            g[:, h:].mean(axis=(1, 2))[:, None],
            np.abs(np.diff(g, axis=2)).mean(axis=(1, 2))[:, None],
            np.abs(np.diff(g, axis=1)).mean(axis=(1, 2))[:, None],
        ]
    return np.concatenate(out, axis=1).astype(np.float64)


def band_features(left: NDArray[np.uint8], right: NDArray[np.uint8]) -> NDArray[np.float64]:
    """(B, 10 + 6 * 4) statistics of the left images: `perception.mondrian.image_features` and, per band of
    `BAND_ROWS`, mean and spread of the grey level, mean saturation (max - min channel), mean dark channel (min
    channel) and mean |horizontal| and |vertical| gradient (about 0.3 ms per pair on one core)."""
    a = np.asarray(left)
    if a.dtype != np.uint8 or a.ndim != 4 or a.shape[-1] != 3:
        raise ValueError(f"band_features: need uint8 (B, H, W, 3) batches (got {a.dtype} {a.shape})")
    if len(a) <= FEATURE_CHUNK:
        return _band_features(a)
    # in chunks: a whole batch's float temporaries (MBs each) cost more in fresh pages than the arithmetic
    return np.concatenate([_band_features(a[i : i + FEATURE_CHUNK]) for i in range(0, len(a), FEATURE_CHUNK)])


def _band_features(a: NDArray[np.uint8]) -> NDArray[np.float64]:
    from perception.mondrian import channel_planes, condition_features_of_planes

    planes = channel_planes(a)  # contiguous channels, shared with the classifier's statistics
    c0, c1, c2 = planes[0], planes[1], planes[2]
    # the channel reductions by hand: numpy's reductions over a trailing axis of length 3 are slow
    g = (c0.astype(np.float32) + c1 + c2) * np.float32(1.0 / (3.0 * 255.0))
    sat = np.maximum(np.maximum(c0, c1), c2) - (lo := np.minimum(np.minimum(c0, c1), c2))
    h = g.shape[1]
    # per-row means (float64), then per band the mean over its rows: every row has the same width
    rows = {
        "g": g.mean(axis=2, dtype=np.float64),
        "g2": np.square(g, dtype=np.float64).mean(axis=2),  # float64: E[g^2] - E[g]^2 cancels in a flat band
        "sat": sat.mean(axis=2, dtype=np.float64) / 255.0,
        "lo": lo.mean(axis=2, dtype=np.float64) / 255.0,
        "gx": np.abs(np.diff(g, axis=2)).mean(axis=2, dtype=np.float64),
        "gy": np.abs(np.diff(g, axis=1)).mean(axis=2, dtype=np.float64),
    }
    edges = np.array([round(f * h) for f in BAND_ROWS])
    starts = edges[:-1]

    def per_band(x: NDArray[np.float64], stops: NDArray[np.int64]) -> NDArray[np.float64]:
        # the mean of each band's rows, all bands in one reduction (one call per statistic, not per band)
        return np.add.reduceat(x, starts, axis=1) / (stops - starts)

    mean = per_band(rows["g"], edges[1:])
    spread = np.sqrt(np.maximum(per_band(rows["g2"], edges[1:]) - mean * mean, 0.0))
    stats = [mean, spread] + [per_band(rows[k], edges[1:]) for k in ("sat", "lo", "gx")]
    stats.append(per_band(rows["gy"], np.minimum(edges[1:], h - 1)))  # vertical differences: one row fewer
    bands = np.stack(stats, axis=2).reshape(len(a), -1)  # band by band, its six statistics in order
    return np.concatenate([condition_features_of_planes(planes), bands], axis=1).astype(np.float64)


def image_dim(kind: str) -> int:
    """Length of the image statistics of ``kind`` (`IMAGE_KINDS`)."""
    return IMAGE_FEATURES if kind == "global" else 10 + 6 * (len(BAND_ROWS) - 1)


class _Density:
    """Gaussian density score: PCA-Mahalanobis in k directions (+ residual energy when k < dim), ~1 in
    distribution. Parameters are rounded to float32 at fit so that a saved and loaded copy scores identically."""

    def __init__(self, k: int, ridge: float) -> None:
        self.k = k
        self.ridge = ridge
        self.mean: NDArray[np.float64] | None = None
        self.basis: NDArray[np.float64] | None = None
        self.eigvals: NDArray[np.float64] | None = None
        self.residual_mean = 0.0

    def fit(self, x: NDArray[np.float64], what: str) -> None:
        k = min(self.k, x.shape[1])
        if len(x) <= k:
            raise ValueError(f"OODMonitor.fit needs more than {k} samples of the {what} (got {len(x)})")
        self.mean = x.mean(axis=0).astype(np.float32).astype(np.float64)
        xc = x - self.mean
        # SVD of the centred data: right singular vectors are the covariance's eigenvectors
        _, s, vt = np.linalg.svd(xc, full_matrices=False)
        ev = s**2 / (len(x) - 1)
        self.basis = vt[:k].T.astype(np.float32).astype(np.float64)
        self.eigvals = ev[:k] + self.ridge * max(float(ev[0]), 1e-30)
        self.residual_mean = 0.0
        if k < x.shape[1]:
            self.residual_mean = float(max(self._residual(xc).mean(), 1e-12))

    def _residual(self, xc: NDArray[np.float64]) -> NDArray[np.float64]:
        assert self.basis is not None
        p = xc @ self.basis
        return np.maximum((xc * xc).sum(axis=1) - (p * p).sum(axis=1), 0.0)

    def score(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        assert self.mean is not None and self.basis is not None and self.eigvals is not None
        xc = x - self.mean
        p = xc @ self.basis
        s = (p * p / self.eigvals).sum(axis=1) / len(self.eigvals)
        if self.residual_mean > 0:
            s = s + self._residual(xc) / self.residual_mean
        return s

    def arrays(self, prefix: str) -> dict[str, NDArray[Any]]:
        assert self.mean is not None and self.basis is not None and self.eigvals is not None
        return {
            f"{prefix}_mean": self.mean.astype(np.float32),
            f"{prefix}_basis": self.basis.astype(np.float32),
            f"{prefix}_eigvals": self.eigvals,
            f"{prefix}_residual_mean": np.array(self.residual_mean),
        }

    @classmethod
    def from_arrays(cls, f: Any, prefix: str, ridge: float) -> _Density:
        basis = np.asarray(f[f"{prefix}_basis"], dtype=np.float64)
        d = cls(basis.shape[1], ridge)
        d.mean = np.asarray(f[f"{prefix}_mean"], dtype=np.float64)
        d.basis = basis
        d.eigvals = np.asarray(f[f"{prefix}_eigvals"], dtype=np.float64)
        d.residual_mean = float(f[f"{prefix}_residual_mean"])
        return d


class _GroupDensity:
    """One `_Density` per condition group; a frame's score is its smallest (its nearest group's). The features
    are first divided by their spread over all fit frames: the statistics mix grey levels (0-255) with fractions,
    and the eigenvalue ridge (relative to the largest) would otherwise flatten the small-scale directions fog
    moves."""

    def __init__(self, dim: int, ridge: float) -> None:
        self.dim = dim
        self.ridge = ridge
        self.groups: list[str] = []
        self.parts: list[_Density] = []
        self.scale: NDArray[np.float64] = np.ones(dim)

    @property
    def mean(self) -> NDArray[np.float64] | None:
        return None if not self.parts else self.parts[0].mean

    def fit(self, x: NDArray[np.float64], what: str, labels: NDArray[np.str_]) -> None:
        self.scale = (x.std(axis=0) + 1e-12).astype(np.float32).astype(np.float64)
        xs = x / self.scale
        self.groups, self.parts = [], []
        for g in sorted(set(labels.tolist())):
            d = _Density(self.dim, self.ridge)
            d.fit(xs[labels == g], f"{what} of group {g!r}")
            self.groups.append(str(g))
            self.parts.append(d)

    def score(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        xs = x / self.scale
        out: NDArray[np.float64] = np.min(np.stack([d.score(xs) for d in self.parts]), axis=0)
        return out

    def arrays(self, prefix: str) -> dict[str, NDArray[Any]]:
        out: dict[str, NDArray[Any]] = {
            f"{prefix}_groups": np.array(self.groups),
            f"{prefix}_scale": self.scale.astype(np.float32),
        }
        for i, d in enumerate(self.parts):
            out.update(d.arrays(f"{prefix}_g{i}"))
        return out

    @classmethod
    def from_arrays(cls, f: Any, prefix: str, ridge: float, dim: int) -> _GroupDensity:
        gd = cls(dim, ridge)
        gd.groups = [str(g) for g in f[f"{prefix}_groups"]]
        gd.scale = np.asarray(f[f"{prefix}_scale"], dtype=np.float64)
        gd.parts = [_Density.from_arrays(f, f"{prefix}_g{i}", ridge) for i in range(len(gd.groups))]
        return gd


class OODMonitor:
    """Embedding and image-statistics density scores with split-conformal thresholds. Call order: `fit`,
    `calibrate`, then `score` / `alarm`; out of order raises `OODNotReadyError`."""

    def __init__(self, settings: OODSettings | None = None) -> None:
        self.settings = settings or OODSettings()
        self._z = _Density(self.settings.components, self.settings.ridge)
        self.image_dim = image_dim(self.settings.image_kind)
        self._img: Any = (
            _GroupDensity(self.image_dim, self.settings.ridge)
            if self.settings.image_groups
            else _Density(self.image_dim, self.settings.ridge)
        )
        self.thresholds: tuple[float, float] = (math.nan, math.nan)
        """(embedding, image) thresholds."""
        self.calibration_scores: NDArray[np.float64] = np.zeros(0)
        """Sorted combined scores max(s_z / t_z, s_img / t_img) of the calibration set (alarm: > 1)."""
        self.info: dict[str, Any] = {}
        """Free-form provenance (what data fitted and calibrated it), saved with the monitor."""

    threshold = 1.0
    """The combined score's alarm threshold (each part is normalised by its own)."""

    @property
    def fitted(self) -> bool:
        return self._z.mean is not None

    @property
    def calibrated(self) -> bool:
        return all(math.isfinite(t) for t in self.thresholds)

    def _check(
        self, z: NDArray[Any], img: NDArray[Any], what: str
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        a = np.asarray(z, dtype=np.float64)
        b = np.asarray(img, dtype=np.float64)
        if a.ndim != 2 or not np.all(np.isfinite(a)):
            raise ValueError(f"OODMonitor.{what}: embeddings must be a finite (n, E) array (got {a.shape})")
        if b.ndim != 2 or b.shape != (len(a), self.image_dim) or not np.all(np.isfinite(b)):
            raise ValueError(
                f"OODMonitor.{what}: image features must be a finite ({len(a)}, {self.image_dim}) array "
                f"(got {b.shape}; use OODMonitor.image_features)"
            )
        if self._z.mean is not None and a.shape[1] != self._z.mean.shape[0]:
            raise ValueError(
                f"OODMonitor.{what}: embedding dim {a.shape[1]} differs from the fitted {self._z.mean.shape[0]}"
            )
        return a, b

    def image_features(self, left: NDArray[np.uint8], right: NDArray[np.uint8]) -> NDArray[np.float64]:
        """The image statistics this monitor reads (`OODSettings.image_kind`)."""
        if self.settings.image_kind == "bands":
            return band_features(left, right)
        return image_features(left, right)

    def fit(self, z: NDArray[Any], img: NDArray[Any], groups: Any = None) -> OODMonitor:
        """Fit both density models on in-distribution embeddings (n, E) and image features (n, image_dim);
        ``groups`` (n,) condition labels are needed when `OODSettings.image_groups` is set."""
        a, b = self._check(z, img, "fit")
        self._z.fit(a, "embeddings")
        if self.settings.image_groups:
            if groups is None or len(groups) != len(b):
                raise ValueError("OODMonitor.fit: image_groups needs one condition label per frame (groups=)")
            self._img.fit(b, "image features", np.asarray(groups).astype(str))
        else:
            self._img.fit(b, "image features")
        self.thresholds = (math.nan, math.nan)
        return self

    def part_scores(
        self, z: NDArray[Any], img: NDArray[Any]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The two raw scores (embedding, image) per frame."""
        if not self.fitted:
            raise OODNotReadyError("OODMonitor: call fit before score")
        a, b = self._check(z, img, "score")
        return self._z.score(a), self._img.score(b)

    def calibrate(self, z: NDArray[Any], img: NDArray[Any]) -> OODMonitor:
        """Set both thresholds from in-distribution data disjoint from the fit set (far / 2 each)."""
        sz, si = self.part_scores(z, img)
        n = len(sz)
        rank = math.ceil((n + 1) * (1.0 - 0.5 * self.settings.false_alarm_rate))
        if rank > n:
            need = math.ceil(2.0 / self.settings.false_alarm_rate) - 1
            raise ValueError(
                f"OODMonitor.calibrate: {n} samples cannot certify a false-alarm rate of "
                f"{self.settings.false_alarm_rate} (need >= {need})"
            )
        self.thresholds = (float(np.sort(sz)[rank - 1]), float(np.sort(si)[rank - 1]))
        self.calibration_scores = np.sort(np.maximum(sz / self.thresholds[0], si / self.thresholds[1]))
        return self

    def score(self, z: NDArray[Any], img: NDArray[Any]) -> NDArray[np.float64]:
        """Combined OOD score per frame: max of the two scores over their thresholds (> 1: alarm)."""
        if not self.calibrated:
            raise OODNotReadyError("OODMonitor: call calibrate before score")
        sz, si = self.part_scores(z, img)
        return np.maximum(sz / self.thresholds[0], si / self.thresholds[1])

    def alarm(self, z: NDArray[Any], img: NDArray[Any]) -> NDArray[np.bool_]:
        if not self.calibrated:
            raise OODNotReadyError("OODMonitor: call calibrate before alarm")
        return self.score(z, img) > self.threshold

    def false_alarm_bound(self) -> float:
        """The certified false-alarm rate: sum over the two scores of 1 - rank / (n + 1) (<= the settings')."""
        n = len(self.calibration_scores)
        rank = math.ceil((n + 1) * (1.0 - 0.5 * self.settings.false_alarm_rate))
        return 2.0 * (1.0 - rank / (n + 1))

    def save(self, path: str | Path) -> Path:
        if not self.calibrated:
            raise OODNotReadyError("OODMonitor: calibrate before save")
        path = Path(path)
        meta = {
            "format": FORMAT_VERSION,
            "settings": asdict(self.settings),
            "thresholds": list(self.thresholds),
            "info": self.info,
        }
        arrays: dict[str, Any] = {
            "meta": np.array(json.dumps(meta)),
            "calibration_scores": self.calibration_scores,
            **self._z.arrays("z"),
            **self._img.arrays("img"),
        }
        with open(path, "wb") as fh:
            np.savez_compressed(fh, **arrays)
        return path

    @classmethod
    def load(cls, path: str | Path) -> OODMonitor:
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as f:
                meta = json.loads(str(f["meta"]))
                if meta.get("format") not in (2, FORMAT_VERSION):
                    raise ValueError(
                        f"format {meta.get('format')!r} is not a supported one (2, {FORMAT_VERSION})"
                    )
                mon = cls(OODSettings(**meta["settings"]))
                mon._z = _Density.from_arrays(f, "z", mon.settings.ridge)
                if mon.settings.image_groups:
                    mon._img = _GroupDensity.from_arrays(f, "img", mon.settings.ridge, mon.image_dim)
                else:
                    mon._img = _Density.from_arrays(f, "img", mon.settings.ridge)
                mon.calibration_scores = np.asarray(f["calibration_scores"], dtype=np.float64)
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ValueError(f"{path}: not a valid OOD monitor file ({exc})") from exc
        t = meta["thresholds"]
        mon.thresholds = (float(t[0]), float(t[1]))
        mon.info = dict(meta.get("info", {}))
        return mon


def load_monitor(weights_dir: str | Path) -> OODMonitor | None:
    """The calibrated monitor stored next to a model's weights, or None when it has none."""
    p = Path(weights_dir) / OOD_FILE
    return OODMonitor.load(p) if p.is_file() else None
