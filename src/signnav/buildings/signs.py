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
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from signnav.text.rooms import bare_id, room_key
from signnav.text.signs import (
    SignStyle,
    compose_clause,
    compose_sign_text,
    format_rooms,
    prefix_rooms,
)
from signnav.vocabulary import DIRECTIONS, STEPS, Direction
from signnav.world.cells import Cell
from signnav.world.grid import reach_mask

__all__ = [
    "RoomDistances",
    "compose_sign",
    "prefix_blocks",
    "shortening_directions",
    "sign_groups",
    "then_heading",
    "write_sign",
]

class RoomDistances:
    """Path length to each room from every cell (``inf`` where unreachable).

    One breadth-first search per room over the free cells (scipy's C implementation),
    started from the free cells that reach the room (see :func:`reach_mask`).
    """

    def __init__(self, free: NDArray[np.bool_], rooms: Mapping[str, Sequence[Cell]]) -> None:
        self.free = free
        self.rooms = rooms
        self._fields: dict[str, NDArray[np.float64]] = {}
        _rows, _cols = free.shape
        index = np.full(free.shape, -1, dtype=np.int64)
        cells = np.flatnonzero(free)
        index.ravel()[cells] = np.arange(len(cells))
        edges = []
        for a, b in ((index[:, :-1], index[:, 1:]), (index[:-1, :], index[1:, :])):
            ok = (a >= 0) & (b >= 0)
            edges.append(np.stack([a[ok], b[ok]]))
        e = np.concatenate(edges, axis=1)
        n = len(cells)
        self._graph = csr_matrix((np.ones(e.shape[1]), (e[0], e[1])), shape=(n, n))
        self._index = index

    def __call__(self, room: str) -> NDArray[np.float64]:
        field = self._fields.get(room)
        if field is None:
            mask = reach_mask(self.free, list(self.rooms[room]))
            src = self._index[mask]
            field = np.full(self.free.shape, np.inf)
            if len(src):
                d = shortest_path(self._graph, directed=False, unweighted=True, indices=src)
                field[self.free] = np.atleast_2d(d).min(axis=0)
            self._fields[room] = field
        return field


def _step(cell: Cell, d: Direction) -> Cell:
    dr, dc = STEPS[d]
    return (cell[0] + dr, cell[1] + dc)


def shortening_directions(field: NDArray[np.float64], cell: Cell) -> list[Direction]:
    """Directions whose first step from ``cell`` shortens the path (per ``field``)."""
    here = field[cell]
    rows, cols = field.shape
    out: list[Direction] = []
    for d in DIRECTIONS:
        r, c = _step(cell, d)
        if 0 <= r < rows and 0 <= c < cols and field[r, c] < here:
            out.append(d)
    return out


def _straight_run(field: NDArray[np.float64], cell: Cell, d: Direction) -> int:
    """How many steps in ``d`` from ``cell`` each shorten the path."""
    rows, cols = field.shape
    n, cur = 0, cell
    while True:
        nxt = _step(cur, d)
        if not (0 <= nxt[0] < rows and 0 <= nxt[1] < cols) or not field[nxt] < field[cur]:
            return n
        n, cur = n + 1, nxt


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
    groups: dict[Direction, list[str]] = {d: [] for d in DIRECTIONS}
    for room in distances.rooms:
        field = distances(room)
        if not np.isfinite(field[cell]) or field[cell] == 0:
            continue
        good = shortening_directions(field, cell)
        if good:
            groups[max(good, key=lambda d: _straight_run(field, cell, d))].append(room)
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
