"""Study throughput and falsification, as ratios against peers measured in the same run.

1. Episodes per hour on the shipped braking study with oracle perception (rendering on): 2 workers vs 1 on the local
   pool (target >= 1.8x), and Ray on a local instance vs the local pool, both 2 workers (target overhead <= 15 %).
2. Cross-entropy falsification vs random sampling on braking_lead_falsify.toml: episodes until the first one with
   min gap < d_s, median over 5 sampler seeds (target: >= 3x fewer). Both are asked in batches of the same size
   and stop at the first failure, counted in the order the points were drawn.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/study.py [--part throughput|falsify|all] [--budget 96]
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# run as a script, benchmarks/ comes first on sys.path and benchmarks/perception.py would shadow the package
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != ROOT / "benchmarks"]
sys.path.insert(0, str(ROOT))

from cosim.study.episode import Task  # noqa: E402
from cosim.study.executors import LocalPool, make_executor  # noqa: E402
from cosim.study.results import robustness  # noqa: E402
from cosim.study.runner import episodes_of, run_study  # noqa: E402
from cosim.study.samplers import make_sampler  # noqa: E402
from cosim.study.spec import SamplerSpec, load_study, parse_study  # noqa: E402

STUDIES = ROOT / "sumo_scenarios" / "studies"


def _oracle_braking(tmp: Path, small: bool):
    """The shipped braking study with oracle perception (one weather: the oracle does not see the images);
    `small`: its corners only (2 gaps x 2 decelerations x 2 controllers)."""
    import tomllib

    data = tomllib.loads((STUDIES / "braking_lead.toml").read_text())
    data["perceptions"] = ["oracle"]
    data["weathers"] = ["clear"]
    if small:
        data["axes"] = {k: [v[0], v[-1]] for k, v in data["axes"].items()}
    return parse_study(data, STUDIES / "braking_lead.toml")


def _tasks(spec, tmp: Path, tag: str) -> list[Task]:
    out = []
    for ep in episodes_of(spec):
        d = tmp / tag / ep.id
        d.mkdir(parents=True, exist_ok=True)
        (d / "scenario.toml").write_text(ep.scenario_toml)
        out.append(Task(ep.id, str(d / "scenario.toml"), str(d), render=spec.render))
    return out


def throughput(tmp: Path, small: bool = False) -> None:
    """Whole studies (`run_study`, start-up included), and the steady state: the same episodes on an executor
    whose workers already run (one warm-up episode per worker first), so a cluster's one-time start (a local Ray
    instance takes seconds to come up) is reported apart from its per-episode cost."""
    spec = _oracle_braking(tmp, small)
    n = len(spec.combinations()) * math.prod(len(a.grid_values()) for a in spec.axes)
    times: dict[str, float] = {}
    steady: dict[str, float] = {}
    start: dict[str, float] = {}
    peers = (("local x1", "local", 1), ("local x2", "local", 2), ("ray x2", "ray", 2))
    # one discarded study first: the first peer would otherwise meet cold file caches and first-time costs alone
    # (measured: whole-study ratios of 2.0-2.3x, above what two workers can give)
    run_study(spec, tmp / "warm_up", workers=2, engine="local", progress=False, report=False)
    for label, engine, workers in peers:
        out = tmp / label.replace(" ", "_")
        t0 = time.perf_counter()
        o = run_study(spec, out, workers=workers, engine=engine, progress=False, report=False)
        times[label] = time.perf_counter() - t0
        assert o.ran == n and o.failed == 0, (label, o.ran, o.failed)
        print(
            f"{label:9s}: {n} episodes in {times[label]:6.1f} s = {3600 * n / times[label]:7.0f} episodes/h"
        )
    for label, engine, workers in peers:
        # the study's episodes three times over (own folders): a 2 s window swung Ray's overhead by +-20 %
        tasks = [t for rep in range(3) for t in _tasks(spec, tmp, f"steady{rep}_" + label.replace(" ", "_"))]
        t0 = time.perf_counter()
        ex = make_executor(engine, workers)
        try:
            ex.run(tasks[:workers], lambda t, r: None)  # workers up and warm
            start[label] = time.perf_counter() - t0
            t1 = time.perf_counter()
            done: list[str] = []
            ex.run(tasks[workers:], lambda t, r, done=done: done.append(r.get("status", "")))
            steady[label] = time.perf_counter() - t1
        finally:
            ex.close()
        m = len(tasks) - workers
        assert done.count("ok") == m, (label, done)
        print(
            f"{label:9s} steady state: {m} episodes in {steady[label]:6.1f} s = "
            f"{3600 * m / steady[label]:7.0f} episodes/h (start-up and warm-up {start[label]:.1f} s)"
        )
    print(
        f"speed-up 2 workers / 1 worker: {times['local x1'] / times['local x2']:.2f}x whole study, "
        f"{steady['local x1'] / steady['local x2']:.2f}x steady state (target >= 1.8)"
    )
    print(
        f"Ray overhead vs the local pool (2 workers): {times['ray x2'] / times['local x2'] - 1:+.1%} whole study "
        f"(a local Ray instance's start included), {steady['ray x2'] / steady['local x2'] - 1:+.1%} steady state "
        "(target <= 15 %)"
    )


def first_failure(spec, kind: str, seed: int, budget: int, executor, tmp: Path) -> int | None:
    sampler = make_sampler(
        spec.axes, SamplerSpec(kind=kind, samples=budget, seed=seed, batch=spec.sampler.batch)
    )
    combo = spec.combinations()[0]
    n = 0
    pending = [] if kind == "cross_entropy" else sampler.ask()
    while True:
        if kind == "cross_entropy":
            pts = sampler.ask()
        else:  # the same batch size as the cross-entropy rounds: both stop at the first failing batch
            pts, pending = pending[: spec.sampler.batch], pending[spec.sampler.batch :]
        if not pts:
            return None
        eps = [spec.episode(combo, p) for p in pts]
        tasks = []
        for ep in eps:
            d = tmp / f"{kind}{seed}" / ep.id
            d.mkdir(parents=True, exist_ok=True)
            (d / "scenario.toml").write_text(ep.scenario_toml)
            tasks.append(Task(ep.id, str(d / "scenario.toml"), str(d), render=spec.render))
        res: dict[str, dict] = {}
        executor.run(tasks, lambda t, r, res=res: res.__setitem__(t.episode_id, r))
        rob = [robustness(res[ep.id].get("metrics"), ep.d_s_m, spec.sampler.robustness) for ep in eps]
        for r in rob:
            n += 1
            if r < 0:
                return n
        sampler.tell(pts, [math.inf if math.isnan(r) else r for r in rob])


def falsify(tmp: Path, budget: int, workers: int) -> None:
    spec = load_study(STUDIES / "braking_lead_falsify.toml")
    pool = LocalPool(workers)
    found: dict[str, list[float]] = {"cross_entropy": [], "random": []}
    try:
        for seed in range(5):
            for kind in found:
                k = first_failure(spec, kind, seed, budget, pool, tmp)
                found[kind].append(k if k is not None else math.inf)
                print(
                    f"seed {seed} {kind:13s}: first failure after {k if k is not None else f'> {budget}'} episodes"
                )
                sys.stdout.flush()
    finally:
        pool.close()
    ce, rnd = statistics.median(found["cross_entropy"]), statistics.median(found["random"])
    print(
        f"median episodes to the first min gap < d_s: cross-entropy {ce}, random {rnd}: {rnd / ce:.2f}x fewer "
        "(target >= 3)"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--part", choices=("throughput", "falsify", "all"), default="all")
    ap.add_argument("--budget", type=int, default=96, help="episode budget per falsification run")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument(
        "--small", action="store_true", help="throughput on the study's corners only (8 episodes)"
    )
    a = ap.parse_args()
    _ = make_executor  # the same executors `cosim study` uses
    with tempfile.TemporaryDirectory(prefix="bench-study-") as t:
        if a.part in ("throughput", "all"):
            throughput(Path(t), a.small)
        if a.part in ("falsify", "all"):
            falsify(Path(t), a.budget, a.workers)


if __name__ == "__main__":
    main()
