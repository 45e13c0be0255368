"""Directional signs: writing them truthfully, and reading them back.

A sign is text on a free cell, made of clauses, each a list of rooms and a direction in
the map frame (up = towards row 0)::

    Rooms 607-609, 611-615, 621 to the right; Rooms 631-633, 641, 646 to the left.
    Rooms 1-7 down. Rooms 8-13 up.
    <- 101-115 | 116-130 ->

A range ``a-b`` means every room of the map whose bare id (the part after any ``45-``
prefix) sorts between ``a`` and ``b`` by (number, letter suffix): ``600A-600C`` is 600A,
600B, 600C. Signs name rooms by bare id, as real signs drop the floor prefix.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import shortest_path

from signnav.world.cells import Cell
from signnav.world.grid import reach_mask

__all__ = [
    "DIRECTIONS",
    "Clause",
    "Direction",
    "RoomDistances",
    "SignStyle",
    "bare_id",
    "compose_sign",
    "expand_tokens",
    "format_rooms",
    "parse_sign",
    "room_key",
    "shortening_directions",
]

Direction = Literal["up", "down", "left", "right"]
SignStyle = Literal["words", "short", "arrows"]
DIRECTIONS: dict[Direction, Cell] = {"up": (-1, 0), "down": (1, 0), "left": (0, -1),
                                     "right": (0, 1)}

_ID = re.compile(r"^(?:.*-)?(\d+)([A-Za-z]*)$")
_TOKEN = re.compile(r"(?<![\w-])(\d+[A-Z]?)(?:\s*(?:-|–|to)\s*(\d+[A-Z]?))?(?![\w])")
_DIR_PATTERNS: tuple[tuple[Direction, re.Pattern[str]], ...] = (
    ("left", re.compile(r"\bleft\b|<-|←", re.IGNORECASE)),
    ("right", re.compile(r"\bright\b|->|→", re.IGNORECASE)),
    ("up", re.compile(r"\bup(?:wards?)?\b|\^|↑", re.IGNORECASE)),
    ("down", re.compile(r"\bdown(?:wards?)?\b|(?<![A-Za-z])v(?![A-Za-z])|↓", re.IGNORECASE)),
)
_CLAUSE_SPLIT = re.compile(r"[;.|\n]")


@dataclass(frozen=True, slots=True)
class Clause:
    """One clause of a sign: room tokens (ids or ``(first, last)`` ranges) and a direction."""

    tokens: tuple[str | tuple[str, str], ...]
    direction: Direction


def bare_id(room: str) -> str:
    """The room id without a floor/building prefix: ``45-621`` -> ``621``."""
    return room.rsplit("-", 1)[-1].strip().upper()


def room_key(room: str) -> tuple[int, str]:
    """Sort key of a room id: (number, suffix) of its bare id; non-numeric ids sort last."""
    m = _ID.match(room.strip())
    if not m:
        return (1 << 30, room)
    return (int(m.group(1)), m.group(2).upper())


def parse_sign(text: str) -> list[Clause]:
    """The clauses of a sign that give a direction for some rooms (others are skipped)."""
    clauses = []
    for part in _CLAUSE_SPLIT.split(text):
        found = [(m.start(), d) for d, pat in _DIR_PATTERNS for m in pat.finditer(part)]
        if not found:
            continue
        direction = min(found)[1]
        tokens: list[str | tuple[str, str]] = []
        for m in _TOKEN.finditer(part):
            tokens.append((m.group(1), m.group(2)) if m.group(2) else m.group(1))
        if tokens:
            clauses.append(Clause(tuple(tokens), direction))
    return clauses


def expand_tokens(tokens: Iterable[str | tuple[str, str]], rooms: Iterable[str]) -> list[str]:
    """The map room ids the tokens name (ranges by :func:`room_key` of bare ids)."""
    rooms = list(rooms)
    out: list[str] = []
    for tok in tokens:
        if isinstance(tok, tuple):
            lo, hi = room_key(tok[0]), room_key(tok[1])
            out += [r for r in rooms if lo <= room_key(bare_id(r)) <= hi]
        else:
            out += [r for r in rooms if bare_id(r) == tok.upper()]
    return out


def format_rooms(group: Sequence[str], all_rooms: Sequence[str], *, min_run: int = 3) -> str:
    """``group`` as a compact list: runs of ``min_run`` or more rooms that are consecutive
    among ``all_rooms`` (in :func:`room_key` order) and of one family (a hundred block, or
    one suite) become ranges."""
    order = sorted({bare_id(r) for r in all_rooms}, key=room_key)
    members = {bare_id(r) for r in group}
    parts: list[str] = []
    run: list[str] = []

    def flush() -> None:
        if len(run) >= min_run:
            parts.append(f"{run[0]}-{run[-1]}")
        else:
            parts.extend(run)
        run.clear()

    for rid in order:
        if rid not in members:
            flush()
            continue
        if run and _family(run[-1]) != _family(rid):
            flush()
        run.append(rid)
    flush()
    return ", ".join(parts)


def _family(room: str) -> tuple[int, str]:
    """Ranges stay within a family: plain numbers of one hundred, or one suite's letters."""
    number, suffix = room_key(room)
    return (number, "suite") if suffix else (number // 100, "")


_WORDS: dict[Direction, str] = {"up": "upwards", "down": "downwards", "left": "to the left",
                                "right": "to the right"}


def _clause_text(rooms: str, d: Direction, style: SignStyle) -> str:
    noun = "Rooms" if "," in rooms or "-" in rooms else "Room"
    if style == "words":
        return f"{noun} {rooms} {_WORDS[d]}"
    if style == "short":
        return f"{noun} {rooms} {d}."
    return {"left": f"<- {rooms}", "right": f"{rooms} ->", "up": f"^ {rooms}",
            "down": f"v {rooms}"}[d]


class RoomDistances:
    """Path length to each room from every cell (``inf`` where unreachable).

    One breadth-first search per room over the free cells (scipy's C implementation),
    started from the free cells that reach the room (see :func:`reach_mask`).
    """

    def __init__(self, free: NDArray[np.bool_], rooms: Mapping[str, Sequence[Cell]]) -> None:
        self.free = free
        self._rooms = rooms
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
            mask = reach_mask(self.free, list(self._rooms[room]))
            src = self._index[mask]
            field = np.full(self.free.shape, np.inf)
            if len(src):
                d = shortest_path(self._graph, directed=False, unweighted=True, indices=src)
                field[self.free] = np.atleast_2d(d).min(axis=0)
            self._fields[room] = field
        return field


def _step(cell: Cell, d: Direction) -> Cell:
    dr, dc = DIRECTIONS[d]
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
    """A truthful sign at ``cell`` naming every reachable room not already here.

    Each room goes under the shortening direction that keeps shortening the path for
    the most steps in a straight line (the corridor to take, not a step across a lobby).
    """
    groups: dict[Direction, list[str]] = {d: [] for d in DIRECTIONS}
    rooms = list(distances._rooms)
    for room in rooms:
        field = distances(room)
        if not np.isfinite(field[cell]) or field[cell] == 0:
            continue
        good = shortening_directions(field, cell)
        if good:
            groups[max(good, key=lambda d: _straight_run(field, cell, d))].append(room)
    clauses = [_clause_text(format_rooms(g, rooms), d, style)
               for d, g in sorted(groups.items(), key=lambda kv: min(
                   (room_key(bare_id(r)) for r in kv[1]), default=(1 << 31, "")))
               if g]
    if not clauses:
        return None
    joiner = {"words": "; ", "short": " ", "arrows": " | "}[style]
    body = joiner.join(clauses) + ("." if style == "words" else "")
    return f"{header} {body}".strip() if header else body
