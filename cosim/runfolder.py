"""The run folder: one closed-loop episode written to a directory that loses nothing (`execute`).

What is in it, what writes each file and when: docs/ARCHITECTURE.md, "The run folder". ``status.json`` first (state
"running", pid, host, start time), then ``scenario.toml`` (written by the caller) and SUMO's files
(``scenario.rou.xml``, ``run.sumocfg``, ...); the trace streams to ``trace.csv`` while the run goes; at the end
``trace.parquet``, ``fig8.png``, ``metrics.json`` and the final ``status.json``. Reusing a folder first removes the
files a previous run left there (`RUN_OUTPUTS`; other files are left alone) and is refused while another live
process is running in it (`prepare_out_dir`). SIGTERM is handled like Ctrl-C (partial results, exit 130).
``cosim run`` (cosim.commands.run) is the command-line front; ``cosim study`` runs its episodes through here too.
"""

from __future__ import annotations

import dataclasses
import datetime
import os
import signal
import socket
import sys
import threading
import time
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from cosim.errors import EXIT_INTERRUPTED, InputError, check_out_dir
from perception.jsonio import read_json

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_COLLISION = 0, 1, 2, 3

RUN_OUTPUTS = (
    "status.json",
    "scenario.toml",
    "trace.csv",
    "trace.parquet",
    "metrics.json",
    "error.log",
    "fig8.png",
    "video.mp4",
    "scenario.rou.xml",
    "replay.rou.xml",
    "replay.add.xml",
    "replay.fcd.xml",
    "run.sumocfg",
    "ssm.xml",
    "collisions.xml",
    "fcd.xml",
)
"""Files a run writes into its folder; `fig8_<ego>.png`, `video_<ego>.mp4` and `*.tmp` leftovers too."""
RUN_OUTPUT_PATTERNS = (
    "fig8_*.png",
    "video_*.mp4",
    ".status.json.*.tmp",
    ".metrics.json.*.tmp",
    "trace.parquet.tmp",
)


class OutDirError(InputError):
    """The --out folder cannot take a run (a file, under a file, not writable, or in use)."""


