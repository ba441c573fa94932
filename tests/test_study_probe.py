"""Held-out study, suite and scenario inputs that broke the user-facing contracts (issues 7 and 9): each test is
one probe that failed before its fix (docs: sumo_scenarios/README.md, 'Study files' and 'Regression suites')."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cosim.cli import main
from cosim.study.spec import StudyError, load_study

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "sumo_scenarios"


def _base(tmp: Path) -> Path:
    """braking_lead_base, 4 s, oracle, with an absolute network path (the lead brakes at t = 4 s there)."""
    text = (SCENARIOS / "studies" / "braking_lead_base.toml").read_text()
    text = re.sub(r"^duration_s = .*$", "duration_s = 4.0", text, count=1, flags=re.M)
    text = re.sub(r"^at_s = .*$", "at_s = 1.0", text, count=1, flags=re.M)
    text = text.replace('network = "../networks/', f'network = "{SCENARIOS / "networks"}/')
    p = tmp / "base.toml"
    p.write_text(text + '\n[perception]\nprovider = "oracle"\n')
    return p


def _study(tmp: Path, body: str, name: str = "study.toml") -> Path:
    _base(tmp)
    p = tmp / name
    p.write_text('scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n' + body)
    return p


def _study_cli(study: Path, out: Path) -> int:
    """`cosim study STUDY --out OUT` on one worker, without the progress bar; the exit code."""
    return main(["study", str(study), "--out", str(out), "--workers", "1", "--no-progress"])


def test_a_study_refused_for_one_point_does_not_claim_its_out_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # one grid point the scenario refuses: exit 2 naming the axis; the corrected file then runs in the same --out
    # (it was refused as "another study": the refused run had written study.json before building its points)
    p = _study(tmp_path, '[axes]\n"ego[0].gap_m" = [30.0, -5.0]\n')
    out = tmp_path / "out"
    assert _study_cli(p, out) == 2
    err = capsys.readouterr().err
    assert "ego[0].gap_m = -5" in err and "must be >= 0 (got -5)" in err and "Traceback" not in err
    assert not (out / "study.json").exists()
    p.write_text(p.read_text().replace("[30.0, -5.0]", "[30.0, 40.0]"))
    assert _study_cli(p, out) == 0
    assert "2 episodes (2 run now" in capsys.readouterr().out


def test_a_seed_axis_is_refused_for_the_seeds_factor(tmp_path: Path) -> None:
    # the factor seed overrides the scenario's seed: an axis on it gave episodes that differed only in their id
    p = _study(tmp_path, "[axes]\nseed = [1, 2, 3]\n")
    with pytest.raises(StudyError, match=r'axes."seed" is a factor of its own: list the seeds in seeds'):
        load_study(p)


def test_an_unknown_robustness_metric_is_refused(tmp_path: Path) -> None:
    # an unknown metric made every episode's robustness inf: the search ran blind and reported nothing
    body = (
        '[sampler]\nkind = "cross_entropy"\nsamples = 4\nrobustness = "min_gap"\n'
        '[axes]\n"ego[0].gap_m" = { low = 20.0, high = 40.0 }\n'
    )
    with pytest.raises(
        StudyError, match=r"sampler.robustness names no numeric episode metric .*\(got 'min_gap'\)"
    ):
        load_study(_study(tmp_path, body))
    for ok in ("min_ttc_s", "min_gap_m - d_s", "traffic_mean_speed_mps"):
        assert load_study(_study(tmp_path, body.replace('"min_gap"', f'"{ok}"'))).sampler.robustness == ok


def test_a_cross_entropy_range_the_scenario_refuses_in_part_is_refused_before_running(tmp_path: Path) -> None:
    # the adaptive search builds its points round by round: a range reaching a refused value stopped it midway
    body = (
        '[sampler]\nkind = "cross_entropy"\nsamples = 4\nbatch = 2\n'
        '[axes]\n"ego[0].gap_m" = { low = -10.0, high = 60.0 }\n'
    )
    with pytest.raises(StudyError, match=r"ego\[0\].gap_m = -10\): ego\[0\].gap_m must be >= 0 \(got -10\)"):
        load_study(_study(tmp_path, body))
    listed = body.replace("{ low = -10.0, high = 60.0 }", "[30.0, -1.0]")
    with pytest.raises(StudyError, match=r"ego\[0\].gap_m = -1\): ego\[0\].gap_m must be >= 0"):
        load_study(_study(tmp_path, listed))
    # the other samplers' points are all built (and checked) before anything runs: no probe beyond the design
    random = body.replace('"cross_entropy"', '"random"').replace("batch = 2\n", "")  # batch: cross_entropy's
    assert load_study(_study(tmp_path, random)).axes[0].low == -10.0


def test_an_axis_point_error_names_the_study_file_as_given(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _study(tmp_path, '[axes]\n"ego[0].gap_m" = [30.0]\n')
    monkeypatch.chdir(tmp_path)
    spec = load_study("study.toml")
    with pytest.raises(StudyError) as info:
        spec.episode(spec.combinations()[0], {"ego[0].gap_m": -5.0})
    assert str(info.value).startswith("study.toml (scenario base.toml with ego[0].gap_m = -5): ego[0].gap_m")


# ----------------------------------------------------------------------------------------------------------------
# Suites
# ----------------------------------------------------------------------------------------------------------------


def _suite(tmp: Path, body: str) -> Path:
    p = tmp / "s.toml"
    p.write_text(f'name = "s"\n{body}')
    return p


def test_a_case_id_collision_is_refused_not_silently_dropped(tmp_path: Path) -> None:
    from cosim.study.suite import SuiteError, load_suite

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    text = _base(tmp_path).read_text()
    (tmp_path / "a" / "x.toml").write_text(text)
    (tmp_path / "b" / "x.toml").write_text(text.replace("gap_m = 45.0", "gap_m = 35.0"))
    # two files with one stem: the second case vanished (one reference for two scenarios)
    p = _suite(tmp_path, '[[case]]\nscenario = "a/x.toml"\n[[case]]\nscenario = "b/x.toml"\n')
    with pytest.raises(
        SuiteError,
        match=r"case\[1\].scenario gives case id 'x/safe_tube/oracle/seed3' again.*differing: scenario\)",
    ):
        load_suite(p)
    # the same file cut to two durations: the second one was dropped
    p = _suite(
        tmp_path, '[[case]]\nscenario = "a/x.toml"\n[[case]]\nscenario = "a/x.toml"\nduration_s = 2.0\n'
    )
    with pytest.raises(
        SuiteError,
        match=r"case\[1\].scenario gives case id .* differently from case\[0\].*differing: duration_s\)",
    ):
        load_suite(p)
    # two globs that meet, and "default" naming a listed controller, are one case, as before
    p = _suite(
        tmp_path,
        '[[case]]\nscenario = "a/*.toml"\n[[case]]\nscenario = "a/x.toml"\n'
        'controllers = ["default", "safe_tube"]\n',
    )
    assert [c.id for c in load_suite(p).cases] == ["x/safe_tube/oracle/seed3"]


def test_tolerances_name_known_metrics_and_apply_to_per_ego_breakdowns(tmp_path: Path) -> None:
    from cosim.study.suite import SuiteError, load_suite

    _base(tmp_path)
    case = '[[case]]\nscenario = "base.toml"\n'
    # a misspelt metric left the metric it meant at the default tolerance
    with pytest.raises(SuiteError, match=r"tolerances.min_gapp_m names no metric of `cosim run` \(.*\(got"):
        load_suite(_suite(tmp_path, "[tolerances]\nmin_gapp_m = { abs = 0.1 }\n" + case))
    suite = load_suite(
        _suite(
            tmp_path,
            '[tolerances]\nmin_gap_m = { abs = 0.5 }\n"egos.ego1.final_gap_m" = { abs = 0.25 }\n'
            "traffic_flow_vph = { rel = 0.1 }\n" + case,
        )
    )
    # a platoon's per-ego min gaps were compared at the default (1e-6) instead of min_gap_m's tolerance
    assert suite.tolerance("egos.ego2.min_gap_m").abs == 0.5
    assert suite.tolerance("egos.ego1.final_gap_m").abs == 0.25
    assert suite.tolerance("egos.ego2.final_gap_m").abs == 1e-6
    assert suite.tolerance("traffic_flow_vph").rel == 0.1


# ----------------------------------------------------------------------------------------------------------------
# kill -9 of the study process alone
# ----------------------------------------------------------------------------------------------------------------


def _alive(pid: int) -> bool:
    """Running or sleeping: not gone and not a zombie (an exited orphan that init has not reaped yet)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
