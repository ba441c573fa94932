"""The co-simulation step loop: SUMO state -> render -> perception (batched over egos) -> state box -> controller
-> apply_acceleration -> SUMO step, one synchronised 0.1 s step at a time, for N equipped egos.

Two rates stay apart: the SUMO step (`Scenario.step_s`, 0.1 s) is the control period; the MPC's internal prediction
step (`MPCSettings`, dt = 1 s in the paper) belongs to the controller. The MPC is re-solved every SUMO step (the
paper's asynchronous updating scheme). `CoSimLoop.step` returns one typed `StepRecord` per ego; the episode ends at
the first collision involving an ego (recorded in the last records and in `CoSimLoop.collision`).
"""

from __future__ import annotations

import dataclasses
import math
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from cosim.controllers import EgoController, make_controllers
from cosim.providers import (
    Odometry,
    Perception,
    PerceptionProvider,
    TruthView,
    fault_perception,
    invalid_estimate,
    make_provider,
)
from perception.presence import FREE_ROAD_TOLERANCE_M

REPORT_ALPHA = 0.1
"""Miscoverage of the reported conformal interval and box (trace, metrics, figure, video): the 90 % interval."""


@dataclass(frozen=True)
class OODFallback:
    """What an ego does while its perception's OOD monitor alarms (documented in docs/ood.md).

    From the first alarm until `hold_s` after the last one, the ego (1) raises a take-over request (the
    ``takeover_request`` trace column: the driver is asked to take over), (2) tracks a lower set speed
    (`v_set_factor` times its own) and (3) keeps a longer time gap, raised in `time_gap_levels_s` steps only as
    far as the current estimated gap already allows (a jump to 2 s at a short gap would make the tube infeasible
    and brake at a_min in a live lane). (4) When the request has stood for `driver_takeover_s`, the driver takes
    over (a modelled attentive driver: SUMO's car-following model of the ego's vehicle type, with SUMO's safety
    checks on and a driver's acceleration limits (`cosim.session.DRIVER_ACCEL_MPS2`), sees the road itself) until
    the request ends -- and, once the driver has the wheel, until the monitor has stayed quiet for
    `resume_after_s`; for `resume_after_s` after a hand-back, a plan braking harder than `resume_brake_mps2`
    gives the wheel back to the (still attentive) driver at once. The ``driver`` trace column and the
    ``driver_steps`` metric show every step the vehicle was not driven by the controller. Without it, a perception
    whose estimate is unusable (e.g. the paper's clear-only ensemble at night: sigma ~15 m) leaves the safe
    controller no choice but braking to a stop in a live lane.
    """

    v_set_factor: float = 0.75
    """Fallback set speed as a fraction of the ego's own (0, 1]."""
    time_gap_levels_s: tuple[float, ...] = (1.0, 1.5, 2.0)
    """Fallback time gaps (s), ascending; the largest that the estimated gap satisfies is used (never below
    the ego's own time gap)."""
    hold_s: float = 2.0
    """The fallback holds this long after the last alarm (no chatter on single frames)."""
    driver_takeover_s: float | None = 2.0
    """Take-over time: the driver drives from this long after the request began until it ends (s; None: no
    driver model, the fallback controller drives on). 2 s is at the short end of measured take-over times
    (about 2-3.5 s for prepared drivers in driving-simulator studies, e.g. Gold et al. 2013, Eriksson and
    Stanton 2017): the controller brakes as it must in the meantime."""
    close_range_takeover_s: float | None = 1.0
    """A close target the camera cannot resolve requests a take-over like an alarm: once the plausibility gate
    has held a track in close range (``close_range``: no reading is trusted to release it) this long in a row (s;
    None: never). Without it a lead that cut in within a metre or two, misread as closer than it is, can hold
    the ego at a standstill in a live lane until the track's reachable set catches up with the true gap."""
    resume_after_s: float = 5.0
    """Once the driver has taken over on an alarm, the request stands (and the driver drives) until no alarm has
    come for this long (s, >= `hold_s`): the controller takes back only from a monitor that has stayed quiet.
    A monitor that flickers on an out-of-distribution road (the paper's clear-only ensemble on a 200 m curve:
    alarm-free runs of 1-3 s between alarms) otherwise hands its unusable estimate back to the controller after
    `hold_s`, which then brakes toward a stop in a live lane while the next request's take-over time runs."""
    resume_brake_mps2: float = 2.0
    """For `resume_after_s` after a hand-back the driver is still attentive and takes the wheel again at the
    first plan braking harder than this (m/s^2, a magnitude), a contingency or an untrusted estimate; the quiet
    time then starts again. So the controller never brakes out of a situation it was handed."""
    resume_speed_mps: float = 5.0
    """After a close-range take-over the controller takes back only once the camera's track is out of close
    range *and* the driver drives at least this fast (m/s): a driver standing behind a stopped lead keeps the
    vehicle (the camera reads such a lead as far away, so the controller must not take back there)."""

    def __post_init__(self) -> None:
        if not 0.0 < self.v_set_factor <= 1.0:
            raise ValueError(f"OODFallback.v_set_factor must be in (0, 1] (got {self.v_set_factor})")
        lv = tuple(float(x) for x in self.time_gap_levels_s)
        if not lv or any(x < 0 for x in lv) or list(lv) != sorted(lv):
            raise ValueError(f"OODFallback.time_gap_levels_s must be ascending and >= 0 (got {lv})")
        if not self.hold_s >= 0.0:
            raise ValueError(f"OODFallback.hold_s must be >= 0 (got {self.hold_s})")
        if self.driver_takeover_s is not None and not self.driver_takeover_s >= 0.0:
            raise ValueError(
                f"OODFallback.driver_takeover_s must be >= 0 or None (got {self.driver_takeover_s})"
            )
        if self.close_range_takeover_s is not None and not self.close_range_takeover_s >= 0.0:
            raise ValueError(
                f"OODFallback.close_range_takeover_s must be >= 0 or None (got {self.close_range_takeover_s})"
            )
        if not (math.isfinite(self.resume_after_s) and self.resume_after_s >= self.hold_s):
            raise ValueError(
                f"OODFallback.resume_after_s must be finite and >= hold_s = {self.hold_s} (got {self.resume_after_s})"
            )
        if not (self.resume_brake_mps2 >= 0.0 and math.isfinite(self.resume_brake_mps2)):
            raise ValueError(
                f"OODFallback.resume_brake_mps2 must be >= 0 and finite (got {self.resume_brake_mps2})"
            )
        if not (self.resume_speed_mps >= 0.0 and math.isfinite(self.resume_speed_mps)):
            raise ValueError(
                f"OODFallback.resume_speed_mps must be >= 0 and finite (got {self.resume_speed_mps})"
            )


