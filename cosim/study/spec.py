"""The study file: a base scenario, factors (controllers, perceptions, weathers, seeds), axes and a sampler.

Errors are :class:`StudyError` worded ``"<study file>: <dotted.key> <what is wrong> (got <value>)"``. An axis is any
numeric key of the base scenario by its dotted path (``ego[0].gap_m``, ``lead.manoeuvre.decel_mps2``); every
episode's scenario is built by writing the axis values into the base file's TOML tables and validating the result
with the scenario parser, so a value the scenario refuses is refused before anything runs.

    >>> spec = load_study("sumo_scenarios/studies/braking_lead.toml")   # doctest: +SKIP
    >>> [e.id for e in spec.episodes(spec.sampler_points())][:1]         # doctest: +SKIP
    ['3f0c5e0a9b1d2c47']
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
import os
import re
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - python 3.10 ships no tomllib
    import tomli as tomllib

STUDY_KEYS = (
    "name",
    "description",
    "scenario",
    "controllers",
    "perceptions",
    "weathers",
    "seeds",
    "render",
    "sampler",
    "axes",
)
SAMPLER_KEYS = ("kind", "samples", "seed", "elite_fraction", "batch", "robustness", "smoothing")
DEFAULT_ROBUSTNESS = "min_gap_m - d_s"
"""Falsification objective: the smallest headway minus the controller's stop distance; a collision is -inf."""

_SEGMENT = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?$")


class StudyError(ValueError):
    """A study file is invalid; the message names the file and the dotted key."""


@dataclass(frozen=True)
class Axis:
    """One scenario key varied by the study: a list of values, or a range [low, high] (grid: `levels` points)."""

    key: str
    values: tuple[float, ...] | None = None
    low: float | None = None
    high: float | None = None
    levels: int | None = None
    integer: bool = False
    """Values are rounded to integers (a list or range written with integers only)."""

    def grid_values(self) -> tuple[float, ...]:
        if self.values is not None:
            return self.values
        assert self.low is not None and self.high is not None and self.levels is not None  # checked at load
        if self.levels == 1:
            return (self.cast((self.low + self.high) / 2.0),)
        step = (self.high - self.low) / (self.levels - 1)
        return tuple(self.cast(self.low + i * step) for i in range(self.levels))

    def from_unit(self, u: float) -> float:
        """A point of [0, 1) mapped onto the axis: uniform over a range, or an index into the list."""
        if self.values is not None:
            return self.values[min(int(u * len(self.values)), len(self.values) - 1)]
        assert self.low is not None and self.high is not None
        if self.integer:
            # each integer of [low, high] an equal share of [0, 1): rounding a uniform draw on [low, high] gave the
            # two ends half the share of the values between them
            n = int(round(self.high - self.low)) + 1
            return float(int(round(self.low)) + min(int(u * n), n - 1))
        return self.cast(self.low + u * (self.high - self.low))

    def cast(self, v: float) -> float:
        return float(int(round(v))) if self.integer else float(v)


@dataclass(frozen=True)
class SamplerSpec:
    kind: str = "grid"
    samples: int = 0
    """random / sobol: points per factor combination; cross_entropy: episode budget per factor combination."""
    seed: int = 0
    elite_fraction: float = 0.3
    """cross_entropy: the sampling distribution is refit to the elite_fraction * batch lowest-robustness episodes
    seen so far."""
    batch: int = 8
    """cross_entropy: episodes per round."""
    robustness: str = DEFAULT_ROBUSTNESS
    """cross_entropy: a metric (lower = worse), optionally ``- d_s``; a collision is always the lowest."""
    smoothing: float = 1.0
    """cross_entropy: weight of the refit over the previous distribution (1 = no smoothing)."""


@dataclass(frozen=True)
class Factors:
    """One factor combination: the named choices every point of the axes is run with."""

    controller: str
    perception: str
    weather: str
    seed: int

    def key(self) -> str:
        return f"{self.controller}/{self.perception}/{self.weather}/seed{self.seed}"


