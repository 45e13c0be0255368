"""Reading a sign where it hangs: the direction it gives for a goal, in the map frame.

The grammar is the text layer's (:mod:`signnav.text.signs`); this module adds what needs
the map: a clause that says ``straight ahead`` is resolved by :func:`resolve_ahead`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from signnav.reasoning.base import Region
from signnav.vocabulary import STEPS, Seen
from signnav.world.cells import Cell

__all__ = ["resolve_ahead"]

_REACH = 64  # the furthest an arm of the corridor is followed, in cells


def _arm(occupancy: NDArray[np.int8], sign: Cell, d: Region) -> int:
    """How many cells not known to be walls run from ``sign`` in direction ``d``."""
    dr, dc = STEPS[d]
    r, c = sign
    if dr:
        line = occupancy[r + 1:r + 1 + _REACH, c] if dr > 0 \
            else occupancy[max(r - _REACH, 0):r, c][::-1]
    else:
        line = occupancy[r, c + 1:c + 1 + _REACH] if dc > 0 \
            else occupancy[r, max(c - _REACH, 0):c][::-1]
    walls = np.flatnonzero(line == Seen.OCCUPIED)
    return int(walls[0]) if len(walls) else len(line)


def resolve_ahead(sign: Cell, agent: Cell, occupancy: NDArray[np.int8]) -> Region:
    """Which way "straight ahead" points for a reader at ``agent`` of the sign at ``sign``.

    The corridor through the sign runs along the axis on which cells not known to be
    walls (free or unknown) reach furthest from the sign, both arms together; ahead is
    the way along it that leads away from the reader. A reader level with the sign on
    that axis (beside it, across the corridor) gets the longer arm.
    """
    arms = {d: _arm(occupancy, sign, d) for d in STEPS}
    vertical = arms["up"] + arms["down"] > arms["left"] + arms["right"]
    offset = sign[0] - agent[0] if vertical else sign[1] - agent[1]
    if vertical:
        if offset:
            return "down" if offset > 0 else "up"
        return "down" if arms["down"] > arms["up"] else "up"
    if offset:
        return "right" if offset > 0 else "left"
    return "right" if arms["right"] > arms["left"] else "left"
