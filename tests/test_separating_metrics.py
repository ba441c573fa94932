"""The metrics of issue 8 item 7: min gap after the start, contingency while moving, bound share, the open-loop
check of the plan's claim, comfort figures; and the lead-aware box in the real loop."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from cosim.loop import run_scenario
from cosim.recording import (
    METRIC_KEYS,
    TRACE_COLUMNS,
    _backup_claims,
    _live_lane_stop_max_s,
    _open_loop_claims,
    run_metrics,
    write_trace,
)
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


def _rec2(
    gap: float, v: float, plan: object | None, lead_v: float = 0.0, in_range: bool = True
) -> SimpleNamespace:
    return SimpleNamespace(
        plan=plan,
        truth=SimpleNamespace(headway_m=gap, lead_id="lead", ego_speed_mps=v, lead_speed_mps=lead_v),
        stop_distance_m=10.0,
        time_gap_s=1.5,
        lead_in_range=in_range,
    )


def _safe_plan(accel: list[float]) -> SimpleNamespace:
    return SimpleNamespace(
        status="solved",
        accel=accel,
        dt_s=1.0,
        steps_s=(0.1, 1.0, 1.0, 1.0),
        claim_time_gap_s=0.0,
        backup_brake_mps2=-5.0,
        safety_lower_bound=0.9,
    )


def test_open_loop_check_uses_the_plans_steps_and_the_hard_rows_time_gap() -> None:
    """safe_tube's plan: a_0 for 0.1 s, then 1 s steps; its bound is about d >= d_s (T_s = 0), not its soft
    time gap. Stopped ego, stopped lead 20 m ahead: +2 m/s^2 throughout travels 0.01 + 1.2 + 3.2 + 5.2 = 9.61 m
    (gap 10.39 >= 10: held); +2.5 m/s^2 travels 12.01 m (gap 7.99: not)."""
    for a, expect in ((2.0, True), (2.5, False)):
        recs = [_rec2(20.0, 0.0, _safe_plan([a] * 4))] + [_rec2(20.0, 0.0, None) for _ in range(40)]
        held, _ = _open_loop_claims(recs, 0.1)  # type: ignore[arg-type]
        assert held == [expect]
    # the knots lie 1, 11, 21, 31 records ahead: a trace of 31 records has no verdict, 32 has one
    recs = [_rec2(20.0, 0.0, _safe_plan([0.0] * 4))] + [_rec2(20.0, 0.0, None) for _ in range(30)]
    assert _open_loop_claims(recs, 0.1) == ([], [])  # type: ignore[arg-type]
    assert len(_open_loop_claims(recs + [_rec2(20.0, 0.0, None)], 0.1)[0]) == 1  # type: ignore[arg-type]


def test_backup_claim_by_hand() -> None:
    """Ego at 10 m/s towards a stopped lead: the backup (a_0 = 0 for 0.1 s, then -5 m/s^2) travels 1 + 10 = 11 m,
    so it keeps d_s = 10 m from 22 m (11 m left) and not from 20 m (9 m left)."""
    for gap, expect in ((22.0, True), (20.0, False)):
        recs = [_rec2(gap, 10.0, _safe_plan([0.0] * 4))]
        recs += [_rec2(gap - k * 1.0, 10.0, None) for k in range(1, 40)]  # it drove on at 10 m/s, realised
        held, bounds = _backup_claims(recs, 0.1)  # type: ignore[arg-type]
        assert held == [expect] and bounds == [0.9]
    # the paper's plans claim no backup
    recs = [_rec(0, 30.0, 10.0, [0.0, 0.0, 0.0])] + [_rec(k, 30.0, 10.0, None) for k in range(1, 40)]
    assert _backup_claims(recs, 0.1) == ([], [])  # type: ignore[arg-type]


def test_live_lane_stop_counts_only_a_stop_behind_a_moving_lead_or_none() -> None:
    stop = [_rec2(30.0, 0.5, None, lead_v=10.0) for _ in range(60)]  # 6 s below 1 m/s, lead at 10 m/s
    assert _live_lane_stop_max_s(stop, 0.1) == pytest.approx(6.0)
    queue = [
        _rec2(12.0, 0.5, None, lead_v=3.0) for _ in range(60)
    ]  # the lead crawls too: a queue, not counted
    assert _live_lane_stop_max_s(queue, 0.1) == 0.0
    free = [_rec2(math.nan, 0.0, None, lead_v=math.nan, in_range=False) for _ in range(30)]
    assert _live_lane_stop_max_s(queue[:20] + free + stop[:10], 0.1) == pytest.approx(4.0)  # longest stretch


def test_no_stop_in_a_live_lane_in_a_real_run(hard_brake_noisy: tuple[object, object]) -> None:
    """hard_brake: the lead brakes to a stop and stays: standing behind it is not a live-lane stop."""
    _, ep = hard_brake_noisy
    m = run_metrics(ep.records, step_s=0.1, v_set_mps=20.0, wall_s=1.0, collision=ep.collision)  # type: ignore[attr-defined]
    assert m["live_lane_stop_max_s"] <= 5.0
    assert m["backup_claim_rate"] is None and m["backup_claim_steps"] == 0  # the paper's controller


def test_open_loop_check_compares_with_prop_5s_bound() -> None:
    """The claim is compared with the plan's Prop. 5 bound `safety_lower_bound`, for every controller."""
    recs = [_rec2(20.0, 0.0, _safe_plan([0.0] * 4))] + [_rec2(20.0, 0.0, None) for _ in range(40)]
    _, bounds = _open_loop_claims(recs, 0.1)  # type: ignore[arg-type]
    assert bounds == [0.9]
    recs[0].plan.safety_lower_bound = 0.25
    _, bounds = _open_loop_claims(recs, 0.1)  # type: ignore[arg-type]
    assert bounds == [0.25]
