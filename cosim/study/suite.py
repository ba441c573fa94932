"""Regression suites (`cosim regress`): cases (scenario x controller x perception x seed) against stored references.

A suite file (TOML)::

    name = "regression"
    [tolerances]                       # |now - ref| <= abs + rel |ref| per metric; `default` for the others
    default = { abs = 1e-6, rel = 1e-6 }
    min_gap_m = { abs = 0.05, rel = 0.01 }
    [[case]]
    scenario = "../*.toml"             # a file or a glob, relative to the suite file
    controllers = ["default", "sumo_acc"]   # "default": the scenario's own
    perceptions = ["default"]
    seeds = []                         # empty: the scenario's seed
    duration_s = 8.0                   # optional: cut the scenario short (kept fast enough for make test)
    backend = "onnx"                   # optional: perception.backend for the ensemble cases (see below)
    exclude = ["../platoon50.toml"]    # optional: files (or globs) the scenario glob leaves out
    tolerances = { min_gap_m = { abs = 0.2 } }   # optional: this entry's cases' own, over the suite's
    per_ego = false                    # optional: compare only the aggregate metrics, not egos.<id>.* (true)

References live beside it in ``<stem>.reference.json``: case id -> metric -> value. Timing metrics (wall times,
real-time factor, medians of milliseconds or microseconds) are never compared. A metric that is null in both is
equal; null in one only is a difference.
"""

from __future__ import annotations

import dataclasses
import functools
import glob
import json
import math
import sys
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - python 3.10 ships no tomllib
    import tomli as tomllib

SUITE_KEYS = ("name", "description", "tolerances", "case")
CASE_KEYS = (
    "scenario",
    "controllers",
    "perceptions",
    "seeds",
    "duration_s",
    "render",
    "backend",
    "exclude",
    "tolerances",
    "per_ego",
)
TIMING_SUFFIXES = ("_ms", "_us", "_ms_median", "_us_median", "wall_s")
TIMING_METRICS = frozenset({"wall_s", "total_wall_s", "realtime_factor", "episode_wall_s"})
NOT_COMPARED = frozenset({"error", "render", "scenario", "inference"})
"""Context, not results: `inference` names the engine and precision, which depend on the CPU (bf16 or fp32)."""


class SuiteError(ValueError):
    """A suite file is invalid; the message names the file and the key."""


@dataclass(frozen=True)
class Tolerance:
    abs: float
    rel: float

    def ok(self, ref: Any, now: Any) -> bool:
        if ref is None or now is None:
            return ref is None and now is None
        if isinstance(ref, bool) or isinstance(now, bool) or isinstance(ref, str) or isinstance(now, str):
            return ref == now
        r, n = float(ref), float(now)
        if math.isinf(r) or math.isinf(n):
            return r == n
        return abs(n - r) <= self.abs + self.rel * abs(r)


@dataclass(frozen=True)
class Case:
    id: str
    scenario: Path
    controller: str | None
    perception: str | None
    seed: int | None
    duration_s: float | None
    render: bool
    backend: str | None = None
    """perception.backend for the case (None: the scenario's)."""
    tolerances: Mapping[str, Tolerance] = dataclasses.field(default_factory=dict)
    """The case's own tolerances, over the suite's (a chaotic case, e.g. a long string of equipped cars)."""
    per_ego: bool = True
    """Whether the per-ego breakdowns (``egos.<id>.<metric>``) are compared and stored, or only the aggregates."""


@dataclass(frozen=True)
class Suite:
    name: str
    path: Path
    tolerances: Mapping[str, Tolerance]
    cases: tuple[Case, ...]

    @property
    def reference_path(self) -> Path:
        return self.path.with_name(f"{self.path.stem}.reference.json")

    def tolerance(self, metric: str, case: str | None = None) -> Tolerance:
        """The metric's tolerance in `case` (its id; None: the suite's own): the case's tolerances first, then
        the suite's; a per-ego breakdown ``egos.<id>.<metric>`` takes its metric's unless the breakdown itself
        is named."""
        own = self.by_id.get(case) if case is not None else None
        for table in (own.tolerances if own is not None else {}, self.tolerances):
            for name in (metric, _metric_of(metric)):
                if name in table:
                    return table[name]
        return self.tolerances["default"]

    @functools.cached_property
    def by_id(self) -> dict[str, Case]:
        """The cases by id."""
        return {c.id: c for c in self.cases}


