"""Closed-loop kinematic check: no collision and the ego settles at or beyond d_s, for every controller."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest
from conftest import ink_fraction, line_data, png_pixels

from control import MPCSettings
from cosim.commands import kinematic as kinematic_cmd
from cosim.kinematic import KinematicScenario, run_kinematic_check, write_outputs


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_conformal_tube_no_collision_and_settles_beyond_stop_distance(seed):
    res = run_kinematic_check(KinematicScenario(), seed=seed)
    m, tr = res.metrics, res.trace
    ds = res.scenario.mpc.stop_distance_m
    assert not m["collision"]
    assert np.all(tr["d_true_m"] > 0)
    assert m["settled_at_or_beyond_stop_distance"] and m["settled_gap_m"] >= ds
    # It starts unsafe (6 m < d_s), so the first steps are contingency braking at a_min.
    assert tr["d_true_m"][0] < ds and tr["status"][0] == "contingency_qhat_negative"
    assert tr["a_cmd_mps2"][0] == res.scenario.mpc.a_min_mps2
    # Once recovered it stays beyond d_s, and the ego follows the slower lead instead of v_s.
    assert m["min_gap_after_recovery_m"] >= ds
    assert m["settled_speed_error_mps"] < 2.0 and tr["v_ego_mps"][-50:].max() < res.scenario.mpc.v_set_mps - 5
    assert m["steps"] == round(res.scenario.duration_s / res.scenario.control_step_s)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_safety_floor_stops_the_contingency_chatter_of_the_paper_qp(seed):
    # The paper's QP (qhat free) gives qhat away for speed tracking (v_s = 20 m/s, lead at 8 m/s), drops below 0,
    # brakes at a_min, then accelerates again: about half the steps at a_min, ~50 direct a_max <-> a_min switches.
    paper = run_kinematic_check(
        KinematicScenario(mpc=MPCSettings(qhat_cap=None, alpha_floor=None)), seed=seed
    )
    res = run_kinematic_check(KinematicScenario(), seed=seed)
    p, m = paper.metrics, res.metrics
    assert p["contingency_steps"] > 0.4 * p["steps"] and p["bang_bang_switches"] > 30
    assert not m["collision"] and m["settled_at_or_beyond_stop_distance"]
    # With the floor the contingency is left to the start (6 m < d_s) and to rare noisy relative-speed estimates.
    assert m["contingency_steps_after_recovery"] < 0.1 * m["steps"]
    assert m["a_min_steps"] < 0.15 * m["steps"] and m["bang_bang_switches"] <= 3
    assert m["floor_active_steps"] > 0.8 * m["steps"]
    assert m["mean_safety_lower_bound"] > 0.7 > 0.2 > p["mean_safety_lower_bound"]
    assert m["two_solve_steps"] < 0.1 * m["steps"]


@pytest.mark.parametrize("controller, alpha", [("fixed_alpha_tube", 0.1), ("nominal", None)])
def test_baselines_do_not_collide(controller, alpha):
    res = run_kinematic_check(KinematicScenario(controller=controller, alpha=alpha), seed=0)
    assert not res.metrics["collision"] and res.metrics["settled_at_or_beyond_stop_distance"]


def test_same_seed_same_run_and_seeds_differ():
    a = run_kinematic_check(seed=3).trace["mu_m"]
    np.testing.assert_array_equal(a, run_kinematic_check(seed=3).trace["mu_m"])
    assert not np.array_equal(a, run_kinematic_check(seed=4).trace["mu_m"])


def test_a_lead_braking_too_hard_for_the_gap_collides():
    # The check can fail: from 3 m behind, closing at 10 m/s, no controller can avoid the lead.
    sc = KinematicScenario(initial_headway_m=3.0, ego_speed0_mps=20.0, lead_speed0_mps=10.0)
    res = run_kinematic_check(sc, seed=0)
    assert res.metrics["collision"] and res.trace["t_s"][-1] < sc.duration_s


def test_scenario_validation():
    with pytest.raises(ValueError, match="lead_brake_mps2"):
        KinematicScenario(lead_brake_mps2=1.0)
    with pytest.raises(ValueError, match="control_step_s"):
        KinematicScenario(control_step_s=0.0)


def test_cli_writes_figure_and_metrics(tmp_path, capsys, saved_figures):
    parser = argparse.ArgumentParser()
    kinematic_cmd.register(parser.add_subparsers())
    args = parser.parse_args(["kinematic", "--out", str(tmp_path / "k"), "--seed", "1"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert str(tmp_path / "k" / "fig8.png") in out and "metrics.json" in out
    metrics = json.loads((tmp_path / "k" / "metrics.json").read_text())
    assert metrics["seed"] == 1 and metrics["collision"] is False
    assert metrics["scenario"]["mpc"]["stop_distance_m"] == 10.0
    # The figure draws this run: five panels, (a) the true headway and the estimate, (d) the ego's command,
    # (e) the bound, each equal to the same run's trace (the run is deterministic given the seed).
    res = run_kinematic_check(KinematicScenario(controller=args.controller), seed=1)  # the CLI's default
    tr = res.trace
    axes = saved_figures.panels("fig8.png")
    assert len(axes) == 5 and [a.get_title(loc="left") for a in axes] == ["(a)", "(b)", "(c)", "(d)", "(e)"]
    t, truth = line_data(axes[0], "truth")
    np.testing.assert_allclose(t, tr["t_s"])
    np.testing.assert_allclose(truth, tr["d_true_m"])
    np.testing.assert_allclose(line_data(axes[0], "estimate")[1], tr["mu_m"])
    np.testing.assert_allclose(line_data(axes[3], "ego command")[1], tr["a_cmd_mps2"])
    np.testing.assert_allclose(axes[4].get_lines()[0].get_ydata(), tr["safety_lower_bound"])
    img = png_pixels(tmp_path / "k" / "fig8.png")
    assert img.shape[0] > img.shape[1] and 0.03 < ink_fraction(img) < 0.6  # drawn, stacked, not a blank page


def test_write_outputs_after_collision(tmp_path):
    res = run_kinematic_check(
        KinematicScenario(initial_headway_m=3.0, ego_speed0_mps=20.0, lead_speed0_mps=10.0)
    )
    fig, metrics = write_outputs(res, tmp_path)
    m = json.loads(metrics.read_text())
    assert m["collision"] is True and m["min_gap_m"] <= 0.0 and m["steps"] == res.trace["t_s"].size
    assert ink_fraction(png_pixels(fig)) > 0.03


def test_metrics_use_the_shared_vocabulary():
    from cosim.metrics import unknown_keys

    m = dict(run_kinematic_check(seed=0).metrics, seed=0, scenario={})
    assert unknown_keys(m, "kinematic") == []
    # the same quantity has the name `cosim run` uses
    assert {"collision", "min_gap_m", "final_gap_m", "control_us_median", "rms_jerk"} <= set(m)
