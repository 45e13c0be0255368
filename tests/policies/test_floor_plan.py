"""Floors share a plan: the goal's place on its floor read from the rooms and numbering of
the floors seen, and what signnav does with it (the stairs near it, a hint upstairs)."""

from __future__ import annotations

from pathlib import Path

import pytest

from signnav.agent.levels import LevelMemory
from signnav.agent.memory import AgentMemory
from signnav.evaluation.runner import run_episode
from signnav.policies.floors import LevelByLevel, PlacesGoal, TakesHints
from signnav.policies.level_choice import AskLevel, LevelBelief
from signnav.reasoning.floors import counterparts, on_floor, plan_key
from signnav.reasoning.rules import RulesReasoner
from signnav.text.rooms import parse_room
from signnav.world.episodes import Episode
from signnav.world.grid import Label
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import load_building

MAPS = Path(__file__).parents[1] / "data" / "maps"


def corridor() -> MultiLevelMap:
    """Two floors of one corridor, rooms 101-110 (201-210) left to right, stairs at both
    ends."""
    found = load_building(MAPS / "corridor-floors.yaml")
    assert isinstance(found, MultiLevelMap)
    return found


@pytest.mark.parametrize(("goal", "convention", "floor", "there"), [
    ("214", "hundreds", 1, "114"),
    ("4205", "thousands", 3, "3205"),
    ("1A-203", "hundreds", 1, "1A-103"),
    ("1D-203.C", "hundreds", 1, "1D-103.C"),
    ("B2-14", "block digit", 5, "B5-14"),
    ("2A-105", "block number", 3, "3A-105"),
    ("2.14", "dotted floor", 1, "1.14"),
    ("12.105", "dotted floor", 3, "3.105"),
    ("214", "dotted floor", 1, None),  # that convention reads no floor from it
    ("Lobby", "hundreds", 1, None),
])
def test_the_room_at_the_goals_place_on_another_floor(goal: str, convention: str, floor: int,
                                                       there: str | None) -> None:
    assert on_floor(goal, convention, floor) == there
    if there is not None:
        assert plan_key(parse_room(there), convention) == plan_key(parse_room(goal),
                                                                   convention)


def memory_with(rooms: dict[int, dict[tuple[int, int], str]], floors: tuple[int, ...],
                shape: tuple[int, int] = (10, 40)) -> LevelMemory:
    levels = LevelMemory(floors)
    for lv, labels in rooms.items():
        m = AgentMemory(shape)
        m.labels.update({cell: Label(room=room) for cell, room in labels.items()})
        m.labels_version += len(labels)
        levels.attach(lv, m)
    return levels


def test_a_room_seen_at_the_goals_place_is_where_the_goal_is() -> None:
    levels = memory_with({0: {(1, 3): "101", (1, 7): "102", (1, 11): "103"}}, (1, 2))
    found = counterparts(levels.snapshot(), "203")
    assert [(c.level, c.cell, c.room, c.gap) for c in found] == [
        (0, (1, 11), "103", 0), (0, (1, 7), "102", 1), (0, (1, 3), "101", 2)]  # nearest first
    assert counterparts(levels.snapshot(), "209") == []  # nothing seen within two numbers
    near = counterparts(levels.snapshot(), "205")
    assert near and near[0].room == "103" and near[0].gap == 2
    chooser = LevelBelief(None)
    assert isinstance(chooser, PlacesGoal)
    assert chooser.places(levels, "203", 1, 2.0) == [((1, 11), 2.0)]
    # the spread grows with how far the nearest room is off the goal's place
    assert chooser.places(levels, "205", 1, 2.0) == [((1, 11), 2.0 + 3.0 * 2)]


