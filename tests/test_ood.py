"""The OOD monitor: its split-conformal false-alarm guarantee (statistical), detection of a shift, call order,
save/load, image features, and the shipped model's monitor on rendered frames."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy import stats

from perception.ood import (
    IMAGE_FEATURES,
    OOD_FILE,
    OODMonitor,
    OODNotReadyError,
    OODSettings,
    image_features,
    load_monitor,
)


def _gauss(rng: np.random.Generator, n: int, dim: int, seed: int) -> np.ndarray:
    # correlated, anisotropic in-distribution features (like a network's: a few strong directions)
    a = np.linspace(3.0, 0.1, dim)
    mix = np.linalg.qr(np.random.default_rng(seed).normal(size=(dim, dim)))[0]
    return (rng.normal(size=(n, dim)) * a) @ mix + 0.5


def _data(rng: np.random.Generator, n: int, dim: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """(embeddings, image features) of n in-distribution frames."""
    return _gauss(rng, n, dim, 99), _gauss(rng, n, IMAGE_FEATURES, 98)


def test_false_alarm_rate_holds_over_repeated_splits() -> None:
    """P(alarm) on fresh in-distribution samples <= the stated rate (split conformal, exchangeable data): the mean
    over 40 independent fit/calibrate/test draws lies below far + a binomial margin, and above far - 1/(n+1)-ish
    (the threshold is not needlessly conservative)."""
    far, n_cal, n_test, reps = 0.02, 400, 2000, 40
    rng = np.random.default_rng(1)
    rates = []
    for _ in range(reps):
        mon = OODMonitor(OODSettings(components=6, false_alarm_rate=far))
        mon.fit(*_data(rng, 500)).calibrate(*_data(rng, n_cal))
        assert mon.false_alarm_bound() <= far
        rates.append(float(mon.alarm(*_data(rng, n_test)).mean()))
    # split conformal per score at far / 2, union bound: E[rate] <= far; the two scores of independent features
    # alarm on nearly disjoint frames, so the rate is close to far (not needlessly conservative)
    total = reps * n_test
    hits = round(np.mean(rates) * total)
    p_high = stats.binomtest(hits, total, far, alternative="greater").pvalue
    assert p_high > 1e-3, f"false-alarm rate {np.mean(rates):.4f} above {far}"
    assert np.mean(rates) > far - 2.0 / (n_cal + 1) - 0.006


def test_shifted_data_is_flagged_and_in_distribution_is_not() -> None:
    rng = np.random.default_rng(2)
    mon = OODMonitor(OODSettings(components=6, false_alarm_rate=0.01))
    mon.fit(*_data(rng, 1000)).calibrate(*_data(rng, 1000))
    z, img = _data(rng, 500)
    assert mon.alarm(z, img + 1.0).mean() > 0.95  # the picture changed (e.g. darker, blurred)
    # the embedding moved (a representation the training never produced): a shift of 3 per feature, about 1.3
    # standard deviations of the widest feature, 30 of the narrowest
    assert mon.alarm(z + 3.0, img).mean() > 0.95
    assert mon.alarm(z + 1.0, img).mean() < mon.alarm(z + 2.0, img).mean()  # grows with the shift
    assert mon.alarm(*_data(rng, 5000)).mean() < 0.02
    # normalised raw scores: the image one about 1 in distribution, the embedding one (two terms) about 2
    sz, si = mon.part_scores(*_data(rng, 500))
    assert 1.0 < float(np.median(sz)) < 3.0 and 0.5 < float(np.median(si)) < 1.5


def test_image_features_see_brightness_and_contrast() -> None:
    rng = np.random.default_rng(4)
    img = rng.integers(60, 200, (3, 64, 128, 3), dtype=np.uint8)
    f = image_features(img, img)
    assert f.shape == (3, IMAGE_FEATURES)
    dark = image_features(img // 4, img // 4)
    assert np.all(dark[:, :3] < f[:, :3])  # channel means
    flat = np.full_like(img, 128)
    assert np.all(image_features(flat, flat)[:, 3:6] < 1e-4)  # no spread (float32 rounding only)
    with pytest.raises(ValueError, match="uint8"):
        image_features(img.astype(np.float32), img)  # type: ignore[arg-type]


def test_call_order_and_bad_input_raise_clearly(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    mon = OODMonitor(OODSettings(components=4))
    z, img = _data(rng, 100, dim=8)
    with pytest.raises(OODNotReadyError, match="call fit before score"):
        mon.part_scores(z, img)
    with pytest.raises(ValueError, match="needs more than 4 samples"):
        mon.fit(z[:3], img[:3])
    mon.fit(z, img)
    with pytest.raises(OODNotReadyError, match="call calibrate before alarm"):
        mon.alarm(z, img)
    with pytest.raises(OODNotReadyError, match="calibrate before save"):
        mon.save(tmp_path / "m.npz")
    with pytest.raises(ValueError, match="embedding dim 5 differs from the fitted 8"):
        mon.part_scores(z[:, :5], img)
    with pytest.raises(ValueError, match="finite"):
        mon.part_scores(np.full((2, 8), np.nan), img[:2])
    with pytest.raises(ValueError, match=r"image features must be a finite \(2, 20\) array"):
        mon.part_scores(z[:2], img[:2, :5])
    with pytest.raises(ValueError, match="cannot certify a false-alarm rate of 0.002"):
        OODMonitor(OODSettings(components=4, false_alarm_rate=0.002)).fit(z, img).calibrate(z[:50], img[:50])
    for bad in ({"components": 0}, {"false_alarm_rate": 0.0}, {"false_alarm_rate": 1.5}, {"ridge": -1.0}):
        with pytest.raises(ValueError, match="OODSettings"):
            OODSettings(**bad)  # type: ignore[arg-type]


def test_save_load_round_trip(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    mon = OODMonitor(OODSettings(components=5, false_alarm_rate=0.05))
    mon.fit(*_data(rng, 300)).calibrate(*_data(rng, 300))
    mon.info = {"what": "test"}
    p = mon.save(tmp_path / OOD_FILE)
    back = load_monitor(tmp_path)
    assert back is not None and back.info == {"what": "test"}
    z, img = _data(rng, 200)
    np.testing.assert_array_equal(back.score(z, img), mon.score(z, img))
    assert back.thresholds == mon.thresholds and back.settings == mon.settings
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
    assert mon.settings.false_alarm_rate <= 0.01 and mon.calibrated
    served = ServedEnsemble.from_ensemble(load_ensemble())
    scenes = generate_scenes(300, seed=424242)  # a seed no split and no calibration used
    rates = {}
    for name, w in (
        ("clear", None),
        ("night", WeatherSpec("night", 0.8)),
        ("rain", WeatherSpec("rain", 0.7)),
    ):
        left, right = scenes.render(weather=w)
        _, _, z = served.run(left, right)
        rates[name] = float(mon.alarm(z, mon.image_features(left, right)).mean())
    assert rates["clear"] <= 0.02, rates
    assert rates["night"] >= 0.95 and rates["rain"] >= 0.95, rates


def test_per_group_image_density_sees_a_shift_between_groups(tmp_path: Path) -> None:
    """Two training conditions far apart: a frame between them lies inside the pooled Gaussian but far from
    both groups; the per-group monitor alarms on it, keeps its false-alarm rate, and round-trips save/load."""
    rng = np.random.default_rng(11)
    far = 0.02

    def frames(n: int, centre: float) -> tuple[np.ndarray, np.ndarray]:
        z = rng.normal(size=(n, 8))
        img = rng.normal(size=(n, IMAGE_FEATURES)) * 0.3
        img[:, 0] += centre
        return z, img

    def both(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        (za, ia), (zb, ib) = frames(n, -5.0), frames(n, 5.0)
        return np.vstack([za, zb]), np.vstack([ia, ib]), np.repeat(["a", "b"], n)

    z, img, groups = both(400)
    zc, ic, _ = both(400)
    pooled = OODMonitor(OODSettings(components=4, false_alarm_rate=far)).fit(z, img).calibrate(zc, ic)
    grouped = OODMonitor(OODSettings(components=4, false_alarm_rate=far, image_groups=True))
    with pytest.raises(ValueError, match="needs one condition label per frame"):
        grouped.fit(z, img)
    grouped.fit(z, img, groups=groups).calibrate(zc, ic)
    mid = frames(500, 0.0)
    assert pooled.alarm(*mid).mean() < 0.1
    assert grouped.alarm(*mid).mean() > 0.95
    zt, it, _ = both(2000)
    assert grouped.alarm(zt, it).mean() <= far + 3 * np.sqrt(far / 4000)
    back = OODMonitor.load(grouped.save(tmp_path / OOD_FILE))
    np.testing.assert_array_equal(back.score(*mid), grouped.score(*mid))
    assert back.settings == grouped.settings


def test_band_features_and_the_image_kind_setting() -> None:
    from perception.ood import band_features, image_dim

    rng = np.random.default_rng(12)
    img = rng.integers(0, 256, size=(3, 64, 128, 3), dtype=np.uint8)
    f = band_features(img, img)
    assert f.shape == (3, image_dim("bands")) and np.all(np.isfinite(f))
    flat = np.full_like(img, 200)
    fb = band_features(flat, flat)
    assert np.allclose(fb[:, 10::6], 200 / 255, atol=1e-6)  # mean grey of every band
    assert np.allclose(fb[:, 11::6], 0.0, atol=1e-6)  # no contrast in any band
    mon = OODMonitor(OODSettings(image_kind="bands"))
    assert mon.image_features(img, img).shape == f.shape
    with pytest.raises(ValueError, match="image_kind must be one of"):
        OODSettings(image_kind="fancy")


def test_band_features_match_a_direct_computation_and_do_not_depend_on_the_batch() -> None:
    """The band statistics are computed from per-row sums in chunks (for speed): the same numbers, to float32
    rounding, as the plain per-band formulas, and the same for a pair alone as inside any batch."""
    from perception.mondrian import image_features as condition_features
    from perception.ood import BAND_ROWS, FEATURE_CHUNK, band_features

    rng = np.random.default_rng(5)
    img = rng.integers(0, 256, size=(2 * FEATURE_CHUNK + 3, 64, 128, 3), dtype=np.uint8)
    img[3] = 17  # a flat image: no spread, no gradient
    f = band_features(img, img)
    x = img.astype(np.float64) / 255.0
    g, hi, lo = x.mean(axis=-1), x.max(axis=-1), x.min(axis=-1)
    rows = [round(r * 64) for r in BAND_ROWS]
    ref = [condition_features(img)]
    for r0, r1 in zip(rows[:-1], rows[1:]):
        band = g[:, r0:r1]
        ref.append(
            np.stack(
                [
                    band.mean(axis=(1, 2)),
                    band.std(axis=(1, 2)),
                    (hi - lo)[:, r0:r1].mean(axis=(1, 2)),
                    lo[:, r0:r1].mean(axis=(1, 2)),
                    np.abs(np.diff(band, axis=2)).mean(axis=(1, 2)),
                    np.abs(np.diff(g, axis=1))[:, r0 : min(r1, 63)].mean(axis=(1, 2)),
                ],
                axis=1,
            )
        )
    np.testing.assert_allclose(f, np.concatenate(ref, axis=1), rtol=0, atol=2e-6)
    alone = np.concatenate([band_features(img[i : i + 1], img[i : i + 1]) for i in range(len(img))])
    np.testing.assert_array_equal(f, alone)
    np.testing.assert_array_equal(
        condition_features(img), np.concatenate([condition_features(img[i : i + 1]) for i in range(len(img))])
    )


def test_format_2_monitor_still_loads_with_its_defaults() -> None:
    """The paper model's first monitor (tests/data) was saved before the image-kind and per-group options: it
    loads as a global, pooled one."""
    mon = OODMonitor.load(Path(__file__).parent / "data" / "ood_monitor_format2.npz")
    assert mon.settings.image_kind == "global" and mon.settings.image_groups is False
    assert mon.image_dim == IMAGE_FEATURES


def _stored_monitor_alarm_rates(
    folder: Path, scenes: Any, weathers: dict[str, Any]
) -> tuple[OODMonitor, dict]:
    """A model's stored monitor and its alarm rate on the scenes rendered in each weather (None: their own)."""
    from perception.ensemble import load_ensemble
    from perception.ensemble.serving import ServedEnsemble

    mon = load_monitor(folder)
    assert mon is not None, f"no {OOD_FILE} in {folder}"
    served = ServedEnsemble.from_ensemble(load_ensemble(folder))
    rates = {}
    for name, w in weathers.items():
        left, right = scenes.render(weather=w)
        _, _, z = served.run(left, right)
        rates[name] = float(mon.alarm(z, mon.image_features(left, right)).mean())
    return mon, rates


