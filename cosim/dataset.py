"""Scene records for training, calibrating and testing the headway ensemble, drawn from SUMO traffic.

How a scene is made (and why):

1. A SUMO run of a shipped network (``highway``: 3 lanes with lane-changing mixed traffic; ``ring``: one curved
   lane) with a traffic density, vehicle mix and SUMO seed drawn per run. After a warm-up, at regular intervals a
   few vehicles are picked as egos; the poses of every vehicle near them come from SUMO.
2. The lead is *placed*, not taken from SUMO: a headway ``d ~ U(min_headway_m, range_m)`` is drawn and a lead of
   fixed appearance and size is put on the ego's lane, its rear bumper ``d`` ahead of the ego's front bumper along
   the lane (so the ring's curvature is respected), heading along the lane. SUMO vehicles between the ego and the
   lead in that lane are removed. This covers the headway range evenly, from a stopped queue (2 m) to the range
   limit, which raw SUMO traffic would not. On the ring the lead must stay inside the camera's field of view:
   ``d`` is drawn up to the largest headway at which the lead's centre is still seen (about 35 m there).
3. With probability ``free_fraction`` the scene has no lead within range: the ego's lane is cleared up to
   ``range_m`` ahead and the label is ``range_m``. That is the defined "free road" answer: labels saturate at
   ``range_m`` (70 m by default), and the estimator reports about ``range_m`` when no lead is within range.

Domain randomisation (all off in the default ``SceneSettings``, which draws the paper ensemble's data exactly as
before; :data:`ALL_CONDITIONS` turns it on). Every extra draw comes from a second random stream, so the default
settings draw the same records as they always did:

4. Weather per scene: a kind (clear, rain, night, rain at night) and an intensity over [0, 1] (quantised to
   0.05 so that rendering can reuse one renderer per weather).
5. Road geometry beyond the two shipped networks: SUMO's ``netgenerate`` builds polygonal rings (``--spider``,
   curves of 150-600 m radius, 1-3 lanes, both directions) and junction grids (``--grid``, blocks of 80-250 m)
   on demand; their names encode the generator's parameters ("curve-r150-l2", "grid-b120-l2-n4"), so a record
   set stays self-contained and a network file is regenerated where it is missing.
6. The lead's size and livery: cars, vans and trucks with their size ranges, body colours from the traffic palette
   or the paper's lead colour; the "unseen" lead style (cosim.render) stays out of the training families.
7. Occluding neighbours: a vehicle placed in the next lane between the ego and the lead.
8. Headways from ``min_headway_m`` (0.5 m in ALL_CONDITIONS) to free road.

Only records are stored (poses, sizes, vehicle ids, labels, seeds, weather, livery) as plain arrays in .npz files
(never pickle); images are rendered on demand, deterministically from the per-scene seed. Splits drawn with
different seeds are independent draws from the same distribution (exchangeable, the paper's Remark 2).

SUMO runs through ``cosim.session.SumoProcess``, the part of the session that owns this process's one libsumo
simulation and its base options (network, routes, seed, step, headless): a full ``SumoSession`` runs a ``Scenario``
(egos, a scripted lead, a fixed network) at 0.1 s, while here one SUMO run samples poses of many unequipped vehicles
at 0.5 s on networks made on the fly, with no ego to control. A scene generator and a session cannot overlap in one
process: the second to start gets a ``SessionError``.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import re
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from cosim.scenario import VEHICLE_HEIGHT_M, VEHICLE_LENGTH_M, VEHICLE_WIDTH_M
from perception.jsonio import dumps

NETWORKS_DIR = Path(__file__).resolve().parent.parent / "sumo_scenarios" / "networks"
MAX_OTHERS = 32
"""Vehicles kept per scene besides ego and lead (the nearest ones ahead of the ego)."""
LEAD_SIZE_M = (VEHICLE_LENGTH_M, VEHICLE_WIDTH_M, VEHICLE_HEIGHT_M)
"""Length, width, height of the lead: fixed, as the paper fixes its lead model (a mid-size sedan)."""
POSE_COLS = ("x", "y", "yaw_rad", "length_m", "width_m", "height_m")
FORMAT_VERSION = 2
"""2: per-scene weather, lead kind and livery (version 1 files load as clear weather, the paper's lead)."""
GENERATED_DIR = Path(os.environ.get("COSIM_NETWORK_CACHE", Path(tempfile.gettempdir()) / "cosim_networks"))
"""Where generated networks are written (built on demand from their names; COSIM_NETWORK_CACHE overrides)."""
SCENE_WEATHER_KINDS = ("clear", "rain", "night", "rain_night")
LEAD_KINDS = ("paper", "car", "van", "truck")
"""Lead families: "paper" = the paper's fixed lead (size LEAD_SIZE_M, the training colour)."""
LEAD_SIZE_RANGES_M = {
    "car": ((3.8, 5.0), (1.65, 1.95), (1.35, 1.65)),
    "van": ((5.0, 6.8), (1.9, 2.2), (1.9, 2.7)),
    "truck": ((8.0, 14.0), (2.4, 2.6), (3.2, 4.0)),
}
"""(length, width, height) ranges in metres per lead kind (uniform draws)."""
INTENSITY_STEP = 0.05


@dataclass(frozen=True)
class SceneSettings:
    """How scenes are drawn; stored with every SceneSet."""

    range_m: float = 70.0
    """Perception range: headways are drawn up to it; "no lead within range" is labelled with it."""
    min_headway_m: float = 2.0
    """Smallest headway drawn (a stopped queue)."""
    free_fraction: float = 0.08
    """Share of scenes with no lead within range (free road)."""
    ring_fraction: float = 0.3
    """Share of SUMO runs on the ring network; the rest run on the highway."""
    scenes_per_run: int = 20
    """Scenes taken from one SUMO run before a new run (new density and seed) starts."""
    egos_per_sample: int = 2
    """Egos picked at each sampling instant of a run."""
    sample_interval_s: float = 2.0
    """Simulated time between sampling instants."""
    warmup_s: float = 60.0
    """Simulated time before the first sample (the highway fills up)."""
    sumo_step_s: float = 0.5
    """SUMO step for data generation (only poses matter, so a coarse step is fine)."""
    view_m: float = 120.0
    """Vehicles farther than this from the ego are not recorded."""
    hfov_deg: float = 45.0
    """Camera field of view used to keep the placed lead visible on curves."""
    weather_mix: tuple[tuple[str, float], ...] = (("clear", 1.0),)
    """(kind, weight) pairs of the per-scene weather; kinds in SCENE_WEATHER_KINDS."""
    intensity_range: tuple[float, float] = (0.0, 1.0)
    """Weather intensity drawn uniformly in this range (quantised to INTENSITY_STEP); clear ignores it."""
    curve_fraction: float = 0.0
    """Share of SUMO runs on a generated polygonal ring (curves down to ``min_curve_radius_m``)."""
    grid_fraction: float = 0.0
    """Share of SUMO runs on a generated junction grid."""
    min_curve_radius_m: float = 150.0
    max_curve_radius_m: float = 600.0
    network_variants: int = 12
    """Generated networks per family in one ``generate_scenes`` call (parameters drawn from its seed)."""
    lead_mix: tuple[tuple[str, float], ...] = (("paper", 1.0),)
    """(kind, weight) pairs of the lead family; kinds in LEAD_KINDS."""
    occluder_fraction: float = 0.0
    """Share of lead scenes with an extra vehicle placed in the next lane between the ego and the lead."""
    split_chunk: int = 0
    """0: a standard split is one draw from its seed. > 0: it is drawn in chunks of this many scenes, chunk k
    from seed ``chunk_seed(split_seed, k)``, so that processes can draw (and render) the chunks in parallel; the
    records do not depend on how many processes drew them."""

    def __post_init__(self) -> None:
        # Stored settings come back from JSON as lists: keep them hashable and comparable.
        for key in ("weather_mix", "lead_mix"):
            object.__setattr__(self, key, tuple((str(k), float(w)) for k, w in getattr(self, key)))
        object.__setattr__(self, "intensity_range", tuple(float(v) for v in self.intensity_range))
        for key, valid in (("weather_mix", SCENE_WEATHER_KINDS), ("lead_mix", LEAD_KINDS)):
            mix = getattr(self, key)
            bad = [k for k, w in mix if k not in valid or not w >= 0]
            if not mix or bad or sum(w for _, w in mix) <= 0:
                raise ValueError(
                    f"SceneSettings.{key} needs (kind, weight >= 0) pairs with kinds in {valid} and a positive "
                    f"total (got {mix})"
                )
        lo, hi = self.intensity_range
        if not 0.0 <= lo <= hi <= 1.0:
            raise ValueError(
                f"SceneSettings.intensity_range must satisfy 0 <= lo <= hi <= 1 (got {(lo, hi)})"
            )
        if not 50.0 <= self.min_curve_radius_m <= self.max_curve_radius_m:
            raise ValueError(
                "SceneSettings: need 50 <= min_curve_radius_m <= max_curve_radius_m "
                f"(got {self.min_curve_radius_m}, {self.max_curve_radius_m})"
            )
        if self.curve_fraction + self.grid_fraction > 1.0:
            raise ValueError(
                "SceneSettings: curve_fraction + grid_fraction must be <= 1 "
                f"(got {self.curve_fraction} + {self.grid_fraction})"
            )
        if not 0 < self.min_headway_m < self.range_m:
            raise ValueError(
                f"SceneSettings: need 0 < min_headway_m < range_m (got {self.min_headway_m}, {self.range_m})"
            )
        for key in ("free_fraction", "ring_fraction", "curve_fraction", "grid_fraction", "occluder_fraction"):
            if not 0.0 <= getattr(self, key) <= 1.0:
                raise ValueError(f"SceneSettings.{key} must be in [0, 1] (got {getattr(self, key)})")
        if self.split_chunk < 0:
            raise ValueError(f"SceneSettings.split_chunk must be >= 0 (got {self.split_chunk})")
        for key in ("scenes_per_run", "egos_per_sample", "network_variants"):
            if getattr(self, key) < 1:
                raise ValueError(f"SceneSettings.{key} must be >= 1 (got {getattr(self, key)})")


ALL_CONDITIONS = SceneSettings(
    min_headway_m=0.5,
    free_fraction=0.1,
    ring_fraction=0.3,
    weather_mix=(("clear", 0.3), ("rain", 0.25), ("night", 0.25), ("rain_night", 0.2)),
    curve_fraction=0.25,
    grid_fraction=0.2,
    lead_mix=(("paper", 0.15), ("car", 0.5), ("van", 0.2), ("truck", 0.15)),
    occluder_fraction=0.25,
    scenes_per_run=40,
    egos_per_sample=4,
    network_variants=4,
    split_chunk=2000,
)
"""The all-conditions ensemble's scene distribution: every randomisation on (weights are per scene / per run)."""


@dataclass
class SceneSet:
    """Scene records as arrays (one row per scene). Render with :meth:`render`; persist with :meth:`save`."""

    network: NDArray[np.str_]
    """(n,) network name per scene ("highway" | "ring")."""
    seed: NDArray[np.int64]
    """(n,) render seed per scene."""
    run_seed: NDArray[np.int64]
    """(n,) SUMO seed of the run the scene came from."""
    time_s: NDArray[np.float64]
    """(n,) simulated time of the scene in its run."""
    ego_vid: NDArray[np.str_]
    ego: NDArray[np.float64]
    """(n, 6) ego pose, columns POSE_COLS (centre x, y; yaw; length, width, height)."""
    ego_speed_mps: NDArray[np.float64]
    has_lead: NDArray[np.bool_]
    lead: NDArray[np.float64]
    """(n, 6) lead pose (NaN rows where there is no lead)."""
    headway_m: NDArray[np.float64]
    """(n,) label: bumper-to-bumper headway along the lane, ``range_m`` for free road."""
    others: NDArray[np.float64]
    """(n, MAX_OTHERS, 6) poses of other vehicles (NaN padding)."""
    others_vid: NDArray[np.str_]
    others_n: NDArray[np.int64]
    weather_kind: NDArray[np.str_] = field(default_factory=lambda: np.array([], dtype="<U10"))
    """(n,) weather kind per scene (SCENE_WEATHER_KINDS)."""
    weather_intensity: NDArray[np.float64] = field(default_factory=lambda: np.array([], dtype=np.float64))
    """(n,) weather intensity per scene in [0, 1]."""
    lead_kind: NDArray[np.str_] = field(default_factory=lambda: np.array([], dtype="<U8"))
    """(n,) lead family per scene (LEAD_KINDS; drawn for free-road scenes too, where no lead is placed)."""
    lead_rgb: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 3)))
    """(n, 3) lead body colour (NaN = the renderer's training lead colour)."""
    settings: SceneSettings = field(default_factory=SceneSettings)
    base_seed: int = 0

    def __post_init__(self) -> None:
        n = len(self.headway_m)
        if len(self.weather_kind) != n:  # records made before per-scene weather: clear, the paper's lead
            self.weather_kind = np.full(n, "clear", dtype="<U10")
            self.weather_intensity = np.zeros(n)
            self.lead_kind = np.full(n, "paper", dtype="<U8")
            self.lead_rgb = np.full((n, 3), np.nan)

    def __len__(self) -> int:
        return len(self.headway_m)

    def subset(self, idx: Sequence[int] | NDArray[np.int64] | slice) -> SceneSet:
        arrays = {k: getattr(self, k)[idx] for k in _ARRAY_FIELDS}
        return SceneSet(**arrays, settings=self.settings, base_seed=self.base_seed)

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        meta = {"format": FORMAT_VERSION, "settings": asdict(self.settings), "base_seed": self.base_seed}
        np.savez_compressed(
            path, meta=np.array(dumps(meta, indent=None)), **{k: getattr(self, k) for k in _ARRAY_FIELDS}
        )
        return path if path.suffix == ".npz" else path.with_suffix(path.suffix + ".npz")

    @classmethod
    def load(cls, path: str | Path) -> SceneSet:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            version = meta.get("format")
            if version not in (1, FORMAT_VERSION):
                raise ValueError(f"{path}: scene-set format {version!r} is not 1 or {FORMAT_VERSION}")
            fields = _ARRAY_FIELDS if version == FORMAT_VERSION else _ARRAY_FIELDS_V1
            missing = [k for k in fields if k not in z]
            if missing:
                raise ValueError(f"{path}: scene set lacks arrays {missing}")
            arrays = {k: z[k] for k in fields}
        return cls(**arrays, settings=SceneSettings(**meta["settings"]), base_seed=int(meta["base_seed"]))

    def poses(self, i: int, lead_style: str = "training") -> tuple[Any, list[Any]]:
        """(ego, others) as cosim.render VehiclePose objects for scene ``i`` (lead included in others)."""
        from cosim.render import VehiclePose

        def pose(vid: str, row: NDArray[np.float64], is_lead: bool = False) -> Any:
            return VehiclePose(
                vid=vid,
                x=float(row[0]),
                y=float(row[1]),
                yaw_rad=float(row[2]),
                length_m=float(row[3]),
                width_m=float(row[4]),
                height_m=float(row[5]),
                is_lead=is_lead,
            )

        ego = pose(str(self.ego_vid[i]), self.ego[i])
        others = [pose(str(self.others_vid[i, k]), self.others[i, k]) for k in range(int(self.others_n[i]))]
        if self.has_lead[i]:
            lead = pose("lead", self.lead[i], is_lead=True)
            rgb = self.lead_rgb[i]
            if np.all(np.isfinite(rgb)):
                lead = dataclasses.replace(lead, rgb=(float(rgb[0]), float(rgb[1]), float(rgb[2])))
            others.append(lead)
        return ego, others

    def weather(self, i: int) -> Any:
        """The cosim.render WeatherSpec of scene ``i``."""
        from cosim.render import WeatherSpec

        kind = str(self.weather_kind[i])
        return WeatherSpec(kind, float(self.weather_intensity[i]) if kind != "clear" else 0.0)

    def render(
        self,
        weather: Any = None,
        lead_style: str = "training",
        camera: Any = None,
        progress: Any = None,
    ) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        """Render every scene: (left, right) uint8 arrays (n, H, W, 3), deterministic per scene seed.

        ``weather`` a cosim.render.WeatherSpec for every scene (None = each scene's own weather), ``lead_style`` "training" (the fixed lead
        appearance) or "unseen" (an appearance never shown in training), ``camera`` a CameraSpec or its dict
        (None = CameraSpec()). ``progress(done, total)`` is called every 500 scenes.
        """
        from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, WeatherSpec
        from cosim.render.weather import make_effect

        if lead_style not in ("training", "unseen"):
            raise ValueError(f"lead_style must be 'training' or 'unseen' (got {lead_style!r})")
        cam = (
            CameraSpec() if camera is None else (CameraSpec(**camera) if isinstance(camera, dict) else camera)
        )
        n = len(self)
        left = np.empty((n, cam.height_px, cam.width_px, 3), dtype=np.uint8)
        right = np.empty_like(left)
        roads: dict[str, Any] = {}
        effects: dict[Any, Any] = {}
        specs = [weather if weather is not None else self.weather(i) for i in range(n)]
        keys = [(str(self.network[i]), specs[i].kind, float(specs[i].intensity)) for i in range(n)]
        # One renderer per (network, weather): scenes are rendered grouped by it, in a fixed order.
        done = 0
        for key in sorted(set(keys)):
            net = key[0]
            if net not in roads:
                roads[net] = RoadGeometry.from_net_file(network_file(net))
            spec = WeatherSpec(key[1], key[2])
            if spec not in effects:
                effects[spec] = make_effect(spec, cam)
            renderer = StereoRenderer(cam, roads[net], spec, lead_style=lead_style, effect=effects[spec])
            for i in (j for j in range(n) if keys[j] == key):
                ego, others = self.poses(i)
                left[i], right[i] = renderer.render(ego, others, seed=int(self.seed[i]), frame=0)
                done += 1
                if progress is not None and done % 500 == 0:
                    progress(done, n)
        return left, right


