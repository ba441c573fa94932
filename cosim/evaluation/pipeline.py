"""The evaluation pipeline: render fresh test sets, run the ensemble, compute the metrics, write the files.

In distribution (clear weather, the training lead), out of distribution (rain, night, the unseen lead), FGSM on
both images, the 5 -> 60 -> 5 m trajectory, latency; results.json (strict JSON, `perception.jsonio`), results.md
and the figures go into the output folder.
"""

from __future__ import annotations

import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from cosim.evaluation.dense import find_dense_dir, load_dense
from cosim.evaluation.figures import (
    ConditionView,
    TrajectoryPrediction,
    plot_fgsm,
    plot_ood,
    plot_pruning,
    plot_trajectory,
)
from cosim.evaluation.latency import measure_latency
from cosim.evaluation.report import results_markdown
from cosim.evaluation.scenes import scene_groups, scene_seed, trajectory_scenes
from cosim.evaluation.settings import EvaluationSettings, ood_conditions
from perception import evaluation as ev
from perception.jsonio import write_json

__all__ = ["run_evaluation"]


def _bar(desc: str, total: int, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="pair", disable=not enabled, leave=False, dynamic_ncols=True)


def _render(
    scenes: Any, weather: Any, lead_style: str, camera: Any, desc: str, enabled: bool
) -> tuple[Any, Any]:
    with _bar(f"render {desc}", len(scenes), enabled) as bar:
        done = [0]

        def step(n: int, _total: int) -> None:
            bar.update(n - done[0])
            done[0] = n

        left, right = scenes.render(weather=weather, lead_style=lead_style, camera=camera, progress=step)
        bar.update(len(scenes) - done[0])
    return left, right


def _predict(model: Any, left: Any, right: Any, desc: str, batch: int, enabled: bool) -> tuple[Any, Any]:
    mus, vars_ = [], []
    with _bar(f"predict {desc}", len(left), enabled) as bar:
        for s in range(0, len(left), batch):
            mu, var = model.predict_paths(left[s : s + batch], right[s : s + batch], batch_size=batch)
            mus.append(mu)
            vars_.append(var)
            bar.update(len(mu))
    return np.concatenate(mus), np.concatenate(vars_)


def _card_facts(card: dict[str, Any]) -> dict[str, Any]:
    """Training time, latency and data facts the model card records (whatever keys it has)."""
    training = card.get("training", {})
    facts: dict[str, Any] = {
        "profile": training.get("profile", {}).get("name"),
        "timings_s": training.get("timings_s", {}),
        "n_train": training.get("n_train"),
        "n_calibration": training.get("n_calibration"),
    }
    for key, value in card.items():
        if "latency" in key or "throughput" in key:
            facts[key] = value
    return facts


def _coverage_tests(metrics: dict[str, Any], n_cal: int) -> list[dict[str, Any]]:
    return [
        asdict(ev.coverage_test(s["n_covered"], s["n"], n_cal, s["level"]))
        for s in metrics["ensemble"]["intervals"]
    ]


