"""Shortest paths across the levels of a building: a wavefront a level, joined at links.

Each level is searched breadth-first as in :mod:`signnav.planning.bfs`, from seeds that
may start late (a link cell is reached some steps after its other end): Dial's bucket
order with unit steps, so a seed at distance ``d`` joins the wave when the wave reaches
``d``. A link's end reached at ``d`` seeds the link's next stop at ``d + cost * floors``;
levels whose seeds improved are searched again until nothing improves (each pass can
only lower a distance, so it ends; a building of L levels takes about L passes).

Reference: R. B. Dial, "Algorithm 360: Shortest-path forest with topological ordering",
CACM 1969 (bucketed Dijkstra for small integer costs).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from itertools import pairwise

import numpy as np
from numpy.typing import NDArray

from signnav.world.cells import DELTAS, Cell
from signnav.world.levels import LevelAction, LevelCell, Link, Move

__all__ = ["descend", "level_distances", "level_shortest_length", "wave_distances"]


def wave_distances(passable: NDArray[np.bool_], seeds: Mapping[Cell, int]) -> NDArray[np.int32]:
    """Path length on one grid from the nearest seed, each seed starting at its own
    distance (``-1`` where nothing reaches). Seeds need not be passable."""
    rows, cols = passable.shape
    pc = cols + 2
    open_ = np.zeros((rows + 2, pc), dtype=bool)
    open_[1:-1, 1:-1] = passable
    open_flat = open_.ravel()
    dist = np.full(open_.size, -1, dtype=np.int32)
    if not seeds:
        return np.ascontiguousarray(dist.reshape(rows + 2, pc)[1:-1, 1:-1])
    flat = np.array([(r + 1) * pc + (c + 1) for r, c in seeds], dtype=np.int64)
    at = np.array(list(seeds.values()), dtype=np.int64)
    order = np.argsort(at, kind="stable")
    flat, at = flat[order], at[order]
    offsets = np.array([-pc, -1, 1, pc], dtype=np.int64)
    front = np.zeros(0, dtype=np.int64)
    i, d = 0, int(at[0])
    while True:
        j = i
        while j < len(at) and at[j] == d:
            j += 1
        if j > i:
            fresh = flat[i:j][dist[flat[i:j]] < 0]
            dist[fresh] = d
            open_flat[fresh] = False
            front = np.unique(np.concatenate([front, fresh]))
            i = j
        if not front.size:
            if i >= len(at):
                break
            d = int(at[i])
            continue
        cand = (front[:, None] + offsets).ravel()
        cand = np.unique(cand[open_flat[cand]])
        d += 1
        open_flat[cand] = False
        dist[cand] = d
        front = cand
    return np.ascontiguousarray(dist.reshape(rows + 2, pc)[1:-1, 1:-1])


def _stops(links: Sequence[Link]) -> list[tuple[LevelCell, LevelCell, int]]:
    """Every ride between neighbouring stops of a link, both ways, with its cost."""
    out = []
    for link in links:
        for a, b in pairwise(link.cells):
            cost = link.ride_cost(a[0], b[0])
            out += [(a, b, cost), (b, a, cost)]
    return out


def level_distances(free: NDArray[np.bool_], links: Sequence[Link],
                    sources: Iterable[LevelCell]) -> NDArray[np.int32]:
    """(levels, rows, cols) path length in steps from the nearest source, counting each
    ride along a link at its cost; ``-1`` where nothing reaches.

    Args:
        free: (levels, rows, cols) passable cells.
        links: The building's stairs and lifts.
        sources: ``(level, cell)`` starts (distance 0).
    """
    levels = free.shape[0]
    seeds: list[dict[Cell, int]] = [{} for _ in range(levels)]
    for lv, cell in sources:
        seeds[lv][cell] = 0
    dist = np.full(free.shape, -1, dtype=np.int32)
    rides = _stops(links)
    dirty = {lv for lv in range(levels) if seeds[lv]}
    while dirty:
        for lv in sorted(dirty):
            dist[lv] = wave_distances(free[lv], seeds[lv])
        dirty = set()
        for (la, ca), (lb, cb), cost in rides:
            da = int(dist[la][ca])
            if da < 0:
                continue
            here = int(dist[lb][cb])
            if (here < 0 or da + cost < here) and da + cost < seeds[lb].get(cb, 1 << 30):
                seeds[lb][cb] = da + cost
                dirty.add(lb)
    return dist


def level_shortest_length(free: NDArray[np.bool_], links: Sequence[Link], start: LevelCell,
                          targets: NDArray[np.bool_]) -> int | None:
    """Steps of the shortest path from ``start`` to any ``targets`` cell (levels, rows,
    cols), rides at their cost; ``None`` when none is reached. With one level and no
    links it is :func:`signnav.planning.bfs.shortest_length`."""
    dist = level_distances(free, links, [start])
    reached = dist[targets & (dist >= 0)]
    return int(reached.min()) if reached.size else None


def descend(dist: NDArray[np.int32], links_at: NDArray[np.int32], links: Sequence[Link],
            level: int, cell: Cell) -> Move | None:
    """The first move of a shortest path down the distance field ``dist`` (levels, rows,
    cols; 0 at the targets) from ``cell`` on ``level``: a step on the level, or a ride
    (``links_at`` is the building's link index a cell, -1 where none). ``None`` at a
    target or where nothing is reached."""
    from signnav.world.cells import Action

    d = int(dist[level][cell])
    if d <= 0:
        return None
    _, rows, cols = dist.shape
    r, c = cell
    for action in Action:
        nr, nc = r + int(DELTAS[action, 0]), c + int(DELTAS[action, 1])
        if 0 <= nr < rows and 0 <= nc < cols and dist[level, nr, nc] == d - 1:
            return action
    i = int(links_at[level, r, c])
    if i >= 0:
        link = links[i]
        for move in LevelAction:
            stop = link.next_stop(level, move)
            if stop is not None and dist[stop[0]][stop[1]] == d - link.ride_cost(level, stop[0]):
                return move
    return None
