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

from cosim.errors import check_out_dir, is_user_error
from cosim.study.results import shown_path
from perception.jsonio import write_json
from perception.presence import FREE_ROAD_TOLERANCE_M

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
    ("fog_0.5", "fog", 0.5, "training"),
    ("glare_0.0", "glare", 0.0, "training"),
    ("glare_0.5", "glare", 0.5, "training"),
)
"""(name, weather kind, intensity, lead style); the last three are effects no shipped model was trained on."""


class EvalModel:
    """What the loop's ensemble provider computes, for whole scene sets: the served model's per-path outputs
    and embeddings in one pass, the mixture, the Mondrian group scale of sigma (when the model has one) and the
    lead-presence decision (when it has one: free road reported as ``range_m``)."""

    def __init__(self, folder: Path) -> None:
        from perception.ensemble import load_ensemble
        from perception.ensemble.serving import ServedEnsemble
        from perception.mondrian import wrap_if_mondrian
        from perception.presence import load_presence

        ens = load_ensemble(folder)
        self.served = ServedEnsemble.from_ensemble(ens)
        wrapped = wrap_if_mondrian(ens, folder)
        self.mondrian: Any = None if wrapped is ens else wrapped
        self.calibration_scores = np.sort(np.asarray(wrapped.calibration_scores, dtype=np.float64))
        self.range_m = float(ens.range_m)
        self.presence = load_presence(folder)

    def predict(
        self, left: NDArray[np.uint8], right: NDArray[np.uint8], batch: int = 256
    ) -> dict[str, NDArray[Any]]:
        """{mu, var, mu_raw, free, groups (Mondrian only)} per pair; mu = mu_raw with the presence decision."""
        from perception.ensemble.models import mixture

        parts = [
            self.served.run(left[i : i + batch], right[i : i + batch]) for i in range(0, len(left), batch)
        ]
        mus = np.concatenate([p[0] for p in parts])
        vars_ = np.concatenate([p[1] for p in parts])
        z = np.concatenate([p[2] for p in parts])
        mu_raw, var = mixture(mus, vars_)
        out: dict[str, NDArray[Any]] = {"mu_raw": np.asarray(mu_raw, dtype=np.float64)}
        if self.mondrian is not None:
            groups = np.concatenate(
                [self.mondrian.groups(left[i : i + 2048]) for i in range(0, len(left), 2048)]
            )
            var = np.asarray(var) * np.array([self.mondrian._scales[g] for g in groups]) ** 2
            out["groups"] = groups
        out["var"] = np.asarray(var, dtype=np.float64)
        free = (
            np.zeros(len(mu_raw), dtype=bool)
            if self.presence is None
            else self.presence.is_free(z, mus, vars_)
        )
        out["free"] = free
        out["mu"] = np.where(free, self.range_m, out["mu_raw"])
        return out


def load_model(model: str | Path | None) -> tuple[EvalModel, Path]:
    """(model, folder): a registered name or a weights folder."""
    folder = _model_dir(model)
    return EvalModel(folder), folder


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


def _bin_mae(mu: NDArray[np.float64], d: NDArray[np.float64]) -> dict[str, float]:
    out = {}
    for lo, hi in TARGET_BINS_M:
        sel = (d >= lo) & (d < hi)
        out[f"{lo:g}-{hi:g}"] = float(np.mean(np.abs(mu[sel] - d[sel]))) if sel.any() else float("nan")
    return out


FREE_TOLERANCE_M = FREE_ROAD_TOLERANCE_M
"""Issue 9: free road reads as free road when the estimate is >= range_m - this; a lead closer than range_m -
this that reads so is a missed lead (`perception.presence.FREE_ROAD_TOLERANCE_M`)."""


