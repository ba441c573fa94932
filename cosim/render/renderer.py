"""Headless stereo renderer: road, markings and vehicle boxes from poses, drawn with cv2 at sub-pixel precision.

Per frame: copy the precomputed background, cull the road pieces and vehicles near the ego, project them with
numpy for both cameras at once (the right camera is the left one shifted by f b / Z), clip at the near plane and
fill with cv2 using fixed-point vertices (``shift``) and anti-aliased vehicle edges, so that a car a few pixels
wide still moves and shrinks smoothly with distance. Vehicles are drawn far to near (painter's order).

Images are RGB, uint8, shape (H, W, 3).
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, cast

import cv2
import numpy as np
from numpy.typing import NDArray

from cosim.render.camera import CameraSpec, VehiclePose, focal_px
from cosim.render.road import RoadGeometry
from cosim.render.weather import WeatherEffect, WeatherSpec, make_effect

__all__ = ["StereoRenderer", "LEAD_STYLES", "LEAD_RGB", "UNSEEN_LEAD_RGB", "vehicle_rgb"]

LEAD_STYLES = ("training", "unseen")

_SHIFT = 4  # fixed-point bits of the vertex coordinates handed to cv2 (1/16 px)
_ONE = float(1 << _SHIFT)
# A quad's four "in front of the clip plane" flags read as the bytes of one uint32 (little-endian: vertex 0 lowest)
_ALL_IN = np.uint32(0x01010101)
_CLIP_03 = np.uint32(0x00010100)  # vertices 1, 2 in front: the 0-3 edge is behind
_CLIP_12 = np.uint32(0x01000001)  # vertices 0, 3 in front: the 1-2 edge is behind

LEAD_RGB = (58.0, 74.0, 110.0)
"""The lead's body colour in training conditions (slate blue; red tail lights stand out on it)."""
UNSEEN_LEAD_RGB = (228.0, 178.0, 30.0)
"""The lead's body colour with lead_style="unseen" (yellow): never seen in training."""

# Colours of the other vehicles, picked by a hash of the vehicle id (no slate blue: that is the lead's).
_TRAFFIC_RGB = np.array(
    [
        (226.0, 226.0, 224.0),  # white
        (172.0, 174.0, 178.0),  # silver
        (112.0, 114.0, 118.0),  # grey
        (34.0, 34.0, 38.0),  # black
        (160.0, 30.0, 32.0),  # red
        (26.0, 34.0, 66.0),  # dark blue
        (40.0, 88.0, 58.0),  # green
        (188.0, 174.0, 140.0),  # beige
        (90.0, 60.0, 40.0),  # brown
        (70.0, 120.0, 160.0),  # light blue
    ]
)

_WINDOW_RGB = (28.0, 33.0, 44.0)
_SUN = (0.35, -0.45, 0.82)  # unit-ish light direction (from the sun) for face shading, world frame
_AMBIENT, _DIFFUSE = 0.55, 0.45

# Unit templates in the vehicle frame (x forward in [-0.5, 0.5] * L, y left in [-0.5, 0.5] * W, z up in [0, 1] * H).
# Points 0-7: box corners; 8-11: rear window; 12-19: two light quads (left, right or bar + centre brake light).
_BOX = [
    (-0.5, -0.5, 0.0),
    (-0.5, 0.5, 0.0),
    (-0.5, 0.5, 1.0),
    (-0.5, -0.5, 1.0),
    (0.5, -0.5, 0.0),
    (0.5, 0.5, 0.0),
    (0.5, 0.5, 1.0),
    (0.5, -0.5, 1.0),
]


def _rear_rect(y0: float, y1: float, z0: float, z1: float) -> list[tuple[float, float, float]]:
    """A rectangle on the rear face (x = -L/2), vertices in the same winding as the rear face."""
    return [(-0.5, y0, z0), (-0.5, y1, z0), (-0.5, y1, z1), (-0.5, y0, z1)]


_TEMPLATE_STD = np.array(
    _BOX
    + _rear_rect(-0.40, 0.40, 0.62, 0.90)
    + _rear_rect(0.30, 0.46, 0.46, 0.58)
    + _rear_rect(-0.46, -0.30, 0.46, 0.58)
)
_TEMPLATE_UNSEEN = np.array(
    _BOX
    + _rear_rect(-0.46, 0.46, 0.70, 0.96)
    + _rear_rect(-0.48, 0.48, 0.34, 0.40)  # one full-width light bar
    + _rear_rect(-0.08, 0.08, 0.62, 0.66)  # high centre brake light
)
_FACES = {
    "rear": (0, 1, 2, 3),
    "front": (4, 7, 6, 5),
    "left": (1, 5, 6, 2),
    "right": (0, 3, 7, 4),
    "top": (3, 2, 6, 7),
}
_FACE_NAMES = ("rear", "front", "left", "right", "top")
_FACE_IDX = [np.array(_FACES[n]) for n in _FACE_NAMES]
_WINDOW_IDX = np.array([8, 9, 10, 11])
_LIGHT_IDX = (np.array([12, 13, 14, 15]), np.array([16, 17, 18, 19]))
_POLY_IDX = np.array([*(_FACES[n] for n in _FACE_NAMES), (8, 9, 10, 11), (12, 13, 14, 15), (16, 17, 18, 19)])


