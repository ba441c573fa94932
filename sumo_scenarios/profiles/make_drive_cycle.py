"""Generate nedc.csv: an NEDC-style drive cycle (4 x ECE-15 urban + EUDC extra-urban), capped at 20 m/s.

SUMO ships no measured cycles (its tools/emissions/nefz.py prints the NEDC); this writes the same regulatory
segments as piecewise-linear knots, sampled at 1 s, with the speed capped at V_CAP_MPS (the MPC's v_max in the
paper). Gear-change pauses hold the speed. Run:  .venv/bin/python sumo_scenarios/profiles/make_drive_cycle.py
"""

from __future__ import annotations

from pathlib import Path

V_CAP_MPS = 20.0
"""The paper's v_max: the EUDC's 100 and 120 km/h sections are cut to this."""

# (duration_s, end speed km/h): linear ramps from the previous speed; ECE-15 as in UNECE R83 (195 s)
ECE15 = [
    (11, 0),
    (4, 15),
    (8, 15),
    (2, 10),
    (3, 0),
    (21, 0),
    (5, 15),
    (2, 15),
    (5, 32),
    (24, 32),
    (8, 10),
    (3, 0),
    (21, 0),
    (5, 15),
    (2, 15),
    (9, 35),
    (2, 35),
    (8, 50),
    (12, 50),
    (8, 35),
    (13, 35),
    (2, 35),
    (7, 10),
    (3, 0),
    (7, 0),
]
# EUDC (400 s)
EUDC = [
    (20, 0),
    (5, 15),
    (2, 15),
    (9, 35),
    (2, 35),
    (8, 50),
    (2, 50),
    (13, 70),
    (50, 70),
    (8, 50),
    (69, 50),
    (13, 70),
    (50, 70),
    (35, 100),
    (30, 100),
    (20, 120),
    (10, 120),
    (16, 80),
    (8, 50),
    (10, 0),
    (20, 0),
]


def knots() -> list[tuple[float, float]]:
    pts = [(0.0, 0.0)]
    t = 0.0
    for duration, kmh in ECE15 * 4 + EUDC:
        t += duration
        pts.append((t, kmh / 3.6))
    return pts


def sample(pts: list[tuple[float, float]], step_s: float = 1.0) -> list[tuple[float, float]]:
    out = []
    k = 0
    t = 0.0
    end = pts[-1][0]
    while t <= end + 1e-9:
        while k + 1 < len(pts) and pts[k + 1][0] < t:
            k += 1
        (t0, v0), (t1, v1) = pts[k], pts[min(k + 1, len(pts) - 1)]
        v = v0 if t1 == t0 else v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        out.append((t, min(v, V_CAP_MPS)))
        t += step_s
    return out


def main() -> None:
    path = Path(__file__).resolve().parent / "nedc.csv"
    rows = sample(knots())
    with open(path, "w") as f:
        f.write("t_s,v_mps\n")
        for t, v in rows:
            f.write(f"{t:.1f},{v:.4f}\n")
    print(f"{path}: {len(rows)} samples, {rows[-1][0]:.0f} s, max {max(v for _, v in rows):.2f} m/s")


if __name__ == "__main__":
    main()
