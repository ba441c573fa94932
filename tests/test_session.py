"""The libsumo session on the real networks: ego control, ground truth, collisions, lead behaviours, traffic."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import libsumo
import numpy as np
import pytest

from cosim.dataset import generate_scenes, network_file
from cosim.scenario import VEHICLE_LENGTH_M, Scenario, ScenarioError, load_scenario
from cosim.session import SessionError, SumoProcess, SumoSession

ROOT = Path(__file__).resolve().parent.parent
SCEN = ROOT / "sumo_scenarios"


def scenario(name: str, **changes: object) -> Scenario:
    return dataclasses.replace(load_scenario(SCEN / f"{name}.toml"), **changes)


def route_gap(ego: str, lead: str) -> float:
    """Bumper-to-bumper distance along the road, from SUMO's own driving distance (works on the ring too)."""
    v = libsumo.vehicle
    dist = v.getDrivingDistance(ego, v.getRoadID(lead), v.getLanePosition(lead))
    return dist - v.getLength(lead)


@pytest.mark.parametrize("name", ["basic_follow", "ring_stop_and_go"])
def test_ego_appears_and_constant_acceleration_is_exact(name: str) -> None:
    s = scenario(name)
    with SumoSession(s) as sim:
        assert sim.ego_ids == ["ego0"]
        assert "ego0" in libsumo.vehicle.getIDList()
        assert sim.time_s == pytest.approx(0.0)
        t0 = sim.ground_truth("ego0")
        assert t0.ego_speed_mps == pytest.approx(s.egos[0].speed_mps, abs=1e-9)
        assert t0.headway_m == pytest.approx(s.egos[0].gap_m, abs=1e-6)
        a, k = 0.8, 15
        for _ in range(k):
            sim.apply_acceleration("ego0", a)
            sim.step()
        t1 = sim.ground_truth("ego0")
        assert t1.ego_speed_mps - t0.ego_speed_mps == pytest.approx(a * k * s.step_s, abs=1e-6)
        assert t1.ego_accel_mps2 == pytest.approx(a, abs=1e-6)
        assert sim.time_s == pytest.approx(k * s.step_s)
        # braking below zero speed stops the car, it does not reverse
        for _ in range(60):
            sim.apply_acceleration("ego0", -6.0)
            sim.step()
        assert sim.ground_truth("ego0").ego_speed_mps == 0.0


@pytest.mark.parametrize("name", ["basic_follow", "ring_stop_and_go"])
def test_headway_ground_truth_matches_positions(name: str) -> None:
    with SumoSession(scenario(name)) as sim:
        for k in range(40):
            sim.apply_acceleration("ego0", 0.5 * math.sin(k / 5.0))
            sim.step()
            t = sim.ground_truth("ego0")
            assert t.lead_id == "lead"
            assert t.headway_m == pytest.approx(route_gap("ego0", "lead"), abs=1e-6)
            assert t.lead_speed_mps == libsumo.vehicle.getSpeed("lead")
            assert t.relative_speed_mps == pytest.approx(t.lead_speed_mps - t.ego_speed_mps)


def test_no_lead_in_range_is_infinite_headway() -> None:
    with SumoSession(scenario("basic_follow"), truth_range_m=10.0) as sim:
        t = sim.ground_truth("ego0")  # the lead is 25 m ahead
        assert t.headway_m == math.inf and t.lead_id is None and math.isnan(t.relative_speed_mps)


def test_forced_crash_is_a_collision_at_contact_not_at_min_gap() -> None:
    with SumoSession(scenario("paper_experiment")) as sim:  # 6 m behind the lead
        gaps, hits = [], []
        for _ in range(100):
            sim.apply_acceleration("ego0", 3.0)
            sim.step()
            gaps.append(route_gap("ego0", "lead"))
            hits.append(bool(sim.collided_egos()))
            if hits[-1]:
                break
        assert hits[-1], "driving into the lead must collide"
        first = hits.index(True)
        assert gaps[first] <= 0.0 < gaps[first - 1]  # real contact ...
        assert any(0.0 < g < 2.5 for g in gaps[:first])  # ... and closer than SUMO's minGap went unflagged
        assert sim.collided_egos() == {"ego0"}
        assert {sim.collisions[0].collider, sim.collisions[0].victim} == {"ego0", "lead"}
        assert "ego0" in libsumo.vehicle.getIDList()  # warned, not teleported away
        assert sim.ssm("ego0")["min_ttc_s"] < 1.0