def is_timing(metric: str) -> bool:
    return (
        metric in TIMING_METRICS
        or metric.endswith(TIMING_SUFFIXES)
        or _metric_of(metric) in _timing_metrics()  # e.g. control_us_p99: no timing suffix
    )


@functools.cache
def _timing_metrics() -> frozenset[str]:
    from cosim.metrics import METRICS

    return frozenset(m.name for m in METRICS.values() if m.kind == "timing")


def _flat_tolerances(raw: Mapping[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    """[tolerances] under dotted metric names: TOML reads an unquoted `egos.ego1.min_gap_m = { abs = 0.05 }` as
    nested tables, so a table with neither abs nor rel is a level of the name (it was refused as a bad
    tolerance of `egos`); one with either is a tolerance."""
    out: list[tuple[str, Any]] = []
    for k, v in raw.items():
        name = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, Mapping) and v and not ({"abs", "rel"} & set(v)):
            out.extend(_flat_tolerances(v, name))
        else:
            out.append((name, v))
    return out


def load_suite(path: str | Path) -> Suite:
    where = str(path)
    p = Path(path)
    if not p.is_file():
        raise SuiteError(f"{where}: no such suite file")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8-sig"))
    except tomllib.TOMLDecodeError as exc:
        raise SuiteError(f"{where}: invalid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise SuiteError(f"{where}: invalid TOML: not UTF-8 text ({exc})") from None
    p = p.resolve()

    def fail(key: str, what: str, got: object) -> SuiteError:
        return SuiteError(f"{where}: {key} {what} (got {got!r})")

    if "case" not in data and "network" in data:  # it read "unknown key 'duration_s'"
        raise SuiteError(f"{where}: is a scenario file, not a suite file (`cosim run {where}` runs it)")
    if "case" not in data and isinstance(data.get("scenario"), str):
        raise SuiteError(f"{where}: is a study file, not a suite file (`cosim study {where}` runs it)")
    for k in data:
        if k not in SUITE_KEYS:
            raise SuiteError(f"{where}: unknown key '{k}' (valid: {', '.join(SUITE_KEYS)})")
    name = data.get("name", p.stem)
    if not isinstance(name, str):
        raise fail("name", "must be a string", name)

    def read_tolerances(raw: Any, where_key: str, default_ok: bool = True) -> dict[str, Tolerance]:
        if not isinstance(raw, Mapping):
            raise fail(where_key, "must be a table", raw)
        out: dict[str, Tolerance] = {}
        for metric, t in _flat_tolerances(raw):
            key = f"{where_key}.{metric}"
            if metric in out:  # TOML reads "a.b" and a.b as two keys; the later silently replaced the earlier
                raise fail(key, "is given twice (quoted and as dotted keys)", t)
            if not isinstance(t, Mapping) or set(t) - {"abs", "rel"} or not t:
                raise fail(key, "must be a table { abs = ..., rel = ... }", t)
            vals = {}
            for part in ("abs", "rel"):
                v = t.get(part, 0.0)
                if isinstance(v, bool) or not isinstance(v, int | float) or not 0 <= v < math.inf:
                    raise fail(f"{key}.{part}", "must be a number >= 0", v)
                vals[part] = float(v)
            if is_timing(metric):
                raise fail(key, "is a timing metric: timing metrics are never compared", metric)
            if metric == "default" and not default_ok:
                raise fail(
                    key,
                    "is the suite's own ([tolerances] default): an entry's tolerances name metrics",
                    t,
                )
            if not (metric == "default" and default_ok) and not _is_known_metric(metric):
                # a misspelt name would silently leave the metric it meant at the default tolerance
                raise fail(
                    key,
                    "names no metric of `cosim run` (docs/metrics.md; per ego: egos.<id>.<metric>)",
                    metric,
                )
            never = _never_compared(metric)
            if never:
                # accepted before: `egos = { abs = 0.1 }` (read as "every per-ego metric") loosened nothing
                raise fail(
                    key, f"is never compared by a suite ({never}): a tolerance on it would do nothing", metric
                )
            out[metric] = Tolerance(vals["abs"], vals["rel"])
        return out

    tolerances: dict[str, Tolerance] = {
        "default": Tolerance(1e-6, 1e-6),
        **read_tolerances(data.get("tolerances", {}), "tolerances"),
    }
    cases_raw = data.get("case")
    if not isinstance(cases_raw, list) or not cases_raw:
        raise fail("case", "must be one or more [[case]] tables", cases_raw)
    from cosim.scenario import ScenarioError, controllers, load_scenario, providers

    CONTROLLERS, PROVIDERS = controllers().names(), providers().names()
    BACKENDS = _backends()

    cases: dict[str, Case] = {}
    where_case: dict[str, str] = {}
    for i, c in enumerate(cases_raw):
        ck = f"case[{i}]"
        if not isinstance(c, Mapping):
            raise fail(ck, "must be a table", c)
        for k in c:
            if k not in CASE_KEYS:
                raise SuiteError(f"{where}: unknown key '{ck}.{k}' (valid: {', '.join(CASE_KEYS)})")
        pattern = c.get("scenario")
        if not isinstance(pattern, str):
            raise fail(f"{ck}.scenario", "must be a scenario file or glob (string)", pattern)
        full = str(Path(pattern) if Path(pattern).is_absolute() else p.parent / pattern)
        files = sorted(Path(f).resolve() for f in glob.glob(full))
        if not files:
            raise fail(f"{ck}.scenario", "matches no file", pattern)
        exclude = c.get("exclude", [])
        if not isinstance(exclude, list) or not all(isinstance(x, str) for x in exclude):
            raise fail(f"{ck}.exclude", "must be a list of scenario files or globs (strings)", exclude)
        for j, x in enumerate(exclude):
            gone = {
                Path(f).resolve() for f in glob.glob(str(Path(x) if Path(x).is_absolute() else p.parent / x))
            }
            if not gone:
                # a misspelt or stale name would silently put the case it meant to leave out back in the suite
                raise fail(f"{ck}.exclude[{j}]", "matches no file", x)
            files = [f for f in files if f not in gone]
        if not files:
            raise fail(f"{ck}.exclude", f"leaves none of the files of scenario {pattern!r}", exclude)
        case_tol = read_tolerances(c.get("tolerances", {}), f"{ck}.tolerances", default_ok=False)
        per_ego = c.get("per_ego", True)
        if not isinstance(per_ego, bool):
            raise fail(f"{ck}.per_ego", "must be true or false", per_ego)

        def names(
            key: str, choices: Sequence[str], ck: str = ck, c: Mapping[str, Any] = c
        ) -> list[str | None]:
            v = c.get(key, ["default"])
            if not isinstance(v, list) or not v:
                raise fail(f"{ck}.{key}", "must be a non-empty list of names", v)
            for j, x in enumerate(v):
                if x != "default" and x not in choices:
                    raise fail(f"{ck}.{key}[{j}]", f"must be default or one of {', '.join(choices)}", x)
            return [None if x == "default" else x for x in v]

        ctrls = names("controllers", CONTROLLERS)
        percs = names("perceptions", PROVIDERS)
        seeds = c.get("seeds", [])
        if not isinstance(seeds, list) or any(
            isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 2**31 for s in seeds
        ):  # 2^31 and above: SUMO refused its --seed inside the case (exit 1, as if the code had regressed)
            raise fail(f"{ck}.seeds", "must be a list of integers in [0, 2147483647]", seeds)
        dur = c.get("duration_s")
        if dur is not None and (isinstance(dur, bool) or not isinstance(dur, int | float) or not dur > 0):
            raise fail(f"{ck}.duration_s", "must be a number > 0", dur)
        render = c.get("render", True)
        if not isinstance(render, bool):
            raise fail(f"{ck}.render", "must be true or false", render)
        backend = c.get("backend")
        if backend is not None and backend not in BACKENDS:
            raise fail(f"{ck}.backend", f"must be one of {', '.join(BACKENDS)}", backend)
        ego_ids: list[str] = []  # the egos whose per-ego breakdowns this entry stores (scenarios of 2+ egos)
        # the entry's longest scenario (duration, file): a duration_s beyond it cuts nothing
        longest: tuple[float, str] = (0.0, "")
        for f in files:
            try:
                s = load_scenario(f)
            except ScenarioError as exc:
                raise SuiteError(f"{where}: {ck}.scenario: {exc}") from None
            if len(s.egos) > 1:
                ego_ids.extend(e.id for e in s.egos if e.id not in ego_ids)
            longest = max(longest, (s.duration_s, f.name))
            if dur is not None and abs(dur / s.step_s - round(dur / s.step_s)) > 1e-6 * max(
                1.0, dur / s.step_s
            ):
                raise fail(
                    f"{ck}.duration_s", f"must be a whole number of steps, step_s = {s.step_s:g} s", dur
                )
            for ctrl in ctrls:
                for perc in percs:
                    if not render and (perc or s.perception.provider) == "ensemble":
                        # refused here as a study refuses it: the case would only fail once it ran
                        raise fail(
                            f"{ck}.render",
                            f"must be true when the perception is 'ensemble' (it needs the images; {f.name})",
                            render,
                        )
                    for seed in seeds or [None]:
                        cid = (
                            f"{f.stem}/{ctrl or s.controller.name}/{perc or s.perception.provider}/"
                            f"seed{seed if seed is not None else s.seed}"
                        )
                        case = Case(
                            cid,
                            f,
                            ctrl,
                            perc,
                            seed,
                            float(dur) if dur is not None else None,
                            render,
                            backend,
                            case_tol,
                            per_ego,
                        )
                        if cid in cases:
                            prev = cases[cid]
                            if dataclasses.replace(prev, controller=ctrl, perception=perc, seed=seed) == case:
                                continue  # two globs that meet, or "default" naming a listed one: one case
                            # another file with the same stem, or the same one cut or rendered otherwise: one
                            # of them would silently replace the other's reference
                            differ = ", ".join(
                                f.name
                                for f in dataclasses.fields(Case)
                                if f.name not in ("id", "controller", "perception", "seed")
                                and getattr(prev, f.name) != getattr(case, f.name)
                            )
                            raise fail(
                                f"{ck}.scenario",
                                f"gives case id {cid!r} again, differently from {where_case[cid]} "
                                f"({cases[cid].scenario}; differing: {differ}): case ids (<scenario stem>/"
                                "<controller>/<perception>/seed<N>) must be unique",
                                pattern,
                            )
                        cases[cid] = case
                        where_case[cid] = ck
        if dur is not None and files and dur > longest[0]:
            # it only cuts scenarios short: longer than every scenario of the entry, it would silently change nothing
            raise fail(
                f"{ck}.duration_s",
                f"is longer than {'the' if len(files) == 1 else 'every'} scenario's duration_s "
                f"({longest[0]:g} s, {longest[1]}): it only cuts a scenario short",
                dur,
            )
        for metric in case_tol:
            # a per-ego tolerance that no case of the entry stores would silently do nothing
            if not metric.startswith("egos.") or metric == _metric_of(metric):
                continue
            ego = metric[len("egos.") : -len(_metric_of(metric)) - 1]
            if not per_ego:
                raise fail(
                    f"{ck}.tolerances.{metric}",
                    "is a per-ego breakdown, and this entry has per_ego = false (only the aggregates are compared)",
                    metric,
                )
            if ego not in ego_ids:
                egos = ", ".join(ego_ids[:8]) + (", ..." if len(ego_ids) > 8 else "")
                raise fail(
                    f"{ck}.tolerances.{metric}",
                    f"names no ego '{ego}' of this entry's scenarios with several egos (per-ego breakdowns are "
                    f"stored for those only: {egos or 'none here'})",
                    metric,
                )
    return Suite(name=name, path=p, tolerances=tolerances, cases=tuple(cases.values()))


def _backends() -> tuple[str, ...]:
    """The values of a scenario's perception.backend (its schema's choices)."""
    from cosim.scenario import PerceptionSpec

    f = next(f for f in dataclasses.fields(PerceptionSpec) if f.name == "backend")
    return tuple(f.metadata["choices"])


def _metric_of(name: str) -> str:
    """The metric of a reference key: ``egos.<id>.<metric>`` (a per-ego breakdown) -> ``<metric>``."""
    return name.rsplit(".", 1)[-1] if name.startswith("egos.") and name.count(".") >= 2 else name


def _is_known_metric(metric: str) -> bool:
    from cosim.metrics import METRICS  # the traffic-scale keys of cosim.study.traffic included

    return _metric_of(metric) in METRICS


def _never_compared(metric: str) -> str | None:
    """Why a known metric name is never compared by a suite (a tolerance on it is a no-op), else None."""
    from cosim.metrics import METRICS

    name = _metric_of(metric)
    m = METRICS.get(name)
    if name in NOT_COMPARED:
        return "context, not a result"
    if m is not None and m.unit == "mapping":
        return "a mapping; per ego: egos.<id>.<metric>" if name == "egos" else "a mapping, not a number"
    return None


def resolved_case(case: Case) -> Any:
    from cosim.scenario import load_scenario

    s = load_scenario(case.scenario)
    s = s.with_overrides(
        controller=case.controller, perception=case.perception, seed=case.seed, where=str(case.scenario)
    )
    if case.duration_s is not None and case.duration_s < s.duration_s:
        s = dataclasses.replace(s, duration_s=case.duration_s)
    if case.backend is not None:
        s = dataclasses.replace(s, perception=dataclasses.replace(s.perception, backend=case.backend))
    return s


def comparable(metrics: Mapping[str, Any], per_ego: bool = True) -> dict[str, Any]:
    """The metrics a suite compares: scalar, non-timing (per-ego breakdowns flattened as egos.<id>.<metric>,
    unless not `per_ego`)."""
    out: dict[str, Any] = {}

    def add(prefix: str, m: Mapping[str, Any]) -> None:
        for k, v in m.items():
            if k in NOT_COMPARED or is_timing(k):
                continue
            if isinstance(v, bool | int | float | str) or v is None:
                out[prefix + k] = v

    add("", metrics)
    egos = metrics.get("egos") or {}
    if len(egos) > 1 and per_ego:
        for e, m in egos.items():
            add(f"egos.{e}.", m)
    return out


def select_cases(suite: Suite, patterns: Sequence[str]) -> Suite:
    """The suite with only the cases whose id matches one of the shell-style `patterns` (fnmatch: `*`, `?`,
    `[...]`); raises SuiteError for a pattern that matches no case."""
    import fnmatch
    from dataclasses import replace

    if not patterns:
        return suite
    ids = [c.id for c in suite.cases]
    for pat in patterns:
        if not fnmatch.filter(ids, pat):
            shown = ", ".join(ids[:6]) + (", ..." if len(ids) > 6 else "")
            raise SuiteError(f"{suite.path}: --case {pat!r} matches no case (cases: {shown})")
    return replace(
        suite, cases=tuple(c for c in suite.cases if any(fnmatch.fnmatchcase(c.id, p) for p in patterns))
    )


def case_folder(case_id: str) -> str:
    """A case's folder name under `--keep`: its id with '/' as '__' (ids are scenario/controller/perception/seed)."""
    return case_id.replace("/", "__")


def run_suite(
    suite: Suite, workers: int, progress: bool = False, keep: Path | None = None
) -> dict[str, dict[str, Any]]:
    """Run every case (in parallel on the local pool); case id -> comparable metrics (or {'error': ...}).

    `keep`: write each case's resolved scenario and result under ``keep/<case_folder(id)>/`` and leave them
    there (`cosim run` on the scenario reruns the case alone with its trace and figures); otherwise a temporary
    folder is used."""
    from contextlib import nullcontext

    from cosim.scenario import dump_scenario
    from cosim.study.episode import RESULT_FILE, RUNNING_FILE, Task
    from cosim.study.executors import LocalPool

    out: dict[str, dict[str, Any]] = {}
    holder = tempfile.TemporaryDirectory(prefix="cosim-regress-") if keep is None else nullcontext(str(keep))
    with holder as tmp:
        tasks = []
        for case in suite.cases:
            d = Path(tmp) / case_folder(case.id)
            d.mkdir(parents=True, exist_ok=True)
            for stale in (RESULT_FILE, RUNNING_FILE):  # an earlier --keep run's, in the same folder
                (d / stale).unlink(missing_ok=True)
            dump_scenario(resolved_case(case), d / "scenario.toml")
            tasks.append(Task(case.id, str(d / "scenario.toml"), str(d), render=case.render))
        from tqdm import tqdm

        bar = tqdm(
            total=len(tasks), desc="cases", unit="case", file=sys.stderr, disable=not progress, leave=False
        )

        def on_done(task: Task, result: dict[str, Any]) -> None:
            m = result.get("metrics")
            out[task.episode_id] = (
                comparable(m, suite.by_id[task.episode_id].per_ego)
                if m
                else {"error": result.get("error") or "failed"}
            )
            bar.update(1)

        pool = LocalPool(max(1, min(workers, len(tasks))))
        try:
            pool.run(tasks, on_done)
        finally:
            pool.close()
            bar.close()
    return {c.id: out[c.id] for c in suite.cases}


@dataclass(frozen=True)
class Difference:
    case: str
    metric: str
    reference: Any
    now: Any


def compare(
    suite: Suite, reference: Mapping[str, Mapping[str, Any]], now: Mapping[str, Mapping[str, Any]]
) -> list[Difference]:
    diffs: list[Difference] = []
    for case, m in now.items():
        if "error" in m:
            diffs.append(Difference(case, "error", None, m["error"]))
            continue
        ref = reference.get(case)
        if ref is None:
            diffs.append(Difference(case, "(case)", "missing: run --update", "ran"))
            continue
        for metric in sorted(set(ref) | set(m)):
            r, n = ref.get(metric), m.get(metric)
            if metric not in ref or metric not in m:
                # a metric added or removed by a code change is a difference only where it holds a value
                if (r if metric in ref else n) is None:
                    continue
            if not suite.tolerance(metric, case).ok(r, n):
                diffs.append(Difference(case, metric, r, n))
    for case in reference:
        if case not in now:
            diffs.append(Difference(case, "(case)", "present", "not in the suite any more: run --update"))
    return diffs


def write_reference(path: Path, now: Mapping[str, Mapping[str, Any]]) -> None:
    from perception.jsonio import write_json

    write_json(path, {case: dict(sorted(m.items())) for case, m in sorted(now.items())})


def read_reference(path: Path) -> dict[str, dict[str, Any]]:
    try:
        data = json.loads(path.read_text(encoding="utf-8-sig"))  # an editor's byte-order mark is no error
    except FileNotFoundError:
        raise SuiteError(f"{path}: no reference file (create it with --update)") from None
    except ValueError as exc:
        raise SuiteError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(data, dict):
        raise SuiteError(f"{path}: must map case id -> metric -> value (got a JSON {type(data).__name__})")
    for case, metrics in data.items():  # it read "(got dict)" for a bad case inside a good mapping
        if not isinstance(metrics, dict):
            raise SuiteError(f"{path}: {case!r} must map metric -> value (got {metrics!r:.60})")
    return data


def format_table(diffs: Sequence[Difference]) -> str:
    def s(v: Any, metric: str) -> str:
        if isinstance(v, float):
            return f"{v:.6g}"
        if isinstance(v, str) and metric != "(case)":
            return repr(v)  # a metric's string in quotes: a hand-edited "25" against 25 read "25  25"
        return str(v)

    rows = [("case", "metric", "reference", "now")] + [
        (d.case, d.metric, s(d.reference, d.metric), s(d.now, d.metric)) for d in diffs
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows)
