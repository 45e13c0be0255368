"""Searches on a window round the start return exactly what a search of the whole grid
returns: the same nearest target and path (breadth-first), the same A* path."""

from __future__ import annotations

import numpy as np
import pyastar2d
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.agent.memory import SeenAs
from signnav.planning import astar, bfs
from signnav.planning.astar import PLAN_BUDGET
from signnav.planning.bfs import lengths_to, nearest_path
from signnav.vocabulary import Seen
from signnav.world.cells import Cell


def _whole_astar(passable: np.ndarray, start: Cell, goal: Cell) -> list[Cell] | None:
    """pyastar2d on the whole grid: the definition the window must reproduce."""
    if not passable[goal]:
        return None
    if start == goal:
        return [start]
    weights = np.where(passable, np.float32(1.0), np.float32(np.inf))
    weights[start] = 1.0
    path = pyastar2d.astar_path(weights, start, goal, allow_diagonal=False)
    return None if path is None else [(int(r), int(c)) for r, c in path]


def _whole_nearest(passable: np.ndarray, start: Cell, targets: np.ndarray) -> list[Cell] | None:
    result = bfs(passable, [start], targets=targets)
    return None if result.reached is None else result.path_to(result.reached)


def _grid(seed: int, rows: int, cols: int, open_: float) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.random((rows, cols)) < open_


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(1, 90), cols=st.integers(1, 90),
       open_=st.floats(0.5, 1.0))
def test_windowed_astar_is_the_whole_grids_astar(seed: int, rows: int, cols: int,
                                                 open_: float) -> None:
    passable = _grid(seed, rows, cols, open_)
    rng = np.random.default_rng(seed + 1)
    for _ in range(4):
        start = (int(rng.integers(rows)), int(rng.integers(cols)))
        goal = (int(rng.integers(rows)), int(rng.integers(cols)))
        assert astar(passable, start, goal) == _whole_astar(passable, start, goal)


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(1, 90), cols=st.integers(1, 90),
       open_=st.floats(0.5, 1.0), density=st.floats(0.0, 0.05))
def test_windowed_nearest_path_is_the_whole_grids(seed: int, rows: int, cols: int,
                                                 open_: float, density: float) -> None:
    passable = _grid(seed, rows, cols, open_)
    rng = np.random.default_rng(seed + 2)
    targets = rng.random((rows, cols)) < density
    for _ in range(3):
        start = (int(rng.integers(rows)), int(rng.integers(cols)))
        got = nearest_path(passable, start, targets, radius=int(rng.integers(1, 8)))
        assert got == _whole_nearest(passable, start, targets)


def test_a_view_of_seen_codes_is_searched_like_the_array_it_stands_for() -> None:
    rng = np.random.default_rng(5)
    occ = rng.choice(np.array([-1, 0, 1], dtype=np.int8), size=(60, 70), p=[0.3, 0.55, 0.15])
    view = SeenAs(occ, Seen.OCCUPIED, negate=True)
    assert astar(view, (3, 4), (55, 60)) == _whole_astar(occ != 1, (3, 4), (55, 60))
    targets = occ == -1
    assert nearest_path(SeenAs(occ, Seen.FREE), (30, 30), targets) == \
        _whole_nearest(occ == 0, (30, 30), targets)


def test_a_far_goal_with_a_budget_gets_a_first_leg_toward_it() -> None:
    passable = np.ones((600, 600), dtype=bool)
    passable[300, 100:500] = False  # a wall across the way
    path = astar(passable, (5, 5), (590, 580), budget=PLAN_BUDGET)
    assert path is not None and path[0] == (5, 5)
    assert all(passable[c] for c in path[1:])
    end = path[-1]
    # The leg ends well inside the budget's window, and closer to the goal.
    assert max(abs(end[0] - 5), abs(end[1] - 5)) <= 128
    assert abs(end[0] - 590) + abs(end[1] - 580) < 585 + 575 - 100
    # Without a budget the whole way is planned, and it is the shortest.
    whole = astar(passable, (5, 5), (590, 580))
    assert whole is not None and whole[-1] == (590, 580)
    assert len(whole) - 1 == 585 + 575


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(1, 70), cols=st.integers(1, 70),
       open_=st.floats(0.4, 1.0), bound=st.integers(0, 120), radius=st.integers(1, 9),
       stop=st.integers(0, 60))
def test_lengths_to_cells_are_the_whole_grids_and_stop_when_told(
        seed: int, rows: int, cols: int, open_: float, bound: int, radius: int,
        stop: int) -> None:
    passable = _grid(seed, rows, cols, open_)
    rng = np.random.default_rng(seed + 4)
    start = (int(rng.integers(rows)), int(rng.integers(cols)))
    whole = bfs(passable, [start], max_dist=bound).dist
    cells = [(int(rng.integers(rows)), int(rng.integers(cols))) for _ in range(6)]
    got = lengths_to(passable, start, cells, bound, radius=radius)
    assert list(got) == [int(whole[c]) for c in cells]
    waves: list[int] = []

    def enough(wave: int, lengths: np.ndarray) -> bool:
        waves.append(wave)
        # what is reached by now is final, and nothing reached is farther than the wave
        assert all(n == -1 or n == whole[c] <= wave for c, n in zip(cells, lengths, strict=True))
        return wave >= stop

    early = lengths_to(passable, start, cells, bound, enough=enough, radius=radius)
    assert waves == sorted(set(waves))  # each wave once, in order, across the windows
    last = waves[-1] if waves else 0
    for cell, n in zip(cells, early, strict=True):
        assert n == whole[cell] or (n == -1 and (whole[cell] == -1 or whole[cell] > last))
