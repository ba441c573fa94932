"""Two runs of one study design (before and after a change), compared episode by episode (`cosim compare`).

Episodes pair up by their factors (controller, perception, weather, seed) and axis values: the same study file run
on two versions of the code, or a copy whose base scenario changed a setting (a controller's time gap, the
network), gives the same pairs, and paired tests are far sharper than comparing two rates (each episode is its
own control). Both folders must have the same axes. Per factor cell (controller, perception, weather):

- collision and "min gap below d_s": counts before / after, the discordant pairs (worse: no -> yes, better: yes ->
  no) and the exact two-sided McNemar p-value (a binomial test on the discordant pairs);
- min gap and interval coverage (per episode): the median of the paired differences (after - before) with a
  distribution-free 95 % interval from order statistics, and the exact two-sided sign test.

The p-values are per cell and per metric, not corrected for multiple comparisons. Everything is pure Python (exact
binomial sums); tests/statistical checks the intervals' coverage and the p-values against scipy.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from typing import Any

TIE_M = 1e-6
"""Paired differences smaller than this (m, or coverage share) are ties: dropped by the sign test."""


def binomial_two_sided_p(k: int, n: int) -> float:
    """Exact two-sided p-value of k successes in n fair trials (the outcomes no likelier than k's); 1 when n = 0."""
    if not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n (got k={k}, n={n})")
    if n == 0:
        return 1.0
    # exact integers: equal probabilities compare equal without slack, and int / int stays finite where
    # 2.0**n overflowed (n >= 1024 discordant pairs or signs: an OverflowError in a large study's report)
    pmf = _binomial_coefficients(n)
    return min(1.0, sum(p for p in pmf if p <= pmf[k]) / 2**n)


def _binomial_coefficients(n: int) -> list[int]:
    """C(n, 0), ..., C(n, n) exactly, by the recurrence C(n, i + 1) = C(n, i) (n - i) / (i + 1): one small
    multiplication each, where math.comb per term took 2 s at n = 5000 and 80 s at n = 20000."""
    out = [1]
    for i in range(n):
        out.append(out[-1] * (n - i) // (i + 1))
    return out


def median_interval(diffs: Sequence[float], confidence: float = 0.95) -> tuple[float, float]:
    """Distribution-free interval for the median of `diffs`: the order statistics (x_(j), x_(n+1-j)) with the
    largest j whose coverage 1 - 2 P(Bin(n, 1/2) < j) is at least `confidence`; (-inf, inf) when n is too small
    (n < 6 at 95 %)."""
    xs = sorted(diffs)
    n = len(xs)
    tail = (1.0 - confidence) / 2.0
    j, below, total = 0, 0, 2**n  # exact integers: 2.0**n overflowed from n = 1024
    for i, c in enumerate(_binomial_coefficients(n)):  # j = the number of order statistics cut from each end
        below += c
        if below / total > tail:
            break
        j = i + 1
    if j == 0:
        return -math.inf, math.inf
    return xs[j - 1], xs[n - j]


def _coverage(e: Mapping[str, Any]) -> float | None:
    steps = float(e.get("coverage_steps") or 0.0)
    return float(e.get("interval_covered") or 0.0) / steps if steps > 0 else None


def _binary(pairs: Sequence[tuple[Mapping[str, Any], Mapping[str, Any]]], key: str) -> dict[str, Any]:
    before = sum(bool(b[key]) for b, _ in pairs)
    after = sum(bool(a[key]) for _, a in pairs)
    worse = sum(not b[key] and bool(a[key]) for b, a in pairs)
    better = sum(bool(b[key]) and not a[key] for b, a in pairs)
    return {
        "before": before,
        "after": after,
        "worse": worse,
        "better": better,
        "p": binomial_two_sided_p(worse, worse + better),
    }


def _paired(values: Sequence[tuple[float | None, float | None]]) -> dict[str, Any]:
    from cosim.study.report import _median

    # finite only: a NaN (a hand-made or foreign table) sorted anywhere and made the median and interval noise
    diffs = [d for b, a in values if b is not None and a is not None and math.isfinite(d := a - b)]
    pos = sum(d > TIE_M for d in diffs)
    neg = sum(d < -TIE_M for d in diffs)
    lo, hi = median_interval(diffs)
    return {
        "n": len(diffs),
        "median_diff": _median(diffs),
        "ci95": [lo, hi],
        "higher": pos,
        "lower": neg,
        "p": binomial_two_sided_p(pos, pos + neg),
    }


def pair_key(e: Mapping[str, Any], axes: Sequence[str]) -> tuple[Any, ...]:
    """An episode's place in the design: its factors and its axis values (rounded: read back from two tables)."""
    vals = tuple(None if e.get(a) is None else round(float(e[a]), 9) for a in axes)
    return (str(e.get("controller")), str(e.get("perception")), str(e.get("weather")), e.get("seed"), *vals)


def compare_studies(
    before_rows: Sequence[Mapping[str, Any]],
    after_rows: Sequence[Mapping[str, Any]],
    axes: Sequence[str] = (),
) -> dict[str, Any]:
    """Per factor cell, the paired comparison of the episodes both folders finished (status ok in both), paired
    by `pair_key` over the studies' `axes`."""
    from cosim.study.report import _cell_key, _episodes

    sides = []
    for name, rows in (("before", before_rows), ("after", after_rows)):
        eps = _episodes(rows)
        keyed = {pair_key(e, axes): e for e in eps}
        if len(keyed) < len(eps):  # e.g. a table without its axes metadata: pairs would be silently dropped
            raise ValueError(
                f"{name}: {len(eps) - len(keyed)} episodes share their factors and axis values with another "
                f"(axes: {', '.join(axes) or 'none recorded'}): they cannot be paired"
            )
        sides.append(keyed)
    before, after = sides
    shared = sorted(set(before) & set(after))
    ok = [i for i in shared if before[i].get("status") == "ok" and after[i].get("status") == "ok"]
    cells: dict[tuple[str, str, str], list[tuple[dict[str, Any], dict[str, Any]]]] = {}
    for i in ok:
        cells.setdefault(_cell_key(before[i]), []).append((before[i], after[i]))
    out_cells = []
    for key in sorted(cells):
        pairs = cells[key]
        out_cells.append(
            {
                "controller": key[0],
                "perception": key[1],
                "weather": key[2],
                "episodes": len(pairs),
                "collision": _binary(pairs, "collision"),
                "below_ds": _binary(pairs, "below_ds"),
                "min_gap_m": _paired([(b["min_gap_m"], a["min_gap_m"]) for b, a in pairs]),
                "interval_coverage": _paired([(_coverage(b), _coverage(a)) for b, a in pairs]),
            }
        )
    return {
        "paired_episodes": len(ok),
        "only_before": len(set(before) - set(after)),
        "only_after": len(set(after) - set(before)),
        "not_ok_in_one": len(shared) - len(ok),
        "cells": out_cells,
    }


def compare_controllers(
    rows: Sequence[Mapping[str, Any]], first: str, other: str, axes: Sequence[str]
) -> dict[str, Any]:
    """Within one study: controller `other`'s episodes against `first`'s at the same perception, weather, seed and
    axis values (`compare_studies` with `first` as "before"); its cells are labelled ``"first -> other"``."""
    label = (
        f"{first} -> {other}"  # one cell label for both sides, so that the two controllers' episodes pair up
    )
    side = [
        [{**r, "controller": label} for r in rows if str(r.get("controller")) == c] for c in (first, other)
    ]
    return compare_studies(_fill_inert(side[0], side[1], axes), _fill_inert(side[1], side[0], axes), axes)


def _fill_inert(
    rows: Sequence[Mapping[str, Any]], others: Sequence[Mapping[str, Any]], axes: Sequence[str]
) -> list:
    """An axis a controller does not read is null in its rows (`StudySpec.inert_axes`: one run stands for every
    value): that row pairs with the other controller's episode at each value it ran there."""
    out: list[dict[str, Any]] = []
    cells: dict[tuple[Any, ...], list[Mapping[str, Any]]] = {}
    for o in others:  # the same perception, weather and seed (the controller is the other side's)
        cells.setdefault(pair_key(o, ())[1:], []).append(o)
    for r in rows:
        mates = cells.get(pair_key(r, ())[1:], [])
        filled = {a: sorted({o[a] for o in mates if o.get(a) is not None}) for a in axes if r.get(a) is None}
        nulls = [a for a, v in filled.items() if v]  # null on both sides: it pairs as null
        values = [filled[a] for a in nulls]
        if not nulls:
            out.append(dict(r))
            continue
        for combo in itertools.product(*values):
            # one record per standing-in (the pairing pools an episode's egos by id)
            tag = ",".join(f"{a}={v:g}" for a, v in zip(nulls, combo))
            out.append({**r, **dict(zip(nulls, combo)), "episode_id": f"{r.get('episode_id')}@{tag}"})
    return out


def controller_pairs(rows: Sequence[Mapping[str, Any]], axes: Sequence[str]) -> list[dict[str, Any]]:
    """Within one study: every other controller against the study's first (its rows' first controller), the
    cells of `compare_controllers`. Empty with fewer than two controllers."""
    order = list(dict.fromkeys(str(r.get("controller")) for r in rows))
    cells: list[dict[str, Any]] = []
    for other in order[1:]:
        try:
            cells += compare_controllers(rows, order[0], other, axes)["cells"]
        except ValueError:  # episodes that cannot be told apart (cannot happen with a study's own table)
            continue
    return cells


def comparison_rows(cells: Sequence[Mapping[str, Any]]) -> list[str]:
    """Markdown table (header and one row per cell) of `compare_studies` cells."""
    lines = [
        "| controllers | perception | weather | episodes | collisions before -> after (worse / better, p) "
        "| min gap < d_s before -> after (worse / better, p) | min gap change, median [95 % CI] (m) "
        "(higher / lower, p) | interval coverage change, median [95 % CI] (higher / lower, p) |",
        "| --- | --- | --- | ---: | --- | --- | --- | --- |",
    ]

    def binary(b: Mapping[str, Any]) -> str:
        return f"{b['before']} -> {b['after']} ({b['worse']} / {b['better']}, p {_p(b['p'])})"

    def paired(d: Mapping[str, Any], fmt: str) -> str:
        if d["n"] == 0:
            return "-"
        lo, hi = d["ci95"]
        return (
            f"{_num(d['median_diff'], fmt)} [{_num(lo, fmt)}, {_num(hi, fmt)}] "
            f"({d['higher']} / {d['lower']}, p {_p(d['p'])})"
        )

    for c in cells:
        lines.append(
            f"| {c['controller']} | {c['perception']} | {c['weather']} | {c['episodes']} | {binary(c['collision'])} "
            f"| {binary(c['below_ds'])} | {paired(c['min_gap_m'], '+.2f')} | {paired(c['interval_coverage'], '+.3f')} |"
        )
    return lines


NOTE = (
    "Paired tests: exact McNemar on the discordant episodes (collision, min gap below d_s), exact sign test and an "
    "order-statistic interval for the median paired difference (ties below 1e-6 dropped); per cell and metric, not "
    "corrected for multiple comparisons. An interval of (-inf, inf): fewer than 6 paired episodes."
)


def _p(p: float) -> str:
    return "1" if p >= 0.9995 else f"{p:.3f}" if p >= 0.001 else f"{p:.1e}"


def _num(v: float, fmt: str) -> str:
    return (
        "-"
        if v is None or math.isnan(v)
        else ("-inf" if v == -math.inf else "inf" if v == math.inf else format(v, fmt))
    )


def format_comparison(res: Mapping[str, Any], before: str, after: str) -> str:
    """The comparison as markdown: one row per cell."""
    lines = [
        f"Comparison: before = `{before}`, after = `{after}`",
        "",
        f"{res['paired_episodes']} paired episodes (finished in both; {res['only_before']} only before, "
        f"{res['only_after']} only after, {res['not_ok_in_one']} failed or refused in one or both: left out).",
        "",
        *comparison_rows(res["cells"]),
        "",
        NOTE,
    ]
    return "\n".join(lines)