def _say(msg: str) -> None:
    """Print to stdout; a closed stdout (e.g. `| head`) must not fail a run whose results are on disk."""
    try:
        print(msg, flush=True)
    except BrokenPipeError:
        # point stdout at /dev/null so the interpreter's final flush does not fail either
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def prepare_out_dir(out_dir: Path) -> None:
    """Check that `out_dir` can take a run and clear what an earlier run left there; raises `OutDirError`.

    Refused: an existing file, a path under a file, a folder where no file can be created, a folder in which a
    live process on this host is running (its status.json says "running"). Nothing of SUMO has started yet."""
    out = Path(out_dir)
    try:
        check_out_dir(out)  # the CLI-wide contract: not a file, not under one
    except InputError as exc:
        raise OutDirError(str(exc)) from None
    # root may write into a folder whose mode forbids it: a folder nobody may write to is read-only all the same
    existing = next(q for q in (out, *out.parents) if q.exists())
    if not existing.stat().st_mode & 0o222:
        where = "the folder" if existing == out else f"its parent {existing}"
        raise OutDirError(f"--out {out}: {where} is read-only (no write permission)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutDirError(f"--out {out}: cannot create the folder ({exc.strerror})") from None
    probe = out / f".cosim_write_probe_{os.getpid()}"
    try:
        probe.open("x").close()
        probe.unlink()
    except OSError as exc:
        raise OutDirError(f"--out {out}: the folder is not writable ({exc.strerror})") from None
    status = out / "status.json"
    if status.is_file():
        try:
            st = read_json(status)
        except (OSError, ValueError):
            st = {}
        pid = st.get("pid")
        if (
            st.get("state") == "running"
            and isinstance(pid, int)
            and pid != os.getpid()
            and st.get("host") == socket.gethostname()
            and _pid_alive(pid)
        ):
            raise OutDirError(f"--out {out}: a run is still going on in this folder (pid {pid})")
    for name in RUN_OUTPUTS:
        (out / name).unlink(missing_ok=True)
    for pattern in RUN_OUTPUT_PATTERNS:
        for f in out.glob(pattern):
            f.unlink(missing_ok=True)


class RunStatus:
    """status.json of a run folder: written at the start (state "running"), rewritten at the end (state
    "completed" or "failed"), atomically. A run killed with `kill -9` leaves "running" with a dead pid."""

    def __init__(self, out_dir: Path, **info: Any) -> None:
        self.path = Path(out_dir) / "status.json"
        self.data: dict[str, Any] = {
            "state": "running",
            "completed": False,
            "started": _now(),
            "ended": None,
            "pid": os.getpid(),
            "host": socket.gethostname(),
            "argv": list(sys.argv),
            **info,
        }
        self._write()

    def _write(self) -> None:
        from perception.jsonio import write_json

        write_json(self.path, self.data)

    def finish(self, state: str, **info: Any) -> None:
        self.data.update(state=state, completed=state == "completed", ended=_now(), **info)
        self._write()


class _StopRequest:
    signal: str | None = None


@contextmanager
def _stop_between_steps() -> Iterator[_StopRequest]:
    """While the loop runs, Ctrl-C and SIGTERM end it between two steps (not inside one), so the records, the
    streamed trace and the video all hold the same whole steps; elsewhere they interrupt as usual."""
    stop = _StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def handler(signum: int, frame: Any) -> None:
        stop.signal = signal.Signals(signum).name

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield stop
    finally:
        for sig, h in previous.items():
            signal.signal(sig, h)


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def _summary(m: dict[str, Any]) -> str:
    def f(key: str, fmt: str) -> str:
        v = m.get(key)
        return "-" if v is None else format(v, fmt)

    return (
        f"{m['scenario']}: {m['steps']} steps, {m['controller']} + {m['perception']}: "
        f"collision {'YES' if m['collision'] else 'no'}, min gap {f('min_gap_m', '.2f')} m, "
        f"interval coverage {f('interval_coverage', '.3f')}, contingency steps {m['contingency_steps']}, "
        f"{f('realtime_factor', '.0f')}x real time"
    )


def execute(
    scenario: Any,
    out_dir: Path,
    *,
    render: bool = True,
    video: bool = False,
    progress: bool = False,
    fail_on_collision: bool = False,
    fcd: bool = False,
    status: RunStatus | None = None,
    all_figures: bool = False,
) -> int:
    """Run the episode and write its outputs (also when it fails midway); returns the exit code.

    The trace streams into `out_dir` while the run goes; SUMO's own files (routes, SSM, collisions, replay FCD,
    run.sumocfg) go there too. `status` (made here when not given) is the run's status.json."""
    from cosim.errors import is_user_error
    from cosim.loop import LoopSettings, build_loop
    from cosim.recording import TraceWriter, VideoWriter, run_metrics, write_run
    from cosim.session import SumoSession

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if status is None:
        status = RunStatus(out_dir, scenario=scenario.name)
    t_start = time.perf_counter()
    records: list[Any] = []
    loop: Any = None
    trace: TraceWriter | None = None
    videos: dict[str, VideoWriter] = {}
    error: str | None = None
    wall_s = 0.0
    ssm: dict[str, dict[str, Any]] = {}
    from cosim.study.traffic import monitor_for, traffic_extra

    # with background traffic: mean speed and flow, as a study episode has them
    traffic = monitor_for(scenario)
    try:
        with SumoSession(scenario, output_dir=out_dir, fcd=fcd) as sim:
            loop = build_loop(scenario, sim, settings=LoopSettings(render=render))
            trace = TraceWriter(out_dir, metadata=_trace_metadata(scenario, loop))
            if video:
                for i, e in enumerate(loop.ego_ids):
                    name = "video.mp4" if i == 0 else f"video_{e}.mp4"
                    videos[e] = VideoWriter(
                        out_dir / name,
                        fps=1.0 / scenario.step_s,
                        range_m=loop.provider.range_m,
                        camera=scenario.camera,
                    )
            from tqdm import tqdm

            bar = tqdm(
                total=loop.n_steps,
                desc=scenario.name,
                unit="step",
                file=sys.stderr,
                disable=not progress,
                mininterval=0.5,
                leave=False,
            )
            t0 = time.perf_counter()
            try:
                with _stop_between_steps() as stop:
                    while not loop.done and stop.signal is None:
                        recs = loop.step()
                        records.extend(recs)
                        trace.add(recs)
                        if traffic is not None:
                            traffic.sample(sim.vehicle_states())
                        if videos and loop.last_frames is not None:
                            left, right = loop.last_frames
                            for i, r in enumerate(recs):
                                videos[r.ego_id].add(left[i], right[i], r)
                        bar.update(1)
                if stop.signal is not None:
                    raise KeyboardInterrupt(stop.signal)
            finally:
                wall_s = time.perf_counter() - t0
                bar.close()
                if trace.rows < len(records):  # an interrupt between the two appends above
                    trace.add(records[trace.rows :])
                for e in loop.ego_ids:
                    try:
                        ssm[e] = {f"ssm_{k}": v for k, v in sim.ssm(e).items()}
                    except Exception:  # noqa: BLE001 - SSM values are extras; a failed read must not lose the run
                        ssm[e] = {}
    except (Exception, KeyboardInterrupt) as exc:  # noqa: BLE001 - record what ran, then report the failure
        error = "interrupted" if isinstance(exc, KeyboardInterrupt) else f"{type(exc).__name__}: {exc}"
        if isinstance(exc, KeyboardInterrupt) and str(exc):
            error = f"interrupted ({exc})"
        (out_dir / "error.log").write_text(traceback.format_exc())
        if loop is None and not isinstance(exc, KeyboardInterrupt):
            # set-up failed (placement, weights, settings): nothing ran, so there is nothing to record
            status.finish(
                "failed", error=error, exit_code=EXIT_BAD_INPUT if isinstance(exc, ValueError) else 1
            )
            print(f"error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT if isinstance(exc, ValueError) or is_user_error(exc) else EXIT_FAILED
    finally:
        for v in videos.values():
            v.close()
    collision = loop.collision if loop is not None else None
    settings = (
        next(iter(loop.controllers.values())).settings if loop is not None and loop.controllers else None
    )
    v_set = getattr(settings, "v_set_mps", None)
    d_s = getattr(settings, "stop_distance_m", None)
    completed = error is None and loop is not None and loop.done
    metrics = run_metrics(
        records,
        step_s=scenario.step_s,
        v_set_mps=v_set,
        wall_s=wall_s,
        collision=collision,
        per_ego_extra=ssm,
        integration=getattr(loop.session, "integration", "euler") if loop is not None else "euler",
        extra={
            **episode_extra(scenario, loop, render=render, completed=completed, error=error, t_start=t_start),
            **traffic_extra(traffic, records, len(loop.ego_ids) if loop is not None else 0),
        },
    )
    try:
        paths = write_run(
            out_dir,
            records,
            metrics,
            title=scenario.name,
            d_s_m=d_s,
            all_figures=all_figures,
            trace=trace,
            trace_metadata={"completed": completed, "end_reason": metrics["end_reason"], "error": error},
        )
    except BaseException as exc:
        status.finish("failed", error=f"writing the results failed: {type(exc).__name__}: {exc}", exit_code=1)
        raise
    interrupted = error is not None and error.startswith("interrupted")
    code = EXIT_INTERRUPTED if interrupted else EXIT_FAILED if error is not None else EXIT_OK
    if error is None and collision is not None and fail_on_collision:
        code = EXIT_COLLISION
    status.finish("completed" if completed else "failed", error=error, exit_code=code, steps=metrics["steps"])
    _say(_summary(metrics))
    _say(f"results: {out_dir}")
    if "figure" in paths:
        _say(f"figure:  {paths['figure']}")
    if videos:
        _say(f"video:   {out_dir / 'video.mp4'}")
    _say(f"replay:  sumo-gui -c {out_dir / 'run.sumocfg'}")
    if error is not None:
        print(
            f"error: run failed at step {len(records) // max(1, metrics['egos_n'])}: {error} "
            f"(partial results written; traceback in {out_dir / 'error.log'})",
            file=sys.stderr,
        )
        return code
    if loop is not None and loop.left_network is not None:
        _say(
            f"ended at t = {loop.left_network['time_s']:.1f} s: {', '.join(loop.left_network['egos'])} "
            "reached the end of the road"
        )
    if collision is not None:
        _say(f"collision at t = {collision['time_s']:.1f} s involving {', '.join(collision['egos'])}")
    return code


def episode_extra(
    scenario: Any, loop: Any, *, render: bool, completed: bool, error: str | None, t_start: float
) -> dict[str, Any]:
    """The metrics of an episode beyond `run_metrics`' (what ran and how it ended): the same keys in
    `cosim run`'s metrics.json and a study episode's result (``loop`` None: the run failed before the loop)."""
    return {
        "scenario": scenario.name,
        "controller": scenario.controller.name,
        "perception": scenario.perception.provider,
        "weather": getattr(scenario.weather, "kind", None),
        "seed": scenario.seed,
        "egos_n": len(loop.ego_ids) if loop is not None else 0,
        "render": render,
        "inference": inference_backend(loop),
        "report_alpha": loop.settings.report_alpha if loop is not None else None,
        "q_report": loop.q_report if loop is not None else None,
        "end_reason": getattr(loop, "end_reason", None) if loop is not None and completed else None,
        "left_network": getattr(loop, "left_network", None) if loop is not None else None,
        "perception_errors": perception_errors(loop),
        "completed": completed,
        "error": error,
        "total_wall_s": time.perf_counter() - t_start,
    }


def inference_backend(loop: Any) -> str | None:
    """What ran the ensemble (`ServedEnsemble.backend`, or ``torch`` eager); None without one."""
    provider = getattr(loop, "provider", None)
    est = getattr(provider, "estimator", None)
    # the ensemble provider only (by its name: its `ensemble` property would load torch on a torch-free start)
    if est is None or getattr(provider, "name", None) != "ensemble":
        return None
    backend = getattr(est, "backend", None)
    return backend if isinstance(backend, str) else "torch"


def perception_errors(loop: Any) -> dict[str, Any] | None:
    """Steps at which perception raised (provider or estimator) and the first message, when any did."""
    if loop is None:
        return None
    n_est = int(getattr(loop.provider, "errors", 0))
    if not (loop.provider_errors or n_est):
        return None
    return {
        "provider_steps": loop.provider_errors,
        "estimator_steps": n_est,
        "first": getattr(loop.provider, "first_error", None),
    }


def _trace_metadata(scenario: Any, loop: Any) -> dict[str, Any]:
    """What a reader of trace.parquet needs to interpret it: the controller's settings (d_s, time gap, horizon,
    limits), the steps, the reported interval's level and quantile, the scenario's identity."""
    ctrl = next(iter(loop.controllers.values()))
    st = ctrl.settings
    return {
        "scenario": scenario.name,
        "scenario_file": str(scenario.path),
        "controller": scenario.controller.name,
        "perception": scenario.perception.provider,
        "weather": getattr(scenario.weather, "kind", None),
        "seed": scenario.seed,
        "step_s": scenario.step_s,
        "duration_s": scenario.duration_s,
        "lag_s": scenario.perception.lag_s,
        "ego_ids": list(loop.ego_ids),
        "stop_distance_m": st.stop_distance_m,
        "time_gap_s": st.time_gap_s,
        "horizon_steps": st.horizon_steps,
        "mpc_dt_s": st.dt_s,
        "a_min_mps2": st.a_min_mps2,
        "a_max_mps2": st.a_max_mps2,
        "v_min_mps": st.v_min_mps,
        "v_max_mps": st.v_max_mps,
        "v_set_mps": st.v_set_mps,
        "report_alpha": loop.settings.report_alpha,
        "q_report": loop.q_report,
        "range_m": loop.provider.range_m,
        "controller_settings": {
            k: v
            for k, v in dataclasses.asdict(st).items()
            if isinstance(v, int | float | str | bool | type(None))
        },
    }