def test_same_seed_gives_identical_traces_and_another_seed_differs() -> None:
    def trace(seed: int) -> np.ndarray:
        s = scenario("highway_traffic").with_overrides(seed=seed)
        rows = []
        with SumoSession(s) as sim:
            for k in range(80):
                sim.apply_acceleration("ego0", 0.3 * math.cos(k / 7.0))
                sim.step()
                t = sim.ground_truth("ego0")
                ids = sorted(libsumo.vehicle.getIDList())
                pos = [libsumo.vehicle.getPosition(v) for v in ids]
                rows.append([t.headway_m, t.lead_speed_mps, t.ego_speed_mps] + [c for p in pos for c in p])
        return np.array(rows)

    a, b, c = trace(5), trace(5), trace(6)
    assert np.array_equal(a, b)
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_traffic_is_placed_clear_and_lane_changes_happen() -> None:
    s = scenario("highway_traffic")
    with SumoSession(s) as sim:
        v = libsumo.vehicle
        bg = [x for x in v.getIDList() if x.startswith("bg")]
        assert len(bg) == s.traffic.vehicles
        for lane in range(3):
            on = sorted((v.getLanePosition(x), x) for x in v.getIDList() if v.getLaneIndex(x) == lane)
            for (p0, x0), (p1, _x1) in zip(on[:-1], on[1:]):
                assert p1 - v.getLength(_x1) - p0 >= min(s.traffic.min_gap_m, s.egos[0].gap_m) - 1e-6, (
                    x0,
                    _x1,
                )
        # nothing starts between the ego and its lead
        assert sim.ground_truth("ego0").lead_id == "lead"
        lanes0 = {x: v.getLaneIndex(x) for x in bg}
        for _ in range(200):
            sim.apply_acceleration("ego0", 0.0)
            sim.step()
        changed = [x for x in bg if x in v.getIDList() and v.getLaneIndex(x) != lanes0[x]]
        assert changed, "background traffic should change lanes"
        assert v.getLaneIndex("ego0") == s.egos[0].lane  # the ego never changes lane itself


@pytest.mark.parametrize("lc_duration_s", [1.5, 0.0])
def test_cut_in_lands_between_ego_and_lead(lc_duration_s: float) -> None:
    s = scenario("cut_in")
    s = dataclasses.replace(s, traffic=dataclasses.replace(s.traffic, lane_change_duration_s=lc_duration_s))
    c = s.traffic.cut_in
    assert c is not None
    with SumoSession(s) as sim:
        assert sim.ground_truth("ego0").lead_id == "lead"
        landed_at = None
        while sim.time_s < c.at_s + 3.0:
            sim.apply_acceleration("ego0", 0.0)
            sim.step()
            if landed_at is None and sim.ground_truth("ego0").lead_id == "cutter":
                landed_at = sim.time_s
        assert landed_at is not None and c.at_s <= landed_at <= c.at_s + 2.0
        assert sim.cut_in_landed is True
        v = libsumo.vehicle
        assert v.getLaneIndex("cutter") == v.getLaneIndex("ego0") == v.getLaneIndex("lead")
        ego_x, cut_x, lead_x = (v.getLanePosition(x) for x in ("ego0", "cutter", "lead"))
        assert ego_x < cut_x - VEHICLE_LENGTH_M and cut_x < lead_x - VEHICLE_LENGTH_M
        assert sim.ground_truth("ego0").headway_m == pytest.approx(cut_x - VEHICLE_LENGTH_M - ego_x, abs=1e-6)
        _, others = sim.scene("ego0", 120.0)
        assert [o.vid for o in others if o.is_lead] == ["cutter"]
        assert not sim.collided_egos()


