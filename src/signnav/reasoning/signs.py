"""Reading a sign where it hangs: the direction it gives for a goal, in the map frame.

The grammar is the text layer's (:mod:`signnav.text.signs`); this module adds what needs
the map: a clause that says ``straight ahead`` is resolved by :func:`resolve_ahead`, and
which of the signs read a later one supersedes (:func:`superseded`), the one rule a reader
applies and a belief uses.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from signnav.reasoning.base import Region, SignReading
from signnav.vocabulary import OPPOSITE, STEPS, Seen
from signnav.world.cells import Cell

__all__ = ["resolve_ahead", "superseded"]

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


def _on_way(a: SignReading, b: SignReading, margin: int) -> bool:
    """Whether sign ``b`` lies on the way ``a`` sends the goal: beyond ``a`` in its
    direction by more than ``margin`` cells."""
    dr, dc = STEPS[a.direction]
    return (b.cell[0] - a.cell[0]) * dr + (b.cell[1] - a.cell[1]) * dc > margin


def superseded(signs: Sequence[SignReading], *, margin: int = 1,
               between: bool = True) -> list[bool]:
    """Which signs a later sign on the same way supersedes.

    A sign says where the way to the goal *starts*, not which side of the sign the goal
    is on: a hall's only exit may point up to a goal below it, round a block. A sign
    that also names the goal and lies beyond sign ``a`` in ``a``'s direction (by more
    than ``margin`` cells) is the next sign on that way and says where it goes from
    there, so ``a`` only says where the way started. With ``between``, a sign that sends
    the goal straight back toward ``a`` leaves ``a`` standing: the goal is between the
    two (the belief's reading; the rules reader, choosing which sign to answer with
    among the live ones, takes the one further along whatever it says:
    ``margin=0, between=False``)."""
    return [any(b is not a and _on_way(a, b, margin)
                and not (between and b.direction == OPPOSITE[a.direction])
                for b in signs) for a in signs]
