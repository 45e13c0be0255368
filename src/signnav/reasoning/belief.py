"""Where the goal can be: a belief over unknown cells, and the frontiers worth heading for.

The goal's label has not been seen, so it is on an unknown cell. Each sign that names the
goal says the way to it starts in one direction from the sign; a truthful sign puts the
goal (almost always) in the half-plane beyond it, so cells on the wrong side keep only a
small likelihood. The numbering pattern, when there is one, adds a broad bump around
where it puts the goal. Rooms numbered in another block than the goal (a 7xx room when the
goal is 800C: buildings number wings and floors by blocks) say the goal is probably not
near them, and lower the belief around them. Every factor but "unknown" and that last one
is separable by rows and columns.

The frontiers worth heading for are the ones with the most belief within sight of them
per step it costs to get there (Manhattan distance, a lower bound on the path). The
belief is summed in blocks about a third of the view radius wide, so a question costs a
single whole-grid pass (counting unknown cells a block) plus work on the small block
grid.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from signnav.planning.frontier import frontier_cells
from signnav.reasoning.base import Region
from signnav.world.cells import Cell

__all__ = [
    "OTHER_BLOCK",
    "PATTERN_FLOOR",
    "SIGN_OUTSIDE",
    "cone_masses",
    "goal_belief",
    "rank_frontiers",
]

#: Likelihood of a cell on the wrong side of a sign that names the goal.
SIGN_OUTSIDE = 0.02
#: Floor of the numbering bump: the pattern is a hint, never a wall.
PATTERN_FLOOR = 0.35
#: How much a room of another numbering block lowers the belief right next to it (the
#: effect fades over about the view radius).
OTHER_BLOCK = 0.8


def _factors(
    rr: NDArray[np.float64],
    cc: NDArray[np.float64],
    shape: tuple[int, int],
    signs: Sequence[tuple[Cell, Region]],
    pattern_target: tuple[float, float] | None,
) -> tuple[NDArray[np.float64], NDArray[np.float64],
           tuple[NDArray[np.float64], NDArray[np.float64]] | None]:
    """Row and column likelihoods of the signs, and the pattern bump's two factors."""
    row_f = np.ones(len(rr))
    col_f = np.ones(len(cc))
    for (sr, sc), d in signs:
        if d == "up":
            row_f *= np.where(rr < sr, 1.0, SIGN_OUTSIDE)
        elif d == "down":
            row_f *= np.where(rr > sr, 1.0, SIGN_OUTSIDE)
        elif d == "left":
            col_f *= np.where(cc < sc, 1.0, SIGN_OUTSIDE)
        else:
            col_f *= np.where(cc > sc, 1.0, SIGN_OUTSIDE)
    if pattern_target is None:
        return row_f, col_f, None
    sigma = max(3.0, 0.08 * (shape[0] + shape[1]))
    g_r = np.exp(-((rr - pattern_target[0]) ** 2) / (2 * sigma**2))
    g_c = np.exp(-((cc - pattern_target[1]) ** 2) / (2 * sigma**2))
    return row_f, col_f, (g_r, g_c)


def _combine(
    unknown: NDArray[np.float64],
    factors: tuple[NDArray[np.float64], NDArray[np.float64],
                   tuple[NDArray[np.float64], NDArray[np.float64]] | None],
) -> NDArray[np.float64]:
    row_f, col_f, bump = factors
    belief = unknown * (row_f[:, None] * col_f[None, :])
    if bump is not None:
        belief = belief * (PATTERN_FLOOR + bump[0][:, None] * bump[1][None, :])
    result: NDArray[np.float64] = belief
    return result


def _elsewhere(
    belief: NDArray[np.float64],
    rr: NDArray[np.float64],
    cc: NDArray[np.float64],
    cells: Sequence[Cell],
    radius: float,
) -> NDArray[np.float64]:
    """``belief`` lowered around each of ``cells`` (rooms of another numbering block)."""
    if not len(cells):
        return belief
    pts = np.asarray(cells, dtype=np.float64)
    s2 = 2.0 * radius**2
    near_r = np.exp(-((rr[None, :] - pts[:, 0:1]) ** 2) / s2)  # (n, rows)
    near_c = np.exp(-((cc[None, :] - pts[:, 1:2]) ** 2) / s2)  # (n, cols)
    factor = np.prod(1.0 - OTHER_BLOCK * near_r[:, :, None] * near_c[:, None, :], axis=0)
    result: NDArray[np.float64] = belief * factor
    return result


