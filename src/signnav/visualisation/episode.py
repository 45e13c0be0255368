"""A picture of one episode: the map (Fig. 2 style) with the path taken drawn over it; in
a building of levels, one panel a level."""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from signnav.visualisation.render import map_figure
from signnav.world.cells import Cell
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["building_episode_figure", "render_building_episode", "render_episode"]


def render_episode(
    grid_map: GridMap,
    path: Sequence[Cell],
    out: str | Path,
    *,
    goal: str | None = None,
    title: str | None = None,
    dpi: int = 120,
) -> Path:
    """Write a picture of ``grid_map`` with ``path`` over it: where it started (a green
    square), the path (orange), where it ended (the agent's green dot), the goal room in
    gold; room ids, numbered signs, their key and a legend, as every picture has."""
    return map_figure(grid_map, out, dpi=dpi, title=title or grid_map.name, path=path,
                      goal=goal)


def render_building_episode(
    building: MultiLevelMap,
    path: Sequence[Cell],
    levels: Sequence[int],
    out: str | Path,
    *,
    goal: str | None = None,
    title: str | None = None,
    dpi: int = 120,
) -> Path:
    """Write a picture of an episode in a building of levels: one panel a level (lowest
    on the left), each with its floor number, its stairs (``=``) and lifts (``L``), the
    goal room in gold where it is, and the part of ``path`` walked on that level (each
    visit its own line); where the agent started (a green square) and where it ended
    (its green dot). ``levels`` is the level of each cell of ``path``."""
    from matplotlib import pyplot as plt

    fig = building_episode_figure(building, path, levels, goal=goal,
                                  title=title or building.name, dpi=dpi)
    try:
        target = Path(out)
        fig.savefig(target, dpi=fig.dpi)
    finally:
        plt.close(fig)
    return target


def building_episode_figure(building: MultiLevelMap, path: Sequence[Cell],
                            levels: Sequence[int], *, goal: str | None = None,
                            title: str = "", dpi: int = 120) -> Figure:
    """:func:`render_building_episode`'s figure (the caller closes it)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib import pyplot as plt

    from signnav.visualisation.render import map_image
    from signnav.visualisation.style import (
        MARKS,
        draw_marks,
        draw_room_ids,
        hex_colour,
        id_font,
        legend_handles,
    )

    if len(levels) != len(path):
        raise ValueError(f"levels has {len(levels)} entries for a path of {len(path)} cells")
    rows, cols = building.shape
    n = len(building.levels)
    per_row = min(n, 3)
    lines = -(-n // per_row)
    panel_w = min(4.0, 11.0 / per_row)
    panel_h = panel_w * rows / max(cols, 1)
    cell_pt = 72.0 * panel_w / max(cols, 1)
    fig = plt.figure(figsize=(panel_w * per_row, (panel_h + 0.4) * lines + 1.2), dpi=dpi,
                     layout="constrained")
    grid = fig.add_gridspec(lines, per_row)
    goal_levels = set(building.room_levels(goal)) if goal is not None else set()
    try:
        ids = (0, 0)
        for lv, level in enumerate(building.levels):
            ax = fig.add_subplot(grid[lv // per_row, lv % per_row])
            image = map_image(level.map).copy()
            if goal is not None and lv in goal_levels:
                image[level.map.goal_mask(goal) & level.map.free] = MARKS["goal"]
            ax.imshow(image, interpolation="nearest",
                      extent=(-0.5, cols - 0.5, rows - 0.5, -0.5))
            ax.set_xticks([])
            ax.set_yticks([])
            for link in building.links:
                cell = link.cell_on(lv)
                if cell is not None:
                    ax.text(cell[1], cell[0], "L" if link.kind == "lift" else "=",
                            ha="center", va="center", fontsize=max(5.0, 1.6 * cell_pt),
                            color=hex_colour(MARKS["subgoal"]), fontweight="bold", zorder=5)
            here = [i for i, v in enumerate(levels) if v == lv]
            ended = bool(path) and levels[-1] == lv
            rooms = [(c, str(lab.room)) for c, lab in level.map.labels.items()
                     if lab.room is not None]
            drawn = draw_room_ids(ax, rooms, font=id_font(cell_pt), cell_pt=cell_pt,
                                  goal=goal, near=path[-1] if ended else None)
            ids = (ids[0] + drawn[0], ids[1] + drawn[1])
            for visit in _runs(here):
                draw_marks(ax, path=[path[i] for i in visit], agent=None, subgoal=None,
                           cell_pt=cell_pt)
            draw_marks(ax, path=[], agent=path[-1] if ended else None, subgoal=None,
                       cell_pt=cell_pt, start=path[0] if path and levels[0] == lv else None)
            ax.set_title(level.title + (" (goal)" if lv in goal_levels else "")
                         + ("" if here else ", not visited"), fontsize=10)
        handles = legend_handles(unknown=False, subgoal=False, start=bool(path),
                                 goal_cells=goal is not None, ids=ids, signs=False,
                                 goal=goal is not None)
        fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 6),
                   fontsize=8, frameon=False, handlelength=1.4, columnspacing=1.0)
        if title:
            fig.suptitle(textwrap.fill(title + "  (= stairs, L lift)",
                                       max(30, int(12 * panel_w * per_row))),
                         fontsize=10, parse_math=False)
    except BaseException:
        plt.close(fig)
        raise
    return fig


def _runs(indices: Sequence[int]) -> list[list[int]]:
    """``indices`` (increasing) cut where they jump: one list a visit."""
    out: list[list[int]] = []
    for i in indices:
        if out and out[-1][-1] == i - 1:
            out[-1].append(i)
        else:
            out.append([i])
    return out
