"""Methods in a building of levels: a method a level, and a part that chooses the level.

:class:`LevelByLevel` holds one instance of a single-floor method for each level it
visits (each with that level's seen grids: the agent's memory is per level) and a
:class:`LevelChooser` that says which level to search now. On that level the method
decides as it does on a single floor; on any other, the agent heads for the nearest stairs
or lift it has seen that goes toward the chosen level (exploring the nearest frontier when
it has seen none) and rides it. Once the goal's label is seen, the method on that level
goes there. A level whose method has nothing left to explore is exhausted: the chooser
never sends the agent back to it.

The choosers:

* :class:`ExploreLevels` (``frontier`` and the methods without a reading of floors):
  search the current level to the end, then the nearest level not yet exhausted, upward
  first: frontier exploration floor by floor.
* a method that reads floors brings its own: it holds a chooser and hands it over
  (:class:`ReadsFloors`, ``level_chooser()``), so a method is still registered once.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from signnav.agent.levels import LevelMemory
from signnav.agent.memory import AgentMemory, goal_cells
from signnav.errors import ConfigError
from signnav.planning.bfs import nearest_path
from signnav.policies.base import (
    BeliefView,
    Believes,
    Policy,
    PolicyStats,
    Task,
    build_policy,
)
from signnav.policies.parts import (
    first_action,
    follow,
    is_frontier,
    nearest_frontier_path,
    passable_known,
)
from signnav.registry import Spec
from signnav.world.cells import Cell
from signnav.world.env import Observation
from signnav.world.grid import CellSet, GridMap
from signnav.world.levels import LevelAction, Move, MultiLevelMap

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner

__all__ = ["ExploreLevels", "LevelByLevel", "LevelChooser", "ReadsFloors", "knows_levels",
           "level_by_level", "nearest_open"]


def knows_levels(policy: object) -> bool:
    """Whether ``policy`` moves between levels itself (the oracle does); any other is run
    a level at a time by :class:`LevelByLevel`."""
    return bool(getattr(policy, "knows_levels", False))


@runtime_checkable
class LevelChooser(Protocol):
    """Which level the agent searches now."""

    questions: int  # questions this part asked its reasoner this episode

    def reset(self, task: Task) -> None: ...

    def choose(self, memory: LevelMemory, goal: str) -> int:
        """The level to search now (the agent's own when it should stay)."""
        ...


@runtime_checkable
class ReadsFloors(Protocol):
    """A method that reads floors: it holds the chooser that picks the level (built with
    its own reasoner) and hands it to :class:`LevelByLevel`."""

    def level_chooser(self) -> LevelChooser: ...


class ExploreLevels:
    """Frontier exploration floor by floor: the current level until it is exhausted, then
    the nearest level not exhausted (upward first)."""

    def __init__(self) -> None:
        self.questions = 0

    def reset(self, task: Task) -> None:
        self.questions = 0

    def choose(self, memory: LevelMemory, goal: str) -> int:
        return nearest_open(memory, memory.level)


def nearest_open(memory: LevelMemory, level: int) -> int:
    """``level`` if it is not exhausted, else the nearest level that is not (upward
    first), else ``level``."""
    n = len(memory.floors)
    for d in range(n):
        for lv in (level + d, level - d):
            if 0 <= lv < n and not memory.exhausted[lv]:
                return lv
    return level


class LevelByLevel:
    """A single-floor method run a level at a time, the level chosen by a chooser.

    Args:
        make: Builds a fresh instance of the method (one a level).
        chooser: Says which level to search.
    """

    knows_levels = True

    def __init__(self, make: Callable[[], Policy], chooser: LevelChooser) -> None:
        self._make = make
        self.chooser = chooser
        self.task: Task | None = None
        self.levels = LevelMemory(())
        self._methods: dict[int, Policy] = {}
        self._path: list[Cell] = []
        self._aim: int | None = None  # the level the agent is heading for
        self.rides = 0
        self.stats = PolicyStats()

    # -- what a policy shows --------------------------------------------------------------
    def _tally(self) -> PolicyStats:
        """The counters of every level's method, summed, and the chooser's questions."""
        total = PolicyStats(llm_calls=self.chooser.questions)
        for method in self._methods.values():
            s = method.stats
            total.llm_calls += s.llm_calls
            total.llm_failures += s.llm_failures
            total.fallback_steps += s.fallback_steps
            for k, v in s.extra.items():
                total.extra[k] = total.extra.get(k, 0) + v if isinstance(v, int | float) else v
        total.extra["rides"] = self.rides
        total.extra["level_questions"] = self.chooser.questions
        return total

    @property
    def memory(self) -> AgentMemory:
        """The seen grids of the agent's level."""
        memory = self.levels.memories[self.levels.level]
        return memory if memory is not None else AgentMemory((1, 1))

    @property
    def level(self) -> int:
        return self.levels.level

    def belief_view(self) -> BeliefView | None:
        method = self._methods.get(self.levels.level)
        if isinstance(method, Believes):
            return method.belief_view()
        return None

    # -- the episode ----------------------------------------------------------------------
    def reset(self, task: Task) -> None:
        self.task = task
        self.levels = LevelMemory(task.floors)
        self._methods = {}
        self._path = []
        self._aim = None
        self.rides = 0
        self.chooser.reset(task)
        self.stats = PolicyStats()

    def _method(self, level: int) -> Policy:
        method = self._methods.get(level)
        if method is None:
            assert self.task is not None
            method = self._make()
            method.reset(replace(self.task, floors=(), seed=self.task.seed + 7919 * level))
            self._methods[level] = method
        memory = getattr(method, "memory", None)
        if isinstance(memory, AgentMemory):
            self.levels.attach(level, memory)
        return method

    def act(self, obs: Observation) -> Move | None:
        action = self._act(obs)
        self.stats = self._tally()
        return action

    def _act(self, obs: Observation) -> Move | None:
        assert self.task is not None, "call reset() before act()"
        self.levels.update(obs)
        level = self.levels.level
        method = self._method(level)
        memory = self.levels.memories[level]
        if memory is not None and goal_cells(memory.labels, self.task.goal):
            return method.act(obs)  # the goal's label is seen here: go there
        target = self.chooser.choose(self.levels, self.task.goal)
        acted = False
        while target == level:
            action = method.act(obs)
            acted = True
            if action is not None:
                self._aim = None
                return action
            self.levels.exhausted[level] = True
            target = self.chooser.choose(self.levels, self.task.goal)
            if target == level:
                return None  # every level searched
        if memory is None:
            return None
        if not acted:
            memory.update(obs)
        return self._toward_level(memory, level, target)

    def _toward_level(self, memory: AgentMemory, level: int, target: int) -> Move | None:
        """A step toward the nearest seen link that goes toward ``target``, or a ride."""
        if target != self._aim:
            self._aim, self._path = target, []
        links = self.levels.links_toward(level, target)
        here = memory.position
        if here in links:
            self._path = []
            self.rides += 1
            return LevelAction.ASCEND if target > level else LevelAction.DESCEND
        self._path = follow(self._path, here)
        if len(self._path) >= 2 and (self._path[-1] in links
                                     or is_frontier(memory.occupancy, self._path[-1])):
            return first_action(self._path)
        known = passable_known(memory.occupancy)
        if links:
            found = nearest_path(known, here, CellSet(memory.shape, list(links)))
            if found is not None and len(found) >= 2:
                self._path = found
                return first_action(found)
        # No link toward the target seen (or none reachable): look for one.
        found = nearest_frontier_path(memory)
        if found is None or len(found) < 2:
            self.levels.exhausted[target] = True  # no way there from here is known
            return None
        self._path = found
        return first_action(found)


def level_by_level(method: str | Spec | Policy, first: Policy, reasoner: Reasoner | None,
                   ground_truth: GridMap | MultiLevelMap | None,
                   options: Mapping[str, Any] | None = None) -> LevelByLevel:
    """The method ``method`` run a level at a time (``first`` is its first instance, used
    on the first level visited), with the level chooser the method holds
    (:class:`ReadsFloors`; :class:`ExploreLevels` for a method without one)."""
    if not isinstance(method, str | Spec):
        raise ConfigError(f"{type(method).__name__} runs on one floor; name a method (a spec "
                          "such as 'signnav') to run it in a building of levels")
    spare = [first]

    def make() -> Policy:
        if spare:
            return spare.pop()
        return build_policy(method, reasoner=reasoner, ground_truth=ground_truth,
                            options=options)[1]

    chooser = first.level_chooser() if isinstance(first, ReadsFloors) else ExploreLevels()
    return LevelByLevel(make, chooser)
