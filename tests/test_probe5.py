"""probe5: held-out inputs for `cosim compare`, `cosim report` and the study samplers (bugs found, each with its
test). The study folders are written directly (a results table and study.json), so nothing here runs SUMO."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import pytest

from cosim.cli import main
from cosim.study.results import RESULTS_FILE, write_table
from cosim.study.samplers import make_sampler
from cosim.study.spec import Axis, SamplerSpec

AXIS = "ego[0].gap_m"


def _folder(
    tmp: Path, name: str, *, fingerprint: str = "f00d", gaps: tuple[float, ...] = (30.0, 60.0)
) -> Path:
    """A finished study folder: study.json and results.parquet of one controller over one axis."""
    d = tmp / name
    d.mkdir()
    rows = [
        {
            "episode_id": f"{name}{i}",
            AXIS: g,
            "controller": "safe_tube",
            "perception": "oracle",
            "weather": "clear",
            "seed": 0,
            "ego_id": "ego0",
            "status": "ok",
            "error": None,
            "scenario_file": f"episodes/{name}{i}/scenario.toml",
            "d_s_m": 10.0,
            "collision": False,
            "min_gap_m": g / 2,
            "min_ttc_s": 5.0,
            "below_ds": False,
            "robustness": g / 2 - 10.0,
            "coverage_steps": 30.0,
            "interval_covered": 30.0,
            "box_covered": 30.0,
        }
        for i, g in enumerate(gaps)
    ]
    meta = {"name": "p", "axes": [AXIS], "sampler": {"kind": "grid"}, "fingerprint": fingerprint}
    write_table(d / RESULTS_FILE, rows, meta)
    (d / "study.json").write_text(
        json.dumps({"name": "p", "fingerprint": fingerprint, "study_file": "p.toml"})
    )
    return d


@pytest.mark.parametrize("target", ["results.parquet", "study.json", "episodes/x/result.json"])
def test_compare_out_onto_a_file_of_a_study_folder_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], target: str
) -> None:
    # `cosim compare A B --out A/results.parquet` wrote the markdown table over A's results: the study was lost
    a, b = _folder(tmp_path, "a"), _folder(tmp_path, "b")
    out = a / target
    out.parent.mkdir(parents=True, exist_ok=True)
    if not out.exists():
        out.write_text("{}")
    before = out.read_bytes()
    assert main(["compare", str(a), str(b), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"--out {out}" in err and "study folder" in err
    assert out.read_bytes() == before
    # a new file beside the study's own (the README's `runs/after/compare.md`) is still fine
    assert main(["compare", str(a), str(b), "--out", str(a / "compare.md")]) == 0
    assert (a / "compare.md").read_text().startswith("Comparison:")


def test_compare_a_folder_with_itself_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # it printed a table of zero changes with p = 1 everywhere and nothing else: "no change" from a slip. Still
    # compared (test_study.py uses it as a self-check), with a note on stderr
    a = _folder(tmp_path, "a")
    for other in (a, a / RESULTS_FILE, tmp_path / "." / "a"):
        assert main(["compare", str(a), str(other)]) == 0
        captured = capsys.readouterr()
        assert "the same study folder" in captured.err and "(0 / 0, p 1)" in captured.out


def test_compare_an_unfinished_study_says_it_has_not_finished(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # it asked "is P a study folder?" of a study folder whose table is written at the end (as `cosim report` says)
    a, p = _folder(tmp_path, "a"), _folder(tmp_path, "p")
    (p / RESULTS_FILE).unlink()
    assert main(["compare", str(a), str(p)]) == 2
    err = capsys.readouterr().err
    assert "has not finished" in err and str(p / RESULTS_FILE) in err


def test_report_refuses_the_table_of_another_study(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a results.parquet copied from another study rebuilt that study's report in this folder without a word
    a = _folder(tmp_path, "a", fingerprint="aaaa")
    other = _folder(tmp_path, "o", fingerprint="bbbb")
    (a / RESULTS_FILE).write_bytes((other / RESULTS_FILE).read_bytes())
    assert main(["report", str(a)]) == 2
    err = capsys.readouterr().err
    assert str(a / RESULTS_FILE) in err and "bbbb" in err and "aaaa" in err
    assert not (a / "report.md").exists()
    # its own table rebuilds
    assert main(["report", str(other)]) == 0


def test_report_names_a_corrupt_sampler_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # it read "a/results.parquet: cannot rebuild the report (JSONDecodeError: ...)": the wrong file
    a = _folder(tmp_path, "a")
    (a / "sampler.json").write_text("{bad")
    assert main(["report", str(a)]) == 2
    err = capsys.readouterr().err
    assert f"error: {a / 'sampler.json'}: " in err and "results.parquet" not in err


def test_report_names_the_path_it_cannot_write(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # figures/ a file (or not writable): it read "a/results.parquet: cannot rebuild the report (FileExistsError...)"
    a = _folder(tmp_path, "a")
    (a / "figures").write_text("not a folder")
    assert main(["report", str(a)]) == 2
    err = capsys.readouterr().err
    assert f"error: {a / 'figures'}: exists and is not a folder" in err


@pytest.mark.parametrize("kind", ["random", "sobol"])
def test_an_integer_range_is_sampled_uniformly_over_its_integers(kind: str) -> None:
    # { low = 0, high = 2 } drew 0 and 2 a quarter of the time each and 1 half of it: the rounding of a uniform
    # draw on [0, 2] gives the ends half the width of the values inside
    axis = Axis("traffic.vehicles", low=0.0, high=2.0, integer=True)
    points = make_sampler([axis], SamplerSpec(kind=kind, samples=3000)).ask()
    counts = Counter(p["traffic.vehicles"] for p in points)
    assert sorted(counts) == [0.0, 1.0, 2.0]
    assert all(abs(c / 3000 - 1 / 3) < 0.03 for c in counts.values()), counts
    # a float range is untouched: uniform on [low, high)
    flt = Axis("ego[0].gap_m", low=30.0, high=60.0)
    assert all(
        30.0 <= p["ego[0].gap_m"] < 60.0
        for p in make_sampler([flt], SamplerSpec(kind=kind, samples=64)).ask()
    )


ROOT = Path(__file__).resolve().parent.parent
PENETRATION = ROOT / "sumo_scenarios" / "studies" / "penetration_base.toml"


@pytest.mark.parametrize(("fraction", "noted"), [(0.01, True), (0.1, False), (0.0, False)])
def test_cosim_run_notes_an_equipped_fraction_that_equips_no_car(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], fraction: float, noted: bool
) -> None:
    # 1 % of 20 cars rounds to none: the run controlled ego0 alone and said nothing (the study's metrics then
    # read as a penetration of 1 % that never happened)
    text = PENETRATION.read_text().replace('"../networks/', f'"{PENETRATION.parent.parent}/networks/')
    text = text.replace("duration_s = 30.0", "duration_s = 0.5").replace("vehicles = 150", "vehicles = 20")
    text = text.replace("equipped_fraction = 0.1", f"equipped_fraction = {fraction}")
    p = tmp_path / "pen.toml"
    p.write_text(text)
    assert main(["run", str(p), "--out", str(tmp_path / "r"), "--no-progress", "--no-render"]) == 0
    err = capsys.readouterr().err
    assert ("rounds to no equipped car" in err) is noted, err
    egos = json.loads((tmp_path / "r" / "metrics.json").read_text())["egos"]
    assert len(egos) == {0.01: 1, 0.1: 3, 0.0: 1}[fraction]


def test_compare_refuses_a_parquet_file_that_is_no_study_table(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # two foreign parquet files: a KeyError traceback ('episode_id'), exit 1
    import pyarrow as pa
    import pyarrow.parquet as pq

    for name in ("x", "y"):
        (tmp_path / name).mkdir()
        pq.write_table(pa.table({"a": [1, 2]}), tmp_path / name / RESULTS_FILE)
    assert main(["compare", str(tmp_path / "x"), str(tmp_path / "y")]) == 2
    assert main(["compare", str(tmp_path / "x"), "--controllers", "a", "b"]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 'x' / RESULTS_FILE}: not a study's results table" in err
    assert "Traceback" not in err


def test_report_ignores_an_unusable_mplbackend_from_the_environment(tmp_path: Path) -> None:
    # every figure goes to a file through Agg, but MPLBACKEND=bogus made `import matplotlib` raise: `cosim report`
    # read "results.parquet: cannot rebuild the report (ValueError: Key backend ...)" and `cosim study` ended with
    # a traceback after its last episode, no report written
    import os
    import subprocess
    import sys

    a = _folder(tmp_path, "a")
    env = {**os.environ, "MPLBACKEND": "bogus"}
    res = subprocess.run(
        [str(Path(sys.executable).parent / "cosim"), "report", str(a)],
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    assert res.returncode == 0, res.stderr
    assert (a / "figures" / "min_gap_cdf.png").is_file()


def test_a_rebuilt_report_without_a_heatmap_removes_the_stale_one(tmp_path: Path) -> None:
    """A heatmap left in figures/ by an earlier report of the folder is removed when the rebuilt report draws
    none (one axis): it showed data no longer in the folder."""
    from cosim.study.report import _figures

    rows = [
        {
            "episode_id": f"e{i}",
            "status": "ok",
            "controller": "safe_tube",
            "ego[0].gap_m": g,
            "min_gap_m": g / 3,
            "min_ttc_s": 5.0,
            "d_s_m": 10.0,
            "collision": False,
        }
        for i, g in enumerate((30.0, 45.0, 60.0))
    ]
    (tmp_path / "figures").mkdir()
    stale = tmp_path / "figures" / "heatmap_min_gap.png"
    stale.write_bytes(b"old")
    made = _figures(tmp_path, rows, {"axes": ["ego[0].gap_m"]})
    assert "heatmap" not in made and not stale.exists()
    assert (tmp_path / "figures" / "min_gap_cdf.png").is_file()
