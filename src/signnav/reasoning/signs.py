"""Reading direction signs: "Rooms 607–609, 611–615, 621 to the right; 631–633 ←".

A sign is split into clauses (at ";", ".", "|" and line breaks). In each clause the
room specs (single ids, ranges "601-621" with -, –, — or "to", lists) are tied to a
direction (left/right/up/down, upward(s)/downward(s), north/south/east/west, arrows
such as ->, <-, =>, →, ←, ↑, ↓). Directions are in the map's frame: left = smaller
column, up = smaller row. A clause that starts with a direction ("→ 601-610",
"Left: 601-610") gives it to the rooms after it; otherwise a direction closes the rooms
before it ("601-610 to the left"). Rooms without a direction tell nothing and are dropped.

Parsing is cached per sign text; sign text is data and is never executed or obeyed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from signnav.reasoning.base import Region
from signnav.reasoning.numbering import RoomId, parse_room

__all__ = ["RoomSpec", "SignClause", "parse_sign", "sign_direction_for"]

_DASHES = str.maketrans({"\u2013": "-", "\u2014": "-", "\u2012": "-", "\u2212": "-",
                         "\u2010": "-", "\u2011": "-"})

_WORD_DIRS: dict[str, Region] = {
    "left": "left", "west": "left", "westward": "left", "westwards": "left",
    "right": "right", "east": "right", "eastward": "right", "eastwards": "right",
    "up": "up", "upward": "up", "upwards": "up", "north": "up", "northward": "up",
    "northwards": "up", "above": "up",
    "down": "down", "downward": "down", "downwards": "down", "south": "down",
    "southward": "down", "southwards": "down", "below": "down",
}
_ARROW_DIRS: dict[str, Region] = {
    "<-": "left", "<=": "left", "<<": "left", "←": "left", "⇐": "left", "⬅": "left",
    "◀": "left", "⟵": "left", "↤": "left",
    "->": "right", "=>": "right", ">>": "right", "→": "right", "⇒": "right", "➡": "right",
    "▶": "right", "⟶": "right", "↦": "right", "➔": "right", "➜": "right",
    "↑": "up", "⇑": "up", "⬆": "up", "▲": "up",
    "↓": "down", "⇓": "down", "⬇": "down", "▼": "down",
}
_ID = r"[A-Za-z]{0,3}\d+(?:-\d+)*[A-Za-z]?"
# An id stands alone: no word character (or "word-") just before it, none (or "-word")
# just after it, so "<-601" and "601->" still read as arrows.
_START = r"(?<!\w)(?<!\w-)"
_END = r"(?!\w|-\w)"
_TOKEN = re.compile(
    r"(?P<range>" + _START + _ID + r"\s*(?:-|\bto\b|\bthrough\b|\bthru\b)\s*" + _ID + _END + ")"
    r"|(?P<id>" + _START + _ID + _END + ")"
    r"|(?P<arrow>" + "|".join(re.escape(a) for a in sorted(_ARROW_DIRS, key=len, reverse=True))
    + r")"
    r"|(?P<word>\b(?:" + "|".join(sorted(_WORD_DIRS, key=len, reverse=True)) + r")\b)",
    re.IGNORECASE,
)
_CLAUSE_SPLIT = re.compile(r"[;|\n]|\.(?!\d)")
_RANGE_PARTS = re.compile(r"(" + _ID + r")\s*(?:-|to|through|thru)\s*(" + _ID + r")$",
                          re.IGNORECASE)


@dataclass(frozen=True, slots=True)
class RoomSpec:
    """A room id or an inclusive range of ids named on a sign."""

    low: RoomId
    high: RoomId

    def contains(self, goal: RoomId) -> bool:
        """Whether ``goal`` is this id or lies in this range (a letter suffix sits in its
        number's place: 641A is in 601-650; a goal 641 is in 641A-641L)."""
        if self.low == self.high:
            return self.low.matches(goal)
        if goal.number is None or self.low.number is None or self.high.number is None:
            return False
        if self.low.prefix and goal.prefix and self.low.prefix != goal.prefix:
            return False
        lo, hi = self.low.key, self.high.key
        g = goal.key
        if self.low.number == self.high.number and goal.number == self.low.number:
            return lo <= g <= hi or not goal.suffix
        return int(self.low.number) <= goal.number <= int(self.high.number) or lo <= g <= hi


@dataclass(frozen=True, slots=True)
class SignClause:
    """Rooms a sign sends one way."""

    rooms: tuple[RoomSpec, ...]
    direction: Region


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


@lru_cache(maxsize=8192)
def parse_sign(text: str) -> tuple[SignClause, ...]:
    """The (rooms, direction) clauses of a sign's text; cached per text."""
    out: list[SignClause] = []
    for clause in _CLAUSE_SPLIT.split(text.translate(_DASHES)):
        tokens: list[RoomSpec | Region] = []
        for m in _TOKEN.finditer(clause):
            kind = m.lastgroup or ""
            value = m.group(0)
            if kind in ("range", "id"):
                spec = _spec(value)
                if spec is not None:
                    tokens.append(spec)
            elif kind == "arrow":
                tokens.append(_ARROW_DIRS[value])
            else:
                tokens.append(_WORD_DIRS[value.lower()])
        if not tokens:
            continue
        leading = not isinstance(tokens[0], RoomSpec)
        pending: list[RoomSpec] = []
        current: Region | None = None
        for token in tokens:
            if isinstance(token, RoomSpec):
                pending.append(token)
            elif leading:
                if pending and current is not None:
                    out.append(SignClause(tuple(pending), current))
                pending = []
                current = token
            elif pending:
                out.append(SignClause(tuple(pending), token))
                pending = []
        if leading and pending and current is not None:
            out.append(SignClause(tuple(pending), current))
    return tuple(out)


def sign_direction_for(text: str, goal: RoomId) -> Region | None:
    """The direction a sign gives for ``goal``, or ``None`` when it does not mention it."""
    for clause in parse_sign(text):
        if any(spec.contains(goal) for spec in clause.rooms):
            return clause.direction
    return None
