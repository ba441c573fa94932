"""Condition-aware (Mondrian) split conformal calibration: one calibration set per condition group, where the
group is read from the image itself, never told by the simulator.

Pieces, each usable alone:

- :func:`image_features`: a few cheap statistics of a stereo pair (brightness of sky and road, contrast, edge
  energy, colour of the sky, fine-grain noise), numpy only, about 90 us per pair (8-image chunks, one core).
- :class:`ConditionClassifier`: a softmax regression on those features, trained on the training split with the
  generator's weather labels; at inference it sees only the pixels. Groups are its predicted classes.
- :class:`MondrianCalibration`: sorted nonconformity scores per group (Vovk's Mondrian conformal predictor:
  split conformal within each group, so coverage holds per group and not only on average, as long as each
  group's calibration scores are exchangeable with its test scores; a group is a function of the image, so this
  holds). Groups with fewer than ``min_group_size`` scores fall back to the pooled scores.
- :class:`MondrianEstimator`: wraps any HeadwayEstimator for the closed loop, whose controller holds one score set:
  it multiplies each estimate's sigma by its group's scale ``c_g = q_g(ref_alpha) / q_pool(ref_alpha)`` and
  reports the pooled scores of the rescaled sigmas. At ``ref_alpha`` (0.1, the loop's reporting level) the
  rescaled pooled quantile is the group's own quantile; at other levels it is close (tested per group).

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> s = np.abs(rng.normal(size=2000)) * np.repeat([1.0, 3.0], 1000)
>>> cal = MondrianCalibration.from_scores(s, np.repeat(["a", "b"], 1000), groups=("a", "b"))
>>> bool(cal.quantile(0.1, "b") > 2.5 * cal.quantile(0.1, "a"))
True
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from perception.conformal import conformal_quantile

__all__ = [
    "FEATURE_NAMES",
    "MONDRIAN_FILE",
    "image_features",
    "ConditionClassifier",
    "MondrianCalibration",
    "MondrianEstimator",
    "group_coverage",
    "fit_condition_calibration",
    "save_mondrian",
    "load_mondrian",
    "wrap_if_mondrian",
]

MONDRIAN_FILE = "mondrian.json"
"""File in a weights folder holding the condition classifier and the per-group calibration."""

FEATURE_NAMES = (
    "sky_luma",
    "road_luma",
    "luma_std",
    "dark_fraction",
    "bright_fraction",
    "sky_blue_minus_red",
    "edge_energy",
    "fine_noise",
    "sky_std",
    "red_excess",
)


FEATURE_CHUNK = 10
"""Images per chunk of :func:`image_features` and of `perception.ood.band_features` (a few hundred kB of float
temporaries per chunk: they stay in cache, where a whole batch's MB-sized ones cost fresh pages). 10, the loop's
streaming chunk of egos: its statistics in one call, not 8 + 2 (10 pairs 3.16 -> 2.46 ms, 50 pairs 13.5 -> 12.3
ms, interleaved on an AMD EPYC VM, 2026-12-17; the values are the same bits for any chunk size)."""


def image_features(left: NDArray[np.uint8], right: NDArray[np.uint8] | None = None) -> NDArray[np.float64]:
    """(B, len(FEATURE_NAMES)) statistics of the left images (B, H, W, 3) uint8 (``right`` is not needed).

    Sky = rows above the horizon (the upper 40 %), road = the lower 40 %. Edge energy is the mean absolute
    horizontal gradient of the luminance (rain blurs), fine noise the mean absolute second difference on the
    road rows (night sensor noise).
    """
    x = np.asarray(left)
    if x.ndim == 3:
        x = x[None]
    if x.ndim != 4 or x.shape[-1] != 3:
        raise ValueError(f"image_features: need (B, H, W, 3) images (got shape {x.shape})")
    if len(x) > FEATURE_CHUNK:
        # in chunks, with the same values: a whole batch's float temporaries (MBs each) cost more in fresh
        # pages than the arithmetic (20 vs 9 ms for 50 pairs)
        return np.concatenate(
            [image_features(x[i : i + FEATURE_CHUNK]) for i in range(0, len(x), FEATURE_CHUNK)]
        )
    return condition_features_of_planes(channel_planes(x))


def channel_planes(x: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """(3, B, H, W) contiguous copies of the channels of (B, H, W, 3) images: arithmetic on a strided channel view
    runs without SIMD, so the statistics read planes (the same values in the same order: the same bits)."""
    return np.ascontiguousarray(np.moveaxis(x, -1, 0))


def condition_features_of_planes(planes: NDArray[np.uint8]) -> NDArray[np.float64]:
    """:func:`image_features` of images given as `channel_planes`."""
    red, green, blue = (planes[c].astype(np.float32) for c in range(3))
    # in place where a temporary would be made and dropped: the same float32 operations in the same order
    luma = red * np.float32(0.299)
    tmp = green * np.float32(0.587)
    luma += tmp
    np.multiply(blue, np.float32(0.114), out=tmp)
    luma += tmp
    h = luma.shape[1]
    top, bottom = slice(0, int(0.4 * h)), slice(int(0.6 * h), h)
    sky, road = luma[:, top], luma[:, bottom]
    gx = np.abs(np.diff(luma, axis=2))
    d2 = np.abs(road[:, :, 2:] - 2.0 * road[:, :, 1:-1] + road[:, :, :-2])
    feats = np.stack(
        [
            sky.mean(axis=(1, 2)),
            road.mean(axis=(1, 2)),
            luma.std(axis=(1, 2)),
            (luma < 40.0).mean(axis=(1, 2)),
            (luma > 200.0).mean(axis=(1, 2)),
            (blue[:, top] - red[:, top]).mean(axis=(1, 2)),
            gx.mean(axis=(1, 2)),
            d2.mean(axis=(1, 2)),
            sky.std(axis=(1, 2)),
            _red_excess(red, green, blue, tmp).mean(axis=(1, 2)),
        ],
        axis=1,
    )
    return feats.astype(np.float64)


def _red_excess(
    red: NDArray[np.float32], green: NDArray[np.float32], blue: NDArray[np.float32], out: NDArray[np.float32]
) -> NDArray[np.float32]:
    """max(red - (green + blue) / 2 - 60, 0), written into ``out`` (what np.maximum(red - 0.5 * (green + blue)
    - 60.0, 0.0) gives, bit for bit)."""
    np.add(green, blue, out=out)
    out *= np.float32(0.5)
    np.subtract(red, out, out=out)
    out -= np.float32(60.0)
    return np.maximum(out, np.float32(0.0), out=out)


@dataclass
class ConditionClassifier:
    """Softmax regression on standardised :func:`image_features`: image -> condition group name."""

    classes: tuple[str, ...]
    mean: NDArray[np.float64]
    scale: NDArray[np.float64]
    weights: NDArray[np.float64]
    """(F + 1, K): last row is the bias."""

    @classmethod
    def fit(
        cls,
        features: NDArray[np.float64],
        labels: Sequence[str] | NDArray[np.str_],
        classes: Sequence[str] | None = None,
        epochs: int = 300,
        lr: float = 0.5,
        l2: float = 1e-4,
    ) -> ConditionClassifier:
        """Full-batch gradient descent on the cross-entropy (deterministic; a few seconds for 30k rows)."""
        y_names = np.asarray(labels).astype(str)
        names = tuple(sorted(set(y_names.tolist()))) if classes is None else tuple(classes)
        if len(names) < 2:
            raise ValueError(f"ConditionClassifier.fit needs at least 2 classes (got {names})")
        unknown = sorted(set(y_names.tolist()) - set(names))
        if unknown:
            raise ValueError(f"ConditionClassifier.fit: labels {unknown} are not among classes {names}")
        f = np.asarray(features, dtype=np.float64)
        if f.ndim != 2 or len(f) != len(y_names):
            raise ValueError(
                f"ConditionClassifier.fit: features {f.shape} and {len(y_names)} labels disagree"
            )
        mean, scale = f.mean(axis=0), f.std(axis=0) + 1e-9
        z = np.hstack([(f - mean) / scale, np.ones((len(f), 1))])
        y = np.zeros((len(f), len(names)))
        y[np.arange(len(f)), [names.index(v) for v in y_names]] = 1.0
        w = np.zeros((z.shape[1], len(names)))
        for _ in range(epochs):
            p = _softmax(z @ w)
            grad = z.T @ (p - y) / len(z) + l2 * w
            w -= lr * grad
        return cls(names, mean, scale, w)

    def proba(self, features: NDArray[np.float64]) -> NDArray[np.float64]:
        z = np.hstack([(np.asarray(features) - self.mean) / self.scale, np.ones((len(features), 1))])
        return _softmax(z @ self.weights)

    def predict(self, features: NDArray[np.float64]) -> NDArray[np.str_]:
        return np.asarray(self.classes)[np.argmax(self.proba(features), axis=1)]

    def predict_images(
        self, left: NDArray[np.uint8], right: NDArray[np.uint8] | None = None
    ) -> NDArray[np.str_]:
        return self.predict(image_features(left, right))

    def to_dict(self) -> dict[str, Any]:
        return {
            "classes": list(self.classes),
            "features": list(FEATURE_NAMES),
            "mean": self.mean.tolist(),
            "scale": self.scale.tolist(),
            "weights": self.weights.tolist(),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any], where: str = "classifier") -> ConditionClassifier:
        if list(d.get("features", [])) != list(FEATURE_NAMES):
            raise ValueError(
                f"{where}: features {d.get('features')} are not this version's {list(FEATURE_NAMES)}"
            )
        w = np.asarray(d["weights"], dtype=np.float64)
        if w.shape != (len(FEATURE_NAMES) + 1, len(d["classes"])):
            raise ValueError(f"{where}: weights shape {w.shape} does not fit the features and classes")
        return cls(tuple(d["classes"]), np.asarray(d["mean"]), np.asarray(d["scale"]), w)


def _softmax(a: NDArray[np.float64]) -> NDArray[np.float64]:
    e = np.exp(a - a.max(axis=1, keepdims=True))
    out: NDArray[np.float64] = e / e.sum(axis=1, keepdims=True)
    return out


@dataclass
class MondrianCalibration:
    """Sorted nonconformity scores per group, plus the pooled ones (the fallback of a small group)."""

    groups: tuple[str, ...]
    scores: dict[str, NDArray[np.float64]]
    pooled: NDArray[np.float64]
    min_group_size: int = 100
    ref_alpha: float = 0.1
    """Level at which :meth:`scale` equalises the groups (the loop's reporting level)."""

    @classmethod
    def from_scores(
        cls,
        scores: NDArray[np.float64],
        groups_of: Sequence[str] | NDArray[np.str_],
        groups: Sequence[str] | None = None,
        min_group_size: int = 100,
        ref_alpha: float = 0.1,
    ) -> MondrianCalibration:
        s = np.asarray(scores, dtype=np.float64)
        g = np.asarray(groups_of).astype(str)
        if s.shape != g.shape:
            raise ValueError(f"MondrianCalibration: {s.shape} scores but {g.shape} group labels")
        if not np.all(np.isfinite(s)) or np.any(s < 0):
            raise ValueError("MondrianCalibration: scores must be finite and >= 0")
        names = tuple(sorted(set(g.tolist()))) if groups is None else tuple(groups)
        by = {name: np.sort(s[g == name]) for name in names}
        return cls(names, by, np.sort(s), int(min_group_size), float(ref_alpha))

    def group_scores(self, group: str) -> NDArray[np.float64]:
        """The group's sorted scores, or the pooled ones when the group is unknown or too small."""
        s = self.scores.get(str(group))
        return self.pooled if s is None or len(s) < self.min_group_size else s

    def quantile(self, alpha: float, group: str) -> float:
        return float(conformal_quantile(self.group_scores(group), alpha))

    def quantiles(self, alpha: float, groups: Sequence[str] | NDArray[np.str_]) -> NDArray[np.float64]:
        q = {name: self.quantile(alpha, name) for name in set(np.asarray(groups).astype(str).tolist())}
        return np.array([q[str(name)] for name in groups], dtype=np.float64)

    def scale(self, group: str) -> float:
        """c_g = q_g(ref_alpha) / q_pool(ref_alpha): the sigma multiplier that equalises the groups."""
        return self.quantile(self.ref_alpha, group) / float(conformal_quantile(self.pooled, self.ref_alpha))

    def scaled_pooled_scores(self) -> NDArray[np.float64]:
        """Every calibration score divided by its group's scale, sorted: what the loop's controller holds."""
        parts = []
        for name in self.groups:
            s = self.scores[name]
            if len(s):
                parts.append(s / self.scale(name))
        return np.sort(np.concatenate(parts)) if parts else self.pooled.copy()

    def to_dict(self) -> dict[str, Any]:
        return {
            "groups": list(self.groups),
            "scores": {k: v.tolist() for k, v in self.scores.items()},
            "min_group_size": self.min_group_size,
            "ref_alpha": self.ref_alpha,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> MondrianCalibration:
        by = {k: np.sort(np.asarray(v, dtype=np.float64)) for k, v in d["scores"].items()}
        pooled = np.sort(np.concatenate(list(by.values()))) if by else np.zeros(0)
        return cls(tuple(d["groups"]), by, pooled, int(d["min_group_size"]), float(d["ref_alpha"]))


def group_coverage(
    mu: NDArray[np.float64],
    sigma: NDArray[np.float64],
    d: NDArray[np.float64],
    groups: Sequence[str] | NDArray[np.str_],
    calibration: MondrianCalibration,
    levels: Sequence[float] = (0.8, 0.9, 0.95),
    pooled_scores: NDArray[np.float64] | None = None,
) -> dict[str, dict[str, Any]]:
    """Coverage per group of the Mondrian intervals (and, with ``pooled_scores``, of one pooled calibration).

    Returns {group: {"n": n, "mondrian": {level: coverage}, "pooled": {level: coverage}, "mean_width_m": ...}}.
    """
    g = np.asarray(groups).astype(str)
    err = np.abs(np.asarray(mu) - np.asarray(d))
    out: dict[str, dict[str, Any]] = {}
    for name in sorted(set(g.tolist()) | set(calibration.groups)):
        sel = g == name
        n = int(sel.sum())
        row: dict[str, Any] = {"n": n, "n_calibration": int(len(calibration.scores.get(name, ())))}
        row["mondrian"] = {}
        row["mean_width_m"] = {}
        for lvl in levels:
            q = calibration.quantile(1.0 - lvl, name)
            row["mondrian"][f"{lvl:.2f}"] = float(np.mean(err[sel] <= q * sigma[sel])) if n else float("nan")
            row["mean_width_m"][f"{lvl:.2f}"] = float(np.mean(2 * q * sigma[sel])) if n else float("nan")
        if pooled_scores is not None:
            row["pooled"] = {}
            for lvl in levels:
                q = float(conformal_quantile(np.sort(pooled_scores), 1.0 - lvl))
                row["pooled"][f"{lvl:.2f}"] = (
                    float(np.mean(err[sel] <= q * sigma[sel])) if n else float("nan")
                )
        out[name] = row
    return out


class MondrianEstimator:
    """A HeadwayEstimator whose sigma carries its condition group's scale (see the module docstring).

    ``estimate`` returns (mu, var * c_g^2) with g = the classifier's group of each pair; ``calibration_scores`` are
    the pooled rescaled scores. Everything else (``range_m``, ``camera``, ...) is the wrapped estimator's.
    """

    def __init__(self, base: Any, classifier: ConditionClassifier, calibration: MondrianCalibration) -> None:
        self.base = base
        self.classifier = classifier
        self.calibration = calibration
        self._scales = {g: calibration.scale(g) for g in classifier.classes}
        self.calibration_scores = calibration.scaled_pooled_scores()
        self.range_m = float(base.range_m)

    def __getattr__(self, name: str) -> Any:  # only called for attributes not found on the wrapper
        if name == "base":
            raise AttributeError(name)
        return getattr(self.base, name)

    def groups(self, left: NDArray[np.uint8], right: NDArray[np.uint8] | None = None) -> NDArray[np.str_]:
        return self.classifier.predict_images(left, right)

    def estimate(
        self, left: NDArray[np.uint8], right: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        mu, var = self.base.estimate(left, right)
        c = np.array([self._scales[g] for g in self.groups(left, right)], dtype=np.float64)
        return mu, np.asarray(var) * c**2


def fit_condition_calibration(
    estimator: Any,
    train_left: NDArray[np.uint8],
    train_labels: Sequence[str] | NDArray[np.str_],
    cal_left: NDArray[np.uint8],
    cal_right: NDArray[np.uint8],
    cal_headway_m: NDArray[np.float64],
    min_group_size: int = 100,
    batch_size: int = 256,
) -> tuple[ConditionClassifier, MondrianCalibration, dict[str, Any]]:
    """Train the condition classifier on the training images (labels: the generator's weather kinds), then
    group the calibration split by the classifier's prediction and keep each group's scores.

    ``estimator`` is the trained (un-wrapped) ensemble; its scores |mu - d| / sigma on the calibration split are
    grouped. Returns (classifier, calibration, info) with the classifier's training accuracy per class.
    """
    labels = np.asarray(train_labels).astype(str)
    feats = np.concatenate(
        [image_features(train_left[i : i + 2048]) for i in range(0, len(train_left), 2048)], axis=0
    )
    clf = ConditionClassifier.fit(feats, labels)
    pred = clf.predict(feats)
    acc = {c: float(np.mean(pred[labels == c] == c)) for c in clf.classes if np.any(labels == c)}
    d = np.minimum(np.asarray(cal_headway_m, dtype=np.float64), float(estimator.range_m))
    mu_parts, var_parts = [], []
    for i in range(0, len(d), batch_size):
        mu_b, var_b = estimator.estimate(cal_left[i : i + batch_size], cal_right[i : i + batch_size])
        mu_parts.append(np.asarray(mu_b))
        var_parts.append(np.asarray(var_b))
    mu, sigma = np.concatenate(mu_parts), np.sqrt(np.concatenate(var_parts))
    groups = np.concatenate(
        [clf.predict_images(cal_left[i : i + 2048]) for i in range(0, len(cal_left), 2048)]
    )
    scores = np.abs(mu - d) / sigma
    cal = MondrianCalibration.from_scores(scores, groups, groups=clf.classes, min_group_size=min_group_size)
    info = {
        "classifier_train_accuracy": acc,
        "calibration_group_sizes": {g: int(np.sum(groups == g)) for g in clf.classes},
        "group_scales": {g: cal.scale(g) for g in clf.classes},
    }
    return clf, cal, info


def save_mondrian(
    weights_dir: str | Path,
    classifier: ConditionClassifier,
    calibration: MondrianCalibration,
    info: Any = None,
) -> Path:
    """Write mondrian.json into a weights folder and list it (sha256) in its model_card.json if there is one."""
    import hashlib

    d = Path(weights_dir)
    path = d / MONDRIAN_FILE
    doc = {"classifier": classifier.to_dict(), "calibration": calibration.to_dict(), "info": info or {}}
    path.write_text(json.dumps(doc) + "\n", encoding="utf-8")
    card = d / "model_card.json"
    if card.is_file():
        meta = json.loads(card.read_text(encoding="utf-8"))
        meta.setdefault("files", {})[MONDRIAN_FILE] = hashlib.sha256(path.read_bytes()).hexdigest()
        meta["mondrian"] = doc["info"]
        card.write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")
    return path


def load_mondrian(weights_dir: str | Path) -> tuple[ConditionClassifier, MondrianCalibration] | None:
    """(classifier, calibration) from ``weights_dir/mondrian.json``; None when the folder has none."""
    path = Path(weights_dir) / MONDRIAN_FILE
    if not path.is_file():
        return None
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        clf = ConditionClassifier.from_dict(doc["classifier"], where=str(path))
        cal = MondrianCalibration.from_dict(doc["calibration"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: not a valid Mondrian calibration ({exc})") from exc
    return clf, cal


def wrap_if_mondrian(estimator: Any, weights_dir: str | Path | None) -> Any:
    """``estimator`` wrapped in a MondrianEstimator when ``weights_dir`` holds mondrian.json, else unchanged."""
    found = None if weights_dir is None else load_mondrian(weights_dir)
    return estimator if found is None else MondrianEstimator(estimator, *found)
