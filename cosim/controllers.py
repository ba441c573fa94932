"""Controllers by name: the MPCs of `control` and SUMO's built-in ACC car-following model as a baseline.

``safe_tube`` (default), ``conformal_tube`` (the paper's), ``fixed_alpha_tube`` and ``nominal`` are built from
`control.CONTROLLERS`, one object per ego, so each ego's QP is set up once and only updated every step. ``sumo_acc`` is SUMO's ACC car-following model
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

from control.registry import CONTROLLERS, settings_class
from control.settings import MPCSettings


def _sumo_acc(settings: Any, calibration_scores: Any = None, **kw: Any) -> Any:
    raise ValueError("sumo_acc is SUMO's own car-following model: the SUMO session runs it")


CONTROLLERS.register(
    "sumo_acc",
    _sumo_acc,
    summary="SUMO's ACC car-following model with the MPC's limits, on ground truth (baseline)",
    external=True,
    options=(),
    settings=MPCSettings,
)
CONTROLLER_NAMES = CONTROLLERS.names()
"""Names registered at import (kept for callers; new code reads control.CONTROLLERS)."""
EXTERNAL_CONTROLLERS = frozenset(n for n in CONTROLLERS if CONTROLLERS.entry(n).meta.get("external"))
"""Controllers that SUMO runs itself (no acceleration is applied by the loop)."""


def mpc_settings(overrides: Mapping[str, Any] | None = None, name: str = "conformal_tube") -> Any:
    """Controller ``name``'s settings class (`control.settings_class`: `control.MPCSettings` for the paper's, a
    subclass for safe_tube) with the scenario's ``[controller.settings]`` applied on top of its defaults."""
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
    entry = CONTROLLERS.entry(name)
    s = mpc_settings(settings, name)
    if entry.meta.get("external"):
        return {e: EgoController(name, None, s) for e in ego_ids}
    kw: dict[str, Any] = {}
    if "alpha" in entry.meta.get("options", ()) and alpha is not None:
        kw["alpha"] = alpha
    return {e: EgoController(name, entry.obj(s, calibration_scores, **kw), s) for e in ego_ids}
