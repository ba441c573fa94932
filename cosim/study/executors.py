"""Executors: run episode tasks in parallel behind one interface (a local process pool, or Ray).

``executor.run(tasks, on_done)`` runs every task and calls ``on_done(task, result)`` in the calling process as each
ends, in completion order. Workers are separate processes (libsumo runs one simulation per process), each with one
torch thread. A worker that dies (killed, out of memory) loses only its episode, which is run again, up to
`max_attempts` times; after that it is recorded as failed.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol

from cosim.study.episode import (
    EPISODE_MODULES,
    RESULT_FILE,
    RUNNING_FILE,
    Task,
    run_task,
    start_worker,
    worker_ready,
)

OnDone = Callable[[Task, dict[str, Any]], None]
ENGINES = ("local", "ray")
MAX_ATTEMPTS = 3


class Executor(Protocol):
    workers: int

    def run(self, tasks: Sequence[Task], on_done: OnDone) -> None: ...

    def close(self, wait: bool = True) -> None: ...


def default_workers() -> int:
    """The core count this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not on Linux
        return max(1, os.cpu_count() or 1)


MAX_LOCAL_WORKERS_PER_CORE = 4
"""A local pool of more than this many workers per core is refused: each holds a SUMO and the episode's imports
(about 150-250 MB), so `--workers 200` on 2 cores started 200 processes for no speed."""


def check_local_workers(workers: int) -> str | None:
    """The error for a local pool size outside [1, MAX_LOCAL_WORKERS_PER_CORE x cores], else None."""
    if workers < 1:
        return f"--workers must be >= 1 (got {workers})"
    cap = MAX_LOCAL_WORKERS_PER_CORE * default_workers()
    if workers > cap:
        return (
            f"--workers must be <= {cap} on this machine ({MAX_LOCAL_WORKERS_PER_CORE} per core; each local worker "
            f"holds a SUMO: more than the cores only queue) (got {workers})"
        )
    return None


def _died(task: Task, why: str) -> dict[str, Any]:
    return {
        "episode_id": task.episode_id,
        "attempt": task.attempt,
        "status": "failed",
        "error": f"worker died {task.attempt} times ({why})",
        "metrics": None,
    }


def _written_result(task: Task) -> dict[str, Any] | None:
    p = Path(task.out_dir) / RESULT_FILE
    try:
        return dict(json.loads(p.read_text()))
    except (OSError, ValueError):
        return None


def _worker_context() -> Any:
    """The workers' start method: a fork server where the platform has one, else spawn.

    The fork server is one fresh, single-threaded process that imports what an episode needs
    (`EPISODE_MODULES`: libsumo, the loop, the renderer, ...; about 0.45 s of CPU) once, while this process
    reads the study, and then forks each worker from that state: the workers start with the imports done,
    instead of each repeating them (two workers on two cores competed with this process for the cores while
    they did). A forked worker inherits no thread and no simulation: the server never runs one. Spawn
    everywhere else (and where the server cannot start)."""
    import multiprocessing as mp

    if "forkserver" not in mp.get_all_start_methods():  # pragma: no cover - not on Linux / macOS
        return mp.get_context("spawn")
    ctx = mp.get_context("forkserver")
    # the preload applies when the server starts (once per process; later calls change nothing)
    ctx.set_forkserver_preload(list(EPISODE_MODULES))
    return ctx