_ARRAY_FIELDS_V1 = (
    "network",
    "seed",
    "run_seed",
    "time_s",
    "ego_vid",
    "ego",
    "ego_speed_mps",
    "has_lead",
    "lead",
    "headway_m",
    "others",
    "others_vid",
    "others_n",
)
_ARRAY_FIELDS = (*_ARRAY_FIELDS_V1, "weather_kind", "weather_intensity", "lead_kind", "lead_rgb")


_CURVE_RE = re.compile(r"^curve-r(\d+)-l(\d)$")
_GRID_RE = re.compile(r"^grid-b(\d+)-l(\d)-n(\d)$")


def network_file(name: str) -> Path:
    """The .net.xml of a shipped network, or of a generated one (built with netgenerate if not there yet)."""
    path = NETWORKS_DIR / f"{name}.net.xml"
    if path.is_file():
        return path
    args = _netgenerate_args(name)
    if args is None:
        valid = sorted(p.name.removesuffix(".net.xml") for p in NETWORKS_DIR.glob("*.net.xml"))
        raise ValueError(
            f"unknown network {name!r}; valid: {valid} or a generated one (curve-r<R>-l<L>, grid-b<B>-l<L>-n<N>)"
        )
    out = GENERATED_DIR / f"{name}.net.xml"
    if not out.is_file():
        GENERATED_DIR.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(f".{name}.{os.getpid()}.net.xml")  # rename: a concurrent reader never sees half
        cmd = [
            _netgenerate(),
            *args,
            "--no-turnarounds",
            "true",
            "--default.lanewidth",
            "3.5",
            "-o",
            str(tmp),
        ]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if res.returncode != 0 or not tmp.is_file():
            raise RuntimeError(f"netgenerate failed for network {name!r}: {res.stderr.strip()[-500:]}")
        tmp.replace(out)
    return out


