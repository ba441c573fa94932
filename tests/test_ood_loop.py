"""The OOD monitor in the closed loop (real SUMO, renderer, served ensemble, PIQP): the trace's `ood` columns and
`ood_alarm_rate`, and the documented fallback on alarm (take-over request, lower set speed, a longer time gap
raised only as far as the gap allows, never a stop in a live lane)."""

from __future__ import annotations

import csv
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from control import SafeTubeSettings
from cosim.loop import LoopSettings, OODFallback, build_loop
from cosim.recording import METRIC_KEYS, TRACE_COLUMNS, run_metrics, write_run
from cosim.render import WeatherSpec
from cosim.scenario import load_scenario
from cosim.session import DRIVER_ACCEL_MPS2, SumoSession

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _paper_model(scenario):
    """The scenario with the paper's clear-only ensemble (out of distribution at night)."""
    return dataclasses.replace(scenario, perception=dataclasses.replace(scenario.perception, model="paper"))


def _run(scenario, steps: int, settings: LoopSettings | None = None, force_alarm: bool = False):
    with SumoSession(scenario) as sim:
        loop = build_loop(scenario, sim, settings=settings)
        mon = loop.provider.ood_monitor  # type: ignore[attr-defined]
        assert mon is not None, "the shipped model has no OOD monitor next to its weights"
        if force_alarm:  # fault injection: every frame alarms
            mon.thresholds = (1e-12, 1e-12)
        recs = []
        for _ in range(steps):
            recs.extend(loop.step())
        return loop, recs


def test_trace_and_metrics_report_the_monitor(tmp_path: Path) -> None:
    s = dataclasses.replace(load_scenario(SCENARIOS / "basic_follow.toml"), duration_s=3.0)
    loop, recs = _run(s, 30)
    assert "ood_alarm_rate" in METRIC_KEYS
    for col in ("ood", "ood_score", "takeover_request"):
        assert col in TRACE_COLUMNS
    assert all(np.isfinite(r.ood_score) and r.ood_score >= 0 for r in recs)
    m = run_metrics(recs, step_s=s.step_s, v_set_mps=20.0, wall_s=1.0, collision=None)
    assert m["ood_alarm_rate"] == pytest.approx(np.mean([r.ood_alarm for r in recs]))
    assert (
        m["ood_alarm_rate"] <= 0.05
    )  # clear, in distribution (the full-length run: the ood-monitor acceptance check)
    write_run(tmp_path, recs, m, figure=False)
    rows = list(csv.DictReader(open(tmp_path / "trace.csv")))
    assert {r["ood"] for r in rows} <= {"0", "1"} and all(float(r["ood_score"]) >= 0 for r in rows)
    assert json.loads((tmp_path / "metrics.json").read_text())["ood_alarm_rate"] == m["ood_alarm_rate"]


def test_alarm_switches_to_the_fallback_and_never_stops() -> None:
    base = dataclasses.replace(load_scenario(SCENARIOS / "basic_follow.toml"), duration_s=8.0)
    fb = OODFallback(driver_takeover_s=None)  # the fallback controller itself, no driver taking over
    loop, recs = _run(base, 80, settings=LoopSettings(ood_fallback=fb), force_alarm=True)
    assert all(r.ood_alarm and r.takeover_request for r in recs)
    # fallback controllers were built, with a lower set speed and time gaps from the documented levels
    assert loop._fallback_ctrls, "the fallback was never used"
    for (_, tg), ctrl in loop._fallback_ctrls.items():
        # a level, or the ego's own time gap where no level above it fits (never below it)
        assert tg in (0.0, SafeTubeSettings().time_gap_s, *fb.time_gap_levels_s)
        assert ctrl.settings.v_set_mps == pytest.approx(fb.v_set_factor * 20.0)
        assert ctrl.settings.time_gap_s == tg
    # never a stop in a live lane, no collision, and the gap stays above d_s
    assert min(float(r.truth.ego_speed_mps) for r in recs) > 5.0
    assert not any(r.collided for r in recs)
    assert min(float(r.truth.headway_m) for r in recs) >= 10.0
    # against the same run without the fallback: the fallback ego keeps a longer gap
    plain_loop, plain = _run(base, 80, settings=LoopSettings(ood_fallback=None), force_alarm=True)
    # no fallback: the alarm and the take-over request are still recorded, the controller is the ego's own
    assert all(r.ood_alarm and r.takeover_request for r in plain)
    assert not plain_loop._fallback_ctrls
    assert recs[-1].truth.headway_m > plain[-1].truth.headway_m + 1.0


