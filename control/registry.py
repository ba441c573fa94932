"""The controllers of `control`, by name: one registry that the scenario schema, the CLI and the docs read.

Each entry names its class, its settings class (the defaults a scenario gets when it names the controller) and
the keyword options its constructor takes. ``safe_tube`` is the product's default (`DEFAULT_CONTROLLER`);
``conformal_tube`` is the paper's Prop. 5 MPC (with ``qhat_cap = alpha_floor = None``: the exact QP).

Example:
    >>> from control.registry import CONTROLLERS, make_controller, settings_class
    >>> sorted(CONTROLLERS)
    ['conformal_tube', 'fixed_alpha_tube', 'nominal', 'safe_tube']
    >>> settings_class("safe_tube").__name__, settings_class("conformal_tube").__name__
    ('SafeTubeSettings', 'MPCSettings')
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, fields
from typing import Any

from numpy.typing import ArrayLike

from control.safe_tube import SafeTubeMPC, SafeTubeSettings
from control.settings import MPCSettings
from control.tube_mpc import ConformalTubeMPC, Controller, FixedAlphaTubeMPC, NominalMPC, _sorted_scores

__all__ = [
    "CONTROLLERS",
    "CONTROLLER_NAMES",
    "DEFAULT_CONTROLLER",
    "ControllerEntry",
    "make_controller",
    "coerce_settings",
    "register_controller",
    "settings_class",
]


@dataclass(frozen=True)
class ControllerEntry:
    """One controller: how to build it from (settings, sorted calibration scores, **options)."""

    name: str
    build: Callable[..., Controller]
    """build(settings, scores_or_None, **options) -> Controller."""
    settings_cls: type[MPCSettings]
    """Its settings dataclass (`MPCSettings` or a subclass): the defaults of ``[controller.settings]``."""
    options: tuple[str, ...] = ()
    """Required keyword options (e.g. ``alpha`` of the fixed-alpha tube)."""
    needs_scores: bool = True
    """Whether it needs calibration scores."""
    summary: str = ""
    """One line for CLI help and docs."""


CONTROLLERS: dict[str, ControllerEntry] = {}
"""Registered controllers by name, in registration order."""

DEFAULT_CONTROLLER = "safe_tube"
"""What a scenario that names no controller gets (a departure from the paper: docs/controller.md)."""


def register_controller(entry: ControllerEntry) -> None:
    """Add a controller; a name can be registered once."""
    if entry.name in CONTROLLERS:
        raise ValueError(f"controller {entry.name!r} is already registered")
    CONTROLLERS[entry.name] = entry


def _entry(name: str) -> ControllerEntry:
    try:
        return CONTROLLERS[name]
    except KeyError:
        raise ValueError(f"unknown controller {name!r}; valid names: {', '.join(CONTROLLERS)}") from None


def settings_class(name: str) -> type[MPCSettings]:
    """The settings dataclass of controller ``name`` (ValueError listing the valid names for an unknown one)."""
    return _entry(name).settings_cls


def coerce_settings(name: str, settings: MPCSettings | None) -> MPCSettings:
    """Settings for controller ``name`` from settings of another class: the departures of ``settings`` from its
    own class's defaults, over ``name``'s defaults (None: ``name``'s defaults). Same class: unchanged."""
    cls = settings_class(name)
    if settings is None:
        return cls()
    if type(settings) is cls:
        return settings
    base = type(settings)()
    names = {f.name for f in fields(cls)}
    kept = {
        f.name: getattr(settings, f.name)
        for f in fields(settings)
        if f.name in names and getattr(settings, f.name) != getattr(base, f.name)
    }
    return cls(**kept)


def make_controller(
    name: str,
    settings: MPCSettings | None = None,
    calibration_scores: ArrayLike | None = None,
    **options: Any,
) -> Controller:
    """Controller by name. ``settings`` None: the controller's own defaults; otherwise an instance of exactly
    its settings class (`settings_class(name)`). Options: ``alpha`` for "fixed_alpha_tube", none otherwise."""
    e = _entry(name)
    if settings is None:
        settings = e.settings_cls()
    if type(settings) is not e.settings_cls:
        raise ValueError(
            f"{name} needs settings of type {e.settings_cls.__name__} (or None for its defaults), "
            f"got {type(settings).__name__}"
        )
    if set(options) != set(e.options):
        want = ", ".join(f"{o}=..." for o in e.options)
        raise ValueError(
            f"{name} "
            + (f"needs exactly the option(s) {want}" if want else "takes no options")
            + f", got {sorted(options)}"
        )
    scores = (
        _sorted_scores(calibration_scores, name) if e.needs_scores or calibration_scores is not None else None
    )
    return e.build(settings, scores, **options)


register_controller(
    ControllerEntry(
        "conformal_tube",
        lambda s, scores: ConformalTubeMPC(s, scores),
        MPCSettings,
        summary="the paper's conformal tube MPC (Prop. 5; qhat_cap = alpha_floor = none: the exact QP)",
    )
)
register_controller(
    ControllerEntry(
        "fixed_alpha_tube",
        lambda s, scores, alpha: FixedAlphaTubeMPC(s, scores, alpha),
        MPCSettings,
        options=("alpha",),
        summary="the paper's tube MPC at a fixed quantile q(alpha) (Prop. 4)",
    )
)
register_controller(
    ControllerEntry(
        "nominal",
        lambda s, scores: NominalMPC(s, scores),
        MPCSettings,
        needs_scores=False,
        summary="certainty-equivalent MPC on the estimate alone (ignores the box)",
    )
)
register_controller(
    ControllerEntry(
        "safe_tube",
        lambda s, scores: SafeTubeMPC(s, scores),
        SafeTubeSettings,
        summary="default: conformal tube with a braking lead, comfort limits, time gap, standstill status",
    )
)

CONTROLLER_NAMES: tuple[str, ...] = tuple(CONTROLLERS)
"""The registered names (a snapshot at import; `CONTROLLERS` is the live registry)."""
