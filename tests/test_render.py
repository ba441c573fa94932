"""Stereo renderer: geometry against the pinhole model, clipping, painter's order, weather determinism."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec
from cosim.render import camera as cam_mod
from cosim.render.renderer import LEAD_RGB, vehicle_rgb

NETWORKS = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "networks"
CAM = CameraSpec()
F = cam_mod.focal_px(CAM)
EMPTY = RoadGeometry.from_lanes([])
EGO = VehiclePose("ego", 0.0, 0.0, 0.0)  # front bumper at x = 2.4, the rig origin


def lead_at(headway_m: float, lateral_m: float = 0.0, **kw: object) -> VehiclePose:
    """A lead whose rear bumper is headway_m ahead of the ego's front bumper (EGO)."""
    length = float(kw.pop("length_m", 4.8))  # type: ignore[arg-type]
    return VehiclePose(
        "lead", 2.4 + headway_m + 0.5 * length, lateral_m, 0.0, length_m=length, is_lead=True, **kw
    )  # type: ignore[arg-type]


def coverage(img: np.ndarray, bg: np.ndarray) -> np.ndarray:
    """Per-pixel coverage estimate of drawn geometry over the background (0..1, AA edges fractional)."""
    diff = np.abs(img.astype(np.float64) - bg.astype(np.float64)).sum(axis=2)
    return np.clip(diff / 60.0, 0.0, 1.0)


def row_centroid(img: np.ndarray, bg: np.ndarray, row: int) -> float:
    """Sub-pixel centre of a uniformly coloured span in one row: linear alpha against the background, weighted."""
    r, b = img[row].astype(np.float64), bg[row].astype(np.float64)
    diff = np.abs(r - b).sum(axis=1)
    i = int(np.argmax(diff))
    face = r[i] - b[i]  # the fully covered colour difference
    alpha = np.clip(((r - b) @ face) / (face @ face), 0.0, 1.0)
    return float((alpha * np.arange(len(alpha))).sum() / alpha.sum())


def body_row(headway_m: float) -> int:
    """An image row through the lead's plain body (between the tail lights and the ground)."""
    return int(round(CAM.cy_px + F * 0.95 / headway_m))


@pytest.fixture(scope="module")
def clear() -> StereoRenderer:
    return StereoRenderer(CAM, EMPTY, WeatherSpec("clear"))


# ---------------------------------------------------------------------------------------------- camera model
def test_intrinsics_and_disparity_helpers() -> None:
    k = cam_mod.intrinsics(CAM)
    assert k[0, 0] == pytest.approx(64.0 / math.tan(math.radians(22.5)))
    assert (k[0, 2], k[1, 2]) == (63.5, 31.5)
    z = np.array([2.0, 10.0, 60.0])
    d = cam_mod.disparity_px(z, CAM)
    np.testing.assert_allclose(d, F * CAM.baseline_m / z)
    np.testing.assert_allclose(cam_mod.depth_from_disparity_m(d, CAM), z)


def test_world_to_camera_and_projection() -> None:
    ego = VehiclePose("ego", 10.0, 5.0, math.pi / 2)  # heading north: front bumper at (10, 7.4)
    centres = cam_mod.camera_centres(CAM, ego)
    np.testing.assert_allclose(centres, [[9.4, 7.4, 1.3], [10.6, 7.4, 1.3]])
    # 20 m ahead of the rig, 2 m to the ego's right (east), on the ground.
    p = np.array([12.0, 27.4, 0.0])
    left = cam_mod.world_to_camera(p, CAM, ego, "left")
    right = cam_mod.world_to_camera(p, CAM, ego, "right")
    np.testing.assert_allclose(left, [2.6, 1.3, 20.0], atol=1e-12)
    np.testing.assert_allclose(right, [1.4, 1.3, 20.0], atol=1e-12)
    uv_l, uv_r = cam_mod.project(left, CAM), cam_mod.project(right, CAM)
    assert uv_l[0] - uv_r[0] == pytest.approx(float(cam_mod.disparity_px(20.0, CAM)))
    assert uv_l[1] == pytest.approx(31.5 + F * 1.3 / 20.0)
    with pytest.raises(ValueError, match="Z > 0"):
        cam_mod.project([0.0, 0.0, -1.0], CAM)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"hfov_deg": 0.0}, "hfov_deg"),
        ({"width_px": 4}, "width_px"),
        ({"baseline_m": -1.0}, "baseline_m"),
        ({"near_m": 0.5, "far_m": 0.4}, "far_m"),
    ],
)
def test_camera_spec_validation(kwargs: dict[str, float], match: str) -> None:
    with pytest.raises(ValueError, match=match):
        CameraSpec(**kwargs)  # type: ignore[arg-type]