def run_evaluation(
    model_dir: Path | None,
    out_dir: Path,
    settings: EvaluationSettings,
    seed: int = 0,
    dense_dir: Path | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Run the whole evaluation and write results.json, results.md and the figures into ``out_dir``."""
    import torch

    from cosim.dataset import SceneSettings, generate_scenes
    from cosim.render import CameraSpec, WeatherSpec
    from perception.ensemble import load_ensemble, read_card

    t_start = time.perf_counter()
    out_dir.mkdir(parents=True, exist_ok=True)
    pruned = load_ensemble(model_dir)
    card = read_card(model_dir)
    camera = CameraSpec(**pruned.camera) if pruned.camera else None
    # Draw test scenes the way the training data were drawn (the card records the settings).
    scene_settings = SceneSettings(**card["data"]["settings"]) if "settings" in card.get("data", {}) else None
    dense: Any = None
    dense_epochs: list[int] = []
    dense_source = None
    if dense_dir is None and "dense_heads.pt" in card.get("files", {}):
        # The weights carry the heads from before pruning: backbones are shared, so that is the dense ensemble.
        dense = load_ensemble(model_dir, variant="dense")
        dense_source = f"{model_dir or 'perception/weights'}/dense_heads.pt"
    else:
        if dense_dir is None:
            dense_dir = find_dense_dir(model_dir)
        if dense_dir is not None:
            dense, dense_epochs = load_dense(dense_dir, pruned)
            dense_source = str(dense_dir)
    names = pruned.path_names
    scores = np.asarray(pruned.calibration_scores, dtype=np.float64)
    if scores.size == 0:
        raise ValueError(f"{model_dir or 'shipped weights'}: the ensemble has no calibration scores")
    levels = settings.levels
    b = settings.batch_size
    results: dict[str, Any] = {
        "model_dir": str(model_dir) if model_dir is not None else "perception/weights (shipped)",
        "seed": seed,
        "settings": asdict(settings),
        "n_calibration": int(scores.size),
        "dense_dir": dense_source,
        "dense_checkpoint_epochs": dense_epochs,
        "profile_epochs": card.get("training", {}).get("profile", {}).get("epochs"),
        "path_names": names,
        "card": _card_facts(card),
    }

    stage_s: dict[str, float] = {}
    t_stage = time.perf_counter()
    # In distribution: fresh scenes, clear weather, the training lead.
    test = generate_scenes(settings.n_test, seed=scene_seed(seed, 1), settings=scene_settings)
    t_left, t_right = _render(test, None, "training", camera, "test", progress)
    d_test = test.headway_m
    mu_p, var_p = _predict(pruned, t_left, t_right, "test (pruned)", b, progress)
    groups = scene_groups(test, pruned.range_m)
    results["in_distribution"] = {
        "pruned": ev.evaluate_predictions(mu_p, var_p, d_test, scores, names, groups=groups)
    }
    results["in_distribution"]["pruned"]["coverage_tests"] = _coverage_tests(
        results["in_distribution"]["pruned"], int(scores.size)
    )
    dense_scores = None
    if dense is not None:
        # The dense ensemble has no stored calibration: calibrate it on a fresh calibration draw.
        cal = generate_scenes(settings.n_test, seed=scene_seed(seed, 2), settings=scene_settings)
        c_left, c_right = _render(cal, None, "training", camera, "dense calibration", progress)
        mu_c, var_c = _predict(dense, c_left, c_right, "calibration (dense)", b, progress)
        mu_cm, var_cm = ev.mixture(mu_c, var_c)
        dense_scores = np.sort(np.abs(mu_cm - cal.headway_m) / np.sqrt(var_cm))
        mu_d, var_d = _predict(dense, t_left, t_right, "test (dense)", b, progress)
        results["in_distribution"]["dense"] = ev.evaluate_predictions(
            mu_d, var_d, d_test, dense_scores, names
        )
        results["in_distribution"]["dense"]["n_calibration"] = int(dense_scores.size)
        results["in_distribution"]["dense"]["coverage_tests"] = _coverage_tests(
            results["in_distribution"]["dense"], int(dense_scores.size)
        )

    stage_s["in_distribution"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    # Out of distribution: the same scene records, rendered under other conditions.
    n_ood = min(settings.n_ood, len(test))
    sub = test.subset(np.arange(n_ood))
    d_sub = sub.headway_m
    ex_k = int(np.argmin(np.abs(d_sub - 15.0)))  # example image: a lead about 15 m ahead
    # (key suffix, model, calibration scores, clean predictions) of every variant that gets OOD and FGSM.
    evals: list[tuple[str, Any, NDArray[np.float64], Any, Any]] = [("", pruned, scores, mu_p, var_p)]
    if dense is not None and dense_scores is not None and settings.both_variants:
        evals.append(("_dense", dense, dense_scores, mu_d, var_d))
    views: dict[str, list[ConditionView]] = {key: [] for key, *_ in evals}
    for key, *_ in evals:
        results["ood" + key] = {}
    sub_groups = scene_groups(sub, pruned.range_m)
    from perception.mondrian import group_coverage, load_mondrian

    # A model with a Mondrian calibration: coverage per condition group (read from the images) per condition.
    mondrian = load_mondrian(model_dir) if model_dir is not None else None
    if mondrian is not None:
        results["mondrian_groups"] = {}
    for name, kind, intensity, style in ood_conditions(settings.ood_intensities):
        wx = WeatherSpec(kind, intensity) if kind != "clear" else None
        if name == "clear":
            left, right = t_left[:n_ood], t_right[:n_ood]
        else:
            left, right = _render(sub, wx, style, camera, name, progress)
        for key, model, sc, mu_clean, var_clean in evals:
            if name == "clear":
                mp, vp = mu_clean[:n_ood], var_clean[:n_ood]
            else:
                mp, vp = _predict(model, left, right, name + key.replace("_", " "), b, progress)
            metrics = ev.evaluate_predictions(mp, vp, d_sub, sc, names, groups=sub_groups)
            results["ood" + key][name] = metrics
            mu, var = ev.mixture(mp, vp)
            views[key].append(ConditionView(name, d_sub, mu, np.sqrt(var), left[ex_k], metrics["ensemble"]))
            if mondrian is not None and key == "":
                clf, mcal = mondrian
                results["mondrian_groups"][name] = group_coverage(
                    mu,
                    np.sqrt(var),
                    np.minimum(d_sub, pruned.range_m),
                    clf.predict_images(left),
                    mcal,
                    levels,
                    pooled_scores=sc,
                )

    stage_s["ood"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    # FGSM on both images, clean calibration kept (the loop would not know it is attacked).
    n_fgsm = min(settings.n_fgsm, len(test))
    left01 = ev.to_unit_tensor(t_left[:n_fgsm])
    right01 = ev.to_unit_tensor(t_right[:n_fgsm])
    ex_eps = max(settings.epsilons)
    fgsm_records: dict[str, list[ev.FGSMRecord]] = {}
    fgsm_examples: dict[str, tuple[NDArray[np.float64], ...]] = {}
    for key, model, sc, _, _ in evals:
        forward = ev.unit_forward(model.forward_tensors, model.spec.pixel_mean, model.spec.pixel_std)
        with _bar("FGSM" + key.replace("_", " "), n_fgsm * len(settings.epsilons), progress) as bar:
            records = ev.fgsm_sweep(
                forward,
                left01,
                right01,
                d_test[:n_fgsm],
                sc,
                settings.epsilons,
                levels,
                objective=settings.fgsm_objective,  # type: ignore[arg-type]
                batch_size=max(1, b // 2),
                progress=bar.update,
            )
        fgsm_records[key] = records
        results["fgsm" + key] = {
            "n": n_fgsm,
            "objective": settings.fgsm_objective,
            "records": [asdict(r) for r in records],
        }
        al, ar = ev.fgsm_perturb(
            forward,
            left01[:1],
            right01[:1],
            torch.as_tensor(d_test[:1]).float(),
            ex_eps,
            settings.fgsm_objective,  # type: ignore[arg-type]
        )
        fgsm_examples[key] = tuple(
            x[0].permute(1, 2, 0).numpy().astype(np.float64) for x in (left01[:1], al, right01[:1], ar)
        )

    stage_s["fgsm"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    # Trajectory 5 -> 60 -> 5 m (fig. 4).
    # Background: a straight-driving highway scene of its own draw (the test set may hold none).
    traj = trajectory_scenes(
        generate_scenes(30, seed=scene_seed(seed, 3), settings=scene_settings, networks=("highway",)),
        settings.n_trajectory,
    )
    tr_left, tr_right = _render(traj, None, "training", camera, "trajectory", progress)
    t_s = 0.1 * np.arange(settings.n_trajectory, dtype=np.float64)
    variants = []
    if dense is not None and dense_scores is not None:
        mu_t, var_t = _predict(dense, tr_left, tr_right, "trajectory (dense)", b, progress)
        variants.append(TrajectoryPrediction("before pruning", mu_t, var_t, dense_scores))
    mu_t, var_t = _predict(pruned, tr_left, tr_right, "trajectory (pruned)", b, progress)
    variants.append(
        TrajectoryPrediction(
            "after pruning" if dense is not None else "shipped (pruned)", mu_t, var_t, scores
        )
    )
    # Keep the per-frame predictions: fig. 4 can be redrawn without re-running the ensemble.
    arrays: dict[str, Any] = {
        "t_s": t_s,
        "headway_m": traj.headway_m,
        "labels": np.array([v.label for v in variants]),
    }
    for i, v in enumerate(variants):
        arrays.update(
            {f"mu_paths_{i}": v.mu_paths, f"var_paths_{i}": v.var_paths, f"scores_{i}": v.calibration_scores}
        )
    np.savez_compressed(out_dir / "trajectory.npz", **arrays)
    results["trajectory"] = {
        v.label: ev.evaluate_predictions(
            v.mu_paths, v.var_paths, traj.headway_m, v.calibration_scores, names
        )["ensemble"]
        for v in variants
    }

    stage_s["trajectory"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    results["latency"] = (
        measure_latency(pruned, t_left, t_right, settings.latency_reps) if settings.latency_reps else {}
    )
    results["pruning"] = card.get("training", {}).get("pruning")

    stage_s["latency"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    figs = {
        "fig4_trajectory": out_dir / "fig4_trajectory.png",
        "fig5_fgsm": out_dir / "fig5_fgsm.png",
        "fig6_ood": out_dir / "fig6_ood.png",
    }
    plot_trajectory(figs["fig4_trajectory"], t_s, traj.headway_m, variants, names, levels)
    for key, _, sc, _, _ in evals:
        if key:
            figs["fig5_fgsm" + key] = out_dir / f"fig5_fgsm{key}.png"
            figs["fig6_ood" + key] = out_dir / f"fig6_ood{key}.png"
        plot_fgsm(figs["fig5_fgsm" + key], fgsm_records[key], fgsm_examples[key], ex_eps)
        plot_ood(figs["fig6_ood" + key], views[key], sc)
    if results["pruning"] and results["pruning"].get("records"):
        figs["fig3_pruning"] = out_dir / "fig3_pruning.png"
        plot_pruning(figs["fig3_pruning"], results["pruning"])
    results["figures"] = {k: v.name for k, v in figs.items()}
    stage_s["figures"] = time.perf_counter() - t_stage
    results["stage_wall_s"] = stage_s
    results["wall_s"] = time.perf_counter() - t_start
    write_json(out_dir / "results.json", results, indent=1)
    (out_dir / "results.md").write_text(results_markdown(results))
    return results
