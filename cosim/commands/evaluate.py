"""`cosim evaluate`: the deep ensemble's evaluation (issue section 4, the paper's Figs. 3-6).

Renders fresh test sets from SUMO scene records (in distribution; rain, night and the unseen lead appearance out
of distribution), a headway trajectory sweeping 5 -> 60 -> 5 m, runs the metrics of `perception.evaluation` on the
pruned (shipped) ensemble and, where available, the dense one, attacks the test set with FGSM, and writes
results.json, results.md and the figures into --out.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from perception import evaluation as ev
from perception.conformal import conformal_quantile

__all__ = ["EvaluationSettings", "register", "run_evaluation"]


@dataclass(frozen=True)
class EvaluationSettings:
    """Sizes of the evaluation; `quick()` is the profile for tests and smoke runs."""

    n_test: int = 5000
    """In-distribution test samples (issue: at least 5,000)."""
    n_ood: int = 2000
    """Samples per out-of-distribution set (rain, night, unseen lead)."""
    n_fgsm: int = 1000
    """Test samples attacked at each FGSM epsilon."""
    n_trajectory: int = 300
    """Frames of the 5 -> 60 -> 5 m trajectory (fig. 4)."""
    epsilons: tuple[float, ...] = ev.FGSM_EPSILONS
    """FGSM step sizes on [0, 1] images."""
    levels: tuple[float, ...] = ev.COVERAGE_LEVELS
    """Coverage levels 1 - alpha."""
    ood_intensities: tuple[float, ...] = (0.5, 1.0)
    """Rain and night intensities in [0, 1] of the OOD sets (one set per kind and intensity)."""
    batch_size: int = 128
    """Inference batch size (FGSM uses half of it)."""
    fgsm_objective: str = "mixture"
    """What FGSM ascends: "mixture" (NLL of the eq. 7 mixture) or "paths" (sum of the paths' eq. 6 NLLs)."""
    both_variants: bool = True
    """Run the OOD sets and FGSM on the dense ensemble too (when its checkpoints are found), not only on the
    pruned one."""
    latency_reps: int = 50
    """Timed single-pair calls for the latency figure (median reported); 0 skips the latency measurement."""

    def __post_init__(self) -> None:
        for name in ("n_test", "n_ood", "n_fgsm", "n_trajectory", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"EvaluationSettings.{name} must be >= 1 (got {getattr(self, name)})")
        if self.latency_reps < 0:
            raise ValueError(f"EvaluationSettings.latency_reps must be >= 0 (got {self.latency_reps})")
        if self.fgsm_objective not in ("mixture", "paths"):
            raise ValueError(
                f"EvaluationSettings.fgsm_objective must be 'mixture' or 'paths' (got {self.fgsm_objective!r})"
            )
        if not self.ood_intensities or not all(0.0 <= x <= 1.0 for x in self.ood_intensities):
            raise ValueError(
                f"EvaluationSettings.ood_intensities must be values in [0, 1] (got {self.ood_intensities})"
            )

    @classmethod
    def quick(cls) -> EvaluationSettings:
        return cls(
            n_test=200,
            n_ood=64,
            n_fgsm=32,
            n_trajectory=40,
            epsilons=(0.0, 2 / 255, 8 / 255),
            latency_reps=10,
        )


def ood_conditions(intensities: Sequence[float]) -> list[tuple[str, str, float, str]]:
    """(name, weather kind, intensity, lead style) of every test condition; "clear" is the in-distribution one."""
    out = [("clear", "clear", 0.0, "training")]
    for kind in ("rain", "night"):
        out += [(f"{kind} {x:g}", kind, float(x), "training") for x in intensities]
    out.append(("unseen lead", "clear", 0.0, "unseen"))
    return out


# ---------------------------------------------------------------------------------------------------- figures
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


# ------------------------------------------------------------------------------------------------ evaluation
# Scene seeds far from the small seeds that training and the tests use, so test scenes are fresh draws.
TEST_SEED_BASE = 7_000_000


def _split_seed(seed: int, k: int) -> int:
    return TEST_SEED_BASE + 100 * seed + k


def _bar(desc: str, total: int, enabled: bool) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="pair", disable=not enabled, leave=False, dynamic_ncols=True)


