"""probe4: held-out suite files and studies on the fork-server pool (bugs found, each with its test)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cosim.study.suite import SuiteError, load_suite

ROOT = Path(__file__).resolve().parent.parent
BASIC = ROOT / "sumo_scenarios" / "basic_follow.toml"


def _suite(tmp: Path, body: str) -> Path:
    p = tmp / "s.toml"
    p.write_text(f'[[case]]\nscenario = "{BASIC}"\nperceptions = ["oracle"]\nduration_s = 2.0\n{body}')
    return p


@pytest.mark.parametrize(
    "name",
    [
        "egos",  # the per-ego mapping: flattened to egos.<id>.<metric>, never compared itself
        "collision_info",  # a mapping
        "left_network",
        "perception_errors",
        "inference",  # context, never compared by a suite
        "render",
        "error",
        "control_us_p99",  # a timing metric (cosim.metrics kind), though no timing suffix
    ],
)
def test_tolerance_on_a_key_never_compared_is_refused(tmp_path: Path, name: str) -> None:
    # accepted before: `egos = { abs = 0.1 }` read as "every per-ego metric" loosened nothing, silently
    for where in ("[tolerances]", "[case.tolerances]"):
        body = f"{where}\n{name} = {{ abs = 0.1 }}\n"
        p = _suite(tmp_path, body) if where != "[tolerances]" else tmp_path / "t.toml"
        if where == "[tolerances]":
            p.write_text(f'{body}[[case]]\nscenario = "{BASIC}"\nperceptions = ["oracle"]\n')
        with pytest.raises(SuiteError, match=rf"{p.name}: (case\[0\]\.)?tolerances\.{name} "):
            load_suite(p)


def test_an_entrys_default_tolerance_is_refused_as_the_suites_own(tmp_path: Path) -> None:
    # it read "case[0].tolerances.default names no metric of `cosim run`"
    p = _suite(tmp_path, "[case.tolerances]\ndefault = { abs = 0.1 }\n")
    with pytest.raises(SuiteError, match=r"s.toml: case\[0\]\.tolerances\.default is the suite's own"):
        load_suite(p)


PLATOON = ROOT / "sumo_scenarios" / "platoon.toml"


@pytest.mark.parametrize(
    ("scenario", "extra", "name", "message"),
    [
        # per_ego = false stores and compares no egos.<id>.* breakdown: the tolerance could never apply
        (PLATOON, "per_ego = false\n", "egos.ego1.min_gap_m", r"per_ego = false"),
        # a misspelt ego id: the breakdown it meant stayed at the suite's tolerance
        (PLATOON, "", "egos.ego_1.min_gap_m", r"no ego 'ego_1'.*ego0, ego1, ego2"),
        # one ego: a suite stores no per-ego breakdown for it (the aggregates are that ego's)
        (BASIC, "", "egos.ego0.min_gap_m", r"no ego 'ego0'"),
    ],
)
def test_an_entrys_per_ego_tolerance_that_could_never_apply_is_refused(
    tmp_path: Path, scenario: Path, extra: str, name: str, message: str
) -> None:
    p = tmp_path / "s.toml"
    p.write_text(
        f'[[case]]\nscenario = "{scenario}"\nperceptions = ["oracle"]\n{extra}[case.tolerances]\n'
        f"{name} = {{ abs = 0.1 }}\n"
    )
    with pytest.raises(SuiteError, match=rf"s.toml: case\[0\]\.tolerances\.{name} .*{message}"):
        load_suite(p)


def test_an_entrys_per_ego_tolerance_on_its_egos_is_kept(tmp_path: Path) -> None:
    p = tmp_path / "s.toml"
    p.write_text(
        f'[[case]]\nscenario = "{PLATOON}"\nperceptions = ["oracle"]\n[case.tolerances]\n'
        "egos.ego2.min_gap_m = { abs = 0.1 }\n"
    )
    (case,) = load_suite(p).cases
    assert case.tolerances["egos.ego2.min_gap_m"].abs == 0.1


@pytest.mark.parametrize("where", ["[tolerances]", "[case.tolerances]"])
def test_one_tolerance_written_quoted_and_dotted_is_refused(tmp_path: Path, where: str) -> None:
    # TOML reads the two spellings as different keys; the later silently replaced the earlier
    both = '"egos.ego1.min_gap_m" = { abs = 0.1 }\negos.ego1.min_gap_m = { abs = 0.5 }\n'
    case = f'[[case]]\nscenario = "{PLATOON}"\nperceptions = ["oracle"]\n'
    p = tmp_path / "s.toml"
    p.write_text(f"{where}\n{both}{case}" if where == "[tolerances]" else f"{case}{where}\n{both}")
    with pytest.raises(SuiteError, match=r"s.toml: (case\[0\]\.)?tolerances\.egos\.ego1\.min_gap_m .*twice"):
        load_suite(p)
