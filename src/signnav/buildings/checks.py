"""The checks every generated (or imported) building passes.

* every labelled room is reachable from the start (the lobby);
* (:func:`check_floor`, reported by ``signnav map check``) no free floor that neither
  the start reaches nor a door opens onto, every room on a door, every door a room's;
* every sign tells the truth: each direction it gives for a room is a first step that
  shortens the path to that room, a clause's ``then`` heading is the side of the sign
  the room lies on, and every room it names exists.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.signs import RoomDistances
from signnav.errors import GoalError, SignnavError
from signnav.planning.bfs import bfs_distances
from signnav.planning.levels import level_distances
from signnav.text.goals import extract_goal
from signnav.text.rooms import room_matches
from signnav.text.signs import SignClause, read_sign, rooms_named
from signnav.vocabulary import STEPS
from signnav.world.cells import Cell, CellKind
from signnav.world.grid import GridMap, reach_groups, reach_mask
from signnav.world.levels import LevelCell, MultiLevelMap

__all__ = ["BuildingCheckError", "FloorReport", "LevelsReport", "check_building", "check_floor",
           "check_levels", "check_reachable", "check_signs", "room_floors", "unnameable_rooms"]


class BuildingCheckError(SignnavError, ValueError):
    """A building failed its reachability or truthful-sign checks."""


def check_reachable(grid_map: GridMap, start: Cell | None = None) -> list[str]:
    """Problems with reachability from ``start`` (default the map's start)."""
    start = start if start is not None else grid_map.defaults.start
    if start is None:
        return ["the map has no start cell to check reachability from"]
    if not grid_map.is_free(start):
        return [f"start {list(start)} is not a free cell"]
    reached = bfs_distances(grid_map.free, [start]) >= 0
    problems = []
    rooms = grid_map.rooms
    reach, bounds = reach_groups(grid_map.free, list(rooms.values()))
    hit = np.zeros(len(reach) + 1, dtype=np.int64)
    np.cumsum(reached.ravel()[reach], out=hit[1:])
    for (room, cells), lo, hi in zip(rooms.items(), bounds[:-1], bounds[1:], strict=True):
        if hit[hi] == hit[lo]:  # no cell that reaches the room is reached
            problems.append(f"room {room} at {list(cells[0])} cannot be reached from {list(start)}")
    for cell in grid_map.signs:
        if not reached[cell]:
            problems.append(f"sign at {list(cell)} cannot be reached from {list(start)}")
    return problems


def check_signs(grid_map: GridMap, distances: RoomDistances | None = None) -> list[str]:
    """Problems with the signs: unreadable, naming missing rooms, or pointing wrongly.

    The deliberately stale signs a map lists in ``meta["misleading_signs"]`` must parse
    and name existing rooms, and must point wrongly for at least one room.
    """
    misleading = {(int(r), int(c)) for r, c in grid_map.meta.get("misleading_signs", [])}
    problems = []
    rooms = grid_map.rooms
    distances = distances or RoomDistances(grid_map.free, rooms)
    for cell, text in grid_map.signs.items():
        where = f"sign at {list(cell)}"
        if not grid_map.is_free(cell):
            problems.append(f"{where} is on an occupied cell; put signs on free cells")
            continue
        clauses = [c for c in read_sign(text, grid_map.labels[cell].facing) if c.rooms]
        if not any(c.ways for c in clauses):
            problems.append(f"{where} gives no direction: {text!r}")
            continue
        wrong = []
        for cl in clauses:
            listed = rooms_named(cl, rooms)
            if not listed:
                problems.append(f"{where} names rooms the map lacks: "
                                f"{', '.join(spec.text for spec in cl.rooms)}")
            if cl.direction is None:
                continue  # an unsure reading is not a claim to check
            site = distances.at(cell)
            for room in listed:
                good = site.shortening(room)
                if cl.direction not in good:
                    wrong.append(f"{where} sends room {room} {cl.direction}, which does "
                                 f"not shorten the path ({site.distance(room):g} steps from "
                                 "here)")
                if not _lies(cl, cell, rooms[room]):
                    wrong.append(f"{where} says room {room} lies {cl.then}, which it "
                                 f"does not")
        if cell not in misleading:
            problems += wrong
        elif not wrong:
            problems.append(f"{where} is listed as misleading but is right for every room")
    return problems


def _lies(clause: SignClause, sign: Cell, cells: Sequence[Cell]) -> bool:
    """Whether a room at ``cells`` lies on the ``then`` side of the sign (if any)."""
    if clause.then is None:
        return True
    axis = 0 if clause.then in ("up", "down") else 1
    offset = float(np.mean([c[axis] for c in cells])) - sign[axis]
    return offset < 0 if clause.then in ("up", "left") else offset > 0


def unnameable_rooms(grid_map: GridMap) -> list[str]:
    """Warnings for the room ids no command can name: ``Go to room ID`` does not read
    back as an id that matches it (an id without a number, "Lobby", or one outside the
    room-id grammar of :mod:`signnav.text.rooms`), so the room can never be a goal."""
    out = []
    for room, cells in grid_map.rooms.items():
        command = f"Go to room {room}"
        try:
            read = extract_goal(command)
        except GoalError:
            read = None
        if read is None or not room_matches(room, read):
            as_read = f"reads as {read!r}" if read is not None else "names no room id"
            out.append(f"room id {room!r} at {list(cells[0])} cannot be a goal: "
                       f"{command!r} {as_read}; write it as a number with an optional "
                       "block, floor and suite (e.g. 1A-105, 2.14, 600A)")
    return out


def check_building(grid_map: GridMap, distances: RoomDistances | None = None) -> None:
    """Raise :class:`BuildingCheckError` listing every problem, if there are any.

    ``distances``: the map's room distances when the caller has them already (the
    generator does: it wrote the signs with them)."""
    problems = check_reachable(grid_map) + check_signs(grid_map, distances)
    if problems:
        more = f" (and {len(problems) - 5} more)" if len(problems) > 5 else ""
        raise BuildingCheckError(f"map {grid_map.name!r} fails its checks: "
                                 + "; ".join(problems[:5]) + more)


_CROSS = ndimage.generate_binary_structure(2, 1)


def room_floors(grid_map: GridMap, start: Cell | None = None) -> NDArray[np.int32]:
    """Each cell's room floor: ``k`` (1-based, in the order of ``grid_map.rooms``) on the
    free cells the start does not reach that a door of room ``k`` opens onto (the room
    behind its door), 0 elsewhere."""
    start = start if start is not None else grid_map.defaults.start
    free = grid_map.free
    reached = bfs_distances(free, [start]) >= 0 if start is not None and free[start] \
        else np.zeros(free.shape, dtype=bool)
    parts, n = ndimage.label(free & ~reached, _CROSS)
    owner = np.zeros(n + 1, dtype=np.int32)  # the room of each floor part; 0: none
    rows, cols = free.shape
    for k, cells in enumerate(grid_map.rooms.values(), start=1):
        for r, c in cells:
            if grid_map.kinds[r, c] != CellKind.DOOR:
                continue
            for dr, dc in STEPS.values():
                rr, cc = r + dr, c + dc
                if 0 <= rr < rows and 0 <= cc < cols and parts[rr, cc] > 0 and \
                        not owner[parts[rr, cc]]:
                    owner[parts[rr, cc]] = k  # the first room whose door opens onto it
    result: NDArray[np.int32] = owner[parts]
    return result


@dataclass(frozen=True, slots=True)
class FloorReport:
    """What :func:`check_floor` found: free cells nobody reaches (not the start, not
    through a door), rooms whose id is on no door, doors that carry no room id."""

    unreachable: int
    rooms_without_door: tuple[str, ...]
    doors_without_room: tuple[Cell, ...]

    def problems(self) -> list[str]:
        out = []
        if self.unreachable:
            out.append(f"{self.unreachable} free cells cannot be reached from the start nor "
                       "through a door (make them wall, or open a way in)")
        if self.rooms_without_door:
            shown = ", ".join(self.rooms_without_door[:8])
            more = f" (and {len(self.rooms_without_door) - 8} more)" \
                if len(self.rooms_without_door) > 8 else ""
            out.append(f"{len(self.rooms_without_door)} rooms have no door cell: "
                       f"{shown}{more}")
        if self.doors_without_room:
            shown = ", ".join(str(list(c)) for c in self.doors_without_room[:8])
            more = f" (and {len(self.doors_without_room) - 8} more)" \
                if len(self.doors_without_room) > 8 else ""
            out.append(f"{len(self.doors_without_room)} doors carry no room id: "
                       f"{shown}{more}")
        return out


def check_floor(grid_map: GridMap, start: Cell | None = None, *,
                reached: NDArray[np.bool_] | None = None) -> FloorReport:
    """Unreachable free floor, rooms without a door and doors without a room.

    ``reached`` (the cells some way from the start reaches: on a level of a building,
    through stairs and lifts) replaces the search from ``start``."""
    start = start if start is not None else grid_map.defaults.start
    free = grid_map.free
    door = grid_map.kinds == CellKind.DOOR
    if reached is None and start is not None and free[start]:
        reached = bfs_distances(free, [start]) >= 0
    if reached is None:
        unreachable = 0  # check_reachable says what is wrong with the start
    else:
        parts, _n = ndimage.label(free & ~reached, _CROSS)
        behind = np.unique(parts[ndimage.binary_dilation(door, _CROSS) & (parts > 0)])
        unreachable = int(((parts > 0) & ~np.isin(parts, behind)).sum())
    labelled = {c for cells in grid_map.rooms.values() for c in cells}
    no_door = tuple(room for room, cells in grid_map.rooms.items()
                    if not any(door[c] for c in cells))
    no_room = tuple((int(r), int(c)) for r, c in np.argwhere(door)
                    if (int(r), int(c)) not in labelled)
    return FloorReport(unreachable, no_door, no_room)


@dataclass(frozen=True, slots=True)
class LevelsReport:
    """What :func:`check_levels` found on a building of levels: each level's
    :class:`FloorReport` (reachability through stairs and lifts from the start), the
    rooms and the link cells no way from the start reaches."""

    floors: tuple[int, ...]
    levels: tuple[FloorReport, ...]
    rooms_unreached: tuple[str, ...]
    links_unreached: tuple[tuple[int, Cell], ...]

    def problems(self) -> list[str]:
        out = []
        for floor, report in zip(self.floors, self.levels, strict=True):
            out += [f"floor {floor}: {p}" for p in report.problems()]
        if self.rooms_unreached:
            shown = ", ".join(self.rooms_unreached[:8])
            more = f" (and {len(self.rooms_unreached) - 8} more)" \
                if len(self.rooms_unreached) > 8 else ""
            out.append(f"{len(self.rooms_unreached)} rooms cannot be reached from the start by "
                       f"any stairs or lift: {shown}{more}")
        for floor, cell in self.links_unreached:
            out.append(f"the link cell {list(cell)} on floor {floor} cannot be reached from "
                       "the start")
        return out


def check_levels(building: MultiLevelMap, start: LevelCell | None = None) -> LevelsReport:
    """Per level, :func:`check_floor` with reachability across links from ``start``
    (default the map's start); rooms and link cells nothing reaches."""
    if start is None and building.defaults.start is not None:
        start = (building.start_level or 0, building.defaults.start)
    if start is None:
        reached = None
    else:
        reached = level_distances(building.free, building.links, [start]) >= 0
    reports = tuple(check_floor(lv.map, reached=None if reached is None else reached[i])
                    for i, lv in enumerate(building.levels))
    rooms: tuple[str, ...] = ()
    links: tuple[tuple[int, Cell], ...] = ()
    if reached is not None:
        rooms = tuple(room for room, cells in building.rooms.items()
                      if not any((reach_mask(building.free[lv], [c]) & reached[lv]).any()
                                 for lv, c in cells))
        links = tuple((building.floors[lv], cell) for link in building.links
                      for lv, cell in link.cells if not reached[lv][cell])
    return LevelsReport(building.floors, reports, rooms, links)
