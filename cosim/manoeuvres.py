"""Parametric lead manoeuvres: ``[lead.manoeuvre]`` in a scenario, an alternative to ``lead.profile``.

A manoeuvre compiles to the same piecewise-linear (t_s, v_mps) profile a scripted lead already follows, with a knot
at every change of acceleration, so the deceleration SUMO applies is exactly the one asked for (the session sets
the lead's speed to the profile's value at the end of each step, with SUMO's checks off). Study axes such as
``lead.manoeuvre.decel_mps2`` are ordinary numeric keys.

Adding a manoeuvre: a frozen, keyword-only dataclass whose fields use `cosim.schema.setting` (doc, unit, bounds:
the scenario reader and the README table read them), with ``profile(v0_mps, until_s)`` and ``check(v0_mps)``,
registered in `MANOEUVRES` under its ``kind``.

    >>> b = Brake(at_s=3.0, decel_mps2=6.0)
    >>> b.profile(18.0, until_s=20.0)
    ((0.0, 3.0, 6.0), (18.0, 18.0, 0.0))
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, Protocol

from cosim.schema import REQUIRED, setting
from perception.registry import Registry

__all__ = ["MANOEUVRES", "Brake", "Manoeuvre", "StopAndGo"]

Knots = tuple[tuple[float, ...], tuple[float, ...]]


class Manoeuvre(Protocol):
    kind: ClassVar[str]

    def profile(self, v0_mps: float, until_s: float) -> Knots:
        """(t_s, v_mps) knots from t = 0 (speed v0_mps) up to at least until_s; held after the last knot."""
        ...

    def check(self, v0_mps: float) -> tuple[str, str, float] | None:
        """(field, what is wrong, value) when the parameters do not fit a lead starting at v0_mps, else None."""
        ...


MANOEUVRES: Registry[type[Manoeuvre]] = Registry("lead manoeuvre")
"""kind -> manoeuvre class (``[lead.manoeuvre] kind = ...``)."""


def _dedupe(ts: list[float], vs: list[float]) -> Knots:
    """Drop knots that repeat the previous time (zero-length phases)."""
    out_t: list[float] = []
    out_v: list[float] = []
    for t, v in zip(ts, vs):
        if out_t and t <= out_t[-1] + 1e-12:
            out_v[-1] = v
            continue
        out_t.append(float(t))
        out_v.append(float(v))
    return tuple(out_t), tuple(out_v)


@MANOEUVRES.register(
    "brake", summary="cruise, brake at a constant deceleration to a lower speed, hold, resume"
)
@dataclass(frozen=True, kw_only=True)
class Brake:
    """Cruise at the lead's start speed, brake at ``decel_mps2`` from ``at_s`` down to ``to_speed_mps``, hold it
    for ``hold_s``, then accelerate back to the start speed at ``resume_accel_mps2``."""

    kind: ClassVar[str] = "brake"
    decel_mps2: float = setting(REQUIRED, "braking deceleration, the magnitude (m/s^2)", gt=0.0, le=15.0)
    at_s: float = setting(0.0, "time the braking starts (s)", ge=0.0)
    to_speed_mps: float = setting(0.0, "speed braked to (m/s); below the lead's start speed", ge=0.0)
    hold_s: float = setting(
        math.inf, "time held at to_speed_mps before resuming (s; inf: held to the end)", ge=0.0
    )
    resume_accel_mps2: float = setting(
        2.0, "acceleration back to the start speed after hold_s (m/s^2)", gt=0.0, le=15.0
    )

    def check(self, v0_mps: float) -> tuple[str, str, float] | None:
        if not self.to_speed_mps < v0_mps:
            return "to_speed_mps", f"must be below the lead's start speed {v0_mps:g} m/s", self.to_speed_mps
        return None

    def profile(self, v0_mps: float, until_s: float) -> Knots:
        t_stop = self.at_s + (v0_mps - self.to_speed_mps) / self.decel_mps2
        ts = [0.0, self.at_s, t_stop]
        vs = [v0_mps, v0_mps, self.to_speed_mps]
        if math.isfinite(self.hold_s):
            t_go = t_stop + self.hold_s
            ts += [t_go, t_go + (v0_mps - self.to_speed_mps) / self.resume_accel_mps2]
            vs += [self.to_speed_mps, v0_mps]
        return _dedupe(ts, vs)


@MANOEUVRES.register("stop_and_go", summary="periodic cycles between the start speed and a low speed")
@dataclass(frozen=True, kw_only=True)
class StopAndGo:
    """Cycles between the lead's start speed and ``low_speed_mps``: each ``period_s`` starting at ``at_s`` it brakes
    at ``decel_mps2``, dwells ``dwell_s`` at the low speed, accelerates back at ``accel_mps2`` and cruises."""

    kind: ClassVar[str] = "stop_and_go"
    period_s: float = setting(30.0, "time from one braking start to the next (s)", gt=0.0)
    dwell_s: float = setting(5.0, "time held at low_speed_mps in each cycle (s)", ge=0.0)
    low_speed_mps: float = setting(0.0, "the low speed of each cycle (m/s)", ge=0.0)
    decel_mps2: float = setting(2.0, "braking deceleration, the magnitude (m/s^2)", gt=0.0, le=15.0)
    accel_mps2: float = setting(1.5, "acceleration back to the start speed (m/s^2)", gt=0.0, le=15.0)
    at_s: float = setting(0.0, "time the first cycle's braking starts (s)", ge=0.0)

    def check(self, v0_mps: float) -> tuple[str, str, float] | None:
        if not self.low_speed_mps < v0_mps:
            return "low_speed_mps", f"must be below the lead's start speed {v0_mps:g} m/s", self.low_speed_mps
        dv = v0_mps - self.low_speed_mps
        busy = dv / self.decel_mps2 + self.dwell_s + dv / self.accel_mps2
        if busy > self.period_s + 1e-9:
            return (
                "period_s",
                f"must fit braking, dwell and acceleration ({busy:g} s at these rates)",
                self.period_s,
            )
        return None

    def profile(self, v0_mps: float, until_s: float) -> Knots:
        dv = v0_mps - self.low_speed_mps
        t_dec, t_acc = dv / self.decel_mps2, dv / self.accel_mps2
        ts, vs = [0.0], [v0_mps]
        t0 = self.at_s
        while t0 <= until_s:
            ts += [t0, t0 + t_dec, t0 + t_dec + self.dwell_s, t0 + t_dec + self.dwell_s + t_acc]
            vs += [v0_mps, self.low_speed_mps, self.low_speed_mps, v0_mps]
            t0 += self.period_s
        return _dedupe(ts, vs)
