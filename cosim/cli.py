"""The `cosim` console script: one entry point, one subcommand per module in `cosim/commands/`.

Each subcommand module exposes `register(subparsers)`, which adds its parser and sets `func(args) -> int`.
`main(argv)` returns the exit code, so tests call it with an argument list.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

COMMANDS = ("run", "scenarios", "kinematic", "train", "evaluate", "study", "report", "regress")


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser with every subcommand, or with `only` that one (its module alone is imported: fast start)."""
    parser = argparse.ArgumentParser(
        prog="cosim",
        description="Camera-based ACC under perception uncertainty: SUMO co-simulation, deep-ensemble perception "
        "with conformal calibration, conformal tube MPC.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS if only is None else (only,):
        importlib.import_module(f"cosim.commands.{name}").register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    # `cosim study ...` need not import torch for `cosim evaluate`'s parser: build the named subcommand only
    parser = build_parser(argv[0] if argv and argv[0] in COMMANDS else None)
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) and usage errors (2) return their code instead of exiting
        return exc.code if isinstance(exc.code, int) else 2
    if getattr(args, "func", None) is None:
        parser.print_help(sys.stderr)
        return 2
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
