"""A served ensemble whose exports are cached starts without torch (perception.ensemble.manifest): in fresh
processes with a temporary export cache, the first start exports (torch loaded), the second imports neither
torch nor torchvision and gives the same estimates bit for bit; a changed weights file, a corrupt manifest,
other package versions or a corrupt export are misses, and a miss takes the torch path, which writes the
manifest again."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from perception.ensemble import manifest
from perception.ensemble.io import CARD_JSON, SCORES_FILE, sha256_file
from perception.ensemble.serving import OPSET
from perception.models import model_dir

ROOT = Path(__file__).resolve().parent.parent

START = r"""
import json, sys
from pathlib import Path

import numpy as np

from cosim.providers import EnsembleProvider
from perception.ensemble.serving import BIG_BATCH

model, out = Path(sys.argv[1]), Path(sys.argv[2])
p = EnsembleProvider(n_egos=BIG_BATCH, step_s=0.1, model=model)
flags = {"torch": "torch" in sys.modules, "torchvision": "torchvision" in sys.modules, "torch_free": p.torch_free}
from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec

road = RoadGeometry.straight(400.0, 3, 3.5, (0.0, 0.0))
lefts, rights = [], []
for kind in ("clear", "night", "rain"):
    r = StereoRenderer(CameraSpec(), road, WeatherSpec(kind=kind, intensity=0.6))
    for k, d in enumerate((4.0, 12.0, 30.0, 90.0)):  # 90 m: beyond the range, free road
        lead = VehiclePose("lead", 50.0 + 4.8 + d, 1.75, 0.0, is_lead=True)
        lp, rp = r.render(VehiclePose("ego", 50.0, 1.75, 0.0), [lead], seed=k, frame=k)
        lefts.append(lp)
        rights.append(rp)
left, right = np.stack(lefts), np.stack(rights)
res = {
    "scores": p.calibration_scores,  # Mondrian-scaled pooled scores of this model
    "raw_scores": p.estimator.calibration_scores,
    "dv_scores": np.asarray(p.dv_calibration_scores),
}
# below BIG_BATCH pairs (ONNX Runtime) and a big batch (the big-batch engine)
for name, n in (("small", 3), ("big", BIG_BATCH)):
    mu, var, z = p._infer(left[:n], right[:n])
    res[f"{name}_mu"], res[f"{name}_var"], res[f"{name}_z"] = mu, var, z
    res[f"{name}_ood"] = p.ood_monitor.score(z, p.ood_monitor.image_features(left[:n], right[:n]))
