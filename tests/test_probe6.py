"""probe6: held-out scenarios of the shipped families, run end to end and their outputs cross-checked (bugs found,
each with its test; small and fast: a few seconds of simulated time at most)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cosim.scenario import dump_scenario, load_scenario

ROOT = Path(__file__).resolve().parent.parent
HIGHWAY = ROOT / "sumo_scenarios" / "networks" / "highway.net.xml"


def _scenario(tmp: Path, name: str, body: str) -> Path:
    p = tmp / f"{name}.toml"
    p.write_text(
        f'name = "{name}"\nduration_s = 2.0\nnetwork = "{HIGHWAY}"\n'
        "[[ego]]\ngap_m = 30.0\nspeed_mps = 14.0\n"
        "[lead]\nstart_position_m = 200.0\nspeed_mps = 14.0\n" + body,
        encoding="utf-8",
    )
    return p


@pytest.mark.parametrize("box", ["two_frame", "two_frame_lead", "windowed"])
def test_the_resolved_scenario_of_every_box_loads_again(tmp_path: Path, box: str) -> None:
    # the run folder's scenario.toml (and every study episode's) must rerun with `cosim run`: with the paper's
    # box = "two_frame" it carried the [perception.box_settings] that the loader refuses for that box
    s = load_scenario(_scenario(tmp_path, "b", f'[perception]\nprovider = "noisy"\nbox = "{box}"\n'))
    dumped = tmp_path / "scenario.toml"
    dump_scenario(s, dumped)
    again = load_scenario(dumped)
    assert again.perception == s.perception


def test_a_study_over_a_two_frame_base_runs_its_episodes(tmp_path: Path) -> None:
    # each worker loads its episode's scenario.toml: every episode of such a study failed with a ScenarioError
    import json

    from cosim.cli import main

    _scenario(
        tmp_path,
        "base",
        '[lead.manoeuvre]\nkind = "brake"\ndecel_mps2 = 3.0\nat_s = 0.5\nto_speed_mps = 10.0\n'
        '[perception]\nprovider = "noisy"\nbox = "two_frame"\nlag_s = 0.5\n',
    )
    study = tmp_path / "st.toml"
    study.write_text(
        'scenario = "base.toml"\ncontrollers = ["conformal_tube"]\nrender = false\n'
        '[axes]\n"lead.manoeuvre.decel_mps2" = [2.0, 4.0]\n',
        encoding="utf-8",
    )
    out = tmp_path / "out"
    assert main(["study", str(study), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    results = [json.loads(p.read_text()) for p in sorted(out.glob("episodes/*/result.json"))]
    assert len(results) == 2
    assert all(r["status"] == "ok" for r in results), [r.get("error") for r in results]


def _run(tmp: Path, scenario: Path, *extra: str) -> Path:
    from cosim.cli import main

    out = tmp / f"run_{scenario.stem}"
    assert main(["run", str(scenario), "--out", str(out), "--no-progress", *extra]) == 0
    return out


def test_trace_parquet_holds_no_fault_as_null_as_it_does_every_missing_value(tmp_path: Path) -> None:
    # the CSV's empty cell was written to trace.parquet as "" (lead_id, equally empty, as null): a reader
    # selecting `fault IS NOT NULL` got every step as a faulted one
    import pyarrow.parquet as pq

    out = _run(tmp_path, _scenario(tmp_path, "f", '[perception]\nprovider = "oracle"\n'), "--no-render")
    fault = pq.read_table(out / "trace.parquet").column("fault")
    assert fault.null_count == len(fault) > 0


def test_the_rerun_command_of_a_study_without_rendering_reruns_without_rendering(tmp_path: Path) -> None:
    # report.md's rerun line ran the episode with rendering: its metrics.json said render = true where the
    # episode's said false (and an oracle / noisy rerun paid for images nobody reads)
    import json
    import re
    import shlex

    from cosim.cli import main

    _scenario(tmp_path, "base", '[perception]\nprovider = "oracle"\n')
    study = tmp_path / "st.toml"
    study.write_text(
        'scenario = "base.toml"\nrender = false\n[axes]\n"ego[0].gap_m" = [25.0]\n', encoding="utf-8"
    )
    out = tmp_path / "out"
    assert main(["study", str(study), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    cmd = re.findall(r"`cosim run ([^`]+)`", (out / "report.md").read_text())
    assert len(cmd) == 1
    args = shlex.split(cmd[0])
    assert "--no-render" in args
    args[args.index("--out") + 1] = str(tmp_path / "rerun")
    assert main(["run", *args, "--no-progress"]) == 0
    (episode,) = [json.loads(p.read_text()) for p in out.glob("episodes/*/result.json")]
    rerun = json.loads((tmp_path / "rerun" / "metrics.json").read_text())
    assert rerun["render"] is episode["metrics"]["render"] is False


def test_a_cutter_alongside_is_a_collision_of_the_ego_without_a_gap_to_its_lead_of_0(tmp_path: Path) -> None:
    # docs/metrics.md said `collision` is "an ego touched its lead": a cut-in forced while the cutter is alongside
    # the ego side-swipes it, the run ends on that collision, and the gap to the lead never came near 0
    import json

    from cosim.metrics import METRICS

    body = (
        '[perception]\nprovider = "oracle"\n[traffic]\nlane_change_duration_s = 1.0\n'
        "[traffic.cut_in]\nat_s = 1.0\nfrom_lane = 1\nahead_m = 2.0\nspeed_mps = 10.0\n"
    )
    out = _run(tmp_path, _scenario(tmp_path, "c", body), "--no-render")
    m = json.loads((out / "metrics.json").read_text())
    assert m["collision"] is True and m["end_reason"] == "collision"
    assert m["min_gap_m"] > 10.0
    assert {c["victim"] for c in m["collision_info"]["contacts"]} | {
        c["collider"] for c in m["collision_info"]["contacts"]
    } >= {"cutter"}
    doc = METRICS["collision"].description
    assert "touched its lead" not in doc and "any other vehicle" in doc


def test_the_scenario_readme_lists_every_shipped_scenario_and_network() -> None:
    # the README's "table of shipped scenarios" left out five of them (curve_follow, grid_follow, emergency_stop,
    # emergency_stop_moderate, steady_following) and the networks table the curve and the grid
    from cosim.scenario import shipped_scenarios

    text = (ROOT / "sumo_scenarios" / "README.md").read_text()
    missing = [p.name for p in shipped_scenarios() if f"| `{p.name}` |" not in text]
    missing += [
        p.name
        for p in (ROOT / "sumo_scenarios" / "networks").glob("*.net.xml")
        if f"| `{p.name}` |" not in text
    ]
    assert not missing


def test_the_replay_of_a_krauss_lead_plays_it_back_as_the_docs_say(tmp_path: Path) -> None:
    # the docs named only a *scripted* lead among the replayed vehicles; a krauss / eidm lead is replayed too
    # (in replay.fcd.xml, not in replay.rou.xml), which is what keeps the egos' lead as it was in the run
    body = '[perception]\nprovider = "oracle"\n'
    p = _scenario(tmp_path, "k", body)
    p.write_text(p.read_text().replace("[lead]\n", '[lead]\nbehaviour = "krauss"\n'), encoding="utf-8")
    out = _run(tmp_path, p, "--no-render")
    assert 'id="lead"' in (out / "replay.fcd.xml").read_text()
    assert 'id="lead"' not in (out / "replay.rou.xml").read_text()
    arch = (ROOT / "docs" / "ARCHITECTURE.md").read_text()
    assert "egos, a scripted lead, a cutter" not in arch
    assert "The egos, the scripted lead" not in (out / "run.sumocfg").read_text()


def test_ssm_min_ttc_counts_a_car_closing_from_behind_as_its_doc_says(tmp_path: Path) -> None:
    # ego0 never closes on its lead (min_ttc_s null), yet SUMO's SSM device gives it the TTC of ego1 closing on it
    # from behind: docs/metrics.md called it "minimum TTC (per ego)", read beside min_ttc_s as the ego's own
    import json

    from cosim.metrics import METRICS

    p = tmp_path / "t.toml"
    p.write_text(
        f'duration_s = 2.0\nnetwork = "{HIGHWAY}"\n'
        "[[ego]]\ngap_m = 40.0\nspeed_mps = 15.0\n[[ego]]\ngap_m = 30.0\nspeed_mps = 22.0\n"
        "[lead]\nstart_position_m = 200.0\nspeed_mps = 15.0\nprofile = [[0.0, 15.0], [2.0, 15.0]]\n"
        '[perception]\nprovider = "oracle"\n[controller.settings]\nv_set_mps = 15.0\n',
        encoding="utf-8",
    )
    m = json.loads((_run(tmp_path, p, "--no-render") / "metrics.json").read_text())
    front, back = m["egos"]["ego0"], m["egos"]["ego1"]
    assert front["min_ttc_s"] is None and front["ssm_min_ttc_s"] == pytest.approx(back["ssm_min_ttc_s"])
    assert "from behind" in METRICS["ssm_min_ttc_s"].description


def test_the_rerun_line_of_a_regress_case_without_rendering_says_no_render(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # as the study report's: the out-of-tolerance table's rerun line ran a render = false case with rendering
    import json

    from cosim.cli import main

    _scenario(tmp_path, "r", '[perception]\nprovider = "noisy"\n')
    suite = tmp_path / "s.toml"
    suite.write_text('[[case]]\nscenario = "r.toml"\nrender = false\n', encoding="utf-8")
    assert main(["regress", str(suite), "--update", "--no-progress"]) == 0
    ref_path = tmp_path / "s.reference.json"
    ref = json.loads(ref_path.read_text())
    (case,) = ref
    ref[case]["min_gap_m"] += 1.0
    ref_path.write_text(json.dumps(ref), encoding="utf-8")
    capsys.readouterr()
    assert main(["regress", str(suite), "--keep", str(tmp_path / "keep"), "--no-progress"]) == 1
    (line,) = [x for x in capsys.readouterr().out.splitlines() if x.strip().startswith("rerun")]
    assert line.endswith("--no-render")
