"""The ensemble before pruning, from a training run's dense checkpoints (to compare with the shipped one)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

__all__ = ["find_dense_dir", "load_dense"]


def _ckpt_dir(d: Path) -> Path:
    for cand in (d, d / "checkpoints", d / "work"):
        if any(cand.glob("ckpt_path*_*.pt")):
            return cand
    return d


def find_dense_dir(model_dir: Path | None) -> Path | None:
    """Where training left the dense checkpoints of ``model_dir``: fit_ensemble's default (model_dir/../checkpoints)
    or model_dir/work; None when neither holds any."""
    if model_dir is None:
        return None
    for cand in (model_dir / "work", model_dir.parent / "checkpoints"):
        if any(cand.glob("ckpt_path*_*.pt")):
            return cand
    return None


def load_dense(dense_dir: Path, template: Any) -> tuple[Any, list[int]]:
    """The pre-pruning ensemble from a training run's per-epoch checkpoints (``ckpt_path{i}_{name}.pt``).

    Training ships only the pruned heads; its last epoch checkpoints hold the dense paths (before pruning).
    ``dense_dir`` is the checkpoint folder or a folder holding it as checkpoints/ or work/. Returns the ensemble
    and the epoch each path's checkpoint was written after (to check it is the last one).
    """
    import torch

    from perception.ensemble import DeepEnsemble

    work = _ckpt_dir(dense_dir)
    dense = DeepEnsemble(template.spec)
    epochs = []
    for i, (path, pspec) in enumerate(zip(dense.path_modules, template.spec.paths)):
        ckpt = work / f"ckpt_path{i}_{pspec.name}.pt"
        if not ckpt.is_file():
            raise FileNotFoundError(f"{ckpt}: no dense checkpoint of path {i} ({pspec.name}) for --dense")
        state = torch.load(ckpt, map_location="cpu", weights_only=True)
        epochs.append(int(state.get("epoch", -1)))
        try:
            path.load_state_dict(state["model"])
        except RuntimeError as exc:
            raise ValueError(
                f"{ckpt}: does not match the architecture of the evaluated model: {exc}"
            ) from exc
    dense.eval()
    if getattr(template, "folded", False):
        dense.fold_batchnorm()  # evaluate both variants the same way the loop runs them
    return dense, epochs
