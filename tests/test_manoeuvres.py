"""Parametric lead manoeuvres: the compiled profile, the scenario keys and their refusals, and SUMO following the
braking exactly."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from cosim.manoeuvres import MANOEUVRES, Brake, StopAndGo
from cosim.scenario import ScenarioError, dump_scenario, load_scenario

ROOT = Path(__file__).resolve().parent.parent
HIGHWAY = ROOT / "sumo_scenarios" / "networks" / "highway.net.xml"

BASE = f"""
name = "m"
duration_s = 12.0
network = "{HIGHWAY}"

[[ego]]
id = "ego0"
lane = 1
gap_m = 40.0
speed_mps = 18.0

[lead]
start_position_m = 250.0
speed_mps = 18.0
"""


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "m.toml"
    p.write_text(text)
    return p


def test_registry_lists_both_kinds() -> None:
    assert MANOEUVRES.names() == ("brake", "stop_and_go")
    assert MANOEUVRES.get("brake") is Brake


def test_brake_profile_decelerates_exactly_then_resumes() -> None:
    ts, vs = Brake(at_s=2.0, decel_mps2=4.0, to_speed_mps=2.0, hold_s=3.0, resume_accel_mps2=1.0).profile(
        18.0, 60
    )
    assert ts == (0.0, 2.0, 6.0, 9.0, 25.0)
    assert vs == (18.0, 18.0, 2.0, 2.0, 18.0)
    grid = np.arange(0.0, 30.0, 0.1)
    v = np.interp(grid, ts, vs)
    a = np.diff(v) / 0.1
    assert a.min() == pytest.approx(-4.0) and a.max() == pytest.approx(1.0)


def test_stop_and_go_cycles_cover_the_horizon() -> None:
    m = StopAndGo(period_s=20.0, dwell_s=4.0, low_speed_mps=0.0, decel_mps2=3.0, accel_mps2=1.5, at_s=1.0)
    ts, vs = m.profile(12.0, until_s=100.0)
    assert all(b > a for a, b in zip(ts, ts[1:]))
    # every cycle that starts before the horizon is there (81 s); the next one would start after it (101 s)
    assert ts[-4] == pytest.approx(81.0) and ts[-1] == pytest.approx(97.0)
    v = np.interp(np.arange(0.0, 100.0, 0.05), ts, vs)
    a = np.diff(v) / 0.05
    assert a.min() == pytest.approx(-3.0) and a.max() == pytest.approx(1.5)
    # the speed repeats with the period
    assert np.interp(31.0 + 7.0, ts, vs) == pytest.approx(np.interp(11.0 + 7.0, ts, vs))
    assert m.check(12.0) is None
    assert m.check(12.0 + 60.0) is not None  # ramps no longer fit the period


def test_scenario_reads_dumps_and_round_trips_a_manoeuvre(tmp_path: Path) -> None:
    text = BASE + '\n[lead.manoeuvre]\nkind = "brake"\nat_s = 3.0\ndecel_mps2 = 6.0\nhold_s = 20.0\n'
    s = load_scenario(write(tmp_path, text))
    assert s.lead.manoeuvre == Brake(at_s=3.0, decel_mps2=6.0, hold_s=20.0)
    ts, vs = s.lead.speed_profile(s.duration_s)
    assert ts[:3] == (0.0, 3.0, 6.0) and vs[:3] == (18.0, 18.0, 0.0)
    out = tmp_path / "dump.toml"
    dump_scenario(s, out)
    assert load_scenario(out) == s
    # the default hold (inf: held to the end) survives the round trip too
    s2 = load_scenario(write(tmp_path, BASE + '\n[lead.manoeuvre]\nkind = "brake"\ndecel_mps2 = 5\n'))
    assert math.isinf(s2.lead.manoeuvre.hold_s)
    dump_scenario(s2, out)
    assert load_scenario(out) == s2


@pytest.mark.parametrize(
    ("table", "message"),
    [
        ('kind = "swerve"', r"lead.manoeuvre.kind must be one of brake, stop_and_go \(got 'swerve'\)"),
        ("decel_mps2 = 6.0", r"lead.manoeuvre.kind is required"),
        ('kind = "brake"', r"lead.manoeuvre.decel_mps2 is required"),
        ('kind = "brake"\ndecel_mps2 = 0', r"lead.manoeuvre.decel_mps2 must be > 0 \(got 0\)"),
        ('kind = "brake"\ndecel_mps2 = -3', r"lead.manoeuvre.decel_mps2 must be > 0 \(got -3\)"),
        ('kind = "brake"\ndecel_mps2 = "6"', r"lead.manoeuvre.decel_mps2 must be a number \(got '6'\)"),
        ('kind = "brake"\ndecel_mps2 = 6\nto_speed_mps = 20', r"lead.manoeuvre.to_speed_mps must be below"),
        ('kind = "brake"\ndecel_mps2 = 6\nat_s = -1', r"lead.manoeuvre.at_s must be >= 0 \(got -1\)"),
        ('kind = "brake"\ndecel_mps2 = 6\nperiod_s = 3', r"unknown key 'lead.manoeuvre.period_s'"),
        ('kind = "stop_and_go"\nperiod_s = 5', r"lead.manoeuvre.period_s must fit braking, dwell"),
        ('kind = "stop_and_go"\nlow_speed_mps = 30', r"lead.manoeuvre.low_speed_mps must be below"),
    ],
)
def test_bad_manoeuvres_are_refused_with_file_and_key(tmp_path: Path, table: str, message: str) -> None:
    p = write(tmp_path, BASE + "\n[lead.manoeuvre]\n" + table + "\n")
    with pytest.raises(ScenarioError, match=re.escape(str(p)) + ": " + message):
        load_scenario(p)


def test_manoeuvre_conflicts_with_profile_and_with_other_behaviours(tmp_path: Path) -> None:
    both = BASE + 'profile = [[0.0, 18.0]]\n\n[lead.manoeuvre]\nkind = "brake"\ndecel_mps2 = 6\n'
    with pytest.raises(ScenarioError, match=r"lead.manoeuvre conflicts with profile: give one of them"):
        load_scenario(write(tmp_path, both))
    krauss = BASE.replace("[lead]", '[lead]\nbehaviour = "krauss"') + '\n[lead.manoeuvre]\nkind = "brake"\n'
    with pytest.raises(ScenarioError, match=r"lead.manoeuvre only applies to behaviour = 'profile'"):
        load_scenario(write(tmp_path, krauss))
    capped = BASE + 'max_decel_mps2 = 5.0\n\n[lead.manoeuvre]\nkind = "brake"\ndecel_mps2 = 6\n'
    with pytest.raises(
        ScenarioError, match=r"lead.manoeuvre.decel_mps2 exceeds lead.max_decel_mps2 = 5 \(got 6\)"
    ):
        load_scenario(write(tmp_path, capped))


@pytest.mark.parametrize("decel", [4.0, 7.5])
def test_sumo_lead_brakes_at_exactly_the_manoeuvre_deceleration(tmp_path: Path, decel: float) -> None:
    import libsumo

    from cosim.session import SumoSession

    text = (
        BASE + f'\n[lead.manoeuvre]\nkind = "brake"\nat_s = 2.0\ndecel_mps2 = {decel}\nto_speed_mps = 3.0\n'
    )
    s = load_scenario(write(tmp_path, text))
    speeds = []
    with SumoSession(s) as sim:
        while sim.time_s < 10.0 - 1e-9:
            sim.step()
            speeds.append((sim.time_s, libsumo.vehicle.getSpeed("lead")))
    t = np.array([x[0] for x in speeds])
    v = np.array([x[1] for x in speeds])
    braking = (t > 2.0 + 1e-6) & (t < 2.0 + (18.0 - 3.0) / decel - 1e-6)
    assert v[np.searchsorted(t, 2.0 - 1e-6)] == pytest.approx(18.0)
    a = np.diff(v) / 0.1
    assert np.allclose(a[braking[1:] & braking[:-1]], -decel, atol=1e-6)
    assert v[-1] == pytest.approx(3.0)


def test_run_says_when_the_manoeuvre_never_starts(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from cosim.cli import main

    p = write(
        tmp_path,
        BASE.replace("duration_s = 12.0", "duration_s = 2.0") + '\n[lead.manoeuvre]\nkind = "brake"\n'
        "decel_mps2 = 6\nat_s = 4\n",
    )
    out = tmp_path / "run"
    assert (
        main(["run", str(p), "--out", str(out), "--no-render", "--perception", "oracle", "--no-progress"])
        == 0
    )
    assert (
        "lead.manoeuvre.at_s = 4 is not before the end of the run (duration_s = 2)" in capsys.readouterr().err
    )
