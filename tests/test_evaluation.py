"""Evaluation metrics against hand computations; FGSM on a tiny model."""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import SavedFigures, ink_fraction, line_data, png_pixels
from scipy import stats

from perception import evaluation as ev


# ------------------------------------------------------------------------------------------------ mixture
def test_mixture_matches_eq7_by_hand() -> None:
    mu_p = np.array([[1.0, 3.0, 5.0], [10.0, 10.0, 10.0]])
    var_p = np.array([[1.0, 2.0, 3.0], [4.0, 4.0, 4.0]])
    mu, var = ev.mixture(mu_p, var_p)
    # Row 0: mean 3; eq. 7: (1+1 + 2+9 + 3+25)/3 - 9 = 41/3 - 9 = 14/3.
    np.testing.assert_allclose(mu, [3.0, 10.0])
    np.testing.assert_allclose(var, [14.0 / 3.0, 4.0])
    mt, vt = ev.mixture_torch(torch.tensor(mu_p), torch.tensor(var_p))
    np.testing.assert_allclose(mt.numpy(), mu)
    np.testing.assert_allclose(vt.numpy(), var)


def test_mixture_rejects_mismatched_shapes() -> None:
    with pytest.raises(ValueError, match=r"mu_paths and var_paths must both be \(B, m\)"):
        ev.mixture(np.zeros((3, 2)), np.ones((3, 3)))


# ------------------------------------------------------------------------------------------------------ MAE
def test_mae_by_bin_hand_computed() -> None:
    d = np.array([2.0, 9.9, 10.0, 19.0, 25.0, 60.0, 70.0])
    mu = np.array([3.0, 9.9, 12.0, 18.0, 20.0, 57.0, 40.0])
    bins = ev.mae_by_bin(mu, d)
    assert [b.label for b in bins] == ["0-10 m", "10-20 m", "20-40 m", "40-60 m"]
    assert [b.n for b in bins] == [2, 2, 1, 1]  # 70 m (free road) is in no bin; 60 m is in the top bin
    np.testing.assert_allclose([b.mae_m for b in bins], [0.5, 1.5, 5.0, 3.0])
    assert ev.mae(mu, d) == pytest.approx((1 + 0 + 2 + 1 + 5 + 3 + 30) / 7)


def test_mae_by_bin_empty_bin_is_nan_and_target_bins() -> None:
    d = np.array([1.0, 2.0, 21.0])
    mu = np.array([0.0, 2.5, 21.0])
    bins = ev.mae_by_bin(mu, d, ev.TARGET_BINS_M)
    assert [b.n for b in bins] == [1, 1, 0]  # 1 m is below the 2-20 m target bin
    assert bins[0].mae_m == pytest.approx(0.5)
    assert bins[1].mae_m == 0.0
    assert math.isnan(bins[2].mae_m)


def test_mae_validation_names_the_argument() -> None:
    with pytest.raises(ValueError, match="same length"):
        ev.mae(np.zeros(3), np.zeros(4))
    with pytest.raises(ValueError, match="mu must be one-dimensional"):
        ev.mae(np.zeros((2, 2)), np.zeros(4))
    with pytest.raises(ValueError, match=r"bin \(10.0, 5.0\) must have hi > lo"):
        ev.mae_by_bin(np.zeros(2), np.zeros(2), ((10.0, 5.0),))


# ------------------------------------------------------------------------------------------------ intervals
def test_interval_stats_hand_computed() -> None:
    scores = np.arange(1.0, 10.0)  # 1..9, n = 9
    # level 0.8: k = ceil(10 * 0.8) = 8 -> q = 8; level 0.9: k = 9 -> q = 9; level 0.95: k = 10 > 9 -> inf.
    mu = np.array([10.0, 10.0, 10.0, 10.0])
    sigma = np.array([1.0, 1.0, 0.5, 2.0])
    d = np.array([17.0, 18.5, 14.0, 30.0])  # scores 7, 8.5, 8, 10
    out = ev.interval_stats(mu, sigma, d, scores[::-1], levels=(0.8, 0.9, 0.95))  # unsorted on purpose
    assert [s.q for s in out] == [8.0, 9.0, math.inf]
    assert [s.n_covered for s in out] == [2, 3, 4]
    assert [s.coverage for s in out] == [0.5, 0.75, 1.0]
    assert out[0].mean_width_m == pytest.approx(2 * 8 * np.mean(sigma))
    assert out[1].median_width_m == pytest.approx(2 * 9 * 1.0)


