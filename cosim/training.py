"""The training recipe behind `cosim train`: draw scenes from SUMO, render them, train, prune and calibrate the deep
ensemble (`train_profile`), and replace a shipped ensemble by a trained one (`ship`).

Writes OUT/scenes/scenes_{train,cal,test}.npz (records, not images), OUT/checkpoints/ (per-epoch state dicts)
and OUT/weights/ (the ensemble: state dicts, calibration scores, model_card.json/.md) that
``perception.ensemble.load_ensemble(OUT/weights)`` loads. It lives in cosim, not in perception, because the data
come from the co-simulation (SUMO poses, the OpenCV renderer); the learning itself is ``perception.ensemble``.
"""

from __future__ import annotations

import dataclasses
import platform
import time
from pathlib import Path
from typing import Any

from perception.jsonio import read_json, write_json

DEFAULT_OUT = "runs/train"


def ship(weights_dir: Path, name: str | None = None) -> Path:
    """Replace a shipped ensemble by the one in ``weights_dir`` (checksums verified): the paper's
    (perception/weights) without ``name``, else perception/weights/<name> (e.g. "all_conditions")."""
    import shutil

    from perception.ensemble.io import CARD_JSON, SHIPPED_DIR, verify_checksums

    dest = SHIPPED_DIR if name is None else SHIPPED_DIR / name
    doc = verify_checksums(weights_dir)
    names = [*doc["files"], CARD_JSON, "model_card.md"]
    dest.mkdir(parents=True, exist_ok=True)
    for old in dest.iterdir():
        if old.is_file() and (
            old.suffix in (".pt", ".npy") or old.name in (CARD_JSON, "model_card.md", "mondrian.json")
        ):
            old.unlink()
    for fname in names:
        if (weights_dir / fname).is_file():
            shutil.copy2(weights_dir / fname, dest / fname)
    verify_checksums(dest)
    return dest


