"""Save and load a DeepEnsemble: state dicts (torch.save, loaded with weights_only=True), calibration scores
(.npy, no pickle) and model_card.json, which holds the architecture and the sha256 of every file.

torch is imported inside `save_ensemble` / `load_ensemble` only: the card and checksum functions serve a start
whose ONNX export is cached (`perception.ensemble.manifest`), which never imports torch."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from perception.jsonio import write_json

if TYPE_CHECKING:
    import torch

    from perception.ensemble.models import DeepEnsemble

CARD_JSON = "model_card.json"
SCORES_FILE = "calibration_scores.npy"
DENSE_HEADS_FILE = "dense_heads.pt"
FORMAT_VERSION = 1
SHIPPED_DIR = Path(__file__).resolve().parent.parent / "weights"


class WeightsError(RuntimeError):
    """The weights directory is missing, incomplete, or a file does not match its recorded checksum."""


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def path_file(index: int, name: str) -> str:
    return f"path{index}_{name}.pt"


def save_ensemble(
    ensemble: DeepEnsemble,
    out_dir: str | Path,
    sparse_heads: bool = True,
    card: dict[str, Any] | None = None,
    dense_heads: list[dict[str, torch.Tensor]] | None = None,
) -> dict[str, Any]:
    """Write the ensemble into ``out_dir`` and return the model-card dict written to model_card.json.

    ``sparse_heads`` stores the head matrices in CSR form (use it for pruned heads). ``card`` adds fields
    (data spec, training profile, metrics) to the card; ``spec`` and ``files`` are filled in here.
    ``dense_heads`` (one head state dict per path, before pruning) go to dense_heads.pt: pruning only touches
    the heads, so they and the saved backbones rebuild the dense ensemble (``load_ensemble(variant="dense")``).
    """
    import torch

    from perception.ensemble.prune import sparsify_state_dict

    if ensemble.folded:
        raise ValueError("save_ensemble: this ensemble has folded BatchNorm layers; save the unfolded one")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files: dict[str, str] = {}
    for i, (path, pspec) in enumerate(zip(ensemble.path_modules, ensemble.spec.paths)):
        state = {k: v.detach().clone().contiguous() for k, v in path.state_dict().items()}
        if sparse_heads:
            state = sparsify_state_dict(state, prefix="head.")
        fname = path_file(i, pspec.name)
        torch.save(state, out / fname)
        files[fname] = sha256_file(out / fname)
    np.save(out / SCORES_FILE, np.asarray(ensemble.calibration_scores, dtype=np.float64), allow_pickle=False)
    files[SCORES_FILE] = sha256_file(out / SCORES_FILE)
    if dense_heads is not None:
        if len(dense_heads) != len(ensemble.spec.paths):
            raise ValueError(f"dense_heads: one state dict per path needed ({len(ensemble.spec.paths)})")
        flat = {
            f"path{i}.{k}": v.detach().clone().contiguous()
            for i, h in enumerate(dense_heads)
            for k, v in h.items()
        }
        torch.save(flat, out / DENSE_HEADS_FILE)
        files[DENSE_HEADS_FILE] = sha256_file(out / DENSE_HEADS_FILE)
    doc: dict[str, Any] = dict(card or {})
    doc.update({"format": FORMAT_VERSION, "spec": ensemble.spec.to_dict(), "files": files})
    write_json(out / CARD_JSON, doc)
    return doc


def read_card(path: str | Path | None = None) -> dict[str, Any]:
    """model_card.json of a weights directory (None = the shipped weights)."""
    d = SHIPPED_DIR if path is None else Path(path)
    card = d / CARD_JSON
    if not card.is_file():
        raise WeightsError(
            f"{card}: no model card; train an ensemble with `cosim train --profile full --out {d}` first"
        )
    try:
        doc = json.loads(card.read_text())
    except json.JSONDecodeError as exc:
        raise WeightsError(f"{card}: not valid JSON ({exc})") from exc
    for key in ("format", "spec", "files"):
        if key not in doc:
            raise WeightsError(f"{card}: missing key {key!r}")
    if doc["format"] != FORMAT_VERSION:
        raise WeightsError(f"{card}: format {doc['format']!r} is not the supported {FORMAT_VERSION}")
    return doc


def verify_checksums(path: str | Path | None = None) -> dict[str, Any]:
    """Check every file listed in the card against its sha256; return the card."""
    d = SHIPPED_DIR if path is None else Path(path)
    doc = read_card(d)
    for fname, digest in doc["files"].items():
        f = d / fname
        if not f.is_file():
            raise WeightsError(f"{f}: listed in {CARD_JSON} but missing")
        got = sha256_file(f)
        if got != digest:
            raise WeightsError(
                f"{f}: sha256 {got[:12]}... does not match {CARD_JSON} ({digest[:12]}...): corrupt"
            )
    return doc


def load_ensemble(
    path: str | Path | None = None, fold_bn: bool = True, variant: str = "pruned"
) -> DeepEnsemble:
    """Load a saved ensemble (None = the shipped weights in perception/weights), verifying checksums.

    ``fold_bn`` folds BatchNorm into the convolutions (faster inference, same outputs up to rounding);
    pass False to fine-tune the loaded ensemble. ``variant="dense"`` swaps in the heads from before pruning
    (dense_heads.pt); its calibration scores are then those of the pruned ensemble: recalibrate it.
    """
    import torch

    from perception.ensemble.models import DeepEnsemble, EnsembleSpec
    from perception.ensemble.prune import densify_state_dict

    if variant not in ("pruned", "dense"):
        raise ValueError(f"load_ensemble: variant must be 'pruned' or 'dense' (got {variant!r})")
    d = SHIPPED_DIR if path is None else Path(path)
    doc = verify_checksums(d)
    spec = EnsembleSpec.from_dict(doc["spec"])
    scores = np.load(d / SCORES_FILE, allow_pickle=False)
    ens = DeepEnsemble(spec, calibration_scores=scores)
    for i, (path_mod, pspec) in enumerate(zip(ens.path_modules, spec.paths)):
        fname = path_file(i, pspec.name)
        if fname not in doc["files"]:
            raise WeightsError(f"{d / CARD_JSON}: no file entry {fname!r} for path {i} ({pspec.name})")
        state = torch.load(d / fname, map_location="cpu", weights_only=True)
        path_mod.load_state_dict(densify_state_dict(state))
    if variant == "dense":
        if DENSE_HEADS_FILE not in doc["files"]:
            raise WeightsError(
                f"{d / CARD_JSON}: no {DENSE_HEADS_FILE}: these weights hold only the pruned heads"
            )
        flat = torch.load(d / DENSE_HEADS_FILE, map_location="cpu", weights_only=True)
        for i, path_mod in enumerate(ens.path_modules):
            prefix = f"path{i}."
            path_mod.head.load_state_dict(
                {k[len(prefix) :]: v for k, v in flat.items() if k.startswith(prefix)}
            )
    ens.eval()
    return ens.fold_batchnorm() if fold_bn else ens
