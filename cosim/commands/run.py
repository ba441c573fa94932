"""`cosim run SCENARIO`: one closed-loop co-simulation episode, written to a run directory.

Exit codes: 0 the episode ran (a collision is a result, recorded in metrics.json); 1 the run failed midway (what was
recorded so far is still written) or could not be set up; 2 a bad scenario file, option or setting, or missing or
corrupt ensemble weights ("error: <message>", no traceback); 3 a collision when --fail-on-collision is given. Tracebacks go
to error.log in the run directory.
"""

from __future__ import annotations

import argparse
import sys
import time
import traceback
from pathlib import Path
from typing import Any

from cosim.controllers import CONTROLLERS
from cosim.errors import InputError, check_out_dir
from cosim.providers import PROVIDERS
from cosim.render.weather import EFFECTS

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_COLLISION = 0, 1, 2, 3


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "run",
        help="run one scenario in closed loop and write its trace, metrics, figure (and video)",
        description="Run one scenario file in closed loop: SUMO -> stereo render -> perception -> conformal\n"
        "state box -> controller -> SUMO, one SUMO step (0.1 s) at a time, until the scenario's duration or\n"
        "the first collision involving an ego. The run directory gets trace.csv (one row per ego per step),\n"
        "metrics.json, fig8.png (the paper's Fig. 8 panels) and scenario.toml (the resolved scenario with\n"
        "the overrides below applied).\n\n"
        "exit codes: 0 the episode ran (a collision is a result, recorded in metrics.json); 1 the run failed\n"
        "midway (partial results written); 2 a bad scenario file or option; 3 a collision with\n"
        "--fail-on-collision.",
        epilog="examples:\n"
        "  cosim run sumo_scenarios/paper_experiment.toml --out runs/demo\n"
        "  cosim run sumo_scenarios/hard_brake.toml --perception oracle --controller sumo_acc\n"
        "  cosim run sumo_scenarios/cut_in.toml --weather rain --seed 4 --video\n"
        "options left out keep the scenario file's value.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "scenario", metavar="SCENARIO", type=Path, help="scenario file (TOML), e.g. sumo_scenarios/*.toml"
    )
    p.add_argument(
        "--out",
        metavar="DIR",
        type=Path,
        default=None,
        help="run directory for the results (default: runs/<scenario name>)",
    )
    p.add_argument(
        "--controller",
        metavar="NAME",
        choices=CONTROLLERS.names(),
        default=None,
        help="override the scenario's controller (default: the scenario's, else "
        + CONTROLLERS.default
        + "): "
        + "; ".join(f"{n}: {CONTROLLERS.entry(n).summary}" for n in CONTROLLERS),
    )
    p.add_argument(
        "--perception",
        metavar="NAME",
        choices=PROVIDERS.names(),
        default=None,
        help="override the scenario's perception provider: "
        + "; ".join(f"{n}: {PROVIDERS.entry(n).summary}" for n in PROVIDERS),
    )
    p.add_argument(
        "--weather",
        metavar="NAME",
        choices=EFFECTS.names(),
        default=None,
        help="override the scenario's weather kind: " + ", ".join(EFFECTS.names()),
    )
    p.add_argument(
        "--seed", metavar="N", type=int, default=None, help="override the scenario's seed (int >= 0)"
    )
    p.add_argument(
        "--video",
        action="store_true",
        help="also write video.mp4: the ego's stereo view, upscaled, "
        "with the estimate and its 90%% conformal interval drawn on it",
    )
    p.add_argument(
        "--no-render",
        action="store_true",
        help="skip rendering (faster; not with --perception "
        "ensemble, which needs the images, nor with --video)",
    )
    p.add_argument("--fail-on-collision", action="store_true", help="exit with code 3 if an ego collides")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=run_command)


def _error(msg: str) -> int:
    print(f"error: {msg}", file=sys.stderr)
    return EXIT_BAD_INPUT


def run_command(args: argparse.Namespace) -> int:
    from cosim.scenario import ScenarioError, dump_scenario, load_scenario

    try:
        scenario = load_scenario(args.scenario)
        overrides = {
            k: v
            for k, v in (
                ("controller", args.controller),
                ("perception", args.perception),
                ("weather", args.weather),
                ("seed", args.seed),
            )
            if v is not None
        }
        if overrides:
            scenario = scenario.with_overrides(**overrides)
    except ScenarioError as exc:
        return _error(str(exc))
    except (FileNotFoundError, IsADirectoryError) as exc:
        return _error(f"{args.scenario}: no such scenario file ({exc.strerror})")
    if args.no_render and args.video:
        return _error("--video needs rendering: drop --no-render")
    if args.no_render and scenario.perception.provider == "ensemble":
        return _error(
            "perception 'ensemble' needs rendered images: drop --no-render or use --perception oracle"
        )

    out_dir: Path = args.out if args.out is not None else Path("runs") / scenario.name
    try:
        check_out_dir(out_dir)  # before SUMO starts: a file as --out would lose the whole run afterwards
    except InputError as exc:
        return _error(str(exc))
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "scenario.toml").write_text(dump_scenario(scenario))
    return execute(
        scenario,
        out_dir,
        render=not args.no_render,
        video=args.video,
        progress=not args.no_progress,
        fail_on_collision=args.fail_on_collision,
    )


def _summary(m: dict[str, Any]) -> str:
    def f(key: str, fmt: str) -> str:
        v = m.get(key)
        return "-" if v is None else format(v, fmt)

    return (
        f"{m['scenario']}: {m['steps']} steps, {m['controller']} + {m['perception']}: "
        f"collision {'YES' if m['collision'] else 'no'}, min gap {f('min_gap_m', '.2f')} m, "
        f"interval coverage {f('interval_coverage', '.3f')}, contingency steps {m['contingency_steps']}, "
        f"{f('realtime_factor', '.0f')}x real time"
    )


def execute(
    scenario: Any,
    out_dir: Path,
    *,
    render: bool = True,
    video: bool = False,
    progress: bool = False,
    fail_on_collision: bool = False,
) -> int:
    """Run the episode and write its outputs (also when it fails midway); returns the exit code."""
    from cosim.errors import is_user_error
    from cosim.loop import LoopSettings, build_loop
    from cosim.recording import VideoWriter, run_metrics, write_run
    from cosim.session import SumoSession

    t_start = time.perf_counter()
    records: list[Any] = []
    loop: Any = None
    videos: dict[str, VideoWriter] = {}
    error: str | None = None
    wall_s = 0.0
    ssm: dict[str, dict[str, Any]] = {}
    try:
        with SumoSession(scenario) as sim:
            loop = build_loop(scenario, sim, settings=LoopSettings(render=render))
            if video:
                for i, e in enumerate(loop.ego_ids):
                    name = "video.mp4" if i == 0 else f"video_{e}.mp4"
                    videos[e] = VideoWriter(
                        out_dir / name,
                        fps=1.0 / scenario.step_s,
                        range_m=loop.provider.range_m,
                        camera=scenario.camera,
                    )
            from tqdm import tqdm

            bar = tqdm(
                total=loop.n_steps,
                desc=scenario.name,
                unit="step",
                file=sys.stderr,
                disable=not progress,
                mininterval=0.5,
                leave=False,
            )
            t0 = time.perf_counter()
            try:
                while not loop.done:
                    recs = loop.step()
                    records.extend(recs)
                    if videos and loop.last_frames is not None:
                        left, right = loop.last_frames
                        for i, r in enumerate(recs):
                            videos[r.ego_id].add(left[i], right[i], r)
                    bar.update(1)
            finally:
                wall_s = time.perf_counter() - t0
                bar.close()
                for e in loop.ego_ids:
                    try:
                        ssm[e] = {f"ssm_{k}": v for k, v in sim.ssm(e).items()}
                    except Exception:  # noqa: BLE001 - SSM values are extras; a failed read must not lose the run
                        ssm[e] = {}
    except (Exception, KeyboardInterrupt) as exc:  # noqa: BLE001 - record what ran, then report the failure
        error = "interrupted" if isinstance(exc, KeyboardInterrupt) else f"{type(exc).__name__}: {exc}"
        (out_dir / "error.log").write_text(traceback.format_exc())
        if loop is None and not isinstance(exc, KeyboardInterrupt):
            # set-up failed (placement, weights, settings): nothing ran, so there is nothing to record
            print(f"error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT if isinstance(exc, ValueError) or is_user_error(exc) else EXIT_FAILED
    finally:
        for v in videos.values():
            v.close()
    collision = loop.collision if loop is not None else None
    settings = (
        next(iter(loop.controllers.values())).settings if loop is not None and loop.controllers else None
    )
    v_set = getattr(settings, "v_set_mps", None)
    d_s = getattr(settings, "stop_distance_m", None)
    metrics = run_metrics(
        records,
        step_s=scenario.step_s,
        v_set_mps=v_set,
        wall_s=wall_s,
        collision=collision,
        per_ego_extra=ssm,
        extra={
            "scenario": scenario.name,
            "controller": scenario.controller.name,
            "perception": scenario.perception.provider,
            "weather": getattr(scenario.weather, "kind", None),
            "seed": scenario.seed,
            "egos_n": len(loop.ego_ids) if loop is not None else 0,
            "render": render,
            "report_alpha": loop.settings.report_alpha if loop is not None else None,
            "q_report": loop.q_report if loop is not None else None,
            "completed": error is None
            and loop is not None
            and (loop.k >= loop.n_steps or collision is not None),
            "error": error,
            "total_wall_s": time.perf_counter() - t_start,
        },
    )
    paths = write_run(out_dir, records, metrics, title=scenario.name, d_s_m=d_s)
    print(_summary(metrics))
    print(f"results: {out_dir}")
    if "figure" in paths:
        print(f"figure:  {paths['figure']}")
    if videos:
        print(f"video:   {out_dir / 'video.mp4'}")
    if error is not None:
        print(
            f"error: run failed at step {len(records) // max(1, metrics['egos_n'])}: {error} "
            f"(partial results written; traceback in {out_dir / 'error.log'})",
            file=sys.stderr,
        )
        return EXIT_FAILED
    if collision is not None:
        print(f"collision at t = {collision['time_s']:.1f} s involving {', '.join(collision['egos'])}")
        if fail_on_collision:
            return EXIT_COLLISION
    return EXIT_OK