def test_three_egos_in_one_lane() -> None:
    s = scenario("platoon")
    with SumoSession(s) as sim:
        assert sim.ego_ids == ["ego0", "ego1", "ego2"]
        truths = [sim.ground_truth(e) for e in sim.ego_ids]
        assert [t.lead_id for t in truths] == ["lead", "ego0", "ego1"]
        assert all(t.headway_m == pytest.approx(25.0, abs=1e-6) for t in truths)
        accels = {"ego0": 1.0, "ego1": 0.0, "ego2": -1.0}
        for _ in range(10):
            for e, a in accels.items():
                sim.apply_acceleration(e, a)
            sim.step()
        for e, a in accels.items():
            assert sim.ground_truth(e).ego_speed_mps == pytest.approx(18.0 + a * 1.0, abs=1e-6)
        assert sim.ground_truth("ego1").headway_m == pytest.approx(route_gap("ego1", "ego0"), abs=1e-6)
        assert sim.ssm("ego2")["min_ttc_s"] == math.inf  # ego2 falls back: nothing closes in


def test_scene_poses_are_shared_per_step_with_each_egos_own_lead() -> None:
    """A vehicle in several egos' scenes is built once per step (the cache): the same pose for every ego, the lead
    flag only on that ego's own leader, new poses after a step."""
    s = scenario("platoon")
    with SumoSession(s) as sim:
        for _ in range(3):
            for e in sim.ego_ids:
                sim.apply_acceleration(e, 0.5)
            sim.step()
            scenes = {e: sim.scene(e, 200.0) for e in sim.ego_ids}
            leads = {e: [o.vid for o in scenes[e][1] if o.is_lead] for e in sim.ego_ids}
            assert leads == {"ego0": ["lead"], "ego1": ["ego0"], "ego2": ["ego1"]}
            poses = {
                e: {o.vid: dataclasses.replace(o, is_lead=False) for o in scenes[e][1]} for e in sim.ego_ids
            }
            for e in sim.ego_ids:
                poses[e][e] = scenes[e][0]
            for vid in ("lead", "ego0", "ego1", "ego2"):
                seen = [poses[e][vid] for e in sim.ego_ids if vid in poses[e]]
                assert len(seen) >= 2 and all(p == seen[0] for p in seen)
                fx, fy = libsumo.vehicle.getPosition(vid)
                yaw = seen[0].yaw_rad
                assert (seen[0].x, seen[0].y) == pytest.approx(
                    (fx - 0.5 * seen[0].length_m * math.cos(yaw), fy - 0.5 * seen[0].length_m * math.sin(yaw))
                )


def test_scene_poses_follow_the_conventions() -> None:
    with SumoSession(scenario("ring_stop_and_go")) as sim:
        for _ in range(5):
            sim.step()
        ego, others = sim.scene("ego0", 60.0)
        v = libsumo.vehicle
        fx, fy = v.getPosition("ego0")
        yaw = math.radians(90.0 - v.getAngle("ego0"))
        assert ego.vid == "ego0" and not ego.is_lead
        assert ego.yaw_rad == pytest.approx(yaw)
        assert (ego.x, ego.y) == pytest.approx((fx - 2.45 * math.cos(yaw), fy - 2.45 * math.sin(yaw)))
        assert (ego.length_m, ego.width_m, ego.height_m) == pytest.approx((4.9, 1.9, 1.5))
        assert others and all(o.vid != "ego0" for o in others)
        assert [o.vid for o in others if o.is_lead] == ["lead"]
        for o in others:
            ox, oy = v.getPosition(o.vid)
            assert math.hypot(ox - fx, oy - fy) <= 60.0 + 1e-6
        far = [x for x in v.getIDList() if math.dist(v.getPosition(x), (fx, fy)) > 60.0]
        assert far and not {o.vid for o in others} & set(far)
        ego_big, others_big = sim.scene("ego0", 200.0)  # the whole ring
        assert len(others_big) == len(v.getIDList()) - 1


def test_road_geometry_is_built_once() -> None:
    from cosim.render import RoadGeometry

    with SumoSession(scenario("basic_follow")) as sim:
        assert isinstance(sim.road, RoadGeometry)
        assert sim.road is sim.road