def vehicle_rgb(vid: str) -> tuple[float, float, float]:
    """The body colour of a non-lead vehicle: a stable hash of its id (crc32, not Python's salted hash)."""
    h = zlib.crc32(vid.encode("utf-8"))
    base = _TRAFFIC_RGB[h % len(_TRAFFIC_RGB)]
    jitter = 0.88 + 0.24 * ((h >> 8) & 0xFF) / 255.0
    r, g, b = np.clip(base * jitter, 0, 255)
    return (float(r), float(g), float(b))


_CHUNK = 16  # road pieces per culling chunk (consecutive pieces are neighbours along a lane)


class _Layer:
    """Bounding circles of road pieces and of chunks of _CHUNK consecutive pieces, for two-level culling."""

    def __init__(
        self,
        centres: NDArray[np.float64],
        radii: NDArray[np.float64],
        chunk_centres: NDArray[np.float64],
        chunk_radii: NDArray[np.float64],
    ) -> None:
        self.centres, self.radii = centres, radii
        self.chunk_centres, self.chunk_radii = chunk_centres, chunk_radii

    @classmethod
    def build(cls, centres: NDArray[np.float64], radii: NDArray[np.float64]) -> _Layer:
        n = len(centres)
        n_chunks = -(-n // _CHUNK)
        cc = np.zeros((n_chunks, 2))
        cr = np.zeros(n_chunks)
        for k in range(n_chunks):
            c, r = centres[k * _CHUNK : (k + 1) * _CHUNK], radii[k * _CHUNK : (k + 1) * _CHUNK]
            cc[k] = 0.5 * (c.min(axis=0) + c.max(axis=0))
            cr[k] = float(np.max(np.hypot(*(c - cc[k]).T) + r))
        return cls(centres, radii, cc, cr)


def _clip_near(poly: NDArray[np.float64], near: float) -> list[tuple[float, float, float]]:
    """Sutherland-Hodgman clip of a polygon (n, 3) in rig coordinates against the plane Z = near."""
    out: list[tuple[float, float, float]] = []
    pts = poly.tolist()
    n = len(pts)
    for i in range(n):
        x0, y0, z0 = pts[i]
        x1, y1, z1 = pts[(i + 1) % n]
        in0, in1 = z0 > near, z1 > near
        if in0:
            out.append((x0, y0, z0))
        if in0 != in1:
            t = (near - z0) / (z1 - z0)
            out.append((x0 + t * (x1 - x0), y0 + t * (y1 - y0), near))
    return out


@dataclass
class _Vehicles:
    """The vehicles some egos see, as `StereoRenderer._vehicles_many` prepares them for filling: ego e's are rows
    ``bounds[e]:bounds[e + 1]``, far to near."""

    bounds: list[int]
    colours: list[Any]
    """Per row, the colours of its 5 faces, window and lights (RGB floats in [0, 255])."""
    draw_fast: list[bool]
    """In front of the near plane and on screen: filled from the projected polygons."""
    in_front: list[bool]
    polys: tuple[NDArray[np.int32], NDArray[np.int32]]
    """Per camera, (n, 8, 4, 2) fixed-point polygons: faces 0-4, window, two lights."""
    sees: list[list[list[bool]]]
    """Per camera, per row, which of the 5 faces the camera sees."""
    spots: list[Any] | None
    """Per camera, per row, the two tail-light spots (u, v, half-width) px; None without lit tail lights."""
    X: NDArray[np.float64]
    Y: NDArray[np.float64]
    Z: NDArray[np.float64]
    """Rig coordinates of the template points (n, 20): for vehicles reaching behind the near plane."""


class StereoRenderer:
    """Renders a left/right RGB pair for an ego from vehicle poses on a static road.

    ``lead_style="training"`` draws the lead (``VehiclePose.is_lead``) with its one fixed appearance;
    ``"unseen"`` gives it a different colour and rear layout (a light bar, a larger window) for
    out-of-distribution tests. Other vehicles' colours follow from a hash of their id.

    >>> r = StereoRenderer(CameraSpec(), RoadGeometry.straight(), WeatherSpec("clear"))
    >>> ego = VehiclePose("ego", 0.0, -5.25, 0.0)
    >>> left, right = r.render(ego, [VehiclePose("lead", 30.0, -5.25, 0.0, is_lead=True)], seed=0, frame=0)
    >>> left.shape, left.dtype
    ((64, 128, 3), dtype('uint8'))
    """

    _edge_line_type = cv2.LINE_AA
    """Fill mode of vehicles and markings (anti-aliased); the benchmark's supersampling peer sets LINE_8."""

    def __init__(
        self,
        camera: CameraSpec | None = None,
        road: RoadGeometry | None = None,
        weather: WeatherSpec | None = None,
        lead_style: str = "training",
        effect: WeatherEffect | None = None,
    ) -> None:
        if lead_style not in LEAD_STYLES:
            raise ValueError(f"lead_style must be one of {LEAD_STYLES} (got {lead_style!r})")
        self.camera = camera or CameraSpec()
        self.road = road if road is not None else RoadGeometry.from_lanes([])
        self.weather = weather or WeatherSpec("clear")
        self.lead_style = lead_style
        if effect is not None and (effect.spec != self.weather or effect.camera != self.camera):
            raise ValueError("StereoRenderer: the effect given was built for another weather or camera")
        # An effect may be shared by renderers of several roads (its textures cost 30-80 ms to build).
        self.effect: WeatherEffect = effect if effect is not None else make_effect(self.weather, self.camera)
        cam = self.camera
        self._f = focal_px(cam)
        self._cx, self._cy = cam.cx_px, cam.cy_px
        self._half_b = 0.5 * cam.baseline_m
        self._near, self._far = cam.near_m, cam.far_m
        self._mh = cam.mount_height_m
        # Depth at which the flat ground leaves the image at the bottom edge (row H - 1/2), any column.
        rows_below = cam.height_px - 0.5 - cam.cy_px
        self._ground_min_z = self._f * self._mh / rows_below
        self._ground_clip_z = max(self._near, 0.9 * self._ground_min_z)
        # Lateral half-width of the frustum per metre of depth, with a margin for pieces straddling its edge.
        self._tan_half = math.tan(math.radians(cam.hfov_deg) / 2.0) * 1.05
        palette = self.effect.palette
        self._road_rgb = palette.road
        self._marking_rgb = palette.marking
        self._surf = self.road.surface_quads
        self._surf_layer = _Layer.build(*self.road.surface_bounds)
        self._mark_layer = _Layer.build(*self.road.marking_bounds)
        self._surf_c, self._surf_r = self.road.surface_bounds
        self._mark = self.road.marking_quads
        self._surf_ids: NDArray[np.int64] = np.asarray(self.road.surface_strips, dtype=np.int64)
        # Marking strip ids shifted past the surface ones, so the two never merge into one run.
        self._mark_id_offset = int(self._surf_ids.max()) + 1 if len(self._surf_ids) else 0
        self._mark_ids: NDArray[np.int64] = np.asarray(self.road.marking_strips, dtype=np.int64)
        self._mark_c, self._mark_r = self.road.marking_bounds
        self._junc = self.road.junctions
        self._junc_c, self._junc_r = self.road.junction_bounds
        lead_rgb = UNSEEN_LEAD_RGB if lead_style == "unseen" else LEAD_RGB
        self._lead_rgb = np.array(lead_rgb)
        self._rgb_cache: dict[str, tuple[float, float, float]] = {}

    # ----------------------------------------------------------------------------------------------- road
    def _in_frustum(
        self, cx: Any, cy: Any, radii: Any, ox: Any, oy: Any, hx: Any, hy: Any
    ) -> NDArray[np.bool_]:
        """Whether bounding circles (centre cx, cy, radius) may intersect the view frustum of the frames (origin
        ox, oy, heading hx, hy) between near and far: elementwise, broadcast (one frame, or one per row, or
        egos x circles)."""
        dx = cx - ox
        dy = cy - oy
        z = dx * hx + dy * hy
        x = dx * hy - dy * hx
        zr = z + radii
        keep: NDArray[np.bool_] = (
            (zr > self._near)
            & (z - radii < self._far)
            & (np.abs(x) - radii < zr * self._tan_half + self._half_b)
        )
        return keep

    def _cull(
        self, centres: NDArray[np.float64], radii: NDArray[np.float64], frame: tuple[float, ...]
    ) -> NDArray[np.intp]:
        """Indices of the bounding circles that may intersect the view frustum (between near and far)."""
        ox, oy, hx, hy = frame
        return np.flatnonzero(self._in_frustum(centres[:, 0], centres[:, 1], radii, ox, oy, hx, hy))

    def _cull_layer_many(
        self, layer: _Layer, frames: NDArray[np.float64]
    ) -> tuple[NDArray[np.intp] | None, NDArray[np.intp]]:
        """Visible pieces of a road layer for each of the frames (E, 4): (ego, piece) index pairs, ego by ego and
        pieces ascending (ego None for one frame: all its own). Chunks of consecutive pieces are culled first
        (egos x chunks at once), then the pieces in the chunks kept (all egos' at once)."""
        cc = layer.chunk_centres
        if len(frames) == 1:  # one ego: scalar frame, no ego bookkeeping (the cost of `render` alone)
            ox, oy, hx, hy = frames[0].tolist()
            chunks = np.flatnonzero(self._in_frustum(cc[:, 0], cc[:, 1], layer.chunk_radii, ox, oy, hx, hy))
            if len(chunks) == 0:
                return None, chunks
            idx = (chunks[:, None] * _CHUNK + np.arange(_CHUNK)).ravel()
            idx = idx[idx < len(layer.centres)]
            c = layer.centres[idx]
            return None, idx[self._in_frustum(c[:, 0], c[:, 1], layer.radii[idx], ox, oy, hx, hy)]
        f = frames.T[:, :, None]  # (4, E, 1): each frame against every chunk
        ce, ci = np.nonzero(self._in_frustum(cc[:, 0], cc[:, 1], layer.chunk_radii, f[0], f[1], f[2], f[3]))
        if len(ce) == 0:
            return ce, ci
        idx = (ci[:, None] * _CHUNK + np.arange(_CHUNK)).ravel()
        ego = np.repeat(ce, _CHUNK)
        ok = idx < len(layer.centres)
        idx, ego = idx[ok], ego[ok]
        fr = frames[ego].T
        c = layer.centres[idx]
        vis = self._in_frustum(c[:, 0], c[:, 1], layer.radii[idx], fr[0], fr[1], fr[2], fr[3])
        return ego[vis], idx[vis]

    def _project_ground(
        self,
        polys: NDArray[np.float64],
        frame: tuple[float, ...],
        strips: NDArray[np.int64] | None = None,
        layers: NDArray[np.int64] | None = None,
    ) -> list[tuple[int, Any, Any]]:
        """`_project_ground_many` for one frame."""
        return self._project_ground_many(polys, np.array([frame], dtype=np.float64), None, strips, layers)[0]

    def _project_ground_many(
        self,
        polys: NDArray[np.float64],
        frames: NDArray[np.float64],
        egos: NDArray[np.intp] | None,
        strips: NDArray[np.int64] | None = None,
        layers: NDArray[np.int64] | None = None,
    ) -> list[list[tuple[int, Any, Any]]]:
        """Ground polygons (n, k, 2), polygon i seen from frame ``egos[i]`` of ``frames`` (E, 4) (the rows of one
        ego contiguous, egos ascending; None: one frame, every row its own) -> per ego, fixed-point pixel contour groups ``(layer, left, right)``.

        Each group is an (m, k', 2) int32 array or a list of (k_i, 2) arrays: m contours for one cv2.fillPoly
        call. ``layers`` (n,) tags each polygon (surface 0, markings 1: projected together, filled apart).
        The ground is only visible beyond ``ground_min_z`` (it passes below the bottom image row nearer than
        that, whatever the column), so polygons wholly nearer are culled and the rest are clipped at a plane just
        inside that depth: the cut falls below the image and the result is exact. With ``strips`` (quads only),
        runs of consecutive quads of one strip are merged into one polygon: far fewer edges for cv2 to fill.
        Every ego's numbers are those of its own projection (the same elementwise operations); the egos share
        the numpy calls, which dominate the cost of one ego's few hundred polygons.
        """
        n_egos = len(frames)
        groups: list[list[tuple[int, Any, Any]]] = [[] for _ in range(n_egos)]
        # into the rig frame (depth z along the heading, x to the right): the products and sums of the rotation
        # written out (the same bits as the matrix product, fewer numpy calls)
        if egos is None:
            ox, oy, hx, hy = frames[0].tolist()
            d = polys - np.array([ox, oy])
        else:
            fr = frames[egos]
            d = polys - fr[:, None, :2]
            hx, hy = fr[:, 2:3], fr[:, 3:4]
        dx, dy = d[..., 0], d[..., 1]
        z = dx * hx + dy * hy
        x = dx * hy - dy * hx
        zc = self._ground_clip_z
        inside = z > zc
        k = polys.shape[1]
        if k == 4:
            # one code per quad from its four flags (bytes of a uint32): all in, none in, or a clip pattern
            code = np.ascontiguousarray(inside).view("<u4").ravel()
            full = code == _ALL_IN
            cand = np.flatnonzero((code != 0) & ~full)
        else:
            full = inside.all(axis=1)
            cand = np.flatnonzero(inside.any(axis=1) & ~full)
        partial_idx = cand[z[cand].max(axis=1) > self._ground_min_z] if len(cand) else cand
        if k == 4 and len(partial_idx):
            # Strip quads crossing the clip plane with one edge (0-3 or 1-2) behind it stay quads when clipped:
            # slide the two hidden vertices along their long edges to the plane, vectorised.
            pcode = code[partial_idx]
            keep = np.ones(len(partial_idx), dtype=bool)
            for back, front, pattern in (((0, 3), (1, 2), _CLIP_03), ((1, 2), (0, 3), _CLIP_12)):
                hit = pcode == pattern
                if hit.any():
                    m = partial_idx[hit]
                    for b, f_ in zip(back, front):
                        t = (zc * 1.0000001 - z[m, b]) / (z[m, f_] - z[m, b])
                        x[m, b] += t * (x[m, f_] - x[m, b])
                        z[m, b] = zc * 1.0000001
                    full[m] = True
                    keep &= ~hit
            partial_idx = partial_idx[keep]
        if layers is None:
            layers = np.zeros(len(polys), dtype=np.int64)
        pos = np.flatnonzero(full)
        nf = len(pos)
        if nf:
            inv = self._f / z[pos]
            u_left = self._cx + (x[pos] + self._half_b) * inv
            u_right = u_left - 2.0 * self._half_b * inv
            v = np.rint((self._cy + self._mh * inv) * _ONE)
            pl = np.empty((nf, k, 2), dtype=np.int32)
            pr = np.empty((nf, k, 2), dtype=np.int32)
            pl[..., 0] = np.rint(u_left * _ONE)
            pr[..., 0] = np.rint(u_right * _ONE)
            pl[..., 1] = pr[..., 1] = v
            lay = layers[pos]
            eg = egos[pos] if egos is not None else None
            if strips is None:
                for e in np.unique(eg).tolist() if eg is not None else [0]:
                    in_e = eg == e if eg is not None else np.ones(nf, dtype=bool)
                    for layer in np.unique(lay[in_e]).tolist():
                        sel = in_e & (lay == layer)
                        groups[e].append((layer, pl[sel], pr[sel]))
            else:
                sid = strips[pos]
                brk = (np.diff(pos) != 1) | (np.diff(sid) != 0)
                if eg is not None:
                    brk |= np.diff(eg) != 0  # one ego's runs end where the next ego's rows begin
                breaks = np.flatnonzero(brk) + 1
                starts = np.concatenate([[0], breaks])
                ends = np.concatenate([breaks, [nf]])
                one = ends - starts == 1
                # single quads (dashes) gathered per ego and layer, in the order their layers first appear
                s_idx = starts[one]
                s_lay = lay[s_idx]
                s_bounds = (
                    np.searchsorted(eg[s_idx], np.arange(n_egos + 1)).tolist()
                    if eg is not None
                    else [0, len(s_idx)]
                )
                for e in range(n_egos):
                    a, b = s_bounds[e], s_bounds[e + 1]
                    if a == b:
                        continue
                    e_idx, e_lay = s_idx[a:b], s_lay[a:b]
                    for layer in dict.fromkeys(e_lay.tolist()):
                        sel = e_idx[e_lay == layer]
                        groups[e].append((layer, pl[sel], pr[sel]))
                runs: list[dict[int, tuple[list[NDArray[np.int32]], list[NDArray[np.int32]]]]] = [
                    {} for _ in range(n_egos)
                ]
                r_a = starts[~one]
                r_e = eg[r_a].tolist() if eg is not None else [0] * len(r_a)
                for a, b, e, layer in zip(r_a.tolist(), ends[~one].tolist(), r_e, lay[r_a].tolist()):
                    # Quad vertices are right_i, right_i+1, left_i+1, left_i: walk up the right side,
                    # back down the left side.
                    rl, rr = runs[e].setdefault(layer, ([], []))
                    rl.append(np.concatenate([pl[a:b, 0], pl[b - 1, 1:3], pl[a:b, 3][::-1]]))
                    rr.append(np.concatenate([pr[a:b, 0], pr[b - 1, 1:3], pr[a:b, 3][::-1]]))
                for e in range(n_egos):
                    for layer, (rl, rr) in runs[e].items():
                        groups[e].append((layer, rl, rr))
        for i in partial_idx.tolist():
            clipped = _clip_near(np.stack([x[i], np.full(len(x[i]), self._mh), z[i]], axis=1), zc)
            if len(clipped) >= 3:
                cl, cr = self._to_pixels(clipped)
                groups[int(egos[i]) if egos is not None else 0].append((int(layers[i]), [cl], [cr]))
        return groups

    def _to_pixels(
        self, pts_rig: list[tuple[float, float, float]]
    ) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
        """A few rig points with Z > 0 -> fixed-point (n, 2) int32 polygons for the left and right camera."""
        f, cx, cy, hb = self._f, self._cx, self._cy, self._half_b
        left, right = [], []
        for x, y, z in pts_rig:
            inv = f / z
            v = round((cy + y * inv) * _ONE)
            left.append((round((cx + (x + hb) * inv) * _ONE), v))
            right.append((round((cx + (x - hb) * inv) * _ONE), v))
        return np.array(left, dtype=np.int32), np.array(right, dtype=np.int32)

    def _fill_groups(
        self,
        imgs: tuple[NDArray[np.uint8], NDArray[np.uint8]],
        groups: list[tuple[int, Any, Any]],
        layer: int,
        rgb: tuple[float, float, float],
        line_type: int,
    ) -> None:
        for lay, gl, gr in groups:
            if lay == layer:
                # An (n, k, 2) array or a list of (k_i, 2) arrays: n contours, filled even-odd in one call.
                cv2.fillPoly(imgs[0], cast("Sequence[NDArray[np.int32]]", gl), rgb, line_type, _SHIFT)
                cv2.fillPoly(imgs[1], cast("Sequence[NDArray[np.int32]]", gr), rgb, line_type, _SHIFT)

    def _road_many(
        self, frames: NDArray[np.float64]
    ) -> tuple[list[list[tuple[int, Any, Any]]], list[list[int]]]:
        """Per frame (E, 4): the projected surface and marking groups, and the junctions in view."""
        n_egos = len(frames)
        es, idx_s = self._cull_layer_many(self._surf_layer, frames)
        em, idx_m = self._cull_layer_many(self._mark_layer, frames)
        groups: list[list[tuple[int, Any, Any]]] = [[] for _ in range(n_egos)]
        if len(idx_s) or len(idx_m):
            polys = np.concatenate([self._surf[idx_s], self._mark[idx_m]])
            strips = np.concatenate([self._surf_ids[idx_s], self._mark_ids[idx_m] + self._mark_id_offset])
            layers = np.repeat(np.array([0, 1]), [len(idx_s), len(idx_m)])
            ego = None
            if es is not None and em is not None:
                # each ego's rows: its surface pieces, then its marking pieces (a stable sort by ego)
                ego = np.concatenate([es, em])
                order = np.argsort(ego, kind="stable")
                polys, strips, layers, ego = polys[order], strips[order], layers[order], ego[order]
            groups = self._project_ground_many(polys, frames, ego, strips, layers)
        junctions: list[list[int]] = [[] for _ in range(n_egos)]
        if self._junc:
            if n_egos == 1:
                junctions[0] = self._cull(self._junc_c, self._junc_r, tuple(frames[0].tolist())).tolist()
            else:
                f = frames.T[:, :, None]
                jc = self._junc_c
                vis = np.nonzero(self._in_frustum(jc[:, 0], jc[:, 1], self._junc_r, f[0], f[1], f[2], f[3]))
                for e, j in zip(vis[0].tolist(), vis[1].tolist()):
                    junctions[e].append(j)
        return groups, junctions

    def _draw_road(
        self,
        imgs: tuple[NDArray[np.uint8], NDArray[np.uint8]],
        frame: tuple[float, ...],
        groups: list[tuple[int, Any, Any]],
        junctions: list[int],
    ) -> None:
        """Fill one ego's road (`_road_many`'s groups and junctions for its frame): surface, junctions, markings."""
        self._fill_groups(imgs, groups, 0, self._road_rgb, cv2.LINE_8)
        # Junction shapes may overlap lane ends: each gets its own fill (fillPoly is even-odd across contours).
        for j in junctions:
            self._fill_groups(
                imgs, self._project_ground(self._junc[j][None], frame), 0, self._road_rgb, cv2.LINE_8
            )
        # Anti-aliased: distant markings are thinner than a pixel and would flicker otherwise.
        self._fill_groups(imgs, groups, 1, self._marking_rgb, self._edge_line_type)

    # ------------------------------------------------------------------------------------------- vehicles
    def _colour(self, pose: VehiclePose) -> NDArray[np.float64]:
        if pose.is_lead and (pose.rgb is None or self.lead_style == "unseen"):
            return self._lead_rgb
        if pose.rgb is not None:
            return np.array(pose.rgb, dtype=np.float64)
        rgb = self._rgb_cache.get(pose.vid)
        if rgb is None:
            rgb = vehicle_rgb(pose.vid)
            self._rgb_cache[pose.vid] = rgb
        return np.array(rgb)

    def _vehicles_many(
        self,
        egos: Sequence[VehiclePose],
        others: Sequence[Sequence[VehiclePose]],
        frames: Sequence[tuple[float, ...]],
    ) -> _Vehicles | None:
        """What `_fill_vehicles` draws for each ego: the vehicles in its view, far to near, projected for both
        cameras, with their visible faces, colours and tail-light spots. All egos' vehicles in shared numpy calls
        (the same elementwise operations as one ego's alone); None when no ego sees any."""
        poses: list[VehiclePose] = []
        owner: list[int] = []
        for e, (ego, near) in enumerate(zip(egos, others)):
            for p in near:
                if p.vid != ego.vid:
                    poses.append(p)
                    owner.append(e)
        if not poses:
            return None
        a = np.array([(p.x, p.y, p.yaw_rad, p.length_m, p.width_m, p.height_m) for p in poses])
        many = len(frames) > 1
        ox: Any
        oy: Any
        hx: Any
        hy: Any
        if many:  # each row seen from its own ego's frame
            fr = np.array(frames, dtype=np.float64)[owner]
            ox, oy, hx, hy = fr[:, 0], fr[:, 1], fr[:, 2], fr[:, 3]
        else:
            ox, oy, hx, hy = frames[0]
        dx = a[:, 0] - ox
        dy = a[:, 1] - oy
        zc = dx * hx + dy * hy
        xc = dx * hy - dy * hx
        rad = 0.5 * np.hypot(a[:, 3], a[:, 4])
        zr = zc + rad
        keep = (
            (zr > self._near)
            & (zc - rad < self._far)
            & (np.abs(xc) - rad < zr * self._tan_half + self._half_b)
        )
        sel = np.flatnonzero(keep)
        if len(sel) == 0:
            return None
        # Painter's order: farthest first (each ego's vehicles together, egos ascending: a stable sort).
        dist = -np.hypot(zc[sel], xc[sel])
        if many:
            own = np.asarray(owner)[sel]
            order = np.lexsort((dist, own))
            sel = sel[order]
            ox, oy, hx, hy = ox[sel], oy[sel], hx[sel], hy[sel]
            ox2, oy2, hx2, hy2 = ox[:, None], oy[:, None], hx[:, None], hy[:, None]
            bounds = np.searchsorted(own[order], np.arange(len(frames) + 1)).tolist()
        else:
            sel = sel[np.argsort(dist, kind="stable")]
            ox2, oy2, hx2, hy2 = ox, oy, hx, hy
            bounds = [0, len(sel)]
        a = a[sel]
        vis_poses = [poses[i] for i in sel]
        n = len(sel)
        c, s = np.cos(a[:, 2]), np.sin(a[:, 2])
        unseen = np.array([p.is_lead and self.lead_style == "unseen" for p in vis_poses])
        tmpl = np.where(unseen[:, None, None], _TEMPLATE_UNSEEN[None], _TEMPLATE_STD[None])
        lx = tmpl[..., 0] * a[:, 3:4]
        ly = tmpl[..., 1] * a[:, 4:5]
        lz = tmpl[..., 2] * a[:, 5:6]
        wx = a[:, 0:1] + lx * c[:, None] - ly * s[:, None] - ox2
        wy = a[:, 1:2] + lx * s[:, None] + ly * c[:, None] - oy2
        Z = wx * hx2 + wy * hy2
        X = wx * hy2 - wy * hx2
        Y = self._mh - lz
        in_front = (Z > self._near).all(axis=1)
        inv = self._f / np.maximum(Z, self._near)
        ul = self._cx + (X + self._half_b) * inv
        ur = ul - 2.0 * self._half_b * inv
        v = np.rint((self._cy + Y * inv) * _ONE)
        pix = (
            np.stack([np.rint(ul * _ONE), v], axis=-1).astype(np.int32),
            np.stack([np.rint(ur * _ONE), v], axis=-1).astype(np.int32),
        )
        # Which faces each camera sees: the camera lies outside the face's plane (camera in the vehicle frame).
        lxs, lys = [], []
        for side_sign in (1.0, -1.0):
            cxw = ox - side_sign * self._half_b * hy - a[:, 0]
            cyw = oy + side_sign * self._half_b * hx - a[:, 1]
            lxs.append(cxw * c + cyw * s)
            lys.append(-cxw * s + cyw * c)
        half_l, half_w = 0.5 * a[:, 3], 0.5 * a[:, 4]
        sees = [
            np.stack(
                [lxs[k] < -half_l, lxs[k] > half_l, lys[k] > half_w, lys[k] < -half_w, self._mh > a[:, 5]],
                axis=1,
            ).tolist()
            for k in (0, 1)
        ]
        # Lambert shading by face orientation in the world (rear, front, left, right, top).
        sx, sy, sz = _SUN
        ndot = np.stack(
            [-(c * sx + s * sy), c * sx + s * sy, -s * sx + c * sy, s * sx - c * sy, np.full(n, sz)], axis=1
        )
        shade = _AMBIENT + _DIFFUSE * np.maximum(ndot, 0.0)
        body = np.array([self._colour(p) for p in vis_poses])
        light_base = np.array(
            [self.effect.lead_light_rgb if p.is_lead else self.effect.tail_light_rgb for p in vis_poses]
        )
        rgb = np.concatenate(
            [
                body[:, None, :] * shade[:, :, None],
                np.broadcast_to(_WINDOW_RGB, (n, 1, 3)),
                light_base[:, None, :],
            ],
            axis=1,
        )
        rgb = self.effect.vehicle_colours(rgb, zc[sel], xc[sel])
        if self.effect.lit_tail_lights:
            rgb[:, 6] = light_base
        # Off-screen in both cameras (all vertices beyond one image edge): nothing to draw.
        w16, h16 = (self.camera.width_px + 1) * _ONE, (self.camera.height_px + 1) * _ONE
        u_all = np.concatenate([pix[0][..., 0], pix[1][..., 0]], axis=1)
        v_all = pix[0][..., 1]
        off = (u_all.max(axis=1) < -_ONE) | (u_all.min(axis=1) > w16) | (v_all.max(axis=1) < -_ONE)
        off |= v_all.min(axis=1) > h16
        # All polygons of all vehicles gathered once per camera: (n, 8, 4, 2), faces 0-4, window, two lights.
        polys = (np.ascontiguousarray(pix[0][:, _POLY_IDX]), np.ascontiguousarray(pix[1][:, _POLY_IDX]))
        spots: list[Any] | None = None
        if self.effect.lit_tail_lights:
            # Tail-light spots (u, v, half-width) in pixels for the night glow.
            spots = []
            for side in (0, 1):
                q = polys[side][:, 6:8].astype(np.float64) / _ONE
                centre = q.mean(axis=2)
                half = 0.5 * (q[..., 0].max(axis=2) - q[..., 0].min(axis=2))
                spots.append(np.concatenate([centre, half[..., None]], axis=2).tolist())
        return _Vehicles(
            bounds=bounds,
            colours=np.clip(rgb, 0, 255).tolist(),
            draw_fast=(in_front & ~off).tolist(),
            in_front=in_front.tolist(),
            polys=polys,
            sees=sees,
            spots=spots,
            X=X,
            Y=Y,
            Z=Z,
        )

    def _fill_vehicles(
        self, imgs: tuple[NDArray[np.uint8], NDArray[np.uint8]], vehicles: _Vehicles | None, ego: int
    ) -> tuple[list[tuple[float, float, float]], list[tuple[float, float, float]]]:
        """Fill ego ``ego``'s vehicles of `_vehicles_many` into its images; returns its tail-light spots."""
        lights: tuple[list[tuple[float, float, float]], list[tuple[float, float, float]]] = ([], [])
        if vehicles is None:
            return lights
        aa = self._edge_line_type
        colours, polys, sees, spots = vehicles.colours, vehicles.polys, vehicles.sees, vehicles.spots
        for k in range(vehicles.bounds[ego], vehicles.bounds[ego + 1]):
            col = colours[k]
            if vehicles.draw_fast[k]:
                for side in (0, 1):
                    img, p, see = imgs[side], polys[side][k], sees[side][k]
                    for fi in range(5):
                        if see[fi]:
                            cv2.fillConvexPoly(img, p[fi], col[fi], aa, _SHIFT)
                    if see[0]:
                        cv2.fillConvexPoly(img, p[5], col[5], aa, _SHIFT)
                        cv2.fillConvexPoly(img, p[6], col[6], aa, _SHIFT)
                        cv2.fillConvexPoly(img, p[7], col[6], aa, _SHIFT)
                        if spots is not None:
                            lights[side].extend(tuple(spot) for spot in spots[side][k])
            elif not vehicles.in_front[k]:
                self._draw_clipped(
                    imgs, vehicles.X[k], vehicles.Y[k], vehicles.Z[k], [sees[0][k], sees[1][k]], col
                )
        return lights

    def _draw_clipped(
        self,
        imgs: tuple[NDArray[np.uint8], NDArray[np.uint8]],
        X: NDArray[np.float64],
        Y: NDArray[np.float64],
        Z: NDArray[np.float64],
        sees: list[list[bool]],
        col: list[list[float]],
    ) -> None:
        """A vehicle reaching behind the near plane: clip each polygon in 3D before projecting it."""
        pts = np.stack([X, Y, Z], axis=1)
        polys = [(fi, fi, _FACE_IDX[fi]) for fi in range(5)]
        polys += [(0, 5, _WINDOW_IDX), (0, 6, _LIGHT_IDX[0]), (0, 6, _LIGHT_IDX[1])]
        for face, ci, idx in polys:
            if not (sees[0][face] or sees[1][face]):
                continue
            clipped = _clip_near(pts[idx], self._near)
            if len(clipped) < 3:
                continue
            pl, pr = self._to_pixels(clipped)
            if sees[0][face]:
                cv2.fillConvexPoly(imgs[0], pl, col[ci], self._edge_line_type, _SHIFT)
            if sees[1][face]:
                cv2.fillConvexPoly(imgs[1], pr, col[ci], self._edge_line_type, _SHIFT)

    # ---------------------------------------------------------------------------------------------- frame
    def render(
        self, ego: VehiclePose, others: Sequence[VehiclePose], seed: int = 0, frame: int = 0
    ) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        """The left and right RGB images (H, W, 3) uint8 of the ego's cameras; deterministic given (seed, frame)."""
        return self.render_many([ego], [others], [seed], frame)[0]

    def render_many(
        self,
        egos: Sequence[VehiclePose],
        others: Sequence[Sequence[VehiclePose]],
        seeds: Sequence[int],
        frame: int = 0,
    ) -> list[tuple[NDArray[np.uint8], NDArray[np.uint8]]]:
        """`render` of several egos at one frame: ``others[i]`` around ``egos[i]``, with random stream
        ``seeds[i]``. Each pair is pixel for pixel the one `render` gives; the culling and projection of the road
        and the vehicles run for all egos in shared numpy calls (the cost of a few egos' worth of calls, not one
        set per ego)."""
        if len(others) != len(egos) or len(seeds) != len(egos):
            raise ValueError(
                f"render_many: {len(egos)} egos, {len(others)} vehicle lists, {len(seeds)} seeds"
            )
        for seed in seeds:
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
                raise ValueError(f"seed must be a non-negative integer (got {seed!r})")
        if isinstance(frame, bool) or not isinstance(frame, (int, np.integer)) or frame < 0:
            raise ValueError(f"frame must be a non-negative integer (got {frame!r})")
        if not egos:
            return []
        fm = self.camera.mount_forward_m
        views = []
        for ego in egos:
            hx, hy = math.cos(ego.yaw_rad), math.sin(ego.yaw_rad)
            reach = 0.5 * ego.length_m + fm
            views.append((ego.x + reach * hx, ego.y + reach * hy, hx, hy))
        road, junctions = self._road_many(np.array(views, dtype=np.float64))
        vehicles = self._vehicles_many(egos, others, views)
        bg = self.effect.background
        out = []
        for i in range(len(egos)):
            imgs = (bg[0].copy(), bg[1].copy())
            self._draw_road(imgs, views[i], road[i], junctions[i])
            self.effect.after_road(imgs[0], 0)
            self.effect.after_road(imgs[1], 1)
            lights = self._fill_vehicles(imgs, vehicles, i)
            left = self.effect.post(imgs[0], int(seeds[i]), int(frame), 0, lights[0])
            right = self.effect.post(imgs[1], int(seeds[i]), int(frame), 1, lights[1])
            out.append((left, right))
        return out

    def render_batch(
        self,
        egos: Sequence[VehiclePose],
        others: Sequence[Sequence[VehiclePose]],
        seed: int = 0,
        frame: int = 0,
    ) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        """Render several egos: ``others[i]`` are the vehicles around ``egos[i]``; returns (B, H, W, 3) arrays.

        Ego i uses the random stream (seed + i, frame), so each ego's weather noise is its own.
        """
        if len(egos) != len(others):
            raise ValueError(f"render_batch: {len(egos)} egos but {len(others)} vehicle lists")
        h, w = self.camera.height_px, self.camera.width_px
        left = np.empty((len(egos), h, w, 3), dtype=np.uint8)
        right = np.empty_like(left)
        pairs = self.render_many(egos, others, [seed + i for i in range(len(egos))], frame)
        for i, (li, ri) in enumerate(pairs):
            left[i], right[i] = li, ri
        return left, right
