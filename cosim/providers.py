"""Perception providers: stereo frames of all egos (batched) -> headway estimate and Prop. 2 state box per ego.

Three providers sit behind one small protocol, chosen by name (`make_provider`):

- ``ensemble`` (default): the deep ensemble (`perception.ensemble.load_ensemble`) on the rendered frames. It sees
  only the images and the ego's odometry (own speed, accelerations applied), never the ground truth.
- ``oracle``: the ground-truth headway *and* relative speed, lag-free: the perfect-perception upper bound. It reports
  a small nominal sigma (`OracleSettings.sigma_m`) and half-normal calibration scores, so the conformal tube of
  Prop. 3 keeps a non-zero width and the tube MPC behaves as it would with a calibrated Gaussian estimator.
- ``noisy``: ground truth plus `perception.synthetic.HeteroscedasticErrorModel`, with that model's own calibration
  scores, seeded from the scenario seed. Like the ensemble it uses only (mu, sigma) and odometry for the box.

The ensemble and noisy providers build the state box named by the scenario's ``perception.box``
(`perception.relative_speed`, docs/lead_aware_box.md), always ``xbar -+ (q r + margin)``:

- ``windowed`` (default): least-squares relative speed over the last ``box_settings.window_s`` (0.5 s) with its own
  split-conformal calibration (the noisy provider simulates its windows; the ensemble reads
  relative_speed_calibration.json next to its weights, falling back to ``two_frame_lead`` with a warning when it is
  missing or stale) and the lead-acceleration margin;
- ``two_frame_lead``: Prop. 2 from two estimates ``lag_s`` apart plus the lead-acceleration margin;
- ``two_frame``: the paper's Prop. 2 box exactly (`perception.conformal.state_box`, integration="euler" = SUMO's
  default). Before `lag_s` of history exists the oldest estimate available stands in for the lagged one; at the very
  first step the current one stands in for an estimate one SUMO step earlier (mu' = 0, sigma' = 2 sigma / step_s).

The lead-aware boxes clip the relative speed to the physical range (start-up: the physical range only, status
``startup``) and pass each estimate through the plausibility gate (`perception.relative_speed.HeadwayGate`: an
estimate farther than physics allows is held and widened, status ``held`` / ``close_range``).
`Perception.control_box()` gives controllers that know only ``xbar -+ q r`` the box with the lower ends exact.

"Free road": when no lead is within perception range, the oracle and noisy providers report the range as the
headway and a zero relative speed (what a camera would see: nothing closer than its range); the ensemble reports
whatever its images say, which by its training convention is its `range_m`. A model with a calibrated
lead-presence decision next to its weights (`perception.presence`, today the all-conditions model) reports
`range_m` wherever that decision calls the frame free road; the plausibility gate still holds a tracked lead that
suddenly reads as free road.
"""

from __future__ import annotations

import math
import warnings
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from statistics import NormalDist
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from perception.registry import Registry

PROVIDERS: Registry[Any] = Registry("perception provider")
"""name -> factory ``f(*, n_egos, step_s, seed, lag_s, model, noisy, integration) -> PerceptionProvider``.

Entry meta (read by scenario validation without building the provider): ``n_scores(perception_spec) -> int``, the
calibration-set size; ``camera(perception_spec) -> dict``, the camera the estimator was trained for (image-based
providers only). Register a new provider with ``PROVIDERS.register(name, factory, n_scores=..., summary=...)``."""

DEFAULT_RANGE_M = 80.0
"""Free-road headway of the oracle and noisy providers when no estimator says otherwise (m)."""


@dataclass(frozen=True)
class Odometry:
    """What an ego legitimately knows about itself at a step."""

    speed_mps: float
    """Own speed now (m/s)."""
    accel_mps2: float
    """Acceleration actually applied over the SUMO step that just ended (m/s^2)."""


@dataclass(frozen=True)
class TruthView:
    """The ground truth a provider may be handed (oracle, noisy); `headway_m` is None when there is no lead."""

    headway_m: float | None
    relative_speed_mps: float | None


