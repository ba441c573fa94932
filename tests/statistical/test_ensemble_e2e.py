"""End to end: train a quick ensemble on rendered SUMO scenes, calibrate on one split, check coverage on another.

Split-conformal coverage (Prop. 1) holds for any model if calibration and test points are exchangeable, so this
checks the whole chain -- scene draws, rendering, the ensemble's mixture, the scores, the quantile -- not the
model's accuracy. The test is exact: given n_cal scores, the number of covered test points is beta-binomial
(`perception.evaluation.coverage_test`). Both tails at three levels make six tests, Bonferroni-corrected to a
family-wise error of 1 %. The second and third tests show the same check rejects a miscalibrated quantile and a
shifted test distribution (night), so it can fail.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from cosim.dataset import SceneSettings, generate_scenes
from cosim.render import CameraSpec, WeatherSpec
from perception import evaluation as ev
from perception.ensemble import StereoSplit, fit_ensemble, get_profile

pytestmark = pytest.mark.slow

LEVELS = (0.8, 0.9, 0.95)
FAMILY_ALPHA = 0.01
PER_TEST = FAMILY_ALPHA / (2 * len(LEVELS))  # Bonferroni over both tails at each level
N_CAL = 1000
N_TEST = 1500
# Very short SUMO runs for the calibration and test draws: scenes of one run share their network and traffic, and
# the model's errors differ by network (ring vs highway), so long runs would cluster the points; 2 scenes per run
# (one ego per sampling instant) keep them close to independent, as the exact test assumes. 500 runs: about 5 s.
EVAL_SCENES = SceneSettings(scenes_per_run=2, egos_per_sample=1)


def _split(n: int, seed: int, settings: SceneSettings | None = None, weather: Any = None) -> StereoSplit:
    scenes = generate_scenes(n, seed=seed, settings=settings)
    left, right = scenes.render(weather=weather)
    return StereoSplit(left, right, scenes.headway_m)


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    profile = get_profile("quick")
    train = _split(profile.n_train, seed=11)
    prune_eval = _split(profile.n_test, seed=12)
    cal = _split(N_CAL, seed=13, settings=EVAL_SCENES)
    out = Path(tmp_path_factory.mktemp("quick_ensemble"))
    fit = fit_ensemble(profile, train, cal, prune_eval, out, seed=0, camera=asdict(CameraSpec()))
    test = _split(N_TEST, seed=14, settings=EVAL_SCENES)
    mu_p, var_p = fit.ensemble.predict_paths(test.left, test.right)
    mu, var = ev.mixture(mu_p, var_p)
    return {"ensemble": fit.ensemble, "test": test, "mu": mu, "sigma": np.sqrt(var)}


def _coverage_tests(mu: Any, sigma: Any, d: Any, scores: Any) -> list[ev.CoverageTest]:
    stats = ev.interval_stats(mu, sigma, d, scores, LEVELS)
    return [ev.coverage_test(s.n_covered, s.n, len(scores), s.level) for s in stats]


def test_quick_ensemble_coverage_is_consistent_with_1_minus_alpha(trained: dict[str, Any]) -> None:
    ens = trained["ensemble"]
    scores = ens.calibration_scores
    assert len(scores) == N_CAL
    tests = _coverage_tests(trained["mu"], trained["sigma"], trained["test"].headway_m, scores)
    report = ", ".join(
        f"{t.level:g}: {t.n_covered / t.n_test:.3f} (p_low {t.p_low:.3g}, p_high {t.p_high:.3g})"
        for t in tests
    )
    print(f"\nquick ensemble, {N_CAL} calibration / {N_TEST} test scenes: coverage {report}")
    for t in tests:
        assert t.p_low > PER_TEST, f"coverage below 1 - alpha beyond chance: {report}"
        assert t.p_high > PER_TEST, f"coverage above what exchangeability allows: {report}"


def test_the_check_rejects_a_miscalibrated_quantile(trained: dict[str, Any]) -> None:
    # Injected fault: scores shrunk by 20 % (intervals too narrow), as a wrong sigma scale would do.
    scores = 0.8 * trained["ensemble"].calibration_scores
    tests = _coverage_tests(trained["mu"], trained["sigma"], trained["test"].headway_m, scores)
    assert all(t.p_low < PER_TEST for t in tests), [(t.level, t.n_covered / t.n_test, t.p_low) for t in tests]


def test_the_check_rejects_a_shifted_test_distribution(trained: dict[str, Any]) -> None:
    # Calibrated on clear daytime, tested at night: exchangeability is broken, the check must notice.
    ens = trained["ensemble"]
    night = _split(400, seed=14, settings=EVAL_SCENES, weather=WeatherSpec("night", 1.0))
    mu, var = ens.estimate(night.left, night.right)
    tests = _coverage_tests(mu, np.sqrt(var), night.headway_m, ens.calibration_scores)
    assert any(min(t.p_low, t.p_high) < PER_TEST for t in tests), [
        (t.level, t.n_covered / t.n_test) for t in tests
    ]
