"""Directional signs: writing them truthfully at a cell of a building.

A sign is text on a free cell, made of clauses, each a list of rooms and a direction in
the map frame (up = towards row 0)::

    Rooms 607-609, 611-615, 621 to the right; Rooms 631-633, 641, 646 to the left.
    Rooms 1-7 down. Rooms 8-13 up.
    <- 101-115 | 116-130 ->

The words, ranges and styles are the text layer's (:mod:`signnav.text.signs`), which
also reads them back; this module decides what a sign at a cell truthfully says.
Signs name rooms by bare id, as real signs drop the floor prefix.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from signnav.planning.bfs import Waves
from signnav.text.rooms import bare_id, room_key
from signnav.text.signs import (
    SignStyle,
    compose_clause,
    compose_sign_text,
    format_rooms,
    prefix_rooms,
)
from signnav.vocabulary import DIRECTIONS, OPPOSITE, STEPS, Direction
from signnav.world.cells import Cell
from signnav.world.grid import reach_groups

__all__ = [
    "RoomDistances",
    "SignSite",
    "compose_sign",
    "prefix_blocks",
    "sign_facing",
    "sign_groups",
    "then_heading",
    "write_sign",
]

class RoomDistances:
    """Path lengths to the rooms of a building, read at the cells where signs stand.

    A sign needs, for each room, the path length from its own cell, which first steps
    shorten the path, and how far each of them keeps shortening it in a straight line.
    All of that comes from one breadth-first search from the sign's cell
    (:class:`SignSite`), so the cost is (sign cells) x (the grid), not (rooms) x (the
    grid): a campus has thousands of rooms and a few dozen signs.
    """

    def __init__(self, free: NDArray[np.bool_], rooms: Mapping[str, Sequence[Cell]]) -> None:
        self.free = free
        self.rooms = rooms
        self._slot = {room: i for i, room in enumerate(rooms)}
        reach, self._bounds = reach_groups(free, [rooms[r] for r in rooms])
        cols = free.shape[1]
        #: The cells that reach each room, as flat indices of the grid padded with one
        #: cell all round (what :class:`~signnav.planning.bfs.Waves` indexes).
        self._reach = (reach // cols + 1) * (cols + 2) + reach % cols + 1
        self._sites: dict[Cell, SignSite] = {}

    def at(self, cell: Cell) -> SignSite:
        """What a sign at ``cell`` needs to know of every room (searched once a cell)."""
        site = self._sites.get(cell)
        if site is None:
            site = self._sites[cell] = SignSite(self, cell)
        return site


class SignSite:
    """Every room's path length from one cell, and the straight runs toward it.

    A first step ``d`` from the cell shortens the path to a room, and keeps shortening
    it for ``k`` steps in a straight line, exactly when the ``k``-th cell along ``d`` lies
    on a shortest path from the cell to one of the room's nearest cells. The cells whose
    shortest paths from the cell can pass the ``k``-th cell along ``d`` are that cell's
    descendants in the breadth-first search, and those sets shrink as ``k`` grows; so one
    pass over the search's waves gives every cell the longest straight run along each
    direction that a shortest path to it can start with, and a room's run is the longest
    over its nearest cells.
    """

    def __init__(self, distances: RoomDistances, cell: Cell) -> None:
        free = distances.free
        rows, cols = free.shape
        waves = Waves(free, [cell])
        lines: list[list[int]] = []  # the free straight line from the cell, each way
        for d in DIRECTIONS:
            dr, dc = STEPS[d]
            line: list[int] = []
            r, c = cell[0] + dr, cell[1] + dc
            while 0 <= r < rows and 0 <= c < cols and free[r, c]:
                line.append(waves.flat((r, c)))
                r, c = r + dr, c + dc
            lines.append(line)
        # runs[j, i]: the longest straight run along the j-th direction that a shortest
        # path from the cell to (padded flat) cell i starts with; 0 for none.
        runs = np.zeros((len(DIRECTIONS), waves.dist.size),
                        dtype=np.uint16 if max(rows, cols) < 2**16 else np.int32)
        dist = waves.dist
        for k, front in waves:
            if k == 0:
                continue
            nbrs = front[:, None] + waves.offsets  # (cells, 4)
            got = runs[:, nbrs]  # (directions, cells, neighbours)
            got[:, dist[nbrs] != k - 1] = 0  # only the wave before leads here
            runs[:, front] = got.max(axis=2)
            for j, line in enumerate(lines):
                if k <= len(line):
                    runs[j, line[k - 1]] = k
        self.cell = cell
        self._slot = distances._slot
        bounds, reach = distances._bounds, distances._reach
        d_reach = dist[reach].astype(np.float64)
        d_reach[d_reach < 0] = np.inf
        n = len(bounds) - 1
        self._dist = np.full(n, np.inf)
        self._runs = np.zeros((len(DIRECTIONS), n), dtype=np.int64)
        has = bounds[1:] > bounds[:-1]
        if has.any():
            starts = bounds[:-1][has]
            self._dist[has] = np.minimum.reduceat(d_reach, starts)
            nearest = d_reach == np.repeat(self._dist, bounds[1:] - bounds[:-1])
            for j in range(len(DIRECTIONS)):
                run = np.where(nearest, runs[j, reach], 0).astype(np.int64)
                self._runs[j, has] = np.maximum.reduceat(run, starts)

    def distance(self, room: str) -> float:
        """The path length from the cell to ``room`` (``inf`` where it cannot be reached)."""
        return float(self._dist[self._slot[room]])

    def runs(self, room: str) -> dict[Direction, int]:
        """For each direction whose first step shortens the path to ``room``, how many
        steps along it in a straight line each shorten it (in the order of
        :data:`DIRECTIONS`)."""
        i = self._slot[room]
        return {d: int(self._runs[j, i]) for j, d in enumerate(DIRECTIONS)
                if self._runs[j, i] > 0}

    def shortening(self, room: str) -> list[Direction]:
        """Directions whose first step from the cell shortens the path to ``room``."""
        return list(self.runs(room))


def _step(cell: Cell, d: Direction) -> Cell:
    dr, dc = STEPS[d]
    return (cell[0] + dr, cell[1] + dc)


def _free_run(free: NDArray[np.bool_], cell: Cell, d: Direction) -> int:
    """How many free cells run from ``cell`` (not counted) in ``d``."""
    rows, cols = free.shape
    n, (r, c) = 0, _step(cell, d)
    while 0 <= r < rows and 0 <= c < cols and free[r, c]:
        n, (r, c) = n + 1, _step((r, c), d)
    return n


def sign_facing(free: NDArray[np.bool_], from_lobby: NDArray[np.int32], cell: Cell
                ) -> Direction:
    """The way a reader coming from the lobby faces at the sign on ``cell``: the last
    step of a shortest path from the lobby (of several, the one along the longest
    corridor behind the reader). At the lobby itself (distance 0), the way along its
    longest corridor out. ``from_lobby``: breadth-first distances from the lobby (-1
    where unreachable)."""
    here = int(from_lobby[cell])
    rows, cols = free.shape
    arrivals = []
    if here > 0:
        for d in DIRECTIONS:
            back = _step(cell, OPPOSITE[d])
            if 0 <= back[0] < rows and 0 <= back[1] < cols and from_lobby[back] == here - 1:
                arrivals.append(d)
    if arrivals:
        return max(arrivals, key=lambda d: _free_run(free, cell, OPPOSITE[d]))
    return max(DIRECTIONS, key=lambda d: _free_run(free, cell, d))


def compose_sign(distances: RoomDistances, cell: Cell, *, style: SignStyle,
                 header: str = "") -> str | None:
    """A truthful sign at ``cell`` naming every reachable room not already here (see
    :func:`sign_groups`), written by :func:`write_sign`; style ``compound`` adds each
    group's :func:`then_heading`."""
    groups = sign_groups(distances, cell)
    thens = {d: then_heading(distances, cell, g, d) for d, g in groups.items() if g} \
        if style == "compound" else None
    return write_sign(groups, list(distances.rooms), style, thens=thens, header=header)


