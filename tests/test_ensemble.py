"""Deep ensemble: shapes, eq. 6/7, pruning and its sparse storage, save/load with checksums, shipped weights."""

from __future__ import annotations

import json
import time
from dataclasses import replace

import numpy as np
import pytest
import torch

from perception.ensemble import (
    DeepEnsemble,
    EnsembleSpec,
    MLPHead,
    PathSpec,
    StereoSplit,
    WeightsError,
    gaussian_nll,
    get_profile,
    load_ensemble,
    mixture,
    prune_step,
    save_ensemble,
)
from perception.ensemble.io import SHIPPED_DIR, read_card
from perception.ensemble.prune import (
    densify_state_dict,
    from_csr,
    head_weights,
    init_masks,
    prunable,
    sparsify_state_dict,
    to_csr,
)
from perception.ensemble.train import fit_ensemble, train_path
from perception.estimator import HeadwayEstimator

TINY = (
    PathSpec("mobilenet_v2", width_mult=0.25, embed_dim=16, hidden=(32, 16)),
    PathSpec("mobilenet_v3", width_mult=0.25, embed_dim=16, hidden=(32, 16), stereo="siamese"),
    PathSpec("efficientnet", width_mult=0.25, depth_mult=0.25, embed_dim=16, hidden=(32, 16)),
)


