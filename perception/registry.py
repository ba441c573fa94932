"""A tiny name -> object registry, one per kind of pluggable part (controllers, perception providers, weather
effects, lead manoeuvres, study samplers, shipped ensemble models).

Each kind's registry lives in the package that owns the kind (``control.CONTROLLERS``, ``cosim.providers.PROVIDERS``,
``cosim.render.weather.EFFECTS``, ``cosim.manoeuvres.MANOEUVRES``, ``perception.models.MODELS``); scenario
validation, CLI choices and the generated docs all read the registry, so adding a part is one file that registers
itself plus its tests. The class sits in ``perception`` because it is the lowest library: ``control`` and
``cosim`` may import it, and it imports nothing.

    >>> COLOURS: Registry[str] = Registry("colour")
    >>> _ = COLOURS.register("red", "#f00", summary="the colour of stop lights", default=True)
    >>> COLOURS.get("red"), COLOURS.default, COLOURS.names()
    ('#f00', 'red', ('red',))
    >>> COLOURS.get("blue")
    Traceback (most recent call last):
    perception.registry.UnknownNameError: unknown colour 'blue' (valid: red)

Registration must stay cheap (no torch, no SUMO): register a factory or a class whose heavy imports happen when it
is called, so ``cosim --help`` and every error stay fast.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar, overload

T = TypeVar("T")

__all__ = ["Entry", "Registry", "UnknownNameError"]


class UnknownNameError(ValueError):
    """A name that no entry of the registry has; the message lists the valid names."""


@dataclass(frozen=True)
class Entry(Generic[T]):
    """One registered part."""

    name: str
    obj: T
    summary: str = ""
    """One line for CLI help and the generated docs."""
    meta: Mapping[str, Any] = field(default_factory=dict)
    """Kind-specific facts a caller may need without building the part (e.g. ``external=True``)."""


class Registry(Generic[T]):
    """Names -> parts of one kind, in registration order, with an optional default name."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        """What the parts are, for messages: ``unknown <kind> 'x' (valid: ...)``."""
        self._entries: dict[str, Entry[T]] = {}
        self._default: str | None = None

    @overload
    def register(
        self,
        name: str,
        obj: None = None,
        *,
        summary: str = "",
        default: bool = False,
        replace: bool = False,
        **meta: Any,
    ) -> Callable[[T], T]: ...

    @overload
    def register(
        self,
        name: str,
        obj: T,
        *,
        summary: str = "",
        default: bool = False,
        replace: bool = False,
        **meta: Any,
    ) -> T: ...

    def register(
        self,
        name: str,
        obj: T | None = None,
        *,
        summary: str = "",
        default: bool = False,
        replace: bool = False,
        **meta: Any,
    ) -> T | Callable[[T], T]:
        """Add ``obj`` under ``name`` (or use as a decorator without ``obj``). ``default=True`` makes it the
        default; registering a taken name raises ValueError unless ``replace=True``."""

        def add(o: T) -> T:
            if not name or not isinstance(name, str):
                raise ValueError(f"{self.kind} name must be a non-empty string (got {name!r})")
            if name in self._entries and not replace:
                raise ValueError(f"{self.kind} {name!r} is already registered")
            doc = summary or (getattr(o, "__doc__", None) or "").strip().split("\n")[0]
            self._entries[name] = Entry(name, o, doc, dict(meta))
            if default:
                self._default = name
            return o

        return add if obj is None else add(obj)

    def check(self, name: object) -> str:
        """``name`` if registered, else UnknownNameError listing the valid names."""
        if not isinstance(name, str) or name not in self._entries:
            raise UnknownNameError(f"unknown {self.kind} {name!r} (valid: {', '.join(self._entries)})")
        return name

    def get(self, name: str) -> T:
        return self._entries[self.check(name)].obj

    def entry(self, name: str) -> Entry[T]:
        return self._entries[self.check(name)]

    def names(self) -> tuple[str, ...]:
        return tuple(self._entries)

    @property
    def default(self) -> str:
        """The default name (the one marked ``default=True`` last, else the first registered)."""
        if self._default is not None:
            return self._default
        if not self._entries:
            raise LookupError(f"no {self.kind} is registered")
        return next(iter(self._entries))

    def set_default(self, name: str) -> None:
        self._default = self.check(name)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        return f"Registry({self.kind!r}: {', '.join(self._entries)})"
