"""Loop throughput: simulated seconds per wall second for one ego with rendering and oracle perception, against
peers measured in the same run: the same loop without rendering, bare SUMO stepping (the session alone), and the
loop as `cosim run` drives it with its run folder (SUMO's SSM / collision / replay-FCD files and the trace streamed
to trace.csv; the streaming must not slow the loop measurably).

Run with one thread on one core for the issue's figure (target: >= 50x real time):

    OMP_NUM_THREADS=1 taskset -c 0 .venv/bin/python benchmarks/loop.py [SCENARIO] [--repeats 3]
"""

from __future__ import annotations

import os
import sys

# Run as a script, Python puts benchmarks/ first on sys.path, where benchmarks/perception.py would shadow the
# perception package that cosim imports (cosim.render reads perception.registry).
if sys.path and os.path.abspath(sys.path[0] or ".") == os.path.dirname(os.path.abspath(__file__)):
    del sys.path[0]

import argparse  # noqa: E402
import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from cosim.loop import LoopSettings, build_loop  # noqa: E402
from cosim.scenario import load_scenario  # noqa: E402
from cosim.session import SumoSession  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ROOT / "sumo_scenarios" / "basic_follow.toml"


def loop_rate(scenario, render: bool) -> tuple[float, dict[str, float]]:
    """Simulated s per wall s of the full closed loop, and the median stage times (ms / us)."""
    with SumoSession(scenario) as sim:
        loop = build_loop(scenario, sim, settings=LoopSettings(render=render))
        t0 = time.perf_counter()
        records = loop.run()
        wall = time.perf_counter() - t0
    stages = {
        "render_ms": statistics.median(r.timings.render_ms for r in records),
        "perception_ms": statistics.median(r.timings.perception_ms for r in records),
        "control_us": statistics.median(r.timings.control_us for r in records),
        "sumo_ms": statistics.median(r.timings.sumo_ms for r in records),
        "step_ms": statistics.median(r.timings.step_ms for r in records),
    }
    return loop.k * scenario.step_s / wall, stages


def run_folder_rate(scenario) -> float:
    """The loop (rendering on) with everything `cosim run` adds while it runs: SUMO writing its files into the run
    folder and the trace streamed row by row (flushed every simulated second)."""
    from cosim.recording import TraceWriter

    with tempfile.TemporaryDirectory(prefix="bench_runfolder_") as d:
        with SumoSession(scenario, output_dir=Path(d)) as sim:
            loop = build_loop(scenario, sim, settings=LoopSettings(render=True))
            trace = TraceWriter(Path(d), parquet=False)
            t0 = time.perf_counter()
            while not loop.done:
                trace.add(loop.step())
            wall = time.perf_counter() - t0
            trace.close()
    return loop.k * scenario.step_s / wall


def bare_sumo_rate(scenario) -> float:
    """The session alone: ground truth read and a constant command each step, no render, perception or MPC."""
    with SumoSession(scenario) as sim:
        egos = list(sim.ego_ids)
        t0 = time.perf_counter()
        for _ in range(scenario.steps):
            for e in egos:
                sim.ground_truth(e)
                sim.apply_acceleration(e, 0.0)
            sim.step()
        wall = time.perf_counter() - t0
    return scenario.steps * scenario.step_s / wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", nargs="?", type=Path, default=DEFAULT)
    ap.add_argument("--repeats", type=int, default=3, help="runs per variant; the best is reported")
    args = ap.parse_args()
    s = load_scenario(args.scenario).with_overrides(perception="oracle", controller="conformal_tube")
    full, no_render, bare, folder = [], [], [], []
    stages: dict[str, float] = {}
    for _ in range(args.repeats):  # interleaved, so a load spike hits every variant alike
        rate, stages = loop_rate(s, render=True)
        full.append(rate)
        folder.append(run_folder_rate(s))
        no_render.append(loop_rate(s, render=False)[0])
        bare.append(bare_sumo_rate(s))
    f, n, b, r = max(full), max(no_render), max(bare), max(folder)
    print(f"scenario {s.name}: {s.steps} steps of {s.step_s} s, 1 ego, oracle perception, conformal tube MPC")
    print(
        f"  loop, rendering on  : {f:8.1f} x real time   ({1e3 * s.step_s / f:.3f} ms per step)   target >= 50"
    )
    print(f"  loop + run folder   : {r:8.1f} x real time   ({1e3 * s.step_s / r:.3f} ms per step)")
    print(f"  loop, rendering off : {n:8.1f} x real time   ({1e3 * s.step_s / n:.3f} ms per step)")
    print(f"  bare SUMO stepping  : {b:8.1f} x real time   ({1e3 * s.step_s / b:.3f} ms per step)")
    print(
        f"  ratios: full / no-render = {f / n:.2f}, full / bare SUMO = {f / b:.3f}, no-render / bare = {n / b:.3f}"
    )
    print(f"  run folder / full = {r / f:.3f} (streaming the trace and SUMO's files; 1.0 = no cost)")
    print("  median stages (rendering on): " + ", ".join(f"{k} {v:.3f}" for k, v in stages.items()))


if __name__ == "__main__":
    main()
