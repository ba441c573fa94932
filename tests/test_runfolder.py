"""The run folder of `cosim run` (SUMO-native files, streamed trace, Parquet, status, --out checks, signals) and the
loop's run-time fault tolerance (lead leaves, estimator faults, frozen / blank frames), with real SUMO."""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from cosim.cli import main
from cosim.loop import LoopSettings, build_loop
from cosim.providers import Odometry, _LaggedBox
from cosim.scenario import load_scenario
from cosim.session import SumoSession, sumo_binary

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "sumo_scenarios"
COSIM = [sys.executable, "-c", "import sys; from cosim.cli import main; sys.exit(main())"]


def _copy(tmp_path: Path, name: str, duration_s: float, **replace: str) -> Path:
    """A shipped scenario with another duration, its network / profile paths made absolute, keys replaced."""
    text = (SCENARIOS / f"{name}.toml").read_text()
    text = re.sub(r"^duration_s = .*$", f"duration_s = {duration_s}", text, count=1, flags=re.M)
    text = re.sub(r'"(networks|profiles)/', lambda m: f'"{SCENARIOS / m.group(1)}/', text)
    for key, value in replace.items():
        text = re.sub(rf"^{key} = .*$", f"{key} = {value}", text, count=1, flags=re.M)
    p = tmp_path / f"{name}.toml"
    p.write_text(text)
    return p


def _csv_rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _fcd_positions(path: Path, vid: str) -> dict[str, tuple[float, float]]:
    out = {}
    for _, el in ET.iterparse(path):
        if el.tag == "timestep":
            for v in el.findall("vehicle"):
                if v.get("id") == vid:
                    out[el.get("time", "")] = (float(v.get("x", "nan")), float(v.get("y", "nan")))
            el.clear()
    return out


# ---- the SUMO-native run folder -------------------------------------------------------------------------------


