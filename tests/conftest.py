"""Shared test helpers: figures are checked by what they draw, not by the size of the PNG."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from numpy.typing import NDArray


@dataclass
class SavedFigures:
    """Every matplotlib figure saved while the fixture is active, by the file name it went to."""

    by_name: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, name: str) -> Any:
        return self.by_name[name]

    def panels(self, name: str) -> list[Any]:
        """The figure's data axes (colour bars and image panels included), in drawing order."""
        return list(self.by_name[name].get_axes())


@pytest.fixture
def saved_figures(monkeypatch: pytest.MonkeyPatch) -> Iterator[SavedFigures]:
    """Record each figure at `savefig` (the file is still written) so a test can read its axes and data."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    saved = SavedFigures()
    original = Figure.savefig

    def savefig(self: Any, fname: Any, *args: Any, **kwargs: Any) -> Any:
        saved.by_name[Path(str(fname)).name] = self
        return original(self, fname, *args, **kwargs)

    monkeypatch.setattr(Figure, "savefig", savefig)
    yield saved


def png_pixels(path: Path) -> NDArray[np.float64]:
    """Decode a PNG (H, W, channels) in [0, 1]; fails on anything that is not a readable PNG."""
    import matplotlib.image

    with open(path, "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    img = np.asarray(matplotlib.image.imread(str(path)), dtype=np.float64)
    assert img.ndim == 3 and img.shape[2] in (3, 4), img.shape
    return img


def ink_fraction(img: NDArray[np.float64]) -> float:
    """Share of pixels that are not (near) white: an empty or blank figure has almost none."""
    rgb = img[..., :3]
    return float(np.mean(np.any(rgb < 0.9, axis=-1)))


def line_data(ax: Any, label: str) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(x, y) of the line with this legend label on ``ax``."""
    for line in ax.get_lines():
        if line.get_label() == label:
            return np.asarray(line.get_xdata(), dtype=np.float64), np.asarray(
                line.get_ydata(), dtype=np.float64
            )
    raise AssertionError(f"no line labelled {label!r} (have {[x.get_label() for x in ax.get_lines()]})")
