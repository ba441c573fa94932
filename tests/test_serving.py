"""The ONNX Runtime-served ensemble against eager torch on the shipped weights: same outputs, batching over egos,
the export cache (reused, and re-exported when corrupt), and clear errors."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from perception.ensemble import load_ensemble
from perception.ensemble.serving import (
    BIG_BATCH,
    INT8_PATH_TOLERANCE_M,
    ServedEnsemble,
    ServeSettings,
    cached_export,
    path_backbones,
    serve,
    torch_run,
)


@pytest.fixture(scope="module")
def ens():
    return load_ensemble()


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("onnx_cache")


@pytest.fixture(scope="module")
def served(ens, cache: Path) -> ServedEnsemble:
    return ServedEnsemble.from_ensemble(ens, ServeSettings(cache_dir=cache))


@pytest.fixture(scope="module")
def frames():
    """Rendered stereo pairs (a lead at several headways, clear and night) plus random pixels."""
    from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec

    road = RoadGeometry.straight(400.0, 3, 3.5, (0.0, 0.0))
    cam = CameraSpec()
    lefts, rights = [], []
    for kind in ("clear", "night"):
        r = StereoRenderer(cam, road, WeatherSpec(kind=kind, intensity=0.8))
        for k, d in enumerate((3.0, 8.0, 15.0, 25.0, 40.0, 60.0)):
            ego = VehiclePose("ego", 50.0, 1.75, 0.0)
            lead = VehiclePose("lead", 50.0 + 4.8 + d, 1.75, 0.0, is_lead=True)
            left, right = r.render(ego, [lead], seed=k, frame=k)
            lefts.append(left)
            rights.append(right)
    rng = np.random.default_rng(0)
    noise = rng.integers(0, 256, (4, cam.height_px, cam.width_px, 3), dtype=np.uint8)
    return np.concatenate([np.stack(lefts), noise]), np.concatenate([np.stack(rights), noise[::-1]])


def test_served_fp32_matches_eager_torch(ens, served: ServedEnsemble, frames) -> None:
    left, right = frames
    mu_t, var_t = ens.predict_paths(left, right)
    mu_o, var_o, z_o = served.run(left, right)
    # float32 graphs with different kernels: agreement to float rounding, far below the ensemble's 0.1 m errors
    assert np.max(np.abs(mu_o - mu_t)) < 1e-3
    assert np.max(np.abs(var_o - var_t) / var_t) < 1e-3
    mix_t, mixv_t = ens.estimate(left, right)
    mix_o, mixv_o = served.estimate(left, right)
    assert np.max(np.abs(mix_o - mix_t)) < 1e-3
    assert np.max(np.abs(np.sqrt(mixv_o) - np.sqrt(mixv_t))) < 1e-3
    # the embeddings the OOD monitor reads agree too, and the eager path gives the same as predict_paths
    mu_r, var_r, z_r = torch_run(ens, left, right)
    np.testing.assert_array_equal(mu_r, mu_t)
    np.testing.assert_array_equal(var_r, var_t)
    assert z_r.shape == z_o.shape == (len(left), sum(p.embed_dim for p in ens.spec.paths))
    assert np.max(np.abs(z_o - z_r)) < 1e-3 * max(1.0, float(np.abs(z_r).max()))
    # the served model reads the scene: the rendered leads' headways come out in order (not a constant)
    assert np.all(np.diff(mix_o[:6]) > 0)


def test_batching_over_egos_gives_the_per_ego_results(served: ServedEnsemble, frames) -> None:
    left, right = frames
    big = np.concatenate([left] * 4)[: max(BIG_BATCH, 50)]
    big_r = np.concatenate([right] * 4)[: len(big)]
    mu_b, var_b = served.estimate(big, big_r)  # the multi-thread session
    mu_1 = np.array([served.estimate(big[i : i + 1], big_r[i : i + 1])[0][0] for i in range(len(big))])
    assert np.max(np.abs(mu_b - mu_1)) < 1e-4
    mu_c, _ = served.predict_paths(big, big_r, batch_size=7)  # chunked calls
    np.testing.assert_allclose(mu_c, served.predict_paths(big, big_r)[0], atol=1e-4)
    assert served.calibration_scores.size > 0
    assert np.all(np.diff(served.calibration_scores) >= 0)


def test_export_is_cached_and_a_corrupt_entry_is_reexported(ens, served: ServedEnsemble, cache: Path) -> None:
    path = served.onnx_path
    assert path.parent == cache and path.is_file()
    mtime = path.stat().st_mtime_ns
    assert cached_export(ens, "fp32", cache) == path
    assert path.stat().st_mtime_ns == mtime  # reused, not exported again
    with open(path, "r+b") as fh:  # corrupt one byte in the middle
        fh.seek(os.path.getsize(path) // 2)
        b = fh.read(1)
        fh.seek(-1, 1)
        fh.write(bytes([b[0] ^ 0xFF]))
    again = cached_export(ens, "fp32", cache)
    assert again == path and path.stat().st_mtime_ns != mtime
    assert (path.with_suffix(".sha256")).read_text().strip() != ""
    ServedEnsemble(again, ens.spec, ens.calibration_scores)  # loads


def test_clear_errors(served: ServedEnsemble, ens) -> None:
    with pytest.raises(ValueError, match=r"left batch must be uint8 of shape \(B, 64, 128, 3\)"):
        served.estimate(np.zeros((1, 32, 32, 3), np.uint8), np.zeros((1, 32, 32, 3), np.uint8))
    with pytest.raises(ValueError, match="batch sizes differ"):
        served.estimate(np.zeros((2, 64, 128, 3), np.uint8), np.zeros((1, 64, 128, 3), np.uint8))
    with pytest.raises(
        ValueError, match="unknown inference backend 'tvm' .valid: auto, onnx, openvino, torch."
    ):
        serve(ens, "tvm")
    with pytest.raises(ValueError, match="ServeSettings.precision must be one of"):
        ServeSettings(precision="fp8")
    with pytest.raises(ValueError, match="precision must be one of"):
        cached_export(ens, "bf16", served.onnx_path.parent)
    with pytest.raises(ValueError, match="precision 'int8' needs calibration_frames"):
        cached_export(ens, "int8", served.onnx_path.parent)
    assert serve(ens, "torch") is ens


def test_int8_is_selectable_cached_by_frames_and_recalibrated(
    ens, served: ServedEnsemble, frames, cache
) -> None:
    """int8 is built from the caller's calibration frames (their digest keys the cache), serves the same
    protocol, and gets its own conformal scores; whether it is accurate enough is the benchmark's gate."""
    left, right = frames
    cal = (left[:12], right[:12])
    q8 = ServedEnsemble.from_ensemble(ens, ServeSettings(precision="int8", cache_dir=cache), cal)
    assert q8.onnx_path != served.onnx_path and "int8" in q8.onnx_path.name
    assert cached_export(ens, "int8", cache, cal) == q8.onnx_path  # reused
    assert cached_export(ens, "int8", cache, (left[:11], right[:11])) != q8.onnx_path  # other frames
    assert q8.int8_report is not None and served.int8_report is None
    assert set(q8.int8_report["int8_paths"]) <= {0, 1, 2} and len(q8.int8_report["agreement_m"]) == 3
    mu, var = q8.estimate(left, right)
    assert mu.shape == (len(left),) and np.all(np.isfinite(mu)) and np.all(var > 0)
    before = q8.calibration_scores.copy()
    d = np.linspace(5.0, 60.0, len(left))
    after = q8.recalibrate(left, right, d)
    assert after.size == len(left) and np.all(np.diff(after) >= 0)
    np.testing.assert_allclose(np.sort(after), np.sort(np.abs(mu - d) / np.sqrt(var)), rtol=1e-6)
    assert before.size != after.size


