"""Frontier cells: known free cells 4-adjacent to unknown ones.

Reference: B. Yamauchi, "A frontier-based approach for autonomous exploration", CIRA 1997.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["UNKNOWN", "frontier_cells"]

UNKNOWN = -1


def frontier_cells(seen_occupancy: NDArray[np.int8]) -> NDArray[np.bool_]:
    """Boolean mask of frontier cells of a seen-occupancy grid (-1 unknown, 0 free, 1 occupied)."""
    unknown = seen_occupancy == UNKNOWN
    near = np.zeros_like(unknown)
    near[1:, :] |= unknown[:-1, :]
    near[:-1, :] |= unknown[1:, :]
    near[:, 1:] |= unknown[:, :-1]
    near[:, :-1] |= unknown[:, 1:]
    result: NDArray[np.bool_] = (seen_occupancy == 0) & near
    return result
