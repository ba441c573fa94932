"""Shipped ensemble models by name (``perception.model`` in a scenario), and the facts about a model that
validation needs before anything is loaded: the camera it was trained for and its calibration-set size.

Everything here reads model_card.json and the .npy header only: no torch, so scenario validation and
``cosim --help`` stay fast. ``load_ensemble(model_dir(name))`` loads the weights.

    >>> MODELS.names()[0], model_dir("paper").name, MODELS.default
    ('paper', 'weights', 'all_conditions')
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from perception.registry import Registry

__all__ = ["MODELS", "CARD_JSON", "SCORES_FILE", "model_dir", "model_card", "trained_camera", "n_calibration"]

CARD_JSON = "model_card.json"
SCORES_FILE = "calibration_scores.npy"
WEIGHTS_ROOT = Path(__file__).resolve().parent

MODELS: Registry[Path] = Registry("ensemble model")
"""name -> folder holding model_card.json, the path state dicts and calibration_scores.npy."""
MODELS.register(
    "paper",
    WEIGHTS_ROOT / "weights",
    summary="the paper's clear-weather ensemble (MobileNetV2, MobileNetV3, EfficientNet paths), trained on the "
    "paper's clear highway and ring only: for reproducing the paper, and as the out-of-distribution case",
)
MODELS.register(
    "all_conditions",
    WEIGHTS_ROOT / "weights" / "all_conditions",
    summary="the default: domain-randomised ensemble (clear / rain / night / rain at night, curves, grids, varied "
    "leads) with a Mondrian (condition-group) calibration; see its model card",
    default=True,
)


def model_dir(model: str | Path | None) -> Path:
    """A registered name (None: the default) or an ensemble folder -> the folder."""
    if model is None:
        return MODELS.get(MODELS.default)
    if isinstance(model, str) and model in MODELS:
        return MODELS.get(model)
    p = Path(model)
    if isinstance(model, Path) or "/" in str(model) or p.is_dir():
        return p
    return MODELS.get(str(model))  # raises UnknownNameError listing the names


def model_card(model: str | Path | None) -> dict[str, Any]:
    """The parsed model_card.json (OSError / ValueError when missing or unreadable)."""
    doc = json.loads((model_dir(model) / CARD_JSON).read_text(encoding="utf-8"))
    if not isinstance(doc, dict):
        raise ValueError(f"{model_dir(model) / CARD_JSON}: not a JSON object")
    return doc


def trained_camera(model: str | Path | None) -> dict[str, Any]:
    """The camera fields the model was trained on ({} when its card records none)."""
    card = model_card(model)
    cam = card.get("camera") or card.get("spec", {}).get("camera") or {}
    return dict(cam)


def n_calibration(model: str | Path | None) -> int:
    """Number of calibration scores, from the .npy header (the array itself is not read)."""
    import numpy as np

    arr = np.load(model_dir(model) / SCORES_FILE, mmap_mode="r", allow_pickle=False)
    return int(arr.size)
