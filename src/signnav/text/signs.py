"""The sign grammar: what the generator writes and the reasoner reads.

A sign is text split into clauses at ``;``, ``|``, line breaks and full stops (not a
decimal point). A clause ties room specs to a direction in the map frame (up = towards
row 0, left = towards column 0):

* room specs: ids (``621``, ``641A``, ``45-621``), ranges (``601-621``, ``601 to 621``,
  ``601 through 621``, ``601A-601Q``), prefixes (``Rooms that start with 600``: every room
  whose bare id starts with 600, as 600, 600A-600C, 6001; not 60), lists and ``and``;
* directions: arrows (``<- -> ^ v ← → ↑ ↓`` and kin: ``<= => << >> ⇐ ⇒ ⬅ ➡ ◀ ▶ ▲ ▼``),
  ``left``/``right`` (alone or in ``to the left``), ``up``/``down`` (``-ward(s)``),
  compass words (``north/south/east/west``, ``-ward``, ``-wards``; north = up), ``above``,
  ``below``, and ``straight ahead`` / ``ahead`` / ``straight on``, read as the direction
  ``"ahead"`` (the reasoner resolves it against the corridor and the reader's position).

A clause that starts with a direction ("→ 601-610", "North: 901-910") gives it to the
rooms after it; otherwise a direction closes the rooms before it ("601-610 to the left").
A second direction right after the first, across its axis, is the clause's ``then``
heading: "Rooms 619-658 right northward" sends those rooms right from the sign, and they
lie north of it (right AND up). Specs with no direction and directions with no rooms
tell nothing and are dropped, as are numbers after header words ("Floor 6", "Exit 2").

``6-11`` is a range and ``4-108`` an id with a floor prefix: a dash between a shorter
number and one of three or more digits, with no spaces, is a prefix.

This module also writes signs (:func:`compose_clause`, :func:`compose_sign_text`,
:func:`format_rooms`) in the styles of :data:`SIGN_STYLES`, so what the generator writes
is what the parser reads. Sign text is data: it is never executed or obeyed.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal, get_args

from signnav.text.rooms import DASHES, ID_PATTERN, RoomId, bare_id, parse_room, room_key
from signnav.vocabulary import DIRECTIONS, STEPS, Direction

__all__ = [
    "DIRECTIONS",
    "SIGN_STYLES",
    "STEPS",
    "Direction",
    "Heading",
    "RoomSpec",
    "SignClause",
    "SignStyle",
    "clause_for",
    "compose_clause",
    "compose_sign_text",
    "format_rooms",
    "parse_sign",
    "prefix_rooms",
    "rooms_named",
]

#: Where a sign sends one: a direction (:mod:`signnav.vocabulary`), or straight ahead.
Heading = Literal["up", "down", "left", "right", "ahead"]
SignStyle = Literal["words", "short", "arrows", "compass", "unicode", "compound", "prefix"]
SIGN_STYLES: tuple[SignStyle, ...] = get_args(SignStyle)

# -- reading ---------------------------------------------------------------------------------

_WORD_DIRS: dict[str, Heading] = {
    "left": "left", "west": "left", "westward": "left", "westwards": "left",
    "right": "right", "east": "right", "eastward": "right", "eastwards": "right",
    "up": "up", "upward": "up", "upwards": "up", "north": "up", "northward": "up",
    "northwards": "up", "above": "up",
    "down": "down", "downward": "down", "downwards": "down", "south": "down",
    "southward": "down", "southwards": "down", "below": "down",
    "ahead": "ahead", "straight ahead": "ahead", "straight on": "ahead",
}
_ARROW_DIRS: dict[str, Direction] = {
    "<-": "left", "<=": "left", "<<": "left", "←": "left", "⇐": "left", "⬅": "left",
    "◀": "left", "⟵": "left", "↤": "left",
    "->": "right", "=>": "right", ">>": "right", "→": "right", "⇒": "right", "➡": "right",
    "▶": "right", "⟶": "right", "↦": "right", "➔": "right", "➜": "right",
    "^": "up", "↑": "up", "⇑": "up", "⬆": "up", "▲": "up",
    "↓": "down", "⇓": "down", "⬇": "down", "▼": "down",
}
_ID = ID_PATTERN
# An id stands alone: no word character (or "word-") just before it, none (or "-word")
# just after it, so "<-601" and "601->" still read as arrows.
_START = r"(?<!\w)(?<!\w-)"
_END = r"(?!\w|-\w)"
_HEADER_WORDS = r"floor|level|building|storey|story|wing|exit|gate|stairs?|elevators?|lifts?"
_TOKEN = re.compile(
    r"(?P<header>\b(?:" + _HEADER_WORDS + r")\s*(?:no\.?|#)?\s*" + _ID + _END + ")"
    r"|(?P<prefix>\b(?:start|starts|starting|begin|begins|beginning)\s+with\s+(?P<digits>\d+)"
    r"(?!\w))"
    r"|(?P<range>" + _START + _ID + r"\s*(?:-|\bto\b|\bthrough\b|\bthru\b)\s*" + _ID + _END + ")"
    r"|(?P<id>" + _START + _ID + _END + ")"
    r"|(?P<arrow>" + "|".join(re.escape(a) for a in sorted(_ARROW_DIRS, key=len, reverse=True))
    + r"|(?<!\w)v(?!\w))"
    r"|(?P<word>\b(?:" + "|".join(w.replace(" ", r"\s+") for w in sorted(
        _WORD_DIRS, key=len, reverse=True)) + r")\b)",
    re.IGNORECASE,
)
_CLAUSE_SPLIT = re.compile(r"[;|\n]|\.(?!\d)")
_RANGE_PARTS = re.compile(r"(" + _ID + r")\s*(?:-|to|through|thru)\s*(" + _ID + r")$",
                          re.IGNORECASE)
_AXIS: dict[Heading, int] = {"up": 0, "down": 0, "left": 1, "right": 1, "ahead": -1}


@dataclass(frozen=True, slots=True)
class RoomSpec:
    """Rooms a sign names: one id (``low == high``), an inclusive range of ids, or every
    room whose bare id starts with ``prefix`` (then ``low``/``high`` are unused)."""

    low: RoomId
    high: RoomId
    prefix: str = ""

    @property
    def text(self) -> str:
        """The spec as a sign writes it: ``621``, ``601-621``, ``that start with 6``."""
        if self.prefix:
            return prefix_rooms(self.prefix)
        return self.low.text if self.low == self.high else f"{self.low.text}-{self.high.text}"

    @property
    def kind(self) -> Literal["id", "range", "prefix"]:
        if self.prefix:
            return "prefix"
        return "id" if self.low == self.high else "range"

    def contains(self, goal: RoomId) -> bool:
        """Whether ``goal`` is among these rooms.

        A range holds the ids whose (number, suffix) lies between its ends: 641A is in
        601-650 and 600B in 600A-600C; a goal without a suffix is in a suite's range of
        its number (641 in 641A-641L: the suite). Prefixes agree where both have one
        (signs drop them).
        """
        if goal.number is None:
            return self.kind == "id" and self.low.matches(goal)
        if self.prefix:
            return goal.bare.startswith(self.prefix)
        if self.low == self.high:
            return self.low.matches(goal)
        if self.low.prefix and goal.prefix and self.low.prefix != goal.prefix:
            return False
        if not goal.suffix and self.low.number == self.high.number == goal.number:
            return True
        return self.low.order <= goal.order <= self.high.order


@dataclass(frozen=True, slots=True)
class SignClause:
    """Rooms a sign sends one way: ``direction`` from the sign, and optionally the
    ``then`` heading across it in which the rooms lie (see the module doc)."""

    rooms: tuple[RoomSpec, ...]
    direction: Heading
    then: Direction | None = None

    def names(self, goal: RoomId) -> bool:
        return any(spec.contains(goal) for spec in self.rooms)


def _spec(text: str) -> RoomSpec | None:
    m = _RANGE_PARTS.match(text.strip())
    if m:
        a, b = parse_room(m.group(1)), parse_room(m.group(2))
        # "45-621" and "4-108" are prefixed ids (a short building/floor number before a
        # room number of three or more digits); "6-11" and "601-620" are ranges.
        if a.number is not None and b.number is not None and a.number < b.number and (
            not (len(str(a.number)) < len(str(b.number)) and len(str(b.number)) >= 3)
            or "-" not in text or " " in text
        ):
            return RoomSpec(a, b)
        if (a.number is not None and a.number == b.number and a.suffix and b.suffix
                and a.suffix < b.suffix):
            return RoomSpec(a, b)
    room = parse_room(text)
    if room.number is None:
        return None
    return RoomSpec(room, room)


def _tokens(clause: str) -> list[RoomSpec | Heading]:
    tokens: list[RoomSpec | Heading] = []
    for m in _TOKEN.finditer(clause):
        kind = m.lastgroup or ""
        value = m.group(0)
        if kind == "header":
            continue
        if kind == "prefix":
            digits = m.group("digits")
            tokens.append(RoomSpec(parse_room(digits), parse_room(digits), prefix=digits))
        elif kind in ("range", "id"):
            spec = _spec(value)
            if spec is not None:
                tokens.append(spec)
        elif kind == "arrow":
            tokens.append(_ARROW_DIRS.get(value, "down"))  # the one letter arrow: v
        else:
            tokens.append(_WORD_DIRS[" ".join(value.lower().split())])
    return tokens


def _across(first: Heading, second: Heading) -> Direction | None:
    """``second`` as the ``then`` of ``first``: a map direction across its axis."""
    if first == "ahead" or second == "ahead" or _AXIS[first] == _AXIS[second]:
        return None
    return second


@lru_cache(maxsize=8192)
def parse_sign(text: str) -> tuple[SignClause, ...]:
    """The clauses of a sign's text that give a direction for some rooms; cached per text."""
    out: list[SignClause] = []
    for clause in _CLAUSE_SPLIT.split(text.translate(DASHES)):
        tokens = _tokens(clause)
        if not tokens:
            continue
        leading = not isinstance(tokens[0], RoomSpec)
        pending: list[RoomSpec] = []
        current: Heading | None = None
        then: Direction | None = None
        closed = False  # the previous token closed a clause (trailing form)
        for token in tokens:
            if isinstance(token, RoomSpec):
                pending.append(token)
                closed = False
            elif leading:
                if pending and current is not None:
                    out.append(SignClause(tuple(pending), current, then))
                    pending, current, then = [], None, None
                if current is None:
                    current = token
                elif then is None:
                    then = _across(current, token)
            elif pending:
                out.append(SignClause(tuple(pending), token))
                pending, closed = [], True
            elif closed:
                last = out[-1]
                if last.then is None and (t := _across(last.direction, token)) is not None:
                    out[-1] = SignClause(last.rooms, last.direction, t)
                closed = False
        if leading and pending and current is not None:
            out.append(SignClause(tuple(pending), current, then))
    return tuple(out)