def test_weather_and_renderer_validation() -> None:
    with pytest.raises(ValueError, match="kind"):
        WeatherSpec("hail")
    with pytest.raises(ValueError, match="intensity"):
        WeatherSpec("rain", 1.5)
    with pytest.raises(ValueError, match="lead_style"):
        StereoRenderer(CAM, EMPTY, WeatherSpec(), lead_style="shiny")
    r = StereoRenderer(CAM, EMPTY)
    with pytest.raises(ValueError, match="seed"):
        r.render(EGO, [], seed=-1)
    with pytest.raises(ValueError, match="length_m"):
        VehiclePose("x", 0.0, 0.0, 0.0, length_m=0.0)


# ------------------------------------------------------------------------------------ geometry of the lead
@pytest.mark.parametrize("headway_m", [6.0, 12.0, 25.0, 40.0, 60.0])
def test_lead_rear_face_lands_at_pinhole_projection(clear: StereoRenderer, headway_m: float) -> None:
    lead = lead_at(headway_m)
    left, right = clear.render(EGO, [lead])
    bg = clear.effect.background
    z = headway_m  # the rear face's depth from the rig (mounted at the front bumper)
    half_w, top, bottom = 0.9, CAM.mount_height_m - lead.height_m, CAM.mount_height_m
    for img, bgi, shift in ((left, bg[0], 0.6), (right, bg[1], -0.6)):
        cov = coverage(img, bgi)
        u_centre = row_centroid(img, bgi, body_row(z))
        assert u_centre == pytest.approx(CAM.cx_px + F * shift / z, abs=0.15), "rear-face centre column"
        # Edges: cv2's anti-aliased edge is about 1.4 px wide, centred on the true edge, so the first/last touched
        # pixel lies within 1.5 px of the projected edge and the touched span is centred on the face.
        touched_rows = np.flatnonzero(cov.any(axis=1))
        touched_cols = np.flatnonzero(cov.any(axis=0))
        v_top, v_bottom = CAM.cy_px + F * top / z, CAM.cy_px + F * bottom / z
        u_left, u_right = CAM.cx_px + F * (shift - half_w) / z, CAM.cx_px + F * (shift + half_w) / z
        assert touched_rows[0] == pytest.approx(v_top, abs=1.5)
        assert touched_rows[-1] == pytest.approx(min(v_bottom, CAM.height_px - 1), abs=1.5)
        assert touched_cols[0] == pytest.approx(u_left, abs=1.5)
        assert touched_cols[-1] == pytest.approx(u_right, abs=1.5)
        v_centre = 0.5 * (touched_rows[0] + touched_rows[-1])
        if v_bottom < CAM.height_px - 1:
            assert v_centre == pytest.approx(0.5 * (v_top + v_bottom), abs=0.75), "rear-face centre row"


