"""Mondrian (condition-group) split conformal: per-group coverage, the image classifier, the loop wrapper."""

from __future__ import annotations

import json

import numpy as np
import pytest

from perception.conformal import conformal_quantile
from perception.mondrian import (
    FEATURE_NAMES,
    ConditionClassifier,
    MondrianCalibration,
    MondrianEstimator,
    group_coverage,
    image_features,
    load_mondrian,
    save_mondrian,
    wrap_if_mondrian,
)

SCALES = {"clear": 1.0, "rain": 2.5, "night": 4.0}


def _draw(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Scores |t| of a Student-t error, scaled per group: exchangeable within a group, not across."""
    g = rng.choice(list(SCALES), size=n, p=[0.5, 0.3, 0.2])
    s = np.abs(rng.standard_t(4, size=n)) * np.array([SCALES[k] for k in g])
    return s, g


def test_mondrian_covers_every_group_where_pooled_calibration_does_not() -> None:
    # Repeated independent calibration/test draws: each group's Mondrian coverage follows the exact
    # beta-binomial law of split conformal with that group's calibration size (two-sided, Bonferroni over
    # 20 draws x 3 levels x 3 groups at 1 %).
    from perception.evaluation import coverage_test

    rng = np.random.default_rng(1)
    worst_pooled = 0.0
    for _ in range(20):
        s_cal, g_cal = _draw(rng, 3000)
        s_test, g_test = _draw(rng, 6000)
        cal = MondrianCalibration.from_scores(s_cal, g_cal)
        for level in (0.8, 0.9, 0.95):
            for name in SCALES:
                sel = g_test == name
                q = cal.quantile(1 - level, name)
                t = coverage_test(
                    int(np.sum(s_test[sel] <= q)), int(sel.sum()), int(np.sum(g_cal == name)), level
                )
                assert min(t.p_low, t.p_high) > 0.01 / (2 * 180), (name, level, t)
                qp = conformal_quantile(cal.pooled, 1 - level)
                worst_pooled = max(worst_pooled, abs(np.mean(s_test[sel] <= qp) - level))
    assert worst_pooled > 0.08  # the pooled quantile misses some group by far: why Mondrian is needed


def test_small_groups_fall_back_to_the_pooled_scores() -> None:
    s = np.arange(1, 1001, dtype=float)
    g = np.array(["a"] * 950 + ["b"] * 50)
    cal = MondrianCalibration.from_scores(s, g, min_group_size=100)
    np.testing.assert_array_equal(cal.group_scores("b"), cal.pooled)
    np.testing.assert_array_equal(cal.group_scores("unknown"), cal.pooled)
    assert cal.quantile(0.1, "a") == conformal_quantile(np.arange(1, 951, dtype=float), 0.1)
    with pytest.raises(ValueError, match="scores but"):
        MondrianCalibration.from_scores(s, g[:10])
    with pytest.raises(ValueError, match="finite"):
        MondrianCalibration.from_scores(np.array([np.nan, 1.0]), np.array(["a", "a"]))


class _Base:
    """A HeadwayEstimator stand-in whose errors scale with the image's brightness group (test of the wrapper)."""

    range_m = 70.0
    calibration_scores = np.zeros(0)
    camera = {"width_px": 8}

    def estimate(self, left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.full(len(left), 30.0), np.ones(len(left))


def _images(rng: np.random.Generator, kinds: np.ndarray) -> np.ndarray:
    level = {"clear": 180, "rain": 120, "night": 20}
    base = np.array([level[k] for k in kinds], dtype=np.float64)[:, None, None, None]
    return np.clip(base + rng.normal(0, 8, (len(kinds), 16, 32, 3)), 0, 255).astype(np.uint8)


def test_wrapper_rescales_sigma_so_the_pooled_scores_cover_each_group_at_the_reference_level() -> None:
    rng = np.random.default_rng(3)
    names = np.array(list(SCALES))
    kinds = rng.choice(names, size=3000)
    imgs = _images(rng, kinds)
    clf = ConditionClassifier.fit(image_features(imgs), kinds)
    assert np.mean(clf.predict(image_features(imgs)) == kinds) > 0.99
    err = np.abs(rng.standard_t(4, size=3000)) * np.array([SCALES[k] for k in kinds])
    groups = clf.predict(image_features(imgs))
    cal = MondrianCalibration.from_scores(err, groups, groups=clf.classes)
    est = MondrianEstimator(_Base(), clf, cal)
    assert est.camera == {"width_px": 8} and est.range_m == 70.0  # delegated
    q = conformal_quantile(est.calibration_scores, 0.1)
    kinds_t = rng.choice(names, size=6000)
    imgs_t = _images(rng, kinds_t)
    _, var = est.estimate(imgs_t, imgs_t)
    err_t = np.abs(rng.standard_t(4, size=6000)) * np.array([SCALES[k] for k in kinds_t])
    for name in SCALES:
        sel = kinds_t == name
        cov = np.mean(err_t[sel] <= q * np.sqrt(var[sel]))
        assert abs(cov - 0.9) < 4 * np.sqrt(0.09 / sel.sum()) + 0.01, name


def test_group_coverage_report_and_save_load_round_trip(tmp_path) -> None:
    rng = np.random.default_rng(4)
    kinds = rng.choice(np.array(list(SCALES)), size=1500)
    imgs = _images(rng, kinds)
    clf = ConditionClassifier.fit(image_features(imgs), kinds)
    s = np.abs(rng.normal(size=1500)) * np.array([SCALES[k] for k in kinds])
    cal = MondrianCalibration.from_scores(s, kinds, groups=clf.classes)
    (tmp_path / "model_card.json").write_text(json.dumps({"files": {}}))
    save_mondrian(tmp_path, clf, cal, {"note": "test"})
    card = json.loads((tmp_path / "model_card.json").read_text())
    assert "mondrian.json" in card["files"] and card["mondrian"] == {"note": "test"}
    loaded = load_mondrian(tmp_path)
    assert loaded is not None
    clf2, cal2 = loaded
    np.testing.assert_array_equal(clf2.predict(image_features(imgs)), clf.predict(image_features(imgs)))
    assert cal2.quantile(0.1, "night") == cal.quantile(0.1, "night")
    assert isinstance(wrap_if_mondrian(_Base(), tmp_path), MondrianEstimator)
    assert isinstance(wrap_if_mondrian(_Base(), tmp_path / "nothing"), _Base)
    rep = group_coverage(np.zeros(1500), np.ones(1500), s, kinds, cal, pooled_scores=cal.pooled)
    assert set(rep) == set(SCALES) and rep["night"]["n"] == int(np.sum(kinds == "night"))
    assert rep["night"]["pooled"]["0.90"] < rep["night"]["mondrian"]["0.90"]
    doc = json.loads((tmp_path / "mondrian.json").read_text())
    doc["classifier"]["features"] = ["x"]
    (tmp_path / "mondrian.json").write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="mondrian.json: .*features"):
        load_mondrian(tmp_path)


def test_classifier_tells_rendered_weather_apart() -> None:
    from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec

    road = RoadGeometry.straight()
    ego = VehiclePose("ego", 0.0, -5.25, 0.0)
    feats, labels = [], []
    for kind in ("clear", "rain", "night", "rain_night"):
        for k, inten in enumerate(np.linspace(0.3, 1.0, 8)):
            r = StereoRenderer(CameraSpec(), road, WeatherSpec(kind, float(inten)))
            lead = VehiclePose("lead", 10.0 + 5 * k, -5.25, 0.0, is_lead=True)
            left, _ = r.render(ego, [lead], seed=k, frame=0)
            feats.append(image_features(left)[0])
            labels.append(kind)
    f = np.array(feats)
    assert f.shape == (32, len(FEATURE_NAMES))
    clf = ConditionClassifier.fit(f, labels)
    assert np.mean(clf.predict(f) == np.array(labels)) >= 0.9
    with pytest.raises(ValueError, match="at least 2 classes"):
        ConditionClassifier.fit(f[:3], ["clear"] * 3)
