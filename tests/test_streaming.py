"""Streamed perception for many egos: the loop hands each rendered chunk of egos to the served ensemble's worker
threads while it renders the next one. The results must be those of inferring after rendering (same chunks,
bit for bit) and of one call on the whole batch (float rounding), and a failing chunk is a perception fault of
that step, never a lost run."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from cosim.loop import build_loop
from cosim.providers import EnsembleProvider, Odometry, TruthView
from cosim.scenario import load_scenario
from cosim.session import SumoSession
from perception.ensemble.serving import BIG_BATCH, backend_settings

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"


def _frames(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    left = rng.integers(0, 256, (n, 64, 128, 3), dtype=np.uint8)
    return left, np.ascontiguousarray(left[:, :, ::-1])


def _inputs(n: int) -> tuple[list[Odometry], list[TruthView]]:
    return [Odometry(15.0, 0.0)] * n, [TruthView(None, None)] * n


def _run(streaming: bool, pool: bool = True) -> tuple[list[Any], int]:
    s = load_scenario(SCENARIOS / "platoon50.toml")
    s = dataclasses.replace(s, duration_s=0.4)
    with SumoSession(s) as sim:
        loop = build_loop(s, sim)
        prov = loop.provider
        assert isinstance(prov, EnsembleProvider)
        prov.streaming = streaming
        if not pool:
            est: Any = prov.estimator
            est.settings = dataclasses.replace(est.settings, big_batch_threads=1)
        calls = []
        orig = prov.prefetch

        def counting(left: Any, right: Any, a: int, b: int) -> None:
            calls.append((a, b))
            orig(left, right, a, b)

        prov.prefetch = counting  # type: ignore[method-assign]
        recs = loop.run()
    return recs, len(calls)


@pytest.mark.slow
def test_streamed_loop_matches_inference_after_rendering() -> None:
    streamed, n_calls = _run(True)
    serial, n_serial = _run(False)
    whole, _ = _run(False, pool=False)
    egos = 50
    chunk = backend_settings("auto").chunk  # the default backend's chunk of a 50-ego step
    assert n_calls == 4 * math.ceil(egos / chunk) and n_serial == 0  # 4 steps, every chunk handed over
    assert len(streamed) == len(serial) == len(whole) == 4 * egos
    for a, b in zip(streamed, serial):
        assert (a.estimate.mu_m, a.estimate.sigma_m, a.ood_score, a.command_mps2) == (
            b.estimate.mu_m,
            b.estimate.sigma_m,
            b.ood_score,
            b.command_mps2,
        )
    mu_s = np.array([r.estimate.mu_m for r in streamed])
    mu_w = np.array([r.estimate.mu_m for r in whole])
    assert np.all(np.isfinite(mu_s)) and np.max(np.abs(mu_s - mu_w)) < 1e-4
    # the estimates read the scene: each ego's own headway (about 30 m in the platoon) to within 2 m
    truth = np.array([r.truth.headway_m for r in streamed])
    assert np.max(np.abs(mu_s - truth)) < 2.0


@pytest.fixture(scope="module", params=["paper", "all_conditions"])
def provider(request: pytest.FixtureRequest) -> EnsembleProvider:
    """Any ensemble folder streams: the paper's (with its OOD monitor) and the all-conditions one (with its
    Mondrian condition groups, computed per chunk on the workers)."""
    from perception.models import model_dir

    return EnsembleProvider(n_egos=2 * BIG_BATCH + 3, step_s=0.1, model=model_dir(request.param))


def test_prefetched_chunks_give_the_batch_results(provider: EnsembleProvider) -> None:
    n = provider.n_egos
    left, right = _frames(n)
    odo, views = _inputs(n)
    ref = provider.perceive(left.copy(), right.copy(), odo, views)
    c = provider.stream_chunk
    assert c is not None
    for a in range(0, n, c):
        provider.prefetch(left, right, a, min(a + c, n))
    got = provider.perceive(left, right, odo, views)
    assert [e.mu_m for e in got] == [e.mu_m for e in ref]
    assert [e.sigma_m for e in got] == [e.sigma_m for e in ref]
    np.testing.assert_array_equal([e.ood_score for e in got], [e.ood_score for e in ref])  # NaN: no monitor
    # chunks handed over for other arrays (a stale step) are not used for these frames
    other_l, other_r = _frames(n, seed=1)
    provider.prefetch(other_l, other_r, 0, c)
    again = provider.perceive(left, right, odo, views)
    assert [e.mu_m for e in again] == [e.mu_m for e in ref]


def test_a_failing_chunk_is_a_fault_of_that_step(provider: EnsembleProvider, monkeypatch) -> None:
    n = provider.n_egos
    left, right = _frames(n)
    odo, views = _inputs(n)
    est: Any = provider.estimator
    orig = est.run_chunk
    seen = []

    def flaky(lc: Any, rc: Any) -> Any:
        seen.append(len(lc))
        if len(seen) == 2:
            raise RuntimeError("injected: worker failed")
        return orig(lc, rc)

    monkeypatch.setattr(est, "run_chunk", flaky)
    errors = provider.errors
    c = provider.stream_chunk
    assert c is not None
    for a in range(0, n, c):
        provider.prefetch(left, right, a, min(a + c, n))
    out = provider.perceive(left, right, odo, views)
    assert [e.fault for e in out] == ["estimator_error"] * n
    assert provider.errors == errors + 1 and "injected" in str(provider.first_error)
    monkeypatch.setattr(est, "run_chunk", orig)
    ok = provider.perceive(left, right, odo, views)  # the next step is served again
    assert all(not e.fault and math.isfinite(e.mu_m) for e in ok)