def curve_network_name(radius_m: float, lanes: int) -> str:
    return f"curve-r{int(round(radius_m))}-l{int(lanes)}"


def grid_network_name(block_m: float, lanes: int, n: int) -> str:
    return f"grid-b{int(round(block_m))}-l{int(lanes)}-n{int(n)}"


def _netgenerate_args(name: str) -> list[str] | None:
    m = _CURVE_RE.match(name)
    if m:
        radius, lanes = int(m.group(1)), int(m.group(2))
        # Polygon sides of about 30 m (a 15-m chord deviates 0.2 m from the arc at R = 150 m).
        arms = max(12, math.ceil(math.pi / math.asin(min(1.0, 15.0 / radius))))
        return [
            "--spider",
            "--spider.arm-number",
            str(arms),
            "--spider.circle-number",
            "1",
            "--spider.space-radius",
            str(radius),
            "--spider.omit-center",
            "true",
            "-L",
            str(lanes),
            "--default.speed",
            "27.8",
        ]
    m = _GRID_RE.match(name)
    if m:
        block, lanes, n = int(m.group(1)), int(m.group(2)), int(m.group(3))
        return ["--grid", "--grid.number", str(n), "--grid.length", str(block), "-L", str(lanes)]
    return None


def _netgenerate() -> str:
    import shutil
    import sys

    here = Path(sys.executable).parent / "netgenerate"
    found = str(here) if here.is_file() else shutil.which("netgenerate")
    if found is None:
        raise RuntimeError(
            "netgenerate not found (it ships with the eclipse-sumo package, in the venv's bin)"
        )
    return found