def sign_groups(distances: RoomDistances, cell: Cell) -> dict[Direction, list[str]]:
    """The rooms a sign at ``cell`` sends each way.

    Each reachable room not already here goes under the shortening direction that keeps
    shortening the path for the most steps in a straight line (the corridor to take,
    not a step across a lobby).
    """
    site = distances.at(cell)
    groups: dict[Direction, list[str]] = {d: [] for d in DIRECTIONS}
    for room in distances.rooms:
        here = site.distance(room)
        if not np.isfinite(here) or here == 0:
            continue
        runs = site.runs(room)
        if runs:
            groups[max(runs, key=runs.__getitem__)].append(room)
    return groups


def write_sign(groups: Mapping[Direction, Sequence[str]], all_rooms: Sequence[str],
               style: SignStyle, *, thens: Mapping[Direction, Direction | None] | None = None,
               header: str = "") -> str | None:
    """The text of a sign sending each group of rooms its way, groups in numbering order
    (``None`` when every group is empty). ``all_rooms`` are the map's, for ranges and
    prefixes: style ``prefix`` names a leading-digit block whose rooms all go one way as
    "Rooms that start with 6" (see :func:`prefix_blocks`); ``thens`` gives style
    ``compound`` the heading across each direction."""
    ordered = sorted(((d, g) for d, g in groups.items() if g),
                     key=lambda kv: min(room_key(bare_id(r)) for r in kv[1]))
    clauses: list[str] = []
    for d, group in ordered:
        rest = list(group)
        if style == "prefix":
            blocks, rest = prefix_blocks(group, all_rooms)
            clauses += [compose_clause(prefix_rooms(b), d, style) for b in blocks]
            if not rest:
                continue
        then = thens.get(d) if thens is not None and style == "compound" else None
        clauses.append(compose_clause(format_rooms(rest, all_rooms), d, style, then=then))
    if not clauses:
        return None
    return compose_sign_text(clauses, style, header=header)


def prefix_blocks(group: Sequence[str], all_rooms: Sequence[str]) -> tuple[list[str], list[str]]:
    """The leading digits whose rooms (two or more, among ``all_rooms``) all lie in
    ``group``, and the rooms of ``group`` left over."""
    members = set(group)
    blocks: list[str] = []
    for digit in sorted({bare_id(r)[0] for r in group if bare_id(r)[:1].isdigit()}):
        block = [r for r in all_rooms if bare_id(r).startswith(digit)]
        if len(block) >= 2 and members.issuperset(block):
            blocks.append(digit)
    rest = [r for r in group if bare_id(r)[:1] not in blocks]
    return blocks, rest


def then_heading(distances: RoomDistances, cell: Cell, group: Sequence[str],
                 direction: Direction) -> Direction | None:
    """The direction across ``direction`` in which every room of ``group`` lies from
    ``cell`` (by the mean of its labelled cells), or ``None`` when some lie level with
    the sign or on the other side."""
    axis = 1 if direction in ("up", "down") else 0
    offsets = np.array([np.mean([c[axis] for c in distances.rooms[r]]) - cell[axis]
                        for r in group])
    if len(offsets) and (offsets > 0).all():
        return "right" if axis == 1 else "down"
    if len(offsets) and (offsets < 0).all():
        return "left" if axis == 1 else "up"
    return None
