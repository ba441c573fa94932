"""The lead-presence (free-road) decision: its split-conformal missed-lead guarantee (statistical), the close-range
rule, call order, save/load and the weights checksum, and the providers: the paper model has no decision (its
outputs are unchanged), the all-conditions model's decision never turns a close lead into free road."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from perception.presence import (
    PRESENCE_FILE,
    LeadPresence,
    PresenceNotReadyError,
    PresenceSettings,
    apply_presence,
    clopper_pearson_upper,
    load_presence,
    presence_features,
)

RANGE_M = 70.0


def _frames(rng: np.random.Generator, d: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Synthetic (z, mus, vars) whose embeddings drift with the headway (free road = d >= RANGE_M), overlapping
    near the range: a hard case like the real one."""
    n = len(d)
    t = np.clip(d / RANGE_M, 0.0, 1.0)
    z = rng.normal(size=(n, 8)) + 1.5 * t[:, None]
    mus = np.clip(d, 0.5, RANGE_M)[:, None] + rng.normal(0.0, 2.0 + 6.0 * t[:, None], size=(n, 3))
    return z, mus, np.full((n, 3), 4.0)


def _headways(rng: np.random.Generator, n: int, free_fraction: float = 0.1) -> np.ndarray:
    d = rng.uniform(0.5, RANGE_M, n)
    d[rng.random(n) < free_fraction] = RANGE_M
    return d


def _fitted(rng: np.random.Generator, settings: PresenceSettings) -> LeadPresence:
    d = _headways(rng, 3000)
    return LeadPresence(settings).fit(*_frames(rng, d), d >= RANGE_M, RANGE_M, d)


def test_missed_lead_rate_holds_over_repeated_calibrations() -> None:
    """P(a new lead within range - 5 m reads as free road) <= miss_rate: mean over 40 independent calibrations
    below miss_rate + a binomial margin (split conformal on exchangeable lead scenes)."""
    eps, n_cal, n_test, reps = 0.02, 500, 3000, 40
    rng = np.random.default_rng(3)
    st = PresenceSettings(miss_rate=eps, close_range_m=0.0)
    pres = _fitted(rng, st)
    rates = []
    for _ in range(reps):
        dc = rng.uniform(0.5, pres.lead_limit_m, n_cal)
        pres.calibrate(*_frames(rng, dc), headway_m=dc)
        dt = rng.uniform(0.5, pres.lead_limit_m, n_test)
        rates.append(float(np.mean(pres.is_free(*_frames(rng, dt)))))
    total = reps * n_test
    upper = stats.binom.ppf(0.999, total, eps) / total
    assert np.mean(rates) <= upper, (np.mean(rates), upper)
    assert np.mean(rates) > 0.25 * eps  # not needlessly conservative: the quantile is actually used


def test_close_leads_of_the_calibration_set_are_never_free() -> None:
    rng = np.random.default_rng(4)
    pres = _fitted(rng, PresenceSettings(miss_rate=0.05, close_range_m=40.0))
    dc = rng.uniform(0.5, pres.lead_limit_m, 400)
    frames = _frames(rng, dc)
    pres.calibrate(*frames, headway_m=dc)
    free = pres.is_free(*frames)
    assert not free[dc < 40.0].any()
    cal = pres.info["calibration"]
    assert cal["missed_within_close_range"] == 0
    assert cal["missed"] == int(free.sum())
    assert cal["n_lead"] == 400


def test_free_road_is_mostly_read_and_reported_as_range() -> None:
    rng = np.random.default_rng(5)
    pres = _fitted(rng, PresenceSettings(miss_rate=0.01, close_range_m=20.0))
    dc = rng.uniform(0.5, pres.lead_limit_m, 2000)
    pres.calibrate(*_frames(rng, dc), headway_m=dc)
    z, mus, vs = _frames(rng, np.full(500, RANGE_M))
    free = pres.is_free(z, mus, vs)
    assert free.mean() > 0.3  # synthetic overlap near the range; the point is: free road is recognised
    mu = apply_presence(mus.mean(axis=1), free, RANGE_M)
    assert np.all(mu[free] == RANGE_M)
    assert np.all(mu[~free] == mus.mean(axis=1)[~free])


