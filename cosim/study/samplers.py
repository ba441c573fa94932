"""Samplers of the axes, by name (a registry): grid, random, sobol, cross_entropy.

Every sampler has one small interface, so the runner treats the fixed designs and the adaptive search alike:
``ask()`` gives the next batch of points (``{dotted key: value}``; an empty list when done) and ``tell(points,
robustness)`` hands back each point's robustness (lower = worse; only cross_entropy uses it). One sampler is built
per factor combination with the same seed, so every controller sees the same points (common random numbers).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from typing import Any, Protocol

import numpy as np

from cosim.study.spec import Axis, SamplerSpec

Point = dict[str, float]


class Sampler(Protocol):
    def ask(self) -> list[Point]: ...

    def tell(self, points: Sequence[Point], robustness: Sequence[float]) -> None: ...

    def summary(self) -> dict[str, Any]: ...


SAMPLERS: dict[str, Callable[[Sequence[Axis], SamplerSpec], Sampler]] = {}
"""Sampler factories by name; `register_sampler` adds one (the study file's sampler.kind picks it)."""


def register_sampler(name: str) -> Callable[[Any], Any]:
    def deco(factory: Any) -> Any:
        SAMPLERS[name] = factory
        return factory

    return deco


def make_sampler(axes: Sequence[Axis], spec: SamplerSpec) -> Sampler:
    try:
        factory = SAMPLERS[spec.kind]
    except KeyError:
        raise ValueError(f"unknown sampler {spec.kind!r} (valid: {', '.join(SAMPLERS)})") from None
    return factory(axes, spec)


class _Fixed:
    """A design known up front: all points at the first ask."""

    def __init__(self, points: list[Point]) -> None:
        self._points: list[Point] | None = points

    def ask(self) -> list[Point]:
        out, self._points = self._points or [], None
        return out

    def tell(self, points: Sequence[Point], robustness: Sequence[float]) -> None:
        pass

    def summary(self) -> dict[str, Any]:
        return {}


@register_sampler("grid")
def grid_sampler(axes: Sequence[Axis], spec: SamplerSpec) -> Sampler:
    """Every combination of the axes' values (a range gives `levels` equally spaced values)."""
    if not axes:
        return _Fixed([{}])
    values = [a.grid_values() for a in axes]
    return _Fixed([{a.key: v for a, v in zip(axes, combo)} for combo in itertools.product(*values)])


def _from_unit(axes: Sequence[Axis], u: np.ndarray) -> list[Point]:
    return [{a.key: a.from_unit(float(x)) for a, x in zip(axes, row)} for row in u]


@register_sampler("random")
def random_sampler(axes: Sequence[Axis], spec: SamplerSpec) -> Sampler:
    """`samples` independent uniform points (a list axis: a uniform choice of its values)."""
    rng = np.random.default_rng(spec.seed)
    return _Fixed(_from_unit(axes, rng.random((spec.samples, len(axes)))))


@register_sampler("sobol")
def sobol_sampler(axes: Sequence[Axis], spec: SamplerSpec) -> Sampler:
    """`samples` points of a scrambled Sobol sequence (scipy.stats.qmc): even cover of the box for few points."""
    from scipy.stats import qmc

    engine = qmc.Sobol(len(axes), scramble=True, seed=spec.seed)
    m = math.ceil(math.log2(max(spec.samples, 1)))
    u = engine.random_base2(m)[: spec.samples]  # a power-of-two prefix keeps the balance properties
    return _Fixed(_from_unit(axes, u))


class CrossEntropySampler:
    """Falsification by the cross-entropy method over the axes, within an episode budget.

    Ranges are searched in unit coordinates with a truncated normal per axis (start: uniform), list axes with a
    categorical distribution. After each round the distribution is refit (smoothed) to the elite: the
    ``elite_fraction * batch`` lowest-robustness points seen so far. `summary()` reports the failing region: the
    points below 0 and the final sampling distribution in axis units.
    """

    def __init__(self, axes: Sequence[Axis], spec: SamplerSpec) -> None:
        self.axes = list(axes)
        self.spec = spec
        self.rng = np.random.default_rng(spec.seed)
        self.budget = spec.samples
        self.asked = 0
        self.rounds = 0
        n = len(self.axes)
        self.mean = np.full(n, 0.5)
        self.sd = np.full(n, math.inf)  # inf: uniform (the first round)
        self.probs = [
            np.full(len(a.values), 1.0 / len(a.values)) if a.values is not None else None for a in self.axes
        ]
        self.seen_u: list[np.ndarray] = []
        self.seen_r: list[float] = []
        self._pending: list[np.ndarray] = []

    def _draw(self) -> np.ndarray:
        u = np.empty(len(self.axes))
        for j in range(len(self.axes)):
            p = self.probs[j]
            if p is not None:
                k = int(self.rng.choice(len(p), p=p))
                u[j] = (k + 0.5) / len(p)
            elif not math.isfinite(self.sd[j]):
                u[j] = self.rng.random()
            else:
                for _ in range(100):  # truncated normal by rejection; clip if the mass in [0, 1) is tiny
                    x = self.rng.normal(self.mean[j], self.sd[j])
                    if 0.0 <= x < 1.0:
                        break
                u[j] = min(max(x, 0.0), 1.0 - 1e-12)
        return u

    def ask(self) -> list[Point]:
        n = min(self.spec.batch, self.budget - self.asked)
        if n <= 0:
            return []
        self._pending = [self._draw() for _ in range(n)]
        self.asked += n
        return _from_unit(self.axes, np.array(self._pending))

    def tell(self, points: Sequence[Point], robustness: Sequence[float]) -> None:
        self.seen_u.extend(self._pending)
        self.seen_r.extend(float(r) for r in robustness)
        self._pending = []
        self.rounds += 1
        k = max(2, math.ceil(self.spec.elite_fraction * self.spec.batch))
        order = np.argsort(np.array(self.seen_r), kind="stable")[:k]
        elite = np.array([self.seen_u[i] for i in order])
        # rank weights (best first, as CMA-ES's); the spread is widened 1.5x and floored so that a few elite
        # points do not collapse the search before it reaches a boundary of the box (where failures often are)
        weights = np.log(len(order) + 0.5) - np.log(np.arange(1, len(order) + 1))
        weights /= weights.sum()
        w = self.spec.smoothing
        for j, a in enumerate(self.axes):
            p = self.probs[j]
            if p is not None:
                assert a.values is not None
                idx = np.minimum((elite[:, j] * len(p)).astype(int), len(p) - 1)
                freq = np.asarray(np.bincount(idx, weights=weights, minlength=len(p)), dtype=float)
                freq = 0.9 * freq + 0.1 / len(p)  # every value keeps some chance
                self.probs[j] = w * freq + (1 - w) * p
            else:
                prev_sd = self.sd[j] if math.isfinite(self.sd[j]) else 1.0 / math.sqrt(12.0)
                self.mean[j] = w * float(weights @ elite[:, j]) + (1 - w) * self.mean[j]
                self.sd[j] = max(0.05, w * 1.5 * float(elite[:, j].std()) + (1 - w) * prev_sd)

    def summary(self) -> dict[str, Any]:
        region: dict[str, Any] = {}
        fails = [u for u, r in zip(self.seen_u, self.seen_r) if r < 0]
        for j, a in enumerate(self.axes):
            entry: dict[str, Any] = {}
            probs = self.probs[j]
            if probs is not None:
                assert a.values is not None
                entry["probabilities"] = {f"{v:g}": float(p) for v, p in zip(a.values, probs)}
            else:
                assert a.low is not None and a.high is not None
                span, low = a.high - a.low, a.low
                if a.integer:  # the unit interval is cut into high - low + 1 equal shares, one per integer
                    span, low = span + 1.0, low - 0.5
                entry["mean"] = low + float(self.mean[j]) * span
                entry["sd"] = float(self.sd[j]) * span if math.isfinite(self.sd[j]) else None
            if fails:
                vals = [a.from_unit(float(u[j])) for u in fails]
                entry["failing_min"] = min(vals)
                entry["failing_max"] = max(vals)
            region[a.key] = entry
        first = next((i + 1 for i, r in enumerate(self.seen_r) if r < 0), None)
        return {
            "rounds": self.rounds,
            "episodes": len(self.seen_r),
            "failures": len(fails),
            "episodes_to_first_failure": first,
            "min_robustness": min(self.seen_r) if self.seen_r else None,
            "region": region,
        }


@register_sampler("cross_entropy")
def cross_entropy_sampler(axes: Sequence[Axis], spec: SamplerSpec) -> Sampler:
    return CrossEntropySampler(axes, spec)