def train_profile(
    profile: Any,
    out: Path,
    seed: int = 0,
    resume: bool = False,
    show_progress: bool = True,
    prep_workers: int = 1,
    deadline: float | None = None,
) -> dict[str, Any]:
    """The whole recipe for one profile; returns the model card written to out/weights/model_card.json."""
    import torch
    from tqdm import tqdm

    from cosim.dataset import ALL_CONDITIONS, SceneSettings, render_parallel, split_seed, standard_splits
    from cosim.render import CameraSpec
    from perception.ensemble import StereoSplit, fit_ensemble
    from perception.ensemble.train import model_card_markdown

    torch.set_num_threads(profile.threads)
    t0 = time.perf_counter()
    if profile.scenes == "all_conditions":
        settings = dataclasses.replace(ALL_CONDITIONS, range_m=profile.range_m)
    else:
        settings = SceneSettings(range_m=profile.range_m)
    camera = CameraSpec()
    print(f"[cosim train] profile {profile.name}: drawing scenes from SUMO", flush=True)
    sizes = {"train": profile.n_train, "cal": profile.n_cal, "test": profile.n_test}
    scenes = standard_splits(sizes, seed, settings, cache_dir=out / "scenes", workers=prep_workers)
    t_scenes = time.perf_counter() - t0
    data = {}
    for name, sc in scenes.items():
        if prep_workers > 1:
            left, right = render_parallel(sc, camera=camera, workers=prep_workers, work_dir=out)
        else:
            bar = tqdm(
                total=len(sc), desc=f"render {name}", unit="pair", disable=not show_progress, leave=False
            )
            left, right = sc.render(camera=camera, progress=lambda done, total, b=bar: b.update(done - b.n))
            bar.close()
        data[name] = StereoSplit(left, right, sc.headway_m.copy())
    t_render = time.perf_counter() - t0 - t_scenes
    print(f"[cosim train] scenes {t_scenes:.1f} s, rendering {t_render:.1f} s", flush=True)

    bars: dict[str, Any] = {}

    def progress(stage: str, done: int, total: int, info: dict[str, float]) -> None:
        if not show_progress:
            return
        if stage not in bars:  # one bar per stage: paths train in parallel processes
            bars[stage] = tqdm(
                total=total,
                desc=stage,
                unit="step" if stage.startswith("train") else "it",
                mininterval=5.0,
                position=len(bars),
            )
        b = bars[stage]
        b.update(done - b.n)
        if info:
            b.set_postfix({k: f"{v:.3g}" for k, v in info.items()}, refresh=False)

    card: dict[str, Any] = {
        "data": {
            "generator": "cosim.dataset.generate_scenes",
            "settings": dataclasses.asdict(settings),
            "splits": {k: {"n": v, "seed": split_seed(seed, k)} for k, v in sizes.items()},
            "conditions": "in distribution: clear weather, the fixed training lead appearance"
            if profile.scenes == "paper"
            else "domain-randomised (cosim.dataset.ALL_CONDITIONS): clear / rain / night / rain at night at "
            "intensities 0-1, highway, ring, generated curves (R 150-600 m) and junction grids, cars / vans / "
            "trucks in varied liveries, occluding neighbours, headways 0.5 m to free road",
            "free_road": f"no lead within range is labelled range_m = {settings.range_m} m",
        },
        "camera": dataclasses.asdict(camera),
        "host": {"python": platform.python_version(), "torch": torch.__version__, "threads": profile.threads},
        "timings_prep_s": {"scenes": t_scenes, "render": t_render},
    }
    if deadline is not None:  # the budget is what is left until the deadline once the data are ready
        budget = deadline - time.time()
        if budget < 60.0:
            raise RuntimeError(f"cosim train: only {budget:.0f} s left before --train-until; nothing trained")
        profile = dataclasses.replace(profile, time_budget_s=budget)
        card["training_deadline_budget_s"] = budget
        print(f"[cosim train] time budget per path: {budget:.0f} s", flush=True)
    res = fit_ensemble(
        profile,
        data["train"],
        data["cal"],
        data["test"],
        out / "weights",
        seed=seed,
        camera=dataclasses.asdict(camera),
        resume=resume,
        progress=progress,
        card=card,
        work_dir=out / "checkpoints",
    )
    for b in bars.values():
        b.close()
    if profile.scenes == "all_conditions":
        # Condition groups read from the images; split conformal within each group (perception.mondrian).
        from perception.ensemble import load_ensemble
        from perception.mondrian import fit_condition_calibration, save_mondrian

        t_m = time.perf_counter()
        clf, mcal, info = fit_condition_calibration(
            load_ensemble(out / "weights"),
            data["train"].left,
            scenes["train"].weather_kind,
            data["cal"].left,
            data["cal"].right,
            data["cal"].headway_m,
        )
        info["fit_s"] = time.perf_counter() - t_m
        save_mondrian(out / "weights", clf, mcal, info)
        print(f"[cosim train] Mondrian groups: {info['calibration_group_sizes']}", flush=True)
    wall = time.perf_counter() - t0
    doc = read_json(out / "weights" / "model_card.json")
    doc["wall_s_total"] = wall  # the card is not in its own checksum list, so it may be rewritten
    write_json(out / "weights" / "model_card.json", doc)
    (out / "weights" / "model_card.md").write_text(model_card_markdown(doc, wall_s=wall))
    ens = res.report["test_pruned"]["ensemble"]
    cov = res.report["test_pruned"].get("coverage", {})
    print(
        f"[cosim train] done in {wall:.0f} s: test MAE {ens['all']:.2f} m "
        f"(2-20 {ens['2-20']:.2f}, 20-40 {ens['20-40']:.2f}, 40-60 {ens['40-60']:.2f}); "
        + ", ".join(f"coverage@{k} {v['coverage']:.3f}" for k, v in cov.items())
        + f"; weights in {out / 'weights'}",
        flush=True,
    )
    return doc
