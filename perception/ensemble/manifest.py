"""The export manifest: what a start needs to serve a saved ensemble from its cached ONNX export, without torch.

Importing torch and torchvision, loading the state dicts and hashing them (`serving.weights_digest`) costs 5-15 s
of a start whose export is already cached; the served model itself needs only the export, the `EnsembleSpec` and
the calibration scores. When `serving.serve_saved` has loaded a weights folder and exported it (or found its
export), it writes a manifest beside the exports (``manifest_<model_card.json digest>_<code digest>.json`` in the
export cache: a copy of the folder or another clone of the same code finds it too; checkouts of other code keep
their own instead of overwriting each other's) holding:

- the sha256 of model_card.json and of every file the card lists (the state dicts, calibration_scores.npy, ...),
  exactly the bytes that load read: any changed file is a miss;
- the versions of the packages that shape the export (`VERSIONED_PACKAGES`, read with importlib.metadata, so
  nothing is imported) and the ONNX opset: an upgrade is a miss;
- the sha256 of this package's modules that turn those files into the export (`EXPORT_SOURCES`: the load, the
  architectures, densify / fold, the exported graph): another version of the project's code is a miss, as a torch
  start would build (and, where its state dict differs, export) the network anew;
- the spec (what `ServedEnsemble` reads of the torch model: input size, normalisation, range, camera, paths) and
  the export file of each precision.

A later start that finds the manifest, every digest equal and each export matching its own sha256 sidecar serves
from it (`find_exports`); the calibration scores are read from calibration_scores.npy, whose digest was just
checked. A missing, unreadable, corrupt or mismatching manifest is a miss (the start loads torch, as it did
before, and writes a new one): it is never trusted and never an error. Only fp32 exports are recorded (an int8
export depends on calibration frames that a weights folder does not hold).
"""

from __future__ import annotations

import hashlib
import json
import os
import secrets
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from perception.ensemble.io import CARD_JSON, SCORES_FILE, sha256_file
from perception.ensemble.spec import EnsembleSpec

MANIFEST_FORMAT = 2
"""Version of the manifest's layout (part of its check: another version is a miss)."""
VERSIONED_PACKAGES = ("torch", "torchvision", "onnx")
"""Packages whose versions shape an export: torch and onnx enter `serving.cache_key`, torchvision builds the
backbones that are exported."""
EXPORT_SOURCES = ("io.py", "models.py", "prune.py", "serving.py", "spec.py")
"""Modules of perception.ensemble that load a weights folder and export it (`source_digest`)."""
RECORDED_PRECISIONS = ("fp32",)
"""Export precisions a manifest records (int8 exports depend on calibration frames, not on the folder)."""


@dataclass(frozen=True)
class WeightsSnapshot:
    """The digests of what loading a weights folder reads: model_card.json and every file its card lists (the
    folder's place is not part of it: identical bytes load the identical ensemble)."""

    card_sha256: str
    """sha256 of model_card.json's bytes."""
    files: dict[str, str]
    """sha256 of each file model_card.json lists, by file name, as computed from the files (not the card's own
    entries: a file that no longer matches its card entry is a different snapshot, and the load path reports it)."""


def snapshot(model_dir: str | Path) -> WeightsSnapshot:
    """The folder's `WeightsSnapshot` (OSError / ValueError / KeyError / TypeError when the card or a listed file
    cannot be read)."""
    d = Path(model_dir)
    raw = (d / CARD_JSON).read_bytes()
    card = json.loads(raw)
    files = {str(name): sha256_file(d / str(name)) for name in card["files"]}
    return WeightsSnapshot(hashlib.sha256(raw).hexdigest(), files)


def package_versions() -> dict[str, str]:
    """Installed versions of `VERSIONED_PACKAGES` (importlib.metadata: nothing is imported); "" when missing."""
    out = {}
    for name in VERSIONED_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = ""
    return out


def source_digest() -> str:
    """sha256 over `EXPORT_SOURCES`' bytes (by content, not by place: a copy of the project is the same code;
    OSError when one cannot be read)."""
    h = hashlib.sha256()
    here = Path(__file__).resolve().parent
    for name in EXPORT_SOURCES:
        h.update(name.encode() + b"\0" + (here / name).read_bytes() + b"\0")
    return h.hexdigest()


