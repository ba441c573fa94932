"""The ensemble's relative-speed calibration, stored next to its weights (numpy + json only; no rendering here).

`relative_speed_calibration.json` in the ensemble directory holds, per calibration window (a short rendered
sequence with a braking or accelerating lead, run through the ensemble: `cosim.dv_calibration` writes it), the
residual of the unshifted least-squares relative speed ``dv_true - slope``, its noise scale ``s`` and its effective
lag. The scores of `perception.relative_speed.relative_speed_score` are recomputed from these for any lead
acceleration bounds, so only the window (``window_s``, ``step_s``) is fixed by the file. ``ensemble_sha256`` is the
sha256 of the weights' checksums in model_card.json: a file computed for other weights is refused.
"""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

DV_CALIBRATION_JSON = "relative_speed_calibration.json"

REGENERATE = "regenerate it with: .venv/bin/python -m cosim.dv_calibration --model DIR"


def ensemble_checksum(model_dir: Path) -> str:
    """sha256 of the weight files' sha256 entries of model_card.json (what the calibration was computed for)."""
    card = json.loads((model_dir / "model_card.json").read_text())
    files = card.get("files", {})
    return hashlib.sha256(json.dumps(files, sort_keys=True).encode()).hexdigest()


def _dir(model: Path | str | None) -> Path:
    from perception.ensemble.io import SHIPPED_DIR

    return SHIPPED_DIR if model is None else Path(model)


def save_dv_calibration(
    model: Path | str | None,
    *,
    residual_mps: NDArray[np.float64],
    scale_mps: NDArray[np.float64],
    lag_eff_s: NDArray[np.float64],
    window_s: float,
    step_s: float,
    meta: dict[str, Any] | None = None,
) -> Path:
    """Write the calibration windows next to the weights of `model` (None = the shipped ensemble)."""
    from perception.jsonio import write_json

    d = _dir(model)
    path = d / DV_CALIBRATION_JSON
    doc = {
        "ensemble_sha256": ensemble_checksum(d),
        "window_s": float(window_s),
        "step_s": float(step_s),
        "n": int(len(residual_mps)),
        "meta": meta or {},
        "residual_mps": [float(x) for x in residual_mps],
        "scale_mps": [float(x) for x in scale_mps],
        "lag_eff_s": [float(x) for x in lag_eff_s],
    }
    write_json(path, doc)
    return path


def load_dv_calibration(model: Path | str | None, settings: Any, step_s: float) -> NDArray[np.float64]:
    """Sorted dv scores for `settings` (a `perception.relative_speed.BoxSettings`); ValueError naming the file when
    it is missing, computed for other weights or for another window."""
    from perception.relative_speed import lead_margin

    d = _dir(model)
    path = d / DV_CALIBRATION_JSON
    if not path.is_file():
        raise ValueError(
            f"{path}: no relative-speed calibration for this ensemble (box 'windowed'); {REGENERATE}"
        )
    try:
        doc = json.loads(path.read_text())
        res = np.asarray(doc["residual_mps"], np.float64)
        scale = np.asarray(doc["scale_mps"], np.float64)
        lag = np.asarray(doc["lag_eff_s"], np.float64)
        window_s, file_step_s, sha = float(doc["window_s"]), float(doc["step_s"]), str(doc["ensemble_sha256"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: unreadable relative-speed calibration ({exc}); {REGENERATE}") from None
    if sha != ensemble_checksum(d):
        raise ValueError(f"{path}: ensemble_sha256 does not match the weights in {d}; {REGENERATE}")
    if not (math.isclose(window_s, settings.window_s) and math.isclose(file_step_s, step_s)):
        raise ValueError(
            f"{path}: calibrated for window_s = {window_s:g} s, step_s = {file_step_s:g} s, not "
            f"perception.box_settings.window_s = {settings.window_s:g} s, step_s = {step_s:g} s; {REGENERATE}"
        )
    shift, margin = lead_margin(settings, 1.0)
    scores = np.maximum(np.abs(res - shift * lag) - margin * lag, 0.0) / np.maximum(scale, 1e-12)
    return np.sort(scores)
