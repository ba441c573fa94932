"""`cosim run SCENARIO`: one closed-loop co-simulation episode, written to a run directory (the run folder).

Exit codes: 0 the episode ran (a collision is a result, recorded in metrics.json); 1 the run failed midway (what was
recorded so far is still written) or could not be set up; 130 interrupted (Ctrl-C or SIGTERM; partial results
written, as for 1); 2 a bad scenario file, option, setting,
--out folder, or missing or corrupt ensemble weights ("error: <message>", no traceback, before SUMO starts); 3 a collision when
--fail-on-collision is given. Tracebacks go to error.log in the run directory.

The run folder is made by cosim.runfolder (every file, what writes it and when: docs/ARCHITECTURE.md, "The run
folder"); this module is the command line only. status.json first
(state "running", pid, start time), then scenario.toml and SUMO's files (scenario.rou.xml, run.sumocfg, ...); the
trace streams to trace.csv while the run goes; at the end trace.parquet, fig8.png, metrics.json and the final
status.json. Reusing a folder first removes the files a previous run left there (`RUN_OUTPUTS`; other files are
left alone) and is refused while another live process is running in it.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

from cosim.controllers import CONTROLLERS
from cosim.providers import PROVIDERS
from cosim.render.weather import EFFECTS
from cosim.runfolder import (  # noqa: F401  (re-exported: the exit codes and the runner are part of `cosim run`)
    EXIT_BAD_INPUT,
    EXIT_COLLISION,
    EXIT_FAILED,
    EXIT_OK,
    RUN_OUTPUTS,
    OutDirError,
    RunStatus,
    execute,
    prepare_out_dir,
)


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "run",
        help="run one scenario in closed loop and write its trace, metrics, figure (and video)",
        description="Run one scenario file in closed loop: SUMO -> stereo render -> perception -> conformal\n"
        "state box -> controller -> SUMO, one SUMO step (0.1 s) at a time, until the scenario's duration or\n"
        "the first collision involving an ego (or an ego reaching the end of the road). The run directory\n"
        "gets status.json (written first: running / completed / failed), trace.csv (one row per ego per\n"
        "step, streamed while the run goes) and trace.parquet, metrics.json, fig8.png (the paper's Fig. 8\n"
        "panels), scenario.toml (the resolved scenario with the overrides below applied) and SUMO's own\n"
        "files: scenario.rou.xml, ssm.xml, collisions.xml and run.sumocfg, which `sumo -c` or `sumo-gui -c`\n"
        "runs standalone (the egos replayed as recorded). Reusing a directory first removes the files of the\n"
        "earlier run.\n\n"
        "exit codes: 0 the episode ran (a collision is a result, recorded in metrics.json); 1 the run failed\n"
        "midway (partial results written); 2 a bad scenario file, option or --out folder (before SUMO\n"
        "starts); 3 a collision with --fail-on-collision; 130 interrupted (Ctrl-C, SIGTERM: partial results\n"
        "written).",
        epilog="examples:\n"
        "  cosim run sumo_scenarios/paper_experiment.toml --out runs/demo\n"
        "  cosim run sumo_scenarios/hard_brake.toml --perception oracle --controller sumo_acc\n"
        "  cosim run sumo_scenarios/cut_in.toml --weather rain --seed 4 --video\n"
        "options left out keep the scenario file's value.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "scenario",
        metavar="SCENARIO",
        type=Path,
        help="scenario file (TOML), e.g. sumo_scenarios/*.toml; a study file (sumo_scenarios/studies/) runs "
        "its base scenario",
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
    p.add_argument(
        "--fcd",
        action="store_true",
        help="also write SUMO's floating car data of every vehicle (fcd.xml; the egos and the scripted lead "
        "are always recorded in replay.fcd.xml for run.sumocfg)",
    )
    p.add_argument(
        "--all-figures",
        action="store_true",
        help="a five-panel figure for every ego (default: for every ego up to 4 egos; beyond that fig8.png "
        "for the first ego and one summary figure, egos.png, of all of them)",
    )
    p.add_argument("--fail-on-collision", action="store_true", help="exit with code 3 if an ego collides")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.set_defaults(func=run_command)


def _error(msg: str) -> int:
    print(f"error: {msg}", file=sys.stderr)
    return EXIT_BAD_INPUT


def _is_suite_file(path: Path) -> bool:
    """A TOML file with `[[case]]` tables and no network: a regression suite (`cosim regress`), not a scenario."""
    from cosim.scenario import tomllib

    try:
        data = tomllib.loads(path.read_text(encoding="utf-8-sig"))
    except (OSError, ValueError):
        return False  # not TOML (or not a file): the scenario loader says so
    return isinstance(data.get("case"), list) and "network" not in data


def run_command(args: argparse.Namespace) -> int:
    from cosim.placement import plan_vehicles
    from cosim.scenario import ScenarioError, dump_scenario, load_scenario
    from cosim.study.spec import StudyError, study_base_scenario

    try:
        base = study_base_scenario(args.scenario)
    except StudyError as exc:
        return _error(str(exc))
    if base is not None:  # said, not silent: the study's episodes are `cosim study`'s
        shown = os.path.relpath(base) if base.is_relative_to(Path.cwd()) else str(base)
        print(
            f"note: {args.scenario} is a study file (`cosim study` runs its episodes): running its base "
            f"scenario {shown}",
            file=sys.stderr,
        )
        args.scenario = Path(shown)
    if base is None and _is_suite_file(args.scenario):  # it was "unknown key 'case'"
        return _error(
            f"{args.scenario} is a regression suite file: run it with `cosim regress {args.scenario}`"
        )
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
            scenario = scenario.with_overrides(**overrides, where=str(args.scenario), cli=True)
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

    m = scenario.lead.manoeuvre
    if m is not None and getattr(m, "at_s", 0.0) >= scenario.duration_s:
        # said, not refused: a copy cut short for speed (a test, a suite case) is a legitimate scenario
        print(
            f"note: {args.scenario}: lead.manoeuvre.at_s = {m.at_s:g} is not before the end of the run "
            f"(duration_s = {scenario.duration_s:g}): the manoeuvre never starts",
            file=sys.stderr,
        )
    from cosim.placement import equipped_count

    t = scenario.traffic
    if 0.0 < t.equipped_fraction and equipped_count(t.equipped_fraction, t.vehicles) == 0:
        # said, not refused: a share that equips cars in a study's bigger traffic axis values equips none here
        print(
            f"note: {args.scenario}: traffic.equipped_fraction = {t.equipped_fraction:g} of traffic.vehicles = "
            f"{t.vehicles} rounds to no equipped car: only the scenario's own egos are controlled",
            file=sys.stderr,
        )
    from cosim.scenario import PerceptionSpec

    if scenario.perception.box == "windowed" and scenario.perception.lag_s != PerceptionSpec.lag_s:
        # said, not refused: the value is read where an ensemble without a relative-speed calibration falls back
        # to two_frame_lead, and a file written for the paper's box should still run
        print(
            f"note: {args.scenario}: perception.lag_s = {scenario.perception.lag_s:g} is not read by the windowed "
            "box (perception.box, the default: it fits the relative speed over perception.box_settings.window_s); "
            "set box = 'two_frame_lead' (or the paper's 'two_frame') for frames lag_s apart",
            file=sys.stderr,
        )
    try:  # the traffic's placement needs no SUMO: refused before a run folder is made
        plan_vehicles(scenario)
    except ScenarioError as exc:
        return _error(str(exc))
    out_dir: Path = args.out if args.out is not None else Path("runs") / scenario.name
    # a resolved scenario (a run's or a study episode's scenario.toml) may be rerun in its own folder: it is
    # rewritten as it was; a hand-written file is not
    own_dump = args.scenario.read_text(encoding="utf-8-sig").startswith("# Resolved scenario (from ")
    inputs = [] if own_dump else [args.scenario.resolve()]
    if scenario.lead.profile_file is not None:
        inputs.append(Path(scenario.lead.profile_file).resolve())
    if scenario.routes is not None:
        inputs.append(Path(scenario.routes).resolve())
    for name in RUN_OUTPUTS:  # the folder's earlier outputs are removed: an input by such a name was lost
        if (out_dir / name).resolve() in inputs:
            return _error(
                f"--out {out_dir} would overwrite the input {out_dir / name} (a run writes {name} there): "
                "choose another --out"
            )
    try:
        prepare_out_dir(out_dir)
    except OutDirError as exc:
        return _error(str(exc))
    status = RunStatus(out_dir, scenario=scenario.name, scenario_file=str(args.scenario))
    (out_dir / "scenario.toml").write_text(dump_scenario(scenario))
    return execute(
        scenario,
        out_dir,
        render=not args.no_render,
        video=args.video,
        progress=not args.no_progress,
        fail_on_collision=args.fail_on_collision,
        fcd=args.fcd,
        status=status,
        all_figures=args.all_figures,
    )
