"""Controllers by name: the MPCs of `control` (its registry) and SUMO's built-in ACC car-following model as a
baseline.

``safe_tube`` (default), ``conformal_tube`` (the paper's), ``fixed_alpha_tube`` and ``nominal`` are built by
`control.make_controller`, one object per ego, so each ego's QP is set up once and only updated every step. ``sumo_acc`` is SUMO's ACC car-following model
(Milanes & Shladover) with the same acceleration limits and time gap, seeing ground truth without delay: the SUMO
session drives that ego itself, so the loop issues no `setAcceleration` for it and records what SUMO applied.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from control.registry import CONTROLLER_NAMES as _LIB_NAMES
from control.registry import DEFAULT_CONTROLLER

CONTROLLER_NAMES = (*_LIB_NAMES, "sumo_acc")
EXTERNAL_CONTROLLERS = frozenset({"sumo_acc"})
"""Controllers that SUMO runs itself (no acceleration is applied by the loop)."""
__all__ = [
    "CONTROLLER_NAMES",
    "DEFAULT_CONTROLLER",
    "EXTERNAL_CONTROLLERS",
    "EgoController",
    "make_controllers",
]


def settings_class(name: str) -> type:
    """The settings dataclass of a controller name (`control.MPCSettings` for ``sumo_acc``: its limits)."""
    from control import MPCSettings
    from control.registry import settings_class as lib_settings_class

    return MPCSettings if name in EXTERNAL_CONTROLLERS else lib_settings_class(name)


def mpc_settings(overrides: Mapping[str, Any] | None = None, name: str = "conformal_tube") -> Any:
    """The settings of controller ``name`` (its class's defaults) with the scenario's ``[controller.settings]``
    applied on top."""
    base = settings_class(name)()
    overrides = dict(overrides or {})
    valid = {f.name for f in dataclasses.fields(base)}
    for key in overrides:
        if key not in valid:
            raise ValueError(f"controller.settings: unknown key {key!r} (valid: {', '.join(sorted(valid))})")
    return dataclasses.replace(base, **overrides)


@dataclass
class EgoController:
    """One ego's controller: `mpc` is None for a controller SUMO runs itself (`external`)."""

    name: str
    mpc: Any
    settings: Any

    @property
    def external(self) -> bool:
        return self.mpc is None


def make_controllers(
    name: str,
    ego_ids: Sequence[str],
    calibration_scores: NDArray[np.float64],
    settings: Mapping[str, Any] | None = None,
    alpha: float | None = None,
) -> dict[str, EgoController]:
    """One controller per ego, by name; an unknown name lists the valid ones."""
    if name not in CONTROLLER_NAMES:
        raise ValueError(f"unknown controller {name!r} (valid: {', '.join(CONTROLLER_NAMES)})")
    s = mpc_settings(settings, name)
    if name in EXTERNAL_CONTROLLERS:
        return {e: EgoController(name, None, s) for e in ego_ids}
    from control import make_controller

    kw: dict[str, Any] = {}
    if name == "fixed_alpha_tube" and alpha is not None:
        kw["alpha"] = alpha
    return {e: EgoController(name, make_controller(name, s, calibration_scores, **kw), s) for e in ego_ids}
