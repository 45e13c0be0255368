"""Methods in a building of levels: one instance a level, a chooser of the level, rides."""

from __future__ import annotations

from pathlib import Path

import pytest

from signnav.agent.levels import LevelMemory
from signnav.errors import ConfigError
from signnav.evaluation.runner import run_episode
from signnav.policies.floors import LevelByLevel, nearest_open
from signnav.policies.frontier import FrontierPolicy
from signnav.world.episodes import Episode
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import load_building

TWO = Path(__file__).parents[1] / "data" / "maps" / "two-floors.yaml"


def building() -> MultiLevelMap:
    found = load_building(TWO)
    assert isinstance(found, MultiLevelMap)
    return found


@pytest.mark.parametrize("method", ["frontier", "ours", "signnav"])
def test_a_goal_upstairs_is_found_by_riding(method: str) -> None:
    ep = Episode(start=(1, 4), goal="202", command="Go to room 202", floor=1)
    record = run_episode(building(), ep, method=method, view=3)
    assert record.success and record.reason == "reached"
    assert record.extra["levels"][0] == 0 and record.extra["levels"][-1] == 1
    assert record.extra["rides"] >= 1
    # the ride's cost is in the steps: the shortest length counts it too
    assert record.steps >= record.shortest >= 3 + 3


def test_the_oracle_rides_at_the_links_cost() -> None:
    ep = Episode(start=(1, 4), goal="202", command="Go to room 202", floor=1)
    record = run_episode(building(), ep, method="oracle")
    assert record.success and record.spl == 1.0 and record.steps == record.shortest == 11
    assert record.extra["levels"] == [0] * 5 + [1] * 5  # the start, 4 moves, the ride, 4 moves


def test_a_policy_object_cannot_be_run_level_by_level() -> None:
    from signnav.policies.floors import level_by_level

    with pytest.raises(ConfigError, match="runs on one floor"):
        level_by_level(FrontierPolicy(), FrontierPolicy(), None, building())


def test_the_memories_of_two_levels_do_not_mix() -> None:
    from signnav.evaluation.runner import run_episode as run

    b = building()
    seen: list[LevelByLevel] = []

    def watch(moves: int, policy: object, action: object) -> None:
        assert isinstance(policy, LevelByLevel)
        seen.append(policy)

    ep = Episode(start=(1, 4), goal="202", command="Go to room 202", floor=1)
    record = run(b, ep, method="frontier", view=3, observer=watch)  # type: ignore[arg-type]
    assert record.success
    policy = seen[-1]
    lower, upper = policy.levels.memories
    assert lower is not None and upper is not None and lower is not upper
    assert "101" in {lab.room for lab in lower.labels.values()} - {None}
    assert "101" not in {lab.room for lab in upper.labels.values()}


def test_explore_levels_goes_to_the_nearest_open_level_upward_first() -> None:
    memory = LevelMemory((1, 2, 3, 4))
    memory.level = 1
    assert nearest_open(memory, 1) == 1
    memory.exhausted[1] = True
    assert nearest_open(memory, 1) == 2
    memory.exhausted[2] = True
    assert nearest_open(memory, 1) == 0
    memory.exhausted[0] = True
    assert nearest_open(memory, 1) == 3
    memory.exhausted[3] = True
    assert nearest_open(memory, 1) == 1  # nothing left


class _Top:
    """A level chooser that always says the top level."""

    questions = 0

    def reset(self, task: object) -> None:
        pass

    def choose(self, memory: LevelMemory, goal: str) -> int:
        return len(memory.floors) - 1


class _ReadsFloors:
    """A single-floor method (frontier, held) that brings its own level chooser."""

    def __init__(self) -> None:
        self.inner = FrontierPolicy()
        self.chooser = _Top()
        self.stats = self.inner.stats

    def reset(self, task: object) -> None:
        self.inner.reset(task)  # type: ignore[arg-type]

    def act(self, obs: object) -> object:
        return self.inner.act(obs)  # type: ignore[arg-type]

    def level_chooser(self) -> _Top:
        return self.chooser


def test_a_method_that_reads_floors_hands_over_its_chooser() -> None:
    from signnav.policies.floors import ExploreLevels, ReadsFloors, level_by_level

    reads = _ReadsFloors()
    assert isinstance(reads, ReadsFloors)
    held = level_by_level("frontier", reads, None, building())  # type: ignore[arg-type]
    assert held.chooser is reads.chooser
    plain = level_by_level("frontier", FrontierPolicy(), None, building())
    assert isinstance(plain.chooser, ExploreLevels)
