"""The OOD monitor: its split-conformal false-alarm guarantee (statistical), detection of a shift, call order,
save/load, and the shipped model's monitor on rendered frames."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from perception.ood import OOD_FILE, OODMonitor, OODNotReadyError, OODSettings, load_monitor


def _data(rng: np.random.Generator, n: int, dim: int = 24) -> np.ndarray:
    # correlated, anisotropic in-distribution embeddings (like a network's features: a few strong directions)
    a = np.linspace(3.0, 0.1, dim)
    mix = np.linalg.qr(np.random.default_rng(99).normal(size=(dim, dim)))[0]
    return (rng.normal(size=(n, dim)) * a) @ mix + 0.5


def test_false_alarm_rate_holds_over_repeated_splits() -> None:
    """P(alarm) on fresh in-distribution samples <= the stated rate (split conformal, exchangeable data): the mean
    over 40 independent fit/calibrate/test draws lies below far + a binomial margin, and above far - 1/(n+1)-ish
    (the threshold is not needlessly conservative)."""
    far, n_cal, n_test, reps = 0.02, 400, 2000, 40
    rng = np.random.default_rng(1)
    rates = []
    for _ in range(reps):
        mon = OODMonitor(OODSettings(components=6, false_alarm_rate=far))
        mon.fit(_data(rng, 500)).calibrate(_data(rng, n_cal))
        assert mon.false_alarm_bound() <= far
        rates.append(float(mon.alarm(_data(rng, n_test)).mean()))
    # conformal: E[rate] = 1 - rank / (n + 1) <= far; the rank rounding makes it at least far - 1 / (n + 1)
    total = reps * n_test
    hits = round(np.mean(rates) * total)
    p_high = stats.binomtest(hits, total, far, alternative="greater").pvalue
    assert p_high > 1e-3, f"false-alarm rate {np.mean(rates):.4f} above {far}"
    assert np.mean(rates) > far - 1.0 / (n_cal + 1) - 0.006


def test_shifted_data_is_flagged_and_in_distribution_is_not() -> None:
    rng = np.random.default_rng(2)
    mon = OODMonitor(OODSettings(components=6, false_alarm_rate=0.01))
    mon.fit(_data(rng, 1000)).calibrate(_data(rng, 1000))
    shifted = _data(rng, 500)
    shifted[:, :12] *= 0.2  # a condition that kills half the features (e.g. a dark image)
    assert mon.alarm(shifted).mean() > 0.95
    assert mon.alarm(_data(rng, 5000)).mean() < 0.02
    # the score is about 1 in distribution (both terms normalised)
    assert 0.5 < float(np.median(mon.score(_data(rng, 500)))) < 1.5


def test_call_order_and_bad_input_raise_clearly(tmp_path: Path) -> None:
    mon = OODMonitor(OODSettings(components=4))
    with pytest.raises(OODNotReadyError, match="call fit before score"):
        mon.score(np.zeros((2, 8)))
    with pytest.raises(ValueError, match="needs more than 4 samples"):
        mon.fit(np.zeros((3, 8)))
    mon.fit(np.random.default_rng(0).normal(size=(100, 8)))
    with pytest.raises(OODNotReadyError, match="call calibrate before alarm"):
        mon.alarm(np.zeros((2, 8)))
    with pytest.raises(OODNotReadyError, match="calibrate before save"):
        mon.save(tmp_path / "m.npz")
    with pytest.raises(ValueError, match="embedding dim 5 differs from the fitted 8"):
        mon.score(np.zeros((2, 5)))
    with pytest.raises(ValueError, match="finite"):
        mon.score(np.full((2, 8), np.nan))
    with pytest.raises(ValueError, match="cannot certify a false-alarm rate of 0.002"):
        OODMonitor(OODSettings(components=4, false_alarm_rate=0.002)).fit(np.ones((100, 8)) + np.eye(100, 8)).calibrate(
            np.zeros((50, 8))
        )
    for bad in ({"components": 0}, {"false_alarm_rate": 0.0}, {"false_alarm_rate": 1.5}, {"ridge": -1.0}):
        with pytest.raises(ValueError, match="OODSettings"):
            OODSettings(**bad)  # type: ignore[arg-type]


def test_save_load_round_trip(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    mon = OODMonitor(OODSettings(components=5, false_alarm_rate=0.05)).fit(_data(rng, 300)).calibrate(_data(rng, 300))
    mon.info = {"what": "test"}
    p = mon.save(tmp_path / OOD_FILE)
    back = load_monitor(tmp_path)
    assert back is not None and back.info == {"what": "test"}
    z = _data(rng, 200)
    np.testing.assert_array_equal(back.score(z), mon.score(z))
    assert back.threshold == mon.threshold and back.settings == mon.settings
    assert load_monitor(tmp_path / "nowhere") is None
    p.write_bytes(b"not an npz")
    with pytest.raises(ValueError, match="not a valid OOD monitor file"):
        OODMonitor.load(p)


@pytest.mark.slow
def test_shipped_monitor_on_rendered_frames() -> None:
    """The paper model's stored monitor: quiet on clear frames of freshly drawn scenes, alarms at night 0.8 and
    in rain 0.7 (the issue's targets: <= 1 % and >= 95 %)."""
    from cosim.dataset import generate_scenes
    from cosim.render import WeatherSpec
    from perception.ensemble import load_ensemble
    from perception.ensemble.io import SHIPPED_DIR
    from perception.ensemble.serving import ServedEnsemble

    mon = load_monitor(SHIPPED_DIR)
    assert mon is not None, f"no {OOD_FILE} in {SHIPPED_DIR}: run python -m cosim.ood_calibration"
    assert mon.settings.false_alarm_rate <= 0.01 and math.isfinite(mon.threshold)
    served = ServedEnsemble.from_ensemble(load_ensemble())
    scenes = generate_scenes(300, seed=424242)  # a seed no split and no calibration used
    rates = {}
    for name, w in (("clear", None), ("night", WeatherSpec("night", 0.8)), ("rain", WeatherSpec("rain", 0.7))):
        _, _, z = served.run(*scenes.render(weather=w))
        rates[name] = float(mon.alarm(z).mean())
    assert rates["clear"] <= 0.02, rates
    assert rates["night"] >= 0.95 and rates["rain"] >= 0.95, rates