@dataclass(frozen=True)
class Perception:
    """One ego's perception at one step: the headway estimate and the Prop. 2 state box ``xbar -+ q r``."""

    mu_m: float
    """Headway estimate (m)."""
    sigma_m: float
    """Its standard deviation (m); the conformal interval is ``mu -+ q(alpha) sigma``."""
    xbar: NDArray[np.float64]
    """Box centre ``[d, dv, v]`` (m, m/s, m/s)."""
    r: NDArray[np.float64]
    """Box half-widths per unit quantile ``[sigma, sigma', 0]``."""
    fault: str = ""
    """Why this estimate must not be trusted ("" when it can): see `FAULTS`. The loop then brakes at a_min."""
    margin: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    """Deterministic half-widths added to ``q r`` (the lead-acceleration margin of the dv row): the box is
    ``xbar -+ (q r + margin)``; zero for the paper's ``two_frame`` box and the oracle."""
    plausibility: str = "ok"
    """``ok``; ``held`` / ``close_range``: the estimate jumped farther than physics allows and the reachable set
    of the track is reported instead (`perception.relative_speed.HeadwayGate`); ``startup``: fewer than two frames,
    relative speed from the physical range only."""

    def control_box(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(xbar, r) for a controller that knows only ``xbar -+ q r``: the centre moved down by the margin, so the
        lower ends of d and dv (all the tube's headway rows use) are exact at every q."""
        if not self.margin.any():
            return self.xbar, self.r
        return self.xbar - self.margin, self.r

    ood_score: float = math.nan
    """The OOD monitor's score of this frame (`perception.ood`; > 1 is an alarm; NaN without a monitor)."""
    ood_alarm: bool = False
    """The score exceeded the monitor's calibrated threshold: the frame looks out of distribution."""
    point: NDArray[np.float64] | None = None
    """Best point estimate of ``[d, dv, v]`` for a nominal plan (None: ``xbar``). The lead-aware boxes centre dv
    between the lead's hardest braking and strongest acceleration since the measurement (asymmetric, so the centre
    leans towards braking); the point estimate is the measured relative speed itself (the lead's acceleration
    taken as 0 since then), clipped into the box."""

    def nominal_state(self) -> NDArray[np.float64]:
        """The state a controller's nominal (comfort, time-gap) branch plans on: ``point``, else ``xbar``."""
        return self.xbar if self.point is None else self.point


FAULTS = {
    "estimator_error": "the estimator (or the provider) raised",
    "invalid_estimate": "non-finite headway, or a negative or non-finite variance",
    "frozen_frame": "the camera frame is identical to the previous one while the ego moves",
    "blank_frame": "the camera frame is uniform (no contrast)",
}
"""Perception faults recorded in the trace's `fault` column; each gives the fail-safe a_min for that step."""


def invalid_estimate(mu: float, sigma: float) -> bool:
    """A headway estimate that cannot be used: non-finite mean, or a standard deviation that is not >= 0."""
    return not (math.isfinite(mu) and math.isfinite(sigma) and sigma >= 0.0)


def fault_perception(speed_mps: float, fault: str) -> Perception:
    """The record of an untrusted step: no estimate (NaN), the ego's own speed known, the fault named."""
    nan = math.nan
    return Perception(nan, nan, np.array([nan, nan, speed_mps]), np.array([nan, nan, 0.0]), fault)


class PerceptionProvider(Protocol):
    """Frames of all egos at once -> one `Perception` per ego (same order)."""

    name: str
    calibration_scores: NDArray[np.float64]
    """Sorted nonconformity scores |mu - d| / sigma of this provider's calibration set."""
    range_m: float
    """Headway reported on a free road (m)."""
    uses_frames: bool
    """Whether `perceive` reads the images (the loop still renders them for timing and video)."""

    def perceive(
        self,
        left: NDArray[np.uint8] | None,
        right: NDArray[np.uint8] | None,
        odometry: Sequence[Odometry],
        truths: Sequence[TruthView],
    ) -> list[Perception]:
        """`left`/`right`: (B, H, W, 3) uint8 stereo frames of the B egos, or None when rendering is off."""
        ...


def half_normal_scores(n: int) -> NDArray[np.float64]:
    """Deterministic calibration scores of a perfectly calibrated Gaussian estimator: the n mid-quantiles of |Z|,
    Z ~ N(0, 1), sorted ascending. q(0.1) is then about 1.645, as for a Gaussian 90 % interval."""
    if n < 1:
        raise ValueError(f"n must be >= 1 (got {n})")
    inv = NormalDist().inv_cdf
    return np.array([inv(0.5 + 0.5 * (i + 0.5) / n) for i in range(n)], dtype=np.float64)


class _LaggedBox:
    """Per-ego history of (mu, sigma) and applied accelerations, giving the Prop. 2 box from estimates lag_s apart."""

    def __init__(self, lag_steps: int, step_s: float, integration: str) -> None:
        self.lag_steps = lag_steps
        self.step_s = step_s
        self.integration = integration
        self.estimates: deque[tuple[float, float]] = deque(maxlen=lag_steps + 1)
        # accels[j] was applied between estimates[j] and estimates[j + 1]
        self.accels: deque[float] = deque(maxlen=lag_steps)

    def box(self, mu: float, sigma: float, odo: Odometry) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        from perception.conformal import state_box

        if self.estimates:
            self.accels.append(odo.accel_mps2)
        if invalid_estimate(mu, sigma):
            # kept as a hole (NaN) so the window keeps its timing; never used as the lagged estimate later
            self.estimates.append((math.nan, math.nan))
            nan = math.nan
            return np.array([nan, nan, odo.speed_mps]), np.array([nan, nan, 0.0])
        self.estimates.append((mu, sigma))
        # the lagged estimate: the oldest valid one in the window (a fault leaves a hole, not a stale value)
        j = next(i for i, (m, _) in enumerate(self.estimates) if not math.isnan(m))
        if j == len(self.estimates) - 1:
            # no earlier valid estimate: the current one stands in for one a SUMO step earlier (module docstring)
            mu_prev, sigma_prev, accels = mu, sigma, [0.0]
        else:
            mu_prev, sigma_prev = self.estimates[j]
            accels = list(self.accels)[j:]
        xbar, r = state_box(
            mu, sigma, mu_prev, sigma_prev, odo.speed_mps, accels, self.step_s, integration=self.integration
        )
        return np.asarray(xbar, dtype=np.float64), np.asarray(r, dtype=np.float64)

    def reject_last(self) -> None:
        """Turn the newest estimate into a hole (its frame was not trusted after all)."""
        if self.estimates:
            self.estimates[-1] = (math.nan, math.nan)


class _LeadAwareBox:
    """Per-ego lead-aware box (``windowed`` or ``two_frame_lead``) with the plausibility gate and the physical clip
    of the relative speed (perception.relative_speed)."""

    def __init__(
        self,
        kind: str,
        settings: Any,
        step_s: float,
        integration: str,
        q_ref: float,
        k_dv: float,
        q_gate: float,
    ) -> None:
        from perception.relative_speed import HeadwayGate, WindowedRelativeSpeed

        self.kind = kind
        self.settings = settings
        self.q_ref = q_ref
        self.q_gate = q_gate
        self.k_dv = k_dv
        self.window = WindowedRelativeSpeed(settings, step_s, mode=kind, integration=integration)
        self.gate = HeadwayGate(settings, step_s)

    def perceive(self, mu: float, sigma: float, odo: Odometry) -> Perception:
        from perception.relative_speed import clip_dv, lead_margin

        v, q = odo.speed_mps, self.q_ref
        if not (math.isfinite(mu) and math.isfinite(sigma)):
            # nothing to gate or average: pass it on, the controller's fail-safe handles non-finite input
            self.window.reset()
            self.gate.reset()
            nan = np.array([mu, math.nan, v])
            return Perception(mu, sigma, nan, np.array([sigma, math.nan, 0.0]))
        qg = self.q_gate
        lo, hi, status = self.gate.check(mu - qg * sigma, mu + qg * sigma, v, odo.accel_mps2)
        if status != "ok":
            # held: report the track's reachable set; the window restarts from the next accepted frame
            self.window.reset()
            mu, sigma = 0.5 * (lo + hi), 0.5 * (hi - lo) / q  # the interval at q_ref is the whole set
            vl = self.gate.v_lead or (0.0, self.settings.lead_speed_max_mps)
            dv_lo, dv_hi = clip_dv(vl[0] - v, vl[1] - v, v, self.settings)
            c, r_dv, m = 0.5 * (dv_lo + dv_hi), 0.0, 0.5 * (dv_hi - dv_lo)
        else:
            box = self.window.update(mu, sigma, v, odo.accel_mps2)
            if box.frames < 2:
                status = "startup"
                track = self.gate.v_lead
                raw_lo, raw_hi = (-math.inf, math.inf) if track is None else (track[0] - v, track[1] - v)
                r_dv = 0.0
            else:
                r_dv = box.dv_scale * (self.k_dv if self.kind == "windowed" else 1.0)
                half = q * r_dv + box.dv_margin
                raw_lo, raw_hi = box.dv_centre - half, box.dv_centre + half
            dv_lo, dv_hi = clip_dv(raw_lo, raw_hi, v, self.settings)
            c = 0.5 * (dv_lo + dv_hi)
            if (dv_lo, dv_hi) == (raw_lo, raw_hi):
                m = box.dv_margin
            else:  # clipped: re-expressed exactly at q_ref (the reporting quantile), margin first
                half = 0.5 * (dv_hi - dv_lo)
                m = min(box.dv_margin if box.frames >= 2 else half, half)
                r_dv = (half - m) / q if q > 0 else 0.0
        self.gate.set_lead_speed(v + c - qg * r_dv - m, v + c + qg * r_dv + m)
        dv_point = c
        if status == "ok":  # the measured relative speed, without the lead-acceleration shift, inside the box
            shift = lead_margin(self.settings, box.lag_eff_s)[0]
            dv_point = min(max(box.dv_centre - shift, dv_lo), dv_hi)
        return Perception(
            mu,
            sigma,
            np.array([mu, c, v], dtype=np.float64),
            np.array([sigma, r_dv, 0.0], dtype=np.float64),
            margin=np.array([0.0, m, 0.0], dtype=np.float64),
            plausibility=status,
            point=np.array([mu, dv_point, v], dtype=np.float64),
        )

    def reject_last(self) -> None:
        """The newest estimate was not trusted after all (e.g. a frozen frame): restart the window from the next
        frame (its frames must be equally spaced) and forget the gate's track."""
        self.window.reset()
        self.gate.reset()


def _lag_steps(lag_s: float, step_s: float) -> int:
    if not lag_s > 0:
        raise ValueError(f"perception.lag_s must be > 0 (got {lag_s})")
    return max(1, round(lag_s / step_s))


BOX_REFERENCE_ALPHA = 0.1
"""Miscoverage at which a clipped dv box is re-expressed as ``q r + margin`` and the plausibility gate compares
intervals (the reporting level of the loop)."""


def _box_settings(overrides: Mapping[str, Any] | None) -> Any:
    from perception.relative_speed import BoxSettings

    try:
        return BoxSettings(**dict(overrides or {}))
    except TypeError as exc:
        raise ValueError(f"perception.box_settings: {exc}") from exc


def _make_boxes(
    box: str,
    n_egos: int,
    step_s: float,
    lag_s: float,
    integration: str,
    settings: Any,
    headway_scores: NDArray[np.float64],
    dv_scores: NDArray[np.float64] | None,
) -> list[Any]:
    """One box builder per ego for the box named `box` (perception.relative_speed.BOX_NAMES)."""
    from perception.conformal import conformal_quantile
    from perception.relative_speed import BOX_NAMES, dv_scale_factor

    if box == "two_frame":
        lag = _lag_steps(lag_s, step_s)
        return [_LaggedBox(lag, step_s, integration) for _ in range(n_egos)]
    if box not in BOX_NAMES:
        raise ValueError(f"unknown perception box {box!r} (valid: {', '.join(BOX_NAMES)})")
    q_ref = float(conformal_quantile(headway_scores, BOX_REFERENCE_ALPHA))
    k_dv = 1.0
    if box == "windowed":
        if dv_scores is None:
            raise ValueError("the windowed box needs relative-speed calibration scores")
        k_dv = dv_scale_factor(dv_scores, headway_scores)
    else:
        _lag_steps(lag_s, step_s)
        settings = replace(settings, window_s=lag_s)  # the two frames lag_s apart
    q_gate = float(conformal_quantile(headway_scores, settings.gate_alpha))
    if not math.isfinite(q_gate):
        q_gate = float(np.max(headway_scores))
    return [_LeadAwareBox(box, settings, step_s, integration, q_ref, k_dv, q_gate) for _ in range(n_egos)]


def _perceive_box(builder: Any, mu: float, sigma: float, odo: Odometry) -> Perception:
    if isinstance(builder, _LeadAwareBox):
        return builder.perceive(mu, sigma, odo)
    xbar, r = builder.box(mu, sigma, odo)
    return Perception(mu, sigma, xbar, r)


def _simulated_dv_scores(
    model: Any, settings: Any, step_s: float, integration: str, rng: np.random.Generator, n: int = 2000
) -> NDArray[np.float64]:
    """dv calibration scores of the noisy provider: its error model on random braking / accelerating windows."""
    from perception.relative_speed import calibration_scores, simulate_calibration_windows

    frames = max(1, round(settings.window_s / step_s)) + 1
    lo, hi = model.calibration_range_m
    w = simulate_calibration_windows(
        n, rng, frames=frames, step_s=step_s, headway_range_m=(lo, hi), integration=integration
    )
    mu, sigma = model.measure(w["headway_m"].ravel(), rng)
    shape = w["headway_m"].shape
    return calibration_scores(
        w, np.reshape(mu, shape), np.reshape(sigma, shape), settings, step_s, integration=integration
    )


@dataclass(frozen=True)
class OracleSettings:
    """The oracle's nominal uncertainty (it knows the truth; these only keep the tube non-degenerate)."""

    sigma_m: float = 0.05
    """Reported headway standard deviation (m)."""
    sigma_dv_mps: float = 0.1
    """Relative-speed half-width per unit quantile (m/s): Prop. 2's (sigma_k + sigma_{k-1}) / 1 s."""
    n_calibration: int = 10_000
    """Number of half-normal calibration scores (the paper's calibration set size)."""
    range_m: float = DEFAULT_RANGE_M
    """Free-road headway (m)."""


class OracleProvider:
    """Ground-truth headway and relative speed, lag-free (the perfect-perception upper bound)."""

    name = "oracle"
    uses_frames = False

    def __init__(self, settings: OracleSettings | None = None) -> None:
        self.settings = settings or OracleSettings()
        if not self.settings.sigma_m > 0:
            raise ValueError(f"oracle sigma_m must be > 0 (got {self.settings.sigma_m})")
        self.calibration_scores = half_normal_scores(self.settings.n_calibration)
        self.range_m = self.settings.range_m
        self._r = np.array([self.settings.sigma_m, self.settings.sigma_dv_mps, 0.0])

    def perceive(
        self,
        left: NDArray[np.uint8] | None,
        right: NDArray[np.uint8] | None,
        odometry: Sequence[Odometry],
        truths: Sequence[TruthView],
    ) -> list[Perception]:
        out = []
        for odo, t in zip(odometry, truths):
            if t.headway_m is None or t.headway_m > self.range_m:
                d, dv = self.range_m, 0.0
            else:
                d, dv = t.headway_m, t.relative_speed_mps or 0.0
            out.append(Perception(d, self.settings.sigma_m, np.array([d, dv, odo.speed_mps]), self._r))
        return out


class NoisyProvider:
    """Ground truth through `perception.synthetic.HeteroscedasticErrorModel`; box from estimates lag_s apart."""

    name = "noisy"
    uses_frames = False

    def __init__(
        self,
        n_egos: int,
        step_s: float,
        seed: int,
        lag_s: float = 1.0,
        overrides: Mapping[str, Any] | None = None,
        n_calibration: int | None = None,
        integration: str = "euler",
        box: str = "windowed",
        box_settings: Mapping[str, Any] | None = None,
    ) -> None:
        from perception.synthetic import HeteroscedasticErrorModel

        try:
            self.model = HeteroscedasticErrorModel(**dict(overrides or {}))
        except TypeError as exc:
            raise ValueError(f"perception.noisy: {exc}") from exc
        # separate streams: the calibration scores must not depend on the number of egos or steps
        cal_seq, run_seq = np.random.SeedSequence(seed).spawn(2)
        n_calibration = NOISY_N_CALIBRATION if n_calibration is None else n_calibration
        self.calibration_scores = np.sort(
            np.asarray(
                self.model.calibration_scores(n_calibration, np.random.default_rng(cal_seq)), np.float64
            )
        )
        self._rng = np.random.default_rng(run_seq)
        # the error model is calibrated up to this headway: beyond it the camera reports free road
        self.range_m = float(self.model.calibration_range_m[1])
        self.box_kind = box
        settings = _box_settings(box_settings)
        self.dv_calibration_scores: NDArray[np.float64] | None = None
        if box == "windowed":
            self.dv_calibration_scores = _simulated_dv_scores(
                self.model, settings, step_s, integration, np.random.default_rng(cal_seq.spawn(1)[0])
            )
        self._boxes = _make_boxes(
            box,
            n_egos,
            step_s,
            lag_s,
            integration,
            settings,
            self.calibration_scores,
            self.dv_calibration_scores,
        )

    def perceive(
        self,
        left: NDArray[np.uint8] | None,
        right: NDArray[np.uint8] | None,
        odometry: Sequence[Odometry],
        truths: Sequence[TruthView],
    ) -> list[Perception]:
        d_true = np.array(
            [self.range_m if t.headway_m is None else min(t.headway_m, self.range_m) for t in truths]
        )
        mu, sigma = self.model.measure(d_true, self._rng)
        out = []
        for i, odo in enumerate(odometry):
            out.append(_perceive_box(self._boxes[i], float(mu[i]), float(sigma[i]), odo))
        return out

    def reject(self, ego_index: int) -> None:
        """The loop did not trust this ego's last estimate: keep it out of the lag window."""
        self._boxes[ego_index].reject_last()


class EnsembleProvider:
    """The deep ensemble on the batch of stereo frames; box from estimates lag_s apart plus odometry.

    Served by default (`perception.ensemble.serving`, ``backend="auto"``) through ONNX Runtime fp32 below
    `serving.BIG_BATCH` egos and OpenVINO bf16 from there on (``"onnx"``: ONNX Runtime fp32 for all,
    ``"openvino"``: OpenVINO bf16 for all, ``"torch"``: eager torch; OpenVINO serves fp32 on CPUs without
    native bf16), one batch per step for all egos. When the model's weights directory holds a calibrated OOD monitor
    (`perception.ood.OOD_FILE`) every frame gets its score and alarm (`Perception.ood_score` / `ood_alarm`);
    without one, `ood_monitor` is None and the loop reports no OOD figures (never a silent "in distribution").
    A served backend whose exports are cached starts without importing torch (`serving.serve_saved`,
    `torch_free`); `ensemble` then loads the torch model only when something reads it.
    """

    name = "ensemble"
    uses_frames = True

    def __init__(
        self,
        n_egos: int,
        step_s: float,
        lag_s: float = 1.0,
        model: Path | None = None,
        integration: str = "euler",
        torch_threads: int = 1,
        box: str = "windowed",
        box_settings: Mapping[str, Any] | None = None,
        backend: str = "auto",
    ) -> None:
        from perception.ensemble.io import SHIPPED_DIR
        from perception.ensemble.serving import ServeSettings, serve_saved
        from perception.mondrian import wrap_if_mondrian
        from perception.ood import load_monitor
        from perception.presence import load_presence

        # One thread: a batch of a few stereo pairs gains nothing from more, and on a loaded machine OpenMP
        # spin-waiting made two threads 10-20x slower (measured); studies parallelise over processes instead.
        # The served model uses 2 non-spinning intra-op threads only from serving.BIG_BATCH egos on.
        # A served backend whose exports are cached starts without torch (serving.serve_saved).
        self.model = model
        self.torch_threads = torch_threads
        saved = serve_saved(model, backend, ServeSettings(threads=torch_threads), torch_threads=torch_threads)
        self._ensemble = saved.ensemble
        self.backend = backend
        self.estimator = saved.estimator
        # A model with a Mondrian calibration (mondrian.json) scales each frame's sigma by its condition group
        # (applied in `_infer` after the served pass, so the OOD monitor still sees the embeddings).
        mondrian = wrap_if_mondrian(self.estimator, model)
        self.mondrian: Any = None if mondrian is self.estimator else mondrian
        calibrated = self.estimator if self.mondrian is None else self.mondrian
        self.calibration_scores = np.sort(np.asarray(calibrated.calibration_scores, dtype=np.float64))
        self.range_m = float(self.estimator.range_m)
        if self.calibration_scores.size == 0:
            raise ValueError(
                f"ensemble {model or 'perception/weights'} has no calibration scores: calibrate it first"
            )
        self.ood_monitor = load_monitor(SHIPPED_DIR if model is None else model)
        # A model with a calibrated lead-presence decision (perception.presence, lead_presence.npz) reports
        # free road as range_m where that decision says so (the paper model has none: its outputs are as before)
        self.presence = load_presence(SHIPPED_DIR if model is None else model)
        self.box_kind = box
        settings = _box_settings(box_settings)
        self.dv_calibration_scores = None
        if box == "windowed":
            from perception.ensemble.relative_speed_calibration import load_dv_calibration

            try:
                self.dv_calibration_scores = load_dv_calibration(model, settings, step_s)
            except ValueError as exc:
                # Prop. 2's guarantee does not need a dv calibration: the lead-aware two-frame box keeps it
                warnings.warn(f"{exc}; using the 'two_frame_lead' box instead", stacklevel=2)
                box = self.box_kind = "two_frame_lead"
        self._boxes = _make_boxes(
            box,
            n_egos,
            step_s,
            lag_s,
            integration,
            settings,
            self.calibration_scores,
            self.dv_calibration_scores,
        )

        self.n_egos = n_egos
        c = self._chunk_size()
        if c is not None:  # the chunk sizes of a step, compiled before the first step (OpenVINO)
            est: Any = self.estimator
            est.warm([c] + ([n_egos % c] if n_egos % c else []))
        self.streaming = True
        """Hand frames over chunk by chunk while the loop renders (False: infer after rendering, the peer of
        benchmarks/scale.py --peer serial)."""
        self._pending: list[tuple[Any, Any, int, int, Any, Any]] = []
        """Chunks handed over by `prefetch` this step: (left, right, start, stop, serving.Job, the OOD
        monitor's image features of the chunk or None)."""
        self._streamed_features: NDArray[np.float64] | None = None
        """The image features of this step's batch when the prefetched chunks tiled it (set by `_jobs`)."""
        self.errors = 0
        """Steps at which the estimator raised (each a fault step for every ego)."""
        self.first_error: str | None = None
        """The first such error, for the run's metrics."""

    @property
    def torch_free(self) -> bool:
        """Whether this provider started without loading the torch ensemble (its exports' manifest matched)."""
        return self._ensemble is None

    @property
    def ensemble(self) -> Any:
        """The torch `DeepEnsemble` of the model, loaded (with torch) at first use when the served model started
        without it: the loop never reads it; benchmarks and tests compare against it."""
        if self._ensemble is None:
            import torch

            from perception.ensemble import load_ensemble

            torch.set_num_threads(self.torch_threads)
            self._ensemble = load_ensemble(self.model)
        return self._ensemble

    def camera_mismatch(self, camera: Mapping[str, Any]) -> dict[str, tuple[Any, Any]]:
        """Camera fields where the rendering spec differs from the one the ensemble was trained on:
        {field: (trained, rendering)}. Empty when they agree (or the ensemble records no camera)."""
        trained = dict(getattr(self.estimator, "camera", {}) or {})
        out = {}
        for k, v in trained.items():
            have = camera.get(k, v)
            if isinstance(have, tuple):
                have = list(have)
            if have != v:
                out[k] = (v, have)
        return out

    @property
    def stream_chunk(self) -> int | None:
        """Egos per chunk when the loop should hand over frames chunk by chunk while it renders (`prefetch`):
        only for the served ensemble with worker threads and at least `serving.BIG_BATCH` egos (else None)."""
        return self._chunk_size() if self.streaming else None

    def _chunk_size(self) -> int | None:
        """Pairs per worker job, or None when the batch is inferred in one call in this thread."""
        from perception.ensemble.serving import BIG_BATCH, ServedEnsemble

        est = self.estimator
        if (
            isinstance(est, ServedEnsemble)
            and est.settings.big_batch_threads > 1
            and self.n_egos >= BIG_BATCH
        ):
            return int(est.chunk_pairs)
        return None

    def _chunk_job(self, left: NDArray[np.uint8], right: NDArray[np.uint8], big: bool = True) -> Any:
        """The served raw outputs of one chunk of frames (on a worker thread) of a step with `big` (at least
        `serving.BIG_BATCH` egos: the big-batch engine) or fewer egos. Only the ONNX Runtime / OpenVINO call
        runs there: it releases the GIL for all its work, while numpy's many small calls (image statistics)
        would contend for it with the rendering thread."""
        est: Any = self.estimator  # a ServedEnsemble: only called when `stream_chunk` or `_infer` said so
        return est.run_chunk(left, right) if big else est.run_small(left, right)

    def prefetch(self, left: NDArray[np.uint8], right: NDArray[np.uint8], start: int, stop: int) -> None:
        """Start inference on egos [start, stop) of this step's frame batch (rendered so far) on a worker
        thread; `perceive` of the same arrays collects it. Without streaming it does nothing."""
        if self.stream_chunk is None:
            return
        est: Any = self.estimator
        job = est.submit(self._chunk_job, left[start:stop], right[start:stop])
        # the chunk's image statistics here, while the worker infers: off the serial part after inference
        feats = (
            self.ood_monitor.image_features(left[start:stop], right[start:stop])
            if self.ood_monitor is not None
            else None
        )
        self._pending.append((left, right, start, stop, job, feats))

    def _jobs(self, left: NDArray[np.uint8], right: NDArray[np.uint8]) -> list[Any]:
        """The chunk jobs covering the batch: the prefetched ones when they tile exactly these arrays, else new
        ones (concurrent from `serving.BIG_BATCH` pairs on with workers, else one call in this thread)."""
        from perception.ensemble.serving import BIG_BATCH, Job

        pending, self._pending = self._pending, []
        self._streamed_features = None
        n = len(left)
        pos = 0
        for lp, rp, a, b, *_ in pending:
            if lp is not left or rp is not right or a != pos:
                pos = -1
                break
            pos = b
        if pending and pos == n:
            if all(p[5] is not None for p in pending):
                self._streamed_features = np.concatenate([p[5] for p in pending])
            return [p[4] for p in pending]
        for p in pending:  # stale (other arrays): free the worker
            if p[4].future is not None:
                p[4].future.cancel()
        c = self._chunk_size()
        if c is None or n < BIG_BATCH:  # one ego or a few: one call here, no thread hand-over
            return [Job(None, self._chunk_job, (left, right, n >= BIG_BATCH))]
        est: Any = self.estimator
        return [est.submit(self._chunk_job, left[s : s + c], right[s : s + c]) for s in range(0, n, c)]

    def _infer(
        self, left: NDArray[np.uint8], right: NDArray[np.uint8]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float32] | None]:
        """Mixture (mu, var) and, for the served or the eager shipped ensemble, the path embeddings z (one pass).
        Any other estimator put in `estimator` (a wrapper, a test's fault injector) is called through the
        HeadwayEstimator protocol; it has no embeddings, so its frames are not scored and get no presence
        decision. With a presence decision, frames it calls free road report ``range_m``."""
        from perception.ensemble.serving import ServedEnsemble, torch_run
        from perception.ensemble.spec import mixture

        if isinstance(self.estimator, ServedEnsemble):
            mus, vars_, z = self.estimator.join(self.estimator.gather(self._jobs(left, right)))
        elif self.estimator is self._ensemble and (self.ood_monitor is not None or self.presence is not None):
            mus, vars_, z = torch_run(self._ensemble, left, right)
        else:
            m = self.mondrian
            est = m if m is not None and m.base is self.estimator else self.estimator
            mu, var = est.estimate(left, right)
            return np.asarray(mu, np.float64), np.asarray(var, np.float64), None
        mu, var = mixture(mus, vars_)
        if self.mondrian is not None:
            c = np.array([self.mondrian._scales[g] for g in self._groups(left, right)], dtype=np.float64)
            var = np.asarray(var) * c**2
        if self.presence is not None:
            from perception.presence import apply_presence

            mu = apply_presence(mu, self.presence.is_free(z, mus, vars_), self.range_m)
        return mu, var, z

    def _groups(self, left: NDArray[np.uint8], right: NDArray[np.uint8]) -> NDArray[np.str_]:
        """The Mondrian condition groups of the frames. A monitor reading band statistics already holds the
        classifier's statistics (their first columns, bit for bit): computed once per step, for both."""
        from perception.mondrian import FEATURE_NAMES

        mon = self.ood_monitor
        if mon is None or mon.settings.image_kind != "bands":
            return self.mondrian.groups(left, right)
        feats = self._streamed_features
        if feats is None or len(feats) != len(left):
            feats = self._streamed_features = mon.image_features(left, right)
        return self.mondrian.classifier.predict(feats[:, : len(FEATURE_NAMES)])

    def perceive(
        self,
        left: NDArray[np.uint8] | None,
        right: NDArray[np.uint8] | None,
        odometry: Sequence[Odometry],
        truths: Sequence[TruthView],
    ) -> list[Perception]:
        if left is None or right is None:
            raise ValueError("perception 'ensemble' needs rendered frames: run without --no-render")
        n = len(odometry)
        scores, alarms = np.full(n, math.nan), np.zeros(n, dtype=bool)
        try:
            mu, var, z = self._infer(left, right)
            mu = np.asarray(mu, dtype=np.float64).reshape(n)
            var = np.asarray(var, dtype=np.float64).reshape(n)
            faults = [""] * n
            if self.ood_monitor is not None and z is not None:
                feats, self._streamed_features = self._streamed_features, None
                if feats is None or len(feats) != n:
                    feats = self.ood_monitor.image_features(left, right)
                scores = self.ood_monitor.score(z, feats)
                alarms = scores > self.ood_monitor.threshold
        except Exception as exc:  # noqa: BLE001 - a failing estimator is a perception fault: fail safe, go on
            mu, var = np.full(n, math.nan), np.full(n, math.nan)
            faults = ["estimator_error"] * n
            self.errors += 1
            if self.first_error is None:
                self.first_error = f"{type(exc).__name__}: {exc}"
        self._streamed_features = None  # this step's (a failed step's too): never read by the next one
        out = []
        for i, odo in enumerate(odometry):
            m, v = float(mu[i]), float(var[i])
            s = math.sqrt(v) if v >= 0.0 else math.nan  # NaN or negative variance: invalid, never sqrt'ed
            if not faults[i] and invalid_estimate(m, s):
                faults[i] = "invalid_estimate"
            est = _perceive_box(self._boxes[i], m, s, odo)  # an invalid estimate leaves a hole in the window
            if faults[i]:
                out.append(fault_perception(odo.speed_mps, faults[i]))
            else:
                out.append(replace(est, ood_score=float(scores[i]), ood_alarm=bool(alarms[i])))
        return out

    def reject(self, ego_index: int) -> None:
        """The loop did not trust this ego's last estimate (e.g. a frozen frame): keep it out of the lag window."""
        self._boxes[ego_index].reject_last()


def _ensemble(
    *,
    n_egos: int,
    step_s: float,
    lag_s: float,
    model: str | Path | None,
    integration: str,
    box: str = "windowed",
    box_settings: Mapping[str, Any] | None = None,
    backend: str = "auto",
    **_: Any,
) -> PerceptionProvider:
    from perception.models import model_dir

    return EnsembleProvider(
        n_egos,
        step_s,
        lag_s=lag_s,
        model=model_dir(model),
        integration=integration,
        box=box,
        box_settings=box_settings,
        backend=backend,
    )


def _oracle(**_: Any) -> PerceptionProvider:
    return OracleProvider()


def _noisy(
    *,
    n_egos: int,
    step_s: float,
    seed: int,
    lag_s: float,
    noisy: Mapping[str, Any] | None,
    integration: str,
    box: str = "windowed",
    box_settings: Mapping[str, Any] | None = None,
    **_: Any,
) -> PerceptionProvider:
    return NoisyProvider(
        n_egos,
        step_s,
        seed,
        lag_s=lag_s,
        overrides=noisy,
        integration=integration,
        box=box,
        box_settings=box_settings,
    )


def _ensemble_scores(p: Any) -> int:
    from perception.models import n_calibration

    return n_calibration(p.model)


def _ensemble_camera(p: Any) -> dict[str, Any]:
    from perception.models import trained_camera

    return trained_camera(p.model)


PROVIDERS.register(
    "ensemble",
    _ensemble,
    summary="the deep ensemble on the rendered stereo frames (perception.model picks the weights)",
    default=True,
    n_scores=_ensemble_scores,
    camera=_ensemble_camera,
)
PROVIDERS.register(
    "oracle",
    _oracle,
    summary="ground-truth headway and relative speed, lag-free, sigma 0.05 m (perfect perception)",
    n_scores=lambda p: OracleSettings().n_calibration,
)
PROVIDERS.register(
    "noisy",
    _noisy,
    summary="ground truth through the heteroscedastic error model of perception.synthetic",
    n_scores=lambda p: NOISY_N_CALIBRATION,
)
NOISY_N_CALIBRATION = 10_000
"""Calibration-set size of the noisy provider (its error model's scores)."""
PROVIDER_NAMES = PROVIDERS.names()
"""Registered names at import (kept for callers; new code reads PROVIDERS)."""


def make_provider(
    name: str,
    *,
    n_egos: int,
    step_s: float,
    seed: int,
    lag_s: float = 1.0,
    model: str | Path | None = None,
    noisy: Mapping[str, Any] | None = None,
    integration: str = "euler",
    box: str = "windowed",
    box_settings: Mapping[str, Any] | None = None,
    backend: str = "auto",
) -> PerceptionProvider:
    """Build a registered provider by name (`PROVIDERS`); an unknown name lists the valid ones.

    `model` is a shipped ensemble's name or an ensemble folder (None: the default model). `integration` is how
    SUMO advances positions ("euler", its default, or "ballistic"): the odometry of the box must use the same rule
    to reconstruct the ego's travel exactly. `box` names the state box of the noisy and ensemble providers
    (perception.relative_speed.BOX_NAMES; ``two_frame`` is the paper's Prop. 2 box), `box_settings` overrides
    `perception.relative_speed.BoxSettings` fields."""
    factory = PROVIDERS.get(name)
    return factory(
        n_egos=n_egos,
        step_s=step_s,
        seed=seed,
        lag_s=lag_s,
        model=model,
        noisy=noisy,
        integration=integration,
        box=box,
        box_settings=box_settings,
        backend=backend,
    )
