"""Frontier cells: known free cells 4-adjacent to unknown ones.

Reference: B. Yamauchi, "A frontier-based approach for autonomous exploration", CIRA 1997.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from signnav.vocabulary import Seen

__all__ = ["frontier_cells"]


def frontier_cells(seen_occupancy: NDArray[np.int8]) -> NDArray[np.bool_]:
    """Boolean mask of frontier cells of a seen-occupancy grid (:class:`Seen` codes)."""
    unknown = seen_occupancy == Seen.UNKNOWN
    near = np.zeros_like(unknown)
    near[1:, :] |= unknown[:-1, :]
    near[:-1, :] |= unknown[1:, :]
    near[:, 1:] |= unknown[:, :-1]
    near[:, :-1] |= unknown[:, 1:]
    result: NDArray[np.bool_] = (seen_occupancy == Seen.FREE) & near
    return result
