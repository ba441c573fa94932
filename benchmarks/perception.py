"""Perception speed: the served ensemble (the loop's default ``auto``: ONNX Runtime fp32 for one ego, OpenVINO
bf16 for big batches) side by side with eager torch, ONNX Runtime fp32 and OpenVINO bf16 in one run -- latency
for one stereo pair on one thread (target <= 5 ms median) and throughput at batch 50 on two threads (target >= 3x
eager torch's pairs/s) -- then the older figures (ensemble vs its cheapest single path) and the stereo-feeding
comparison (stacked vs siamese at equal CPU time).

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/perception.py                 # served vs eager, latency + throughput
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/perception.py --stereo 240    # + feeding comparison, 240 CPU-s each
    OMP_NUM_THREADS=1 .venv/bin/python -P benchmarks/perception.py --skip-old --precision-gate 1500 \
        [--model all_conditions --scenes all_conditions] [--gate-int8]           # bf16 (and int8) accuracy gate

The precision gate (issue 9): eager torch, ONNX Runtime fp32, OpenVINO bf16 (and ONNX Runtime int8) side by side
in one run on freshly rendered calibration and test scenes of the model's distribution: MAE per bin (within
+0.05 m of fp32 per bin, every path too), split-conformal coverage with the scores recalibrated on each served
model (within 1.5 pp of fp32, and per Mondrian condition group for a model with them), the OOD monitor's alarms
and the lead-presence decisions against fp32's, plus the speed ratios at batch 1 and at batch 50.

Served and eager calls are interleaved (A, B, A, B, ...) so that a load change on the shared machine hits both.

Every figure is printed with a peer measured in the same run (a single path), as a ratio, because the machine
is shared and absolute times drift. The ensemble measured is the shipped one (perception/weights) when present,
otherwise the full profile's architecture with random weights (same cost).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from perception.ensemble import DeepEnsemble, EnsembleSpec, PathSpec, get_profile, load_ensemble  # noqa: E402
from perception.ensemble.io import SHIPPED_DIR  # noqa: E402
from perception.ensemble.serving import BIG_BATCH, openvino_bf16  # noqa: E402
from perception.jsonio import write_json  # noqa: E402


def _ensemble() -> tuple[DeepEnsemble, str]:
    if (SHIPPED_DIR / "model_card.json").is_file():
        return load_ensemble(), "shipped weights"
    torch.manual_seed(0)
    return DeepEnsemble(
        EnsembleSpec(paths=get_profile("full").paths)
    ).fold_batchnorm(), "full-profile architecture"


def _median_ms(fn: Any, reps: int, warmup: int = 20) -> float:
    for _ in range(warmup):
        fn()
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return 1000.0 * statistics.median(ts)


def _interleaved_ms(fns: dict[str, Any], reps: int, warmup: int = 5) -> dict[str, float]:
    """Median wall ms per call of each fn (key), and median CPU ms of this process (key + "_cpu"), calls
    interleaved so that both see the same machine load. On a loaded machine the wall time includes waiting for
    a core; the CPU time is close to what a quiet machine's wall time would be (one thread)."""
    for _ in range(warmup):
        for fn in fns.values():
            fn()
    ts: dict[str, list[float]] = {k: [] for k in fns}
    cs: dict[str, list[float]] = {k: [] for k in fns}
    for _ in range(reps):
        for k, fn in fns.items():
            c0, t0 = time.process_time(), time.perf_counter()
            fn()
            ts[k].append(time.perf_counter() - t0)
            cs[k].append(time.process_time() - c0)
    out = {k: 1000.0 * statistics.median(v) for k, v in ts.items()}
    out.update({f"{k}_cpu": 1000.0 * statistics.median(v) for k, v in cs.items()})
    return out


