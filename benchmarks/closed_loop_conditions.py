"""Closed-loop checks of issue 9 for one ensemble: interval coverage at 0.9 in rain 0.3, night 0.5, on a curve
and a junction grid; collisions in hard_brake_rain and paper_experiment_rain / _night; free road (the lead moved
300 m ahead, out of range) on the highway, the curve and the grid in clear weather, rain 0.3 and night 0.5: the
share of steps that read free road (metric ``free_road_read``, target >= 0.99). One process per run.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/closed_loop_conditions.py --model all_conditions --out runs/cl

Writes OUT/summary.json and prints one line per run (the metrics of `cosim run`).
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# run as a script, benchmarks/ comes first on sys.path, where benchmarks/perception.py shadows the package
sys.path.insert(0, str(ROOT))

from perception.jsonio import read_json, write_json  # noqa: E402

SCEN = ROOT / "sumo_scenarios"
# (run name, scenario file, weather kind or None, intensity or None); "free_" runs move the lead out of range
RUNS = (
    ("rain_0.3", "paper_experiment_rain.toml", "rain", 0.3),
    ("night_0.5", "paper_experiment_night.toml", "night", 0.5),
    ("curve", "curve_follow.toml", None, None),
    ("grid", "grid_follow.toml", None, None),
    ("hard_brake_rain", "hard_brake_rain.toml", None, None),
    ("paper_experiment_rain", "paper_experiment_rain.toml", None, None),
    ("paper_experiment_night", "paper_experiment_night.toml", None, None),
    ("free_highway", "basic_follow.toml", "clear", 0.0),
    ("free_highway_rain_0.3", "basic_follow.toml", "rain", 0.3),
    ("free_highway_night_0.5", "basic_follow.toml", "night", 0.5),
    ("free_curve", "curve_follow.toml", "clear", 0.0),
    ("free_curve_rain_0.3", "curve_follow.toml", "rain", 0.3),
    ("free_curve_night_0.5", "curve_follow.toml", "night", 0.5),
    ("free_grid", "grid_follow.toml", "clear", 0.0),
)
FREE_GAP_M = 300.0
"""Free-road runs: the ego starts this far behind the lead (both at the same speed), beyond any model's range."""


def scenario_copy(
    src: Path, dest: Path, model: str, kind: str | None, intensity: float | None, free: bool = False
) -> Path:
    """The scenario with the model set (and the weather changed), paths made absolute; ``free``: the one ego
    starts `FREE_GAP_M` behind the lead, the lead 60 m further along its route than in the file."""
    text = src.read_text()
    if free:
        text = re.sub(r"^gap_m = [0-9.]+", f"gap_m = {FREE_GAP_M}", text, count=1, flags=re.M)
        text = re.sub(
            r"^start_position_m = ([0-9.]+)",
            lambda m: f"start_position_m = {max(float(m.group(1)), 0.0) + FREE_GAP_M + 60.0}",
            text,
            count=1,
            flags=re.M,
        )
    text = re.sub(
        r'^network = "(.*)"', lambda m: f'network = "{(src.parent / m.group(1)).resolve()}"', text, flags=re.M
    )
    if kind is not None:
        text = re.sub(r'(\[weather\][^\[]*?)kind = "[a-z_]+"', rf'\1kind = "{kind}"', text, flags=re.S)
        text = re.sub(
            r"(\[weather\][^\[]*?)intensity = [0-9.]+", rf"\g<1>intensity = {intensity}", text, flags=re.S
        )
    if "[perception]" in text:
        text = re.sub(r"(\[perception\]\n)", rf'\1model = "{model}"\n', text)
        text = re.sub(r'(\[perception\]\nmodel = "[^"]*"\n)((?:.*\n)*?)model = "[^"]*"\n', r"\1\2", text)
    else:
        text += f'\n[perception]\nmodel = "{model}"\n'
    dest.write_text(text)
    return dest


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--model", default="all_conditions")
    p.add_argument("--out", default="runs/closed_loop_conditions")
    p.add_argument("--jobs", type=int, default=4)
    p.add_argument("--only", default="", help="comma-separated run names (default: all)")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if "/" in args.model or Path(args.model).is_dir():  # a weights folder: the copies live elsewhere
        args.model = str(Path(args.model).resolve())
    runs = [r for r in RUNS if not args.only or r[0] in args.only.split(",")]

    def one(run: tuple[str, str, str | None, float | None]) -> dict:
        name, fname, kind, inten = run
        free = name.startswith("free_")
        scen = scenario_copy(SCEN / fname, out / f"{name}.toml", args.model, kind, inten, free)
        cmd = [sys.executable, "-m", "cosim.cli", "run", str(scen), "--out", str(out / name), "--no-progress"]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        metrics_file = out / name / "metrics.json"
        metrics = read_json(metrics_file) if metrics_file.is_file() else {}
        line = (res.stdout.strip().splitlines() or [res.stderr.strip()[-300:]])[0]
        if free and metrics:
            line += (
                f" | free road read {metrics.get('free_road_read')} of {metrics.get('free_road_steps')} steps"
            )
        print(f"{name}: {line}", flush=True)
        return {"name": name, "returncode": res.returncode, "summary": line, "metrics": metrics}

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(one, runs))
    write_json(out / "summary.json", results)
    failed = [r["name"] for r in results if r["returncode"] != 0]
    if failed:  # every run refused used to end in exit 0
        print(f"failed: {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
