"""Scenario values that used to run silently or fail inside SUMO are refused by load_scenario, before SUMO starts,
with the file, the dotted key and the value (issue 10, section 3). One test per refusal; the CLI's exit 2 for
them is tested at the end."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cosim.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parent.parent
NETS = ROOT / "sumo_scenarios" / "networks"

BASE = f"""
name = "r"
duration_s = 5.0
step_s = 0.1
network = "{NETS / "highway.net.xml"}"

[[ego]]
id = "ego0"
lane = 1
gap_m = 25.0
speed_mps = 15.0

[lead]
id = "lead"
start_position_m = 150.0
speed_mps = 15.0
"""


def refused(tmp_path: Path, text: str, message: str) -> None:
    p = tmp_path / "r.toml"
    p.write_text(text)
    with pytest.raises(ScenarioError, match=re.escape(str(p)) + ": " + message):
        load_scenario(p)


def sub(old: str, new: str, text: str = BASE) -> str:
    assert old in text
    return text.replace(old, new, 1)


def test_base_is_valid(tmp_path: Path) -> None:
    p = tmp_path / "r.toml"
    p.write_text(BASE)
    assert load_scenario(p).name == "r"


def test_duration_shorter_than_one_step(tmp_path: Path) -> None:
    refused(
        tmp_path,
        sub("duration_s = 5.0", "duration_s = 0.01"),
        r"duration_s must be at least one step, "
        r"step_s = 0.1 s \(got 0.01\)",
    )


@pytest.mark.parametrize("duration", ["4.05", "5.01", "0.15"])
def test_duration_not_a_whole_number_of_steps(tmp_path: Path, duration: str) -> None:
    refused(
        tmp_path,
        sub("duration_s = 5.0", f"duration_s = {duration}"),
        rf"duration_s must be a whole number of steps, step_s = 0.1 s \(got {duration}\)",
    )


@pytest.mark.parametrize("step", ["0.1234", "0.0005", "0.33333"])
def test_step_not_a_whole_number_of_milliseconds(tmp_path: Path, step: str) -> None:
    refused(
        tmp_path, sub("step_s = 0.1", f"step_s = {step}"), r"step_s must be a whole number of milliseconds"
    )


def test_lag_below_one_step(tmp_path: Path) -> None:
    refused(
        tmp_path,
        BASE + '\n[perception]\nbox = "two_frame_lead"\nlag_s = 0.05\n',
        r"perception.lag_s must be at least one step, "
        r"step_s = 0.1 s \(got 0.05\)",
    )


@pytest.mark.parametrize(
    ("table", "message"),
    [
        (
            'box = "two_frame"\n[perception.box_settings]\nwindow_s = 0.3',
            r"perception.box_settings is not read",
        ),
        (
            'box = "two_frame_lead"\n[perception.box_settings]\nwindow_s = 0.3',
            r"perception.box_settings.window_s is not read by box = 'two_frame_lead' \(.*\) \(got 0.3\)",
        ),
    ],
)
def test_a_box_setting_the_box_never_reads_is_refused(tmp_path: Path, table: str, message: str) -> None:
    # these ran as silent no-ops (the same metrics whatever the value)
    refused(tmp_path, BASE + "\n[perception]\n" + table + "\n", message)


@pytest.mark.parametrize("vid", ["ego,0", "ego 0", "a|b", "x;y", "q'", "<e>", ""])
def test_vehicle_ids_sumo_rejects(tmp_path: Path, vid: str) -> None:
    refused(tmp_path, sub('id = "ego0"', f'id = "{vid}"'), r"ego\[0\].id is not a valid SUMO vehicle id")
    refused(tmp_path, sub('id = "lead"', f'id = "{vid}"'), r"lead.id is not a valid SUMO vehicle id")


@pytest.mark.parametrize("name", ["../../escaped", "a/b", "..", ".hidden", "~x", "c:\\\\x", ""])
def test_name_that_escapes_the_output_folder(tmp_path: Path, name: str) -> None:
    refused(tmp_path, sub('name = "r"', f'name = "{name}"'), r"name must be a plain file name")


def test_lead_behind_or_overlapping_the_ego(tmp_path: Path) -> None:
    placed = sub("gap_m = 25.0", "position_m = 200.0")
    refused(tmp_path, placed, r"lead.start_position_m places the lead behind or overlapping 'ego0'")
    overlap = sub("gap_m = 25.0", "position_m = 147.0")  # 2 m into the lead's 4.9 m body
    refused(
        tmp_path, overlap, r"lead.start_position_m places the lead behind or overlapping 'ego0'.* \(got 150\)"
    )
    two = sub("gap_m = 25.0", "position_m = 120.0") + '\n[[ego]]\nid = "ego1"\nlane = 1\nposition_m = 118.0\n'
    refused(tmp_path, two.replace("[lead]", "[[ego]]\n", 0), r"ego\[1\].position_m places 'ego1' overlapping")


def test_ring_lead_more_than_one_lap_away(tmp_path: Path) -> None:
    ring = sub(str(NETS / "highway.net.xml"), str(NETS / "ring.net.xml"))
    ring = sub("lane = 1", "lane = 0", ring)
    ring = sub("speed_mps = 15.0", "speed_mps = 10.0", ring)
    ring = sub(
        "start_position_m = 150.0\nspeed_mps = 15.0", "start_position_m = 450.0\nspeed_mps = 10.0", ring
    )
    refused(
        tmp_path, ring, r"lead.start_position_m is more than one lap of the 300(\.\d+)? m loop route away"
    )


def test_alpha_whose_quantile_is_infinite_for_the_scores(tmp_path: Path) -> None:
    ctrl = '\n[controller]\nname = "fixed_alpha_tube"\nalpha = 1e-6\n'
    refused(
        tmp_path,
        BASE + ctrl,
        r"controller.alpha has an infinite conformal quantile with the 8000 calibration "
        r"scores of the ensemble 'all_conditions'.*\(got 1e-06\)",
    )
    refused(
        tmp_path,
        BASE + ctrl + '\n[perception]\nprovider = "oracle"\n',
        r"controller.alpha has an infinite "
        r"conformal quantile with the 10000 calibration scores of the provider 'oracle'",
    )
    floor = "\n[controller.settings]\nalpha_floor = 0.00001\n"
    refused(tmp_path, BASE + floor, r"controller.settings.alpha_floor has an infinite conformal quantile")


def test_alpha_refused_after_a_cli_override(tmp_path: Path) -> None:
    p = tmp_path / "r.toml"
    p.write_text(BASE + '\n[controller]\nalpha = 1e-6\n\n[perception]\nprovider = "oracle"\n')
    s = load_scenario(p)  # conformal_tube ignores controller.alpha
    with pytest.raises(ScenarioError, match=re.escape(str(p)) + r": controller.alpha has an infinite"):
        s.with_overrides(controller="fixed_alpha_tube")


def test_camera_the_model_was_not_trained_for(tmp_path: Path) -> None:
    cam = BASE + "\n[camera]\nwidth_px = 64\n"
    refused(
        tmp_path,
        cam,
        r"camera.width_px differs from the camera the ensemble 'all_conditions' was trained for "
        r"\(width_px = 128\).*\(got 64\)",
    )
    p = tmp_path / "ok.toml"
    p.write_text(cam + '\n[perception]\nprovider = "oracle"\n')  # the oracle sees no images
    s = load_scenario(p)
    with pytest.raises(ScenarioError, match=r"camera.width_px differs"):
        s.with_overrides(perception="ensemble")


@pytest.mark.parametrize(
    ("xml", "message"),
    [
        ("<routes><vehicle id='a'", r"routes is not valid XML"),
        ("<additionals/>", r"routes must have a <routes> root element"),
        (
            "<routes><vType id='t' accel='fast'/></routes>",
            r"routes vType 't' attribute accel must be a number",
        ),
        (
            "<routes><vType id='t' length='-4'/></routes>",
            r"routes vType 't' attribute length must be in \(0, inf\]",
        ),
        (
            "<routes><vType id='t' sigma='2'/></routes>",
            r"routes vType 't' attribute sigma must be in \[0, 1\]",
        ),
        ("<routes><vType id='t' tau='0'/></routes>", r"routes vType 't' attribute tau must be in \(0, inf\]"),
        (
            "<routes><vType id='t' carFollowModel='Bogus'/></routes>",
            r"routes vType 't' attribute carFollowModel 'Bogus' is not",
        ),
        (
            "<routes><vType id='t' vClass='spaceship'/></routes>",
            r"routes vType 't' attribute vClass 'spaceship' is not",
        ),
        (
            "<routes><vType id='t' speedFactor='fast'/></routes>",
            r"routes vType 't' attribute speedFactor must be a number",
        ),
        (
            "<routes><vType id='ego_t'/></routes>",
            r"routes defines vType 'ego_t', a type the simulation defines",
        ),
        ("<routes><vType id='a,b'/></routes>", r"routes has a vType with an invalid id 'a,b'"),
        (
            "<routes><vehicle id='x' type='nope' depart='0'/></routes>",
            r"routes <vehicle> 'x' uses vType 'nope'",
        ),
        (
            "<routes><vehicle id='ego0' depart='0'/></routes>",
            r"routes has a <vehicle> id 'ego0' that the scenario",
        ),
    ],
)
def test_routes_file_whose_xml_or_vtypes_are_broken(tmp_path: Path, xml: str, message: str) -> None:
    rou = tmp_path / "extra.rou.xml"
    rou.write_text(xml)
    refused(tmp_path, sub("step_s = 0.1", 'step_s = 0.1\nroutes = "extra.rou.xml"'), message + r".*\(got '")


def test_cli_exits_2_before_sumo_without_traceback(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from cosim.cli import main

    p = tmp_path / "bad_id.toml"
    p.write_text(sub('id = "ego0"', 'id = "ego,0"'))
    assert main(["run", str(p), "--out", str(tmp_path / "o"), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "bad_id.toml: ego[0].id" in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize(
    "argv",
    [
        ["--help"],
        ["run", "--help"],
        ["evaluate", "--help"],
        ["train", "--help"],
        ["kinematic", "--help"],
        ["run", "{bad}"],
        ["scenarios"],
    ],
)
def test_help_and_refusals_do_not_import_torch(tmp_path: Path, argv: list[str]) -> None:
    """Lazy imports: `cosim --help` and a refused scenario stay fast (torch costs seconds to import)."""
    import subprocess
    import sys

    bad = tmp_path / "cam.toml"
    bad.write_text(BASE + "\n[camera]\nwidth_px = 64\n")  # needs the model card, not the model
    args = [a.format(bad=bad) for a in argv]
    code = (
        "import sys; from cosim.cli import main; rc = main(sys.argv[1:]); "
        "print('TORCH' if 'torch' in sys.modules else 'NO_TORCH', rc)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, *args], capture_output=True, text=True, cwd=ROOT, timeout=120
    )
    assert out.stdout.split()[-2:] == ["NO_TORCH", "2" if "{bad}" in argv else "0"], out.stdout + out.stderr


def test_lag_with_the_windowed_box_runs_with_a_note(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the windowed box (the default) does not read lag_s: said on stderr, not refused (a file written for the
    # paper's box still runs; an ensemble without a dv calibration falls back to a box that reads it)
    from cosim.cli import main

    p = tmp_path / "r.toml"
    p.write_text(
        sub("duration_s = 5.0", "duration_s = 1.0") + '\n[perception]\nprovider = "oracle"\nlag_s = 0.5\n'
    )
    assert main(["run", str(p), "--out", str(tmp_path / "o"), "--no-progress", "--no-render"]) == 0
    assert "perception.lag_s = 0.5 is not read by the windowed box" in capsys.readouterr().err
    p.write_text(p.read_text().replace("lag_s = 0.5", 'lag_s = 0.5\nbox = "two_frame_lead"'))
    assert main(["run", str(p), "--out", str(tmp_path / "o2"), "--no-progress", "--no-render"]) == 0
    assert "is not read" not in capsys.readouterr().err