def test_interval_stats_validation() -> None:
    with pytest.raises(ValueError, match="sigma must be finite and > 0"):
        ev.interval_stats([1.0], [0.0], [1.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="coverage level must be in"):
        ev.interval_stats([1.0], [1.0], [1.0], [1.0, 2.0], levels=(1.2,))
    with pytest.raises(ValueError, match="calibration_scores must not be empty"):
        ev.interval_stats([1.0], [1.0], [1.0], [])


def test_required_interval_hand_computed() -> None:
    mu = np.zeros(10)
    sigma = np.full(10, 2.0)
    d = np.arange(1.0, 11.0)  # |err| = 1..10, scores 0.5..5
    out = ev.required_interval(mu, sigma, d, levels=(0.8, 0.95))
    # 80 % of 10 points: the 8th smallest; 95 %: ceil(9.5) = 10th.
    assert out[0].q_needed == pytest.approx(4.0)
    assert out[0].halfwidth_abs_m == pytest.approx(8.0)
    assert out[0].mean_width_m == pytest.approx(16.0)
    assert out[1].q_needed == pytest.approx(5.0)
    # The interval it returns really reaches the coverage, and a smaller one does not.
    cover = np.mean(np.abs(d - mu) <= out[0].q_needed * sigma)
    assert cover >= 0.8 > np.mean(np.abs(d - mu) < out[0].q_needed * sigma)


def test_conditional_coverage_by_group_hand_computed() -> None:
    scores = np.arange(1.0, 10.0)  # q(0.2) = 8
    mu = np.zeros(6)
    sigma = np.ones(6)
    d = np.array([1.0, 9.0, 2.0, 3.0, 10.0, 7.0])  # covered at q = 8: yes, no, yes, yes, no, yes
    groups = {
        "a": np.array([1, 1, 0, 0, 0, 0], bool),
        "b": np.array([0, 0, 1, 1, 1, 1], bool),
        "none": np.zeros(6, bool),
    }
    out = ev.conditional_coverage(mu, sigma, d, scores, groups, levels=(0.8,))
    assert set(out) == {"a", "b"}  # empty groups are left out
    assert out["a"][0].coverage == 0.5 and out["b"][0].coverage == 0.75
    with pytest.raises(ValueError, match="group 'x': mask must have shape"):
        ev.conditional_coverage(mu, sigma, d, scores, {"x": np.ones(3, bool)})


def test_evaluate_predictions_structure_and_values() -> None:
    rng = np.random.default_rng(0)
    d = rng.uniform(2, 60, 200)
    mu_p = d[:, None] + rng.normal(0, 1, (200, 3))
    var_p = np.ones((200, 3))
    res = ev.evaluate_predictions(mu_p, var_p, d, rng.normal(0, 1, 500) ** 2, ["a", "b", "c"])
    assert set(res["paths"]) == {"a", "b", "c"}
    assert res["paths"]["b"]["mae_m"] == pytest.approx(np.mean(np.abs(mu_p[:, 1] - d)))
    mu, _ = ev.mixture(mu_p, var_p)
    assert res["ensemble"]["mae_m"] == pytest.approx(np.mean(np.abs(mu - d)))
    assert [i["level"] for i in res["ensemble"]["intervals"]] == list(ev.COVERAGE_LEVELS)
    with pytest.raises(ValueError, match="path_names has 2 names for 3 paths"):
        ev.evaluate_predictions(mu_p, var_p, d, [1.0], ["a", "b"])


# ---------------------------------------------------------------------------------------------- coverage test
@pytest.mark.parametrize(
    ("n_covered", "n_test", "n_cal", "level"), [(80, 100, 50, 0.8), (430, 500, 300, 0.9)]
)
def test_coverage_test_matches_scipy_betabinom(n_covered: int, n_test: int, n_cal: int, level: float) -> None:
    k = math.ceil((n_cal + 1) * level)
    law = stats.betabinom(n_test, k, n_cal + 1 - k)
    t = ev.coverage_test(n_covered, n_test, n_cal, level)
    assert t.p_low == pytest.approx(law.cdf(n_covered), rel=1e-9)
    assert t.p_high == pytest.approx(law.sf(n_covered - 1), rel=1e-9)


def test_coverage_test_rejects_low_coverage_and_bad_inputs() -> None:
    assert ev.coverage_test(800, 1000, 1000, 0.9).p_low < 1e-6
    assert ev.coverage_test(900, 1000, 1000, 0.9).p_low > 0.3
    with pytest.raises(ValueError, match="too small for level"):
        ev.coverage_test(5, 10, 5, 0.95)
    with pytest.raises(ValueError, match=r"n_covered must be in \[0, n_test=10\]"):
        ev.coverage_test(11, 10, 100, 0.9)


def test_coverage_test_has_its_nominal_size() -> None:
    # Exchangeable Gaussian scores: a 5 % test must reject about 5 % of repeated splits, not 0 % or 30 %.
    rng = np.random.default_rng(1)
    n_cal, n_test, level = 200, 200, 0.9
    rejects = 0
    for _ in range(400):
        cal = np.abs(rng.normal(size=n_cal))
        test = np.abs(rng.normal(size=n_test))
        q = np.sort(cal)[math.ceil((n_cal + 1) * level) - 1]
        rejects += ev.coverage_test(int(np.sum(test <= q)), n_test, n_cal, level).p_low < 0.05
    assert 0.02 < rejects / 400 < 0.09


# ------------------------------------------------------------------------------------------------------ FGSM
class TinyStereo(torch.nn.Module):
    """Two-path toy model in the DeepEnsemble's forward_tensors form: (mu (B, 2), var (B, 2))."""

    def __init__(self) -> None:
        super().__init__()
        torch.manual_seed(0)
        self.conv = torch.nn.Conv2d(6, 4, 3, padding=1)
        self.lin = torch.nn.Linear(4, 4)

    def forward(self, left: torch.Tensor, right: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        z = torch.relu(self.conv(torch.cat([left, right], dim=1))).mean(dim=(2, 3))
        out = self.lin(z)
        return 20.0 + 10.0 * out[:, :2], 1e-3 + torch.nn.functional.softplus(out[:, 2:])


def _tiny_batch(n: int = 8) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(3)
    return torch.rand(n, 3, 8, 16, generator=g), torch.rand(n, 3, 8, 16, generator=g), torch.full((n,), 25.0)


@pytest.mark.parametrize("objective", ["mixture", "paths"])
def test_fgsm_increases_the_loss_within_the_epsilon_box(objective: str) -> None:
    model = TinyStereo()
    left, right, d = _tiny_batch()

    def loss(lt: torch.Tensor, rt: torch.Tensor) -> float:
        with torch.no_grad():
            mu_p, var_p = model(lt, rt)
            if objective == "mixture":
                mu, var = ev.mixture_torch(mu_p, var_p)
                return float(ev.gaussian_nll(d, mu, var).sum())
            return float(ev.gaussian_nll(d[:, None], mu_p, var_p).sum())

    base = loss(left, right)
    for eps in (1 / 255, 4 / 255):
        al, ar = ev.fgsm_perturb(model, left, right, d, eps, objective)  # type: ignore[arg-type]
        assert loss(al, ar) > base
        for adv, x in ((al, left), (ar, right)):
            assert float((adv - x).abs().max()) <= eps + 1e-6
            assert float(adv.min()) >= 0.0 and float(adv.max()) <= 1.0
            assert float((adv - x).abs().mean()) > 0.5 * eps  # both images are attacked
    assert all(p.grad is None for p in model.parameters())


def test_fgsm_attacking_only_one_image_is_weaker_than_both() -> None:
    # Sanity of "both images": the loss gain from the attack on both exceeds that from either alone.
    model = TinyStereo()
    left, right, d = _tiny_batch(16)
    eps = 2 / 255
    al, ar = ev.fgsm_perturb(model, left, right, d, eps)

    def nll(lt: torch.Tensor, rt: torch.Tensor) -> float:
        with torch.no_grad():
            return float(ev.gaussian_nll(d, *ev.mixture_torch(*model(lt, rt))).sum())

    both = nll(al, ar)
    assert both > nll(al, right) and both > nll(left, ar)


def test_fgsm_epsilon_zero_is_identity_and_validation() -> None:
    model = TinyStereo()
    left, right, d = _tiny_batch()
    al, ar = ev.fgsm_perturb(model, left, right, d, 0.0)
    assert torch.equal(al, left) and torch.equal(ar, right)
    with pytest.raises(ValueError, match="images must be scaled to"):
        ev.fgsm_perturb(model, left * 255, right, d, 0.01)
    with pytest.raises(ValueError, match="objective must be"):
        ev.fgsm_perturb(model, left, right, d, 0.01, "sum")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="epsilon must be finite and >= 0"):
        ev.fgsm_perturb(model, left, right, d, -0.1)


def test_unit_forward_undoes_the_model_normalisation() -> None:
    model = TinyStereo()
    left, right, _ = _tiny_batch()
    mean, std = 0.45, 0.25
    wrapped = ev.unit_forward(model, mean, std)
    a = wrapped(left, right)
    b = model((left - mean) / std, (right - mean) / std)
    torch.testing.assert_close(a, b)
    u8 = np.zeros((2, 8, 16, 3), dtype=np.uint8)
    u8[1] = 255
    t = ev.to_unit_tensor(u8)
    assert t.shape == (2, 3, 8, 16) and float(t[0].max()) == 0.0 and float(t[1].min()) == 1.0
    with pytest.raises(ValueError, match="pixel_std must be > 0"):
        ev.unit_forward(model, 0.5, 0.0)


def test_fgsm_sweep_degrades_and_counts_progress() -> None:
    model = TinyStereo()
    left, right, d = _tiny_batch(12)
    with torch.no_grad():
        mu0, var0 = ev.mixture(*(t.double().numpy() for t in model(left, right)))
    cal = np.abs(d.numpy() - mu0) / np.sqrt(var0)  # calibrated on the clean set itself
    done: list[int] = []
    recs = ev.fgsm_sweep(
        model, left, right, d.numpy(), cal, (0.0, 8 / 255), batch_size=5, progress=done.append
    )
    assert done == [5, 5, 2, 5, 5, 2]
    assert recs[0].mae_m == pytest.approx(float(np.mean(np.abs(mu0 - d.numpy()))), rel=1e-6)
    assert recs[0].intervals[-1].coverage >= 0.95  # clean set = calibration set
    assert recs[1].mean_nll > recs[0].mean_nll


# --------------------------------------------------------------------------------- the evaluate command
def _tiny_model_dir(tmp_path: Path) -> tuple[Path, Path]:
    """A small untrained ensemble saved like a training run: pruned-format weights + dense checkpoints."""
    from cosim.dataset import generate_scenes
    from cosim.render import CameraSpec
    from perception.ensemble import DeepEnsemble, EnsembleSpec, PathSpec, save_ensemble

    torch.manual_seed(0)
    paths = tuple(
        PathSpec(b, width_mult=0.1, depth_mult=0.1, embed_dim=8, hidden=(16, 8))
        for b in ("mobilenet_v2", "mobilenet_v3", "efficientnet")
    )
    ens = DeepEnsemble(EnsembleSpec(paths=paths, camera=asdict(CameraSpec())))
    ckpt = tmp_path / "checkpoints"
    ckpt.mkdir()
    for i, (p, spec) in enumerate(zip(ens.path_modules, paths)):
        torch.save({"model": p.state_dict(), "epoch": 1}, ckpt / f"ckpt_path{i}_{spec.name}.pt")
    cal = generate_scenes(60, seed=21)
    left, right = cal.render()
    ens.set_calibration_scores(ens.scores(left, right, cal.headway_m))
    model = tmp_path / "model"
    save_ensemble(ens, model, sparse_heads=True)
    return model, ckpt


def test_evaluate_command_runs_on_a_tiny_set_and_its_numbers_are_right(
    tmp_path: Path, saved_figures: SavedFigures
) -> None:
    from cosim import evaluation as cmd
    from cosim.dataset import generate_scenes
    from cosim.evaluation.scenes import scene_seed
    from perception.ensemble import load_ensemble

    model, ckpt = _tiny_model_dir(tmp_path)
    out = tmp_path / "eval"
    settings = cmd.EvaluationSettings(
        n_test=40,
        n_ood=12,
        n_fgsm=6,
        n_trajectory=10,
        epsilons=(0.0, 4 / 255),
        ood_intensities=(1.0,),
        batch_size=64,
        latency_reps=0,
    )
    res = cmd.run_evaluation(model, out, settings, seed=3, progress=False)
    assert res["dense_dir"] == str(ckpt)  # found next to the model, as fit_ensemble leaves it
    assert not (out / "fig3_pruning.png").exists()  # the tiny model has no pruning report
    doc = json.loads(
        (out / "results.json").read_text(), parse_constant=lambda c: pytest.fail(f"non-JSON {c}")
    )
    assert set(doc["ood"]) == {"clear", "rain 1", "night 1", "unseen lead"}
    assert [r["epsilon"] for r in doc["fgsm"]["records"]] == [0.0, 4 / 255]
    assert set(doc["trajectory"]) == {"before pruning", "after pruning"}
    assert set(doc["ood_dense"]) == set(doc["ood"]) and len(doc["fgsm_dense"]["records"]) == 2
    assert set(doc["figures"].values()) == {
        "fig4_trajectory.png",
        "fig5_fgsm.png",
        "fig6_ood.png",
        "fig5_fgsm_dense.png",
        "fig6_ood_dense.png",
    }

    # The figures draw these results (read from the matplotlib objects), and the PNGs decode with ink on them.
    for name in doc["figures"].values():
        assert ink_fraction(png_pixels(out / name)) > 0.02, name
    traj = np.load(out / "trajectory.npz")
    fig4 = saved_figures.panels("fig4_trajectory.png")
    assert len(fig4) == 6  # (paths, ensemble, error) x (before, after pruning)
    for ax in fig4[:2]:
        np.testing.assert_allclose(line_data(ax, "ground truth $d_k$")[1], traj["headway_m"])
    mu_after, _ = ev.mixture(traj["mu_paths_1"], traj["var_paths_1"])
    np.testing.assert_allclose(line_data(fig4[4], "ensemble $\\mu_k$")[1], mu_after)
    fig5 = saved_figures.panels("fig5_fgsm.png")
    assert len(fig5) == 4 + 3  # clean and attacked left/right images, then coverage / width / size needed
    recs = doc["fgsm"]["records"]
    for j, lv in enumerate((0.8, 0.9, 0.95)):
        cov = line_data(fig5[4], f"$1-\\alpha$={lv:g}")[1]
        np.testing.assert_allclose(cov, [r["intervals"][j]["coverage"] for r in recs])
    fig6 = saved_figures.panels("fig6_ood.png")
    assert len(fig6) == 4 * 2 + 3  # per condition an image and a scatter; coverage, width and MAE bars
    mae_bars = [p.get_height() for p in fig6[-1].patches]
    np.testing.assert_allclose(mae_bars, [doc["ood"][c]["ensemble"]["mae_m"] for c in doc["ood"]])

    # Recompute the in-distribution numbers independently from the same scene draw.
    scenes = generate_scenes(40, seed=scene_seed(3, 1))
    left, right = scenes.render()
    ens = load_ensemble(model)
    mu, var = ens.estimate(left, right)
    got = doc["in_distribution"]["pruned"]["ensemble"]
    assert got["mae_m"] == pytest.approx(float(np.mean(np.abs(mu - scenes.headway_m))), rel=1e-6)
    q = np.sort(ens.calibration_scores)[math.ceil(61 * 0.9) - 1]
    cov = float(np.mean(np.abs(mu - scenes.headway_m) <= q * np.sqrt(var)))
    assert next(s for s in got["intervals"] if s["level"] == 0.9)["coverage"] == pytest.approx(cov)
    # Untrained dense and "pruned" weights are the same here: the two variants must agree.
    assert doc["in_distribution"]["dense"]["ensemble"]["mae_m"] == pytest.approx(got["mae_m"], rel=1e-5)
    cond = got["conditional"]
    assert sum(st[0]["n"] for k, st in cond.items() if k.startswith(("lead", "free"))) == 40  # a partition
    md = (out / "results.md").read_text()
    assert "### FGSM on both images" in md and "| unseen lead |" in md


def test_evaluate_cli_refuses_a_missing_model_without_a_traceback(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from cosim.cli import main

    empty = tmp_path / "nope"
    empty.mkdir()
    argv = ["evaluate", "--model", str(empty), "--out", str(tmp_path / "o"), "--quick", "--no-progress"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "no model card" in err and "Traceback" not in err


def test_results_json_writes_non_finite_numbers_as_null(tmp_path: Path) -> None:
    # An interval level whose quantile is infinite with the model's 60 scores: `q` is null in results.json.
    from perception.jsonio import read_json, write_json

    stats = ev.interval_stats(np.zeros(3), np.ones(3), np.zeros(3), np.arange(1.0, 61.0), (0.99,))
    assert math.isinf(stats[0].q)
    write_json(tmp_path / "r.json", {"intervals": stats})
    assert read_json(tmp_path / "r.json")["intervals"][0]["q"] is None


def test_trajectory_scenes_sweep_and_clear_lane() -> None:
    from cosim.dataset import generate_scenes
    from cosim.evaluation.scenes import trajectory_scenes

    scenes = generate_scenes(30, seed=4, networks=("highway",))
    traj = trajectory_scenes(scenes, 21)
    assert traj.headway_m[0] == pytest.approx(5.0) and traj.headway_m[10] == pytest.approx(60.0)
    assert traj.headway_m[-1] == pytest.approx(5.0)
    ego = traj.ego[0]
    # Lead rear bumper minus ego front bumper along the heading equals the headway.
    gap = (traj.lead[:, 0] - ego[0]) * math.cos(ego[2]) + (traj.lead[:, 1] - ego[1]) * math.sin(ego[2])
    np.testing.assert_allclose(gap - 0.5 * ego[3] - 0.5 * traj.lead[:, 3], traj.headway_m, atol=1e-9)
    n = int(traj.others_n[0])
    rel = traj.others[0, :n, :2] - ego[:2]
    lat = -rel[:, 0] * math.sin(ego[2]) + rel[:, 1] * math.cos(ego[2])
    fwd = rel[:, 0] * math.cos(ego[2]) + rel[:, 1] * math.sin(ego[2])
    assert not np.any((np.abs(lat) < 2.5) & (fwd > 0) & (fwd < 80.0))  # nothing between ego and lead
    assert len(set(traj.seed.tolist())) == 21


def test_evaluate_uses_the_dense_heads_shipped_with_the_weights(tmp_path: Path) -> None:
    from cosim import evaluation as cmd
    from perception.ensemble import load_ensemble, save_ensemble

    model, _ = _tiny_model_dir(tmp_path)
    ens = load_ensemble(model, fold_bn=False)
    dense_heads = []
    for p in ens.path_modules:  # "dense" heads that differ from the stored ones
        dense_heads.append({k: v + 0.05 for k, v in p.head.state_dict().items()})
    shipped = tmp_path / "shipped"
    save_ensemble(ens, shipped, sparse_heads=True, dense_heads=dense_heads)
    settings = cmd.EvaluationSettings(
        n_test=24,
        n_ood=6,
        n_fgsm=4,
        n_trajectory=6,
        epsilons=(0.0,),
        ood_intensities=(1.0,),
        both_variants=False,
        latency_reps=0,
    )
    res = cmd.run_evaluation(shipped, tmp_path / "eval", settings, seed=5, progress=False)
    assert res["dense_dir"].endswith("dense_heads.pt")  # preferred over the checkpoints folder next to it
    ind = res["in_distribution"]
    assert ind["dense"]["ensemble"]["mae_m"] != pytest.approx(ind["pruned"]["ensemble"]["mae_m"], rel=1e-6)
    assert "fgsm_dense" not in res
