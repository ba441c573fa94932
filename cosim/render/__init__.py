"""Headless stereo renderer: pinhole cameras at the ego's front bumper, SUMO road geometry, weather.

>>> from cosim.render import CameraSpec, WeatherSpec, VehiclePose, RoadGeometry, StereoRenderer
"""

from cosim.render.camera import CameraSpec, VehiclePose
from cosim.render.renderer import StereoRenderer
from cosim.render.road import MarkingStyle, RoadGeometry
from cosim.render.weather import WeatherSpec

__all__ = ["CameraSpec", "WeatherSpec", "VehiclePose", "RoadGeometry", "MarkingStyle", "StereoRenderer"]