def test_run_folder_is_sumo_native_and_replays_standalone(tmp_path: Path) -> None:
    src = _copy(tmp_path, "cut_in", 6.0, at_s="1.0")
    out = tmp_path / "run"
    assert (
        main(["run", str(src), "--perception", "oracle", "--no-render", "--out", str(out), "--no-progress"])
        == 0
    )
    for name in (
        "scenario.rou.xml",
        "run.sumocfg",
        "ssm.xml",
        "collisions.xml",
        "replay.fcd.xml",
        "status.json",
    ):
        assert (out / name).is_file(), name
    for name in ("scenario.rou.xml", "ssm.xml", "collisions.xml", "run.sumocfg"):
        ET.parse(out / name)  # well-formed XML, SUMO's files closed properly
    assert not (out / "fcd.xml").exists()  # full FCD only on request
    ssm = ET.parse(out / "ssm.xml").getroot()
    assert ssm.tag == "SSMLog" and ET.parse(out / "collisions.xml").getroot().tag == "collisions"

    # sumo -c from another directory, standalone: the egos, lead and cutter replayed at their recorded positions
    replayed = tmp_path / "replayed.fcd.xml"
    res = subprocess.run(
        [sumo_binary(), "-c", str(out / "run.sumocfg"), "--no-step-log", "--fcd-output", str(replayed)],
        cwd="/",
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 0, res.stderr
    for vid in ("ego0", "lead", "cutter"):
        recorded, again = _fcd_positions(out / "replay.fcd.xml", vid), _fcd_positions(replayed, vid)
        common = sorted(set(recorded) & set(again), key=float)[1:]  # the insertion step is SUMO's own
        assert len(common) >= 25, vid
        worst = max(math.dist(recorded[t], again[t]) for t in common)
        assert worst <= 0.02, f"{vid} replayed {worst:.3f} m off its recorded trajectory"


def test_fcd_on_request_and_replay_keeps_only_the_driven_vehicles(tmp_path: Path) -> None:
    src = _copy(tmp_path, "highway_traffic", 1.0)
    out = tmp_path / "run"
    args = [
        "run",
        str(src),
        "--perception",
        "oracle",
        "--no-render",
        "--fcd",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert main(args) == 0
    everyone = {v.get("id") for v in ET.parse(out / "fcd.xml").getroot().iter("vehicle")}
    replayed = {v.get("id") for v in ET.parse(out / "replay.fcd.xml").getroot().iter("vehicle")}
    assert replayed == {"ego0", "lead"} and len(everyone) > 40
    routed = {v.get("id") for v in ET.parse(out / "replay.rou.xml").getroot().iter("vehicle")}
    assert "ego0" not in routed and "lead" not in routed and len(routed) == len(everyone) - 2
    res = subprocess.run(
        [sumo_binary(), "-c", "run.sumocfg", "--no-step-log"], cwd=out, capture_output=True, text=True
    )
    assert res.returncode == 0, res.stderr


def test_parquet_trace_matches_the_csv_and_carries_its_settings(tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    from cosim.recording import TRACE_COLUMNS, read_trace_metadata

    src = _copy(tmp_path, "hard_brake", 2.0)
    out = tmp_path / "run"
    assert (
        main(["run", str(src), "--perception", "noisy", "--no-render", "--out", str(out), "--no-progress"])
        == 0
    )
    table = pq.read_table(out / "trace.parquet")
    rows = _csv_rows(out / "trace.csv")
    assert table.column_names == list(TRACE_COLUMNS) and table.num_rows == len(rows) == 20
    cols = table.to_pydict()

    def cell(v: object) -> str:
        return (
            ""
            if v is None
            else str(int(v))
            if isinstance(v, bool)
            else repr(v)
            if isinstance(v, float)
            else str(v)
        )

    for name in TRACE_COLUMNS:
        got = [cell(v) for v in cols[name]]
        assert got == [r[name] for r in rows], name  # bit-identical floats, missing = null
    assert table.schema.field("step").type == "int64" and table.schema.field("collided").type == "bool"
    assert table.schema.field("headway_true_m").metadata == {b"unit": b"m"}
    meta = read_trace_metadata(out / "trace.parquet")
    m = json.loads((out / "metrics.json").read_text())
    assert meta["stop_distance_m"] == 10.0 and meta["time_gap_s"] == 0.0 and meta["horizon_steps"] == 3
    assert meta["step_s"] == 0.1 and meta["mpc_dt_s"] == 1.0 and meta["report_alpha"] == 0.1
    assert meta["q_report"] == pytest.approx(m["q_report"]) and meta["completed"] is True
    assert meta["controller"] == "conformal_tube" and meta["perception"] == "noisy"


def test_trace_streams_and_flushes_every_simulated_second(tmp_path: Path) -> None:
    """While the run goes, trace.csv on disk holds every row up to the last whole simulated second."""
    from cosim.recording import TraceWriter

    s = load_scenario(_copy(tmp_path, "basic_follow", 3.0)).with_overrides(perception="oracle")
    seen: list[tuple[float, int]] = []
    with SumoSession(s) as sim:
        loop = build_loop(s, sim, settings=LoopSettings(render=False))
        writer = TraceWriter(tmp_path, metadata={"step_s": s.step_s})
        while not loop.done:
            recs = loop.step()
            writer.add(recs)
            seen.append((recs[-1].time_s, len(_csv_rows(tmp_path / "trace.csv"))))
        writer.close()
    for t, on_disk in seen:
        # at most one simulated second (10 steps, one ego) behind what the loop produced
        assert on_disk >= round(t / s.step_s) + 1 - 10
    assert len(_csv_rows(tmp_path / "trace.csv")) == s.steps


# ---- nothing lost: kill -9, SIGTERM, broken pipes, reused folders ------------------------------------------------


def _start(args: list[str], tmp_path: Path, **kw: Any) -> subprocess.Popen[bytes]:
    env = dict(os.environ, OMP_NUM_THREADS="1", TMPDIR=str(tmp_path / "tmp"), PYTHONPATH=str(ROOT))
    (tmp_path / "tmp").mkdir(exist_ok=True)
    return subprocess.Popen(COSIM + args, cwd=ROOT, env=env, **kw)


def _wait_rows(trace: Path, n: int, proc: subprocess.Popen[bytes], timeout_s: float = 240.0) -> None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        assert proc.poll() is None, "the run ended before it could be interrupted"
        if trace.is_file() and len(_csv_rows(trace)) >= n:
            return
        time.sleep(0.2)
    pytest.fail(f"no {n} trace rows after {timeout_s} s")


@pytest.mark.slow
def test_kill_9_leaves_a_valid_partial_trace_and_no_completed_claim(tmp_path: Path) -> None:
    src = _copy(tmp_path, "drive_cycle", 600.0)
    out = tmp_path / "run"
    proc = _start(["run", str(src), "--perception", "oracle", "--out", str(out), "--no-progress"], tmp_path)
    try:
        _wait_rows(out / "trace.csv", 30, proc)
        status = json.loads((out / "status.json").read_text())
        assert status["state"] == "running" and status["pid"] == proc.pid and status["completed"] is False
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    rows = _csv_rows(out / "trace.csv")
    assert len(rows) >= 30 and all(len(r) == len(rows[0]) and None not in r.values() for r in rows)
    assert [int(r["step"]) for r in rows] == list(range(len(rows)))
    assert not (out / "metrics.json").exists()
    claims = [f for f in out.glob("*.json") if json.loads(f.read_text()).get("completed") is True]
    assert claims == [] and json.loads((out / "status.json").read_text())["state"] == "running"
    assert not any((tmp_path / "tmp").iterdir())  # no temporary folder was needed, none leaked
    # a new run in the same folder is not refused by the dead run's "running" status, and leaves no stale file
    short = _copy(tmp_path, "basic_follow", 1.0)
    assert main(["run", str(short), "--perception", "oracle", "--out", str(out), "--no-progress"]) == 0
    assert (
        len(_csv_rows(out / "trace.csv")) == 10 and json.loads((out / "status.json").read_text())["completed"]
    )


@pytest.mark.slow
def test_sigterm_writes_partial_results_and_cleans_up(tmp_path: Path) -> None:
    src = _copy(tmp_path, "drive_cycle", 600.0)
    out = tmp_path / "run"
    args = ["run", str(src), "--perception", "oracle", "--no-render", "--out", str(out), "--no-progress"]
    proc = _start(args, tmp_path, stderr=subprocess.PIPE)
    try:
        _wait_rows(out / "trace.csv", 20, proc)
    finally:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and b"Traceback" not in err and b"SIGTERM" in err
    m = json.loads((out / "metrics.json").read_text())
    assert m["completed"] is False and "SIGTERM" in m["error"] and m["steps"] >= 20
    status = json.loads((out / "status.json").read_text())
    assert status["state"] == "failed" and status["completed"] is False
    assert len(_csv_rows(out / "trace.csv")) == m["steps"]
    import pyarrow.parquet as pq

    assert pq.read_table(out / "trace.parquet").num_rows == m["steps"]
    assert not any((tmp_path / "tmp").iterdir())


def test_a_closed_stdout_does_not_fail_the_run(tmp_path: Path) -> None:
    src = _copy(tmp_path, "basic_follow", 1.0)
    out = tmp_path / "run"
    proc = _start(
        ["run", str(src), "--perception", "oracle", "--no-render", "--out", str(out), "--no-progress"],
        tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout is not None
    proc.stdout.close()  # the reader went away (`cosim run ... | head -0`)
    _, err = proc.communicate(timeout=240)
    assert proc.returncode == 0, err.decode()
    assert b"Traceback" not in err and b"BrokenPipe" not in err
    assert json.loads((out / "metrics.json").read_text())["completed"] is True


def test_reusing_an_out_folder_never_mixes_two_runs(tmp_path: Path) -> None:
    out = tmp_path / "run"
    first = _copy(tmp_path, "platoon", 1.0)
    assert (
        main(["run", str(first), "--perception", "oracle", "--fcd", "--out", str(out), "--no-progress"]) == 0
    )
    assert (out / "fcd.xml").exists() and list(out.glob("fig8_*.png"))
    (out / "error.log").write_text("from an earlier failed run\n")
    (out / "notes.txt").write_text("the user's own file\n")
    second = _copy(tmp_path, "basic_follow", 1.0)
    assert main(["run", str(second), "--perception", "oracle", "--out", str(out), "--no-progress"]) == 0
    assert (
        not (out / "fcd.xml").exists()
        and not list(out.glob("fig8_*.png"))
        and not (out / "error.log").exists()
    )
    assert (out / "notes.txt").read_text() == "the user's own file\n"
    assert {r["ego_id"] for r in _csv_rows(out / "trace.csv")} == {"ego0"}
    assert json.loads((out / "metrics.json").read_text())["scenario"] == "basic_follow"


def test_a_folder_in_use_by_a_live_run_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import socket

    out = tmp_path / "run"
    out.mkdir()
    # this test's own parent process is alive: a run "running" there must not be clobbered
    status = {"state": "running", "completed": False, "pid": os.getppid(), "host": socket.gethostname()}
    (out / "status.json").write_text(json.dumps(status))
    src = _copy(tmp_path, "basic_follow", 1.0)
    assert main(["run", str(src), "--perception", "oracle", "--out", str(out)]) == 2
    assert "still going on" in capsys.readouterr().err
    assert json.loads((out / "status.json").read_text()) == status


@pytest.mark.parametrize("kind", ["file", "under_file", "read_only", "read_only_parent", "read_only_mount"])
def test_bad_out_is_refused_before_sumo_starts(
    tmp_path: Path, kind: str, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def no_sumo(*a: object, **k: object) -> None:
        raise AssertionError("SUMO started although --out is bad")

    monkeypatch.setattr(SumoSession, "__init__", no_sumo)
    afile = tmp_path / "afile"
    afile.write_text("x")
    if kind == "file":
        out = afile
    elif kind == "under_file":
        out = afile / "sub" / "run"
    elif kind == "read_only":
        out = tmp_path / "ro"
        out.mkdir()
        out.chmod(0o555)
    elif kind == "read_only_parent":
        (tmp_path / "ro").mkdir()
        (tmp_path / "ro").chmod(0o555)
        out = tmp_path / "ro" / "run"
    else:
        out = tmp_path / "ro"
        out.mkdir()
        # a writable mode on a read-only file system: creating a file fails (EROFS), as on a read-only mount
        real_open = Path.open

        def ro_open(self: Path, mode: str = "r", *a: Any, **k: Any) -> Any:
            if self.parent == out and any(c in mode for c in "wxa"):
                raise OSError(30, "Read-only file system")
            return real_open(self, mode, *a, **k)

        monkeypatch.setattr(Path, "open", ro_open)
    src = _copy(tmp_path, "basic_follow", 1.0)
    assert main(["run", str(src), "--perception", "oracle", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: --out {out}: ") and len(err.strip().splitlines()) == 1
    want = {
        "file": "not a folder",
        "under_file": "is a file",
        "read_only": "the folder is read-only",
        "read_only_parent": "parent",
        "read_only_mount": "not writable",
    }
    assert want[kind] in err
    assert afile.read_text() == "x"


# ---- run time: the lead leaves, perception faults -------------------------------------------------------------


def test_a_lead_that_leaves_the_network_is_no_lead_and_the_run_completes(tmp_path: Path) -> None:
    src = _copy(tmp_path, "basic_follow", 20.0, start_position_m="4960.0")
    out = tmp_path / "run"
    assert (
        main(["run", str(src), "--perception", "oracle", "--no-render", "--out", str(out), "--no-progress"])
        == 0
    )
    m = json.loads((out / "metrics.json").read_text())
    assert (
        m["completed"] is True
        and m["end_reason"] == "ego_left_network"
        and m["left_network"]["egos"] == ["ego0"]
    )
    rows = _csv_rows(out / "trace.csv")
    gone = [i for i, r in enumerate(rows) if r["lead_id"] == ""]
    assert rows[0]["lead_id"] == "lead" and gone and gone == list(range(gone[0], len(rows)))
    assert all(r["headway_true_m"] == "inf" and r["lead_in_range"] == "0" for r in rows[gone[0] :])
    assert all(r["status"] == "solved" for r in rows)  # free road: the MPC drives on, no crash, no fault
    assert json.loads((out / "status.json").read_text())["state"] == "completed"


def test_a_removed_lead_is_no_lead() -> None:
    import libsumo

    s = load_scenario(SCENARIOS / "basic_follow.toml").with_overrides(perception="oracle")
    with SumoSession(s) as sim:
        loop = build_loop(s, sim)
        for _ in range(5):
            loop.step()
        libsumo.vehicle.remove("lead")
        recs = [loop.step()[0] for _ in range(10)]
    assert recs[-1].truth.lead_id is None and not recs[-1].lead_in_range and recs[-1].status == "solved"


class _FaultyEstimator:
    """Wraps the real ensemble; at chosen calls raises, or returns a NaN / negative variance or NaN mean."""

    def __init__(self, real: Any, faults: dict[int, str]) -> None:
        self.real, self.faults, self.calls = real, faults, 0
        self.calibration_scores, self.range_m = real.calibration_scores, real.range_m

    def estimate(self, left: Any, right: Any) -> tuple[Any, Any]:
        k, self.calls = self.calls, self.calls + 1
        mu, var = self.real.estimate(left, right)
        kind = self.faults.get(k)
        if kind == "raise":
            raise RuntimeError("injected estimator failure")
        mu, var = np.array(mu, dtype=np.float64), np.array(var, dtype=np.float64)
        if kind == "nan_var":
            var[:] = np.nan
        elif kind == "neg_var":
            var[:] = -1.0
        elif kind == "nan_mu":
            mu[:] = np.nan
        return mu, var


class _FaultyRenderer:
    """Wraps the real renderer; at chosen frames returns the previous images again (frozen) or black (blank)."""

    def __init__(self, real: Any, faults: dict[int, str]) -> None:
        self.real, self.faults, self.prev = real, faults, None

    def render(self, ego: Any, others: Any, seed: int, frame: int) -> tuple[Any, Any]:
        kind = self.faults.get(frame)
        if kind == "frozen" and self.prev is not None:
            return self.prev
        out = self.real.render(ego, others, seed, frame)
        if kind == "blank":
            out = (np.zeros_like(out[0]), np.zeros_like(out[1]))
        self.prev = out
        return out


@pytest.mark.slow
def test_perception_faults_fail_safe_are_recorded_and_the_run_goes_on(tmp_path: Path) -> None:
    s = load_scenario(SCENARIOS / "basic_follow.toml").with_overrides(perception="ensemble")
    s = dataclasses.replace(s, duration_s=3.5)
    faults = {3: "raise", 5: "nan_var", 7: "neg_var", 9: "nan_mu"}
    frames = {14: "frozen", 16: "blank"}
    with SumoSession(s) as sim:
        loop = build_loop(s, sim)
        provider = loop.provider
        provider.estimator = _FaultyEstimator(provider.estimator, faults)
        loop.renderer = _FaultyRenderer(loop.renderer, frames)
        records = loop.run()
    assert len(records) == s.steps  # the run went on to its end
    expect = {3: "estimator_error", 5: "invalid_estimate", 7: "invalid_estimate", 9: "invalid_estimate"}
    expect.update({14: "frozen_frame", 16: "blank_frame"})
    a_min = loop.controllers["ego0"].settings.a_min_mps2
    for r in records:
        if r.step in expect:
            assert r.fault == expect[r.step] and r.status == "fault" and r.command_mps2 == a_min, r.step
            assert math.isnan(r.estimate.mu_m)
        else:
            assert r.fault == "" and r.status != "fault" and math.isfinite(r.estimate.mu_m), r.step
            # a faulted estimate is never replayed from the lag window: every later box is finite
            assert np.all(np.isfinite(r.estimate.xbar)) and np.all(np.isfinite(r.estimate.r)), r.step
    assert provider.errors == 1 and "injected estimator failure" in (provider.first_error or "")
    # the outputs take fault steps (no estimate) in their stride: trace, figure, metrics, video
    from cosim.recording import VideoWriter, run_metrics, write_run

    m = run_metrics(records, step_s=s.step_s, v_set_mps=20.0, wall_s=1.0, collision=None)
    assert m["fault_steps"] == len(expect) and m["coverage_steps"] == s.steps - len(expect)
    write_run(tmp_path, records, m, d_s_m=10.0)
    assert (tmp_path / "fig8.png").exists() and len(_csv_rows(tmp_path / "trace.csv")) == s.steps
    assert sum(r["fault"] != "" for r in _csv_rows(tmp_path / "trace.csv")) == len(expect)
    assert loop.last_frames is not None
    video = VideoWriter(tmp_path / "v.mp4", fps=10.0, camera=s.camera)
    for r in records[2:5]:
        video.add(loop.last_frames[0][0], loop.last_frames[1][0], r)
    video.close()
    assert video.frames == 3


def test_the_lag_window_skips_faulted_estimates() -> None:
    """A NaN estimate leaves a hole: 1 s later the box uses the oldest valid estimate, over its true lag."""
    from perception.conformal import state_box

    lag, dt = 10, 0.1
    box = _LaggedBox(lag, dt, "euler")
    mus = [30.0 - 0.5 * k for k in range(25)]
    bad = {4, 11}
    for k, mu in enumerate(mus):
        m = math.nan if k in bad else mu
        xbar, r = box.box(m, 0.4, Odometry(10.0, 0.0))
        if k in bad:
            assert math.isnan(xbar[0]) and xbar[2] == 10.0
            continue
        assert np.all(np.isfinite(xbar)) and np.all(np.isfinite(r)), k
        window = range(max(0, k - lag), k)
        oldest = next((j for j in window if j not in bad), None)
        if oldest is None:
            continue
        want, _ = state_box(mu, 0.4, mus[oldest], 0.4, 10.0, [0.0] * (k - oldest), dt, integration="euler")
        assert np.allclose(xbar, want), k
