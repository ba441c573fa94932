"""The results table: one row per episode and ego, written to results.parquet (pyarrow) atomically.

Columns: ``episode_id``, each axis under its dotted key, ``controller``, ``perception``, ``weather``, ``seed``,
``ego_id``, every per-ego metric of metrics.json, ``status`` (ok | failed | refused: a cross_entropy point the
scenario refuses, not run), ``error``, ``scenario_file`` (the resolved scenario, relative to the study folder; none
for a refused point), ``d_s_m``, ``below_ds`` (min gap < d_s), ``robustness`` (the
episode's, pooled over egos: lower = worse, -inf for a collision) and, for coverage, ``interval_covered`` /
``box_covered`` (covered steps) beside ``coverage_steps``. The study's name, axes and factors sit in the table's
schema metadata under ``cosim.study``, so `cosim report` needs nothing but the parquet file.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

RESULTS_FILE = "results.parquet"
META_KEY = b"cosim.study"
FACTOR_COLUMNS = ("controller", "perception", "weather", "seed")


def robustness(metrics: Mapping[str, Any] | None, d_s_m: float, spec: str) -> float:
    """The falsification objective of one episode (pooled over egos); NaN when the episode failed to run."""
    if metrics is None:
        return math.nan
    if metrics.get("collision"):
        return -math.inf
    name, _, tail = spec.partition(" - ")
    name = name.strip()
    v = metrics.get(name)
    if name not in metrics:
        # a per-ego metric only (SUMO's SSM values: ssm_min_ttc_s, ...): pooled over the egos as the worst, the
        # lowest (read as absent, every episode scored inf and the search ran blind)
        per_ego = [m.get(name) for m in (metrics.get("egos") or {}).values()]
        finite = [float(x) for x in per_ego if x is not None]
        v = min(finite) if finite else None
    if v is None:
        return math.inf  # e.g. never closing on anything: nothing to falsify
    return float(v) - (d_s_m if tail.strip() == "d_s" else 0.0)


def _scalar(v: Any) -> Any:
    if isinstance(v, bool) or isinstance(v, str) or v is None:
        return v
    if isinstance(v, int | float):
        return float(v)
    return None  # nested (collision_info, ...): not a column


def episode_rows(
    episode: Mapping[str, Any],
    result: Mapping[str, Any] | None,
    *,
    robustness_spec: str,
) -> list[dict[str, Any]]:
    """The rows of one episode: `episode` is its spec row (id, axes, factors, scenario_file, d_s_m)."""
    base = dict(episode)
    d_s = float(base["d_s_m"])
    status = result.get("status", "failed") if result is not None else "missing"
    metrics = result.get("metrics") if result is not None else None
    base.update(
        status=status,
        error=(result or {}).get("error"),
        attempt=(result or {}).get("attempt"),
        episode_wall_s=_scalar((result or {}).get("episode_wall_s")),
        robustness=robustness(metrics, d_s, robustness_spec),
    )
    if not metrics:
        return [dict(base, ego_id=None)]
    info = metrics.get("collision_info") or {}
    base["collision_time_s"] = _scalar(info.get("time_s"))
    from cosim.study.traffic import TRAFFIC_KEYS

    for k in TRAFFIC_KEYS:  # episode-level: the same on every ego row of the episode
        if k in metrics:
            base[k] = _scalar(metrics[k])
    rows = []
    for ego, m in (metrics.get("egos") or {}).items():
        row = dict(base, ego_id=ego)
        for k, v in m.items():
            s = _scalar(v)
            if s is not None or k not in row:
                row[k] = s
        gap = m.get("min_gap_m")
        row["below_ds"] = bool(m.get("collision")) or (gap is not None and float(gap) < d_s)
        n = m.get("coverage_steps") or 0
        for cov, col in (("interval_coverage", "interval_covered"), ("box_coverage", "box_covered")):
            c = m.get(cov)
            row[col] = float(round(float(c) * n)) if c is not None else None
        rows.append(row)
    return rows or [dict(base, ego_id=None)]


def write_table(path: Path, rows: Sequence[Mapping[str, Any]], meta: Mapping[str, Any]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    columns: dict[str, None] = {}
    for r in rows:
        columns.update(dict.fromkeys(r))
    full = [{c: r.get(c) for c in columns} for r in rows]
    table = pa.Table.from_pylist(full) if full else pa.table({})
    table = table.replace_schema_metadata({META_KEY: json.dumps(meta, default=str).encode()})
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def table_path(folder: Path) -> Path:
    """The results table of a study folder; the table itself when given (`cosim report` / `cosim compare` take
    either)."""
    folder = Path(folder)
    return folder if folder.name == RESULTS_FILE and folder.is_file() else folder / RESULTS_FILE


def read_table(path: Path) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Rows and the study metadata of a results.parquet."""
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    raw = (table.schema.metadata or {}).get(META_KEY)
    meta = json.loads(raw) if raw else {}
    return table.to_pylist(), meta


def read_study_table(path: Path) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """`read_table` of a study folder's results.parquet (`path`, from `table_path`) for the commands that read one
    (`cosim report`, `cosim compare`): raises `cosim.errors.InputError` naming the file when it is missing (a
    study that has not finished, or no study folder), unreadable, or not a study's table."""
    from cosim.errors import InputError
    from cosim.study import STUDY_FILE

    if not path.is_file():
        if (path.parent / STUDY_FILE).is_file():  # a study that is running, or was stopped before its table
            raise InputError(
                f"{path}: no such file yet ({path.parent} holds a study that has not finished: run its "
                "`cosim study` command again to finish it; the table and report are written at the end)"
            )
        raise InputError(f"{path}: no such file (is {path.parent} a study folder?)")
    try:
        rows, meta = read_table(path)
    except Exception as exc:  # noqa: BLE001 - pyarrow's errors for a torn or foreign file
        raise InputError(f"{path}: not a readable results table ({type(exc).__name__}: {exc})") from exc
    if not meta or any("episode_id" not in r for r in rows):
        # a parquet file of some other tool: its rows pair and pool by nothing
        raise InputError(
            f"{path}: not a study's results table (no {META_KEY.decode()} metadata or episode ids)"
        )
    return rows, meta


def shown_path(path: Any) -> Any:
    """A path as study outputs record it: relative to the working directory when under it (no machine paths in
    results and reports that get committed), else as given."""
    if not path:
        return path
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)