def test_profile_lead_follows_its_profile_within_the_decel_cap() -> None:
    s = scenario("hard_brake")  # 20 m/s to 0 in 2.5 s from t = 5 s, capped at 8 m/s^2
    with SumoSession(s) as sim:
        speeds = {}
        while sim.time_s < 9.0 - 1e-9:
            sim.apply_acceleration("ego0", 0.0)
            sim.step()
            speeds[round(sim.time_s, 1)] = libsumo.vehicle.getSpeed("lead")
        assert speeds[4.0] == pytest.approx(20.0)
        assert speeds[6.0] == pytest.approx(12.0)
        assert speeds[7.5] == pytest.approx(0.0, abs=1e-9) and speeds[9.0] == 0.0
    lead = dataclasses.replace(s.lead, max_decel_mps2=4.0)
    with SumoSession(dataclasses.replace(s, lead=lead)) as sim:
        while sim.time_s < 6.0 - 1e-9:
            sim.step()
        assert libsumo.vehicle.getSpeed("lead") == pytest.approx(16.0)  # the cap, not the profile's 12


def test_krauss_and_eidm_leads_drive_themselves() -> None:
    s = scenario("highway_traffic")
    traffic = dataclasses.replace(s.traffic, vehicles=0)
    reached = {}
    for behaviour in ("krauss", "eidm"):
        lead = dataclasses.replace(s.lead, behaviour=behaviour, desired_speed_mps=32.0, sigma=0.0)
        with SumoSession(dataclasses.replace(s, lead=lead, traffic=traffic)) as sim:
            speeds = []
            for _ in range(50):
                sim.step()
                speeds.append(libsumo.vehicle.getSpeed("lead"))
            assert np.all(np.diff(speeds) > 0) and speeds[-1] <= 32.0
            reached[behaviour] = speeds[-1]
    assert reached["krauss"] == pytest.approx(17.0 + 2.6 * 5.0, abs=1e-6)  # Krauss: full accel to v_desired
    assert 17.5 < reached["eidm"] < reached["krauss"]  # EIDM eases off as it nears v_desired


def test_ring_traffic_forms_stop_and_go_waves() -> None:
    s = scenario("ring_stop_and_go")
    with SumoSession(s, sumo_acc=True) as sim:
        speeds = []
        for _ in range(s.steps):
            sim.step()
            speeds.append([libsumo.vehicle.getSpeed(x) for x in libsumo.vehicle.getIDList()])
        late = np.array(speeds[300:])
        assert late.shape[1] == s.traffic.vehicles + 2
        assert (late < 1.0).mean() > 0.1  # vehicles come to (near) standstill ...
        assert late.max() > 6.0  # ... and drive off again: waves, not a uniform jam
        assert not sim.collisions


def test_sumo_acc_ego_is_driven_by_sumo() -> None:
    s = scenario("paper_experiment").with_overrides(controller="sumo_acc")
    with SumoSession(s) as sim:
        assert sim.sumo_acc
        assert libsumo.vehicle.getTypeID("ego0") == "ego_acc_t"
        assert libsumo.vehicle.getMinGap("ego0") == pytest.approx(10.0)  # d_s
        assert libsumo.vehicle.getDecel("ego0") == pytest.approx(6.0)  # -a_min
        with pytest.raises(SessionError, match="driven by SUMO's ACC model"):
            sim.apply_acceleration("ego0", 1.0)
        accels = []
        for _ in range(20):
            sim.step()
            accels.append(sim.ground_truth("ego0").ego_accel_mps2)
        t = sim.ground_truth("ego0")
        assert min(accels) < -2.0  # it starts 6 m behind and brakes on its own
        assert t.headway_m == pytest.approx(route_gap("ego0", "lead"), abs=1e-6)


def test_an_ego_missing_after_the_first_step_is_an_error(monkeypatch: pytest.MonkeyPatch) -> None:
    # fault injection: drop the ego from the route file, as if SUMO had refused or delayed its insertion
    orig = SumoSession._plan_vehicles

    def without_ego(self: SumoSession) -> list:
        return [v for v in orig(self) if v.id != "ego0"]

    monkeypatch.setattr(SumoSession, "_plan_vehicles", without_ego)
    with pytest.raises(SessionError, match=r"ego\(s\) \['ego0'\] not in the simulation after the first step"):
        SumoSession(scenario("basic_follow"))
    monkeypatch.undo()
    with SumoSession(scenario("basic_follow")) as sim:  # the failed session was closed
        assert sim.ego_ids == ["ego0"]