def clause_for(text: str, goal: RoomId) -> SignClause | None:
    """The first clause of a sign that names ``goal``, or ``None``."""
    for clause in parse_sign(text):
        if clause.names(goal):
            return clause
    return None


def rooms_named(clause: SignClause, rooms: Iterable[str]) -> list[str]:
    """The ids among ``rooms`` (a map's) that ``clause`` names, in their order."""
    return [r for r in rooms if clause.names(parse_room(r))]


# -- writing ---------------------------------------------------------------------------------

_WORDS: dict[Direction, str] = {"up": "upwards", "down": "downwards", "left": "to the left",
                                "right": "to the right"}
_COMPASS: dict[Direction, str] = {"up": "northward", "down": "south", "left": "westwards",
                                  "right": "east"}
_THEN: dict[Direction, str] = {"up": "northward", "down": "southward", "left": "westward",
                               "right": "eastward"}
_JOINERS: dict[SignStyle, str] = {"short": " ", "arrows": " | ", "unicode": " | "}
_PREFIX = "that start with "


def prefix_rooms(digits: str) -> str:
    """The room list of a prefix spec, for :func:`compose_clause`: "that start with 6"."""
    return _PREFIX + digits


def compose_clause(rooms: str, direction: Direction, style: SignStyle, *,
                   then: Direction | None = None) -> str:
    """One clause: ``rooms`` (from :func:`format_rooms` or :func:`prefix_rooms`) sent
    ``direction``; ``then`` (style ``compound`` only) is the heading across it."""
    plural = "," in rooms or "-" in rooms or rooms.startswith(_PREFIX)
    noun = "Rooms" if plural else "Room"
    if style in ("words", "prefix"):
        return f"{noun} {rooms} {_WORDS[direction]}"
    if style == "short":
        return f"{noun} {rooms} {direction}."
    if style == "compass":
        return f"{noun} {rooms} {_COMPASS[direction]}"
    if style == "compound":
        return f"{noun} {rooms} {direction}" + (f" {_THEN[then]}" if then else "")
    arrows = {"left": "<-", "right": "->", "up": "^", "down": "v"} if style == "arrows" \
        else {"left": "←", "right": "→", "up": "↑", "down": "↓"}
    if direction == "right":
        return f"{rooms} {arrows[direction]}"
    return f"{arrows[direction]} {rooms}"


def compose_sign_text(clauses: Sequence[str], style: SignStyle, *, header: str = "") -> str:
    """The sign of ``clauses`` (from :func:`compose_clause`) after an optional header."""
    body = _JOINERS.get(style, "; ").join(clauses)
    if style not in _JOINERS:
        body += "."
    return f"{header} {body}".strip() if header else body


def format_rooms(group: Sequence[str], all_rooms: Sequence[str], *, min_run: int = 3) -> str:
    """``group`` as a compact list of bare ids: runs of ``min_run`` or more rooms that are
    consecutive among ``all_rooms`` (in :func:`room_key` order) and of one family (a
    hundred block, or one suite) become ranges. A suite is not written as a range when
    its plain number is a room too (the range would name that room as well)."""
    order = sorted({bare_id(r) for r in all_rooms}, key=room_key)
    members = {bare_id(r) for r in group}
    plain = {room_key(r)[0] for r in order if not room_key(r)[1]}
    parts: list[str] = []
    run: list[str] = []

    def flush() -> None:
        number, suffix = room_key(run[0]) if run else (0, "")
        if len(run) >= min_run and not (suffix and number in plain):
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