@pytest.mark.slow
def test_paper_model_alarms_at_night_and_falls_back() -> None:
    # the paper's clear-only model at night 0.8: the monitor alarms, the take-over is requested, the controller
    # brakes on the unusable interval until the driver takes over (OODFallback.driver_takeover_s), and the ego
    # never stops in the live lane
    s = _paper_model(load_scenario(SCENARIOS / "basic_follow.toml"))
    s = dataclasses.replace(s, duration_s=8.0, weather=WeatherSpec("night", 0.8))
    _, recs = _run(s, 80)
    assert np.mean([r.ood_alarm for r in recs]) >= 0.95
    assert np.mean([r.takeover_request for r in recs]) >= 0.95
    takeover_s = OODFallback().driver_takeover_s
    assert takeover_s is not None
    takeover_steps = round(takeover_s / s.step_s)
    driven = [r.driver for r in recs]
    assert not any(driven[:takeover_steps]) and all(driven[takeover_steps + 1 :])
    assert all(r.plan is None and r.status == "driver" for r in recs if r.driver)
    assert min(float(r.truth.ego_speed_mps) for r in recs) > 5.0
    assert not any(r.collided for r in recs)


def _flickering_monitor_run(controller: str, steps: int):
    """basic_follow under a flickering monitor (fault injection): alarms on [0, 4 s) and [7 s, 10 s), quiet
    between (3 s: longer than hold_s) and from 10 s on; the paper model's estimates, with which the hand-back
    conditions below were measured."""
    s = _paper_model(load_scenario(SCENARIOS / "basic_follow.toml"))
    s = dataclasses.replace(
        s,
        duration_s=steps * s.step_s,
        controller=dataclasses.replace(s.controller, name=controller, settings={}),
    )
    with SumoSession(s) as sim:
        loop = build_loop(s, sim, settings=LoopSettings(ood_fallback=OODFallback()))
        mon = loop.provider.ood_monitor  # type: ignore[attr-defined]
        recs = []
        for k in range(steps):
            alarm = k < 40 or 70 <= k < 100
            mon.thresholds = (1e-12, 1e-12) if alarm else (1e12, 1e12)
            recs.extend(loop.step())
    return s, recs


@pytest.mark.parametrize("controller", ["conformal_tube", "safe_tube"])
def test_the_driver_hands_back_only_to_a_quiet_monitor_and_a_gentle_plan(controller: str) -> None:
    """The wheel goes back to the controller only `resume_after_s` after the last alarm (not `hold_s`: the 3 s
    quiet spell keeps the driver) and only with a solved plan braking no harder than `resume_brake_mps2`. The
    paper's controller takes back at the driver's gap (1.3 s) with a gentle plan; the default safe tube's plan
    there is a contingency (its braking-lead tube at d_s = 10 m), so the driver keeps driving instead of handing
    it a situation it would brake out of at a_min."""
    fb = OODFallback()
    s, recs = _flickering_monitor_run(controller, 170)
    drv = [r.driver for r in recs]
    takeover = round(fb.driver_takeover_s / s.step_s)  # type: ignore[operator]
    assert all(drv[takeover + 1 : 100]), "the driver handed back during the 3 s quiet spell"
    resume = round(fb.resume_after_s / s.step_s)
    assert all(drv[100 : 99 + resume]), "handed back before resume_after_s"
    back = [k for k in range(1, len(recs)) if drv[k - 1] and not drv[k]]
    for k in back:
        assert recs[k].status == "solved" and recs[k].command_mps2 >= -fb.resume_brake_mps2, recs[k]
    assert back == ([100 + resume] if controller == "conformal_tube" else []), back
    assert min(float(r.truth.ego_speed_mps) for r in recs[30:]) > 5.0
    assert min(float(r.applied_mps2) for r in recs[30:]) > -fb.resume_brake_mps2 - 1.0
    assert not any(r.collided for r in recs)


