"""The metrics of issue 8 item 7: min gap after the start, contingency while moving, bound share, the open-loop
check of the plan's claim, comfort figures; and the lead-aware box in the real loop."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from cosim.loop import run_scenario
from cosim.recording import METRIC_KEYS, TRACE_COLUMNS, _open_loop_claims, run_metrics, write_trace
from cosim.scenario import load_scenario

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _rec(k: int, gap: float, v: float, accel: list[float] | None) -> SimpleNamespace:
    plan = None
    if accel is not None:
        plan = SimpleNamespace(status="solved", accel=accel, dt_s=1.0, safety_lower_bound=0.9)
    return SimpleNamespace(
        plan=plan,
        truth=SimpleNamespace(headway_m=gap, lead_id="lead", ego_speed_mps=v),
        stop_distance_m=10.0,
        time_gap_s=0.0,
    )


def test_open_loop_check_by_hand() -> None:
    """A stopped lead 20 m ahead, the ego at standstill (realised): a plan of +2 m/s^2 for 3 s travels 9 m after
    the first knot... at i = 1: 1 m, i = 2: 4 m, i = 3: 9 m -> gap 11 m >= 10: held; +3 m/s^2: 13.5 m -> 6.5 m: not."""
    for a, expect in ((2.0, True), (3.0, False)):
        recs = [_rec(0, 20.0, 0.0, [a, a, a])] + [_rec(k, 20.0, 0.0, None) for k in range(1, 31)]
        held, bounds = _open_loop_claims(recs, 0.1)  # type: ignore[arg-type]
        assert held == [expect] and bounds == [0.9]
    # the ego's realised motion counts: it drove 1 m/s for 3 s (3 m closer), the plan says stand still
    recs = [_rec(0, 14.0, 1.0, [-1.0, 0.0, 0.0])]
    recs += [_rec(k, 14.0 - 0.1 * k, 1.0, None) for k in range(1, 31)]
    held, _ = _open_loop_claims(recs, 0.1)  # type: ignore[arg-type]
    # planned travel 0.5 m (1 m/s braking to 0 in 1 s): gap as planned 14 - 0.5 = 13.5 >= 10
    assert held == [True]
    # too short a trace: no verdict
    assert _open_loop_claims(recs[:20], 0.1) == ([], [])  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def hard_brake_noisy() -> tuple[object, object]:
    s = load_scenario(SCENARIOS / "hard_brake.toml").with_overrides(perception="noisy")
    return s, run_scenario(s)


def test_metrics_that_separate_in_a_real_run(hard_brake_noisy: tuple[object, object], tmp_path: Path) -> None:
    s, ep = hard_brake_noisy
    m = run_metrics(ep.records, step_s=0.1, v_set_mps=20.0, wall_s=1.0, collision=ep.collision)  # type: ignore[attr-defined]
    assert set(METRIC_KEYS) <= set(m)
    assert m["min_gap_after_start_m"] >= m["min_gap_m"]
    assert m["plan_claim_steps"] > 50
    assert 0.0 <= m["plan_claim_rate"] <= 1.0
    # the claim: the plan as planned keeps d_s at least as often as the mean bound says
    assert m["plan_claim_rate"] >= m["plan_claim_bound_mean"] - 0.05
    assert 0.0 <= m["bound_share_at_target"] <= 1.0
    assert m["contingency_steps_moving"] <= m["contingency_steps"]
    assert m["jerk_max_abs"] >= m["rms_jerk"]
    assert m["time_below_service_brake_s"] > 0.0  # the lead brakes at -8 m/s^2: the ego must brake hard too
    assert m["box_coverage_lead_changing_steps"] > 10
    write_trace(tmp_path / "t.csv", ep.records)  # type: ignore[attr-defined]
    head = (tmp_path / "t.csv").read_text().splitlines()[0].split(",")
    assert head == list(TRACE_COLUMNS) and "plausibility" in head and "plan_tube_clearance_m" in head


def test_lead_aware_box_in_the_loop(hard_brake_noisy: tuple[object, object]) -> None:
    """The default box carries the lead-acceleration margin; the controller gets the lower ends exactly."""
    s, ep = hard_brake_noisy
    recs = [r for r in ep.records if r.time_s >= 1.0]  # type: ignore[attr-defined]
    assert all(r.estimate.margin[1] > 0.0 for r in recs)
    assert {r.estimate.plausibility for r in ep.records} <= {"ok", "startup", "held", "close_range"}  # type: ignore[attr-defined]
    r = recs[10]
    xb, rr = r.estimate.control_box()
    assert math.isclose(xb[1], r.estimate.xbar[1] - r.estimate.margin[1])
    np.testing.assert_array_equal(rr, r.estimate.r)
    assert ep.collision is None  # type: ignore[attr-defined]


def test_paper_box_by_name_in_the_scenario(tmp_path: Path) -> None:
    text = (
        (SCENARIOS / "hard_brake.toml")
        .read_text()
        .replace("[weather]", '[perception]\nprovider = "noisy"\nbox = "two_frame"\n\n[weather]')
    )
    text = text.replace('network = "networks/', f'network = "{SCENARIOS}/networks/')
    p = tmp_path / "hb.toml"
    p.write_text(text)
    s = load_scenario(p)
    assert s.perception.box == "two_frame"
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace('box = "two_frame"', 'box = "three_frame"'))
    with pytest.raises(ValueError, match=r"perception\.box"):
        load_scenario(bad)
    bad.write_text(
        text.replace('box = "two_frame"', 'box = "windowed"\n[perception.box_settings]\nwindow_s = -1')
    )
    with pytest.raises(ValueError, match=r"perception\.box_settings.*window_s"):
        load_scenario(bad)
