"""The OpenVINO-served ensemble (bf16 on AMX / AVX-512 BF16, the default engine of big batches; fp32 on CPUs
without native bf16) against eager torch on the shipped weights: within the accuracy gate's tolerance on rendered
frames, independent of the batch split, compiled only for the batch sizes used, and picked by the provider where
configured."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("openvino", reason="openvino is not importable (it is a dependency: `make` installs it)")

from cosim.providers import EnsembleProvider, Odometry, TruthView  # noqa: E402
from perception.ensemble import load_ensemble  # noqa: E402
from perception.ensemble.serving import (  # noqa: E402
    BIG_BATCH,
    OpenVinoEngine,
    ServedEnsemble,
    ServeSettings,
    backend_settings,
    cpu_flags,
    openvino_bf16,
    serve,
    torch_run,
)

NATIVE = "bf16" if openvino_bf16() else "fp32"
"""What OpenVINO serves for bf16 on this CPU (the backends' big-batch precision)."""

GATE_MAE_M = 0.05
"""The issue's margin: bf16 may add at most this much MAE per bin over fp32 (benchmarks/perception.py's gate)."""


@pytest.fixture(scope="module")
def ens():
    return load_ensemble()


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("ov_cache")


@pytest.fixture(scope="module")
def frames():
    """Rendered stereo pairs: a lead at 3-60 m in clear weather, in rain and at night (24 pairs)."""
    from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec

    road = RoadGeometry.straight(400.0, 3, 3.5, (0.0, 0.0))
    cam = CameraSpec()
    lefts, rights, d = [], [], []
    for kind, intensity in (("clear", 0.0), ("rain", 0.3), ("night", 0.3)):
        r = StereoRenderer(cam, road, WeatherSpec(kind=kind, intensity=intensity))
        for k, h in enumerate((3.0, 6.0, 10.0, 15.0, 22.0, 30.0, 40.0, 55.0)):
            ego = VehiclePose("ego", 50.0, 1.75, 0.0)
            lead = VehiclePose("lead", 50.0 + 4.8 + h, 1.75, 0.0, is_lead=True)
            left, right = r.render(ego, [lead], seed=k, frame=k)
            lefts.append(left)
            rights.append(right)
            d.append(h)
    return np.stack(lefts), np.stack(rights), np.array(d)


@pytest.fixture(scope="module")
def bf16(ens, cache: Path) -> ServedEnsemble:
    """OpenVINO at the native precision: bf16 where the CPU has it, else fp32 (what a bf16 request gets)."""
    return ServedEnsemble.from_ensemble(
        ens, ServeSettings(engine="openvino", precision=NATIVE, big_batch_threads=2, cache_dir=cache)
    )


def test_bf16_is_detected_from_the_cpu_and_never_claimed_where_it_would_run_fp32(ens, cache: Path) -> None:
    """OpenVINO's BF16 capability agrees with the CPU's flags; on a CPU without it a bf16 request warns and is
    served, and named, as fp32 (the plugin would silently run fp32 under a bf16 name otherwise)."""
    import perception.ensemble.serving as serving

    flags = cpu_flags()
    if flags:
        assert openvino_bf16() == bool(flags & {"avx512_bf16", "amx_bf16"})
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(serving, "openvino_bf16", lambda: False)
        assert backend_settings("auto").big_precision == "fp32"
        assert backend_settings("openvino").precision == "fp32"
        with pytest.warns(UserWarning, match="no native bf16"):
            st = serving.native_precision(ServeSettings(engine="openvino", precision="bf16"))
        assert (st.precision, st.big_precision) == ("fp32", "fp32")
        mp.setattr(serving, "openvino_bf16", lambda: True)
        assert backend_settings("auto").big_precision == "bf16"
        assert backend_settings("openvino").precision == "bf16"


def test_bf16_matches_eager_torch_within_the_gate(ens, bf16: ServedEnsemble, frames) -> None:
    left, right, d = frames
    mus_t, vars_t, z_t = torch_run(ens, left, right)
    mus_b, vars_b, z_b = bf16.run(left, right)
    assert isinstance(bf16._small, OpenVinoEngine) and bf16.backend == f"openvino {NATIVE}"
    # bf16 (8 significant bits) moves each frame's headway by a fraction of a percent, not its error: every
    # path's MAE and the mixture's stay within the gate's margin of eager fp32 (the gate itself: 1,500 scenes)
    rel = np.abs(mus_b - mus_t) / d[:, None]
    assert np.median(rel) < 0.005 and np.max(rel) < 0.03
    for k in range(mus_t.shape[1]):
        assert np.mean(np.abs(mus_b[:, k] - d)) <= np.mean(np.abs(mus_t[:, k] - d)) + GATE_MAE_M
    mix_t, mixv_t = ens.estimate(left, right)
    mix_b, mixv_b = bf16.estimate(left, right)
    assert np.mean(np.abs(mix_b - d)) <= np.mean(np.abs(mix_t - d)) + GATE_MAE_M
    assert np.max(np.abs(mix_b - mix_t)) < 0.5
    # sigma and the embeddings the OOD monitor and the presence decision read move by about bf16's precision
    assert np.median(np.abs(np.sqrt(mixv_b) / np.sqrt(mixv_t) - 1.0)) < 0.05
    assert np.median(np.abs(z_b - z_t)) < 0.02 * float(np.abs(z_t).max())
    # and it reads the scene: the clear-weather leads come out in order
    assert np.all(np.diff(mix_b[:8]) > 0)


def test_openvino_fp32_matches_eager_to_float_rounding(ens, cache: Path, frames) -> None:
    left, right, _ = frames
    fp32 = ServedEnsemble.from_ensemble(
        ens, ServeSettings(engine="openvino", precision="fp32", cache_dir=cache)
    )
    mus_t, _, z_t = torch_run(ens, left, right)
    mus_o, _, z_o = fp32.run(left, right)
    assert np.max(np.abs(mus_o - mus_t)) < 1e-3
    assert np.max(np.abs(z_o - z_t)) < 1e-3 * max(1.0, float(np.abs(z_t).max()))


def test_bf16_is_independent_of_the_batch_split_and_compiles_the_sizes_used(
    bf16: ServedEnsemble, frames
) -> None:
    left, right, _ = frames
    n = len(left)  # 24: from BIG_BATCH on, chunks of `chunk_pairs` on the workers
    assert n >= BIG_BATCH
    mu_w, var_w, _ = bf16.run(left, right)  # a whole batch: one share of 12 per thread
    mu_1 = np.concatenate([bf16.run(left[i : i + 1], right[i : i + 1])[0] for i in range(5)])
    mu_c, _, _ = bf16.run(left, right, batch_size=7)
    np.testing.assert_allclose(mu_1, mu_w[:5], atol=1e-4)
    np.testing.assert_allclose(mu_c, mu_w, atol=1e-4)
    assert bf16.chunk_pairs == 10  # the loop's streamed chunks (`EnsembleProvider.prefetch`)
    mu_s = np.concatenate([bf16.run_chunk(left[s : s + 10], right[s : s + 10])[0] for s in range(0, n, 10)])
    np.testing.assert_allclose(mu_s, mu_w, atol=1e-4)
    # compiled for the sizes called only: the small engine 1; the whole batch's shares of 12 on the model with
    # a stream per worker thread (and batch_size=7: chunks of 10 and 4); the chunks of 10 and 4 of `run_chunk`
    # on the one-stream model
    assert bf16._small.batch_sizes == [1]  # type: ignore[union-attr]
    assert bf16._big_par.streams == 2 and bf16._big_par.batch_sizes == [4, 10, 12]
    assert bf16._big_one.streams == 1 and bf16._big_one.batch_sizes == [4, 10]  # type: ignore[union-attr]


def test_auto_serves_small_batches_with_onnx_runtime_and_big_ones_with_openvino(
    ens, cache: Path, frames, bf16: ServedEnsemble
) -> None:
    left, right, _ = frames
    auto = serve(ens, "auto", ServeSettings(cache_dir=cache))
    assert isinstance(auto, ServedEnsemble)
    assert auto.backend == f"onnx fp32 < {BIG_BATCH} pairs <= openvino {NATIVE}"
    assert not isinstance(auto._small, OpenVinoEngine) and isinstance(auto._big_one, OpenVinoEngine)
    mu_t = torch_run(ens, left, right)[0]
    # below BIG_BATCH pairs: ONNX Runtime fp32, the eager outputs to float rounding (single-ego runs unchanged)
    small = auto.run(left[: BIG_BATCH - 1], right[: BIG_BATCH - 1])[0]
    assert np.max(np.abs(small - mu_t[: BIG_BATCH - 1])) < 1e-3
    # from BIG_BATCH on: the bf16 model (not fp32 exactly, within the gate) where the CPU has bf16
    big = auto.run(left, right)[0]
    assert (np.max(np.abs(big - mu_t)) > 1e-3) == (NATIVE == "bf16")
    np.testing.assert_allclose(big, bf16.run(left, right)[0], atol=1e-4)
    onnx = serve(ens, "onnx", ServeSettings(cache_dir=cache))
    assert isinstance(onnx, ServedEnsemble) and onnx.backend == "onnx fp32" and onnx.chunk_pairs == 5
    assert np.max(np.abs(onnx.run(left, right)[0] - mu_t)) < 1e-3
    ov = serve(ens, "openvino", ServeSettings(cache_dir=cache))
    assert isinstance(ov, ServedEnsemble) and ov.backend == f"openvino {NATIVE}"


def test_the_provider_picks_the_configured_engine(cache: Path, frames, monkeypatch) -> None:
    monkeypatch.setenv("CONFORMAL_ACC_CACHE", str(cache))
    left, right, _ = frames
    n = len(left)
    odo, views = [Odometry(15.0, 0.0)] * n, [TruthView(None, None)] * n
    p = EnsembleProvider(n_egos=n, step_s=0.1)  # the default backend: auto
    est = p.estimator
    assert isinstance(est, ServedEnsemble) and isinstance(est._big_one, OpenVinoEngine)
    assert p.stream_chunk == 10
    assert est._big_one.batch_sizes == [4, 10]  # warmed at construction: a step's chunk sizes
    got = p.perceive(left, right, odo, views)
    mu_bf16, _ = ServedEnsemble.from_ensemble(
        p.ensemble, ServeSettings(engine="openvino", precision=NATIVE, cache_dir=cache)
    ).estimate(left, right)
    np.testing.assert_allclose([e.mu_m for e in got], mu_bf16, atol=1e-4)
    one = EnsembleProvider(n_egos=1, step_s=0.1)  # one ego: ONNX Runtime fp32, no OpenVINO call
    assert one.stream_chunk is None
    r = one.perceive(left[:1], right[:1], odo[:1], views[:1])[0]
    mu_t, _ = one.ensemble.estimate(left[:1], right[:1])
    assert abs(r.mu_m - float(mu_t[0])) < 1e-3
    assert one.estimator._big_one.batch_sizes == []  # type: ignore[union-attr]
    onnx = EnsembleProvider(n_egos=n, step_s=0.1, backend="onnx")
    assert not isinstance(onnx.estimator._big_one, OpenVinoEngine) and onnx.stream_chunk == 5  # type: ignore[union-attr]


def test_scenario_key_and_clear_errors(tmp_path: Path) -> None:
    from cosim.scenario import ScenarioError, load_scenario, parse_scenario, tomllib

    base = Path(__file__).resolve().parent.parent / "sumo_scenarios" / "paper_experiment.toml"
    assert load_scenario(base).perception.backend == "auto"  # the default
    data = tomllib.loads(base.read_text())
    for name in ("auto", "onnx", "openvino", "torch"):
        data["perception"]["backend"] = name
        assert parse_scenario(data, base).perception.backend == name
    data["perception"]["backend"] = "tensorrt"
    with pytest.raises(ScenarioError, match=r"perception\.backend.*tensorrt"):
        parse_scenario(data, base)
    with pytest.raises(ValueError, match="'int8' is not served by OpenVINO"):
        ServeSettings(engine="openvino", precision="int8")
    with pytest.raises(ValueError, match="'bf16' needs the 'openvino' engine"):
        ServeSettings(precision="bf16")
    with pytest.raises(ValueError, match="ServeSettings.big_batch_engine must be one of"):
        ServeSettings(big_batch_engine="tvm")


def test_auto_falls_back_to_onnx_runtime_when_openvino_does_not_import(monkeypatch) -> None:
    import perception.ensemble.serving as serving

    monkeypatch.setattr(serving, "openvino_available", lambda: False)
    with pytest.warns(UserWarning, match="openvino does not import"):
        st = backend_settings("auto", ServeSettings(threads=1))
    assert (st.engine, st.big_engine, st.big_precision, st.chunk) == ("onnx", "onnx", "fp32", 5)
    assert dataclasses.replace(st, chunk_pairs=7).chunk == 7


def test_the_run_names_what_served_the_ensemble(cache: Path, monkeypatch) -> None:
    """metrics.json's `inference` (context, never compared by a suite): the served engines and precisions, with
    bf16 only where this CPU has it; eager torch named as such; None without an ensemble."""
    from types import SimpleNamespace

    from cosim.providers import OracleProvider
    from cosim.runfolder import inference_backend
    from cosim.study.suite import comparable

    monkeypatch.setenv("CONFORMAL_ACC_CACHE", str(cache))
    auto = EnsembleProvider(n_egos=1, step_s=0.1)
    assert (
        inference_backend(SimpleNamespace(provider=auto))
        == f"onnx fp32 < {BIG_BATCH} pairs <= openvino {NATIVE}"
    )
    eager = EnsembleProvider(n_egos=1, step_s=0.1, backend="torch")
    assert inference_backend(SimpleNamespace(provider=eager)) == "torch"
    assert inference_backend(SimpleNamespace(provider=OracleProvider())) is None
    assert "inference" not in comparable({"inference": "onnx fp32", "min_gap_m": 3.0})
