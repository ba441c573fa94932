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
    p.add_argument("--profile", default="quick", help="training profile: quick | full (default: quick)")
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
    p.add_argument("--no-progress", action="store_true", help="no progress bars (logs only)")
    p.add_argument(
        "--ship", action="store_true", help="copy the result into perception/weights (the shipped ensemble)"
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
    out = Path(args.out if args.out is not None else f"{DEFAULT_OUT}_{profile.name}")
    check_out_dir(out)
    if args.seed < 0:
        raise InputError(f"--seed must be >= 0 (got {args.seed})")
    train_profile(profile, out, seed=args.seed, resume=args.resume, show_progress=not args.no_progress)
    if args.ship:
        dest = ship(out / "weights")
        print(f"[cosim train] shipped to {dest}")
    return 0


def ship(weights_dir: Path) -> Path:
    """Replace the shipped ensemble (perception/weights) by the one in ``weights_dir`` (checksums verified)."""
    import shutil

    from perception.ensemble.io import CARD_JSON, SHIPPED_DIR, verify_checksums

    doc = verify_checksums(weights_dir)
    names = [*doc["files"], CARD_JSON, "model_card.md"]
    SHIPPED_DIR.mkdir(parents=True, exist_ok=True)
    for old in SHIPPED_DIR.iterdir():
        if old.is_file() and (old.suffix in (".pt", ".npy") or old.name in (CARD_JSON, "model_card.md")):
            old.unlink()
    for name in names:
        if (weights_dir / name).is_file():
            shutil.copy2(weights_dir / name, SHIPPED_DIR / name)
    verify_checksums(SHIPPED_DIR)
    return SHIPPED_DIR


def train_profile(
    profile: Any, out: Path, seed: int = 0, resume: bool = False, show_progress: bool = True
) -> dict[str, Any]:
    """The whole recipe for one profile; returns the model card written to out/weights/model_card.json."""
    import torch
    from tqdm import tqdm

    from cosim.dataset import SceneSettings, split_seed, standard_splits
    from cosim.render import CameraSpec
    from perception.ensemble import StereoSplit, fit_ensemble
    from perception.ensemble.train import model_card_markdown

    torch.set_num_threads(profile.threads)
    t0 = time.perf_counter()
    settings = SceneSettings(range_m=profile.range_m)
    camera = CameraSpec()
    print(f"[cosim train] profile {profile.name}: drawing scenes from SUMO", flush=True)
    sizes = {"train": profile.n_train, "cal": profile.n_cal, "test": profile.n_test}
    scenes = standard_splits(sizes, seed, settings, cache_dir=out / "scenes")
    t_scenes = time.perf_counter() - t0
    data = {}
    for name, sc in scenes.items():
        bar = tqdm(total=len(sc), desc=f"render {name}", unit="pair", disable=not show_progress, leave=False)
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

    card = {
        "data": {
            "generator": "cosim.dataset.generate_scenes",
            "settings": dataclasses.asdict(settings),
            "splits": {k: {"n": v, "seed": split_seed(seed, k)} for k, v in sizes.items()},
            "conditions": "in distribution: clear weather, the fixed training lead appearance",
            "free_road": f"no lead within range is labelled range_m = {settings.range_m} m",
        },
        "camera": dataclasses.asdict(camera),
        "host": {"python": platform.python_version(), "torch": torch.__version__, "threads": profile.threads},
        "timings_prep_s": {"scenes": t_scenes, "render": t_render},
    }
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
