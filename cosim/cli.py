"""The `cosim` console script: one entry point, one subcommand per module in `cosim/commands/`.

Each subcommand module exposes `register(subparsers)`, which adds its parser and sets `func(args) -> int`.
`main(argv)` returns the exit code, so tests call it with an argument list.

Imports are lazy: `main` imports only the module of the subcommand being run (the others appear in ``cosim --help``
by their one-line summary from `COMMANDS`), so ``cosim --help`` and a refused scenario never import torch.
Adding a subcommand: its module in `cosim/commands/` and one line in `COMMANDS`.
The error contract of every subcommand (`cosim.errors`): a user error prints ``error: <message>``
on stderr and returns 2, without a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any, NoReturn

# The loop manages its own threads (the renderer plus one-intra-op-thread inference workers); OpenMP pools on top
# oversubscribe the cores: the scale-50 check read 0.99-1.01x real time with OMP_NUM_THREADS=1 and 0.78x without
# (alternating, same window). Set before any subcommand imports torch or numpy; an explicit setting wins.
os.environ.setdefault("OMP_NUM_THREADS", "1")
# Every figure the tool makes goes to a file through Agg (the study report through matplotlib's object API, the
# others after matplotlib.use("Agg")), so a backend named by the environment is never used; but an unusable one
# (MPLBACKEND=bogus, a desktop's or a notebook's name) made `import matplotlib` raise: a traceback after a whole
# study had run, and no report.
os.environ["MPLBACKEND"] = "agg"

from cosim.errors import EXIT_BAD_INPUT, EXIT_INTERRUPTED, is_user_error  # noqa: E402

COMMANDS: dict[str, str] = {
    "run": "run one scenario in closed loop and write its trace, metrics, figure (and video)",
    "scenarios": "list the shipped scenarios (name and description)",
    "kinematic": "closed-loop check of the conformal tube MPC on the paper's kinematic model (no SUMO)",
    "train": "train, prune and calibrate the deep-ensemble headway estimator",
    "evaluate": "evaluate the deep ensemble: MAE, coverage, FGSM, OOD; figures and a results table",
    "study": "run a safety study: base scenario x controllers x perceptions x weathers x seeds x axes",
    "report": "rebuild a study's report (report.md, summary.json, figures) from its results.parquet",
    "compare": "compare two study folders of one design (before / after a change), episode by episode",
    "regress": "run a regression suite (scenario x controller x perception x seed) against stored references",
}
"""Subcommand -> one-line summary (the module cosim.commands.<name> holds its parser)."""


def build_parser(only: str | None = None, *, lazy: bool = False) -> argparse.ArgumentParser:
    """The full parser; with ``lazy=True`` only ``only``'s module is imported, the rest are summary stubs."""
    parser = argparse.ArgumentParser(
        prog="cosim",
        description="Camera-based ACC under perception uncertainty: SUMO co-simulation, deep-ensemble perception "
        "with conformal calibration, conformal tube MPC.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, summary in COMMANDS.items():
        if not lazy or name == only:
            importlib.import_module(f"cosim.commands.{name}").register(sub)
        else:
            sub.add_parser(name, help=summary, add_help=False)
    return parser


def _command_of(argv: Sequence[str]) -> str | None:
    """The subcommand named in argv (the first word that is not an option), if any."""
    for a in argv:
        if not a.startswith("-"):
            return a if a in COMMANDS else None
    return None


EXIT_BROKEN_PIPE = 141
"""Exit code when the reader of stdout went away (128 + SIGPIPE, what a shell reports for such a pipe)."""


def main(argv: Sequence[str] | None = None) -> int:
    """The `cosim` command; returns its exit code."""
    if argv is None:  # the console script: the process ends with this command
        try:
            code = _main(sys.argv[1:])
        except BrokenPipeError:
            # the reader of stdout left (`cosim scenarios | head`): no traceback; what the command wrote to files is
            # complete. stdout goes to /dev/null so that the final flush does not fail again.
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
            code = EXIT_BROKEN_PIPE
        _exit(code)
    return _main(list(argv))


def _exit(code: int) -> NoReturn:
    """End the process as a normal exit does, without the interpreter's teardown of every module: non-daemon
    threads are joined (thread and process pools shut down), the atexit handlers run and the standard streams
    are flushed, then `os._exit`. The teardown cost 0.7 s after torch was imported (`cosim run` with the
    ensemble) and 0.1 s after matplotlib (measured 2026-12-17), for nothing: each command has closed its files
    by the time it returns. An exception out of the command exits the normal way (its traceback printed)."""
    import atexit

    shutdown = getattr(threading, "_shutdown", None)
    if shutdown is None:  # pragma: no cover - an interpreter without it: the normal exit
        sys.exit(code)
    shutdown()
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # closed, or its reader left
            pass
    os._exit(code)


def _main(argv: list[str]) -> int:
    parser = build_parser(_command_of(argv), lazy=True)
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) and usage errors (2) return their code instead of exiting
        return exc.code if isinstance(exc.code, int) else 2
    if getattr(args, "func", None) is None:
        parser.print_help(sys.stderr)
        return 2
    with _sigterm_as_interrupt():
        try:
            return int(args.func(args))
        except KeyboardInterrupt:
            print("error: interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED
        except Exception as exc:
            if not is_user_error(exc):
                raise  # a bug: keep its traceback
            print(f"error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT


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
