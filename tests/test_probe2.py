"""Held-out inputs, round two (issues 7 and 9, the user-facing contracts): each test is one probe that failed
before its fix (the log: what was tried, expected and got). The documented schema (sumo_scenarios/README.md) is
the contract: a key that has no effect where it is given is refused, not ignored; every refusal names the file (or
the option) and the key, exit 2, no traceback."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from cosim.cli import main
from cosim.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "sumo_scenarios"
NET = SCENARIOS / "networks" / "highway.net.xml"

BASE = f"""
name = "p"
duration_s = 4.0
seed = 1
network = "{NET}"

[[ego]]
lane = 1
gap_m = 45.0
speed_mps = 20.0

[lead]
behaviour = "profile"
start_position_m = 250.0
speed_mps = 20.0

[lead.manoeuvre]
kind = "brake"
at_s = 1.0
decel_mps2 = 6.0
to_speed_mps = 0.0

[perception]
provider = "oracle"
"""


def _write(tmp: Path, text: str, name: str = "s.toml") -> Path:
    p = tmp / name
    p.write_text(text)
    return p


def _cli(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """`cosim ARGV` in process: exit code, stdout, stderr (a usage error or a refusal must not raise)."""
    capsys.readouterr()
    rc = main(argv)
    cap = capsys.readouterr()
    assert "Traceback" not in cap.err
    return rc, cap.out, cap.err


# ----------------------------------------------------------------------------------------------------------------
# Lead keys that only apply to one behaviour or manoeuvre (they were accepted and silently ignored)
# ----------------------------------------------------------------------------------------------------------------


def _traffic_lead(extra: str = "") -> str:
    text = BASE.replace("gap_m = 45.0", "position_m = 100.0")
    text = re.sub(r"(?ms)^\[lead\].*?(?=^\[perception\])", f'[lead]\nbehaviour = "traffic"\n{extra}\n', text)
    return text


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (
            ('behaviour = "profile"', 'behaviour = "profile"\nsigma = 0.5'),
            r"lead.sigma only applies to behaviour = 'krauss' or 'eidm' \(a profile lead is scripted\) \(got 0.5\)",
        ),
        (
            ('behaviour = "profile"', 'behaviour = "profile"\ndesired_speed_mps = 25.0'),
            r"lead.desired_speed_mps only applies to behaviour = 'krauss' or 'eidm' .*\(got 25\)",
        ),
        (
            ("to_speed_mps = 0.0", "to_speed_mps = 0.0\nresume_accel_mps2 = 3.0"),
            r"lead.manoeuvre.resume_accel_mps2 does not apply with hold_s = inf \(the lead never resumes\) "
            r"\(got 3\)",
        ),
    ],
)
def test_a_lead_key_without_effect_on_a_scripted_lead_is_refused(
    tmp_path: Path, edit: tuple[str, str], message: str
) -> None:
    # a profile lead's speed is scripted (SUMO's car-following is off): sigma and desired_speed_mps did nothing;
    # a brake held to the end never resumes: resume_accel_mps2 did nothing
    p = _write(tmp_path, BASE.replace(*edit, 1))
    with pytest.raises(ScenarioError, match=re.escape(str(p)) + ": " + message):
        load_scenario(p)


def test_lead_keys_that_do_apply_are_accepted(tmp_path: Path) -> None:
    # the defaults (the resolved scenario writes them all), a resume after a finite hold, a Krauss lead's keys
    s = load_scenario(
        _write(tmp_path, BASE.replace('behaviour = "profile"', 'behaviour = "profile"\nsigma = 0.0'))
    )
    assert s.lead.sigma == 0.0
    held = BASE.replace("to_speed_mps = 0.0", "to_speed_mps = 0.0\nhold_s = 1.0\nresume_accel_mps2 = 3.0")
    assert load_scenario(_write(tmp_path, held)).lead.manoeuvre.resume_accel_mps2 == 3.0
    krauss = re.sub(r"(?ms)^\[lead\.manoeuvre\].*?(?=^\[perception\])", "", BASE).replace(
        'behaviour = "profile"',
        'behaviour = "krauss"\nsigma = 0.5\ndesired_speed_mps = 25.0\nmax_decel_mps2 = 3.0',
    )
    k = load_scenario(_write(tmp_path, krauss)).lead
    assert (k.sigma, k.desired_speed_mps, k.max_decel_mps2) == (0.5, 25.0, 3.0)
    assert load_scenario(_write(tmp_path, _traffic_lead())).lead.behaviour == "traffic"


@pytest.mark.parametrize(
    ("key", "value", "shown"),
    [
        ("sigma", "0.3", "0.3"),
        ("start_position_m", "300.0", "300"),
        ("speed_mps", "20.0", "20"),
        ("max_decel_mps2", "3.0", "3"),
        ("desired_speed_mps", "20.0", "20"),
        ("id", '"front"', "'front'"),
    ],
)
def test_lead_keys_are_refused_when_there_is_no_dedicated_lead(
    tmp_path: Path, key: str, value: str, shown: str
) -> None:
    # behaviour = "traffic": ego[0] follows whoever is ahead; every other [lead] key was silently ignored
    p = _write(tmp_path, _traffic_lead(f"{key} = {value}"))
    with pytest.raises(
        ScenarioError,
        match=re.escape(
            f"{p}: lead.{key} does not apply to behaviour = 'traffic' (there is no dedicated lead) "
            f"(got {shown})"
        ),
    ):
        load_scenario(p)


# ----------------------------------------------------------------------------------------------------------------
# `cosim run` options: a bad value names the option
# ----------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", ["-1", "2147483648"])
def test_a_bad_seed_option_names_the_option_and_starts_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], seed: str
) -> None:
    # -1 read "error: override: seed ..."; 2^31 was accepted and SUMO refused its --seed after the run folder
    # was made (exit 1, a failed run)
    p = _write(tmp_path, BASE)
    out = tmp_path / "out"
    rc, _, err = _cli(["run", str(p), "--seed", seed, "--out", str(out), "--no-progress"], capsys)
    assert rc == 2
    assert err.strip() == f"error: --seed must be an integer in [0, 2147483647] (got {seed})"
    assert not out.exists()


def test_a_file_setting_the_new_controller_refuses_names_the_file_and_the_option(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the paper's exact QP (qhat_cap = "none") cannot drive safe_tube: the message read "override: ..."
    paper = BASE + '\n[controller]\nname = "conformal_tube"\n[controller.settings]\nqhat_cap = "none"\n'
    p = _write(tmp_path, paper)
    rc, _, err = _cli(["run", str(p), "--controller", "safe_tube", "--out", str(tmp_path / "o")], capsys)
    assert rc == 2
    assert err.startswith(
        f"error: {p} with --controller safe_tube: controller.settings invalid: SafeTubeSettings"
    )
    # a study's controllers factor: the study file and the factor
    _write(tmp_path, paper, "base.toml")
    st = _write(tmp_path, 'scenario = "base.toml"\nrender = false\ncontrollers = ["safe_tube"]\n', "st.toml")
    rc, _, err = _cli(["study", str(st), "--out", str(tmp_path / "so"), "--workers", "1"], capsys)
    assert rc == 2
    assert err.startswith(f"error: {st} (scenario base.toml) with controller safe_tube: controller.settings")


# ----------------------------------------------------------------------------------------------------------------
# cross_entropy: a combination of axis values the scenario refuses (each end is valid alone)
# ----------------------------------------------------------------------------------------------------------------


def test_a_cross_entropy_point_the_scenario_refuses_is_a_recorded_outcome(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # decel up to 11 with no cap, and a cap down to 6 at the base's decel 6, are each valid: their combination
    # (decel above the cap) stopped the search midway with exit 2, after some rounds had run
    import pyarrow.parquet as pq

    _write(tmp_path, BASE, "base.toml")
    st = _write(
        tmp_path,
        'scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n'
        '[sampler]\nkind = "cross_entropy"\nsamples = 12\nbatch = 4\nseed = 1\n'
        '[axes]\n"lead.manoeuvre.decel_mps2" = { low = 1.0, high = 11.0 }\n'
        '"lead.max_decel_mps2" = { low = 6.0, high = 12.0 }\n',
        "ce.toml",
    )
    out = tmp_path / "out"
    argv = ["study", str(st), "--out", str(out), "--workers", "1", "--no-progress"]
    rc, stdout, _ = _cli(argv, capsys)
    assert rc == 0
    rows = pq.read_table(out / "results.parquet").to_pylist()
    assert len({r["episode_id"] for r in rows}) == 12
    refused = [r for r in rows if r["status"] == "refused"]
    assert refused and all(r["lead.manoeuvre.decel_mps2"] > r["lead.max_decel_mps2"] for r in refused)
    assert all("exceeds lead.max_decel_mps2" in r["error"] and r["scenario_file"] is None for r in refused)
    assert all(
        r["status"] == "ok" for r in rows if r["lead.manoeuvre.decel_mps2"] <= r["lead.max_decel_mps2"]
    )
    assert f"{len(refused)} refused by the scenario (not run)" in stdout
    assert "a point the scenario refuses: not run" in (out / "report.md").read_text()
    # the report counts them as refused, not as failed episodes
    summary = json.loads((out / "summary.json").read_text())
    assert summary["refused"] == len(refused) and summary["failed"] == 0
    assert f"0 failed, {len(refused)} refused by the scenario, not run)" in (out / "report.md").read_text()
    # the same command again: nothing to run, the refused points are the same outcome
    rc, stdout, _ = _cli(argv, capsys)
    assert rc == 0 and "(0 run now" in stdout
    again = pq.read_table(out / "results.parquet").to_pylist()
    assert [(r["episode_id"], r["status"], r["error"]) for r in again] == [
        (r["episode_id"], r["status"], r["error"]) for r in rows
    ]


# ----------------------------------------------------------------------------------------------------------------
# Files as editors write them, and files of another kind
# ----------------------------------------------------------------------------------------------------------------


def test_files_with_a_byte_order_mark_and_crlf_line_ends_are_read(tmp_path: Path) -> None:
    # a UTF-8 BOM (Windows editors) read "invalid TOML: Invalid statement (at line 1, column 1)"
    from cosim.study.spec import load_study
    from cosim.study.suite import load_suite

    bom = "\ufeff"
    p = tmp_path / "base.toml"
    p.write_text(bom + BASE.replace("\n", "\r\n"), encoding="utf-8")
    assert load_scenario(p).egos[0].gap_m == 45.0
    st = tmp_path / "st.toml"
    st.write_text(bom + 'scenario = "base.toml"\r\nrender = false\r\n', encoding="utf-8")
    assert load_study(st).scenario == p.resolve()
    su = tmp_path / "su.toml"
    su.write_text(bom + '[[case]]\r\nscenario = "base.toml"\r\n', encoding="utf-8")
    assert [c.id for c in load_suite(su).cases] == ["base/safe_tube/oracle/seed1"]


def test_a_profile_csv_keeps_its_first_row(tmp_path: Path) -> None:
    # with a BOM the first row did not parse and was skipped as a header: the lead started at the second knot's
    # speed (10 instead of 20 m/s); a typo in a first data row was skipped the same way
    lead_table = '[lead]\nbehaviour = "profile"\nstart_position_m = 250.0\nprofile_file = "v.csv"\n\n'
    p = _write(tmp_path, re.sub(r"(?ms)^\[lead\].*?(?=^\[perception\])", lead_table, BASE))
    (tmp_path / "v.csv").write_text("\ufeff0,20\n2,10\n", encoding="utf-8")
    lead = load_scenario(p).lead
    assert lead.speed_mps == 20.0 and lead.speed_profile(2.0)[1][0] == 20.0
    (tmp_path / "v.csv").write_text("t_s,v_mps\n0,2O\n2,10\n")
    with pytest.raises(
        ScenarioError, match=r"lead.profile_file is not a t_s,v_mps CSV \(bad row \['0', '2O'\]\)"
    ):
        load_scenario(p)


def test_a_file_of_another_kind_is_named_as_such(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # each command read the others' files key by key: "unknown key 'case'", "unknown key 'duration_s'", ...
    scen = _write(tmp_path, BASE, "base.toml")
    suite = _write(tmp_path, '[[case]]\nscenario = "base.toml"\n', "suite.toml")
    study = _write(tmp_path, 'scenario = "base.toml"\nrender = false\n', "study.toml")
    out = str(tmp_path / "o")
    cases = [
        (
            ["run", str(suite), "--out", out],
            f"error: {suite} is a regression suite file: run it with `cosim regress",
        ),
        (
            ["study", str(scen), "--out", out],
            f"error: {scen}: is a scenario file, not a study file (`cosim run",
        ),
        (
            ["study", str(suite), "--out", out],
            f"error: {suite}: is a regression suite file, not a study file",
        ),
        (["regress", str(scen)], f"error: {scen}: is a scenario file, not a suite file (`cosim run"),
        (["regress", str(study)], f"error: {study}: is a study file, not a suite file (`cosim study"),
        (["run", str(tmp_path), "--out", out], f"error: {tmp_path}: is a folder, not a scenario file"),
        (["run", "/dev/null", "--out", out], "error: /dev/null: is not a file"),
    ]
    for argv, start in cases:
        rc, _, err = _cli(argv, capsys)
        assert rc == 2 and err.startswith(start), (argv, err)
    assert not Path(out).exists()


# ----------------------------------------------------------------------------------------------------------------
# Perception commands: validation before any work (no training, no evaluation is run here)
# ----------------------------------------------------------------------------------------------------------------


def test_condition_eval_refuses_bad_options_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from cosim.condition_eval import main as condition_eval

    afile = tmp_path / "afile"
    afile.write_text("")
    empty = tmp_path / "weights"
    empty.mkdir()
    cases = [
        # numpy's "expected non-negative integer" named no option
        (["--seed", "-1"], "error: --seed must be >= 0 (got -1)"),
        # an existing file as --out: the whole evaluation ran, then mkdir raised (traceback, results lost)
        (["--out", str(afile), "--conditions", "clear"], f"error: --out {afile}: exists and is not a folder"),
        # a weights folder without a model card: a WeightsError traceback, exit 1
        (
            ["--model", str(empty), "--out", str(tmp_path / "o")],
            f"error: {empty}/model_card.json: no model card",
        ),
    ]
    for argv, start in cases:
        capsys.readouterr()
        assert condition_eval(["--n", "10", *argv]) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith(start) and "Traceback" not in err, (argv, err)
    assert not (tmp_path / "o").exists()


def test_train_ship_is_refused_for_a_recipe_that_is_not_the_shipped_ensembles(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # --ship overwrites perception/weights: `--profile quick --ship` replaced the paper's ensemble with a
    # two-minute model, `--profile full --scenes all_conditions --ship` with an all-conditions one
    import cosim.commands.train as train_cmd

    def no_work(*args: object, **kwargs: object) -> None:  # fault injection: a refusal must come before these
        raise AssertionError("training or shipping started")

    monkeypatch.setattr(train_cmd, "train_profile", no_work)
    monkeypatch.setattr(train_cmd, "ship", no_work)
    out = str(tmp_path / "t")
    cases = [
        (
            ["--profile", "quick"],
            "error: --ship replaces a shipped ensemble: use --profile full or all_conditions",
        ),
        (["--profile", "full", "--scenes", "all_conditions"], "drop --scenes (got --scenes all_conditions)"),
        (["--profile", "full", "--stereo", "siamese"], "drop --stereo (got --stereo siamese)"),
    ]
    for argv, part in cases:
        rc, _, err = _cli(["train", *argv, "--ship", "--out", out, "--no-progress"], capsys)
        assert rc == 2 and err.startswith("error: --ship replaces") and part in err, (argv, err)
    assert not Path(out).exists()


def test_evaluate_takes_a_shipped_model_by_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # perception.model and condition_eval's --model take "all_conditions"; evaluate's said "no such weights folder"
    # (a bad --dense after it shows that --model passed, before anything runs)
    rc, _, err = _cli(
        [
            "evaluate",
            "--model",
            "all_conditions",
            "--dense",
            str(tmp_path / "no"),
            "--out",
            str(tmp_path / "e"),
        ],
        capsys,
    )
    assert rc == 2 and err.startswith(f"error: --dense {tmp_path / 'no'}: no such checkpoint folder")
    rc, _, err = _cli(["evaluate", "--model", "nope", "--out", str(tmp_path / "e")], capsys)
    assert rc == 2 and err.startswith(
        "error: --model nope: no such weights folder, nor a shipped model (paper"
    )
    assert not (tmp_path / "e").exists()


# ----------------------------------------------------------------------------------------------------------------
# cosim report / cosim regress on files in odd states
# ----------------------------------------------------------------------------------------------------------------


def test_report_takes_the_results_table_itself(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # `cosim report DIR/results.parquet` read "DIR/results.parquet/results.parquet: no such file"
    _write(tmp_path, BASE, "base.toml")
    st = _write(tmp_path, 'scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n', "st.toml")
    out = tmp_path / "out"
    assert _cli(["study", str(st), "--out", str(out), "--workers", "1", "--no-progress"], capsys)[0] == 0
    (out / "report.md").unlink()
    rc, stdout, _ = _cli(["report", str(out / "results.parquet")], capsys)
    assert rc == 0 and f"report: {out / 'report.md'}" in stdout and (out / "report.md").is_file()


def test_a_hand_edited_reference_file_is_read_or_named_clearly(tmp_path: Path) -> None:
    # a BOM read "not valid JSON (Unexpected UTF-8 BOM ...)"; a case that is not a table read "(got dict)"; a
    # metric edited to a string showed as "25  25" in the table
    import json

    from cosim.study.suite import Difference, SuiteError, format_table, read_reference

    p = tmp_path / "s.reference.json"
    good = {"a/safe_tube/oracle/seed0": {"min_gap_m": 25.0}, "b/safe_tube/oracle/seed0": {"min_gap_m": 3.0}}
    p.write_text(json.dumps(good), encoding="utf-8-sig")
    assert read_reference(p) == good
    p.write_text(json.dumps({**good, "b/safe_tube/oracle/seed0": "x"}))
    with pytest.raises(SuiteError, match=r"'b/safe_tube/oracle/seed0' must map metric -> value \(got 'x'\)"):
        read_reference(p)
    p.write_text("[1, 2]")
    with pytest.raises(SuiteError, match=r"must map case id -> metric -> value \(got a JSON list\)"):
        read_reference(p)
    table = format_table(
        [Difference("a", "min_gap_m", "25", 25.0), Difference("b", "(case)", "present", "ran")]
    )
    assert "'25'" in table and "'present'" not in table


# ----------------------------------------------------------------------------------------------------------------
# The other subcommands' options
# ----------------------------------------------------------------------------------------------------------------


def test_other_subcommands_name_a_bad_option(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    afile = tmp_path / "afile"
    afile.write_text("x")
    _write(tmp_path, BASE, "base.toml")
    st = _write(tmp_path, 'scenario = "base.toml"\nrender = false\n', "st.toml")
    cases = [
        # the alpha of another controller was silently ignored (the run used none)
        (
            ["kinematic", "--alpha", "0.2", "--out", str(tmp_path / "k")],
            "error: --alpha only applies to --controller fixed_alpha_tube (got --alpha 0.2 with --controller",
        ),
        # a file among --out's parents: exit 1, "study stopped: [Errno 20] Not a directory"
        (
            ["study", str(st), "--out", str(afile / "x")],
            f"error: --out {afile / 'x'}: is under {afile}, which",
        ),
        # "no scenario files in ..." for a folder that is not there, and for a file
        (["scenarios", "--dir", str(tmp_path / "nope")], f"error: --dir {tmp_path / 'nope'}: no such folder"),
        (["scenarios", "--dir", str(afile)], f"error: --dir {afile}: is not a folder"),
    ]
    for argv, start in cases:
        rc, _, err = _cli(argv, capsys)
        assert rc == 2 and err.startswith(start), (argv, err)
    assert not (tmp_path / "k").exists()
    # the documented default still applies to fixed_alpha_tube
    rc, _, _ = _cli(["kinematic", "--controller", "fixed_alpha_tube", "--out", str(tmp_path / "k")], capsys)
    assert rc == 0


def test_a_weather_intensity_axis_of_zero_is_run_at_zero_under_a_weathers_factor(tmp_path: Path) -> None:
    # the factor is applied as an override, which turns "rain at intensity 0" into 0.7 (rain at 0 is clear
    # weather): the axis point 0 ran at 0.7, recorded as 0 in results.parquet, and sat beside the 0.7 point
    from cosim.scenario import tomllib  # tomli on Python 3.10
    from cosim.study.spec import load_study

    _write(tmp_path, BASE, "base.toml")
    st = _write(
        tmp_path,
        'scenario = "base.toml"\nrender = false\nweathers = ["rain", "fog"]\n'
        '[axes]\n"weather.intensity" = [0.0, 0.7]\n',
        "st.toml",
    )
    spec = load_study(st)
    seen = {}
    for c in spec.combinations():
        for v in (0.0, 0.7):
            w = tomllib.loads(spec.episode(c, {"weather.intensity": v}).scenario_toml)["weather"]
            assert (w["kind"], w["intensity"]) == (c.weather, v)
            seen[(c.weather, v)] = spec.episode(c, {"weather.intensity": v}).id
    assert len(set(seen.values())) == 4
    # without an intensity axis the factor keeps its default on a clear base of intensity 0 (shipped bases)
    clear0 = _write(tmp_path, BASE + '\n[weather]\nkind = "clear"\nintensity = 0.0\n', "base.toml")
    assert clear0.exists()
    spec = load_study(
        _write(tmp_path, 'scenario = "base.toml"\nrender = false\nweathers = ["rain"]\n', "s2.toml")
    )
    w = tomllib.loads(spec.episode(spec.combinations()[0], {}).scenario_toml)["weather"]
    assert (w["kind"], w["intensity"]) == ("rain", 0.7)


def test_a_controller_settings_axis_value_stands_under_a_controllers_factor(tmp_path: Path) -> None:
    # switching the base's conformal_tube to the factor's safe_tube keeps only the file's departures from the old
    # defaults: an axis time_gap_s = 0 (conformal_tube's default) ran safe_tube at its own 1.4 s, recorded as 0
    from cosim.scenario import tomllib  # tomli on Python 3.10
    from cosim.study.spec import load_study

    _write(tmp_path, BASE + '\n[controller]\nname = "conformal_tube"\n', "base.toml")
    st = _write(
        tmp_path,
        'scenario = "base.toml"\nrender = false\ncontrollers = ["conformal_tube", "safe_tube"]\n'
        '[axes]\n"controller.settings.time_gap_s" = [0.0, 1.0]\n',
        "st.toml",
    )
    spec = load_study(st)
    for c in spec.combinations():
        for v in (0.0, 1.0):
            ctrl = tomllib.loads(spec.episode(c, {"controller.settings.time_gap_s": v}).scenario_toml)[
                "controller"
            ]
            assert (ctrl["name"], ctrl["settings"]["time_gap_s"]) == (c.controller, v)
    # without the axis the switch still takes safe_tube's own default (the CLI's --controller, unchanged)
    spec = load_study(
        _write(tmp_path, 'scenario = "base.toml"\nrender = false\ncontrollers = ["safe_tube"]\n')
    )
    ctrl = tomllib.loads(spec.episode(spec.combinations()[0], {}).scenario_toml)["controller"]
    assert ctrl["settings"]["time_gap_s"] == 1.4


def test_a_suite_seed_beyond_sumos_range_is_a_bad_suite(tmp_path: Path) -> None:
    # seeds = [2147483648] was accepted: SUMO refused its --seed inside the case, exit 1 as if the code regressed
    from cosim.study.suite import SuiteError, load_suite

    _write(tmp_path, BASE, "base.toml")
    p = _write(tmp_path, '[[case]]\nscenario = "base.toml"\nseeds = [0, 2147483648]\n', "su.toml")
    with pytest.raises(
        SuiteError,
        match=re.escape(f"{p}: case[0].seeds must be a list of integers in [0, 2147483647] (got [0, "),
    ):
        load_suite(p)
    p.write_text(p.read_text().replace("2147483648", "2147483647"))
    assert [c.seed for c in load_suite(p).cases] == [0, 2147483647]


@pytest.mark.parametrize(
    ("sampler", "message"),
    [
        ('kind = "grid"\nsamples = 5', r"sampler.samples does not apply to kind = 'grid' .*\(got 5\)"),
        ('kind = "grid"\nseed = 3', r"sampler.seed does not apply to kind = 'grid' .*\(got 3\)"),
        (
            'kind = "random"\nsamples = 2\nbatch = 4',
            r"sampler.batch only applies to kind = 'cross_entropy' .*\(got 4\)",
        ),
        (
            'kind = "sobol"\nsamples = 2\nsmoothing = 0.5',
            r"sampler.smoothing only applies to kind = 'cross_entropy'",
        ),
        (
            'kind = "random"\nsamples = 2\nelite_fraction = 0.5',
            r"sampler.elite_fraction only applies to kind",
        ),
    ],
)
def test_a_sampler_key_its_kind_never_reads_is_refused(tmp_path: Path, sampler: str, message: str) -> None:
    # accepted and ignored: a grid with samples = 5 ran its 2 grid points, a random design ignored batch
    from cosim.study.spec import StudyError, load_study

    _write(tmp_path, BASE, "base.toml")
    body = 'scenario = "base.toml"\nrender = false\n[sampler]\n{}\n[axes]\n"ego[0].gap_m" = [30.0, 40.0]\n'
    with pytest.raises(StudyError, match=message):
        load_study(_write(tmp_path, body.format(sampler), "st.toml"))
    # the defaults stay accepted (the acceptance checks write `samples = 0` on a grid)
    for ok in ('kind = "grid"\nsamples = 0\nseed = 0', 'kind = "random"\nsamples = 2\nseed = 4\nbatch = 8'):
        assert load_study(_write(tmp_path, body.format(ok), "st.toml")).sampler.kind in ("grid", "random")


@pytest.mark.parametrize(
    ("edit", "key", "vid"),
    [
        (("[lead]\n", '[lead]\nid = "bg0"\n'), "lead.id", "bg0"),
        (("[[ego]]\n", '[[ego]]\nid = "bg2"\n'), "ego[0].id", "bg2"),
        (("[[ego]]\n", '[[ego]]\nid = "eq0"\n'), "ego[0].id", "eq0"),
    ],
)
def test_an_id_of_the_background_traffic_is_refused(
    tmp_path: Path, edit: tuple[str, str], key: str, vid: str
) -> None:
    # the background is named bg0.. (equipped ones eq0..): SUMO refused the second vehicle at start, exit 1
    traffic = "\n[traffic]\nvehicles = 4\nlanes = [0, 2]\nequipped_fraction = 0.5\n"
    p = _write(tmp_path, BASE.replace(*edit, 1) + traffic)
    with pytest.raises(ScenarioError, match=re.escape(f"{p}: {key} is a background vehicle's id (bg0..bg3")):
        load_scenario(p)
    # beyond the background's count, or without background traffic, the id is free
    assert load_scenario(_write(tmp_path, BASE.replace(*edit, 1))).egos
    assert load_scenario(_write(tmp_path, BASE.replace(*edit, 1) + traffic.replace("4", "0", 1))).egos


def test_an_extra_routes_vehicle_named_like_an_equipped_background_car_is_refused(tmp_path: Path) -> None:
    # bg<i> was checked, eq<i> (the equipped share of the traffic) was not: SUMO failed at start
    (tmp_path / "extra.rou.xml").write_text(
        '<routes>\n  <vType id="x" accel="2.6" decel="4.5"/>\n'
        '  <vehicle id="eq0" type="x" depart="0" departPos="10"><route edges="hw"/></vehicle>\n</routes>\n'
    )
    text = BASE.replace("seed = 1\n", 'seed = 1\nroutes = "extra.rou.xml"\n', 1)
    p = _write(tmp_path, text + "\n[traffic]\nvehicles = 6\nlanes = [0, 2]\nequipped_fraction = 0.5\n")
    with pytest.raises(
        ScenarioError, match=r"routes has a <vehicle> id 'eq0' that the scenario's own vehicles use"
    ):
        load_scenario(p)


def test_the_calibration_commands_check_their_options_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a --shifted typo raised after minutes of rendering and embedding (the calibration lost); negative counts
    # and seeds started the work, or failed with numpy's "expected non-negative integer"
    from cosim.ood_calibration import main as ood_main
    from cosim.presence_calibration import main as presence_main

    afile = tmp_path / "afile"
    afile.write_text("x")
    cases = [
        (ood_main, ["--shifted", "rain:O.7"], "error: --shifted: 'rain:O.7' is not KIND or KIND:INTENSITY"),
        (ood_main, ["--shifted", "snow"], "error: --shifted: 'snow' is not KIND or KIND:INTENSITY"),
        (ood_main, ["--weathers", "rain:1.5"], "error: --weathers: 'rain:1.5' is not KIND or KIND:INTENSITY"),
        (ood_main, ["--n-cal", "-1"], "error: --n-cal must be >= 1 (got -1)"),
        (ood_main, ["--seed", "-1"], "error: --seed must be >= 0 (got -1)"),
        (ood_main, ["--json", str(tmp_path)], f"error: --json {tmp_path}: is a folder, not a file"),
        (presence_main, ["--n-eval", "-1"], "error: --n-eval must be >= 0 (got -1)"),
        (presence_main, ["--eval-seed", "-1"], "error: --eval-seed must be >= 0 (got -1)"),
        (presence_main, ["--scenes-cache", str(afile)], f"error: --scenes-cache {afile}: is not a folder"),
        (
            presence_main,
            ["--json", str(afile / "r.json")],
            f"error: --json {afile}: exists and is not a folder",
        ),
    ]
    for main_of, argv, start in cases:
        capsys.readouterr()
        assert main_of([*argv, "--no-save"]) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith(start) and "Traceback" not in err, (argv, err)


def test_cosim_run_never_overwrites_its_own_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # `cosim run X/scenario.toml --out X` replaced the hand-written file by the resolved dump (and an extra routes
    # file named scenario.rou.xml by the generated one): a run folder's outputs are removed first, then written
    d = tmp_path / "x"
    d.mkdir()
    p = _write(d, "# my notes\n" + BASE, "scenario.toml")
    rc, _, err = _cli(["run", str(p), "--out", str(d), "--no-render", "--no-progress"], capsys)
    assert rc == 2 and err.startswith(f"error: --out {d} would overwrite the input {d / 'scenario.toml'}")
    assert p.read_text().startswith("# my notes\n") and sorted(f.name for f in d.iterdir()) == [
        "scenario.toml"
    ]
    (d / "scenario.rou.xml").write_text('<routes>\n  <vType id="x" accel="2.6" decel="4.5"/>\n</routes>\n')
    q = _write(tmp_path, BASE.replace("seed = 1\n", 'seed = 1\nroutes = "x/scenario.rou.xml"\n', 1), "r.toml")
    rc, _, err = _cli(["run", str(q), "--out", str(d), "--no-render", "--no-progress"], capsys)
    assert rc == 2 and f"would overwrite the input {d / 'scenario.rou.xml'}" in err
    # a resolved scenario (a study episode's, a run's) reruns in its own folder, as before
    r = tmp_path / "r"
    assert _cli(["run", str(q), "--out", str(r), "--no-render", "--no-progress"], capsys)[0] == 0
    assert (
        _cli(["run", str(r / "scenario.toml"), "--out", str(r), "--no-render", "--no-progress"], capsys)[0]
        == 0
    )


def test_alpha_errors_in_a_study_name_the_study_and_an_alpha_axis_needs_a_controller_that_takes_it(
    tmp_path: Path,
) -> None:
    from cosim.study.spec import StudyError, load_study

    _write(tmp_path, BASE, "base.toml")
    head = 'scenario = "base.toml"\nrender = false\n'
    # the quantile check named the base scenario only, not the study file and its axis point
    st = _write(
        tmp_path, head + 'controllers = ["fixed_alpha_tube"]\n[axes]\n"controller.alpha" = [0.1, 1e-6]\n'
    )
    with pytest.raises(
        StudyError,
        match=re.escape("(scenario base.toml with controller.alpha = 1e-06): controller.alpha has an"),
    ):
        load_study(st).episode(load_study(st).combinations()[0], {"controller.alpha": 1e-6})
    # safe_tube takes no alpha: the axis ran identical episodes under two ids
    st.write_text(head + 'controllers = ["safe_tube"]\n[axes]\n"controller.alpha" = [0.1, 0.2]\n')
    with pytest.raises(StudyError, match=r'axes."controller.alpha" applies to no controller of the study'):
        load_study(st)


def test_scenarios_lists_a_studies_folder_without_calling_its_study_files_broken(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # `cosim scenarios --dir sumo_scenarios/studies` printed "unknown key 'scenario'" per study file, exit 2
    rc, out, err = _cli(["scenarios", "--dir", str(SCENARIOS / "studies")], capsys)
    assert rc == 0 and "braking_lead_base" in out and "penetration_base" in out
    assert "unknown key" not in err and "braking_lead.toml (study file: cosim study)" in err
    rc, _, err = _cli(["scenarios", "--dir", str(SCENARIOS / "suites")], capsys)
    assert (
        rc == 2 and "regression.toml (suite file: cosim regress)" in err and "error: no scenario files" in err
    )


def test_report_on_an_unfinished_study_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # a killed or running study (study.json and episodes, no table yet) read "is DIR a study folder?"
    (tmp_path / "study.json").write_text("{}")
    rc, _, err = _cli(["report", str(tmp_path)], capsys)
    assert (
        rc == 2 and f"({tmp_path} holds a study that has not finished: run its `cosim study` command" in err
    )


def test_dry_run_of_a_cross_entropy_study_counts_refused_points_as_the_run_does(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the run records a combination the scenario refuses; --dry-run refused the whole study for it (exit 2)
    _write(tmp_path, BASE, "base.toml")
    st = _write(
        tmp_path,
        'scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n'
        '[sampler]\nkind = "cross_entropy"\nsamples = 8\nbatch = 4\nseed = 1\n'
        '[axes]\n"lead.manoeuvre.decel_mps2" = { low = 8.0, high = 11.0 }\n'
        '"lead.max_decel_mps2" = { low = 6.0, high = 7.9 }\n',
        "ce.toml",
    )
    rc, out, _ = _cli(["study", str(st), "--dry-run"], capsys)
    assert rc == 0 and "0 resolve to valid scenarios and 4 are refused by the scenario" in out


def test_compare_refuses_a_controller_paired_with_itself(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # `--controllers safe_tube safe_tube` printed a table of zero changes
    _write(tmp_path, BASE, "base.toml")
    st = _write(tmp_path, 'scenario = "base.toml"\nrender = false\ncontrollers = ["nominal"]\n', "st.toml")
    out = tmp_path / "out"
    assert _cli(["study", str(st), "--out", str(out), "--workers", "1", "--no-progress"], capsys)[0] == 0
    rc, _, err = _cli(["compare", str(out), "--controllers", "nominal", "nominal"], capsys)
    assert rc == 2 and err.startswith("error: --controllers names nominal twice")


def test_dry_run_refuses_the_options_the_run_refuses(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # --dry-run passed `--workers 0`, `--ray-address` without `--engine ray` and an --out under a file, which
    # the same command without --dry-run refuses
    _write(tmp_path, BASE, "base.toml")
    st = _write(tmp_path, 'scenario = "base.toml"\nrender = false\n', "st.toml")
    afile = tmp_path / "afile"
    afile.write_text("x")
    cases = [
        (["--workers", "0"], "error: --workers must be >= 1 (got 0)"),
        (["--ray-address", "127.0.0.1:1"], "error: --ray-address needs --engine ray"),
        (["--out", str(afile / "x")], f"error: --out {afile / 'x'}: is under {afile}, which is a file"),
    ]
    for extra, start in cases:
        for dry in ([], ["--dry-run"]):
            argv = ["study", str(st), *dry, *extra]
            if "--out" not in extra:
                argv += ["--out", str(tmp_path / "o")]
            rc, _, err = _cli(argv, capsys)
            assert rc == 2 and err.startswith(start), (argv, err)


def test_train_resume_refuses_a_folder_with_nothing_to_resume(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # a mistyped --out with --resume started a whole training from scratch
    import cosim.commands.train as train_cmd

    started: list[Path] = []
    monkeypatch.setattr(train_cmd, "train_profile", lambda profile, out, **kw: started.append(out))
    out = tmp_path / "train_ful"
    rc, _, err = _cli(["train", "--profile", "quick", "--out", str(out), "--resume", "--no-progress"], capsys)
    assert rc == 2 and err.startswith(f"error: --resume: {out} holds nothing to resume") and not started
    (out / "checkpoints").mkdir(parents=True)
    (out / "checkpoints" / "ckpt_path0.pt").write_bytes(b"")
    rc, _, _ = _cli(["train", "--profile", "quick", "--out", str(out), "--resume", "--no-progress"], capsys)
    assert rc == 0 and started == [out]  # something to resume: the (injected) trainer runs
