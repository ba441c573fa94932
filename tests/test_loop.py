"""The co-simulation loop with real SUMO, the real renderer, real PIQP: physics properties, determinism, N egos,
and the perception providers' state box."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from cosim.controllers import CONTROLLER_NAMES, make_controllers, mpc_settings
from cosim.loop import LoopSettings, build_loop, run_scenario
from cosim.providers import (
    PROVIDER_NAMES,
    NoisyProvider,
    Odometry,
    OracleProvider,
    TruthView,
    _LaggedBox,
    half_normal_scores,
    make_provider,
)
from cosim.scenario import load_scenario
from cosim.session import SumoSession

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _scenario(name: str, **overrides: object):
    return load_scenario(SCENARIOS / f"{name}.toml").with_overrides(**overrides)


# ---- physics properties with oracle perception -------------------------------------------------------------------


@pytest.mark.parametrize("controller", ["conformal_tube", "fixed_alpha_tube", "sumo_acc"])
def test_hard_brake_no_collision_and_final_gap_at_least_d_s(controller: str) -> None:
    s = _scenario("hard_brake", controller=controller, perception="oracle")
    ep = run_scenario(s)
    d_s = mpc_settings(s.controller.settings).stop_distance_m
    assert ep.collision is None
    assert len(ep.records) == s.steps  # ran to the end
    # the lead really stopped (else the test proves nothing)
    last = ep.records[-1]
    assert last.truth.lead_speed_mps == 0.0
    assert last.truth.headway_m >= d_s
    assert min(r.truth.headway_m for r in ep.records) >= d_s


def test_cut_in_is_survived() -> None:
    s = _scenario("cut_in", perception="oracle")
    ep = run_scenario(s)
    assert ep.collision is None
    leads = {r.truth.lead_id for r in ep.records}
    assert "cutter" in leads, "the cut-in never happened: the test would prove nothing"
    after = [r for r in ep.records if r.truth.lead_id == "cutter"]
    assert min(r.truth.headway_m for r in after) > 0.0
    # the ego reacted to the slower cutter: it ends no faster than it
    assert after[-1].truth.ego_speed_mps <= 13.0 + 0.5


def test_same_seed_gives_identical_records() -> None:
    s = dataclasses.replace(_scenario("hard_brake", perception="noisy", seed=11), duration_s=3.0)

    def key(ep):
        return [
            (
                r.time_s,
                r.truth,
                r.estimate.mu_m,
                r.estimate.sigma_m,
                tuple(r.estimate.xbar),
                r.command_mps2,
                r.status,
            )
            for r in ep.records
        ]

    a, b = key(run_scenario(s)), key(run_scenario(s))
    assert a == b
    c = key(run_scenario(dataclasses.replace(s, seed=12)))
    assert c != a  # the seed matters (the noisy provider draws from it)


def test_three_egos_in_one_lane_are_batched() -> None:
    s = dataclasses.replace(_scenario("platoon", perception="oracle"), duration_s=1.0)
    calls: list[int] = []
    with SumoSession(s) as sim:
        loop = build_loop(s, sim)
        inner = loop.provider.perceive

        def counting(left, right, odometry, truths):
            calls.append(len(odometry))
            assert left is not None and left.shape[0] == 3 and left.dtype == np.uint8
            return inner(left, right, odometry, truths)

        loop.provider.perceive = counting  # type: ignore[method-assign]
        recs = loop.step()
        records = recs + loop.run()
    assert [r.ego_id for r in recs] == ["ego0", "ego1", "ego2"]
    assert calls == [3] * s.steps  # one batched perception call per step for all egos
    # each ego follows the vehicle directly ahead (lead or previous ego)
    assert [r.truth.lead_id for r in recs] == ["lead", "ego0", "ego1"]
    assert len(records) == 3 * s.steps
    assert all(r.timings.render_ms > 0 for r in records)


def test_collision_ends_the_episode_and_is_recorded() -> None:
    # drive the ego into the lead at full throttle by hand: the loop must stop at the first contact
    s = dataclasses.replace(_scenario("hard_brake", perception="oracle"), duration_s=15.0)
    with SumoSession(s) as sim:
        loop = build_loop(s, sim, settings=LoopSettings(render=False))

        class Ram:
            def solve(self, xbar0, r0, a_prev):
                plan = real.solve(xbar0, r0, a_prev)
                plan.command = 6.0  # fault injection: ignore the plan
                return plan

        real = loop.controllers["ego0"].mpc
        loop.controllers["ego0"].mpc = Ram()
        records = loop.run()
    assert loop.collision is not None and loop.collision["egos"] == ["ego0"]
    assert (
        loop.collision["contacts"][0]["collider"] == "ego0"
        and loop.collision["contacts"][0]["victim"] == "lead"
    )
    assert records[-1].collided and not any(r.collided for r in records[:-1])
    assert len(records) < s.steps


# ---- providers and controllers -----------------------------------------------------------------------------------


def test_unknown_names_list_the_valid_ones() -> None:
    with pytest.raises(
        ValueError, match=r"unknown perception provider 'bogus' \(valid: ensemble, oracle, noisy\)"
    ):
        make_provider("bogus", n_egos=1, step_s=0.1, seed=0)
    with pytest.raises(ValueError, match="unknown controller 'bogus' .*conformal_tube.*sumo_acc"):
        make_controllers("bogus", ["ego0"], half_normal_scores(100))
    with pytest.raises(ValueError, match="controller.settings: unknown key 'v_set'"):
        mpc_settings({"v_set": 3.0})
    # every listed name builds (the lists are what validation and the CLI offer)
    for name in PROVIDER_NAMES:
        if name != "ensemble":  # the ensemble provider loads weights: its own tests build it
            assert make_provider(name, n_egos=1, step_s=0.1, seed=0).range_m > 0
    for name in CONTROLLER_NAMES:
        kw = {"alpha": 0.1} if name == "fixed_alpha_tube" else {}
        assert set(make_controllers(name, ["e"], half_normal_scores(100), **kw)) == {"e"}


def test_one_controller_object_per_ego_built_once() -> None:
    ctrls = make_controllers("conformal_tube", ["a", "b"], half_normal_scores(1000), {"v_set_mps": 12.0})
    assert ctrls["a"].mpc is not ctrls["b"].mpc
    assert ctrls["a"].settings.v_set_mps == 12.0
    assert make_controllers("sumo_acc", ["a"], half_normal_scores(10))["a"].external


def test_oracle_reports_truth_and_free_road() -> None:
    p = OracleProvider()
    odo = [Odometry(10.0, 0.0), Odometry(12.0, 0.5)]
    out = p.perceive(None, None, odo, [TruthView(30.0, -2.0), TruthView(None, None)])
    assert out[0].mu_m == 30.0 and list(out[0].xbar) == [30.0, -2.0, 10.0]
    assert out[0].r[0] == p.settings.sigma_m > 0 and out[0].r[1] > 0 and out[0].r[2] == 0
    assert out[1].mu_m == p.range_m and out[1].xbar[1] == 0.0
    # the scores behave like a calibrated Gaussian's: q(0.1) ~ 1.645
    from perception.conformal import conformal_quantile

    assert conformal_quantile(p.calibration_scores, 0.1) == pytest.approx(1.645, abs=0.01)


def test_lagged_box_recovers_relative_speed_from_exact_estimates() -> None:
    # lead at constant 15 m/s, ego accelerating at 1 m/s^2 from 10 m/s, SUMO's Euler update; exact headways in,
    # the box centre's relative speed must be exact once lag_s of history exists, and sigma' = 2 sigma / lag
    step, lag_steps, a = 0.1, 10, 1.0
    box = _LaggedBox(lag_steps, step, "euler")
    d, v = 40.0, 10.0
    for k in range(25):
        xbar, r = box.box(d, 0.5, Odometry(v, a if k > 0 else 0.0))
        if k >= lag_steps:
            assert xbar[1] == pytest.approx(15.0 - v, abs=1e-9)
            assert r[1] == pytest.approx(2 * 0.5 / (lag_steps * step))
        elif k == 0:
            assert xbar[1] == pytest.approx(0.0) and r[1] == pytest.approx(2 * 0.5 / step)
        else:  # shorter lag: the oldest estimate stands in, with a wider sigma'
            assert r[1] == pytest.approx(2 * 0.5 / (k * step))
            assert xbar[1] == pytest.approx(15.0 - v, abs=1e-9)
        v_next = v + a * step
        d += (15.0 - v_next) * step  # Euler: x += v_{k+1} dt
        v = v_next


def test_noisy_provider_is_seeded_and_calibrated() -> None:
    a = NoisyProvider(1, 0.1, seed=5)
    b = NoisyProvider(1, 0.1, seed=5)
    c = NoisyProvider(1, 0.1, seed=6)
    assert np.array_equal(a.calibration_scores, b.calibration_scores)
    assert not np.array_equal(a.calibration_scores, c.calibration_scores)
    assert np.all(np.diff(a.calibration_scores) >= 0)
    odo, truth = [Odometry(10.0, 0.0)], [TruthView(30.0, 0.0)]
    ma = [a.perceive(None, None, odo, truth)[0].mu_m for _ in range(200)]
    mb = [b.perceive(None, None, odo, truth)[0].mu_m for _ in range(200)]
    assert ma == mb and len(set(ma)) > 100 and abs(np.mean(ma) - 30.0) < 0.5
    with pytest.raises(ValueError, match="perception.noisy"):
        NoisyProvider(1, 0.1, seed=0, overrides={"bogus": 1})


def test_ensemble_needs_frames() -> None:
    s = _scenario("hard_brake", perception="oracle")
    with SumoSession(s) as sim:
        provider = OracleProvider()
        provider.uses_frames = True  # type: ignore[misc]
        with pytest.raises(ValueError, match="needs rendered frames"):
            build_loop(s, sim, settings=LoopSettings(render=False), provider=provider)


def test_min_ttc_is_tracked() -> None:
    s = dataclasses.replace(_scenario("hard_brake", perception="oracle"), duration_s=8.0)
    ep = run_scenario(s, settings=LoopSettings(render=False))
    ttc = [r.min_ttc_s for r in ep.records]
    assert all(b <= a for a, b in zip(ttc, ttc[1:]))  # a running minimum
    assert math.isfinite(ttc[-1])  # the lead braked at t = 5 s: the ego closed in


@pytest.fixture(scope="module")
def tiny_ensemble_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real (untrained, one-path) ensemble saved the way the shipped weights are: exercises the provider's
    batching, loading and box, not the accuracy."""
    import dataclasses as dc

    from cosim.render import CameraSpec
    from perception.ensemble import DeepEnsemble, EnsembleSpec, PathSpec, save_ensemble

    spec = EnsembleSpec(
        paths=(PathSpec("mobilenet_v3", width_mult=0.25, embed_dim=16, hidden=(16,)),),
        camera=dc.asdict(CameraSpec()),
    )
    d = tmp_path_factory.mktemp("ens")
    save_ensemble(DeepEnsemble(spec, calibration_scores=half_normal_scores(500)), d, sparse_heads=False)
    return d


