"""Scenario files: TOML -> typed, validated, frozen dataclasses, refused with a clear message before SUMO starts.

Every error is a :class:`ScenarioError` worded ``"<file>: <dotted.key> <what is wrong> (got <value>)"``. Paths in a
file resolve relative to that file. :func:`dump_scenario` writes the resolved scenario (absolute paths, every default
filled) and ``load_scenario(dump) == scenario``. The network is read with the standard library's XML parser (no
SUMO needed) so that edges, lanes and start positions are checked up front; the same :class:`NetInfo` gives the
session its route coordinates.

    >>> s = load_scenario("sumo_scenarios/paper_experiment.toml")   # doctest: +SKIP
    >>> s.with_overrides(controller="nominal", seed=3).controller.name   # doctest: +SKIP
    'nominal'
"""

from __future__ import annotations

import csv
import dataclasses
import math
import re
import sys
import typing
import xml.etree.ElementTree as ET
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - python 3.10 ships no tomllib
    import tomli as tomllib

from cosim.schema import REQUIRED, setting

if typing.TYPE_CHECKING:
    from cosim.render import CameraSpec, WeatherSpec
    from perception.registry import Registry

NONE_STR = "none"
"""How a scenario file switches an optional setting off (TOML has no null), e.g. alpha_floor = "none"."""
LEAD_BEHAVIOURS = ("profile", "krauss", "eidm", "traffic")
TRAFFIC_MODELS = ("krauss", "eidm", "idm")
TRAFFIC_PLACEMENTS = ("random", "even")
LANE_CHANGE_STYLES = ("default", "off", "eager")

VEHICLE_LENGTH_M = 4.9
"""Length of the egos, the lead and background cars (a mid-size sedan, like the paper's Lincoln MKZ)."""
VEHICLE_WIDTH_M = 1.9
"""Width of the same car, m. One car model for SUMO's vTypes and the lead of the perception training data
(cosim.dataset), so the lead the camera sees in closed loop is the lead the ensemble was trained on."""
VEHICLE_HEIGHT_M = 1.5
"""Height of the same car, m."""
TRUCK_LENGTH_M = 12.0
TRUCK_WIDTH_M = 2.5
TRUCK_HEIGHT_M = 3.4
MAX_PLAUSIBLE_SPEED_MPS = 70.0
"""Upper bound for any speed in a file (250 km/h): catches km/h typed as m/s."""


def controllers() -> Registry[Any]:
    """The controller registry (`control.CONTROLLERS`, with SUMO's ``sumo_acc`` registered by cosim.controllers)."""
    from cosim.controllers import CONTROLLERS

    return CONTROLLERS


def providers() -> Registry[Any]:
    """The perception provider registry (`cosim.providers.PROVIDERS`)."""
    from cosim.providers import PROVIDERS

    return PROVIDERS


def weather_kinds() -> tuple[str, ...]:
    """Registered weather effects (`cosim.render.weather.EFFECTS`)."""
    from cosim.render.weather import EFFECTS

    return EFFECTS.names()


def _takes_alpha(name: str) -> bool:
    return "alpha" in controllers().entry(name).meta.get("options", ())


class ScenarioError(ValueError):
    """A scenario file is invalid; the message names the file and the dotted key."""


# ----------------------------------------------------------------------------------------------------------------
# Network: the few facts the parser and the session need, read without SUMO
# ----------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EdgeInfo:
    id: str
    lanes: int
    length_m: float
    """Length of lane 0 (SUMO keeps the lanes of a straight or centred edge equally long)."""
    speed_mps: float = math.inf
    """Speed limit of lane 0."""


@dataclass(frozen=True)
class NetInfo:
    """Edges and straight-through connections of a .net.xml (internal edges excluded)."""

    path: Path
    edges: Mapping[str, EdgeInfo]
    successors: Mapping[str, tuple[str, ...]]
    via_length_m: Mapping[tuple[str, str], float]
    """Length of the junction-internal lane between two consecutive edges (0 if none)."""

    def default_route(self) -> tuple[str, ...]:
        """The chain of edges from a source edge (no predecessor), or around the loop when every edge has one."""
        preds = {e for succ in self.successors.values() for e in succ}
        sources = sorted(e for e in self.edges if e not in preds)
        start = sources[0] if sources else sorted(self.edges)[0]
        route = [start]
        while True:
            nxt = sorted(self.successors.get(route[-1], ()))
            if not nxt or nxt[0] == start or nxt[0] in route:
                return tuple(route)
            route.append(nxt[0])

    def is_loop(self, route: Sequence[str]) -> bool:
        return route[0] in self.successors.get(route[-1], ())

    def route_length_m(self, route: Sequence[str]) -> float:
        """Length along the route, including junction-internal lanes (and the closing one of a loop)."""
        total = sum(self.edges[e].length_m for e in route)
        total += sum(self.via_length_m.get((a, b), 0.0) for a, b in zip(route[:-1], route[1:]))
        if self.is_loop(route):
            total += self.via_length_m.get((route[-1], route[0]), 0.0)
        return total

    def locate(self, route: Sequence[str], s_m: float) -> tuple[int, float]:
        """Route coordinate (m from the start of the first edge) -> (index of the edge in route, position on it).

        A position inside a junction is moved to the start of the next edge (they are centimetres long here).
        """
        start = 0.0
        for i, e in enumerate(route):
            length = self.edges[e].length_m
            if s_m < start + length or i == len(route) - 1:
                return i, min(max(s_m - start, 0.0), length)
            via = self.via_length_m.get((e, route[i + 1]), 0.0)
            if s_m < start + length + via:
                return i + 1, 0.0
            start += length + via
        raise ValueError(f"route position {s_m} m beyond the route")  # pragma: no cover - loop always returns


@lru_cache(maxsize=16)
def read_net(path: Path) -> NetInfo:
    """Parse a SUMO .net.xml (standard-library XML: no SUMO needed before validation)."""
    root = ET.parse(path).getroot()
    edges: dict[str, EdgeInfo] = {}
    lane_length: dict[str, float] = {}
    for e in root.iter("edge"):
        lanes = e.findall("lane")
        for ln in lanes:
            lane_length[ln.get("id", "")] = float(ln.get("length", "0"))
        if e.get("function") == "internal":
            continue
        edges[e.get("id", "")] = EdgeInfo(
            e.get("id", ""),
            len(lanes),
            float(lanes[0].get("length", "0")),
            float(lanes[0].get("speed", "inf")),
        )
    succ: dict[str, set[str]] = {}
    via: dict[tuple[str, str], float] = {}
    for c in root.iter("connection"):
        a, b = c.get("from", ""), c.get("to", "")
        if a in edges and b in edges:
            succ.setdefault(a, set()).add(b)
            v = c.get("via")
            if v is not None:
                via[(a, b)] = max(via.get((a, b), 0.0), lane_length.get(v, 0.0))
    return NetInfo(
        path=path,
        edges=edges,
        successors={k: tuple(sorted(v)) for k, v in succ.items()},
        via_length_m=via,
    )


# ----------------------------------------------------------------------------------------------------------------
# The scenario dataclasses
# ----------------------------------------------------------------------------------------------------------------


S = setting  # the schema's one source: each field's doc, default and bounds (cosim.schema)
V_MAX = MAX_PLAUSIBLE_SPEED_MPS
SEED_MAX = 2**31 - 1
"""The largest scenario seed (SUMO's --seed is a signed 32-bit integer)."""


@dataclass(frozen=True, kw_only=True)
class EgoSpec:
    """One equipped (camera + MPC) vehicle and its start state (``[[ego]]``)."""

    id: str = S(REQUIRED, "vehicle id (SUMO's rules: no spaces, commas, ...)", default_doc="`ego<i>`")
    lane: int = S(0, "lane index on its start edge (0 = rightmost)", ge=0)
    speed_mps: float = S(15.0, "start speed (m/s)", ge=0.0, le=V_MAX)
    gap_m: float | None = S(
        None,
        "start bumper-to-bumper headway to the vehicle ahead (the lead for ego[0], else the previous ego) (m)",
        ge=0.0,
        default_doc="20 (unless position_m)",
    )
    position_m: float | None = S(
        None,
        "alternative: front-bumper route coordinate (m); required when lead.behaviour = 'traffic'",
        default_doc="none",
    )


