"""Cell kinds, actions and coordinates: the lookup tables everything else uses.

Coordinates are ``(row, col)`` with row 0 at the top. The directions and their steps are
:mod:`signnav.vocabulary`'s; this module ties them to the actions.
"""

from __future__ import annotations

from enum import IntEnum
from typing import Any

import numpy as np
from numpy.typing import NDArray

from signnav.vocabulary import DIRECTIONS, STEPS, Direction

__all__ = ["ACTIONS", "ACTION_DELTAS", "DELTAS", "Action", "Cell", "CellKind", "action_between",
           "in_cone", "opposite"]

Cell = tuple[int, int]


class CellKind(IntEnum):
    """What a grid cell is. Walls and doors are occupied (as in the paper)."""

    FREE = 0
    WALL = 1
    DOOR = 2

    @property
    def occupied(self) -> bool:
        return self is not CellKind.FREE


class Action(IntEnum):
    """The four moves, one each way of :data:`~signnav.vocabulary.DIRECTIONS` and in its
    order. A move into an occupied cell leaves the agent in place."""

    UP = 0
    DOWN = 1
    LEFT = 2
    RIGHT = 3


#: The action that moves each way (the actions are in the order of ``DIRECTIONS``).
ACTIONS: dict[Direction, Action] = {d: Action(i) for i, d in enumerate(DIRECTIONS)}

#: (d_row, d_col) of each action, indexed by ``Action``.
ACTION_DELTAS: dict[Action, Cell] = {ACTIONS[d]: STEPS[d] for d in DIRECTIONS}

#: The same table as an array, shape (4, 2).
DELTAS = np.array([ACTION_DELTAS[a] for a in Action], dtype=np.int64)


def in_cone(direction: Direction, d_row: NDArray[Any], d_col: NDArray[Any]) -> NDArray[np.bool_]:
    """Which displacements ``(d_row, d_col)`` lie in ``direction``'s quarter of the plane,
    split along the diagonals (cells on a diagonal belong to left or right)."""
    if direction == "left":
        inside = (d_col < 0) & (-d_col >= np.abs(d_row))
    elif direction == "right":
        inside = (d_col > 0) & (d_col >= np.abs(d_row))
    elif direction == "up":
        inside = (d_row < 0) & (-d_row > np.abs(d_col))
    else:
        inside = (d_row > 0) & (d_row > np.abs(d_col))
    result: NDArray[np.bool_] = inside
    return result


def action_between(a: Cell, b: Cell) -> Action:
    """The action that moves from ``a`` to the 4-adjacent cell ``b``."""
    delta = (b[0] - a[0], b[1] - a[1])
    for action, d in ACTION_DELTAS.items():
        if d == delta:
            return action
    raise ValueError(f"cells {a} and {b} are not 4-adjacent")


def opposite(action: Action | int) -> Action:
    """The action that undoes ``action`` (up and down, left and right)."""
    return Action(int(action) ^ 1)