def test_path_backbones_split_the_graph_into_the_paths(served: ServedEnsemble) -> None:
    """Each path's backbone is found from the graph's topology: disjoint, every Conv in exactly one, no head
    (Gemm) and no shared input normalisation in any."""
    import onnx

    model = onnx.load(str(served.onnx_path))
    by_name = {n.name: n for n in model.graph.node}
    parts = path_backbones(model)
    assert len(parts) == 3
    assert all(not (a & b) for i, a in enumerate(parts) for b in parts[i + 1 :])
    convs = {n.name for n in model.graph.node if n.op_type == "Conv"}
    assert set().union(*parts) >= convs and all(p & convs for p in parts)
    ops = {by_name[x].op_type for p in parts for x in p}
    assert not ops & {"Gemm", "MatMul", "Softplus", "Sub", "Cast", "Transpose"}


@pytest.mark.slow
def test_int8_keeps_only_the_paths_that_agree_with_fp32(ens, served: ServedEnsemble, tmp_path: Path) -> None:
    """On rendered, labelled in-distribution scenes the per-path int8 recipe keeps the MobileNetV2 path (its MAE
    holds) and serves the EfficientNet path (it collapses in int8) in fp32: the float paths' outputs are the
    fp32 ones to float rounding, the int8 path's MAE stays within the tolerance of fp32's in every bin."""
    from cosim.dataset import generate_scenes

    sc = generate_scenes(400, seed=77)
    left, right = sc.render()
    d = np.minimum(sc.headway_m, ens.range_m)
    q8 = ServedEnsemble.from_ensemble(
        ens, ServeSettings(precision="int8", cache_dir=tmp_path), (left, right, d)
    )
    rep = q8.int8_report
    assert rep is not None and rep["criterion"] == "MAE increase"
    assert 0 in rep["int8_paths"] and 2 not in rep["int8_paths"], rep
    mus_f, vars_f, _ = served.run(left, right)
    mus_q, vars_q, _ = q8.run(left, right)
    for k in range(3):
        if k in rep["int8_paths"]:
            for lo, hi in ((2.0, 20.0), (20.0, 40.0), (40.0, 60.0)):
                sel = (d >= lo) & (d < hi)
                mae_q, mae_f = (
                    np.mean(np.abs(mus_q[sel, k] - d[sel])),
                    np.mean(np.abs(mus_f[sel, k] - d[sel])),
                )
                assert mae_q - mae_f <= INT8_PATH_TOLERANCE_M
            assert np.all(vars_q[:, k] > 0)
        else:
            np.testing.assert_allclose(mus_q[:, k], mus_f[:, k], atol=1e-3)
            np.testing.assert_allclose(vars_q[:, k], vars_f[:, k], rtol=1e-3, atol=1e-6)
