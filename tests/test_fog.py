"""The fog weather effect (an out-of-distribution condition for both shipped ensembles): contrast falls with
distance, the sky is the fog, denser fog hides more, and a frame is deterministic."""

from __future__ import annotations

import numpy as np

from cosim.render import CameraSpec, RoadGeometry, StereoRenderer, VehiclePose, WeatherSpec

ROAD = RoadGeometry.straight(600.0, 3, 3.5, (0.0, 0.0))
EGO = VehiclePose("ego", 50.0, 1.75, 0.0)


def _contrast(r: StereoRenderer, headway_m: float) -> float:
    """Mean |image with the lead - image without| over the lead's pixels: how visible the lead is."""
    lead = VehiclePose("lead", EGO.x + 4.8 + headway_m, 1.75, 0.0, is_lead=True)
    with_lead = r.render(EGO, [lead])[0].astype(float)
    without = r.render(EGO, [])[0].astype(float)
    diff = np.abs(with_lead - without).sum(axis=-1)
    return float(diff[diff > 0].mean())


def test_fog_fades_the_lead_with_distance_and_intensity() -> None:
    cam = CameraSpec()
    clear = StereoRenderer(cam, ROAD, WeatherSpec("clear"))
    light = StereoRenderer(cam, ROAD, WeatherSpec("fog", 0.3))
    dense = StereoRenderer(cam, ROAD, WeatherSpec("fog", 0.9))
    for d in (10.0, 40.0):
        assert _contrast(dense, d) < _contrast(light, d) < _contrast(clear, d)
    assert _contrast(dense, 40.0) < 0.6 * _contrast(dense, 10.0)
    # the sky row is the fog colour, the clear sky is blue
    sky_fog = dense.render(EGO, [])[0][0].mean(axis=0)
    sky_clear = clear.render(EGO, [])[0][0].mean(axis=0)
    assert abs(sky_fog[0] - sky_fog[2]) < 12 and sky_clear[2] - sky_clear[0] > 60
    a, b = dense.render(EGO, [], seed=1, frame=5), dense.render(EGO, [], seed=1, frame=5)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
