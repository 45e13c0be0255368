"""A picture of one episode: the map (Fig. 2 style) with the path taken drawn over it."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from signnav.visualisation.render import map_figure
from signnav.world.cells import Cell
from signnav.world.grid import GridMap

__all__ = ["render_episode"]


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
