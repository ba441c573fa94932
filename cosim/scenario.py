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
import sys
import typing
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - python 3.10 ships no tomllib
    import tomli as tomllib

if typing.TYPE_CHECKING:
    from cosim.render import CameraSpec, WeatherSpec

NONE_STR = "none"
"""How a scenario file switches an optional setting off (TOML has no null), e.g. alpha_floor = "none"."""
CONTROLLERS = ("conformal_tube", "fixed_alpha_tube", "nominal", "sumo_acc")
"""Controller names a scenario may choose (``sumo_acc`` is SUMO's own ACC car-following model)."""
PROVIDERS = ("ensemble", "oracle", "noisy")
"""Perception provider names."""
WEATHER_KINDS = ("clear", "rain", "night")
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


@dataclass(frozen=True)
class EgoSpec:
    """One equipped (camera + MPC) vehicle and its start state."""

    id: str
    lane: int = 0
    """Lane index on its start edge (0 = rightmost)."""
    speed_mps: float = 15.0
    gap_m: float | None = None
    """Initial bumper-to-bumper headway to the vehicle ahead (the lead for ego[0], else the previous ego).
    Defaults to 20 m when position_m is not given."""
    position_m: float | None = None
    """Alternative placement: front-bumper route coordinate in metres."""


@dataclass(frozen=True)
class LeadSpec:
    """The vehicle ego[0] follows, and how it drives."""

    id: str = "lead"
    behaviour: str = "profile"
    """profile: scripted speed (SUMO safety checks off); krauss / eidm: SUMO car-following with driver
    imperfection sigma; traffic: no dedicated lead, ego[0] follows whoever is ahead in the background traffic."""
    start_position_m: float = 100.0
    """Front-bumper route coordinate of the lead at t = 0 (m)."""
    lane: int | None = None
    """Lane index; defaults to ego[0]'s lane."""
    speed_mps: float = 15.0
    profile: tuple[tuple[float, float], ...] | None = None
    """Piecewise-linear (t_s, v_mps) knots; held at the last value after the last knot."""
    profile_file: Path | None = None
    """CSV time series with columns t_s, v_mps (alternative to profile)."""
    sigma: float = 0.0
    """Driver imperfection in [0, 1] (krauss / eidm)."""
    desired_speed_mps: float | None = None
    """krauss / eidm: the speed the lead wants to drive (default: speed_mps)."""
    max_decel_mps2: float | None = None
    """profile: cap on the scripted deceleration; krauss / eidm: the vehicle type's decel (default 4.5)."""
    max_accel_mps2: float | None = None
    """profile: cap on the scripted acceleration; krauss / eidm: the vehicle type's accel (default 2.6)."""

    def speed_profile(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """(t_s, v_mps) knots of a profile lead, from profile or profile_file."""
        if self.profile is not None:
            return tuple(p[0] for p in self.profile), tuple(p[1] for p in self.profile)
        if self.profile_file is not None:
            return _read_profile_csv(self.profile_file)
        return (0.0,), (self.speed_mps,)


@dataclass(frozen=True)
class CutInSpec:
    """A background vehicle that starts beside the gap between an ego and its leader and is forced into it."""

    vehicle: str = "cutter"
    at_s: float = 5.0
    """Simulation time of the forced lane change (s)."""
    ego: str = ""
    """The ego whose gap is cut into (default: ego[0])."""
    from_lane: int = 1
    ahead_m: float = 10.0
    """Bumper-to-bumper distance from the ego's front to the cutter's rear at t = 0 (m)."""
    speed_mps: float | None = None
    """The cutter holds this speed (SUMO's safe car-following still applies); default: the ego's speed."""


@dataclass(frozen=True)
class TrafficSpec:
    """Background vehicles, inserted reproducibly from the scenario seed."""

    vehicles: int = 0
    lanes: tuple[int, ...] | None = None
    """Lane indices to place them on (default: every lane of the start edge)."""
    region_m: tuple[float, float] | None = None
    """Route coordinates [from, to] of the placement (default: the whole loop, or 0 .. lead + 400 m)."""
    placement: str = "random"
    """random: uniform positions with min_gap_m; even: equally spaced (a ring's density experiment)."""
    min_gap_m: float = 6.0
    speed_mps: float = 15.0
    """Initial speed (m/s)."""
    speed_spread_mps: float = 2.0
    """Initial speeds are uniform in speed_mps +- this."""
    model: str = "krauss"
    sigma: float = 0.5
    tau_s: float = 1.0
    """Desired time headway of the car-following model (s)."""
    speed_factor: float = 1.0
    """Mean desired speed as a fraction of the lane speed limit."""
    speed_factor_dev: float = 0.1
    lane_change: str = "default"
    """default | off | eager (more speed-gain lane changes)."""
    lane_change_duration_s: float = 0.0
    """0: SUMO's instantaneous lane change; > 0: continuous lane changes of this duration (all vehicles)."""
    truck_fraction: float = 0.0
    keep_clear: bool = True
    """Leave the ego lanes between the last ego and the lead (plus min_gap_m) free at t = 0."""
    accel_mps2: float = 2.6
    decel_mps2: float = 4.5
    min_speed_mps: float = 0.0
    reaction_time_s: float = 0.0
    """Driver reaction time: SUMO's actionStepLength, rounded to steps (0 = decide every step). > 0 switches the
    whole simulation to ballistic position updates (SUMO requires it); ego speeds still change by exactly a*dt."""
    cut_in: CutInSpec | None = None


@dataclass(frozen=True)
class PerceptionSpec:
    provider: str = "ensemble"
    lag_s: float = 1.0
    """Frames this far apart give the relative-speed interval (Prop. 2)."""
    model: Path | None = None
    """Ensemble directory (default: the shipped one in perception/weights); a scenario may also name a
    registered model (``"paper"``: the paper's clear-only ensemble, `perception.model_names`)."""
    backend: str = "onnx"
    """Ensemble inference: ``onnx`` (ONNX Runtime, exported from the weights at first use) or ``torch`` (eager)."""
    noisy: dict[str, Any] = field(default_factory=dict)
    """perception.synthetic.HeteroscedasticErrorModel fields for the noisy provider (every field, file values
    over the defaults)."""


@dataclass(frozen=True)
class ControllerSpec:
    name: str = "conformal_tube"
    alpha: float | None = None
    """Miscoverage of the fixed-alpha tube MPC (required by fixed_alpha_tube only)."""
    settings: dict[str, Any] = field(default_factory=dict)
    """control.MPCSettings fields: every field, the file's [controller.settings] over the paper's defaults."""


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    path: Path = field(compare=False)
    """The file it was read from (not part of equality: a dumped copy elsewhere is the same scenario)."""
    duration_s: float
    step_s: float
    seed: int
    network: Path
    routes: Path | None
    route: tuple[str, ...]
    """Edges every vehicle drives along (a loop is driven round and round)."""
    road_speed_limit_mps: float | None
    egos: tuple[EgoSpec, ...]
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
    ) -> Scenario:
        """A copy with the CLI's overrides applied (names validated like the file's)."""
        s = self
        where = "override"
        if controller is not None:
            _check_choice(where, "controller.name", controller, CONTROLLERS)
            if controller == "fixed_alpha_tube" and s.controller.alpha is None:
                s = dataclasses.replace(
                    s, controller=dataclasses.replace(s.controller, name=controller, alpha=0.1)
                )
            else:
                s = dataclasses.replace(s, controller=dataclasses.replace(s.controller, name=controller))
        if perception is not None:
            _check_choice(where, "perception.provider", perception, PROVIDERS)
            s = dataclasses.replace(s, perception=dataclasses.replace(s.perception, provider=perception))
        if weather is not None:
            _check_choice(where, "weather.kind", weather, WEATHER_KINDS)
            w = dataclasses.replace(s.weather, kind=weather)
            if weather != "clear" and getattr(w, "intensity", 1.0) == 0.0:
                w = dataclasses.replace(w, intensity=0.7)  # "rain at zero intensity" is clear weather
            s = dataclasses.replace(s, weather=w)
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
                raise ScenarioError(f"{where}: seed must be an integer >= 0 (got {_fmt(seed)})")
            s = dataclasses.replace(s, seed=seed)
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
    with open(path, newline="") as f:
        for row in csv.reader(f):
            if not row or row[0].lstrip().startswith("#"):
                continue
            try:
                t, v = float(row[0]), float(row[1])
            except (ValueError, IndexError):
                if not ts:  # a header line
                    continue
                raise ValueError(f"bad row {row!r}") from None
            ts.append(t)
            vs.append(v)
    return tuple(ts), tuple(vs)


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
        raise ScenarioError(f"{where}: no such scenario file")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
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
    top.check_unknown(
        [
            "name",
            "description",
            "duration_s",
            "step_s",
            "seed",
            "network",
            "routes",
            "route",
            "road_speed_limit_mps",
            "ego",
            "lead",
            "traffic",
            "weather",
            "camera",
            "perception",
            "controller",
        ]
    )
    name = top.string("name", path.name.removesuffix(".toml"))
    description = top.string("description", "")
    duration_s = top.number("duration_s", 30.0, gt=0.0, le=24 * 3600.0)
    step_s = top.number("step_s", 0.1, gt=0.0, le=1.0)
    seed = top.integer("seed", 0, ge=0, le=2**31 - 1)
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
    speed_limit = top.number("road_speed_limit_mps", None, gt=0.0, le=MAX_PLAUSIBLE_SPEED_MPS)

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
    if traffic.cut_in is not None and traffic.cut_in.ego and traffic.cut_in.ego not in {e.id for e in egos}:
        raise ScenarioError(
            f"{where}: traffic.cut_in.ego must name an ego ({', '.join(e.id for e in egos)}) "
            f"(got {_fmt(traffic.cut_in.ego)})"
        )
    if controller.name == "fixed_alpha_tube" and controller.alpha is None:
        raise ScenarioError(f"{where}: controller.alpha is required by fixed_alpha_tube (got none)")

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
    return s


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
        t.check_unknown(["id", "lane", "speed_mps", "gap_m", "position_m"])
        position = t.number("position_m", None)
        gap = t.number("gap_m", None, ge=0.0)
        if position is not None and gap is not None:
            raise t.fail("gap_m", "conflicts with position_m: give one of them", gap)
        if position is None and gap is None:
            gap = 20.0
        egos.append(
            EgoSpec(
                id=t.string("id", f"ego{i}"),
                lane=t.integer("lane", 0, ge=0),
                speed_mps=t.number("speed_mps", 15.0, ge=0.0, le=MAX_PLAUSIBLE_SPEED_MPS),
                gap_m=gap,
                position_m=position,
            )
        )
    return tuple(egos)