def test_call_order_bad_input_and_settings_raise_clearly() -> None:
    rng = np.random.default_rng(6)
    pres = LeadPresence()
    z, mus, vs = _frames(rng, np.full(4, 30.0))
    with pytest.raises(PresenceNotReadyError, match="call fit before"):
        pres.free_score(z, mus, vs)
    with pytest.raises(ValueError, match="both free-road and lead"):
        pres.fit(z, mus, vs, np.zeros(4, dtype=bool), RANGE_M)
    pres = _fitted(rng, PresenceSettings())
    with pytest.raises(PresenceNotReadyError, match="call calibrate before"):
        pres.is_free(z, mus, vs)
    with pytest.raises(ValueError, match="cannot certify a miss rate of 0.001"):
        pres.calibrate(z, mus, vs, np.full(4, 30.0))
    with pytest.raises(ValueError, match="closer than range_m - far_tolerance_m = 65 m"):
        pres.calibrate(z, mus, vs, np.full(4, 66.0))
    with pytest.raises(ValueError, match="need z"):
        presence_features(z, mus[:, :2], vs, RANGE_M)
    with pytest.raises(ValueError, match="miss_rate must be in"):
        PresenceSettings(miss_rate=0.0)
    with pytest.raises(ValueError, match="max_iter must be an integer"):
        PresenceSettings(max_iter=True)


def test_save_load_round_trip_and_checksum(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    pres = _fitted(rng, PresenceSettings(miss_rate=0.01))
    dc = rng.uniform(0.5, pres.lead_limit_m, 1000)
    pres.calibrate(*_frames(rng, dc), headway_m=dc)
    path = pres.save(tmp_path / PRESENCE_FILE, ensemble_checksum="abc")
    back = LeadPresence.load(path, "abc")
    frames = _frames(rng, _headways(rng, 300, 0.5))
    assert np.array_equal(back.free_score(*frames), pres.free_score(*frames))
    assert back.threshold == pres.threshold and back.settings == pres.settings
    with pytest.raises(ValueError, match="ensemble_sha256 does not match"):
        LeadPresence.load(path, "other")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="junk.npz: not a valid lead-presence file"):
        LeadPresence.load(tmp_path / "junk.npz")


def test_clopper_pearson_upper() -> None:
    assert clopper_pearson_upper(0, 2995) == pytest.approx(1.0 - 0.05 ** (1 / 2995), rel=1e-6)
    assert clopper_pearson_upper(3, 3) == 1.0
    assert math.isclose(clopper_pearson_upper(0, 0), 1.0)


def test_paper_model_has_no_decision_and_all_conditions_has_one(tmp_path: Path) -> None:
    """The paper model stays exactly reproducible (no presence file); the all-conditions model's file matches
    its weights (load_presence checks the checksum), and a copy with other weights is refused."""
    from perception.models import model_dir

    assert load_presence(model_dir("paper")) is None
    ac = model_dir("all_conditions")
    pres = load_presence(ac)
    assert pres is not None and pres.calibrated
    cal = pres.info["calibration"]
    assert cal["missed_within_close_range"] == 0 and cal["conformal_miss_bound"] <= 0.001
    fake = tmp_path / "w"
    fake.mkdir()
    shutil.copy(ac / PRESENCE_FILE, fake / PRESENCE_FILE)
    (fake / "model_card.json").write_text('{"files": {"x.pt": "0"}}')
    with pytest.raises(ValueError, match="ensemble_sha256 does not match"):
        load_presence(fake)


@pytest.mark.slow
def test_close_lead_stays_a_lead_with_the_all_conditions_provider() -> None:
    """Rendered frames through the loop's provider: a lead 12 m ahead on a straight road is never free road,
    in clear weather, rain and night."""
    from cosim.providers import Odometry, TruthView, make_provider
    from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec

    p = make_provider("ensemble", n_egos=3, step_s=0.1, seed=0, lag_s=1.0, model="all_conditions")
    assert getattr(p, "presence", None) is not None
    road = RoadGeometry.straight(400.0, 3, 3.5, (0.0, 0.0))
    ego = VehiclePose("ego", 50.0, 1.75, 0.0)
    lead = VehiclePose("lead", 50.0 + 2.4 + 12.0 + 2.4, 1.75, 0.0, is_lead=True)
    ls, rs = [], []
    for w in (WeatherSpec("clear", 0.0), WeatherSpec("rain", 0.5), WeatherSpec("night", 0.5)):
        left, right = StereoRenderer(CameraSpec(), road, w).render(ego, [lead], seed=1)
        ls.append(left)
        rs.append(right)
    est = p.perceive(np.stack(ls), np.stack(rs), [Odometry(10.0, 0.0)] * 3, [TruthView(12.0, 0.0)] * 3)
    assert all(e.mu_m < p.range_m - 5.0 for e in est), [e.mu_m for e in est]