@dataclass(frozen=True, kw_only=True)
class LeadSpec:
    """The vehicle ego[0] follows, and how it drives (``[lead]``)."""

    id: str = S("lead", "vehicle id")
    behaviour: str = S(
        "profile",
        "profile: scripted speed (SUMO checks off); krauss / eidm: car-following with driver imperfection; "
        "traffic: no dedicated lead, ego[0] follows whoever is ahead",
        choices=LEAD_BEHAVIOURS,
    )
    start_position_m: float = S(100.0, "front-bumper route coordinate at t = 0 (m)")
    lane: int | None = S(None, "lane index", ge=0, default_doc="ego[0]'s lane")
    speed_mps: float = S(
        15.0, "start speed (m/s)", ge=0.0, le=V_MAX, default_doc="15 (profile: its speed at 0)"
    )
    profile: tuple[tuple[float, float], ...] | None = S(
        None, "list of `[t_s, v_mps]`: piecewise-linear speed, held after the last knot", default_doc="none"
    )
    profile_file: Path | None = S(
        None, "CSV `t_s,v_mps` (header allowed), alternative to profile", default_doc="none"
    )
    sigma: float = S(0.0, "Krauss sigma; for EIDM it scales the estimation / driving errors", ge=0.0, le=1.0)
    desired_speed_mps: float | None = S(
        None, "krauss / eidm: the speed the lead wants (m/s)", gt=0.0, le=V_MAX, default_doc="speed_mps"
    )
    max_decel_mps2: float | None = S(
        None,
        "profile: cap on the scripted deceleration; krauss / eidm: the type's decel (m/s^2)",
        gt=0.0,
        le=15.0,
        default_doc="none / 4.5",
    )
    max_accel_mps2: float | None = S(
        None,
        "profile: cap on the scripted acceleration; krauss / eidm: the type's accel (m/s^2)",
        gt=0.0,
        le=15.0,
        default_doc="none / 2.6",
    )
    manoeuvre: Any = S(
        None,
        "`[lead.manoeuvre]`: a parametric scripted speed (`cosim.manoeuvres`), alternative to profile",
        default_doc="none",
    )

    def speed_profile(self, until_s: float = 3600.0) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """(t_s, v_mps) knots of a profile lead, from profile, profile_file or manoeuvre (compiled up to at least
        ``until_s``: a periodic manoeuvre has no last knot)."""
        if self.manoeuvre is not None:
            return self.manoeuvre.profile(self.speed_mps, until_s)
        if self.profile is not None:
            return tuple(p[0] for p in self.profile), tuple(p[1] for p in self.profile)
        if self.profile_file is not None:
            return _read_profile_csv(self.profile_file)
        return (0.0,), (self.speed_mps,)


@dataclass(frozen=True, kw_only=True)
class CutInSpec:
    """A background vehicle that starts beside the gap between an ego and its leader and is forced into it."""

    vehicle: str = S("cutter", "vehicle id of the cutter")
    at_s: float = S(5.0, "time of the forced lane change (s)", ge=0.0)
    ego: str = S("", "the ego whose gap is cut into", default_doc="ego[0]")
    from_lane: int = S(1, "the cutter's start lane", ge=0)
    ahead_m: float = S(10.0, "from the ego's front to the cutter's rear at t = 0 (m)", ge=0.0)
    speed_mps: float | None = S(
        None,
        "the cutter holds this speed (SUMO's safe following still applies) (m/s)",
        ge=0.0,
        le=V_MAX,
        default_doc="the ego's",
    )


@dataclass(frozen=True, kw_only=True)
class TrafficSpec:
    """Background vehicles, placed reproducibly from the scenario seed before SUMO starts (``[traffic]``)."""

    vehicles: int = S(0, "how many", ge=0, le=5000)
    lanes: tuple[int, ...] | None = S(
        None, "list of lane indices used (round-robin)", default_doc="all lanes"
    )
    region_m: tuple[float, float] | None = S(
        None,
        "`[from, to]` route coordinates of the placement (m)",
        default_doc="the loop or 0 .. lead + 400 m",
    )
    placement: str = S(
        "random", "uniform with min_gap_m, or equally spaced (ring density)", choices=TRAFFIC_PLACEMENTS
    )
    min_gap_m: float = S(6.0, "least bumper-to-bumper spacing at t = 0 (m)", ge=0.0)
    speed_mps: float = S(
        15.0, "start speeds, uniform in speed_mps +- speed_spread_mps (m/s)", ge=0.0, le=V_MAX
    )
    speed_spread_mps: float = S(2.0, "spread of the start speeds (m/s)", ge=0.0)
    model: str = S("krauss", "car-following model", choices=TRAFFIC_MODELS)
    sigma: float = S(0.5, "driver imperfection", ge=0.0, le=1.0)
    tau_s: float = S(1.0, "desired time headway of the car-following model (s)", gt=0.0, le=10.0)
    speed_factor: float = S(1.0, "mean desired speed as a fraction of the limit", gt=0.0, le=3.0)
    speed_factor_dev: float = S(0.1, "spread of the speed factor", ge=0.0, le=1.0)
    lane_change: str = S("default", "lane-change eagerness", choices=LANE_CHANGE_STYLES)
    lane_change_duration_s: float = S(
        0.0, "> 0: continuous lane changes of this duration, all vehicles (s)", ge=0.0, le=20.0
    )
    truck_fraction: float = S(0.0, "share of 12 m trucks among the cars", ge=0.0, le=1.0)
    keep_clear: bool = S(True, "nothing starts between the last ego and the lead")
    accel_mps2: float = S(2.6, "acceleration of the car-following model (m/s^2)", gt=0.0, le=15.0)
    decel_mps2: float = S(4.5, "deceleration of the car-following model (m/s^2)", gt=0.0, le=15.0)
    min_speed_mps: float = S(0.0, "minimum speed (m/s)", ge=0.0, le=V_MAX)
    equipped_fraction: float = S(
        0.0,
        "share of the background vehicles that are equipped egos (camera + the scenario's controller); the count "
        "is rounded and taken from the cars only (trucks stay background: with truck_fraction > 0 a share above "
        "the cars' is capped at every car)",
        ge=0.0,
        le=1.0,
    )
    reaction_time_s: float = S(
        0.0,
        "drivers' reaction time (SUMO's action step, rounded to steps) (s); > 0 runs the whole simulation with "
        "ballistic position updates, which SUMO requires for action steps (ego speeds still change by a dt)",
        ge=0.0,
        le=5.0,
    )
    cut_in: CutInSpec | None = S(
        None, "`[traffic.cut_in]`: a car forced into an ego's gap", default_doc="none"
    )


@dataclass(frozen=True, kw_only=True)
class PerceptionSpec:
    """How the egos perceive the lead (``[perception]``)."""

    provider: str = S(
        REQUIRED,
        "perception provider (`cosim.providers.PROVIDERS`)",
        choices=lambda: providers().names(),
        default_doc="the registry's default",
    )
    lag_s: float = S(
        1.0,
        "frames this far apart (the nearest whole number of steps) give the relative-speed interval (Prop. 2) (s); "
        "read by box = `two_frame` and `two_frame_lead` only (`cosim run` notes a value other than the default with "
        "the `windowed` box, which does not read it)",
        gt=0.0,
        le=10.0,
    )
    model: str | Path | None = S(
        None,
        "a shipped ensemble by name (`perception.models.MODELS`) or an ensemble folder (`cosim train`'s OUT/weights)",
        default_doc="the registry's default",
    )
    backend: str = S(
        "auto",
        "ensemble inference: `auto` (ONNX Runtime fp32 below 8 egos, OpenVINO bf16 from 8 egos on; fp32 on CPUs "
        "without native bf16), `onnx` (ONNX Runtime fp32), `openvino` (OpenVINO bf16, or fp32 likewise), all exported from the weights at first use and "
        "cached, or eager `torch`; docs/ood.md",
        choices=("auto", "onnx", "openvino", "torch"),
    )
    noisy: dict[str, Any] = field(
        default_factory=dict,
        metadata={"doc": "`[perception.noisy]`: `perception.synthetic.HeteroscedasticErrorModel` fields"},
    )
    """Every field of the noisy provider's error model (the file's values over the defaults)."""
    box: str = S(
        "windowed",
        "state box of the noisy and ensemble providers: `windowed` (least-squares relative speed over "
        "box_settings.window_s, calibrated, with the lead-acceleration margin), `two_frame_lead` (Prop. 2 from frames "
        "lag_s apart plus the margin) or `two_frame` (the paper's Prop. 2 box exactly); docs/lead_aware_box.md",
        choices=("windowed", "two_frame_lead", "two_frame"),
    )
    box_settings: dict[str, Any] = field(
        default_factory=dict,
        metadata={
            "doc": "`[perception.box_settings]`: `perception.relative_speed.BoxSettings` fields (refused with box = "
            "`two_frame`, which reads none; `window_s` refused with `two_frame_lead`, whose window is lag_s)"
        },
    )
    """Every field of the lead-aware box's settings (the file's values over the defaults)."""

    @property
    def model_dir(self) -> Path:
        """The ensemble folder of `model`."""
        from perception.models import model_dir

        return model_dir(self.model)