@pytest.mark.slow
def test_ensemble_provider_in_the_loop(tiny_ensemble_dir: Path) -> None:
    s = dataclasses.replace(_scenario("platoon", perception="ensemble"), duration_s=0.5)
    with SumoSession(s) as sim:
        provider = make_provider("ensemble", n_egos=3, step_s=s.step_s, seed=s.seed, model=tiny_ensemble_dir)
        loop = build_loop(s, sim, provider=provider)
        records = loop.run()
    assert len(records) == 3 * s.steps
    assert all(math.isfinite(r.estimate.mu_m) and r.estimate.sigma_m > 0 for r in records)
    assert all(r.timings.perception_ms > 0 for r in records)
    # the box follows Prop. 2 from the ensemble's own estimates: centre d = mu, r = [sigma, sigma', 0]
    r = records[-1]
    assert (
        r.estimate.xbar[0] == r.estimate.mu_m
        and r.estimate.r[0] == r.estimate.sigma_m
        and r.estimate.r[2] == 0
    )
    # free road is reported at the model's own range (its spec), not at a constant of the provider
    from perception.ensemble import load_ensemble

    assert provider.range_m == load_ensemble(tiny_ensemble_dir).range_m


@pytest.mark.slow
def test_ensemble_camera_mismatch_warns(tiny_ensemble_dir: Path) -> None:
    from cosim.render import CameraSpec

    s = dataclasses.replace(
        _scenario("hard_brake", perception="ensemble"), duration_s=0.2, camera=CameraSpec(hfov_deg=30.0)
    )
    with SumoSession(s) as sim:
        provider = make_provider("ensemble", n_egos=1, step_s=s.step_s, seed=s.seed, model=tiny_ensemble_dir)
        with pytest.warns(UserWarning, match="hfov_deg"):
            build_loop(s, sim, provider=provider)


