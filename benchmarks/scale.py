"""Traffic-scale speed: N equipped egos in one lane behind a slowing lead (sumo_scenarios/platoon50.toml), default
ensemble and controller, rendering on. Prints the real-time factor and where the step's time goes (SUMO and scene
queries, render, perception, OOD, MPC), and the same run with a peer in the same process run, as ratios:

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/scale.py                   # 50 egos, served ensemble vs oracle
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/scale.py --peer torch      # ... vs eager torch perception
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/scale.py --peer onnx       # ... vs ONNX Runtime fp32 (no bf16)
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/scale.py --peer serial     # ... vs inference after rendering
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/scale.py --peer chunk --peer-chunk-pairs 10   # ... vs 10-ego chunks

The default run streams perception: each rendered chunk of egos goes to the served ensemble's worker threads
while the next chunk renders, so "perception" in the breakdown is only what is left to wait for after the last
render (the peer ``serial`` renders everything first and then infers, on the same workers).

Target (issue 9): >= 1x real time for 50 egos on this 2-core machine (absolute: measure on a quiet machine; the
ratio to the oracle peer says what perception costs on top of rendering, control and SUMO).
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from perception.jsonio import write_json  # noqa: E402


def run_once(
    path: Path, duration_s: float, peer: str | None = None, chunk_pairs: int | None = None
) -> dict[str, Any]:
    from cosim.loop import build_loop
    from cosim.scenario import load_scenario
    from cosim.session import SumoSession

    s = load_scenario(path)
    s = dataclasses.replace(s, duration_s=min(duration_s, s.duration_s))
    if peer == "oracle":
        s = s.with_overrides(perception="oracle")
    elif peer in ("torch", "onnx"):
        s = dataclasses.replace(s, perception=dataclasses.replace(s.perception, backend=peer))
    with SumoSession(s) as sim:
        loop = build_loop(s, sim)
        if peer == "serial":
            loop.provider.streaming = False  # type: ignore[attr-defined]
        est: Any = getattr(loop.provider, "estimator", None)
        if chunk_pairs is not None and hasattr(est, "settings"):
            est.settings = dataclasses.replace(est.settings, chunk_pairs=chunk_pairs)
        chunk = getattr(est, "chunk_pairs", None)
        steps: list[dict[str, float]] = []
        collided = False
        t_all, c_all = time.perf_counter(), time.process_time()
        while not loop.done:
            t0 = time.perf_counter()
            recs = loop.step()
            wall = (time.perf_counter() - t0) * 1e3
            t = recs[0].timings
            steps.append(
                {
                    "step_ms": wall,
                    "render_ms": sum(r.timings.render_ms for r in recs),
                    "perception_ms": t.perception_ms,
                    "control_ms": sum(r.timings.control_us for r in recs) / 1e3,
                    "sumo_ms": t.sumo_ms,
                }
            )
            collided = collided or any(r.collided for r in recs)
        wall_s = time.perf_counter() - t_all
        cpu_s = time.process_time() - c_all
    sim_s = len(steps) * s.step_s
    med = {k: statistics.median(st[k] for st in steps) for k in steps[0]}
    med["other_ms"] = med["step_ms"] - sum(
        med[k] for k in ("render_ms", "perception_ms", "control_ms", "sumo_ms")
    )
    return {
        "egos": len(s.egos),
        "steps": len(steps),
        "realtime_factor": sim_s / wall_s,
        # CPU seconds of this process (all its threads) per simulated second: on a quiet 2-core machine the
        # wall-clock factor lies between sim_s / cpu_s (one busy core) and 2 sim_s / cpu_s (both)
        "cpu_realtime_factor": sim_s / cpu_s,
        "median_ms": med,
        "collision": collided,
        "chunk_pairs": chunk,
        "perception": "oracle"
        if peer == "oracle"
        else f"ensemble ({s.perception.backend}{', inferred after rendering' if peer == 'serial' else ''}"
        f"{f', chunks of {chunk}' if chunk else ''})",
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", type=Path, default=ROOT / "sumo_scenarios" / "platoon50.toml")
    ap.add_argument("--duration", type=float, default=20.0, help="simulated seconds per run")
    ap.add_argument(
        "--peer", choices=("oracle", "torch", "onnx", "serial", "chunk", "none"), default="oracle"
    )
    ap.add_argument(
        "--peer-chunk-pairs", type=int, default=10, help="egos per streamed chunk of the chunk peer"
    )
    ap.add_argument("--repeat", type=int, default=1, help="run default and peer this many times, alternating")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    chunk = args.peer_chunk_pairs if args.peer == "chunk" else None
    res: dict[str, Any] = {}
    for r in range(max(1, args.repeat)):
        sfx = "" if r == 0 else f"_{r + 1}"
        res["default" + sfx] = run_once(args.scenario, args.duration)
        if args.peer != "none":
            res["peer" + sfx] = run_once(args.scenario, args.duration, args.peer, chunk)
    for k, r in res.items():
        m = r["median_ms"]
        print(
            f"{k:7s} {r['egos']} egos, {r['perception']}: {r['realtime_factor']:.2f}x real time "
            f"(CPU-time factor {r['cpu_realtime_factor']:.2f}x); median step "
            f"{m['step_ms']:.1f} ms = render {m['render_ms']:.1f} + perception {m['perception_ms']:.1f} + MPC "
            f"{m['control_ms']:.1f} + SUMO {m['sumo_ms']:.1f} + scene queries/other {m['other_ms']:.1f}; "
            f"collision {r['collision']}"
        )
    for r in range(max(1, args.repeat)):
        sfx = "" if r == 0 else f"_{r + 1}"
        if "peer" + sfx in res:
            print(
                f"real-time factor default / peer ({res['peer' + sfx]['perception']}): "
                f"{res['default' + sfx]['realtime_factor'] / res['peer' + sfx]['realtime_factor']:.2f}"
            )
    if args.json is not None:
        write_json(args.json, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