@pytest.mark.parametrize("headway_m", [5.0, 10.0, 20.0, 35.0, 60.0, 75.0])
def test_stereo_disparity_is_f_b_over_z(clear: StereoRenderer, headway_m: float) -> None:
    left, right = clear.render(EGO, [lead_at(headway_m, lateral_m=0.0)])
    bg = clear.effect.background
    centres = [row_centroid(img, bgi, body_row(headway_m)) for img, bgi in ((left, bg[0]), (right, bg[1]))]
    expect = float(cam_mod.disparity_px(headway_m, CAM))
    assert centres[0] - centres[1] == pytest.approx(expect, abs=0.15)


def test_farther_lead_covers_fewer_pixels(clear: StereoRenderer) -> None:
    bg = clear.effect.background[0]
    masses, counts = [], []
    for d in np.linspace(3.0, 90.0, 30):
        left, _ = clear.render(EGO, [lead_at(float(d))])
        cov = coverage(left, bg)
        masses.append(cov.sum())
        counts.append(int((cov > 0).sum()))
    assert np.all(np.diff(masses) < 0), "anti-aliased coverage must shrink strictly with distance"
    assert np.all(np.diff(counts) <= 0)
    # Sub-pixel: moving the lead by 0.5 m at 60 m still changes the image (no pixel snapping).
    a, _ = clear.render(EGO, [lead_at(60.0)])
    b, _ = clear.render(EGO, [lead_at(60.5)])
    assert np.any(a != b)


def test_lead_appearance_fixed_and_unseen_style_differs() -> None:
    train = StereoRenderer(CAM, EMPTY)
    unseen = StereoRenderer(CAM, EMPTY, lead_style="unseen")
    a, _ = train.render(EGO, [VehiclePose("car_7", 32.2, 0.0, 0.0, is_lead=True)])
    b, _ = train.render(EGO, [VehiclePose("other_id", 32.2, 0.0, 0.0, is_lead=True)])
    np.testing.assert_array_equal(a, b)  # the lead's look does not depend on its id
    u, _ = unseen.render(EGO, [VehiclePose("car_7", 32.2, 0.0, 0.0, is_lead=True)])
    assert np.abs(u.astype(int) - a.astype(int)).sum(axis=2).astype(bool).sum() > 20
    # The training lead's body colour appears (shaded) in the rear face; others get hash colours, never it.
    rear = a[37:39, 64:70].reshape(-1, 3).astype(float)  # plain body below the tail lights
    ratio = rear.mean(axis=0) / np.array(LEAD_RGB)
    assert np.ptp(ratio) < 0.05, "rear face is a shade of the lead colour"
    assert vehicle_rgb("car_7") == vehicle_rgb("car_7")
    assert len({vehicle_rgb(f"veh{i}") for i in range(40)}) > 5
    assert all(vehicle_rgb(f"veh{i}") != LEAD_RGB for i in range(40))


def test_painters_order_near_car_hides_far_car(clear: StereoRenderer) -> None:
    near = VehiclePose("near", 2.4 + 10 + 2.4, 0.0, 0.0)
    far = VehiclePose("far", 2.4 + 30 + 2.4, 0.0, 0.0)
    both_a, _ = clear.render(EGO, [near, far])
    both_b, _ = clear.render(EGO, [far, near])
    only_near, _ = clear.render(EGO, [near])
    np.testing.assert_array_equal(both_a, both_b)  # order of the input list does not matter
    np.testing.assert_array_equal(both_a, only_near)  # the far car lies wholly behind the near one


# --------------------------------------------------------------------------------------- near-plane clipping
def test_vehicle_behind_camera_draws_nothing(clear: StereoRenderer) -> None:
    empty, _ = clear.render(EGO, [])
    behind = [VehiclePose("b1", -10.0, 0.0, 0.0), VehiclePose("b2", -3.0, 3.5, 0.0, 12.0, 2.5, 3.5)]
    left, right = clear.render(EGO, behind)
    np.testing.assert_array_equal(left, empty)