@dataclass(frozen=True, kw_only=True)
class ControllerSpec:
    """The egos' controller (``[controller]``)."""

    name: str = S(
        REQUIRED,
        "controller (`control.CONTROLLERS`)",
        choices=lambda: controllers().names(),
        default_doc="the registry's default",
    )
    alpha: float | None = S(
        None,
        "miscoverage of a controller that takes one (fixed_alpha_tube: required)",
        gt=0.0,
        lt=1.0,
        default_doc="none",
    )
    settings: dict[str, Any] = field(
        default_factory=dict,
        metadata={
            "doc": "`[controller.settings]`: the controller's settings fields (`control.settings_class(name)`: "
            "`control.MPCSettings`, `control.SafeTubeSettings` for safe_tube; every field, resolved)"
        },
    )
    """The controller's settings fields (`control.settings_class(name)`), every field: the file's
    [controller.settings] over that class's defaults."""


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """A scenario file, resolved (the top-level keys)."""

    name: str = S(REQUIRED, "names the run folder: a plain file name", default_doc="file stem")
    description: str = S("", "one line, shown by `cosim scenarios`")
    path: Path = field(compare=False, metadata={"key": False})
    """The file it was read from (not part of equality: a dumped copy elsewhere is the same scenario)."""
    duration_s: float = S(
        30.0, "episode length (s): a whole number of steps, at least one", gt=0.0, le=24 * 3600.0
    )
    step_s: float = S(0.1, "SUMO step = control period (s); a whole number of milliseconds", gt=0.0, le=1.0)
    seed: int = S(0, "SUMO's `--seed` and the background-traffic placement", ge=0, le=SEED_MAX)
    network: Path = S(REQUIRED, "`.net.xml`; must exist", default_doc="required")
    routes: Path | None = S(
        None,
        "an extra `.rou.xml` (e.g. more traffic); must be valid route XML whose vTypes SUMO accepts",
        default_doc="none",
    )
    route: tuple[str, ...] = S(
        REQUIRED,
        "list of edge ids everyone drives; each must exist and follow the previous (a loop is driven round)",
        default_doc="the network's edge chain",
    )
    road_speed_limit_mps: float | None = S(
        None, "sets every route edge's speed limit (m/s)", gt=0.0, le=V_MAX, default_doc="the network's"
    )
    egos: tuple[EgoSpec, ...] = field(metadata={"key": "ego"})
    lead: LeadSpec
    traffic: TrafficSpec
    weather: WeatherSpec
    camera: CameraSpec
    perception: PerceptionSpec
    controller: ControllerSpec

    @property
    def steps(self) -> int:
        return int(round(self.duration_s / self.step_s))

    @property
    def ego_ids(self) -> tuple[str, ...]:
        return tuple(e.id for e in self.egos)

    @property
    def net(self) -> NetInfo:
        return read_net(self.network)

    def placements(self) -> dict[str, tuple[float, int]]:
        """Front-bumper route coordinate (m) and lane of the lead (unless behaviour=traffic) and every ego."""
        return _placements(self, str(self.path))

    def with_overrides(
        self,
        *,
        controller: str | None = None,
        perception: str | None = None,
        weather: str | None = None,
        seed: int | None = None,
        where: str | None = None,
        cli: bool = False,
        keep_settings: Collection[str] = (),
    ) -> Scenario:
        """A copy with the CLI's overrides applied (names validated like the file's). ``where`` names the source
        in errors (default ``override``); ``cli``: the overrides are `cosim run`'s options, and errors name them
        (``--seed must be ...``; a file setting refused by the new controller: ``<file> with --controller X``).
        ``keep_settings``: controller.settings keys that stand across a controller switch (a study's axis values;
        otherwise a value equal to the old controller's default gives way to the new one's)."""
        s = self
        where = (str(self.path) if cli else "override") if where is None else where
        if controller is not None:
            _check_choice(where, "controller.name", controller, controllers().names())
            if _takes_alpha(controller) and s.controller.alpha is None:
                s = dataclasses.replace(
                    s, controller=dataclasses.replace(s.controller, name=controller, alpha=0.1)
                )
            else:
                s = dataclasses.replace(s, controller=dataclasses.replace(s.controller, name=controller))
            if controller != self.controller.name:
                switched = f"{where} with {'--controller ' if cli else 'controller '}{controller}"
                s = dataclasses.replace(
                    s, controller=_resettle(self.controller, s.controller, switched, keep_settings)
                )
        if perception is not None:
            _check_choice(where, "perception.provider", perception, providers().names())
            s = dataclasses.replace(s, perception=dataclasses.replace(s.perception, provider=perception))
        if weather is not None:
            _check_choice(where, "weather.kind", weather, weather_kinds())
            w = dataclasses.replace(s.weather, kind=weather)
            if weather not in ("clear", s.weather.kind) and getattr(w, "intensity", 1.0) == 0.0:
                w = dataclasses.replace(w, intensity=0.7)  # "rain at zero intensity" is clear weather
            s = dataclasses.replace(s, weather=w)
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= SEED_MAX:
                # above SEED_MAX SUMO itself refused --seed after the run folder was made (exit 1)
                what = f"must be an integer in [0, {SEED_MAX}] (got {_fmt(seed)})"
                raise ScenarioError(f"--seed {what}" if cli else f"{where}: seed {what}")
            s = dataclasses.replace(s, seed=seed)
        if s is not self:
            # the provider or controller may have changed; a study's or the CLI's errors name their source
            _check_models(s, str(self.path) if where == "override" else where)
        return s


# ----------------------------------------------------------------------------------------------------------------
# Reading
# ----------------------------------------------------------------------------------------------------------------

_MISSING: Any = object()


def _fmt(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, Path):
        return repr(str(value))
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return str(value)


def _check_choice(where: str, key: str, value: object, choices: Sequence[str]) -> None:
    if value not in choices:
        raise ScenarioError(f"{where}: {key} must be one of {', '.join(choices)} (got {_fmt(value)})")


class _Table:
    """A TOML table being read: typed getters that name the dotted key, and unknown-key detection."""

    def __init__(self, where: str, data: Mapping[str, Any], prefix: str = "") -> None:
        self.where = where
        self.data = data
        self.prefix = prefix
        self.used: set[str] = set()

    def key(self, k: str) -> str:
        return f"{self.prefix}.{k}" if self.prefix else k

    def fail(self, k: str, what: str, value: object) -> ScenarioError:
        return ScenarioError(f"{self.where}: {self.key(k)} {what} (got {_fmt(value)})")

    def check_unknown(self, valid: Sequence[str]) -> None:
        for k in self.data:
            if k not in valid:
                name = self.key(k)
                raise ScenarioError(f"{self.where}: unknown key '{name}' (valid: {', '.join(valid)})")

    def raw(self, k: str, default: Any) -> Any:
        self.used.add(k)
        if k in self.data:
            return self.data[k]
        if default is _MISSING:
            raise ScenarioError(f"{self.where}: {self.key(k)} is required")
        return default

    def number(
        self,
        k: str,
        default: Any = _MISSING,
        *,
        ge: float | None = None,
        gt: float | None = None,
        le: float | None = None,
        lt: float | None = None,
    ) -> Any:
        v = self.raw(k, default)
        if v is None:
            return None
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise self.fail(k, "must be a number", v)
        v = float(v)
        if math.isnan(v):
            raise self.fail(k, "must not be nan", v)
        _bounds(self, k, v, ge, gt, le, lt)
        return v

    def integer(
        self, k: str, default: Any = _MISSING, *, ge: int | None = None, le: int | None = None
    ) -> Any:
        v = self.raw(k, default)
        if v is None:
            return None
        if isinstance(v, bool) or not isinstance(v, int):
            if isinstance(v, float):  # 2.0 would show as "got 2": say what is wrong with it
                raise ScenarioError(
                    f"{self.where}: {self.key(k)} must be an integer, not a float (got {v!r})"
                )
            raise self.fail(k, "must be an integer", v)
        _bounds(self, k, v, ge, None, le, None)
        return v

    def string(self, k: str, default: Any = _MISSING, choices: Sequence[str] | None = None) -> Any:
        v = self.raw(k, default)
        if v is None:
            return None
        if not isinstance(v, str):
            raise self.fail(k, "must be a string", v)
        if choices is not None and v not in choices:
            raise self.fail(k, f"must be one of {', '.join(choices)}", v)
        return v

    def boolean(self, k: str, default: Any = _MISSING) -> Any:
        v = self.raw(k, default)
        if not isinstance(v, bool):
            raise self.fail(k, "must be true or false", v)
        return v

    def path(self, k: str, base: Path, default: Any = None, must_exist: bool = True) -> Path | None:
        v = self.string(k, default)
        if v is None:
            return None
        p = Path(v).expanduser()
        p = (p if p.is_absolute() else base / p).resolve()
        if must_exist and not p.exists():
            raise self.fail(k, "file does not exist", str(p))
        return p

    def table(self, k: str) -> _Table:
        v = self.raw(k, {})
        if not isinstance(v, Mapping):
            raise self.fail(k, "must be a table", v)
        return _Table(self.where, v, self.key(k))


def _bounds(
    t: _Table, k: str, v: float, ge: float | None, gt: float | None, le: float | None, lt: float | None
) -> None:
    shown: object = int(v) if float(v).is_integer() and abs(v) < 1e15 else v
    if ge is not None and v < ge:
        raise t.fail(k, f"must be >= {ge:g}", shown)
    if gt is not None and v <= gt:
        raise t.fail(k, f"must be > {gt:g}", shown)
    if le is not None and v > le:
        raise t.fail(k, f"must be <= {le:g}", shown)
    if lt is not None and v >= lt:
        raise t.fail(k, f"must be < {lt:g}", shown)


def _read_profile_csv(path: Path) -> tuple[tuple[float, ...], tuple[float, ...]]:
    ts: list[float] = []
    vs: list[float] = []
    # utf-8-sig: a spreadsheet's byte-order mark made the first row unreadable, and it was skipped as a header
    with open(path, newline="", encoding="utf-8-sig") as f:
        for row in csv.reader(f):
            if not row or row[0].lstrip().startswith("#"):
                continue
            try:
                t, v = float(row[0]), float(row[1])
            except (ValueError, IndexError):
                if not ts and not _is_float(row[0]):  # a header line (a number first is a bad first row)
                    continue
                raise ValueError(f"bad row {row!r}") from None
            ts.append(t)
            vs.append(v)
    return tuple(ts), tuple(vs)


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _interp_first(ts: Sequence[float], vs: Sequence[float]) -> float:
    """The profile's speed at t = 0 (held before the first knot)."""
    if ts[0] >= 0.0 or len(ts) == 1:
        return vs[0]
    for i in range(1, len(ts)):
        if ts[i] >= 0.0:
            return vs[i - 1] + (vs[i] - vs[i - 1]) * (0.0 - ts[i - 1]) / (ts[i] - ts[i - 1])
    return vs[-1]