def _render(
    scenes: Any, weather: Any, lead_style: str, camera: Any, desc: str, enabled: bool
) -> tuple[Any, Any]:
    with _bar(f"render {desc}", len(scenes), enabled) as bar:
        done = [0]

        def step(n: int, _total: int) -> None:
            bar.update(n - done[0])
            done[0] = n

        left, right = scenes.render(weather=weather, lead_style=lead_style, camera=camera, progress=step)
        bar.update(len(scenes) - done[0])
    return left, right


def _predict(model: Any, left: Any, right: Any, desc: str, batch: int, enabled: bool) -> tuple[Any, Any]:
    mus, vars_ = [], []
    with _bar(f"predict {desc}", len(left), enabled) as bar:
        for s in range(0, len(left), batch):
            mu, var = model.predict_paths(left[s : s + batch], right[s : s + batch], batch_size=batch)
            mus.append(mu)
            vars_.append(var)
            bar.update(len(mu))
    return np.concatenate(mus), np.concatenate(vars_)


def _ckpt_dir(d: Path) -> Path:
    for cand in (d, d / "checkpoints", d / "work"):
        if any(cand.glob("ckpt_path*_*.pt")):
            return cand
    return d


def find_dense_dir(model_dir: Path | None) -> Path | None:
    """Where training left the dense checkpoints of ``model_dir``: fit_ensemble's default (model_dir/../checkpoints)
    or model_dir/work; None when neither holds any."""
    if model_dir is None:
        return None
    for cand in (model_dir / "work", model_dir.parent / "checkpoints"):
        if any(cand.glob("ckpt_path*_*.pt")):
            return cand
    return None


def load_dense(dense_dir: Path, template: Any) -> tuple[Any, list[int]]:
    """The pre-pruning ensemble from a training run's per-epoch checkpoints (``ckpt_path{i}_{name}.pt``).

    Training ships only the pruned heads; its last epoch checkpoints hold the dense paths (before pruning).
    ``dense_dir`` is the checkpoint folder or a folder holding it as checkpoints/ or work/. Returns the ensemble
    and the epoch each path's checkpoint was written after (to check it is the last one).
    """
    import torch

    from perception.ensemble import DeepEnsemble

    work = _ckpt_dir(dense_dir)
    dense = DeepEnsemble(template.spec)
    epochs = []
    for i, (path, pspec) in enumerate(zip(dense.path_modules, template.spec.paths)):
        ckpt = work / f"ckpt_path{i}_{pspec.name}.pt"
        if not ckpt.is_file():
            raise FileNotFoundError(f"{ckpt}: no dense checkpoint of path {i} ({pspec.name}) for --dense")
        state = torch.load(ckpt, map_location="cpu", weights_only=True)
        epochs.append(int(state.get("epoch", -1)))
        try:
            path.load_state_dict(state["model"])
        except RuntimeError as exc:
            raise ValueError(
                f"{ckpt}: does not match the architecture of the evaluated model: {exc}"
            ) from exc
    dense.eval()
    if getattr(template, "folded", False):
        dense.fold_batchnorm()  # evaluate both variants the same way the loop runs them
    return dense, epochs


def trajectory_scenes(scenes: Any, n_frames: int, lo_m: float = 5.0, hi_m: float = 60.0) -> Any:
    """A headway trajectory lo -> hi -> lo m (raised cosine) behind a lead placed in one highway scene.

    The background (ego, traffic in other lanes) is one recorded scene, its lane cleared ahead; the lead moves
    along the straight highway lane. Each frame has its own render seed.
    """
    from cosim.dataset import LEAD_SIZE_M

    hw = [
        i for i in range(len(scenes)) if str(scenes.network[i]) == "highway" and abs(scenes.ego[i, 2]) < 0.01
    ]
    if not hw:
        raise ValueError("trajectory_scenes: the scene set has no straight-driving highway scene")
    k = hw[0]
    base = scenes.subset(np.full(n_frames, k))
    phase = np.linspace(0.0, 2.0 * np.pi, n_frames)
    d = lo_m + (hi_m - lo_m) * 0.5 * (1.0 - np.cos(phase))
    ego = base.ego[0]
    c, s = math.cos(ego[2]), math.sin(ego[2])
    ahead = 0.5 * ego[3] + d + 0.5 * LEAD_SIZE_M[0]
    base.lead = np.column_stack(
        [
            ego[0] + ahead * c,
            ego[1] + ahead * s,
            np.full(n_frames, ego[2]),
            *(np.full(n_frames, v) for v in LEAD_SIZE_M),
        ]
    )
    base.has_lead = np.ones(n_frames, dtype=bool)
    base.headway_m = d
    base.seed = base.seed[0] + np.arange(n_frames, dtype=np.int64)
    # Clear the ego's lane ahead (the recorded scene may have had its own lead or traffic there).
    rel = base.others[0, :, :2] - ego[:2]
    fwd, lat = rel @ np.array([c, s]), rel @ np.array([-s, c])
    keep = ~((np.abs(lat) < 2.5) & (fwd > -ego[3]) & (fwd < hi_m + 20.0)) & ~np.isnan(fwd)
    idx = np.nonzero(keep[: int(base.others_n[0])])[0]
    others = np.full_like(base.others, np.nan)
    vids = np.full_like(base.others_vid, "")
    others[:, : len(idx)] = base.others[0, idx]
    vids[:, : len(idx)] = base.others_vid[0, idx]
    base.others, base.others_vid = others, vids
    base.others_n = np.full(n_frames, len(idx), dtype=np.int64)
    return base


