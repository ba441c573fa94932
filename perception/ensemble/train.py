"""Training of the deep ensemble: profiles, the per-path loop with per-epoch checkpoints and resume, then
pruning (section 5.1), calibration (Prop. 1) and the saved artefacts.

The paths are trained one after the other, each from its own seed. Per path: AdamW with a linear warm-up and a
cosine decay of the learning rate over all steps, squared error on the mean for the first
``mse_warmup_epochs`` (it avoids an early NLL plateau), then the Gaussian NLL of eq. 6. Labels are d / range_m.
Shuffling uses a generator seeded by (seed, path, epoch), so a run resumed from an epoch checkpoint continues
exactly where the interrupted one stood.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray

from perception.ensemble.io import save_ensemble
from perception.ensemble.models import (
    DeepEnsemble,
    EnsembleSpec,
    HeadwayPath,
    PathSpec,
    gaussian_nll,
    mixture,
)
from perception.ensemble.prune import PruneReport, prune_heads

ProgressFn = Callable[[str, int, int, dict[str, float]], None]
"""progress(stage, done, total, info): stage names the work ("train mobilenet_v2", "prune", ...)."""

COVERAGE_LEVELS = (0.8, 0.9, 0.95)
MAE_BINS_M = ((2.0, 10.0), (10.0, 20.0), (2.0, 20.0), (20.0, 40.0), (40.0, 60.0), (60.0, 70.0))


@dataclass(frozen=True)
class TrainProfile:
    """A training recipe: data sizes, architectures, optimiser and pruning settings."""

    name: str
    n_train: int
    """Training scenes (the paper: 29,580)."""
    n_cal: int
    """Calibration scenes (the paper: 10,000)."""
    n_test: int
    """In-distribution test scenes (at least 5,000 for the full profile)."""
    paths: tuple[PathSpec, ...]
    epochs: tuple[int, ...]
    """Training epochs per path (same order as ``paths``)."""
    batch_size: int = 64
    lr: float = 2e-3
    """Peak AdamW learning rate."""
    weight_decay: float = 1e-4
    warmup_steps: int = 100
    """Linear learning-rate warm-up, optimiser steps."""
    mse_warmup_epochs: float = 1.0
    """Epochs trained with squared error on the mean before switching to the NLL (may be fractional)."""
    prune_iterations: int = 6
    prune_fraction: float = 0.5
    finetune_epochs: int = 5
    finetune_lr: float = 1e-3
    range_m: float = 70.0
    """Headway for "no lead within range"; labels are saturated there and divided by it."""
    threads: int = 1
    """torch intra-op threads per process. One: on a shared 2-core machine, two OpenMP threads spin at every
    barrier while the other is descheduled and ran 10-20x slower than one thread in our measurements."""
    workers: int = 3
    """Paths trained at the same time, one process each (1 = in this process)."""
    prune_train_max: int | None = None
    """Fine-tune the pruned heads on at most this many training samples (a seeded random subset; None = all):
    the embeddings and fine-tuning epochs cost in proportion."""
    scenes: str = "paper"
    """Scene distribution the integrator draws the data from: "paper" (clear weather, the paper's fixed lead, the
    two shipped networks) or "all_conditions" (cosim.dataset.ALL_CONDITIONS: domain-randomised)."""
    time_budget_s: float | None = None
    """Wall-clock budget of each path's training, seconds (None: train every epoch). With a budget the schedule
    runs on max(step fraction, time fraction): the learning rate decays to zero and the path stops when the
    budget is spent, so a budgeted run always ends with annealed weights (``epochs`` become upper bounds).
    Budgeted runs are not bit-reproducible (how far a path gets depends on the machine's load)."""

    def __post_init__(self) -> None:
        if len(self.paths) != len(self.epochs):
            raise ValueError(
                f"TrainProfile.epochs needs one entry per path ({len(self.paths)}), got {self.epochs}"
            )
        for key in ("n_train", "n_cal", "n_test", "batch_size", "threads", "workers"):
            if getattr(self, key) < 1:
                raise ValueError(f"TrainProfile.{key} must be >= 1 (got {getattr(self, key)})")
        if any(e < 1 for e in self.epochs):
            raise ValueError(f"TrainProfile.epochs must all be >= 1 (got {self.epochs})")
        if not self.lr > 0:
            raise ValueError(f"TrainProfile.lr must be > 0 (got {self.lr})")
        if self.scenes not in ("paper", "all_conditions"):
            raise ValueError(f"TrainProfile.scenes must be 'paper' or 'all_conditions' (got {self.scenes!r})")
        if self.time_budget_s is not None and not self.time_budget_s > 0:
            raise ValueError(f"TrainProfile.time_budget_s must be > 0 or None (got {self.time_budget_s})")

    def with_stereo(self, stereo: str) -> TrainProfile:
        return replace(self, paths=tuple(replace(p, stereo=stereo) for p in self.paths))

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["paths"] = [p.to_dict() for p in self.paths]
        d["epochs"] = list(self.epochs)
        return d


_FULL_PATHS = (  # sized for <= 10 ms per pair for all three on one CPU core (benchmarks/perception.py)
    PathSpec("mobilenet_v2", width_mult=0.5, depth_mult=0.5),
    PathSpec("mobilenet_v3", width_mult=0.75),
    PathSpec("efficientnet", width_mult=0.5, depth_mult=0.5),
)

PROFILES: dict[str, TrainProfile] = {
    "quick": TrainProfile(
        name="quick",
        n_train=1000,
        n_cal=400,
        n_test=400,
        paths=(
            PathSpec("mobilenet_v2", width_mult=0.25, embed_dim=64, hidden=(64, 32)),
            PathSpec("mobilenet_v3", width_mult=0.25, embed_dim=64, hidden=(64, 32)),
            PathSpec("efficientnet", width_mult=0.25, depth_mult=0.25, embed_dim=64, hidden=(64, 32)),
        ),
        epochs=(2, 2, 2),
        batch_size=32,
        lr=3e-3,
        warmup_steps=20,
        mse_warmup_epochs=0.5,
        prune_iterations=2,
        finetune_epochs=1,
    ),
    "full": TrainProfile(
        name="full",
        n_train=29_580,
        n_cal=10_000,
        n_test=5_000,
        paths=_FULL_PATHS,
        epochs=(10, 12, 8),
    ),
    # The all-conditions ensemble: the full profile's paths on domain-randomised scenes, time-boxed so that the
    # whole recipe fits 90 min on a quiet 2-core machine (the shipped one: 4,611 s per path, 82 min end to end;
    # epochs are upper bounds, the budget anneals and stops each path).
    "all_conditions": TrainProfile(
        name="all_conditions",
        n_train=24_000,
        n_cal=8_000,
        n_test=3_000,
        paths=_FULL_PATHS,
        epochs=(30, 30, 24),
        finetune_epochs=2,
        prune_train_max=8_000,
        scenes="all_conditions",
        time_budget_s=4600.0,
    ),
}


def get_profile(name: str) -> TrainProfile:
    if name not in PROFILES:
        raise ValueError(f"unknown training profile {name!r}; valid: {sorted(PROFILES)}")
    return PROFILES[name]


@dataclass
class StereoSplit:
    """One split of rendered data: uint8 (n, H, W, 3) left/right images and headways in metres."""

    left: NDArray[np.uint8]
    right: NDArray[np.uint8]
    headway_m: NDArray[np.float64]

    def __post_init__(self) -> None:
        n = len(self.headway_m)
        if self.left.shape != self.right.shape or len(self.left) != n:
            raise ValueError(
                f"StereoSplit: left {self.left.shape}, right {self.right.shape} and headway ({n},) disagree"
            )

    def __len__(self) -> int:
        return len(self.headway_m)


@dataclass
class FitResult:
    ensemble: DeepEnsemble
    report: dict[str, Any] = field(default_factory=dict)


BUDGET_FILE = "time_budget_s.txt"
"""In a training's checkpoint folder: seconds that override the profile's time budget of every path, re-read
every 20 s by a budgeted run (write a larger number to let a running training go on, a smaller one to stop it)."""


def _lr_at(step: int, total: int, profile: TrainProfile, time_frac: float = 0.0) -> float:
    """Linear warm-up, then cosine decay over max(step fraction, ``time_frac``) (the latter with a budget)."""
    if step < profile.warmup_steps:
        return profile.lr * (step + 1) / profile.warmup_steps
    frac = max((step - profile.warmup_steps) / max(1, total - profile.warmup_steps), time_frac)
    return profile.lr * 0.5 * (1.0 + math.cos(math.pi * min(1.0, frac)))


def _ckpt_path(work: Path, index: int, name: str) -> Path:
    return work / f"ckpt_path{index}_{name}.pt"


def train_path(
    path: HeadwayPath,
    index: int,
    data: StereoSplit,
    spec: EnsembleSpec,
    profile: TrainProfile,
    epochs: int,
    seed: int,
    work_dir: Path | None = None,
    resume: bool = False,
    progress: ProgressFn | None = None,
) -> list[dict[str, float]]:
    """Train one path in place; checkpoint after every epoch into ``work_dir``; return per-epoch history."""
    from perception.ensemble.models import to_input

    torch.manual_seed(seed * 1000 + index)
    path.train()
    opt = torch.optim.AdamW(path.parameters(), lr=profile.lr, weight_decay=profile.weight_decay)
    history: list[dict[str, float]] = []
    start_epoch = 0
    elapsed0 = 0.0  # training seconds already spent (resumed runs), counted against the time budget
    ckpt = None if work_dir is None else _ckpt_path(Path(work_dir), index, path.spec.name)
    if ckpt is not None:
        ckpt.parent.mkdir(parents=True, exist_ok=True)
    if resume and ckpt is not None and ckpt.is_file():
        state = torch.load(ckpt, map_location="cpu", weights_only=True)
        path.load_state_dict(state["model"])
        opt.load_state_dict(state["opt"])
        start_epoch = int(state["epoch"])
        history = [dict(h) for h in state["history"]]
        elapsed0 = float(state.get("elapsed_s", sum(h["wall_s"] for h in history)))
    n = len(data)
    steps_per_epoch = math.ceil(n / profile.batch_size)
    total_steps = steps_per_epoch * epochs
    y_all = torch.from_numpy(np.minimum(data.headway_m, profile.range_m) / profile.range_m).float()
    stage = f"train {path.spec.name}"
    budget = [profile.time_budget_s]
    budget_file = None if work_dir is None else Path(work_dir) / BUDGET_FILE
    checked = [0.0]
    t_run = time.perf_counter()
    mse_frac = profile.mse_warmup_epochs / epochs

    def time_frac() -> float:
        now = time.perf_counter()
        if budget[0] is not None and budget_file is not None and now - checked[0] > 20.0:
            checked[0] = now  # a running budgeted training can be given more or less time (BUDGET_FILE)
            try:
                budget[0] = max(1.0, float(budget_file.read_text().strip()))
            except (OSError, ValueError):
                pass
        return 0.0 if budget[0] is None else (elapsed0 + now - t_run) / budget[0]

    out_of_time = False
    for epoch in range(start_epoch, epochs):
        t0 = time.perf_counter()
        gen = np.random.default_rng([seed, index, epoch])
        perm = gen.permutation(n)
        sum_loss, sum_abs, count = 0.0, 0.0, 0
        for b in range(steps_per_epoch):
            step = epoch * steps_per_epoch + b
            tf = time_frac()
            if tf >= 1.0:
                out_of_time = True
                break
            for g in opt.param_groups:
                g["lr"] = _lr_at(step, total_steps, profile, tf)
            idx = np.sort(perm[b * profile.batch_size : (b + 1) * profile.batch_size])
            left = to_input(data.left[idx], spec)
            right = to_input(data.right[idx], spec)
            y = y_all[idx]
            mu, var = path(left, right)
            if step < profile.mse_warmup_epochs * steps_per_epoch and tf < mse_frac:
                loss = torch.mean((mu - y) ** 2)
            else:
                loss = gaussian_nll(mu, var, y)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(path.parameters(), 5.0)
            opt.step()
            sum_loss += float(loss.detach()) * len(idx)
            sum_abs += float(torch.sum(torch.abs(mu.detach() - y))) * profile.range_m
            count += len(idx)
            if progress is not None:
                progress(
                    stage,
                    step + 1,
                    total_steps,
                    {"epoch": epoch + 1, "loss": sum_loss / count, "mae_m": sum_abs / count},
                )
        if count:
            history.append(
                {
                    "epoch": epoch + count / n,  # fractional when the time budget ended it
                    "loss": sum_loss / count,
                    "train_mae_m": sum_abs / count,
                    "wall_s": time.perf_counter() - t0,
                }
            )
        if ckpt is not None:  # write then rename: an interruption never leaves a torn checkpoint
            tmp = ckpt.with_suffix(".tmp")
            torch.save(
                {
                    "model": path.state_dict(),
                    "opt": opt.state_dict(),
                    # Out of time: the path is finished (its schedule has annealed), a resume does not go on.
                    "epoch": epochs if out_of_time else epoch + 1,
                    "history": history,
                    "elapsed_s": elapsed0 + time.perf_counter() - t_run,
                    "stopped_by_budget": out_of_time,
                },
                tmp,
            )
            tmp.replace(ckpt)
        if out_of_time:
            break
    path.eval()
    return history


def _worker_main(job: dict[str, Any], queue: Any) -> None:
    """Entry of a training process: one path, data memory-mapped from the .npy files the parent wrote."""
    try:
        torch.set_num_threads(job["profile"].threads)
        data = StereoSplit(
            np.load(job["left"], mmap_mode="r"), np.load(job["right"], mmap_mode="r"), np.load(job["headway"])
        )
        spec: EnsembleSpec = job["spec"]
        i: int = job["index"]
        path = HeadwayPath(spec.paths[i], spec.image_hw)
        path.load_state_dict(torch.load(job["init"], map_location="cpu", weights_only=True))
        last = [0.0]

        def report(stage: str, done: int, total: int, info: dict[str, float]) -> None:
            now = time.perf_counter()
            if done == total or now - last[0] > 1.0:
                last[0] = now
                queue.put(("progress", i, (stage, done, total, info)))

        t0 = time.perf_counter()
        hist = train_path(
            path,
            i,
            data,
            spec,
            job["profile"],
            job["epochs"],
            job["seed"],
            work_dir=Path(job["work"]),
            resume=job["resume"],
            progress=report,
        )
        queue.put(("done", i, (hist, time.perf_counter() - t0)))
    except BaseException as exc:  # the parent must learn of any failure, not wait forever
        import traceback

        queue.put(("error", job["index"], f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"))


def _train_paths_in_workers(
    ens: DeepEnsemble,
    train: StereoSplit,
    spec: EnsembleSpec,
    profile: TrainProfile,
    seed: int,
    work: Path,
    resume: bool,
    progress: ProgressFn | None,
) -> tuple[dict[str, list[dict[str, float]]], dict[str, float]]:
    """Train the paths in ``profile.workers`` spawned processes (one thread each), longest job first."""
    import multiprocessing as mp
    import queue as queue_mod

    files = {k: work / f"train_{k}.npy" for k in ("left", "right", "headway")}
    for k, arr in (("left", train.left), ("right", train.right), ("headway", train.headway_m)):
        np.save(files[k], np.ascontiguousarray(arr), allow_pickle=False)
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    jobs: list[dict[str, Any]] = []
    for i, (path, epochs) in enumerate(zip(ens.path_modules, profile.epochs)):
        init = work / f"init_path{i}_{path.spec.name}.pt"
        torch.save(path.state_dict(), init)
        jobs.append(
            {
                "index": i,
                "spec": spec,
                "profile": profile,
                "epochs": epochs,
                "seed": seed,
                "work": str(work),
                "resume": resume,
                "init": str(init),
                **{k: str(v) for k, v in files.items()},
            }
        )
    # rough cost per epoch by backbone (MobileNetV3 is about half the others), longest jobs first
    jobs.sort(
        key=lambda j: -j["epochs"] * (0.5 if spec.paths[j["index"]].backbone == "mobilenet_v3" else 1.0)
    )
    pending = list(jobs)
    running: dict[int, Any] = {}
    histories: dict[str, list[dict[str, float]]] = {}
    times: dict[str, float] = {}
    try:
        while pending or running:
            while pending and len(running) < profile.workers:
                job = pending.pop(0)
                proc = ctx.Process(target=_worker_main, args=(job, q), daemon=True)
                proc.start()
                running[int(job["index"])] = proc
            try:
                kind, i, payload = q.get(timeout=5.0)
            except queue_mod.Empty:
                for i, proc in list(running.items()):
                    if not proc.is_alive() and proc.exitcode not in (0, None):
                        raise RuntimeError(
                            f"training process of path {i} died (exit code {proc.exitcode})"
                        ) from None
                continue
            if kind == "progress" and progress is not None:
                progress(*payload)
            elif kind == "done":
                name = spec.paths[i].name
                histories[name], times[name] = payload
                running.pop(i).join()
            elif kind == "error":
                raise RuntimeError(f"training of path {i} ({spec.paths[i].name}) failed: {payload}")
    finally:
        for proc in running.values():
            proc.terminate()
    for i, path in enumerate(ens.path_modules):
        state = torch.load(_ckpt_path(work, i, path.spec.name), map_location="cpu", weights_only=True)
        path.load_state_dict(state["model"])
    for f in files.values():
        f.unlink(missing_ok=True)
    return {p.name: histories[p.name] for p in spec.paths}, times


def embeddings(
    path: HeadwayPath, data: StereoSplit, spec: EnsembleSpec, batch_size: int = 256
) -> torch.Tensor:
    """Frozen-backbone embeddings z^(0) of a whole split (eval mode), for head fine-tuning."""
    from perception.ensemble.models import to_input

    path.eval()
    out = []
    with torch.inference_mode():
        for s in range(0, len(data), batch_size):
            out.append(
                path.embedding(
                    to_input(data.left[s : s + batch_size], spec),
                    to_input(data.right[s : s + batch_size], spec),
                )
            )
    return torch.cat(out).clone()


def conformal_coverage(
    scores_cal: NDArray[np.float64],
    mu: NDArray[np.float64],
    sigma: NDArray[np.float64],
    d: NDArray[np.float64],
) -> dict[str, dict[str, float]]:
    """Split-conformal coverage and mean interval width on a test split at COVERAGE_LEVELS."""
    from perception.conformal import conformal_quantile

    out = {}
    for level in COVERAGE_LEVELS:
        q = float(conformal_quantile(np.sort(scores_cal), 1.0 - level))
        covered = np.abs(mu - d) <= q * sigma
        out[f"{level:.2f}"] = {
            "q": q,
            "coverage": float(covered.mean()),
            "mean_width_m": float(np.mean(2 * q * sigma)),
        }
    return out


def mae_by_bin(mu: NDArray[np.float64], d: NDArray[np.float64]) -> dict[str, float]:
    out = {"all": float(np.mean(np.abs(mu - d)))}
    for lo, hi in MAE_BINS_M:
        sel = (d >= lo) & (d < hi)
        out[f"{lo:g}-{hi:g}"] = float(np.mean(np.abs(mu[sel] - d[sel]))) if sel.any() else float("nan")
    return out


def evaluate_split(ensemble: DeepEnsemble, data: StereoSplit) -> dict[str, Any]:
    """MAE overall and per bin for each path and the mixture, and conformal coverage, on one split."""
    mus, vars_ = ensemble.predict_paths(data.left, data.right)
    d = np.minimum(data.headway_m, ensemble.range_m)
    mu, var = mixture(mus, vars_)
    res: dict[str, Any] = {
        "paths": {name: mae_by_bin(mus[:, i], d) for i, name in enumerate(ensemble.path_names)},
        "ensemble": mae_by_bin(mu, d),
    }
    if len(ensemble.calibration_scores):
        res["coverage"] = conformal_coverage(ensemble.calibration_scores, mu, np.sqrt(var), d)
    return res


def fit_ensemble(
    profile: TrainProfile,
    train: StereoSplit,
    cal: StereoSplit,
    test: StereoSplit,
    out_dir: str | Path,
    seed: int = 0,
    camera: dict[str, Any] | None = None,
    resume: bool = False,
    progress: ProgressFn | None = None,
    card: dict[str, Any] | None = None,
    work_dir: str | Path | None = None,
) -> FitResult:
    """Train every path, prune the heads, calibrate and save into ``out_dir``.

    Per-epoch checkpoints go to ``work_dir`` (default ``out_dir/../checkpoints``); with ``resume`` a path
    restarts from its last checkpoint (a finished path is not retrained).
    """
    torch.set_num_threads(profile.threads)
    out = Path(out_dir)
    work = out.parent / "checkpoints" if work_dir is None else Path(work_dir)
    work.mkdir(parents=True, exist_ok=True)
    h, w = train.left.shape[1:3]
    spec = EnsembleSpec(
        paths=profile.paths, range_m=profile.range_m, image_hw=(h, w), camera=dict(camera or {})
    )
    torch.manual_seed(seed)  # initial weights of every path
    ens = DeepEnsemble(spec)
    timings: dict[str, float] = {}
    histories: dict[str, list[dict[str, float]]] = {}
    t_all = time.perf_counter()
    if profile.workers > 1:
        histories, path_times = _train_paths_in_workers(
            ens, train, spec, profile, seed, work, resume, progress
        )
    else:
        histories, path_times = {}, {}
        for i, (path, epochs) in enumerate(zip(ens.path_modules, profile.epochs)):
            t0 = time.perf_counter()
            histories[path.spec.name] = train_path(
                path, i, train, spec, profile, epochs, seed, work_dir=work, resume=resume, progress=progress
            )
            path_times[path.spec.name] = time.perf_counter() - t0
    timings["train_paths_wall_s"] = time.perf_counter() - t_all
    for name, hist in histories.items():
        timings[f"train_{name}_s"] = path_times[name]
        timings[f"train_{name}_epochs_s"] = sum(e["wall_s"] for e in hist)

    t0 = time.perf_counter()
    ens.eval()
    dense_test = evaluate_split(ens, test)
    prune_train = train
    if profile.prune_train_max is not None and profile.prune_train_max < len(train):
        pick = np.sort(np.random.default_rng([seed, 0x9F]).choice(len(train), profile.prune_train_max, False))
        prune_train = StereoSplit(train.left[pick], train.right[pick], train.headway_m[pick])
    y_train = torch.from_numpy(np.minimum(prune_train.headway_m, profile.range_m) / profile.range_m).float()
    names = ens.path_names
    train_z = {n: embeddings(p, prune_train, spec) for n, p in zip(names, ens.path_modules)}
    test_z = {n: embeddings(p, test, spec) for n, p in zip(names, ens.path_modules)}
    heads = {n: p.head for n, p in zip(names, ens.path_modules)}
    dense_heads = [{k: v.clone() for k, v in p.head.state_dict().items()} for p in ens.path_modules]
    if progress is not None:
        progress("prune", 0, profile.prune_iterations, {})
    report: PruneReport
    report, _ = prune_heads(
        heads,
        train_z,
        y_train,
        test_z,
        np.minimum(test.headway_m, profile.range_m),
        profile.range_m,
        iterations=profile.prune_iterations,
        fraction=profile.prune_fraction,
        finetune_epochs=profile.finetune_epochs,
        lr=profile.finetune_lr,
        seed=seed,
        on_iteration=None
        if progress is None
        else (lambda it: progress("prune", it, profile.prune_iterations, {})),  # type: ignore[misc]
    )
    timings["prune_s"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    ens.set_calibration_scores(ens.scores(cal.left, cal.right, np.minimum(cal.headway_m, profile.range_m)))
    timings["calibrate_s"] = time.perf_counter() - t0
    test_metrics = evaluate_split(ens, test)
    timings["total_s"] = time.perf_counter() - t_all
    rep: dict[str, Any] = {
        "profile": profile.to_dict(),
        "seed": seed,
        "timings_s": timings,
        "history": histories,
        "test_dense": dense_test,
        "test_pruned": test_metrics,
        "pruning": report.to_dict(),
        "n_calibration": len(cal),
        "n_test": len(test),
        "n_train": len(train),
    }
    doc = dict(card or {})
    doc["training"] = rep
    save_ensemble(ens, out, sparse_heads=profile.prune_iterations > 0, card=doc, dense_heads=dense_heads)
    return FitResult(ensemble=ens, report=rep)


def model_card_markdown(doc: dict[str, Any], wall_s: float | None = None) -> str:
    """A short human-readable model card from a model_card.json document."""
    tr = doc.get("training", {})
    prof = tr.get("profile", {})
    lines = ["# Deep-ensemble headway estimator: model card", ""]
    lines += [
        "Three paths (torchvision backbones trained from scratch, MLP heads 512-128, Gaussian NLL of eq. 6),",
        "combined as the Gaussian mixture of eq. 7; heads pruned 6 x 50 % by magnitude (section 5.1) and stored",
        "as CSR; split-conformal scores |mu - d| / sigma on the calibration split (Prop. 1).",
        "",
        "## Architecture",
        "",
        "| path | backbone | width | depth | stereo feeding | embedding | head |",
        "|---|---|---|---|---|---|---|",
    ]
    for p in doc["spec"]["paths"]:
        lines.append(
            f"| {p['backbone']} | {p['backbone']} | {p['width_mult']} | {p['depth_mult']} | {p['stereo']} | "
            f"{p['embed_dim']} | {'-'.join(str(h) for h in p['hidden'])} |"
        )
    spec = doc["spec"]
    lines += [
        "",
        f"Input {spec['image_hw'][0]}x{spec['image_hw'][1]} px per camera; range_m = {spec['range_m']} m "
        "(free road / no lead within range is reported as range_m).",
        "",
    ]
    data = doc.get("data")
    if data:
        lines += ["## Data", "", f"- generator: `{data.get('generator')}`; {data.get('conditions')}"]
        lines += [f"- {k}: {v['n']} scenes, seed {v['seed']}" for k, v in data.get("splits", {}).items()]
        lines += [f"- {data.get('free_road')}", ""]
    if prof:
        lines += [
            "## Training profile",
            "",
            f"- profile `{prof.get('name')}`, seed {tr.get('seed')}, epochs per path {prof.get('epochs')}, "
            f"batch {prof.get('batch_size')}, AdamW lr {prof.get('lr')} (cosine, {prof.get('warmup_steps')} warm-up "
            f"steps), weight decay {prof.get('weight_decay')}, squared-error warm-up {prof.get('mse_warmup_epochs')} "
            f"epoch(s) then NLL, {prof.get('threads')} CPU threads",
            f"- pruning: {prof.get('prune_iterations')} iterations x {prof.get('prune_fraction')}, "
            f"{prof.get('finetune_epochs')} fine-tune epochs each on cached frozen-backbone embeddings",
        ]
        tim = tr.get("timings_s", {})
        if tim:
            lines.append(
                "- wall time of this invocation: " + ", ".join(f"{k} {v:.0f} s" for k, v in tim.items())
            )
        if wall_s is not None:
            lines.append(
                f"- wall time of the whole recipe (scenes, rendering, training, pruning): {wall_s:.0f} s"
            )
        lines.append("")
    for key, title in (("test_dense", "before pruning"), ("test_pruned", "after pruning (shipped)")):
        res = tr.get(key)
        if not res:
            continue
        bins = list(res["ensemble"])
        lines += [
            f"## Test MAE (m), {title}",
            "",
            "| | " + " | ".join(bins) + " |",
            "|---" * (len(bins) + 1) + "|",
        ]
        rows = [*res["paths"].items(), ("ensemble", res["ensemble"])]
        for name, vals in rows:
            lines.append(f"| {name} | " + " | ".join(f"{vals[b]:.2f}" for b in bins) + " |")
        lines.append("")
        if "coverage" in res:
            lines += ["| 1 - alpha | q | coverage | mean width (m) |", "|---|---|---|---|"]
            for lvl, c in res["coverage"].items():
                lines.append(f"| {lvl} | {c['q']:.3f} | {c['coverage']:.4f} | {c['mean_width_m']:.2f} |")
            lines.append("")
    pr = tr.get("pruning")
    if pr:
        lines += [
            "## Pruning (paper Fig. 3)",
            "",
            "| iteration | path | nonzeros | stored bytes | dense bytes | MAE (m) |",
            "|---|---|---|---|---|---|",
        ]
        for r in pr["records"]:
            lines.append(
                f"| {r['iteration']} | {r['path']} | {r['nonzeros']} | {r['stored_bytes']} | {r['dense_bytes']} | "
                f"{r['mae_m']:.3f} |"
            )
        lines += [
            "",
            "Ensemble MAE per iteration: " + ", ".join(f"{m:.3f}" for m in pr["ensemble_mae_m"]),
            "",
        ]
    for title, body in doc.get("notes", {}).items():
        lines += [f"## {title}", "", *([body] if isinstance(body, str) else body), ""]
    lines += ["## Files (sha256)", ""]
    lines += [f"- `{k}`: `{v}`" for k, v in doc["files"].items()]
    return "\n".join(lines) + "\n"