@pytest.mark.parametrize(
    "pose",
    [
        VehiclePose(
            "beside", 2.4 + 3.0, 3.5, 0.0, 12.0, 2.5, 3.5
        ),  # a truck alongside on the left, from behind
        VehiclePose("truck", 2.4 + 1.0, -3.4, 0.05, 12.0, 2.5, 1.0),  # low, long, top face visible
        VehiclePose("crossing", 2.4 + 1.0, 0.0, math.pi / 2, 4.8, 1.8, 1.5),  # across the road, at the bumper
        VehiclePose("inside", 2.4, 0.0, 0.0),  # overlapping the ego (a collision): camera inside the box
    ],
)
def test_vehicle_straddling_near_plane_renders_sanely(clear: StereoRenderer, pose: VehiclePose) -> None:
    empty, _ = clear.render(EGO, [])
    left, right = clear.render(EGO, [pose])
    for img in (left, right):
        changed = np.abs(img.astype(int) - empty.astype(int)).sum(axis=2) > 0
        assert changed.mean() < 0.75, "a clipped vehicle must not cover the image"
    if pose.vid == "beside":
        changed = np.abs(left.astype(int) - empty.astype(int)).sum(axis=2) > 0
        assert changed.any() and not changed[:, 64:].any(), "a car on the left only covers the left side"


# ------------------------------------------------------------------------------------------------ the road
def test_straight_road_edges_follow_pinhole_model() -> None:
    road = RoadGeometry.straight(length_m=500.0, n_lanes=3, origin=(-100.0, 0.0))  # y in [-10.5, 0]
    r = StereoRenderer(CAM, road)
    ego = VehiclePose("ego", 0.0, -5.25, 0.0)  # centre lane
    left, _ = r.render(ego, [])
    ground = r.effect.background[0]
    for v in (36, 40, 48, 52):
        changed = np.flatnonzero(np.abs(left[v].astype(int) - ground[v].astype(int)).sum(axis=1) > 0)
        # Road from y = 0 (5.25 m left of the ego) to y = -10.5 (5.25 m right), plus the 0.15 m edge lines;
        # a ground line at lateral X crosses pixel row v's lower edge (v + 1/2) at u = cx + X (v + 1/2 - cy) / h.
        x_left, x_right = -5.25 - 0.075 + 0.6, 5.25 + 0.075 + 0.6  # left camera: rig X + b/2
        u_left = CAM.cx_px + x_left * (v + 0.5 - CAM.cy_px) / CAM.mount_height_m
        u_right = CAM.cx_px + x_right * (v + 0.5 - CAM.cy_px) / CAM.mount_height_m
        # The anti-aliased edge is dilated ~0.7 px perpendicular to the line: more along a row for shallow lines.
        tol_l = 0.5 + math.hypot(1.0, x_left / CAM.mount_height_m)
        tol_r = 0.5 + math.hypot(1.0, x_right / CAM.mount_height_m)
        assert changed.min() == pytest.approx(max(u_left, 0.0), abs=tol_l)
        assert changed.max() == pytest.approx(min(u_right, CAM.width_px - 1), abs=tol_r)


def test_road_geometry_from_sumo_highway() -> None:
    net = NETWORKS / "highway.net.xml"
    if not net.is_file():
        pytest.skip("sumo_scenarios/networks/highway.net.xml not built")
    road = RoadGeometry.from_net_file(net)
    centres = road.marking_quads.mean(axis=1)
    lengths = np.linalg.norm(road.marking_quads[:, 1] - road.marking_quads[:, 0], axis=1)
    ys = np.round(centres[:, 1], 2)
    # Solid edges at the outer boundaries, dashes (3 m, possibly cut at a shape point) between the three lanes.
    assert set(np.unique(ys)) == {-10.5, -7.0, -3.5, 0.0}
    dashed = np.isin(ys, [-7.0, -3.5])
    strips = road.marking_strips
    dash_len = np.bincount(strips[dashed], weights=lengths[dashed])[np.unique(strips[dashed])]
    assert np.all(dash_len <= 3.0 + 1e-9) and np.mean(np.abs(dash_len - 3.0) < 1e-9) > 0.99  # last ones cut
    assert len(dash_len) == pytest.approx(2 * 5000.0 / 9.0, abs=2)
    assert lengths[~dashed].max() <= road.style.piece_m + 1e-9
    assert len(np.unique(strips[~dashed])) == 2  # two solid lines, each one strip
    assert road.surface_quads[..., 1].min() == pytest.approx(-10.5)
    assert road.surface_quads[..., 1].max() == pytest.approx(0.0)
    with pytest.raises(FileNotFoundError):
        RoadGeometry.from_net_file(NETWORKS / "missing.net.xml")


