"""The deep ensemble's evaluation behind `cosim evaluate` (the paper's Figs. 3-6 and its results tables).

- `settings`: `EvaluationSettings` (sizes, levels, FGSM objective) and the test conditions;
- `scenes`: fresh test-scene seeds, the 5 -> 60 -> 5 m trajectory, the condition groups of conditional coverage;
- `dense`: the ensemble before pruning, from a training run's checkpoints;
- `pipeline`: `run_evaluation` (render, predict, metrics of `perception.evaluation`, write results and figures);
- `figures`, `report`, `latency`: the figures, results.md, the latency measurement.

The metrics themselves are library code (`perception.evaluation`, numpy + torch); this package renders scenes with
`cosim.dataset` and writes files. `cosim/commands/evaluate.py` holds the argparse front end only.
"""

from cosim.evaluation.pipeline import run_evaluation
from cosim.evaluation.settings import EvaluationSettings, ood_conditions

__all__ = ["EvaluationSettings", "ood_conditions", "run_evaluation"]
