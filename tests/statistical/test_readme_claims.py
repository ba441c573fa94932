"""Tests that guard what the README claims (issue 10, section 4): the shipped ensemble's accuracy and coverage on
freshly rendered clear scenes, and `make demo`'s closed-loop run with it.

The claims are the evaluation's machine-readable numbers (docs/perception_results.json, 5,000 scenes), which the
README's table quotes (checked below). Fresh scenes come 2 per SUMO run (near-independent draws, as the tests
assume; training and `cosim evaluate` draw 20 per run) from seeds neither training (1-3) nor `cosim evaluate`
(7,000,001-7,000,003) used.

- MAE per target bin: one-sided z test that the fresh MAE is not worse than the claim, with the claim's own sampling
  error (standard error s sqrt(1/n + 1/n_claim)); Bonferroni over the 3 bins.
- Coverage: the exact beta-binomial law of split-conformal coverage given the shipped n_cal scores
  (`perception.evaluation.coverage_test`), both tails at 0.8 / 0.9 / 0.95; Bonferroni over the 6 tests.
Family-wise error 1 % for each. The same checks reject night-time images (shown below), so they can fail.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import re
from pathlib import Path
from statistics import NormalDist
from typing import Any

import numpy as np
import pytest

from cosim.dataset import SceneSettings, generate_scenes
from cosim.render import CameraSpec, WeatherSpec
from perception import evaluation as ev
from perception.conformal import conformal_quantile
from perception.ensemble import load_ensemble, read_card

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
CLAIMS_FILE = ROOT / "docs" / "perception_results.json"
N_FRESH = 600
FRESH_SEED = 8_100_001
FAMILY_ALPHA = 0.01
LEVELS = (0.8, 0.9, 0.95)


def _claims() -> dict[str, Any]:
    doc = json.loads(CLAIMS_FILE.read_text())
    return dict(doc["in_distribution"]["pruned"]["ensemble"])


@pytest.fixture(scope="module")
def fresh() -> dict[str, Any]:
    ens = load_ensemble()
    card = read_card()
    settings = dataclasses.replace(
        SceneSettings(**card["data"]["settings"]), scenes_per_run=2, egos_per_sample=1
    )
    scenes = generate_scenes(N_FRESH, seed=FRESH_SEED, settings=settings)
    camera = CameraSpec(**ens.camera) if ens.camera else None
    left, right = scenes.render(camera=camera)
    mu, var = ens.estimate(left, right)
    return {"ens": ens, "scenes": scenes, "camera": camera, "mu": mu, "sigma": np.sqrt(var)}


def _mae_z(mu: Any, d: Any, lo: float, hi: float, claim: dict[str, Any]) -> tuple[float, float, int]:
    """(fresh MAE, z of fresh - claim, n) over true headways in [lo, hi)."""
    sel = (d >= lo) & (d < hi)
    e = np.abs(mu[sel] - d[sel])
    n = int(e.size)
    se = float(np.std(e, ddof=1)) * np.sqrt(1.0 / n + 1.0 / claim["n"])
    return float(e.mean()), (float(e.mean()) - claim["mae_m"]) / se, n


def _coverage_p(mu: Any, sigma: Any, d: Any, scores: Any) -> list[tuple[float, float, float]]:
    """(level, p_low, p_high) of the observed coverage under the exact split-conformal law."""
    out = []
    for lv in LEVELS:
        q = conformal_quantile(scores, 1.0 - lv)
        n_cov = int(np.sum(np.abs(mu - d) <= q * sigma))
        t = ev.coverage_test(n_cov, d.size, len(scores), lv)
        out.append((lv, t.p_low, t.p_high))
    return out


def test_shipped_mae_per_bin_is_not_worse_than_claimed(fresh: dict[str, Any]) -> None:
    z_crit = NormalDist().inv_cdf(1.0 - FAMILY_ALPHA / len(ev.TARGET_BINS_M))
    d, has_lead = fresh["scenes"].headway_m, fresh["scenes"].has_lead
    claims = {(c["lo_m"], c["hi_m"]): c for c in _claims()["mae_by_target_bin"]}
    for (lo, hi), target in zip(ev.TARGET_BINS_M, (0.5, 1.0, 1.5)):
        claim = claims[(lo, hi)]
        assert claim["mae_m"] <= target  # the claim meets the target
        mae, z, n = _mae_z(fresh["mu"][has_lead], d[has_lead], lo, hi, claim)
        assert n >= 60, f"{lo}-{hi} m: only {n} fresh scenes"
        assert z < z_crit, (
            f"{lo}-{hi} m: fresh MAE {mae:.3f} m vs claimed {claim['mae_m']:.3f} m (z = {z:.2f})"
        )


def test_shipped_coverage_has_the_split_conformal_law(fresh: dict[str, Any]) -> None:
    per_test = FAMILY_ALPHA / (2 * len(LEVELS))
    scores = np.asarray(fresh["ens"].calibration_scores)
    assert scores.size == json.loads(CLAIMS_FILE.read_text())["n_calibration"]
    for lv, p_low, p_high in _coverage_p(fresh["mu"], fresh["sigma"], fresh["scenes"].headway_m, scores):
        assert p_low > per_test and p_high > per_test, f"level {lv}: p_low {p_low:.2g}, p_high {p_high:.2g}"


def test_the_same_checks_reject_night_images(fresh: dict[str, Any]) -> None:
    # Power: out of distribution (night, intensity 0.8) both checks fail, so passing above means something.
    sub = fresh["scenes"].subset(np.arange(300))
    left, right = sub.render(weather=WeatherSpec("night", 0.8), camera=fresh["camera"])
    mu, var = fresh["ens"].estimate(left, right)
    d = sub.headway_m
    p_low_09 = next(
        p for lv, p, _ in _coverage_p(mu, np.sqrt(var), d, fresh["ens"].calibration_scores) if lv == 0.9
    )
    assert p_low_09 < 1e-6
    claim = next(c for c in _claims()["mae_by_target_bin"] if c["lo_m"] == 20.0)
    _, z, _ = _mae_z(mu[sub.has_lead], d[sub.has_lead], 20.0, 40.0, claim)
    assert z > 5.0


def test_readme_quotes_the_claims() -> None:
    readme = (ROOT / "README.md").read_text()
    c = _claims()
    mae = re.search(r"MAE over 2-20 / 20-40 / 40-60 m \| ([\d.]+) / ([\d.]+) / ([\d.]+) m", readme)
    cov = re.search(r"coverage at 0\.8 / 0\.9 / 0\.95 .*?\| ([\d.]+) / ([\d.]+) / ([\d.]+) \|", readme)
    assert mae and cov, "README lost its results table rows"
    assert [float(x) for x in mae.groups()] == [round(b["mae_m"], 2) for b in c["mae_by_target_bin"]]
    assert [float(x) for x in cov.groups()] == [round(s["coverage"], 3) for s in c["intervals"]]


def test_make_demo_runs_safely_with_the_shipped_ensemble(tmp_path: Path) -> None:
    """`make demo` = `cosim run sumo_scenarios/paper_experiment.toml`: the paper's sec. 5.3 experiment in SUMO with
    the shipped ensemble. The ego starts 6 m behind (below d_s = 10 m), must brake first, then follows the lead
    down to 5 m/s without a collision and ends at or beyond d_s."""
    from cosim.cli import main
    from perception.jsonio import read_json

    out = tmp_path / "demo"
    scenario = ROOT / "sumo_scenarios" / "paper_experiment.toml"
    assert main(["run", str(scenario), "--out", str(out), "--no-progress"]) == 0
    m = read_json(out / "metrics.json")
    assert m["perception"] == "ensemble" and m["controller"] == "conformal_tube"
    assert m["completed"] is True and m["error"] is None and m["steps"] == 300
    assert m["collision"] is False and m["min_gap_m"] > 0.0
    with open(out / "trace.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    gap = np.array([float(r["headway_true_m"]) for r in rows])
    speed = np.array([float(r["ego_speed_mps"]) for r in rows])
    assert gap[0] < 10.0 <= gap[-1]  # starts unsafe, ends beyond d_s
    assert abs(speed[-1] - 5.0) < 1.0  # following the slowed lead
    # The 90 % interval in closed loop: steps within one episode are strongly correlated (design effects of 2.6-70
    # measured), so no binomial bound applies to one run; the floor is the acceptance check's.
    assert m["interval_coverage"] >= 0.7
