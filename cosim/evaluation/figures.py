"""The evaluation's figures: pruning (fig. 3), trajectory (fig. 4), FGSM (fig. 5), OOD (fig. 6).

Each function draws from plain arrays or the results dict and writes one PNG; matplotlib runs headless (Agg).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from perception import evaluation as ev
from perception.conformal import conformal_quantile

__all__ = [
    "ConditionView",
    "TrajectoryPrediction",
    "plot_fgsm",
    "plot_ood",
    "plot_pruning",
    "plot_trajectory",
]

PATH_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:olive", "tab:cyan")
BAND_ALPHAS = (0.45, 0.3, 0.18)  # darker band = lower coverage level (nested bands)


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")  # headless: figures go to files only
    import matplotlib.pyplot as plt

    return plt


@dataclass
class TrajectoryPrediction:
    """One ensemble variant (dense or pruned) along the trajectory."""

    label: str
    mu_paths: NDArray[np.float64]
    var_paths: NDArray[np.float64]
    calibration_scores: NDArray[np.float64]


def plot_trajectory(
    out: Path,
    t_s: NDArray[np.float64],
    d: NDArray[np.float64],
    variants: Sequence[TrajectoryPrediction],
    path_names: Sequence[str],
    levels: Sequence[float] = ev.COVERAGE_LEVELS,
) -> None:
    """Fig. 4: per-path mean +- sigma bands, the ensemble with conformal bands, and the ensemble's error
    mu - d with the same bands (where narrow bands are visible), one row per variant."""
    plt = _plt()
    fig, axes = plt.subplots(len(variants), 3, figsize=(17, 3.6 * len(variants)), squeeze=False, sharex=True)
    letters = "abcdefghi"
    for row, var in enumerate(variants):
        ax_p, ax_e, ax_r = axes[row]
        for i, name in enumerate(path_names):
            mu, s = var.mu_paths[:, i], np.sqrt(var.var_paths[:, i])
            c = PATH_COLORS[i % len(PATH_COLORS)]
            ax_p.plot(t_s, mu, color=c, lw=1.2, label=f"$\\mu_{i + 1}$ {name}")
            ax_p.fill_between(t_s, mu - s, mu + s, color=c, alpha=0.2, lw=0)
        ax_p.plot(t_s, d, color="red", lw=1.5, ls="--", label="ground truth $d_k$")
        ax_p.set_title(f"({letters[3 * row]}) {var.label}: paths, $\\mu_i \\pm \\sigma_i$")
        mu, vv = ev.mixture(var.mu_paths, var.var_paths)
        s = np.sqrt(vv)
        for lv, a in sorted(zip(levels, BAND_ALPHAS[: len(levels)]), reverse=True):
            q = float(conformal_quantile(var.calibration_scores, 1.0 - lv))
            if not math.isfinite(q):
                continue
            ax_e.fill_between(
                t_s, mu - q * s, mu + q * s, color="purple", alpha=a, lw=0, label=f"$1-\\alpha$={lv:g}"
            )
            ax_r.fill_between(
                t_s, -q * s, q * s, color="purple", alpha=a, lw=0, label=f"$\\pm q\\sigma_k$, {lv:g}"
            )
        ax_e.plot(t_s, mu, color="purple", lw=1.2, label="ensemble $\\mu_k$")
        ax_e.plot(t_s, d, color="red", lw=1.5, ls="--", label="ground truth $d_k$")
        ax_e.set_title(f"({letters[3 * row + 1]}) {var.label}: ensemble, conformal sets")
        ax_r.plot(t_s, mu - d, color="black", lw=1.0, label="error $\\mu_k - d_k$")
        ax_r.axhline(0.0, color="red", ls="--", lw=1)
        ax_r.set_title(f"({letters[3 * row + 2]}) {var.label}: error and conformal half-widths")
        ax_r.set_ylabel("m")
        for ax in (ax_p, ax_e, ax_r):
            if ax is not ax_r:
                ax.set_ylabel("headway (m)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="upper left")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_fgsm(
    out: Path,
    records: Sequence[ev.FGSMRecord],
    examples: tuple[NDArray[np.float64], ...] | None = None,
    example_eps: float | None = None,
) -> None:
    """Fig. 5: example attacked pair (optional), coverage and width vs epsilon, interval size needed vs epsilon."""
    plt = _plt()
    eps255 = np.array([r.epsilon * 255 for r in records])
    levels = [s.level for s in records[0].intervals]
    n_img = 0 if examples is None else len(examples)
    fig = plt.figure(figsize=(13, 7.0 if n_img else 3.8), layout="constrained")
    if examples is not None:
        top, bottom = fig.subfigures(2, 1, height_ratios=(1.0, 1.6))
        eps_txt = f"eps={example_eps * 255:g}/255" if example_eps else "attacked"
        titles = [
            "(a) left, clean",
            f"(a) left, FGSM {eps_txt}",
            "(b) right, clean",
            f"(b) right, FGSM {eps_txt}",
        ]
        for i, ax in enumerate(top.subplots(1, n_img)):
            ax.imshow(np.clip(examples[i], 0, 1))
            ax.set_title(titles[i] if i < len(titles) else "", fontsize=9)
            ax.axis("off")
    else:
        bottom = fig
    panels = bottom.subplots(1, 3)
    for j, lv in enumerate(levels):
        c = f"C{j}"
        cov = [r.intervals[j].coverage for r in records]
        width = [r.intervals[j].mean_width_m for r in records]
        need = [r.required[j].mean_width_m for r in records]
        panels[0].plot(eps255, cov, "o-", color=c, label=f"$1-\\alpha$={lv:g}")
        panels[0].axhline(lv, color=c, ls=":", lw=1)
        panels[1].plot(eps255, width, "o-", color=c, label=f"$1-\\alpha$={lv:g}")
        panels[2].plot(eps255, need, "o-", color=c, label=f"coverage {lv:g}")
    panels[0].set_ylabel("coverage of calibrated set")
    panels[1].set_ylabel("mean width $2q\\sigma$ (m)")
    panels[2].set_ylabel("mean width needed (m)")
    for k, ax in enumerate(panels):
        ax.set_xlabel("FGSM $\\epsilon$ (x 1/255)")
        ax.set_xscale("symlog", linthresh=1)
        ax.set_xticks(eps255, [f"{e:g}" for e in eps255])
        ax.minorticks_off()
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        ax.set_title(
            ["(c) coverage vs $\\epsilon$", "(d) interval width vs $\\epsilon$", "(f) size needed"][k]
        )
    fig.savefig(out, dpi=120)
    plt.close(fig)


@dataclass
class ConditionView:
    """What fig. 6 shows of one test condition."""

    name: str
    d: NDArray[np.float64]
    mu: NDArray[np.float64]
    sigma: NDArray[np.float64]
    example: NDArray[np.uint8]
    """One left image (H, W, 3)."""
    metrics: dict[str, Any]
    """`evaluate_predictions(...)["ensemble"]` of the condition."""


def plot_ood(
    out: Path, views: Sequence[ConditionView], calibration_scores: NDArray[np.float64], level: float = 0.9
) -> None:
    """Fig. 6: per condition an example image and estimate vs truth with conformal intervals; summary bars."""
    plt = _plt()
    n = len(views)
    fig = plt.figure(figsize=(3.6 * n, 10), layout="constrained")
    f_img, f_sc, f_bar = fig.subfigures(3, 1, height_ratios=(0.8, 1.2, 1.0))
    q = float(conformal_quantile(calibration_scores, 1.0 - level))
    top = max(float(np.max(v.d)) for v in views)
    for v, ax in zip(views, f_img.subplots(1, n)):
        ax.imshow(v.example)
        ax.set_title(v.name, fontsize=10)
        ax.axis("off")
    for i, (v, ax) in enumerate(zip(views, f_sc.subplots(1, n, sharey=True))):
        order = np.argsort(v.d)
        sub = order[:: max(1, len(order) // 300)]  # thin for a readable errorbar plot
        ax.errorbar(
            v.d[sub], v.mu[sub], yerr=q * v.sigma[sub], fmt=".", ms=3, lw=0.5, color="purple", alpha=0.6
        )
        ax.plot([0, top], [0, top], "r--", lw=1)
        ax.set_xlabel("true headway (m)")
        if i == 0:
            ax.set_ylabel(f"$\\mu \\pm q\\sigma$, $1-\\alpha$={level:g} (m)")
        cov = next(s["coverage"] for s in v.metrics["intervals"] if s["level"] == level)
        ax.set_title(f"MAE {v.metrics['mae_m']:.2f} m, coverage {cov:.2f}", fontsize=9)
        ax.grid(alpha=0.3)
    names = [v.name for v in views]
    x = np.arange(n)
    levels = [s["level"] for s in views[0].metrics["intervals"]]
    w = 0.8 / len(levels)
    ax_c, ax_w, ax_m = f_bar.subplots(1, 3)
    for j, lv in enumerate(levels):
        cov = [v.metrics["intervals"][j]["coverage"] for v in views]
        wid = [v.metrics["intervals"][j]["mean_width_m"] for v in views]
        ax_c.bar(x + (j - (len(levels) - 1) / 2) * w, cov, w, label=f"{lv:g}")
        ax_w.bar(x + (j - (len(levels) - 1) / 2) * w, wid, w, label=f"{lv:g}")
        ax_c.axhline(lv, color=f"C{j}", ls=":", lw=1)
    ax_m.bar(x, [v.metrics["mae_m"] for v in views], 0.6, color="gray")
    for ax, title in ((ax_c, "coverage"), (ax_w, "mean interval width (m)"), (ax_m, "MAE (m)")):
        ax.set_xticks(x, names, rotation=20, fontsize=8)
        ax.set_title(title)
        ax.grid(alpha=0.3, axis="y")
    ax_c.legend(title="$1-\\alpha$", fontsize=7)
    ax_c.set_ylim(0.0, 1.02)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_pruning(out: Path, pruning: dict[str, Any]) -> None:
    """Fig. 3: per path nonzeros, bytes as stored and MAE per pruning iteration (0 = dense), from the report."""
    plt = _plt()
    records = pruning.get("records", [])
    if not records:
        raise ValueError("pruning report has no 'records'")
    names = list(dict.fromkeys(r["path"] for r in records))
    big = max(r["stored_bytes"] for r in records) >= 1e6
    unit, scale = ("MB", 1e6) if big else ("kB", 1e3)
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for i, name in enumerate(names):
        rs = sorted((r for r in records if r["path"] == name), key=lambda r: r["iteration"])
        it = [r["iteration"] for r in rs]
        c = PATH_COLORS[i % len(PATH_COLORS)]
        axes[0].plot(it, [r["nonzeros"] for r in rs], "o-", color=c, label=name)
        axes[1].plot(it, [r["stored_bytes"] / scale for r in rs], "o-", color=c, label=name)
        axes[1].axhline(rs[0]["dense_bytes"] / scale, color=c, ls=":", lw=1)
        axes[2].plot(it, [r["mae_m"] for r in rs], "o-", color=c, label=name)
        for ax in axes:
            ax.set_xticks(it)
    ens_mae = pruning.get("ensemble_mae_m", [])
    if ens_mae:
        axes[2].plot(range(len(ens_mae)), ens_mae, "s-", color="purple", label="ensemble")
    titles = (
        "(a) head weights, nonzeros",
        f"(b) head storage ({unit}, as stored; dotted: dense)",
        "(c) test MAE (m)",
    )
    for ax, title in zip(axes, titles):
        ax.set_title(title)
        ax.set_xlabel("pruning iteration (0 = dense)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_yscale("log")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