@dataclass(frozen=True)
class EpisodeSpec:
    """One episode: the factor combination, the axis values and the resolved scenario (TOML text)."""

    id: str
    factors: Factors
    point: Mapping[str, float]
    scenario_toml: str
    d_s_m: float
    """The controller's stop distance (m): the margin of `rate below d_s` and of the default robustness."""
    refused: str | None = None
    """cross_entropy: the scenario's error for a point it refuses (a combination of axis values each valid
    alone); recorded as a row with status ``refused``, never run."""

    def row(self, axes: Sequence[str] = ()) -> dict[str, Any]:
        """Its table row; with the study's ``axes``, every axis in their order (null where the point has none:
        an axis its factors do not read, `StudySpec.inert_axes`)."""
        f = self.factors
        out: dict[str, Any] = {"episode_id": self.id}
        out.update({a: self.point.get(a) for a in axes} if axes else self.point)
        out.update(controller=f.controller, perception=f.perception, weather=f.weather, seed=f.seed)
        return out


@dataclass(frozen=True)
class StudySpec:
    name: str
    description: str
    path: Path
    scenario: Path
    base: Mapping[str, Any] = field(repr=False)
    """The base scenario's TOML tables (axis values are written into a copy per episode)."""
    controllers: tuple[str, ...]
    perceptions: tuple[str, ...]
    weathers: tuple[str, ...]
    seeds: tuple[int, ...]
    render: bool
    sampler: SamplerSpec
    axes: tuple[Axis, ...]
    shown: str = ""
    """The study file as the user named it (errors name it so, like every other message); "" = `path`."""

    def combinations(self) -> list[Factors]:
        return [
            Factors(c, p, w, s)
            for c, p, w, s in itertools.product(self.controllers, self.perceptions, self.weathers, self.seeds)
        ]

    def fingerprint(self) -> str:
        """What makes two study files the same study (the output folder of one refuses the other)."""
        # the files the base scenario reads besides the network (a lead's speed profile, extra routes): the resolved
        # scenarios name them by path only, so an edited profile would otherwise reuse the old episodes' results
        files: dict[str, str] = {}
        for key in ("lead.profile_file", "routes"):
            v = _get_dotted(self.base, key)
            if isinstance(v, str):
                try:
                    data = (self.scenario.parent / Path(v).expanduser()).read_bytes()
                except OSError:
                    continue
                files[key] = hashlib.sha256(data).hexdigest()[:16]
        blob = json.dumps(
            {
                **({"files": files} if files else {}),  # absent: the fingerprints of existing folders stay
                # the base scenario as the study file names it (its content is "base"): a study folder moved to
                # another checkout or machine keeps its fingerprint
                "scenario": os.path.relpath(self.scenario, self.path.parent),
                "base": self.base,
                "factors": [self.controllers, self.perceptions, self.weathers, self.seeds],
                "render": self.render,
                "sampler": self.sampler.__dict__,
                "axes": [a.__dict__ for a in self.axes],
            },
            sort_keys=True,
            default=str,
        )
        return hashlib.sha256(blob.encode()).hexdigest()[:16]

    def refused_episode(self, factors: Factors, point: Mapping[str, float], error: str) -> EpisodeSpec:
        """A point the scenario refuses, as an outcome of its own (cross_entropy draws its points round by round:
        a combination refused midway must not stop the search); its id hashes the factors and the point."""
        ident = json.dumps(
            {"refused": True, "factors": factors.__dict__, "point": dict(point)}, sort_keys=True
        )
        return EpisodeSpec(
            id=hashlib.sha256(ident.encode()).hexdigest()[:16],
            factors=factors,
            point=dict(point),
            scenario_toml="",
            d_s_m=math.nan,
            refused=error,
        )

    def inert_axes(self, factors: Factors) -> frozenset[str]:
        """The axes this factor combination does not read: the weather intensity in clear weather (no effect),
        `controller.alpha` for a controller without one, a perception setting its provider has no use for. Their
        values are left out of its episodes, so points that differ only there are one episode (one run, one row, the
        axis null): counted once per cell, not as independent repeats of the same deterministic run."""
        from cosim.scenario import PerceptionSpec, _takes_alpha

        keys = {a.key for a in self.axes}
        out = set()
        if factors.weather == "clear":
            out.add("weather.intensity")
        if not _takes_alpha(factors.controller):
            out.add("controller.alpha")
        box = str(dict(self.base.get("perception") or {}).get("box", PerceptionSpec.box))
        out |= {k for k in keys if _perception_axis_idle(k, [factors.perception], box)}
        return frozenset(out & keys)

    def episode(self, factors: Factors, point: Mapping[str, float]) -> EpisodeSpec:
        """The resolved scenario of one point; raises StudyError naming the axis when the scenario refuses it."""
        from cosim.placement import plan_vehicles
        from cosim.scenario import ScenarioError, dump_scenario, parse_scenario

        inert = self.inert_axes(factors)
        point = {k: v for k, v in point.items() if k not in inert}
        data = copy.deepcopy(dict(self.base))
        ints = {a.key for a in self.axes if a.integer}
        for key, v in point.items():
            as_int = float(v).is_integer() and (key in ints or _is_int_key(self.base, key))
            _set_dotted(data, key, int(v) if as_int else float(v))
        weather: str | None = factors.weather
        if "weather.intensity" in point:
            # the axis's intensity stands: as an override, "rain" on an intensity of 0 becomes 0.7 (rain at 0 is
            # clear weather), which ran an axis point of 0 at 0.7 and recorded it as 0
            data["weather"]["kind"] = factors.weather
            weather = None
        shown = ", ".join(f"{k} = {v:g}" for k, v in point.items())
        where = (
            f"{self.shown or self.path} (scenario {self.scenario.name}{' with ' + shown if shown else ''})"
        )
        try:
            s = parse_scenario(data, self.scenario, where=where)
            s = s.with_overrides(
                controller=factors.controller,
                perception=factors.perception,
                weather=weather,
                seed=factors.seed,
                where=where,
                # an axis value equal to the base controller's default gave way to the factor controller's
                # (time_gap_s = 0 ran safe_tube at its 1.4 s, recorded as 0)
                keep_settings={k.split(".", 2)[2] for k in point if k.startswith("controller.settings.")},
            )
        except ScenarioError as exc:
            raise StudyError(str(exc)) from None
        try:  # a traffic that cannot be placed is refused here, not found by a running episode
            plan_vehicles(s)
        except ScenarioError as exc:
            raise StudyError(f"{where}: {str(exc).removeprefix(f'{s.path}: ')}") from None
        if not self.render and s.perception.provider == "ensemble":
            raise StudyError(
                f"{self.shown or self.path}: render = false cannot run perception 'ensemble' (got render = false)"
            )
        text = dump_scenario(s)
        body = text.split("\n", 1)[1]  # the first line names the file it came from: not part of the identity
        ident = json.dumps(
            {"scenario": body, "factors": factors.__dict__, "point": dict(point)}, sort_keys=True
        )
        d_s = float(s.controller.settings.get("stop_distance_m", 10.0) or 10.0)
        return EpisodeSpec(
            id=hashlib.sha256(ident.encode()).hexdigest()[:16],
            factors=factors,
            point=dict(point),
            scenario_toml=text,
            d_s_m=d_s,
        )


