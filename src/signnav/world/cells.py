"""Cell kinds, actions and coordinates: the lookup tables everything else uses.

Coordinates are ``(row, col)`` with row 0 at the top.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np

__all__ = ["ACTION_DELTAS", "DELTAS", "Action", "Cell", "CellKind", "opposite"]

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
    """The four moves. A move into an occupied cell leaves the agent in place."""

    UP = 0
    DOWN = 1
    LEFT = 2
    RIGHT = 3


#: (d_row, d_col) of each action, indexed by ``Action``.
ACTION_DELTAS: dict[Action, Cell] = {
    Action.UP: (-1, 0),
    Action.DOWN: (1, 0),
    Action.LEFT: (0, -1),
    Action.RIGHT: (0, 1),
}

#: The same table as an array, shape (4, 2).
DELTAS = np.array([ACTION_DELTAS[a] for a in Action], dtype=np.int64)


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
