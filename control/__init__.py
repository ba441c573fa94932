"""Conformal tube MPC (paper Props. 4-5), the default ``safe_tube`` controller and baselines, solved with PIQP;
the plant model of eq. (2) (`control.plant`). numpy + piqp only."""

from control.plant import kinematic_matrices, lead_stop_shortfall, prediction_matrices, propagate_tube
from control.registry import CONTROLLER_NAMES, CONTROLLERS, coerce_settings, make_controller, settings_class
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
    "ConformalTubeMPC",
    "Controller",
    "FixedAlphaTubeMPC",
    "MPCSettings",
    "NominalMPC",
    "Plan",
    "PlanStatus",
    "SafeTubeMPC",
    "SafeTubeSettings",
    "coerce_settings",
    "kinematic_matrices",
    "lead_stop_shortfall",
    "make_controller",
    "prediction_matrices",
    "propagate_tube",
    "settings_class",
]