def condition_metrics(
    est: EvalModel,
    left: NDArray[np.uint8],
    right: NDArray[np.uint8],
    d_true: NDArray[np.float64],
    has_lead: NDArray[np.bool_],
    pred: dict[str, NDArray[Any]] | None = None,
) -> dict[str, Any]:
    """Every number of one condition: MAE per bin, pooled coverage, Mondrian coverage per group, free-road
    reads and missed leads (with and without the presence decision)."""
    from perception.conformal import conformal_quantile

    range_m = float(est.range_m)
    d = np.minimum(d_true, range_m)
    p = est.predict(left, right) if pred is None else pred
    mu, var = p["mu"], p["var"]
    sigma = np.sqrt(var)
    scores = est.calibration_scores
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
    limit = range_m - FREE_TOLERANCE_M
    near = has_lead & (d < limit)
    reads = mu >= limit
    raw_reads = p["mu_raw"] >= limit
    # A phantom lead: free road read closer than range_m - 5 m; a missed lead: a lead closer than that read
    # as free road (the safety-relevant error).
    res["free_road"] = {
        "n": int(free.sum()),
        "reads_free": float(np.mean(reads[free])) if free.any() else float("nan"),
        "reads_free_ensemble_only": float(np.mean(raw_reads[free])) if free.any() else float("nan"),
        "presence_says_free": float(np.mean(p["free"][free])) if free.any() else float("nan"),
        "n_lead_near": int(near.sum()),
        "missed_leads": int((reads & near).sum()),
        "missed_leads_ensemble_only": int((raw_reads & near).sum()),
        "missed_leads_within_40m": int((reads & near & (d < 40.0)).sum()),
    }
    if est.mondrian is not None:
        from perception.mondrian import group_coverage

        groups = p["groups"]
        cal = est.mondrian.calibration
        base_sigma = sigma / np.array([cal.scale(g) for g in groups])
        res["groups"] = group_coverage(mu, base_sigma, d, groups, cal, LEVELS)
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
        "mondrian": est.mondrian is not None,
        "presence": None if est.presence is None else est.presence.info.get("calibration"),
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
        pred = est.predict(left, right)
        res = condition_metrics(est, left, right, d_true, scenes.has_lead, pred)
        out["conditions"][name] = res
        if name == "clear":
            fam = np.array([str(s).split("-")[0] for s in scenes.network])
            for f in sorted(set(fam.tolist())):
                sel = fam == f
                out["by_network_family_clear"][f] = condition_metrics(
                    est,
                    left[sel],
                    right[sel],
                    d_true[sel],
                    scenes.has_lead[sel],
                    {k: v[sel] for k, v in pred.items()},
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
        "| condition | MAE 2-20 | 20-40 | 40-60 | cov 0.8 | 0.9 | 0.95 | free road read (ensemble only) "
        "| missed leads < range - 5 m (ensemble only) | groups |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, c in res["conditions"].items():
        m, cv = c["mae_m"], c["coverage"]
        share = ", ".join(f"{g} {v:.2f}" for g, v in c.get("group_share", {}).items())
        fr = c["free_road"]
        lines.append(
            f"| {name} | {f(m['2-20'])} | {f(m['20-40'])} | {f(m['40-60'])} | {f(cv['0.80'], 3)} | "
            f"{f(cv['0.90'], 3)} | {f(cv['0.95'], 3)} | {f(fr['reads_free'], 3)} "
            f"({f(fr['reads_free_ensemble_only'], 3)}) | {fr['missed_leads']} / {fr['n_lead_near']} "
            f"({fr['missed_leads_ensemble_only']}) | {share} |"
        )
    lines += ["", "Clear weather by road family:", ""]
    lines.append("| family | n | MAE 2-20 | 20-40 | 40-60 | cov 0.9 | free road n | read (ensemble only) |")
    lines.append("|---|---|---|---|---|---|---|---|")
    for fam, c in res["by_network_family_clear"].items():
        m, fr = c["mae_m"], c["free_road"]
        lines.append(
            f"| {fam} | {c['n']} | {f(m['2-20'])} | {f(m['20-40'])} | {f(m['40-60'])} | "
            f"{f(c['coverage']['0.90'], 3)} | {fr['n']} | {f(fr['reads_free'], 3)} "
            f"({f(fr['reads_free_ensemble_only'], 3)}) |"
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
    p.add_argument(
        "--conditions", nargs="*", default=None, help=f"subset of {[c[0] for c in CONDITIONS]} (default: all)"
    )
    p.add_argument("--out", default="runs/eval_conditions")
    args = p.parse_args(argv)
    if args.n < 10:
        print(f"error: --n must be >= 10 (got {args.n})", file=sys.stderr)
        return 2
    if args.seed < 0:  # numpy's own message ("expected non-negative integer") named no option
        print(f"error: --seed must be >= 0 (got {args.seed})", file=sys.stderr)
        return 2
    try:
        check_out_dir(Path(args.out))  # before the work: a file there lost the evaluation at the end
        conds = CONDITIONS
        if args.conditions:
            unknown = sorted(set(args.conditions) - {c[0] for c in CONDITIONS})
            if unknown:
                raise ValueError(f"--conditions: unknown {unknown} (valid: {[c[0] for c in CONDITIONS]})")
            conds = tuple(c for c in CONDITIONS if c[0] in args.conditions)
        res = evaluate_conditions(args.model, args.n, args.seed, conds, families=args.families)
    except Exception as exc:  # noqa: BLE001 - a bug (not bad input) is raised again
        # a weights folder without a model card raised WeightsError with a traceback
        if not (isinstance(exc, (OSError, ValueError)) or is_user_error(exc)):
            raise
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