flags["torch_after_inference"] = "torch" in sys.modules
flags["spec"] = p.estimator.spec.to_dict()
flags["backend"] = p.estimator.backend
np.savez(out.with_suffix(".npz"), **res)
out.with_suffix(".json").write_text(json.dumps(flags))
"""


@dataclass
class Start:
    """What one `cosim`-like start in a fresh process reported."""

    flags: dict[str, Any]
    arrays: dict[str, np.ndarray]


def _start(model: Path, cache: Path, out: Path) -> Start:
    env = dict(os.environ, CONFORMAL_ACC_CACHE=str(cache), OMP_NUM_THREADS="1")
    proc = subprocess.run(
        [sys.executable, "-c", START, str(model), str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    with np.load(out.with_suffix(".npz")) as f:
        arrays = {k: f[k] for k in f.files}
    return Start(json.loads(out.with_suffix(".json").read_text()), arrays)


def _assert_same(a: Start, b: Start) -> None:
    assert a.arrays.keys() == b.arrays.keys()
    for k in a.arrays:
        np.testing.assert_array_equal(a.arrays[k], b.arrays[k], err_msg=k)
    assert a.flags["spec"] == b.flags["spec"]
    assert a.flags["backend"] == b.flags["backend"]


@dataclass
class Started:
    """A model folder copy, its export cache after two starts, and what the starts reported."""

    cache: Path
    model: Path
    cold: Start
    warm: Start


@pytest.fixture(scope="module")
def started(tmp_path_factory: pytest.TempPathFactory) -> Started:
    base = tmp_path_factory.mktemp("torchfree")
    model = base / "model"
    shutil.copytree(model_dir("all_conditions"), model)
    cache = base / "cache"
    cold = _start(model, cache, base / "cold")
    warm = _start(model, cache, base / "warm")
    return Started(cache, model, cold, warm)


def _hit(cache: Path, model: Path) -> manifest.CachedModel | None:
    return manifest.find_exports(cache, model, {"fp32"}, OPSET)


def _manifest(cache: Path, model: Path) -> Path:
    return manifest.manifest_path(cache, manifest.card_digest(model), manifest.source_digest())


def _own(s: Started, dest: Path) -> tuple[Path, Path]:
    """Copies of the started model folder and of its export cache (the test may damage either): a hit."""
    model, cache = dest / "model", dest / "cache"
    shutil.copytree(s.model, model)
    shutil.copytree(s.cache, cache)
    assert _hit(cache, model) is not None
    return model, cache


def _restamp(model: Path) -> None:
    """Stamp the folder's lead-presence and relative-speed files with its new weights checksum (what their
    calibration commands write after a retraining), so the folder loads."""
    from perception.ensemble.relative_speed_calibration import DV_CALIBRATION_JSON, ensemble_checksum
    from perception.presence import PRESENCE_FILE, LeadPresence

    checksum = ensemble_checksum(model)
    LeadPresence.load(model / PRESENCE_FILE).save(model / PRESENCE_FILE, checksum)
    dv = json.loads((model / DV_CALIBRATION_JSON).read_text())
    dv["ensemble_sha256"] = checksum
    (model / DV_CALIBRATION_JSON).write_text(json.dumps(dv))


def test_first_start_exports_with_torch_second_starts_without(started: Started) -> None:
    cold, warm = started.cold.flags, started.warm.flags
    assert cold["torch"] and not cold["torch_free"]
    assert not warm["torch"] and not warm["torchvision"] and warm["torch_free"]
    assert not warm["torch_after_inference"]  # the loop's inference does not import it either
    assert list(started.cache.glob("manifest_*.json")) == [_manifest(started.cache, started.model)]


def test_torch_free_start_gives_the_torch_start_numbers_bit_for_bit(started: Started) -> None:
    _assert_same(started.cold, started.warm)
    a = started.warm.arrays
    # the model reads the frames (not a constant), Mondrian groups and OOD scores are there
    assert np.ptp(a["big_mu"]) > 5.0 and np.all(np.isfinite(a["big_ood"])) and a["scores"].size > 100


def test_a_changed_weights_file_is_a_miss_and_the_torch_start_records_it_again(
    started: Started, tmp_path: Path
) -> None:
    model, cache = _own(started, tmp_path)
    # a recalibrated model: new scores, and the card's checksum of the file updated as training writes it
    scores = np.load(model / SCORES_FILE) * 1.01
    np.save(model / SCORES_FILE, scores, allow_pickle=False)
    card = json.loads((model / CARD_JSON).read_text())
    card["files"][SCORES_FILE] = sha256_file(model / SCORES_FILE)
    (model / CARD_JSON).write_text(json.dumps(card, indent=2))
    _restamp(model)
    assert _hit(cache, model) is None
    s = _start(model, cache, tmp_path / "after_change")
    assert s.flags["torch"] and not s.flags["torch_free"]
    np.testing.assert_array_equal(s.arrays["raw_scores"], np.sort(scores))
    hit = _hit(cache, model)
    assert hit is not None
    np.testing.assert_array_equal(hit.calibration_scores, np.sort(scores))


def test_a_corrupt_weights_byte_is_a_miss_and_the_torch_path_reports_it(
    started: Started, tmp_path: Path
) -> None:
    from perception.ensemble import WeightsError
    from perception.ensemble.serving import ServeSettings, serve_saved

    model, cache = _own(started, tmp_path)
    raw = bytearray((model / SCORES_FILE).read_bytes())
    raw[-3] ^= 0x01  # one byte of the data, the header intact
    (model / SCORES_FILE).write_bytes(bytes(raw))
    assert _hit(cache, model) is None
    with pytest.raises(WeightsError, match="calibration_scores.npy: sha256 .* corrupt"):
        serve_saved(model, "onnx", ServeSettings(cache_dir=cache))


@pytest.mark.parametrize(
    "damage",
    [
        "truncated",
        "not_json",
        "a_list",
        "other_format",
        "other_versions",
        "other_opset",
        "other_file",
        "no_export",
    ],
)
def test_a_corrupt_or_mismatching_manifest_is_a_miss(started: Started, tmp_path: Path, damage: str) -> None:
    model, cache = _own(started, tmp_path)
    path = _manifest(cache, model)
    text = path.read_text()
    doc = json.loads(text)
    if damage == "truncated":
        path.write_text(text[: len(text) // 2])
    elif damage == "not_json":
        path.write_bytes(b"\xff\x00 not json")
    elif damage == "a_list":
        path.write_text("[]")
    else:
        if damage == "other_format":
            doc["format"] = manifest.MANIFEST_FORMAT + 1
        elif damage == "other_versions":
            doc["versions"]["torch"] = "0.0.1"
        elif damage == "other_opset":
            doc["opset"] = OPSET - 1
        elif damage == "other_file":
            doc["files"][SCORES_FILE] = "0" * 64
        else:
            doc["exports"] = {}
        path.write_text(json.dumps(doc))
    assert _hit(cache, model) is None


def test_a_corrupt_export_is_a_miss(started: Started, tmp_path: Path) -> None:
    model, cache = _own(started, tmp_path)
    export = cache / json.loads(_manifest(cache, model).read_text())["exports"]["fp32"]
    side = export.with_suffix(".sha256")
    good = side.read_text()
    side.write_text("0" * 64 + "\n")
    assert _hit(cache, model) is None
    side.write_text(good)
    assert _hit(cache, model) is not None
    export.write_bytes(export.read_bytes()[:-1])
    assert _hit(cache, model) is None


def test_a_start_after_a_corrupt_manifest_takes_the_torch_path_and_writes_a_good_one(
    started: Started, tmp_path: Path
) -> None:
    model, cache = _own(started, tmp_path)
    _manifest(cache, model).write_text("{ corrupt")
    s = _start(model, cache, tmp_path / "after_corrupt")
    assert s.flags["torch"] and not s.flags["torch_free"]
    _assert_same(started.warm, s)
    assert _hit(cache, model) is not None


def test_the_manifest_is_keyed_by_content_not_by_the_folder(started: Started, tmp_path: Path) -> None:
    """A copy of the folder elsewhere (another clone of the project) starts torch-free from the same manifest."""
    copy = tmp_path / "elsewhere"
    shutil.copytree(started.model, copy)
    hit = _hit(started.cache, copy)
    assert hit is not None
    np.testing.assert_array_equal(hit.calibration_scores, started.warm.arrays["raw_scores"])


def test_manifests_record_fp32_only_and_unknown_backends_are_refused(started: Started) -> None:
    from perception.ensemble.serving import serve_saved

    assert manifest.find_exports(started.cache, started.model, {"int8"}, OPSET) is None
    assert manifest.find_exports(started.cache, started.model, set(), OPSET) is None
    with pytest.raises(ValueError, match="unknown served backend 'tensorrt'"):
        serve_saved(started.model, "tensorrt")


def test_the_served_path_modules_import_without_torch() -> None:
    """The modules a torch-free start reads import neither torch nor torchvision; the package's names still load
    (torch-free ones without torch) and models.py re-exports the spec's classes."""
    code = (
        "import sys\n"
        "import cosim.providers, perception.ensemble, perception.ensemble.serving, perception.ensemble.manifest\n"
        "import perception.mondrian, perception.ood, perception.presence\n"
        "import perception.ensemble.relative_speed_calibration\n"
        "from perception.ensemble import EnsembleSpec, WeightsError, mixture, read_card, verify_checksums\n"
        "assert 'torch' not in sys.modules and 'torchvision' not in sys.modules, 'torch imported'\n"
        "from perception.ensemble import DeepEnsemble, load_ensemble, train_ensemble, fit_ensemble\n"
        "from perception.ensemble.models import EnsembleSpec as E2, mixture as m2\n"
        "assert E2 is EnsembleSpec and m2 is mixture and train_ensemble is fit_ensemble\n"
        "import perception.ensemble as pe\n"
        "assert pe.models.DeepEnsemble is DeepEnsemble and 'torchvision' in sys.modules\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]


_FIND = r"""
import sys
from pathlib import Path

import perception.ensemble.manifest as manifest
from perception.ensemble.serving import OPSET

assert Path(manifest.__file__).resolve().is_relative_to(Path.cwd().resolve()), manifest.__file__
hit = manifest.find_exports(Path(sys.argv[1]), Path(sys.argv[2]), {"fp32"}, OPSET)
print("hit" if hit is not None else "miss")
print(manifest.manifest_path(Path(sys.argv[1]), manifest.card_digest(sys.argv[2]), manifest.source_digest()).name)
"""


@pytest.mark.parametrize("edited", [None, "prune.py", "models.py", "serving.py"])
def test_an_edit_to_the_code_that_builds_the_export_is_a_miss(
    started: Started, tmp_path: Path, edited: str | None
) -> None:
    """The exported network comes from the folder's files *and* the code that loads and exports them
    (io.load_ensemble, the architectures in models, prune's densify, fold_batchnorm, serving's graph): another
    version of that code (a checkout, an upgrade of the project) is a miss, as a changed weights file is; the same
    code in another place (a copy of the project) is a hit. Each version of the code has a manifest of its own
    (two checkouts sharing a cache do not overwrite each other's and both start torch-free)."""
    model, cache = _own(started, tmp_path)
    tree = tmp_path / "project"
    shutil.copytree(
        ROOT / "perception", tree / "perception", ignore=shutil.ignore_patterns("weights", "__pycache__")
    )
    if edited is not None:
        with open(tree / "perception" / "ensemble" / edited, "a", encoding="utf-8") as fh:
            fh.write("\n# another version of this module\n")
    env = dict(os.environ, PYTHONPATH=str(tree))
    proc = subprocess.run(
        [sys.executable, "-c", _FIND, str(cache), str(model)],
        cwd=tree,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    found, name = proc.stdout.split()
    assert found == ("hit" if edited is None else "miss")
    assert (name == _manifest(cache, model).name) is (edited is None)


def test_the_manifest_is_as_readable_as_the_exports(tmp_path: Path) -> None:
    """The manifest gets the permissions of any file the process writes (the exports and their sidecars: the
    umask's), not a private temporary file's 0600: a cache warmed by one user (a CI image, a shared machine's
    cache folder) starts torch-free for the others too."""
    doc = manifest.ExportManifest(
        manifest.WeightsSnapshot("0" * 64, {SCORES_FILE: "1" * 64}),
        str(tmp_path),
        manifest.package_versions(),
        OPSET,
        {},
        {"fp32": "ensemble_fp32_x.onnx"},
        manifest.source_digest(),
    )
    written = manifest.write_manifest(tmp_path, doc)
    assert written is not None and written == manifest.manifest_path(tmp_path, "0" * 64, doc.sources)
    reference = tmp_path / "reference.sha256"
    reference.write_text("x\n")  # as cached_export writes a sidecar
    assert written.stat().st_mode & 0o777 == reference.stat().st_mode & 0o777
    assert manifest.ExportManifest.from_dict(json.loads(written.read_text())) == doc
    assert [p.name for p in tmp_path.iterdir() if p.suffix == ".tmp"] == []
