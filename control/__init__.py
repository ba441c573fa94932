"""Conformal tube MPC (paper Props. 4-5), the default ``safe_tube`` controller and baselines, solved with PIQP;
the plant model of eq. (2). numpy + piqp only."""

from control.plant import kinematic_matrices, lead_stop_shortfall, propagate_tube
from control.registry import (
    CONTROLLER_NAMES,
    CONTROLLERS,
    DEFAULT_CONTROLLER,
    ControllerEntry,
    make_controller,
    register_controller,
    settings_class,
)
from control.safe_tube import SafeTubeMPC, SafeTubeSettings
from control.settings import MPCSettings
from control.tube_mpc import (
    ConformalTubeMPC,
    Controller,
    FixedAlphaTubeMPC,
    NominalMPC,
    Plan,
    PlanStatus,
)

__all__ = [
    "CONTROLLERS",
    "CONTROLLER_NAMES",
    "DEFAULT_CONTROLLER",
    "ConformalTubeMPC",
    "Controller",
    "ControllerEntry",
    "FixedAlphaTubeMPC",
    "MPCSettings",
    "NominalMPC",
    "Plan",
    "PlanStatus",
    "SafeTubeMPC",
    "SafeTubeSettings",
    "kinematic_matrices",
    "lead_stop_shortfall",
    "make_controller",
    "propagate_tube",
    "register_controller",
    "settings_class",
]