def test_workers_exit_when_the_study_process_is_killed_alone(tmp_path: Path) -> None:
    # kill -9 of the study's pid (not its process group) left its pool workers waiting forever on their task
    # queue, as orphans holding a SUMO each
    import json
    import os
    import signal
    import subprocess
    import sys
    import time

    p = _study(tmp_path, '[axes]\n"ego[0].gap_m" = [30.0, 40.0, 50.0, 60.0]\n')
    base = tmp_path / "base.toml"
    base.write_text(re.sub(r"^duration_s = .*$", "duration_s = 300.0", base.read_text(), count=1, flags=re.M))
    out = tmp_path / "out"
    cosim = [sys.executable, "-c", "import sys; from cosim.cli import main; sys.exit(main())"]
    proc = subprocess.Popen(
        [*cosim, "study", str(p), "--out", str(out), "--workers", "2", "--no-progress"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        cwd=ROOT,
    )
    pids: set[int] = set()
    try:
        end = time.monotonic() + 120
        while not pids and time.monotonic() < end and proc.poll() is None:
            for f in out.glob("episodes/*/running.json"):
                try:
                    pids.add(int(json.loads(f.read_text())["pid"]))
                except (OSError, ValueError, KeyError):
                    continue  # written or removed just now
            time.sleep(0.1)
        assert pids, "no episode started"
        try:  # every worker, idle ones too (the resource tracker exits with them)
            kids = Path(f"/proc/{proc.pid}/task/{proc.pid}/children").read_text().split()
            pids |= {int(k) for k in kids}
        except OSError:
            pass
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
        end = time.monotonic() + 15
        while any(_alive(q) for q in pids) and time.monotonic() < end:
            time.sleep(0.2)
        left = [q for q in pids if _alive(q)]
    finally:
        if proc.poll() is None:
            proc.kill()
        for q in pids:
            if _alive(q):
                os.kill(q, signal.SIGKILL)
    assert not left, f"workers {left} outlived the study process"


def test_cosim_run_on_a_study_file_without_axes_reads_it_as_a_study(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a study file with no [axes] / [sampler] (one episode per factor combination) was read as a scenario:
    # "unknown key 'scenario'" instead of the study file's own error
    bad = _study(tmp_path, "", name="bad.toml")
    bad.write_text(bad.read_text().replace('"nominal"', '"mpc9"'))
    assert main(["run", str(bad), "--out", str(tmp_path / "bad")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"error: {bad}: controllers[0] must be one of") and "Traceback" not in err
    ok = _study(tmp_path, "")
    assert main(["run", str(ok), "--out", str(tmp_path / "run"), "--no-progress"]) == 0
    assert f"note: {ok} is a study file" in capsys.readouterr().err


def test_a_changed_base_scenario_is_refused_in_the_same_out_and_says_what_changed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    p = _study(tmp_path, "")
    out = tmp_path / "out"
    assert _study_cli(p, out) == 0
    base = tmp_path / "base.toml"
    base.write_text(base.read_text().replace("gap_m = 45.0", "gap_m = 46.0"))
    capsys.readouterr()
    assert _study_cli(p, out) == 2
    err = capsys.readouterr().err
    # it named the same study file as "another study", which reads as a wrong --out
    assert (
        f"error: {p}: --out {out} holds another study (this study file before it or its base scenario" in err
    )


@pytest.mark.parametrize(
    "body",
    [
        '[sampler]\nkind = "random"\nsamples = 5\n[axes]\n"ego[0].gap_m" = [30.0, 40.0]\n',
        '[axes]\n"ego[0].lane" = { low = 0, high = 1, levels = 4 }\n',  # 0, 0.33, 0.67, 1 round to 0, 0, 1, 1
    ],
)
def test_points_that_resolve_alike_are_one_episode_and_one_row(tmp_path: Path, body: str) -> None:
    # the same episode id was run once per draw, concurrently into one folder, and gave a row per draw: the
    # report counted one deterministic episode several times
    import pyarrow.parquet as pq

    p = _study(tmp_path, body)
    out = tmp_path / "out"
    assert main(["study", str(p), "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    rows = pq.read_table(out / "results.parquet").to_pylist()
    assert len(rows) == 2 and len({r["episode_id"] for r in rows}) == 2
    assert all(r["status"] == "ok" for r in rows)


def test_a_suite_case_with_ensemble_and_render_false_is_a_bad_suite(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # it ran, failed in every worker ("needs rendered frames") and exited 1, as if the code had regressed
    _base(tmp_path)
    p = _suite(tmp_path, '[[case]]\nscenario = "base.toml"\nperceptions = ["ensemble"]\nrender = false\n')
    assert main(["regress", str(p), "--update", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {p}: case[0].render must be true when the perception is 'ensemble'")
    assert not p.with_name("s.reference.json").exists()


def test_an_unreachable_ray_address_fails_fast(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # ray.init kept retrying a GCS address nothing listens at: still waiting after 120 s
    import socket
    import time

    pytest.importorskip("ray")
    with socket.socket() as s:  # a free port: bound, never listened on
        s.bind(("127.0.0.1", 0))
        addr = f"127.0.0.1:{s.getsockname()[1]}"
        p = _study(tmp_path, "")
        t0 = time.perf_counter()
        rc = main(["study", str(p), "--out", str(tmp_path / "o"), "--engine", "ray", "--ray-address", addr])
    assert rc == 1 and time.perf_counter() - t0 < 30
    err = capsys.readouterr().err
    assert f"error: study stopped: --ray-address {addr}: cannot connect to the Ray cluster" in err


@pytest.mark.parametrize("key", ["name", "description"])
def test_a_study_name_or_description_must_be_one_printable_line(tmp_path: Path, key: str) -> None:
    # a newline in the name split the report's heading (and a description's line) in two
    p = _study(tmp_path, f'{key} = "two\\nlines"\n')
    with pytest.raises(StudyError, match=rf"{key} must be one line of printable text \(got 'two\\nlines'\)"):
        load_study(p)
    p.write_text(p.read_text().replace("two\\nlines", "odd: ä/ü *?<> | x"))
    assert getattr(load_study(p), key) == "odd: ä/ü *?<> | x"


def test_an_edited_lead_profile_file_is_a_changed_study(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the resolved scenarios name the profile by path only: after an edit of the CSV a rerun into the same --out
    # reused the old results as if they were the new profile's
    base = _base(tmp_path)
    text = re.sub(r"(?ms)^\[lead\.manoeuvre\].*?(?=^\[weather\])", "", base.read_text())
    base.write_text(
        text.replace('behaviour = "profile"\n', 'behaviour = "profile"\nprofile_file = "v.csv"\n', 1)
    )
    csv = tmp_path / "v.csv"
    csv.write_text("t_s,v_mps\n0,20\n1,20\n3,10\n")
    p = tmp_path / "study.toml"
    p.write_text('scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n')
    out = tmp_path / "out"
    assert _study_cli(p, out) == 0
    assert _study_cli(p, out) == 0  # unchanged: resumes
    csv.write_text("t_s,v_mps\n0,20\n1,20\n3,0\n")
    capsys.readouterr()
    assert _study_cli(p, out) == 2
    assert (
        "holds another study (this study file before it or its base scenario changed)"
        in capsys.readouterr().err
    )