def _parse_lead(t: _Table, base: Path, egos: Sequence[EgoSpec]) -> LeadSpec:
    t.check_unknown(
        [
            "id",
            "behaviour",
            "start_position_m",
            "lane",
            "speed_mps",
            "profile",
            "profile_file",
            "sigma",
            "desired_speed_mps",
            "max_decel_mps2",
            "max_accel_mps2",
        ]
    )
    behaviour = t.string("behaviour", "profile", LEAD_BEHAVIOURS)
    profile_raw = t.raw("profile", None)
    profile_file = t.path("profile_file", base, None)
    profile: tuple[tuple[float, float], ...] | None = None
    if profile_raw is not None and profile_file is not None:
        raise t.fail("profile_file", "conflicts with profile: give one of them", str(profile_file))
    if behaviour != "profile" and (profile_raw is not None or profile_file is not None):
        raise t.fail("profile", "only applies to behaviour = 'profile'", behaviour)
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
    speed = t.number(
        "speed_mps", 15.0 if profile_v0 is None else profile_v0, ge=0.0, le=MAX_PLAUSIBLE_SPEED_MPS
    )
    if profile_v0 is not None and abs(speed - profile_v0) > 1e-6:
        raise t.fail("speed_mps", f"must equal the profile's speed at t = 0, {profile_v0:g} m/s", speed)
    return LeadSpec(
        id=t.string("id", "lead"),
        behaviour=behaviour,
        start_position_m=t.number("start_position_m", 100.0),
        lane=t.integer("lane", egos[0].lane, ge=0),
        speed_mps=speed,
        profile=profile,
        profile_file=profile_file,
        sigma=t.number("sigma", 0.0, ge=0.0, le=1.0),
        desired_speed_mps=t.number("desired_speed_mps", None, gt=0.0, le=MAX_PLAUSIBLE_SPEED_MPS),
        max_decel_mps2=t.number("max_decel_mps2", None, gt=0.0, le=15.0),
        max_accel_mps2=t.number("max_accel_mps2", None, gt=0.0, le=15.0),
    )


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
        c.check_unknown([f.name for f in dataclasses.fields(CutInSpec)])
        cut_in = CutInSpec(
            vehicle=c.string("vehicle", "cutter"),
            at_s=c.number("at_s", 5.0, ge=0.0),
            ego=c.string("ego", egos[0].id),
            from_lane=c.integer("from_lane", 1, ge=0),
            ahead_m=c.number("ahead_m", 10.0, ge=0.0),
            speed_mps=c.number("speed_mps", None, ge=0.0, le=MAX_PLAUSIBLE_SPEED_MPS),
        )
    return TrafficSpec(
        vehicles=t.integer("vehicles", 0, ge=0, le=5000),
        lanes=lanes,
        region_m=region,
        placement=t.string("placement", "random", TRAFFIC_PLACEMENTS),
        min_gap_m=t.number("min_gap_m", 6.0, ge=0.0),
        speed_mps=t.number("speed_mps", 15.0, ge=0.0, le=MAX_PLAUSIBLE_SPEED_MPS),
        speed_spread_mps=t.number("speed_spread_mps", 2.0, ge=0.0),
        model=t.string("model", "krauss", TRAFFIC_MODELS),
        sigma=t.number("sigma", 0.5, ge=0.0, le=1.0),
        tau_s=t.number("tau_s", 1.0, gt=0.0, le=10.0),
        speed_factor=t.number("speed_factor", 1.0, gt=0.0, le=3.0),
        speed_factor_dev=t.number("speed_factor_dev", 0.1, ge=0.0, le=1.0),
        lane_change=t.string("lane_change", "default", LANE_CHANGE_STYLES),
        lane_change_duration_s=t.number("lane_change_duration_s", 0.0, ge=0.0, le=20.0),
        truck_fraction=t.number("truck_fraction", 0.0, ge=0.0, le=1.0),
        keep_clear=t.boolean("keep_clear", True),
        accel_mps2=t.number("accel_mps2", 2.6, gt=0.0, le=15.0),
        decel_mps2=t.number("decel_mps2", 4.5, gt=0.0, le=15.0),
        min_speed_mps=t.number("min_speed_mps", 0.0, ge=0.0, le=MAX_PLAUSIBLE_SPEED_MPS),
        reaction_time_s=t.number("reaction_time_s", 0.0, ge=0.0, le=5.0),
        cut_in=cut_in,
    )