@dataclass(frozen=True)
class LoopSettings:
    """How the loop runs (the scenario says what runs)."""

    render: bool = True
    """Render the stereo pair of every ego every step (False: faster, only for providers that need no frames)."""
    report_alpha: float = REPORT_ALPHA
    """Miscoverage level of the reported interval `mu -+ q(alpha) sigma` and box (not the controller's)."""
    scene_range_m: float = 150.0
    """Vehicles within this distance of an ego are handed to its renderer (m)."""
    stop_on_collision: bool = True
    """End the episode at the first collision involving an ego."""
    ood_fallback: OODFallback | None = OODFallback()
    """Fallback on an OOD alarm (None: alarms are recorded and the take-over requested, the controller
    unchanged)."""
    check_frames: bool = True
    """Detect frozen and blank camera frames (for providers that read the frames) and fail safe on them."""
    frozen_min_speed_mps: float = 1.0
    """A frame identical to the previous one is "frozen" only while the ego moves at least this fast (m/s): a
    standing ego in clear weather legitimately sees the same noise-free image twice."""
    blank_max_range: int = 2
    """A frame whose pixel values span at most this many levels (max - min over all channels) is blank."""


@dataclass(frozen=True)
class StepTimings:
    """Wall time of the stages of one step. Perception and SUMO are per step (batched); render, control per ego."""

    render_ms: float
    perception_ms: float
    control_us: float
    sumo_ms: float
    step_ms: float


