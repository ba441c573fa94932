"""The evaluation's test scenes: fresh seeds, the 5 -> 60 -> 5 m trajectory, the condition groups."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from perception import evaluation as ev

__all__ = ["TEST_SEED_BASE", "scene_groups", "scene_seed", "trajectory_scenes"]

# Scene seeds far from the small seeds that training and the tests use, so test scenes are fresh draws.
TEST_SEED_BASE = 7_000_000


def scene_seed(seed: int, k: int) -> int:
    """Seed of the k-th scene draw of an evaluation with ``seed`` (1 test, 2 dense calibration, 3 trajectory)."""
    return TEST_SEED_BASE + 100 * seed + k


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
