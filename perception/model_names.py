"""Named ensembles a scenario may choose by name (``perception.model = "paper"``), without importing torch.

A minimal registry until the scenario schema's model registry lands: each name maps to a weights directory."""

from __future__ import annotations

from pathlib import Path

WEIGHTS_ROOT = Path(__file__).resolve().parent / "weights"

NAMED_MODELS: dict[str, Path] = {
    "paper": WEIGHTS_ROOT,
}
"""``paper``: the paper's clear-only ensemble (the shipped weights)."""


def model_dir(name: str) -> Path:
    """Weights directory of a named model; an unknown name lists the valid ones."""
    try:
        return NAMED_MODELS[name]
    except KeyError:
        raise ValueError(f"unknown model {name!r} (valid: {', '.join(NAMED_MODELS)})") from None
