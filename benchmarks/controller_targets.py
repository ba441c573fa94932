"""Issue 8's controller targets, measured with `cosim run` in SUMO: the paper's controller (conformal_tube) vs the
default (safe_tube) vs SUMO's ACC model, with the oracle and the shipped ensemble, clear weather.

Not a speed benchmark: it prints the table of docs/controller.md (each episode is what `cosim run SCENARIO
--controller C --perception P` runs, here in one process). Cases:
- emergency stops: the lead brakes at -4 / -6 / -8 m/s^2 to a stop from 15 / 20 m/s, the ego 2 s behind
  (variants of sumo_scenarios/emergency_stop.toml written to a temporary folder);
- ``make demo``'s scenario (paper_experiment.toml): min headway after the initial recovery, rms jerk;
- steady following at 20 m/s (steady_following.toml) and at 15 / 25 m/s (its variants): the time gap over the
  last 10 s.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/controller_targets.py [--quick] [--steady-only] [--out DIR]
        [--controllers safe_tube,...]
"""

from __future__ import annotations

import os
import sys

# Run as a script, Python puts benchmarks/ first on sys.path, where benchmarks/perception.py would shadow the
# perception package.
if sys.path and os.path.abspath(sys.path[0] or ".") == os.path.dirname(os.path.abspath(__file__)):
    del sys.path[0]

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import math  # noqa: E402
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

from perception.jsonio import write_json  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SC = ROOT / "sumo_scenarios"
CONTROLLERS = ("conformal_tube", "safe_tube", "sumo_acc")
PERCEPTIONS = ("oracle", "ensemble")
LIVE_STOP_LIMIT_S = 5.0
"""Issue 8: never below 1 m/s for more than 5 s while the lead drives above 5 m/s or no lead is in range."""


def emergency_variant(folder: Path, v0: float, brake: float) -> Path:
    """emergency_stop.toml with the ego 2 s behind at v0 and the lead braking at `brake` (> 0) to a stop."""
    text = (SC / "emergency_stop.toml").read_text()
    t_stop = 5.0 + v0 / brake
    text = text.replace('network = "networks/', f'network = "{SC}/networks/')
    text = text.replace("gap_m = 40.0", f"gap_m = {2.0 * v0}")
    text = text.replace("speed_mps = 20.0", f"speed_mps = {v0}")
    text = text.replace(
        "profile = [[0.0, 20.0], [5.0, 20.0], [7.5, 0.0], [15.0, 0.0]]",
        f"profile = [[0.0, {v0}], [5.0, {v0}], [{t_stop}, 0.0], [15.0, 0.0]]",
    )
    text = text.replace("max_decel_mps2 = 8.0", f"max_decel_mps2 = {brake}")
    text = text.replace("v_set_mps = 20.0", f"v_set_mps = {v0}")
    p = folder / f"stop_{v0:g}_{brake:g}.toml"
    p.write_text(text)
    return p


def steady_variant(folder: Path, v: float) -> Path:
    """steady_following.toml at lead speed v: set speed v + 5 m/s, v_max v + 10, start gap d_s + T_s v + 8 m."""
    from control import SafeTubeSettings

    ts = SafeTubeSettings().time_gap_s
    text = (SC / "steady_following.toml").read_text()
    text = text.replace('network = "networks/', f'network = "{SC}/networks/')
    text = text.replace("gap_m = 50.0", f"gap_m = {min(10.0 + ts * v + 8.0, 60.0)}")
    text = text.replace("speed_mps = 20.0", f"speed_mps = {v}")
    text = text.replace("profile = [[0.0, 20.0], [60.0, 20.0]]", f"profile = [[0.0, {v}], [60.0, {v}]]")
    text = text.replace("v_set_mps = 25.0", f"v_set_mps = {v + 5.0}").replace(
        "v_max_mps = 30.0", f"v_max_mps = {v + 10.0}"
    )
    p = folder / f"steady_{v:g}.toml"
    p.write_text(text)
    return p


def record_stats(records, step_s: float = 0.1) -> dict[str, float]:
    """The target figures of one ego's records (`cosim.loop.StepRecord`)."""
    d = [float(r.truth.headway_m) if r.truth.headway_m is not None else math.nan for r in records]
    v = [float(r.truth.ego_speed_mps) for r in records]
    a = [float(r.applied_mps2) for r in records]
    t = [float(r.time_s) for r in records]
    st = [r.status for r in records]
    jerk = [(a[i + 1] - a[i]) / step_s for i in range(len(a) - 1)]
    moving_cont = sum(s not in ("solved", "external", "standstill") and vi > 0.1 for s, vi in zip(st, v))
    last = [i for i, ti in enumerate(t) if ti >= t[-1] - 10.0]
    gaps = [d[i] / v[i] for i in last if v[i] > 1.0 and math.isfinite(d[i])]
    after = [x for x, ti in zip(d, t) if ti >= 2.0 and math.isfinite(x)]
    return {
        "collision": float(any(r.collided for r in records)),
        "final_gap_m": d[-1],
        "min_gap_after_2s_m": min(after) if after else math.nan,
        "rms_jerk": math.sqrt(sum(j * j for j in jerk) / len(jerk)),
        "max_abs_jerk": max(abs(j) for j in jerk),
        "time_below_-3.5_s": sum(step_s for x in a if x < -3.5 - 1e-9),
        "min_accel": min(a),
        "moving_contingency_steps": moving_cont,
        "standstill_steps": sum(s == "standstill" for s in st),
        "time_gap_last10s_s": sum(gaps) / len(gaps) if gaps else math.nan,
    }


