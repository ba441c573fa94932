"""Issue 8's controller targets, measured with `cosim run` in SUMO: the paper's controller (conformal_tube) vs the
default (safe_tube) vs SUMO's ACC model, with the oracle and the shipped ensemble, clear weather.

Not a speed benchmark: it prints the table of docs/controller.md. Cases:
- emergency stops: the lead brakes at -4 / -6 / -8 m/s^2 to a stop from 15 / 20 m/s, the ego 2 s behind
  (variants of sumo_scenarios/emergency_stop.toml written to a temporary folder);
- ``make demo``'s scenario (paper_experiment.toml): min headway after the initial recovery, rms jerk;
- steady following at 20 m/s (steady_following.toml): the time gap over the last 10 s.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/controller_targets.py [--quick] [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SC = ROOT / "sumo_scenarios"
CONTROLLERS = ("conformal_tube", "safe_tube", "sumo_acc")
PERCEPTIONS = ("oracle", "ensemble")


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


def trace_stats(trace: Path, step_s: float = 0.1) -> dict[str, float]:
    with trace.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    d = [float(r["headway_true_m"]) if r["headway_true_m"] else math.nan for r in rows]
    v = [float(r["ego_speed_mps"]) for r in rows]
    a = [float(r["applied_mps2"]) for r in rows]
    t = [float(r["time_s"]) for r in rows]
    st = [r["status"] for r in rows]
    jerk = [(a[i + 1] - a[i]) / step_s for i in range(len(a) - 1)]
    moving_cont = sum(s not in ("solved", "external", "standstill") and vi > 0.1 for s, vi in zip(st, v))
    last = [i for i, ti in enumerate(t) if ti >= t[-1] - 10.0]
    gaps = [d[i] / v[i] for i in last if v[i] > 1.0 and math.isfinite(d[i])]
    return {
        "final_gap_m": d[-1],
        "min_gap_after_2s_m": min(x for x, ti in zip(d, t) if ti >= 2.0 and math.isfinite(x)),
        "rms_jerk": math.sqrt(sum(j * j for j in jerk) / len(jerk)),
        "max_abs_jerk": max(abs(j) for j in jerk),
        "time_below_-3.5_s": sum(step_s for x in a if x < -3.5 - 1e-9),
        "min_accel": min(a),
        "moving_contingency_steps": moving_cont,
        "standstill_steps": sum(s == "standstill" for s in st),
        "time_gap_last10s_s": sum(gaps) / len(gaps) if gaps else math.nan,
    }


def run(scenario: Path, controller: str, perception: str, out: Path) -> dict[str, float]:
    cmd = [str(ROOT / ".venv/bin/cosim"), "run", str(scenario), "--controller", controller]
    cmd += ["--perception", perception, "--out", str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr[-500:]}")
    m = json.loads(next(out.rglob("metrics.json")).read_text())
    stats = trace_stats(next(out.rglob("trace.csv")))
    stats["collision"] = float(bool(m["collision"]))
    return stats


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="oracle only, two emergency cases")
    ap.add_argument("--out", type=Path, default=None, help="keep the run folders here")
    args = ap.parse_args(argv)
    work = Path(tempfile.mkdtemp(prefix="ctl_targets_")) if args.out is None else args.out
    work.mkdir(parents=True, exist_ok=True)
    cases: list[tuple[str, Path]] = []
    grid = [(20.0, 8.0), (15.0, 4.0)] if args.quick else [(v, b) for v in (15.0, 20.0) for b in (4.0, 6.0, 8.0)]
    for v0, b in grid:
        cases.append((f"stop {v0:g} m/s, -{b:g}", emergency_variant(work, v0, b)))
    cases.append(("make demo (paper_experiment)", SC / "paper_experiment.toml"))
    cases.append(("steady following 20 m/s", SC / "steady_following.toml"))
    perceptions = ("oracle",) if args.quick else PERCEPTIONS
    results = []
    for label, path in cases:
        for per in perceptions:
            for ctl in CONTROLLERS:
                if ctl == "sumo_acc" and per == "ensemble":
                    continue  # SUMO's ACC sees the ground truth: one row (oracle) is its result
                out = work / f"{path.stem}_{ctl}_{per}"
                s = run(path, ctl, per, out)
                results.append({"case": label, "controller": ctl, "perception": per, **s})
                print(
                    f"{label:30s} {ctl:15s} {per:9s} coll={int(s['collision'])} final={s['final_gap_m']:6.2f} "
                    f"min>2s={s['min_gap_after_2s_m']:6.2f} rmsJ={s['rms_jerk']:5.2f} maxJ={s['max_abs_jerk']:5.1f} "
                    f"t<-3.5={s['time_below_-3.5_s']:4.1f} amin={s['min_accel']:5.2f} "
                    f"cont={s['moving_contingency_steps']:3.0f} still={s['standstill_steps']:3.0f} "
                    f"gap10s={s['time_gap_last10s_s']:5.2f}",
                    flush=True,
                )
    (work / "controller_targets.json").write_text(json.dumps(results, indent=1))
    print(f"results: {work / 'controller_targets.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
