"""The scenario schema's one source: dataclass fields whose metadata (doc, unit, bounds, choices) drive both the
reader (`cosim.scenario`) and the generated table in sumo_scenarios/README.md.

Why dataclasses with metadata rather than pydantic models: the scenario objects already are frozen dataclasses that
every module uses (and the libraries' settings, `control.MPCSettings`, `perception.synthetic.HeteroscedasticErrorModel`,
`cosim.render.CameraSpec`, are dataclasses too), the pinned messages ``<file>: <dotted.key> ... (got ...)`` come out
exactly without translating another library's error objects, and no dependency is added.

    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Demo:
    ...     speed_mps: float = setting(15.0, "start speed", ge=0.0)
    >>> import dataclasses; dataclasses.fields(Demo)[0].metadata["ge"]
    0.0
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["REQUIRED", "setting", "doc_of"]

REQUIRED: Any = dataclasses.MISSING
"""Default of a key the file must give."""


def setting(
    default: Any = REQUIRED,
    doc: str = "",
    *,
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    choices: Sequence[str] | Callable[[], Sequence[str]] | None = None,
    default_doc: str | None = None,
    compare: bool = True,
) -> Any:
    """A dataclass field with the schema's metadata: ``doc`` (one line, with the unit), bounds, choices (a sequence
    or a callable returning the names, e.g. a registry's ``names``) and ``default_doc`` (how the table shows a
    default that depends on other keys, e.g. "ego[0]'s lane")."""
    meta = {
        "doc": doc,
        "ge": ge,
        "gt": gt,
        "le": le,
        "lt": lt,
        "choices": choices,
        "default_doc": default_doc,
    }
    if default is REQUIRED:
        return dataclasses.field(metadata=meta, compare=compare)
    if isinstance(default, list | dict | set):
        raise TypeError("mutable defaults: use a tuple")
    return dataclasses.field(default=default, metadata=meta, compare=compare)


def doc_of(cls: type, name: str) -> str:
    """The doc line of a field (empty when it has none)."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            return str(f.metadata.get("doc", ""))
    raise KeyError(name)