def test_road_geometry_is_built_once_per_network_file_version(tmp_path: Path) -> None:
    net = NETWORKS / "highway.net.xml"
    if not net.is_file():
        pytest.skip("sumo_scenarios/networks/highway.net.xml not built")
    copy = tmp_path / "highway.net.xml"
    copy.write_bytes(net.read_bytes())
    first = RoadGeometry.from_net_file(copy)
    assert RoadGeometry.from_net_file(copy) is first  # a study worker's next episode: no rebuild
    with pytest.raises(ValueError, match="read-only"):
        first.surface_quads[0, 0, 0] = 1.0  # shared between episodes: nobody may change it
    os.utime(copy, ns=(copy.stat().st_atime_ns, copy.stat().st_mtime_ns + 1_000_000_000))
    again = RoadGeometry.from_net_file(copy)
    assert again is not first  # a changed file is read again
    np.testing.assert_array_equal(again.surface_quads, first.surface_quads)


def test_ring_road_curves_in_the_image() -> None:
    net = NETWORKS / "ring.net.xml"
    road = RoadGeometry.from_net_file(net) if net.is_file() else RoadGeometry.ring(47.75)
    r = StereoRenderer(CAM, road)
    radius, th = 47.75, 0.3
    ego = VehiclePose("ego", radius * math.cos(th), radius * math.sin(th), th + math.pi / 2)
    left, _ = r.render(ego, [])
    ground = r.effect.background[0]
    # Analytic outer extents of the painted road (lane 3.5 m + edge lines 0.15 m) along the arc ahead.
    phi = np.linspace(th, th + 1.2, 20001)
    extents = []
    for rad in (radius - 1.825, radius + 1.825):
        pts = np.stack([rad * np.cos(phi), rad * np.sin(phi), np.zeros_like(phi)], axis=1)
        c = cam_mod.world_to_camera(pts, CAM, ego, "left")
        extents.append(cam_mod.project(c[c[:, 2] > 1.0], CAM))
    centres = {}
    for v in (40, 45, 50, 56, 63):
        changed = np.flatnonzero(np.abs(left[v].astype(int) - ground[v].astype(int)).sum(axis=1) > 0)
        lo, hi = [], []
        for e in extents:
            slope = np.abs(np.gradient(e[:, 0]) / np.maximum(np.abs(np.gradient(e[:, 1])), 1e-12))
            band = np.abs(e[:, 1] - v) <= 0.5
            # cv2's AA edge is dilated ~0.7 px perpendicular to the line: along a row that is 0.7 hypot(1, du/dv).
            tol = 1.0 + 0.8 * np.hypot(1.0, slope[band])
            lo.append((e[band, 0] - tol).min())
            hi.append((e[band, 0] + tol).max())
        u_min = max(min(e[np.abs(e[:, 1] - v) <= 0.5, 0].min() for e in extents), 0.0)
        u_max = min(max(e[np.abs(e[:, 1] - v) <= 0.5, 0].max() for e in extents), CAM.width_px - 1.0)
        assert max(min(lo), 0.0) - 0.5 <= changed.min() <= u_min + 1.0
        assert u_max - 1.0 <= changed.max() <= min(max(hi), CAM.width_px - 1.0) + 0.5
        centres[v] = 0.5 * (changed.min() + changed.max())
    assert centres[40] < centres[63] - 15.0, "a counter-clockwise ring bends to the left"
    # The lead, 20 m ahead along the arc, lands left of centre and is drawn over the road.
    phi_lead = th + (4.8 + 20.0) / radius
    lead = VehiclePose(
        "lead", radius * math.cos(phi_lead), radius * math.sin(phi_lead), phi_lead + math.pi / 2, is_lead=True
    )
    with_lead, _ = r.render(ego, [lead])
    cols = coverage(with_lead, left).sum(axis=0)
    assert (cols * np.arange(CAM.width_px)).sum() / cols.sum() < CAM.cx_px - 5.0


