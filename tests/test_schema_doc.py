"""The schema is defined once: the README table is generated from the scenario classes and the registries."""

from __future__ import annotations

import dataclasses

from cosim import scenario as sc
from cosim.manoeuvres import MANOEUVRES
from cosim.schema import readme_path, readme_with_table, schema_table


def test_readme_schema_table_is_not_stale() -> None:
    text = readme_path().read_text(encoding="utf-8")
    assert readme_with_table(text) == text, (
        "sumo_scenarios/README.md is stale: run `python -m cosim.schema --write`"
    )


def test_every_schema_key_has_a_doc_line_and_a_row() -> None:
    table = schema_table()
    classes = [sc.Scenario, sc.EgoSpec, sc.LeadSpec, sc.CutInSpec, sc.TrafficSpec, sc.PerceptionSpec]
    classes += [sc.ControllerSpec] + [MANOEUVRES.get(k) for k in MANOEUVRES]  # type: ignore[list-item]
    nested = {
        "egos",
        "lead",
        "traffic",
        "weather",
        "camera",
        "perception",
        "controller",
        "manoeuvre",
        "cut_in",
    }
    nested |= {"noisy", "settings"}  # their own rows: library settings classes
    for cls in classes:
        for f in dataclasses.fields(cls):
            if f.metadata.get("key") is False or f.name in nested:
                continue
            assert f.metadata.get("doc"), f"{cls.__name__}.{f.name} has no doc line"
            assert f"{f.name}`" in table, f"{cls.__name__}.{f.name} is missing from the table"


def test_table_defaults_come_from_the_classes() -> None:
    """A changed default changes the table (so the README cannot drift from the reader)."""
    field = next(f for f in dataclasses.fields(sc.TrafficSpec) if f.name == "min_gap_m")
    assert "| `traffic.min_gap_m` | float >= 0, 6 |" in schema_table()
    assert field.default == 6.0