def _check_profile(t: _Table, k: str, ts: Sequence[float], vs: Sequence[float]) -> None:
    if len(ts) == 0:
        raise t.fail(k, "needs at least one (t_s, v_mps) point", [])
    for i in range(len(ts)):
        if i > 0 and not ts[i] > ts[i - 1]:
            raise t.fail(f"{k}[{i}]", "times must increase strictly", ts[i])
        if not 0.0 <= vs[i] <= MAX_PLAUSIBLE_SPEED_MPS:
            raise t.fail(f"{k}[{i}]", f"speed must be in [0, {MAX_PLAUSIBLE_SPEED_MPS:g}] m/s", vs[i])
    if ts[0] < 0:
        raise t.fail(f"{k}[0]", "time must be >= 0", ts[0])


def _dataclass_overrides(
    t: _Table, cls: type, allowed_types: Mapping[str, Any] | None = None
) -> dict[str, Any]:
    """Check a table's keys and value types against a dataclass's fields; returns the table as a dict."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    t.check_unknown(list(fields))
    hints = typing.get_type_hints(cls) if allowed_types is None else allowed_types
    out: dict[str, Any] = {}
    for k, v in t.data.items():
        want = hints.get(k, object)
        if v == NONE_STR and type(None) in typing.get_args(want):
            out[k] = None  # TOML has no null: the string "none" switches an optional setting off
            continue
        if not _matches(v, want):
            raise t.fail(k, f"must be {_type_name(want)}", v)
        out[k] = float(v) if _is_float_type(want) and isinstance(v, int) else v
        if isinstance(out[k], list):
            out[k] = tuple(out[k])
    return out


def _is_float_type(tp: Any) -> bool:
    if tp is float:
        return True
    return float in typing.get_args(tp) and int not in typing.get_args(tp)


def _matches(v: object, tp: Any) -> bool:
    if tp is object or tp is Any:
        return True
    origin = typing.get_origin(tp)
    if origin in (typing.Union, getattr(__import__("types"), "UnionType", None)):
        return any(_matches(v, a) for a in typing.get_args(tp))
    if tp is type(None):
        return v is None
    if tp is bool:
        return isinstance(v, bool)
    if tp is int:
        return isinstance(v, int) and not isinstance(v, bool)
    if tp is float:
        return isinstance(v, int | float) and not isinstance(v, bool)
    if tp is str:
        return isinstance(v, str)
    if origin in (tuple, list) or tp in (tuple, list):
        args = typing.get_args(tp)
        if not isinstance(v, list | tuple):
            return False
        if not args or args[-1] is Ellipsis:
            return all(_matches(x, args[0]) for x in v) if args else True
        return len(args) == len(v) and all(_matches(x, a) for x, a in zip(v, args))
    if isinstance(tp, type):
        return isinstance(v, tp)
    return True  # unusual annotations (Literal, NDArray ...): the dataclass itself validates


def _type_name(tp: Any) -> str:
    names = {bool: "true or false", int: "an integer", float: "a number", str: "a string"}
    if tp in names:
        return names[tp]
    args = [a for a in typing.get_args(tp) if a is not type(None)]
    if typing.get_origin(tp) in (typing.Union, getattr(__import__("types"), "UnionType", None)) and args:
        return " or ".join(_type_name(a) for a in args)
    if typing.get_origin(tp) in (tuple, list):
        return "a list"
    return getattr(tp, "__name__", str(tp))


def _construct(where: str, key: str, cls: type, kwargs: Mapping[str, Any]) -> Any:
    try:
        return cls(**kwargs)
    except (ValueError, TypeError) as exc:
        raise ScenarioError(f"{where}: {key} invalid: {exc}") from None


def load_scenario(path: str | Path) -> Scenario:
    """Read, validate and resolve a scenario file; raises ScenarioError before any SUMO process starts."""
    where = str(path)
    p = Path(path)
    if not p.is_file():
        what = "is a folder, not a scenario file" if p.is_dir() else "is not a file" if p.exists() else ""
        raise ScenarioError(f"{where}: {what or 'no such scenario file'}")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8-sig"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{where}: invalid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{where}: invalid TOML: not UTF-8 text ({exc})") from None
    return parse_scenario(data, p.resolve(), where=where)


def parse_scenario(data: Mapping[str, Any], path: Path, where: str | None = None) -> Scenario:
    """Validate an already-parsed TOML mapping; paths resolve relative to ``path``'s folder."""
    where = str(path) if where is None else where
    base = path.parent
    top = _Table(where, data)
    top.check_unknown(_keys(Scenario))
    name = _field(top, Scenario, "name", path.name.removesuffix(".toml"))
    description = _field(top, Scenario, "description")
    name = _check_name(top, name)
    duration_s = _field(top, Scenario, "duration_s")
    step_s = _field(top, Scenario, "step_s")
    if abs(step_s * 1000.0 - round(step_s * 1000.0)) > 1e-6:
        raise top.fail("step_s", "must be a whole number of milliseconds (SUMO's clock)", step_s)
    if duration_s < step_s - 1e-12:
        raise top.fail("duration_s", f"must be at least one step, step_s = {step_s:g} s", duration_s)
    n = duration_s / step_s
    if abs(n - round(n)) > 1e-6 * max(1.0, n):  # 4.05 s at 0.1 s ran 40 steps (round half to even), silently
        raise top.fail("duration_s", f"must be a whole number of steps, step_s = {step_s:g} s", duration_s)
    seed = _field(top, Scenario, "seed")
    network = top.path("network", base, _MISSING)
    assert network is not None  # required key: _MISSING raises before this
    if network.is_dir():
        raise top.fail("network", "is a folder, not a .net.xml file", str(network))
    try:
        net = read_net(network)
    except (ET.ParseError, OSError, ValueError, IndexError) as exc:
        raise top.fail("network", f"is not a readable SUMO network ({exc})", str(network)) from None
    if not net.edges:
        raise top.fail("network", "has no edges", str(network))
    routes = top.path("routes", base, None)
    speed_limit = _field(top, Scenario, "road_speed_limit_mps")

    route_raw = top.raw("route", None)
    if route_raw is None:
        route = net.default_route()
    else:
        if isinstance(route_raw, str):
            route_raw = [route_raw]
        if not isinstance(route_raw, list) or not route_raw or not all(isinstance(e, str) for e in route_raw):
            raise top.fail("route", "must be a non-empty list of edge ids", route_raw)
        for i, e in enumerate(route_raw):
            if e not in net.edges:
                valid = ", ".join(sorted(net.edges))
                raise top.fail(f"route[{i}]", f"is not an edge of {network.name} (valid: {valid})", e)
            if i > 0 and e not in net.successors.get(route_raw[i - 1], ()):
                raise top.fail(
                    f"route[{i}]", f"does not follow edge '{route_raw[i - 1]}' in {network.name}", e
                )
        route = tuple(route_raw)

    egos = _parse_egos(top, where)
    lead = _parse_lead(top.table("lead"), base, egos)
    traffic = _parse_traffic(top.table("traffic"), egos)
    weather = _parse_weather(top.table("weather"), where)
    camera = _parse_camera(top.table("camera"), where)
    perception = _parse_perception(top.table("perception"), base, where)
    controller = _parse_controller(top.table("controller"), where)

    ids = [e.id for e in egos] + ([lead.id] if lead.behaviour != "traffic" else [])
    if traffic.cut_in is not None:
        ids.append(traffic.cut_in.vehicle)
    seen: set[str] = set()
    for vid in ids:
        if vid in seen:
            raise ScenarioError(
                f"{where}: vehicle id {vid!r} is used twice (ego, lead and cut_in ids must differ)"
            )
        seen.add(vid)
    if traffic.vehicles > 0:  # the background's own ids: SUMO refused the second vehicle at start (exit 1)
        keyed = [(f"ego[{i}].id", e.id) for i, e in enumerate(egos)]
        keyed += [("lead.id", lead.id)] if lead.behaviour != "traffic" else []
        keyed += [("traffic.cut_in.vehicle", traffic.cut_in.vehicle)] if traffic.cut_in is not None else []
        prefixes = ("bg", "eq") if traffic.equipped_fraction > 0 else ("bg",)
        for key, vid in keyed:
            m = re.fullmatch(r"(bg|eq)(\d+)", vid)
            if m and m.group(1) in prefixes and int(m.group(2)) < traffic.vehicles:
                raise ScenarioError(
                    f"{where}: {key} is a background vehicle's id (bg0..bg{traffic.vehicles - 1}"
                    f"{', equipped eq0..' if 'eq' in prefixes else ''}): choose another (got {_fmt(vid)})"
                )
    if traffic.cut_in is not None and traffic.cut_in.ego and traffic.cut_in.ego not in {e.id for e in egos}:
        raise ScenarioError(
            f"{where}: traffic.cut_in.ego must name an ego ({', '.join(e.id for e in egos)}) "
            f"(got {_fmt(traffic.cut_in.ego)})"
        )
    if _takes_alpha(controller.name) and controller.alpha is None:
        raise ScenarioError(f"{where}: controller.alpha is required by {controller.name} (got none)")

    s = Scenario(
        name=name,
        description=description,
        path=path,
        duration_s=duration_s,
        step_s=step_s,
        seed=seed,
        network=network,
        routes=routes,
        route=route,
        road_speed_limit_mps=speed_limit,
        egos=egos,
        lead=lead,
        traffic=traffic,
        weather=weather,
        camera=camera,
        perception=perception,
        controller=controller,
    )
    _check_geometry(s, where)
    _check_runnable(s, where)
    return s


SUMO_ID_FORBIDDEN = " \t\n\r|\\'\";,<>&"
"""Characters SUMO refuses in a vehicle or type id (SUMOXMLDefinitions::isValidVehicleID)."""


