"""Controllers by name: the registry that scenario validation, ``cosim run --controller`` and the docs read.

A factory is ``f(settings, calibration_scores, **options) -> Controller``. Entry meta: ``options`` (the keyword
options it takes, e.g. ``("alpha",)`` for the fixed-alpha tube; a scenario's ``controller.alpha`` is passed and
validated only for a controller that takes it), ``settings`` (its settings dataclass: `MPCSettings` or a
subclass, whose defaults a scenario's ``[controller.settings]`` fills; default `MPCSettings`) and ``external``
(True for a controller the simulator runs itself, such as SUMO's ACC model, registered by ``cosim.controllers``).
Adding a controller: one module that defines it and calls ``CONTROLLERS.register(name, factory, summary=...,
options=(...), settings=...)``, imported from ``control/__init__.py``; ``default=True`` makes it what a scenario
that names none gets.

``safe_tube`` is the product's default (a departure from the paper: docs/controller.md); ``conformal_tube`` is
the paper's Prop. 5 MPC (with ``qhat_cap = alpha_floor = "none"``: the exact QP).

    >>> sorted(n for n in CONTROLLERS if not CONTROLLERS.entry(n).meta.get("external"))[:4]
    ['conformal_tube', 'fixed_alpha_tube', 'nominal', 'safe_tube']
    >>> CONTROLLERS.default, settings_class("safe_tube").__name__, settings_class("conformal_tube").__name__
    ('safe_tube', 'SafeTubeSettings', 'MPCSettings')
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import fields
from typing import Any

from numpy.typing import ArrayLike

from control.safe_tube import SafeTubeMPC, SafeTubeSettings
from control.settings import MPCSettings
from control.tube_mpc import ConformalTubeMPC, Controller, FixedAlphaTubeMPC, NominalMPC, _sorted_scores
from perception.registry import Registry

__all__ = ["CONTROLLERS", "CONTROLLER_NAMES", "coerce_settings", "make_controller", "settings_class"]

CONTROLLERS: Registry[Callable[..., Controller]] = Registry("controller")


def _no_options(name: str, kw: dict[str, Any]) -> None:
    if kw:
        raise ValueError(f"{name} takes no options, got {sorted(kw)}")


def _settings(name: str, settings: MPCSettings | None) -> MPCSettings:
    """The controller's own defaults for None; otherwise exactly its settings class."""
    cls = settings_class(name)
    if settings is None:
        return cls()
    if type(settings) is not cls:
        raise ValueError(
            f"{name} needs settings of type {cls.__name__} (or None for its defaults), got {type(settings).__name__}"
        )
    return settings


def _conformal_tube(settings: MPCSettings | None, calibration_scores: Any = None, **kw: Any) -> Controller:
    _no_options("conformal_tube", kw)
    s = _settings("conformal_tube", settings)
    return ConformalTubeMPC(s, _sorted_scores(calibration_scores, "conformal_tube"))


def _fixed_alpha_tube(settings: MPCSettings | None, calibration_scores: Any = None, **kw: Any) -> Controller:
    if set(kw) != {"alpha"}:
        raise ValueError(f"fixed_alpha_tube needs exactly the option alpha=..., got {sorted(kw)}")
    s = _settings("fixed_alpha_tube", settings)
    return FixedAlphaTubeMPC(s, _sorted_scores(calibration_scores, "fixed_alpha_tube"), kw["alpha"])


def _nominal(settings: MPCSettings | None, calibration_scores: Any = None, **kw: Any) -> Controller:
    _no_options("nominal", kw)
    return NominalMPC(_settings("nominal", settings), calibration_scores)


def _safe_tube(settings: MPCSettings | None, calibration_scores: Any = None, **kw: Any) -> Controller:
    _no_options("safe_tube", kw)
    s = _settings("safe_tube", settings)
    return SafeTubeMPC(s, _sorted_scores(calibration_scores, "safe_tube"))  # type: ignore[arg-type]


def settings_class(name: str) -> type[MPCSettings]:
    """The settings dataclass of controller ``name`` (UnknownNameError listing the valid names)."""
    cls: type[MPCSettings] = CONTROLLERS.entry(name).meta.get("settings", MPCSettings)
    return cls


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
    name: str, settings: MPCSettings | None = None, calibration_scores: ArrayLike | None = None, **kw: Any
) -> Controller:
    """Controller by registered name: "safe_tube" (default), "conformal_tube", "fixed_alpha_tube" (needs
    alpha=...), "nominal", ...; ``settings`` None gives the controller's own defaults, otherwise an instance of
    exactly `settings_class(name)`. An unknown name lists the valid ones."""
    if CONTROLLERS.entry(name).meta.get("external"):
        raise ValueError(f"controller {name!r} is run by the simulator, not built here")
    return CONTROLLERS.get(name)(settings, calibration_scores, **kw)


CONTROLLERS.register(
    "conformal_tube",
    _conformal_tube,
    summary="the paper's conformal tube MPC (Prop. 5): qhat a decision variable, bound 1 - 2 alpha_hat",
    options=(),
    settings=MPCSettings,
)
CONTROLLERS.register(
    "fixed_alpha_tube",
    _fixed_alpha_tube,
    summary="tube MPC at a fixed quantile q(alpha) (Prop. 4); needs controller.alpha",
    options=("alpha",),
    settings=MPCSettings,
)
CONTROLLERS.register(
    "nominal",
    _nominal,
    summary="certainty-equivalent MPC on the estimate (no tube)",
    options=(),
    settings=MPCSettings,
)
CONTROLLERS.register(
    "safe_tube",
    _safe_tube,
    summary="default: conformal tube with a braking-lead backup (RSS-like), comfort limits, time gap, standstill",
    default=True,
    options=(),
    settings=SafeTubeSettings,
)

CONTROLLER_NAMES: tuple[str, ...] = ("conformal_tube", "fixed_alpha_tube", "nominal", "safe_tube")
"""The controllers `control` builds; every registered name (sumo_acc too) is in `CONTROLLERS`."""