class LocalPool:
    """A process pool of `workers` processes (`_worker_context`); rebuilt when a worker dies, its tasks
    retried."""

    def __init__(self, workers: int, max_attempts: int = MAX_ATTEMPTS) -> None:
        if workers < 1:
            raise ValueError(f"workers must be >= 1 (got {workers})")
        self.workers = workers
        self.max_attempts = max_attempts
        self._pool: Any = None
        self._starting: Any = None  # a prestart's thread, until run / close / abort wait for it
        self._idle = True  # no task in flight: the last `run` returned (or none ran)

    def _start(self) -> Any:
        from concurrent.futures import ProcessPoolExecutor

        os.environ.setdefault("OMP_NUM_THREADS", "1")  # inherited by the workers before torch loads
        # the environment as it is now: a fork server started earlier in this process holds an older one
        return ProcessPoolExecutor(
            self.workers, mp_context=_worker_context(), initializer=start_worker, initargs=(dict(os.environ),)
        )

    def prestart(self) -> None:
        """Start the worker processes now, before any task is known: the caller goes on preparing the study
        meanwhile. The pool starts one process per submit that finds no idle worker, so one no-op task per
        worker starts them all; on a thread, because the first fork waits for the fork server's imports."""
        import threading

        if self._pool is None and self._starting is None:
            ctx = _worker_context()
            if ctx.get_start_method() == "forkserver":
                # the server process now, not when the thread gets the GIL: its imports are the long pole of
                # a study's start (about 0.45 s), so they begin a few ms into the command (measured: 0.2 s
                # earlier than from the thread)
                import multiprocessing.forkserver

                multiprocessing.forkserver.ensure_running()

            def start() -> None:
                pool = self._start()
                for _ in range(self.workers):
                    pool.submit(worker_ready)
                self._pool = pool

            self._starting = threading.Thread(target=start, name="pool-prestart", daemon=True)
            self._starting.start()

    def _started(self) -> None:
        """Wait for a `prestart` in progress (its pool is then `_pool`)."""
        if self._starting is not None:
            self._starting.join()
            self._starting = None

    def run(self, tasks: Sequence[Task], on_done: OnDone) -> None:
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool
        from dataclasses import replace

        self._started()
        self._idle = False
        todo = list(tasks)
        while todo:
            if self._pool is None:
                self._pool = self._start()
            futures = {self._pool.submit(run_task, t): t for t in todo}
            todo = []
            broken = False
            pending = set(futures)
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for f in finished:
                    t = futures[f]
                    try:
                        result = f.result()
                    except BrokenProcessPool as exc:
                        broken = True
                        done = _written_result(t)
                        if done is not None:  # it finished just before another worker died
                            on_done(t, done)
                        elif not (Path(t.out_dir) / RUNNING_FILE).exists():  # never started: no attempt used
                            todo.append(t)
                        elif t.attempt >= self.max_attempts:
                            on_done(t, _died(t, str(exc) or "process pool broken"))
                        else:
                            todo.append(replace(t, attempt=t.attempt + 1))
                        continue
                    except Exception as exc:  # noqa: BLE001 - run_task records its own errors; this is pickling etc.
                        result = {
                            "episode_id": t.episode_id,
                            "attempt": t.attempt,
                            "status": "failed",
                            "error": f"{type(exc).__name__}: {exc}",
                            "metrics": None,
                        }
                    on_done(t, result)
            if broken:
                # every task of a broken pool fails with it: those that never started go again as they were,
                # those that were running (a running.json, no result.json) use up an attempt
                for t in todo:
                    (Path(t.out_dir) / RUNNING_FILE).unlink(missing_ok=True)
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = None
        self._idle = True

    def close(self, wait: bool = True) -> None:
        """Stop the workers; `wait=False` returns at once (they exit while the caller writes the report; the
        interpreter joins them at exit). After a `run` that returned, every worker is idle, its results
        written: `wait=False` then stops them with SIGTERM instead of the pool's shutdown handshake, which
        added about 0.25 s to the study's exit."""
        self._started()
        if self._pool is not None:
            procs = self._processes() if not wait and self._idle else []
            self._pool.shutdown(wait=wait, cancel_futures=True)
            for proc in procs:
                proc.terminate()
            self._pool = None

    def _processes(self) -> list[Any]:
        """The pool's worker processes: the executor's own (it has no public handle); terminating them only
        breaks this pool."""
        return list(getattr(self._pool, "_processes", {}).values())

    def abort(self) -> None:
        """Stop the workers at once, whatever they are doing (a study that never ran: nothing to lose)."""
        self._started()
        if self._pool is not None:
            procs = self._processes()
            for proc in procs:
                proc.terminate()
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None
            # a SIGTERM can be lost (one that lands while a child still runs the parent's handler, before its
            # exec): whoever is still there after a moment gets SIGKILL, which nothing catches
            for proc in procs:
                proc.join(timeout=2.0)
                if proc.is_alive():
                    proc.kill()
                    proc.join(timeout=10.0)


