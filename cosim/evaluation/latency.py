"""Latency of the ensemble as `cosim evaluate` reports it (one pair on one thread; batched throughput)."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

__all__ = ["measure_latency"]


def measure_latency(model: Any, left: Any, right: Any, reps: int) -> dict[str, float]:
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
