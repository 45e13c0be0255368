"""Planners: A* (pyastar2d) = pure-Python A* = BFS length, frontiers, nearest paths."""

from __future__ import annotations

import itertools

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from signnav.planning import (
    astar,
    astar_reference,
    bfs,
    bfs_distances,
    frontier_cells,
    nearest_path,
    shortest_length,
)


def is_path(passable: np.ndarray, path: list[tuple[int, int]]) -> bool:
    steps_ok = all(abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 for a, b in itertools.pairwise(path))
    return steps_ok and all(passable[c] for c in path[1:])


grids = arrays(np.bool_, st.tuples(st.integers(1, 14), st.integers(1, 14)))


@settings(max_examples=150, deadline=None)
@given(grids, st.data())
def test_astar_equals_reference_equals_bfs(free: np.ndarray, data: st.DataObject) -> None:
    rows, cols = free.shape
    start = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    goal = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    fast = astar(free, start, goal)
    ref = astar_reference(free, start, goal)
    d = bfs_distances(free, [start])[goal]
    if not free[goal] or d < 0:
        assert fast is None and ref is None
        return
    assert fast is not None and ref is not None
    assert len(fast) - 1 == len(ref) - 1 == d
    assert fast[0] == start and fast[-1] == goal and is_path(free, fast)
    assert ref[0] == start and ref[-1] == goal and is_path(free, ref)


@settings(max_examples=100, deadline=None)
@given(grids, st.data())
def test_nearest_path_is_shortest_to_any_target(free: np.ndarray, data: st.DataObject) -> None:
    rows, cols = free.shape
    start = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    targets = data.draw(arrays(np.bool_, free.shape)) & free
    dist = bfs_distances(free, [start])
    reachable = targets & (dist >= 0)
    path = nearest_path(free, start, targets)
    if not reachable.any():
        assert path is None and shortest_length(free, start, targets) is None
        return
    assert path is not None and targets[path[-1]] and is_path(free, path)
    assert len(path) - 1 == dist[reachable].min() == shortest_length(free, start, targets)


def test_bfs_hand_checked() -> None:
    free = np.array([[1, 1, 1], [0, 0, 1], [1, 1, 1]], dtype=bool)
    d = bfs_distances(free, [(0, 0)])
    assert d.tolist() == [[0, 1, 2], [-1, -1, 3], [6, 5, 4]]
    res = bfs(free, [(0, 0)])
    assert res.path_to((2, 0)) == [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2), (2, 1), (2, 0)]
    assert res.path_to((1, 0)) == []


def test_astar_start_may_be_occupied_goal_may_not() -> None:
    free = np.ones((3, 3), dtype=bool)
    free[1, 1] = False
    assert astar(free, (1, 1), (0, 1)) == [(1, 1), (0, 1)]
    assert astar(free, (0, 0), (1, 1)) is None


def test_frontier_cells() -> None:
    seen = np.array([[-1, -1, -1, -1],
                     [0, 0, 1, -1],
                     [0, 0, 0, 0]], dtype=np.int8)
    f = frontier_cells(seen)
    assert f.tolist() == [[False] * 4,
                          [True, True, False, False],
                          [False, False, False, True]]