# ----------------------------------------------------------------------------------------------------------------
# Dotted keys into TOML tables
# ----------------------------------------------------------------------------------------------------------------


def _segments(key: str) -> list[tuple[str, int | None]]:
    out: list[tuple[str, int | None]] = []
    for seg in key.split("."):
        m = _SEGMENT.match(seg)
        if m is None:
            raise ValueError(f"bad segment {seg!r}")
        out.append((m.group(1), int(m.group(2)) if m.group(2) is not None else None))
    return out


def _set_dotted(data: dict[str, Any], key: str, value: Any) -> None:
    """Write `value` at a dotted key (``ego[0].gap_m``), creating tables on the way."""
    node: Any = data
    segs = _segments(key)
    for i, (name, idx) in enumerate(segs):
        last = i == len(segs) - 1
        if idx is None:
            if last:
                node[name] = value
                return
            node = node.setdefault(name, {})
            if not isinstance(node, dict):
                raise ValueError(f"{name} is not a table")
        else:
            seq = node.get(name)
            if isinstance(seq, dict):
                seq = node[name] = [seq]
            if not isinstance(seq, list) or idx >= len(seq):
                raise ValueError(f"{name}[{idx}] does not exist in the base scenario")
            if last:
                seq[idx] = value
                return
            node = seq[idx]


def _get_dotted(data: Mapping[str, Any], key: str) -> Any:
    node: Any = data
    for name, idx in _segments(key):
        if not isinstance(node, Mapping) or name not in node:
            return None
        node = node[name]
        if idx is not None:
            if isinstance(node, Mapping):
                node = [node]
            if not isinstance(node, list) or idx >= len(node):
                return None
            node = node[idx]
    return node


