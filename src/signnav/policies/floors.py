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
  (:class:`ReadsFloors`, ``level_chooser()``), so a method is still registered once
  (``ours``: the reasoner's answer to "which level", as Algorithm 1 takes its answer to
  "which region"; ``signnav``: a belief over levels; see
  :mod:`signnav.policies.level_choice`).

Heading for another level with no stairs or lift in sight, the agent follows a sign read
on this level that points to them, else takes the frontier near and near the middle of
the floor until the middle has been in view, then the nearest frontier ahead the way it
last stepped (straight on, to a corridor's end), else the nearest. A chooser that can say
where on its floor the goal probably is (:class:`PlacesGoal`: signnav's, from the
numbering of the floors seen, as floors share a plan) first aims at the goal's place
(until it has been in view), follows the way of a sign's toward it first, picks among
the stairs and lifts in sight the one that gets nearest it, and hands the place to the
method of the goal's floor as a hint (:class:`TakesHints`: signnav's method weighs it
into its belief).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from signnav.agent.levels import LevelMemory
from signnav.agent.memory import AgentMemory, SeenAs, goal_cells
from signnav.errors import ConfigError
from signnav.planning.bfs import bfs_distances, nearest_path
from signnav.planning.frontier import frontier_cells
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
    passable_known,
)
from signnav.registry import Spec
from signnav.text.signs import SignClause, read_sign
from signnav.vocabulary import STEPS, Direction
from signnav.world.cells import Cell
from signnav.world.env import Observation
from signnav.world.grid import CellSet, GridMap
from signnav.world.levels import LevelAction, Move, MultiLevelMap

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner

__all__ = ["ExploreLevels", "LevelByLevel", "LevelChooser", "PlacesGoal", "ReadsFloors",
           "TakesHints", "knows_levels", "level_by_level", "nearest_open"]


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
class PlacesGoal(Protocol):
    """A chooser that also says where on a level the goal probably is (from what was
    seen on the other floors): cells, each with a spread in cells."""

    def places(self, memory: LevelMemory, goal: str, level: int, radius: float
               ) -> list[tuple[Cell, float]]: ...