def _images(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
    return (
        rng.integers(0, 256, (n, 64, 128, 3), dtype=np.uint8),
        rng.integers(0, 256, (n, 64, 128, 3), dtype=np.uint8),
    )


@pytest.fixture(scope="module")
def tiny_ensemble() -> DeepEnsemble:
    torch.manual_seed(0)
    return DeepEnsemble(
        EnsembleSpec(paths=TINY, camera={"width_px": 128}), calibration_scores=np.array([2.0, 1.0])
    )


@pytest.mark.parametrize("stereo", ["stacked", "siamese"])
@pytest.mark.parametrize("backbone", ["mobilenet_v2", "mobilenet_v3", "efficientnet"])
def test_path_shapes_and_positive_variance(backbone: str, stereo: str) -> None:
    spec = EnsembleSpec(
        paths=(PathSpec(backbone, width_mult=0.25, depth_mult=0.25, stereo=stereo, embed_dim=16),)
    )
    ens = DeepEnsemble(spec)
    left, right = _images(np.random.default_rng(1), 3)
    mu, var = ens.predict_paths(left, right)
    assert mu.shape == (3, 1) and var.shape == (3, 1)
    assert mu.dtype == np.float64 and np.all(np.isfinite(mu))
    assert np.all(var > 0)
    # the head reads [z_l, z_r] in the siamese form, one embedding of the 6-channel pair in the stacked form
    path = ens.path_modules[0]
    assert path.head.linears[0].in_features == 16 * (2 if stereo == "siamese" else 1)


def test_estimate_is_the_mixture_of_the_paths(tiny_ensemble: DeepEnsemble) -> None:
    left, right = _images(np.random.default_rng(2), 4)
    mus, vars_ = tiny_ensemble.predict_paths(left, right)
    mu, var = tiny_ensemble.estimate(left, right)
    assert mus.shape == (4, 3)
    np.testing.assert_allclose(mu, mus.mean(axis=1))
    np.testing.assert_allclose(var, (vars_ + mus**2).mean(axis=1) - mu**2, rtol=1e-10)
    assert isinstance(tiny_ensemble, HeadwayEstimator)
    np.testing.assert_array_equal(tiny_ensemble.calibration_scores, [1.0, 2.0])


def test_forward_tensors_is_differentiable_and_matches_predict(tiny_ensemble: DeepEnsemble) -> None:
    left, right = _images(np.random.default_rng(3), 2)
    lt, rt = tiny_ensemble.preprocess(left, right)
    lt.requires_grad_(True)
    mu_p, var_p = tiny_ensemble.forward_tensors(lt, rt)
    mu_p.sum().backward()
    assert lt.grad is not None and torch.any(lt.grad != 0)
    mus, _ = tiny_ensemble.predict_paths(left, right)
    np.testing.assert_allclose(mu_p.detach().double().numpy(), mus, rtol=1e-5, atol=1e-4)


def test_mixture_by_hand() -> None:
    mu = np.array([[10.0, 12.0, 14.0]])
    var = np.array([[1.0, 4.0, 1.0]])
    m, v = mixture(mu, var)
    # mean 12; E[var] = 2; spread of the means = (4 + 0 + 4) / 3
    assert m[0] == pytest.approx(12.0)
    assert v[0] == pytest.approx(2.0 + 8.0 / 3.0)


def test_nll_matches_torch_gaussian_nll_up_to_constants() -> None:
    g = torch.Generator().manual_seed(0)
    mu, target = torch.randn(50, generator=g), torch.randn(50, generator=g)
    var = torch.rand(50, generator=g) + 0.1
    ref = torch.nn.GaussianNLLLoss(full=False, eps=1e-12, reduction="mean")(mu, target, var)
    # torch's loss is 0.5 * (log var + (d - mu)^2 / var); eq. 6 drops the 0.5
    assert float(gaussian_nll(mu, var, target)) == pytest.approx(2.0 * float(ref), rel=1e-6)


def test_bad_inputs_are_refused(tiny_ensemble: DeepEnsemble) -> None:
    left, right = _images(np.random.default_rng(4), 2)
    with pytest.raises(ValueError, match="left batch must be uint8"):
        tiny_ensemble.estimate(left.astype(np.float32), right)
    with pytest.raises(ValueError, match="batch sizes differ"):
        tiny_ensemble.estimate(left, right[:1])
    with pytest.raises(ValueError, match="PathSpec.backbone"):
        PathSpec("resnet50")
    with pytest.raises(ValueError, match="PathSpec.stereo"):
        PathSpec("mobilenet_v2", stereo="mono")


def test_pruning_removes_half_of_the_remaining_weights_each_iteration() -> None:
    torch.manual_seed(0)
    head = MLPHead(40, (32, 16))
    masks = init_masks(head)
    assert prunable(head) == [True, True, False]  # the 16 -> 2 output layer stays dense
    remaining = [w.numel() for w in head_weights(head)]
    for _ in range(6):
        before = [w.detach().clone() for w in head_weights(head)]
        masks = prune_step(head, masks, 0.5)
        alive = [int(m.sum()) for m in masks]
        assert alive[:2] == [r - r // 2 for r in remaining[:2]]
        assert alive[2] == head.linears[2].weight.numel()
        assert [int((w != 0).sum()) for w in head_weights(head)][:2] == alive[:2]
        # in each pruned layer the removed weights are the smallest magnitudes among those alive before
        for b, m in list(zip(before, masks))[:2]:
            removed = b[(b != 0) & ~m].abs()
            assert float(removed.max()) <= float(b[m].abs().min())
        remaining = alive
    assert sum(remaining[:2]) == 1280 // 64 + 512 // 64


def test_sparse_round_trip_is_exact_and_smaller() -> None:
    torch.manual_seed(1)
    head = MLPHead(300, (64, 16))
    masks = init_masks(head)
    for _ in range(3):
        masks = prune_step(head, masks, 0.5)
    w = head.linears[0].weight.detach()
    parts = to_csr(w)
    assert parts["csr_cols"].dtype == torch.int16
    assert torch.equal(from_csr(parts), w)
    state = head.state_dict()
    sparse = sparsify_state_dict(state, prefix="")
    dense = densify_state_dict(sparse)
    assert set(dense) == set(state)
    for k in state:
        assert torch.equal(dense[k], state[k])
    nbytes = sum(t.numel() * t.element_size() for t in sparse.values())
    assert nbytes < sum(t.numel() * t.element_size() for t in state.values()) / 3


def test_save_load_round_trip_and_checksum_failure(tmp_path, tiny_ensemble: DeepEnsemble) -> None:
    doc = save_ensemble(tiny_ensemble, tmp_path / "w", sparse_heads=True, card={"note": "test"})
    assert set(doc["files"]) == {
        "path0_mobilenet_v2.pt",
        "path1_mobilenet_v3.pt",
        "path2_efficientnet.pt",
        "calibration_scores.npy",
    }
    loaded = load_ensemble(tmp_path / "w")
    left, right = _images(np.random.default_rng(5), 3)
    a, b = tiny_ensemble.estimate(left, right), loaded.estimate(left, right)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    np.testing.assert_array_equal(loaded.calibration_scores, tiny_ensemble.calibration_scores)
    assert loaded.camera == {"width_px": 128}
    assert read_card(tmp_path / "w")["note"] == "test"
    # flip one byte of a weight file: the checksum must catch it
    f = tmp_path / "w" / "path1_mobilenet_v3.pt"
    raw = bytearray(f.read_bytes())
    raw[len(raw) // 2] ^= 0xFF
    f.write_bytes(bytes(raw))
    with pytest.raises(WeightsError, match="path1_mobilenet_v3.pt: sha256 .* corrupt"):
        load_ensemble(tmp_path / "w")
    (tmp_path / "w" / "path1_mobilenet_v3.pt").unlink()
    with pytest.raises(WeightsError, match="missing"):
        load_ensemble(tmp_path / "w")
    with pytest.raises(WeightsError, match="no model card"):
        load_ensemble(tmp_path / "nowhere")


def test_training_resumes_exactly_from_an_epoch_checkpoint(tmp_path) -> None:
    rng = np.random.default_rng(6)
    left, right = _images(rng, 48)
    data = StereoSplit(left, right, rng.uniform(2, 70, 48))
    spec = EnsembleSpec(paths=TINY[:1])
    prof = replace(get_profile("quick"), paths=TINY[:1], epochs=(2,), batch_size=16, warmup_steps=2)

    def fresh() -> torch.nn.Module:
        torch.manual_seed(0)
        return DeepEnsemble(spec).path_modules[0]

    full = fresh()
    h_full = train_path(full, 0, data, spec, prof, 2, seed=3, work_dir=tmp_path / "a")

    class Stop(Exception):
        pass

    def stop_in_second_epoch(stage: str, done: int, total: int, info: dict) -> None:
        if done == total // 2 + 1:  # the epoch-1 checkpoint is on disk, epoch 2 has begun
            raise Stop

    with pytest.raises(Stop):
        train_path(
            fresh(), 0, data, spec, prof, 2, seed=3, work_dir=tmp_path / "c", progress=stop_in_second_epoch
        )
    assert torch.load(tmp_path / "c" / "ckpt_path0_mobilenet_v2.pt", weights_only=True)["epoch"] == 1
    resumed = fresh()
    h_res = train_path(resumed, 0, data, spec, prof, 2, seed=3, work_dir=tmp_path / "c", resume=True)
    assert [h["loss"] for h in h_res] == pytest.approx([h["loss"] for h in h_full], rel=1e-5)
    for p, q in zip(full.parameters(), resumed.parameters()):
        torch.testing.assert_close(p, q, rtol=1e-5, atol=1e-6)


def test_time_budget_anneals_and_stops_a_path_and_the_budget_file_overrides_it(tmp_path) -> None:
    from perception.ensemble.train import BUDGET_FILE, _lr_at

    rng = np.random.default_rng(8)
    left, right = _images(rng, 32)
    data = StereoSplit(left, right, rng.uniform(2, 70, 32))
    spec = EnsembleSpec(paths=TINY[:1])
    prof = replace(get_profile("quick"), paths=TINY[:1], epochs=(500,), batch_size=16, time_budget_s=3600.0)
    # the schedule runs on max(step fraction, time fraction): at the end of the budget the rate is zero
    assert _lr_at(50, 10_000, prof, time_frac=1.0) == pytest.approx(0.0, abs=1e-12)
    assert _lr_at(50, 10_000, prof, time_frac=0.5) == pytest.approx(0.5 * prof.lr, rel=0.02)
    work = tmp_path / "w"
    work.mkdir()
    (work / BUDGET_FILE).write_text("1.5\n")  # a running training given less time than its profile said
    torch.manual_seed(0)
    path = DeepEnsemble(spec).path_modules[0]
    t0 = time.perf_counter()
    hist = train_path(path, 0, data, spec, prof, 500, seed=1, work_dir=work)
    assert time.perf_counter() - t0 < 60.0 and len(hist) < 500
    state = torch.load(work / "ckpt_path0_mobilenet_v2.pt", weights_only=True)
    assert state["stopped_by_budget"] and state["epoch"] == 500 and state["elapsed_s"] >= 1.5
    with pytest.raises(ValueError, match="time_budget_s"):
        replace(prof, time_budget_s=0.0)


def test_fit_ensemble_end_to_end_on_random_images(tmp_path) -> None:
    rng = np.random.default_rng(7)

    def split(n: int) -> StereoSplit:
        left, right = _images(rng, n)
        return StereoSplit(left, right, rng.uniform(2, 70, n))

    prof = replace(get_profile("quick"), paths=TINY, epochs=(1, 1, 1), batch_size=16, prune_iterations=2)
    res = fit_ensemble(prof, split(48), split(40), split(24), tmp_path / "weights", seed=1)
    rep = res.report
    assert len(rep["pruning"]["records"]) == 3 * 3  # dense + 2 iterations, per path
    assert len(res.ensemble.calibration_scores) == 40
    assert np.all(np.diff(res.ensemble.calibration_scores) >= 0)
    card = json.loads((tmp_path / "weights" / "model_card.json").read_text())
    assert card["training"]["profile"]["name"] == "quick"
    loaded = load_ensemble(tmp_path / "weights")
    np.testing.assert_allclose(loaded.calibration_scores, res.ensemble.calibration_scores)
    # the dense variant: same backbones, the heads from before pruning (4x the nonzeros after 2 x 50 %)
    dense = load_ensemble(tmp_path / "weights", variant="dense")
    for p, q in zip(loaded.path_modules, dense.path_modules):
        nz_p = sum(int((w != 0).sum()) for w in head_weights(p.head)[:-1])
        nz_q = sum(int((w != 0).sum()) for w in head_weights(q.head)[:-1])
        assert nz_q == sum(w.numel() for w in head_weights(q.head)[:-1])
        assert nz_p == nz_q // 4
    with pytest.raises(ValueError, match="variant"):
        load_ensemble(tmp_path / "weights", variant="sparse")


def test_shipped_weights_load_and_give_finite_estimates() -> None:
    assert (SHIPPED_DIR / "model_card.json").is_file()
    ens = load_ensemble()
    h, w = ens.spec.image_hw
    left, right = _images(np.random.default_rng(8), 2)
    mu, var = ens.estimate(left[:, :h, :w], right[:, :h, :w])
    assert np.all(np.isfinite(mu)) and np.all(var > 0)
    assert len(ens.calibration_scores) >= 1000
    assert np.all(np.diff(ens.calibration_scores) >= 0)
    assert ens.camera["width_px"] == w and ens.camera["height_px"] == h


def test_folding_batchnorm_keeps_the_outputs() -> None:
    torch.manual_seed(3)
    ens = DeepEnsemble(EnsembleSpec(paths=TINY))
    ens.train()
    with torch.no_grad():  # non-trivial running statistics
        x = torch.randn(8, 3, 64, 128)
        ens.forward_tensors(x, x + 0.5)
    ens.eval()
    left, right = _images(np.random.default_rng(9), 3)
    before = ens.estimate(left, right)
    n_bn = sum(isinstance(m, torch.nn.BatchNorm2d) for m in ens.modules())
    ens.fold_batchnorm()
    assert n_bn > 0 and not any(isinstance(m, torch.nn.BatchNorm2d) for m in ens.modules())
    after = ens.estimate(left, right)
    np.testing.assert_allclose(after[0], before[0], rtol=1e-4, atol=1e-3)
    np.testing.assert_allclose(after[1], before[1], rtol=1e-3)
    with pytest.raises(RuntimeError, match="folded"):
        ens.train()


def test_train_command_refuses_bad_arguments(capsys) -> None:
    from cosim.cli import main

    assert main(["train", "--profile", "huge"]) == 2
    out, err = capsys.readouterr()
    assert err.startswith("error: ") and "unknown training profile 'huge'" in err and out == ""
    assert main(["train", "--threads", "0"]) == 2
    out, err = capsys.readouterr()
    assert err.startswith("error: --threads must be >= 1") and out == ""


def test_ship_copies_verified_weights(tmp_path, monkeypatch, tiny_ensemble: DeepEnsemble) -> None:
    import perception.ensemble.io as io
    from cosim.training import ship

    save_ensemble(tiny_ensemble, tmp_path / "w")
    (tmp_path / "w" / "model_card.md").write_text("# card\n")
    monkeypatch.setattr(io, "SHIPPED_DIR", tmp_path / "ship")
    assert ship(tmp_path / "w") == tmp_path / "ship"
    assert (tmp_path / "ship" / "model_card.md").is_file()
    np.testing.assert_array_equal(load_ensemble(tmp_path / "ship").calibration_scores, [1.0, 2.0])
    (tmp_path / "w" / "calibration_scores.npy").write_bytes(b"junk")
    with pytest.raises(WeightsError, match="calibration_scores.npy: sha256"):
        ship(tmp_path / "w")
