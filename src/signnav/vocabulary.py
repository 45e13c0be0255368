"""The words every layer shares: directions in the map frame, their steps, and the codes
of a seen-occupancy grid. Written once here (Minigrid's ``core/constants.py`` is the
model) and imported everywhere else; this module imports nothing of signnav, so the text
layer (the leaf) may use it too.

Coordinates are ``(row, col)`` with row 0 at the top: ``up`` is towards row 0, ``left``
towards column 0, north is up.
"""

from __future__ import annotations

from enum import IntEnum
from typing import Literal, get_args

__all__ = [
    "AXIS",
    "DIRECTIONS",
    "OPPOSITE",
    "PERPENDICULAR",
    "STEPS",
    "Axis",
    "Direction",
    "Seen",
    "direction_of_step",
]

Direction = Literal["up", "down", "left", "right"]
#: The four directions, in the order of ``Action`` (up, down, left, right).
DIRECTIONS: tuple[Direction, ...] = get_args(Direction)

#: One step each way, (d_row, d_col).
STEPS: dict[Direction, tuple[int, int]] = {
    "up": (-1, 0),
    "down": (1, 0),
    "left": (0, -1),
    "right": (0, 1),
}

OPPOSITE: dict[Direction, Direction] = {"up": "down", "down": "up", "left": "right",
                                        "right": "left"}

Axis = Literal[0, 1]
#: The array axis a direction moves along: 0 for rows (up/down), 1 for columns.
AXIS: dict[Direction, Axis] = {"up": 0, "down": 0, "left": 1, "right": 1}

#: The two directions across each direction's axis.
PERPENDICULAR: dict[Direction, tuple[Direction, Direction]] = {
    "up": ("left", "right"), "down": ("left", "right"),
    "left": ("up", "down"), "right": ("up", "down"),
}


def direction_of_step(d_row: int, d_col: int) -> Direction:
    """The direction of a unit step ``(d_row, d_col)``; anything else is a ``ValueError``."""
    for name, step in STEPS.items():
        if step == (d_row, d_col):
            return name
    raise ValueError(f"({d_row}, {d_col}) is not a unit step")


class Seen(IntEnum):
    """What a cell of a seen-occupancy grid holds (the paper's ``SeenOccupancyGrid``:
    initialised to -1, unobserved). Stored as ``int8``; compare arrays against these."""

    UNKNOWN = -1
    FREE = 0
    OCCUPIED = 1
