"""The parts methods are built from: each method holds the ones it uses, as fields.

* :class:`Pilot`: the memory a method keeps, what a bump teaches, and the endgame every
  method shares (Algorithm 1, line 6: once the goal's label is seen, follow a shortest
  path to it through the seen grid, unknown cells traversable, re-planned when a planned
  cell turns out to be occupied; :class:`GoalFollower`); otherwise it asks the method.
* :class:`FrontierExplorer`: nearest-frontier exploration (Yamauchi 1997), the fallback a
  method holds; :class:`SampledFrontierExplorer`: the paper's seeded variant.
* :class:`QuestionSchedule`: when a method that asks a reasoner asks again.
* :class:`DoorLookout`: when the search has nothing left and the goal was not read, with
  a perception that reads plates only from some distances (``read_from``): stand where
  the plate of each door whose id was not read can be read, nearest first.

Paths are lists of cells from the agent's cell; the helpers below follow and check them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory, SeenAs
from signnav.planning.astar import astar
from signnav.planning.bfs import nearest_path
from signnav.vocabulary import DIRECTIONS, OPPOSITE, STEPS, Direction, Seen
from signnav.world.cells import ACTION_DELTAS, Action, Cell, CellKind, action_between
from signnav.world.env import Observation
from signnav.world.grid import CellSet

if TYPE_CHECKING:
    from signnav.policies.base import Task

__all__ = [
    "DoorLookout",
    "FrontierExplorer",
    "GoalFollower",
    "Pilot",
    "QuestionSchedule",
    "SampledFrontierExplorer",
    "blocked",
    "first_action",
    "follow",
    "is_frontier",
    "nearest_frontier_path",
    "passable_known",
    "passable_optimistic",
    "step_into_unknown",
]


def first_action(path: list[Cell]) -> Action | None:
    """The action taking the first step of ``path`` (``None`` for a path of one cell)."""
    if len(path) < 2:
        return None
    return action_between(path[0], path[1])


def follow(path: list[Cell], position: Cell) -> list[Cell]:
    """``path`` advanced to ``position``, or ``[]`` if the agent has left it."""
    if len(path) > 1 and path[1] == position:
        return path[1:]
    if path and path[0] == position:
        return path
    return []


def blocked(path: list[Cell], occupancy: NDArray[np.int8]) -> bool:
    """Whether a cell of ``path`` (past its first) is now known to be occupied."""
    if len(path) < 2:
        return False
    cells = np.asarray(path[1:], dtype=np.intp)
    return bool((occupancy[cells[:, 0], cells[:, 1]] == Seen.OCCUPIED).any())


def passable_known(occupancy: NDArray[np.int8]) -> SeenAs:
    """Known free cells, as a view: a search reads only the part it reaches (a campus's
    grid is not compared whole each step)."""
    return SeenAs(occupancy, Seen.FREE)


def passable_optimistic(occupancy: NDArray[np.int8]) -> SeenAs:
    """Cells not known to be occupied (unknown counts as traversable), as a view."""
    return SeenAs(occupancy, Seen.OCCUPIED, negate=True)


def step_into_unknown(memory: AgentMemory) -> Action | None:
    """A move from the agent's cell into an unknown 4-neighbour (for tiny views)."""
    r, c = memory.position
    rows, cols = memory.shape
    for action in Action:
        dr, dc = ACTION_DELTAS[action]
        if 0 <= r + dr < rows and 0 <= c + dc < cols and \
                memory.occupancy[r + dr, c + dc] == Seen.UNKNOWN:
            return action
    return None