def goal_belief(
    occupancy: NDArray[np.int8],
    signs: Sequence[tuple[Cell, Region]],
    pattern_target: tuple[float, float] | None = None,
    elsewhere: Sequence[Cell] = (),
    radius: float = 15.0,
) -> NDArray[np.float64]:
    """Unnormalised belief that the goal's label is on each cell (0 on known cells).

    ``elsewhere``: cells of rooms numbered in another block than the goal; the belief
    drops near them over about ``radius`` cells.
    """
    rows, cols = occupancy.shape
    rr = np.arange(rows, dtype=np.float64)
    cc = np.arange(cols, dtype=np.float64)
    unknown = (occupancy == -1).astype(np.float64)
    belief = _combine(unknown, _factors(rr, cc, occupancy.shape, signs, pattern_target))
    return _elsewhere(belief, rr, cc, elsewhere, radius)


def rank_frontiers(
    occupancy: NDArray[np.int8],
    signs: Sequence[tuple[Cell, Region]],
    pattern_target: tuple[float, float] | None,
    position: Cell,
    view: int,
    count: int = 32,
    elsewhere: Sequence[Cell] = (),
) -> list[tuple[Cell, float]]:
    """The ``count`` frontier cells with the most belief in sight of them per step of
    travel, best first, each with that belief mass; empty when no frontier sees any.
    The belief is :func:`goal_belief`'s, with the view radius as ``radius``."""
    frontier = frontier_cells(occupancy)
    frontier[position] = False
    fr, fc = np.nonzero(frontier)
    if not len(fr):
        return []
    radius = max(2, view // 2)
    # Belief a block: unknown cells counted a block, times the factors at the block's
    # centre (a window of radius r is about r / 3 blocks wide).
    block = max(1, radius // 3)
    rows, cols = occupancy.shape
    br, bc = -(-rows // block), -(-cols // block)
    padded = np.zeros((br * block, bc * block), dtype=np.int32)
    padded[:rows, :cols] = occupancy == -1
    unknown = padded.reshape(br, block, bc, block).sum(axis=(1, 3)).astype(np.float64)
    centre = (block - 1) / 2.0
    rr = np.arange(br, dtype=np.float64) * block + centre
    cc = np.arange(bc, dtype=np.float64) * block + centre
    coarse = _combine(unknown, _factors(rr, cc, occupancy.shape, signs, pattern_target))
    coarse = _elsewhere(coarse, rr, cc, elsewhere, float(radius))
    ii = np.zeros((br + 1, bc + 1))
    ii[1:, 1:] = coarse.cumsum(0).cumsum(1)  # integral image: box sums in four lookups
    k = -(-radius // block)
    fbr, fbc = fr // block, fc // block
    r0, r1 = np.clip(fbr - k, 0, br), np.clip(fbr + k + 1, 0, br)
    c0, c1 = np.clip(fbc - k, 0, bc), np.clip(fbc + k + 1, 0, bc)
    mass = ii[r1, c1] - ii[r0, c1] - ii[r1, c0] + ii[r0, c0]
    # Rank by belief per step of travel; Manhattan distance is the travel's lower
    # bound (a planner can re-rank the best few by path length, see signnav's method).
    manhattan = np.abs(fr - position[0]) + np.abs(fc - position[1])
    score = mass / (manhattan + radius)
    if len(score) > count:
        part = np.argpartition(-score, count - 1)[:count]
        top = part[np.argsort(-score[part], kind="stable")]
    else:
        top = np.argsort(-score, kind="stable")
    return [((int(fr[i]), int(fc[i])), float(mass[i])) for i in top if mass[i] > 0]


def cone_masses(weights: NDArray[np.float64], position: Cell) -> dict[Region, float]:
    """Total ``weights`` in each of the four cones around ``position`` (split along the
    diagonals; ties on a diagonal go to left/right), using prefix sums along rows and
    columns instead of whole-grid masks."""
    rows, cols = weights.shape
    pr, pc = position
    by_row = np.cumsum(weights, axis=1)
    by_col = np.cumsum(weights, axis=0)
    r_idx, c_idx = np.arange(rows), np.arange(cols)
    adr, adc = np.abs(r_idx - pr), np.abs(c_idx - pc)
    left_end = pc - adr  # left cone: columns <= pc - |dr|, one row at a time
    right_start = pc + np.maximum(adr, 1)
    up_end = pr - adc - 1  # up cone: rows <= pr - |dc| - 1, one column at a time
    down_start = pr + adc + 1
    row_total, col_total = by_row[:, -1], by_col[-1, :]
    ok = (left_end >= 0) & (left_end < pc)
    left = float(by_row[r_idx[ok], left_end[ok]].sum())
    ok = right_start < cols
    right = float((row_total[ok] - by_row[r_idx[ok], right_start[ok] - 1]).sum())
    ok = up_end >= 0
    up = float(by_col[up_end[ok], c_idx[ok]].sum())
    ok = down_start < rows
    down = float((col_total[ok] - by_col[down_start[ok] - 1, c_idx[ok]]).sum())
    return {"left": left, "right": right, "up": up, "down": down}