def _check_id(t: _Table, k: str, vid: str) -> str:
    if not vid or any(c in SUMO_ID_FORBIDDEN for c in vid):
        raise t.fail(k, "is not a valid SUMO vehicle id (no spaces or any of |\\'\";,<>&)", vid)
    return vid


def _check_name(t: _Table, name: str) -> str:
    """The run folder is named after the scenario: a name must not reach outside it."""
    if (
        not name
        or name in (".", "..")
        or any(c in name for c in "/\\")
        or any(ord(c) < 32 for c in name)
        or name.startswith(("~", "."))
    ):
        raise t.fail(
            "name", "must be a plain file name (no path separators, not starting with '.' or '~')", name
        )
    return name


def _check_runnable(s: Scenario, where: str) -> None:
    """Refusals that need several keys at once: what SUMO would reject late or the loop would do wrong."""
    if s.perception.lag_s < s.step_s - 1e-12:
        raise ScenarioError(
            f"{where}: perception.lag_s must be at least one step, step_s = {s.step_s:g} s "
            f"(got {_fmt(s.perception.lag_s)})"
        )
    if s.routes is not None:
        _check_routes_file(s, where)
    _check_models(s, where)


def _check_models(s: Scenario, where: str) -> None:
    """The perception model and the controller's alphas must fit: a camera the ensemble was trained for, and
    alphas whose conformal quantile is finite for the provider's calibration set."""
    entry = providers().entry(s.perception.provider)
    try:
        n = int(entry.meta["n_scores"](s.perception))
        trained = dict(entry.meta["camera"](s.perception)) if "camera" in entry.meta else {}
    except (OSError, ValueError, KeyError):
        return  # an unreadable model is reported (with its file) when the provider loads it
    label = f"provider {s.perception.provider!r}"
    if "camera" in entry.meta:
        label = f"ensemble {_fmt(str(s.perception.model))}"
    alphas: list[tuple[str, float]] = []
    if s.controller.alpha is not None and _takes_alpha(s.controller.name):
        alphas.append(("controller.alpha", s.controller.alpha))
    floor = s.controller.settings.get("alpha_floor")
    external = controllers().entry(s.controller.name).meta.get("external", False)
    if isinstance(floor, int | float) and not isinstance(floor, bool) and not external:
        alphas.append(("controller.settings.alpha_floor", float(floor)))
    for key, alpha in alphas:
        # q(alpha) is the ceil((n + 1)(1 - alpha))-th smallest score: infinite when that rank exceeds n
        if alpha < 1.0 / (n + 1):
            need = math.ceil(1.0 / alpha - 1.0)
            raise ScenarioError(
                f"{where}: {key} has an infinite conformal quantile with the {n} calibration scores of the {label} "
                f"(it needs alpha >= 1/(n + 1) = {1.0 / (n + 1):.3g}, or {need} scores) (got {_fmt(alpha)})"
            )
    for k, want in trained.items():
        have = getattr(s.camera, k, _MISSING)
        if have is _MISSING:
            continue
        same = (
            math.isclose(float(have), float(want), rel_tol=1e-9, abs_tol=1e-12)
            if isinstance(have, int | float) and isinstance(want, int | float)
            else have == want
        )
        if not same:
            raise ScenarioError(
                f"{where}: camera.{k} differs from the camera the {label} was trained for ({k} = {_fmt(want)}): "
                f"render with its camera or choose another model (got {_fmt(have)})"
            )


ROUTE_TYPE_NUMBERS: dict[str, tuple[float, bool, float]] = {
    # attribute: (lower bound, lower bound allowed, upper bound), as SUMO checks them when it loads a vType
    "accel": (0.0, False, math.inf),
    "decel": (0.0, False, math.inf),
    "emergencyDecel": (0.0, False, math.inf),
    "apparentDecel": (0.0, False, math.inf),
    "tau": (0.0, False, math.inf),
    "sigma": (0.0, True, 1.0),
    "length": (0.0, False, math.inf),
    "width": (0.0, False, math.inf),
    "height": (0.0, False, math.inf),
    "minGap": (0.0, True, math.inf),
    "maxSpeed": (0.0, False, math.inf),
    "desiredMaxSpeed": (0.0, False, math.inf),
    "speedDev": (0.0, True, math.inf),
    "actionStepLength": (0.0, True, math.inf),
    "minGapLat": (0.0, True, math.inf),
    "maxSpeedLat": (0.0, False, math.inf),
}
"""vType attributes that must be numbers in these ranges (SUMO aborts on them after start otherwise)."""
SUMO_CAR_FOLLOW_MODELS = (
    "Krauss", "KraussOrig1", "KraussPS", "KraussX", "EIDM", "IDM", "IDMM", "ACC", "CACC", "Wiedemann", "W99",
    "BKerner", "Daniel1", "PWagner2009", "SmartSK", "Rail", "CC",
)  # fmt: skip
SUMO_LANE_CHANGE_MODELS = ("LC2013", "SL2015", "DK2008", "default")
SUMO_VEHICLE_CLASSES = (
    "ignoring", "private", "emergency", "authority", "army", "vip", "pedestrian", "passenger", "hov", "taxi", "bus",
    "coach", "delivery", "truck", "trailer", "tram", "rail_urban", "rail", "rail_electric", "rail_fast",
    "motorcycle", "moped", "bicycle", "evehicle", "ship", "container", "cable_car", "subway", "aircraft",
    "wheelchair", "scooter", "drone", "custom1", "custom2",
)  # fmt: skip
OWN_TYPES = ("ego_t", "ego_acc_t", "lead_t", "cutter_t", "bg_car", "bg_truck", "DEFAULT_VEHTYPE")


def _check_routes_file(s: Scenario, where: str) -> None:
    """The extra routes file must be SUMO route XML whose vTypes and vehicles SUMO can load beside ours."""
    assert s.routes is not None
    shown = str(s.routes)

    def fail(what: str) -> ScenarioError:
        return ScenarioError(f"{where}: routes {what} (got {_fmt(shown)})")

    if s.routes.is_dir():
        raise fail("is a folder, not a .rou.xml file")
    try:
        root = ET.parse(s.routes).getroot()
    except (ET.ParseError, OSError, UnicodeDecodeError) as exc:
        raise fail(f"is not valid XML ({exc})") from None
    if root.tag not in ("routes", "additional"):
        raise fail(f"must have a <routes> root element, not <{root.tag}>")
    types = set(OWN_TYPES)
    own_ids = (
        {e.id for e in s.egos}
        | {s.lead.id}
        | ({s.traffic.cut_in.vehicle} if s.traffic.cut_in is not None else set())
    )
    for vt in root.iter("vType"):
        tid = vt.get("id", "")
        if not tid or any(c in SUMO_ID_FORBIDDEN for c in tid):
            raise fail(f"has a vType with an invalid id {tid!r}")
        if tid in OWN_TYPES:
            raise fail(f"defines vType {tid!r}, a type the simulation defines itself")
        for a, (lo, lo_ok, hi) in ROUTE_TYPE_NUMBERS.items():
            v = vt.get(a)
            if v is None:
                continue
            try:
                x = float(v)
            except ValueError:
                raise fail(f"vType {tid!r} attribute {a} must be a number, not {v!r}") from None
            if not math.isfinite(x) or x < lo or (x == lo and not lo_ok) or x > hi:
                shown_range = f"{'[' if lo_ok else '('}{lo:g}, {hi:g}]"
                raise fail(f"vType {tid!r} attribute {a} must be in {shown_range}, not {v}")
        sf = vt.get("speedFactor")
        if sf is not None and not sf.startswith(("norm(", "normc(")):
            try:
                ok = float(sf) > 0
            except ValueError:
                ok = False
            if not ok:
                raise fail(
                    f"vType {tid!r} attribute speedFactor must be a number > 0 or norm(...), not {sf!r}"
                )
        for a, known in (
            ("carFollowModel", SUMO_CAR_FOLLOW_MODELS),
            ("laneChangeModel", SUMO_LANE_CHANGE_MODELS),
            ("vClass", SUMO_VEHICLE_CLASSES),
        ):
            v = vt.get(a)
            if v is not None and v not in known:
                raise fail(f"vType {tid!r} attribute {a} {v!r} is not one SUMO knows")
        types.add(tid)
    for tag in ("vehicle", "trip", "flow"):
        for el in root.iter(tag):
            vid = el.get("id", "")
            if not vid or any(c in SUMO_ID_FORBIDDEN for c in vid):
                raise fail(f"has a <{tag}> with an invalid id {vid!r}")
            if (
                vid in own_ids
                or (
                    vid.startswith(
                        ("bg", "eq") if s.traffic.equipped_fraction > 0 else "bg"
                    )  # eq<i>: equipped
                    and vid[2:].isdigit()
                    and int(vid[2:]) < s.traffic.vehicles
                )
            ):
                raise fail(f"has a <{tag}> id {vid!r} that the scenario's own vehicles use")
            vtype = el.get("type")
            if vtype is not None and vtype not in types:
                raise fail(f"<{tag}> {vid!r} uses vType {vtype!r}, which is not defined before it")


def _parse_egos(top: _Table, where: str) -> tuple[EgoSpec, ...]:
    raw = top.raw("ego", _MISSING)
    if isinstance(raw, Mapping):
        raw = [raw]
    if not isinstance(raw, list) or not raw:
        raise top.fail("ego", "must be one or more [[ego]] tables", raw)
    egos = []
    for i, item in enumerate(raw):
        if not isinstance(item, Mapping):
            raise top.fail(f"ego[{i}]", "must be a table", item)
        t = _Table(where, item, f"ego[{i}]")
        t.check_unknown(_keys(EgoSpec))
        position = _field(t, EgoSpec, "position_m")
        gap = _field(t, EgoSpec, "gap_m")
        if position is not None and gap is not None:
            raise t.fail("gap_m", "conflicts with position_m: give one of them", gap)
        if position is None and gap is None:
            gap = 20.0
        egos.append(
            EgoSpec(
                id=_check_id(t, "id", _field(t, EgoSpec, "id", f"ego{i}")),
                lane=_field(t, EgoSpec, "lane"),
                speed_mps=_field(t, EgoSpec, "speed_mps"),
                gap_m=gap,
                position_m=position,
            )
        )
    return tuple(egos)


