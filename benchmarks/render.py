"""Stereo renderer benchmark: ms per stereo pair (median, p90) per weather on ONE core, against a naive peer.

Peers, measured in the same run so the ratio is independent of the machine's load: (1) this renderer's own
pipeline at twice the resolution with hard-edged fills, area-downsampled (2x supersampling, the usual way to get
sub-pixel edges, which the anti-aliased fixed-point fill replaces); (2) a naive 2x supersampler that projects every
polygon on its own through ``cosim.render.camera``. The mean absolute difference between the renderer's and each
peer's image is printed as a cross-check that they draw the same scene.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/render.py [--pairs 400] [--save-frames docs/frames]

Traffic scale: the same egos of a 50-car platoon rendered one at a time (`render`) and a chunk of egos at a time
(`render_many`, the loop's way with many egos: the road and vehicle geometry of the chunk in shared numpy calls),
interleaved in the same run; the frames are identical (checked).
"""

from __future__ import annotations

import os
import sys

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before numpy: measure one core
# Run as a script, Python puts benchmarks/ first on sys.path, where benchmarks/perception.py would shadow the
# perception package that cosim imports (cosim.render reads perception.registry).
if sys.path and os.path.abspath(sys.path[0] or ".") == os.path.dirname(os.path.abspath(__file__)):
    del sys.path[0]

import argparse
import math
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec
from cosim.render import camera as cam_mod
from cosim.render.renderer import (
    _AMBIENT,
    _DIFFUSE,
    _FACE_IDX,
    _LIGHT_IDX,
    _SUN,
    _TEMPLATE_STD,
    _WINDOW_IDX,
    _clip_near,
)

HIGHWAY = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "networks" / "highway.net.xml"
LANE_Y = {0: -8.75, 1: -5.25, 2: -1.75}  # lane centre lines of the highway network (lane 0 rightmost)


def highway_scene(frame: int) -> tuple[VehiclePose, list[VehiclePose]]:
    """Ego in the middle lane at 25 m/s with a lead 18-30 m ahead and 8 vehicles around, moving per frame."""
    t = 0.1 * frame
    x = 200.0 + 25.0 * t
    ego = VehiclePose("ego", x, LANE_Y[1], 0.0)
    headway = 24.0 + 6.0 * math.sin(0.3 * t)
    others = [VehiclePose("lead", x + 2.4 + headway + 2.4, LANE_Y[1], 0.0, is_lead=True)]
    traffic = [
        ("car_a", 12.0, 2, 26.0),
        ("car_b", 45.0, 2, 24.0),
        ("truck_c", 30.0, 0, 22.0),
        ("car_d", 70.0, 0, 23.0),
        ("car_e", 95.0, 1, 25.0),
        ("car_f", -15.0, 2, 27.0),
        ("car_g", 130.0, 2, 26.0),
        ("car_h", 4.0, 0, 25.0),
    ]
    for vid, dx, lane, speed in traffic:
        size = (12.0, 2.5, 3.6) if vid.startswith("truck") else (4.6, 1.8, 1.5)
        pos = x + dx + (speed - 25.0) * t
        others.append(VehiclePose(vid, pos, LANE_Y[lane], 0.0, *size))
    return ego, others


def platoon_scenes(n: int, frame: int) -> list[tuple[VehiclePose, list[VehiclePose]]]:
    """``n`` egos 35 m apart in the middle lane behind a lead, moving per frame: each ego's scene is every
    other vehicle within 250 m (what `SumoSession.scene` hands the loop)."""
    x0 = 200.0 + 18.0 * 0.1 * frame
    cars = [VehiclePose(f"ego{i}", x0 + 35.0 * (n - 1 - i), LANE_Y[1], 0.0) for i in range(n)]
    lead = VehiclePose("lead", x0 + 35.0 * n, LANE_Y[1], 0.0, is_lead=True)
    out = []
    for i, ego in enumerate(cars):
        ahead = cars[i - 1] if i else lead
        near = [
            VehiclePose(p.vid, p.x, p.y, p.yaw_rad, is_lead=p.vid == ahead.vid)
            for p in [*cars, lead]
            if p.vid != ego.vid and abs(p.x - ego.x) <= 250.0
        ]
        out.append((ego, near))
    return out


