"""`cosim regress SUITE.toml [--update]`: run a regression suite and compare it with its stored references.

Exit codes: 0 every case within tolerance (or --update wrote the references); 1 some case or metric out of
tolerance (a table: case, metric, reference, now) or a case that failed to run; 2 a bad suite file or option.
"""

from __future__ import annotations

import argparse
import shlex
import sys
import time
from pathlib import Path
from typing import Any


def register(subparsers: Any) -> None:
    from cosim.study.executors import default_workers

    p = subparsers.add_parser(
        "regress",
        help="run a regression suite (scenario x controller x perception x seed) against stored references",
        description="Run every case of a suite file (sumo_scenarios/suites/*.toml) and compare its metrics with\n"
        "<suite stem>.reference.json beside it, within the suite's per-metric tolerances (abs + rel |ref|;\n"
        "timing metrics are never compared). --update rewrites the references from this run instead.\n\n"
        "exit codes: 0 all within tolerance (or references updated); 1 out of tolerance, with a table of\n"
        "case, metric, reference and now; 2 a bad suite file or option.",
        epilog="examples:\n"
        "  cosim regress sumo_scenarios/suites/regression.toml\n"
        "  cosim regress sumo_scenarios/suites/regression.toml --update   # after a deliberate change\n"
        "  cosim regress sumo_scenarios/suites/regression.toml --case 'hard_brake*' --keep runs/regress",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("suite", metavar="SUITE", type=Path, help="suite file (TOML)")
    p.add_argument("--update", action="store_true", help="rewrite the reference file from this run")
    p.add_argument(
        "--workers",
        metavar="N",
        type=int,
        default=None,
        help=f"parallel cases (default: the core count, here {default_workers()})",
    )
    p.add_argument(
        "--case",
        metavar="PATTERN",
        action="append",
        default=[],
        help="run only the cases whose id matches (shell-style, e.g. 'hard_brake*' or '*/sumo_acc/*'; "
        "repeatable); with --update only their references are rewritten, the others kept",
    )
    p.add_argument(
        "--keep",
        metavar="DIR",
        type=Path,
        default=None,
        help="keep each case's resolved scenario and result in DIR/<case id with / as __>/ (`cosim run` on "
        "that scenario.toml reruns the case alone, with its trace and figures)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=regress_command)


def regress_command(args: argparse.Namespace) -> int:
    from cosim.errors import InputError, check_out_dir
    from cosim.study.executors import check_local_workers, default_workers
    from cosim.study.suite import (
        SuiteError,
        compare,
        format_table,
        load_suite,
        read_reference,
        run_suite,
        select_cases,
        write_reference,
    )

    workers = args.workers if args.workers is not None else default_workers()
    bad = check_local_workers(workers)
    if bad:
        print(f"error: {bad}", file=sys.stderr)
        return 2
    try:
        if args.keep is not None:
            check_out_dir(args.keep, "--keep")
        whole = load_suite(args.suite)
        suite = select_cases(whole, args.case)
        if args.update and args.case and not whole.reference_path.exists():
            # it read "no reference file (create it with --update)" to a command that had --update
            raise SuiteError(
                f"{whole.reference_path}: no reference file, and --update with --case rewrites only the matching "
                "cases' references in it: run --update without --case first"
            )
        stored = None if args.update and not args.case else read_reference(whole.reference_path)
        reference = stored
        if stored is not None and args.case:  # a selection is compared with its own cases' references only
            reference = {c.id: stored[c.id] for c in suite.cases if c.id in stored}
    except (SuiteError, InputError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    now = run_suite(suite, workers, progress=not args.no_progress, keep=args.keep)
    wall = time.perf_counter() - t0
    failed = {c: m["error"] for c, m in now.items() if "error" in m}
    if args.update:
        if failed:
            for c, e in failed.items():
                print(f"error: case {c} failed: {e}", file=sys.stderr)
            print("error: references not written (a case failed to run)", file=sys.stderr)
            return 1
        merged = {**(stored or {}), **now}  # with --case: the other cases' references stay as they were
        write_reference(suite.reference_path, merged)
        what = _cases(len(now)) if not args.case else f"{len(now)} of {_cases(len(whole.cases))} (--case)"
        print(f"{suite.name}: {what} in {wall:.0f} s; references written to {suite.reference_path}")
        return 0
    assert reference is not None
    diffs = compare(suite, reference, now)
    if diffs:
        # stale reference cases (no longer in the suite) are listed in the table, not counted among the cases run
        differing = {d.case for d in diffs}
        cases, stale = len(differing & set(now)), len(differing - set(now))
        print(format_table(diffs))
        print(
            f"{suite.name}: {cases} of {_cases(len(now))} out of tolerance ({len(diffs)} metrics"
            + (f"; {stale} reference case{'s' if stale != 1 else ''} not in the suite" if stale else "")
            + f") in {wall:.0f} s"
        )
        if args.keep is not None:
            from cosim.study.suite import case_folder

            for case in sorted(differing & set(suite.by_id)):
                # a case with render = false ran without images: so does its rerun (the same metrics)
                no_render = "" if suite.by_id[case].render else " --no-render"
                print(
                    f"  rerun {case}: cosim run {shlex.quote(str(args.keep / case_folder(case) / 'scenario.toml'))}"
                    + no_render
                )
        return 1
    print(f"{suite.name}: {_cases(len(now))} within tolerance in {wall:.0f} s")
    return 0


def _cases(n: int) -> str:
    return f"{n} case" if n == 1 else f"{n} cases"
