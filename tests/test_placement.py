"""The start plan of a scenario's vehicles (cosim.placement): refused before a run folder or a study is made."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from cosim.cli import main
from cosim.placement import plan_vehicles
from cosim.scenario import ScenarioError, load_scenario

SCEN = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _crowded(tmp_path: Path, vehicles: int = 400) -> Path:
    text = (SCEN / "highway_traffic.toml").read_text()
    text = text.replace('network = "networks/', f'network = "{SCEN}/networks/')
    text = text.replace("vehicles = 45", f"vehicles = {vehicles}")
    p = tmp_path / "crowded.toml"
    p.write_text(text)
    return p


def test_plan_places_every_vehicle_apart_and_is_seeded() -> None:
    s = load_scenario(SCEN / "highway_traffic.toml")
    plan = plan_vehicles(s)
    bg = [v for v in plan.vehicles if v.type.startswith("bg_")]
    assert len(bg) == s.traffic.vehicles
    assert plan.ego_ids == ["ego0"]
    for lane in {v.lane for v in bg}:
        fronts = sorted(v.front_m for v in plan.vehicles if v.lane == lane)
        gaps = [b - a for a, b in zip(fronts, fronts[1:])]
        assert min(gaps) >= s.traffic.min_gap_m  # front to front: at least one car plus the gap
    assert plan_vehicles(s).vehicles == plan.vehicles
    other = plan_vehicles(dataclasses.replace(s, seed=s.seed + 1)).vehicles
    assert other != plan.vehicles


def test_plan_refuses_traffic_that_cannot_fit(tmp_path: Path) -> None:
    s = load_scenario(_crowded(tmp_path))
    with pytest.raises(
        ScenarioError, match=r"crowded.toml: traffic.vehicles cannot place \d+ vehicles on lane"
    ):
        plan_vehicles(s)


def test_run_refuses_it_before_the_run_folder_is_made(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    assert (
        main(["run", str(_crowded(tmp_path)), "--out", str(out), "--no-render", "--perception", "oracle"])
        == 2
    )
    assert "traffic.vehicles cannot place" in capsys.readouterr().err
    assert not out.exists()


def test_study_refuses_a_point_whose_traffic_cannot_fit(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    base = _crowded(tmp_path, vehicles=45)
    study = tmp_path / "study.toml"
    study.write_text(
        f'name = "crowd"\nscenario = "{base.name}"\nperceptions = ["oracle"]\nrender = false\n'
        '[sampler]\nkind = "grid"\n[axes]\n"traffic.vehicles" = [45, 400]\n'
    )
    out = tmp_path / "out"
    assert main(["study", str(study), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert "traffic.vehicles = 400" in err and "cannot place" in err
    assert main(["study", str(study), "--out", str(out)]) == 2
    assert not (out / "episodes").exists()
