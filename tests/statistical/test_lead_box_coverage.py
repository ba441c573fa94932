"""Coverage of the lead-aware boxes against simulated leads with bounded acceleration (issue 8, item 1).

Independent windows (one box per simulated trajectory), so the plain binomial law applies: with 3,000 windows a
coverage of 0.8 has a standard deviation of 0.0073; we require the observed coverage to exceed 0.8 - 3 sd, and the
paper's Prop. 2 box to fall clearly below 0.8 on the same windows (so the test can fail)."""

from __future__ import annotations

import numpy as np

from perception.conformal import conformal_quantile, state_box, state_box_lead_aware
from perception.relative_speed import BoxSettings, calibration_scores, dv_box, dv_scale_factor
from perception.relative_speed import simulate_calibration_windows as windows

N = 3000
H = 0.1


def _gauss(d: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    sigma = 0.05 + 0.01 * d
    return d + sigma * rng.standard_normal(d.shape), sigma


def test_two_frame_lead_box_keeps_prop2_guarantee_for_braking_leads() -> None:
    rng = np.random.default_rng(2024)
    frames = 11  # the paper's 1 s lag
    w = windows(N, rng, frames=frames, step_s=H, lead_accel_range_mps2=(-6.0, 2.0))
    mu, sigma = _gauss(w["headway_m"], rng)
    cal = np.sort(np.abs(rng.standard_normal(10_000)))  # the Gaussian estimator's own scores
    q = conformal_quantile(cal, 0.1)
    hit_lead, hit_paper = [], []
    for j in range(N):
        args = (
            mu[j, -1],
            sigma[j, -1],
            mu[j, 0],
            sigma[j, 0],
            w["ego_speed_mps"][j, -1],
            w["ego_accel_mps2"][j],
        )
        truth = np.array([w["headway_m"][j, -1], w["dv_true_mps"][j], w["ego_speed_mps"][j, -1]])
        xb, r, m = state_box_lead_aware(
            *args, H, lead_accel_min_mps2=-6.0, lead_accel_max_mps2=2.0, integration="euler"
        )
        hit_lead.append(bool(np.all(np.abs(truth - xb) <= q * r + m + 1e-9)))
        xp, rp = state_box(*args, H, integration="euler")
        hit_paper.append(bool(np.all(np.abs(truth - xp) <= q * rp + 1e-9)))
    sd = np.sqrt(0.8 * 0.2 / N)
    assert np.mean(hit_lead) >= 0.8 - 3 * sd
    assert np.mean(hit_paper) < 0.8 - 3 * sd


def test_windowed_box_coverage_at_one_minus_two_alpha() -> None:
    """Calibrate the windowed dv score on one set of windows, test the whole box (d and dv) on fresh ones."""
    rng = np.random.default_rng(7)
    s = BoxSettings()
    frames = round(s.window_s / H) + 1
    cal_d = np.sort(np.abs(rng.standard_normal(10_000)))
    wc = windows(N, rng, frames=frames, step_s=H)
    muc, sgc = _gauss(wc["headway_m"], rng)
    dv_scores = calibration_scores(wc, muc, sgc, s, H)
    k = dv_scale_factor(dv_scores, cal_d)
    wt = windows(N, rng, frames=frames, step_s=H)
    mut, sgt = _gauss(wt["headway_m"], rng)
    for alpha in (0.05, 0.1, 0.2):
        q = conformal_quantile(cal_d, alpha)
        hits = []
        for j in range(N):
            b = dv_box(mut[j], sgt[j], wt["ego_speed_mps"][j, -1], wt["ego_accel_mps2"][j], H, s)
            d_ok = abs(mut[j, -1] - wt["headway_m"][j, -1]) <= q * sgt[j, -1]
            dv_ok = abs(wt["dv_true_mps"][j] - b.dv_centre) <= q * k * b.dv_scale + b.dv_margin
            hits.append(d_ok and dv_ok)
        target = 1 - 2 * alpha
        assert np.mean(hits) >= target - 3 * np.sqrt(target * (1 - target) / N)
