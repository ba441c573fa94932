"""Fit and calibrate a model's lead-presence (free-road) decision (`perception.presence`) on scenes of its own
training families, store it next to the weights, and measure it on fresh scenes.

    OMP_NUM_THREADS=1 .venv/bin/python -m cosim.presence_calibration --model all_conditions \
        --scenes-cache runs/allcond2/scenes

Scenes: the model's recipe splits, re-drawn from the model card's scene settings and seeds (or loaded from the
training run's scene cache, which holds the same records): the decision is *fitted* on the calibration split
and its threshold *calibrated* on the lead scenes of the test split. The backbones never trained on either (their
outputs on the training split are optimistic). The measured figures come from fresh scenes (``--eval-seed``,
a base seed no recipe uses), each rendered in its own drawn weather; the per-condition figures are in
``python -m cosim.condition_eval``.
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
from cosim.study.results import shown_path

DEFAULT_EVAL_SEED = 11
"""Base scene seed of the fresh evaluation scenes (training uses 0, the OOD monitor 7)."""


def recipe_scenes(
    model: str | Path | None, splits: Sequence[str], cache_dir: Path | None
) -> tuple[dict[str, Any], Any, int]:
    """The model's recipe splits ({split: SceneSet}), its SceneSettings and base seed, from its model card."""
    from cosim.dataset import SceneSettings, split_seed, standard_splits
    from perception.models import model_card

    card = model_card(model)
    data = card.get("data", {})
    try:
        st = SceneSettings(**data["settings"])
        sizes = {s: int(data["splits"][s]["n"]) for s in splits}
        seeds = {s: int(data["splits"][s]["seed"]) for s in splits}
    except (KeyError, TypeError) as exc:
        raise ValueError(f"model card of {model}: no usable data.settings / data.splits ({exc})") from exc
    base = (seeds[splits[0]] - split_seed(0, splits[0])) // 1000
    if any(split_seed(base, s) != seeds[s] for s in splits):
        raise ValueError(f"model card of {model}: split seeds {seeds} are not those of one base seed")
    return standard_splits(sizes, base, st, cache_dir=cache_dir), st, base


def outputs(
    served: Any, scenes: Any, lead_style: str = "training", weather: Any = None, chunk: int = 1000
) -> tuple[NDArray[np.float32], NDArray[np.float64], NDArray[np.float64]]:
    """(z, mus, vars) of the served model on the scenes (each in its own weather unless ``weather``)."""
    zs, ms, vs = [], [], []
    for i in range(0, len(scenes), chunk):
        sub = scenes.subset(slice(i, i + chunk))
        left, right = sub.render(weather=weather, lead_style=lead_style)
        m, v, z = served.run(left, right)
        zs.append(z)
        ms.append(m)
        vs.append(v)
    return np.concatenate(zs), np.concatenate(ms), np.concatenate(vs)


def decision_figures(
    free: NDArray[np.bool_],
    headway_m: NDArray[np.float64],
    has_lead: NDArray[np.bool_],
    range_m: float,
    lead_limit_m: float,
) -> dict[str, Any]:
    """Free-road reads on free-road scenes and missed leads (read as free road) by headway band; a missed lead
    counts when the lead is closer than ``lead_limit_m`` (range_m - the free-road tolerance)."""
    from perception.presence import clopper_pearson_upper

    lead = has_lead & (headway_m < lead_limit_m)
    out: dict[str, Any] = {
        "n_free_road": int((~has_lead).sum()),
        "free_road_read": float(np.mean(free[~has_lead])) if (~has_lead).any() else float("nan"),
        "n_lead": int(lead.sum()),
        "missed_leads": int((free & lead).sum()),
        "missed_lead_rate_cp95_upper": clopper_pearson_upper(int((free & lead).sum()), int(lead.sum())),
        "missed_beyond_limit": int((free & has_lead & (headway_m >= lead_limit_m)).sum()),
        "missed_by_band": {},
    }
    for lo, hi in ((0.0, 20.0), (20.0, 40.0), (40.0, 60.0), (60.0, lead_limit_m)):
        sel = lead & (headway_m >= lo) & (headway_m < hi)
        out["missed_by_band"][f"{lo:g}-{hi:g}"] = {"n": int(sel.sum()), "missed": int((free & sel).sum())}
    return out


