"""Box coverage at alpha = 0.1 over random closed-loop SUMO episodes (issue 8 target), for several boxes at once.

Each episode: highway, one ego behind a scripted lead; random start gap (15-60 m), speeds (8-20 m/s) and lead
speed changes at accelerations within [-4, +2] m/s^2 (knots every 1.5-3 s). The loop runs the real SUMO, renderer
(ensemble) and PIQP; the box named by ``--drive`` feeds the controller, the others are computed as shadows on the
very same estimates (perception only: coverage does not depend on who drives). Reported per box, over the steps
with a lead in range after the first second:

- coverage on the steps where the lead's speed changed by > 0.5 m/s over the last 1 s, and on the others;
- the share of episodes whose own coverage (all such steps) is >= 0.8;
- episode-clustered 95 % bootstrap intervals (whole episodes resampled: steps within one are correlated);
- for the driving box: the open-loop claim rate against the mean reported bound (cosim.recording), pooled with an
  episode-clustered 95 % interval, and their paired difference; with safe_tube also the backup claim.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/box_coverage.py --perception noisy --episodes 100
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/box_coverage.py --perception ensemble --episodes 100 --json out.json
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.loop import build_loop  # noqa: E402
from cosim.providers import (  # noqa: E402
    BOX_REFERENCE_ALPHA,
    Perception,
    _box_settings,
    _make_boxes,
    _perceive_box,
    make_provider,
)
from cosim.recording import LEAD_CHANGE_MPS, START_S, episode_metrics  # noqa: E402
from cosim.scenario import parse_scenario  # noqa: E402
from cosim.session import SumoSession  # noqa: E402
from perception.conformal import conformal_quantile  # noqa: E402
from perception.jsonio import dumps, write_json  # noqa: E402


def random_scenario(i: int, seed: int, perception: str, box: str, controller: str, duration_s: float) -> Any:
    rng = np.random.default_rng([seed, i])
    v0 = float(rng.uniform(8.0, 20.0))
    knots, t, v = [[0.0, v0]], float(rng.uniform(0.5, 2.0)), v0
    knots.append([t, v])
    while t < duration_s:
        dt = float(rng.uniform(1.5, 3.0))
        a = float(rng.uniform(-4.0, 2.0))
        v_new = float(np.clip(v + a * dt, 0.0, 25.0))
        t += dt
        knots.append([round(t, 3), round(v_new, 3)])
        v = v_new
    data = {
        "name": f"box_coverage_{i}",
        "description": "random lead speed changes",
        "duration_s": duration_s,
        "step_s": 0.1,
        "seed": int(seed * 1000 + i),
        "network": "networks/highway.net.xml",
        "ego": [
            {
                "id": "ego0",
                "lane": 1,
                "gap_m": float(rng.uniform(15.0, 60.0)),
                "speed_mps": float(np.clip(v0 + rng.uniform(-3.0, 3.0), 5.0, 20.0)),
            }
        ],
        "lead": {
            "id": "lead",
            "behaviour": "profile",
            "start_position_m": 250.0,
            "speed_mps": v0,
            "profile": knots,
            "max_decel_mps2": 8.0,
            "max_accel_mps2": 3.0,
        },
        "weather": {"kind": "clear", "intensity": 0.0},
        "perception": {"provider": perception, "box": box},
        "controller": {"name": controller},
    }
    return parse_scenario(data, ROOT / "sumo_scenarios" / "box_coverage.toml", where=f"episode {i}")


class ShadowBoxes:
    """The driving provider plus shadow boxes built on the same raw estimates."""

    def __init__(self, base: Any, kinds: list[str], step_s: float) -> None:
        self.base = base
        self.name, self.calibration_scores = base.name, base.calibration_scores
        self.range_m, self.uses_frames = base.range_m, base.uses_frames
        dv = getattr(base, "dv_calibration_scores", None)
        self.kinds = kinds
        self.builders = {
            k: _make_boxes(k, 1, step_s, 1.0, "euler", _box_settings(None), base.calibration_scores, dv)
            for k in kinds
        }
        self.last: dict[str, Perception] = {}

    def perceive(self, left: Any, right: Any, odometry: Any, truths: Any) -> list[Perception]:
        raw = self._raw(left, right, truths)
        out = [_perceive_box(self.base._boxes[0], raw[0], raw[1], odometry[0])]
        self.last = {k: _perceive_box(b[0], raw[0], raw[1], odometry[0]) for k, b in self.builders.items()}
        return out

    def _raw(self, left: Any, right: Any, truths: Any) -> tuple[float, float]:
        b = self.base
        if b.name == "ensemble":
            mu, var = b.estimator.estimate(left, right)
            return float(mu[0]), math.sqrt(float(var[0]))
        if b.name == "noisy":
            t = truths[0]
            d = b.range_m if t.headway_m is None else min(t.headway_m, b.range_m)
            mu, sigma = b.model.measure(np.array([d]), b._rng)
            return float(mu[0]), float(sigma[0])
        raise ValueError("shadow boxes need the noisy or ensemble provider")


def in_box(est: Perception, q: float, truth: Any) -> bool:
    half = q * est.r + est.margin
    x = (float(truth.headway_m), float(truth.relative_speed_mps), float(truth.ego_speed_mps))
    return all(abs(x[j] - float(est.xbar[j])) <= float(half[j]) + 1e-9 for j in range(3))


def run_episode(scn: Any, kinds: list[str]) -> dict[str, Any]:
    step_s = scn.step_s
    lag = round(START_S / step_s)
    with SumoSession(scn) as sim:
        p = scn.perception
        base = make_provider(p.provider, n_egos=1, step_s=step_s, seed=scn.seed, box=p.box)
        shadow = ShadowBoxes(base, kinds, step_s) if p.provider != "oracle" else None
        loop = build_loop(scn, sim, provider=shadow if shadow is not None else base)
        q = float(conformal_quantile(base.calibration_scores, BOX_REFERENCE_ALPHA))
        rows: dict[str, list[tuple[bool, bool]]] = {k: [] for k in [p.box, *kinds]}
        lead_v: list[float] = []
        records = []
        t0 = time.perf_counter()
        while not loop.done:
            rec = loop.step()[0]
            records.append(rec)
            t = rec.truth
            lead_v.append(float(t.lead_speed_mps) if rec.lead_in_range else math.nan)
            k = len(lead_v) - 1
            if k < lag or not rec.lead_in_range or not math.isfinite(lead_v[k - lag]):
                continue
            changing = abs(lead_v[k] - lead_v[k - lag]) > LEAD_CHANGE_MPS
            rows[p.box].append((changing, in_box(rec.estimate, q, t)))
            if shadow is not None:
                for kind, est in shadow.last.items():
                    rows[kind].append((changing, in_box(est, q, t)))
        m = episode_metrics(
            records,
            step_s=step_s,
            v_set_mps=None,
            wall_s=time.perf_counter() - t0,
            collision=loop.collision is not None,
        )
    return {"rows": rows, "metrics": m}


def clustered(
    per_episode: list[tuple[float, int]], rng: np.random.Generator, n_boot: int = 2000
) -> list[float]:
    """Pooled coverage and its episode-clustered 95 % bootstrap interval from (covered, steps) per episode."""
    arr = np.array([e for e in per_episode if e[1] > 0], dtype=np.float64)
    if arr.size == 0:
        return [math.nan, math.nan, math.nan]
    pooled = arr[:, 0].sum() / arr[:, 1].sum()
    idx = rng.integers(0, len(arr), (n_boot, len(arr)))
    boot = arr[idx, 0].sum(axis=1) / arr[idx, 1].sum(axis=1)
    return [float(pooled), float(np.quantile(boot, 0.025)), float(np.quantile(boot, 0.975))]


def clustered_difference(
    a: list[tuple[float, int]], b: list[tuple[float, int]], rng: np.random.Generator, n_boot: int = 2000
) -> list[float]:
    """Pooled a-rate minus b-rate over the same episodes (same steps), with an episode-clustered 95 % bootstrap
    interval (the two are paired: both resampled by the same episodes)."""
    if not a:
        return [math.nan, math.nan, math.nan]
    x = np.array([[ha, hb, n] for (ha, n), (hb, _) in zip(a, b)], dtype=np.float64)
    est = (x[:, 0].sum() - x[:, 1].sum()) / x[:, 2].sum()
    idx = rng.integers(0, len(x), (n_boot, len(x)))
    boot = (x[idx, 0].sum(axis=1) - x[idx, 1].sum(axis=1)) / x[idx, 2].sum(axis=1)
    return [float(est), float(np.quantile(boot, 0.025)), float(np.quantile(boot, 0.975))]


def summarise(results: list[dict[str, Any]], seed: int) -> dict[str, Any]:
    rng = np.random.default_rng(seed)
    out: dict[str, Any] = {}
    kinds = list(results[0]["rows"].keys())
    for kind in kinds:
        ch, st, ep_cov = [], [], []
        for r in results:
            rows = r["rows"][kind]
            c = [b for changing, b in rows if changing]
            s = [b for changing, b in rows if not changing]
            ch.append((sum(c), len(c)))
            st.append((sum(s), len(s)))
            if rows:
                ep_cov.append(np.mean([b for _, b in rows]))
        out[kind] = {
            "changing": clustered(ch, rng),
            "changing_steps": int(sum(n for _, n in ch)),
            "steady": clustered(st, rng),
            "episodes_cov_ge_0.8": float(np.mean(np.array(ep_cov) >= 0.8)) if ep_cov else math.nan,
            "episodes": len(ep_cov),
        }
    claims = [r["metrics"] for r in results if r["metrics"]["plan_claim_steps"]]
    n = sum(m["plan_claim_steps"] for m in claims)
    # per episode (held, steps) and (sum of bounds, steps): pooled rates with episode-clustered intervals
    held = [(round(m["plan_claim_rate"] * m["plan_claim_steps"]), m["plan_claim_steps"]) for m in claims]
    bsum = [(m["plan_claim_bound_mean"] * m["plan_claim_steps"], m["plan_claim_steps"]) for m in claims]
    diff = clustered_difference(held, bsum, rng)
    out["plan_claim"] = {
        "rate": clustered(held, rng),
        "bound_mean": clustered(bsum, rng),
        "rate_minus_bound": diff,
        "steps": n,
        "episodes": len(claims),
        "episodes_rate_ge_bound": float(
            np.mean([m["plan_claim_rate"] >= m["plan_claim_bound_mean"] for m in claims])
        )
        if claims
        else math.nan,
    }
    backups = [r["metrics"] for r in results if r["metrics"].get("backup_claim_steps")]
    if backups:
        bh = [
            (round(m["backup_claim_rate"] * m["backup_claim_steps"]), m["backup_claim_steps"])
            for m in backups
        ]
        bb = [
            (m["backup_claim_bound_mean"] * m["backup_claim_steps"], m["backup_claim_steps"]) for m in backups
        ]
        out["backup_claim"] = {
            "rate": clustered(bh, rng),
            "bound_mean": clustered(bb, rng),
            "rate_minus_bound": clustered_difference(bh, bb, rng),
            "steps": sum(n for _, n in bh),
            "episodes": len(backups),
        }
    out["live_lane_stop_max_s"] = max(float(r["metrics"]["live_lane_stop_max_s"]) for r in results)
    out["collisions"] = sum(bool(r["metrics"]["collision"]) for r in results)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--perception", default="noisy", choices=("noisy", "ensemble", "oracle"))
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--duration-s", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--drive", default="windowed", help="box that feeds the controller")
    ap.add_argument(
        "--shadow", default="two_frame,two_frame_lead", help="boxes computed alongside (comma list)"
    )
    ap.add_argument("--controller", default="conformal_tube")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    kinds = [k for k in args.shadow.split(",") if k and k != args.drive]
    results = []
    t0 = time.perf_counter()
    for i in range(args.episodes):
        scn = random_scenario(i, args.seed, args.perception, args.drive, args.controller, args.duration_s)
        results.append(run_episode(scn, kinds if args.perception != "oracle" else []))
        if (i + 1) % 10 == 0:
            print(f"{i + 1} episodes, {time.perf_counter() - t0:.0f} s", file=sys.stderr, flush=True)
    summary = summarise(results, args.seed)
    summary["args"] = {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()}
    summary["wall_s"] = round(time.perf_counter() - t0, 1)
    print(dumps(summary, indent=1), end="")
    if args.json is not None:
        write_json(args.json, summary, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