def _latency(model: Any, left: Any, right: Any, reps: int) -> dict[str, float]:
    """Median latency of one stereo pair on one thread; batch-64 throughput on one and on two threads.

    On a shared machine the two-thread figure can be far below the one-thread one (OpenMP spin-waiting).
    """
    import torch

    threads = torch.get_num_threads()
    out: dict[str, float] = {}
    try:
        torch.set_num_threads(1)
        model.estimate(left[:1], right[:1])
        ts = []
        for _ in range(reps):
            t0 = time.perf_counter()
            model.estimate(left[:1], right[:1])
            ts.append(time.perf_counter() - t0)
        out["pair_1thread_median_ms"] = 1e3 * float(np.median(ts))
        b = min(64, len(left))
        n_rep = max(1, min(5, reps // 10))
        for n_threads in (1, 2):
            torch.set_num_threads(n_threads)
            model.estimate(left[:b], right[:b])
            t0 = time.perf_counter()
            for _ in range(n_rep):
                model.estimate(left[:b], right[:b])
            out[f"batch{b}_{n_threads}thread_pairs_per_s"] = n_rep * b / (time.perf_counter() - t0)
    finally:
        torch.set_num_threads(threads)
    return out


def _card_facts(card: dict[str, Any]) -> dict[str, Any]:
    """Training time, latency and data facts the model card records (whatever keys it has)."""
    training = card.get("training", {})
    facts: dict[str, Any] = {
        "profile": training.get("profile", {}).get("name"),
        "timings_s": training.get("timings_s", {}),
        "n_train": training.get("n_train"),
        "n_calibration": training.get("n_calibration"),
    }
    for key, value in card.items():
        if "latency" in key or "throughput" in key:
            facts[key] = value
    return facts


def scene_groups(scenes: Any, range_m: float) -> dict[str, NDArray[np.bool_]]:
    """Masks for conditional coverage: true-headway bins, free road (no lead: label range_m), network."""
    d = np.asarray(scenes.headway_m, dtype=np.float64)
    free = ~np.asarray(scenes.has_lead, dtype=bool)
    groups: dict[str, NDArray[np.bool_]] = {}
    top = max(hi for _, hi in ev.HEADWAY_BINS_M)
    for lo, hi in ev.HEADWAY_BINS_M:
        groups[f"lead {lo:g}-{hi:g} m"] = ~free & (d >= lo) & ((d < hi) | ((hi == top) & (d == hi)))
    groups[f"lead beyond {top:g} m"] = ~free & (d > top)
    groups[f"free road (label {range_m:g} m)"] = free
    for net in sorted(set(str(x) for x in scenes.network)):
        groups[f"network {net}"] = np.asarray(scenes.network) == net
    return groups


def _coverage_tests(metrics: dict[str, Any], n_cal: int) -> list[dict[str, Any]]:
    return [
        asdict(ev.coverage_test(s["n_covered"], s["n"], n_cal, s["level"]))
        for s in metrics["ensemble"]["intervals"]
    ]


def run_evaluation(
    model_dir: Path | None,
    out_dir: Path,
    settings: EvaluationSettings,
    seed: int = 0,
    dense_dir: Path | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Run the whole evaluation and write results.json, results.md and the figures into ``out_dir``."""
    import torch

    from cosim.dataset import SceneSettings, generate_scenes
    from cosim.render import CameraSpec, WeatherSpec
    from perception.ensemble import load_ensemble, read_card

    t_start = time.perf_counter()
    out_dir.mkdir(parents=True, exist_ok=True)
    pruned = load_ensemble(model_dir)
    card = read_card(model_dir)
    camera = CameraSpec(**pruned.camera) if pruned.camera else None
    # Draw test scenes the way the training data were drawn (the card records the settings).
    scene_settings = SceneSettings(**card["data"]["settings"]) if "settings" in card.get("data", {}) else None
    dense: Any = None
    dense_epochs: list[int] = []
    dense_source = None
    if dense_dir is None and "dense_heads.pt" in card.get("files", {}):
        # The weights carry the heads from before pruning: backbones are shared, so that is the dense ensemble.
        dense = load_ensemble(model_dir, variant="dense")
        dense_source = f"{model_dir or 'perception/weights'}/dense_heads.pt"
    else:
        if dense_dir is None:
            dense_dir = find_dense_dir(model_dir)
        if dense_dir is not None:
            dense, dense_epochs = load_dense(dense_dir, pruned)
            dense_source = str(dense_dir)
    names = pruned.path_names
    scores = np.asarray(pruned.calibration_scores, dtype=np.float64)
    if scores.size == 0:
        raise ValueError(f"{model_dir or 'shipped weights'}: the ensemble has no calibration scores")
    levels = settings.levels
    b = settings.batch_size
    results: dict[str, Any] = {
        "model_dir": str(model_dir) if model_dir is not None else "perception/weights (shipped)",
        "seed": seed,
        "settings": asdict(settings),
        "n_calibration": int(scores.size),
        "dense_dir": dense_source,
        "dense_checkpoint_epochs": dense_epochs,
        "profile_epochs": card.get("training", {}).get("profile", {}).get("epochs"),
        "path_names": names,
        "card": _card_facts(card),
    }

    stage_s: dict[str, float] = {}
    t_stage = time.perf_counter()
    # In distribution: fresh scenes, clear weather, the training lead.
    test = generate_scenes(settings.n_test, seed=_split_seed(seed, 1), settings=scene_settings)
    t_left, t_right = _render(test, None, "training", camera, "test", progress)
    d_test = test.headway_m
    mu_p, var_p = _predict(pruned, t_left, t_right, "test (pruned)", b, progress)
    groups = scene_groups(test, pruned.range_m)
    results["in_distribution"] = {
        "pruned": ev.evaluate_predictions(mu_p, var_p, d_test, scores, names, groups=groups)
    }
    results["in_distribution"]["pruned"]["coverage_tests"] = _coverage_tests(
        results["in_distribution"]["pruned"], int(scores.size)
    )
    dense_scores = None
    if dense is not None:
        # The dense ensemble has no stored calibration: calibrate it on a fresh calibration draw.
        cal = generate_scenes(settings.n_test, seed=_split_seed(seed, 2), settings=scene_settings)
        c_left, c_right = _render(cal, None, "training", camera, "dense calibration", progress)
        mu_c, var_c = _predict(dense, c_left, c_right, "calibration (dense)", b, progress)
        mu_cm, var_cm = ev.mixture(mu_c, var_c)
        dense_scores = np.sort(np.abs(mu_cm - cal.headway_m) / np.sqrt(var_cm))
        mu_d, var_d = _predict(dense, t_left, t_right, "test (dense)", b, progress)
        results["in_distribution"]["dense"] = ev.evaluate_predictions(
            mu_d, var_d, d_test, dense_scores, names
        )
        results["in_distribution"]["dense"]["n_calibration"] = int(dense_scores.size)
        results["in_distribution"]["dense"]["coverage_tests"] = _coverage_tests(
            results["in_distribution"]["dense"], int(dense_scores.size)
        )

    stage_s["in_distribution"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    # Out of distribution: the same scene records, rendered under other conditions.
    n_ood = min(settings.n_ood, len(test))
    sub = test.subset(np.arange(n_ood))
    d_sub = sub.headway_m
    ex_k = int(np.argmin(np.abs(d_sub - 15.0)))  # example image: a lead about 15 m ahead
    # (key suffix, model, calibration scores, clean predictions) of every variant that gets OOD and FGSM.
    evals: list[tuple[str, Any, NDArray[np.float64], Any, Any]] = [("", pruned, scores, mu_p, var_p)]
    if dense is not None and dense_scores is not None and settings.both_variants:
        evals.append(("_dense", dense, dense_scores, mu_d, var_d))
    views: dict[str, list[ConditionView]] = {key: [] for key, *_ in evals}
    for key, *_ in evals:
        results["ood" + key] = {}
    sub_groups = scene_groups(sub, pruned.range_m)
    for name, kind, intensity, style in ood_conditions(settings.ood_intensities):
        wx = WeatherSpec(kind, intensity) if kind != "clear" else None
        if name == "clear":
            left, right = t_left[:n_ood], t_right[:n_ood]
        else:
            left, right = _render(sub, wx, style, camera, name, progress)
        for key, model, sc, mu_clean, var_clean in evals:
            if name == "clear":
                mp, vp = mu_clean[:n_ood], var_clean[:n_ood]
            else:
                mp, vp = _predict(model, left, right, name + key.replace("_", " "), b, progress)
            metrics = ev.evaluate_predictions(mp, vp, d_sub, sc, names, groups=sub_groups)
            results["ood" + key][name] = metrics
            mu, var = ev.mixture(mp, vp)
            views[key].append(ConditionView(name, d_sub, mu, np.sqrt(var), left[ex_k], metrics["ensemble"]))

    stage_s["ood"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    # FGSM on both images, clean calibration kept (the loop would not know it is attacked).
    n_fgsm = min(settings.n_fgsm, len(test))
    left01 = ev.to_unit_tensor(t_left[:n_fgsm])
    right01 = ev.to_unit_tensor(t_right[:n_fgsm])
    ex_eps = max(settings.epsilons)
    fgsm_records: dict[str, list[ev.FGSMRecord]] = {}
    fgsm_examples: dict[str, tuple[NDArray[np.float64], ...]] = {}
    for key, model, sc, _, _ in evals:
        forward = ev.unit_forward(model.forward_tensors, model.spec.pixel_mean, model.spec.pixel_std)
        with _bar("FGSM" + key.replace("_", " "), n_fgsm * len(settings.epsilons), progress) as bar:
            records = ev.fgsm_sweep(
                forward,
                left01,
                right01,
                d_test[:n_fgsm],
                sc,
                settings.epsilons,
                levels,
                objective=settings.fgsm_objective,  # type: ignore[arg-type]
                batch_size=max(1, b // 2),
                progress=bar.update,
            )
        fgsm_records[key] = records
        results["fgsm" + key] = {
            "n": n_fgsm,
            "objective": settings.fgsm_objective,
            "records": [asdict(r) for r in records],
        }
        al, ar = ev.fgsm_perturb(
            forward,
            left01[:1],
            right01[:1],
            torch.as_tensor(d_test[:1]).float(),
            ex_eps,
            settings.fgsm_objective,  # type: ignore[arg-type]
        )
        fgsm_examples[key] = tuple(
            x[0].permute(1, 2, 0).numpy().astype(np.float64) for x in (left01[:1], al, right01[:1], ar)
        )

    stage_s["fgsm"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    # Trajectory 5 -> 60 -> 5 m (fig. 4).
    # Background: a straight-driving highway scene of its own draw (the test set may hold none).
    traj = trajectory_scenes(
        generate_scenes(30, seed=_split_seed(seed, 3), settings=scene_settings, networks=("highway",)),
        settings.n_trajectory,
    )
    tr_left, tr_right = _render(traj, None, "training", camera, "trajectory", progress)
    t_s = 0.1 * np.arange(settings.n_trajectory, dtype=np.float64)
    variants = []
    if dense is not None and dense_scores is not None:
        mu_t, var_t = _predict(dense, tr_left, tr_right, "trajectory (dense)", b, progress)
        variants.append(TrajectoryPrediction("before pruning", mu_t, var_t, dense_scores))
    mu_t, var_t = _predict(pruned, tr_left, tr_right, "trajectory (pruned)", b, progress)
    variants.append(
        TrajectoryPrediction(
            "after pruning" if dense is not None else "shipped (pruned)", mu_t, var_t, scores
        )
    )
    # Keep the per-frame predictions: fig. 4 can be redrawn without re-running the ensemble.
    arrays: dict[str, Any] = {
        "t_s": t_s,
        "headway_m": traj.headway_m,
        "labels": np.array([v.label for v in variants]),
    }
    for i, v in enumerate(variants):
        arrays.update(
            {f"mu_paths_{i}": v.mu_paths, f"var_paths_{i}": v.var_paths, f"scores_{i}": v.calibration_scores}
        )
    np.savez_compressed(out_dir / "trajectory.npz", **arrays)
    results["trajectory"] = {
        v.label: ev.evaluate_predictions(
            v.mu_paths, v.var_paths, traj.headway_m, v.calibration_scores, names
        )["ensemble"]
        for v in variants
    }

    stage_s["trajectory"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    results["latency"] = (
        _latency(pruned, t_left, t_right, settings.latency_reps) if settings.latency_reps else {}
    )
    results["pruning"] = card.get("training", {}).get("pruning")

    stage_s["latency"], t_stage = time.perf_counter() - t_stage, time.perf_counter()
    figs = {
        "fig4_trajectory": out_dir / "fig4_trajectory.png",
        "fig5_fgsm": out_dir / "fig5_fgsm.png",
        "fig6_ood": out_dir / "fig6_ood.png",
    }
    plot_trajectory(figs["fig4_trajectory"], t_s, traj.headway_m, variants, names, levels)
    for key, _, sc, _, _ in evals:
        if key:
            figs["fig5_fgsm" + key] = out_dir / f"fig5_fgsm{key}.png"
            figs["fig6_ood" + key] = out_dir / f"fig6_ood{key}.png"
        plot_fgsm(figs["fig5_fgsm" + key], fgsm_records[key], fgsm_examples[key], ex_eps)
        plot_ood(figs["fig6_ood" + key], views[key], sc)
    if results["pruning"] and results["pruning"].get("records"):
        figs["fig3_pruning"] = out_dir / "fig3_pruning.png"
        plot_pruning(figs["fig3_pruning"], results["pruning"])
    results["figures"] = {k: v.name for k, v in figs.items()}
    stage_s["figures"] = time.perf_counter() - t_stage
    results["stage_wall_s"] = stage_s
    results["wall_s"] = time.perf_counter() - t_start
    (out_dir / "results.json").write_text(json.dumps(_jsonable(results), indent=1) + "\n")
    (out_dir / "results.md").write_text(results_markdown(results))
    return results


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        v = float(x)
        return v if math.isfinite(v) else str(v)  # JSON has no inf/nan
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    return x


# ---------------------------------------------------------------------------------------------------- tables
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
    return "\n".join(out)


# ------------------------------------------------------------------------------------------------------- CLI
def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "evaluate",
        help="evaluate the deep ensemble: MAE, coverage, FGSM, OOD; figures and a results table",
        description="Render fresh test sets from SUMO scenes, evaluate the ensemble in distribution, under FGSM "
        "and out of distribution (rain, night, unseen lead), and write results.json, results.md and figures.",
    )
    p.add_argument(
        "--model",
        type=Path,
        default=None,
        metavar="DIR",
        help="weights directory (default: the shipped weights)",
    )
    p.add_argument(
        "--dense",
        type=Path,
        default=None,
        metavar="DIR",
        help="folder with the training run's dense per-path checkpoints (ckpt_path*.pt), to compare before/after "
        "pruning (default: MODEL/../checkpoints or MODEL/work if present)",
    )
    p.add_argument(
        "--out",
        type=Path,
        default=Path("runs/evaluate"),
        metavar="DIR",
        help="output directory (default: runs/evaluate)",
    )
    p.add_argument("--quick", action="store_true", help="small sets (smoke test, seconds)")
    p.add_argument("--seed", type=int, default=0, metavar="N", help="seed of the test scene draws")
    p.add_argument(
        "--n-test",
        type=int,
        default=None,
        metavar="N",
        help="override the number of in-distribution test scenes",
    )
    p.add_argument(
        "--fgsm-objective",
        choices=("mixture", "paths"),
        default="mixture",
        help="FGSM ascends the NLL of the ensemble mixture (default) or the sum of the paths' NLLs",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.set_defaults(func=_main)


def _main(args: argparse.Namespace) -> int:
    from dataclasses import replace

    settings = EvaluationSettings.quick() if args.quick else EvaluationSettings()
    if args.n_test is not None:
        settings = replace(settings, n_test=args.n_test)
    settings = replace(settings, fgsm_objective=args.fgsm_objective)
    res = run_evaluation(
        args.model, args.out, settings, seed=args.seed, dense_dir=args.dense, progress=not args.no_progress
    )
    ens = res["in_distribution"]["pruned"]["ensemble"]
    cov = ", ".join(f"{s['level']:g}: {s['coverage']:.3f}" for s in ens["intervals"])
    print(
        f"ensemble MAE {ens['mae_m']:.2f} m; coverage {cov}; wrote {args.out}/results.json, results.md, figures"
    )
    return 0