@dataclass(frozen=True)
class StepRecord:
    """What happened to one ego over one SUMO step starting at `time_s`."""

    step: int
    time_s: float
    ego_id: str
    truth: Any
    """`cosim.session.EgoTruth` at `time_s` (before the step)."""
    lead_in_range: bool
    """A lead exists within the provider's range (interval and box coverage count only these steps)."""
    estimate: Perception
    interval: tuple[float, float]
    """Conformal interval of the headway at `report_alpha` (m)."""
    box_half: NDArray[np.float64]
    """Box half-widths at `report_alpha`: q(alpha) * r."""
    plan: Any
    """`control.Plan`, or None for a controller SUMO runs itself."""
    command_mps2: float
    """Acceleration commanded to SUMO (for sumo_acc: what SUMO chose)."""
    applied_mps2: float
    """Acceleration SUMO actually applied over the step (speed change / step_s)."""
    status: str
    min_ttc_s: float
    """Smallest time-to-collision of this ego so far (s; inf when never closing)."""
    collided: bool
    timings: StepTimings
    ood_score: float = math.nan
    """The perception OOD monitor's score of this ego's frame (NaN without a monitor)."""
    ood_alarm: bool = False
    """The frame was flagged out of distribution."""
    takeover_request: bool = False
    """The OOD fallback was active this step (take-over requested; `OODFallback`)."""
    driver: bool = False
    """The driver drove this step (the take-over completed; `OODFallback.driver_takeover_s`): no plan."""
    fault: str = ""
    """Why perception was not trusted at this step ("" when it was; `cosim.providers.FAULTS`): the loop then
    commanded the fail-safe a_min (status "fault") instead of solving the MPC."""
    stop_distance_m: float = math.nan
    """The controller's d_s (m; NaN for a controller without one): for the open-loop check of the plan."""
    time_gap_s: float = math.nan
    """The controller's time gap T_s (s; NaN without one)."""
    free_road: bool | None = None
    """No lead within the provider's range and perception trusted: whether the estimate read free road (at or
    beyond ``range_m - perception.presence.FREE_ROAD_TOLERANCE_M``); None on the other steps. False is a phantom
    lead: the controller then slows for a vehicle that is not there."""


def _finite_or_none(x: Any) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


