"""The quickest path for an agent whose turns cost a step: a forward-facing sensor.

With a directional sensor (``cone:...``, :mod:`signnav.world.observation`) an action in a
direction other than the heading turns the agent in place, costing a step. The shortest
path in cells then need not be the quickest: of two paths of 20 cells, the one that
turns once is 21 steps and the staircase that turns at every cell 39. :func:`turn_path`
is the breadth-first search over (cell, heading) states, a move ahead and a turn one
step each, so the path it returns takes the fewest steps, turns counted. The waves are
numpy shifts of four masks (one a heading), on the box round the two ends that the path
can use (widened until a path is found).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from signnav.vocabulary import DIRECTIONS, STEPS, Direction
from signnav.world.cells import Cell
from signnav.world.grid import CellMask

__all__ = ["turn_path"]


def _shift(mask: NDArray[np.bool_], dr: int, dc: int) -> NDArray[np.bool_]:
    """``mask`` moved ``(dr, dc)`` cells (what falls off is dropped)."""
    out = np.zeros_like(mask)
    rows, cols = mask.shape
    out[max(dr, 0):rows + min(dr, 0), max(dc, 0):cols + min(dc, 0)] = \
        mask[max(-dr, 0):rows + min(-dr, 0), max(-dc, 0):cols + min(-dc, 0)]
    return out


def _search(free: NDArray[np.bool_], start: Cell, heading: Direction | None,
            goal: Cell) -> list[Cell] | None:
    """:func:`turn_path` on the cells of ``free`` (box coordinates)."""
    n = len(DIRECTIONS)
    far = np.iinfo(np.int32).max
    dist = np.full((n, *free.shape), far, dtype=np.int32)
    heads = range(n) if heading is None else [DIRECTIONS.index(heading)]
    wave = np.zeros((n, *free.shape), dtype=bool)
    for h in heads:
        wave[h][start] = True
        dist[h][start] = 0
    step = 0
    while wave.any() and not (dist[:, goal[0], goal[1]] < far).any():
        step += 1
        here = wave.any(axis=0)
        nxt = np.zeros_like(wave)
        for h, d in enumerate(DIRECTIONS):
            moved = _shift(wave[h], *STEPS[d]) & free
            turned = here & ~wave[h]
            nxt[h] = (moved | turned) & (dist[h] == far)
            dist[h][nxt[h]] = step
        wave = nxt
    ends = dist[:, goal[0], goal[1]]
    if not (ends < far).any():
        return None
    # Back from the goal, taking a move before a turn whenever both lead back a step:
    # the path's cells, with no cell twice.
    h = int(np.argmin(ends))
    cell, t = goal, int(ends[h])
    path = [cell]
    while t > 0:
        sr, sc = STEPS[DIRECTIONS[h]]
        back = (cell[0] - sr, cell[1] - sc)
        if 0 <= back[0] < free.shape[0] and 0 <= back[1] < free.shape[1] \
                and dist[h][back] == t - 1:
            cell = back
            path.append(cell)
        else:
            h = next(o for o in range(n) if o != h and dist[o][cell] == t - 1)
        t -= 1
    path.reverse()
    return path


def turn_path(passable: CellMask, start: Cell, heading: Direction | None, goal: Cell
              ) -> list[Cell] | None:
    """The path from ``start`` to ``goal`` through ``passable`` cells that takes the
    fewest steps for an agent facing ``heading`` whose every turn costs a step (``None``:
    facing any way), or ``None`` when no path exists. Both ends are included; ``start``
    itself need not be passable. The search runs on the box round the two ends with a
    margin, doubled until a path is found or the box is the grid (so a quicker path
    that leaves the first box holding one is not looked for, as for :func:`astar`'s
    window)."""
    rows, cols = passable.shape[0], passable.shape[1]
    for r, c in (start, goal):
        if not (0 <= r < rows and 0 <= c < cols):
            raise ValueError(f"cell {(r, c)} is outside the {rows} x {cols} grid")
    if not passable[goal]:
        return None
    margin = 8
    while True:
        (lo_r, hi_r), (lo_c, hi_c) = sorted((start[0], goal[0])), sorted((start[1], goal[1]))
        r0, r1 = max(0, lo_r - margin), min(rows, hi_r + margin + 1)
        c0, c1 = max(0, lo_c - margin), min(cols, hi_c + margin + 1)
        free = np.array(passable[r0:r1, c0:c1], dtype=bool)
        free[start[0] - r0, start[1] - c0] = True
        path = _search(free, (start[0] - r0, start[1] - c0), heading,
                       (goal[0] - r0, goal[1] - c0))
        whole = r0 == 0 and c0 == 0 and r1 == rows and c1 == cols
        if path is not None or whole:
            return None if path is None else [(r + r0, c + c0) for r, c in path]
        margin *= 2
