"""Run a study: enumerate episodes, skip the finished ones, run the rest on an executor, write the outputs.

The study folder::

    study.json                     the study's name and fingerprint (another study file is refused here)
    episodes/<id>/scenario.toml    the resolved scenario: `cosim run` reruns the episode alone
    episodes/<id>/episode.json     its factors and axis values
    episodes/<id>/result.json      written atomically by the worker when the episode ends (ok or failed)
    results.parquet, summary.json, report.md, figures/

A finished episode is one with a result.json; rerunning the same command (or --resume) runs only the others and
starts no worker when there are none. kill -9 of the whole study loses at most the episodes in flight.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cosim.study import STUDY_FILE
from cosim.study.episode import RESULT_FILE, Task
from cosim.study.executors import Executor
from cosim.study.results import FACTOR_COLUMNS, RESULTS_FILE, episode_rows, shown_path, write_table
from cosim.study.samplers import make_sampler
from cosim.study.spec import EpisodeSpec, Factors, StudyError, StudySpec
from perception.jsonio import write_json

SUMMARY_FILE = "summary.json"
SAMPLER_FILE = "sampler.json"


@dataclass
class StudyOutcome:
    out_dir: Path
    episodes: int
    ran: int
    failed: int
    wall_s: float
    rows: list[dict[str, Any]] = field(default_factory=list)
    sampler: dict[str, Any] = field(default_factory=dict)
    refused: int = 0
    """cross_entropy: points the scenario refused (recorded with status ``refused``, not run)."""


FAILED_RESULT_FILE = "result.failed.json"
"""An episode's earlier failed result, kept when `--retry-failed` runs it again (the next ones: result.failed.2.json,
result.failed.3.json, ...: every failure stays on record)."""


def _failed_record(ep_dir: Path) -> Path:
    """The first free name for a failed result that `--retry-failed` replaces."""
    p, k = ep_dir / FAILED_RESULT_FILE, 1
    while p.exists():
        k += 1
        p = ep_dir / f"result.failed.{k}.json"
    return p


def _read_result(ep_dir: Path) -> dict[str, Any] | None:
    try:
        return dict(json.loads((ep_dir / RESULT_FILE).read_text()))
    except (OSError, ValueError):
        return None  # absent, or torn by a kill before os.replace (cannot happen, but then: run it again)


def _check_folder(spec: StudySpec, out: Path, create: bool = True) -> None:
    """Refuse a folder that holds another study (StudyError); claim a fresh one (study.json) when `create`."""
    p = out / STUDY_FILE
    mine = {"name": spec.name, "fingerprint": spec.fingerprint(), "study_file": str(spec.path)}
    if p.exists():
        try:
            theirs = json.loads(p.read_text())
        except ValueError:
            theirs = {}
        if theirs.get("fingerprint") != mine["fingerprint"]:
            same_file = theirs.get("study_file") == mine["study_file"]
            what = (
                "another study (this study file before it or its base scenario changed)"
                if same_file
                else f"another study ({theirs.get('study_file', '?')})"
            )
            raise StudyError(
                f"{spec.shown or spec.path}: --out {out} holds {what}, fingerprint {theirs.get('fingerprint')}: "
                f"choose a fresh folder (got {mine['fingerprint']})"
            )
        return
    if create:
        out.mkdir(parents=True, exist_ok=True)
        write_json(p, mine)


class _Progress:
    def __init__(self, total: int, done: int, enabled: bool) -> None:
        from tqdm import tqdm

        self.failures = 0
        self.bar = tqdm(
            total=total,
            initial=done,
            desc="episodes",
            unit="ep",
            file=sys.stderr,
            disable=not enabled,
            mininterval=0.5,
            smoothing=0.1,
        )
        self.bar.set_postfix(failures=0)

    def update(self, ok: bool) -> None:
        if not ok:
            self.failures += 1
            self.bar.set_postfix(failures=self.failures)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def run_study(
    spec: StudySpec,
    out: Path,
    *,
    workers: int,
    engine: str = "local",
    address: str | None = None,
    progress: bool = True,
    report: bool = True,
    executor: Executor | None = None,
    retry_failed: bool = False,
) -> StudyOutcome:
    """Run (or finish) a study in `out`; returns the outcome. Raises StudyError for a bad point or folder.

    `retry_failed`: episodes recorded as failed (an exception, a worker that died for good) are run again, their
    old result kept as `result.failed.json`; otherwise a recorded failure is a result and is never rerun. A
    cross-entropy search's later rounds then follow the new results.

    `executor`: one already started (e.g. `LocalPool.prestart`, so that its workers start while the study file
    is read); it is closed here. Otherwise one is made from `engine`, `workers` and `address` when the first
    unfinished episode is found.
    """
    from cosim.study.executors import default_workers, make_executor

    t0 = time.perf_counter()
    out = Path(out)
    checked = False  # the folder is claimed (study.json) once the first batch's points are known to be valid
    combos = spec.combinations()
    axis_keys = [a.key for a in spec.axes]
    samplers = {c: make_sampler(spec.axes, spec.sampler) for c in combos}
    budget = spec.sampler.samples if spec.sampler.kind == "cross_entropy" else None
    order: list[EpisodeSpec] = []
    listed: set[str] = set()
    results: dict[str, dict[str, Any]] = {}
    ran = failed = 0
    prewarmed = False
    bar: _Progress | None = None
    # a prestarted pool's workers are still starting (the fork server imports the episode's modules): this
    # process waits for them meanwhile, with a core to spare
    spare = engine != "local" or workers < default_workers() or executor is not None

    def prewarm_when_free(left: int) -> None:
        # the report's imports run on a core no worker needs: at once when the local workers leave one free, run
        # elsewhere or are still starting, otherwise once fewer episodes are left than workers (the tail)
        nonlocal prewarmed
        if report and not prewarmed and (spare or left < workers):
            _prewarm_report_imports()
            prewarmed = True

    try:
        while True:
            batch: list[tuple[Factors, list[dict[str, float]], list[EpisodeSpec]]] = []
            for c in combos:
                points = samplers[c].ask()
                if points:
                    batch.append((c, points, [_episode_or_refused(spec, c, p) for p in points]))
            if not batch:
                break
            if not checked:
                # after the points validated: a study refused for a bad point leaves no study.json behind,
                # which would refuse the corrected study file in the same --out
                _check_folder(spec, out)
                checked = True
            tasks: list[Task] = []
            for _, _, eps in batch:
                for ep in eps:
                    if ep.id in listed:
                        # the same resolved scenario again (a random draw of a list value, integer levels that
                        # round alike): one deterministic episode, run once and one row, not one per draw
                        continue
                    listed.add(ep.id)
                    order.append(ep)
                    if ep.refused is not None:  # nothing to run: the point's outcome is the scenario's error
                        results[ep.id] = {"status": "refused", "error": ep.refused}
                        continue
                    d = out / "episodes" / ep.id
                    r = _read_result(d)
                    if r is not None and retry_failed and r.get("status") == "failed":
                        os.replace(d / RESULT_FILE, _failed_record(d))  # the record of the failure stays
                        r = None
                    if r is not None:
                        results[ep.id] = r
                        continue
                    d.mkdir(parents=True, exist_ok=True)
                    if not (d / "scenario.toml").exists():
                        _write_text_atomic(d / "scenario.toml", ep.scenario_toml)
                    write_json(d / "episode.json", _episode_row(ep, axis_keys))
                    tasks.append(Task(ep.id, str(d / "scenario.toml"), str(d), render=spec.render))
            if bar is None:
                total = budget * len(combos) if budget is not None else len(order)
                bar = _Progress(total, len(order) - len(tasks), progress and bool(tasks))
            if tasks:
                if executor is None:  # started only when something is left to run
                    executor = make_executor(engine, workers, address)
                left = len(tasks)
                prewarm_when_free(left)

                def on_done(task: Task, result: dict[str, Any], progress_bar: _Progress = bar) -> None:
                    nonlocal ran, failed, left
                    left -= 1
                    prewarm_when_free(left)
                    results[task.episode_id] = result
                    d = Path(task.out_dir)
                    if not (d / RESULT_FILE).exists():  # a worker that died for good writes nothing itself
                        write_json(d / RESULT_FILE, result)
                    ran += 1
                    ok = result.get("status") == "ok"
                    failed += not ok
                    progress_bar.update(ok)

                executor.run(tasks, on_done)
            for c, points, eps in batch:
                samplers[c].tell(points, [_robustness(spec, ep, results.get(ep.id)) for ep in eps])
    finally:
        if bar is not None:
            bar.close()
        if executor is not None:
            executor.close(wait=False)  # the workers exit while the report is written
    if not checked:
        _check_folder(spec, out)
    rows = [
        row
        for ep in order
        for row in episode_rows(
            _episode_row(ep, axis_keys), results.get(ep.id), robustness_spec=spec.sampler.robustness
        )
    ]
    sampler_info = {c.key(): s.summary() for c, s in samplers.items() if s.summary()}
    refused = sum(ep.refused is not None for ep in order)
    outcome = StudyOutcome(
        out, len(order), ran, failed, time.perf_counter() - t0, rows, sampler_info, refused=refused
    )
    if ran or not (out / RESULTS_FILE).exists() or not (out / "report.md").exists():
        write_table(out / RESULTS_FILE, rows, study_meta(spec))
        if sampler_info:
            write_json(out / SAMPLER_FILE, sampler_info)
        if report:
            from cosim.study.report import write_report

            write_report(out, rows, study_meta(spec), sampler_info)
    return outcome


def _prewarm_report_imports() -> None:
    """Import what the report needs (matplotlib and pyarrow: about 0.5 s of CPU) on a thread while the
    workers run the episodes, so that the serial tail after the last episode is only the report's own work. The
    main thread only waits on the workers meanwhile; Python's import lock makes a later import wait for this one
    instead of doing it twice. The thread runs at the process's own priority: niced, it held the import lock
    while starved by any other busy process, and the report waited seconds for it (priority inversion, measured:
    a 0.4 s report took 4.7 s on a loaded machine)."""
    import threading

    def work() -> None:
        try:
            import matplotlib.backends.backend_agg  # noqa: F401 - what `Figure.savefig` draws PNGs with
            import matplotlib.figure  # noqa: F401
            import pyarrow.parquet  # noqa: F401
        except Exception:  # noqa: BLE001 - a failed prewarm only means the report imports them itself
            pass

    threading.Thread(target=work, name="report-imports", daemon=True).start()


def study_meta(spec: StudySpec) -> dict[str, Any]:
    return {
        "name": spec.name,
        "description": spec.description,
        "study_file": shown_path(spec.path),
        "scenario": shown_path(spec.scenario),
        "axes": [a.key for a in spec.axes],
        "factors": list(FACTOR_COLUMNS),
        "sampler": spec.sampler.__dict__,
        "fingerprint": spec.fingerprint(),
        "report_alpha": 0.1,
        "render": spec.render,  # the rerun command of report.md's worst episodes says --no-render when false
    }


def _episode_or_refused(spec: StudySpec, c: Factors, point: dict[str, float]) -> EpisodeSpec:
    """The point's episode; for cross_entropy a point the scenario refuses is a recorded outcome instead (its
    axes are each checked alone up front, but a combination can still be refused, e.g. a deceleration above
    lead.max_decel_mps2, and a search must not die halfway). The fixed designs build every point before
    anything runs, so there a refused point still refuses the study (exit 2)."""
    if spec.sampler.kind != "cross_entropy":
        return spec.episode(c, point)
    try:
        return spec.episode(c, point)
    except StudyError as exc:
        return spec.refused_episode(c, point, str(exc))


def _episode_row(ep: EpisodeSpec, axes: Sequence[str] = ()) -> dict[str, Any]:
    row = ep.row(axes)
    row["scenario_file"] = f"episodes/{ep.id}/scenario.toml" if ep.refused is None else None
    row["d_s_m"] = ep.d_s_m
    return row


def _robustness(spec: StudySpec, ep: EpisodeSpec, result: dict[str, Any] | None) -> float:
    from cosim.study.results import robustness

    r = robustness((result or {}).get("metrics"), ep.d_s_m, spec.sampler.robustness)
    return math.inf if math.isnan(r) else r  # an episode that raised tells the search nothing


def _write_text_atomic(path: Path, text: str) -> None:

    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def describe_study(spec: StudySpec, out: Path | None = None) -> list[str]:
    """What `cosim study --dry-run` prints: the design and its episode count, after resolving and validating the
    scenario of every episode a fixed design will run (a cross_entropy search: of its first round, the others
    depend on the results). Raises StudyError like a run would, for a point the scenario refuses. With `out`, the
    episodes already finished there (a resume preview)."""
    combos = spec.combinations()
    factors = (
        ("controllers", spec.controllers),
        ("perceptions", spec.perceptions),
        ("weathers", spec.weathers),
        ("seeds", tuple(str(s) for s in spec.seeds)),
    )
    cells = " x ".join(f"{len(v)} {n}" for n, v in factors)
    lines = [f"{spec.name}: {spec.description}" if spec.description else spec.name]
    for n, v in factors:
        lines.append(f"  {n}: {', '.join(v)}")
    for a in spec.axes:
        vals = (
            ", ".join(f"{v:g}" for v in a.values)
            if a.values
            else f"range [{a.low:g}, {a.high:g}]"
            + (f", {a.levels} levels" if spec.sampler.kind == "grid" else "")
        )
        lines.append(f"  axis {a.key}: {vals}{' (integer)' if a.integer else ''}")
    kind = spec.sampler.kind
    if kind == "cross_entropy":
        # as the run does: a point the scenario refuses is a recorded outcome, not a refused study
        first = [
            _episode_or_refused(spec, c, p)
            for c in combos
            for p in make_sampler(spec.axes, spec.sampler).ask()
        ]
        budget = spec.sampler.samples * len(combos)
        refused = sum(ep.refused is not None for ep in first)
        lines.append(
            f"  sampler cross_entropy: up to {budget} episodes ({spec.sampler.samples} per factor combination x "
            f"{len(combos)} combinations = {cells}), rounds of {spec.sampler.batch}; "
            + (
                f"of the {len(first)} points of the first round {len(first) - refused} resolve to valid "
                f"scenarios and {refused} are refused by the scenario (recorded as refused, not run)"
                if refused
                else f"the {len(first)} points of the first round resolve to valid scenarios"
            )
            + " (the later rounds depend on the results)"
        )
        episodes = [ep for ep in first if ep.refused is None]
    else:
        every = episodes_of(spec)
        episodes = list({ep.id: ep for ep in every}.values())  # points alike run once
        per = len(every) // len(combos)
        lines.append(
            f"  sampler {kind}: {len(episodes)} episodes = {len(combos)} factor combinations ({cells}) x {per} points"
            + (f" ({len(every) - len(episodes)} alike, run once)" if len(every) > len(episodes) else "")
        )
    base = spec.base.get("duration_s", 30.0)
    timed = " (an axis sets the duration)" if any(a.key == "duration_s" for a in spec.axes) else ""
    lines.append(
        f"  base scenario: {shown_path(spec.scenario)} (duration {base:g} s{timed}); every scenario is valid"
    )
    if out is not None:
        _check_folder(spec, out, create=False)  # a folder of another study: the run would refuse it, so do we
        found = [_read_result(out / "episodes" / ep.id) for ep in episodes]
        done = sum(r is not None for r in found)
        failed = sum(r is not None and r.get("status") == "failed" for r in found)
        lines.append(
            f"  in {out}: {done} of these {len(episodes)} episodes already finished (a rerun skips them)"
            + (f"; {failed} of them failed (--retry-failed runs those again)" if failed else "")
        )
    lines.append("nothing was run (--dry-run)")
    return lines


def episodes_of(spec: StudySpec) -> Sequence[EpisodeSpec]:
    """The episodes of a fixed design (grid / random / sobol), without running anything."""
    if spec.sampler.kind == "cross_entropy":
        raise ValueError("a cross_entropy study's episodes depend on its results")
    return [
        spec.episode(c, p) for c in spec.combinations() for p in make_sampler(spec.axes, spec.sampler).ask()
    ]
