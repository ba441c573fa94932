"""results.md: the markdown tables of one evaluation run, from the results dict."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import Any

__all__ = ["results_markdown"]


def _f(x: Any, nd: int = 2) -> str:
    if x is None:
        return "-"
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(v):
        return "-"
    if math.isinf(v):
        return "inf"
    return f"{v:.{nd}f}"


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def results_markdown(results: dict[str, Any]) -> str:
    """The results tables (markdown) of one evaluation run."""
    names = results["path_names"]
    ind = results["in_distribution"]
    variants = [k for k in ("dense", "pruned") if k in ind]
    out = [f"Evaluation of `{results['model_dir']}`, seed {results['seed']}.\n"]
    if results.get("dense_dir"):
        epochs = results.get("dense_checkpoint_epochs")
        where = f"`{results['dense_dir']}`" + (
            f" (epoch per path {epochs}, profile epochs {results.get('profile_epochs')})" if epochs else ""
        )
        out.append(
            f"Before pruning: the same backbones with the heads from before pruning, from {where}, calibrated "
            f"on {ind['dense'].get('n_calibration', '?')} fresh scenes.\n"
        )
    first = ind["pruned"]
    bins = [b for b in first["ensemble"]["mae_by_bin"]]
    tbins = [b for b in first["ensemble"]["mae_by_target_bin"]]
    header = ["model", "MAE all"] + [f"{b['lo_m']:g}-{b['hi_m']:g} m" for b in bins]
    header += [f"target bin {b['lo_m']:g}-{b['hi_m']:g} m" for b in tbins]
    rows = []
    for v in variants:
        res = ind[v]
        for who, m in [*((n, res["paths"][n]) for n in names), ("**ensemble**", res["ensemble"])]:
            rows.append(
                [f"{who} ({v})", _f(m["mae_m"])]
                + [_f(b["mae_m"]) for b in m["mae_by_bin"]]
                + [_f(b["mae_m"]) for b in m["mae_by_target_bin"]]
            )
    counts = ["n", str(first["n"])] + [str(b["n"]) for b in bins] + [str(b["n"]) for b in tbins]
    out.append("### In distribution: MAE (m) per true-headway bin\n")
    out.append(_table(header, [*rows, counts]))
    out.append("Targets (ensemble): 0.5 m over 2-20 m, 1.0 m over 20-40 m, 1.5 m over 40-60 m.\n")

    out.append("### In distribution: conformal intervals\n")
    header = ["1 - alpha", "variant", "q", "coverage", "target band", "mean width (m)", "median width (m)"]
    header += ["p(low)", "p(high)"]
    rows = []
    for v in variants:
        tests = ind[v].get("coverage_tests", [])
        for j, s in enumerate(ind[v]["ensemble"]["intervals"]):
            t = tests[j] if j < len(tests) else {}
            rows.append(
                [
                    _f(s["level"]),
                    v,
                    _f(s["q"]),
                    _f(s["coverage"], 4),
                    f"{s['level'] - 0.015:.3f}-{s['level'] + 0.015:.3f}",
                    _f(s["mean_width_m"]),
                    _f(s["median_width_m"]),
                    _f(t.get("p_low"), 3),
                    _f(t.get("p_high"), 3),
                ]
            )
    out.append(_table(header, rows))
    out.append(
        f"Calibration: {results['n_calibration']} shipped scores (pruned); p(low)/p(high): exact beta-binomial "
        "tail probabilities of the observed coverage under exchangeability.\n"
    )

    cond = ind["pruned"]["ensemble"].get("conditional")
    if cond:
        lvs = [s["level"] for s in ind["pruned"]["ensemble"]["intervals"]]
        out.append(
            "### In distribution: coverage conditional on the scene (pruned; only the marginal is guaranteed)\n"
        )
        header = ["group", "n"] + [f"coverage {x:g}" for x in lvs] + [f"width {x:g} (m)" for x in lvs]
        rows = [
            [g, str(st[0]["n"])] + [_f(s["coverage"], 3) for s in st] + [_f(s["mean_width_m"]) for s in st]
            for g, st in cond.items()
        ]
        out.append(_table(header, rows))

    lv = [s["level"] for s in results["fgsm"]["records"][0]["intervals"]]
    for key in ("", "_dense"):
        if "fgsm" + key not in results:
            continue
        tag = "after pruning (shipped)" if not key else "before pruning"
        fg = results["fgsm" + key]
        obj = "NLL of the mixture" if fg["objective"] == "mixture" else "sum of the paths' NLLs"
        out.append(
            f"### FGSM on both images ({fg['n']} test pairs, ascending the {obj}, clean calibration), {tag}\n"
        )
        header = ["epsilon", "MAE (m)", "mean sigma (m)"] + [f"coverage {x:g}" for x in lv]
        header += [f"width {x:g} (m)" for x in lv] + [f"width needed {x:g} (m)" for x in lv]
        rows = []
        for r in fg["records"]:
            rows.append(
                [f"{r['epsilon'] * 255:g}/255", _f(r["mae_m"]), _f(r["mean_sigma_m"])]
                + [_f(s["coverage"], 3) for s in r["intervals"]]
                + [_f(s["mean_width_m"]) for s in r["intervals"]]
                + [_f(q["mean_width_m"]) for q in r["required"]]
            )
        out.append(_table(header, rows))

        ood = results["ood" + key]
        clear_w = {s["level"]: s["mean_width_m"] for s in ood["clear"]["ensemble"]["intervals"]}
        out.append(
            f"### Out of distribution (the same {ood['clear']['n']} scene records under each condition), {tag}\n"
        )
        header = ["condition", "MAE (m)", "mean sigma (m)"] + [f"coverage {x:g}" for x in lv]
        header += [f"width {x:g} (m)" for x in lv] + ["width / clear (0.9)"]
        header += [f"MAE {b['lo_m']:g}-{b['hi_m']:g}" for b in bins]
        rows = []
        for name, m in ood.items():
            e = m["ensemble"]
            w09 = next((s["mean_width_m"] for s in e["intervals"] if abs(s["level"] - 0.9) < 1e-9), None)
            ratio = None if w09 is None or 0.9 not in clear_w else w09 / clear_w[0.9]
            rows.append(
                [name, _f(e["mae_m"]), _f(e["mean_sigma_m"])]
                + [_f(s["coverage"], 3) for s in e["intervals"]]
                + [_f(s["mean_width_m"]) for s in e["intervals"]]
                + [_f(ratio)]
                + [_f(b["mae_m"]) for b in e["mae_by_bin"]]
            )
        out.append(_table(header, rows))

    out.append("### Trajectory 5 -> 60 -> 5 m (fig. 4)\n")
    rows = []
    for label, e in results["trajectory"].items():
        rows.append(
            [label, _f(e["mae_m"])]
            + [_f(s["coverage"], 3) for s in e["intervals"]]
            + [_f(s["mean_width_m"]) for s in e["intervals"]]
        )
    out.append(
        _table(
            ["variant", "MAE (m)"] + [f"coverage {x:g}" for x in lv] + [f"width {x:g} (m)" for x in lv], rows
        )
    )

    pr = results.get("pruning")
    if pr and pr.get("records"):
        out.append(
            "### Pruning of the MLP heads (from the model card; MAE on the training run's test split)\n"
        )
        last = max(r["iteration"] for r in pr["records"])
        rows = []
        for n in dict.fromkeys(r["path"] for r in pr["records"]):
            r0 = next(r for r in pr["records"] if r["path"] == n and r["iteration"] == 0)
            r1 = next(r for r in pr["records"] if r["path"] == n and r["iteration"] == last)
            rows.append(
                [
                    n,
                    f"{r0['nonzeros']} -> {r1['nonzeros']}",
                    f"{r0['stored_bytes'] / 1e3:.1f} -> {r1['stored_bytes'] / 1e3:.1f}",
                    f"{_f(r0['mae_m'])} -> {_f(r1['mae_m'])}",
                ]
            )
        em = pr.get("ensemble_mae_m", [])
        if em:
            rows.append(["ensemble", "", "", f"{_f(em[0], 3)} -> {_f(em[-1], 3)} ({em[-1] - em[0]:+.3f})"])
        out.append(_table(["path", f"head nonzeros (0 -> {last})", "head kB as stored", "MAE (m)"], rows))

    lat = results["latency"]
    card = results["card"]
    out.append("### Latency and training time\n")
    rows = [[k, _f(v, 1)] for k, v in lat.items()]
    rows += [[f"card: {k}", _f(v, 1)] for k, v in card.get("timings_s", {}).items()]
    rows += [[f"card: {k}", json.dumps(v)] for k, v in card.items() if "latency" in k or "throughput" in k]
    out.append(_table(["quantity", "value"], rows))
    out.append(
        f"Latency measured by `cosim evaluate` on this machine; training times (s) from the model card "
        f"(profile {card.get('profile')}).\n"
    )
    if "stage_wall_s" in results:
        stages = ", ".join(f"{k} {v:.0f} s" for k, v in results["stage_wall_s"].items())
        out.append(f"Evaluation wall time {results.get('wall_s', float('nan')):.0f} s ({stages}).\n")
    mg = results.get("mondrian_groups")
    if mg:
        out.append("\n## Mondrian (condition-group) coverage per condition\n")
        out.append(
            "Groups are the condition classifier's reading of each image; pooled = one calibration set.\n"
        )
        out.append("| condition | group | n | Mondrian 0.8 / 0.9 / 0.95 | pooled 0.8 / 0.9 / 0.95 |")
        out.append("|---|---|---|---|---|")
        for cond, groups in mg.items():
            for g, row in groups.items():
                if not row["n"]:
                    continue
                m = " / ".join(f"{v:.3f}" for v in row["mondrian"].values())
                p = " / ".join(f"{v:.3f}" for v in row.get("pooled", {}).values())
                out.append(f"| {cond} | {g} | {row['n']} | {m} | {p} |")
    return "\n".join(out)