def _is_int_key(base: Mapping[str, Any], key: str) -> bool:
    v = _get_dotted(base, key)
    return isinstance(v, int) and not isinstance(v, bool)


# ----------------------------------------------------------------------------------------------------------------
# Reading the study file
# ----------------------------------------------------------------------------------------------------------------


def _fmt(v: object) -> str:
    if isinstance(v, str):
        return repr(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def _is_num(v: object) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(float(v))


def study_base_scenario(path: str | Path) -> Path | None:
    """The base scenario of ``path`` if it is a study file (a top-level ``scenario`` string), else None: `cosim
    run` given a study file runs its base scenario. A study file that does not validate raises StudyError; a file
    that is not TOML is left to the scenario loader to report."""
    try:
        data = tomllib.loads(Path(path).read_text(encoding="utf-8-sig"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return None
    # `scenario` is no scenario key: a file with one is a study file, with or without axes (one episode per
    # factor combination), and its errors are a study file's
    if not isinstance(data.get("scenario"), str):
        return None
    return load_study(path).scenario


def load_study(path: str | Path) -> StudySpec:
    """Read and validate a study file; every episode's scenario is checked by the caller (`StudySpec.episode`)."""
    where = str(path)
    p = Path(path)
    if not p.is_file():
        raise StudyError(f"{where}: no such study file")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8-sig"))
    except tomllib.TOMLDecodeError as exc:
        raise StudyError(f"{where}: invalid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise StudyError(f"{where}: invalid TOML: not UTF-8 text ({exc})") from None
    # another kind of file read an "unknown key 'duration_s'" (a scenario) or "'case'" (a suite)
    if "scenario" not in data and "network" in data:
        raise StudyError(
            f"{where}: is a scenario file, not a study file (`cosim run {where}` runs it; a study file names its "
            'base scenario: scenario = "...")'
        )
    if "scenario" not in data and isinstance(data.get("case"), list):
        raise StudyError(f"{where}: is a regression suite file, not a study file (`cosim regress {where}`)")
    return parse_study(data, p.resolve(), where=where)


def parse_study(data: Mapping[str, Any], path: Path, where: str | None = None) -> StudySpec:
    from cosim.scenario import controllers as controller_registry
    from cosim.scenario import providers as provider_registry
    from cosim.scenario import weather_kinds

    CONTROLLERS = controller_registry().names()
    PROVIDERS, WEATHER_KINDS = provider_registry().names(), weather_kinds()

    where = str(path) if where is None else where

    def fail(key: str, what: str, got: object) -> StudyError:
        return StudyError(f"{where}: {key} {what} (got {_fmt(got)})")

    for k in data:
        if k not in STUDY_KEYS:
            raise StudyError(f"{where}: unknown key '{k}' (valid: {', '.join(STUDY_KEYS)})")
    name = data.get("name", path.name.removesuffix(".toml"))
    if not isinstance(name, str) or not name:
        raise fail("name", "must be a non-empty string", name)
    description = data.get("description", "")
    if not isinstance(description, str):
        raise fail("description", "must be a string", description)
    for key, text in (("name", name), ("description", description)):
        # a newline or other control character breaks the report's heading and tables
        if not text.isprintable():
            raise fail(key, "must be one line of printable text", text)
    if "scenario" not in data:
        raise StudyError(
            f"{where}: scenario is required (the base scenario file, relative to the study file)"
        )
    sc = data["scenario"]
    if not isinstance(sc, str):
        raise fail("scenario", "must be a path (string)", sc)
    scenario = (path.parent / Path(sc).expanduser()).resolve()
    if not scenario.is_file():
        raise fail("scenario", "file does not exist", str(scenario))
    try:
        base = tomllib.loads(scenario.read_text(encoding="utf-8-sig"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise fail("scenario", f"is not valid TOML ({exc})", str(scenario)) from None
    # the base alone must be a valid scenario: its own errors name its own file
    from cosim.scenario import ScenarioError, parse_scenario

    try:
        base_s = parse_scenario(base, scenario)
    except ScenarioError as exc:
        raise StudyError(f"{where}: scenario {scenario.name} is invalid: {exc}") from None

    def names(key: str, choices: Sequence[str], default: str) -> tuple[str, ...]:
        v = data.get(key, [default])
        if isinstance(v, str):
            v = [v]
        if not isinstance(v, list) or not v:
            raise fail(key, "must be a non-empty list of names", v)
        for i, x in enumerate(v):
            if x not in choices:
                raise fail(f"{key}[{i}]", f"must be one of {', '.join(choices)}", x)
        if len(set(v)) != len(v):
            raise fail(key, "lists a name twice", v)
        return tuple(v)

    controllers = names("controllers", CONTROLLERS, base_s.controller.name)
    perceptions = names("perceptions", PROVIDERS, base_s.perception.provider)
    weathers = names("weathers", WEATHER_KINDS, str(getattr(base_s.weather, "kind", "clear")))
    if "fixed_alpha_tube" in controllers and base_s.controller.alpha is None:
        pass  # with_overrides gives it alpha 0.1, as `cosim run --controller fixed_alpha_tube` does
    seeds_raw = data.get("seeds", [base_s.seed])
    if isinstance(seeds_raw, int) and not isinstance(seeds_raw, bool):
        seeds_raw = [seeds_raw]
    if (
        not isinstance(seeds_raw, list)
        or not seeds_raw
        or any(isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 2**31 for s in seeds_raw)
    ):
        raise fail("seeds", "must be a non-empty list of integers in [0, 2^31)", seeds_raw)
    if len(set(seeds_raw)) != len(seeds_raw):
        raise fail("seeds", "lists a seed twice", seeds_raw)
    render = data.get("render", True)
    if not isinstance(render, bool):
        raise fail("render", "must be true or false", render)
    if not render and "ensemble" in perceptions:
        raise fail("render", "must be true when perceptions include 'ensemble' (it needs the images)", render)

    sampler = _parse_sampler(data.get("sampler", {}), fail, where)
    axes_raw = data.get("axes", {})
    if not isinstance(axes_raw, Mapping):
        raise fail("axes", "must be a table of dotted scenario keys", axes_raw)
    axes = tuple(_parse_axis(k, v, sampler.kind, fail) for k, v in _flat_axes(axes_raw))
    if sampler.kind in ("random", "sobol", "cross_entropy") and not axes:
        raise fail("axes", f"needs at least one axis for sampler.kind = {sampler.kind!r}", {})
    spec = StudySpec(
        name=name,
        description=description,
        path=path,
        scenario=scenario,
        base=base,
        controllers=controllers,
        perceptions=perceptions,
        weathers=weathers,
        seeds=tuple(seeds_raw),
        render=render,
        sampler=sampler,
        axes=axes,
        shown=where,
    )
    # each axis must name a numeric key the scenario accepts: try its first value on the first combination.
    # cross_entropy draws its points round by round, so its list values and both ends of its ranges (the others
    # axes at the base's values) are tried too: a range the scenario refuses in part is refused now, not in the
    # middle of the search (a fixed design's points are all built, and so checked, before anything runs)
    first = spec.combinations()[0]
    for a in axes:
        if a.key == "seed":
            raise fail(
                'axes."seed"', "is a factor of its own: list the seeds in seeds = [...] instead", a.key
            )
        takes_alpha = ["alpha" in controller_registry().entry(c).meta.get("options", ()) for c in controllers]
        if a.key == "controller.alpha" and not any(takes_alpha):
            # the scenario keeps an alpha for a later --controller fixed_alpha_tube: here it changed nothing
            raise fail(
                'axes."controller.alpha"',
                f"applies to no controller of the study (controllers: {', '.join(controllers)}; an alpha is "
                "taken by fixed_alpha_tube)",
                a.key,
            )
        idle = _perception_axis_idle(a.key, perceptions, str(base_s.perception.box))
        if idle:
            # the episodes would differ in a setting no provider reads: identical results under distinct ids
            raise fail(f'axes."{a.key}"', f"changes nothing in this study: {idle}", a.key)
        try:
            _segments(a.key)
            if a.values is not None:
                probes = list(a.values) if sampler.kind == "cross_entropy" else [a.values[0]]
            elif a.levels:
                probes = [a.grid_values()[0]]  # a fixed design's points are all built before anything runs
            elif sampler.kind == "cross_entropy":
                probes = [a.from_unit(0.5), a.from_unit(0.0), a.from_unit(1.0 - 1e-12)]
            else:
                probes = [a.from_unit(0.5)]
            spec.episode(first, {a.key: probes[0]})
        except ValueError as exc:
            if isinstance(exc, StudyError) and "unknown key" not in str(exc):
                raise
            raise fail(
                f'axes."{a.key}"', f"is not a numeric key of scenario {scenario.name} ({exc})", a.key
            ) from None
        current = _get_dotted(base, a.key)
        if current is not None and not _is_num(current):
            raise fail(f'axes."{a.key}"', f"names a non-numeric scenario key of {scenario.name}", current)
        for v in probes[1:]:
            spec.episode(first, {a.key: v})  # the ends of the range: a StudyError names the axis and value
    return spec


BOXED_PROVIDERS = (
    "noisy",
    "ensemble",
)  # the providers whose state box reads lag_s / box_settings (oracle: none)


def _perception_axis_idle(key: str, perceptions: Sequence[str], box: str) -> str:
    """Why an axis on `perception.lag_s`, `perception.box_settings.*` or `perception.noisy.*` changes no episode of
    the study ("" when it does): the windowed box (the default) never reads lag_s, the paper's two_frame box reads
    no box_settings, two_frame_lead takes its window from lag_s, the oracle has no box at all, and only the noisy
    provider has an error model."""
    if key.startswith("perception.noisy.") and "noisy" not in perceptions:
        return f"only the noisy perception reads [perception.noisy] (perceptions: {', '.join(perceptions)})"
    if key != "perception.lag_s" and not key.startswith("perception.box_settings."):
        return ""
    if not any(p in BOXED_PROVIDERS for p in perceptions):
        return f"only the noisy and ensemble perceptions have a state box (perceptions: {', '.join(perceptions)})"
    if key == "perception.lag_s" and box == "windowed":
        return (
            "the windowed box (perception.box, the default) fits the relative speed over "
            "perception.box_settings.window_s; lag_s applies to box = 'two_frame' or 'two_frame_lead'"
        )
    if key != "perception.lag_s" and box == "two_frame":
        return "the paper's two_frame box (perception.box) reads no box_settings"
    if key == "perception.box_settings.window_s" and box == "two_frame_lead":
        return "box = 'two_frame_lead' takes its two frames perception.lag_s apart (window_s is not read)"
    return ""


def _parse_sampler(raw: Any, fail: Any, where: str) -> SamplerSpec:
    from cosim.study.samplers import SAMPLERS

    if not isinstance(raw, Mapping):
        raise fail("sampler", "must be a table", raw)
    for k in raw:
        if k not in SAMPLER_KEYS:
            raise StudyError(f"{where}: unknown key 'sampler.{k}' (valid: {', '.join(SAMPLER_KEYS)})")
    kind = raw.get("kind", "grid")
    if kind not in SAMPLERS:
        raise fail("sampler.kind", f"must be one of {', '.join(SAMPLERS)}", kind)
    # keys a kind never reads were accepted and ignored (a grid with samples = 5 ran its grid); their defaults
    # are accepted (e.g. `samples = 0` on a grid, as the acceptance checks write it)
    defaults = {"samples": 0, "seed": 0, "batch": 8, "elite_fraction": 0.3, "smoothing": 1.0}
    for k, d in defaults.items():
        if k not in raw or (raw[k] == d and not isinstance(raw[k], bool)):
            continue
        if k in ("batch", "elite_fraction", "smoothing") and kind != "cross_entropy":
            raise fail(f"sampler.{k}", f"only applies to kind = 'cross_entropy' (this is {kind!r})", raw[k])
        if k in ("samples", "seed") and kind == "grid":
            raise fail(
                f"sampler.{k}",
                "does not apply to kind = 'grid' (a grid runs every point of its axes, draws nothing)",
                raw[k],
            )
    samples = raw.get("samples", 0)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 0:
        raise fail("sampler.samples", "must be an integer >= 0", samples)
    if kind in ("random", "sobol", "cross_entropy") and samples < 1:
        raise fail("sampler.samples", f"must be >= 1 for kind = {kind!r}", samples)
    seed = raw.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise fail("sampler.seed", "must be an integer >= 0", seed)
    elite: Any = raw.get("elite_fraction", 0.3)
    if not _is_num(elite) or not 0.0 < float(elite) < 1.0:
        raise fail("sampler.elite_fraction", "must be in (0, 1)", elite)
    batch = raw.get("batch", 8)
    if isinstance(batch, bool) or not isinstance(batch, int) or batch < 2:
        raise fail("sampler.batch", "must be an integer >= 2", batch)
    smoothing: Any = raw.get("smoothing", 1.0)
    if not _is_num(smoothing) or not 0.0 < float(smoothing) <= 1.0:
        raise fail("sampler.smoothing", "must be in (0, 1]", smoothing)
    robustness = raw.get("robustness", DEFAULT_ROBUSTNESS)
    if not isinstance(robustness, str) or not re.fullmatch(r"[a-z_0-9]+( - d_s)?", robustness.strip()):
        raise fail("sampler.robustness", "must be a metric name, optionally followed by ' - d_s'", robustness)
    metric = robustness.strip().partition(" - ")[0]
    known = robustness_metrics()
    if metric not in known:
        # an unknown name reads as "never falsified" (inf) for every episode: the search would run blind
        raise fail(
            "sampler.robustness",
            f"names no numeric episode metric (e.g. {', '.join(known[:6])}, ...)",
            robustness,
        )
    return SamplerSpec(
        kind=kind,
        samples=samples,
        seed=seed,
        elite_fraction=float(elite),
        batch=batch,
        robustness=robustness.strip(),
        smoothing=float(smoothing),
    )


def robustness_metrics() -> list[str]:
    """The metric names a robustness may use: the numeric episode metrics of `cosim run` (cosim.metrics) and
    the traffic metrics a study episode adds."""
    from cosim.metrics import METRICS
    from cosim.study.traffic import TRAFFIC_KEYS

    first = ["min_gap_m", "min_ttc_s", "final_gap_m", "ssm_min_ttc_s", "interval_coverage", "box_coverage"]
    numeric = [
        k
        for k, m in METRICS.items()
        if "run" in m.producers and m.kind == "metric" and m.unit not in ("text", "mapping", "bool")
    ]
    return [k for k in first if k in numeric] + sorted(set(numeric) - set(first)) + list(TRAFFIC_KEYS)


RANGE_KEYS = ("low", "high", "levels")


def _flat_axes(raw: Mapping[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    """The [axes] entries under their dotted keys. TOML reads an unquoted dotted key (`lead.manoeuvre.decel_mps2 =
    [4, 8]`, or a `[axes.lead.manoeuvre]` table) as nested tables: a table with none of the range keys is such a
    nesting level (read as "axes.lead range takes low, high ... (got 'manoeuvre')" before), one with any is a range."""
    out: list[tuple[str, Any]] = []
    for k, v in raw.items():
        key = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, Mapping) and v and not any(r in v for r in RANGE_KEYS):
            out.extend(_flat_axes(v, key))
        else:
            out.append((key, v))
    return out


def _parse_axis(key: str, raw: Any, kind: str, fail: Any) -> Axis:
    k = f'axes."{key}"'
    try:
        _segments(key)
    except ValueError:
        raise fail(k, "is not a dotted scenario key such as ego[0].gap_m", key) from None
    if isinstance(raw, list):
        if not raw or not all(_is_num(x) for x in raw):
            raise fail(k, "must be a non-empty list of numbers", raw)
        if len(set(raw)) != len(raw):
            raise fail(k, "lists a value twice", raw)
        integer = all(isinstance(x, int) for x in raw)
        return Axis(key, values=tuple(float(x) for x in raw), integer=integer)
    if isinstance(raw, Mapping):
        for sub in raw:
            if sub not in ("low", "high", "levels"):
                raise fail(k, "range takes low, high and (grid) levels only", sub)
        low: Any = raw.get("low")
        high: Any = raw.get("high")
        if not _is_num(low) or not _is_num(high) or not float(low) < float(high):
            raise fail(k, "range needs numbers low < high", dict(raw))
        levels = raw.get("levels")
        if levels is not None and (isinstance(levels, bool) or not isinstance(levels, int) or levels < 1):
            raise fail(f"{k}.levels", "must be an integer >= 1", levels)
        if kind == "grid" and levels is None:
            raise fail(k, "is a range: a grid needs levels = K (or give a list of values)", dict(raw))
        integer = isinstance(low, int) and isinstance(high, int)
        return Axis(key, low=float(low), high=float(high), levels=levels, integer=integer)
    if _is_num(raw):
        return Axis(key, values=(float(raw),), integer=isinstance(raw, int))
    raise fail(k, "must be a list of values or a range { low, high }", raw)
