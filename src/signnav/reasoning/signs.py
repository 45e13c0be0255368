"""Reading a sign where it hangs: what it says about a goal, in the map frame.

The grammar is the text layer's (:mod:`signnav.text.signs`); this module adds what needs
the map: the axis of the corridor a sign is read in (:func:`corridor_axis`), against
which a reader-relative word ("ahead") resolves when the sign does not say which way it
faces; :func:`read_for`, a sign's readings for one goal; and which of the signs read a
later one supersedes (:func:`superseded`), the one rule a reader applies and a belief
uses.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from signnav.reasoning.base import SignReading
from signnav.text.rooms import RoomId
from signnav.text.signs import SignClause, clause_for, parse_sign
from signnav.vocabulary import DIRECTIONS, OPPOSITE, STEPS, Axis, Direction, Seen
from signnav.world.cells import Cell

__all__ = ["AXIS_RATIO", "corridor_axis", "read_for", "superseded"]

_REACH = 64  # the furthest an arm of the corridor is followed, in cells
#: The corridor runs along an axis when the cells open along it (both arms together)
#: are at least this many times those across it; a square hall or a crossing decides
#: nothing.
AXIS_RATIO = 1.5


def _arm(occupancy: NDArray[np.int8], cell: Cell, d: Direction) -> int:
    """How many cells not known to be walls run from ``cell`` in direction ``d``."""
    dr, dc = STEPS[d]
    r, c = cell
    if dr:
        line = occupancy[r + 1:r + 1 + _REACH, c] if dr > 0 \
            else occupancy[max(r - _REACH, 0):r, c][::-1]
    else:
        line = occupancy[r, c + 1:c + 1 + _REACH] if dc > 0 \
            else occupancy[r, max(c - _REACH, 0):c][::-1]
    walls = np.flatnonzero(line == Seen.OCCUPIED)
    return int(walls[0]) if len(walls) else len(line)


def corridor_axis(sign: Cell, occupancy: NDArray[np.int8]) -> Axis | None:
    """The axis (0: rows, up/down; 1: columns, left/right) of the corridor a sign at
    ``sign`` is read in, or ``None`` when the map does not tell.

    The corridor is measured from where a reader stands: the sign's cell when it is not
    a known wall, else the free cells beside it (a sign on a wall is read from the
    corridor in front of it). It runs along the axis on which cells not known to be
    walls (free or unknown) reach furthest, both arms together, by :data:`AXIS_RATIO`.
    """
    rows, cols = occupancy.shape
    stands = [sign] if occupancy[sign] != Seen.OCCUPIED else [
        (sign[0] + dr, sign[1] + dc) for dr, dc in STEPS.values()
        if 0 <= sign[0] + dr < rows and 0 <= sign[1] + dc < cols
        and occupancy[sign[0] + dr, sign[1] + dc] == Seen.FREE]
    along = [0, 0]
    for cell in stands:
        for d in DIRECTIONS:
            along[0 if d in ("up", "down") else 1] += _arm(occupancy, cell, d)
    if along[0] >= AXIS_RATIO * max(1, along[1]):
        return 0
    if along[1] >= AXIS_RATIO * max(1, along[0]):
        return 1
    return None


def read_for(text: str, goal: RoomId, sign: Cell, occupancy: NDArray[np.int8],
             facing: Direction | None = None) -> SignClause | None:
    """The clause of the sign at ``sign`` that names ``goal``, its readings in map
    directions (:func:`signnav.text.signs.read_sign`): reader-relative words against the
    sign's ``facing``, else against its other clauses and the corridor's axis; ``None``
    when no clause names the goal with a reading."""
    axis: Axis | None = None
    if facing is None and any(w.heading in ("ahead", "behind")
                              for clause in parse_sign(text) for w in clause.ways):
        axis = corridor_axis(sign, occupancy)
    return clause_for(text, goal, facing, axis)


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
