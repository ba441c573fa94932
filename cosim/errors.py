"""The CLI's error contract, shared by every subcommand.

A user error (a bad file, option or setting) is raised as `InputError` (or one of the library errors that
`cosim.cli` maps the same way: `cosim.scenario.ScenarioError`, `perception.ensemble.WeightsError`); `cosim.cli.main`
prints ``error: <message>`` on stderr and returns `EXIT_BAD_INPUT` (2), with no traceback. A bug still raises.
The message names the file and the key or option where there is one: ``<file>: <dotted.key> ... (got ...)``.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

EXIT_OK = 0
"""Success."""
EXIT_FAILED = 1
"""The work ran and failed (or, for checks, did not pass); what was computed is kept."""
EXIT_BAD_INPUT = 2
"""Bad input: nothing was run (argparse's usage errors use the same code)."""
EXIT_INTERRUPTED = 130
"""Ctrl-C (128 + SIGINT), as shells report it."""


class InputError(Exception):
    """Bad user input: the CLI prints ``error: <message>`` on stderr and exits 2, without a traceback."""


def check_out_dir(path: Path, option: str = "--out") -> Path:
    """Refuse an output folder that cannot be one (an existing file, or a file among its parents) before any work
    starts; returns the path. Creating it is left to the writer."""
    p = Path(path)
    for q in (p, *p.parents):
        if q.exists():
            if not q.is_dir():
                what = "exists and is not a folder" if q == p else f"is under {q}, which is a file"
                raise InputError(f"{option} {p}: {what}")
            break
    return p


# Exceptions that mean bad user input, by module: a module that was never imported cannot have raised its error,
# so the lookup imports nothing (torch stays unloaded for `cosim --help` and every early error).
USER_ERRORS = (
    ("cosim.errors", "InputError"),
    ("cosim.scenario", "ScenarioError"),
    ("perception.ensemble.io", "WeightsError"),
)
"""(module, class) of the exceptions the CLI reports as ``error: ...``, exit 2."""


def is_user_error(exc: BaseException) -> bool:
    """Whether ``exc`` is bad user input (one of `USER_ERRORS`), not a bug."""
    types = tuple(getattr(m, name) for mod, name in USER_ERRORS if (m := sys.modules.get(mod)) is not None)
    return isinstance(exc, types)


def json_option_error(path: Path | None, option: str = "--json") -> str | None:
    """Why ``path`` cannot take a results file (a folder, or a file among its parents), or None: checked before a
    measuring command's work, since the file is written after it."""
    if path is None:
        return None
    if path.is_dir():
        return f"{option} {path}: is a folder, not a file"
    try:
        check_out_dir(path.parent, option)
    except InputError as exc:
        return str(exc)
    return None


def report_results(compute: Callable[[], Any], json_path: Path | None) -> int:
    """The tail of a measuring command (``python -m cosim.ood_calibration``, ``cosim.presence_calibration``): run
    `compute`; a ValueError, an OSError or any of `USER_ERRORS` (a missing weights folder) is bad input
    (``error: ...`` on stderr, `EXIT_BAD_INPUT`, no traceback); the results are printed as JSON and, with
    `json_path`, also written there."""
    from perception.jsonio import dumps, write_json

    try:
        res = compute()
    except Exception as exc:  # noqa: BLE001 - a bug (not a user error) is raised again below
        if not (isinstance(exc, (ValueError, OSError)) or is_user_error(exc)):
            raise
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(dumps(res), end="")
    if json_path is not None:
        write_json(json_path, res)
    return EXIT_OK