class GoalFollower:
    """The endgame: a shortest path to the seen goal, unknown cells traversable.

    A cell that reaches a seen goal label, stood on with the episode going on, is no
    cell of the goal (arriving ends the episode): the label was placed wrongly (a door
    plate read before its door was seen, kept on the wall beside it; a misread id), and
    that cell is not headed for again."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._path: list[Cell] = []
        self._version = -1
        self._mask: CellSet | None = None
        self._reach: set[Cell] = set()
        self._not_goal: set[Cell] = set()
        self._memory: AgentMemory | None = None
        self.active = False  # the last step headed for the seen goal

    @property
    def target(self) -> Cell | None:
        """The seen goal cell the last step headed for (``None`` while exploring)."""
        return self._path[-1] if self.active and self._path else None

    def _aim(self, memory: AgentMemory, goal: str) -> None:
        """The cells that reach the seen goal, less those found not to, from the memory's
        labels as they are now."""
        self._version = memory.labels_version
        reach = [c for c in memory.goal_reach(goal) if c not in self._not_goal]
        self._reach = set(reach)
        self._mask = CellSet(memory.shape, reach) if reach else None
        self._path = []

    def step(self, memory: AgentMemory, goal: str) -> Action | None:
        """A step toward the seen goal, or ``None`` when its label has not been seen (or
        no path reaches it as far as the agent knows)."""
        if memory is not self._memory:  # another level's memory: its cells are others
            self._memory, self._not_goal, self._version = memory, set(), -1
        if memory.labels_version != self._version:
            self._aim(memory, goal)
        if memory.position in self._reach:  # here, and not arrived: not the goal's
            self._not_goal.add(memory.position)
            self._aim(memory, goal)
        action = None
        if self._mask is not None:
            self._path = follow(self._path, memory.position)
            if not self._path or blocked(self._path, memory.occupancy):
                found = nearest_path(passable_optimistic(memory.occupancy), memory.position,
                                     self._mask)
                self._path = found or []
            action = first_action(self._path)
        self.active = action is not None
        return action


class Pilot:
    """What every exploring method does each step before it decides anything itself:
    fold the observation into the memory, learn from a bump, and head for the goal once
    its label is seen; only otherwise is the method's own ``explore`` asked (or, for a
    method with none, the frontier explorer). It holds the method's fallback too, the
    frontier ``explorer``, and knows which part decided the last step."""

    def __init__(self, explorer: FrontierExplorer | None = None) -> None:
        self.memory = AgentMemory((1, 1))
        self.goal = GoalFollower()
        self.explorer = explorer or FrontierExplorer()
        self._goal_id = ""
        self._last: Action | None = None
        self._fell_back = False  # the explorer decided the last step
        self.decisions = 0  # steps decided this episode
        self.lookout = DoorLookout()
        #: From how far (cells: nearest, farthest) the perception reads a plate, when it
        #: says (``read_from``: a reader of camera frames); ``None`` while it reads
        #: whatever is in view.
        self.read_from: tuple[float, float] | None = None
        #: Whether the sensor sees only ahead (learned from what it shows, see
        #: :meth:`_sense`): then a turn costs a step, and ``facing`` is the way it faces.
        self.directional = False
        self.facing: Direction | None = None

    def reset(self, task: Task) -> None:
        self.memory = AgentMemory(task.shape)
        self.goal.reset()
        self.explorer.reset(task.seed)
        self.lookout.reset()
        self.read_from = None
        self._goal_id = task.goal
        self._last = None
        self._fell_back = False
        self.decisions = 0
        self.directional = False
        self.facing = None

    def step(self, obs: Observation,
             explore: Callable[[], Action | None] | None = None) -> Action | None:
        """One decision: the endgame's step if the goal is seen, else ``explore()``'s (the
        explorer's when ``explore`` is ``None``)."""
        self.decisions += 1
        self._fell_back = False
        memory = self.memory
        before = memory.position
        memory.update(obs)
        if self._last is not None and memory.position == before:
            # The move bumped into something: with a tiny view that is the only way to
            # learn that the cell is occupied.
            dr, dc = ACTION_DELTAS[self._last]
            cell = (before[0] + dr, before[1] + dc)
            rows, cols = memory.shape
            if 0 <= cell[0] < rows and 0 <= cell[1] < cols:
                memory.mark_occupied(cell)  # if it was unknown
        self._sense(obs)
        band = obs.get("read_from")
        if band is not None:
            self.read_from = (float(band[0]), float(band[1]))
        action = self.goal.step(memory, self._goal_id)
        if action is None:
            action = explore() if explore is not None else self.fall_back()
        self._last = action
        return action

    def _sense(self, obs: Observation) -> None:
        """What the observation shows of the sensor. A window sensor always sees the
        agent's four neighbours (nothing lies between them and the agent); one that does
        not, sees only ahead, and then turning costs a step (the simulator's directional
        sensors: :mod:`signnav.world.observation`). The agent faces the way of its last
        move or turn; before its first, the way of the one neighbour it sees whose
        opposite it does not."""
        occupancy = np.asarray(obs["occupancy"])
        k = occupancy.shape[0]
        h = k // 2
        rows, cols = self.memory.shape
        r, c = self.memory.position
        seen = {d: bool(occupancy[h + dr, h + dc] != Seen.UNKNOWN)
                for d, (dr, dc) in STEPS.items()
                if 0 <= h + dr < k and 0 <= h + dc < k
                and 0 <= r + dr < rows and 0 <= c + dc < cols}
        if seen and not all(seen.values()):
            self.directional = True
        if self._last is not None and int(self._last) < len(DIRECTIONS):
            self.facing = DIRECTIONS[int(self._last)]
        elif self.facing is None and self.directional:
            ahead = [d for d, yes in seen.items() if yes and not seen.get(OPPOSITE[d], True)]
            self.facing = ahead[0] if len(ahead) == 1 else None

    def fall_back(self) -> Action | None:
        """This step is the frontier explorer's; when it has nothing left and the
        perception reads plates only from some distances, the door lookout's (``None``
        when neither has anything left)."""
        self._fell_back = True
        action = self.explorer.step(self.memory)
        if action is None and self.read_from is not None:
            action = self.lookout.step(self.memory, self.read_from, self._goal_id)
        return action

    def heading(self, aim: Cell | None = None) -> Cell | None:
        """Where the last step headed: the seen goal, the explorer's frontier when it
        decided, else the method's own ``aim``."""
        if self.goal.active:
            return self.goal.target
        if self._fell_back and self.lookout.target is not None:
            return self.lookout.target
        return self.explorer.target if self._fell_back else aim


def is_frontier(occupancy: NDArray[np.int8], cell: Cell) -> bool:
    """Whether ``cell`` is next to an unknown cell."""
    r, c = cell
    rows, cols = occupancy.shape
    unknown = int(Seen.UNKNOWN)  # once, not an enum lookup a neighbour
    return any(0 <= r + dr < rows and 0 <= c + dc < cols
               and occupancy[r + dr, c + dc] == unknown for dr, dc in STEPS.values())


def nearest_frontier_path(memory: AgentMemory) -> list[Cell] | None:
    """Path through known free space to the nearest frontier cell, or ``None`` (the
    memory keeps the frontier up to date as it sees)."""
    if not memory.frontier_count:
        return None
    return nearest_path(passable_known(memory.occupancy), memory.position, memory.frontier)


class FrontierExplorer:
    """Go to the nearest frontier by path length through known free space; keep the
    target until it is no longer a frontier (known free cells never change, so the
    planned path stays valid)."""

    def __init__(self) -> None:
        self.path: list[Cell] = []

    def reset(self, seed: int = 0) -> None:
        """Forget the target (``seed`` seeds the explorers that sample)."""
        self.path = []

    @property
    def target(self) -> Cell | None:
        """The frontier cell the explorer heads for, if any."""
        return self.path[-1] if self.path else None

    def alive(self, memory: AgentMemory) -> bool:
        """Whether the target is still a frontier (next to an unknown cell)."""
        return bool(self.path) and is_frontier(memory.occupancy, self.path[-1])

    def step(self, memory: AgentMemory) -> Action | None:
        """One step of nearest-frontier exploration; ``None`` when nothing is left."""
        self.path = follow(self.path, memory.position)
        if len(self.path) < 2 or not self.alive(memory):
            self.path = nearest_frontier_path(memory) or []
            if len(self.path) == 1:
                # Standing on a frontier (only possible with a 1 x 1 view): step into
                # the unknown next to it.
                self.path = []
                return step_into_unknown(memory)
        return first_action(self.path)


class SampledFrontierExplorer(FrontierExplorer):
    """Sample one frontier cell (seeded) and advance along an A* path to it (the paper's
    wording of frontier exploration); keep it while it is a frontier."""

    def reset(self, seed: int = 0) -> None:
        super().reset(seed)
        self._rng = np.random.default_rng(seed)

    def step(self, memory: AgentMemory) -> Action | None:
        self.path = follow(self.path, memory.position)
        if len(self.path) >= 2 and self.alive(memory):
            return first_action(self.path)
        frontiers = memory.frontier
        if frontiers[memory.position]:
            return step_into_unknown(memory)
        cells = np.argwhere(frontiers)
        passable = passable_known(memory.occupancy)
        while len(cells):
            i = int(self._rng.integers(len(cells)))
            target = (int(cells[i, 0]), int(cells[i, 1]))
            path = astar(passable, memory.position, target)
            if path is not None and len(path) >= 2:
                self.path = path
                return first_action(path)
            cells = np.delete(cells, i, axis=0)
        self.path = []
        return None


@dataclass(slots=True)
class QuestionSchedule:
    """When a method asks its reasoner again: only when something new is seen since the
    last question (a sign not seen then, or ``new_rooms`` room numbers not seen then: one
    new door rarely changes the answer, a batch may show a pattern), and at most
    ``max_questions`` times an episode. A method may add reasons of its own (``also``)."""

    new_rooms: int
    max_questions: int
    asked: int = 0  # questions this episode
    _signs: int = field(default=-1, repr=False)  # signs seen at the last question
    _rooms: int = field(default=0, repr=False)  # room numbers seen then

    def reset(self) -> None:
        self.asked, self._signs, self._rooms = 0, -1, 0

    def new_information(self, memory: AgentMemory) -> bool:
        """Whether a sign or a batch of room numbers has been seen since the last question
        (always before the first)."""
        return memory.signs_seen > self._signs or \
            memory.rooms_seen >= self._rooms + self.new_rooms

    def due(self, memory: AgentMemory, also: bool = False) -> bool:
        """Whether to ask now: questions are left, and there is new information (or the
        method's own reason ``also``)."""
        return self.asked < self.max_questions and (self.new_information(memory) or also)

    def asking(self, memory: AgentMemory) -> None:
        """Note a question asked now."""
        self._signs, self._rooms = memory.signs_seen, memory.rooms_seen
        self.asked += 1


class DoorLookout:
    """After the search: go and look at the doors whose id was not read.

    A reader of camera frames reads a plate only from some distances (``band``: nearest
    and farthest, cells) and squarely enough, so a search that has seen every cell may
    still not have read the goal's plate. Then, as a robot would, the agent stands in
    front of each door of its own map (its seen cell kinds) with no room id read on the
    door or on the wall beside it, at a reading distance: the nearest distance of the
    band, straight out from the door through known free cells (a plate on the leaf or
    beside the door is square to it); where a corridor is too narrow for that, along
    the corridor from the cell in front of the door (a flag plate hangs square to it).
    Doors are visited nearest first by path through known free space; a door is looked
    at once the agent has stood on one of its reading cells, whatever it read; a door
    with no reading cell known is not looked at. Before them, a plate once read as the
    goal's id whose readings fused into another ("185" over "105") is gone to, as if
    it were the goal's (it is, if standing there reaches the goal). Nothing of the world
    is used but what the agent has seen.
    """

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.path: list[Cell] = []
        self.looked: set[Cell] = set()
        self.checked: set[Cell] = set()
        self._memory: AgentMemory | None = None

    @property
    def target(self) -> Cell | None:
        """The reading cell the lookout heads for, if any."""
        return self.path[-1] if len(self.path) > 1 else None

    def step(self, memory: AgentMemory, band: tuple[float, float], goal: str = ""
             ) -> Action | None:
        """A step toward the nearest cell in front of a plate once read as the goal's id
        but fused into another (a rival reading, checked before anything else), else
        toward the nearest reading cell of a door not yet looked at; ``None`` when none
        is left."""
        if memory is not self._memory:  # another level's memory: its doors are others
            self._memory, self.looked, self.path = memory, set(), []
            self.checked = set()
        self.path = follow(self.path, memory.position)
        if len(self.path) >= 2 and not blocked(self.path, memory.occupancy):
            return first_action(self.path)
        rivals = self.rival_cells(memory, goal)
        self.checked.update(cell for cell, at in rivals.items() if memory.position in at)
        rivals = {cell: at for cell, at in rivals.items() if cell not in self.checked}
        if rivals:
            found = nearest_path(passable_known(memory.occupancy), memory.position,
                                 CellSet(memory.shape, sorted({c for at in rivals.values()
                                                               for c in at})))
            if found:
                self.path = found
                return first_action(found)
        while True:
            cells = self.reading_cells(memory, band)
            here = [door for door, at in cells.items() if memory.position in at]
            if not here:
                break
            self.looked.update(here)
        targets = sorted({c for at in cells.values() for c in at})
        if not targets:
            self.path = []
            return None
        found = nearest_path(passable_known(memory.occupancy), memory.position,
                             CellSet(memory.shape, targets))
        self.path = found or []
        return first_action(self.path)

    def rival_cells(self, memory: AgentMemory, goal: str) -> dict[Cell, list[Cell]]:
        """Cells whose label is not the goal's though one of their readings named it
        (doubtful readings fused into another id, a digit misread), each with the known
        free cells that reach it (the cell itself, or its free 4-neighbours)."""
        if not goal:
            return {}
        rows, cols = memory.shape
        out: dict[Cell, list[Cell]] = {}
        for cell, readings in memory.evidence.items():
            label = memory.labels.get(cell)
            if ("room", goal) not in readings or (label is not None and label.room == goal):
                continue
            r, c = cell
            at = [(r + dr, c + dc) for dr, dc in ((0, 0), *STEPS.values())
                  if 0 <= r + dr < rows and 0 <= c + dc < cols
                  and memory.occupancy[r + dr, c + dc] == Seen.FREE]
            if at:
                out[cell] = at
        return out

    def unread_doors(self, memory: AgentMemory) -> list[Cell]:
        """Seen door cells with no room id read on them or on a wall cell beside them,
        not looked at yet."""
        kinds = memory.kinds
        rows, cols = memory.shape
        out: list[Cell] = []
        for r, c in np.argwhere(kinds == CellKind.DOOR).tolist():
            door = (int(r), int(c))
            if door in self.looked:
                continue
            near = [door] + [(r + dr, c + dc) for dr, dc in STEPS.values()
                             if 0 <= r + dr < rows and 0 <= c + dc < cols
                             and kinds[r + dr, c + dc] == CellKind.WALL]
            if not any((label := memory.labels.get(cell)) is not None and label.room
                       for cell in near):
                out.append(door)
        return out

    def reading_cells(self, memory: AgentMemory, band: tuple[float, float]
                      ) -> dict[Cell, list[Cell]]:
        """Each unread door's cells to read its plate from (see the class)."""
        occupancy = memory.occupancy
        rows, cols = memory.shape
        near = max(1, math.ceil(band[0] - 1e-9))
        far = max(near, math.floor(band[1] + 1e-9))

        def free(cell: Cell) -> bool:
            return 0 <= cell[0] < rows and 0 <= cell[1] < cols and \
                occupancy[cell] == Seen.FREE

        def out_to(start: Cell, dr: int, dc: int, first: int) -> Cell | None:
            """The cell ``near`` steps out from ``start`` (counting ``first`` for the
            first), every cell on the way known free; ``None`` where one is not."""
            for k in range(first, far + 1):
                cell = (start[0] + dr * k, start[1] + dc * k)
                if not free(cell):
                    return None
                if k >= near:
                    return cell
            return None

        cells: dict[Cell, list[Cell]] = {}
        for door in self.unread_doors(memory):
            at: list[Cell] = []
            for dr, dc in STEPS.values():
                front = (door[0] + dr, door[1] + dc)
                if not free(front):
                    continue
                ahead = out_to(door, dr, dc, 1)
                if ahead is not None:
                    at.append(ahead)
                    continue
                for sr, sc in ((dc, dr), (-dc, -dr)):  # along the corridor
                    along = out_to(front, sr, sc, 1)
                    if along is not None:
                        at.append(along)
            if at:
                cells[door] = at
        return cells
