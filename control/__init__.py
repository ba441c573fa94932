"""Conformal tube MPC (paper Props. 4-5) and baselines, solved with PIQP. numpy + piqp only."""

from control.registry import CONTROLLERS
from control.settings import MPCSettings
from control.tube_mpc import (
    CONTROLLER_NAMES,
    ConformalTubeMPC,
    Controller,
    FixedAlphaTubeMPC,
    NominalMPC,
    Plan,
    PlanStatus,
    make_controller,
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
    "make_controller",
]
