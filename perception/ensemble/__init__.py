"""Deep-ensemble headway perception (paper section 3.2 and 5.1): three torchvision paths, pruning, calibration."""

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

train_ensemble = fit_ensemble  # the name docs/ARCHITECTURE.md and the brief use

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
