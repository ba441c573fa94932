"""`cosim scenarios`: list the shipped scenario files (name and description), validating each on the way.

Exit codes: 0 every file listed is valid; 2 a file failed validation (reported on stderr) or the folder is empty.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from cosim.scenario import ScenarioError, load_scenario, shipped_scenarios


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "scenarios",
        help="list the shipped scenarios (name and description)",
        description="List the scenario files in sumo_scenarios/ (or DIR) with their name, network, egos, "
        "duration and description. Each file is fully validated on the way, so a broken file is reported, "
        "not silently skipped.",
        epilog="examples:\n  cosim scenarios\n  cosim scenarios --paths\n  cosim scenarios --dir my_scenarios",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--dir", metavar="DIR", type=Path, default=None, help="folder of .toml scenario files")
    p.add_argument("--paths", action="store_true", help="print each file's path instead of the table")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.dir is not None and not args.dir.is_dir():
        what = "is not a folder" if args.dir.exists() else "no such folder"
        print(f"error: --dir {args.dir}: {what}", file=sys.stderr)
        return 2
    paths = shipped_scenarios(args.dir)
    if not paths:
        print(f"error: no scenario files in {args.dir or 'sumo_scenarios/'}", file=sys.stderr)
        return 2
    rows: list[tuple[str, str, str, str, str]] = []
    failed = 0
    skipped = []
    for path in paths:
        kind = _other_kind(path)
        if (
            kind is not None
        ):  # a study or suite file beside its base scenarios (studies/): not a broken scenario
            skipped.append(f"{path.name} ({kind})")
            continue
        try:
            s = load_scenario(path)
        except ScenarioError as exc:
            print(f"error: {exc}", file=sys.stderr)
            failed += 1
            continue
        if args.paths:
            print(path)
            continue
        egos = f"{len(s.egos)} ego" + ("s" if len(s.egos) > 1 else "")
        rows.append((s.name, s.network.stem.removesuffix(".net"), egos, f"{s.duration_s:g} s", s.description))
    if rows:
        header = ("name", "network", "egos", "duration", "description")
        widths = [max(len(r[i]) for r in [header, *rows]) for i in range(4)]
        for r in [header, *rows]:
            print("  ".join(r[i].ljust(widths[i]) for i in range(4)) + "  " + r[4])
    if skipped:
        print(f"note: not scenario files, skipped: {', '.join(skipped)}", file=sys.stderr)
    if not rows and not failed and not args.paths:
        print(f"error: no scenario files in {args.dir or 'sumo_scenarios/'}", file=sys.stderr)
        return 2
    return 2 if failed else 0


def _other_kind(path: Path) -> str | None:
    """'study file' or 'suite file' for a TOML file of that kind (they sit beside scenarios), else None."""
    from cosim.scenario import tomllib

    try:
        data = tomllib.loads(path.read_text(encoding="utf-8-sig"))
    except (OSError, ValueError):
        return None  # the scenario loader reports it
    if "network" in data:
        return None
    if isinstance(data.get("scenario"), str):
        return "study file: cosim study"
    if isinstance(data.get("case"), list):
        return "suite file: cosim regress"
    return None