@pytest.mark.slow
def test_without_a_driver_model_the_fallback_controller_stays_in_charge() -> None:
    s = _paper_model(load_scenario(SCENARIOS / "basic_follow.toml"))
    s = dataclasses.replace(s, duration_s=3.0, weather=WeatherSpec("night", 0.8))
    _, recs = _run(s, 30, settings=LoopSettings(ood_fallback=OODFallback(driver_takeover_s=None)))
    assert np.mean([r.takeover_request for r in recs]) >= 0.95
    assert not any(r.driver for r in recs)
    assert all(r.plan is not None for r in recs)


def _close_cut_in():
    """cut_in with the cutter merging 8.8 m ahead of the ego's front: about 1.6 m bumper to bumper, and the paper
    ensemble misreads the laterally offset car as closer than it is while it pulls away. (At 9.0 m, with the
    braking-lead tube of safe_tube, the plausibility gate happens to drop the misread track before the ego
    stops; at 8.5, 8.8 and 9.2 m it holds it, which is the case this test is about.)"""
    s = _paper_model(load_scenario(SCENARIOS / "cut_in.toml"))
    cut = dataclasses.replace(s.traffic.cut_in, ahead_m=8.8)
    return dataclasses.replace(s, duration_s=16.0, traffic=dataclasses.replace(s.traffic, cut_in=cut))


def _live_stop_s(recs, step_s: float) -> float:
    longest = run = 0
    for r in recs:
        run = run + 1 if float(r.truth.ego_speed_mps) < 1.0 else 0
        longest = max(longest, run)
    return longest * step_s


@pytest.mark.slow
def test_a_close_target_the_camera_cannot_resolve_requests_a_take_over() -> None:
    s = _close_cut_in()
    steps = round(s.duration_s / s.step_s)
    # without the close-range request (and without the driver model, which a brief OOD alarm of this run would
    # otherwise call in, keeping the wheel until the controller's plan is gentle) the gate holds the misread
    # track, and the ego stands in the live lane while the cutter drives away at 13 m/s, until the track's
    # reachable set catches up with the true gap
    no_request = OODFallback(close_range_takeover_s=None, driver_takeover_s=None)
    _, plain = _run(s, steps, settings=LoopSettings(ood_fallback=no_request))
    assert any(r.estimate.plausibility == "close_range" for r in plain)
    assert _live_stop_s(plain, s.step_s) > 3.0
    _, recs = _run(s, steps)
    held = [k for k, r in enumerate(recs) if r.estimate.plausibility == "close_range"]
    assert held and any(r.takeover_request for r in recs[held[0] :])
    assert any(r.driver for r in recs)
    assert not any(r.collided for r in recs)
    assert _live_stop_s(recs, s.step_s) < _live_stop_s(plain, s.step_s) - 1.0
    # the driver drives like a driver (SUMO's passenger-car limits), not with the controller's +-6 m/s^2
    driven = [float(r.applied_mps2) for r in recs if r.driver]
    assert max(driven) == pytest.approx(DRIVER_ACCEL_MPS2, abs=0.05)
    # the controller takes back only above resume_speed_mps, and drives again before the end
    back = [k for k in range(1, len(recs)) if recs[k - 1].driver and not recs[k].driver]
    assert back and all(float(recs[k].truth.ego_speed_mps) >= OODFallback().resume_speed_mps for k in back)
