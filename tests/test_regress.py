"""`cosim regress`: the suite file's validation, the comparison, and the shipped suite against its references."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from cosim.cli import main
from cosim.scenario import shipped_scenarios
from cosim.study.suite import (
    SuiteError,
    Tolerance,
    comparable,
    compare,
    format_table,
    load_suite,
    read_reference,
)

ROOT = Path(__file__).resolve().parent.parent
SUITE = ROOT / "sumo_scenarios" / "suites" / "regression.toml"


def _suite(tmp: Path, body: str) -> Path:
    p = tmp / "s.toml"
    p.write_text(f'name = "s"\n{body}')
    return p


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("bogus = 1\n", r"unknown key 'bogus'"),
        ("", r"case must be one or more \[\[case\]\] tables"),
        ('[[case]]\nscenario = "nothing*.toml"\n', r"case\[0\].scenario matches no file"),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\ncontrollers = ["mpc9"]\n',
            r"case\[0\].controllers\[0\] must be default or one of",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\nduration_s = -1\n',
            r"case\[0\].duration_s must be a number > 0",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\nduration_s = 4.05\n',
            r"case\[0\].duration_s must be a whole number of steps, step_s = 0.1 s \(got 4.05\)",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\nduration_s = 600.0\n',
            r"case\[0\].duration_s is longer than the scenario's duration_s \(\d+ s, hard_brake.toml\): it only cuts "
            r"a scenario short \(got 600.0\)",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/*.toml"\nduration_s = 600.0\n',
            r"case\[0\].duration_s is longer than every scenario's duration_s",
        ),
        (
            '[tolerances]\nmin_gap_m = { abs = -1 }\n[[case]]\nscenario = "x"\n',
            r"tolerances.min_gap_m.abs must be",
        ),
        (
            '[tolerances]\nwall_s = { abs = 1 }\n[[case]]\nscenario = "x"\n',
            r"tolerances.wall_s is a timing metric",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/*.toml"\nexclude = ["nothing.toml"]\n',
            r"case\[0\].exclude\[0\] matches no file \(got 'nothing.toml'\)",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\nexclude = ["{SUITE.parent.parent}/hard_*.toml"]\n',
            r"case\[0\].exclude leaves none of the files",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\nbackend = "tensorrt"\n',
            r"case\[0\].backend must be one of auto, onnx, openvino, torch \(got 'tensorrt'\)",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\nper_ego = "no"\n',
            r"case\[0\].per_ego must be true or false",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\n[case.tolerances]\nmin_gap = {{ abs = 1 }}\n',
            r"case\[0\].tolerances.min_gap names no metric",
        ),
        (
            f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\n[case.tolerances]\ndefault = {{ abs = 1 }}\n',
            r"case\[0\].tolerances.default is the suite.s own",
        ),
    ],
)
def test_bad_suite_files_name_the_file_and_key(tmp_path: Path, body: str, message: str) -> None:
    p = _suite(tmp_path, body)
    with pytest.raises(SuiteError, match=message) as info:
        load_suite(p)
    assert str(info.value).startswith(str(p))


def test_cli_bad_suite_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["regress", str(_suite(tmp_path, "bogus = 1\n"))]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Traceback" not in err
    # no reference file yet: exit 2 that says how to make one
    p = _suite(tmp_path, f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\n')
    assert main(["regress", str(p)]) == 2
    assert "--update" in capsys.readouterr().err


def test_shipped_suite_covers_every_shipped_scenario_with_its_own_controller_and_sumo_acc() -> None:
    suite = load_suite(SUITE)
    ids = {c.id for c in suite.cases}
    for f in shipped_scenarios():
        assert any(i.startswith(f"{f.stem}/") and "/sumo_acc/" in i for i in ids), f.stem
        assert (
            any(i.startswith(f"{f.stem}/") and "/sumo_acc/" not in i for i in ids)
            or "sumo_acc" in f.read_text()
        )
    ref = read_reference(suite.reference_path)
    assert set(ref) == ids, (
        "references out of date: run cosim regress sumo_scenarios/suites/regression.toml --update"
    )
    assert all(not any(re.search(r"(_ms|_us|wall_s|realtime)", m) for m in v) for v in ref.values())


def test_compare_uses_abs_plus_rel_tolerance_and_skips_timing() -> None:
    t = Tolerance(0.1, 0.01)
    assert t.ok(10.0, 10.19) and not t.ok(10.0, 10.21)
    assert t.ok(None, None) and not t.ok(None, 1.0) and t.ok(True, True) and not t.ok(True, False)
    m = comparable(
        {
            "min_gap_m": 5.0,
            "wall_s": 3.0,
            "render_ms_median": 1.0,
            "realtime_factor": 9.0,
            "steps": 60,
            "egos": {"a": {"min_gap_m": 5.0}},
        }
    )
    assert m == {"min_gap_m": 5.0, "steps": 60}
    suite = load_suite(SUITE)
    ref = {"c": {"min_gap_m": 5.0, "steps": 60}}
    assert compare(suite, ref, {"c": {"min_gap_m": 5.001, "steps": 60}}) == []
    diffs = compare(suite, ref, {"c": {"min_gap_m": 7.0, "steps": 60}, "new": {"steps": 1}})
    assert [(d.case, d.metric) for d in diffs] == [("c", "min_gap_m"), ("new", "(case)")]
    table = format_table(diffs)
    assert table.splitlines()[0].split() == ["case", "metric", "reference", "now"] and "min_gap_m" in table


def test_a_case_entry_excludes_files_and_carries_its_own_tolerances_backend_and_breakdowns(
    tmp_path: Path,
) -> None:
    """`exclude` leaves files out of an entry's glob (another entry takes them, with its own settings); a case's
    tolerances override the suite's for its cases only; `per_ego = false` stores and compares no egos.* keys;
    `backend` reaches the resolved scenario."""
    from cosim.study.suite import resolved_case

    scen = SUITE.parent.parent
    p = tmp_path / "s.toml"
    p.write_text(
        f"[tolerances]\nmin_gap_m = {{ abs = 0.01 }}\n"
        f'[[case]]\nscenario = "{scen}/hard_brake*.toml"\nexclude = ["{scen}/hard_brake_rain.toml"]\n'
        f'[[case]]\nscenario = "{scen}/hard_brake_rain.toml"\nbackend = "onnx"\nper_ego = false\n'
        "[case.tolerances]\nmin_gap_m = { abs = 0.5 }\n"
    )
    suite = load_suite(p)
    by_file = {c.scenario.name: c for c in suite.cases}
    assert set(by_file) == {"hard_brake.toml", "hard_brake_rain.toml"} and len(suite.cases) == 2
    dry, rain = by_file["hard_brake.toml"], by_file["hard_brake_rain.toml"]
    assert (
        suite.tolerance("min_gap_m", dry.id).abs == 0.01 and suite.tolerance("min_gap_m", rain.id).abs == 0.5
    )
    assert suite.tolerance("egos.ego1.min_gap_m", rain.id).abs == 0.5  # a breakdown takes its metric's
    assert suite.tolerance("final_gap_m", rain.id) == suite.tolerance("final_gap_m")  # the suite's otherwise
    ref = {rain.id: {"min_gap_m": 5.0}, dry.id: {"min_gap_m": 5.0}}
    diffs = compare(suite, ref, {rain.id: {"min_gap_m": 5.3}, dry.id: {"min_gap_m": 5.3}})
    assert [d.case for d in diffs] == [dry.id]
    assert (
        resolved_case(rain).perception.backend == "onnx" and resolved_case(dry).perception.backend == "auto"
    )
    assert (rain.per_ego, dry.per_ego) == (False, True)
    m = {"min_gap_m": 5.0, "egos": {"a": {"min_gap_m": 5.0}, "b": {"min_gap_m": 6.0}}}
    assert comparable(m, per_ego=False) == {"min_gap_m": 5.0}
    assert comparable(m)["egos.b.min_gap_m"] == 6.0


@pytest.mark.slow
def test_shipped_suite_passes_and_a_moved_reference_fails(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["regress", str(SUITE), "--workers", "2", "--no-progress"]) == 0, capsys.readouterr().out[
        -3000:
    ]
    # a moved reference, on a one-case copy of the suite (fast): exit 1 and a table naming the metric
    suite = load_suite(SUITE)
    ref = read_reference(suite.reference_path)
    case = next(c for c in suite.cases if c.id.startswith("hard_brake/sumo_acc/"))
    p = tmp_path / "one.toml"
    text = SUITE.read_text()
    p.write_text(  # the shipped tolerances, one case
        text[: text.index("[[case]]")]
        + f'[[case]]\nscenario = "{case.scenario}"\ncontrollers = ["sumo_acc"]\nduration_s = {case.duration_s}\n'
    )
    moved = dict(ref[case.id])
    moved["min_gap_m"] = moved["min_gap_m"] * 1.5 + 5.0
    (tmp_path / "one.reference.json").write_text(json.dumps({case.id: moved}))
    capsys.readouterr()
    assert main(["regress", str(p), "--workers", "1", "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert re.search(rf"{re.escape(case.id)}\s+min_gap_m\s+\S+\s+\S+", out), out


def test_case_selection_updates_its_own_references_and_keeps_its_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    p = _suite(
        tmp_path,
        f'[[case]]\nscenario = "{SUITE.parent.parent}/hard_brake.toml"\ncontrollers = ["default", "sumo_acc"]\n'
        'perceptions = ["oracle"]\nduration_s = 2.0\nrender = false\n',
    )
    assert main(["regress", str(p), "--update", "--no-progress"]) == 0
    ref_path = tmp_path / "s.reference.json"
    ref = json.loads(ref_path.read_text())
    acc = next(c for c in ref if "/sumo_acc/" in c)
    own = next(c for c in ref if c != acc)
    # --update of one case rewrites its reference only: the other's (moved by hand here) stays as it is
    ref[own]["min_gap_m"] = 123.0
    ref[acc]["min_gap_m"] = 456.0
    ref_path.write_text(json.dumps(ref))
    capsys.readouterr()
    assert main(["regress", str(p), "--update", "--case", "*/sumo_acc/*", "--no-progress"]) == 0
    assert "1 of 2 cases (--case)" in capsys.readouterr().out
    new = json.loads(ref_path.read_text())
    assert new[own]["min_gap_m"] == 123.0 and new[acc]["min_gap_m"] != 456.0
    # a selection is compared with its own cases only (the moved one is not run), and --keep keeps its runs
    keep = tmp_path / "kept"
    assert main(["regress", str(p), "--case", "*/sumo_acc/*", "--keep", str(keep), "--no-progress"]) == 0
    folder = keep / acc.replace("/", "__")
    assert (folder / "scenario.toml").is_file() and json.loads((folder / "result.json").read_text())[
        "status"
    ] == "ok"
    capsys.readouterr()
    assert main(["regress", str(p), "--case", own, "--keep", str(keep), "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert f"rerun {own}: cosim run {keep / own.replace('/', '__') / 'scenario.toml'}" in out
    # the whole suite still names a reference case the suite no longer has (only a selection ignores the others)
    stale = json.loads(ref_path.read_text())
    stale["gone/safe_tube/oracle/seed0"] = dict(stale[acc])
    ref_path.write_text(json.dumps(stale))
    capsys.readouterr()
    assert main(["regress", str(p), "--case", "*/sumo_acc/*", "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["regress", str(p), "--no-progress"]) == 1
    assert "not in the suite any more: run --update" in capsys.readouterr().out
    assert main(["regress", str(p), "--case", "nothing*"]) == 2
    assert "--case 'nothing*' matches no case" in capsys.readouterr().err