class RayExecutor:
    """Ray tasks (one CPU each): a local instance with `workers` CPUs, or a cluster at `address`."""

    def __init__(self, workers: int, address: str | None = None, max_attempts: int = MAX_ATTEMPTS) -> None:
        try:
            import ray
        except ImportError:
            raise RuntimeError(
                "--engine ray needs Ray: pip install 'conformal-acc[cluster]' (or: pip install ray)"
            ) from None
        self.ray = ray
        self.workers = workers
        self.max_attempts = max_attempts
        self._own = not ray.is_initialized()
        if self._own:
            if address:
                _check_reachable(address)
                # a cluster's workers do not inherit this process's environment: one BLAS thread each, like the
                # local pool's, through the job's runtime environment
                env = {"env_vars": {"OMP_NUM_THREADS": "1"}}
                ray.init(address=address, runtime_env=env, log_to_driver=False)
            else:
                # a local instance's workers inherit the environment; a runtime_env would cost its agent about
                # 1.3 s before the first task (measured)
                os.environ.setdefault("OMP_NUM_THREADS", "1")
                ray.init(
                    num_cpus=workers,
                    include_dashboard=False,
                    log_to_driver=False,
                    configure_logging=False,
                    # Ray nices its workers by 15 so that its own daemons keep priority; on a machine given to
                    # the study that only slows the episodes whenever anything at nice 0 runs (measured: +38 %
                    # per episode next to a quiet driver). The local pool's workers run at the caller's niceness.
                    _system_config={"worker_niceness": 0},
                )
        self._remote = ray.remote(num_cpus=1, max_retries=max_attempts - 1)(run_task)

    def run(self, tasks: Sequence[Task], on_done: OnDone) -> None:
        ray = self.ray
        refs = {self._remote.remote(t): t for t in tasks}
        pending = list(refs)
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for ref in ready:
                t = refs[ref]
                try:
                    result = ray.get(ref)
                except Exception as exc:  # noqa: BLE001 - worker died beyond its retries, or a Ray error
                    result = _died(t, f"{type(exc).__name__}: {str(exc)[:200]}")
                on_done(t, result)

    def close(self, wait: bool = True) -> None:
        if self._own and self.ray.is_initialized():
            self.ray.shutdown()


def _check_reachable(address: str, timeout_s: float = 5.0) -> None:
    """Fail fast on a cluster address nothing listens at: ray.init retries an unreachable GCS for minutes
    (measured: still waiting after 120 s, printing its own connection warnings). `auto`, `local` and addresses
    without a port are left to Ray."""
    import socket

    hostport = address.removeprefix("ray://")
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit():
        return
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise RuntimeError(f"--ray-address {address}: cannot connect to the Ray cluster ({exc})") from None


def make_executor(engine: str, workers: int, address: str | None = None) -> Executor:
    """The executor for `engine` (see ENGINES); raises ValueError for an unknown one or a misplaced address."""
    if engine == "local":
        if address:
            raise ValueError("--ray-address needs --engine ray")
        return LocalPool(workers)
    if engine == "ray":
        return RayExecutor(workers, address)
    raise ValueError(f"unknown engine {engine!r} (valid: {', '.join(ENGINES)})")


def wait_for(predicate: Callable[[], bool], timeout_s: float, poll_s: float = 0.1) -> bool:
    """Poll until predicate() is true (tests and the benchmark)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(poll_s)
    return predicate()
