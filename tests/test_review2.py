"""review2: regression tests for what probing the session's new features found (study dry-run, retry, regress
--case/--keep, cosim compare, the pure-Python special functions)."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import pytest

from cosim.cli import main
from cosim.study.compare import binomial_two_sided_p, median_interval
from cosim.study.stats import betainc, betaincinv, t_quantile


@pytest.mark.parametrize("n", [1024, 1100, 5000])
def test_paired_tests_past_1023_pairs(n: int) -> None:
    """2.0**n overflowed from n = 1024 (an OverflowError in the report of a cell with that many episodes)."""
    from scipy import stats

    k = n // 2 - 30
    assert binomial_two_sided_p(k, n) == pytest.approx(stats.binomtest(k, n, 0.5).pvalue, rel=1e-12)
    lo, hi = median_interval([float(i) for i in range(n)])
    j = int(lo) + 1  # order statistics cut from each end
    assert int(hi) == n - j
    # the largest j whose coverage 1 - 2 P(Bin(n, 1/2) <= j - 1) is at least 95 %
    assert 1 - 2 * stats.binom.cdf(j - 1, n, 0.5) >= 0.95 > 1 - 2 * stats.binom.cdf(j, n, 0.5)


@pytest.mark.parametrize(
    "a, b, p, x",
    [
        (1e4, 1.0, 1e-300, 10.0**-0.03),  # x^a = p: Newton's slow steps ran out (0.9598, 3 % off)
        (2.0, 1.0, 1e-300, 1e-150),  # x^2 = p: halving stopped near 1e-121
        (1.0, 1.0, 1e-300, 1e-300),
        (1e5, 1.0, 0.5, 0.5**1e-5),
    ],
)
def test_betaincinv_extreme_p_closed_form(a: float, b: float, p: float, x: float) -> None:
    assert betaincinv(a, b, p) == pytest.approx(x, rel=1e-12)


@pytest.mark.parametrize("a, b", [(0.5, 10.0), (1.0, 100.0), (2.5, 1e3), (10.0, 1e4), (1e5, 1e5), (1.0, 1e5)])
def test_betaincinv_p_near_one(a: float, b: float) -> None:
    """I_x - p near p = 1 is now taken from the upper tail: 1 - I_x cancelled a tail of 1e-15 to 1e-3 in x."""
    from scipy import special

    p = 1.0 - 1e-15
    x = betaincinv(a, b, p)
    assert x == pytest.approx(float(special.betaincinv(a, b, p)), rel=1e-9)
    assert 1.0 - betainc(a, b, x) == pytest.approx(1.0 - p, rel=1e-6)


@pytest.mark.parametrize("df", [1.0, 3.0, 1e3, 1e6])
@pytest.mark.parametrize("p", [1e-12, 0.3, 0.5 + 1e-9, 0.975, 1 - 1e-10])
def test_t_quantile_extremes(df: float, p: float) -> None:
    from scipy import stats

    assert t_quantile(df, p) == pytest.approx(float(stats.t.ppf(p, df)), rel=1e-9)
    # df = 1 is the Cauchy distribution: tan(pi (p - 1/2)) = -cot(pi p), in the tail that keeps the digits
    if df == 1.0:
        cauchy = math.copysign(1.0 / math.tan(math.pi * min(p, 1.0 - p)), p - 0.5)
        assert t_quantile(df, p) == pytest.approx(cauchy, rel=1e-9)


# --- CLI probes: study --dry-run, compare, regress -------------------------------------------------------------

ROOT = Path(__file__).resolve().parent.parent
STUDIES = ROOT / "sumo_scenarios" / "studies"


def _braking_base(tmp: Path) -> Path:
    """braking_lead_base, 3 s, the network path absolute."""
    text = (STUDIES / "braking_lead_base.toml").read_text()
    text = re.sub(r"^duration_s = .*$", "duration_s = 3.0", text, count=1, flags=re.M)
    text = re.sub(r'^network = "(.*)"$', lambda m: f'network = "{STUDIES / m.group(1)}"', text, flags=re.M)
    p = tmp / "base.toml"
    p.write_text(text)
    return p


CE_REFUSING = """name = "ce"
scenario = "base.toml"
controllers = ["safe_tube"]
perceptions = ["oracle"]
render = false
[sampler]
kind = "cross_entropy"
samples = 8
batch = 8
[axes]
"lead.manoeuvre.decel_mps2" = { low = 1.0, high = 9.0 }
"lead.max_decel_mps2" = { low = 6.0, high = 9.0 }
"""


def test_dry_run_of_a_search_whose_first_round_has_a_refused_point(tmp_path: Path) -> None:
    """Each axis alone is valid against the base, some drawn combinations are not (deceleration above the
    maximum): the run records those as 'refused' rows and goes on; the dry-run refused the whole study (exit 2)."""
    from cosim.study.runner import _episode_or_refused, describe_study
    from cosim.study.samplers import make_sampler
    from cosim.study.spec import load_study

    _braking_base(tmp_path)
    (tmp_path / "ce.toml").write_text(CE_REFUSING)
    spec = load_study(tmp_path / "ce.toml")
    first = [
        _episode_or_refused(spec, c, p)
        for c in spec.combinations()
        for p in make_sampler(spec.axes, spec.sampler).ask()
    ]
    refused = sum(ep.refused is not None for ep in first)
    assert 0 < refused < len(first)  # the premise: this seed's first round has both
    text = "\n".join(describe_study(spec))
    assert f"{len(first) - refused} resolve to valid scenarios and {refused} are refused" in text
    assert main(["study", str(tmp_path / "ce.toml"), "--dry-run"]) == 0


def test_dry_run_names_failed_episodes_and_refuses_another_studys_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from cosim.study import STUDY_FILE
    from cosim.study.episode import RESULT_FILE
    from cosim.study.runner import episodes_of
    from cosim.study.spec import load_study

    _braking_base(tmp_path)
    study = tmp_path / "grid.toml"
    study.write_text(
        'name = "g"\nscenario = "base.toml"\ncontrollers = ["safe_tube"]\nperceptions = ["oracle"]\n'
        'render = false\n[axes]\n"ego[0].gap_m" = [30.0, 40.0]\n'
    )
    spec = load_study(study)
    out = tmp_path / "out"
    (out / "episodes").mkdir(parents=True)
    (out / STUDY_FILE).write_text(json.dumps({"fingerprint": spec.fingerprint()}))
    eps = episodes_of(spec)
    for ep, status in zip(eps, ("ok", "failed")):  # what the workers write (a failure: its error, no metrics)
        (out / "episodes" / ep.id).mkdir()
        (out / "episodes" / ep.id / RESULT_FILE).write_text(json.dumps({"status": status}))
    assert main(["study", str(study), "--dry-run", "--out", str(out)]) == 0
    assert (
        "2 of these 2 episodes already finished (a rerun skips them); 1 of them failed (--retry-failed"
        in (capsys.readouterr().out)
    )
    # a folder holding another study: the run refuses it (exit 2), so the dry-run must not preview it as "0 done"
    (out / STUDY_FILE).write_text(json.dumps({"fingerprint": "0123456789abcdef", "study_file": "other.toml"}))
    assert main(["study", str(study), "--dry-run", "--out", str(out)]) == 2
    assert "holds another study" in capsys.readouterr().err


def _write_results(path: Path, rows: list[dict[str, Any]]) -> Path:
    from cosim.study.results import write_table

    path.mkdir(parents=True, exist_ok=True)
    write_table(path / "results.parquet", rows, {"axes": ["ego[0].gap_m"]})
    return path


def _row(controller: str, gap: float, status: str = "ok", min_gap: float | None = 10.0) -> dict[str, Any]:
    return {
        "episode_id": f"{controller}-{gap}",
        "controller": controller,
        "perception": "oracle",
        "weather": "clear",
        "seed": 0,
        "ego[0].gap_m": gap,
        "status": status,
        "collision": False,
        "below_ds": False,
        "min_gap_m": min_gap,
        "interval_covered": 9.0,
        "coverage_steps": 10.0,
    }


def test_compare_controllers_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = _write_results(
        tmp_path / "s",
        [_row("safe_tube", g) for g in (20.0, 30.0)] + [_row("sumo_acc", 20.0, "failed", None)],
    )
    # the same controller twice compared every episode with itself
    assert main(["compare", str(folder), "--controllers", "safe_tube", "safe_tube"]) == 2
    assert "two different controllers" in capsys.readouterr().err
    # no pair finished in both: the message read "<DIR> and None share no finished episode (different designs?"
    assert main(["compare", str(folder), "--controllers", "safe_tube", "sumo_acc"]) == 2
    err = capsys.readouterr().err
    assert "None" not in err and f"{folder} (safe_tube) and {folder} (sumo_acc)" in err
    assert "1 at the same point failed or refused in one or both" in err


def test_compare_drops_nan_differences() -> None:
    """A NaN min gap (a hand-made or foreign table) sorted anywhere and made the median noise."""
    from cosim.study.compare import compare_studies

    gaps = [5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0]
    before = [_row("a", g, min_gap=g) for g in gaps]
    after = [_row("a", g, min_gap=g + 1.0) for g in gaps[:-1]] + [_row("a", gaps[-1], min_gap=math.nan)]
    cell = compare_studies(before, after, ["ego[0].gap_m"])["cells"][0]["min_gap_m"]
    assert (
        cell["n"] == 6 and cell["median_diff"] == 1.0 and cell["ci95"] == [1.0, 1.0] and cell["higher"] == 6
    )


def test_regress_update_case_without_reference_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _braking_base(tmp_path)
    suite = tmp_path / "s.toml"
    suite.write_text(
        'name = "s"\n[[case]]\nscenario = "base.toml"\nperceptions = ["oracle"]\nrender = false\n'
    )
    assert main(["regress", str(suite), "--update", "--case", "base/*", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "run --update without --case first" in err and "create it with --update)" not in err


def test_report_says_when_no_controller_pair_finished(tmp_path: Path) -> None:
    """Two controllers, the second's episodes all failed: the paired section vanished without a word."""
    from cosim.study.report import write_report

    rows = [_row("safe_tube", g) for g in (20.0, 30.0)] + [
        {**_row("sumo_acc", g, "failed", None), "collision": None, "below_ds": None} for g in (20.0, 30.0)
    ]
    meta = {"name": "t", "axes": ["ego[0].gap_m"], "sampler": {"kind": "grid"}}
    summary = write_report(tmp_path, rows, meta)
    assert summary["paired_controllers"] == []
    text = (tmp_path / "report.md").read_text()
    assert "## Controllers compared at the same points" in text and "No episode pairs up" in text


def test_compare_refuses_episodes_it_cannot_tell_apart() -> None:
    """Two episodes with the same factors and axis values (a table without its axes metadata) would pair
    arbitrarily, one of them silently dropped: refused instead."""
    from cosim.study.compare import compare_studies

    def row(eid: str, gap: float) -> dict[str, object]:
        return {
            "episode_id": eid,
            "controller": "safe_tube",
            "perception": "oracle",
            "weather": "clear",
            "seed": 0,
            "status": "ok",
            "min_gap_m": gap,
            "collision": False,
            "below_ds": False,
        }

    rows = [row("a", 10.0), row("b", 20.0)]
    with pytest.raises(ValueError, match="1 episodes share their factors and axis values"):
        compare_studies(rows, rows, [])
