"""What a sign at a cell knows of every room (one search from the sign) is what a search
from every room says: path lengths, the first steps that shorten them, and how far each
keeps shortening them in a straight line."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from signnav.buildings.catalog import load_env
from signnav.buildings.signs import RoomDistances
from signnav.planning.bfs import bfs_distances
from signnav.vocabulary import DIRECTIONS, STEPS, Direction
from signnav.world.cells import Cell
from signnav.world.grid import reach_groups, reach_mask


def _field(free: NDArray[np.bool_], cells: list[Cell]) -> NDArray[np.float64]:
    """Path length to the room from every cell: a search from the room (the definition)."""
    sources = [(int(r), int(c)) for r, c in np.argwhere(reach_mask(free, cells))]
    field = np.full(free.shape, np.inf)
    if sources:
        d = bfs_distances(free, sources).astype(np.float64)
        field = np.where(d >= 0, d, np.inf)
    return field


def _runs(field: NDArray[np.float64], cell: Cell) -> dict[Direction, int]:
    """Steps along each way from ``cell`` that each shorten the path (0s left out)."""
    rows, cols = field.shape
    out: dict[Direction, int] = {}
    for d in DIRECTIONS:
        n, (r, c) = 0, cell
        while True:
            nr, nc = r + STEPS[d][0], c + STEPS[d][1]
            if not (0 <= nr < rows and 0 <= nc < cols) or not field[nr, nc] < field[r, c]:
                break
            n, r, c = n + 1, nr, nc
        if n:
            out[d] = n
    return out


def _agree(free: NDArray[np.bool_], rooms: dict[str, list[Cell]], cells: list[Cell]) -> None:
    distances = RoomDistances(free, rooms)
    for cell in cells:
        site = distances.at(cell)
        for room, where in rooms.items():
            field = _field(free, where)
            assert site.distance(room) == field[cell], (cell, room)
            assert site.runs(room) == (_runs(field, cell) if np.isfinite(field[cell]) else {})


@pytest.mark.parametrize("name", ["small-plaza", "large-h-shape"])
def test_a_sign_knows_what_a_search_from_each_room_says(name: str) -> None:
    m = load_env(name)
    rooms = {room: list(cells) for room, cells in m.rooms.items()}
    if len(rooms) > 12:  # a search from every room is the slow definition: a sample
        rooms = dict(list(rooms.items())[::len(rooms) // 12])
    _agree(np.asarray(m.free), rooms, list(m.signs))


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(2, 12), cols=st.integers(2, 12),
       open_=st.floats(0.4, 0.95))
def test_one_search_from_the_sign_is_exact_on_any_grid(seed: int, rows: int, cols: int,
                                                       open_: float) -> None:
    rng = np.random.default_rng(seed)
    free = rng.random((rows, cols)) < open_
    cells = [(int(r), int(c)) for r, c in np.argwhere(free)]
    if not cells:
        return
    rooms = {f"{i}": [(int(rng.integers(rows)), int(rng.integers(cols)))
                      for _ in range(int(rng.integers(1, 3)))] for i in range(5)}
    picks = rng.choice(len(cells), size=min(3, len(cells)), replace=False)
    _agree(free, rooms, [cells[int(i)] for i in picks])


def test_reach_groups_are_each_groups_reach_mask() -> None:
    rng = np.random.default_rng(3)
    free = rng.random((9, 11)) < 0.6
    groups = [[(int(rng.integers(9)), int(rng.integers(11))) for _ in range(k)]
              for k in (0, 1, 2, 3, 1, 0, 4)]
    flat, bounds = reach_groups(free, groups)
    assert len(bounds) == len(groups) + 1
    for g, lo, hi in zip(groups, bounds[:-1], bounds[1:], strict=True):
        mask = np.zeros(free.size, dtype=bool)
        mask[flat[lo:hi]] = True
        assert (mask.reshape(free.shape) == reach_mask(free, g)).all()
