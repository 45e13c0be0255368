"""Map pictures in the paper's Fig. 2 style (walls black, free white, doors brown, signs
as numbered blue dots with their text in a key, room ids as red text), alone or with a
path walked over them, in the grammar of :mod:`signnav.visualisation.style`. Uses
matplotlib's Agg backend (no display)."""

from __future__ import annotations

import math
import textwrap
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from signnav.visualisation.style import COLOURS, MARKS, hex_colour
from signnav.world.cells import Cell, CellKind
from signnav.world.grid import GridMap

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["COLOURS", "MAX_PIXELS", "PictureScaled", "build_map_figure", "figure_inches",
           "map_figure", "map_image", "render_map"]

#: The largest picture drawn, in pixels (2000 x 2000): a larger map is drawn smaller.
#: Matplotlib needs about 150 bytes a pixel to draw one, so this keeps ``map render``
#: under 1 GB whatever the map (16 million pixels took 2 GB).
MAX_PIXELS = 4_000_000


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

SIGN_COLOUR = hex_colour(MARKS["sign"])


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


def render_map(grid_map: GridMap, out: str | Path, *, labels: bool = True,
               cell_inches: float | None = None, dpi: int = 100, title: str | None = None,
               rooms: bool = False) -> Path:
    """Write a picture of ``grid_map`` to ``out`` and return its path (``rooms``: each
    room's floor coloured)."""
    rows, cols = grid_map.shape
    return map_figure(grid_map, out, labels=labels, cell_inches=cell_inches, dpi=dpi,
                      title=title if title is not None else
                      f"{grid_map.meta.get('title', grid_map.name)} ({rows} x {cols})",
                      rooms=rooms)


def map_figure(grid_map: GridMap, out: str | Path, *, labels: bool = True,
               cell_inches: float | None = None, dpi: int = 100, title: str = "",
               path: Sequence[Cell] = (), goal: str | None = None,
               rooms: bool = False) -> Path:
    """Write :func:`build_map_figure` to ``out`` and return its path."""
    from matplotlib import pyplot as plt

    fig = build_map_figure(grid_map, labels=labels, cell_inches=cell_inches, dpi=dpi,
                           title=title, path=path, goal=goal, rooms=rooms)
    try:
        target = Path(out)
        fig.savefig(target, dpi=fig.dpi)  # lowered when the picture would be too large
    finally:
        plt.close(fig)
    return target


def build_map_figure(grid_map: GridMap, *, labels: bool = True,
                     cell_inches: float | None = None, dpi: int = 100, title: str = "",
                     path: Sequence[Cell] = (), goal: str | None = None,
                     rooms: bool = False) -> Figure:
    """The map in the picture grammar of :mod:`signnav.visualisation.style`, with a path
    walked over it (start, path, where it ended) and the goal room in gold when given
    (``rooms``: each room's floor in a pale colour of its own); the signs' key and the
    legend below it (the caller closes it)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    from signnav.visualisation.style import (
        draw_marks,
        draw_room_ids,
        draw_signs,
        id_font,
        key_text,
        legend_handles,
        sign_key,
    )

    rows, cols = grid_map.shape
    if cell_inches is None:  # small maps large enough to read; large ones at 0.09"
        cell_inches = min(0.5, 6.0 / max(rows, cols)) if max(rows, cols) <= 40 else 0.09
    fig_w, fig_h = figure_inches(rows, cols, cell_inches, dpi)
    cell_pt = 72.0 * fig_w / max(cols, 1)
    signs = sign_key(grid_map.labels)
    width = max(fig_w, 4.5)
    key = key_text(signs, width=int(15 * width)) if signs else ""
    key_h = 0.14 * (key.count("\n") + 1) + 0.05 if signs else 0.0
    height = fig_h + key_h + 1.3  # the title, the key and the legend below the map
    if width * height * dpi * dpi > MAX_PIXELS:  # the map alone fitted: the text does not
        dpi = max(1, int(dpi * math.sqrt(MAX_PIXELS / (width * height * dpi * dpi))))
    fig = plt.figure(figsize=(width, height), dpi=dpi, layout="constrained")
    grid = fig.add_gridspec(2 if signs else 1, 1,
                            height_ratios=[fig_h, key_h] if signs else [fig_h])
    try:
        ax = fig.add_subplot(grid[0, 0])
        image = map_image(grid_map, rooms=rooms).copy()
        if goal is not None:
            image[grid_map.goal_mask(goal) & grid_map.free] = MARKS["goal"]
        # A map of more cells than the picture has pixels is drawn from every k-th cell
        # (as nearest-neighbour drawing would show it), not resampled from all of them:
        # matplotlib would hold a float RGBA copy of every cell.
        k = max(1, math.ceil(math.sqrt(rows * cols / (fig_w * fig_h * dpi * dpi))))
        ax.imshow(image[::k, ::k], interpolation="nearest",
                  extent=(-0.5, cols - 0.5, rows - 0.5, -0.5))
        ax.set_xticks([])
        ax.set_yticks([])
        draw_signs(ax, signs, cell_pt=cell_pt)
        ids = None
        if labels:
            room_ids = [(c, str(lab.room)) for c, lab in grid_map.labels.items()
                        if lab.room is not None]
            ids = draw_room_ids(ax, room_ids, font=id_font(cell_pt), cell_pt=cell_pt,
                                goal=goal, near=path[-1] if path else None)
        if path:
            draw_marks(ax, path=path, agent=path[-1], subgoal=None, cell_pt=cell_pt,
                       start=path[0])
        if signs:
            kax = fig.add_subplot(grid[1, 0])
            kax.set_axis_off()
            kax.text(0.0, 1.0, "Signs: " + key, transform=kax.transAxes, ha="left",
                     va="top", fontsize=8, parse_math=False)
        handles = legend_handles(unknown=False, subgoal=False, start=bool(path),
                                 goal_cells=goal is not None, ids=ids, signs=bool(signs),
                                 goal=goal is not None)
        if not path:  # a map alone: no path, no agent
            handles = [h for h in handles if h.get_label() not in ("path", "agent")]
        fig.legend(handles=handles, loc="outside lower center",
                   ncol=max(2, min(len(handles), int(width / 1.6))), fontsize=8,
                   frameon=False, handlelength=1.4, columnspacing=1.0)
        if title:
            fig.suptitle(textwrap.fill(title, max(30, int(12 * width))), fontsize=10,
                         parse_math=False)
    except BaseException:
        plt.close(fig)
        raise
    return fig