# ------------------------------------------------------------------------------------------------ weather
SCENE = [lead_at(18.0), VehiclePose("v1", 40.0, 3.5, 0.0), VehiclePose("v2", 70.0, -3.5, 0.0)]


@pytest.mark.parametrize("kind", ["rain", "night", "rain_night"])
def test_weather_is_deterministic_per_seed_and_frame(kind: str) -> None:
    road = RoadGeometry.straight(origin=(-100.0, 5.25))
    r = StereoRenderer(CAM, road, WeatherSpec(kind, 0.8))
    a = r.render(EGO, SCENE, seed=3, frame=10)
    b = StereoRenderer(CAM, road, WeatherSpec(kind, 0.8)).render(EGO, SCENE, seed=3, frame=10)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    for seed, frame in ((3, 11), (4, 10)):
        c = r.render(EGO, SCENE, seed=seed, frame=frame)
        assert np.any(c[0] != a[0]) and np.any(c[1] != a[1])
    assert np.any(a[0] != a[1][:, ::-1])  # left and right get their own noise


def test_clear_ignores_seed_and_frame(clear: StereoRenderer) -> None:
    a = clear.render(EGO, SCENE, seed=1, frame=0)
    b = clear.render(EGO, SCENE, seed=9, frame=77)
    np.testing.assert_array_equal(a[0], b[0])


def test_rain_lowers_contrast_and_night_is_dark_with_lit_tail_lights() -> None:
    road = RoadGeometry.straight(origin=(-100.0, 5.25))
    imgs = {
        kind: StereoRenderer(CAM, road, WeatherSpec(kind, 0.9)).render(EGO, SCENE, seed=0, frame=0)[0]
        for kind in ("clear", "rain", "night")
    }
    gray = {k: v.astype(float).mean(axis=2) for k, v in imgs.items()}
    assert gray["rain"].std() < 0.8 * gray["clear"].std()
    assert gray["night"].mean() < 0.4 * gray["clear"].mean()
    # Headlight cone: the road just ahead is brighter than the road at the far left and right of the same rows.
    assert gray["night"][52:60, 54:74].mean() > 1.5 * gray["night"][52:60, :10].mean()
    # Lit tail lights: saturated red spots in the dark.
    night = imgs["night"].astype(int)
    assert np.any((night[..., 0] > 200) & (night[..., 1] < 120))


def test_render_batch_matches_single_renders() -> None:
    road = RoadGeometry.straight(origin=(-100.0, 5.25))
    r = StereoRenderer(CAM, road, WeatherSpec("night", 0.5))
    egos = [EGO, VehiclePose("ego2", 20.0, 0.0, 0.0)]
    others = [SCENE, [lead_at(40.0)]]
    left, right = r.render_batch(egos, others, seed=5, frame=2)
    assert left.shape == (2, 64, 128, 3) and right.dtype == np.uint8
    single = r.render(egos[1], others[1], seed=6, frame=2)
    np.testing.assert_array_equal(left[1], single[0])
    with pytest.raises(ValueError, match="vehicle lists"):
        r.render_batch(egos, others[:1])