def served_vs_eager(reps: int, batch: int, precision: str = "fp32") -> dict[str, Any]:
    """The served ensemble against eager torch, side by side in one run: batch 1 on one thread and batch
    `batch` on two threads, for ONNX Runtime at `precision` (``onnx``), OpenVINO bf16 (``openvino``, when it
    imports) and the default ``auto`` (ONNX Runtime fp32 below `serving.BIG_BATCH` pairs, OpenVINO bf16 from
    there on: at batch 1 it is ``onnx``, at batch 50 ``openvino``)."""
    from perception.ensemble.serving import (
        ServedEnsemble,
        ServeSettings,
        backend_settings,
        openvino_available,
    )

    ens, what = _ensemble()
    h, w = ens.spec.image_hw
    rng = np.random.default_rng(0)
    left = rng.integers(0, 256, (batch, h, w, 3), dtype=np.uint8)
    right = rng.integers(0, 256, (batch, h, w, 3), dtype=np.uint8)
    engines = {"onnx": ServeSettings(precision=precision)}
    if openvino_available():
        engines["openvino"] = backend_settings("openvino")
    one = {
        k: ServedEnsemble.from_ensemble(ens, dataclasses.replace(v, threads=1, big_batch_threads=1))
        for k, v in engines.items()
    }
    two = {
        k: ServedEnsemble.from_ensemble(ens, dataclasses.replace(v, threads=2, big_batch_threads=2))
        for k, v in engines.items()
    }
    res: dict[str, Any] = {"ensemble": what, "precision": precision, "batch": batch, "engines": list(engines)}
    torch.set_num_threads(1)
    fns: dict[str, Any] = {"torch": lambda: ens.estimate(left[:1], right[:1])}
    fns.update({k: (lambda m=m: m.estimate(left[:1], right[:1])) for k, m in one.items()})
    b1 = _interleaved_ms(fns, reps)
    for k in fns:
        res[f"b1_ms_{k}_1thread"], res[f"b1_cpu_ms_{k}"] = b1[k], b1[f"{k}_cpu"]
    res["b1_speedup"] = b1["torch"] / b1["onnx"]
    torch.set_num_threads(2)
    fns = {"torch": lambda: ens.estimate(left, right)}
    fns.update({k: (lambda m=m: m.estimate(left, right)) for k, m in two.items()})
    bb = _interleaved_ms(fns, max(5, reps // 10), warmup=2)
    torch.set_num_threads(1)
    for k in fns:
        res[f"pairs_per_s_{k}_2threads"] = batch / (bb[k] / 1000.0)
        res[f"batch_cpu_ms_per_pair_{k}"] = bb[f"{k}_cpu"] / batch
    res["batch_speedup"] = bb["torch"] / bb["onnx"]
    if "openvino" in engines:
        res["batch_speedup_openvino"] = bb["torch"] / bb["openvino"]
    # the default backend: ONNX Runtime at batch 1, OpenVINO bf16 at a big batch (when it imports)
    big = "openvino" if "openvino" in engines and batch >= BIG_BATCH else "onnx"
    res["auto"] = {
        "b1_ms": b1["onnx"],
        "b1_engine": "onnx",
        "pairs_per_s_2threads": res[f"pairs_per_s_{big}_2threads"],
    }
    res["auto"]["batch_engine"] = big
    res["auto"]["batch_speedup"] = bb["torch"] / bb[big]
    for m in (*one.values(), *two.values()):
        m.close()
    return res


def latency_and_throughput(reps: int, batch: int) -> dict[str, Any]:
    ens, what = _ensemble()
    h, w = ens.spec.image_hw
    rng = np.random.default_rng(0)
    left = rng.integers(0, 256, (batch, h, w, 3), dtype=np.uint8)
    right = rng.integers(0, 256, (batch, h, w, 3), dtype=np.uint8)
    # the peer: the ensemble's cheapest single path, as its own one-path ensemble with the same weights
    single = DeepEnsemble(EnsembleSpec(paths=ens.spec.paths[1:2], image_hw=ens.spec.image_hw))
    single.paths[0] = ens.paths[1]
    res: dict[str, Any] = {"ensemble": what, "paths": ens.path_names}
    torch.set_num_threads(1)
    res["latency_ms_ensemble"] = _median_ms(lambda: ens.estimate(left[:1], right[:1]), reps)
    res["latency_ms_single_path"] = _median_ms(lambda: single.estimate(left[:1], right[:1]), reps)
    res["latency_ratio_ensemble_to_single"] = res["latency_ms_ensemble"] / res["latency_ms_single_path"]
    torch.set_num_threads(2)
    n_rep = max(3, reps // 20)
    t_ens = _median_ms(lambda: ens.estimate(left, right), n_rep, warmup=2) / 1000.0
    t_one = _median_ms(lambda: single.estimate(left, right), n_rep, warmup=2) / 1000.0
    torch.set_num_threads(1)
    t_ens1 = _median_ms(lambda: ens.estimate(left, right), n_rep, warmup=2) / 1000.0
    res["throughput_pairs_per_s_ensemble_2threads"] = batch / t_ens
    res["throughput_pairs_per_s_single_path_2threads"] = batch / t_one
    res["throughput_pairs_per_s_ensemble_1thread"] = batch / t_ens1
    res["throughput_ratio_single_to_ensemble"] = t_ens / t_one
    res["throughput_ratio_2threads_to_1thread"] = t_ens1 / t_ens
    res["batch"] = batch
    return res


def stereo_comparison(cpu_s: float, n_train: int, n_test: int, backbone: str, width: float) -> dict[str, Any]:
    """Train one path per feeding for the same CPU time on the same scenes; test MAE per bin."""
    from cosim.dataset import generate_scenes
    from perception.ensemble.models import HeadwayPath, gaussian_nll, to_input
    from perception.ensemble.train import mae_by_bin

    torch.set_num_threads(1)
    tr, te = generate_scenes(n_train, seed=11), generate_scenes(n_test, seed=12)
    (tl, trr), (el, er) = tr.render(), te.render()
    y = torch.from_numpy(np.minimum(tr.headway_m, 70.0) / 70.0).float()
    out: dict[str, Any] = {"cpu_s": cpu_s, "backbone": backbone, "width_mult": width, "n_train": n_train}
    for stereo in ("stacked", "siamese"):
        ps = PathSpec(backbone, width_mult=width, stereo=stereo)
        spec = EnsembleSpec(paths=(ps,))
        torch.manual_seed(0)
        path = HeadwayPath(ps)
        opt = torch.optim.AdamW(path.parameters(), lr=2e-3, weight_decay=1e-4)
        rng = np.random.default_rng(0)
        c0, step = time.process_time(), 0
        while (used := time.process_time() - c0) < cpu_s:
            frac = used / cpu_s
            for g in opt.param_groups:
                g["lr"] = 2e-3 * min(1.0, (step + 1) / 100) * 0.5 * (1 + math.cos(math.pi * frac))
            idx = np.sort(rng.choice(len(y), 64, replace=False))
            mu, var = path(to_input(tl[idx], spec), to_input(trr[idx], spec))
            loss = torch.mean((mu - y[idx]) ** 2) if frac < 0.15 else gaussian_nll(mu, var, y[idx])
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(path.parameters(), 5.0)
            opt.step()
            step += 1
        path.eval()
        with torch.inference_mode():
            mus = [
                path(to_input(el[s : s + 256], spec), to_input(er[s : s + 256], spec))[0].numpy() * 70.0
                for s in range(0, n_test, 256)
            ]
        mae = mae_by_bin(np.concatenate(mus), np.minimum(te.headway_m, 70.0))
        out[stereo] = {
            "steps": step,
            "samples_seen": 64 * step,
            "mae_m": {k: round(v, 3) for k, v in mae.items()},
        }
    out["mae_ratio_siamese_to_stacked"] = out["siamese"]["mae_m"]["all"] / out["stacked"]["mae_m"]["all"]
    out["samples_ratio_stacked_to_siamese"] = out["stacked"]["samples_seen"] / out["siamese"]["samples_seen"]
    return out


GATE_MAE_M = 0.05
"""A lower precision may add at most this much MAE per bin over fp32 (issue 9)."""
GATE_COVERAGE = 0.015
"""... and its recalibrated coverage may differ from fp32's by at most this much at each level (and in each
Mondrian condition group, for a model with one)."""
GATE_OOD_ALARM = 0.005
"""The OOD monitor's alarm rate on the test frames may differ from fp32's by at most this much (0.5 pp) ..."""
GATE_DECISION_AGREEMENT = 0.99
"""... and its alarms, like the lead-presence decisions, must agree with fp32's on at least this share of frames
(the monitor and the presence decision were fitted on the fp32 embeddings and are used unchanged)."""
GATE_BINS = ("2-20", "20-40", "40-60")


def precision_gate(n: int, model: str | None, scenes: str, int8: bool = False) -> dict[str, Any]:
    """Eager torch, ONNX Runtime fp32, OpenVINO bf16 (and ONNX Runtime int8 with `int8`) on n calibration + n
    test scenes, side by side in one run. Each served model is recalibrated on the calibration split (its own
    conformal scores), and its coverage with the fp32 scores unchanged is reported too; MAE per bin of the
    ensemble and of each path; for a model with them, the OOD monitor's scores and alarms, the lead-presence
    decisions and the Mondrian per-group coverage, against fp32's."""
    import dataclasses as dc

    import cosim.dataset as ds
    from perception.ensemble.models import mixture
    from perception.ensemble.serving import ServedEnsemble, ServeSettings, torch_run
    from perception.ensemble.train import conformal_coverage, mae_by_bin
    from perception.models import model_dir
    from perception.mondrian import MondrianCalibration, load_mondrian
    from perception.ood import load_monitor
    from perception.presence import load_presence

    folder = model_dir(model)
    ens = load_ensemble(folder)
    st = None if scenes == "default" else dc.replace(ds.ALL_CONDITIONS, range_m=ens.range_m)
    t0 = time.perf_counter()
    data = {}
    for split, seed in (("cal", 31), ("test", 32)):
        sc = ds.generate_scenes(n, ds.split_seed(seed, split), st)
        left, right = sc.render()
        data[split] = (left, right, np.minimum(sc.headway_m, ens.range_m))
    t_data = time.perf_counter() - t0
    cal_l, cal_r, cal_d = data["cal"]
    test_l, test_r, test_d = data["test"]
    served: dict[str, Any] = {
        "fp32": ServedEnsemble.from_ensemble(ens, ServeSettings(big_batch_threads=1)),
        "bf16": ServedEnsemble.from_ensemble(
            # fp32 (with a warning) on a CPU without native bf16: the gate then compares fp32 with itself
            ens,
            ServeSettings(
                engine="openvino", precision="bf16" if openvino_bf16() else "fp32", big_batch_threads=1
            ),
        ),
    }
    t0 = time.perf_counter()
    if int8:
        served["int8"] = ServedEnsemble.from_ensemble(
            ens, ServeSettings(precision="int8", big_batch_threads=1), (cal_l, cal_r, cal_d)
        )
    t_quant = time.perf_counter() - t0
    monitor, presence, mondrian = load_monitor(folder), load_presence(folder), load_mondrian(folder)
    groups = None
    if mondrian is not None:  # the condition groups come from the images: the same for every served model
        groups = {k: mondrian[0].predict_images(data[k][0]) for k in ("cal", "test")}
    img = monitor.image_features(test_l, test_r) if monitor is not None else None
    out: dict[str, Any] = {"model": str(folder), "scenes": scenes, "n_cal": n, "n_test": n}
    names = ["torch", *served]
    raw: dict[str, Any] = {}
    for name in names:

        def paths(left: Any, right: Any, name: str = name) -> tuple[Any, Any, Any]:
            if name == "torch":
                return torch_run(ens, left, right)
            return served[name].run(left, right)  # type: ignore[no-any-return]

        mus_c, vs_c, _ = paths(cal_l, cal_r)
        mu_c, var_c = mixture(mus_c, vs_c)
        mus_t, vs_t, z_t = paths(test_l, test_r)
        mu_t, var_t = mixture(mus_t, vs_t)
        scores = np.abs(mu_c - cal_d) / np.sqrt(var_c)
        cov = conformal_coverage(np.sort(scores), mu_t, np.sqrt(var_t), test_d)
        raw[name] = (scores, mu_t, var_t, z_t, mus_t, vs_t)
        res: dict[str, Any] = {
            "mae_m": mae_by_bin(mu_t, test_d),
            "path_mae_m": {p: mae_by_bin(mus_t[:, k], test_d) for k, p in enumerate(ens.path_names)},
            "coverage": {k: v["coverage"] for k, v in cov.items()},
        }
        if groups is not None:
            mc = MondrianCalibration.from_scores(scores, groups["cal"], groups=mondrian[0].classes)  # type: ignore[index]
            err = np.abs(mu_t - test_d) / np.sqrt(var_t)
            res["group_coverage"] = {
                g: {
                    f"{1 - a:.2f}": float(np.mean(err[groups["test"] == g] <= mc.quantile(a, g)))
                    for a in (0.2, 0.1, 0.05)
                }
                for g in mondrian[0].classes  # type: ignore[index]
                if np.any(groups["test"] == g)
            }
            res["group_n_test"] = {g: int(np.sum(groups["test"] == g)) for g in res["group_coverage"]}
        if monitor is not None:
            res["ood_alarm_rate"] = float(np.mean(monitor.alarm(z_t, img)))
        if presence is not None:
            res["free_rate"] = float(np.mean(presence.is_free(z_t, mus_t, vs_t)))
        out[name] = res
    f = out["fp32"]
    fp32_scores = np.sort(raw["fp32"][0])
    checks = []
    for name in served:
        if name == "fp32":
            continue
        q = out[name]
        d: dict[str, Any] = {
            "mae_delta_m": {b: q["mae_m"][b] - f["mae_m"][b] for b in GATE_BINS},
            "path_mae_delta_m": {
                p: {b: q["path_mae_m"][p][b] - f["path_mae_m"][p][b] for b in GATE_BINS}
                for p in ens.path_names
            },
            "coverage_delta": {k: q["coverage"][k] - f["coverage"][k] for k in f["coverage"]},
        }
        _, mu_t, var_t, z_t, mus_t, vs_t = raw[name]
        unrecal = conformal_coverage(fp32_scores, mu_t, np.sqrt(var_t), test_d)
        d["coverage_with_fp32_scores"] = {k: v["coverage"] for k, v in unrecal.items()}
        ok = (
            all(v <= GATE_MAE_M for v in d["mae_delta_m"].values())
            and all(v <= GATE_MAE_M for pd in d["path_mae_delta_m"].values() for v in pd.values())
            and all(abs(v) <= GATE_COVERAGE for v in d["coverage_delta"].values())
        )
        if "group_coverage" in q:
            d["group_coverage_delta"] = {
                g: {k: v - f["group_coverage"][g][k] for k, v in gc.items()}
                for g, gc in q["group_coverage"].items()
            }
            ok = ok and all(
                abs(v) <= GATE_COVERAGE for gd in d["group_coverage_delta"].values() for v in gd.values()
            )
        if monitor is not None:
            s_f = monitor.score(raw["fp32"][3], img)
            s_q = monitor.score(z_t, img)
            a_f, a_q = monitor.alarm(raw["fp32"][3], img), monitor.alarm(z_t, img)
            d["ood_score_rel_diff_median"] = float(
                np.median(np.abs(s_q - s_f) / np.maximum(np.abs(s_f), 1e-12))
            )
            d["ood_alarm_agreement"] = float(np.mean(a_f == a_q))
            d["ood_alarm_rate_delta"] = q["ood_alarm_rate"] - f["ood_alarm_rate"]
            ok = ok and abs(d["ood_alarm_rate_delta"]) <= GATE_OOD_ALARM
            ok = ok and d["ood_alarm_agreement"] >= GATE_DECISION_AGREEMENT
        if presence is not None:
            fr_f = presence.is_free(raw["fp32"][3], raw["fp32"][4], raw["fp32"][5])
            d["presence_agreement"] = float(np.mean(fr_f == presence.is_free(z_t, mus_t, vs_t)))
            ok = ok and d["presence_agreement"] >= GATE_DECISION_AGREEMENT
        d["passes"] = bool(ok)
        checks.append(ok)
        out[f"{name}_vs_fp32"] = d
    if "int8" in served:
        out["int8_paths"] = [
            ens.path_names[k] for k in (served["int8"].int8_report or {}).get("int8_paths", [])
        ]
    out["passes"] = all(checks)
    l1, r1, l50, r50 = test_l[:1], test_r[:1], test_l[:50], test_r[:50]
    torch.set_num_threads(1)
    fns: dict[str, Any] = {
        "torch_b1": lambda: torch_run(ens, l1, r1),
        "torch_b50": lambda: torch_run(ens, l50, r50),
    }
    for name, m in served.items():
        fns[f"{name}_b1"] = lambda m=m: m.run(l1, r1)
        fns[f"{name}_b50"] = lambda m=m: m.run(l50, r50)
    sp = _interleaved_ms(fns, 30)
    out["speed_ms"] = sp
    for name in served:
        if name != "fp32":
            out[f"speedup_{name}_b1"] = sp["fp32_b1_cpu"] / sp[f"{name}_b1_cpu"]
            out[f"speedup_{name}_b50"] = sp["fp32_b50_cpu"] / sp[f"{name}_b50_cpu"]
    out["timings_s"] = {"scenes_and_render": t_data, "quantise": t_quant}
    return out


def _print_gate(g: dict[str, Any]) -> None:
    names = [k for k in ("torch", "fp32", "bf16", "int8") if k in g]
    for name in names:
        m, c = g[name]["mae_m"], g[name]["coverage"]
        extra = ""
        if "ood_alarm_rate" in g[name]:
            extra += f"; OOD alarms {g[name]['ood_alarm_rate'] * 100:.2f} %"
        if "free_rate" in g[name]:
            extra += f"; free road {g[name]['free_rate'] * 100:.2f} %"
        print(
            f"gate {name:5s}: MAE {' / '.join(f'{m[b]:.3f}' for b in GATE_BINS)} m over "
            f"{' / '.join(GATE_BINS)} m; coverage " + ", ".join(f"{k} {v:.4f}" for k, v in c.items()) + extra
        )
        for p, pm in g[name]["path_mae_m"].items():
            print(f"      path {p}: MAE {' / '.join(f'{pm[b]:.3f}' for b in GATE_BINS)} m")
        for grp, gc in g[name].get("group_coverage", {}).items():
            print(
                f"      group {grp} (n {g[name]['group_n_test'][grp]}): coverage "
                + ", ".join(f"{k} {v:.4f}" for k, v in gc.items())
            )
    sp = g["speed_ms"]
    for name in names[2:]:
        d = g[f"{name}_vs_fp32"]
        what = f"{name} ({', '.join(g['int8_paths']) or 'no path'} in int8)" if name == "int8" else name
        extra = ""
        if "group_coverage_delta" in d:
            worst = max(abs(v) for gd in d["group_coverage_delta"].values() for v in gd.values())
            extra += f"; worst group coverage delta {worst * 100:.2f} pp"
        if "ood_alarm_agreement" in d:
            extra += (
                f"; OOD alarms agree on {d['ood_alarm_agreement'] * 100:.2f} % of frames (rate "
                f"{d['ood_alarm_rate_delta'] * 100:+.2f} pp, score median rel. diff {d['ood_score_rel_diff_median']:.1e})"
            )
        if "presence_agreement" in d:
            extra += f"; presence decisions agree on {d['presence_agreement'] * 100:.2f} %"
        print(
            f"gate {what} - fp32: MAE {' / '.join(f'{v:+.3f}' for v in d['mae_delta_m'].values())} m (limit "
            f"+{GATE_MAE_M}, every path too); coverage recalibrated "
            f"{', '.join(f'{v * 100:+.2f}' for v in d['coverage_delta'].values())} pp (limit "
            f"{GATE_COVERAGE * 100:.1f}); with the fp32 scores "
            + ", ".join(f"{k} {v:.4f}" for k, v in d["coverage_with_fp32_scores"].items())
            + f"{extra}: {'PASSES' if d['passes'] else 'FAILS'}; CPU ms per call, one thread, torch / fp32 / "
            f"{name}: batch 1 {sp['torch_b1_cpu']:.2f} / {sp['fp32_b1_cpu']:.2f} / {sp[f'{name}_b1_cpu']:.2f}, "
            f"batch 50 {sp['torch_b50_cpu']:.1f} / {sp['fp32_b50_cpu']:.1f} / {sp[f'{name}_b50_cpu']:.1f} "
            f"({name} vs fp32 {g[f'speedup_{name}_b1']:.2f}x, {g[f'speedup_{name}_b50']:.2f}x)  "
            f"[{g['model']}, {g['n_test']} test scenes]"
        )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reps", type=int, default=200, help="timed batch-1 calls per figure")
    ap.add_argument("--batch", type=int, default=64, help="batch size of the throughput figure")
    ap.add_argument(
        "--stereo", type=float, default=0.0, help="CPU seconds per feeding for the comparison (0: skip)"
    )
    ap.add_argument("--stereo-train", type=int, default=8000, help="training scenes of the comparison")
    ap.add_argument("--json", type=Path, default=None, help="also write the figures to this JSON file")
    ap.add_argument("--served-batch", type=int, default=50, help="batch of the served-vs-eager throughput")
    ap.add_argument("--precision", default="fp32", choices=("fp32",), help="served precision")
    ap.add_argument(
        "--precision-gate", type=int, default=0, help="scenes per split of the int8 accuracy gate (0: skip)"
    )
    ap.add_argument("--gate-int8", action="store_true", help="also ONNX Runtime int8 in the gate (quantises)")
    ap.add_argument("--model", default=None, help="model name or folder of the gate (default: the default)")
    ap.add_argument("--scenes", default="default", choices=("default", "all_conditions"), help="gate scenes")
    ap.add_argument("--skip-old", action="store_true", help="only the served-vs-eager figures")
    args = ap.parse_args(argv)
    sv = served_vs_eager(args.reps, args.served_batch, args.precision)
    names = ["onnx", *(["openvino"] if "openvino" in sv["engines"] else [])]
    label = {
        "onnx": f"ONNX Runtime {sv['precision']}",
        "openvino": f"OpenVINO {'bf16' if openvino_bf16() else 'fp32'}",
    }
    print(
        "one pair, 1 thread, median wall (CPU) ms: eager torch "
        f"{sv['b1_ms_torch_1thread']:.2f} ({sv['b1_cpu_ms_torch']:.2f}), "
        + ", ".join(f"{label[k]} {sv[f'b1_ms_{k}_1thread']:.2f} ({sv[f'b1_cpu_ms_{k}']:.2f})" for k in names)
        + f"; default (auto: ONNX Runtime fp32) {sv['b1_ms_onnx_1thread']:.2f} ms = "
        f"{sv['b1_speedup']:.2f}x faster than eager (target <= 5 ms)  [{sv['ensemble']}]"
    )
    print(
        f"batch {sv['batch']}, 2 threads, pairs/s (CPU ms per pair): eager torch "
        f"{sv['pairs_per_s_torch_2threads']:.0f} ({sv['batch_cpu_ms_per_pair_torch']:.2f}), "
        + ", ".join(
            f"{label[k]} {sv[f'pairs_per_s_{k}_2threads']:.0f} ({sv[f'batch_cpu_ms_per_pair_{k}']:.2f})"
            for k in names
        )
        + f"; default (auto: {label[sv['auto']['batch_engine']]}) {sv['auto']['pairs_per_s_2threads']:.0f} pairs/s = "
        f"{sv['auto']['batch_speedup']:.2f}x eager torch (target >= 3x); ONNX Runtime {sv['batch_speedup']:.2f}x"
    )
    gate = None
    if args.precision_gate > 0:
        gate = precision_gate(args.precision_gate, args.model, args.scenes, args.gate_int8)
        _print_gate(gate)
    if args.skip_old:
        if args.json is not None:
            write_json(args.json, {"served": sv, "precision_gate": gate})
        return 0
    res = latency_and_throughput(args.reps, args.batch)
    res["served"] = sv
    res["precision_gate"] = gate
    print(
        f"latency, one pair, 1 thread: ensemble {res['latency_ms_ensemble']:.2f} ms "
        f"(target <= 10), single path {res['latency_ms_single_path']:.2f} ms, "
        f"ratio {res['latency_ratio_ensemble_to_single']:.2f}x  [{res['ensemble']}]"
    )
    print(
        f"throughput, batch {res['batch']}, 2 threads: ensemble {res['throughput_pairs_per_s_ensemble_2threads']:.0f}"
        f" pairs/s, single path {res['throughput_pairs_per_s_single_path_2threads']:.0f} pairs/s "
        f"(ratio {res['throughput_ratio_single_to_ensemble']:.2f}x); ensemble on 1 thread "
        f"{res['throughput_pairs_per_s_ensemble_1thread']:.0f} pairs/s (2 vs 1 threads "
        f"{res['throughput_ratio_2threads_to_1thread']:.2f}x)"
    )
    if args.stereo > 0:
        cmp = stereo_comparison(args.stereo, args.stereo_train, 1500, "mobilenet_v3", 0.75)
        res["stereo"] = cmp
        for k in ("stacked", "siamese"):
            m = cmp[k]["mae_m"]
            print(
                f"stereo {k:8s}: {cmp[k]['samples_seen']} samples in {cmp['cpu_s']:.0f} CPU-s, test MAE all "
                f"{m['all']:.2f} m, 2-20 {m['2-20']:.2f}, 20-40 {m['20-40']:.2f}, 40-60 {m['40-60']:.2f}"
            )
        print(
            f"stereo: stacked saw {cmp['samples_ratio_stacked_to_siamese']:.2f}x the samples; MAE siamese/stacked "
            f"{cmp['mae_ratio_siamese_to_stacked']:.2f}"
        )
    if args.json is not None:
        write_json(args.json, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
