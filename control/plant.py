"""The plant model of the paper's eq. (2) and the tube of Prop. 3, for x = [d, dv, v] (headway m, relative speed
m/s, ego speed m/s) and the ego acceleration a held over one prediction step dt.

Control owns this model: the MPCs condense their QPs through it. Perception does not need it (the state box of
Prop. 2 is built from estimates and odometry alone), so `perception` does not import `control` and `control`
does not reach into `perception` for its own dynamics.

The braking-lead bound of the default controller (`lead_stop_shortfall`) lives here too: how far a lead that
brakes as hard as allowed, and stops, can fall short of the constant-speed path that eq. (2) assumes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["kinematic_matrices", "lead_stop_shortfall", "prediction_matrices", "propagate_tube"]

FloatArray = NDArray[np.float64]


def kinematic_matrices(dt: float) -> tuple[FloatArray, FloatArray]:
    """A, B of the paper's eq. (2) for x = [d, dv, v] (lead at constant speed over dt): x+ = A x + B a."""
    A = np.array([[1.0, dt, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    B = np.array([-0.5 * dt * dt, -dt, dt])
    return A, B


def propagate_tube(
    xbar0: ArrayLike, r0: ArrayLike, accels: ArrayLike, dt: float | Sequence[float]
) -> tuple[FloatArray, FloatArray]:
    """Tube of Prop. 3: xbar_{i} = A xbar_{i-1} + B a_{i-1}, r_i = |A| r_{i-1}; returns (N+1, 3) arrays.

    ``dt``: one step duration for every step, or one per acceleration (a non-uniform horizon, as ``safe_tube``'s
    short first step). The box at step i is xbar_i +- q r_i for the quantile q in use.
    """
    x = np.asarray(xbar0, dtype=np.float64)
    r = np.asarray(r0, dtype=np.float64)
    a = np.asarray(accels, dtype=np.float64).ravel()
    if x.shape != (3,) or r.shape != (3,):
        raise ValueError(f"xbar0 and r0 must have shape (3,), got {x.shape} and {r.shape}")
    steps = _steps(dt, a.size)
    # x+ = A x + B a and r+ = |A| r written out on Python floats: the same products and sums in the same order as
    # the matrix form (bit for bit where numpy uses no fused multiply-add; tested), 8x faster than 3x3 numpy
    # products per step; the loop propagates every ego's planned tube each step (the MPC, the recorded clearance)
    d, dv, v = (float(t) for t in x)
    rd, rdv, rv = (float(t) for t in r)
    xs_l = [(d, dv, v)]
    rs_l = [(rd, rdv, rv)]
    for h, acc in zip(steps, a.tolist()):
        d, dv, v = (d + h * dv) + (-0.5 * h * h) * acc, dv + (-h) * acc, v + h * acc
        rd = rd + h * rdv
        xs_l.append((d, dv, v))
        rs_l.append((rd, rdv, rv))
    return np.array(xs_l), np.array(rs_l)


def _steps(dt: float | Sequence[float], n: int) -> list[float]:
    if isinstance(dt, (int, float)):
        steps = [float(dt)] * n
    else:
        steps = [float(x) for x in dt]
    if len(steps) != n:
        raise ValueError(f"dt must be one number or one per acceleration ({n}), got {len(steps)}")
    if not all(x > 0.0 and math.isfinite(x) for x in steps):
        raise ValueError(f"dt must be > 0, got {dt!r}")
    return steps


def prediction_matrices(steps_s: Sequence[float]) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Condensed eq. (2) over a horizon of step durations ``steps_s`` (K steps): x_k = Phi_k x_0 + Gam_k a and the
    tube's half-size r_k = AbsPow_k r_0 (Prop. 3), k = 0..K. Returns Phi (K+1, 3, 3), Gam (K+1, 3, K),
    AbsPow (K+1, 3, 3)."""
    steps = _steps(list(steps_s), len(steps_s))
    K = len(steps)
    Phi = np.empty((K + 1, 3, 3))
    Gam = np.zeros((K + 1, 3, K))
    absPow = np.empty((K + 1, 3, 3))
    Phi[0] = absPow[0] = np.eye(3)
    for k in range(1, K + 1):
        A, B = kinematic_matrices(steps[k - 1])
        Phi[k] = A @ Phi[k - 1]
        Gam[k] = A @ Gam[k - 1]
        Gam[k][:, k - 1] = B
        absPow[k] = np.abs(A) @ absPow[k - 1]
    return Phi, Gam, absPow


def lead_stop_shortfall(v_lead_mps: float, brake_mps2: float, t_s: float) -> float:
    """How far (m) a lead at speed ``v_lead_mps`` that brakes at ``brake_mps2`` (< 0) from now on, and then stands
    (it stops, it does not reverse), falls short at time ``t_s`` of the constant-speed path v_lead t of eq. (2):

        e(t) = |b| t^2 / 2                    while t <= t_stop = v / |b|,
        e(t) = v t - v^2 / (2 |b|)            after (the lead stands at v^2 / (2 |b|)).

    e is non-decreasing in v and in t, so e at an upper bound of the lead's speed bounds the shortfall of every
    lead speed below it (the tube's lower corner uses the lowest lead speed: see docs/controller.md).
    A negative ``v_lead_mps`` counts as a standing lead (shortfall 0).
    """
    if not brake_mps2 < 0.0 or not math.isfinite(brake_mps2):
        raise ValueError(f"brake_mps2 must be a finite number < 0, got {brake_mps2!r}")
    if t_s < 0.0:
        raise ValueError(f"t_s must be >= 0, got {t_s!r}")
    v = v_lead_mps if v_lead_mps > 0.0 else 0.0
    b = -brake_mps2
    if v >= b * t_s:  # still braking at t
        return 0.5 * b * t_s * t_s
    return v * t_s - 0.5 * v * v / b
