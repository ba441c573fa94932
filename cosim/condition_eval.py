"""Per-condition evaluation of a headway model on fresh scenes: MAE per headway bin, interval coverage (the
loop's pooled calibration and, for a Mondrian model, each condition group's own), free-road reads, per condition
and per road family, never only the average (issue 9).

    python -m cosim.condition_eval --model perception/weights/all_conditions --n 800 --out runs/eval_conditions

The scenes are drawn once from the all-conditions generator families with a fresh seed (so the generated curves
and grids are new networks) and rendered under every condition (paired: the same poses in each weather).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from cosim.study.results import shown_path
from perception.jsonio import write_json

LEVELS = (0.8, 0.9, 0.95)
TARGET_BINS_M = ((2.0, 20.0), (20.0, 40.0), (40.0, 60.0))
MAE_TARGETS_CLEAR_M = (0.5, 1.0, 1.5)
"""Issue 9: clear-weather MAE targets per TARGET_BINS_M bin; rain and night up to intensity 0.7: twice these."""

CONDITIONS: tuple[tuple[str, str, float, str], ...] = (
    ("clear", "clear", 0.0, "training"),
    ("rain_0.3", "rain", 0.3, "training"),
    ("rain_0.5", "rain", 0.5, "training"),
    ("rain_0.7", "rain", 0.7, "training"),
    ("night_0.3", "night", 0.3, "training"),
    ("night_0.5", "night", 0.5, "training"),
    ("night_0.7", "night", 0.7, "training"),
    ("rain_night_0.5", "rain_night", 0.5, "training"),
    ("rain_1.0", "rain", 1.0, "training"),
    ("night_1.0", "night", 1.0, "training"),
    ("unseen_lead", "clear", 0.0, "unseen"),
)
"""(name, weather kind, intensity, lead style)."""


def load_model(model: str | Path | None) -> tuple[Any, Path]:
    """(estimator, folder): a registered name or a weights folder; wrapped for Mondrian when it has one."""
    from perception.ensemble import load_ensemble
    from perception.mondrian import wrap_if_mondrian

    folder = _model_dir(model)
    return wrap_if_mondrian(load_ensemble(folder), folder), folder


def _model_dir(model: str | Path | None) -> Path:
    try:
        from perception.models import model_dir  # the model registry (perception.model in scenarios)

        return Path(model_dir(model))
    except ImportError:
        root = Path(__file__).resolve().parent.parent / "perception" / "weights"
        if model in (None, "paper"):
            return root
        if isinstance(model, str) and (root / model).is_dir():
            return root / model
        return Path(str(model))


def _predict(est: Any, left: NDArray[np.uint8], right: NDArray[np.uint8], batch: int = 256) -> Any:
    mus, vars_ = [], []
    for i in range(0, len(left), batch):
        m, v = est.estimate(left[i : i + batch], right[i : i + batch])
        mus.append(np.asarray(m))
        vars_.append(np.asarray(v))
    return np.concatenate(mus), np.concatenate(vars_)


def _bin_mae(mu: NDArray[np.float64], d: NDArray[np.float64]) -> dict[str, float]:
    out = {}
    for lo, hi in TARGET_BINS_M:
        sel = (d >= lo) & (d < hi)
        out[f"{lo:g}-{hi:g}"] = float(np.mean(np.abs(mu[sel] - d[sel]))) if sel.any() else float("nan")
    return out


def condition_metrics(
    est: Any,
    left: NDArray[np.uint8],
    right: NDArray[np.uint8],
    d_true: NDArray[np.float64],
    has_lead: NDArray[np.bool_],
) -> dict[str, Any]:
    """Every number of one condition: MAE per bin, pooled coverage, Mondrian coverage per group, free road."""
    from perception.conformal import conformal_quantile

    range_m = float(est.range_m)
    d = np.minimum(d_true, range_m)
    mu, var = _predict(est, left, right)
    sigma = np.sqrt(var)
    scores = np.sort(np.asarray(est.calibration_scores, dtype=np.float64))
    lead = has_lead & (d < range_m)
    res: dict[str, Any] = {
        "n": int(len(d)),
        "n_lead": int(lead.sum()),
        "mae_m": _bin_mae(mu[lead], d[lead]),
        "coverage": {},
        "mean_width_m": {},
    }
    for lvl in LEVELS:
        q = float(conformal_quantile(scores, 1.0 - lvl))
        res["coverage"][f"{lvl:.2f}"] = float(np.mean(np.abs(mu - d) <= q * sigma))
        res["mean_width_m"][f"{lvl:.2f}"] = float(np.mean(2 * q * sigma))
    free = ~has_lead
    res["free_road"] = {
        "n": int(free.sum()),
        "reads_free": float(np.mean(mu[free] >= range_m - 5.0)) if free.any() else float("nan"),
    }
    # A phantom lead: free road read as a lead closer than range_m - 5 m.
    if hasattr(est, "groups") and hasattr(est, "calibration"):
        from perception.mondrian import group_coverage

        groups = np.concatenate([est.groups(left[i : i + 2048]) for i in range(0, len(left), 2048)])
        base_sigma = sigma / np.array([est.calibration.scale(g) for g in groups])
        res["groups"] = group_coverage(mu, base_sigma, d, groups, est.calibration, LEVELS)
        res["group_share"] = {g: float(np.mean(groups == g)) for g in sorted(set(groups.tolist()))}
    return res


def evaluate_conditions(
    model: str | Path | None,
    n: int = 800,
    seed: int = 77,
    conditions: Sequence[tuple[str, str, float, str]] = CONDITIONS,
    families: str = "all_conditions",
    progress: bool = True,
) -> dict[str, Any]:
    """Draw ``n`` fresh scenes, render them under every condition, measure; returns a JSON-ready dict."""
    from cosim.dataset import ALL_CONDITIONS, SceneSettings, generate_scenes
    from cosim.render import WeatherSpec

    est, folder = load_model(model)
    base = ALL_CONDITIONS if families == "all_conditions" else SceneSettings()
    settings = dataclasses.replace(base, range_m=float(est.range_m))
    t0 = time.perf_counter()
    scenes = generate_scenes(n, seed=seed, settings=settings)
    out: dict[str, Any] = {
        "model": shown_path(folder),
        "mondrian": hasattr(est, "calibration"),
        "n_scenes": n,
        "seed": seed,
        "families": families,
        "conditions": {},
        "by_network_family_clear": {},
    }
    d_true = scenes.headway_m
    for name, kind, inten, style in conditions:
        wx = WeatherSpec(kind, inten) if kind != "clear" else WeatherSpec("clear", 0.0)
        left, right = scenes.render(weather=wx, lead_style=style)
        res = condition_metrics(est, left, right, d_true, scenes.has_lead)
        out["conditions"][name] = res
        if name == "clear":
            fam = np.array([str(s).split("-")[0] for s in scenes.network])
            for f in sorted(set(fam.tolist())):
                sel = fam == f
                out["by_network_family_clear"][f] = condition_metrics(
                    est, left[sel], right[sel], d_true[sel], scenes.has_lead[sel]
                )
        if progress:
            print(
                f"[condition_eval] {name}: MAE {res['mae_m']}, coverage {res['coverage']}, "
                f"free road {res['free_road']['reads_free']:.3f}",
                flush=True,
            )
    out["wall_s"] = time.perf_counter() - t0
    return out


def markdown(res: dict[str, Any]) -> str:
    """A per-condition table (and per group, for a Mondrian model)."""

    def f(x: float, nd: int = 2) -> str:
        return "-" if x != x else f"{x:.{nd}f}"

    lines = [
        f"Model `{res['model']}`, {res['n_scenes']} fresh scenes (seed {res['seed']}, {res['families']} families)",
        "",
        "| condition | MAE 2-20 | 20-40 | 40-60 | cov 0.8 | 0.9 | 0.95 | free road read | groups |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, c in res["conditions"].items():
        m, cv = c["mae_m"], c["coverage"]
        share = ", ".join(f"{g} {v:.2f}" for g, v in c.get("group_share", {}).items())
        lines.append(
            f"| {name} | {f(m['2-20'])} | {f(m['20-40'])} | {f(m['40-60'])} | {f(cv['0.80'], 3)} | "
            f"{f(cv['0.90'], 3)} | {f(cv['0.95'], 3)} | {f(c['free_road']['reads_free'], 3)} | {share} |"
        )
    lines += ["", "Clear weather by road family:", "", "| family | n | MAE 2-20 | 20-40 | 40-60 | cov 0.9 |"]
    lines.append("|---|---|---|---|---|---|")
    for fam, c in res["by_network_family_clear"].items():
        m = c["mae_m"]
        lines.append(
            f"| {fam} | {c['n']} | {f(m['2-20'])} | {f(m['20-40'])} | {f(m['40-60'])} | "
            f"{f(c['coverage']['0.90'], 3)} |"
        )
    if res.get("mondrian"):
        lines += ["", "Mondrian coverage per predicted group (all conditions pooled per group):", ""]
        lines += ["| condition | group | n | cov 0.8 | 0.9 | 0.95 |", "|---|---|---|---|---|---|"]
        for name, c in res["conditions"].items():
            for g, row in c.get("groups", {}).items():
                if row["n"]:
                    mc = row["mondrian"]
                    lines.append(
                        f"| {name} | {g} | {row['n']} | {f(mc['0.80'], 3)} | {f(mc['0.90'], 3)} | "
                        f"{f(mc['0.95'], 3)} |"
                    )
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cosim.condition_eval", description=__doc__)
    p.add_argument("--model", default=None, help="registered model name or weights folder (default: default)")
    p.add_argument("--n", type=int, default=800, help="fresh scenes (rendered once per condition)")
    p.add_argument("--seed", type=int, default=77)
    p.add_argument("--families", choices=("all_conditions", "paper"), default="all_conditions")
    p.add_argument("--out", default="runs/eval_conditions")
    args = p.parse_args(argv)
    if args.n < 10:
        print(f"error: --n must be >= 10 (got {args.n})", file=sys.stderr)
        return 2
    try:
        res = evaluate_conditions(args.model, args.n, args.seed, families=args.families)
    except (OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "conditions.json", res)
    (out / "conditions.md").write_text(markdown(res))
    print(f"[condition_eval] wrote {out / 'conditions.md'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
