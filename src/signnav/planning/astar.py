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
from signnav.world.grid import CellMask

__all__ = ["PLAN_BUDGET", "astar", "astar_reference"]


#: The most cells a far plan searches (``astar(..., budget=PLAN_BUDGET)``): 256 x 256, a
#: millisecond of pyastar2d. Every map the benchmarks ship (the largest is 251 x 137 =
#: 34,387 cells) fits in it whole, so their plans are always exact.
PLAN_BUDGET = 256 * 256


def _check(passable: CellMask, start: Cell, goal: Cell) -> bool:
    rows, cols = passable.shape[0], passable.shape[1]
    for r, c in (start, goal):
        if not (0 <= r < rows and 0 <= c < cols):
            raise ValueError(f"cell {(r, c)} is outside the {rows} x {cols} grid")
    return bool(passable[goal])


def _box(start: Cell, goal: Cell, length: int, shape: tuple[int, int]
         ) -> tuple[int, int, int, int]:
    """The rows ``[r0, r1)`` and columns ``[c0, c1)`` (clipped to ``shape``) holding every
    cell p with ``|p - start| + |p - goal| <= length`` (Manhattan)."""
    (sr, sc), (gr, gc) = start, goal
    half = max(0, (length - abs(sr - gr) - abs(sc - gc)) // 2)
    return (max(0, min(sr, gr) - half), min(shape[0], max(sr, gr) + half + 1),
            max(0, min(sc, gc) - half), min(shape[1], max(sc, gc) + half + 1))


def _search(passable: CellMask, start: Cell, goal: Cell, box: tuple[int, int, int, int]
            ) -> list[Cell] | None:
    """pyastar2d on the cells of ``box`` alone."""
    r0, r1, c0, c1 = box
    weights = np.where(passable[r0:r1, c0:c1], np.float32(1.0), np.float32(np.inf))
    weights[start[0] - r0, start[1] - c0] = 1.0
    path = pyastar2d.astar_path(weights, (start[0] - r0, start[1] - c0),
                                (goal[0] - r0, goal[1] - c0), allow_diagonal=False)
    if path is None:
        return None
    return [(r, c) for r, c in (np.asarray(path) + np.array([r0, c0])).tolist()]


def astar(passable: CellMask, start: Cell, goal: Cell, *, budget: int | None = None
          ) -> list[Cell] | None:
    """Shortest path from ``start`` to ``goal`` through ``passable`` cells, or ``None``.

    The path includes both ends. ``start`` itself need not be passable.

    The search runs on a window, not the grid: pyastar2d (A*, Manhattan heuristic, unit
    steps) expands only cells p with ``|p - start| + |p - goal| <= C``, C the length of
    the path it returns, and pushes only their neighbours; on a window holding every
    cell with that sum at most ``C + 2`` it pushes and pops the same cells in the same
    order as on the whole grid, so it returns the same path. The window starts as the
    straight line's box with a margin, and is widened to that size when the path found
    needs it (or doubled when none was found in it).

    ``budget``: when the exact window would hold more cells than this, plan a first leg
    instead: an exact path toward the goal's side of a budget-sized window round
    ``start``, ending at the passable cell there nearest the straight line to the goal
    (``None`` if none is reachable within it). Following it and planning again walks
    toward the goal the way a receding-horizon planner does. ``None`` (the default):
    always the exact path.
    """
    if not _check(passable, start, goal):
        return None
    if start == goal:
        return [start]
    shape = (int(passable.shape[0]), int(passable.shape[1]))
    whole = (0, shape[0], 0, shape[1])
    straight = abs(start[0] - goal[0]) + abs(start[1] - goal[1])
    slack = max(16, straight // 4)
    while True:
        box = _box(start, goal, straight + 2 * slack, shape)
        if budget is not None and _cells(box) > budget:
            return _first_leg(passable, start, goal, budget)
        path = _search(passable, start, goal, box)
        if path is not None:
            need = _box(start, goal, len(path) + 1, shape)  # length len - 1, plus 2
            if _inside(need, box):
                return path
            if budget is not None and _cells(need) > budget:
                return _first_leg(passable, start, goal, budget)
            return _search(passable, start, goal, need)
        if box == whole:
            return None
        slack *= 2


def _cells(box: tuple[int, int, int, int]) -> int:
    return (box[1] - box[0]) * (box[3] - box[2])


def _inside(inner: tuple[int, int, int, int], outer: tuple[int, int, int, int]) -> bool:
    return outer[0] <= inner[0] and inner[1] <= outer[1] and outer[2] <= inner[2] and \
        inner[3] <= outer[3]


def _first_leg(passable: CellMask, start: Cell, goal: Cell, budget: int) -> list[Cell] | None:
    """The exact path to the passable cell nearest the straight line to ``goal`` at the
    far side of a square window of ``budget`` cells round ``start``."""
    rows, cols = int(passable.shape[0]), int(passable.shape[1])
    half = max(2, int(budget**0.5) // 2)
    r0, r1 = max(0, start[0] - half), min(rows, start[0] + half + 1)
    c0, c1 = max(0, start[1] - half), min(cols, start[1] + half + 1)
    # Where the straight line from start to goal leaves the window, pulled in by a
    # quarter of the window so that the leg can bend round what lies there.
    dr, dc = goal[0] - start[0], goal[1] - start[1]
    reach = min(1.0, 0.75 * half / max(abs(dr), abs(dc)))
    aim = (start[0] + round(dr * reach), start[1] + round(dc * reach))
    box = (r0, r1, c0, c1)
    window = np.asarray(passable[r0:r1, c0:c1], dtype=bool)
    if window[aim[0] - r0, aim[1] - c0]:
        ends = [aim]
    else:  # the passable cells nearest the aim (ties in row-major order)
        open_r, open_c = np.nonzero(window)
        d2 = (open_r + r0 - aim[0]) ** 2 + (open_c + c0 - aim[1]) ** 2
        near = np.argsort(d2, kind="stable")[:_LEG_TRIES]
        ends = [(int(open_r[i]) + r0, int(open_c[i]) + c0) for i in near]
    for end in ends:
        if end != start:
            path = _search(passable, start, end, box)
            if path is not None:
                return path
    return None


#: How many ends a first leg tries before it gives up (each one is a search).
_LEG_TRIES = 8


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