def run(scenario: Path, controller: str, perception: str) -> dict[str, float]:
    """One `cosim run`-equivalent episode in this process (one SUMO at a time; the ensemble loads once)."""
    from cosim.loop import run_scenario
    from cosim.scenario import load_scenario

    sc = load_scenario(scenario).with_overrides(controller=controller, perception=perception)
    if controller == "sumo_acc":
        # a fair baseline: SUMO's ACC with safe_tube's time gap and acceleration limit (it sees the ground truth)
        from control import SafeTubeSettings

        ref = SafeTubeSettings()
        settings = {
            **sc.controller.settings,
            "time_gap_s": ref.time_gap_s,
            "a_max_mps2": ref.comfort_accel_max_mps2,
        }
        sc = dataclasses.replace(sc, controller=dataclasses.replace(sc.controller, settings=settings))
    ep = run_scenario(sc)
    return record_stats(ep.records, sc.step_s)


def shipped(perceptions: tuple[str, ...], controller: str | None = None) -> int:
    """Every shipped scenario (as scenarios-run / ensemble-in-loop pick them) with the controller it names (or
    ``controller``): collision, min gap after 2 s, contingencies, and the longest stop in a live lane."""
    from cosim.loop import run_scenario
    from cosim.recording import _live_lane_stop_max_s
    from cosim.scenario import load_scenario

    bad = 0
    for f in sorted(SC.rglob("*.toml")):
        skipped = any(k in f.name.lower() for k in ("study", "suite", "sweep"))
        if skipped or {"studies", "suites"} & set(f.parts):
            continue
        for per in perceptions:
            sc = load_scenario(f).with_overrides(perception=per)
            if controller is not None:
                sc = sc.with_overrides(controller=controller)
            if per == "ensemble" and sc.weather.kind != "clear":
                continue
            ep = run_scenario(sc)
            by_ego: dict[str, list] = {}
            for r in ep.records:
                by_ego.setdefault(r.ego_id, []).append(r)
            worst = min(
                (record_stats(rs, sc.step_s) for rs in by_ego.values()), key=lambda m: m["min_gap_after_2s_m"]
            )
            live = max(_live_lane_stop_max_s(rs, sc.step_s) for rs in by_ego.values())
            bad += ep.collision is not None or live > LIVE_STOP_LIMIT_S
            print(
                f"{f.name:32s} {sc.controller.name:15s} {per:9s} collision={ep.collision is not None} "
                f"min>2s={worst['min_gap_after_2s_m']:6.2f} moving_contingency={worst['moving_contingency_steps']:.0f} "
                f"standstill={worst['standstill_steps']:.0f} rmsJ={worst['rms_jerk']:.2f} live_lane_stop_max={live:.1f}s",
                flush=True,
            )
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="oracle only, two emergency cases")
    ap.add_argument("--out", type=Path, default=None, help="folder for the variant scenarios and the JSON")
    ap.add_argument("--perceptions", default=",".join(PERCEPTIONS), help="comma-separated providers")
    ap.add_argument(
        "--shipped",
        action="store_true",
        help="instead: every shipped clear-weather scenario with its own controller (collision, min gap)",
    )
    ap.add_argument(
        "--controller", default=None, help="with --shipped: run every scenario with this controller"
    )
    ap.add_argument(
        "--steady-only", action="store_true", help="only the steady-following cases (15, 20, 25 m/s)"
    )
    ap.add_argument(
        "--controllers",
        default=",".join(CONTROLLERS),
        help="comma-separated controllers of the table (default: all three)",
    )
    args = ap.parse_args(argv)
    if args.shipped:
        return shipped(tuple(p for p in args.perceptions.split(",") if p), args.controller)
    work = Path(tempfile.mkdtemp(prefix="ctl_targets_")) if args.out is None else args.out
    work.mkdir(parents=True, exist_ok=True)
    cases: list[tuple[str, Path]] = []
    grid = (
        [(20.0, 8.0), (15.0, 4.0)] if args.quick else [(v, b) for v in (15.0, 20.0) for b in (4.0, 6.0, 8.0)]
    )
    for v0, b in grid:
        cases.append((f"stop {v0:g} m/s, -{b:g}", emergency_variant(work, v0, b)))
    cases.append(("make demo (paper_experiment)", SC / "paper_experiment.toml"))
    cases.append(("steady following 20 m/s", SC / "steady_following.toml"))
    if not args.quick:
        for v in (15.0, 25.0):
            cases.append((f"steady following {v:g} m/s", steady_variant(work, v)))
    if args.steady_only:
        cases = [c for c in cases if c[0].startswith("steady")]
    controllers = tuple(c for c in args.controllers.split(",") if c)
    perceptions = ("oracle",) if args.quick else tuple(p for p in args.perceptions.split(",") if p)
    results = []
    for label, path in cases:
        for per in perceptions:
            for ctl in controllers:
                if ctl == "sumo_acc" and per == "ensemble":
                    continue  # SUMO's ACC sees the ground truth: one row (oracle) is its result
                s = run(path, ctl, per)
                results.append({"case": label, "controller": ctl, "perception": per, **s})
                print(
                    f"{label:30s} {ctl:15s} {per:9s} coll={int(s['collision'])} final={s['final_gap_m']:6.2f} "
                    f"min>2s={s['min_gap_after_2s_m']:6.2f} rmsJ={s['rms_jerk']:5.2f} maxJ={s['max_abs_jerk']:5.1f} "
                    f"t<-3.5={s['time_below_-3.5_s']:4.1f} amin={s['min_accel']:5.2f} "
                    f"cont={s['moving_contingency_steps']:3.0f} still={s['standstill_steps']:3.0f} "
                    f"gap10s={s['time_gap_last10s_s']:5.2f}",
                    flush=True,
                )
    write_json(work / "controller_targets.json", results, indent=1)
    print(f"results: {work / 'controller_targets.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
