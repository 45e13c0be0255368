"""Map pictures in the paper's Fig. 2 style: walls black, free white, doors brown,
signs as blue dots, room ids as text. Uses matplotlib's Agg backend (no display)."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from signnav.world.cells import CellKind
from signnav.world.grid import GridMap

__all__ = ["COLOURS", "MAX_PIXELS", "PictureScaled", "figure_inches", "label_font", "map_image",
           "render_map"]

#: The largest picture drawn, in pixels (4000 x 4000): a larger map is drawn smaller.
MAX_PIXELS = 16_000_000


class PictureScaled(UserWarning):
    """A picture was drawn smaller than asked, to stay within :data:`MAX_PIXELS`."""


def figure_inches(rows: int, cols: int, cell_inches: float, dpi: int,
                  max_pixels: int = MAX_PIXELS) -> tuple[float, float]:
    """Figure width and height for a map of ``rows`` x ``cols`` cells.

    A figure whose pixels would exceed ``max_pixels`` is scaled down to fit, with a
    :class:`PictureScaled` warning saying so.
    """
    w, h = max(3.0, cols * cell_inches), max(3.0, rows * cell_inches) + 0.4
    pixels = w * h * dpi * dpi
    if pixels > max_pixels:
        scale = math.sqrt(max_pixels / pixels)
        warnings.warn(PictureScaled(
            f"a {rows} x {cols} map at {dpi} dpi would be a {w * dpi:.0f} x {h * dpi:.0f} "
            f"pixel picture; drawn at {w * dpi * scale:.0f} x {h * dpi * scale:.0f} "
            "(lower --dpi to choose the size)"), stacklevel=3)
        w, h = w * scale, h * scale
    return w, h

#: RGB of each cell kind.
COLOURS: dict[CellKind, tuple[int, int, int]] = {
    CellKind.FREE: (255, 255, 255),
    CellKind.WALL: (0, 0, 0),
    CellKind.DOOR: (139, 90, 43),
}
SIGN_COLOUR = "#1f5fd6"


def map_image(grid_map: GridMap, *, rooms: bool = False) -> NDArray[np.uint8]:
    """(rows, cols, 3) RGB picture of the cell kinds, one pixel a cell; with ``rooms``,
    each room's floor behind its door in a pale colour of its own."""
    lut = np.zeros((len(CellKind), 3), dtype=np.uint8)
    for kind, rgb in COLOURS.items():
        lut[kind] = rgb
    out: NDArray[np.uint8] = lut[grid_map.kinds]
    if rooms:
        from signnav.buildings.checks import room_floors

        floors = room_floors(grid_map)
        n = int(floors.max())
        if n:
            hues = (np.arange(n) * 0.618034) % 1.0
            palette = np.stack([_pale(h) for h in hues]).astype(np.uint8)
            has = floors > 0
            out = out.copy()
            out[has] = palette[floors[has] - 1]
    return out


def _pale(hue: float) -> NDArray[np.float64]:
    """A pale RGB colour of ``hue`` (0-1), light enough for dark text on it."""
    import colorsys

    return np.array(colorsys.hsv_to_rgb(hue, 0.35, 0.97)) * 255.0


def label_font(rows: int, cols: int, cell_inches: float) -> float:
    """Font size (points) of room ids: about 1.6 cells high, at least 6 points, so an id
    stays readable on a large map."""
    if max(rows, cols) <= 20:
        return 9.0
    return max(6.0, 1.6 * cell_inches * 72.0)


def render_map(grid_map: GridMap, out: str | Path, *, labels: bool = True,
               cell_inches: float | None = None, dpi: int = 100, title: str | None = None,
               rooms: bool = False) -> Path:
    """Write a PNG of ``grid_map`` to ``out`` and return its path (``rooms``: each room's
    floor coloured)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    rows, cols = grid_map.shape
    if cell_inches is None:
        cell_inches = 0.5 if max(rows, cols) <= 20 else 0.09
    fig_w, fig_h = figure_inches(rows, cols, cell_inches, dpi)
    fig, ax = plt.subplots(figsize=(fig_w, fig_h), dpi=dpi)
    try:
        ax.imshow(map_image(grid_map, rooms=rooms), interpolation="nearest")
        ax.set_xticks([])
        ax.set_yticks([])
        signs = np.array(list(grid_map.signs), dtype=float).reshape(-1, 2)
        if len(signs):
            size = 120.0 if max(rows, cols) <= 20 else 28.0
            ax.scatter(signs[:, 1], signs[:, 0], s=size, c=SIGN_COLOUR, marker="o",
                       edgecolors="white", linewidths=0.5, zorder=3)
        if labels:
            font = label_font(rows, cols, cell_inches)
            for (r, c), lab in grid_map.labels.items():
                if lab.room is None:
                    continue
                ax.text(c, r, lab.room, fontsize=font, ha="center", va="center",
                        color="#b0101a", zorder=4,
                        bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none",
                              "alpha": 0.75})
        ax.set_title(title if title is not None else
                     f"{grid_map.meta.get('title', grid_map.name)} ({rows} x {cols})",
                     fontsize=10)
        fig.tight_layout()
        path = Path(out)
        fig.savefig(path, dpi=dpi)
    finally:
        plt.close(fig)
    return path
