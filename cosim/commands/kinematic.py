"""`cosim kinematic`: the closed-loop check without SUMO (paper section 5.3 on its kinematic model).

Writes fig8.png (five panels like the paper's Fig. 8) and metrics.json into --out and prints where they are.
Exit codes: 0 no collision and the ego settles at or beyond d_s; 1 otherwise (the files are still written).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from control import CONTROLLERS
from cosim.errors import EXIT_FAILED, EXIT_OK, InputError, check_out_dir


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "kinematic",
        help="closed-loop check of the conformal tube MPC on the paper's kinematic model (no SUMO)",
        description="Replay the paper's section 5.3 experiment on its kinematic model: the ego starts at an unsafe "
        "headway and brakes, the lead decelerates after 2 s, the ego follows. Synthetic heavy-tailed, "
        "heteroscedastic headway errors; calibration scores from the same error model; Prop. 2 box from "
        "estimates 1 s apart with odometry; the MPC re-solved every 0.1 s. Writes fig8.png and metrics.json.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    p.add_argument("--out", metavar="DIR", type=Path, default=Path("runs/kinematic"), help="output directory")
    p.add_argument("--seed", metavar="N", type=int, default=0, help="random seed (errors and calibration)")
    built = [n for n in CONTROLLERS if not CONTROLLERS.entry(n).meta.get("external")]
    p.add_argument("--controller", choices=built, default=CONTROLLERS.default, help="controller")
    p.add_argument(
        "--alpha",
        type=float,
        default=None,
        help="miscoverage for --controller fixed_alpha_tube (default: 0.1; the others take none)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from cosim.kinematic import KinematicScenario, run_kinematic_check, write_outputs

    check_out_dir(args.out)
    if args.seed < 0:
        raise InputError(f"--seed must be >= 0 (got {args.seed})")
    if args.alpha is not None and args.controller != "fixed_alpha_tube":  # it was silently ignored
        raise InputError(
            f"--alpha only applies to --controller fixed_alpha_tube (got --alpha {args.alpha:g} with "
            f"--controller {args.controller})"
        )
    alpha = (0.1 if args.alpha is None else args.alpha) if args.controller == "fixed_alpha_tube" else None
    scenario = KinematicScenario(controller=args.controller, alpha=alpha)
    if alpha is not None:
        n = scenario.n_calibration
        # q(alpha) is infinite below 1/(n+1): no tube of that coverage can be certified with n scores
        if not 1.0 / (n + 1) <= alpha < 1.0:
            raise InputError(
                f"--alpha must be in [1/(n+1), 1) = [{1.0 / (n + 1):.2g}, 1) for the check's n = {n} "
                f"calibration scores (got {alpha:g})"
            )
    result = run_kinematic_check(scenario, seed=args.seed)
    fig, metrics = write_outputs(result, args.out)
    m = result.metrics
    print(
        f"kinematic check ({m['controller']}, seed {args.seed}): collision={m['collision']}, "
        f"min gap {m['min_gap_m']:.2f} m, settled gap {m['settled_gap_m']:.2f} m "
        f"(d_s = {m['stop_distance_m']:g} m), contingency steps {m['contingency_steps']}/{m['steps']}"
    )
    print(f"figure:  {fig}")
    print(f"metrics: {metrics}")
    ok = not m["collision"] and m["settled_at_or_beyond_stop_distance"]
    return EXIT_OK if ok else EXIT_FAILED