class LaneChain:
    """A lane followed through its successors as one polyline (closed on the ring): arc length <-> pose."""

    def __init__(
        self, lane_ids: list[str], shapes: list[NDArray[np.float64]], lengths: list[float], closed: bool
    ):
        pts: list[NDArray[np.float64]] = []
        self.offset: dict[
            str, tuple[float, float]
        ] = {}  # lane id -> (chain s at lane start, geom/SUMO scale)
        s0 = 0.0
        for lid, shape, sumo_len in zip(lane_ids, shapes, lengths):
            seg = np.linalg.norm(np.diff(shape, axis=0), axis=1).sum()
            if pts and not np.allclose(shape[0], pts[-1][-1]):
                # A gap between lanes (a junction's internal lane): the chain's straight link counts in s.
                s0 += float(np.linalg.norm(shape[0] - pts[-1][-1]))
            self.offset[lid] = (s0, float(seg) / max(sumo_len, 1e-9))
            pts.append(shape if not pts else shape[1:] if np.allclose(shape[0], pts[-1][-1]) else shape)
            s0 += float(seg)
        self.points = np.concatenate(pts)
        if closed and not np.allclose(self.points[0], self.points[-1]):
            self.points = np.vstack([self.points, self.points[:1]])
        d = np.linalg.norm(np.diff(self.points, axis=0), axis=1)
        self.cum = np.concatenate([[0.0], np.cumsum(d)])
        self.length = float(self.cum[-1])
        self.closed = closed

    def s_of(self, lane_id: str, lane_pos: float) -> float:
        start, scale = self.offset[lane_id]
        return start + lane_pos * scale

    def pose_at(self, s: float) -> tuple[float, float, float]:
        """(x, y, yaw) on the chain at arc length s (wrapped on a closed chain, clamped on an open one)."""
        s = s % self.length if self.closed else min(max(s, 0.0), self.length)
        k = int(np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, len(self.cum) - 2))
        p0, p1 = self.points[k], self.points[k + 1]
        t = (s - self.cum[k]) / max(self.cum[k + 1] - self.cum[k], 1e-12)
        x, y = p0 + t * (p1 - p0)
        return float(x), float(y), math.atan2(p1[1] - p0[1], p1[0] - p0[0])

    def project(self, xy: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(s, lateral offset) of points (k, 2) on the chain (nearest segment)."""
        a = self.points[:-1][None]
        ab = (self.points[1:] - self.points[:-1])[None]
        ap = xy[:, None, :] - a
        seg2 = np.maximum((ab**2).sum(-1), 1e-12)
        t = np.clip((ap * ab).sum(-1) / seg2, 0.0, 1.0)
        proj = a + t[..., None] * ab
        dist = np.linalg.norm(xy[:, None, :] - proj, axis=-1)
        k = np.argmin(dist, axis=1)
        rows = np.arange(len(xy))
        return self.cum[k] + t[rows, k] * np.sqrt(seg2[0, k]), dist[rows, k]


def lane_chains(net_path: Path) -> tuple[dict[str, LaneChain], dict[str, float]]:
    """Chains of every normal lane of a network (lane id -> chain), and lane widths."""
    import sumolib

    net = sumolib.net.readNet(str(net_path), withInternal=False)
    lanes = {lane.getID(): lane for e in net.getEdges(withInternal=False) for lane in e.getLanes()}
    chains: dict[str, LaneChain] = {}
    widths = {lid: float(lane.getWidth()) for lid, lane in lanes.items()}
    for lid in sorted(lanes):
        if lid in chains:
            continue
        ids = [lid]
        closed = False
        while True:
            outs = [c.getToLane().getID() for c in lanes[ids[-1]].getOutgoing()]
            outs = [o for o in outs if o in lanes]
            if len(outs) != 1:
                break
            if outs[0] == ids[0]:
                closed = True
                break
            if outs[0] in ids:
                break
            ids.append(outs[0])
        chain = LaneChain(
            ids,
            [np.asarray(lanes[i].getShape(), dtype=np.float64)[:, :2] for i in ids],
            [float(lanes[i].getLength()) for i in ids],
            closed,
        )
        for i in ids:
            chains.setdefault(i, chain)
    return chains, widths


def _route_file(path: Path, network: str, rng: np.random.Generator, duration_s: float) -> None:
    """Random traffic for one run: vehicle mix, density and driver imperfection drawn per run."""
    types = (
        '<vType id="car" length="4.5" width="1.8" height="1.5" maxSpeed="36" speedFactor="normc(1,0.12,0.7,1.3)"'
        ' sigma="{sigma}" accel="2.6" decel="4.5" minGap="2.0" lcSpeedGain="{lcg}"/>\n'
        '<vType id="van" length="6.0" width="2.0" height="2.3" maxSpeed="33" speedFactor="normc(0.95,0.1,0.7,1.2)"'
        ' sigma="{sigma}" accel="2.0" decel="4.0" minGap="2.5"/>\n'
        '<vType id="truck" length="12.0" width="2.5" height="3.6" maxSpeed="25" vClass="truck"'
        ' speedFactor="normc(0.9,0.05,0.7,1.0)" sigma="{sigma}" accel="1.2" decel="3.5" minGap="2.5"/>\n'
    ).format(sigma=f"{rng.uniform(0.1, 0.7):.3f}", lcg=f"{rng.uniform(0.5, 2.0):.3f}")
    shares = rng.dirichlet([6.0, 2.0, 1.0])
    body = []
    if network.startswith(("curve-", "grid-")):
        body = _generated_traffic(network, rng, duration_s, shares)
    elif network == "ring":
        n = int(rng.integers(5, 31))
        for j in range(4):  # one closed route per start edge, long enough for any run
            edges = " ".join(f"ring{(j + i) % 4}" for i in range(400))
            body.append(f'<route id="loop{j}" edges="{edges}"/>')
        kinds = rng.choice(["car", "van", "truck"], size=n, p=shares)
        for k in range(n):
            pos = 300.0 * k / n
            edge = int(pos // 75) % 4
            body.append(
                f'<vehicle id="r{k}" type="{kinds[k]}" route="loop{edge}" depart="0"'
                f' departPos="{min(pos - 75.0 * edge, 74.0):.2f}" departSpeed="0" insertionChecks="none"/>'
            )
    else:
        per_lane_vph = rng.uniform(150.0, 1800.0)
        for kind, share in zip(("car", "van", "truck"), shares):
            if 3 * per_lane_vph * share < 1.0:  # SUMO refuses a flow rate that rounds to zero
                continue
            body.append(
                f'<flow id="f_{kind}" type="{kind}" begin="0" end="{duration_s:.0f}" from="hw" to="hw"'
                f' vehsPerHour="{3 * per_lane_vph * share:.1f}" departLane="random" departSpeed="random"/>'
            )
    path.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n' + types + "\n".join(body) + "\n</routes>\n"
    )


def _generated_traffic(
    network: str, rng: np.random.Generator, duration_s: float, shares: NDArray[np.float64]
) -> list[str]:
    """Flows on a generated network: loops both ways round a curve; random origin-destination flows on a grid."""
    import sumolib

    net = sumolib.net.readNet(str(network_file(network)), withInternal=False)
    edges = [e for e in net.getEdges(withInternal=False)]
    body: list[str] = []
    kinds = ("car", "van", "truck")
    if network.startswith("curve-"):
        chains, _ = lane_chains(network_file(network))
        loops = []
        for lid, chain in sorted(chains.items()):
            if lid.endswith("_0") and chain.closed:
                loop_edges = [i.rsplit("_", 1)[0] for i in chain.offset]
                if loop_edges[0] == lid.rsplit("_", 1)[0] and loop_edges not in loops:
                    loops.append(loop_edges)
        loops = loops[:2]  # one per direction
        length = sum(net.getEdge(e).getLength() for e in loops[0])
        per_km = rng.uniform(5.0, 40.0) * len(net.getEdge(loops[0][0]).getLanes())
        for j, loop_edges in enumerate(loops):
            reps = int(math.ceil(40_000.0 / length))
            body.append(f'<route id="loop{j}" edges="{" ".join(loop_edges * reps)}"/>')
            n = max(1, int(round(per_km * length / 1000.0)))
            for kind, share in zip(kinds, shares):
                m = int(round(n * share))
                if m:
                    body.append(
                        f'<flow id="f{j}_{kind}" type="{kind}" route="loop{j}" begin="0" end="40" number="{m}"'
                        ' departLane="random" departSpeed="random" departPos="random"/>'
                    )
    else:
        vph = rng.uniform(100.0, 600.0)
        for j in range(12):
            a, b = rng.choice(len(edges), size=2, replace=False)
            kind = kinds[int(rng.choice(3, p=shares))]
            body.append(
                f'<flow id="od{j}" type="{kind}" begin="0" end="{duration_s:.0f}" from="{edges[a].getID()}"'
                f' to="{edges[b].getID()}" vehsPerHour="{vph:.1f}" departLane="random" departSpeed="random"/>'
            )
    return body


def _network_pool(st: SceneSettings, dr: np.random.Generator) -> dict[str, list[str]]:
    """Generated network names per family for one generate_scenes call (parameters from its own stream)."""
    pool: dict[str, list[str]] = {"curve": [], "grid": []}
    for _ in range(st.network_variants):
        radius = 10.0 * round(dr.uniform(st.min_curve_radius_m, st.max_curve_radius_m) / 10.0)
        pool["curve"].append(curve_network_name(radius, int(dr.integers(1, 4))))
        pool["grid"].append(
            grid_network_name(
                10.0 * round(dr.uniform(80.0, 250.0) / 10.0), int(dr.integers(1, 3)), int(dr.integers(3, 6))
            )
        )
    return pool


def _pick(mix: tuple[tuple[str, float], ...], dr: np.random.Generator) -> str:
    w = np.array([m[1] for m in mix])
    return mix[int(dr.choice(len(mix), p=w / w.sum()))][0]


def generate_scenes(
    n: int,
    seed: int,
    settings: SceneSettings | None = None,
    networks: Sequence[str] = ("highway", "ring"),
    progress: Any = None,
) -> SceneSet:
    """Draw ``n`` scene records from SUMO runs (see the module docstring), deterministically from ``seed``."""
    from cosim.session import SumoProcess

    st = SceneSettings() if settings is None else settings
    if n < 1:
        raise ValueError(f"generate_scenes: n must be >= 1 (got {n})")
    for net in networks:
        network_file(net)
    rng = np.random.default_rng([seed, 0x5CE7E])
    dr = np.random.default_rng([seed, 0xD0A1])  # domain randomisation: its own stream (see the module doc)
    generated = st.curve_fraction + st.grid_fraction > 0
    pool = _network_pool(st, dr) if generated else {}
    chains = {net: lane_chains(network_file(net)) for net in networks}
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="cosim_scenes_") as tmp:
        run = 0
        while len(rows) < n:
            u = dr.random() if generated else 1.0
            if u < st.curve_fraction + st.grid_fraction:
                family = "curve" if u < st.curve_fraction else "grid"
                net = pool[family][int(dr.integers(len(pool[family])))]
                if net not in chains:
                    chains[net] = lane_chains(network_file(net))
            elif "ring" in networks and "highway" in networks:
                net = "ring" if rng.random() < st.ring_fraction else "highway"
            else:
                net = networks[int(rng.integers(len(networks)))]
            run_seed = int(rng.integers(0, 2**31 - 1))
            want = min(st.scenes_per_run, n - len(rows))
            n_samples = math.ceil(want / st.egos_per_sample) + 2
            duration = st.warmup_s + st.sample_interval_s * (n_samples + 2)
            route = Path(tmp) / f"run{run}.rou.xml"
            _route_file(route, net, rng, duration + 10)
            with SumoProcess(
                network_file(net),
                [route],
                seed=run_seed,
                step_s=st.sumo_step_s,
                options=["--collision.action", "none", "--begin", "0", "--end", str(duration + 10)],
            ) as sumo:
                rows.extend(_sample_run(sumo.traci, net, chains[net], st, rng, run_seed, want, duration, dr))
            run += 1
            if progress is not None:
                progress(min(len(rows), n), n)
    return _to_sceneset(rows[:n], st, seed)


def _vehicle_rows(
    traci: Any,
) -> tuple[list[str], NDArray[np.float64], list[str], NDArray[np.float64], NDArray[np.float64]]:
    ids = list(traci.vehicle.getIDList())
    poses = np.empty((len(ids), 6))
    lanes, lane_pos, speeds = [], np.empty(len(ids)), np.empty(len(ids))
    for k, vid in enumerate(ids):
        fx, fy = traci.vehicle.getPosition(vid)
        yaw = math.radians(90.0 - traci.vehicle.getAngle(vid))
        length = traci.vehicle.getLength(vid)
        poses[k] = (
            fx - 0.5 * length * math.cos(yaw),
            fy - 0.5 * length * math.sin(yaw),
            yaw,
            length,
            traci.vehicle.getWidth(vid),
            traci.vehicle.getHeight(vid),
        )
        lanes.append(traci.vehicle.getLaneID(vid))
        lane_pos[k] = traci.vehicle.getLanePosition(vid)
        speeds[k] = traci.vehicle.getSpeed(vid)
    return ids, poses, lanes, lane_pos, speeds


def _max_visible_headway(
    chain: LaneChain,
    s_front: float,
    ego_pose: NDArray[np.float64],
    st: SceneSettings,
    lead_length_m: float = LEAD_SIZE_M[0],
) -> float:
    """Largest headway (up to range_m) at which the lead's centre stays inside the camera's field of view."""
    half = math.radians(st.hfov_deg) / 2.0 - math.radians(2.0)
    fx = ego_pose[0] + 0.5 * ego_pose[3] * math.cos(ego_pose[2])
    fy = ego_pose[1] + 0.5 * ego_pose[3] * math.sin(ego_pose[2])
    best = st.min_headway_m
    for d in np.arange(st.min_headway_m, st.range_m + 1e-9, 1.0):
        x, y, _ = chain.pose_at(s_front + d + 0.5 * lead_length_m)
        bearing = math.atan2(y - fy, x - fx) - ego_pose[2]
        bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
        if abs(bearing) > half:
            break
        best = float(d)
    return best


def _sample_run(
    traci: Any,
    net: str,
    chain_info: tuple[dict[str, LaneChain], dict[str, float]],
    st: SceneSettings,
    rng: np.random.Generator,
    run_seed: int,
    want: int,
    duration: float,
    dr: np.random.Generator,
) -> list[dict[str, Any]]:
    chains, widths = chain_info
    out: list[dict[str, Any]] = []
    t = 0.0
    next_sample = st.warmup_s
    while len(out) < want and t < duration:
        traci.simulationStep()
        t = traci.simulation.getTime()
        if t + 1e-9 < next_sample:
            continue
        next_sample += st.sample_interval_s
        ids, poses, lanes, lane_pos, speeds = _vehicle_rows(traci)
        cand = [k for k, lane in enumerate(lanes) if lane in chains]
        if net == "highway":  # the lane must continue far enough for a lead at range_m
            cand = [k for k in cand if chains[lanes[k]].length - lane_pos[k] > st.range_m + 20.0]
        elif net.startswith("grid-"):  # room for a lead before the lane ends at a junction
            cand = [
                k
                for k in cand
                if chains[lanes[k]].closed
                or chains[lanes[k]].length - chains[lanes[k]].s_of(lanes[k], lane_pos[k]) > 20.0
            ]
        if not cand:
            continue
        picks = rng.choice(cand, size=min(st.egos_per_sample, len(cand)), replace=False)
        for k in picks:
            if len(out) >= want:
                break
            out.append(
                _make_scene(
                    k, ids, poses, lanes, lane_pos, speeds, chains, widths, net, st, rng, run_seed, t, dr
                )
            )
    return out


def _make_scene(
    k: int,
    ids: list[str],
    poses: NDArray[np.float64],
    lanes: list[str],
    lane_pos: NDArray[np.float64],
    speeds: NDArray[np.float64],
    chains: dict[str, LaneChain],
    widths: dict[str, float],
    net: str,
    st: SceneSettings,
    rng: np.random.Generator,
    run_seed: int,
    t: float,
    dr: np.random.Generator,
) -> dict[str, Any]:
    from cosim.render.renderer import vehicle_rgb

    chain = chains[lanes[k]]
    ego = poses[k]
    s_front = chain.s_of(lanes[k], lane_pos[k])
    # Domain randomisation, all from the second stream: weather, lead family, size, livery, occluder.
    w_kind = _pick(st.weather_mix, dr)
    w_int = INTENSITY_STEP * round(float(dr.uniform(*st.intensity_range)) / INTENSITY_STEP)
    lead_kind = _pick(st.lead_mix, dr)
    lead_size = (
        LEAD_SIZE_M
        if lead_kind == "paper"
        else tuple(float(dr.uniform(lo, hi)) for lo, hi in LEAD_SIZE_RANGES_M[lead_kind])
    )
    lead_rgb = (
        np.full(3, np.nan)
        if lead_kind == "paper" or dr.random() < 0.15
        else np.array(vehicle_rgb(f"livery{int(dr.integers(1 << 30))}"))
    )
    occlude = bool(dr.random() < st.occluder_fraction)
    has_lead = bool(rng.random() >= st.free_fraction)
    d_max = _max_visible_headway(chain, s_front, ego, st, lead_size[0]) if chain.closed else st.range_m
    if not chain.closed:  # an open lane (grid): the lead stays on it, before the junction
        d_max = min(d_max, chain.length - s_front - lead_size[0] - 0.5)
    d = float(rng.uniform(st.min_headway_m, max(d_max, st.min_headway_m + 1e-3))) if has_lead else st.range_m
    lead = np.full(6, np.nan)
    if has_lead:
        lx, ly, lyaw = chain.pose_at(s_front + d + 0.5 * lead_size[0])
        lead[:] = (lx, ly, lyaw, *lead_size)
    # Keep the others ahead of the ego within view, minus those in its lane up to the lead (or up to range_m).
    keep = []
    others_mask = np.ones(len(ids), dtype=bool)
    others_mask[k] = False
    rel = poses[:, :2] - ego[:2]
    fwd = rel @ np.array([math.cos(ego[2]), math.sin(ego[2])])
    dist = np.linalg.norm(rel, axis=1)
    near = others_mask & (dist < st.view_m) & (fwd > -0.5 * ego[3])
    idx = np.nonzero(near)[0]
    if len(idx):
        s_o, lat = chain.project(poses[idx, :2])
        ds = s_o - s_front
        if chain.closed:
            ds = ds % chain.length
        half_lane = 0.5 * widths[lanes[k]]
        in_lane = lat < half_lane + 0.5 * poses[idx, 4] - 0.3
        clear_to = d + lead_size[0] + 2.0 if has_lead else st.range_m + 5.0
        blocked = in_lane & (ds + 0.5 * poses[idx, 3] > -ego[3]) & (ds - 0.5 * poses[idx, 3] < clear_to)
        if not chain.closed:
            # Past the end of an open lane (a grid junction) the projection says nothing: clear the corridor
            # straight ahead too, so that nothing the camera sees in line with the ego is closer than the label.
            lat_ego = rel[idx] @ np.array([-math.sin(ego[2]), math.cos(ego[2])])
            corridor = np.abs(lat_ego) < half_lane + 0.5 * poses[idx, 4]
            blocked |= corridor & (fwd[idx] > 0.0) & (fwd[idx] - 0.5 * poses[idx, 3] < clear_to)
        keep = [int(i) for i, b in zip(idx, blocked) if not b]
    others = poses[keep].copy()
    others_vid = [ids[i] for i in keep]
    if occlude and has_lead and d > 8.0:
        # A neighbour in the next lane (or on the shoulder of a one-lane road) between the ego and the lead.
        kind = _pick((("car", 0.6), ("van", 0.25), ("truck", 0.15)), dr)
        size = tuple(float(dr.uniform(lo, hi)) for lo, hi in LEAD_SIZE_RANGES_M[kind])
        s_occ = s_front + float(dr.uniform(0.2, 0.9)) * d + 0.5 * size[0]
        ox, oy, oyaw = chain.pose_at(s_occ)
        side = 1.0 if dr.random() < 0.5 else -1.0
        off = side * max(3.2, widths[lanes[k]])
        occ = np.array([ox - off * math.sin(oyaw), oy + off * math.cos(oyaw), oyaw, *size])
        gap = np.linalg.norm(others[:, :2] - occ[:2], axis=1) if len(others) else np.zeros(0)
        free = gap > 0.5 * (others[:, 3] + size[0]) + 1.0 if len(others) else np.zeros(0, dtype=bool)
        others = np.vstack([others[free], occ[None]])
        others_vid = [v for v, f in zip(others_vid, free) if f] + [f"occ{int(dr.integers(1 << 30))}"]
    order = np.argsort(np.linalg.norm(others[:, :2] - ego[:2], axis=1), kind="stable")[:MAX_OTHERS]
    return {
        "network": net,
        "seed": int(rng.integers(0, 2**31 - 1)),
        "run_seed": run_seed,
        "time_s": float(t),
        "ego_vid": ids[k],
        "ego": ego.copy(),
        "ego_speed_mps": float(speeds[k]),
        "has_lead": has_lead,
        "lead": lead,
        "headway_m": d,
        "others": others[order].reshape(-1, 6),
        "others_vid": [others_vid[i] for i in order],
        "weather_kind": w_kind,
        "weather_intensity": 0.0 if w_kind == "clear" else float(w_int),
        "lead_kind": lead_kind,
        "lead_rgb": lead_rgb if has_lead else np.full(3, np.nan),
    }


def _to_sceneset(rows: list[dict[str, Any]], st: SceneSettings, seed: int) -> SceneSet:
    n = len(rows)
    others = np.full((n, MAX_OTHERS, 6), np.nan)
    others_vid = np.full((n, MAX_OTHERS), "", dtype="<U32")
    others_n = np.zeros(n, dtype=np.int64)
    for i, r in enumerate(rows):
        m = len(r["others_vid"])
        others[i, :m] = r["others"]
        others_vid[i, :m] = r["others_vid"]
        others_n[i] = m
    return SceneSet(
        network=np.array([r["network"] for r in rows], dtype="<U24"),
        seed=np.array([r["seed"] for r in rows], dtype=np.int64),
        run_seed=np.array([r["run_seed"] for r in rows], dtype=np.int64),
        time_s=np.array([r["time_s"] for r in rows], dtype=np.float64),
        ego_vid=np.array([r["ego_vid"] for r in rows], dtype="<U32"),
        ego=np.array([r["ego"] for r in rows], dtype=np.float64).reshape(n, 6),
        ego_speed_mps=np.array([r["ego_speed_mps"] for r in rows], dtype=np.float64),
        has_lead=np.array([r["has_lead"] for r in rows], dtype=bool),
        lead=np.array([r["lead"] for r in rows], dtype=np.float64).reshape(n, 6),
        headway_m=np.array([r["headway_m"] for r in rows], dtype=np.float64),
        others=others,
        others_vid=others_vid,
        others_n=others_n,
        weather_kind=np.array([r["weather_kind"] for r in rows], dtype="<U10"),
        weather_intensity=np.array([r["weather_intensity"] for r in rows], dtype=np.float64),
        lead_kind=np.array([r["lead_kind"] for r in rows], dtype="<U8"),
        lead_rgb=np.array([r["lead_rgb"] for r in rows], dtype=np.float64).reshape(n, 3),
        settings=st,
        base_seed=seed,
    )


SPLITS = ("train", "cal", "test")
"""Standard split names; each is drawn from its own seed (independent, exchangeable draws)."""


def split_seed(seed: int, split: str) -> int:
    """The scene seed of a standard split for a base seed (train/cal/test never share SUMO runs)."""
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; valid: {SPLITS}")
    return 1000 * int(seed) + 1 + SPLITS.index(split)


def chunk_seed(s_seed: int, k: int) -> int:
    """Seed of chunk ``k`` of a split drawn in chunks (SceneSettings.split_chunk)."""
    return 100_000 + 1000 * int(s_seed) + int(k)


def concatenate(parts: Sequence[SceneSet], base_seed: int) -> SceneSet:
    """One SceneSet from several drawn with the same settings (rows in order)."""
    if not parts:
        raise ValueError("concatenate: no scene sets")
    arrays = {k: np.concatenate([getattr(p, k) for p in parts]) for k in _ARRAY_FIELDS}
    return SceneSet(**arrays, settings=parts[0].settings, base_seed=base_seed)


def _draw_chunk(job: tuple[int, int, SceneSettings]) -> SceneSet:
    n, seed, st = job
    return generate_scenes(n, seed, st)


def standard_splits(
    sizes: dict[str, int],
    seed: int,
    settings: SceneSettings | None = None,
    cache_dir: str | Path | None = None,
    workers: int = 1,
) -> dict[str, SceneSet]:
    """Scene sets for the splits in ``sizes`` (e.g. a TrainProfile's n_train/n_cal/n_test).

    With ``cache_dir`` a split already saved there (same size, seed and settings) is loaded instead of redrawn.
    With ``settings.split_chunk`` the chunks of every split are drawn by ``workers`` spawned processes (one SUMO
    each); the records are the same for any number of workers.
    """
    out: dict[str, SceneSet] = {}
    st = SceneSettings() if settings is None else settings
    todo: dict[str, int] = {}
    for split, n in sizes.items():
        s_seed = split_seed(seed, split)
        cached = None if cache_dir is None else Path(cache_dir) / f"scenes_{split}.npz"
        if cached is not None and cached.is_file():
            sc = SceneSet.load(cached)
            if len(sc) == n and sc.base_seed == s_seed and sc.settings == st:
                out[split] = sc
                continue
        todo[split] = n
    if st.split_chunk > 0 and todo:
        jobs = [
            (min(st.split_chunk, n - k * st.split_chunk), chunk_seed(split_seed(seed, split), k), st)
            for split, n in todo.items()
            for k in range(math.ceil(n / st.split_chunk))
        ]
        if workers > 1:
            import multiprocessing as mp

            with mp.get_context("spawn").Pool(min(workers, len(jobs))) as pool:
                parts = pool.map(_draw_chunk, jobs, chunksize=1)
        else:
            parts = [_draw_chunk(j) for j in jobs]
        pos = 0
        for split, n in todo.items():
            k = math.ceil(n / st.split_chunk)
            out[split] = concatenate(parts[pos : pos + k], split_seed(seed, split))
            pos += k
    else:
        for split, n in todo.items():
            out[split] = generate_scenes(n, split_seed(seed, split), st)
    for split in todo:
        if cache_dir is not None:
            cached = Path(cache_dir) / f"scenes_{split}.npz"
            cached.parent.mkdir(parents=True, exist_ok=True)
            out[split].save(cached)
    return {split: out[split] for split in sizes}


def _render_chunk(job: tuple[str, int, int, Any]) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
    path, lo, hi, camera = job
    return SceneSet.load(path).subset(slice(lo, hi)).render(camera=camera)


def render_parallel(
    scenes: SceneSet,
    camera: Any = None,
    workers: int = 1,
    work_dir: str | Path | None = None,
    chunk: int = 1000,
) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
    """``scenes.render(camera=camera)`` (each scene's own weather) by ``workers`` spawned processes; same images."""
    if workers <= 1 or len(scenes) <= chunk:
        return scenes.render(camera=camera)
    import multiprocessing as mp

    with tempfile.TemporaryDirectory(dir=work_dir, prefix="render_") as tmp:
        path = scenes.save(Path(tmp) / "scenes.npz")
        cam = camera if camera is None or isinstance(camera, dict) else dataclasses.asdict(camera)
        jobs = [(str(path), lo, min(lo + chunk, len(scenes)), cam) for lo in range(0, len(scenes), chunk)]
        with mp.get_context("spawn").Pool(min(workers, len(jobs))) as pool:
            parts = pool.map(_render_chunk, jobs, chunksize=1)
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
