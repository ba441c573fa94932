"""The headway-estimator protocol that the loop's perception provider wraps (docs/ARCHITECTURE.md)."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray


@runtime_checkable
class HeadwayEstimator(Protocol):
    """Maps batches of stereo images to a Gaussian headway estimate with calibration scores.

    ``estimate`` returns metres and m^2. A sample with no lead within range reads as ``mu`` close to
    ``range_m`` (free road); callers treat ``mu >= range_m`` as "no lead".
    """

    calibration_scores: NDArray[np.float64]
    """Normalised nonconformity scores |mu - d| / sigma on the calibration set, sorted ascending."""

    @property
    def range_m(self) -> float:
        """Headway reported when no lead is within range (free road), metres."""
        ...

    def estimate(
        self, left: NDArray[np.uint8], right: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """uint8 (B, H, W, 3) left and right batches -> (mu (B,), var (B,)) in metres and m^2."""
        ...
