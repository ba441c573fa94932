"""The training recipe is reproducible: the same profile and seed give bit-identical weights and scores.

The shipped weights rely on this ("the CPU recipe reproduces them"); the quick profile runs the same code path
(scene generation, rendering, three worker processes, pruning, calibration) in about 20 s.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cosim.cli import main


@pytest.mark.slow
def test_quick_profile_twice_gives_identical_checksums(tmp_path: Path) -> None:
    cards = []
    for i in (1, 2):
        out = tmp_path / f"run{i}"
        assert main(["train", "--profile", "quick", "--out", str(out), "--seed", "5"]) == 0
        cards.append(json.loads((out / "weights" / "model_card.json").read_text())["files"])
    assert cards[0].keys() == cards[1].keys() and len(cards[0]) >= 4
    assert cards[0] == cards[1]