def _free_road_scenario(tmp_path: Path):
    # basic_follow with the lead 300 m ahead at the ego's speed: it never comes within the 70 m range
    text = (SCENARIOS / "basic_follow.toml").read_text()
    text = text.replace("networks/", f"{SCENARIOS}/networks/").replace(
        "duration_s = 20.0", "duration_s = 4.0"
    )
    text = text.replace("gap_m = 25.0", "gap_m = 300.0").replace(
        "start_position_m = 150.0", "start_position_m = 360.0"
    )
    (tmp_path / "free.toml").write_text(text)
    return load_scenario(tmp_path / "free.toml").with_overrides(perception="oracle")


def test_free_road_steps_and_phantom_leads_are_measured(tmp_path: Path) -> None:
    from cosim.recording import run_metrics

    s = _free_road_scenario(tmp_path)
    ep = run_scenario(s, settings=LoopSettings(render=False))
    assert all(not r.lead_in_range and r.free_road is True for r in ep.records)
    m = run_metrics(ep.records, step_s=s.step_s, v_set_mps=None, wall_s=1.0, collision=None)
    assert m["free_road_read"] == 1.0 and m["free_road_steps"] == s.steps
    assert m["free_road_min_estimate_m"] >= 65.0

    # fault injection: a phantom lead at 40 m on every other step reads as no free road there
    with SumoSession(s) as sim:
        loop = build_loop(s, sim, settings=LoopSettings(render=False))
        real = loop.provider.perceive

        def phantom(*args: object, **kw: object):
            out = real(*args, **kw)
            return [dataclasses.replace(p, mu_m=40.0) for p in out] if loop.k % 2 == 0 else out

        loop.provider.perceive = phantom  # type: ignore[method-assign]
        records = loop.run()
    m = run_metrics(records, step_s=s.step_s, v_set_mps=None, wall_s=1.0, collision=None)
    assert m["free_road_read"] == pytest.approx(0.5, abs=0.01)
    assert m["free_road_min_estimate_m"] == 40.0
    # with the lead in range the field stays None and the metric is null
    ep = run_scenario(_scenario("basic_follow", perception="oracle"), settings=LoopSettings(render=False))
    assert all(r.free_road is None for r in ep.records)
    m = run_metrics(ep.records, step_s=0.1, v_set_mps=None, wall_s=1.0, collision=None)
    assert m["free_road_read"] is None and m["free_road_steps"] == 0
