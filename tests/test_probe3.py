"""Held-out VALID inputs, round three (issues 7 and 9): studies, suites and the free-road metrics as a safety
engineer writes them from sumo_scenarios/README.md must run and give right, self-consistent outputs. Each test is
one probe that failed before its fix (the probe's log of every input tried is in the closing note of its stop)."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import pytest

from cosim.cli import main

ROOT = Path(__file__).resolve().parent.parent
NET = ROOT / "sumo_scenarios" / "networks" / "highway.net.xml"

BASE = f"""
name = "p3"
duration_s = 2.0
seed = 1
network = "{NET}"

[[ego]]
gap_m = 30.0
speed_mps = 15.0

[lead]
start_position_m = 150.0
speed_mps = 15.0

[lead.manoeuvre]
kind = "brake"
at_s = 0.5
decel_mps2 = 4.0
to_speed_mps = 8.0

[perception]
provider = "oracle"
"""


def test_the_reports_rerun_command_pastes_as_one_argument_for_a_folder_with_a_space(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """`cosim study ... --out "my study"`: the report's rerun command read `cosim run my study/episodes/...`, which
    the shell splits in two (`unrecognized arguments`); it is quoted now and reruns the episode to the same metrics."""
    folder = tmp_path / "my studies"
    folder.mkdir()
    (folder / "base scenario.toml").write_text(BASE)
    study = folder / "gap study.toml"
    study.write_text(
        'scenario = "base scenario.toml"\nrender = false\ncontrollers = ["nominal"]\n'
        '[axes]\n"ego[0].gap_m" = [25.0, 30.0]\n'
    )
    out = tmp_path / "my run"
    assert main(["study", str(study), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    commands = re.findall(r"`(cosim run [^`]+)`", (out / "report.md").read_text())
    assert len(commands) == 2
    argv = shlex.split(commands[0])
    # the study has render = false: the rerun says --no-render too (probe6)
    assert argv[:2] == ["cosim", "run"] and argv[3] == "--out" and argv[5:] == ["--no-render"]
    scenario = Path(argv[2])
    assert scenario.is_file() and scenario.parent.parent.parent == out
    rerun = tmp_path / "rerun"
    capsys.readouterr()
    assert main(["run", str(scenario), "--out", str(rerun), "--no-progress"]) == 0
    ran = json.loads((rerun / "metrics.json").read_text())
    result = json.loads((scenario.parent / "result.json").read_text())["metrics"]
    assert ran["min_gap_m"] == pytest.approx(result["min_gap_m"], rel=1e-12)
    assert ran["free_road_steps"] == result["free_road_steps"] == 0 and ran["free_road_read"] is None
    # a folder without shell characters reads as before (the committed reports do not change)
    assert shlex.quote("runs/braking/episodes/x/scenario.toml") == "runs/braking/episodes/x/scenario.toml"


def test_regress_keep_prints_a_rerun_line_that_pastes_as_one_argument(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """`cosim regress SUITE --keep "kept runs"`: the `rerun CASE: cosim run ...` line was not quoted either."""
    (tmp_path / "base.toml").write_text(BASE)
    suite = tmp_path / "suite.toml"
    suite.write_text(
        '[tolerances]\nmin_gap_m = { abs = 0.01 }\n[[case]]\nscenario = "base.toml"\ncontrollers = ["nominal"]\n'
        "render = false\n"
    )
    assert main(["regress", str(suite), "--update", "--no-progress"]) == 0
    ref_path = tmp_path / "suite.reference.json"
    ref = json.loads(ref_path.read_text())
    (case,) = ref
    ref[case]["min_gap_m"] += 0.5
    ref_path.write_text(json.dumps(ref))
    keep = tmp_path / "kept runs"
    capsys.readouterr()
    assert main(["regress", str(suite), "--keep", str(keep), "--no-progress"]) == 1
    line = next(x for x in capsys.readouterr().out.splitlines() if x.strip().startswith(f"rerun {case}:"))
    argv = shlex.split(line.split(":", 1)[1])
    # the case has render = false: the rerun says --no-render too (probe6)
    assert argv[:2] == ["cosim", "run"] and argv[3:] == ["--no-render"] and Path(argv[2]).is_file()


@pytest.mark.parametrize(
    ("box", "perceptions", "key", "message"),
    [
        (
            "windowed",
            '["noisy", "ensemble"]',
            "perception.lag_s",
            r"the windowed box .* lag_s applies to box",
        ),
        (
            "two_frame",
            '["noisy"]',
            "perception.box_settings.window_s",
            r"two_frame box .* reads no box_settings",
        ),
        ("two_frame_lead", '["noisy"]', "perception.box_settings.window_s", r"perception.lag_s apart"),
        (
            "two_frame",
            '["oracle"]',
            "perception.lag_s",
            r"only the noisy and ensemble perceptions have a state box",
        ),
        (
            "windowed",
            '["oracle", "ensemble"]',
            "perception.noisy.base_scale_m",
            r"only the noisy perception reads",
        ),
    ],
)
def test_a_perception_axis_no_provider_reads_is_refused(
    tmp_path: Path, box: str, perceptions: str, key: str, message: str
) -> None:
    """An axis on `perception.lag_s` with the default windowed box ran: two episodes per value, metrics identical
    to the last bit (the box fits over box_settings.window_s; lag_s is read by the two-frame boxes only)."""
    from cosim.study.spec import StudyError, load_study

    (tmp_path / "base.toml").write_text(
        BASE.replace('provider = "oracle"', f'provider = "noisy"\nbox = "{box}"')
    )
    study = tmp_path / "s.toml"
    study.write_text(f'scenario = "base.toml"\nperceptions = {perceptions}\n[axes]\n"{key}" = [0.5, 1.0]\n')
    with pytest.raises(
        StudyError, match=rf's.toml: axes."{re.escape(key)}" changes nothing in this study: .*{message}'
    ):
        load_study(study)
    # where a provider reads it, the axis stands
    ok = "two_frame_lead" if key == "perception.lag_s" else "windowed"
    (tmp_path / "base.toml").write_text(
        BASE.replace('provider = "oracle"', f'provider = "noisy"\nbox = "{ok}"')
    )
    study.write_text(f'scenario = "base.toml"\nperceptions = ["noisy"]\n[axes]\n"{key}" = [0.5, 1.0]\n')
    assert len(load_study(study).axes) == 1


def test_a_robustness_on_a_per_ego_metric_pools_the_egos(tmp_path: Path) -> None:
    """`robustness = "ssm_min_ttc_s"` (SUMO's SSM TTC, a suggested robustness) read inf for every episode: the
    SSM values are per ego only, never pooled, so the cross-entropy search ran blind. It is the egos' lowest now."""
    from cosim.scenario import load_scenario
    from cosim.study.episode import episode_metrics
    from cosim.study.results import robustness

    two = BASE.replace("[lead]", "[[ego]]\ngap_m = 20.0\nspeed_mps = 15.0\n\n[lead]")
    (tmp_path / "two.toml").write_text(two)
    m = episode_metrics(load_scenario(tmp_path / "two.toml"), render=False)
    assert "ssm_min_ttc_s" not in m  # the shape that hid it: per ego only
    per_ego = [e["ssm_min_ttc_s"] for e in m["egos"].values()]
    assert len(per_ego) == 2 and all(v is not None for v in per_ego)
    assert robustness(m, 10.0, "ssm_min_ttc_s") == min(per_ego)
    assert robustness(m, 10.0, "ssm_min_ttc_s - d_s") == pytest.approx(min(per_ego) - 10.0)
    assert robustness(m, 10.0, "min_gap_m") == m["min_gap_m"]  # a pooled metric reads as before


def test_cosim_report_rebuilds_a_search_report_whose_robustness_is_all_inf_unchanged(tmp_path: Path) -> None:
    """A cross-entropy search whose episodes never close on the lead (min_ttc_s inf everywhere): the live report
    showed min robustness `inf`, `cosim report` (from sampler.json, where inf is null) showed `-`."""
    never_closing = re.sub(
        r"(?s)\[lead\].*?(?=\[perception\])", "[lead]\nstart_position_m = 150.0\nspeed_mps = 25.0\n\n", BASE
    )
    (tmp_path / "base.toml").write_text(never_closing)
    study = tmp_path / "s.toml"
    study.write_text(
        'scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n'
        '[sampler]\nkind = "cross_entropy"\nsamples = 2\nbatch = 2\nrobustness = "min_ttc_s"\n'
        '[axes]\n"ego[0].gap_m" = { low = 20.0, high = 40.0 }\n'
    )
    out = tmp_path / "out"
    assert main(["study", str(study), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    live = (out / "report.md").read_text()
    assert "## Falsification" in live
    assert main(["report", str(out)]) == 0
    assert (out / "report.md").read_text() == live


def test_unquoted_dotted_axis_keys_read_as_the_dotted_keys(tmp_path: Path) -> None:
    """`[axes]` with `lead.manoeuvre.decel_mps2 = [4.0, 8.0]` (valid TOML: nested tables) or an
    `[axes.lead.manoeuvre]` table was refused as `axes."lead" range takes low, high and (grid) levels only`."""
    from cosim.study.spec import StudyError, load_study

    (tmp_path / "base.toml").write_text(BASE)
    study = tmp_path / "s.toml"
    study.write_text(
        'scenario = "base.toml"\nrender = false\n[sampler]\nkind = "random"\nsamples = 2\n'
        '[axes]\n"ego[0].gap_m" = [20.0, 30.0]\nlead.speed_mps = [14.0, 16.0]\n'
        "[axes.lead.manoeuvre]\ndecel_mps2 = { low = 3.0, high = 6.0 }\n"
    )
    spec = load_study(study)
    assert [a.key for a in spec.axes] == ["ego[0].gap_m", "lead.speed_mps", "lead.manoeuvre.decel_mps2"]
    assert spec.axes[2].low == 3.0 and spec.axes[2].high == 6.0
    # a table with a range key stays a range, and its typo is named under the whole dotted key
    study.write_text('scenario = "base.toml"\n[axes]\nlead.manoeuvre.decel_mps2 = { low = 3.0, hgh = 6.0 }\n')
    with pytest.raises(
        StudyError, match=r'axes."lead.manoeuvre.decel_mps2" range takes low, high .*\(got .hgh.\)'
    ):
        load_study(study)


def test_unquoted_dotted_tolerance_names_read_as_the_dotted_names(tmp_path: Path) -> None:
    """`[tolerances]` with `egos.ego1.min_gap_m = { abs = 0.05 }` unquoted (TOML: nested tables) was refused as
    `tolerances.egos must be a table { abs = ..., rel = ... }`."""
    from cosim.study.suite import SuiteError, load_suite

    (tmp_path / "base.toml").write_text(BASE)
    suite = tmp_path / "suite.toml"
    head = "[tolerances]\nmin_gap_m = { abs = 0.01 }\negos.ego1.min_gap_m = { abs = 0.05, rel = 0.001 }\n"
    case = '[[case]]\nscenario = "base.toml"\ncontrollers = ["nominal"]\nrender = false\n'
    suite.write_text(head + case)
    tol = load_suite(suite).tolerances
    assert (tol["egos.ego1.min_gap_m"].abs, tol["egos.ego1.min_gap_m"].rel) == (0.05, 0.001)
    assert tol["min_gap_m"].abs == 0.01
    # a misspelt part is still named (a table with abs or rel is a tolerance)
    suite.write_text("[tolerances]\negos.ego1.min_gap_m = { abs = 0.05, rell = 0.1 }\n" + case)
    with pytest.raises(SuiteError, match=r"tolerances.egos.ego1.min_gap_m must be a table"):
        load_suite(suite)
