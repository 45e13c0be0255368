from __future__ import annotations

import numpy as np
import pytest

from signnav.world.cells import CellKind
from signnav.world.grid import GridMap, Label


def corridor_map(name: str = "test-corridor") -> GridMap:
    """A 4-cell corridor with doors on both walls and a sign at its end.

    Doors 101, 103, 105 on the top wall (row 1), 102, 104 on the bottom (row 6); rooms
    behind them; a sign in the corridor at its right end.
    """
    rows, cols = 10, 24
    kinds = np.full((rows, cols), CellKind.WALL, dtype=np.int8)
    kinds[2:6, 1:23] = CellKind.FREE  # the corridor
    kinds[0:1, 1:23] = CellKind.FREE  # rooms above (a strip)
    kinds[7:9, 1:23] = CellKind.FREE  # rooms below
    labels = {}
    for col, room in ((4, "101"), (10, "103"), (16, "105")):
        kinds[1, col] = CellKind.DOOR
        labels[(1, col)] = Label(room=room)
    for col, room in ((7, "102"), (13, "104")):
        kinds[6, col] = CellKind.DOOR
        labels[(6, col)] = Label(room=room)
    labels[(3, 22)] = Label(sign="Rooms 101-105 left")
    return GridMap(name=name, kinds=kinds, labels=labels)


@pytest.fixture
def corridor() -> GridMap:
    return corridor_map()
