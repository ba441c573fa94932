"""The ensemble's architecture description and its mixture (eq. 7): numpy and the standard library only.

`EnsembleSpec` is what a served ensemble needs of its torch model besides the weights (input size, range,
camera), and `mixture` what it computes after the served pass, so a start that finds its ONNX export cached
(`perception.ensemble.manifest`) never imports torch. `perception.ensemble.models` re-exports every name here.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["BACKBONES", "STEREO_MODES", "EnsembleSpec", "PathSpec", "mixture"]

BACKBONES = ("mobilenet_v2", "mobilenet_v3", "efficientnet")
STEREO_MODES = ("stacked", "siamese")


@dataclass(frozen=True)
class PathSpec:
    """Architecture of one ensemble path."""

    backbone: str
    """One of ``BACKBONES``."""
    width_mult: float = 0.5
    """torchvision width multiplier of the backbone (channels scale with it)."""
    depth_mult: float = 1.0
    """Depth multiplier: repeats per stage scale by it (EfficientNet's own rule; MobileNetV2: ceil(n * d));
    ignored by MobileNetV3-small."""
    stereo: str = "stacked"
    """How the pair is fed: ``stacked`` (6 channels, one pass) or ``siamese`` (shared backbone, two passes)."""
    embed_dim: int = 256
    """Size of the per-pass embedding z that the head reads (siamese: the head reads 2 * embed_dim)."""
    hidden: tuple[int, ...] = (512, 128)
    """Hidden layer widths of the MLP head (section 5.1: 512 and 128)."""

    def __post_init__(self) -> None:
        if self.backbone not in BACKBONES:
            raise ValueError(f"PathSpec.backbone must be one of {BACKBONES} (got {self.backbone!r})")
        if self.stereo not in STEREO_MODES:
            raise ValueError(f"PathSpec.stereo must be one of {STEREO_MODES} (got {self.stereo!r})")
        if not self.width_mult > 0 or not self.depth_mult > 0:
            raise ValueError(
                f"PathSpec.width_mult and depth_mult must be > 0 (got {self.width_mult}, {self.depth_mult})"
            )
        if self.embed_dim < 1 or any(h < 1 for h in self.hidden):
            raise ValueError(
                f"PathSpec.embed_dim and hidden must be >= 1 (got {self.embed_dim}, {self.hidden})"
            )

    @property
    def name(self) -> str:
        return self.backbone

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["hidden"] = list(self.hidden)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> PathSpec:
        d = dict(d)
        if "hidden" in d:
            d["hidden"] = tuple(int(h) for h in d["hidden"])
        return cls(**d)


@dataclass(frozen=True)
class EnsembleSpec:
    """Everything needed to rebuild a DeepEnsemble before loading its state dicts."""

    paths: tuple[PathSpec, ...]
    range_m: float = 70.0
    """Headway reported for "no lead within range" (free road); labels are divided by it inside the nets."""
    image_hw: tuple[int, int] = (64, 128)
    """Input image (height, width) in pixels; must match the renderer's CameraSpec."""
    pixel_mean: float = 0.45
    pixel_std: float = 0.25
    camera: dict[str, Any] = field(default_factory=dict)
    """The CameraSpec (as a dict) the ensemble was trained on: the loop must render at that spec."""

    def __post_init__(self) -> None:
        if len(self.paths) < 1:
            raise ValueError("EnsembleSpec.paths must hold at least one PathSpec")
        if not self.range_m > 0:
            raise ValueError(f"EnsembleSpec.range_m must be > 0 (got {self.range_m})")

    def to_dict(self) -> dict[str, Any]:
        return {
            "paths": [p.to_dict() for p in self.paths],
            "range_m": self.range_m,
            "image_hw": list(self.image_hw),
            "pixel_mean": self.pixel_mean,
            "pixel_std": self.pixel_std,
            "camera": dict(self.camera),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> EnsembleSpec:
        return cls(
            paths=tuple(PathSpec.from_dict(p) for p in d["paths"]),
            range_m=float(d["range_m"]),
            image_hw=(int(d["image_hw"][0]), int(d["image_hw"][1])),
            pixel_mean=float(d["pixel_mean"]),
            pixel_std=float(d["pixel_std"]),
            camera=dict(d.get("camera", {})),
        )


def mixture(
    mu: NDArray[np.float64], var: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Eq. 7: mean and variance of the equal-weight Gaussian mixture over the last axis (paths)."""
    mu = np.asarray(mu, dtype=np.float64)
    var = np.asarray(var, dtype=np.float64)
    m = mu.mean(axis=-1)
    v = (var + mu**2).mean(axis=-1) - m**2
    return m, v
