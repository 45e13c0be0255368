"""Policies: the registry, and the guarantees every method must keep."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.errors import UnknownNameError
from signnav.evaluation.runner import run_episode
from signnav.planning import bfs_distances
from signnav.policies import POLICIES, make_policy
from signnav.world.episodes import Episode
from signnav.world.grid import GridMap, Label
from signnav.world.mapfile import load_map

EXPLORERS = ["frontier", "frontier-sampled"]


def test_unknown_method_lists_the_valid_ones() -> None:
    with pytest.raises(UnknownNameError, match=r"unknown method 'nope'; choose one of: .*frontier"):
        make_policy("nope")


def test_builtins_are_registered() -> None:
    assert {"frontier", "frontier-sampled", "oracle"} <= set(POLICIES.names())


@st.composite
def connected_rooms(draw: st.DrawFn) -> tuple[GridMap, tuple[int, int]]:
    """A random map whose free cells are connected, with one labelled door."""
    rows, cols = draw(st.integers(5, 16)), draw(st.integers(5, 16))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    free = rng.random((rows, cols)) > draw(st.floats(0.0, 0.45))
    free[0, :] = free[-1, :] = free[:, 0] = free[:, -1] = False
    inner = np.argwhere(free)
    if len(inner) < 2:
        free[1, 1] = free[1, 2] = True
        inner = np.argwhere(free)
    start = tuple(int(v) for v in inner[0])
    dist = bfs_distances(free, [start])
    free &= dist >= 0  # keep the start's component only
    kinds = np.where(free, 0, 1).astype(np.int8)
    reach = np.argwhere(free)
    goal_cell = tuple(int(v) for v in reach[draw(st.integers(0, len(reach) - 1))])
    labels = {goal_cell: Label(room="42")}
    return GridMap(name="random", kinds=kinds, labels=labels), start  # type: ignore[return-value]


@pytest.mark.parametrize("method", [*EXPLORERS, "oracle"])
@settings(max_examples=40, deadline=None)
@given(connected_rooms(), st.sampled_from([1, 3, 5]))
def test_connected_map_is_always_solved(method: str, case: tuple[GridMap, tuple[int, int]],
                                        view: int) -> None:
    grid_map, start = case
    rec = run_episode(grid_map, Episode(start=start, goal="42", command="room 42"),
                      method=method, view=view, horizon=10_000)
    assert rec.success, rec.reason
    assert rec.steps >= (rec.shortest or 0)
    if method == "oracle":
        assert rec.spl == 1.0


def test_record_path_is_walkable(corridor_path: Path) -> None:
    m = load_map(corridor_path)
    rec = run_episode(m, Episode(start=(1, 7), goal="101", command="Go to room 101"))
    assert rec.path[0] == (1, 7) and rec.path[-1] == (1, 2)
    assert len(rec.path) == rec.steps + 1
    assert all(m.free[c] for c in rec.path)


def test_unreachable_goal_ends_at_once() -> None:
    kinds = np.array([[1, 1, 1, 1, 1], [1, 0, 1, 0, 1], [1, 1, 1, 1, 1]], dtype=np.int8)
    m = GridMap(name="split", kinds=kinds, labels={(1, 3): Label(room="9")})
    rec = run_episode(m, Episode(start=(1, 1), goal="9", command="9"))
    assert rec.reason == "unreachable" and not rec.success and rec.steps == 0


def test_goal_hidden_in_sealed_room_exhausts() -> None:
    # The goal label is on a wall the agent can see only from inside a sealed area.
    kinds = np.array([[1, 1, 1, 1, 1, 1],
                      [1, 0, 0, 1, 0, 1],
                      [1, 1, 1, 1, 1, 1]], dtype=np.int8)
    m = GridMap(name="sealed", kinds=kinds, labels={(1, 4): Label(room="5")})
    rec = run_episode(m, Episode(start=(1, 1), goal="5", command="5"))
    assert rec.reason == "unreachable"


def test_seeded_sampled_frontier_is_reproducible(corridor_path: Path) -> None:
    m = load_map(corridor_path)
    ep = Episode(start=(1, 7), goal="101", command="101")
    a = run_episode(m, ep, method="frontier-sampled", seed=3, view=1)
    b = run_episode(m, ep, method="frontier-sampled", seed=3, view=1)
    assert a.path == b.path
