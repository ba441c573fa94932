"""The keys the second wave added to the scenario schema: traffic.equipped_fraction and perception.model."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cosim.scenario import ScenarioError, dump_scenario, load_scenario
from perception.models import MODELS, model_dir

ROOT = Path(__file__).resolve().parent.parent
HIGHWAY = ROOT / "sumo_scenarios" / "networks" / "highway.net.xml"

BASE = f"""
name = "k"
duration_s = 5.0
network = "{HIGHWAY}"

[[ego]]
lane = 1

[lead]
start_position_m = 150.0
"""


def load(tmp_path: Path, extra: str) -> object:
    p = tmp_path / "k.toml"
    p.write_text(BASE + extra)
    return load_scenario(p)


def test_equipped_fraction_is_read_bounded_and_dumped(tmp_path: Path) -> None:
    s = load(tmp_path, "\n[traffic]\nvehicles = 20\nequipped_fraction = 0.25\n")
    assert s.traffic.equipped_fraction == 0.25  # type: ignore[attr-defined]
    assert load(tmp_path, "").traffic.equipped_fraction == 0.0  # type: ignore[attr-defined]
    for bad, msg in (
        ("1.5", r"must be <= 1 \(got 1.5\)"),
        ("-0.1", r"must be >= 0"),
        ('"half"', "must be a number"),
    ):
        with pytest.raises(ScenarioError, match=r"k.toml: traffic.equipped_fraction " + msg):
            load(tmp_path, f"\n[traffic]\nequipped_fraction = {bad}\n")
    out = tmp_path / "d.toml"
    dump_scenario(s, out)  # type: ignore[arg-type]
    assert load_scenario(out) == s


def test_perception_model_by_name_default_and_folder(tmp_path: Path) -> None:
    s = load(tmp_path, "")
    assert s.perception.model == MODELS.default  # type: ignore[attr-defined]
    assert s.perception.model_dir == model_dir(MODELS.default)  # type: ignore[attr-defined]
    assert load(tmp_path, '\n[perception]\nmodel = "paper"\n').perception.model == "paper"  # type: ignore[attr-defined]
    folder = tmp_path / "my_model"
    folder.mkdir()
    (folder / "model_card.json").write_text(json.dumps({"camera": {}}))
    s2 = load(tmp_path, '\n[perception]\nmodel = "my_model"\n')
    assert s2.perception.model == folder.resolve()  # type: ignore[attr-defined]
    out = tmp_path / "d.toml"
    dump_scenario(s2, out)  # type: ignore[arg-type]
    assert load_scenario(out) == s2
    with pytest.raises(
        ScenarioError,
        match=r"k.toml: perception.model must be a shipped model \(paper[^)]*\) or a "
        r"folder with model_card.json \(got 'fancy'\)",
    ):
        load(tmp_path, '\n[perception]\nmodel = "fancy"\n')


def test_python_310_reads_toml_through_the_declared_tomli_fallback() -> None:
    """cosim.scenario imports tomli on Python < 3.11 (no tomllib there): it must be a declared dependency."""
    import re
    import sys

    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    assert re.search(r"""["']tomli[^"']*;\s*python_version\s*<\s*['"]3\.11['"]["']""", text)
    src = (ROOT / "cosim" / "scenario.py").read_text(encoding="utf-8")
    assert (
        "if sys.version_info >= (3, 11):\n    import tomllib\nelse:" in src
        and "import tomli as tomllib" in src
    )
    if sys.version_info < (3, 11):  # pragma: no cover - exercised on a 3.10 interpreter
        import tomli  # noqa: F401
