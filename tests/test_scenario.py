"""Scenario files: every shipped one parses and round-trips; each kind of bad file gets its pinned message."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest

from cosim.scenario import (
    ScenarioError,
    controllers,
    dump_scenario,
    load_scenario,
    read_net,
    shipped_scenarios,
)

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "sumo_scenarios"
HIGHWAY = SCENARIOS / "networks" / "highway.net.xml"
RING = SCENARIOS / "networks" / "ring.net.xml"

BASE = f"""
name = "t"
description = "test scenario"
duration_s = 10.0
network = "{HIGHWAY}"

[[ego]]
id = "ego0"
lane = 1
gap_m = 20.0
speed_mps = 15.0

[lead]
behaviour = "profile"
start_position_m = 150.0
speed_mps = 15.0
profile = [[0.0, 15.0], [5.0, 10.0]]
"""


def write(tmp_path: Path, text: str, name: str = "s.toml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def replace(text: str, old: str, new: str) -> str:
    if old not in text:
        raise KeyError(old)
    return text.replace(old, new, 1)


def test_shipped_scenarios_cover_the_required_set() -> None:
    names = {p.stem for p in shipped_scenarios()}
    required = {
        "paper_experiment",
        "hard_brake",
        "ring_stop_and_go",
        "highway_traffic",
        "cut_in",
        "drive_cycle",
        "platoon",
        "paper_experiment_night",
        "paper_experiment_rain",
        "hard_brake_rain",
    }
    assert required <= names


@pytest.mark.parametrize("path", shipped_scenarios(), ids=lambda p: p.stem)
def test_every_shipped_scenario_parses_and_round_trips(path: Path, tmp_path: Path) -> None:
    s = load_scenario(path)
    assert s.name == path.stem
    assert s.description
    assert 0 < s.duration_s <= 60.0  # CI runs them all
    assert s.network.is_absolute() and s.network.exists()
    text = dump_scenario(s, tmp_path / "resolved.toml")
    again = load_scenario(tmp_path / "resolved.toml")
    assert again == s
    assert (
        dump_scenario(again).split("\n", 1)[1] == text.split("\n", 1)[1]
    )  # stable apart from the origin line


def test_first_plain_scenario_is_a_simple_one_ego_clear_run() -> None:
    plain = [p for p in shipped_scenarios() if "ring" not in p.stem and "traffic" not in p.stem]
    s = load_scenario(plain[0])
    assert len(s.egos) == 1 and s.weather.kind == "clear"
    assert s.traffic.vehicles == 0 and s.traffic.cut_in is None and s.lead.behaviour == "profile"


def test_scenario_dataclasses_are_frozen_and_defaults_filled(tmp_path: Path) -> None:
    s = load_scenario(write(tmp_path, BASE))
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.seed = 3  # type: ignore[misc]
    assert s.step_s == 0.1 and s.seed == 0 and s.route == ("hw",)
    assert s.controller.name == "safe_tube" and s.perception.provider == "ensemble"  # the product's default
    assert s.controller.settings["time_gap_s"] == 1.4  # safe_tube's own defaults, not the paper's
    assert s.lead.lane == 1  # defaults to ego[0]'s lane
    assert s.placements() == {"lead": (150.0, 1), "ego0": (pytest.approx(150.0 - 4.9 - 20.0), 1)}


def test_paths_resolve_relative_to_the_file(tmp_path: Path) -> None:
    s = load_scenario(SCENARIOS / "drive_cycle.toml")
    assert s.lead.profile_file == (SCENARIOS / "profiles" / "nedc.csv").resolve()
    ts, vs = s.lead.speed_profile()
    assert len(ts) > 1000 and max(vs) <= 20.0  # capped to the paper's v_max


def test_with_overrides_returns_a_validated_copy(tmp_path: Path) -> None:
    s = load_scenario(write(tmp_path, BASE))
    o = s.with_overrides(controller="nominal", perception="oracle", weather="rain", seed=4)
    assert (o.controller.name, o.perception.provider, o.weather.kind, o.seed) == (
        "nominal",
        "oracle",
        "rain",
        4,
    )
    assert o.weather.intensity > 0  # rain at intensity 0 would be clear weather
    assert s.controller.name == "safe_tube"  # the original is untouched
    assert s.with_overrides(controller="fixed_alpha_tube").controller.alpha == 0.1
    with pytest.raises(
        ScenarioError, match=r"override: controller.name must be one of conformal_tube, .*\(got 'x'\)"
    ):
        s.with_overrides(controller="x")
    with pytest.raises(
        ScenarioError, match=r"override: seed must be an integer in \[0, 2147483647\] \(got -2\)"
    ):
        s.with_overrides(seed=-2)


def test_scenario_error_is_a_value_error() -> None:
    assert issubclass(ScenarioError, ValueError)


BAD_CASES = [
    # (edit of BASE, pinned message after "<file>: ")
    (
        ("duration_s = 10.0", "duration_s = 10.0\nbogus_key_xyz = 1"),
        r"unknown key 'bogus_key_xyz' \(valid: name, ",
    ),
    (("[lead]", "[lead]\nbogus = 1"), r"unknown key 'lead.bogus' \(valid: id, behaviour, "),
    (
        ("speed_mps = 15.0\n\n[lead]", "speed_mps = 15.0\nlanes = 2\n\n[lead]"),
        r"unknown key 'ego\[0\].lanes'",
    ),
    (
        ("[lead]", "[controller.settings]\nv_set = 3.0\n\n[lead]"),
        r"unknown key 'controller.settings.v_set' \(valid: ",
    ),
    (("[lead]", "[camera]\nwidth = 3\n\n[lead]"), r"unknown key 'camera.width' \(valid: width_px, "),
    (("[lead]", "[weather]\nfog = 1\n\n[lead]"), r"unknown key 'weather.fog' \(valid: kind, intensity"),
    (("[lead]", "[traffic.cut_in]\nwhen = 1\n\n[lead]"), r"unknown key 'traffic.cut_in.when'"),
    (("duration_s = 10.0", 'duration_s = "10"'), r"duration_s must be a number \(got '10'\)"),
    (("duration_s = 10.0", "duration_s = 0"), r"duration_s must be > 0 \(got 0\)"),
    (("duration_s = 10.0", "duration_s = 10.0\nstep_s = 2.0"), r"step_s must be <= 1 \(got 2\)"),
    (
        ("duration_s = 10.0", "duration_s = 10.0\nseed = 1.5"),
        r"seed must be an integer, not a float \(got 1.5\)",
    ),
    (("lane = 1", "lane = 1.0"), r"ego\[0\].lane must be an integer, not a float \(got 1.0\)"),
    (("duration_s = 10.0", "duration_s = 10.0\nseed = -1"), r"seed must be >= 0 \(got -1\)"),
    (
        ("speed_mps = 15.0\n\n[lead]", "speed_mps = -1\n\n[lead]"),
        r"ego\[0\].speed_mps must be >= 0 \(got -1\)",
    ),
    (("lane = 1", "lane = true"), r"ego\[0\].lane must be an integer \(got true\)"),
    (("lane = 1", "lane = 5"), r"ego\[0\].lane must be < 3, the lane count of edge 'hw' \(got 5\)"),
    (("gap_m = 20.0", "gap_m = 20.0\nposition_m = 30.0"), r"ego\[0\].gap_m conflicts with position_m"),
    (
        ("start_position_m = 150.0", "start_position_m = 9000.0"),
        r"lead.start_position_m puts the front bumper off",
    ),
    (("gap_m = 20.0", "gap_m = 200.0"), r"ego\[0\] puts the front bumper off the route: .* \(got -54.9\)"),
    (
        (f'network = "{HIGHWAY}"', 'network = "nowhere.net.xml"'),
        r"network file does not exist \(got '.*nowhere",
    ),
    ((f'network = "{HIGHWAY}"', 'network = "s.toml"'), r"network is not a readable SUMO network"),
    (
        ("duration_s = 10.0", 'duration_s = 10.0\nroute = ["nope"]'),
        r"route\[0\] is not an edge of highway.net.xml",
    ),
    (("duration_s = 10.0", 'duration_s = 10.0\nroutes = "extra.rou.xml"'), r"routes file does not exist"),
    (("[lead]", '[controller]\nname = "pid"\n\n[lead]'), r"controller.name must be one of conformal_tube, "),
    (("[lead]", '[controller]\nname = "fixed_alpha_tube"\n\n[lead]'), r"controller.alpha is required"),
    (("[lead]", "[controller]\nalpha = 1.5\n\n[lead]"), r"controller.alpha must be < 1 \(got 1.5\)"),
    (
        ("[lead]", "[controller.settings]\nv_set_mps = 'fast'\n\n[lead]"),
        r"controller.settings.v_set_mps must be a",
    ),
    (
        ("[lead]", "[controller.settings]\nv_min_mps = 30.0\n\n[lead]"),
        r"controller.settings invalid: .*v_min_mps",
    ),
    (
        ("[lead]", '[perception]\nprovider = "lidar"\n\n[lead]'),
        r"perception.provider must be one of ensemble, ",
    ),
    (("[lead]", "[perception]\nlag_s = 0\n\n[lead]"), r"perception.lag_s must be > 0 \(got 0\)"),
    (
        ("[lead]", '[weather]\nkind = "hail"\n\n[lead]'),
        r"weather.kind must be one of clear, rain, .*fog.* \(got 'hail'\)",
    ),
    (
        ("[lead]", "[weather]\nintensity = 1.5\n\n[lead]"),
        r"weather.intensity must be in \[0, 1\] \(got 1.5\)",
    ),
    (
        ("[lead]", "[camera]\nwidth_px = 'wide'\n\n[lead]"),
        r"camera.width_px must be an integer \(got 'wide'\)",
    ),
    (
        ('behaviour = "profile"', 'behaviour = "teleport"'),
        r"lead.behaviour must be one of profile, krauss, eidm, ",
    ),
    (
        ("[0.0, 15.0], [5.0, 10.0]", "[0.0, 15.0], [0.0, 10.0]"),
        r"lead.profile\[1\] times must increase strictly",
    ),
    (
        ("[0.0, 15.0], [5.0, 10.0]", "[0.0, 15.0], [5.0, 100.0]"),
        r"lead.profile\[1\] speed must be in \[0, 70\]",
    ),
    (
        ("profile = [[0.0, 15.0], [5.0, 10.0]]", 'profile_file = "none.csv"'),
        r"lead.profile_file file does not exist",
    ),
    (
        ('behaviour = "profile"', 'behaviour = "krauss"'),
        r"lead.profile only applies to behaviour = 'profile'",
    ),
    (("[lead]", "[traffic]\nvehicles = -3\n\n[lead]"), r"traffic.vehicles must be >= 0 \(got -3\)"),
    (
        ("[lead]", "[traffic]\nlanes = [0, 7]\n\n[lead]"),
        r"traffic.lanes\[1\] must be < 3, the lane count \(got 7\)",
    ),
    (
        ("[lead]", '[traffic]\nmodel = "wiedemann"\n\n[lead]'),
        r"traffic.model must be one of krauss, eidm, idm",
    ),
    (
        ("[lead]", "[traffic.cut_in]\nfrom_lane = 1\n\n[lead]"),
        r"traffic.cut_in.from_lane must differ from the lane",
    ),
    (
        ("[lead]", "[traffic.cut_in]\nat_s = 20.0\nfrom_lane = 2\n\n[lead]"),
        r"traffic.cut_in.at_s must be < duration_s",
    ),
    (
        ("[lead]", '[traffic.cut_in]\nego = "egoX"\nfrom_lane = 2\n\n[lead]'),
        r"traffic.cut_in.ego must name an ego",
    ),
    (('id = "ego0"', 'id = "lead"'), r"vehicle id 'lead' is used twice"),
    (
        ('[[ego]]\nid = "ego0"\nlane = 1\ngap_m = 20.0\nspeed_mps = 15.0', "ego = 3"),
        r"ego must be one or more \[\[ego\]\] tables \(got 3\)",
    ),
    (("[lead]", "[weather]\nkind = 3\n\n[lead]"), r"weather.kind must be a string \(got 3\)"),
    (
        ("speed_mps = 15.0\nprofile", "speed_mps = 12.0\nprofile"),
        r"lead.speed_mps must equal the profile's speed at t = 0, 15 m/s \(got 12\)",
    ),
    (
        ("duration_s = 10.0", "duration_s = 10.0\nroad_speed_limit_mps = 12.5"),
        r"ego\[0\].speed_mps exceeds the speed limit 12.5 m/s of edge 'hw' \(got 15\)",
    ),
    (
        ("speed_mps = 15.0\nprofile = [[0.0, 15.0]", "speed_mps = 35.0\nprofile = [[0.0, 35.0]"),
        r"lead.speed_mps exceeds the speed limit 33.33 m/s of edge 'hw' \(got 35\)",
    ),
    (
        ("[lead]", "[traffic]\nvehicles = 3\nspeed_mps = 33.0\n\n[lead]"),
        r"traffic.speed_mps \+ speed_spread_mps exceeds the speed limit 33.33 m/s \(got 35\)",
    ),
    (
        ("[lead]", "[perception.noisy]\nbogus = 1\n\n[lead]"),
        r"unknown key 'perception.noisy.bogus' \(valid: ",
    ),
    (
        ("[lead]", "[perception.noisy]\ndof = 'x'\n\n[lead]"),
        r"perception.noisy.dof must be a number \(got 'x'\)",
    ),
]


@pytest.mark.parametrize("edit,message", BAD_CASES, ids=[c[1][:40] for c in BAD_CASES])
def test_bad_file_is_refused_with_the_pinned_message(
    tmp_path: Path, edit: tuple[str, str], message: str
) -> None:
    path = write(tmp_path, replace(BASE, *edit))
    with pytest.raises(ScenarioError, match="^" + re.escape(str(path)) + ": " + message):
        load_scenario(path)


def test_missing_file_and_invalid_toml(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match=r"nothere.toml: no such scenario file$"):
        load_scenario(tmp_path / "nothere.toml")
    bad = write(tmp_path, "name = [unclosed\n")
    with pytest.raises(ScenarioError, match=r"s.toml: invalid TOML: .*line 1"):
        load_scenario(bad)


def test_required_keys(tmp_path: Path) -> None:
    p = write(tmp_path, replace(BASE, f'network = "{HIGHWAY}"', ""))
    with pytest.raises(ScenarioError, match=r"s.toml: network is required$"):
        load_scenario(p)
    p = write(tmp_path, BASE.split("[[ego]]")[0] + "[lead]\n")
    with pytest.raises(ScenarioError, match=r"s.toml: ego is required$"):
        load_scenario(p)


def test_route_must_be_connected_and_loop_fits(tmp_path: Path) -> None:
    text = replace(BASE, f'network = "{HIGHWAY}"', f'network = "{RING}"\nroute = ["ring0", "ring2"]')
    text = replace(text, "lane = 1", "lane = 0")
    with pytest.raises(
        ScenarioError, match=r"route\[1\] does not follow edge 'ring0' in ring.net.xml \(got 'ring2'\)"
    ):
        load_scenario(write(tmp_path, text))
    text = replace(BASE, f'network = "{HIGHWAY}"', f'network = "{RING}"')
    text = replace(replace(text, "lane = 1", "lane = 0"), "gap_m = 20.0", "gap_m = 400.0")
    with pytest.raises(ScenarioError, match=r"ego gaps need 409.8 m but the loop route is 300.36 m long"):
        load_scenario(write(tmp_path, text))


def test_traffic_lead_needs_an_ego_position(tmp_path: Path) -> None:
    text = replace(BASE, 'behaviour = "profile"', 'behaviour = "traffic"')
    text = replace(text, "profile = [[0.0, 15.0], [5.0, 10.0]]", "")
    text = replace(
        text, "start_position_m = 150.0\n", ""
    )  # no dedicated lead: refused (tests/test_probe2.py)
    with pytest.raises(
        ScenarioError, match=r"ego\[0\].position_m is required when lead.behaviour = 'traffic'"
    ):
        load_scenario(write(tmp_path, text))
    s = load_scenario(write(tmp_path, replace(text, "gap_m = 20.0", "position_m = 80.0")))
    assert s.placements() == {"ego0": (80.0, 1)}


def test_networks_have_the_promised_geometry() -> None:
    hw = read_net(HIGHWAY)
    assert hw.edges["hw"].lanes == 3 and hw.edges["hw"].length_m >= 3000.0  # 60+ s at 20 m/s
    ring = read_net(RING)
    route = ring.default_route()
    assert ring.is_loop(route) and len(route) == 4
    assert 299.0 < ring.route_length_m(route) < 302.0
    assert ring.locate(route, 76.0) == (1, pytest.approx(76.0 - 74.99 - 0.1, abs=1e-6))


def test_switching_controller_takes_its_defaults_and_keeps_the_files_departures() -> None:
    paper = load_scenario(SCENARIOS / "paper_experiment.toml")
    assert paper.controller.name == "conformal_tube" and paper.controller.settings["horizon_steps"] == 3
    st = paper.with_overrides(controller="safe_tube")
    assert st.controller.settings["time_gap_s"] == 1.4 and st.controller.settings["gap_weight"] == 200.0
    platoon = load_scenario(
        SCENARIOS / "platoon.toml"
    )  # sets time_gap_s = 1.0 on top of the default controller
    assert platoon.controller.name == "safe_tube" and platoon.controller.settings["time_gap_s"] == 1.0
    back = platoon.with_overrides(controller="conformal_tube")
    assert back.controller.settings["time_gap_s"] == 1.0 and back.controller.settings["horizon_steps"] == 3
    assert "gap_weight" not in back.controller.settings


def test_controller_names_match_the_loop() -> None:
    from cosim.controllers import CONTROLLER_NAMES

    assert tuple(CONTROLLER_NAMES) == controllers().names()
    assert {"conformal_tube", "fixed_alpha_tube", "nominal", "sumo_acc"} <= set(CONTROLLER_NAMES)


def test_cli_lists_the_shipped_scenarios(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    from cosim.commands import scenarios as cmd

    parser = __import__("argparse").ArgumentParser()
    cmd.register(parser.add_subparsers())
    args = parser.parse_args(["scenarios"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    for p in shipped_scenarios():
        s = load_scenario(p)
        assert re.search(rf"^{s.name} .*{re.escape(s.description)}$", out, re.M)
    write(tmp_path, BASE, "good.toml")
    write(tmp_path, replace(BASE, "duration_s = 10.0", "duration_s = -1.0"), "bad.toml")
    args = parser.parse_args(["scenarios", "--dir", str(tmp_path)])
    assert args.func(args) == 2
    captured = capsys.readouterr()
    assert "bad.toml: duration_s must be > 0 (got -1)" in captured.err and "test scenario" in captured.out
    args = parser.parse_args(["scenarios", "--dir", str(tmp_path / "empty")])
    assert args.func(args) == 2


def test_committed_networks_match_a_fresh_netconvert_build() -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location("build_networks", SCENARIOS / "build_networks.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.check() == []


def test_optional_settings_switch_off_with_none_and_survive_dump(tmp_path: Path) -> None:
    # the paper's exact QP: no qhat cap, no safety floor; TOML has no null, so the string "none" means None
    paper = '\n[controller]\nname = "conformal_tube"\n[controller.settings]\nalpha_floor = "none"\nqhat_cap = "none"\n'
    text = BASE + paper
    s = load_scenario(write(tmp_path, text))
    assert s.controller.settings["alpha_floor"] is None and s.controller.settings["qhat_cap"] is None
    dump_scenario(s, tmp_path / "resolved.toml")
    assert load_scenario(tmp_path / "resolved.toml") == s
    # "none" is refused where the setting is not optional
    bad = BASE + '\n[controller]\n[controller.settings]\nrho = "none"\n'
    with pytest.raises(ScenarioError, match=r"controller\.settings\.rho must be"):
        load_scenario(write(tmp_path, bad, "bad.toml"))