@pytest.mark.parametrize("net", ["grid_b150", "curve_r200", "highway"])
def test_render_many_is_pixel_for_pixel_each_egos_own_render(net: str) -> None:
    # the batched road (egos x chunks culling, one projection for all egos' pieces, runs split at ego
    # boundaries) against one ego at a time, which takes the one-frame path: egos spread over the network,
    # on junctions, off the road, facing every way, some seeing nothing
    road = RoadGeometry.from_net_file(NETWORKS / f"{net}.net.xml")
    lo, hi = road.surface_quads.reshape(-1, 2).min(axis=0), road.surface_quads.reshape(-1, 2).max(axis=0)
    rng = np.random.default_rng(7)
    centres = road.surface_quads.mean(axis=1)
    egos, others = [], []
    for i in range(24):
        # mostly on a road piece (random heading), a few anywhere in the network's box
        at = centres[rng.integers(len(centres))] if i % 4 else lo + rng.random(2) * (hi - lo)
        yaw = float(rng.uniform(-math.pi, math.pi))
        egos.append(VehiclePose(f"ego{i}", float(at[0]), float(at[1]), yaw))
        ahead = at + rng.uniform(8.0, 60.0) * np.array([math.cos(yaw), math.sin(yaw)])
        others.append(
            [VehiclePose("lead", float(ahead[0]), float(ahead[1]), yaw, is_lead=True)] if i % 3 else []
        )
    for weather in (WeatherSpec("clear"), WeatherSpec("rain_night", 0.6)):
        r = StereoRenderer(CAM, road, weather)
        seeds = list(range(3, 3 + len(egos)))
        many = r.render_many(egos, others, seeds, frame=4)
        assert len(many) == len(egos)
        for ego, near, seed, (left, right) in zip(egos, others, seeds, many):
            one = r.render(ego, near, seed=seed, frame=4)
            np.testing.assert_array_equal(left, one[0])
            np.testing.assert_array_equal(right, one[1])
    assert r.render_many([], [], []) == []
    with pytest.raises(ValueError, match="2 egos, 1 vehicle lists, 2 seeds"):
        r.render_many(egos[:2], others[:1], [0, 1])
    with pytest.raises(ValueError, match="seed must be a non-negative integer"):
        r.render_many(egos[:2], others[:2], [0, -1])


def test_batched_ground_projection_keeps_each_egos_runs_its_own() -> None:
    # two egos 20 m apart on one strip, surface only: the second ego's first quad follows the first ego's last
    # one in the batch, on the same strip; merged, one run would span both egos
    road = RoadGeometry.straight(length_m=400.0, n_lanes=1, origin=(-50.0, 1.75))
    r = StereoRenderer(CAM, road, WeatherSpec("clear"))
    quads, strips = road.surface_quads, np.asarray(road.surface_strips, dtype=np.int64)
    frames = np.array([[2.4, 0.0, 1.0, 0.0], [22.4, 0.0, 1.0, 0.0]])
    rows = [
        np.flatnonzero((quads[:, :, 0].min(axis=1) > f[0]) & (quads[:, :, 0].max(axis=1) < f[0] + 80.0))
        for f in frames
    ]
    assert strips[rows[0][-1]] == strips[rows[1][0]]
    polys = np.concatenate([quads[i] for i in rows])
    egos = np.repeat(np.arange(2), [len(i) for i in rows])
    many = r._project_ground_many(polys, frames, egos, np.concatenate([strips[i] for i in rows]))
    for e, idx in enumerate(rows):
        one = r._project_ground(quads[idx], tuple(frames[e]), strips[idx])
        assert len(many[e]) == len(one)
        for (la, ga, gb), (lb, oa, ob) in zip(many[e], one):
            assert la == lb
            for x, y in ((ga, oa), (gb, ob)):
                assert len(x) == len(y) and all(np.array_equal(p, q) for p, q in zip(x, y))


