"""A* on a 4-connected grid with unit step cost.

Reference: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic
Determination of Minimum Cost Paths", IEEE Trans. SSC, 1968.

:func:`astar` uses pyastar2d (C++); :func:`astar_reference` is a pure-Python heapq
implementation kept to test it against.
"""

from __future__ import annotations

import heapq

import numpy as np
import pyastar2d
from numpy.typing import NDArray

from signnav.world.cells import Cell

__all__ = ["astar", "astar_reference"]


def _check(passable: NDArray[np.bool_], start: Cell, goal: Cell) -> bool:
    rows, cols = passable.shape
    for r, c in (start, goal):
        if not (0 <= r < rows and 0 <= c < cols):
            raise ValueError(f"cell {(r, c)} is outside the {rows} x {cols} grid")
    return bool(passable[goal])


def astar(passable: NDArray[np.bool_], start: Cell, goal: Cell) -> list[Cell] | None:
    """Shortest path from ``start`` to ``goal`` through ``passable`` cells, or ``None``.

    The path includes both ends. ``start`` itself need not be passable.
    """
    if not _check(passable, start, goal):
        return None
    if start == goal:
        return [start]
    weights = np.where(passable, np.float32(1.0), np.float32(np.inf))
    weights[start] = 1.0
    path = pyastar2d.astar_path(weights, start, goal, allow_diagonal=False)
    if path is None:
        return None
    return [(int(r), int(c)) for r, c in path]


def astar_reference(passable: NDArray[np.bool_], start: Cell, goal: Cell) -> list[Cell] | None:
    """Pure-Python A* with a Manhattan heuristic; same contract as :func:`astar`."""
    if not _check(passable, start, goal):
        return None
    rows, cols = passable.shape
    gr, gc = goal
    best = {start: 0}
    came: dict[Cell, Cell] = {}
    heap: list[tuple[int, int, Cell]] = [(abs(start[0] - gr) + abs(start[1] - gc), 0, start)]
    while heap:
        _, g, cell = heapq.heappop(heap)
        if cell == goal:
            path = [cell]
            while cell in came:
                cell = came[cell]
                path.append(cell)
            return path[::-1]
        if g > best[cell]:
            continue
        r, c = cell
        for nr, nc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            if 0 <= nr < rows and 0 <= nc < cols and passable[nr, nc]:
                ng = g + 1
                if ng < best.get((nr, nc), 1 << 60):
                    best[(nr, nc)] = ng
                    came[(nr, nc)] = cell
                    heapq.heappush(heap, (ng + abs(nr - gr) + abs(nc - gc), ng, (nr, nc)))
    return None