@pytest.mark.slow
def test_paper_monitor_sees_a_hazy_sun_and_stays_quiet_in_clear_weather() -> None:
    """The paper model's stored monitor (band statistics, one pooled density): quiet on fresh clear scenes of its
    own families, alarms on the hazy sun (glare 0.0), which its first, global-statistics monitor missed on every
    frame (docs/ood.md) while the intervals covered 0.40 of the frames."""
    from cosim.dataset import generate_scenes
    from cosim.render import WeatherSpec
    from perception.ensemble.io import SHIPPED_DIR

    mon, rates = _stored_monitor_alarm_rates(
        SHIPPED_DIR, generate_scenes(240, seed=565656), {"clear": None, "hazy_sun": WeatherSpec("glare", 0.0)}
    )
    assert mon.settings.image_kind == "bands" and not mon.settings.image_groups
    assert rates["clear"] <= 0.02, rates
    assert rates["hazy_sun"] >= 0.9, rates


@pytest.mark.slow
def test_all_conditions_monitor_sees_fog_and_stays_quiet_in_distribution() -> None:
    """The all-conditions model's stored monitor (per-group band statistics): quiet on freshly drawn scenes of
    its own families in their own weather, alarms on fog (outside every training family; issue 9: >= 90 %)."""
    from cosim.dataset import ALL_CONDITIONS, generate_scenes
    from cosim.render import WeatherSpec
    from perception.models import model_dir

    mon, rates = _stored_monitor_alarm_rates(
        model_dir("all_conditions"),
        generate_scenes(240, seed=434343, settings=ALL_CONDITIONS),
        {"own": None, "fog": WeatherSpec("fog", 0.5)},
    )
    assert mon.settings.image_groups and mon.settings.image_kind == "bands"
    assert rates["own"] <= 0.02, rates
    assert rates["fog"] >= 0.9, rates
