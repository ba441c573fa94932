"""The one JSON writer: strict JSON, non-finite numbers as null, numpy and dataclasses converted, atomic files."""

from __future__ import annotations

import enum
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from perception.jsonio import dumps, read_json, to_json_value, write_json


class Colour(str, enum.Enum):
    RED = "red"


@dataclass
class Point:
    x: float
    tags: tuple[str, ...]


def test_non_finite_numbers_are_null_everywhere() -> None:
    doc = {"a": math.inf, "b": [-math.inf, np.float32("nan")], "c": {"d": np.array([1.0, np.inf])}}
    assert to_json_value(doc) == {"a": None, "b": [None, None], "c": {"d": [1.0, None]}}
    text = dumps(doc)
    assert "NaN" not in text and "Infinity" not in text
    assert json.loads(text, parse_constant=lambda c: pytest.fail(c)) == to_json_value(doc)


def test_numpy_enums_paths_dataclasses_and_keys() -> None:
    doc = {
        1: np.int64(3),
        "flag": np.bool_(True),
        "colour": Colour.RED,
        "path": Path("runs") / "x",
        "pt": Point(np.float64(1.5), ("a",)),
        "arr": np.arange(3, dtype=np.int16),
    }
    got = to_json_value(doc)
    assert got == {
        "1": 3,
        "flag": True,
        "colour": "red",
        "path": "runs/x",
        "pt": {"x": 1.5, "tags": ["a"]},
        "arr": [0, 1, 2],
    }
    assert type(got["1"]) is int and type(got["flag"]) is bool and type(got["pt"]["x"]) is float


def test_an_unknown_type_names_where_it_sits() -> None:
    with pytest.raises(TypeError, match=r"results\.rows\[1\]: cannot write object as JSON"):
        to_json_value({"results": {"rows": [1, object()]}})


def test_write_is_atomic_and_leaves_nothing_on_a_conversion_error(tmp_path: Path) -> None:
    p = tmp_path / "m.json"
    write_json(p, {"v": 1})
    with pytest.raises(TypeError):
        write_json(p, {"v": object()})
    assert read_json(p) == {"v": 1}  # the old file is untouched
    assert sorted(x.name for x in tmp_path.iterdir()) == ["m.json"]  # no temp file left behind
    assert p.read_text().endswith("}\n")


def test_read_json_is_strict_and_names_the_file(tmp_path: Path) -> None:
    p = tmp_path / "bad.json"
    p.write_text('{"a": NaN}')
    with pytest.raises(ValueError, match=r"bad\.json: not strict JSON: NaN"):
        read_json(p)
    p.write_text("{")
    with pytest.raises(ValueError, match=r"bad\.json: "):
        read_json(p)


def test_written_files_get_the_usual_mode_not_mkstemps_private_one(tmp_path) -> None:
    import os
    import stat

    p = write_json(tmp_path / "m.json", {"a": 1})
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(p.stat().st_mode) == 0o666 & ~mask
