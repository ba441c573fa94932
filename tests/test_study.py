"""`cosim study`: the study file's validation, the samplers, and real studies on the local pool and on Ray
(equal results), resumed after kill -9, with a killed worker's episode retried and a raising episode recorded."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from cosim.cli import main
from cosim.study.samplers import CrossEntropySampler, make_sampler
from cosim.study.spec import Axis, SamplerSpec, StudyError, load_study

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "sumo_scenarios"


def _base(tmp: Path, duration_s: float = 6.0) -> Path:
    """hard_brake, short, with absolute network path (the lead brakes at t = 5 s in the shipped file)."""
    text = (SCENARIOS / "hard_brake.toml").read_text()
    text = re.sub(r"^duration_s = .*$", f"duration_s = {duration_s}", text, count=1, flags=re.M)
    text = re.sub(r'^network = "(.*)"$', lambda m: f'network = "{SCENARIOS / m.group(1)}"', text, flags=re.M)
    text = text.replace(
        "profile = [[0.0, 20.0], [5.0, 20.0], [7.5, 0.0], [15.0, 0.0]]",
        "profile = [[0.0, 20.0], [1.0, 20.0], [3.5, 0.0], [15.0, 0.0]]",
    )
    p = tmp / "base.toml"
    p.write_text(text)
    return p


def _study(tmp: Path, body: str, *, duration_s: float = 6.0, name: str = "study.toml") -> Path:
    _base(tmp, duration_s)
    p = tmp / name
    p.write_text('name = "t"\nscenario = "base.toml"\n' + body)
    return p


GRID = """controllers = ["conformal_tube", "nominal"]
perceptions = ["oracle"]
seeds = [0]
render = false
[sampler]
kind = "grid"
[axes]
"ego[0].gap_m" = [30.0, 50.0]
"lead.max_decel_mps2" = [4.0, 8.0]
"""


# ----------------------------------------------------------------------------------------------------------------
# The study file
# ----------------------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("bogus = 1\n", r"unknown key 'bogus'"),
        ('controllers = ["mpc9"]\n', r"controllers\[0\] must be one of .* \(got 'mpc9'\)"),
        ("seeds = [-1]\n", r"seeds must be a non-empty list of integers"),
        (
            '[sampler]\nkind = "lhs"\n',
            r"sampler.kind must be one of grid, random, sobol, cross_entropy \(got 'lhs'\)",
        ),
        (
            '[sampler]\nkind = "random"\n[axes]\n"ego[0].gap_m" = {low = 20.0, high = 40.0}\n',
            r"sampler.samples must be >= 1 for kind = 'random'",
        ),
        (
            '[axes]\n"ego[0].gap_m" = {low = 20.0, high = 40.0}\n',
            r'axes."ego\[0\].gap_m" is a range: a grid needs levels',
        ),
        (
            '[axes]\n"ego[0].gap_mm" = [20.0]\n',
            r'axes."ego\[0\].gap_mm" is not a numeric key of scenario base.toml',
        ),
        ('[axes]\n"ego[3].gap_m" = [20.0]\n', r'axes."ego\[3\].gap_m" is not a numeric key'),
        ('[axes]\n"ego[0].gap_m" = [20.0, -5.0]\n', None),  # refused when that episode is built (see below)
        ('[axes]\n"ego[0].gap_m" = [1e6]\n', r"ego\[0\] puts the front bumper off the route"),
        ('[axes]\n"ego[0].gap_m" = {low = 5.0, high = 1.0, levels = 2}\n', r"range needs numbers low < high"),
        (
            'render = false\nperceptions = ["ensemble"]\n',
            r"render must be true when perceptions include 'ensemble'",
        ),
    ],
)
def test_bad_study_files_name_the_file_and_key(tmp_path: Path, body: str, message: str | None) -> None:
    p = _study(tmp_path, body)
    if message is None:
        spec = load_study(p)
        combo = spec.combinations()[0]
        with pytest.raises(
            StudyError, match=r"ego\[0\].gap_m = -5\): ego\[0\].gap_m must be >= 0 \(got -5\)"
        ):
            spec.episode(combo, {"ego[0].gap_m": -5.0})
        return
    with pytest.raises(StudyError, match=message) as info:
        load_study(p)
    assert str(info.value).startswith(str(p))


def test_cli_bad_study_exits_2_without_traceback(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    p = _study(tmp_path, 'controllers = ["mpc9"]\n')
    assert main(["study", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"error: {p}: controllers[0]") and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_dry_run_checks_every_episode_and_runs_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    p = _study(tmp_path, GRID, duration_s=2.0)
    assert main(["study", str(p), "--dry-run"]) == 0
    out = capsys.readouterr().out
    assert (
        "sampler grid: 8 episodes = 2 factor combinations (2 controllers x 1 perceptions x 1 weathers x 1 seeds) x 4 points"
        in out
    )
    assert "axis ego[0].gap_m: 30, 50" in out and "nothing was run" in out
    assert not (tmp_path / "episodes").exists() and sorted(x.name for x in tmp_path.iterdir()) == [
        "base.toml",
        "study.toml",
    ]
    # with --out: a resume preview counts the episodes finished there
    done = tmp_path / "o"
    assert main(["study", str(p), "--out", str(done), "--workers", "1", "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["study", str(p), "--dry-run", "--out", str(done)]) == 0
    assert f"in {done}: 8 of these 8 episodes already finished" in capsys.readouterr().out
    # a point the scenario refuses is the same error as a run's, before anything runs; --out is otherwise needed
    bad = _study(tmp_path, GRID.replace("[30.0, 50.0]", "[30.0, -5.0]"), name="bad.toml")
    assert main(["study", str(bad), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {bad}") and "ego[0].gap_m" in err and "Traceback" not in err
    assert main(["study", str(p)]) == 2
    assert "--out DIR is required (or --dry-run" in capsys.readouterr().err
    # a local pool far beyond the cores (each worker holds a SUMO) is refused before anything starts
    assert main(["study", str(p), "--out", str(tmp_path / "many"), "--workers", "200"]) == 2
    assert "--workers must be <=" in capsys.readouterr().err and not (tmp_path / "many").exists()


def test_compare_pairs_two_runs_of_one_design(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    before, after = tmp_path / "before", tmp_path / "after"
    before.mkdir()
    after.mkdir()
    grid = GRID
    p_before = _study(before, grid, duration_s=4.0)
    p_after = _study(after, grid, duration_s=4.0)
    base = after / "base.toml"  # the change: the lead starts braking at once, so every min gap shrinks
    base.write_text(base.read_text().replace("[1.0, 20.0], [3.5, 0.0]", "[0.1, 20.0], [2.6, 0.0]"))
    assert "[0.1, 20.0]" in base.read_text()
    for p, out in ((p_before, before / "o"), (p_after, after / "o")):
        assert main(["study", str(p), "--out", str(out), "--workers", "1", "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["compare", str(before / "o"), str(after / "o"), "--out", str(tmp_path / "cmp.md")]) == 0
    out = capsys.readouterr().out
    assert "8 paired episodes" in out and (tmp_path / "cmp.md").read_text().strip() == out.strip()
    row = next(line for line in out.splitlines() if line.startswith("| nominal | oracle | clear | 4 |"))
    gap = row.split("|")[7]  # the min gap change: all four episodes lower
    assert gap.strip().startswith("-") and "(0 / 4, p 0.125)" in gap, row
    # itself: no change at all
    assert main(["compare", str(before / "o"), str(before / "o")]) == 0
    assert "+0.00 [-inf, inf] (0 / 0, p 1)" in capsys.readouterr().out
    # two controllers of one study, at the same points
    assert main(["compare", str(before / "o"), "--controllers", "conformal_tube", "nominal"]) == 0
    out = capsys.readouterr().out
    assert "4 paired episodes" in out and "| conformal_tube -> nominal | oracle | clear | 4 |" in out
    assert main(["compare", str(before / "o"), "--controllers", "conformal_tube", "safe_tube"]) == 2
    assert "--controllers safe_tube: not in" in capsys.readouterr().err
    # designs that do not pair up, and a folder that is no study
    other = tmp_path / "other"
    other.mkdir()
    p_other = _study(other, grid.replace('"lead.max_decel_mps2" = [4.0, 8.0]\n', ""), duration_s=2.0)
    assert main(["study", str(p_other), "--out", str(other / "o"), "--workers", "1", "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["compare", str(before / "o"), str(other / "o")]) == 2
    assert "have different axes" in capsys.readouterr().err
    assert main(["compare", str(before / "o"), str(tmp_path)]) == 2
    assert "no such file (is" in capsys.readouterr().err


def test_cosim_run_on_a_study_file_runs_its_base_scenario_and_says_so(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    p = _study(tmp_path, GRID, duration_s=2.0)
    out = tmp_path / "run"
    assert main(["run", str(p), "--perception", "oracle", "--no-render", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert f"note: {p} is a study file" in err and "base.toml" in err
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["steps"] == 20  # the base scenario's 2 s, not the study's episodes
    status = json.loads((out / "status.json").read_text())
    assert status["scenario_file"].endswith("base.toml")
    # a bad study file given to `cosim run` is refused as a study file, naming the file and the key
    bad = _study(tmp_path, GRID.replace('"nominal"', '"mpc9"'), name="bad.toml")
    assert main(["run", str(bad), "--out", str(tmp_path / "bad")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"error: {bad}: controllers[1]") and "Traceback" not in err


def test_a_refused_study_leaves_no_worker_behind(tmp_path: Path) -> None:
    """A fresh --out folder starts the workers while the study file is read; a refused file stops them."""
    import multiprocessing as mp

    from cosim.study.executors import LocalPool

    p = _study(tmp_path, 'controllers = ["mpc9"]\n')
    before = set(mp.active_children())
    assert main(["study", str(p), "--out", str(tmp_path / "o"), "--workers", "2"]) == 2
    deadline = time.monotonic() + 60.0  # generous: a loaded machine
    while set(mp.active_children()) - before and time.monotonic() < deadline:  # reaps the stopped ones
        time.sleep(0.05)
    assert set(mp.active_children()) - before == set()
    # abort terminates the started workers (it does not wait for their imports to finish)
    pool = LocalPool(2)
    pool.prestart()
    pool._started()  # the prestart's thread has started them
    procs = list(pool._pool._processes.values())  # the executor's own handles (no public ones)
    assert len(procs) == 2
    pool.abort()
    for c in procs:
        # gone is the contract: by SIGTERM, or by the SIGKILL that follows a lost one. join() can return as the
        # child's sentinel closes, a moment before the kernel reports it exited: poll until it does.
        deadline = time.monotonic() + 60.0
        while c.exitcode is None and time.monotonic() < deadline:
            c.join(timeout=0.5)
        assert c.exitcode is not None and not c.is_alive(), (c, c.exitcode)


def test_episode_ids_are_stable_and_distinct(tmp_path: Path) -> None:
    spec = load_study(_study(tmp_path, GRID))
    from cosim.study.runner import episodes_of

    a = [e.id for e in episodes_of(spec)]
    b = [e.id for e in episodes_of(load_study(tmp_path / "study.toml"))]
    assert a == b and len(set(a)) == 8
    # the id depends on the resolved scenario: another base duration is another episode
    spec2 = load_study(_study(tmp_path / ".." / tmp_path.name, GRID, duration_s=7.0))
    assert not set(a) & {e.id for e in episodes_of(spec2)}


def test_reading_a_study_imports_no_solver_library(tmp_path: Path) -> None:
    """The study's parent only validates files: scipy.linalg (0.2-0.3 s, the safe tube's KKT solve) and torch are
    imported by the workers that build a controller or an ensemble, not by the parent on the study's serial path."""
    study = _study(tmp_path, GRID.replace('["conformal_tube", "nominal"]', '["safe_tube", "sumo_acc"]'))
    code = (
        "import sys; from cosim.study.spec import load_study; from cosim.study.runner import episodes_of; "
        f"episodes_of(load_study({str(study)!r})); "
        "print(sorted(m for m in ('scipy.linalg', 'torch', 'libsumo') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


# ----------------------------------------------------------------------------------------------------------------
# Samplers
# ----------------------------------------------------------------------------------------------------------------


def test_grid_random_sobol_points() -> None:
    axes = [Axis("a", values=(1.0, 2.0, 3.0)), Axis("b", low=0.0, high=10.0, levels=3)]
    grid = make_sampler(axes, SamplerSpec(kind="grid")).ask()
    assert len(grid) == 9 and {p["b"] for p in grid} == {0.0, 5.0, 10.0}
    for kind in ("random", "sobol"):
        s = make_sampler(axes, SamplerSpec(kind=kind, samples=16, seed=3))
        pts = s.ask()
        assert len(pts) == 16 and s.ask() == []
        assert all(p["a"] in (1.0, 2.0, 3.0) and 0.0 <= p["b"] <= 10.0 for p in pts)
        assert pts == make_sampler(axes, SamplerSpec(kind=kind, samples=16, seed=3)).ask()  # seeded
    # Sobol covers the range evenly: every tenth of b holds some of 16 points... at least 8 of 10
    sob = make_sampler([Axis("b", low=0.0, high=1.0)], SamplerSpec(kind="sobol", samples=16)).ask()
    assert len({int(p["b"] * 10) for p in sob}) >= 8


def _first_failure(sampler, f) -> int | None:
    n = 0
    while pts := sampler.ask():
        rob = [f(p) for p in pts]
        for r in rob:
            n += 1
            if r < 0:
                return n
        sampler.tell(pts, rob)
    return None


def test_cross_entropy_finds_a_small_failing_corner_faster_than_random() -> None:
    """A failing corner of 0.5 % of the box (x < 0.07, y > 0.93, as small gaps and hard braking): CE's median
    episodes-to-first-failure over 21 seeds is at least 3x lower than random sampling's."""
    axes = [Axis("x", low=0.0, high=1.0), Axis("y", low=0.0, high=1.0)]

    def f(p: dict[str, float]) -> float:
        return max(p["x"] - 0.07, 0.93 - p["y"])

    ce, rnd = [], []
    for seed in range(21):
        spec = SamplerSpec(kind="cross_entropy", samples=1000, seed=seed, batch=8)
        ce.append(_first_failure(CrossEntropySampler(axes, spec), f) or 10**6)
        rnd.append(
            _first_failure(make_sampler(axes, SamplerSpec(kind="random", samples=1000, seed=seed)), f)
            or 10**6
        )
    ce.sort()
    rnd.sort()
    assert 3 * ce[10] <= rnd[10], (ce, rnd)
    s = CrossEntropySampler(axes, SamplerSpec(kind="cross_entropy", samples=60, seed=0, batch=10))
    _ = _first_failure(s, lambda p: 1.0)  # never fails: the summary says so
    assert s.summary()["failures"] == 0 and s.summary()["episodes_to_first_failure"] is None


# ----------------------------------------------------------------------------------------------------------------
# Real studies (SUMO, oracle perception, no rendering: seconds per episode)
# ----------------------------------------------------------------------------------------------------------------


def _rows(out: Path) -> list[dict]:
    return pq.read_table(out / "results.parquet").to_pylist()


def _cosim(*args: str) -> list[str]:
    return [
        sys.executable,
        "-c",
        "import sys; from cosim.cli import main; sys.exit(main(sys.argv[1:]))",
        *args,
    ]


@pytest.mark.slow
def test_study_on_the_local_pool_and_on_ray_give_equal_results(tmp_path: Path) -> None:
    p = _study(tmp_path, GRID)
    assert main(["study", str(p), "--out", str(tmp_path / "local"), "--workers", "2", "--no-progress"]) == 0
    rows = _rows(tmp_path / "local")
    assert len(rows) == 8 and all(r["status"] == "ok" for r in rows)
    cells = {(r["ego[0].gap_m"], r["lead.max_decel_mps2"], r["controller"]) for r in rows}
    assert len(cells) == 8
    for col in (
        "episode_id",
        "controller",
        "perception",
        "weather",
        "seed",
        "ego_id",
        "collision",
        "min_gap_m",
        "interval_coverage",
        "status",
        "error",
        "scenario_file",
    ):
        assert col in rows[0]
    # closer start and harder braking end closer, for both controllers (a sanity check of the axes' effect)
    g = {(r["ego[0].gap_m"], r["lead.max_decel_mps2"], r["controller"]): r["min_gap_m"] for r in rows}
    for c in ("conformal_tube", "nominal"):
        assert g[(30.0, 8.0, c)] < g[(50.0, 8.0, c)] and g[(30.0, 8.0, c)] < g[(30.0, 4.0, c)]
    # one episode rerun alone with `cosim run` gives the same metrics
    r = rows[0]
    run_out = tmp_path / "rerun"
    assert (
        main(
            [
                "run",
                str(tmp_path / "local" / r["scenario_file"]),
                "--out",
                str(run_out),
                "--no-progress",
                "--no-render",
            ]
        )
        == 0
    )
    m = json.loads((run_out / "metrics.json").read_text())
    assert m["min_gap_m"] == r["min_gap_m"] and m["contingency_steps"] == r["contingency_steps"]
    # the same study on a local Ray instance
    pytest.importorskip("ray")
    assert (
        main(
            [
                "study",
                str(p),
                "--out",
                str(tmp_path / "ray"),
                "--engine",
                "ray",
                "--workers",
                "2",
                "--no-progress",
            ]
        )
        == 0
    )
    ray_rows = {x["episode_id"]: x for x in _rows(tmp_path / "ray")}
    assert set(ray_rows) == {x["episode_id"] for x in rows}
    for x in rows:
        y = ray_rows[x["episode_id"]]
        for k in ("min_gap_m", "min_ttc_s", "collision", "contingency_steps", "rms_jerk", "box_coverage"):
            assert x[k] == y[k], (k, x[k], y[k])
    # Ray's workers run at this process's niceness, like the local pool's (Ray's default nices them by 15)
    for d in (tmp_path / "ray" / "episodes").iterdir():
        assert json.loads((d / "result.json").read_text())["niceness"] == os.nice(0), d.name
    # the report is rebuilt from results.parquet alone
    (tmp_path / "local" / "report.md").unlink()
    assert main(["report", str(tmp_path / "local")]) == 0
    text = (tmp_path / "local" / "report.md").read_text()
    assert "Clopper-Pearson" in text and "figures/min_gap_cdf.png" in text
    assert "Lowest robustness first (min gap - d_s;" in text
    assert (tmp_path / "local" / "figures" / "heatmap_min_gap.png").is_file()
    # the two controllers, paired at the same points: every episode of one against its twin of the other
    assert "## Controllers compared at the same points" in text
    assert "| interval coverage [95 % CI] (guarantee 0.9) |" in text  # per axis value, too
    by_axis = json.loads((tmp_path / "local" / "summary.json").read_text())["by_axis"]
    assert all(0.0 <= r["interval_coverage"] <= 1.0 and r["ood_alarm_rate_mean"] is None for r in by_axis)
    assert "| conformal_tube -> nominal | oracle | clear | 4 |" in text
    paired = json.loads((tmp_path / "local" / "summary.json").read_text())["paired_controllers"]
    assert [c["episodes"] for c in paired] == [4]


def _wait(pred, timeout_s: float) -> bool:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(0.1)
    return False


@pytest.mark.slow
def test_resume_after_kill_9_runs_every_episode_once(tmp_path: Path) -> None:
    p = _study(tmp_path, GRID.replace("[30.0, 50.0]", "[30.0, 40.0, 50.0]"), duration_s=10.0)  # 12 episodes
    out = tmp_path / "out"
    cmd = _cosim("study", str(p), "--out", str(out), "--workers", "2", "--no-progress")
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        done = lambda: list(out.glob("episodes/*/result.json"))  # noqa: E731
        assert _wait(lambda: len(done()) >= 2, 240), "no episode finished"
        os.killpg(proc.pid, signal.SIGKILL)  # the whole study: parent and workers
        proc.wait()
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    before = {f.parent.name: f.stat().st_mtime_ns for f in done()}
    assert 2 <= len(before) < 12
    assert main(["study", str(p), "--out", str(out), "--workers", "2", "--resume", "--no-progress"]) == 0
    rows = _rows(out)
    assert len(rows) == 12 and len({r["episode_id"] for r in rows}) == 12
    assert all(r["status"] == "ok" for r in rows)
    after = {f.parent.name: f.stat().st_mtime_ns for f in out.glob("episodes/*/result.json")}
    assert all(after[k] == v for k, v in before.items())  # finished episodes were not run again
    # a finished study: nothing runs, no worker starts
    t0 = time.perf_counter()
    assert main(["study", str(p), "--out", str(out), "--workers", "2", "--no-progress"]) == 0
    assert time.perf_counter() - t0 < 5.0
    assert {f.parent.name: f.stat().st_mtime_ns for f in out.glob("episodes/*/result.json")} == after


@pytest.mark.slow
def test_a_killed_worker_is_retried_and_a_raising_episode_is_recorded(tmp_path: Path) -> None:
    # an ensemble folder with an empty model card passes validation and raises when the episode loads it
    (tmp_path / "no_weights").mkdir()
    (tmp_path / "no_weights" / "model_card.json").write_text("{}")
    body = GRID.replace("render = false\n", "")
    p = _study(tmp_path, body, duration_s=40.0)  # long enough to catch an oracle episode running
    bad = tmp_path / "bad.toml"
    bad.write_text(
        (tmp_path / "base.toml").read_text()
        + f'\n[perception]\nprovider = "ensemble"\nmodel = "{tmp_path / "no_weights"}"\n'
    )
    p.write_text(
        p.read_text()
        .replace('scenario = "base.toml"', 'scenario = "bad.toml"')
        .replace('perceptions = ["oracle"]', 'perceptions = ["oracle", "ensemble"]')
    )
    p.write_text(
        p.read_text()
        .replace('"ego[0].gap_m" = [30.0, 50.0]', '"ego[0].gap_m" = [30.0]')
        .replace('controllers = ["conformal_tube", "nominal"]', 'controllers = ["conformal_tube"]')
    )  # 2 oracle, 2 failing
    out = tmp_path / "out"
    proc = subprocess.Popen(
        _cosim("study", str(p), "--out", str(out), "--workers", "2", "--no-progress"),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:

        def running() -> list[tuple[Path, int]]:
            found = []
            for f in out.glob("episodes/*/running.json"):
                try:
                    pid = json.loads(f.read_text())["pid"]
                    if 'provider = "oracle"' in (f.parent / "scenario.toml").read_text():
                        found.append((f, pid))
                except (OSError, ValueError, KeyError):
                    continue  # written or removed just now
            return found

        assert _wait(lambda: bool(running()), 300), "no oracle episode started"
        victim, pid = running()[0]
        os.kill(pid, signal.SIGKILL)
        _, err = proc.communicate(timeout=600)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err[-2000:]
    rows = {r["episode_id"]: r for r in _rows(out)}
    assert len(rows) == 4
    killed = rows[victim.parent.name]
    assert killed["status"] == "ok" and killed["attempt"] == 2
    failed = [r for r in rows.values() if r["perception"] == "ensemble"]
    assert len(failed) == 2 and all(r["status"] == "failed" and r["error"] for r in failed)
    assert all(r["status"] == "ok" for r in rows.values() if r["perception"] == "oracle")
    summary = json.loads((out / "summary.json").read_text())
    assert summary["failed"] == 2 and len(summary["errors"]) == 2
    assert math.isnan(failed[0]["robustness"]) or failed[0]["robustness"] is None


@pytest.mark.slow
def test_retry_failed_reruns_only_the_failed_episodes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # an ensemble folder with an empty model card passes validation and raises when the episode loads it
    weights = tmp_path / "weights"
    weights.mkdir()
    (weights / "model_card.json").write_text("{}")
    body = (
        GRID.replace("render = false\n", "")
        .replace('"ego[0].gap_m" = [30.0, 50.0]', '"ego[0].gap_m" = [30.0]')
        .replace('controllers = ["conformal_tube", "nominal"]', 'controllers = ["conformal_tube"]')
        .replace('perceptions = ["oracle"]', 'perceptions = ["oracle", "ensemble"]')
    )
    p = _study(tmp_path, body, duration_s=1.0)
    base = tmp_path / "base.toml"
    base.write_text(base.read_text() + f'\n[perception]\nprovider = "ensemble"\nmodel = "{weights}"\n')
    out = tmp_path / "out"
    args = ["study", str(p), "--out", str(out), "--workers", "1", "--no-progress"]
    assert main(args) == 0
    status = {r["episode_id"]: (r["perception"], r["status"]) for r in _rows(out)}
    assert sorted(status.values()) == [("ensemble", "failed")] * 2 + [("oracle", "ok")] * 2
    mtimes = {f.parent.name: f.stat().st_mtime_ns for f in out.glob("episodes/*/result.json")}
    assert main(args) == 0  # a recorded failure is a result: nothing runs again
    assert {f.parent.name: f.stat().st_mtime_ns for f in out.glob("episodes/*/result.json")} == mtimes
    # a retry before the cause is fixed fails again: both failures stay on record
    assert main([*args, "--retry-failed"]) == 0
    # the cause fixed (the shipped weights in that folder), --retry-failed runs the two failed episodes alone
    for f in (ROOT / "perception" / "weights").iterdir():  # a copy: a symlink would resolve to another path
        if f.is_file():
            shutil.copy(f, weights / f.name)
    capsys.readouterr()
    assert main([*args, "--retry-failed"]) == 0
    assert "2 run now, 2 already done, 0 failed now" in capsys.readouterr().out
    rows = {r["episode_id"]: r for r in _rows(out)}
    assert all(r["status"] == "ok" for r in rows.values())
    for eid, (perception, _) in status.items():
        d = out / "episodes" / eid
        if perception == "oracle":
            assert (d / "result.json").stat().st_mtime_ns == mtimes[eid] and not (
                d / "result.failed.json"
            ).exists()
        else:
            assert json.loads((d / "result.failed.json").read_text())["status"] == "failed"
            assert json.loads((d / "result.failed.2.json").read_text())["status"] == "failed"


def test_the_worst_episodes_name_the_study_robustness() -> None:
    from cosim.study.report import _robustness_text

    assert _robustness_text({"sampler": {"robustness": "min_gap_m - d_s"}}) == "min gap - d_s"
    assert _robustness_text({}) == "min gap - d_s"
    assert _robustness_text({"sampler": {"robustness": "min_ttc_s"}}) == "`min_ttc_s`"


INERT = """controllers = ["fixed_alpha_tube", "safe_tube"]
perceptions = ["oracle"]
weathers = ["clear", "rain"]
seeds = [0]
[sampler]
kind = "grid"
[axes]
"weather.intensity" = [0.2, 0.6]
"controller.alpha" = [0.05, 0.1]
"""


def test_axes_a_factor_does_not_read_give_one_episode_not_repeats(tmp_path: Path) -> None:
    # clear weather has no intensity, safe_tube no alpha: points differing only there are the same deterministic
    # run, so they must be one episode (one row, the axis null), not independent repeats in the rates
    from cosim.study.runner import episodes_of

    spec = load_study(_study(tmp_path, INERT))
    eps = list({e.id: e for e in episodes_of(spec)}.values())  # a study runs each id once
    assert len(episodes_of(spec)) == 16
    by: dict[tuple[str, str], list] = {}
    for e in eps:
        by.setdefault((e.factors.controller, e.factors.weather), []).append(e)
    assert {k: len(v) for k, v in by.items()} == {
        ("fixed_alpha_tube", "clear"): 2,
        ("fixed_alpha_tube", "rain"): 4,
        ("safe_tube", "clear"): 1,
        ("safe_tube", "rain"): 2,
    }
    assert all("weather.intensity" not in e.point for e in by[("fixed_alpha_tube", "clear")])
    assert all("controller.alpha" not in e.point for e in by[("safe_tube", "rain")])
    assert len(eps) == 9
    # the rain episodes still read the axis
    assert {e.point["weather.intensity"] for e in by[("safe_tube", "rain")]} == {0.2, 0.6}
    assert spec.inert_axes(by[("safe_tube", "clear")][0].factors) == {"weather.intensity", "controller.alpha"}


def test_a_controller_without_the_axis_pairs_with_each_value_the_other_ran() -> None:
    from cosim.study.compare import controller_pairs

    def row(ctrl: str, eid: str, alpha: float | None, gap: float) -> dict:
        return {
            "episode_id": eid,
            "ego_id": "ego0",
            "controller": ctrl,
            "perception": "oracle",
            "weather": "clear",
            "seed": 0,
            "controller.alpha": alpha,
            "weather.intensity": None,
            "status": "ok",
            "collision": False,
            "below_ds": False,
            "min_gap_m": gap,
            "interval_covered": 10.0,
            "box_covered": 10.0,
            "coverage_steps": 10.0,
        }

    rows = [row("fixed_alpha_tube", "a", 0.05, 12.0), row("fixed_alpha_tube", "b", 0.1, 11.0)]
    rows.append(row("safe_tube", "c", None, 20.0))  # one run stands for both alpha values
    cells = controller_pairs(rows, ["controller.alpha", "weather.intensity"])
    assert len(cells) == 1 and cells[0]["episodes"] == 2
    assert cells[0]["min_gap_m"]["higher"] == 2


def test_a_pool_made_later_gets_the_environment_of_then(monkeypatch) -> None:
    """The workers fork from a fork server started with the first pool: each pool still hands its workers the
    environment of the moment it was made (as spawned workers had), not the server's."""
    import os

    from cosim.study.executors import LocalPool

    for value in ("first", "second"):
        monkeypatch.setenv("CONFORMAL_ACC_TEST_ENV", value)
        pool = LocalPool(1)
        pool.prestart()
        pool._started()
        try:
            assert pool._pool.submit(os.getenv, "CONFORMAL_ACC_TEST_ENV").result(timeout=120) == value
        finally:
            pool.close()
