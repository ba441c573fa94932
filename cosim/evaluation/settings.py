"""Sizes and conditions of `cosim evaluate` (the settings dataclass and the test conditions)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from perception import evaluation as ev

__all__ = ["EvaluationSettings", "ood_conditions"]


@dataclass(frozen=True)
class EvaluationSettings:
    """Sizes of the evaluation; `quick()` is the profile for tests and smoke runs."""

    n_test: int = 5000
    """In-distribution test samples (issue: at least 5,000)."""
    n_ood: int = 2000
    """Samples per out-of-distribution set (rain, night, unseen lead)."""
    n_fgsm: int = 1000
    """Test samples attacked at each FGSM epsilon."""
    n_trajectory: int = 300
    """Frames of the 5 -> 60 -> 5 m trajectory (fig. 4)."""
    epsilons: tuple[float, ...] = ev.FGSM_EPSILONS
    """FGSM step sizes on [0, 1] images."""
    levels: tuple[float, ...] = ev.COVERAGE_LEVELS
    """Coverage levels 1 - alpha."""
    ood_intensities: tuple[float, ...] = (0.5, 1.0)
    """Rain and night intensities in [0, 1] of the OOD sets (one set per kind and intensity)."""
    batch_size: int = 128
    """Inference batch size (FGSM uses half of it)."""
    fgsm_objective: str = "mixture"
    """What FGSM ascends: "mixture" (NLL of the eq. 7 mixture) or "paths" (sum of the paths' eq. 6 NLLs)."""
    both_variants: bool = True
    """Run the OOD sets and FGSM on the dense ensemble too (when its checkpoints are found), not only on the
    pruned one."""
    latency_reps: int = 50
    """Timed single-pair calls for the latency figure (median reported); 0 skips the latency measurement."""

    def __post_init__(self) -> None:
        for name in ("n_test", "n_ood", "n_fgsm", "n_trajectory", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"EvaluationSettings.{name} must be >= 1 (got {getattr(self, name)})")
        if self.latency_reps < 0:
            raise ValueError(f"EvaluationSettings.latency_reps must be >= 0 (got {self.latency_reps})")
        if self.fgsm_objective not in ("mixture", "paths"):
            raise ValueError(
                f"EvaluationSettings.fgsm_objective must be 'mixture' or 'paths' (got {self.fgsm_objective!r})"
            )
        if not self.ood_intensities or not all(0.0 <= x <= 1.0 for x in self.ood_intensities):
            raise ValueError(
                f"EvaluationSettings.ood_intensities must be values in [0, 1] (got {self.ood_intensities})"
            )

    @classmethod
    def quick(cls) -> EvaluationSettings:
        return cls(
            n_test=200,
            n_ood=64,
            n_fgsm=32,
            n_trajectory=40,
            epsilons=(0.0, 2 / 255, 8 / 255),
            latency_reps=10,
        )


def ood_conditions(intensities: Sequence[float]) -> list[tuple[str, str, float, str]]:
    """(name, weather kind, intensity, lead style) of every test condition; "clear" is the in-distribution one."""
    out = [("clear", "clear", 0.0, "training")]
    for kind in ("rain", "night"):
        out += [(f"{kind} {x:g}", kind, float(x), "training") for x in intensities]
    out.append(("unseen lead", "clear", 0.0, "unseen"))
    return out