class CoSimLoop:
    """Closed loop over an open `cosim.session.SumoSession` for all its egos."""

    def __init__(
        self,
        session: Any,
        provider: PerceptionProvider,
        controllers: dict[str, EgoController],
        *,
        step_s: float,
        duration_s: float,
        seed: int,
        renderer: Any | None = None,
        settings: LoopSettings | None = None,
    ) -> None:
        self.session = session
        self.provider = provider
        self.controllers = controllers
        self.renderer = renderer
        self.settings = settings or LoopSettings()
        self.step_s = float(step_s)
        self.n_steps = round(duration_s / step_s)
        self.seed = int(seed)
        self.ego_ids: list[str] = list(session.ego_ids)
        missing = [e for e in self.ego_ids if e not in controllers]
        if missing:
            raise ValueError(f"no controller for egos {missing}")
        if provider.uses_frames and renderer is None:
            raise ValueError(f"perception {provider.name!r} needs rendered frames: rendering is off")
        from perception.conformal import conformal_quantile

        self.q_report = float(conformal_quantile(provider.calibration_scores, self.settings.report_alpha))
        self.k = 0
        self.collision: dict[str, Any] | None = None
        """Set at the first collision involving an ego: {'time_s', 'egos', 'contacts'} (SUMO's records)."""
        self._truths = [session.ground_truth(e) for e in self.ego_ids]
        self.last_frames_checked: tuple[NDArray[np.uint8], NDArray[np.uint8]] | None = None
        self._a_prev = [0.0] * len(self.ego_ids)
        self._min_ttc = [math.inf] * len(self.ego_ids)
        self._limits = [
            (
                float(getattr(controllers[e].settings, "stop_distance_m", math.nan)),
                float(getattr(controllers[e].settings, "time_gap_s", math.nan)),
            )
            for e in self.ego_ids
        ]

        fb = self.settings.ood_fallback
        self._hold_steps = 0 if fb is None else round(fb.hold_s / self.step_s)
        self._resume_steps = 0 if fb is None else round(fb.resume_after_s / self.step_s)
        self._resume_brake = 0.0 if fb is None else fb.resume_brake_mps2
        self._fallback_until = [-1] * len(self.ego_ids)
        self._last_alarm = [-(10**9)] * len(self.ego_ids)
        """Step of each ego's last OOD alarm (the driver keeps the wheel until `resume_after_s` after it)."""
        self._handback_at = [-(10**9)] * len(self.ego_ids)
        """Step at which the driver last handed each ego back to the controller."""
        self._retake_at = [-(10**9)] * len(self.ego_ids)
        """Step at which the driver last took the wheel back during a hand-back's first `resume_after_s`."""
        self._request_since: list[int | None] = [None] * len(self.ego_ids)
        """Step at which each ego's current take-over request began (None: none)."""
        self._driver_steps = (  # None: no driver model (not configured, or a session that cannot hand over)
            None
            if fb is None or fb.driver_takeover_s is None or not hasattr(session, "set_driver")
            else round(fb.driver_takeover_s / self.step_s)
        )
        self._driving = [False] * len(self.ego_ids)
        self._close_after = (  # steps of close-range hold that request a take-over (None: never)
            None
            if fb is None or fb.close_range_takeover_s is None
            else max(1, round(fb.close_range_takeover_s / self.step_s))
        )
        self._resume_mps = 0.0 if fb is None else fb.resume_speed_mps
        self._close_steps = [0] * len(self.ego_ids)
        self._close_request = [False] * len(self.ego_ids)
        """Per ego: a take-over requested because the camera holds a close target it cannot resolve."""
        self._fallback_ctrls: dict[tuple[str, float], EgoController] = {}
        self.fallback_factory: Callable[[str, float, float], EgoController] | None = None
        """(ego, time_gap_s, v_set_mps) -> controller used while the OOD fallback is active (set by
        `build_loop`; None: the ego's own controller keeps running)."""
        self.last_frames: tuple[NDArray[np.uint8], NDArray[np.uint8]] | None = None
        """The batch of stereo frames of the last step, (B, H, W, 3) each (None when not rendering)."""
        self.left_network: dict[str, Any] | None = None
        """Set when an ego reached the end of its route and left the simulation: {'time_s', 'egos'}. The episode
        ends there (the remaining road is gone), as a completed run."""
        self.provider_errors = 0
        """Steps at which `provider.perceive` itself raised (every ego failed safe)."""

    @property
    def done(self) -> bool:
        return (
            self.k >= self.n_steps
            or (self.collision is not None and self.settings.stop_on_collision)
            or self.left_network is not None
        )

    @property
    def end_reason(self) -> str | None:
        """Why the episode ended: "duration", "collision", "ego_left_network" (None while it runs)."""
        if self.collision is not None and self.settings.stop_on_collision:
            return "collision"
        if self.left_network is not None:
            return "ego_left_network"
        return "duration" if self.k >= self.n_steps else None

    def _frame_faults(self, left: NDArray[np.uint8] | None, right: NDArray[np.uint8] | None) -> list[str]:
        """Per ego: "blank_frame", "frozen_frame" or "" (checked only where perception reads the frames)."""
        n = len(self.ego_ids)
        if left is None or right is None or not self.provider.uses_frames or not self.settings.check_frames:
            return [""] * n
        prev = self.last_frames_checked
        self.last_frames_checked = (left, right)
        out = []
        lim = self.settings.blank_max_range
        for i in range(n):
            li, ri = left[i], right[i]
            if int(li.max()) - int(li.min()) <= lim or int(ri.max()) - int(ri.min()) <= lim:
                out.append("blank_frame")
            elif (
                prev is not None
                and float(self._truths[i].ego_speed_mps) >= self.settings.frozen_min_speed_mps
                and np.array_equal(li, prev[0][i])
                and np.array_equal(ri, prev[1][i])
            ):
                out.append("frozen_frame")
            else:
                out.append("")
        return out

    def _perceive(
        self, left: Any, right: Any, odo: list[Odometry], views: list[TruthView], frame_faults: list[str]
    ) -> list[Perception]:
        """The provider's estimates, with every untrusted one replaced by a fault record (fail-safe)."""
        try:
            estimates = list(self.provider.perceive(left, right, odo, views))
        except Exception:  # noqa: BLE001 - a perception failure is a fault of this step, not of the run
            self.provider_errors += 1
            return [fault_perception(o.speed_mps, "estimator_error") for o in odo]
        out = []
        for i, est in enumerate(estimates):
            fault = est.fault or frame_faults[i]
            if not fault and (
                invalid_estimate(est.mu_m, est.sigma_m)
                or not (np.all(np.isfinite(est.xbar)) and np.all(np.isfinite(est.r)) and np.all(est.r >= 0))
            ):
                fault = "invalid_estimate"
            if fault:
                reject = getattr(self.provider, "reject", None)
                if reject is not None and not est.fault:
                    reject(i)  # keep the untrusted estimate out of the provider's lag window
                est = fault_perception(odo[i].speed_mps, fault)
            out.append(est)
        return out

    def _render(self) -> tuple[NDArray[np.uint8] | None, NDArray[np.uint8] | None, list[float]]:
        """Every ego's stereo pair, written into one (B, H, W, 3) batch per camera. A provider with a
        `stream_chunk` gets each finished chunk of egos through `prefetch` at once, so that its inference runs
        on a worker thread while the next chunk renders (on 2 cores, rendering and inference overlap)."""
        if self.renderer is None:
            return None, None, [0.0] * len(self.ego_ids)
        n = len(self.ego_ids)
        chunk: int = (getattr(self.provider, "stream_chunk", None) or 0) if self.provider.uses_frames else 0
        prefetch = getattr(self.provider, "prefetch", None) if chunk > 0 else None
        left: NDArray[np.uint8] | None = None
        right: NDArray[np.uint8] | None = None
        ms: list[float] = []
        # egos are rendered a chunk at a time (`StereoRenderer.render_many`: the road and vehicle numpy work
        # shared), the provider's streaming chunk when it streams, else all of them at once
        step = chunk if prefetch is not None else max(n, 1)
        many = getattr(self.renderer, "render_many", None)  # None: a renderer with `render` only (a test's)
        for start in range(0, n, step):
            ids = self.ego_ids[start : start + step]
            scenes = [self.session.scene(e, self.settings.scene_range_m) for e in ids]
            # render time only (the scene query is SUMO's), shared out per stereo pair
            t0 = time.perf_counter()
            # per-ego seed so weather noise differs between egos but stays reproducible
            seeds = [self.seed * 64 + i for i in range(start, start + len(ids))]
            if many is not None:
                pairs = many([sc[0] for sc in scenes], [sc[1] for sc in scenes], seeds, self.k)
            else:
                pairs = [self.renderer.render(sc[0], sc[1], sd, self.k) for sc, sd in zip(scenes, seeds)]
            if left is None or right is None:
                left = np.empty((n, *pairs[0][0].shape), dtype=pairs[0][0].dtype)
                right = np.empty((n, *pairs[0][1].shape), dtype=pairs[0][1].dtype)
            for j, (left_j, right_j) in enumerate(pairs):
                left[start + j], right[start + j] = left_j, right_j
            ms.extend([(time.perf_counter() - t0) * 1e3 / len(ids)] * len(ids))
            if prefetch is not None:
                prefetch(left, right, start, start + len(ids))
        if left is None or right is None:  # no egos
            return None, None, ms
        self.last_frames = (left, right)
        return left, right, ms

    def _fallback(self, ego: str, ctrl: EgoController, est: Perception) -> EgoController:
        """The ego's OOD-fallback controller for this step (built on first use per time-gap level)."""
        fb = self.settings.ood_fallback
        if fb is None or self.fallback_factory is None:
            return ctrl
        own = ctrl.settings
        t_own = float(getattr(own, "time_gap_s", 0.0))
        d_s = float(getattr(own, "stop_distance_m", 0.0))
        v = max(float(est.xbar[2]), 0.1)
        # the longest time gap the estimated gap already satisfies: opens the gap without an a_min jolt
        t_ok = (float(est.mu_m) - d_s) / v
        tg = max([t_own, *(x for x in fb.time_gap_levels_s if x <= t_ok)])
        v_set = fb.v_set_factor * float(getattr(own, "v_set_mps", 20.0))
        key = (ego, tg)
        if key not in self._fallback_ctrls:
            self._fallback_ctrls[key] = self.fallback_factory(ego, tg, v_set)
        return self._fallback_ctrls[key]

    def _close_range_request(self, i: int, est: Perception, speed_mps: float) -> None:
        """Update ego i's close-range take-over request (`OODFallback.close_range_takeover_s`)."""
        if self._close_after is None:
            return
        close = est.plausibility == "close_range"
        self._close_steps[i] = self._close_steps[i] + 1 if close else 0
        if self._close_steps[i] >= self._close_after:
            self._close_request[i] = True
        elif self._close_request[i] and not close and (not self._driving[i] or speed_mps >= self._resume_mps):
            self._close_request[i] = False

    def _plan(
        self, i: int, e: str, ctrl: EgoController, est: Perception, requested: bool
    ) -> tuple[Any, float]:
        """The controller's plan for ego i on a trusted estimate (the fallback's while a take-over is requested)
        and the time it took (us)."""
        # the lead-acceleration margin folded into the centre: the lower ends the tube uses stay exact
        xbar_c, r_c = est.control_box()
        if requested:
            ctrl = self._fallback(e, ctrl, est)
        t0 = time.perf_counter()
        if getattr(ctrl.mpc, "plans_on_point_estimate", False):
            # safe_tube: hard rows on the box, its nominal plan on the point estimate
            plan = ctrl.mpc.solve(xbar_c, r_c, self._a_prev[i], nominal_xbar0=est.nominal_state())
        else:
            plan = ctrl.mpc.solve(xbar_c, r_c, self._a_prev[i])
        return plan, (time.perf_counter() - t0) * 1e6

    def _gentle(self, plan: Any) -> bool:
        """Whether a plan may take the wheel back from the driver: solved (no contingency), its first command
        braking no harder than `OODFallback.resume_brake_mps2`. Handed back a situation its tube must brake out
        of (the paper's clear-only ensemble on a 200 m curve: sigma 2-5 m at 13 m and 10 m/s), the safe
        controller braked at -5.75 m/s^2 and, with the next alarm's take-over time, toward a stop in a live
        lane."""
        status = getattr(plan.status, "value", plan.status)
        return status in ("solved", "standstill") and float(plan.command) >= -self._resume_brake

    def step(self) -> list[StepRecord]:
        """Advance one SUMO step for all egos; returns their records (same order as `ego_ids`)."""
        if self.done:
            raise RuntimeError("episode is over: no step left")
        t_step = time.perf_counter()
        truths = self._truths
        time_s = float(self.session.time_s)
        left, right, render_ms = self._render()

        odo = [Odometry(float(t.ego_speed_mps), float(t.ego_accel_mps2)) for t in truths]
        views = [
            TruthView(_finite_or_none(t.headway_m), _finite_or_none(t.relative_speed_mps)) for t in truths
        ]
        frame_faults = self._frame_faults(left, right)
        t0 = time.perf_counter()
        estimates = self._perceive(left, right, odo, views, frame_faults)
        perception_ms = (time.perf_counter() - t0) * 1e3

        plans: list[Any] = []
        commands: list[float] = []
        control_us: list[float] = []
        for i, e in enumerate(self.ego_ids):
            ctrl = self.controllers[e]
            if ctrl.external:
                plans.append(None)
                commands.append(math.nan)
                control_us.append(0.0)
                continue
            est = estimates[i]
            self._close_range_request(i, est, odo[i].speed_mps)
            if est.ood_alarm or self._close_request[i]:
                self._fallback_until[i] = self.k + self._hold_steps
            if est.ood_alarm:
                self._last_alarm[i] = self.k
            # the driver hands back only after a quiet monitor (OODFallback.resume_after_s)
            if self._driving[i]:
                quiet_from = max(self._last_alarm[i], self._retake_at[i])
                self._fallback_until[i] = max(self._fallback_until[i], quiet_from + self._resume_steps)
            requested = self.k <= self._fallback_until[i]
            since = self._request_since[i]
            if requested and since is None:
                since = self._request_since[i] = self.k
            elif not requested:
                since = self._request_since[i] = None
            # the driver takes over once the request has stood for the take-over time, and keeps the wheel
            # through any request that comes while driving
            driver = (
                self._driver_steps is not None
                and since is not None
                and (self._driving[i] or self.k - since >= self._driver_steps)
            )
            if not driver and self._driving[i]:
                self._handback_at[i] = self.k
            # for `resume_after_s` after a hand-back the driver is still attentive: an untrusted estimate or a
            # plan that brakes hard (no gentle one at the hand-back itself) gives the wheel back to the driver at
            # once, and the quiet time starts again
            trial = None
            if not driver and self.k - self._handback_at[i] < self._resume_steps:
                trial = None if est.fault else self._plan(i, e, ctrl, est, requested)
                if trial is None or not self._gentle(trial[0]):
                    driver, trial = True, None
                    self._retake_at[i] = self.k
            if driver != self._driving[i]:
                self.session.set_driver(e, driver)
                self._driving[i] = driver
            if driver:  # the driver drives: no fail-safe, no plan (a camera fault is not the driver's)
                if self._close_request[i]:
                    # the driver sees the road: the camera's stale close-range track is forgotten, so its next
                    # readings are taken afresh (the controller takes back only above resume_speed_mps)
                    reject = getattr(self.provider, "reject", None)
                    if reject is not None:
                        reject(i)
                plans.append(None)
                commands.append(math.nan)
                control_us.append(0.0)
                continue
            if est.fault:
                # untrusted perception: the fail-safe, as the MPC's own contingency (brake at a_min)
                a = float(ctrl.settings.a_min_mps2)
                self.session.apply_acceleration(e, a)
                plans.append(None)
                commands.append(a)
                control_us.append(0.0)
                continue
            plan, us = trial if trial is not None else self._plan(i, e, ctrl, est, requested)
            control_us.append(us)
            a = float(plan.command)
            self.session.apply_acceleration(e, a)
            plans.append(plan)
            commands.append(a)

        t0 = time.perf_counter()
        self.session.step()
        collided = set(self.session.collided_egos())
        sumo_ms = (time.perf_counter() - t0) * 1e3
        arrived = set(getattr(self.session, "arrived_egos", set)())
        new_truths = [
            self.session.ground_truth(e) if e not in arrived else _left_truth(truths[i], commands[i])
            for i, e in enumerate(self.ego_ids)
        ]
        step_ms = (time.perf_counter() - t_step) * 1e3

        records = []
        q = self.q_report
        range_m = self.provider.range_m
        for i, e in enumerate(self.ego_ids):
            t, est, plan = truths[i], estimates[i], plans[i]
            applied = float(new_truths[i].ego_accel_mps2)
            driven = self._driving[i] and not self.controllers[e].external
            command = applied if self.controllers[e].external or driven else commands[i]
            self._a_prev[i] = command
            d = _finite_or_none(t.headway_m)
            closing = float(t.ego_speed_mps) - float(t.lead_speed_mps) if d is not None else 0.0
            if d is not None and closing > 0:
                self._min_ttc[i] = min(self._min_ttc[i], d / closing)
            in_range = d is not None and d <= range_m
            records.append(
                StepRecord(
                    step=self.k,
                    time_s=time_s,
                    ego_id=e,
                    truth=t,
                    lead_in_range=in_range,
                    estimate=est,
                    interval=(est.mu_m - q * est.sigma_m, est.mu_m + q * est.sigma_m),
                    box_half=q * est.r + est.margin,
                    plan=plan,
                    command_mps2=command,
                    applied_mps2=applied,
                    status="driver"
                    if driven
                    else "fault"
                    if est.fault and not self.controllers[e].external
                    else "external"
                    if plan is None
                    else str(getattr(plan.status, "value", plan.status)),
                    min_ttc_s=self._min_ttc[i],
                    collided=e in collided,
                    timings=StepTimings(render_ms[i], perception_ms, control_us[i], sumo_ms, step_ms),
                    ood_score=est.ood_score,
                    ood_alarm=est.ood_alarm,
                    takeover_request=self.k <= self._fallback_until[i],
                    driver=driven,
                    fault=est.fault,
                    stop_distance_m=self._limits[i][0],
                    time_gap_s=self._limits[i][1],
                    free_road=None
                    if in_range or est.fault or not math.isfinite(est.mu_m)
                    else bool(est.mu_m >= range_m - FREE_ROAD_TOLERANCE_M),
                )
            )
        self._truths = new_truths
        if arrived and self.left_network is None:
            self.left_network = {"time_s": float(self.session.time_s), "egos": sorted(arrived)}
        if collided and self.collision is None:
            self.collision = {
                "time_s": float(self.session.time_s),
                "egos": sorted(collided),
                "contacts": [
                    {
                        "collider": str(c.collider),
                        "victim": str(c.victim),
                        "type": str(c.type),
                        "collider_speed_mps": float(c.colliderSpeed),
                        "victim_speed_mps": float(c.victimSpeed),
                    }
                    for c in getattr(self.session, "collisions", [])
                ],
            }
        self.k += 1
        return records

    def run(self, on_step: Callable[[list[StepRecord]], None] | None = None) -> list[StepRecord]:
        """Step to the end of the episode (or the first collision); `on_step` sees each step's records."""
        out: list[StepRecord] = []
        while not self.done:
            recs = self.step()
            out.extend(recs)
            if on_step is not None:
                on_step(recs)
        return out


