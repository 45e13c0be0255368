"""Buildings of several floors: levels of one size joined by links (stairs and lifts).

A :class:`MultiLevelMap` stacks :class:`Level` s, each a :class:`~signnav.world.grid.GridMap`
with the floor number the building gives it (the number its room ids and signs use:
``4205`` is on floor 4, ``1A-203`` on floor 2). Levels are listed bottom first, floor
numbers strictly increasing, every level of the same size (a stack of one frame, as the
floors of one building share their x-y axes). A :class:`Link` joins free cells of several
levels: a stairwell or a lift shaft, with a cost in steps per floor.

Coordinates: ``level`` is the index into :attr:`MultiLevelMap.levels` (0 = the lowest),
``floor`` the number the building gives that level. A single floor is a
:class:`~signnav.world.grid.GridMap`; :func:`as_levels` views it as a building of one
level, so code that walks levels serves both.

The agent moves between levels with :class:`LevelAction`: ``ASCEND`` (``DESCEND``) on a
link's cell moves it to the link's cell on the next level above (below) that the link
serves, and costs the link's ``cost`` steps for each floor passed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from enum import IntEnum
from functools import cached_property
from itertools import pairwise
from typing import Any, Literal, get_args

import numpy as np
from numpy.typing import NDArray

from signnav.world.cells import Action, Cell
from signnav.world.grid import GridMap, MapDefaults, reach_mask

__all__ = [
    "LINK_KINDS",
    "Level",
    "LevelAction",
    "LevelCell",
    "Link",
    "LinkKind",
    "Move",
    "MultiLevelMap",
    "as_levels",
    "is_level_action",
]

LinkKind = Literal["stairs", "lift"]
LINK_KINDS: tuple[LinkKind, ...] = get_args(LinkKind)

#: A cell of a building: (level index, (row, col)).
LevelCell = tuple[int, Cell]


class LevelAction(IntEnum):
    """The moves along a link, numbered after the four of :class:`Action` (so a
    multi-level environment's actions are ``0-5``)."""

    ASCEND = 4
    DESCEND = 5


#: Any action an agent may take: a move on its level, or one along a link.
Move = Action | LevelAction


def is_level_action(action: int) -> bool:
    """Whether ``action`` (an index) moves along a link."""
    return int(action) in (LevelAction.ASCEND, LevelAction.DESCEND)


@dataclass(frozen=True, slots=True)
class Level:
    """One floor of a building: its map, the floor number the building gives it (room
    ids and signs use it) and a name ("Ground floor"; ``""`` when none)."""

    floor: int
    map: GridMap
    name: str = ""

    @property
    def title(self) -> str:
        """``"Floor 2"``, or the level's name when it has one."""
        return self.name or f"Floor {self.floor}"


@dataclass(frozen=True, slots=True)
class Link:
    """Stairs or a lift: one free cell on each level it serves, lowest level first.

    Attributes:
        kind: ``stairs`` or ``lift``.
        cost: Steps it takes to go one floor along it (>= 1).
        cells: ``(level, cell)`` of each level it serves, by level.
    """

    kind: LinkKind
    cost: int
    cells: tuple[LevelCell, ...]

    def __post_init__(self) -> None:
        if self.kind not in LINK_KINDS:
            raise ValueError(f"a link is one of {', '.join(LINK_KINDS)}, got {self.kind!r}")
        if isinstance(self.cost, bool) or not isinstance(self.cost, int) or self.cost < 1:
            raise ValueError(f"a link's cost is a whole number of steps >= 1, got {self.cost!r}")
        if len(self.cells) < 2:
            raise ValueError("a link joins at least two levels")
        levels = [lv for lv, _ in self.cells]
        if levels != sorted(set(levels)):
            raise ValueError("a link has one cell a level, listed from the lowest level up")

    @property
    def levels(self) -> tuple[int, ...]:
        return tuple(lv for lv, _ in self.cells)

    def cell_on(self, level: int) -> Cell | None:
        """The link's cell on ``level``, or ``None`` when it does not serve it."""
        for lv, cell in self.cells:
            if lv == level:
                return cell
        return None

    def next_stop(self, level: int, action: LevelAction) -> LevelCell | None:
        """Where ``action`` from the link's cell on ``level`` arrives (the next level up or
        down that the link serves), or ``None`` at its top or bottom."""
        i = self.levels.index(level)
        j = i + 1 if action == LevelAction.ASCEND else i - 1
        if not 0 <= j < len(self.cells):
            return None
        return self.cells[j]

    def ride_cost(self, a: int, b: int) -> int:
        """Steps from level ``a`` to level ``b`` along the link (``cost`` a level passed)."""
        return self.cost * abs(b - a)


@dataclass(frozen=True, eq=False)
class MultiLevelMap:
    """A building of one or more levels of the same size, joined by links.

    Attributes:
        name: Human-readable name.
        levels: The levels, lowest first, floor numbers strictly increasing.
        links: Stairs and lifts; a cell belongs to at most one.
        defaults: Episode defaults (view, horizon, start cell).
        start_level: The level of ``defaults.start`` (``None``: the lowest).
        meta: Free-form metadata, kept on save.
    """

    name: str
    levels: tuple[Level, ...]
    links: tuple[Link, ...] = ()
    defaults: MapDefaults = field(default_factory=MapDefaults)
    start_level: int | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "levels", tuple(self.levels))
        object.__setattr__(self, "links", tuple(self.links))
        if not self.levels:
            raise ValueError("a building needs at least one level")
        shape = self.levels[0].map.shape
        for i, level in enumerate(self.levels):
            if level.map.shape != shape:
                raise ValueError(f"level {i} (floor {level.floor}) is {level.map.shape[0]} x "
                                 f"{level.map.shape[1]} but level 0 is {shape[0]} x {shape[1]}; "
                                 "every level of a building has the same size")
        floors = [lv.floor for lv in self.levels]
        if any(b <= a for a, b in pairwise(floors)):
            raise ValueError(f"floor numbers must increase from the lowest level up, got {floors}")
        taken: dict[LevelCell, int] = {}
        for i, link in enumerate(self.links):
            for lv, cell in link.cells:
                if not 0 <= lv < len(self.levels):
                    raise ValueError(f"link {i} names level {lv}; the building has "
                                     f"{len(self.levels)}")
                if not self.levels[lv].map.is_free(cell):
                    raise ValueError(f"link {i}'s cell {list(cell)} on floor "
                                     f"{self.levels[lv].floor} is not a free cell")
                if (lv, cell) in taken:
                    raise ValueError(f"cell {list(cell)} on floor {self.levels[lv].floor} is in "
                                     f"links {taken[(lv, cell)]} and {i}; a cell takes one")
                taken[(lv, cell)] = i
        if self.start_level is not None and not 0 <= self.start_level < len(self.levels):
            raise ValueError(f"start level {self.start_level} is not a level of the building")
        start = self.defaults.start
        if start is not None and not self.levels[self.start_level or 0].map.is_free(start):
            raise ValueError(f"start {list(start)} is not a free cell of its level")

    # -- geometry -------------------------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols) of every level."""
        return self.levels[0].map.shape

    @property
    def floors(self) -> tuple[int, ...]:
        """The floor number of each level, lowest first."""
        return tuple(lv.floor for lv in self.levels)

    def level_of_floor(self, floor: int) -> int | None:
        """The level whose floor number is ``floor``, or ``None``."""
        try:
            return self.floors.index(floor)
        except ValueError:
            return None

    def map_of(self, level: int) -> GridMap:
        return self.levels[level].map

    @cached_property
    def free(self) -> NDArray[np.bool_]:
        """(levels, rows, cols): ``True`` on free cells."""
        stack = np.stack([lv.map.free for lv in self.levels])
        stack.setflags(write=False)
        return stack

    @cached_property
    def link_index(self) -> NDArray[np.int32]:
        """(levels, rows, cols): the index of the link on each cell, ``-1`` where none."""
        index = np.full((len(self.levels), *self.shape), -1, dtype=np.int32)
        for i, link in enumerate(self.links):
            for lv, (r, c) in link.cells:
                index[lv, r, c] = i
        index.setflags(write=False)
        return index

    def link_at(self, level: int, cell: Cell) -> Link | None:
        i = int(self.link_index[level, cell[0], cell[1]])
        return self.links[i] if i >= 0 else None

    def move(self, level: int, cell: Cell, action: LevelAction) -> tuple[LevelCell, int] | None:
        """Where ``action`` from ``cell`` on ``level`` arrives and what it costs in steps;
        ``None`` when the cell is on no link or the link goes no further that way."""
        link = self.link_at(level, cell)
        if link is None:
            return None
        stop = link.next_stop(level, action)
        if stop is None:
            return None
        return stop, link.ride_cost(level, stop[0])

    # -- semantics ------------------------------------------------------------------------
    @cached_property
    def rooms(self) -> dict[str, tuple[LevelCell, ...]]:
        """Every room id and the cells that carry it, on every level."""
        out: dict[str, list[LevelCell]] = {}
        for i, level in enumerate(self.levels):
            for room, cells in level.map.rooms.items():
                out.setdefault(room, []).extend((i, cell) for cell in cells)
        return {room: tuple(cells) for room, cells in out.items()}

    def room_levels(self, goal: str) -> list[int]:
        """The levels on which a room matching ``goal`` is."""
        return [i for i, lv in enumerate(self.levels) if lv.map.has_room(goal)]

    def goal_mask(self, goal: str, levels: Sequence[int] | None = None) -> NDArray[np.bool_]:
        """(levels, rows, cols): cells an agent may stand on to have reached ``goal``
        (on ``levels`` only, when given)."""
        out = np.zeros((len(self.levels), *self.shape), dtype=bool)
        for i, level in enumerate(self.levels):
            if levels is None or i in levels:
                out[i] = reach_mask(level.map.free, level.map.room_cells(goal))
        return out

    def has_room(self, goal: str) -> bool:
        return any(lv.map.has_room(goal) for lv in self.levels)

    @cached_property
    def signs(self) -> dict[LevelCell, str]:
        """Every sign's text, keyed by (level, cell)."""
        return {(i, cell): text for i, lv in enumerate(self.levels)
                for cell, text in lv.map.signs.items()}


def as_levels(grid_map: GridMap | MultiLevelMap) -> MultiLevelMap:
    """``grid_map`` as a building: a single floor becomes a building of one level (its
    floor number from ``meta["floor"]``, else 1) with no links."""
    if isinstance(grid_map, MultiLevelMap):
        return grid_map
    floor = grid_map.meta.get("floor", 1)
    floor = floor if isinstance(floor, int) and not isinstance(floor, bool) else 1
    return MultiLevelMap(name=grid_map.name, levels=(Level(floor=floor, map=grid_map),),
                         defaults=grid_map.defaults, meta=grid_map.meta)
