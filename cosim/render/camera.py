"""Pinhole stereo-rig geometry (numpy only): intrinsics, world -> camera transforms, projection, disparity.

Conventions
-----------
- World: SUMO network x (east), y (north), z up, metres; yaw counter-clockwise from +x (radians).
- Vehicle-local frame: x forward from the vehicle centre, y to the left, z up from the ground.
- Camera frame (OpenCV): X right, Y down, Z forward along the ego's heading. The cameras have zero pitch and roll,
  so the horizon is the fixed row ``cy`` and the static background can be precomputed.
- The rig origin sits on the ego's centreline at the front bumper (plus ``mount_forward_m``), at
  ``mount_height_m`` above the ground. The left camera is ``baseline_m / 2`` to the left of the rig origin, the
  right camera ``baseline_m / 2`` to the right. Points in rig coordinates therefore reach camera coordinates by a
  pure shift of X: ``X_left = X_rig + b/2`` and ``X_right = X_rig - b/2``, so ``u_left - u_right = f b / Z``.
- Pixel coordinates follow OpenCV's drawing convention: integer (u, v) is the centre of pixel column u / row v.
  The principal point is the image centre, ``((W - 1) / 2, (H - 1) / 2)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "CameraSpec",
    "VehiclePose",
    "intrinsics",
    "focal_px",
    "rig_origin",
    "camera_centres",
    "world_to_rig",
    "rig_to_camera",
    "world_to_camera",
    "project",
    "disparity_px",
    "depth_from_disparity_m",
]


@dataclass(frozen=True)
class CameraSpec:
    """A forward-looking stereo pair at the ego's front bumper.

    The defaults (64x128 px, 45 deg horizontal field of view, 1.2 m baseline, 1.3 m mounting height) give
    f = 154.5 px: a 1.8 m wide car spans 4.6 px and sits 3.3 px below the horizon at 60 m, with a stereo
    disparity of 3.1 px, and fills the lower image at 2 m. A small CNN uses the monocular cues (size, row of the
    ground contact) more than disparity, so the wide baseline (about the width of the car, the paper's left and
    right cameras) is a cheap extra cue rather than the main one.
    """

    width_px: int = 128
    """Image width in pixels."""
    height_px: int = 64
    """Image height in pixels."""
    hfov_deg: float = 45.0
    """Horizontal field of view in degrees (square pixels, so the vertical one follows from the aspect ratio)."""
    baseline_m: float = 1.2
    """Distance between the left and right optical centres in metres."""
    mount_height_m: float = 1.3
    """Height of the optical centres above the ground in metres."""
    mount_forward_m: float = 0.0
    """Offset of the rig ahead of the ego's front bumper in metres (negative: behind it, e.g. a windscreen)."""
    near_m: float = 0.3
    """Near clipping plane in metres: geometry closer than this along the optical axis is cut away."""
    far_m: float = 160.0
    """Drawing range in metres: road and vehicles farther than this are not drawn."""

    def __post_init__(self) -> None:
        for name in ("width_px", "height_px"):
            value = getattr(self, name)
            if not isinstance(value, int) or isinstance(value, bool) or value < 8 or value > 4096:
                raise ValueError(f"CameraSpec.{name} must be an integer in [8, 4096] (got {value!r})")
        if not 1.0 <= self.hfov_deg <= 150.0:
            raise ValueError(f"CameraSpec.hfov_deg must be in [1, 150] degrees (got {self.hfov_deg!r})")
        if not 0.0 <= self.baseline_m <= 5.0:
            raise ValueError(f"CameraSpec.baseline_m must be in [0, 5] m (got {self.baseline_m!r})")
        if not 0.05 <= self.mount_height_m <= 5.0:
            raise ValueError(
                f"CameraSpec.mount_height_m must be in [0.05, 5] m (got {self.mount_height_m!r})"
            )
        if not -5.0 <= self.mount_forward_m <= 5.0:
            raise ValueError(
                f"CameraSpec.mount_forward_m must be in [-5, 5] m (got {self.mount_forward_m!r})"
            )
        if not 0.01 <= self.near_m <= 10.0:
            raise ValueError(f"CameraSpec.near_m must be in [0.01, 10] m (got {self.near_m!r})")
        if not self.near_m < self.far_m <= 2000.0:
            raise ValueError(f"CameraSpec.far_m must be in (near_m, 2000] m (got {self.far_m!r})")

    @property
    def fx_px(self) -> float:
        """Focal length in pixels (the same vertically: square pixels)."""
        return focal_px(self)

    @property
    def cx_px(self) -> float:
        """Principal point column (image centre)."""
        return (self.width_px - 1) / 2.0

    @property
    def cy_px(self) -> float:
        """Principal point row (image centre), which is also the horizon row (zero pitch)."""
        return (self.height_px - 1) / 2.0


