"""One study episode: a resolved scenario file in, metrics.json-equivalent metrics out, written atomically.

The episode knows nothing of the study: it is what `cosim run SCENARIO --no-progress` computes (same loop, same
`cosim.recording.run_metrics`, same extras), without the trace and figure files, so a resolved scenario rerun alone
gives the same metrics; with background traffic or several egos it adds the traffic metrics of
`cosim.study.traffic` (mean speed, flow, string stability). An episode that raises is returned (and stored) with status "failed" and its error.
"""

from __future__ import annotations

import os
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

RESULT_FILE = "result.json"
RUNNING_FILE = "running.json"


@dataclass(frozen=True)
class Task:
    """What a worker needs: the episode id, its resolved scenario file and the folder for its result."""

    episode_id: str
    scenario_path: str
    out_dir: str
    render: bool = True
    attempt: int = 1


def init_worker() -> None:
    """One torch (and BLAS) thread per worker process: the workers are the parallelism.

    torch is not imported here (an oracle episode never needs it, and it costs seconds per worker); the ensemble
    provider sets one torch thread itself when it loads, and OMP_NUM_THREADS covers the BLAS pools.
    """
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)
    try:  # OpenCV's own pool (resize, blur in the renderer) would start one thread per core in every worker
        import cv2

        cv2.setNumThreads(1)
    except ImportError:  # pragma: no cover - opencv is a dependency
        pass


# What every episode imports (libsumo alone is about 0.17 s): importing it when a worker starts overlaps it with
# the parent still preparing the study, instead of adding it to the worker's first episode.
EPISODE_MODULES = (
    "libsumo",
    "sumolib",
    "cosim.scenario",
    "cosim.session",
    "cosim.loop",
    "cosim.recording",
    "cosim.render",
    "cosim.runfolder",
    "cosim.study.traffic",
    "cosim.controllers",
    "cosim.providers",
    # imported lazily by the first episode otherwise (about 0.05 s of it): a scripted lead, the numpy.ma that
    # np.median pulls in, SUMO's XML readers
    "cosim.manoeuvres",
    "numpy.ma",
    "xml.parsers.expat",
    "perception.relative_speed",
)


def _exit_with_parent(poll_s: float = 0.5) -> None:
    """Exit this worker when the study process that started it is gone (kill -9 of the study's pid alone): a
    ProcessPoolExecutor worker holds its own end of the task queue, never sees it close, and would wait forever,
    as an orphan holding its SUMO and its models. Its episode in flight is lost, as the study's kill loses it.

    The study is watched through multiprocessing's parent sentinel (a pipe whose other end only the study
    holds: it reads end-of-file when the study dies), not through the parent pid: a fork server's worker is
    the server's child, and the server itself lives on as long as any worker does."""
    import multiprocessing as mp
    import threading
    from multiprocessing.connection import wait

    parent = mp.parent_process()
    sentinel = getattr(parent, "sentinel", None)
    parent_pid = os.getppid()

    def watch() -> None:
        if sentinel is not None:
            wait([sentinel])
            os._exit(1)
        while True:  # pragma: no cover - no sentinel (not started by multiprocessing): the parent pid
            time.sleep(poll_s)
            if os.getppid() != parent_pid:
                os._exit(1)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def start_worker(environ: dict[str, str] | None = None) -> None:
    """A local pool worker's initializer: the pool's environment (`environ`: the study process's when it made
    the pool; a forked worker would otherwise inherit the fork server's, from when the server started),
    `init_worker`, a watch on the parent, then the episode's imports."""
    import importlib

    if environ is not None:
        os.environ.clear()
        os.environ.update(environ)
    init_worker()
    _exit_with_parent()
    for name in EPISODE_MODULES:
        try:
            importlib.import_module(name)
        except ImportError:  # pragma: no cover - the episode then reports it itself
            pass


def worker_ready() -> int:
    """A no-op task: submitting one per worker starts the pool's processes ahead of the first episode."""
    return os.getpid()


def episode_metrics(scenario: Any, *, render: bool = True) -> dict[str, Any]:
    """Run one scenario in closed loop and return its metrics (the dict `cosim run` writes to metrics.json)."""
    from cosim.loop import LoopSettings, build_loop
    from cosim.recording import run_metrics
    from cosim.session import SumoSession

    t_start = time.perf_counter()
    records: list[Any] = []
    ssm: dict[str, dict[str, Any]] = {}
    from cosim.runfolder import episode_extra
    from cosim.study.traffic import monitor_for, traffic_extra

    with SumoSession(scenario) as sim:
        loop = build_loop(scenario, sim, settings=LoopSettings(render=render))
        traffic = monitor_for(scenario)
        t0 = time.perf_counter()
        while not loop.done:
            records.extend(loop.step())
            if traffic is not None:
                traffic.sample(sim.vehicle_states())
        wall_s = time.perf_counter() - t0
        for e in loop.ego_ids:
            try:
                ssm[e] = {f"ssm_{k}": v for k, v in sim.ssm(e).items()}
            except Exception:  # noqa: BLE001 - SSM values are extras, as in `cosim run`
                ssm[e] = {}
    settings = next(iter(loop.controllers.values())).settings if loop.controllers else None
    return run_metrics(
        records,
        step_s=scenario.step_s,
        v_set_mps=getattr(settings, "v_set_mps", None),
        wall_s=wall_s,
        collision=loop.collision,
        per_ego_extra=ssm,
        integration=sim.integration,
        extra={
            **episode_extra(
                scenario, loop, render=render, completed=bool(loop.done), error=None, t_start=t_start
            ),
            # traffic-scale metrics (with background traffic) and string stability (several egos), as `cosim run`
            **traffic_extra(traffic, records, len(loop.ego_ids)),
        },
    )


def run_task(task: Task) -> dict[str, Any]:
    """Worker entry point: run the episode, write result.json atomically, return the result."""
    from perception.jsonio import write_json  # here: `cosim study` imports this module before numpy

    init_worker()
    out = Path(task.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    # a marker with the worker's pid: which episode a process is on (a killed worker's episode is retried)
    write_json(out / RUNNING_FILE, {"pid": os.getpid(), "attempt": task.attempt, "started": time.time()})
    t0 = time.perf_counter()
    result: dict[str, Any] = {
        "episode_id": task.episode_id,
        "attempt": task.attempt,
        "pid": os.getpid(),
        "niceness": os.nice(0),  # the worker's CPU priority: an executor that nices its workers shows here
        "started_unix_s": time.time(),
    }
    try:
        from cosim.scenario import load_scenario

        metrics = episode_metrics(load_scenario(task.scenario_path), render=task.render)
        result.update(status="ok", error=None, metrics=metrics)
    except Exception as exc:  # noqa: BLE001 - an episode that raises is a recorded result; the study goes on
        result.update(
            status="failed",
            error=f"{type(exc).__name__}: {exc}",
            traceback=traceback.format_exc(),
            metrics=None,
        )
        print(f"episode {task.episode_id} failed: {type(exc).__name__}: {exc}", file=sys.stderr)
    result["episode_wall_s"] = time.perf_counter() - t0
    write_json(out / RESULT_FILE, result)
    try:
        (out / RUNNING_FILE).unlink()
    except FileNotFoundError:  # pragma: no cover
        pass
    return result
