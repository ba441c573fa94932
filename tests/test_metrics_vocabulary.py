"""One metrics vocabulary: every key `cosim run` and `cosim kinematic` write is defined once, with its unit, in
`cosim.metrics`, and docs/metrics.md is generated from it."""

from __future__ import annotations

from pathlib import Path

from cosim.metrics import METRICS, markdown_table, unknown_keys
from cosim.recording import METRIC_KEYS

DOCS = Path(__file__).resolve().parent.parent / "docs" / "metrics.md"


def test_the_required_run_keys_are_defined() -> None:
    assert [k for k in METRIC_KEYS if k not in METRICS or "run" not in METRICS[k].producers] == []


def test_unknown_keys_flags_a_name_of_the_other_command() -> None:
    assert unknown_keys({"collision": True, "min_gap_m": 3.0}, "kinematic") == []
    assert unknown_keys({"collided": True, "min_headway_m": 3.0}, "run") == ["collided", "min_headway_m"]
    assert unknown_keys({"coverage_steps": 3}, "kinematic") == ["coverage_steps"]  # a run-only metric


def test_every_metric_has_a_unit_and_a_description() -> None:
    for m in METRICS.values():
        assert m.unit and len(m.description) > 10 and m.producers, m.name
        assert m.kind in ("metric", "timing", "context"), m.name


def test_docs_table_is_generated_from_the_vocabulary() -> None:
    assert DOCS.read_text() == markdown_table(), (
        "docs/metrics.md is stale: python -m cosim.metrics > docs/metrics.md"
    )
