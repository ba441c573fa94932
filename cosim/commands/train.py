"""`cosim train`: draw scenes from SUMO, render them, train, prune and calibrate the deep ensemble.

    cosim train --profile quick --out runs/train_quick        # < 2 min: the pipeline end to end
    cosim train --profile full --out runs/train_full          # the recipe of the shipped weights
    cosim train --profile full --out runs/train_full --resume # continue after an interruption

Writes OUT/scenes/scenes_{train,cal,test}.npz (records, not images), OUT/checkpoints/ (per-epoch state dicts)
and OUT/weights/ (the ensemble: state dicts, calibration scores, model_card.json/.md) that
``perception.ensemble.load_ensemble(OUT/weights)`` loads.
"""

from __future__ import annotations

import argparse
import dataclasses
import platform
import time
from pathlib import Path
from typing import Any

from cosim.errors import InputError, check_out_dir
from perception.jsonio import read_json, write_json

DEFAULT_OUT = "runs/train"


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "train",
        help="train, prune and calibrate the deep-ensemble headway estimator",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--profile",
        default="quick",
        help="training profile: quick | full (the paper ensemble) | all_conditions (default: quick)",
    )
    p.add_argument(
        "--time-budget-min",
        type=float,
        default=None,
        help="wall-clock budget per path in minutes (the schedule anneals to it; default: the profile's)",
    )
    p.add_argument("--out", default=None, help=f"output folder (default: {DEFAULT_OUT}_<profile>)")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoints in OUT/checkpoints")
    p.add_argument("--seed", type=int, default=0, help="seed of scenes, initial weights and shuffling")
    p.add_argument(
        "--stereo",
        choices=("stacked", "siamese"),
        default=None,
        help="override how the pair is fed to each path",
    )
    p.add_argument("--threads", type=int, default=None, help="torch threads (default: the profile's, 2)")
    p.add_argument(
        "--scenes",
        choices=("paper", "all_conditions"),
        default=None,
        help="scene distribution (default: the profile's; all_conditions adds the Mondrian calibration)",
    )
    p.add_argument(
        "--train-until",
        default=None,
        metavar="HH:MM",
        help="UTC wall-clock time by which path training must end (sets the time budget when it starts)",
    )
    p.add_argument(
        "--prep-workers",
        type=int,
        default=1,
        help="processes drawing and rendering scenes (chunked splits, e.g. all_conditions; default 1)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bars (logs only)")
    p.add_argument(
        "--ship",
        action="store_true",
        help="copy the result into perception/weights (the paper's ensemble), or perception/weights/all_conditions "
        "for that profile",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from perception.ensemble import get_profile

    try:
        profile = get_profile(args.profile)
    except ValueError as exc:
        raise InputError(f"--profile: {exc}") from exc
    if args.stereo is not None:
        profile = profile.with_stereo(args.stereo)
    if args.threads is not None:
        if args.threads < 1:
            raise InputError(f"--threads must be >= 1 (got {args.threads})")
        profile = dataclasses.replace(profile, threads=args.threads)
    deadline = None
    if args.train_until is not None:
        import datetime as dt

        try:
            hh, mm = (int(v) for v in args.train_until.split(":"))
            now = dt.datetime.now(dt.timezone.utc)
            deadline = now.replace(hour=hh, minute=mm, second=0, microsecond=0)
        except ValueError:
            raise InputError(f"--train-until must be HH:MM in UTC (got {args.train_until!r})") from None
        if deadline <= now:
            deadline += dt.timedelta(days=1)
    if args.prep_workers < 1:
        raise InputError(f"--prep-workers must be >= 1 (got {args.prep_workers})")
    if args.scenes is not None:
        profile = dataclasses.replace(profile, scenes=args.scenes)
    if args.time_budget_min is not None:
        if not args.time_budget_min > 0:
            raise InputError(f"--time-budget-min must be > 0 (got {args.time_budget_min})")
        profile = dataclasses.replace(profile, time_budget_s=60.0 * args.time_budget_min)
    out = Path(args.out if args.out is not None else f"{DEFAULT_OUT}_{profile.name}")
    check_out_dir(out)
    if args.seed < 0:
        raise InputError(f"--seed must be >= 0 (got {args.seed})")
    train_profile(
        profile,
        out,
        seed=args.seed,
        resume=args.resume,
        show_progress=not args.no_progress,
        prep_workers=args.prep_workers,
        deadline=None if deadline is None else deadline.timestamp(),
    )
    if args.ship:
        dest = ship(out / "weights", None if profile.name != "all_conditions" else "all_conditions")
        print(f"[cosim train] shipped to {dest}")
    return 0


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
