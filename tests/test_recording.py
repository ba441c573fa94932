"""Run outputs from a real short episode: trace exactness, metric definitions, strict JSON, figure, video, and
partial results when a run fails midway."""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import SavedFigures, ink_fraction, line_data, png_pixels

from cosim.loop import Episode, run_scenario
from cosim.recording import (
    METRIC_KEYS,
    TRACE_COLUMNS,
    VideoWriter,
    run_metrics,
    write_figure,
    write_metrics,
    write_trace,
)
from cosim.scenario import load_scenario

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


@pytest.fixture(scope="module")
def scenario():
    s = load_scenario(SCENARIOS / "hard_brake.toml").with_overrides(perception="noisy", seed=4)
    return dataclasses.replace(s, duration_s=2.0)


@pytest.fixture(scope="module")
def episode(scenario) -> Episode:
    return run_scenario(scenario)


def _metrics(ep: Episode, records=None):
    return run_metrics(
        records or ep.records, step_s=0.1, v_set_mps=20.0, wall_s=ep.wall_s, collision=ep.collision
    )


def test_trace_round_trips_floats_exactly(tmp_path: Path, episode: Episode) -> None:
    p = tmp_path / "trace.csv"
    write_trace(p, episode.records)
    with open(p, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert tuple(rows[0]) == TRACE_COLUMNS
    assert len(rows) == len(episode.records)
    for row, r in zip(rows, episode.records):
        assert float(row["mu_m"]) == r.estimate.mu_m  # repr() round-trips bit-exactly
        assert float(row["box_dv_mps"]) == r.estimate.xbar[1]
        assert float(row["qhat"]) == r.plan.qhat
        assert float(row["headway_true_m"]) == r.truth.headway_m
        assert row["status"] == r.status
    timing = [c for c in TRACE_COLUMNS if c.endswith(("_ms", "_us"))]
    assert set(timing) == {"render_ms", "perception_ms", "control_us", "sumo_ms", "step_ms"}


def test_metric_definitions(episode: Episode) -> None:
    m = _metrics(episode)
    assert all(k in m for k in METRIC_KEYS)
    recs = episode.records
    assert m["steps"] == len(recs) and m["sim_time_s"] == pytest.approx(0.1 * len(recs))
    assert m["min_gap_m"] == min(r.truth.headway_m for r in recs)
    inside = [r.interval[0] <= r.truth.headway_m <= r.interval[1] for r in recs if r.lead_in_range]
    assert m["interval_coverage"] == pytest.approx(np.mean(inside))
    # move every other interval off the truth: coverage must follow
    shifted = [
        dataclasses.replace(r, interval=(r.truth.headway_m + 1.0, r.truth.headway_m + 2.0)) if i % 2 else r
        for i, r in enumerate(recs)
    ]
    m2 = _metrics(episode, shifted)
    assert m2["interval_coverage"] == pytest.approx(
        np.mean([c for i, c in enumerate(inside) if i % 2 == 0]) / 2
    )
    a = np.array([r.applied_mps2 for r in recs])
    assert m["rms_jerk"] == pytest.approx(np.sqrt(np.mean((np.diff(a) / 0.1) ** 2)))
    v = np.array([r.truth.ego_speed_mps for r in recs])
    assert m["speed_tracking_rmse"] == pytest.approx(np.sqrt(np.mean((v - 20.0) ** 2)))
    assert m["min_safety_lower_bound"] == min(r.plan.safety_lower_bound for r in recs)
    assert m["contingency_steps"] == sum(not r.plan.ok for r in recs)
    assert m["egos"]["ego0"]["steps"] == m["steps"]


def test_metrics_json_is_strict(tmp_path: Path, episode: Episode) -> None:
    m = _metrics(episode)
    m["some_inf"] = math.inf
    m["nested"] = {"nan": math.nan, "list": [1.0, -math.inf], "np": np.float64(2.5), "flag": np.bool_(True)}
    p = tmp_path / "metrics.json"
    write_metrics(p, m)
    loaded = json.loads(p.read_text(), parse_constant=lambda c: pytest.fail(f"non-JSON constant {c}"))
    assert loaded["some_inf"] is None and loaded["nested"] == {
        "nan": None,
        "list": [1.0, None],
        "np": 2.5,
        "flag": True,
    }


def test_figure_and_video(tmp_path: Path, episode: Episode, scenario, saved_figures: SavedFigures) -> None:
    import cv2

    fig = tmp_path / "fig8.png"
    write_figure(fig, episode.records, title="t", d_s_m=10.0)
    img = png_pixels(fig)
    assert img.shape[0] > img.shape[1] and 0.03 < ink_fraction(img) < 0.6  # five stacked panels, drawn
    # what is drawn is this episode: (a) truth and estimate, (c) ego speed, (e) the bound, against the records
    axes = saved_figures.panels("fig8.png")
    assert len(axes) == 5 and axes[0].get_ylabel() == "headway [m]"
    recs = episode.records
    t, truth = line_data(axes[0], "truth")
    np.testing.assert_allclose(t, [r.time_s for r in recs])
    np.testing.assert_allclose(truth, [r.truth.headway_m for r in recs])
    np.testing.assert_allclose(line_data(axes[0], "estimate")[1], [r.estimate.mu_m for r in recs])
    np.testing.assert_allclose(line_data(axes[2], "ego")[1], [r.truth.ego_speed_mps for r in recs])
    np.testing.assert_allclose(axes[4].get_lines()[0].get_ydata(), [r.plan.safety_lower_bound for r in recs])

    from cosim.render import StereoRenderer
    from cosim.session import SumoSession

    vid = tmp_path / "v.mp4"
    w = VideoWriter(vid, fps=10.0)
    with SumoSession(scenario) as sim:
        r = StereoRenderer(scenario.camera, sim.road, scenario.weather)
        ego, others = sim.scene("ego0", 150.0)
        left, right = r.render(ego, others, 0, 0)
    for rec in episode.records[:5]:
        w.add(left, right, rec)
    w.close()
    cap = cv2.VideoCapture(str(vid))
    n, ok, frame = 0, True, None
    while ok:
        ok, f = cap.read()
        if ok:
            n, frame = n + 1, f
    assert n == 5 and frame is not None
    assert frame.shape[1] == 2 * left.shape[1] * 4  # side-by-side pair, upscaled 4x


def test_partial_results_are_written_when_a_run_fails(tmp_path: Path, scenario, monkeypatch) -> None:
    from cosim.runfolder import EXIT_FAILED, execute
    from cosim.session import SumoSession

    real_step = SumoSession.step
    calls = {"n": 0}

    def failing_step(self):  # fault injection: SUMO dies at the 8th step
        calls["n"] += 1
        if calls["n"] == 8:
            raise RuntimeError("injected SUMO failure")
        real_step(self)

    monkeypatch.setattr(SumoSession, "step", failing_step)
    out = tmp_path / "run"
    out.mkdir()
    assert execute(scenario, out) == EXIT_FAILED
    m = json.loads((out / "metrics.json").read_text())
    assert m["steps"] == 7 and "injected SUMO failure" in m["error"] and m["completed"] is False
    with open(out / "trace.csv", newline="") as fh:
        assert len(list(csv.DictReader(fh))) == 7
    assert ink_fraction(png_pixels(out / "fig8.png")) > 0.03  # the partial run's figure is drawn, not empty
    assert "RuntimeError" in (out / "error.log").read_text()


def test_perception_time_is_shared_over_the_egos_of_a_batched_step(episode: Episode) -> None:
    one = _metrics(episode)
    assert one["perception_ms_median"] == pytest.approx(one["perception_batch_ms_median"])
    # the same steps seen by two egos: one batch per step, half of it per ego
    two = list(episode.records) + [dataclasses.replace(r, ego_id="ego1") for r in episode.records]
    m = _metrics(episode, two)
    assert m["perception_batch_ms_median"] == pytest.approx(one["perception_batch_ms_median"])
    assert m["perception_ms_median"] == pytest.approx(one["perception_batch_ms_median"] / 2)
