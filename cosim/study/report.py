"""summary.json and report.md (with figures) of a study, from its results rows alone (`cosim report DIR`).

Per factor cell (controller x perception x weather): episodes, collision rate and rate of a min gap below d_s, each
with a Clopper-Pearson 95 % interval (the episode is the trial); interval and box coverage pooled over steps with an
episode-clustered 95 % interval, and the share of episodes at or above the guarantee (interval 1 - alpha, box
1 - 2 alpha). Figures: CDFs of min gap and min TTC per controller, a heatmap of the mean min gap over the first two
axes, and the worst episodes with their rerun commands.
"""

from __future__ import annotations

import json
import math
import shlex
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from cosim.study.results import shown_path
from cosim.study.stats import clopper_pearson, clustered_rate, ecdf

REPORT_FILE = "report.md"
SUMMARY_FILE = "summary.json"
FIGURES = "figures"
WORST_N = 10


def _episodes(rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """One record per episode: rows of its egos pooled (any collision, smallest gap, summed coverage counts)."""
    out: dict[str, dict[str, Any]] = {}
    for r in rows:
        e = out.get(r["episode_id"])
        if e is None:
            e = out[r["episode_id"]] = dict(r)
            e["egos"] = 0
            for k in ("interval_covered", "box_covered", "coverage_steps"):
                e[k] = 0.0
            e["collision"] = False
            e["below_ds"] = False
            e["min_gap_m"] = None
            e["min_ttc_s"] = None
        if r.get("status") != "ok":
            continue
        e["egos"] += 1
        e["collision"] = bool(e["collision"] or r.get("collision"))
        e["below_ds"] = bool(e["below_ds"] or r.get("below_ds"))
        for k in ("min_gap_m", "min_ttc_s"):
            v = r.get(k)
            if v is not None and (e[k] is None or v < e[k]):
                e[k] = v
        for k in ("interval_covered", "box_covered", "coverage_steps"):
            e[k] += float(r.get(k) or 0.0)
    return list(out.values())


def _not_run(es: Sequence[Mapping[str, Any]]) -> dict[str, int]:
    """Episodes that failed (raised, or a worker died for good) and points the scenario refused (never run)."""
    refused = sum(e.get("status") == "refused" for e in es)
    return {"failed": sum(e.get("status") != "ok" for e in es) - refused, "refused": refused}


def _cell_key(e: Mapping[str, Any]) -> tuple[str, str, str]:
    return (str(e.get("controller")), str(e.get("perception")), str(e.get("weather")))


def summarize(rows: Sequence[Mapping[str, Any]], meta: Mapping[str, Any]) -> dict[str, Any]:
    alpha = float(meta.get("report_alpha", 0.1))
    eps = _episodes(rows)
    cells: dict[tuple[str, str, str], list[dict[str, Any]]] = {}
    for e in eps:
        cells.setdefault(_cell_key(e), []).append(e)
    out_cells = []
    for key, es in sorted(cells.items()):
        ok = [e for e in es if e.get("status") == "ok"]
        n = len(ok)
        c = sum(bool(e["collision"]) for e in ok)
        b = sum(bool(e["below_ds"]) for e in ok)
        cell: dict[str, Any] = {
            "controller": key[0],
            "perception": key[1],
            "weather": key[2],
            "episodes": len(es),
            "ok": n,
            **_not_run(es),
            "collisions": c,
            "collision_rate": c / n if n else None,
            "collision_ci95": list(clopper_pearson(c, n)),
            "below_ds": b,
            "below_ds_rate": b / n if n else None,
            "below_ds_ci95": list(clopper_pearson(b, n)),
            "min_gap_m_min": min((e["min_gap_m"] for e in ok if e["min_gap_m"] is not None), default=None),
        }
        for name, col, level in (
            ("interval_coverage", "interval_covered", 1 - alpha),
            ("box_coverage", "box_covered", 1 - 2 * alpha),
        ):
            withsteps = [e for e in ok if e["coverage_steps"] > 0]
            cr = clustered_rate([e[col] for e in withsteps], [e["coverage_steps"] for e in withsteps])
            share = (
                sum(e[col] / e["coverage_steps"] >= level - 1e-12 for e in withsteps) / len(withsteps)
                if withsteps
                else None
            )
            cell[name] = {
                "pooled": None if math.isnan(cr.estimate) else cr.estimate,
                "ci95_clustered": [cr.lo, cr.hi],
                "design_effect": None if math.isnan(cr.design_effect) else cr.design_effect,
                "episodes": cr.clusters,
                "steps": cr.trials,
                "guarantee": level,
                "share_of_episodes_at_or_above": share,
            }
        out_cells.append(cell)
    ok_eps = [e for e in eps if e.get("status") == "ok"]
    by_axis = []
    for ax in meta.get("axes", []):
        values = sorted({float(e[ax]) for e in ok_eps if e.get(ax) is not None})
        if not 1 < len(values) <= 12:
            continue
        for ctrl in sorted({str(e["controller"]) for e in ok_eps}):
            for v in values:
                es = [e for e in ok_eps if e["controller"] == ctrl and e.get(ax) == v]
                n = len(es)
                k = sum(bool(e["collision"]) for e in es)
                b = sum(bool(e["below_ds"]) for e in es)
                entry: dict[str, Any] = {
                    "axis": ax,
                    "value": v,
                    "controller": ctrl,
                    "episodes": n,
                    "collisions": k,
                    "collision_ci95": list(clopper_pearson(k, n)),
                    "below_ds": b,
                    "below_ds_ci95": list(clopper_pearson(b, n)),
                    "min_gap_m_median": _median([e["min_gap_m"] for e in es]),
                }
                # how the guarantee fares along the axis (a weather intensity, a gap...): the interval coverage
                # pooled over its steps with the episode-clustered interval, and the OOD monitor's alarm rate
                withsteps = [e for e in es if e["coverage_steps"] > 0]
                cr = clustered_rate(
                    [e["interval_covered"] for e in withsteps], [e["coverage_steps"] for e in withsteps]
                )
                entry["interval_coverage"] = None if math.isnan(cr.estimate) else cr.estimate
                entry["interval_coverage_ci95"] = [cr.lo, cr.hi]
                entry["ood_alarm_rate_mean"] = _mean([e.get("ood_alarm_rate") for e in es])
                for t in TRAFFIC_SUMMARY:
                    entry[t] = _mean([e.get(t) for e in es])
                by_axis.append(entry)
    worst = sorted(
        ok_eps,
        key=lambda e: (
            e.get("robustness") if e.get("robustness") is not None else math.inf,
            e["min_gap_m"] if e["min_gap_m"] is not None else math.inf,
            e["episode_id"],
        ),
    )[:WORST_N]
    return {
        "study": meta.get("name"),
        "study_file": meta.get("study_file"),
        "episodes": len(eps),
        "ok": len(ok_eps),
        **_not_run(eps),
        "rows": len(rows),
        "collisions": sum(bool(e["collision"]) for e in ok_eps),
        "below_ds": sum(bool(e["below_ds"]) for e in ok_eps),
        "report_alpha": alpha,
        "cells": out_cells,
        "by_axis": by_axis,
        "worst": [_brief(e, meta) for e in worst],
        "errors": [
            {"episode_id": e["episode_id"], "error": e.get("error"), "scenario_file": e.get("scenario_file")}
            for e in eps
            if e.get("status") != "ok"
        ],
    }


TRAFFIC_SUMMARY = ("traffic_mean_speed_mps", "traffic_flow_vph", "string_gain_median", "string_gain_max")


def _finite_values(xs: Sequence[Any]) -> list[float]:
    return [float(x) for x in xs if x is not None and math.isfinite(float(x))]


def _mean(xs: Sequence[Any]) -> float | None:
    v = _finite_values(xs)
    return sum(v) / len(v) if v else None


def _median(xs: Sequence[Any]) -> float | None:
    v = sorted(_finite_values(xs))
    if not v:
        return None
    mid = len(v) // 2
    return v[mid] if len(v) % 2 else (v[mid - 1] + v[mid]) / 2


def _brief(e: Mapping[str, Any], meta: Mapping[str, Any]) -> dict[str, Any]:
    out = {k: e.get(k) for k in ("episode_id", "controller", "perception", "weather", "seed")}
    out.update({a: e.get(a) for a in meta.get("axes", [])})
    out.update(
        collision=e.get("collision"),
        min_gap_m=e.get("min_gap_m"),
        robustness=e.get("robustness"),
        scenario_file=e.get("scenario_file"),
    )
    return out


def _fmt(v: Any, spec: str = ".2f") -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "-inf" if v < 0 else "inf"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return format(v, spec)
    return str(v)


def _figures(out: Path, rows: Sequence[Mapping[str, Any]], meta: Mapping[str, Any]) -> dict[str, str]:
    # the object API, not pyplot: no GUI backend machinery to import (0.26 s less CPU, which a 2-worker study
    # pays while its workers run) and no global figure registry to close
    from matplotlib.figure import Figure

    figdir = out / FIGURES
    figdir.mkdir(exist_ok=True)
    eps = [e for e in _episodes(rows) if e.get("status") == "ok"]
    made: dict[str, str] = {}
    controllers = sorted({str(e["controller"]) for e in eps})
    for key, label, fname in (
        ("min_gap_m", "min gap (m)", "min_gap_cdf.png"),
        ("min_ttc_s", "min time to collision (s)", "min_ttc_cdf.png"),
    ):
        fig = Figure(figsize=(6, 3.6))
        ax = fig.subplots()
        drawn = False
        for c in controllers:
            xs, ys = ecdf([e[key] for e in eps if e["controller"] == c and e[key] is not None])
            if xs:
                ax.step(xs, ys, where="post", label=f"{c} (n={len(xs)})")
                drawn = True
        if key == "min_gap_m":
            ds = {float(e["d_s_m"]) for e in eps if e.get("d_s_m") is not None}
            for d in sorted(ds):
                ax.axvline(d, color="k", ls=":", lw=1, label=f"d_s = {d:g} m")
        ax.set_xlabel(label)
        ax.set_ylabel("share of episodes <= x")
        ax.grid(alpha=0.3)
        if drawn:
            ax.legend(fontsize=8)
        # fixed margins, not tight_layout: it draws the figure once more to measure it (0.05 s per figure,
        # serial after a study's last episode)
        fig.subplots_adjust(left=0.1, right=0.98, bottom=0.14, top=0.97)
        fig.savefig(figdir / fname, dpi=110)
        made[key] = f"{FIGURES}/{fname}"
    axes = list(meta.get("axes", []))
    if len(axes) >= 2 and eps:
        ax1, ax2 = axes[0], axes[1]
        v1 = sorted({e[ax1] for e in eps if e.get(ax1) is not None})
        v2 = sorted({e[ax2] for e in eps if e.get(ax2) is not None})
        if 1 < len(v1) <= 40 and 1 < len(v2) <= 40:
            import numpy as np

            fig = Figure(figsize=(4.2 * len(controllers), 3.6))
            axs = fig.subplots(1, len(controllers), squeeze=False)
            top = max(
                (e["min_gap_m"] for e in eps if e["min_gap_m"] is not None), default=1.0
            )  # one colour scale
            for i, c in enumerate(controllers):
                grid = np.full((len(v2), len(v1)), np.nan)
                for a, x in enumerate(v1):
                    for b, y in enumerate(v2):
                        gaps = [
                            e["min_gap_m"]
                            for e in eps
                            if e["controller"] == c
                            and e.get(ax1) == x
                            and e.get(ax2) == y
                            and e["min_gap_m"] is not None
                        ]
                        if gaps:
                            grid[b, a] = float(np.mean(gaps))
                ax = axs[0, i]
                im = ax.imshow(grid, origin="lower", aspect="auto", cmap="RdYlGn", vmin=0.0, vmax=top)
                ax.set_xticks(range(len(v1)), [f"{x:g}" for x in v1], fontsize=7)
                ax.set_yticks(range(len(v2)), [f"{y:g}" for y in v2], fontsize=7)
                ax.set_xlabel(ax1)
                ax.set_ylabel(ax2)
                ax.set_title(c, fontsize=9)
                for b in range(len(v2)):
                    for a in range(len(v1)):
                        if np.isfinite(grid[b, a]) and len(v1) * len(v2) <= 64:
                            ax.text(a, b, f"{grid[b, a]:.1f}", ha="center", va="center", fontsize=7)
                fig.colorbar(im, ax=ax, label="mean min gap (m)")
            fig.subplots_adjust(left=0.5 / fig.get_figwidth(), right=0.97, bottom=0.15, top=0.92, wspace=0.45)
            fig.savefig(figdir / "heatmap_min_gap.png", dpi=110)
            made["heatmap"] = f"{FIGURES}/heatmap_min_gap.png"
    if "heatmap" not in made:
        # a heatmap of an earlier report of this folder no longer belongs to it (its data are gone)
        (figdir / "heatmap_min_gap.png").unlink(missing_ok=True)
    return made


def _robustness_text(meta: Mapping[str, Any]) -> str:
    """The study's robustness in words (`sampler.robustness`; the default as "min gap - d_s")."""
    from cosim.study.spec import DEFAULT_ROBUSTNESS

    rob = str((meta.get("sampler") or {}).get("robustness") or DEFAULT_ROBUSTNESS)
    return "min gap - d_s" if rob == DEFAULT_ROBUSTNESS else f"`{rob}`"


def write_report(
    out: Path,
    rows: Sequence[Mapping[str, Any]],
    meta: Mapping[str, Any],
    sampler: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """summary.json, report.md and figures/ in `out`; returns the summary."""
    from perception.jsonio import to_json_value, write_json

    out = Path(out)
    if sampler:
        # as sampler.json keeps it (non-finite as null), so that `cosim report DIR` rebuilds the same report
        sampler = to_json_value(sampler)
    summary = summarize(rows, meta)
    if sampler:
        summary["sampler"] = dict(sampler)
    elif (meta.get("sampler") or {}).get(
        "kind"
    ) != "cross_entropy":  # a search's points differ per controller
        from cosim.study.compare import controller_pairs

        summary["paired_controllers"] = controller_pairs(rows, sorted(meta.get("axes") or []))
    write_json(out / SUMMARY_FILE, summary)
    figs = _figures(out, rows, meta)
    lines = [f"# Study `{meta.get('name')}`", ""]
    if meta.get("description"):
        lines += [str(meta["description"]), ""]
    lines += [
        f"Study file `{shown_path(meta.get('study_file'))}`, base scenario `{shown_path(meta.get('scenario'))}`; axes: "
        + (", ".join(f"`{a}`" for a in meta.get("axes", [])) or "none")
        + f"; sampler `{(meta.get('sampler') or {}).get('kind')}`.",
        "",
        f"{summary['episodes']} episodes ({summary['ok']} ran, {summary['failed']} failed"
        + (f", {summary['refused']} refused by the scenario, not run" if summary.get("refused") else "")
        + f"), {summary['rows']} "
        f"rows (episode x ego) in `results.parquet`; {summary['collisions']} with a collision, "
        f"{summary['below_ds']} with a min gap below d_s.",
        "",
        "## Safety per factor cell",
        "",
        "Rates per episode with Clopper-Pearson 95 % intervals (an episode counts once, whatever its egos).",
        "",
        "| controller | perception | weather | episodes | collisions | rate [95 % CI] | min gap < d_s | rate [95 % CI] "
        "| smallest min gap (m) |",
        "| --- | --- | --- | ---: | ---: | --- | ---: | --- | ---: |",
    ]
    for c in summary["cells"]:
        lines.append(
            f"| {c['controller']} | {c['perception']} | {c['weather']} | {c['ok']}"
            + (f" (+{c['failed']} failed)" if c["failed"] else "")
            + (f" (+{c['refused']} refused)" if c.get("refused") else "")
            + f" | {c['collisions']} | {_fmt(c['collision_rate'], '.3f')} [{c['collision_ci95'][0]:.3f}, "
            f"{c['collision_ci95'][1]:.3f}] | {c['below_ds']} | {_fmt(c['below_ds_rate'], '.3f')} "
            f"[{c['below_ds_ci95'][0]:.3f}, {c['below_ds_ci95'][1]:.3f}] | {_fmt(c['min_gap_m_min'])} |"
        )
    pairs = summary.get("paired_controllers") or []
    if pairs:
        from cosim.study.compare import NOTE, comparison_rows

        lines += [
            "",
            "## Controllers compared at the same points",
            "",
            "Each controller against the study's first, episode by episode at the same perception, weather, seed "
            'and axis values (before = the first controller, after = the other; its own d_s for "below d_s").',
            "",
            *comparison_rows(pairs),
            "",
            NOTE,
        ]
    elif "paired_controllers" in summary and len({str(r.get("controller")) for r in rows}) > 1:
        # several controllers and not one pair finished by both: the section went missing without a word
        lines += [
            "",
            "## Controllers compared at the same points",
            "",
            "No episode pairs up: no point (perception, weather, seed, axis values) was finished by the study's "
            "first controller and another one.",
        ]
    if summary["by_axis"]:
        traffic = any(r.get("traffic_mean_speed_mps") is not None for r in summary["by_axis"])
        ood = any(r.get("ood_alarm_rate_mean") is not None for r in summary["by_axis"])
        lines += [
            "",
            "## Safety per axis value",
            "",
            "Episodes pooled over the other axes and factors; Clopper-Pearson 95 % intervals; interval coverage "
            "pooled over the steps with the episode-clustered 95 % interval."
            + (
                " Traffic: mean speed of all vehicles, flow across the median start position (all lanes), string "
                "gain = speed std of an ego over its ego leader's (median / max over such pairs; < 1: disturbances "
                "shrink down the string)."
                if traffic
                else ""
            ),
            "",
            "| axis | value | controller | episodes | collision rate [95 % CI] | min gap < d_s [95 % CI] | median min gap (m) "
            f"| interval coverage [95 % CI] (guarantee {1 - summary['report_alpha']:g}) "
            + ("| OOD alarm rate (mean) " if ood else "")
            + ("| mean speed (m/s) | flow (veh/h) | string gain median | string gain max " if traffic else "")
            + "|",
            "| --- | ---: | --- | ---: | --- | --- | ---: | --- "
            + ("| ---: " if ood else "")
            + ("| ---: | ---: | ---: | ---: " if traffic else "")
            + "|",
        ]
        for r in summary["by_axis"]:
            n = r["episodes"]
            row = (
                f"| `{r['axis']}` | {r['value']:g} | {r['controller']} | {n} | "
                f"{r['collisions'] / n if n else 0:.3f} [{r['collision_ci95'][0]:.3f}, {r['collision_ci95'][1]:.3f}] | "
                f"{r['below_ds'] / n if n else 0:.3f} [{r['below_ds_ci95'][0]:.3f}, {r['below_ds_ci95'][1]:.3f}] | "
                f"{_fmt(r['min_gap_m_median'])} "
            )
            cov = r.get("interval_coverage")
            lo, hi = r.get("interval_coverage_ci95") or (0.0, 1.0)
            row += "| - " if cov is None else f"| {cov:.3f} [{lo:.3f}, {hi:.3f}] "
            if ood:
                row += f"| {_fmt(r.get('ood_alarm_rate_mean'), '.3f')} "
            if traffic:
                row += (
                    f"| {_fmt(r['traffic_mean_speed_mps'])} | {_fmt(r['traffic_flow_vph'], '.0f')} | "
                    f"{_fmt(r['string_gain_median'])} | {_fmt(r['string_gain_max'])} "
                )
            lines.append(row + "|")
    alpha = summary["report_alpha"]
    lines += [
        "",
        "## Coverage",
        "",
        f"Steps with a lead in range, pooled per cell; 95 % interval clustered by episode (ratio estimator, "
        f"delete-one-episode jackknife on the logit scale; design effect = the cluster variance over the per-step binomial one). Guarantees: "
        f"interval >= {1 - alpha:g}, box (Prop. 2) >= {1 - 2 * alpha:g}.",
        "",
        "| controller | perception | weather | interval coverage [95 % CI] | design effect | episodes >= "
        f"{1 - alpha:g} | box coverage [95 % CI] | design effect | episodes >= {1 - 2 * alpha:g} |",
        "| --- | --- | --- | --- | ---: | ---: | --- | ---: | ---: |",
    ]
    for c in summary["cells"]:
        iv, bx = c["interval_coverage"], c["box_coverage"]

        def cov(d: Mapping[str, Any]) -> str:
            if d["pooled"] is None:
                return "-"
            return f"{d['pooled']:.3f} [{d['ci95_clustered'][0]:.3f}, {d['ci95_clustered'][1]:.3f}]"

        lines.append(
            f"| {c['controller']} | {c['perception']} | {c['weather']} | {cov(iv)} | "
            f"{_fmt(iv['design_effect'], '.1f')} | {_fmt(iv['share_of_episodes_at_or_above'], '.2f')} | {cov(bx)} | "
            f"{_fmt(bx['design_effect'], '.1f')} | {_fmt(bx['share_of_episodes_at_or_above'], '.2f')} |"
        )
    lines += ["", "## Distributions", ""]
    if "min_gap_m" in figs:
        lines += [f"![min gap CDF per controller]({figs['min_gap_m']})", ""]
    if "min_ttc_s" in figs:
        lines += [f"![min TTC CDF per controller]({figs['min_ttc_s']})", ""]
    if "heatmap" in figs:
        axes = meta.get("axes", [])
        lines += [f"Mean min gap over `{axes[0]}` x `{axes[1]}` (pooled over the other factors):", ""]
        lines += [f"![min gap heatmap]({figs['heatmap']})", ""]
    if sampler:
        lines += ["## Falsification (cross-entropy)", ""]
        lines += [
            "| factor cell | episodes | failures (robustness < 0) | episodes to first failure | min robustness | "
            "failing region (axis: min-max of the failing points; final sampling mean +- sd) |",
            "| --- | ---: | ---: | ---: | ---: | --- |",
        ]
        for key, s in sampler.items():
            reg = []
            for ax, r in (s.get("region") or {}).items():
                part = f"`{ax}`: "
                if "failing_min" in r:
                    part += f"{r['failing_min']:.2f}-{r['failing_max']:.2f}"
                else:
                    part += "none"
                if r.get("mean") is not None:
                    part += f" (mean {r['mean']:.2f} +- {_fmt(r.get('sd'))})"
                reg.append(part)
            lines.append(
                f"| {key} | {s.get('episodes')} | {s.get('failures')} | {_fmt(s.get('episodes_to_first_failure'))} "
                f"| {_fmt(s.get('min_robustness'))} | {'; '.join(reg)} |"
            )
        lines.append("")
    lines += [
        "## Worst episodes",
        "",
        f"Lowest robustness first ({_robustness_text(meta)}; a collision is -inf). Rerun one alone with the "
        "command shown.",
        "",
        "| episode | controller | perception | weather | seed | "
        + " | ".join(f"`{a}`" for a in meta.get("axes", []))
        + (" | " if meta.get("axes") else "")
        + "collision | min gap (m) | rerun |",
        "| --- | --- | --- | --- | ---: | "
        + " | ".join("---:" for _ in meta.get("axes", []))
        + (" | " if meta.get("axes") else "")
        + "--- | ---: | --- |",
    ]
    for w in summary["worst"]:
        axes_cells = " | ".join(_fmt(w.get(a), ".3g") for a in meta.get("axes", []))
        lines.append(
            f"| `{w['episode_id']}` | {w['controller']} | {w['perception']} | {w['weather']} | {w['seed']} | "
            + (axes_cells + " | " if axes_cells else "")
            + f"{_fmt(w['collision'])} | {_fmt(w['min_gap_m'])} | "
            # quoted: a study folder named with a space (or any shell character) must still paste as one argument
            # a study with render = false ran the episode without images: so does its rerun (same metrics)
            f"`cosim run {shlex.quote(str(out / str(w['scenario_file'])))} --out runs/{w['episode_id']}"
            + (" --no-render" if meta.get("render") is False else "")
            + "` |"
        )
    if summary["errors"]:
        lines += ["", "## Episodes that failed to run or were refused", ""]
        for e in summary["errors"][:20]:
            where = e["scenario_file"] or "a point the scenario refuses: not run"
            lines.append(f"- `{e['episode_id']}` ({where}): {e['error']}")
    lines.append("")
    (out / REPORT_FILE).write_text("\n".join(lines), encoding="utf-8")
    return summary


def rebuild(out: Path) -> dict[str, Any]:
    """`cosim report DIR`: summary.json, report.md and figures again from results.parquet (and sampler.json).

    Raises `cosim.errors.InputError` naming the file at fault: a table that cannot be read or belongs to another
    study than the folder's study.json, a sampler.json that is not a search summary, a report file that cannot be
    written."""
    from cosim.errors import InputError
    from cosim.study import STUDY_FILE
    from cosim.study.results import RESULTS_FILE, read_study_table

    out = Path(out)
    table = out / RESULTS_FILE
    rows, meta = read_study_table(table)
    _check_same_study(out / STUDY_FILE, table, meta)
    sampler_path = out / "sampler.json"
    sampler = None
    if sampler_path.exists():
        try:
            sampler = json.loads(sampler_path.read_text())
        except (OSError, ValueError) as exc:
            raise InputError(
                f"{sampler_path}: not readable JSON ({type(exc).__name__}: {exc}); it is the cross-entropy search's "
                "summary, written with the table: rerun the study's `cosim study` command in a fresh folder"
            ) from exc
        kind = (meta.get("sampler") or {}).get("kind")
        if not isinstance(sampler, dict) or kind != "cross_entropy":
            raise InputError(
                f"{sampler_path}: "
                + (
                    "not a cross-entropy search's summary (a JSON object per factor cell)"
                    if not isinstance(sampler, dict)
                    else f"a cross-entropy search's summary, but {table} is of a study with sampler {kind!r}"
                )
            )
    figures = out / FIGURES
    if figures.exists() and not figures.is_dir():
        raise InputError(f"{figures}: exists and is not a folder (the report's figures are written there)")
    try:
        return write_report(out, rows, meta, sampler)
    except OSError as exc:  # figures/ a file or not writable, a full disk: the file it could not write
        where = exc.filename if exc.filename is not None else out
        raise InputError(f"{where}: cannot write the report there ({exc.strerror or exc})") from exc


def _check_same_study(study_json: Path, table: Path, meta: Mapping[str, Any]) -> None:
    """A table copied in from another study would rebuild that study's report here: refused (InputError)."""
    from cosim.errors import InputError

    if not study_json.is_file() or not meta.get("fingerprint"):
        return  # a table given alone, or written before tables recorded their fingerprint
    try:
        theirs = json.loads(study_json.read_text())
    except (OSError, ValueError):
        return
    if (
        isinstance(theirs, dict)
        and theirs.get("fingerprint")
        and theirs["fingerprint"] != meta["fingerprint"]
    ):
        raise InputError(
            f"{table}: the table of study {meta.get('name')!r} (fingerprint {meta['fingerprint']}), but "
            f"{study_json.parent} holds study {theirs.get('name')!r} (fingerprint {theirs['fingerprint']}, "
            f"{study_json}): its report would describe another study; give that table's own folder"
        )
