"""Deep-ensemble headway perception (paper section 3.2 and 5.1): three torchvision paths, pruning, calibration.

The names below are loaded on first use (PEP 562): importing a torch-free submodule (`perception.ensemble.spec`,
`io`'s card checks, `serving`'s runtime, `manifest`) must not import torch and torchvision through this package,
or a start whose ONNX export is cached would pay their 5-10 s import anyway.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from perception.ensemble.io import WeightsError, load_ensemble, read_card, save_ensemble, verify_checksums
    from perception.ensemble.models import (
        BACKBONES,
        STEREO_MODES,
        DeepEnsemble,
        EnsembleSpec,
        HeadwayPath,
        MLPHead,
        PathSpec,
        gaussian_nll,
        mixture,
    )
    from perception.ensemble.prune import PruneRecord, PruneReport, prune_heads, prune_step
    from perception.ensemble.train import (
        PROFILES,
        FitResult,
        StereoSplit,
        TrainProfile,
        evaluate_split,
        fit_ensemble,
        get_profile,
        train_path,
    )

    train_ensemble = fit_ensemble

_WHERE = {
    "perception.ensemble.io": (
        "WeightsError",
        "load_ensemble",
        "read_card",
        "save_ensemble",
        "verify_checksums",
    ),
    "perception.ensemble.spec": ("BACKBONES", "STEREO_MODES", "EnsembleSpec", "PathSpec", "mixture"),
    "perception.ensemble.models": ("DeepEnsemble", "HeadwayPath", "MLPHead", "gaussian_nll"),
    "perception.ensemble.prune": ("PruneRecord", "PruneReport", "prune_heads", "prune_step"),
    "perception.ensemble.train": (
        "PROFILES",
        "FitResult",
        "StereoSplit",
        "TrainProfile",
        "evaluate_split",
        "fit_ensemble",
        "get_profile",
        "train_path",
    ),
}
_MODULE_OF = {name: mod for mod, names in _WHERE.items() for name in names}
_ALIASES = {"train_ensemble": "fit_ensemble"}  # the name docs/ARCHITECTURE.md and the brief use


_SUBMODULES = ("io", "manifest", "models", "prune", "relative_speed_calibration", "serving", "spec", "train")
"""Submodules reachable as attributes after ``import perception.ensemble`` alone, as before the lazy loading."""


def __getattr__(name: str) -> Any:
    if name in _SUBMODULES:
        return importlib.import_module(f"perception.ensemble.{name}")
    target = _ALIASES.get(name, name)
    mod = _MODULE_OF.get(target)
    if mod is None:
        raise AttributeError(f"module 'perception.ensemble' has no attribute {name!r}")
    value = getattr(importlib.import_module(mod), target)
    globals()[name] = value  # later lookups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


__all__ = [
    "BACKBONES",
    "PROFILES",
    "STEREO_MODES",
    "DeepEnsemble",
    "EnsembleSpec",
    "FitResult",
    "HeadwayPath",
    "MLPHead",
    "PathSpec",
    "PruneRecord",
    "PruneReport",
    "StereoSplit",
    "TrainProfile",
    "WeightsError",
    "evaluate_split",
    "fit_ensemble",
    "gaussian_nll",
    "get_profile",
    "load_ensemble",
    "mixture",
    "prune_heads",
    "prune_step",
    "read_card",
    "save_ensemble",
    "train_ensemble",
    "train_path",
    "verify_checksums",
]