def test_road_geometry_validation_names_the_input() -> None:
    with pytest.raises(ValueError, match=r"edges\[0\]\[1\]"):
        RoadGeometry.from_lanes([[np.zeros((2, 2)) + [[0, 0], [10, 0]], np.zeros((2, 3))]])
    with pytest.raises(ValueError, match="lane width"):
        RoadGeometry.from_lanes([[np.array([[0.0, 0.0], [10.0, 0.0]])]], lane_width_m=0.1)
    with pytest.raises(ValueError, match="surface_quads"):
        RoadGeometry(surface_quads=np.zeros((3, 3, 2)), marking_quads=np.zeros((0, 4, 2)))
    # A curved lane keeps its width: the surface quads of a ring span exactly one lane width radially.
    ring = RoadGeometry.ring(40.0, n_lanes=2, lane_width_m=3.5)
    r = np.hypot(ring.surface_quads[..., 0], ring.surface_quads[..., 1])
    np.testing.assert_allclose([r.min(), r.max()], [40.0 - 3.5 - 1.75, 40.0 + 1.75], atol=0.02)


def test_rain_at_night_is_dark_blurred_and_keeps_lit_tail_lights() -> None:
    road = RoadGeometry.straight(origin=(-100.0, 5.25))
    imgs = {
        kind: StereoRenderer(CAM, road, WeatherSpec(kind, 0.9)).render(EGO, SCENE, seed=0, frame=0)[0]
        for kind in ("night", "rain_night")
    }
    g = {k: v.astype(float).mean(axis=2) for k, v in imgs.items()}
    assert g["rain_night"].mean() < 80.0  # still night
    edges = {k: np.abs(np.diff(v, axis=1)).mean() for k, v in g.items()}
    assert edges["rain_night"] != edges["night"]
    assert np.abs(g["rain_night"] - g["night"]).mean() > 3.0  # rain visibly changes the night image
    wet = imgs["rain_night"].astype(int)
    assert np.any((wet[..., 0] > 150) & (wet[..., 1] < 120))  # lit tail lights survive the rain
    from types import SimpleNamespace

    from cosim.render.weather import make_effect

    with pytest.raises(ValueError, match="hail"):  # no silent fallback to night
        make_effect(SimpleNamespace(kind="hail", intensity=0.5), CAM)  # type: ignore[arg-type]


def test_lead_livery_colours_the_lead_and_unseen_style_overrides_it() -> None:
    train = StereoRenderer(CAM, EMPTY)
    red = (200.0, 30.0, 30.0)
    plain, _ = train.render(EGO, [VehiclePose("lead", 32.2, 0.0, 0.0, is_lead=True)])
    livery, _ = train.render(EGO, [VehiclePose("lead", 32.2, 0.0, 0.0, is_lead=True, rgb=red)])
    rear = livery[37:39, 64:70].reshape(-1, 3).astype(float).mean(axis=0)
    assert rear[0] > 2 * rear[2] and np.abs(livery.astype(int) - plain.astype(int)).sum() > 1000
    unseen = StereoRenderer(CAM, EMPTY, lead_style="unseen")
    a, _ = unseen.render(EGO, [VehiclePose("lead", 32.2, 0.0, 0.0, is_lead=True, rgb=red)])
    b, _ = unseen.render(EGO, [VehiclePose("lead", 32.2, 0.0, 0.0, is_lead=True)])
    np.testing.assert_array_equal(a, b)  # the OOD lead keeps its own look
    truck, _ = train.render(
        EGO, [VehiclePose("lead", 36.0, 0.0, 0.0, length_m=12.0, width_m=2.5, height_m=3.8, is_lead=True)]
    )
    assert (np.abs(truck.astype(int) - plain.astype(int)).sum(axis=2) > 30).sum() > 40  # a bigger rear face
    with pytest.raises(ValueError, match="rgb"):
        VehiclePose("x", 0.0, 0.0, 0.0, rgb=(300.0, 0.0, 0.0))