def time_platoon(r: StereoRenderer, n: int, chunk: int, reps: int) -> tuple[float, float]:
    """ms per stereo pair (medians over ``reps`` frames) of ``n`` platoon egos one at a time and ``chunk`` at a
    time, interleaved; raises if any frame differs."""
    one, many = [], []
    for k in range(reps + 2):
        scenes = platoon_scenes(n, k)
        t0 = time.perf_counter()
        singles = [r.render(e, o, seed=i, frame=k) for i, (e, o) in enumerate(scenes)]
        t1 = time.perf_counter()
        batched = []
        for c in range(0, n, chunk):
            part = scenes[c : c + chunk]
            batched += r.render_many(
                [e for e, _ in part], [o for _, o in part], list(range(c, c + len(part))), k
            )
        t2 = time.perf_counter()
        if any(
            not np.array_equal(a[0], b[0]) or not np.array_equal(a[1], b[1]) for a, b in zip(singles, batched)
        ):
            raise AssertionError("render_many drew other frames than render")
        if k >= 2:  # warm-up frames
            one.append((t1 - t0) * 1e3 / n)
            many.append((t2 - t1) * 1e3 / n)
    return float(np.median(one)), float(np.median(many))


def ring_scene(frame: int) -> tuple[VehiclePose, list[VehiclePose]]:
    """Ego and 5 vehicles on the 47.75 m ring road (the curvature case)."""
    radius = 47.75
    th = 0.02 * frame
    ego = VehiclePose("ego", radius * math.cos(th), radius * math.sin(th), th + math.pi / 2)
    others = []
    for i, gap in enumerate((22.0, 45.0, 70.0, 95.0, 250.0)):
        phi = th + (4.8 + gap) / radius
        others.append(
            VehiclePose(
                f"v{i}", radius * math.cos(phi), radius * math.sin(phi), phi + math.pi / 2, is_lead=i == 0
            )
        )
    return ego, others