def _parse_lead(t: _Table, base: Path, egos: Sequence[EgoSpec]) -> LeadSpec:
    t.check_unknown(_keys(LeadSpec))
    behaviour = _field(t, LeadSpec, "behaviour")
    profile_raw = t.raw("profile", None)
    profile_file = t.path("profile_file", base, None)
    profile: tuple[tuple[float, float], ...] | None = None
    if profile_raw is not None and profile_file is not None:
        raise t.fail("profile_file", "conflicts with profile: give one of them", str(profile_file))
    if behaviour != "profile" and (profile_raw is not None or profile_file is not None):
        raise t.fail("profile", "only applies to behaviour = 'profile'", behaviour)
    if "manoeuvre" in t.data:
        if behaviour != "profile":
            raise t.fail("manoeuvre", "only applies to behaviour = 'profile'", behaviour)
        if profile_raw is not None or profile_file is not None:
            other = "profile" if profile_raw is not None else "profile_file"
            raise t.fail("manoeuvre", f"conflicts with {other}: give one of them", "a [lead.manoeuvre] table")
    if profile_raw is not None:
        if not isinstance(profile_raw, list):
            raise t.fail("profile", "must be a list of [t_s, v_mps] pairs", profile_raw)
        pts = []
        for i, pt in enumerate(profile_raw):
            if (
                not isinstance(pt, list)
                or len(pt) != 2
                or any(isinstance(x, bool) or not isinstance(x, int | float) for x in pt)
            ):
                raise t.fail(f"profile[{i}]", "must be a [t_s, v_mps] pair of numbers", pt)
            pts.append((float(pt[0]), float(pt[1])))
        _check_profile(t, "profile", [p[0] for p in pts], [p[1] for p in pts])
        profile = tuple(pts)
    if profile_file is not None:
        try:
            ts, vs = _read_profile_csv(profile_file)
        except (OSError, ValueError) as exc:
            raise t.fail("profile_file", f"is not a t_s,v_mps CSV ({exc})", str(profile_file)) from None
        _check_profile(t, "profile_file", ts, vs)
        profile_v0 = _interp_first(ts, vs)
    elif profile is not None:
        profile_v0 = _interp_first([p[0] for p in profile], [p[1] for p in profile])
    else:
        profile_v0 = None
    # a scripted lead starts at its profile's speed: anything else would be a jump at the first step
    speed = _field(t, LeadSpec, "speed_mps", _MISSING if profile_v0 is None else profile_v0)
    if profile_v0 is not None and abs(speed - profile_v0) > 1e-6:
        raise t.fail("speed_mps", f"must equal the profile's speed at t = 0, {profile_v0:g} m/s", speed)
    max_decel = _field(t, LeadSpec, "max_decel_mps2")
    max_accel = _field(t, LeadSpec, "max_accel_mps2")
    manoeuvre = None
    if "manoeuvre" in t.data:
        manoeuvre = _parse_manoeuvre(t.table("manoeuvre"), speed, max_decel, max_accel)
    lead = LeadSpec(
        id=_check_id(t, "id", _field(t, LeadSpec, "id")),
        behaviour=behaviour,
        start_position_m=_field(t, LeadSpec, "start_position_m"),
        lane=_field(t, LeadSpec, "lane", egos[0].lane),
        speed_mps=speed,
        profile=profile,
        profile_file=profile_file,
        sigma=_field(t, LeadSpec, "sigma"),
        desired_speed_mps=_field(t, LeadSpec, "desired_speed_mps"),
        max_decel_mps2=max_decel,
        max_accel_mps2=max_accel,
        manoeuvre=manoeuvre,
    )
    _check_lead_keys_apply(t, lead, egos[0].lane)
    return lead


def _check_lead_keys_apply(t: _Table, lead: LeadSpec, ego_lane: int) -> None:
    """Refuse a lead key given a value where its behaviour never reads it (it was silently ignored). A value equal
    to the default is accepted: the resolved scenario (`dump_scenario`) writes every field."""
    if lead.behaviour == "profile":
        if lead.sigma != 0.0:
            raise t.fail(
                "sigma",
                "only applies to behaviour = 'krauss' or 'eidm' (a profile lead is scripted)",
                lead.sigma,
            )
        if lead.desired_speed_mps is not None:
            raise t.fail(
                "desired_speed_mps",
                "only applies to behaviour = 'krauss' or 'eidm' (a profile lead is scripted)",
                lead.desired_speed_mps,
            )
    elif lead.behaviour == "traffic":  # no dedicated lead vehicle: ego[0] follows whoever is ahead
        defaults = {f.name: f.default for f in dataclasses.fields(LeadSpec)}
        defaults["lane"] = ego_lane
        for k in (
            "id",
            "start_position_m",
            "lane",
            "speed_mps",
            "sigma",
            "desired_speed_mps",
            "max_decel_mps2",
            "max_accel_mps2",
        ):
            v = getattr(lead, k)
            if v != defaults[k]:
                raise t.fail(k, "does not apply to behaviour = 'traffic' (there is no dedicated lead)", v)
    m = lead.manoeuvre
    if m is not None and m.kind == "brake" and math.isinf(m.hold_s):
        resume_default = {f.name: f.default for f in dataclasses.fields(m)}["resume_accel_mps2"]
        if m.resume_accel_mps2 != resume_default:
            raise t.table("manoeuvre").fail(
                "resume_accel_mps2",
                "does not apply with hold_s = inf (the lead never resumes)",
                m.resume_accel_mps2,
            )


def _parse_manoeuvre(t: _Table, v0: float, max_decel: float | None, max_accel: float | None) -> Any:
    """``[lead.manoeuvre]``: ``kind`` picks the class in `cosim.manoeuvres.MANOEUVRES`, its fields are the keys."""
    from cosim.manoeuvres import MANOEUVRES

    kind = t.string("kind", _MISSING, MANOEUVRES.names())
    cls: Any = MANOEUVRES.get(kind)
    t.check_unknown(["kind"] + [f.name for f in dataclasses.fields(cls)])
    m = cls(**_read_fields(t, cls))
    bad = m.check(v0)
    if bad is not None:
        raise t.fail(*bad)
    # the session clips a scripted lead's speed changes to these caps: a manoeuvre beyond them would not be exact
    for f in dataclasses.fields(cls):
        v = getattr(m, f.name)
        if f.name.startswith(("decel", "resume_decel")) and max_decel is not None and v > max_decel + 1e-9:
            raise t.fail(f.name, f"exceeds lead.max_decel_mps2 = {max_decel:g}", v)
        if (
            "accel" in f.name
            and not f.name.startswith("decel")
            and max_accel is not None
            and v > max_accel + 1e-9
        ):
            raise t.fail(f.name, f"exceeds lead.max_accel_mps2 = {max_accel:g}", v)
    return m


@lru_cache(maxsize=64)
def _schema_fields(cls: type) -> dict[str, tuple[dataclasses.Field[Any], Any]]:
    """name -> (field, type hint) of a schema dataclass."""
    try:
        hints = typing.get_type_hints(cls)
    except NameError:  # Scenario's WeatherSpec / CameraSpec are imported lazily (cosim.render imports cv2)
        from cosim.render import CameraSpec, WeatherSpec

        hints = typing.get_type_hints(cls, localns={"CameraSpec": CameraSpec, "WeatherSpec": WeatherSpec})
    return {f.name: (f, hints.get(f.name, Any)) for f in dataclasses.fields(cls)}


def _field(t: _Table, cls: type, name: str, default: Any = _MISSING, base: Path | None = None) -> Any:
    """Read key ``name`` of ``t`` as field ``name`` of the schema class ``cls``: its type, bounds and choices from
    the field's metadata (`cosim.schema.setting`), its default from the field unless ``default`` is given."""
    f, tp = _schema_fields(cls)[name]
    md = f.metadata
    if default is _MISSING:
        default = _MISSING if f.default is dataclasses.MISSING else f.default
    base_types = set(typing.get_args(tp)) - {type(None)} or {tp}
    if base_types == {float}:
        return t.number(name, default, ge=md.get("ge"), gt=md.get("gt"), le=md.get("le"), lt=md.get("lt"))
    if base_types == {int}:
        ge, le = md.get("ge"), md.get("le")
        return t.integer(
            name, default, ge=None if ge is None else int(ge), le=None if le is None else int(le)
        )
    if base_types == {bool}:
        return t.boolean(name, default)
    if base_types == {str}:
        choices = md.get("choices")
        return t.string(name, default, choices() if callable(choices) else choices)
    if base_types == {Path} and base is not None:
        return t.path(name, base, default)
    raise TypeError(f"{cls.__name__}.{name}: the generic reader does not read {tp!r}")  # pragma: no cover


def _keys(cls: type) -> list[str]:
    """The file keys of a schema class, in field order (metadata ``key``: another name, or False for none)."""
    out = []
    for f in dataclasses.fields(cls):
        key = f.metadata.get("key", f.name)
        if key is not False:
            out.append(str(key))
    return out


