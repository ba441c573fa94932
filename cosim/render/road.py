"""Static road geometry for the renderer: lane surface quads, junction polygons and lane-marking quads.

Built once per network (from a SUMO .net.xml through sumolib, or from plain lane centre lines for tests) and
stored as flat float arrays in world coordinates, so that each frame only culls and projects the pieces near the
ego. Long lanes are cut into pieces of at most ``piece_m`` so culling is cheap and curves stay smooth.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["RoadGeometry", "MarkingStyle"]


@dataclass(frozen=True)
class MarkingStyle:
    """Lane-marking dimensions in metres."""

    width_m: float = 0.15
    """Painted line width."""
    dash_m: float = 3.0
    """Length of one dash between lanes of the same edge."""
    gap_m: float = 6.0
    """Gap between dashes."""
    piece_m: float = 5.0
    """Longest straight piece of a lane surface or solid line (curves are resampled at this spacing)."""

    def __post_init__(self) -> None:
        for name in ("width_m", "dash_m", "gap_m", "piece_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"MarkingStyle.{name} must be a positive number of metres (got {value!r})")


def _resample(line: NDArray[np.float64], step_m: float) -> NDArray[np.float64]:
    """Insert points so that no segment of the polyline is longer than step_m; drops repeated points."""
    seg = np.diff(line, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    keep = np.concatenate([[True], seg_len > 1e-6])
    line = line[keep]
    if len(line) < 2:
        return line
    seg = np.diff(line, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    out = [line[:1]]
    for i, length in enumerate(seg_len):
        n = max(1, math.ceil(length / step_m))
        t = np.arange(1, n + 1, dtype=np.float64)[:, None] / n
        out.append(line[i] + t * seg[i])
    return np.concatenate(out, axis=0)


def _offset(line: NDArray[np.float64], dist_m: float) -> NDArray[np.float64]:
    """The polyline shifted by dist_m to its left (negative: right), with mitred joints."""
    seg = np.diff(line, axis=0)
    seg /= np.hypot(seg[:, 0], seg[:, 1])[:, None]
    normals = np.stack([-seg[:, 1], seg[:, 0]], axis=1)  # left normals per segment
    vert = np.empty_like(line)
    vert[0] = normals[0]
    vert[-1] = normals[-1]
    if len(line) > 2:
        mid = normals[:-1] + normals[1:]
        mid /= np.maximum(np.hypot(mid[:, 0], mid[:, 1]), 1e-9)[:, None]
        # Mitre length 1/cos(half angle) keeps the lane width constant on curves; capped for sharp corners.
        cos_half = np.clip(np.sum(mid * normals[1:], axis=1), 0.5, 1.0)
        vert[1:-1] = mid / cos_half[:, None]
    return line + dist_m * vert


def _strip_quads(left: NDArray[np.float64], right: NDArray[np.float64]) -> NDArray[np.float64]:
    """Quads (n-1, 4, 2) between two polylines with n points each, vertices in order right0, right1, left1, left0."""
    return np.stack([right[:-1], right[1:], left[1:], left[:-1]], axis=1)


def _dashes(line: NDArray[np.float64], style: MarkingStyle) -> list[NDArray[np.float64]]:
    """Dashes along a polyline, each a strip of quads (k, 4, 2); phase fixed by arc length so they stay put."""
    seg = np.diff(line, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    arc = np.concatenate([[0.0], np.cumsum(seg_len)])
    total = float(arc[-1])
    period = style.dash_m + style.gap_m
    starts = np.arange(0.5 * style.gap_m, total - 1e-6, period)
    ends = np.minimum(starts + style.dash_m, total)
    half = 0.5 * style.width_m
    # Most dashes lie on one straight piece of the line (no shape point inside): those are one quad each,
    # built for all of them at once with the same float operations as `_offset` on their two end points
    # (bit for bit: a network's geometry is built at the first episode of every study worker).
    inner = np.searchsorted(arc, ends, side="left") - np.searchsorted(arc, starts, side="right")
    x0, y0 = np.interp(starts, arc, line[:, 0]), np.interp(starts, arc, line[:, 1])
    x1, y1 = np.interp(ends, arc, line[:, 0]), np.interp(ends, arc, line[:, 1])
    ux, uy = x1 - x0, y1 - y0
    norm = np.hypot(ux, uy)
    with np.errstate(invalid="ignore", divide="ignore"):  # zero-length dashes are skipped below
        ux, uy = ux / norm, uy / norm
    # left normal (-uy, ux); vertices right0, right1, left1, left0
    quads_2pt = np.stack(
        [
            np.stack([x0 + -half * -uy, y0 + -half * ux], axis=1),
            np.stack([x1 + -half * -uy, y1 + -half * ux], axis=1),
            np.stack([x1 + half * -uy, y1 + half * ux], axis=1),
            np.stack([x0 + half * -uy, y0 + half * ux], axis=1),
        ],
        axis=1,
    )[:, None]
    quads: list[NDArray[np.float64]] = []
    for k, (s0, s1) in enumerate(zip(starts.tolist(), ends.tolist())):
        if s1 - s0 < 1e-3:
            continue
        if inner[k] == 0:
            quads.append(quads_2pt[k])
            continue
        # A dash may bend around a vertex: sample its ends and any vertices inside it, then build a thin strip.
        s = np.concatenate([[s0], arc[(arc > s0) & (arc < s1)], [s1]])
        pts = np.stack([np.interp(s, arc, line[:, 0]), np.interp(s, arc, line[:, 1])], axis=1)
        # A dash across a shape point that is (nearly) straight stays one quad: one polygon to fill.
        chord = pts[-1] - pts[0]
        normal = np.array([-chord[1], chord[0]]) / max(float(np.hypot(*chord)), 1e-9)
        if np.max(np.abs((pts[1:-1] - pts[0]) @ normal)) < 0.02:
            pts = pts[[0, -1]]
        quads.append(_strip_quads(_offset(pts, half), _offset(pts, -half)))
    return quads


def _concat_strips(strips: list[NDArray[np.float64]]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Concatenate strips of quads, returning the quads and the strip id of each quad."""
    strips = [q for q in strips if len(q)]
    if not strips:
        return np.zeros((0, 4, 2)), np.zeros(0, dtype=np.int64)
    ids = np.concatenate([np.full(len(q), i, dtype=np.int64) for i, q in enumerate(strips)])
    return np.concatenate(strips, axis=0), ids


