"""Fit and calibrate a model's OOD monitor (`perception.ood`) on freshly drawn in-distribution scenes, store it
next to the weights, and measure its alarm rates on held-out in-distribution scenes and on shifted conditions.

    OMP_NUM_THREADS=1 .venv/bin/python -m cosim.ood_calibration                    # the shipped (paper) model
    OMP_NUM_THREADS=1 .venv/bin/python -m cosim.ood_calibration --model DIR --weathers clear rain:0.3 night:0.3

In-distribution means the model's training conditions: `--weathers` lists them (``kind`` or ``kind:intensity``;
scenes are rendered round-robin over the list) and `--lead-style` the lead appearance; or, for a model trained on
`cosim.dataset.ALL_CONDITIONS` scenes, ``--scenes all_conditions`` draws from that distribution and renders each
scene in its own drawn weather (then `--weathers` is ignored):

    OMP_NUM_THREADS=1 .venv/bin/python -m cosim.ood_calibration --model DIR --scenes all_conditions \
        --shifted fog:0.5 fog:0.8 unseen_lead
 The scene seeds are
`cosim.dataset.split_seed(--seed, ...)` with a base seed no training split uses (default 7), so fit,
calibration and test scenes come from different SUMO runs than training and than each other.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from cosim.errors import json_option_error, report_results


def _weather(token: str) -> Any:
    from cosim.render import WeatherSpec

    kind, _, inten = token.partition(":")
    return WeatherSpec(kind=kind, intensity=float(inten) if inten else 0.7)


def render_conditions(
    scenes: Any, weathers: Sequence[Any], lead_style: str = "training"
) -> tuple[NDArray[np.uint8], NDArray[np.uint8]]:
    """Render scene i in weathers[i % len(weathers)] (None or a WeatherSpec)."""
    n = len(scenes)
    left = np.empty((n, *scenes_hw(scenes), 3), np.uint8)
    right = np.empty_like(left)
    for j, w in enumerate(weathers):
        idx = np.arange(j, n, len(weathers))
        if len(idx) == 0:
            continue
        sub = scenes.subset(idx)
        lj, rj = sub.render(weather=None if w is None or w.kind == "clear" else w, lead_style=lead_style)
        left[idx], right[idx] = lj, rj
    return left, right


def scenes_hw(scenes: Any) -> tuple[int, int]:
    from cosim.render import CameraSpec

    cam = CameraSpec()
    return cam.height_px, cam.width_px


def features(
    served: Any, left: NDArray[np.uint8], right: NDArray[np.uint8], monitor: Any = None
) -> tuple[NDArray[np.float32], NDArray[np.float64]]:
    """What the monitor reads: the served model's embeddings and the image statistics (the monitor's kind;
    without one, `perception.ood.image_features`)."""
    from perception.ood import image_features

    _, _, z = served.run(left, right)
    img = image_features(left, right) if monitor is None else monitor.image_features(left, right)
    return np.asarray(z), img


def condition_labels(scenes: Any, weathers: Sequence[Any]) -> NDArray[np.str_]:
    """The condition group of each scene for a per-group image density: its drawn weather kind (each scene
    rendered in its own weather) or the weather it is rendered in (round-robin over ``weathers``)."""
    n = len(scenes)
    if len(weathers) == 1 and weathers[0] is None:
        return np.asarray(scenes.weather_kind).astype(str)
    names = ["clear" if w is None else f"{w.kind}:{w.intensity:g}" for w in weathers]
    return np.array([names[i % len(names)] for i in range(n)])


def calibrate(
    model: Path | None,
    *,
    n_fit: int,
    n_cal: int,
    n_test: int,
    seed: int,
    weathers: Sequence[str],
    lead_style: str,
    shifted: Sequence[str],
    scenes_kind: str = "default",
    settings: Any = None,
    save: bool = True,
) -> dict[str, Any]:
    from cosim.dataset import generate_scenes, split_seed
    from perception.ensemble import load_ensemble
    from perception.ensemble.io import SHIPPED_DIR
    from perception.ensemble.serving import ServedEnsemble
    from perception.ood import OOD_FILE, OODMonitor, OODSettings

    t0 = time.perf_counter()
    ens = load_ensemble(model)
    served = ServedEnsemble.from_ensemble(ens)
    scene_settings: Any = None
    in_w: list[Any] = [_weather(w) for w in weathers]
    if scenes_kind == "all_conditions":
        import cosim.dataset as ds

        scene_settings = getattr(ds, "ALL_CONDITIONS", None)
        if scene_settings is None:
            raise ValueError(
                "--scenes all_conditions: this cosim.dataset has no ALL_CONDITIONS scene settings"
            )
        in_w = [None]  # each scene's own drawn weather
    elif scenes_kind != "default":
        raise ValueError(f"--scenes must be default or all_conditions (got {scenes_kind!r})")
    sets = {}
    scenes = {}
    mon = OODMonitor(settings or OODSettings())
    for split, n in (("train", n_fit), ("cal", n_cal), ("test", n_test)):
        scenes[split] = sc = generate_scenes(n, split_seed(seed, split), scene_settings)
        sets[split] = features(served, *render_conditions(sc, in_w, lead_style), mon)
        print(f"{split}: {n} scenes embedded ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    groups = condition_labels(scenes["train"], in_w) if mon.settings.image_groups else None
    mon.fit(*sets["train"], groups=groups).calibrate(*sets["cal"])
    res: dict[str, Any] = {
        "model": str(model or SHIPPED_DIR),
        "in_distribution": {
            "scenes": scenes_kind,
            "weathers": list(weathers) if scenes_kind == "default" else "per scene",
            "lead_style": lead_style,
        },
        "settings": dict(mon.settings.__dict__),
        "n_fit": n_fit,
        "n_cal": n_cal,
        "thresholds": {"embedding": mon.thresholds[0], "image": mon.thresholds[1]},
        "false_alarm_bound": mon.false_alarm_bound(),
        "alarm_rate": {"in_distribution_test": float(mon.alarm(*sets["test"]).mean())},
    }
    test_scenes = scenes["test"]
    for token in shifted:
        if token == "unseen_lead":
            frames = render_conditions(test_scenes, in_w, "unseen")
        else:
            frames = render_conditions(test_scenes, [_weather(token)], lead_style)
        res["alarm_rate"][token] = float(mon.alarm(*features(served, *frames, mon)).mean())
    mon.info = {k: v for k, v in res.items() if k != "settings"}
    if save:
        out = Path(model or SHIPPED_DIR) / OOD_FILE
        mon.save(out)
        res["saved"] = str(out)
    res["wall_s"] = time.perf_counter() - t0
    return res


def _bad_option(args: argparse.Namespace) -> str | None:
    """The first bad option value, worded ``--option ... (got ...)``, or None."""
    for opt, v in (("--n-fit", args.n_fit), ("--n-cal", args.n_cal), ("--n-test", args.n_test)):
        if v < 1:
            return f"{opt} must be >= 1 (got {v})"
    if args.seed < 0:
        return f"--seed must be >= 0 (got {args.seed})"
    for opt, tokens in (("--weathers", args.weathers), ("--shifted", args.shifted)):
        for token in tokens:
            if opt == "--shifted" and token == "unseen_lead":
                continue
            try:
                _weather(token)
            except ValueError as exc:
                return f"{opt}: {token!r} is not KIND or KIND:INTENSITY ({exc})"
    return json_option_error(args.json)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", type=Path, default=None, help="weights directory (default: the shipped one)")
    ap.add_argument("--n-fit", type=int, default=3000, help="scenes that fit the density model")
    ap.add_argument("--n-cal", type=int, default=3000, help="scenes that set the threshold")
    ap.add_argument("--n-test", type=int, default=1000, help="held-out scenes for the measured rates")
    ap.add_argument("--seed", type=int, default=7, help="base scene seed (training uses 0)")
    ap.add_argument("--weathers", nargs="+", default=["clear"], help="in-distribution conditions")
    ap.add_argument("--lead-style", default="training", choices=("training", "unseen"))
    ap.add_argument(
        "--scenes", default="default", choices=("default", "all_conditions"), help="scene distribution drawn"
    )
    ap.add_argument(
        "--shifted",
        nargs="*",
        default=["rain:0.7", "night:0.8", "rain:0.3", "night:0.3", "unseen_lead"],
        help="shifted conditions whose alarm rate is measured",
    )
    ap.add_argument("--false-alarm-rate", type=float, default=None, help="target (default OODSettings')")
    ap.add_argument(
        "--image-kind", default="global", choices=("global", "bands"), help="image statistics (OODSettings)"
    )
    ap.add_argument(
        "--image-groups", action="store_true", help="one image density per condition group (OODSettings)"
    )
    ap.add_argument("--no-save", action="store_true", help="measure only")
    ap.add_argument("--json", type=Path, default=None, help="also write the results here")
    args = ap.parse_args(argv)
    from perception.ood import OODSettings

    # checked before the minutes of rendering and embedding: a bad --shifted token raised only after them (the
    # calibration lost), and numpy's or a dataclass's message named no option
    bad = _bad_option(args)
    if bad is not None:
        print(f"error: {bad}", file=sys.stderr)
        return 2

    def compute() -> dict[str, Any]:
        st = OODSettings(image_kind=args.image_kind, image_groups=args.image_groups)
        if args.false_alarm_rate is not None:
            st = dataclasses.replace(st, false_alarm_rate=args.false_alarm_rate)
        return calibrate(
            args.model,
            n_fit=args.n_fit,
            n_cal=args.n_cal,
            n_test=args.n_test,
            seed=args.seed,
            weathers=args.weathers,
            lead_style=args.lead_style,
            shifted=args.shifted,
            scenes_kind=args.scenes,
            settings=st,
            save=not args.no_save,
        )

    return report_results(compute, args.json)


if __name__ == "__main__":
    sys.exit(main())