def _read_fields(t: _Table, cls: type, skip: Sequence[str] = ()) -> dict[str, Any]:
    """Every init field of a schema dataclass but ``skip``, read with `_field`."""
    return {f.name: _field(t, cls, f.name) for f in dataclasses.fields(cls) if f.init and f.name not in skip}


def _parse_traffic(t: _Table, egos: Sequence[EgoSpec]) -> TrafficSpec:
    names = [f.name for f in dataclasses.fields(TrafficSpec)]
    t.check_unknown(names)
    lanes_raw = t.raw("lanes", None)
    lanes: tuple[int, ...] | None = None
    if lanes_raw is not None:
        if (
            not isinstance(lanes_raw, list)
            or not lanes_raw
            or any(isinstance(x, bool) or not isinstance(x, int) or x < 0 for x in lanes_raw)
        ):
            raise t.fail("lanes", "must be a non-empty list of lane indices >= 0", lanes_raw)
        lanes = tuple(lanes_raw)
    region_raw = t.raw("region_m", None)
    region: tuple[float, float] | None = None
    if region_raw is not None:
        if (
            not isinstance(region_raw, list)
            or len(region_raw) != 2
            or any(isinstance(x, bool) or not isinstance(x, int | float) for x in region_raw)
            or not region_raw[0] < region_raw[1]
        ):
            raise t.fail("region_m", "must be [from_m, to_m] with from_m < to_m", region_raw)
        region = (float(region_raw[0]), float(region_raw[1]))
    cut_in = None
    if "cut_in" in t.data:
        c = t.table("cut_in")
        c.check_unknown(_keys(CutInSpec))
        cut_in = CutInSpec(
            vehicle=_check_id(c, "vehicle", _field(c, CutInSpec, "vehicle")),
            at_s=_field(c, CutInSpec, "at_s"),
            ego=_field(c, CutInSpec, "ego", egos[0].id),
            from_lane=_field(c, CutInSpec, "from_lane"),
            ahead_m=_field(c, CutInSpec, "ahead_m"),
            speed_mps=_field(c, CutInSpec, "speed_mps"),
        )
    return TrafficSpec(
        **_read_fields(t, TrafficSpec, skip=("lanes", "region_m", "cut_in")),
        lanes=lanes,
        region_m=region,
        cut_in=cut_in,
    )


def _parse_weather(t: _Table, where: str) -> WeatherSpec:
    from cosim.render import WeatherSpec

    kw = _dataclass_overrides(t, WeatherSpec)
    if "kind" in kw:
        _check_choice(where, t.key("kind"), kw["kind"], weather_kinds())
    if "intensity" in kw and not 0.0 <= kw["intensity"] <= 1.0:
        raise t.fail("intensity", "must be in [0, 1]", kw["intensity"])
    return _construct(where, "weather", WeatherSpec, kw)


def _parse_camera(t: _Table, where: str) -> CameraSpec:
    from cosim.render import CameraSpec

    kw = _dataclass_overrides(t, CameraSpec)
    return _construct(where, "camera", CameraSpec, kw)


_BOX_SETTINGS_UNREAD: dict[str, tuple[tuple[str, ...] | None, str]] = {
    "two_frame": (None, "the paper's box = 'two_frame' (it takes only perception.lag_s)"),
    "two_frame_lead": (("window_s",), "box = 'two_frame_lead' (its two frames are perception.lag_s apart)"),
}
"""perception.box -> (the `[perception.box_settings]` keys it does not read, None: none of them; why): refused by
the loader, left out by `dump_scenario`."""


def _parse_perception(t: _Table, base: Path, where: str) -> PerceptionSpec:
    t.check_unknown(_keys(PerceptionSpec))
    provider = _field(t, PerceptionSpec, "provider", providers().default)
    lag_s = _field(t, PerceptionSpec, "lag_s")
    model = _parse_model(t, base)
    backend = _field(t, PerceptionSpec, "backend")
    noisy_t = t.table("noisy")
    noisy: dict[str, Any] = dict(noisy_t.data)
    cls = _optional_class("perception.synthetic", "HeteroscedasticErrorModel")
    if cls is not None and dataclasses.is_dataclass(cls):
        noisy = _filled(_construct(where, "perception.noisy", cls, _dataclass_overrides(noisy_t, cls)))
    box = _field(t, PerceptionSpec, "box")
    box_t = t.table("box_settings")
    box_settings: dict[str, Any] = dict(box_t.data)
    box_cls = _optional_class("perception.relative_speed", "BoxSettings")
    if box_cls is not None and dataclasses.is_dataclass(box_cls):
        box_settings = _filled(
            _construct(where, "perception.box_settings", box_cls, _dataclass_overrides(box_t, box_cls))
        )
    # box settings for another box than the one the file chose ran silently as no-ops (found by probe3)
    unread, why = _BOX_SETTINGS_UNREAD.get(box, ((), ""))
    if unread is None and box_t.data:
        raise t.fail("box_settings", f"is not read by {why}", dict(box_t.data))
    for k in unread or ():
        if k in box_t.data:
            raise t.fail(f"box_settings.{k}", f"is not read by {why}", box_t.data[k])
    return PerceptionSpec(
        provider=provider,
        lag_s=lag_s,
        model=model,
        backend=backend,
        noisy=noisy,
        box=box,
        box_settings=box_settings,
    )


def _parse_model(t: _Table, base: Path) -> str | Path:
    """``perception.model``: a registered ensemble name, or a folder holding an ensemble's model_card.json."""
    from perception.models import CARD_JSON, MODELS

    v = t.string("model", MODELS.default)
    if v in MODELS:
        return str(v)
    p = Path(v).expanduser()
    p = (p if p.is_absolute() else base / p).resolve()
    if not (p / CARD_JSON).is_file():
        raise t.fail(
            "model", f"must be a shipped model ({', '.join(MODELS.names())}) or a folder with {CARD_JSON}", v
        )
    return p


def _controller_settings_class(name: str) -> type | None:
    """The settings dataclass of a registered controller (entry meta ``settings``; MPCSettings otherwise)."""
    cls = controllers().entry(name).meta.get("settings")
    return cls if isinstance(cls, type) else _optional_class("control", "MPCSettings")


def _resettle(
    old: ControllerSpec, new: ControllerSpec, where: str, keep: Collection[str] = ()
) -> ControllerSpec:
    """A controller switched by override keeps the file's departures from its old controller's defaults and
    takes the new controller's defaults for the rest (e.g. --controller safe_tube on a paper scenario). The
    settings named in ``keep`` (a study's axes) are kept even where they equal the old defaults."""
    old_cls, new_cls = _controller_settings_class(old.name), _controller_settings_class(new.name)
    if old_cls is None or new_cls is None or old_cls is new_cls:
        return new
    old_defaults = _filled(old_cls())
    new_names = {f.name for f in dataclasses.fields(new_cls)}
    kept = {
        k: v
        for k, v in old.settings.items()
        if k in new_names and (k not in old_defaults or old_defaults[k] != v or k in keep)
    }
    settings = _filled(_construct(where, "controller.settings", new_cls, kept))
    return dataclasses.replace(new, settings=settings)


def _parse_controller(t: _Table, where: str) -> ControllerSpec:
    t.check_unknown(_keys(ControllerSpec))
    name = _field(t, ControllerSpec, "name", controllers().default)
    alpha = _field(t, ControllerSpec, "alpha")
    st = t.table("settings")
    settings: dict[str, Any] = dict(st.data)
    cls = _controller_settings_class(name)
    if cls is not None and dataclasses.is_dataclass(cls):
        settings = _filled(_construct(where, "controller.settings", cls, _dataclass_overrides(st, cls)))
    return ControllerSpec(name=name, alpha=alpha, settings=settings)


def _filled(obj: Any) -> dict[str, Any]:
    """Every init field of a constructed settings dataclass that TOML can hold (None means: the default)."""

    def plain(v: Any) -> bool:
        if isinstance(v, tuple | list):
            return all(plain(x) for x in v)
        return isinstance(v, bool | int | float | str)

    out: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if not f.init:
            continue
        if v is None:
            if f.default is not None:  # switched off against a non-None default: dump writes "none"
                out[f.name] = None
        elif plain(v):
            out[f.name] = tuple(v) if isinstance(v, list) else v
    return out


def _optional_class(module: str, name: str) -> type | None:
    """A class from a sibling library, imported lazily (None while that module does not provide it yet)."""
    import importlib

    try:
        mod = importlib.import_module(module)
    except ImportError:
        return None
    cls = getattr(mod, name, None)
    return cls if isinstance(cls, type) else None


def _placements(s: Scenario, where: str) -> dict[str, tuple[float, int]]:
    out: dict[str, tuple[float, int]] = {}
    ahead_rear: float | None = None
    if s.lead.behaviour != "traffic":
        lane = s.lead.lane if s.lead.lane is not None else s.egos[0].lane
        out[s.lead.id] = (s.lead.start_position_m, lane)
        ahead_rear = s.lead.start_position_m - VEHICLE_LENGTH_M
    for i, e in enumerate(s.egos):
        if e.position_m is not None:
            front = e.position_m
        elif ahead_rear is None:
            raise ScenarioError(
                f"{where}: ego[{i}].position_m is required when lead.behaviour = 'traffic' (got none)"
            )
        else:
            front = ahead_rear - (e.gap_m if e.gap_m is not None else 20.0)
        out[e.id] = (front, e.lane)
        ahead_rear = front - VEHICLE_LENGTH_M
    return out


