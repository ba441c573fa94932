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
from pathlib import Path
from typing import Any

from cosim.errors import InputError, check_out_dir
from cosim.training import ship, train_profile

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
    if args.ship:
        # --ship replaces a shipped ensemble, which stays reproducible by its profile's recipe: a quick run or a
        # changed scene distribution / stereo input overwrote the paper's clear-weather ensemble
        if profile.name == "quick":
            raise InputError(
                "--ship replaces a shipped ensemble: use --profile full or all_conditions (got quick)"
            )
        stereo = {p.stereo for p in profile.paths}
        for option, value, own in (
            ("--scenes", args.scenes, {profile.scenes}),
            ("--stereo", args.stereo, stereo),
        ):
            if value is not None and own != {value}:
                raise InputError(
                    f"--ship replaces the shipped {profile.name} ensemble, made by the profile's own recipe: "
                    f"drop {option} (got {option} {value})"
                )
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
    if args.resume and not any(
        (out / sub).is_dir() and any((out / sub).iterdir()) for sub in ("checkpoints", "scenes")
    ):  # a mistyped OUT started a whole training from scratch, as if resumed
        raise InputError(
            f"--resume: {out} holds nothing to resume (no checkpoints/ nor scenes/): check --out, or drop --resume "
            "to start a training"
        )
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
