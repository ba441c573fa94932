"""`cosim compare BEFORE AFTER`: two runs of one study design, compared episode by episode."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

EXIT_OK, EXIT_BAD_INPUT = 0, 2


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "compare",
        help="compare two study folders of one design (before / after a change), episode by episode",
        description="Pair the episodes two study folders both finished (same factors and axis values: the same\n"
        "study file run before and after a code change, or a copy whose base scenario changed a setting)\n"
        "and report per factor cell the\n"
        "collisions and min gaps below d_s before -> after with exact McNemar tests, and the median paired\n"
        "change of min gap and interval coverage with distribution-free 95 % intervals and sign tests.\n\n"
        "With --controllers A B and one folder: the episodes of controller A against those of B at the same\n"
        "perception, weather, seed and axis values, within one study (A is 'before').\n\n"
        "exit codes: 0 compared; 2 a folder without results.parquet, different axes, no episode finished in\n"
        "both, --controllers naming one controller twice or one the study lacks, or --out\n"
        "naming a file of a study folder (its results.parquet, report.md, ...: write the table beside them).",
        epilog="examples:\n"
        "  cosim study sumo_scenarios/studies/braking_lead.toml --out runs/before\n"
        "  # ... change the code or the controller settings, then:\n"
        "  cosim study sumo_scenarios/studies/braking_lead.toml --out runs/after\n"
        "  cosim compare runs/before runs/after --out runs/after/compare.md\n"
        "  cosim compare runs/braking --controllers sumo_acc safe_tube   # two controllers of one study",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("before", metavar="BEFORE", type=Path, help="study folder (or its results.parquet)")
    p.add_argument(
        "after",
        metavar="AFTER",
        type=Path,
        nargs="?",
        default=None,
        help="study folder (or its results.parquet)",
    )
    p.add_argument(
        "--controllers",
        nargs=2,
        metavar=("A", "B"),
        default=None,
        help="one folder: compare controller A's episodes with B's at the same points",
    )
    p.add_argument("--out", metavar="FILE", type=Path, default=None, help="also write the table to FILE")
    p.set_defaults(func=compare_command)


def _error(msg: str) -> int:
    print(f"error: {msg}", file=sys.stderr)
    return EXIT_BAD_INPUT


_STUDY_OWNED = ("study.json", "results.parquet", "summary.json", "sampler.json", "report.md")
"""What `cosim study` writes at the top of its folder (beside `episodes/` and `figures/`)."""


def _study_file(out: Path) -> str | None:
    """Why --out would overwrite a file of a study folder (its results, an episode's record), or None: the
    comparison may sit beside them (`runs/after/compare.md`), never in their place."""
    from cosim.study import STUDY_FILE
    from cosim.study.results import RESULTS_FILE

    path = out.resolve()
    for folder in path.parents:
        if (folder / STUDY_FILE).is_file() or (folder / RESULTS_FILE).is_file():
            rel = path.relative_to(folder).parts
            if rel[0] in ("episodes", "figures") or (len(rel) == 1 and rel[0] in _STUDY_OWNED):
                return (
                    f"--out {out}: a file of the study folder {folder} ({'/'.join(rel)}), which the comparison "
                    f"would overwrite: give another name (e.g. {folder / 'compare.md'})"
                )
            return None
    return None


def compare_command(args: argparse.Namespace) -> int:
    from cosim.errors import InputError, check_out_dir
    from cosim.study.compare import compare_controllers, compare_studies, format_comparison
    from cosim.study.results import read_study_table, table_path

    if args.out is not None:
        try:
            check_out_dir(args.out.parent, "--out")
        except InputError as exc:
            return _error(str(exc))
        if args.out.is_dir():
            return _error(f"--out {args.out} is a folder: give a file name")
        owned = _study_file(args.out)
        if owned is not None:
            return _error(owned)
    if (args.after is None) == (args.controllers is None):
        return _error("give two study folders, or one with --controllers A B")
    if args.controllers is not None and args.controllers[0] == args.controllers[1]:  # paired with itself
        return _error(f"--controllers names {args.controllers[0]} twice: give two different controllers")
    folders = [args.before] if args.after is None else [args.before, args.after]
    if len(folders) == 2 and table_path(folders[0]).resolve() == table_path(folders[1]).resolve():
        # compared, as a self-check: but every pair ties with itself, a table of no change (p = 1) that could read
        # as evidence when the second folder was a slip
        print(
            f"note: {args.before} and {args.after} are the same study folder: every episode pairs with itself "
            "(no change by construction)",
            file=sys.stderr,
        )
    rows, axes = [], []
    for folder in folders:
        try:
            table, meta = read_study_table(table_path(folder))
        except InputError as exc:
            return _error(str(exc))
        rows.append(table)
        axes.append(list(meta.get("axes") or []))
    labels = [str(f) for f in folders]
    if args.controllers is not None:
        a, b = args.controllers
        present = sorted({str(r.get("controller")) for r in rows[0]})
        for c in (a, b):
            if c not in present:
                return _error(
                    f"--controllers {c}: not in {args.before} (its controllers: {', '.join(present)})"
                )
        labels = [f"{args.before} ({a})", f"{args.before} ({b})"]
    elif sorted(axes[0]) != sorted(axes[1]):
        return _error(
            f"{args.before} and {args.after} have different axes ({', '.join(axes[0]) or 'none'} vs "
            f"{', '.join(axes[1]) or 'none'}): their episodes do not pair up"
        )
    try:
        res = (
            compare_studies(rows[0], rows[1], sorted(axes[0]))
            if args.controllers is None
            else compare_controllers(rows[0], args.controllers[0], args.controllers[1], sorted(axes[0]))
        )
    except ValueError as exc:
        return _error(str(exc))
    if res["paired_episodes"] == 0:
        # with --controllers there is no AFTER folder (it read "DIR and None"): the two sides are the labels
        return _error(
            f"{labels[0]} and {labels[1]} share no episode finished in both ({res['only_before']} only before, "
            f"{res['only_after']} only after: different designs?; {res['not_ok_in_one']} at the same point "
            "failed or refused in one or both)"
        )
    text = format_comparison(res, labels[0], labels[1])
    print(text)
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text + "\n", encoding="utf-8")
    return EXIT_OK