@runtime_checkable
class TakesHints(Protocol):
    """A single-floor method that can weigh where the goal probably is on its floor, as
    known from elsewhere (the other floors of a building)."""

    def hint(self, places: list[tuple[Cell, float]]) -> None: ...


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
        self._looked: dict[int, set[Cell]] = {}  # goal places looked at, a level
        # where the agent was at its last step looking for a link, and the way it moved
        self._was: tuple[int, Cell] | None = None
        self._heading: Direction | None = None
        self.rides = 0
        self.stats = PolicyStats()
        self._signs: dict[tuple[str, Direction | None], tuple[SignClause, ...]] = {}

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

    @property
    def floor(self) -> int | None:
        """The floor number of the agent's level (``None`` before the episode starts)."""
        return self.levels.floors[self.levels.level] if self.levels.floors else None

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
        self._looked = {}
        self._was = None
        self._heading = None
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
            if isinstance(method, TakesHints):
                method.hint(self._places(level))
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

    def _step_taken(self, level: int, here: Cell) -> None:
        """Keep the way of the last step taken looking for stairs or a lift (a move of one
        cell; anything else on the level keeps the last way; on another level there is
        none yet)."""
        if self._was is not None and self._was[0] == level:
            step = (here[0] - self._was[1][0], here[1] - self._was[1][1])
            self._heading = next((d for d, s in STEPS.items() if s == step), self._heading)
        else:
            self._heading = None
        self._was = (level, here)

    def _places(self, level: int) -> list[tuple[Cell, float]]:
        """Where the chooser puts the goal on ``level`` (none when it does not say)."""
        if not isinstance(self.chooser, PlacesGoal) or self.task is None:
            return []
        return self.chooser.places(self.levels, self.task.goal, level,
                                   float(max(2, self.task.view // 2)))

    def _link_ways(self, memory: AgentMemory, level: int, target: int
                   ) -> list[tuple[Cell, Direction]]:
        """The signs read on ``level`` that send the reader to stairs or lifts ("Lifts to
        floors 1-4 to the right"), those naming ``target``'s floor first, then the nearest
        the agent: (the sign's cell, the way it points)."""
        floor = self.levels.floors[target]
        here = memory.position
        places = self._places(target)
        found: list[tuple[int, int, int, Cell, Direction]] = []
        for cell, label in memory.labels.items():
            if not label.sign:
                continue
            for clause in self._read(label.sign, label.facing):
                sure = clause.sure
                if clause.rooms or not clause.floors or sure is None \
                        or sure.heading not in STEPS:
                    continue
                rank = 0 if floor in clause.floors else 1
                dist = abs(cell[0] - here[0]) + abs(cell[1] - here[1])
                found.append((rank, dist, _away(cell, sure.heading, places), cell,
                              sure.heading))
        found.sort(key=lambda x: (x[0], x[1], x[2]))
        return [(cell, way) for *_, cell, way in found]

    def _read(self, text: str, facing: Direction | None) -> tuple[SignClause, ...]:
        key = (text, facing)
        clauses = self._signs.get(key)
        if clauses is None:
            clauses = self._signs[key] = read_sign(text, facing)
        return clauses

    def _toward_level(self, memory: AgentMemory, level: int, target: int) -> Move | None:
        """A step toward the nearest seen link that goes toward ``target``, or a ride."""
        if target != self._aim:
            self._aim, self._path = target, []
        links = self.levels.links_toward(level, target)
        here = memory.position
        self._step_taken(level, here)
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
            found = self._to_link(known, here, links, target)
            if found is not None and len(found) >= 2:
                self._path = found
                return first_action(found)
        # No link toward the target seen (or none reachable): look for one, the way a
        # sign to the stairs or lifts points if one was read on this level, else near
        # the middle of the floor.
        frontiers = frontier_cells(memory.occupancy)
        ahead = _ahead_of(frontiers, self._link_ways(memory, level, target))
        found = nearest_path(known, here, ahead) if ahead is not None else None
        if found is None and frontiers.any():
            # Where the goal is on its floor, when the chooser can say (signnav reads it
            # from the numbering here, floors sharing a plan): stairs or a lift near
            # there saves the walk upstairs; else the middle of the floor, where cores
            # are more often than at its edges; each until it has been in view; then
            # straight on, the nearest frontier ahead the way the agent last stepped
            # (stairs stand at a corridor's end: it follows one to its end, not every
            # side turn on the way), else the nearest frontier (frontier exploration:
            # every link is found at last).
            places = self._places(target)
            centre = self._unvisited(level, places[0][0]) if places else None
            if centre is None:
                rows, cols = memory.shape
                centre = self._unvisited(level, ((rows - 1) // 2, (cols - 1) // 2))
            if centre is None and self._heading is not None:
                straight = _ahead_of(frontiers, [(here, self._heading)])
                if straight is not None:
                    found = nearest_path(known, here, straight)
            if found is None:
                found = _toward_core(np.asarray(known), here, frontiers, centre)
        if found is None or len(found) < 2:
            self.levels.exhausted[target] = True  # no way there from here is known
            return None
        self._path = found
        return first_action(found)

    def _unvisited(self, level: int, place: Cell) -> Cell | None:
        """``place``, until it has been in view on ``level`` (the agent within the view
        radius of it along both axes; then ``None``: it looked there)."""
        assert self.task is not None
        memory = self.levels.memories[level]
        looked = self._looked.setdefault(level, set())
        if memory is not None and place not in looked:
            here, reach = memory.position, self.task.view // 2
            if abs(here[0] - place[0]) <= reach and abs(here[1] - place[1]) <= reach:
                looked.add(place)
        return None if place in looked else place

    def _to_link(self, known: SeenAs, here: Cell, links: Mapping[Cell, object],
                 target: int) -> list[Cell] | None:
        """The path to the seen link toward ``target`` to take: the nearest, or, when the
        chooser puts the goal somewhere on ``target`` (the floors sharing a plan), the
        one nearest the goal there counting the walk to it (arriving by a link far from
        the goal costs that walk again upstairs)."""
        shape = known.grid.shape
        places = self._places(target) if len(links) > 1 else []
        if not places:
            return nearest_path(known, here, CellSet(shape, list(links)))
        (gr, gc), _ = places[0]
        best: tuple[float, list[Cell]] | None = None
        for cell in links:
            path = nearest_path(known, here, CellSet(shape, [cell]))
            if path is None:
                continue
            cost = len(path) + abs(cell[0] - gr) + abs(cell[1] - gc)
            if best is None or cost < best[0]:
                best = (cost, path)
        return best[1] if best is not None else None


def _away(cell: Cell, way: Direction, places: list[tuple[Cell, float]]) -> int:
    """0 when a sign at ``cell`` pointing ``way`` points toward the first of ``places``
    (where the goal probably is on its floor; the floors share a plan), within
    :data:`TOWARD` of the straight line there, else 1: of two ways to stairs or lifts on
    one sign, the one toward the goal's place leaves the shorter walk on the goal's
    floor. A way a right angle off is no nearer than another."""
    if not places:
        return 1
    (pr, pc), _ = places[0]
    dr, dc = STEPS[way]
    vr, vc = pr - cell[0], pc - cell[1]
    norm = float(np.hypot(vr, vc))
    return 0 if norm > 0 and (vr * dr + vc * dc) >= np.cos(np.radians(TOWARD)) * norm else 1


#: How far off the line to the goal's place a sign's way may point and still count as
#: toward it, in degrees (set by hand: a half of a right angle either side and a bit).
TOWARD = 60.0


def _ahead_of(frontiers: NDArray[np.bool_], ways: list[tuple[Cell, Direction]]
              ) -> NDArray[np.bool_] | None:
    """The frontier cells ahead of a cell (a sign's, or the agent's) the way given: within
    a right angle of that way (further ahead than aside), else anywhere beyond it that
    way; of the first cell with any, or ``None``."""
    if not ways or not frontiers.any():
        return None
    rows = np.arange(frontiers.shape[0])[:, None]
    cols = np.arange(frontiers.shape[1])[None, :]
    for (r, c), way in ways:
        dr, dc = STEPS[way]
        ahead = (rows - r) * dr + (cols - c) * dc
        aside = np.abs((rows - r) * dc) + np.abs((cols - c) * dr)
        for mask in (frontiers & (ahead > 0) & (aside <= ahead), frontiers & (ahead > 0)):
            if mask.any():
                return mask
    return None


#: Steps of path a frontier may cost more for each step it lies nearer the middle of the
#: floor (or the goal's place on its floor, when the chooser can say), when the agent
#: looks for stairs or lifts with no sign to them: a building's cores are more often
#: near the middle of its plate than at its edges, and stairs near the goal's place save
#: the walk on its floor (tuned on the multi-floor suite's tune split: 0.5 and 1.0
#: tried, 1.0 kept).
CORE_PULL = 1.0


def _toward_core(known: NDArray[np.bool_], here: Cell, frontiers: NDArray[np.bool_],
                 centre: Cell | None) -> list[Cell] | None:
    """A path to the frontier that is near and near ``centre`` (its cost: the path's
    length plus :data:`CORE_PULL` times its straight-line distance to ``centre``); with
    no ``centre`` (every place to look at has been in view), the nearest frontier."""
    dist = bfs_distances(known, [here])
    reach = frontiers & (dist >= 0)
    if not reach.any():
        return None
    r, c = np.nonzero(reach)
    cost = dist[r, c] if centre is None else \
        dist[r, c] + CORE_PULL * np.hypot(r - centre[0], c - centre[1])
    k = int(np.argmin(cost))
    goal = np.zeros_like(frontiers)
    goal[r[k], c[k]] = True
    return nearest_path(known, here, goal)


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
