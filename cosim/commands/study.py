"""`cosim study STUDY.toml --out DIR`: run a safety study (episodes in parallel), resumable, with a report.

Exit codes: 0 the study finished (failed episodes are results, listed in the report); 1 it could not finish (e.g.
the Ray cluster went away: what finished is kept, rerun the same command to go on); 2 a bad study file, scenario
point or option ("error: <message>", no traceback).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from cosim.errors import InputError, check_out_dir

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


def register(subparsers: Any) -> None:
    from cosim.study.executors import ENGINES, default_workers

    p = subparsers.add_parser(
        "study",
        help="run a safety study: base scenario x controllers x perceptions x weathers x seeds x axes",
        description="Run every episode of a study file (see sumo_scenarios/README.md, 'Study files') and write\n"
        "results.parquet (one row per episode and ego), summary.json and report.md with figures to DIR.\n"
        "Each episode's resolved scenario is kept under DIR/episodes/<id>/scenario.toml: `cosim run` on it\n"
        "reruns the episode alone with the same metrics. Finished episodes are never run twice: rerunning\n"
        "the same command (or --resume) after an interruption, even kill -9, runs only the rest.\n\n"
        "exit codes: 0 finished (episodes that raised are recorded with their error); 1 could not finish\n"
        "(finished episodes are kept); 2 a bad study file or option.",
        epilog="examples:\n"
        "  cosim study sumo_scenarios/studies/braking_lead.toml --out runs/braking\n"
        "  cosim study sumo_scenarios/studies/braking_lead.toml --out runs/braking --resume\n"
        "  cosim study STUDY.toml --out DIR --engine ray --ray-address ray://head:10001\n"
        "  cosim study sumo_scenarios/studies/penetration.toml --dry-run   # the design and its episode count\n"
        "  cosim report runs/braking          # rebuild report.md from results.parquet",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "study", metavar="STUDY", type=Path, help="study file (TOML), e.g. sumo_scenarios/studies/*.toml"
    )
    p.add_argument(
        "--out",
        metavar="DIR",
        type=Path,
        default=None,
        help="study folder for results and report (required unless --dry-run)",
    )
    p.add_argument(
        "--workers",
        metavar="N",
        type=int,
        default=None,
        help=f"parallel episodes (processes, one SUMO and one torch thread each; default: the core count, "
        f"here {default_workers()})",
    )
    p.add_argument(
        "--engine",
        choices=ENGINES,
        default="local",
        help="local: a process pool on this machine (default); ray: Ray tasks (a local Ray instance, or "
        "the cluster at --ray-address)",
    )
    p.add_argument(
        "--ray-address", metavar="ADDR", default=None, help="Ray cluster address (with --engine ray)"
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="go on with a study folder that already holds finished episodes (the default behaviour too: "
        "finished episodes are always skipped; --resume only says so)",
    )
    p.add_argument(
        "--retry-failed",
        action="store_true",
        help="run again the episodes recorded as failed (after fixing their cause; each old result is kept as "
        "result.failed.json, then result.failed.2.json, ...); without it a recorded failure is a result and a rerun skips it",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.add_argument(
        "--dry-run",
        action="store_true",
        help="check the study file and the scenario of every episode, print the design and its episode count "
        "(with --out: how many are finished there), and run nothing",
    )
    p.set_defaults(func=study_command)


def _error(msg: str) -> int:
    print(f"error: {msg}", file=sys.stderr)
    return EXIT_BAD_INPUT


def _option_error(args: argparse.Namespace) -> str | None:
    """What the run refuses in its options, before anything starts (`--dry-run` checks the same: a dry run that
    passed them let the real command fail)."""
    from cosim.study.executors import check_local_workers, default_workers

    workers = args.workers if args.workers is not None else default_workers()
    if args.engine == "local":  # a Ray cluster may have many more CPUs than this machine
        bad = check_local_workers(workers)
        if bad:
            return bad
    elif workers < 1:
        return f"--workers must be >= 1 (got {workers})"
    if args.ray_address and args.engine != "ray":
        return "--ray-address needs --engine ray"
    if args.out is not None:
        if args.out.exists() and not args.out.is_dir():
            return f"--out {args.out} is a file, not a folder"
        try:  # a file among its parents: it was exit 1, "study stopped: [Errno 20] Not a directory"
            check_out_dir(args.out)
        except InputError as exc:
            return str(exc)
    return None


def _dry_run(args: argparse.Namespace) -> int:
    from cosim.study.runner import describe_study
    from cosim.study.spec import StudyError, load_study

    bad = _option_error(args)
    if bad:
        return _error(bad)
    try:
        lines = describe_study(load_study(args.study), args.out)
    except StudyError as exc:
        return _error(str(exc))
    print("\n".join(lines))
    return EXIT_OK


def study_command(args: argparse.Namespace) -> int:
    from cosim.study import STUDY_FILE
    from cosim.study.executors import LocalPool, default_workers

    if args.dry_run:
        return _dry_run(args)
    if args.out is None:
        return _error("--out DIR is required (or --dry-run to check the study without running it)")
    bad = _option_error(args)
    if bad:
        return _error(bad)
    workers = args.workers if args.workers is not None else default_workers()
    pool: LocalPool | None = None
    if args.engine == "local" and not (args.out / STUDY_FILE).exists():
        # a fresh study folder: every episode is still to run, so the workers start (and import what an
        # episode needs) while this process reads the study file; a folder with a study in it may have
        # nothing left to run, and then no worker is started at all
        pool = LocalPool(workers)
        pool.prestart()
    try:
        from cosim.study.runner import run_study
        from cosim.study.spec import StudyError, load_study

        try:
            spec = load_study(args.study)
        except StudyError as exc:
            return _error(str(exc))
        try:
            outcome = run_study(
                spec,
                args.out,
                workers=workers,
                engine=args.engine,
                address=args.ray_address,
                progress=not args.no_progress,
                executor=pool,
                retry_failed=args.retry_failed,
            )
            pool = None  # run_study closed it
        except StudyError as exc:
            return _error(str(exc))
        except (RuntimeError, OSError, ConnectionError) as exc:
            print(
                f"error: study stopped: {exc} (finished episodes are kept: rerun the same command)",
                file=sys.stderr,
            )
            return EXIT_FAILED
    finally:
        if pool is not None:  # the study never ran (a bad study file): stop the started workers
            pool.abort()
    skipped = outcome.episodes - outcome.ran - outcome.refused
    refused = f", {outcome.refused} refused by the scenario (not run)" if outcome.refused else ""
    print(
        f"{spec.name}: {outcome.episodes} episodes ({outcome.ran} run now, {skipped} already done, "
        f"{outcome.failed} failed now{refused}) in {outcome.wall_s:.1f} s"
    )
    print(f"results: {args.out / 'results.parquet'}")
    print(f"report:  {args.out / 'report.md'}")
    return EXIT_OK
