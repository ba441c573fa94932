"""The five-panel closed-loop figure of the paper's Fig. 8, shared by `cosim run` and `cosim kinematic`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

Series = NDArray[np.float64]


def five_panel_figure(
    path: Path,
    t: Series,
    *,
    mu: Series,
    lo: Series,
    hi: Series,
    truth: Series,
    qhat: Series,
    speeds: Mapping[str, Series],
    accels: Mapping[str, Series],
    bound: Series,
    d_s_m: float | None = None,
    v_set_mps: float | None = None,
    band_label: str = "conformal interval",
    title: str = "",
) -> None:
    """(a) headway estimate with its conformal band and the truth; (b) qhat; (c) speeds; (d) accelerations
    (piecewise constant over a control step); (e) probabilistic safety lower bound 1 - 2 alpha_hat. NaN = gap."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(5, 1, figsize=(7.0, 10.0), sharex=True, constrained_layout=True)
    ax[0].fill_between(t, lo, hi, color="tab:blue", alpha=0.25, lw=0, label=band_label)
    ax[0].plot(t, mu, color="tab:blue", lw=1.2, label="estimate")
    ax[0].plot(t, truth, "k--", lw=1.0, label="truth")
    if d_s_m is not None:
        ax[0].axhline(d_s_m, color="tab:red", lw=0.8, ls=":", label="$d_s$")
    ax[0].set_ylabel("headway [m]")
    ax[1].plot(t, qhat, color="tab:purple")
    ax[1].axhline(0.0, color="grey", lw=0.6)
    ax[1].set_ylabel(r"$\hat q$")
    for label, v in speeds.items():
        ax[2].plot(t, v, label=label)
    if v_set_mps is not None:
        ax[2].axhline(v_set_mps, color="grey", ls=":", lw=1, label=r"$v_s$")
    ax[2].set_ylabel("speed [m/s]")
    for i, (label, a) in enumerate(accels.items()):
        ax[3].step(t, a, where="post", lw=1.0 if i == 0 else 0.8, ls="-" if i == 0 else "--", label=label)
    ax[3].set_ylabel(r"accel [m/s$^2$]")
    ax[4].plot(t, bound, color="tab:green")
    ax[4].set_ylim(-0.05, 1.05)
    ax[4].set_ylabel(r"$1-2\hat\alpha$")
    ax[4].set_xlabel("time [s]")
    for a in (ax[0], ax[2], ax[3]):
        a.legend(loc="best", fontsize=7)
    for a, letter in zip(ax, "abcde"):
        a.grid(alpha=0.3)
        a.set_title(f"({letter})", loc="left", fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def egos_summary_figure(
    path: Path, records: Sequence[Any], *, title: str = "", d_s_m: float | None = None
) -> None:
    """One figure for many egos: every ego's speed and headway over time, and each ego's min gap."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_ego: dict[str, list[Any]] = {}
    for r in records:
        by_ego.setdefault(r.ego_id, []).append(r)
    fig, axs = plt.subplots(3, 1, figsize=(8, 8))
    gaps = []
    for rs in by_ego.values():
        t = np.array([r.time_s for r in rs])
        v = np.array([float(r.truth.ego_speed_mps) for r in rs])
        d = np.array([float(r.truth.headway_m) for r in rs])
        d[~np.isfinite(d)] = np.nan
        axs[0].plot(t, v, lw=0.6, alpha=0.6)
        axs[1].plot(t, d, lw=0.6, alpha=0.6)
        gaps.append(np.nanmin(d) if np.isfinite(d).any() else np.nan)
    if d_s_m is not None:
        axs[1].axhline(d_s_m, color="k", ls=":", lw=1, label=f"d_s = {d_s_m:g} m")
        axs[2].axhline(d_s_m, color="k", ls=":", lw=1)
        axs[1].legend(fontsize=8)
    axs[0].set_ylabel("ego speed (m/s)")
    axs[1].set_ylabel("headway (m)")
    axs[1].set_xlabel("time (s)")
    axs[2].bar(range(len(gaps)), gaps, color="tab:blue")
    axs[2].set_xlabel(f"ego (in order: {len(gaps)} egos)")
    axs[2].set_ylabel("min gap (m)")
    axs[0].set_title(f"{title}: {len(by_ego)} egos" if title else f"{len(by_ego)} egos")
    for ax in axs:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
