"""Weather for the stereo renderer: palettes, per-pixel lighting/fog maps and image post-processing (cv2).

Every effect is precomputed per renderer where it can be (background, lighting and fog maps, noise and streak
textures); per frame only cheap saturating cv2 arithmetic runs, randomised by a numpy Generator seeded from
(seed, frame), so a frame is reproducible and consecutive frames differ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import cast

import cv2
import numpy as np
from numpy.typing import NDArray

from cosim.render.camera import CameraSpec, focal_px
from perception.registry import Registry

__all__ = ["EFFECTS", "WeatherSpec", "Palette", "WeatherEffect", "make_effect", "WEATHER_KINDS"]

EFFECTS: Registry[type[WeatherEffect]] = Registry("weather kind")
"""kind -> effect class ``cls(spec: WeatherSpec, camera: CameraSpec)``. A new effect (e.g. fog) is one module that
subclasses `WeatherEffect` and registers itself here (imported from ``cosim/render/__init__.py``)."""

RGB = tuple[float, float, float]


@dataclass(frozen=True)
class WeatherSpec:
    """Weather of a scene: ``kind`` in {"clear", "rain", "night", "rain_night", "fog", "glare"}, ``intensity`` in
    [0, 1].

    Rain: 0 = a light drizzle, 1 = a downpour (streaks, blur, contrast loss, drops on the lens).
    Night: 0 = dusk, 1 = a dark road lit only by the ego's headlights (plus sensor noise).
    Rain at night (``rain_night``): both at the same intensity, under a dark haze. Clear ignores the intensity.
    """

    kind: str = "clear"
    intensity: float = 0.7

    def __post_init__(self) -> None:
        if self.kind not in EFFECTS:
            raise ValueError(f"WeatherSpec.kind must be one of {EFFECTS.names()} (got {self.kind!r})")
        if isinstance(self.intensity, bool) or not isinstance(self.intensity, (int, float)):
            raise ValueError(f"WeatherSpec.intensity must be a number in [0, 1] (got {self.intensity!r})")
        if not 0.0 <= float(self.intensity) <= 1.0:
            raise ValueError(f"WeatherSpec.intensity must be in [0, 1] (got {self.intensity!r})")


@dataclass(frozen=True)
class Palette:
    """Colours (RGB, 0..255) of the static scene."""

    sky_top: RGB
    sky_horizon: RGB
    ground_near: RGB
    ground_far: RGB
    road: RGB
    marking: RGB


CLEAR_PALETTE = Palette(
    sky_top=(105.0, 155.0, 225.0),
    sky_horizon=(200.0, 220.0, 240.0),
    ground_near=(92.0, 112.0, 76.0),
    ground_far=(132.0, 145.0, 118.0),
    road=(88.0, 88.0, 94.0),
    marking=(236.0, 236.0, 226.0),
)


def _ground_depth_m(camera: CameraSpec) -> NDArray[np.float64]:
    """Depth of the flat ground seen by each row (inf at and above the horizon), shape (H,)."""
    f = focal_px(camera)
    rows = np.arange(camera.height_px, dtype=np.float64) - camera.cy_px
    with np.errstate(divide="ignore"):
        depth = np.where(rows > 0.0, f * camera.mount_height_m / np.maximum(rows, 1e-9), np.inf)
    return depth


def build_background(camera: CameraSpec, palette: Palette) -> NDArray[np.uint8]:
    """Sky gradient above the horizon row, ground (fading to the far colour with distance) below it."""
    h, w = camera.height_px, camera.width_px
    rows = np.arange(h, dtype=np.float64)
    img = np.empty((h, w, 3), dtype=np.float64)
    t_sky = np.clip(rows / max(camera.cy_px, 1.0), 0.0, 1.0)[:, None]
    sky = (1 - t_sky) * np.array(palette.sky_top) + t_sky * np.array(palette.sky_horizon)
    depth = _ground_depth_m(camera)
    t_far = (1.0 - np.exp(-np.where(np.isfinite(depth), depth, 1e9) / 60.0))[:, None]
    ground = (1 - t_far) * np.array(palette.ground_near) + t_far * np.array(palette.ground_far)
    is_sky = (rows <= camera.cy_px)[:, None]
    img[:] = np.where(is_sky, sky, ground)[:, None, :]
    # The horizon falls between two rows when H is even: blend that row for a sub-pixel horizon.
    frac = camera.cy_px - math.floor(camera.cy_px)
    if frac > 0.0:
        r = math.ceil(camera.cy_px)
        img[r] = 0.5 * (np.array(palette.sky_horizon) + ground[r])[None, :]
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)


class WeatherEffect:
    """Clear weather: the base class; rain and night override the hooks.

    Hooks, in the order the renderer calls them: ``background[side]`` (copied per frame), ``after_road(img,
    side)`` (in place, before vehicles), ``vehicle_colours(rgb, depth_m, lateral_m)`` (per vehicle face colours),
    ``post(img, seed, frame, side, lights)`` (after vehicles; may return a new array).
    """

    kind = "clear"
    lit_tail_lights = False
    palette = CLEAR_PALETTE
    tail_light_rgb: RGB = (190.0, 24.0, 24.0)
    lead_light_rgb: RGB = (215.0, 35.0, 30.0)

    def __init__(self, spec: WeatherSpec, camera: CameraSpec) -> None:
        self.spec = spec
        self.camera = camera
        self.intensity = float(spec.intensity)
        bg = build_background(camera, self.palette)
        self.background = (bg, bg)

    def after_road(self, img: NDArray[np.uint8], side: int) -> None:
        """Lighting or fog on the static scene; nothing in clear weather."""

    def vehicle_colours(
        self, rgb: NDArray[np.float64], depth_m: NDArray[np.float64], lateral_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """Face colours (V, k, 3) of vehicles at rig depth/lateral offset (V,): unchanged in clear weather."""
        return rgb

    def post(
        self,
        img: NDArray[np.uint8],
        seed: int,
        frame: int,
        side: int,
        lights: list[tuple[float, float, float]],
    ) -> NDArray[np.uint8]:
        """Image-space effects after the scene is drawn; ``lights`` are tail lights as (u, v, radius) px.

        Randomness comes from numpy Generators seeded from (seed, frame, side), so a frame is reproducible.
        """
        return img


RAIN_PALETTE = Palette(
    sky_top=(128.0, 134.0, 146.0),
    sky_horizon=(172.0, 176.0, 184.0),
    ground_near=(70.0, 82.0, 64.0),
    ground_far=(110.0, 116.0, 106.0),
    road=(62.0, 64.0, 70.0),
    marking=(196.0, 196.0, 190.0),
)


class RainEffect(WeatherEffect):
    """Rain: distance fog toward a grey haze, wet dark road, blur, falling streaks and drops on the lens."""

    kind = "rain"
    palette = RAIN_PALETTE
    haze_rgb: RGB = (168.0, 172.0, 180.0)
    haze_level = 150.0
    """Grey level the contrast loss pulls the image toward."""
    n_textures = 24

    def __init__(self, spec: WeatherSpec, camera: CameraSpec) -> None:
        super().__init__(spec, camera)
        k = self.intensity
        h, w = camera.height_px, camera.width_px
        self.visibility_m = 260.0 - 200.0 * k  # meteorological range shrinks with the rain rate
        depth = _ground_depth_m(camera)
        alpha_rows = np.clip(
            1.0 - np.exp(-np.where(np.isfinite(depth), depth, 1e9) / self.visibility_m), 0, 0.92
        )
        alpha = np.broadcast_to(alpha_rows[:, None, None], (h, w, 3))
        # Saturating cv2 arithmetic on uint8: img * (1 - a) + haze * a, the fog of the ground by its row.
        self._keep = np.rint(255.0 * (1.0 - alpha)).astype(np.uint8)
        self._haze = np.rint(alpha * np.array(self.haze_rgb)).astype(np.uint8)
        self.blur_sigma_px = 0.35 + 0.55 * k
        self.contrast = 1.0 - 0.35 * k
        # Streak textures: thin slanted bright lines, a pool of textures twice the image height precomputed
        # once; a frame picks one and a row offset (a contiguous window: rain falling), both from its Generator.
        tex_rng = np.random.default_rng(0x5EED)
        self._streaks = np.zeros((self.n_textures, 2 * h, w, 3), dtype=np.uint8)
        n_streaks = int(round(2 * (20 + 90 * k)))
        scale = w / 128.0
        for t in range(self.n_textures):
            layer = np.zeros((2 * h, w), dtype=np.uint8)
            for _ in range(n_streaks):
                x0 = tex_rng.uniform(-10, w + 10)
                y0 = tex_rng.uniform(-10, 2 * h)
                length = tex_rng.uniform(4, 14) * scale
                ang = math.radians(tex_rng.normal(100.0, 4.0))
                x1, y1 = x0 + length * math.cos(ang), y0 + length * math.sin(ang)
                val = int(tex_rng.uniform(25, 70) * (0.6 + 0.4 * k))
                cv2.line(
                    layer, (int(x0 * 16), int(y0 * 16)), (int(x1 * 16), int(y1 * 16)), val, 1, cv2.LINE_AA, 4
                )
            self._streaks[t] = layer[:, :, None]
        self.n_drops = int(round(1 + 6 * k))
        self.drop_period_frames = 15  # drops sit on the lens for a while (1.5 s at 10 Hz), then change
        self._drop_cache: dict[tuple[int, int, int], tuple[NDArray[np.uint8], NDArray[np.uint8]]] = {}

    def after_road(self, img: NDArray[np.uint8], side: int) -> None:
        cv2.multiply(img, self._keep, dst=img, scale=1.0 / 255.0)
        cv2.add(img, self._haze, dst=img)

    def vehicle_colours(
        self, rgb: NDArray[np.float64], depth_m: NDArray[np.float64], lateral_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        a = np.clip(1.0 - np.exp(-np.maximum(depth_m, 0.0) / self.visibility_m), 0.0, 0.92)[:, None, None]
        return (1.0 - a) * rgb * 0.85 + a * np.array(self.haze_rgb)  # 0.85: overcast light

    def post(
        self,
        img: NDArray[np.uint8],
        seed: int,
        frame: int,
        side: int,
        lights: list[tuple[float, float, float]],
    ) -> NDArray[np.uint8]:
        rng = np.random.default_rng((seed, frame, side))
        h = img.shape[0]
        out = cast(NDArray[np.uint8], cv2.GaussianBlur(img, (0, 0), self.blur_sigma_px))
        # Loss of contrast toward the haze level.
        out = cast(
            NDArray[np.uint8],
            cv2.addWeighted(out, self.contrast, out, 0.0, (1.0 - self.contrast) * self.haze_level),
        )
        idx, dy = int(rng.integers(self.n_textures)), int(rng.integers(h))
        cv2.add(out, self._streaks[idx, dy : dy + h], dst=out)
        if self.n_drops == 0:
            return out
        keep, drop = self._drop_masks(seed, frame // self.drop_period_frames, side, out.shape)
        # A drop refracts a blurred, upside-down view of the scene (slightly brighter: it gathers sky light).
        refr = cv2.GaussianBlur(np.ascontiguousarray(out[::-1]), (0, 0), 2.5)
        refr = cv2.convertScaleAbs(refr, alpha=1.03, beta=4.0)
        cv2.multiply(refr, drop, dst=refr, scale=1.0 / 255.0)
        cv2.multiply(out, keep, dst=out, scale=1.0 / 255.0)
        cv2.add(out, refr, dst=out)
        return out

    def _drop_masks(
        self, seed: int, period: int, side: int, shape: tuple[int, ...]
    ) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
        """(keep, drop) uint8 weights (sum 255) of the lens drops of one drop period; cached: they persist."""
        key = (seed, period, side)
        cached = self._drop_cache.get(key)
        if cached is not None:
            return cached
        h, w = shape[:2]
        mask = np.zeros((h, w), dtype=np.uint8)
        drop_rng = np.random.default_rng((seed, period, side, 1))
        scale = w / 128.0
        for _ in range(self.n_drops):
            cx, cy = drop_rng.uniform(0, w), drop_rng.uniform(0, h)
            r = drop_rng.uniform(2.0, 6.0) * scale
            cv2.circle(mask, (int(cx * 16), int(cy * 16)), int(r * 16), 255, -1, cv2.LINE_AA, 4)
        soft = cv2.GaussianBlur(mask, (0, 0), 1.0).astype(np.float64) * 0.85  # soft rim, 85 % opaque
        drop = np.repeat(np.rint(soft).astype(np.uint8)[:, :, None], 3, axis=2)
        keep = (255 - drop).astype(np.uint8)
        if len(self._drop_cache) >= 8:
            self._drop_cache.clear()
        self._drop_cache[key] = (keep, drop)
        return keep, drop


NIGHT_SKY = Palette(
    sky_top=(4.0, 6.0, 16.0),
    sky_horizon=(16.0, 18.0, 30.0),
    ground_near=CLEAR_PALETTE.ground_near,
    ground_far=CLEAR_PALETTE.ground_far,
    road=CLEAR_PALETTE.road,
    marking=CLEAR_PALETTE.marking,
)


class NightEffect(WeatherEffect):
    """Night: low ambient light, the ego's low-beam cone on the road, lit tail lights with glow, sensor noise."""

    kind = "night"
    lit_tail_lights = True
    palette = CLEAR_PALETTE  # the ground is lit by the light maps; the sky gets its own dark colours
    tail_light_rgb: RGB = (255.0, 60.0, 45.0)
    lead_light_rgb: RGB = (255.0, 70.0, 50.0)
    n_textures = 16
    lamp_offset_m = 0.7
    """Lateral offset of each headlight from the ego's centreline."""

    def __init__(self, spec: WeatherSpec, camera: CameraSpec) -> None:
        super().__init__(spec, camera)
        k = self.intensity
        h, w = camera.height_px, camera.width_px
        f = focal_px(camera)
        self.ambient = 0.45 * (1.0 - k) + 0.05 * k
        sky = build_background(camera, NIGHT_SKY)
        depth = _ground_depth_m(camera)
        cols = np.arange(w, dtype=np.float64) - camera.cx_px
        is_ground = np.isfinite(depth)
        maps = []
        backgrounds = []
        for side in (0, 1):
            shift = 0.5 * camera.baseline_m * (1.0 if side == 0 else -1.0)  # camera X -> rig X
            z = np.where(is_ground, depth, 1e9)[:, None] * np.ones((1, w))
            x_rig = cols[None, :] * z / f - shift
            gain = self.ambient + self._headlights(x_rig, z)
            gain = np.where(is_ground[:, None], gain, 1.0)
            g = np.clip(gain, 0.0, 1.0)[:, :, None] * np.ones((1, 1, 3))
            maps.append(np.rint(255.0 * g).astype(np.uint8))
            bg = self.background[side].copy()
            bg[~is_ground] = sky[~is_ground]
            backgrounds.append(bg)
        self._gain = (maps[0], maps[1])
        self.background = (backgrounds[0], backgrounds[1])
        self.noise_sigma = 2.0 + 6.0 * k
        # Zero-mean sensor noise as two saturating uint8 layers (add the positive part, subtract the negative
        # one), textures twice the image height: a frame takes a contiguous window of rows, no int16 round trip.
        tex_rng = np.random.default_rng(0x4E16)
        noise = np.clip(
            np.rint(tex_rng.normal(0.0, self.noise_sigma, (self.n_textures, 2 * h, w, 3))), -255, 255
        )
        self._noise_pos = np.maximum(noise, 0).astype(np.uint8)
        self._noise_neg = np.maximum(-noise, 0).astype(np.uint8)
        self.glow_sigma_px = 1.2 * w / 128.0

    def _headlights(self, x_rig: NDArray[np.float64], z: NDArray[np.float64]) -> NDArray[np.float64]:
        """Relative illuminance of the low beams on a point (rig X, Z), 1 at the bright centre of the cone."""
        total = np.zeros_like(z)
        for lamp in (-self.lamp_offset_m, self.lamp_offset_m):
            ang = np.arctan2(x_rig - lamp, np.maximum(z, 0.1))
            cone = np.exp(-((ang / 0.32) ** 2))
            falloff = 1.0 / (1.0 + (np.maximum(z, 0.0) / 22.0) ** 2)
            near_dark = 1.0 - np.exp(-((np.maximum(z, 0.0) / 3.0) ** 2))  # the bonnet hides the lamps' foot
            total += 0.6 * cone * falloff * near_dark
        return total

    def after_road(self, img: NDArray[np.uint8], side: int) -> None:
        cv2.multiply(img, self._gain[side], dst=img, scale=1.0 / 255.0)

    def vehicle_colours(
        self, rgb: NDArray[np.float64], depth_m: NDArray[np.float64], lateral_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        gain = self.ambient + self._headlights(lateral_m, depth_m)
        return rgb * np.clip(gain, 0.0, 1.0)[:, None, None]

    def post(
        self,
        img: NDArray[np.uint8],
        seed: int,
        frame: int,
        side: int,
        lights: list[tuple[float, float, float]],
    ) -> NDArray[np.uint8]:
        rng = np.random.default_rng((seed, frame, side))
        h, w = img.shape[:2]
        if lights:
            glow = np.zeros_like(img)
            for u, v, r in lights:
                rad = 0.5 + 1.4 * r
                cv2.circle(glow, (int(u * 16), int(v * 16)), int(rad * 16), (110, 18, 12), -1, cv2.LINE_AA, 4)
            glow = cast(NDArray[np.uint8], cv2.GaussianBlur(glow, (0, 0), self.glow_sigma_px))
            cv2.add(img, glow, dst=img)
        idx, dy = int(rng.integers(self.n_textures)), int(rng.integers(h))
        cv2.add(img, self._noise_pos[idx, dy : dy + h], dst=img)
        cv2.subtract(img, self._noise_neg[idx, dy : dy + h], dst=img)
        return img


class _DarkRain(RainEffect):
    """Rain's fog, blur and streaks under a night sky: the haze is dark, not grey."""

    haze_rgb: RGB = (26.0, 28.0, 36.0)
    haze_level = 30.0


class RainNightEffect(NightEffect):
    """Rain at night: the night's lighting, then rain's fog, blur, streaks and drops, then glow and noise."""

    kind = "rain_night"

    def __init__(self, spec: WeatherSpec, camera: CameraSpec) -> None:
        super().__init__(spec, camera)
        self._rain = _DarkRain(spec, camera)

    def after_road(self, img: NDArray[np.uint8], side: int) -> None:
        super().after_road(img, side)
        self._rain.after_road(img, side)

    def vehicle_colours(
        self, rgb: NDArray[np.float64], depth_m: NDArray[np.float64], lateral_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        return self._rain.vehicle_colours(
            super().vehicle_colours(rgb, depth_m, lateral_m), depth_m, lateral_m
        )

    def post(
        self,
        img: NDArray[np.uint8],
        seed: int,
        frame: int,
        side: int,
        lights: list[tuple[float, float, float]],
    ) -> NDArray[np.uint8]:
        wet = self._rain.post(img, seed, frame, side, [])
        return super().post(np.ascontiguousarray(wet), seed, frame, side, lights)


class FogEffect(WeatherEffect):
    """Fog in daylight: everything fades toward a bright grey with distance (visibility 300 m at intensity 0 down
    to 30 m at 1), the sky is the fog itself, a slight loss of contrast; no streaks, no noise, deterministic.

    Added for the OOD monitor's targets (issue 9): a condition outside the training families of both shipped
    ensembles (neither is trained on fog)."""

    kind = "fog"
    fog_rgb: RGB = (206.0, 209.0, 213.0)

    def __init__(self, spec: WeatherSpec, camera: CameraSpec) -> None:
        super().__init__(spec, camera)
        k = self.intensity
        h, w = camera.height_px, camera.width_px
        self.visibility_m = 300.0 - 270.0 * k
        depth = _ground_depth_m(camera)
        # extinction 3 / visibility (Koschmieder: 5 % contrast left at the visibility); the sky is all fog
        alpha_rows = np.where(
            np.isfinite(depth),
            1.0 - np.exp(-3.0 * np.where(np.isfinite(depth), depth, 0.0) / self.visibility_m),
            0.97,
        )
        alpha = np.broadcast_to(np.clip(alpha_rows, 0.0, 0.97)[:, None, None], (h, w, 3))
        self._keep = np.rint(255.0 * (1.0 - alpha)).astype(np.uint8)
        self._fog = np.rint(alpha * np.array(self.fog_rgb)).astype(np.uint8)
        bg = self.background[0].copy()
        self._apply(bg)
        self.background = (bg, bg)
        self.contrast = 1.0 - 0.25 * k

    def _apply(self, img: NDArray[np.uint8]) -> None:
        cv2.multiply(img, self._keep, dst=img, scale=1.0 / 255.0)
        cv2.add(img, self._fog, dst=img)

    def after_road(self, img: NDArray[np.uint8], side: int) -> None:
        self._apply(img)

    def vehicle_colours(
        self, rgb: NDArray[np.float64], depth_m: NDArray[np.float64], lateral_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        a = np.clip(1.0 - np.exp(-3.0 * np.maximum(depth_m, 0.0) / self.visibility_m), 0.0, 0.97)[
            :, None, None
        ]
        return (1.0 - a) * rgb + a * np.array(self.fog_rgb)

    def post(
        self,
        img: NDArray[np.uint8],
        seed: int,
        frame: int,
        side: int,
        lights: list[tuple[float, float, float]],
    ) -> NDArray[np.uint8]:
        return cast(
            NDArray[np.uint8], cv2.addWeighted(img, self.contrast, img, 0.0, (1.0 - self.contrast) * 200.0)
        )


class GlareEffect(WeatherEffect):
    """A low sun ahead, just above the horizon and right of the road: veiling glare (the whole image washes out
    toward white), a bloom around the sun, a horizontal flare streak through it and two faint ghosts on the line
    from the sun through the image centre; vehicles seen against the sun are darker (backlit). The sun is at
    infinity, so it sits at the same pixel in both cameras (no disparity). Intensity 0 is a hazy sun, 1 a
    blinding one. Deterministic, no noise.

    A condition outside the training families of both shipped ensembles (like fog): a second unseen effect for
    the OOD monitor's targets (issue 9)."""

    kind = "glare"
    sun_rgb: RGB = (255.0, 246.0, 224.0)

    def __init__(self, spec: WeatherSpec, camera: CameraSpec) -> None:
        super().__init__(spec, camera)
        k = self.intensity
        h, w = camera.height_px, camera.width_px
        # the sun: 70 % of the way across, a tenth of the height above the horizon row
        su, sv = 0.7 * (w - 1), camera.cy_px - 0.1 * h
        uu, vv = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        d2 = (uu - su) ** 2 + (vv - sv) ** 2
        halo = (0.2 + 0.6 * k) * np.exp(-d2 / ((0.18 + 0.12 * k) * w) ** 2)  # widens and brightens with k
        disc = 0.95 * np.exp(-d2 / (0.03 * w) ** 2)
        bloom = halo + disc
        streak = (
            (0.1 + 0.3 * k)
            * np.exp(-(((vv - sv) / (0.025 * h + 0.5)) ** 2))
            * np.exp(-np.abs(uu - su) / (0.6 * w))
        )
        ghosts = np.zeros_like(uu)
        cu, cv = (w - 1) / 2.0, camera.cy_px
        for t, radius, gain in (
            (1.5, 0.06 * w, 0.12),
            (2.2, 0.1 * w, 0.08),
        ):  # along sun -> centre and beyond
            gu, gv = su + t * (cu - su), sv + t * (cv - sv)
            ghosts += gain * (0.5 + k) * np.exp(-((uu - gu) ** 2 + (vv - gv) ** 2) / radius**2)
        light = np.clip(bloom + streak + ghosts, 0.0, 1.0)[..., None] * np.array(self.sun_rgb)
        self._light = np.rint(np.clip(light, 0.0, 255.0)).astype(np.uint8)
        self._keep = 1.0 - (0.1 + 0.3 * k)  # veiling glare: the scene keeps this share of its contrast
        self._veil = (1.0 - self._keep) * 235.0
        self.backlit = 1.0 - (0.1 + 0.35 * k)

    def vehicle_colours(
        self, rgb: NDArray[np.float64], depth_m: NDArray[np.float64], lateral_m: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        return rgb * self.backlit

    def post(
        self,
        img: NDArray[np.uint8],
        seed: int,
        frame: int,
        side: int,
        lights: list[tuple[float, float, float]],
    ) -> NDArray[np.uint8]:
        veiled = cv2.addWeighted(img, self._keep, img, 0.0, self._veil)
        return cast(NDArray[np.uint8], cv2.add(veiled, self._light))


EFFECTS.register("clear", WeatherEffect, summary="daylight, dry: no effect", default=True)
EFFECTS.register(
    "rain", RainEffect, summary="streaks, blur, contrast loss and drops on the lens; intensity 0-1"
)
EFFECTS.register(
    "night", NightEffect, summary="dusk (0) to a dark road lit by the headlights (1), sensor noise"
)
EFFECTS.register(
    "rain_night", RainNightEffect, summary="rain at night: both at the same intensity, under a dark haze"
)
EFFECTS.register(
    "fog", FogEffect, summary="daylight fog: visibility 300 m (0) down to 30 m (1), the sky is fog; no noise"
)
EFFECTS.register(
    "glare",
    GlareEffect,
    summary="a low sun ahead: veiling glare, bloom, a flare streak and ghosts; hazy (0) to blinding (1); no noise",
)
WEATHER_KINDS = EFFECTS.names()
"""Kinds registered at import (kept for callers; new code reads EFFECTS)."""


def make_effect(spec: WeatherSpec, camera: CameraSpec) -> WeatherEffect:
    """The registered effect object for a weather spec; an unknown kind lists the valid ones."""
    return EFFECTS.get(spec.kind)(spec, camera)