@dataclass(frozen=True)
class ExportManifest:
    """A manifest's content (see the module docstring)."""

    weights: WeightsSnapshot
    """The files the exports were made from."""
    made_from: str
    """The folder they were read from (for a reader of the cache; not checked)."""
    versions: dict[str, str]
    """`package_versions` when the exports were made or found."""
    opset: int
    """The exports' ONNX opset (`serving.OPSET`)."""
    spec: dict[str, Any]
    """`EnsembleSpec.to_dict` of the loaded ensemble."""
    exports: dict[str, str]
    """Export file name in the cache folder, by precision (`RECORDED_PRECISIONS`)."""
    sources: str
    """`source_digest` of the code that loaded and exported them."""

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": MANIFEST_FORMAT,
            "made_from": self.made_from,
            "card_sha256": self.weights.card_sha256,
            "files": dict(self.weights.files),
            "versions": dict(self.versions),
            "opset": self.opset,
            "spec": self.spec,
            "exports": dict(self.exports),
            "sources": self.sources,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ExportManifest:
        """ValueError / KeyError / TypeError for anything not written by `to_dict`."""
        if d["format"] != MANIFEST_FORMAT:
            raise ValueError(f"manifest format {d['format']!r} is not {MANIFEST_FORMAT}")
        weights = WeightsSnapshot(str(d["card_sha256"]), {str(k): str(v) for k, v in d["files"].items()})
        exports = {str(k): str(v) for k, v in d["exports"].items()}
        if any(Path(v).name != v for v in exports.values()):
            raise ValueError("manifest export entries must be file names in the cache folder")
        versions = {str(k): str(v) for k, v in d["versions"].items()}
        return cls(
            weights,
            str(d["made_from"]),
            versions,
            int(d["opset"]),
            dict(d["spec"]),
            exports,
            str(d["sources"]),
        )


def manifest_path(root: Path, card_sha256: str, sources_sha256: str) -> Path:
    """Where the manifest of the weights whose model_card.json has this sha256, exported by the code of this
    `source_digest`, lives in the export cache `root`."""
    return Path(root) / f"manifest_{card_sha256[:24]}_{sources_sha256[:12]}.json"


def card_digest(model_dir: str | Path) -> str:
    """sha256 of the folder's model_card.json (OSError when it cannot be read)."""
    return sha256_file(Path(model_dir) / CARD_JSON)


def export_is_valid(path: Path) -> bool:
    """Whether an export exists and matches the sha256 in its sidecar (``.sha256``, written after the export)."""
    sidecar = path.with_suffix(".sha256")
    try:
        return path.is_file() and sidecar.is_file() and sidecar.read_text().strip() == sha256_file(path)
    except OSError:
        return False


def write_manifest(root: Path, manifest: ExportManifest) -> Path | None:
    """Write the manifest atomically (a temporary file in `root`, then os.replace: concurrent starts, e.g. a
    study's workers, never read a half-written one); None, silently, when it cannot be written (a read-only
    cache: every start then takes the torch path, as before)."""
    target = manifest_path(root, manifest.weights.card_sha256, manifest.sources)
    # a unique name opened with "x", not mkstemp: the file gets the umask's permissions, as the exports and their
    # sidecars do (mkstemp's 0600 would make a cache warmed by one user a miss for every other)
    tmp = target.with_name(f"{target.stem}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
    try:
        try:
            with open(tmp, "x", encoding="utf-8") as fh:
                json.dump(manifest.to_dict(), fh, sort_keys=True)
                fh.write("\n")
            os.replace(tmp, target)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
    except OSError:
        return None
    return target


@dataclass(frozen=True)
class CachedModel:
    """A manifest hit: what `ServedEnsemble` needs, read without torch."""

    spec: EnsembleSpec
    calibration_scores: NDArray[np.float64]
    """Sorted, as `DeepEnsemble` holds them."""
    exports: dict[str, Path]
    """The valid export of each requested precision."""


def find_exports(root: Path, model_dir: str | Path, precisions: set[str], opset: int) -> CachedModel | None:
    """The cached exports of these precisions for the weights folder, or None (a miss) unless the manifest in
    `root` exists, reads, and matches the folder's files, the installed package versions, `opset` and the code
    (`source_digest`), and each export matches its sidecar. Never raises: any doubt is a miss."""
    try:
        if not precisions or not precisions <= set(RECORDED_PRECISIONS):
            return None
        d = Path(model_dir)
        sources = source_digest()
        path = manifest_path(root, card_digest(d), sources)
        if not path.is_file():
            return None
        m = ExportManifest.from_dict(json.loads(path.read_text(encoding="utf-8")))
        if m.opset != opset or m.versions != package_versions() or m.sources != sources:
            return None
        if not precisions <= set(m.exports):
            return None
        exports = {p: Path(root) / m.exports[p] for p in sorted(precisions)}
        if not all(export_is_valid(e) for e in exports.values()):
            return None
        if snapshot(d) != m.weights:
            return None
        spec = EnsembleSpec.from_dict(m.spec)
        # the same read and sort as load_ensemble + DeepEnsemble (bit for bit the scores the torch start holds)
        scores = np.sort(np.asarray(np.load(d / SCORES_FILE, allow_pickle=False), dtype=np.float64))
        return CachedModel(spec, scores, exports)
    except Exception:  # noqa: BLE001 - a manifest is a shortcut: whatever is wrong with it, take the torch path
        return None