def calibrate_presence(
    model: str | Path | None,
    *,
    cache_dir: Path | None = None,
    eval_seed: int = DEFAULT_EVAL_SEED,
    n_eval: int = 2000,
    settings: Any = None,
    save: bool = True,
) -> dict[str, Any]:
    from cosim.dataset import generate_scenes, split_seed
    from perception.ensemble import load_ensemble
    from perception.ensemble.relative_speed_calibration import ensemble_checksum
    from perception.ensemble.serving import ServedEnsemble
    from perception.models import model_dir
    from perception.presence import PRESENCE_FILE, LeadPresence, PresenceSettings

    t0 = time.perf_counter()
    folder = model_dir(model)
    ens = load_ensemble(folder)
    served = ServedEnsemble.from_ensemble(ens)
    range_m = float(ens.range_m)
    sets, st, base = recipe_scenes(model, ("cal", "test"), cache_dir)
    print(f"scenes ready ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    fit_sc, cal_sc = sets["cal"], sets["test"]
    zf, mf, vf = outputs(served, fit_sc)
    print(f"fit split embedded ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    zc, mc, vc = outputs(served, cal_sc)
    print(f"calibration split embedded ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    free_fit = ~fit_sc.has_lead | (fit_sc.headway_m >= range_m)
    pres = LeadPresence(settings or PresenceSettings()).fit(zf, mf, vf, free_fit, range_m, fit_sc.headway_m)
    lead_cal = pres.calibration_leads(cal_sc.headway_m, cal_sc.has_lead)
    pres.calibrate(zc[lead_cal], mc[lead_cal], vc[lead_cal], cal_sc.headway_m[lead_cal])
    res: dict[str, Any] = {
        "model": shown_path(folder),
        "scenes": {
            "fit": {"split": "cal", "n": len(fit_sc), "seed": split_seed(base, "cal")},
            "calibration": {"split": "test", "n": len(cal_sc), "seed": split_seed(base, "test")},
        },
        "settings": dataclasses.asdict(pres.settings),
        "fit": pres.info["fit"],
        "calibration": pres.info["calibration"],
        "calibration_free_road_read": float(np.mean(pres.is_free(zc, mc, vc)[~cal_sc.has_lead])),
    }
    if n_eval > 0:
        ev = generate_scenes(n_eval, split_seed(eval_seed, "test"), st)
        ze, me, ve = outputs(served, ev)
        res["fresh"] = {"n": n_eval, "seed": split_seed(eval_seed, "test")}
        res["fresh"].update(
            decision_figures(pres.is_free(ze, me, ve), ev.headway_m, ev.has_lead, range_m, pres.lead_limit_m)
        )
        print(f"fresh scenes evaluated ({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
    pres.info.update({k: v for k, v in res.items() if k not in ("settings", "fit", "calibration")})
    if save:
        out = folder / PRESENCE_FILE
        pres.save(out, ensemble_checksum(folder))
        res["saved"] = str(out)
    res["wall_s"] = time.perf_counter() - t0
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="all_conditions", help="registered model name or weights folder")
    ap.add_argument(
        "--scenes-cache",
        type=Path,
        default=None,
        help="folder with the recipe's scenes_<split>.npz (a training run's OUT/scenes); redrawn if absent",
    )
    ap.add_argument("--eval-seed", type=int, default=DEFAULT_EVAL_SEED, help="base seed of the fresh scenes")
    ap.add_argument("--n-eval", type=int, default=2000, help="fresh scenes measured (0: none)")
    ap.add_argument("--miss-rate", type=float, default=None, help="target missed-lead rate (default 0.001)")
    ap.add_argument("--no-save", action="store_true", help="measure only")
    ap.add_argument("--json", type=Path, default=None, help="also write the results here")
    args = ap.parse_args(argv)
    from perception.presence import PresenceSettings

    # checked before the scenes are drawn and embedded (numpy's "expected non-negative integer" came after them)
    bad = (
        f"--n-eval must be >= 0 (got {args.n_eval})"
        if args.n_eval < 0
        else f"--eval-seed must be >= 0 (got {args.eval_seed})"
        if args.eval_seed < 0
        else f"--scenes-cache {args.scenes_cache}: is not a folder"
        if args.scenes_cache is not None and args.scenes_cache.exists() and not args.scenes_cache.is_dir()
        else json_option_error(args.json)
    )
    if bad is not None:
        print(f"error: {bad}", file=sys.stderr)
        return 2

    def compute() -> dict[str, Any]:
        st = PresenceSettings() if args.miss_rate is None else PresenceSettings(miss_rate=args.miss_rate)
        return calibrate_presence(
            args.model,
            cache_dir=args.scenes_cache,
            eval_seed=args.eval_seed,
            n_eval=args.n_eval,
            settings=st,
            save=not args.no_save,
        )

    return report_results(compute, args.json)


if __name__ == "__main__":
    sys.exit(main())
