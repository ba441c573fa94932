"""Scene records from SUMO: determinism, label range, lane clearing, npz round trip, rendering on demand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.dataset import (
    LEAD_SIZE_M,
    SceneSet,
    SceneSettings,
    generate_scenes,
    lane_chains,
    network_file,
    split_seed,
    standard_splits,
)


@pytest.fixture(scope="module")
def scenes() -> SceneSet:
    return generate_scenes(150, seed=5, settings=SceneSettings(scenes_per_run=30, ring_fraction=0.4))


def test_same_seed_same_records_and_images(scenes: SceneSet) -> None:
    again = generate_scenes(150, seed=5, settings=SceneSettings(scenes_per_run=30, ring_fraction=0.4))
    for name in ("network", "seed", "ego", "lead", "headway_m", "others", "others_vid", "others_n"):
        np.testing.assert_array_equal(getattr(again, name), getattr(scenes, name), err_msg=name)
    sub = scenes.subset(slice(0, 6))
    a = sub.render()
    b = again.subset(slice(0, 6)).render()
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert a[0].dtype == np.uint8 and a[0].shape == (6, 64, 128, 3)
    other = generate_scenes(30, seed=6)
    assert not np.array_equal(other.headway_m, scenes.headway_m[:30])


def test_labels_cover_the_range_and_free_road_reads_range_m(scenes: SceneSet) -> None:
    st = scenes.settings
    d = scenes.headway_m
    assert np.all(d >= st.min_headway_m) and np.all(d <= st.range_m)
    assert np.all(d[~scenes.has_lead] == st.range_m)
    assert np.all(np.isnan(scenes.lead[~scenes.has_lead]))
    assert (~scenes.has_lead).any() and scenes.has_lead.mean() > 0.8
    hw = scenes.has_lead & (scenes.network == "highway")
    assert d[hw].min() < 10.0 and d[hw].max() > 60.0
    assert set(np.unique(scenes.network)) == {"highway", "ring"}


def test_lead_sits_on_the_ego_lane_at_the_headway(scenes: SceneSet) -> None:
    # on the straight highway the bumper-to-bumper distance is the Euclidean one
    for i in np.nonzero(scenes.has_lead & (scenes.network == "highway"))[0][:20]:
        ego, lead = scenes.ego[i], scenes.lead[i]
        front = ego[:2] + 0.5 * ego[3] * np.array([math.cos(ego[2]), math.sin(ego[2])])
        rear = lead[:2] - 0.5 * lead[3] * np.array([math.cos(lead[2]), math.sin(lead[2])])
        assert np.linalg.norm(rear - front) == pytest.approx(scenes.headway_m[i], abs=1e-6)
        assert tuple(lead[3:]) == LEAD_SIZE_M


def test_no_other_vehicle_between_ego_and_lead(scenes: SceneSet) -> None:
    chains, _ = lane_chains(network_file("highway"))
    for i in np.nonzero(scenes.network == "highway")[0]:
        ego = scenes.ego[i]
        lane_y = ego[1]
        front_x = ego[0] + 0.5 * ego[3]
        for k in range(int(scenes.others_n[i])):
            o = scenes.others[i, k]
            same_lane = abs(o[1] - lane_y) < 1.0
            if same_lane:
                assert o[0] - 0.5 * o[3] > front_x + scenes.headway_m[i] - 1e-6, (
                    f"scene {i}: vehicle in the gap"
                )
    assert len(chains) == 3


def test_ring_leads_stay_in_view(scenes: SceneSet) -> None:
    ring = np.nonzero((scenes.network == "ring") & scenes.has_lead)[0]
    assert len(ring) > 10
    half = math.radians(scenes.settings.hfov_deg) / 2
    for i in ring:
        ego, lead = scenes.ego[i], scenes.lead[i]
        front = ego[:2] + 0.5 * ego[3] * np.array([math.cos(ego[2]), math.sin(ego[2])])
        b = math.atan2(lead[1] - front[1], lead[0] - front[0]) - ego[2]
        assert abs((b + math.pi) % (2 * math.pi) - math.pi) < half


def test_npz_round_trip_without_pickle(tmp_path, scenes: SceneSet) -> None:
    path = scenes.save(tmp_path / "s.npz")
    with np.load(path, allow_pickle=False) as z:
        assert all(z[k].dtype != object for k in z.files)
    back = SceneSet.load(path)
    assert back.settings == scenes.settings and back.base_seed == scenes.base_seed
    for name in ("network", "ego_vid", "ego", "lead", "headway_m", "others", "others_vid"):
        np.testing.assert_array_equal(getattr(back, name), getattr(scenes, name))


def test_splits_are_independent_and_cached(tmp_path) -> None:
    sizes = {"cal": 20, "test": 20}
    a = standard_splits(sizes, seed=2, cache_dir=tmp_path)
    assert split_seed(2, "cal") != split_seed(2, "test")
    assert not np.array_equal(a["cal"].headway_m, a["test"].headway_m)
    assert (tmp_path / "scenes_cal.npz").is_file()
    b = standard_splits(sizes, seed=2, cache_dir=tmp_path)
    np.testing.assert_array_equal(a["test"].others, b["test"].others)
    with pytest.raises(ValueError, match="unknown split"):
        split_seed(0, "validation")


def test_bad_settings_and_names_are_refused() -> None:
    with pytest.raises(ValueError, match="min_headway_m < range_m"):
        SceneSettings(min_headway_m=80.0)
    with pytest.raises(ValueError, match="free_fraction"):
        SceneSettings(free_fraction=1.5)
    with pytest.raises(ValueError, match="unknown network 'moon'"):
        generate_scenes(5, seed=0, networks=("moon",))
    with pytest.raises(ValueError, match="lead_style"):
        generate_scenes(3, seed=0, networks=("highway",)).render(lead_style="fancy")


def test_ood_renders_differ_from_training_conditions(scenes: SceneSet) -> None:
    from cosim.render import WeatherSpec

    idx = np.nonzero(scenes.has_lead & (scenes.headway_m < 20))[0][:3]
    sub = scenes.subset(idx)
    clear = sub.render()[0].astype(int)
    unseen = sub.render(lead_style="unseen")[0].astype(int)
    night = sub.render(weather=WeatherSpec("night", 0.8))[0].astype(int)
    assert np.abs(unseen - clear).mean() > 0.5  # only the lead changes
    assert night.mean() < clear.mean() - 30


# ------------------------------------------------------------------------------ domain randomisation (issue 9)
@pytest.fixture(scope="module")
def varied() -> SceneSet:
    import dataclasses

    from cosim.dataset import ALL_CONDITIONS

    st = dataclasses.replace(
        ALL_CONDITIONS, scenes_per_run=15, network_variants=2, curve_fraction=0.4, grid_fraction=0.4
    )
    return generate_scenes(120, seed=9, settings=st)


def test_default_settings_draw_the_paper_distribution(scenes: SceneSet) -> None:
    assert set(scenes.weather_kind.tolist()) == {"clear"} and set(scenes.lead_kind.tolist()) == {"paper"}
    assert np.all(np.isnan(scenes.lead_rgb))
    assert np.all(scenes.lead[scenes.has_lead, 3:] == np.array(LEAD_SIZE_M))


def test_all_conditions_cover_weather_networks_leads_and_headways(varied: SceneSet) -> None:
    assert set(varied.weather_kind.tolist()) == {"clear", "rain", "night", "rain_night"}
    nets = set(varied.network.tolist())
    assert any(n.startswith("curve-") for n in nets) and any(n.startswith("grid-") for n in nets)
    assert {"car", "van", "truck"} <= set(varied.lead_kind[varied.has_lead].tolist())
    wet = varied.weather_kind != "clear"
    assert varied.weather_intensity[wet].min() < 0.3 and varied.weather_intensity[wet].max() > 0.7
    assert np.all(varied.weather_intensity[~wet] == 0.0)
    d = varied.headway_m[varied.has_lead]
    assert d.min() >= 0.5 and d.min() < 3.0 and d.max() > 50.0
    lengths = varied.lead[varied.has_lead, 3]
    assert lengths.min() < 5.0 and lengths.max() > 8.0  # cars and trucks
    assert np.isfinite(varied.lead_rgb[varied.has_lead]).all(axis=1).mean() > 0.4  # varied liveries
    assert any(v.startswith("occ") for v in varied.others_vid.ravel().tolist())


def test_same_seed_same_varied_records_and_round_trip(tmp_path, varied: SceneSet) -> None:
    back = SceneSet.load(varied.save(tmp_path / "v.npz"))
    for name in ("network", "weather_kind", "weather_intensity", "lead_kind", "lead_rgb", "lead", "others"):
        np.testing.assert_array_equal(getattr(back, name), getattr(varied, name), err_msg=name)
    assert back.settings == varied.settings
    sub = varied.subset(np.arange(0, 120, 7))
    a, b = sub.render(), back.subset(np.arange(0, 120, 7)).render()
    np.testing.assert_array_equal(a[0], b[0])


def test_version_1_records_load_as_clear_weather(tmp_path, scenes: SceneSet) -> None:
    import json

    from cosim.dataset import _ARRAY_FIELDS_V1

    meta = {"format": 1, "settings": {"range_m": 70.0}, "base_seed": 5}
    np.savez(
        tmp_path / "v1.npz",
        meta=np.array(json.dumps(meta)),
        **{k: getattr(scenes, k) for k in _ARRAY_FIELDS_V1},
    )
    old = SceneSet.load(tmp_path / "v1.npz")
    assert set(old.weather_kind.tolist()) == {"clear"} and len(old.lead_rgb) == len(scenes)


def test_curves_have_the_radius_in_their_name_and_leads_stay_in_view(varied: SceneSet) -> None:
    chains, _ = lane_chains(network_file("curve-r150-l1"))
    pts = next(iter(chains.values())).points
    r = np.linalg.norm(pts - pts.mean(axis=0), axis=1)
    assert r.min() > 145.0 and r.max() < 158.0  # polygon of about 30 m sides on a 150 m circle
    half = math.radians(varied.settings.hfov_deg) / 2
    for i in np.nonzero(np.char.startswith(varied.network, "curve-") & varied.has_lead)[0]:
        ego, lead = varied.ego[i], varied.lead[i]
        front = ego[:2] + 0.5 * ego[3] * np.array([math.cos(ego[2]), math.sin(ego[2])])
        b = math.atan2(lead[1] - front[1], lead[0] - front[0]) - ego[2]
        assert abs((b + math.pi) % (2 * math.pi) - math.pi) < half


def test_nothing_in_the_ego_corridor_closer_than_the_label_on_grids(varied: SceneSet) -> None:
    grid = np.nonzero(np.char.startswith(varied.network, "grid-"))[0]
    assert len(grid) > 10
    for i in grid:
        ego = varied.ego[i]
        h = np.array([math.cos(ego[2]), math.sin(ego[2])])
        n = np.array([-h[1], h[0]])
        front = ego[:2] + 0.5 * ego[3] * h
        for k in range(int(varied.others_n[i])):
            o = varied.others[i, k]
            fwd, lat = (o[:2] - front) @ h, (o[:2] - front) @ n
            if abs(lat) < 1.0 and fwd > 0:
                assert fwd - 0.5 * o[3] > varied.headway_m[i] - 1e-6, f"scene {i}: a vehicle in the gap"


def test_bad_randomisation_settings_are_refused() -> None:
    with pytest.raises(ValueError, match="weather_mix"):
        SceneSettings(weather_mix=(("fog", 1.0),))
    with pytest.raises(ValueError, match="intensity_range"):
        SceneSettings(intensity_range=(0.5, 0.2))
    with pytest.raises(ValueError, match="curve_fraction \\+ grid_fraction"):
        SceneSettings(curve_fraction=0.7, grid_fraction=0.6)
    with pytest.raises(ValueError, match="unknown network 'curve-x'"):
        network_file("curve-x")
