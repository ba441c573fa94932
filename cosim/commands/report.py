"""`cosim report DIR`: rebuild a study's summary.json, report.md and figures from its results.parquet."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "report",
        help="rebuild a study's report (report.md, summary.json, figures) from its results.parquet",
        description="Rebuild DIR/report.md, DIR/summary.json and DIR/figures/ from DIR/results.parquet (and\n"
        "DIR/sampler.json for a cross-entropy study). Nothing is run.\n\n"
        "exit codes: 0 written; 2 DIR holds no results.parquet, it cannot be read or is another study's\n"
        "(study.json), sampler.json is damaged, or a report file cannot be written (the file is named).",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "dir",
        metavar="DIR",
        type=Path,
        help="a study folder written by `cosim study` (or its results.parquet)",
    )
    p.set_defaults(func=report_command)


def report_command(args: argparse.Namespace) -> int:
    from cosim.errors import InputError
    from cosim.study.report import rebuild
    from cosim.study.results import table_path

    path = table_path(args.dir)
    args.dir = path.parent  # the table itself was given: its study folder
    try:
        summary = rebuild(args.dir)
    except InputError as exc:  # the file at fault, named
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError, KeyError) as exc:
        print(f"error: {path}: cannot rebuild the report ({type(exc).__name__}: {exc})", file=sys.stderr)
        return 2
    print(f"{summary['study']}: {summary['episodes']} episodes; report: {args.dir / 'report.md'}")
    return 0
