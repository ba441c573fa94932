"""The `cosim` CLI, called in-process through `main(argv)`: help, bad scenarios, a real run's outputs."""

from __future__ import annotations

import csv
import json
import math
import re
from pathlib import Path

import pytest
from conftest import ink_fraction, png_pixels

from cosim.cli import main
from cosim.recording import METRIC_KEYS

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _short_copy(tmp_path: Path, name: str, duration_s: float) -> Path:
    """A copy of a shipped scenario with a shorter duration and its network path made absolute."""
    text = (SCENARIOS / f"{name}.toml").read_text()
    text = re.sub(r"^duration_s = .*$", f"duration_s = {duration_s}", text, count=1, flags=re.M)
    text = re.sub(r'^network = "(.*)"$', lambda m: f'network = "{SCENARIOS / m.group(1)}"', text, flags=re.M)
    p = tmp_path / f"{name}.toml"
    p.write_text(text)
    return p


def test_run_help_explains_every_option(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "--help"]) == 0
    out = capsys.readouterr().out
    for opt in ("--out", "--controller", "--perception", "--weather", "--seed", "--video", "--no-render"):
        assert re.search(rf"^\s+{opt}\b.*\S", out, flags=re.M), f"{opt} is not explained"
    for name in ("conformal_tube", "sumo_acc", "oracle", "noisy", "ensemble", "rain", "night"):
        assert name in out


def test_bad_scenario_exits_2_with_the_file_and_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "zz_bad.toml"
    bad.write_text("bogus_key_xyz = 1\n" + _short_copy(tmp_path, "hard_brake", 1.0).read_text())
    assert main(["run", str(bad), "--perception", "oracle", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert lines[0].startswith(f"error: {bad}: ") and "unknown key 'bogus_key_xyz'" in lines[0]
    assert not (tmp_path / "o").exists()  # refused before anything ran


def test_bad_value_names_the_dotted_key(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _short_copy(tmp_path, "hard_brake", 1.0)
    src.write_text(src.read_text().replace("speed_mps = 20.0", "speed_mps = -1.0", 1))
    assert main(["run", str(src), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert re.fullmatch(
        rf"error: {re.escape(str(src))}: ego\[0\]\.speed_mps must be >= 0 \(got -1(\.0)?\)", err
    )


def test_missing_file_and_bad_toml_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "zz_does_not_exist.toml"
    assert main(["run", str(missing)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"error: {missing}: no such scenario file"
    broken = tmp_path / "zz_bad_syntax.toml"
    broken.write_text("this is = = not toml\n")
    assert main(["run", str(broken)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"error: {broken}: invalid TOML") and "Traceback" not in err


def test_unknown_option_value_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(SCENARIOS / "hard_brake.toml"), "--controller", "bogus"]) == 2
    assert "invalid choice: 'bogus'" in capsys.readouterr().err


def test_run_writes_all_outputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _short_copy(tmp_path, "hard_brake", 2.0)
    out = tmp_path / "run"
    rc = main(["run", str(src), "--perception", "oracle", "--seed", "5", "--out", str(out), "--video"])
    assert rc == 0
    printed = capsys.readouterr().out
    assert f"results: {out}" in printed and str(out / "fig8.png") in printed
    for f in ("trace.csv", "metrics.json", "fig8.png", "scenario.toml", "video.mp4"):
        assert (out / f).stat().st_size > 0, f
    assert ink_fraction(png_pixels(out / "fig8.png")) > 0.03  # a drawn figure, not an empty canvas
    import cv2

    cap = cv2.VideoCapture(str(out / "video.mp4"))
    frames = 0
    while cap.read()[0]:
        frames += 1
    assert frames == 20  # one frame per step
    text = (out / "metrics.json").read_text()
    assert "NaN" not in text and "Infinity" not in text
    m = json.loads(text)
    missing = [k for k in METRIC_KEYS if k not in m]
    assert not missing
    assert m["collision"] is False and m["steps"] == 20 and m["sim_time_s"] == pytest.approx(2.0)
    assert m["realtime_factor"] > 0 and m["render_ms_median"] > 0 and m["control_us_median"] > 0
    assert set(m["egos"]) == {"ego0"} and all(k in m["egos"]["ego0"] for k in METRIC_KEYS)
    assert m["perception"] == "oracle" and m["seed"] == 5
    # every key it wrote is defined once in the shared vocabulary (cosim/metrics.py), pooled and per ego
    from cosim.metrics import unknown_keys

    assert unknown_keys(m, "run") == [] and unknown_keys(m["egos"]["ego0"], "run") == []
    # the resolved scenario carries the overrides and loads again
    from cosim.scenario import load_scenario

    resolved = load_scenario(out / "scenario.toml")
    assert resolved.seed == 5 and resolved.perception.provider == "oracle" and resolved.duration_s == 2.0
    with open(out / "trace.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 20 and rows[0]["ego_id"] == "ego0"
    assert math.isclose(float(rows[1]["time_s"]), 0.1)


def test_run_no_render_refuses_ensemble(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = _short_copy(tmp_path, "hard_brake", 1.0)
    assert (
        main(["run", str(src), "--perception", "ensemble", "--no-render", "--out", str(tmp_path / "o")]) == 2
    )
    assert "needs rendered images" in capsys.readouterr().err


def test_setup_failure_is_one_line_without_outputs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    empty = tmp_path / "no_weights"
    empty.mkdir()
    (empty / "model_card.json").write_text("{}")  # a card (else the scenario is refused up front), no weights
    src = _short_copy(tmp_path, "hard_brake", 1.0)
    src.write_text(src.read_text() + f'\n[perception]\nprovider = "ensemble"\nmodel = "{empty}"\n')
    out = tmp_path / "o"
    assert main(["run", str(src), "--out", str(out)]) == 2  # missing weights are bad input (cosim.errors)
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "model_card.json" in err and len(err.splitlines()) == 1
    assert not (out / "metrics.json").exists() and "WeightsError" in (out / "error.log").read_text()


def test_a_reader_that_leaves_the_pipe_gets_no_traceback() -> None:
    """`cosim scenarios | head -1`: the reader closes the pipe before the command writes; the command ends with
    128 + SIGPIPE and no traceback (it printed a BrokenPipeError traceback)."""
    import subprocess
    import sys

    script = Path(sys.executable).parent / "cosim"
    proc = subprocess.Popen([str(script), "scenarios"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # before the interpreter has even started: every write hits a closed pipe
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141, err
    assert "Traceback" not in err and "BrokenPipeError" not in err, err
