"""`cosim evaluate`: the deep ensemble's evaluation (MAE, coverage, FGSM, OOD; the paper's Figs. 3-6).

Argument parsing only; the pipeline, figures and tables live in `cosim.evaluation`.
Exit codes: 0 done; 2 bad input (missing or corrupt weights, bad option values): ``error: ...`` on stderr.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cosim.errors import EXIT_OK, InputError, check_out_dir

__all__ = ["register"]


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "evaluate",
        help="evaluate the deep ensemble: MAE, coverage, FGSM, OOD; figures and a results table",
        description="Render fresh test sets from SUMO scenes, evaluate the ensemble in distribution, under FGSM "
        "and out of distribution (rain, night, unseen lead), and write results.json, results.md and figures.",
    )
    p.add_argument(
        "--model",
        type=Path,
        default=None,
        metavar="DIR|NAME",
        help="weights directory, or a shipped model by name: paper, all_conditions (default: the shipped paper "
        "weights)",
    )
    p.add_argument(
        "--dense",
        type=Path,
        default=None,
        metavar="DIR",
        help="folder with the training run's dense per-path checkpoints (ckpt_path*.pt), to compare before/after "
        "pruning (default: MODEL/../checkpoints or MODEL/work if present)",
    )
    p.add_argument(
        "--out",
        type=Path,
        default=Path("runs/evaluate"),
        metavar="DIR",
        help="output directory (default: runs/evaluate)",
    )
    p.add_argument("--quick", action="store_true", help="small sets (smoke test, seconds)")
    p.add_argument("--seed", type=int, default=0, metavar="N", help="seed of the test scene draws")
    p.add_argument(
        "--n-test",
        type=int,
        default=None,
        metavar="N",
        help="override the number of in-distribution test scenes",
    )
    p.add_argument(
        "--fgsm-objective",
        choices=("mixture", "paths"),
        default="mixture",
        help="FGSM ascends the NLL of the ensemble mixture (default) or the sum of the paths' NLLs",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.set_defaults(func=_main)


def _main(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from cosim.evaluation import EvaluationSettings, run_evaluation

    try:
        settings = EvaluationSettings.quick() if args.quick else EvaluationSettings()
        if args.n_test is not None:
            settings = replace(settings, n_test=args.n_test)
        settings = replace(settings, fgsm_objective=args.fgsm_objective)
    except ValueError as exc:  # the settings name the field; say which option set it
        raise InputError(f"--n-test: {exc}") from exc
    check_out_dir(args.out)
    if args.seed < 0:
        raise InputError(f"--seed must be >= 0 (got {args.seed})")
    if args.model is not None and not args.model.is_dir():
        from perception.models import MODELS, model_dir

        # a shipped model by name, as perception.model and condition_eval's --model take it
        if str(args.model) not in MODELS.names():
            raise InputError(
                f"--model {args.model}: no such weights folder, nor a shipped model "
                f"({', '.join(MODELS.names())})"
            )
        args.model = model_dir(str(args.model))
    if args.dense is not None and not args.dense.is_dir():
        raise InputError(f"--dense {args.dense}: no such checkpoint folder")
    res = run_evaluation(
        args.model, args.out, settings, seed=args.seed, dense_dir=args.dense, progress=not args.no_progress
    )
    ens = res["in_distribution"]["pruned"]["ensemble"]
    cov = ", ".join(f"{s['level']:g}: {s['coverage']:.3f}" for s in ens["intervals"])
    print(
        f"ensemble MAE {ens['mae_m']:.2f} m; coverage {cov}; wrote {args.out}/results.json, results.md, figures"
    )
    return EXIT_OK