@dataclass(frozen=True)
class VehiclePose:
    """A vehicle as the renderer sees it: an oriented box standing on the ground.

    ``x``, ``y`` are the centre of the vehicle's footprint in world metres (SUMO's front bumper minus half the
    length along the heading), ``yaw_rad`` its heading (0 = +x, counter-clockwise).
    """

    vid: str
    x: float
    y: float
    yaw_rad: float
    length_m: float = 4.8
    width_m: float = 1.8
    height_m: float = 1.5
    is_lead: bool = False
    rgb: tuple[float, float, float] | None = None
    """Body colour (RGB 0..255); None = the renderer's default (the training lead colour for the lead, a hash of
    ``vid`` for traffic). Scene generators set it to vary the lead's livery; the "unseen" lead style ignores it."""

    def __post_init__(self) -> None:
        if self.rgb is not None and (
            len(self.rgb) != 3 or not all(0.0 <= float(c) <= 255.0 for c in self.rgb)
        ):
            raise ValueError(
                f"VehiclePose.rgb must be 3 values in [0, 255] (got {self.rgb!r}, vid={self.vid!r})"
            )
        for name in ("x", "y", "yaw_rad"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(
                    f"VehiclePose.{name} must be finite (got {getattr(self, name)!r}, vid={self.vid!r})"
                )
        for name in ("length_m", "width_m", "height_m"):
            value = getattr(self, name)
            if not 0.1 <= value <= 50.0:
                raise ValueError(
                    f"VehiclePose.{name} must be in [0.1, 50] m (got {value!r}, vid={self.vid!r})"
                )

    @property
    def heading(self) -> tuple[float, float]:
        """Unit heading vector (cos yaw, sin yaw)."""
        return (math.cos(self.yaw_rad), math.sin(self.yaw_rad))

    @property
    def front_bumper(self) -> tuple[float, float]:
        """Centre of the front bumper in world metres (SUMO's vehicle position)."""
        hx, hy = self.heading
        return (self.x + 0.5 * self.length_m * hx, self.y + 0.5 * self.length_m * hy)

    @property
    def rear_bumper(self) -> tuple[float, float]:
        """Centre of the rear bumper in world metres."""
        hx, hy = self.heading
        return (self.x - 0.5 * self.length_m * hx, self.y - 0.5 * self.length_m * hy)


def focal_px(camera: CameraSpec) -> float:
    """Focal length in pixels from the horizontal field of view: f = (W / 2) / tan(hfov / 2)."""
    return 0.5 * camera.width_px / math.tan(math.radians(camera.hfov_deg) / 2.0)


def intrinsics(camera: CameraSpec) -> NDArray[np.float64]:
    """The 3x3 pinhole matrix K (both cameras share it)."""
    f = focal_px(camera)
    return np.array([[f, 0.0, camera.cx_px], [0.0, f, camera.cy_px], [0.0, 0.0, 1.0]])


def rig_origin(camera: CameraSpec, ego: VehiclePose) -> tuple[float, float, float]:
    """World position (x, y, z) of the rig origin: the ego's front bumper (+ mount_forward_m), at mount height."""
    hx, hy = ego.heading
    reach = 0.5 * ego.length_m + camera.mount_forward_m
    return (ego.x + reach * hx, ego.y + reach * hy, camera.mount_height_m)


def camera_centres(camera: CameraSpec, ego: VehiclePose) -> NDArray[np.float64]:
    """World positions of the left and right optical centres, shape (2, 3): row 0 left, row 1 right."""
    ox, oy, oz = rig_origin(camera, ego)
    hx, hy = ego.heading
    lx, ly = -hy, hx  # unit vector to the ego's left
    half = 0.5 * camera.baseline_m
    return np.array([[ox + half * lx, oy + half * ly, oz], [ox - half * lx, oy - half * ly, oz]])


def world_to_rig(points: ArrayLike, camera: CameraSpec, ego: VehiclePose) -> NDArray[np.float64]:
    """World points (..., 3) (or (..., 2) on the ground, z = 0) to rig coordinates (..., 3): X right, Y down, Z ahead."""
    p = np.asarray(points, dtype=np.float64)
    if p.shape[-1] not in (2, 3):
        raise ValueError(f"points must have a last axis of 2 or 3 (got shape {p.shape})")
    ox, oy, oz = rig_origin(camera, ego)
    hx, hy = ego.heading
    dx = p[..., 0] - ox
    dy = p[..., 1] - oy
    z = p[..., 2] if p.shape[-1] == 3 else np.zeros_like(dx)
    return np.stack([dx * hy - dy * hx, oz - z, dx * hx + dy * hy], axis=-1)


def rig_to_camera(points_rig: ArrayLike, camera: CameraSpec, side: str) -> NDArray[np.float64]:
    """Rig coordinates to the ``side`` ('left' | 'right') camera's coordinates: a shift of X by -+ baseline / 2."""
    p = np.array(points_rig, dtype=np.float64)
    if side == "left":
        p[..., 0] += 0.5 * camera.baseline_m
    elif side == "right":
        p[..., 0] -= 0.5 * camera.baseline_m
    else:
        raise ValueError(f"side must be 'left' or 'right' (got {side!r})")
    return p


def world_to_camera(
    points: ArrayLike, camera: CameraSpec, ego: VehiclePose, side: str
) -> NDArray[np.float64]:
    """World points (..., 3) or (..., 2) to the given camera's coordinates (..., 3)."""
    return rig_to_camera(world_to_rig(points, camera, ego), camera, side)


def project(points_cam: ArrayLike, camera: CameraSpec) -> NDArray[np.float64]:
    """Camera points (..., 3) to pixel coordinates (..., 2) (u = column, v = row); Z must be positive."""
    p = np.asarray(points_cam, dtype=np.float64)
    z = p[..., 2]
    if np.any(z <= 0.0):
        raise ValueError("project: every point must lie in front of the camera (Z > 0)")
    f = focal_px(camera)
    return np.stack([camera.cx_px + f * p[..., 0] / z, camera.cy_px + f * p[..., 1] / z], axis=-1)


def disparity_px(depth_m: ArrayLike, camera: CameraSpec) -> NDArray[np.float64]:
    """Stereo disparity u_left - u_right = f b / Z in pixels for depth Z (metres along the optical axis)."""
    z = np.asarray(depth_m, dtype=np.float64)
    if np.any(z <= 0.0):
        raise ValueError("disparity_px: depth must be positive")
    return focal_px(camera) * camera.baseline_m / z


def depth_from_disparity_m(disparity: ArrayLike, camera: CameraSpec) -> NDArray[np.float64]:
    """Depth Z = f b / d in metres from a disparity in pixels (the inverse of :func:`disparity_px`)."""
    d = np.asarray(disparity, dtype=np.float64)
    if np.any(d <= 0.0):
        raise ValueError("depth_from_disparity_m: disparity must be positive")
    return focal_px(camera) * camera.baseline_m / d