class NaiveSupersampledRenderer:
    """The peer: per-polygon projection with the camera module, LINE_8 fill at 2x, INTER_AREA downsample."""

    def __init__(self, camera: CameraSpec, road: RoadGeometry, reference: StereoRenderer) -> None:
        self.camera = camera
        self.road = road
        self.ref = reference
        k = cam_mod.intrinsics(camera)
        self.f2 = 2.0 * k[0, 0]
        self.c2 = (2.0 * camera.cx_px + 0.5, 2.0 * camera.cy_px + 0.5)  # pixel-centre convention at 2x
        self.bg2 = [
            cv2.resize(b, None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST)
            for b in reference.effect.background
        ]

    def _poly(self, pts_cam: NDArray[np.float64]) -> NDArray[np.int32] | None:
        clipped = _clip_near(pts_cam, self.camera.near_m)
        if len(clipped) < 3:
            return None
        p = np.array(clipped)
        u = self.c2[0] + self.f2 * p[:, 0] / p[:, 2]
        v = self.c2[1] + self.f2 * p[:, 1] / p[:, 2]
        return np.rint(np.stack([u, v], axis=1) * 16).astype(np.int32)

    def render(
        self, ego: VehiclePose, others: Sequence[VehiclePose]
    ) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        cam = self.camera
        origin = np.array(cam_mod.rig_origin(cam, ego)[:2])
        out = []
        for side_i, side in enumerate(("left", "right")):
            img = self.bg2[side_i].copy()
            for quads, rgb in (
                (self.road.surface_quads, self.ref._road_rgb),
                (self.road.marking_quads, self.ref._marking_rgb),
            ):
                near = np.flatnonzero(np.hypot(*(quads.mean(axis=1) - origin).T) < cam.far_m)
                for q in quads[near]:
                    poly = self._poly(cam_mod.world_to_camera(q, cam, ego, side))
                    if poly is not None:
                        cv2.fillPoly(img, [poly], rgb, cv2.LINE_8, 4)
            order = sorted(others, key=lambda p: -math.hypot(p.x - origin[0], p.y - origin[1]))
            for pose in order:
                c, s = math.cos(pose.yaw_rad), math.sin(pose.yaw_rad)
                local = _TEMPLATE_STD * np.array([pose.length_m, pose.width_m, pose.height_m])
                world = np.stack(
                    [
                        pose.x + local[:, 0] * c - local[:, 1] * s,
                        pose.y + local[:, 0] * s + local[:, 1] * c,
                        local[:, 2],
                    ],
                    axis=1,
                )
                pts = cam_mod.world_to_camera(world, cam, ego, side)
                if pts[:, 2].max() <= cam.near_m:
                    continue
                cam_pos = cam_mod.camera_centres(cam, ego)[side_i]
                dx, dy = cam_pos[0] - pose.x, cam_pos[1] - pose.y
                lx, ly = dx * c + dy * s, -dx * s + dy * c
                sees = [
                    lx < -pose.length_m / 2,
                    lx > pose.length_m / 2,
                    ly > pose.width_m / 2,
                    ly < -pose.width_m / 2,
                ]
                sees.append(cam.mount_height_m > pose.height_m)
                body = self.ref._colour(pose)
                sun = c * _SUN[0] + s * _SUN[1]
                ndot = (-sun, sun, -s * _SUN[0] + c * _SUN[1], s * _SUN[0] - c * _SUN[1], _SUN[2])
                for fi, idx in enumerate(_FACE_IDX):
                    if sees[fi] and (poly := self._poly(pts[idx])) is not None:
                        rgb = tuple(body * (_AMBIENT + _DIFFUSE * max(ndot[fi], 0.0)))
                        cv2.fillPoly(img, [poly], rgb, cv2.LINE_8, 4)
                if sees[0]:
                    for idx, rgb in (
                        (_WINDOW_IDX, (28, 33, 44)),
                        (_LIGHT_IDX[0], (190, 24, 24)),
                        (_LIGHT_IDX[1], (190, 24, 24)),
                    ):
                        if (poly := self._poly(pts[idx])) is not None:
                            cv2.fillPoly(img, [poly], rgb, cv2.LINE_8, 4)
            out.append(cv2.resize(img, (cam.width_px, cam.height_px), interpolation=cv2.INTER_AREA))
        return out[0], out[1]


class SupersampledRenderer(StereoRenderer):
    """The fair peer: this renderer's own pipeline at 2x resolution, hard-edged fills, INTER_AREA downsample."""

    _edge_line_type = cv2.LINE_8

    def __init__(self, camera: CameraSpec, road: RoadGeometry, weather: WeatherSpec) -> None:
        self.out_size = (camera.width_px, camera.height_px)
        big = CameraSpec(
            width_px=2 * camera.width_px,
            height_px=2 * camera.height_px,
            hfov_deg=camera.hfov_deg,
            baseline_m=camera.baseline_m,
            mount_height_m=camera.mount_height_m,
            mount_forward_m=camera.mount_forward_m,
            near_m=camera.near_m,
            far_m=camera.far_m,
        )
        super().__init__(big, road, weather)

    def render(  # type: ignore[override]
        self, ego: VehiclePose, others: Sequence[VehiclePose], seed: int = 0, frame: int = 0
    ) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        left, right = super().render(ego, others, seed, frame)
        return (
            cv2.resize(left, self.out_size, interpolation=cv2.INTER_AREA),
            cv2.resize(right, self.out_size, interpolation=cv2.INTER_AREA),
        )


def time_pairs(fn: Callable[[int], object], pairs: int) -> NDArray[np.float64]:
    """Wall time in ms of fn(frame) for frames 0..pairs-1 after a short warm-up."""
    for i in range(20):
        fn(i)
    t = np.empty(pairs)
    for i in range(pairs):
        t0 = time.perf_counter()
        fn(i)
        t[i] = time.perf_counter() - t0
    return 1e3 * t