def test_the_numbering_of_a_floor_seen_puts_the_goal_upstairs() -> None:
    # rooms 101-104 seen along a row, numbered left to right every 4 cells: room 109 (so
    # 209 upstairs) is farther right
    levels = memory_with({0: {(1, 3): "101", (1, 7): "102", (1, 11): "103", (1, 15): "104"}},
                         (1, 2))
    without = LevelBelief(None)
    assert without.places(levels, "209", 1, 2.0) == []
    with_reader = LevelBelief(None, reader=RulesReasoner())
    (cell, spread), = with_reader.places(levels, "209", 1, 2.0)
    assert cell[1] > 15 and spread == 4.0


def test_ours_has_no_reading_of_the_plan() -> None:
    assert not isinstance(AskLevel(None), PlacesGoal)


def _ride_cell(record_path: list[tuple[int, int]], levels: list[int]) -> tuple[int, int]:
    k = next(i for i in range(1, len(levels)) if levels[i] != levels[i - 1])
    return record_path[k - 1]


def test_signnav_takes_the_stairs_nearest_the_goals_place() -> None:
    b = corridor()
    ep = Episode(start=(2, 21), goal="209", command="Go to room 209", floor=1)
    record = run_episode(b, ep, method="signnav")
    assert record.success and record.spl == 1.0
    assert _ride_cell(record.path, record.extra["levels"]) == (2, 41)  # the right-hand end
    ep = Episode(start=(2, 21), goal="202", command="Go to room 202", floor=1)
    record = run_episode(b, ep, method="signnav")
    assert record.success and record.spl == 1.0
    assert _ride_cell(record.path, record.extra["levels"]) == (2, 1)


def test_signnav_hears_where_the_goal_is_on_its_floor() -> None:
    b = corridor()
    hints: list[list[tuple[tuple[int, int], float]]] = []

    def watch(moves: int, policy: object, action: object) -> None:
        assert isinstance(policy, LevelByLevel)
        method = policy._methods.get(policy.level)
        if policy.level == 1 and isinstance(method, TakesHints):
            hints.append(list(method._hinted))  # type: ignore[attr-defined]

    ep = Episode(start=(2, 21), goal="209", command="Go to room 209", floor=1)
    record = run_episode(b, ep, method="signnav", observer=watch)
    assert record.success and hints
    (cell, _), = hints[-1]
    assert abs(cell[1] - 35) <= 4  # where 109 is on floor 1: 209 is above it


def test_the_goals_place_is_looked_at_once() -> None:
    from signnav.policies.base import Task
    from signnav.policies.floors import ExploreLevels

    policy = LevelByLevel(lambda: None, ExploreLevels())  # type: ignore[arg-type,return-value]
    policy.reset(Task(goal="209", command="Go to room 209", shape=(10, 40), view=5, horizon=9,
                      seed=0, floors=(1, 2)))
    memory = AgentMemory((10, 40))
    policy.levels.attach(0, memory)
    memory.position = (2, 2)
    assert policy._unvisited(0, (2, 30)) == (2, 30)  # far: still the aim
    memory.position = (2, 27)
    assert policy._unvisited(0, (2, 30)) == (2, 30)  # near, but not yet in view
    memory.position = (2, 28)
    assert policy._unvisited(0, (2, 30)) is None  # in view (radius 2): looked there
    memory.position = (2, 2)
    assert policy._unvisited(0, (2, 30)) is None  # and not aimed at again
    assert policy._unvisited(0, (8, 38)) == (8, 38)  # a new place is aimed at
    assert policy._unvisited(1, (2, 30)) == (2, 30)  # another level: not looked at there


class _PlacedAt:
    """A chooser that puts the goal at one place on every floor (a fake for the test)."""

    questions = 0

    def __init__(self, place: tuple[int, int] | None) -> None:
        self.place = place

    def reset(self, task: object) -> None: ...

    def choose(self, memory: LevelMemory, goal: str) -> int:
        return 1

    def places(self, memory: LevelMemory, goal: str, level: int, radius: float
               ) -> list[tuple[tuple[int, int], float]]:
        return [(self.place, radius)] if self.place is not None else []