@dataclass(frozen=True)
class RoadGeometry:
    """Road surface and markings in world metres (z = 0), ready for per-frame culling and projection.

    ``surface_quads`` (P, 4, 2): lane surface pieces (adjacent, non-overlapping, drawn in one fill).
    ``junctions``: junction polygons, each (n, 2), drawn one by one (they may overlap lane ends).
    ``marking_quads`` (Q, 4, 2): painted lines, dashed between lanes of one edge, solid at the road edges.
    ``surface_strips`` / ``marking_strips`` (P,) / (Q,): strip id per quad. Consecutive quads of one strip share
    an edge (the pieces of one lane or solid line), so a visible run of them is filled as one polygon.
    ``*_bounds``: bounding circles for culling.
    """

    surface_quads: NDArray[np.float64]
    marking_quads: NDArray[np.float64]
    junctions: tuple[NDArray[np.float64], ...] = ()
    style: MarkingStyle = field(default_factory=MarkingStyle)
    surface_strips: NDArray[np.int64] | None = None
    marking_strips: NDArray[np.int64] | None = None

    def __post_init__(self) -> None:
        # Without strip ids every quad is its own strip (always correct, only slower to fill).
        for name, quads in (("surface_strips", self.surface_quads), ("marking_strips", self.marking_quads)):
            ids = getattr(self, name)
            if ids is None:
                object.__setattr__(self, name, np.arange(len(quads), dtype=np.int64))
            elif np.shape(ids) != (len(quads),):
                raise ValueError(
                    f"RoadGeometry.{name} must have one id per quad ({len(quads)}), got {np.shape(ids)}"
                )
        for name in ("surface_quads", "marking_quads"):
            arr = getattr(self, name)
            if arr.ndim != 3 or arr.shape[1:] != (4, 2):
                raise ValueError(f"RoadGeometry.{name} must have shape (n, 4, 2) (got {arr.shape})")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"RoadGeometry.{name} must be finite")
        for i, poly in enumerate(self.junctions):
            if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
                raise ValueError(
                    f"RoadGeometry.junctions[{i}] must have shape (n >= 3, 2) (got {poly.shape})"
                )

    # Bounding circles, computed lazily once (frozen dataclass: cache through object.__setattr__).
    def _bounds(
        self, name: str, quads: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        cache = self.__dict__.get("_bounds_cache")
        if cache is None:
            cache = {}
            object.__setattr__(self, "_bounds_cache", cache)
        if name not in cache:
            centres = quads.mean(axis=1) if len(quads) else np.zeros((0, 2))
            radii = (
                np.max(np.hypot(*(quads - centres[:, None, :]).transpose(2, 0, 1)), axis=1)
                if len(quads)
                else np.zeros(0)
            )
            cache[name] = (centres, radii)
        return cache[name]

    @property
    def surface_bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(centres (P, 2), radii (P,)) of the surface quads."""
        return self._bounds("surface", self.surface_quads)

    @property
    def marking_bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(centres (Q, 2), radii (Q,)) of the marking quads."""
        return self._bounds("marking", self.marking_quads)

    @property
    def junction_bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(centres (J, 2), radii (J,)) of the junction polygons."""
        cache = self.__dict__.get("_jbounds")
        if cache is None:
            if self.junctions:
                centres = np.array([p.mean(axis=0) for p in self.junctions])
                radii = np.array([np.max(np.hypot(*(p - c).T)) for p, c in zip(self.junctions, centres)])
            else:
                centres, radii = np.zeros((0, 2)), np.zeros(0)
            cache = (centres, radii)
            object.__setattr__(self, "_jbounds", cache)
        return cache

    @classmethod
    def from_lanes(
        cls,
        edges: Sequence[Sequence[ArrayLike]],
        lane_width_m: float | Sequence[Sequence[float]] = 3.5,
        junctions: Sequence[ArrayLike] = (),
        style: MarkingStyle | None = None,
    ) -> RoadGeometry:
        """Build from plain arrays: ``edges[e][i]`` is the centre line (n, 2) of lane i of edge e.

        Lanes are ordered as in SUMO, index 0 rightmost. ``lane_width_m`` is one width for all lanes or one per
        lane (``[e][i]``). Dashed markings separate lanes of the same edge; solid lines mark the outer edges.
        """
        style = style or MarkingStyle()
        surface: list[NDArray[np.float64]] = []
        markings: list[NDArray[np.float64]] = []
        for e, lanes in enumerate(edges):
            if len(lanes) == 0:
                raise ValueError(f"edges[{e}] has no lanes")
            for i, raw in enumerate(lanes):
                line = np.asarray(raw, dtype=np.float64)
                if line.ndim != 2 or line.shape[1] != 2 or not np.all(np.isfinite(line)):
                    raise ValueError(
                        f"edges[{e}][{i}] must be a finite (n, 2) array of points (got {line.shape})"
                    )
                width = (
                    float(lane_width_m)
                    if isinstance(lane_width_m, (int, float))
                    else float(lane_width_m[e][i])
                )
                if not 0.5 <= width <= 20.0:
                    raise ValueError(f"lane width of edges[{e}][{i}] must be in [0.5, 20] m (got {width!r})")
                line = _resample(line, style.piece_m)
                if len(line) < 2:
                    continue  # zero-length lane (SUMO's internal stubs): nothing to draw
                left = _offset(line, 0.5 * width)
                right = _offset(line, -0.5 * width)
                surface.append(_strip_quads(left, right))
                half = 0.5 * style.width_m
                if i == 0:
                    markings.append(_strip_quads(_offset(right, half), _offset(right, -half)))
                if i == len(lanes) - 1:
                    markings.append(_strip_quads(_offset(left, half), _offset(left, -half)))
                else:
                    markings.extend(_dashes(left, style))
        junction_polys = []
        for j, raw in enumerate(junctions):
            poly = np.asarray(raw, dtype=np.float64)
            if poly.ndim != 2 or poly.shape[1] != 2 or not np.all(np.isfinite(poly)):
                raise ValueError(f"junctions[{j}] must be a finite (n, 2) array (got {poly.shape})")
            if len(poly) >= 3:
                junction_polys.append(poly)
        surface_quads, surface_strips = _concat_strips(surface)
        marking_quads, marking_strips = _concat_strips(markings)
        return cls(
            surface_quads=surface_quads,
            marking_quads=marking_quads,
            surface_strips=surface_strips,
            marking_strips=marking_strips,
            junctions=tuple(junction_polys),
            style=style,
        )

    @classmethod
    def from_net_file(cls, path: str | Path, style: MarkingStyle | None = None) -> RoadGeometry:
        """Build from a SUMO network: every normal edge's lanes, plus junction shapes (which cover internal lanes)."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"SUMO network not found: {path}")
        st = path.stat()
        # one process runs many episodes on the same network (a study worker): the geometry is immutable, so it
        # is built once per file version (about 0.09 s of a 0.45 s oracle episode on the highway)
        return _road_of_net(str(path.resolve()), st.st_mtime_ns, st.st_size, style or MarkingStyle())

    @classmethod
    def _from_net_file(cls, path: str, style: MarkingStyle) -> RoadGeometry:
        import sumolib  # only here: the rest of the renderer does not need SUMO

        net = sumolib.net.readNet(path, withInternal=False)
        edges: list[list[NDArray[np.float64]]] = []
        widths: list[list[float]] = []
        for edge in net.getEdges(withInternal=False):
            if edge.getFunction() not in ("", "normal"):
                continue
            lanes = sorted(edge.getLanes(), key=lambda lane: lane.getIndex())
            # Pedestrian-only lanes are not part of the carriageway.
            lanes = [lane for lane in lanes if lane.allows("passenger")] or lanes
            edges.append([np.asarray(lane.getShape(), dtype=np.float64)[:, :2] for lane in lanes])
            widths.append([float(lane.getWidth()) for lane in lanes])
        junctions = [np.asarray(node.getShape(), dtype=np.float64)[:, :2] for node in net.getNodes()]
        return cls.from_lanes(edges, widths, junctions=[j for j in junctions if len(j) >= 3], style=style)

    @classmethod
    def straight(
        cls,
        length_m: float = 2000.0,
        n_lanes: int = 3,
        lane_width_m: float = 3.5,
        origin: tuple[float, float] = (0.0, 0.0),
        style: MarkingStyle | None = None,
    ) -> RoadGeometry:
        """A straight road along +x from ``origin``, lane 0 (rightmost) centred at y = origin_y - lane_width/2."""
        if n_lanes < 1:
            raise ValueError(f"n_lanes must be >= 1 (got {n_lanes})")
        x0, y0 = origin
        lanes = [
            np.array([[x0, y0 - (i + 0.5) * lane_width_m], [x0 + length_m, y0 - (i + 0.5) * lane_width_m]])
            for i in range(n_lanes)
        ]
        # Index 0 must be the rightmost lane when driving along +x, i.e. the most negative y.
        lanes = lanes[::-1]
        return cls.from_lanes([lanes], lane_width_m, style=style)

    @classmethod
    def ring(
        cls,
        radius_m: float = 47.75,
        n_lanes: int = 1,
        lane_width_m: float = 3.5,
        centre: tuple[float, float] = (0.0, 0.0),
        style: MarkingStyle | None = None,
    ) -> RoadGeometry:
        """A counter-clockwise ring; lane 0 (rightmost, outermost) has its centre line at ``radius_m``."""
        if n_lanes < 1:
            raise ValueError(f"n_lanes must be >= 1 (got {n_lanes})")
        if radius_m - (n_lanes - 0.5) * lane_width_m <= 1.0:
            raise ValueError(f"radius_m too small for {n_lanes} lanes of {lane_width_m} m (got {radius_m})")
        n = max(16, math.ceil(2 * math.pi * radius_m / 3.0))
        t = np.linspace(0.0, 2 * math.pi, n + 1)
        lanes = []
        for i in range(n_lanes):
            r = radius_m - i * lane_width_m
            lanes.append(np.stack([centre[0] + r * np.cos(t), centre[1] + r * np.sin(t)], axis=1))
        return cls.from_lanes([lanes], lane_width_m, style=style)


@lru_cache(maxsize=8)
def _road_of_net(path: str, mtime_ns: int, size: int, style: MarkingStyle) -> RoadGeometry:
    """`RoadGeometry.from_net_file`'s cache: keyed by the file's path, modification time and size. The shared
    arrays are made read-only, so no renderer can change another episode's road."""
    road = RoadGeometry._from_net_file(path, style)
    for arr in (
        road.surface_quads,
        road.marking_quads,
        road.surface_strips,
        road.marking_strips,
        *road.junctions,
    ):
        if arr is not None:
            arr.flags.writeable = False
    return road
