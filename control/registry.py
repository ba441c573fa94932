"""Controllers by name: the registry that scenario validation, ``cosim run --controller`` and the docs read.

A factory is ``f(settings: MPCSettings, calibration_scores, **options) -> Controller``. Entry meta: ``options``
(the keyword options it takes, e.g. ``("alpha",)`` for the fixed-alpha tube; a scenario's ``controller.alpha``
is passed and validated only for a controller that takes it) and ``external`` (True for a controller the
simulator runs itself, such as SUMO's ACC model, registered by ``cosim.controllers``). Adding a controller: one
module that defines it and calls ``CONTROLLERS.register(name, factory, summary=..., options=(...))``, imported
from ``control/__init__.py``; ``default=True`` makes it what a scenario that names none gets.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from control.settings import MPCSettings
from control.tube_mpc import ConformalTubeMPC, Controller, FixedAlphaTubeMPC, NominalMPC, _sorted_scores
from perception.registry import Registry

__all__ = ["CONTROLLERS"]

CONTROLLERS: Registry[Callable[..., Controller]] = Registry("controller")


def _no_options(name: str, kw: dict[str, Any]) -> None:
    if kw:
        raise ValueError(f"{name} takes no options, got {sorted(kw)}")


def _conformal_tube(settings: MPCSettings, calibration_scores: Any = None, **kw: Any) -> Controller:
    _no_options("conformal_tube", kw)
    return ConformalTubeMPC(settings, _sorted_scores(calibration_scores, "conformal_tube"))


def _fixed_alpha_tube(settings: MPCSettings, calibration_scores: Any = None, **kw: Any) -> Controller:
    if set(kw) != {"alpha"}:
        raise ValueError(f"fixed_alpha_tube needs exactly the option alpha=..., got {sorted(kw)}")
    return FixedAlphaTubeMPC(settings, _sorted_scores(calibration_scores, "fixed_alpha_tube"), kw["alpha"])


def _nominal(settings: MPCSettings, calibration_scores: Any = None, **kw: Any) -> Controller:
    _no_options("nominal", kw)
    return NominalMPC(settings, calibration_scores)


CONTROLLERS.register(
    "conformal_tube",
    _conformal_tube,
    summary="the paper's conformal tube MPC (Prop. 5): qhat a decision variable, bound 1 - 2 alpha_hat",
    default=True,
    options=(),
)
CONTROLLERS.register(
    "fixed_alpha_tube",
    _fixed_alpha_tube,
    summary="tube MPC at a fixed quantile q(alpha) (Prop. 4); needs controller.alpha",
    options=("alpha",),
)
CONTROLLERS.register(
    "nominal", _nominal, summary="certainty-equivalent MPC on the estimate (no tube)", options=()
)
