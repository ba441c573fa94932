"""The glare weather effect (a low sun ahead; an out-of-distribution condition for both shipped ensembles): the sun
sits at the same pixel in both cameras, the image washes out and the lead fades as the intensity grows, and a
frame is deterministic."""

from __future__ import annotations

import numpy as np

from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec
from cosim.scenario import weather_kinds

ROAD = RoadGeometry.straight(600.0, 3, 3.5, (0.0, 0.0))
EGO = VehiclePose("ego", 50.0, 1.75, 0.0)
LEAD = VehiclePose("lead", EGO.x + 4.8 + 25.0, 1.75, 0.0, is_lead=True)


def _lead_contrast(r: StereoRenderer) -> float:
    with_lead = r.render(EGO, [LEAD])[0].astype(float)
    without = r.render(EGO, [])[0].astype(float)
    diff = np.abs(with_lead - without).sum(axis=-1)
    return float(diff[diff > 0].mean())


def test_glare_washes_out_the_image_and_fades_the_lead() -> None:
    cam = CameraSpec()
    clear = StereoRenderer(cam, ROAD, WeatherSpec("clear"))
    levels = [StereoRenderer(cam, ROAD, WeatherSpec("glare", k)) for k in (0.0, 0.5, 1.0)]
    brightness = [float(r.render(EGO, [LEAD])[0].mean()) for r in (clear, *levels)]
    assert brightness == sorted(brightness) and brightness[-1] > brightness[0] + 40
    contrast = [_lead_contrast(r) for r in (clear, *levels)]
    assert contrast == sorted(contrast, reverse=True) and contrast[-1] < 0.5 * contrast[0]
    # the sun is at infinity: the same light falls on both cameras (no disparity), above the horizon, right of centre
    effect = levels[1].effect
    img = clear.render(EGO, [LEAD])[0]
    assert np.array_equal(effect.post(img.copy(), 0, 0, 0, []), effect.post(img.copy(), 0, 0, 1, []))
    row, col = np.unravel_index(np.argmax(effect._light.sum(axis=-1)), img.shape[:2])
    assert row < cam.cy_px and col > cam.width_px / 2
    a, b = levels[2].render(EGO, [LEAD], seed=3, frame=7), levels[2].render(EGO, [LEAD], seed=3, frame=7)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert "glare" in weather_kinds()
