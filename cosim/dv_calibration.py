"""Relative-speed calibration of an ensemble: short rendered sequences with braking / accelerating leads.

Calibration windows are drawn like the headway calibration data (headway 2-70 m on the highway network's
lanes, speeds 0-25 m/s), here as short trajectories (`perception.relative_speed.simulate_calibration_windows`: the
lead's acceleration in [-4, +2] m/s^2, switching once, the ego's in [-3, +2] m/s^2). Each frame is rendered in clear
weather and run through the ensemble; the residuals of the windowed relative speed are stored next to the weights
(`perception.ensemble.relative_speed_calibration`), with the weights' checksum.

    .venv/bin/python -m cosim.dv_calibration [--model DIR] [--n 1000] [--seed 0]

1000 windows of 6 frames (0.5 s) cost about a minute on one core.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray


def render_windows(
    windows: dict[str, NDArray[np.float64]],
    rng: np.random.Generator,
    step_s: float = 0.1,
    camera: object | None = None,
) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
    """Render every frame of every window (n * frames stereo pairs, window-major) on a random lane of the
    highway network."""
    from cosim.dataset import LEAD_SIZE_M, lane_chains, network_file
    from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose

    cam = camera if camera is not None else CameraSpec()
    d = windows["headway_m"]
    n, frames = d.shape
    ego_speed = windows["ego_speed_mps"]
    lefts: list[NDArray[np.uint8]] = []
    rights: list[NDArray[np.uint8]] = []
    nets: dict[str, tuple[StereoRenderer, list[Any]]] = {}
    # the highway only: on the ring's curves a lead 30-70 m ahead leaves the field of view (the headway data set
    # keeps only visible leads there), which the short straight-line windows drawn here do not model
    for name in ("highway",):
        path = network_file(name)
        by_lane, _ = lane_chains(path)
        nets[name] = (StereoRenderer(cam, RoadGeometry.from_net_file(path)), list(by_lane.values()))  # type: ignore[arg-type]
    for j in range(n):
        renderer, chains = nets["highway"]
        chain = chains[int(rng.integers(len(chains)))]
        s_ego = float(rng.uniform(0.0, max(chain.length - 150.0, 1.0)))
        for i in range(frames):
            if i:  # the ego moves along its lane (Euler, as SUMO): the lane markings move in the view
                s_ego += float(ego_speed[j, i]) * step_s
            ex, ey, eyaw = chain.pose_at(s_ego)  # the ego's front bumper
            half = 0.5 * LEAD_SIZE_M[0]
            ego = VehiclePose(
                "ego", ex - half * math.cos(eyaw), ey - half * math.sin(eyaw), eyaw, *LEAD_SIZE_M
            )
            lx, ly, lyaw = chain.pose_at(s_ego + float(d[j, i]) + half)
            lead = VehiclePose("lead", lx, ly, lyaw, *LEAD_SIZE_M, is_lead=True)
            left, right = renderer.render(ego, [lead], seed=j, frame=i)
            lefts.append(left)
            rights.append(right)
    return np.stack(lefts), np.stack(rights)


def calibrate(model: Path | None, n: int, seed: int, window_s: float = 0.5, step_s: float = 0.1) -> Path:
    """Draw, render and estimate `n` windows; write the calibration next to the weights of `model`."""
    import torch

    from perception.ensemble import load_ensemble
    from perception.ensemble.relative_speed_calibration import save_dv_calibration
    from perception.relative_speed import BoxSettings, dv_box, simulate_calibration_windows

    torch.set_num_threads(1)
    rng = np.random.default_rng(seed)
    frames = max(1, round(window_s / step_s)) + 1
    ens = load_ensemble(model)
    w = simulate_calibration_windows(n, rng, frames=frames, step_s=step_s, headway_range_m=(2.0, 70.0))
    t0 = time.perf_counter()
    left, right = render_windows(w, rng, step_s)
    mu_flat = np.empty(left.shape[0])
    var = np.empty(left.shape[0])
    for k in range(0, left.shape[0], 64):
        mu_flat[k : k + 64], var[k : k + 64] = ens.estimate(left[k : k + 64], right[k : k + 64])
    mu, sigma = mu_flat.reshape(n, frames), np.sqrt(var).reshape(n, frames)
    # unshifted slope: no lead-acceleration bounds (shift and margin are applied at load time)
    zero = BoxSettings(lead_accel_min_mps2=0.0, lead_accel_max_mps2=0.0, window_s=window_s)
    res, scale, lag = np.empty(n), np.empty(n), np.empty(n)
    for j in range(n):
        b = dv_box(mu[j], sigma[j], float(w["ego_speed_mps"][j, -1]), w["ego_accel_mps2"][j], step_s, zero)
        res[j], scale[j], lag[j] = w["dv_true_mps"][j] - b.dv_centre, b.dv_scale, b.lag_eff_s
    meta = {
        "seed": seed,
        "frames": frames,
        "lead_accel_range_mps2": [-4.0, 2.0],
        "headway_range_m": [2.0, 70.0],
        "wall_s": round(time.perf_counter() - t0, 1),
        "headway_mae_m": float(np.mean(np.abs(mu - w["headway_m"]))),
    }
    return save_dv_calibration(
        model, residual_mps=res, scale_mps=scale, lag_eff_s=lag, window_s=window_s, step_s=step_s, meta=meta
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cosim.dv_calibration", description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", type=Path, default=None, help="ensemble directory (default: the shipped one)")
    ap.add_argument("--n", type=int, default=1000, help="calibration windows (default 1000)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--window-s", type=float, default=0.5, help="least-squares window (s, default 0.5)")
    args = ap.parse_args(argv)
    if args.n < 20:
        print("error: --n must be >= 20", file=sys.stderr)
        return 2
    if args.model is not None and not (args.model / "model_card.json").is_file():
        print(f"error: {args.model}: no model_card.json (not an ensemble directory)", file=sys.stderr)
        return 2
    path = calibrate(args.model, args.n, args.seed, window_s=args.window_s)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