def test_one_session_per_process_and_close_is_idempotent() -> None:
    sim = SumoSession(scenario("basic_follow"))
    try:
        with pytest.raises(SessionError, match="another SUMO simulation is open"):
            SumoSession(scenario("basic_follow"))
        # the scene generator starts SUMO through the same process guard (cosim.session.SumoProcess)
        with pytest.raises(SessionError, match="another SUMO simulation is open"):
            generate_scenes(4, seed=0)
    finally:
        sim.close()
    sim.close()
    with SumoSession(scenario("ring_stop_and_go")) as sim2:
        assert sim2.ego_ids == ["ego0"]
        assert len(libsumo.vehicle.getIDList()) == 26
    # and the other way round: a session cannot start while the generator's SUMO run is open
    with SumoProcess(network_file("highway"), [], seed=0, step_s=0.5) as proc:
        assert proc.command[:3] == [proc.command[0], "--net-file", str(network_file("highway"))]
        with pytest.raises(SessionError, match="another SUMO simulation is open"):
            SumoSession(scenario("basic_follow"))
    assert len(generate_scenes(4, seed=0).headway_m) == 4  # both closed: the generator runs


def test_apply_acceleration_validates() -> None:
    with SumoSession(scenario("basic_follow")) as sim:
        with pytest.raises(ValueError, match=r"unknown ego 'egoX' \(egos: ego0\)"):
            sim.apply_acceleration("egoX", 0.0)
        with pytest.raises(ValueError, match="must be finite"):
            sim.apply_acceleration("ego0", math.nan)


def test_impossible_traffic_is_refused_before_sumo_starts() -> None:
    s = scenario("highway_traffic")
    s = dataclasses.replace(s, traffic=dataclasses.replace(s.traffic, vehicles=400, region_m=(0.0, 300.0)))
    with pytest.raises(ScenarioError, match=r"traffic.vehicles cannot place \d+ vehicles on lane 0"):
        SumoSession(s)
    with SumoSession(scenario("basic_follow")):  # nothing was left open
        pass


def test_traffic_lead_is_whoever_is_ahead() -> None:
    s = scenario("highway_traffic")
    lead = dataclasses.replace(s.lead, behaviour="traffic")
    egos = (dataclasses.replace(s.egos[0], gap_m=None, position_m=300.0),)
    traffic = dataclasses.replace(s.traffic, keep_clear=False)
    with SumoSession(dataclasses.replace(s, lead=lead, egos=egos, traffic=traffic)) as sim:
        assert sim.lead_id is None and "lead" not in libsumo.vehicle.getIDList()
        t = sim.ground_truth("ego0")
        assert t.lead_id is not None and t.lead_id.startswith("bg")
        assert t.headway_m == pytest.approx(route_gap("ego0", t.lead_id), abs=1e-6)


def test_an_ego_that_leaves_the_network_is_an_error() -> None:
    s = scenario("basic_follow")
    s = dataclasses.replace(s, egos=(dataclasses.replace(s.egos[0], gap_m=None, position_m=4995.0),))
    s = dataclasses.replace(s, lead=dataclasses.replace(s.lead, start_position_m=4000.0))
    with SumoSession(s) as sim:
        with pytest.raises(SessionError, match=r"vehicle 'ego0' is not in the simulation at t = "):
            for _ in range(20):
                sim.step()
                sim.ground_truth("ego0")


def test_road_speed_limit_applies_to_the_route() -> None:
    s = dataclasses.replace(scenario("basic_follow"), road_speed_limit_mps=16.5)
    with SumoSession(s):
        assert libsumo.lane.getMaxSpeed("hw_1") == 16.5