@pytest.mark.parametrize(("place", "first"), [
    ((2, 20), "up"),  # the goal's place is up the way the stairs are
    ((20, 38), "right"),  # ... along the way to the lifts
    ((20, 2), "right"),  # neither way points toward it: the sign's order
    (None, "right"),  # no place known: the sign's order
])
def test_of_a_signs_ways_to_stairs_and_lifts_the_one_toward_the_goals_place_first(
        place: tuple[int, int] | None, first: str) -> None:
    from signnav.policies.base import Task

    policy = LevelByLevel(lambda: None, _PlacedAt(place))  # type: ignore[arg-type,return-value]
    policy.reset(Task(goal="201", command="Go to room 201", shape=(40, 40), view=5, horizon=9,
                      seed=0, floors=(1, 2)))
    memory = AgentMemory((40, 40))
    policy.levels.attach(0, memory)
    memory.position = (22, 20)
    memory.labels[(20, 20)] = Label(
        sign="Lifts to floors 1-2 to the right; Stairs to floors 1-2 upwards.")
    ways = policy._link_ways(memory, 0, 1)
    assert [way for _, way in ways] == [first, "up" if first == "right" else "right"]


def _corridor(position: tuple[int, int], middle_seen_from: tuple[int, int] | None,
              came_from: tuple[int, int] | None = None, level: int = 0) -> object:
    """One step of an agent looking for stairs with no sign to them, along a corridor on
    row 2 known from column 20 to 70 (the middle of the floor is at column 40): it had
    the middle in view from ``middle_seen_from``, if anywhere, and came to ``position``
    from ``came_from`` (on ``level``), if anywhere."""
    from signnav.policies.base import Task
    from signnav.policies.floors import ExploreLevels

    policy = LevelByLevel(lambda: None, ExploreLevels())  # type: ignore[arg-type,return-value]
    policy.reset(Task(goal="209", command="Go to room 209", shape=(5, 81), view=5,
                      horizon=99, seed=0, floors=(1, 2)))
    memory = AgentMemory((5, 81))
    memory._occ[1:4, 20:71] = 1  # walls either side (the test writes the seen grid)
    memory._occ[2, 20:71] = 0
    policy.levels.attach(0, memory)
    if middle_seen_from is not None:
        memory.position = middle_seen_from
        policy._unvisited(0, (2, 40))
    if came_from is not None:
        policy._step_taken(level, came_from)
    memory.position = position
    return policy._toward_level(memory, 0, 1)


def test_the_middle_is_looked_at_once_then_the_nearest_frontier() -> None:
    # The agent at column 47: the frontier at 20 is nearer the middle, the one at 70
    # nearer the agent.
    from signnav.world.cells import Action

    assert _corridor((2, 47), None) == Action.LEFT  # toward the middle first
    assert _corridor((2, 47), (2, 40)) == Action.RIGHT  # the middle seen: the nearest frontier


def _corridor_search(position: tuple[int, int], came_from: tuple[int, int] | None,
                     level: int = 0) -> object:
    """:func:`_corridor`, the middle already in view."""
    return _corridor(position, (2, 40), came_from, level)


def test_looking_for_stairs_the_agent_goes_straight_on_to_the_corridors_end() -> None:
    from signnav.world.cells import Action

    # At column 47 the corridor's right-hand end (70) is the nearer frontier; walking
    # left, the agent keeps on to the left-hand end (20) rather than turning back.
    assert _corridor_search((2, 47), (2, 48)) == Action.LEFT
    assert _corridor_search((2, 47), (2, 46)) == Action.RIGHT  # walking right: on right
    assert _corridor_search((2, 43), (2, 42)) == Action.RIGHT  # ahead though farther
    # with no way yet (its first step here, or the last one on another floor): the nearest
    assert _corridor_search((2, 47), None) == Action.RIGHT
    assert _corridor_search((2, 47), (2, 48), level=1) == Action.RIGHT
