"""The project's one JSON writer: strict JSON (RFC 8259), non-finite numbers written as ``null``, atomic files.

Every JSON file the project writes goes through :func:`write_json` (or :func:`dumps`): metrics.json of
``cosim run`` and ``cosim kinematic``, study summaries, ``cosim evaluate``'s results.json, model cards. It lives in
the lowest layer (``perception`` needs it for model cards; ``cosim`` imports it; ``control`` writes no files).

One rule for numbers that JSON cannot hold: NaN, +inf and -inf are written as ``null`` (Python's ``json`` would
write the non-standard ``NaN`` / ``Infinity`` that jq, JavaScript and most JSON readers reject). A reader cannot
tell an infinite quantile from a missing one: where that matters the writer's schema says what ``null`` means
(e.g. ``q: null`` = no finite conformal quantile with that many scores). Numpy scalars and arrays become Python
numbers and lists, tuples become lists, mapping keys become strings, ``Path`` and ``str`` enums their text,
dataclasses their fields. Anything else is a ``TypeError`` naming where in the document it sits.

    >>> import math
    >>> dumps({"a": math.inf, "b": [1.5, float("nan")]}, indent=None)
    '{"a": null, "b": [1.5, null]}\\n'
"""

from __future__ import annotations

import dataclasses
import enum
import json
import math
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path, PurePath
from typing import Any

import numpy as np

__all__ = ["dumps", "read_json", "to_json_value", "write_json"]


def to_json_value(x: Any, _where: str = "") -> Any:
    """``x`` as plain JSON values (dict, list, str, int, float, bool, None), non-finite floats as None."""
    if x is None or isinstance(x, str) and not isinstance(x, enum.Enum):
        return x
    if isinstance(x, bool | np.bool_):
        return bool(x)
    if isinstance(x, int | np.integer) and not isinstance(x, enum.Enum):
        return int(x)
    if isinstance(x, float | np.floating):
        v = float(x)
        return v if math.isfinite(v) else None
    if isinstance(x, enum.Enum):
        return to_json_value(x.value, _where)
    if isinstance(x, Mapping):
        return {str(k): to_json_value(v, f"{_where}.{k}" if _where else str(k)) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        return to_json_value(x.tolist(), _where)
    if isinstance(x, list | tuple):
        return [to_json_value(v, f"{_where}[{i}]") for i, v in enumerate(x)]
    if isinstance(x, PurePath):
        return str(x)
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        return to_json_value({f.name: getattr(x, f.name) for f in dataclasses.fields(x)}, _where)
    raise TypeError(f"{_where or 'document'}: cannot write {type(x).__name__} as JSON (got {x!r:.80})")


def dumps(x: Any, *, indent: int | None = 2) -> str:
    """Strict JSON text of ``x`` (see the module docstring for the conversions), with a final newline."""
    return json.dumps(to_json_value(x), indent=indent, allow_nan=False) + "\n"


def write_json(path: str | os.PathLike[str], x: Any, *, indent: int | None = 2) -> Path:
    """Write ``x`` as strict JSON to ``path`` atomically (a temp file in the same folder, then a rename), so a
    reader or a killed process never sees half a file. Returns the path. Conversion errors are raised before
    anything is written."""
    p = Path(path)
    text = dumps(x, indent=indent)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        # mkstemp makes the file private (0600); a results file gets the mode open() would give it
        os.fchmod(fd, 0o666 & ~_UMASK)
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return p


def _read_umask() -> int:
    mask = os.umask(0)  # the only portable way to read it: once, at import (not thread-safe later)
    os.umask(mask)
    return mask


_UMASK = _read_umask()


def _reject_constant(name: str) -> Any:
    raise ValueError(f"not strict JSON: {name}")


def read_json(path: str | os.PathLike[str]) -> Any:
    """Read a JSON file strictly: ``NaN`` / ``Infinity`` (which this writer never produces) are a ValueError
    naming the file; so is malformed JSON."""
    p = Path(path)
    try:
        return json.loads(p.read_text(encoding="utf-8"), parse_constant=_reject_constant)
    except ValueError as exc:  # json.JSONDecodeError is a ValueError
        raise ValueError(f"{p}: {exc}") from exc
