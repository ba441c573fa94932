"""Relative speed from a window of recent headway estimates, aware of the lead's acceleration (issue 8, items 1-2).

Pure numpy. Three state boxes share one form, ``xbar -+ (q r + m)``: a part that scales with the conformal quantile
q (``r``, as in Prop. 2) and a deterministic margin ``m`` that does not (the lead's unknown acceleration over the
lag). The derivation is in docs/lead_aware_box.md; in short:

- The lead's position seen from a fixed point is p_i = d_i + s_i, where s_i is the ego's travel since the first
  frame (odometry). Any estimate of the lead's speed that is a convex combination of the mean speeds between frames
  (the two-frame difference of Prop. 2, or the least-squares slope over a window) measures the lead's speed at an
  effective time ``lag_eff`` before now: L/2 for two frames L apart, (n - 1) h / 2 for an n-frame window.
- With the lead's acceleration in [b_min, b_max] over that window, the current lead speed lies in
  [slope + b_min lag_eff, slope + b_max lag_eff]: centre shift (b_min + b_max) lag_eff / 2, margin
  (b_max - b_min) lag_eff / 2. Exact for any acceleration history within the bounds.
- Estimation noise adds ``q r_dv``. For two frames (``two_frame_lead``) r_dv = (sigma + sigma') / L and the box keeps
  Prop. 2's guarantee >= 1 - 2 alpha from the two headway intervals. For a window (``windowed``) the slope's score
  ``max(0, |dv - c| - m) / s`` (s = sqrt(sum w_i^2 sigma_i^2)) is calibrated by split conformal prediction on
  calibration trajectories; ``r_dv = k s`` with ``k = max_alpha q_dv(alpha) / q_d(alpha)``, so that at every qhat
  the dv interval is at least the calibrated one at the miscoverage alpha_hat(qhat) that qhat certifies for the
  headway: box coverage >= 1 - 2 alpha_hat (union of two events of probability alpha_hat each).

`HeadwayGate` (plausibility) keeps a reachable set of the headway and the lead's speed and refuses estimates that
jump farther away than physics allows (a close lead does not become free road in one frame).

Example:
    >>> import numpy as np
    >>> est = WindowedRelativeSpeed(BoxSettings(), step_s=0.1)
    >>> for k in range(6):  # lead 20 m ahead at constant speed 10 m/s, ego at 10 m/s
    ...     box = est.update(mu=20.0, sigma=0.2, speed_mps=10.0, accel_mps2=0.0)
    >>> round(box.dv_centre, 5), round(box.dv_margin, 5)  # true dv 0: centre shifted towards braking
    (-0.85125, 1.60125)
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "BOX_NAMES",
    "calibration_scores",
    "clip_dv",
    "dv_box",
    "ego_travel",
    "BoxSettings",
    "DvBox",
    "HeadwayGate",
    "WindowedRelativeSpeed",
    "dv_scale_factor",
    "lead_margin",
    "relative_speed_score",
    "simulate_calibration_windows",
    "window_slope",
]

FloatArray = NDArray[np.float64]

BOX_NAMES = ("windowed", "two_frame_lead", "two_frame")
"""State boxes by name (scenario key ``perception.box``): ``windowed`` (default: least-squares window, calibrated
relative speed, lead-acceleration margin), ``two_frame_lead`` (Prop. 2 plus the lead-acceleration margin),
``two_frame`` (the paper's Prop. 2 box, exactly)."""

G_MPS2 = 9.81


@dataclass(frozen=True)
class BoxSettings:
    """Settings of the lead-aware state box, the windowed relative speed and the plausibility gate."""

    lead_accel_min_mps2: float = -G_MPS2
    """Hardest braking of the lead over the lag (m/s^2): friction coefficient 1.0 on dry asphalt times g, the upper
    end of what tyres deliver (a lead cannot brake harder than physics allows)."""
    lead_accel_max_mps2: float = 3.0
    """Strongest acceleration of the lead (m/s^2): above what passenger cars reach at speed (2-3 m/s^2)."""
    window_s: float = 0.5
    """Span of the least-squares window of the ``windowed`` box (s): 0.5 s = 6 frames at 0.1 s. Shorter windows
    react faster but are noisier; 0.5-0.6 s minimises the total half-width at the shipped ensemble's sigma."""
    lead_speed_max_mps: float = 50.0
    """Physical upper bound of the lead's speed (m/s): the dv box is clipped to [-v_ego, this - v_ego]."""
    close_range_m: float = 2.0
    """Below this headway the camera is outside its training range (the ensemble overestimates several-fold):
    a track in close range is never released to a farther estimate by a timeout, only by physics (m)."""
    gate_alpha: float = 0.005
    """Miscoverage of the intervals the plausibility gate compares (a check for impossible jumps, not a coverage
    claim: wide intervals, so that ordinary estimation noise never trips it)."""
    hold_max_s: float = 1.0
    """Longest time an estimate that jumps farther than physics allows is refused outside close range (s): a lead
    that really left (a lane change) is accepted after it."""

    def __post_init__(self) -> None:
        checks = (
            ("lead_accel_min_mps2", self.lead_accel_min_mps2 <= 0.0, "must be <= 0"),
            ("lead_accel_max_mps2", self.lead_accel_max_mps2 >= 0.0, "must be >= 0"),
            # a window of seconds averages over the lead's own manoeuvres (and its calibration was fitted for 0.5 s)
            ("window_s", 0.0 < self.window_s <= 5.0, "must be in (0, 5] s"),
            ("lead_speed_max_mps", self.lead_speed_max_mps > 0.0, "must be > 0"),
            ("close_range_m", self.close_range_m >= 0.0, "must be >= 0"),
            ("hold_max_s", self.hold_max_s >= 0.0, "must be >= 0"),
            ("gate_alpha", 0.0 < self.gate_alpha < 0.5, "must be in (0, 0.5)"),
        )
        for name, ok, what in checks:
            value = getattr(self, name)
            if not (ok and math.isfinite(value)):
                raise ValueError(f"{name} {what} and finite (got {value!r})")


def lead_margin(settings: BoxSettings, lag_eff_s: float) -> tuple[float, float]:
    """(centre shift, margin) of the current relative speed around a speed measured lag_eff_s ago (m/s)."""
    lo, hi = settings.lead_accel_min_mps2 * lag_eff_s, settings.lead_accel_max_mps2 * lag_eff_s
    return 0.5 * (lo + hi), 0.5 * (hi - lo)


def ego_travel(speed_now: float, accels: ArrayLike, step_s: float, integration: str) -> FloatArray:
    """Ego travel from the first frame to each frame (n,), for the n - 1 accelerations applied between frames."""
    a = np.asarray(accels, dtype=np.float64).ravel()
    # speed at each frame, reconstructed backwards from the current speed
    v = speed_now - step_s * np.concatenate([np.cumsum(a[::-1])[::-1], [0.0]])
    if integration == "euler":
        steps = v[1:] * step_s
    elif integration == "ballistic":
        steps = v[:-1] * step_s + 0.5 * a * step_s * step_s
    else:
        raise ValueError(f"integration must be 'ballistic' or 'euler', got {integration!r}")
    return np.concatenate([[0.0], np.cumsum(steps)])


def window_slope(n: int, step_s: float) -> FloatArray:
    """Least-squares slope weights w (n,) for n equally spaced frames: slope = w @ p."""
    if n < 2:
        raise ValueError(f"a slope needs at least 2 frames (got {n})")
    t = np.arange(n, dtype=np.float64) * step_s
    tc = t - t.mean()
    return tc / float(tc @ tc)


@dataclass(frozen=True)
class DvBox:
    """The relative-speed part of the box: dv in [centre - q scale - margin, centre + q scale + margin]."""

    dv_centre: float
    """Centre (m/s), including the lead-acceleration shift."""
    dv_scale: float
    """Noise scale s (m/s per unit quantile of the dv score)."""
    dv_margin: float
    """Deterministic lead-acceleration margin (m/s)."""
    lag_eff_s: float
    """How long ago the measured speed applies (s); 0 when no speed could be measured yet."""
    frames: int
    """Frames used (1 = none yet: the box is the physical range only)."""


def relative_speed_score(
    dv_true: ArrayLike, box_centre: ArrayLike, scale: ArrayLike, margin: ArrayLike
) -> FloatArray:
    """Nonconformity score of the windowed relative speed: max(0, |dv - c| - m) / s (0 inside the margin)."""
    excess = np.abs(np.asarray(dv_true, np.float64) - np.asarray(box_centre, np.float64)) - np.asarray(margin)
    return np.maximum(excess, 0.0) / np.asarray(scale, np.float64)


def _quantile(sorted_scores: FloatArray, alpha: float) -> float:
    n = sorted_scores.size
    k = math.ceil(round((n + 1) * (1.0 - alpha), 9))
    return math.inf if k > n else float(sorted_scores[max(k, 1) - 1])


def dv_scale_factor(
    dv_scores: ArrayLike, headway_scores: ArrayLike, alphas: ArrayLike | None = None
) -> float:
    """k = max over alpha of q_dv(alpha) / q_d(alpha): q r_dv = q k s >= q_dv(alpha_hat(q)) s for every q whose
    certified miscoverage alpha_hat(q) lies in the grid (default 0.01-0.5 where both quantiles are finite)."""
    sd = np.sort(np.asarray(dv_scores, np.float64))
    sh = np.sort(np.asarray(headway_scores, np.float64))
    if sd.size == 0 or sh.size == 0:
        raise ValueError("dv_scale_factor needs non-empty dv and headway scores")
    grid = np.linspace(0.01, 0.5, 50) if alphas is None else np.asarray(alphas, np.float64)
    k = 0.0
    for a in grid:
        qd, qh = _quantile(sd, float(a)), _quantile(sh, float(a))
        if math.isfinite(qd) and math.isfinite(qh) and qh > 0.0:
            k = max(k, qd / qh)
    if k == 0.0 and not np.all(sd == 0.0):
        raise ValueError("dv_scale_factor: no alpha in the grid has finite quantiles (too few scores)")
    return k


class WindowedRelativeSpeed:
    """Per-ego history of (mu, sigma) and applied accelerations -> the lead-aware relative-speed box.

    ``mode="windowed"``: least-squares slope over ``window_s``; ``mode="two_frame_lead"``: the two frames
    ``window_s`` apart (Prop. 2's difference). Before the window is full the frames available are used (a shorter
    lag: more noise, a smaller margin); with a single frame the relative speed is unknown (physical range only).
    """

    def __init__(
        self, settings: BoxSettings, step_s: float, *, mode: str = "windowed", integration: str = "euler"
    ) -> None:
        if mode not in ("windowed", "two_frame_lead"):
            raise ValueError(f"mode must be 'windowed' or 'two_frame_lead' (got {mode!r})")
        if not step_s > 0:
            raise ValueError(f"step_s must be > 0 (got {step_s!r})")
        self.settings = settings
        self.step_s = float(step_s)
        self.mode = mode
        self.integration = integration
        self.window_steps = max(1, round(settings.window_s / step_s))
        self.estimates: deque[tuple[float, float]] = deque(maxlen=self.window_steps + 1)
        self.accels: deque[float] = deque(maxlen=self.window_steps)

    def reset(self) -> None:
        self.estimates.clear()
        self.accels.clear()

    def update(self, mu: float, sigma: float, speed_mps: float, accel_mps2: float) -> DvBox:
        """Add this frame's estimate (``accel_mps2``: applied over the step that just ended) -> the dv box."""
        if self.estimates:
            self.accels.append(accel_mps2)
        self.estimates.append((mu, sigma))
        return self.box(speed_mps)

    def box(self, speed_mps: float) -> DvBox:
        mus = np.array([e[0] for e in self.estimates])
        sig = np.array([e[1] for e in self.estimates])
        accels = list(self.accels)[-(len(mus) - 1) :] if len(mus) > 1 else []
        return dv_box(mus, sig, speed_mps, accels, self.step_s, self.settings, self.mode, self.integration)


def dv_box(
    mus: FloatArray,
    sigmas: FloatArray,
    speed_mps: float,
    accels: ArrayLike,
    step_s: float,
    settings: BoxSettings,
    mode: str = "windowed",
    integration: str = "euler",
) -> DvBox:
    """The dv box from n frames (oldest first) of (mu, sigma) and the n - 1 ego accelerations between them."""
    n = len(mus)
    if n < 2:
        return DvBox(0.0, 0.0, 0.0, 0.0, n)
    sig = np.asarray(sigmas, np.float64)
    p = np.asarray(mus, np.float64) + ego_travel(speed_mps, accels, step_s, integration)
    if mode == "windowed":
        w = window_slope(n, step_s)
        scale = float(np.sqrt(np.sum(w * w * sig * sig)))
    elif mode == "two_frame_lead":
        w = np.zeros(n)
        w[0], w[-1] = -1.0, 1.0
        w /= (n - 1) * step_s
        scale = float((sig[0] + sig[-1]) / ((n - 1) * step_s))  # Prop. 2's r_dv
    else:
        raise ValueError(f"mode must be 'windowed' or 'two_frame_lead' (got {mode!r})")
    lag_eff = 0.5 * (n - 1) * step_s
    shift, margin = lead_margin(settings, lag_eff)
    return DvBox(float(w @ p) - speed_mps + shift, scale, margin, lag_eff, n)


def clip_dv(lo: float, hi: float, speed_mps: float, settings: BoxSettings) -> tuple[float, float]:
    """Intersect [lo, hi] with the physical range of dv: the lead neither reverses nor exceeds its top speed."""
    plo, phi = -speed_mps, settings.lead_speed_max_mps - speed_mps
    lo2, hi2 = max(lo, plo), min(hi, phi)
    if lo2 > hi2:  # the estimate lies outside physics altogether: keep the physical range (honest "unknown")
        return plo, phi
    return lo2, hi2


class HeadwayGate:
    """Plausibility of headway estimates: a reachable set [d_lo, d_hi] of the headway, propagated with the lead's
    speed interval (its acceleration bounded by `BoxSettings`) and the ego's odometry.

    An interval estimate [mu -+ q sigma] that overlaps the set, or lies closer than it (a cut-in, a lead missed
    before: conservative), is accepted and resets the set. One that lies wholly *farther* than physics allows is
    refused: the set is reported instead (centre and half-width: held and widened each step), until the estimate
    becomes consistent or, outside close range, `hold_max_s` has passed (a lead that really left). In close range
    (the set's lower end below `close_range_m`) no timeout releases it.
    """

    def __init__(self, settings: BoxSettings, step_s: float) -> None:
        self.settings = settings
        self.step_s = float(step_s)
        self.d: tuple[float, float] | None = None
        self.v_lead: tuple[float, float] | None = None
        self.held_steps = 0

    def reset(self) -> None:
        self.d, self.v_lead, self.held_steps = None, None, 0

    def check(self, lo: float, hi: float, speed_mps: float, accel_mps2: float) -> tuple[float, float, str]:
        """This frame's estimate interval -> (accepted interval lo, hi, status "ok" | "held" | "close_range")."""
        s, h = self.settings, self.step_s
        if self.d is not None and self.v_lead is not None:
            # propagate the previous set over one step (ego: odometry; lead: bounded acceleration, no reversing)
            v_prev = speed_mps - accel_mps2 * h
            ego = 0.5 * (v_prev + speed_mps) * h
            vl_lo = max(0.0, self.v_lead[0] + s.lead_accel_min_mps2 * h)
            vl_hi = min(s.lead_speed_max_mps, self.v_lead[1] + s.lead_accel_max_mps2 * h)
            d_lo = self.d[0] + self.v_lead[0] * h + 0.5 * s.lead_accel_min_mps2 * h * h - ego
            d_hi = self.d[1] + self.v_lead[1] * h + 0.5 * s.lead_accel_max_mps2 * h * h - ego
            d_lo = max(d_lo, self.d[0] - ego)  # a lead that stops within the step still does not reverse
            d_lo = max(0.0, d_lo)
            if lo > d_hi and math.isfinite(d_hi):
                close = d_lo < s.close_range_m
                timeout = self.held_steps * h >= s.hold_max_s
                if close or not timeout:
                    self.held_steps += 1
                    self.d, self.v_lead = (d_lo, d_hi), (vl_lo, vl_hi)
                    return d_lo, d_hi, "close_range" if close else "held"
        self.held_steps = 0
        self.d = (lo, hi)
        return lo, hi, "ok"

    def set_lead_speed(self, lo: float, hi: float) -> None:
        """Lead speed interval of the accepted estimate (from the dv box plus the ego's speed)."""
        self.v_lead = (max(0.0, lo), min(self.settings.lead_speed_max_mps, max(hi, 0.0)))


def simulate_calibration_windows(
    n: int,
    rng: np.random.Generator,
    *,
    frames: int,
    step_s: float,
    headway_range_m: tuple[float, float] = (2.0, 70.0),
    lead_accel_range_mps2: tuple[float, float] = (-4.0, 2.0),
    ego_accel_range_mps2: tuple[float, float] = (-3.0, 2.0),
    speed_range_mps: tuple[float, float] = (0.0, 25.0),
    integration: str = "euler",
) -> dict[str, FloatArray]:
    """Random short calibration trajectories of ``frames`` frames (lead and ego with piecewise-constant
    accelerations; the lead's acceleration switches once at a random frame; speeds clipped at 0): arrays
    ``headway_m`` (n, frames), ``ego_speed_mps`` (n, frames), ``ego_accel_mps2`` (n, frames - 1) (applied between
    frames), ``dv_true_mps`` (n,) at the last frame. Trajectories whose headway leaves the range are redrawn."""
    out: dict[str, list[FloatArray]] = {k: [] for k in ("headway_m", "ego_speed_mps", "ego_accel_mps2", "dv")}
    got = 0
    while got < n:
        m = 2 * (n - got) + 16
        vl = rng.uniform(*speed_range_mps, m)
        ve = rng.uniform(*speed_range_mps, m)
        d0 = rng.uniform(*headway_range_m, m)
        a1 = rng.uniform(*lead_accel_range_mps2, m)
        a2 = rng.uniform(*lead_accel_range_mps2, m)
        switch = rng.integers(0, frames, m)
        ae = rng.uniform(*ego_accel_range_mps2, m)
        d = np.empty((m, frames))
        v_e = np.empty((m, frames))
        a_e = np.empty((m, frames - 1))
        d[:, 0], v_e[:, 0] = d0, ve
        for i in range(1, frames):
            al = np.where(i - 1 < switch, a1, a2)
            vl_new = np.maximum(vl + al * step_s, 0.0)
            ve_new = np.maximum(v_e[:, i - 1] + ae * step_s, 0.0)
            a_e[:, i - 1] = (ve_new - v_e[:, i - 1]) / step_s
            if integration == "euler":
                dl, de = vl_new * step_s, ve_new * step_s
            else:
                dl, de = 0.5 * (vl + vl_new) * step_s, 0.5 * (v_e[:, i - 1] + ve_new) * step_s
            d[:, i] = d[:, i - 1] + dl - de
            v_e[:, i] = ve_new
            vl = vl_new
        ok = (d.min(axis=1) >= headway_range_m[0]) & (d.max(axis=1) <= headway_range_m[1])
        take = np.flatnonzero(ok)[: n - got]
        out["headway_m"].append(d[take])
        out["ego_speed_mps"].append(v_e[take])
        out["ego_accel_mps2"].append(a_e[take])
        out["dv"].append(vl[take] - v_e[take, -1])
        got += take.size
    return {
        "headway_m": np.concatenate(out["headway_m"]),
        "ego_speed_mps": np.concatenate(out["ego_speed_mps"]),
        "ego_accel_mps2": np.concatenate(out["ego_accel_mps2"]),
        "dv_true_mps": np.concatenate(out["dv"]),
    }


def calibration_scores(
    windows: dict[str, FloatArray],
    mu: FloatArray,
    sigma: FloatArray,
    settings: BoxSettings,
    step_s: float,
    *,
    integration: str = "euler",
) -> FloatArray:
    """Sorted dv scores of calibration windows given the estimator's (mu, sigma) on every frame (n, frames)."""
    n, frames = mu.shape
    dv = np.asarray(windows["dv_true_mps"], np.float64)
    scores = np.empty(n)
    for j in range(n):
        box = dv_box(
            mu[j],
            sigma[j],
            float(windows["ego_speed_mps"][j, -1]),
            windows["ego_accel_mps2"][j],
            step_s,
            settings,
            "windowed",
            integration,
        )
        scores[j] = float(relative_speed_score(dv[j], box.dv_centre, max(box.dv_scale, 1e-12), box.dv_margin))
    return np.sort(scores)
