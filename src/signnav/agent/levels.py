"""What the agent knows of a building of levels: a seen grid a level, the stairs and lifts
it has seen, and the levels it has explored to the end.

Each level's grids are an :class:`~signnav.agent.memory.AgentMemory` (held by the method
that explores that level, and attached here); this memory adds what no single level
holds: which link cells the agent has seen and which levels each serves, where it is,
and which levels were searched to the end without finding the goal.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np

from signnav.agent.memory import AgentMemory
from signnav.world.cells import Cell
from signnav.world.grid import Label
from signnav.world.levels import LinkKind

__all__ = ["LevelMemory", "LevelSnapshot", "SeenLink"]


@dataclass(frozen=True, slots=True)
class SeenLink:
    """A link cell seen: stairs or a lift, and the levels it serves (indices)."""

    kind: LinkKind
    levels: tuple[int, ...]


@dataclass(frozen=True, slots=True)
class LevelSnapshot:
    """What the agent knows of every level when it asks which level the goal is on.

    Attributes:
        level: The agent's level (index; 0 = the lowest).
        floors: The floor number of each level, lowest first.
        labels: The labels seen on each level, keyed by cell.
        explored: The share of each level's cells seen (0 where never visited).
        exhausted: Levels explored to the end without seeing the goal.
        links: The link cells seen on each level.
    """

    level: int
    floors: tuple[int, ...]
    labels: tuple[Mapping[Cell, Label], ...]
    explored: tuple[float, ...]
    exhausted: tuple[bool, ...]
    links: tuple[Mapping[Cell, SeenLink], ...] = field(default=())

    @property
    def floor(self) -> int:
        """The floor number of the agent's level."""
        return self.floors[self.level]


class LevelMemory:
    """The agent's picture of a building: a memory a level, the links it has seen, the
    levels exhausted."""

    def __init__(self, floors: Sequence[int]) -> None:
        self.floors = tuple(floors)
        n = len(self.floors)
        self.memories: list[AgentMemory | None] = [None] * n
        self.links: list[dict[Cell, SeenLink]] = [{} for _ in range(n)]
        self.exhausted = [False] * n
        self.level = 0
        #: Increases each time a link cell not seen before comes into view.
        self.links_version = 0

    def attach(self, level: int, memory: AgentMemory) -> None:
        """Use ``memory`` as the seen grids of ``level``."""
        self.memories[level] = memory

    def update(self, obs: Mapping[str, object]) -> None:
        """Note the agent's level and the links in view (the level's grids are folded in
        by the memory attached to it)."""
        self.level = int(cast("Any", obs["level"]))
        seen = self.links[self.level]
        for item in cast("Sequence[Mapping[str, Any]]", obs.get("links", ())):
            cell = (int(item["cell"][0]), int(item["cell"][1]))
            if cell not in seen:
                served = tuple(int(i) for i in np.flatnonzero(np.asarray(item["levels"])))
                seen[cell] = SeenLink(kind=item["kind"], levels=served)
                self.links_version += 1

    def labels_version(self) -> int:
        """Grows whenever a label is first seen on any level."""
        return sum(m.labels_version for m in self.memories if m is not None)

    def links_toward(self, level: int, target: int) -> dict[Cell, SeenLink]:
        """The link cells seen on ``level`` that go toward ``target``: those serving it
        first, else those serving some level on the way."""
        seen = self.links[level]
        serving = {c: s for c, s in seen.items() if target in s.levels}
        if serving:
            return serving
        step = 1 if target > level else -1
        return {c: s for c, s in seen.items() if level + step in s.levels}

    def snapshot(self) -> LevelSnapshot:
        labels: list[Mapping[Cell, Label]] = []
        explored: list[float] = []
        for memory in self.memories:
            if memory is None:
                labels.append({})
                explored.append(0.0)
                continue
            labels.append(memory.labels)
            explored.append(float(memory.explored_blocks.count.sum()) / memory.explored.size)
        return LevelSnapshot(level=self.level, floors=self.floors, labels=tuple(labels),
                             explored=tuple(explored), exhausted=tuple(self.exhausted),
                             links=tuple(self.links))