def _left_truth(before: Any, command: float) -> Any:
    """Truth of an ego that left the network during the step: the last known one, its acceleration the command
    (SUMO no longer reports it). Only used for the final record."""
    a = float(command) if math.isfinite(command) else 0.0
    return dataclasses.replace(before, ego_accel_mps2=a)


def build_loop(
    scenario: Any,
    session: Any,
    *,
    settings: LoopSettings | None = None,
    provider: PerceptionProvider | None = None,
) -> CoSimLoop:
    """Provider, one controller per ego and the renderer for a resolved `cosim.scenario.Scenario` and its session."""
    settings = settings or LoopSettings()
    p = scenario.perception
    ego_ids: Sequence[str] = list(session.ego_ids)
    if provider is None:
        provider = make_provider(
            p.provider,
            n_egos=len(ego_ids),
            step_s=scenario.step_s,
            seed=scenario.seed,
            lag_s=p.lag_s,
            model=p.model,
            noisy=p.noisy,
            # the boxes reconstruct the ego's travel by SUMO's own position update (ballistic with reaction times)
            integration=getattr(session, "integration", "euler"),
            box=getattr(p, "box", "windowed"),
            box_settings=getattr(p, "box_settings", None),
            backend=getattr(p, "backend", "auto"),
        )
    mismatch_fn = getattr(provider, "camera_mismatch", None)
    if mismatch_fn is not None:
        diff = mismatch_fn(dataclasses.asdict(scenario.camera))
        if diff:
            # a deliberate out-of-distribution study may want this; the coverage guarantee then does not hold
            warnings.warn(
                f"{scenario.path}: camera differs from the one the ensemble was trained on "
                f"(field: trained vs rendering): {diff}",
                stacklevel=2,
            )
    c = scenario.controller
    controllers = make_controllers(c.name, ego_ids, provider.calibration_scores, c.settings, c.alpha)
    renderer = None
    if settings.render:
        from cosim.render import StereoRenderer

        renderer = StereoRenderer(scenario.camera, session.road, scenario.weather)
    loop = CoSimLoop(
        session,
        provider,
        controllers,
        step_s=scenario.step_s,
        duration_s=scenario.duration_s,
        seed=scenario.seed,
        renderer=renderer,
        settings=settings,
    )
    if settings.ood_fallback is not None and getattr(provider, "ood_monitor", None) is not None:
        scores = provider.calibration_scores

        def fallback(ego: str, time_gap_s: float, v_set_mps: float) -> EgoController:
            over = {**c.settings, "time_gap_s": time_gap_s, "v_set_mps": v_set_mps}
            return make_controllers(c.name, [ego], scores, over, c.alpha)[ego]

        # build one now so that a controller that cannot take the fallback settings fails before the run
        if ego_ids and not controllers[ego_ids[0]].external:
            fallback(ego_ids[0], max(settings.ood_fallback.time_gap_levels_s), 10.0)
        loop.fallback_factory = fallback
    return loop


@dataclass
class Episode:
    """The outcome of `run_scenario`: all records (per step, per ego) and the first collision, if any."""

    records: list[StepRecord]
    collision: dict[str, Any] | None
    ego_ids: list[str]
    q_report: float
    wall_s: float


def run_scenario(scenario: Any, *, settings: LoopSettings | None = None) -> Episode:
    """Open a SUMO session for `scenario`, run the closed loop to its end and close the session."""
    from cosim.session import SumoSession

    with SumoSession(scenario) as sim:
        loop = build_loop(scenario, sim, settings=settings)
        t0 = time.perf_counter()
        records = loop.run()
        return Episode(records, loop.collision, loop.ego_ids, loop.q_report, time.perf_counter() - t0)
