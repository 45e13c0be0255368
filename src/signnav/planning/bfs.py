"""Breadth-first search on a 4-connected grid, vectorised as a wavefront.

Each wave expands every cell of the current front at once with numpy, so the cost is
(number of waves) x (a few array operations). Searching for the nearest target stops at
the first wave that touches one, which makes "nearest frontier by path length" cheap
when it is close, as it usually is.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.vocabulary import STEPS
from signnav.world.cells import Cell
from signnav.world.grid import CellMask

__all__ = ["BfsResult", "Waves", "bfs", "bfs_distances", "lengths_to", "nearest_path",
           "shortest_length"]

_NEIGHBOURS = tuple(STEPS.values())  # up, down, left, right


@dataclass(frozen=True, slots=True)
class BfsResult:
    """Distances from the sources (``-1`` where not reached) of a breadth-first search."""

    dist: NDArray[np.int32]
    reached: Cell | None  # the nearest target, if targets were given and one was reached

    def path_to(self, cell: Cell) -> list[Cell]:
        """A shortest path from a source to ``cell`` (inclusive); empty if not reached.

        Walks back along strictly decreasing distances, trying neighbours in the fixed
        order up, down, left, right, so the path is deterministic.
        """
        dist = self.dist
        d = int(dist[cell])
        if d < 0:
            return []
        rows, cols = dist.shape
        out = [cell]
        r, c = cell
        while d > 0:
            for dr, dc in _NEIGHBOURS:
                nr, nc = r + dr, c + dc
                if 0 <= nr < rows and 0 <= nc < cols and dist[nr, nc] == d - 1:
                    r, c = nr, nc
                    break
            d -= 1
            out.append((r, c))
        out.reverse()
        return out


def bfs(
    passable: NDArray[np.bool_],
    sources: Iterable[Cell],
    *,
    targets: NDArray[np.bool_] | None = None,
    max_dist: int | None = None,
) -> BfsResult:
    """Breadth-first search from ``sources`` over ``passable`` cells (4-connected).

    Sources are searched from even when they are not passable themselves (an agent
    standing in a cell the map calls occupied can still leave it).

    Args:
        passable: Boolean grid, ``True`` where a path may go.
        sources: Start cells (distance 0).
        targets: Optional boolean grid; the search stops at the first wave that reaches
            a target, and ``reached`` is that target (the lowest row-major index among
            the equally near ones, so the answer is deterministic). Distances are then
            only filled up to that wave.
        max_dist: Optional bound: cells farther than this stay at ``-1``.
    """
    rows, cols = passable.shape
    pc = cols + 2
    tgt = None
    if targets is not None:
        padded = np.zeros((rows + 2, pc), dtype=bool)
        padded[1:-1, 1:-1] = targets
        tgt = padded.ravel()
    waves = Waves(passable, sources)
    reached: Cell | None = None
    for d, front in waves:
        if max_dist is not None and d >= max_dist:
            break
        if tgt is not None and tgt[front].any():
            r, c = divmod(int(front[tgt[front]].min()), pc)
            reached = (r - 1, c - 1)
            break
    return BfsResult(dist=waves.distances(), reached=reached)


class Waves:
    """The waves of a breadth-first search, one at a time: iterate to get ``(d, front)``,
    the cells at distance ``d`` as sorted flat indices into the grid padded with one
    cell of wall all round (``(r + 1) * (cols + 2) + (c + 1)``).

    :attr:`dist` (flat, padded) holds the distance of every cell reached so far, ``-1``
    elsewhere; stop iterating at any wave. Each wave costs a few array operations on
    its own cells, so a search costs (cells reached) plus (waves) x (a few calls).
    """

    def __init__(self, passable: NDArray[np.bool_], sources: Iterable[Cell]) -> None:
        rows, cols = int(passable.shape[0]), int(passable.shape[1])
        self.shape = (rows, cols)
        self.pc = cols + 2
        open_ = np.zeros((rows + 2, self.pc), dtype=bool)
        open_[1:-1, 1:-1] = passable
        self._open = open_.ravel()
        self.dist = np.full(open_.size, -1, dtype=np.int32)
        self.offsets = np.array([-self.pc, -1, 1, self.pc], dtype=np.int64)
        self._sources = np.unique(np.array([(r + 1) * self.pc + (c + 1) for r, c in sources],
                                           dtype=np.int64))

    def flat(self, cell: Cell) -> int:
        """The padded flat index of ``cell``."""
        return (cell[0] + 1) * self.pc + cell[1] + 1

    def __iter__(self) -> Iterator[tuple[int, NDArray[np.int64]]]:
        front = self._sources
        self.dist[front] = 0
        self._open[front] = False
        d = 0
        while front.size:
            yield d, front
            d += 1
            cand = (front[:, None] + self.offsets).ravel()
            cand = np.unique(cand[self._open[cand]])
            self._open[cand] = False
            self.dist[cand] = d
            front = cand

    def distances(self) -> NDArray[np.int32]:
        """The distances found so far as a (rows, cols) grid (``-1``: not reached)."""
        return np.ascontiguousarray(self.dist.reshape(self.shape[0] + 2, self.pc)[1:-1, 1:-1])


def lengths_to(passable: CellMask, start: Cell, cells: Sequence[Cell], max_dist: int, *,
               enough: Callable[[int, NDArray[np.int64]], bool] | None = None,
               radius: int = 16) -> NDArray[np.int64]:
    """Path lengths from ``start`` to each of ``cells`` (``-1``: farther than ``max_dist``,
    not reached, or not reached yet when ``enough`` stopped the search), as a search of
    the whole grid with ``max_dist`` gives them.

    The search goes wave by wave and stops at the first wave ``d`` after which every cell
    is reached, ``d`` is ``max_dist``, or ``enough(d, lengths)`` says so (``lengths`` as
    returned, final for the cells reached: the rest are more than ``d`` away). It runs on
    a window round ``start`` that doubles from ``radius`` as the waves need it: a path of
    length d stays within d steps of ``start``, so the waves up to the window's
    half-width are the whole grid's. So a search that stops early costs what it reached,
    not the square of ``max_dist``.
    """
    rows, cols = int(passable.shape[0]), int(passable.shape[1])
    sr, sc = start
    want = np.array(cells, dtype=np.int64).reshape(-1, 2)
    lengths = np.full(len(want), -1, dtype=np.int64)
    half = max(0, min(max_dist, max(1, radius)))
    checked = -1  # the last wave looked at
    while True:
        r0, r1 = max(0, sr - half), min(rows, sr + half + 1)
        c0, c1 = max(0, sc - half), min(cols, sc + half + 1)
        exact = max_dist if (r0, r1, c0, c1) == (0, rows, 0, cols) else half
        waves = Waves(np.asarray(passable[r0:r1, c0:c1], dtype=bool), [(sr - r0, sc - c0)])
        inside = np.flatnonzero((want[:, 0] >= r0) & (want[:, 0] < r1) &
                                (want[:, 1] >= c0) & (want[:, 1] < c1))
        flat = (want[inside, 0] - r0 + 1) * waves.pc + (want[inside, 1] - c0 + 1)
        last = -1
        for d, _front in waves:
            if d > exact:
                break  # the next waves need a larger window
            last = d
            if d <= checked:
                continue  # seen in a smaller window: the same wave
            checked = d
            lengths[inside] = waves.dist[flat]
            if d >= max_dist or bool((lengths >= 0).all()) or \
                    (enough is not None and enough(d, lengths)):
                return lengths
        else:
            if last < exact:
                return lengths  # the waves ran out inside: every cell reached was met
        half = min(max_dist, 2 * half)


def bfs_distances(passable: NDArray[np.bool_], sources: Iterable[Cell]) -> NDArray[np.int32]:
    """Path length from the nearest source to every cell; ``-1`` where unreachable."""
    return bfs(passable, sources).dist


def nearest_path(
    passable: CellMask, start: Cell, targets: CellMask, *, radius: int = 16
) -> list[Cell] | None:
    """Shortest path from ``start`` to the nearest ``targets`` cell, or ``None``.

    The same path a search of the whole grid finds (the nearest target, the lowest
    row-major index among equally near ones, the same walk back), found in a window
    round ``start`` that doubles from ``radius`` until it holds the answer: a path of
    length d stays within d steps of ``start`` (Manhattan), so a target the window's
    search finds within its half-width is the whole grid's answer; and a search that
    runs out of cells before the half-width has met every cell ``start`` reaches. So the
    cost is what lies within reach of the nearest target, not the grid.
    """
    rows, cols = int(passable.shape[0]), int(passable.shape[1])
    sr, sc = start
    half = max(1, radius)
    while True:
        r0, r1 = max(0, sr - half), min(rows, sr + half + 1)
        c0, c1 = max(0, sc - half), min(cols, sc + half + 1)
        whole = (r0, r1, c0, c1) == (0, rows, 0, cols)
        result = bfs(passable[r0:r1, c0:c1], [(sr - r0, sc - c0)],
                     targets=targets[r0:r1, c0:c1], max_dist=None if whole else half + 1)
        if result.reached is not None:
            return [(r + r0, c + c0) for r, c in result.path_to(result.reached)]
        if whole or int(result.dist.max()) < half:
            return None  # every cell start reaches was searched
        half *= 2


def shortest_length(
    passable: NDArray[np.bool_], start: Cell, targets: NDArray[np.bool_]
) -> int | None:
    """Length in steps of the shortest path from ``start`` to any target, or ``None``.

    This is the one definition of the shortest length L that every metric uses.
    """
    result = bfs(passable, [start], targets=targets)
    if result.reached is None:
        return None
    return int(result.dist[result.reached])
