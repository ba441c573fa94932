"""Traffic scale: equipped background cars (traffic.equipped_fraction) and the traffic metrics of a study episode."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from types import SimpleNamespace

import pytest

from cosim.scenario import load_scenario
from cosim.study.traffic import TrafficMonitor, string_stability

ROOT = Path(__file__).resolve().parent.parent
BASE = ROOT / "sumo_scenarios" / "studies" / "penetration_base.toml"


def _rec(ego: str, lead: str | None, v: float) -> SimpleNamespace:
    return SimpleNamespace(ego_id=ego, truth=SimpleNamespace(lead_id=lead, ego_speed_mps=v))


def test_string_gain_is_the_speed_spread_ratio_of_an_ego_to_its_ego_leader() -> None:
    recs = []
    for k in range(50):
        wave = 1.0 if k % 10 < 5 else -1.0
        recs += [_rec("a", "x", 20 + wave), _rec("b", "a", 20 + 0.5 * wave), _rec("c", "bg3", 20 + 3 * wave)]
    m = string_stability(recs)
    assert m["string_pairs"] == 1 and m["string_gain_median"] == pytest.approx(0.5)  # c follows a non-ego


def test_flow_counts_crossings_of_the_median_start_position() -> None:
    mon = TrafficMonitor(lanes=2, step_s=1.0)
    mon.sample({"a": (0.0, 10.0), "b": (10.0, 10.0), "c": (20.0, 10.0)})  # median start: 10 m
    mon.sample({"a": (10.0, 10.0), "b": (20.0, 10.0), "c": (30.0, 10.0)})  # a crosses (b starts on the point)
    m = mon.metrics()
    assert m["traffic_mean_speed_mps"] == 10.0
    assert m["traffic_flow_vph"] == pytest.approx(1 / (2 / 3600)) and m[
        "traffic_flow_vph_per_lane"
    ] == pytest.approx(900)


@pytest.mark.slow
def test_equipped_fraction_turns_background_cars_into_controlled_egos() -> None:
    from cosim.study.episode import episode_metrics

    s = load_scenario(BASE)
    s = dataclasses.replace(
        s, duration_s=3.0, traffic=dataclasses.replace(s.traffic, vehicles=40, equipped_fraction=0.25)
    )
    m = episode_metrics(s, render=False)
    eq = [e for e in m["egos"] if e.startswith("eq")]
    assert len(eq) == 10 and m["egos_n"] == 11  # 25 % of 40, plus ego0
    assert m["traffic_mean_speed_mps"] > 5.0 and m["traffic_flow_vph"] is not None
    assert "string_pairs" in m
    none = episode_metrics(
        dataclasses.replace(s, traffic=dataclasses.replace(s.traffic, equipped_fraction=0.0)), render=False
    )
    assert none["egos_n"] == 1


@pytest.mark.slow
def test_cosim_run_with_many_egos_writes_one_summary_figure(tmp_path: Path) -> None:
    from cosim.cli import main

    text = (
        BASE.read_text()
        .replace("duration_s = 30.0", "duration_s = 2.0")
        .replace("vehicles = 150", "vehicles = 24")
    )
    text = text.replace("equipped_fraction = 0.1", "equipped_fraction = 0.25").replace(
        'network = "../networks/', f'network = "{ROOT}/sumo_scenarios/networks/'
    )
    p = tmp_path / "many.toml"
    p.write_text(text)
    assert main(["run", str(p), "--out", str(tmp_path / "o"), "--no-render", "--no-progress"]) == 0
    pngs = sorted(f.name for f in (tmp_path / "o").glob("*.png"))
    assert pngs == ["egos.png", "fig8.png"], pngs  # 7 egos: ego 0's panels and one figure of them all


def test_cosim_run_writes_the_traffic_metrics_of_the_study_episode(tmp_path: Path) -> None:
    """A study episode rerun alone with `cosim run` gives the same metrics, the traffic-scale ones included (they
    were computed only inside study episodes, so a rerun's metrics.json lacked them)."""
    import json

    from cosim.cli import main
    from cosim.study.episode import episode_metrics
    from cosim.study.traffic import TRAFFIC_KEYS

    text = (
        BASE.read_text()
        .replace("duration_s = 30.0", "duration_s = 2.0")
        .replace("vehicles = 150", "vehicles = 24")
        .replace("equipped_fraction = 0.1", "equipped_fraction = 0.25")
        .replace('network = "../networks/', f'network = "{ROOT}/sumo_scenarios/networks/')
    )
    p = tmp_path / "traffic.toml"
    p.write_text(text)
    assert main(["run", str(p), "--out", str(tmp_path / "o"), "--no-render", "--no-progress"]) == 0
    run = json.loads((tmp_path / "o" / "metrics.json").read_text())
    episode = episode_metrics(load_scenario(p), render=False)
    from cosim.metrics import METRICS

    assert set(TRAFFIC_KEYS) <= set(METRICS)  # one vocabulary: suites and docs/metrics.md know them
    assert all(k in run for k in TRAFFIC_KEYS) and run["string_pairs"] >= 1
    assert run["traffic_mean_speed_mps"] > 5.0
    assert {k: run[k] for k in TRAFFIC_KEYS} == {k: episode[k] for k in TRAFFIC_KEYS}
    assert run["min_gap_m"] == episode["min_gap_m"]
