"""The quickest path when every turn costs a step (a sensor that sees only ahead)."""

from __future__ import annotations

import heapq
import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from signnav.planning import astar
from signnav.planning.turns import turn_path
from signnav.vocabulary import DIRECTIONS, STEPS, Direction
from signnav.world.cells import Cell


def steps_taken(path: list[Cell], facing: Direction | None) -> int:
    """The steps an agent facing ``facing`` takes along ``path``: a move a cell, and a
    step more at each change of heading (and before the first move, if it is not
    ahead)."""
    steps, heading = 0, facing
    for a, b in itertools.pairwise(path):
        way = next(d for d, s in STEPS.items() if (a[0] + s[0], a[1] + s[1]) == b)
        steps += 1 + (heading is not None and way != heading)
        heading = way
    return steps


def quickest(free: np.ndarray, start: Cell, facing: Direction | None, goal: Cell) -> int:
    """Dijkstra over (cell, heading): the fewest steps, turns counted (-1: no path)."""
    rows, cols = free.shape
    heads = DIRECTIONS if facing is None else (facing,)
    queue = [(0, start, h) for h in heads]
    done: set[tuple[Cell, Direction]] = set()
    while queue:
        t, cell, h = heapq.heappop(queue)
        if cell == goal:
            return t
        if (cell, h) in done:
            continue
        done.add((cell, h))
        for o in DIRECTIONS:
            if o != h:
                heapq.heappush(queue, (t + 1, cell, o))
        nxt = (cell[0] + STEPS[h][0], cell[1] + STEPS[h][1])
        if 0 <= nxt[0] < rows and 0 <= nxt[1] < cols and free[nxt]:
            heapq.heappush(queue, (t + 1, nxt, h))
    return -1


def test_on_an_open_floor_it_turns_once_where_a_shortest_path_may_zigzag() -> None:
    free = np.ones((12, 12), dtype=bool)
    path = turn_path(free, (0, 0), "right", (8, 8))
    assert path is not None and path[0] == (0, 0) and path[-1] == (8, 8)
    assert len(path) == 17  # no cell more than a shortest path
    assert steps_taken(path, "right") == 17  # 16 moves, one turn
    # facing up, away from both legs: a turn to start and one between the legs
    assert steps_taken(turn_path(free, (0, 0), "up", (8, 8)) or [], "up") == 18
    # straight ahead: no turn at all
    assert steps_taken(turn_path(free, (5, 0), "right", (5, 11)) or [], "right") == 11
    # a shortest path in cells alone may turn at every other cell
    zigzag = astar(free, (0, 0), (8, 8))
    assert zigzag is not None and steps_taken(zigzag, "right") > 17


grids = arrays(np.bool_, st.tuples(st.integers(1, 10), st.integers(1, 10)))


@settings(max_examples=150, deadline=None)
@given(grids, st.data())
def test_the_path_is_as_quick_as_dijkstra_over_headings(free: np.ndarray,
                                                        data: st.DataObject) -> None:
    rows, cols = free.shape
    start = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    goal = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    facing = data.draw(st.sampled_from([None, *DIRECTIONS]))
    path = turn_path(free, start, facing, goal)
    inside = free.copy()
    inside[start] = True
    best = quickest(inside, start, facing, goal) if free[goal] or start == goal else -1
    if not free[goal]:
        assert path is None
        return
    if best < 0:
        assert path is None
        return
    assert path is not None and path[0] == start and path[-1] == goal
    assert all(abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 for a, b in itertools.pairwise(path))
    assert all(free[c] for c in path[1:])
    assert steps_taken(path, facing) == best


def test_a_cell_outside_the_grid_is_refused() -> None:
    with pytest.raises(ValueError, match="outside"):
        turn_path(np.ones((3, 3), dtype=bool), (0, 0), None, (5, 5))