def test_drive_cycle_lead_follows_the_csv() -> None:
    s = scenario("drive_cycle")
    ts, vs = s.lead.speed_profile()
    with SumoSession(s) as sim:
        got = {}
        while sim.time_s < 30.0 - 1e-9:
            sim.step()
            got[round(sim.time_s, 1)] = libsumo.vehicle.getSpeed("lead")
    for t in (5.0, 13.0, 15.0, 20.0, 26.5):
        assert got[t] == pytest.approx(float(np.interp(t, ts, vs)), abs=1e-9)


def test_extra_routes_file_adds_vehicles(tmp_path: Path) -> None:
    rou = tmp_path / "extra.rou.xml"
    rou.write_text(
        '<routes><vehicle id="extra0" depart="0" departPos="400" departLane="2" departSpeed="10">'
        '<route edges="hw"/></vehicle></routes>'
    )
    with SumoSession(dataclasses.replace(scenario("basic_follow"), routes=rou)):
        assert "extra0" in libsumo.vehicle.getIDList()


def test_the_perception_boxes_advance_the_ego_as_sumo_does() -> None:
    # with drivers' reaction times SUMO moves every vehicle ballistically (x += v dt + a dt^2 / 2): the boxes'
    # odometry must reconstruct the ego's travel by the same rule (it assumed Euler, SUMO's default, everywhere)
    from cosim.loop import build_loop

    s = load_scenario(SCEN / "ring_stop_and_go.toml").with_overrides(perception="noisy")
    s = dataclasses.replace(s, duration_s=4.0)
    assert s.traffic.reaction_time_s > 0
    with SumoSession(s) as sim:
        assert sim.integration == "ballistic"
        loop = build_loop(s, sim)
        box = loop.provider._boxes[0]  # type: ignore[attr-defined]
        assert (getattr(box, "integration", None) or box.window.integration) == "ballistic"
        ego = loop.ego_ids[0]
        errs = {"ballistic": [], "euler": []}
        while not loop.done:
            d0, v0 = libsumo.vehicle.getDistance(ego), libsumo.vehicle.getSpeed(ego)
            loop.step()
            d1, v1 = libsumo.vehicle.getDistance(ego), libsumo.vehicle.getSpeed(ego)
            if v1 > 0.5 and v0 > 0.5:  # driving (stops cut the ballistic step short)
                errs["ballistic"].append(abs(d1 - d0 - 0.5 * (v0 + v1) * s.step_s))
                errs["euler"].append(abs(d1 - d0 - v1 * s.step_s))
    assert max(errs["ballistic"]) < 1e-6 < max(errs["euler"])
    plain = load_scenario(SCEN / "basic_follow.toml")
    assert plain.traffic.reaction_time_s == 0
    with SumoSession(dataclasses.replace(plain, duration_s=0.5)) as sim:
        assert sim.integration == "euler"


def test_the_open_loop_claim_checks_replay_the_ego_as_sumo_moved_it() -> None:
    # the plan-claim and backup-claim metrics reconstruct the lead's path from the true headway plus the ego's
    # realised travel: with reaction times that travel is ballistic, as SUMO moves the ego (they assumed Euler)
    from cosim.loop import build_loop
    from cosim.recording import _claim_steps

    s = load_scenario(SCEN / "ring_stop_and_go.toml").with_overrides(perception="oracle")
    s = dataclasses.replace(s, duration_s=4.0)
    with SumoSession(s) as sim:
        loop = build_loop(s, sim)
        ego = loop.ego_ids[0]
        records, odo = [], []
        while not loop.done:
            d = libsumo.vehicle.getDistance(ego)  # where the ego is at the record's time (before the step)
            recs = [r for r in loop.step() if r.ego_id == ego]
            records += recs
            odo += [d] * len(recs)
        integration = sim.integration
    assert integration == "ballistic" and len(records) > 30
    v = np.array([r.truth.ego_speed_mps for r in records])
    moving = np.flatnonzero((v[1:] > 0.5) & (v[:-1] > 0.5))  # stops cut a ballistic step short
    travel = np.diff(np.array(odo))[moving]
    errs = {}
    for rule in ("ballistic", "euler"):
        x = _claim_steps(records, s.step_s, rule)[1]
        errs[rule] = float(np.max(np.abs(np.diff(x)[moving] - travel)))
    assert errs["ballistic"] < 1e-6 < errs["euler"], errs