def _check_geometry(s: Scenario, where: str) -> None:
    """Start positions on the route, lanes on their edges: the errors SUMO would report late or not at all."""
    net = s.net
    length = net.route_length_m(s.route)
    loop = net.is_loop(s.route)
    keys = {s.lead.id: "lead.start_position_m"}
    keys.update({e.id: f"ego[{i}]" for i, e in enumerate(s.egos)})
    placed = _placements(s, where)
    # egos first: a lead lane that defaults to ego[0]'s is ego[0]'s mistake
    order = [e.id for e in s.egos] + [v for v in placed if v not in {e.id for e in s.egos}]
    for vid in [v for v in order[::-1] if not loop]:  # the lead first: the egos are placed behind it
        front = placed[vid][0]
        if not VEHICLE_LENGTH_M <= front <= length:
            raise ScenarioError(
                f"{where}: {keys[vid]} puts the front bumper off the route: it must lie in "
                f"[{VEHICLE_LENGTH_M:g}, {length:g}] m (got {front:g})"
            )
    if loop:
        # positions wrap around a loop: one beyond a lap would silently place the vehicle elsewhere
        for vid in order:
            front = placed[vid][0]
            if vid == s.lead.id or next(e for e in s.egos if e.id == vid).position_m is not None:
                key = keys[vid] if vid == s.lead.id else f"{keys[vid]}.position_m"
                if not 0.0 <= front < length:
                    raise ScenarioError(
                        f"{where}: {key} is more than one lap of the {length:g} m loop route away: it must lie "
                        f"in [0, {length:g}) m (got {front:g})"
                    )
    else:
        # each vehicle's rear must be at or ahead of the front of the one behind it (same lane), at t = 0
        chain = ([s.lead.id] if s.lead.behaviour != "traffic" else []) + [e.id for e in s.egos]
        for ahead, behind in zip(chain, chain[1:]):
            (fa, la), (fb, lb) = placed[ahead], placed[behind]
            if la == lb and fb > fa - VEHICLE_LENGTH_M + 1e-9:
                key = "lead.start_position_m" if ahead == s.lead.id else f"{keys[behind]}.position_m"
                what = "the lead" if ahead == s.lead.id else f"ego {ahead!r}"
                raise ScenarioError(
                    f"{where}: {key} places {what} behind or overlapping {behind!r}: the rear bumper of {what} "
                    f"is at {fa - VEHICLE_LENGTH_M:g} m and the front of {behind!r} at {fb:g} m (got {fa:g})"
                    if ahead == s.lead.id
                    else f"{where}: {key} places {behind!r} overlapping or ahead of {what}, whose rear bumper is "
                    f"at {fa - VEHICLE_LENGTH_M:g} m (got {fb:g})"
                )
    for vid in order:
        front, lane = placed[vid]
        key = keys[vid]
        idx, _ = net.locate(s.route, front % length if loop else front)
        lanes = net.edges[s.route[idx]].lanes
        if lane >= lanes:
            lane_key = "lead.lane" if vid == s.lead.id else f"{key}.lane"
            raise ScenarioError(
                f"{where}: {lane_key} must be < {lanes}, the lane count of edge '{s.route[idx]}' (got {lane})"
            )
    if loop:
        span = max(f for f, _ in placed.values()) - min(f for f, _ in placed.values()) + VEHICLE_LENGTH_M
        if span > length:
            raise ScenarioError(
                f"{where}: ego gaps need {span:g} m but the loop route is {length:g} m long (got {len(placed)} "
                "vehicles)"
            )
    # SUMO aborts (a fatal error, after start) when a vehicle departs faster than its lane allows
    speeds = {s.lead.id: ("lead.speed_mps", s.lead.speed_mps)}
    speeds.update({e.id: (f"ego[{i}].speed_mps", e.speed_mps) for i, e in enumerate(s.egos)})
    for vid in order:
        key, v = speeds[vid]
        edge = net.edges[s.route[net.locate(s.route, placed[vid][0] % length)[0]]]
        limit = s.road_speed_limit_mps if s.road_speed_limit_mps is not None else edge.speed_mps
        if v > limit + 1e-9:
            raise ScenarioError(
                f"{where}: {key} exceeds the speed limit {limit:g} m/s of edge '{edge.id}' (got {v:g})"
            )
    limit = (
        s.road_speed_limit_mps
        if s.road_speed_limit_mps is not None
        else min(net.edges[e].speed_mps for e in s.route)
    )
    fastest = s.traffic.speed_mps + s.traffic.speed_spread_mps
    if s.traffic.vehicles > 0 and fastest > limit + 1e-9:
        raise ScenarioError(
            f"{where}: traffic.speed_mps + speed_spread_mps exceeds the speed limit {limit:g} m/s (got {fastest:g})"
        )
    if (
        s.traffic.cut_in is not None
        and s.traffic.cut_in.speed_mps is not None
        and s.traffic.cut_in.speed_mps > limit
    ):
        raise ScenarioError(
            f"{where}: traffic.cut_in.speed_mps exceeds the speed limit {limit:g} m/s "
            f"(got {s.traffic.cut_in.speed_mps:g})"
        )
    c = s.traffic.cut_in
    if c is not None:
        target = c.ego or s.egos[0].id
        lanes = net.edges[s.route[net.locate(s.route, placed[target][0] % length)[0]]].lanes
        if c.from_lane >= lanes:
            raise ScenarioError(
                f"{where}: traffic.cut_in.from_lane must be < {lanes}, the lane count (got {c.from_lane})"
            )
        if c.from_lane == placed[target][1]:
            raise ScenarioError(
                f"{where}: traffic.cut_in.from_lane must differ from the lane of ego '{target}' (got {c.from_lane})"
            )
        if c.at_s >= s.duration_s:
            raise ScenarioError(f"{where}: traffic.cut_in.at_s must be < duration_s (got {c.at_s:g})")
    if s.traffic.lanes is not None:
        lanes = net.edges[s.route[0]].lanes
        for i, ln in enumerate(s.traffic.lanes):
            if ln >= lanes:
                raise ScenarioError(
                    f"{where}: traffic.lanes[{i}] must be < {lanes}, the lane count (got {ln})"
                )


# ----------------------------------------------------------------------------------------------------------------
# Writing
# ----------------------------------------------------------------------------------------------------------------


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        if math.isnan(v):
            return "nan"
        return repr(v)
    if isinstance(v, Path):
        return _toml_value(str(v))
    if isinstance(v, str):
        out = v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
        return f'"{out}"'
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML: {v!r}")


def _toml_table(header: str, items: Mapping[str, Any], lines: list[str]) -> None:
    scalars = {k: v for k, v in items.items() if v is not None and not isinstance(v, Mapping)}
    tables = {k: v for k, v in items.items() if isinstance(v, Mapping)}
    lines.append(f"\n[{header}]")
    for k, v in scalars.items():
        lines.append(f"{k} = {_toml_value(v)}")
    for k, v in tables.items():
        _toml_table(f"{header}.{k}", v, lines)


def _as_dict(obj: Any) -> dict[str, Any]:
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)}


def dump_scenario(s: Scenario, path: str | Path | None = None) -> str:
    """The resolved scenario as TOML (absolute paths, defaults filled); written to ``path`` when given."""
    lines = [f"# Resolved scenario (from {s.path})"]
    top = {
        "name": s.name,
        "description": s.description,
        "duration_s": s.duration_s,
        "step_s": s.step_s,
        "seed": s.seed,
        "network": s.network,
        "routes": s.routes,
        "route": list(s.route),
        "road_speed_limit_mps": s.road_speed_limit_mps,
    }
    for k, v in top.items():
        if v is not None:
            lines.append(f"{k} = {_toml_value(v)}")
    for e in s.egos:
        lines.append("\n[[ego]]")
        for k, v in _as_dict(e).items():
            if v is not None:
                lines.append(f"{k} = {_toml_value(v)}")
    lead = _as_dict(s.lead)
    if lead["profile"] is not None:
        lead["profile"] = [list(p) for p in lead["profile"]]
    if s.lead.manoeuvre is not None:
        lead["manoeuvre"] = {"kind": s.lead.manoeuvre.kind, **_as_dict(s.lead.manoeuvre)}
    _toml_table("lead", lead, lines)
    traffic = _as_dict(s.traffic)
    if s.traffic.cut_in is not None:
        traffic["cut_in"] = _as_dict(s.traffic.cut_in)
    _toml_table("traffic", traffic, lines)
    _toml_table("weather", _as_dict(s.weather), lines)
    _toml_table("camera", _as_dict(s.camera), lines)
    perception = _as_dict(s.perception)
    perception["noisy"] = dict(s.perception.noisy)
    # only the box settings the chosen box reads: the loader refuses the others, and a dump must load again
    unread, _ = _BOX_SETTINGS_UNREAD.get(s.perception.box, ((), ""))
    if unread is None:
        perception.pop("box_settings", None)
    else:
        perception["box_settings"] = {k: v for k, v in s.perception.box_settings.items() if k not in unread}
    _toml_table("perception", perception, lines)
    controller = _as_dict(s.controller)
    controller["settings"] = {k: NONE_STR if v is None else v for k, v in s.controller.settings.items()}
    _toml_table("controller", controller, lines)
    text = "\n".join(lines) + "\n"
    if path is not None:
        Path(path).write_text(text, encoding="utf-8")
    return text


def shipped_scenarios(directory: str | Path | None = None) -> list[Path]:
    """The scenario files shipped in sumo_scenarios/ (sorted by name)."""
    d = (
        Path(directory)
        if directory is not None
        else Path(__file__).resolve().parent.parent / "sumo_scenarios"
    )
    return sorted(d.glob("*.toml"))