def save_frames(out_dir: Path, road: RoadGeometry, camera: CameraSpec) -> list[Path]:
    """One clear, rain and night frame of the highway scene: left | right, native size and 4x enlarged."""
    out_dir.mkdir(parents=True, exist_ok=True)
    ego, others = highway_scene(30)
    paths = []
    for kind in ("clear", "rain", "night"):
        left, right = StereoRenderer(camera, road, WeatherSpec(kind, 0.7)).render(
            ego, others, seed=0, frame=30
        )
        gap = np.zeros((camera.height_px, 2, 3), dtype=np.uint8)
        pair = np.concatenate([left, gap, right], axis=1)
        for name, img in (
            (f"{kind}.png", pair),
            (f"{kind}_x4.png", cv2.resize(pair, None, fx=4, fy=4, interpolation=cv2.INTER_NEAREST)),
        ):
            path = out_dir / name
            cv2.imwrite(str(path), img[:, :, ::-1])  # RGB -> BGR for imwrite
            paths.append(path)
    return paths


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--pairs", type=int, default=400, help="stereo pairs timed per case (default 400)")
    parser.add_argument(
        "--save-frames", type=Path, default=None, help="also write clear/rain/night PNGs here"
    )
    args = parser.parse_args(argv)
    cv2.setNumThreads(1)
    camera = CameraSpec()
    highway = RoadGeometry.from_net_file(HIGHWAY) if HIGHWAY.is_file() else RoadGeometry.straight(5000.0, 3)
    ring = RoadGeometry.ring(47.75)
    print(
        f"camera {camera.width_px}x{camera.height_px}, hfov {camera.hfov_deg} deg, baseline {camera.baseline_m} m;"
    )
    print(
        f"highway: {len(highway.surface_quads)} surface + {len(highway.marking_quads)} marking pieces; 9 vehicles"
    )
    print(f"{'case':<26}{'median ms':>10}{'p90 ms':>9}{'vs peer':>9}")
    ref = StereoRenderer(camera, highway, WeatherSpec("clear"))
    ssaa = SupersampledRenderer(camera, highway, WeatherSpec("clear"))
    naive = NaiveSupersampledRenderer(camera, highway, ref)
    t_ssaa = time_pairs(lambda i: ssaa.render(*highway_scene(i)), args.pairs)
    t_naive = time_pairs(lambda i: naive.render(*highway_scene(i)), max(args.pairs // 8, 30))
    peer_med = float(np.median(t_ssaa))

    def row(name: str, t: NDArray[np.float64]) -> None:
        med = float(np.median(t))
        print(f"{name:<26}{med:>10.3f}{np.percentile(t, 90):>9.3f}{peer_med / med:>8.2f}x")

    for kind in ("clear", "rain", "night"):
        r = StereoRenderer(camera, highway, WeatherSpec(kind, 0.7))
        row(
            f"highway {kind}",
            time_pairs(lambda i, r=r: r.render(*highway_scene(i), seed=0, frame=i), args.pairs),
        )
    rr = StereoRenderer(camera, ring, WeatherSpec("clear"))
    row("ring clear", time_pairs(lambda i: rr.render(*ring_scene(i), seed=0, frame=i), args.pairs))
    row("peer: 2x SSAA, same code", t_ssaa)
    row("peer: 2x SSAA, naive", t_naive)
    print("(vs peer: median of the same-code 2x SSAA peer on the highway clear scene / median of the case)")
    ego, others = highway_scene(7)
    a = ref.render(ego, others)[0].astype(float)
    for name, peer in (("same-code SSAA", ssaa), ("naive SSAA", naive)):
        b = peer.render(ego, others)[0].astype(float)
        print(f"cross-check, clear left image: mean |renderer - {name}| = {np.abs(a - b).mean():.2f} / 255")
    print("target: <= 1 ms per clear pair on one core")
    for kind in ("clear", "night"):
        r = StereoRenderer(camera, highway, WeatherSpec(kind, 0.7))
        t_one, t_many = time_platoon(r, 50, 10, max(args.pairs // 50, 8))
        print(
            f"50-ego platoon, {kind}: {t_one:.3f} ms per pair one ego at a time, {t_many:.3f} in chunks of 10 "
            f"(render_many): {t_one / t_many:.2f}x"
        )
    if args.save_frames is not None:
        for p in save_frames(args.save_frames, highway, camera):
            print(f"wrote {p}")


if __name__ == "__main__":
    main()
