"""Frontier cells of a seen-occupancy grid: known free cells 4-adjacent to unknown ones.

Here, below the agent's memory (which keeps them up to date a window at a time) and the
planners (:mod:`signnav.planning.frontier` says the same names).

Reference: B. Yamauchi, "A frontier-based approach for autonomous exploration", CIRA 1997.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from signnav.vocabulary import Seen

__all__ = ["frontier_cells", "frontier_window"]


def frontier_cells(seen_occupancy: NDArray[np.int8]) -> NDArray[np.bool_]:
    """Boolean mask of frontier cells of a seen-occupancy grid (:class:`Seen` codes)."""
    rows, cols = seen_occupancy.shape
    return frontier_window(seen_occupancy, 0, rows, 0, cols)


def frontier_window(seen_occupancy: NDArray[np.int8], r0: int, r1: int, c0: int, c1: int
                    ) -> NDArray[np.bool_]:
    """Which cells of rows ``[r0, r1)`` and columns ``[c0, c1)`` are frontier cells (their
    neighbours outside the window are read too): what an update of the cells in a window
    changes, found without a pass over the whole grid."""
    rows, cols = seen_occupancy.shape
    er0, er1 = max(0, r0 - 1), min(rows, r1 + 1)
    ec0, ec1 = max(0, c0 - 1), min(cols, c1 + 1)
    unknown = seen_occupancy[er0:er1, ec0:ec1] == Seen.UNKNOWN
    near = np.zeros_like(unknown)
    near[1:, :] |= unknown[:-1, :]
    near[:-1, :] |= unknown[1:, :]
    near[:, 1:] |= unknown[:, :-1]
    near[:, :-1] |= unknown[:, 1:]
    inner = near[r0 - er0:r1 - er0, c0 - ec0:c1 - ec0]
    result: NDArray[np.bool_] = (seen_occupancy[r0:r1, c0:c1] == Seen.FREE) & inner
    return result
