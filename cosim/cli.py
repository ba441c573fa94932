"""The `cosim` console script: one entry point, one subcommand per module in `cosim/commands/`.

Each subcommand module exposes `register(subparsers)`, which adds its parser and sets `func(args) -> int`.
`main(argv)` returns the exit code, so tests call it with an argument list.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any

COMMANDS = ("run", "scenarios", "kinematic", "train", "evaluate")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cosim",
        description="Camera-based ACC under perception uncertainty: SUMO co-simulation, deep-ensemble perception "
        "with conformal calibration, conformal tube MPC.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"cosim.commands.{name}").register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) and usage errors (2) return their code instead of exiting
        return exc.code if isinstance(exc.code, int) else 2
    if getattr(args, "func", None) is None:
        parser.print_help(sys.stderr)
        return 2
    with _sigterm_as_interrupt():
        return int(args.func(args))


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """SIGTERM raises KeyboardInterrupt("SIGTERM"), as Ctrl-C does: partial results are written and temporary
    folders removed by the same `finally` blocks (the default SIGTERM action kills without running them)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt("SIGTERM")

    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