def _parse_weather(t: _Table, where: str) -> WeatherSpec:
    from cosim.render import WeatherSpec

    kw = _dataclass_overrides(t, WeatherSpec)
    if "kind" in kw:
        _check_choice(where, t.key("kind"), kw["kind"], WEATHER_KINDS)
    if "intensity" in kw and not 0.0 <= kw["intensity"] <= 1.0:
        raise t.fail("intensity", "must be in [0, 1]", kw["intensity"])
    return _construct(where, "weather", WeatherSpec, kw)


def _parse_camera(t: _Table, where: str) -> CameraSpec:
    from cosim.render import CameraSpec

    kw = _dataclass_overrides(t, CameraSpec)
    return _construct(where, "camera", CameraSpec, kw)


def _parse_perception(t: _Table, base: Path, where: str) -> PerceptionSpec:
    t.check_unknown(["provider", "lag_s", "model", "backend", "noisy"])
    provider = t.string("provider", "ensemble", PROVIDERS)
    lag_s = t.number("lag_s", 1.0, gt=0.0, le=10.0)
    from perception.model_names import NAMED_MODELS

    raw_model = t.raw("model", None)
    # a registered name ("paper") or a weights directory relative to the scenario file
    model = NAMED_MODELS[raw_model] if isinstance(raw_model, str) and raw_model in NAMED_MODELS else None
    if model is None:
        model = t.path("model", base, None)
    backend = t.string("backend", "onnx", ("onnx", "torch"))
    noisy_t = t.table("noisy")
    noisy: dict[str, Any] = dict(noisy_t.data)
    cls = _optional_class("perception.synthetic", "HeteroscedasticErrorModel")
    if cls is not None and dataclasses.is_dataclass(cls):
        noisy = _filled(_construct(where, "perception.noisy", cls, _dataclass_overrides(noisy_t, cls)))
    return PerceptionSpec(provider=provider, lag_s=lag_s, model=model, backend=backend, noisy=noisy)


def _parse_controller(t: _Table, where: str) -> ControllerSpec:
    t.check_unknown(["name", "alpha", "settings"])
    name = t.string("name", "conformal_tube", CONTROLLERS)
    alpha = t.number("alpha", None, gt=0.0, lt=1.0)
    st = t.table("settings")
    settings: dict[str, Any] = dict(st.data)
    cls = _optional_class("control", "MPCSettings")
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
    _toml_table("lead", lead, lines)
    traffic = _as_dict(s.traffic)
    if s.traffic.cut_in is not None:
        traffic["cut_in"] = _as_dict(s.traffic.cut_in)
    _toml_table("traffic", traffic, lines)
    _toml_table("weather", _as_dict(s.weather), lines)
    _toml_table("camera", _as_dict(s.camera), lines)
    perception = _as_dict(s.perception)
    perception["noisy"] = dict(s.perception.noisy)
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
