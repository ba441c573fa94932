"""The plant model of eq. (2) and the Prop. 3 tube (control.plant): recursion and containment."""

from __future__ import annotations

import numpy as np
import pytest

from control.plant import kinematic_matrices, propagate_tube


def test_kinematic_matrices_are_eq_2():
    A, B = kinematic_matrices(0.5)
    np.testing.assert_array_equal(A, [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]])
    np.testing.assert_array_equal(B, [-0.125, -0.5, 0.5])


def test_perception_does_not_carry_the_plant():
    import perception.conformal as conformal

    assert not hasattr(conformal, "kinematic_matrices") and not hasattr(conformal, "propagate_tube")


def test_propagate_tube_recursion_and_containment():
    rng = np.random.default_rng(5)
    dt = 1.0
    A = np.array([[1, dt, 0], [0, 1, 0], [0, 0, 1.0]])
    B = np.array([-0.5 * dt**2, -dt, dt])
    for _ in range(100):
        xbar0 = np.array([rng.uniform(5, 50), rng.uniform(-5, 5), rng.uniform(0, 20)])
        r0 = np.array([rng.uniform(0, 2), rng.uniform(0, 2), 0.0])
        accels = rng.uniform(-6, 6, 3)
        xs, rs = propagate_tube(xbar0, r0, accels, dt)
        for i in range(3):
            np.testing.assert_allclose(xs[i + 1], A @ xs[i] + B * accels[i])
            np.testing.assert_allclose(rs[i + 1], np.abs(A) @ rs[i])
        # Any true state in the first box stays in every later box under the same accelerations.
        x = xbar0 + r0 * rng.uniform(-1, 1, 3)
        for i in range(3):
            x = A @ x + B * accels[i]
            assert np.all(np.abs(x - xs[i + 1]) <= rs[i + 1] + 1e-9)
    with pytest.raises(ValueError, match="shape"):
        propagate_tube([1.0, 2.0], [0, 0, 0], [0.0], 1.0)


def test_propagate_tube_is_the_matrix_recursion():
    """The scalar recursion is x+ = A x + B a, r+ = |A| r in the matrix form, to the last bits: the same products
    and sums (bit for bit where numpy's 3 x 3 products use no fused multiply-add, as on the AVX2 CPU where this
    was written; an FMA kernel rounds once per product-sum, hence the 1e-13 m here), so the MPC's and the
    recorded tube do not move when the implementation gets faster."""
    rng = np.random.default_rng(11)
    for k in range(400):
        xbar0 = rng.normal(size=3) * [20.0, 3.0, 10.0] + [30.0, 0.0, 15.0]
        r0 = np.abs(rng.normal(size=3))
        accels = rng.normal(size=25) * 2.0
        steps = 0.1 if k % 2 else [0.05] + [0.2] * 24  # uniform and safe_tube's short first step
        xs, rs = propagate_tube(xbar0, r0, accels, steps)
        x, r = xbar0.copy(), r0.copy()
        for i, h in enumerate([steps] * 25 if isinstance(steps, float) else steps):
            A, B = kinematic_matrices(h)
            x = A @ x + B * accels[i]
            r = np.abs(A) @ r
            np.testing.assert_allclose(xs[i + 1], x, rtol=0.0, atol=1e-13)
            np.testing.assert_allclose(rs[i + 1], r, rtol=0.0, atol=1e-13)
