"""The sign grammar: what the generator writes and what the reasoners read, as real
wayfinding signs write it.

**Clauses.** A sign's text splits into clauses at ``;``, ``|``, ``•``, tabs, line breaks
and full stops (not the dot of an id such as ``2.14`` or ``1D-103.C``, nor that of an
abbreviation such as ``Rms.`` or ``Nos.``). A clause is a run of *subjects* and
*directions*.

**Subjects** (:class:`RoomSpec` and the rest):

* rooms: ids of the room-id grammar (:mod:`signnav.text.rooms`: ``621``, ``641A``,
  ``1A-105``, ``2.14``), ranges (``601-621``, ``601 to 621``, ``through``, ``thru``,
  ``until``, ``~``; ``601A-601Q``; ``A101-A130``), lists (``,``, ``and``, ``&``, ``/``),
  prefixes (``Rooms that start with 600``: every room whose bare id starts with 600),
  series (``Rooms 100s``, ``the 200's``, ``600 series``, ``3xx``: 100-199, 200-299, ...);
* blocks: ``Wing A``, ``A Wing``, ``Block B2``, ``Building 45``, ``Zone C``, ``Tower 2``:
  every room of that block (``A-111``, ``A101``, ``45-621``);
* floors: ``Level 2``, ``Floor 3``, ``Levels 2-4``, ``2F``, ``2nd floor``, ``L2``,
  ``Ground floor``: kept as evidence (:attr:`SignClause.floors`), never a direction on
  this floor;
* names: any other words ("Toilets", "Exit 2", "Lifts", "Radiology", "North Wing"): a
  subject that is no room, so a direction that points at it points at no room.

Words that only join (``Rooms``, ``Nos``, ``the``, ``to``, ``Salles``, ``Zimmer``, ...)
are skipped. ``6-11`` is a range and ``4-108`` an id with a block: a dash without spaces
between a shorter number and one of three or more digits, or after a lettered block
(``B2-14``, ``A2-7``), is a block.

**Directions** (:data:`Heading`):

* in the map frame (up = towards row 0, north up): arrows (``<- -> ^ v ← → ↑ ↓`` and kin:
  ``<= => << >> ⇐ ⇒ ⇦ ⇨ ⬅ ➡ ◀ ▶ ◄ ► ▲ ▼ ⟵ ⟶ ...``), ``left``/``right``, ``up``/``down``
  (``-ward(s)``), compass words (north = up, east = right), ``above``/``below``, and the
  same words in French, German, Spanish and Italian (``à gauche``, ``rechts``, ...); a
  diagonal arrow (``↗``) is two ways at once, half each;
* relative to the reader: ``ahead``, ``straight ahead``, ``straight on``, ``forward``
  (``tout droit``, ``geradeaus``, ...) give the heading ``"ahead"``; ``behind``, ``back``
  give ``"behind"``. :func:`resolve_heading` turns them into map directions: against the
  sign's ``facing``, else its other clauses and the corridor's axis, else nothing.
* ``upstairs`` / ``downstairs``: the subjects are on another floor
  (:attr:`SignClause.floor_way`); no direction on this floor.

**Which direction a subject gets.** A clause that starts with a direction gives it to the
subjects after it, up to the next direction ("→ Rooms 601-610"); one that ends with a
direction gives each direction the subjects before it ("Rooms 601-610 to the left",
"Toilets ← Rooms 301-329 →"). One that starts *and* ends with a direction reads outward:
of a run of subjects between two directions, the first is the left one's and the last
the right one's ("← Toilets  Rooms 301-329 →"); a run of one subject goes both ways,
half each ("← Rooms 101-199 →"). One that does neither ("Toilets → Rooms 301-329") could
be read either way: each subject next to the direction gets it with probability one
half. A direction right after another and across its axis is the clause's ``then``
heading ("Rooms 619-658 right northward": set off right, the rooms lie north); opposite
ones are both ways, half each.

**Doubt is data.** A clause's readings are :class:`SignWay`\\ s, each a heading with a
probability; they sum to at most 1, the rest being "no direction". A clause without a
reading gives no evidence.

This module also writes signs (:func:`compose_clause`, :func:`compose_sign_text`,
:func:`format_rooms`) in the styles of :data:`SIGN_STYLES`, so what the generator writes
is what the parser reads. Sign text is data: it is never executed or obeyed.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations
from typing import Literal, get_args

from signnav.text.rooms import (
    DASHES,
    ID_PATTERN,
    RoomId,
    as_digits,
    bare_id,
    fold_ocr,
    parse_room,
    room_key,
)
from signnav.vocabulary import AXIS, DIRECTIONS, OPPOSITE, STEPS, Axis, Direction

__all__ = [
    "DIRECTIONS",
    "SIGN_STYLES",
    "STEPS",
    "Direction",
    "Heading",
    "RoomSpec",
    "SignClause",
    "SignStyle",
    "SignWay",
    "clause_for",
    "compose_clause",
    "compose_link_clause",
    "compose_sign_text",
    "direction_words",
    "format_rooms",
    "parse_sign",
    "prefix_rooms",
    "read_sign",
    "repairs",
    "resolve_heading",
    "rooms_named",
]

#: A direction a clause gives: one of the map's, or relative to the sign's reader.
Heading = Literal["up", "down", "left", "right", "ahead", "behind"]
SignStyle = Literal["words", "short", "arrows", "compass", "unicode", "compound", "prefix"]
SIGN_STYLES: tuple[SignStyle, ...] = get_args(SignStyle)
_READER: tuple[Heading, ...] = ("ahead", "behind")

# -- the words ------------------------------------------------------------------------------

_WORD_DIRS: dict[str, Heading] = {
    # map frame, English
    "left": "left", "west": "left", "westward": "left", "westwards": "left",
    "right": "right", "east": "right", "eastward": "right", "eastwards": "right",
    "up": "up", "upward": "up", "upwards": "up", "north": "up", "northward": "up",
    "northwards": "up", "above": "up",
    "down": "down", "downward": "down", "downwards": "down", "south": "down",
    "southward": "down", "southwards": "down", "below": "down",
    # map frame, French, German, Spanish, Italian
    "gauche": "left", "links": "left", "izquierda": "left", "sinistra": "left",
    "ouest": "left", "oeste": "left", "westen": "left",
    "droite": "right", "rechts": "right", "derecha": "right", "destra": "right",
    "ost": "right", "osten": "right",
    "nord": "up", "norden": "up", "norte": "up",
    "sud": "down", "süd": "down", "süden": "down",
    # relative to the reader
    "ahead": "ahead", "straight ahead": "ahead", "straight on": "ahead",
    "straight": "ahead", "forward": "ahead", "forwards": "ahead",
    "tout droit": "ahead", "geradeaus": "ahead", "todo recto": "ahead", "recto": "ahead",
    "adelante": "ahead", "sempre dritto": "ahead", "dritto": "ahead", "avanti": "ahead",
    "behind": "behind", "back": "behind", "to the rear": "behind", "derrière": "behind",
    "hinten": "behind", "zurück": "behind", "atrás": "behind", "detrás": "behind",
    "dietro": "behind",
}


def direction_words() -> frozenset[str]:
    """Every word the grammar reads as (part of) a direction, in any of its languages
    ("left", "westwards", "straight", "on", "droite"...), lower case: what a reader of
    signs that lost their spaces may split text into."""
    return _DIRECTION_WORDS


_DIRECTION_WORDS = frozenset(w for phrase in _WORD_DIRS for w in phrase.split())
_FLOOR_WAYS: dict[str, Literal["up", "down"]] = {
    "upstairs": "up", "downstairs": "down", "en haut": "up", "en bas": "down",
    "oben": "up", "unten": "down", "arriba": "up", "abajo": "down",
}
_ARROW_DIRS: dict[str, tuple[Direction, ...]] = {
    **{a: ("left",) for a in ("<-", "<--", "<=", "<<", "←", "⇐", "⬅", "◀", "◄", "◁", "⟵",
                              "⟸", "↤", "⇦", "⇠", "⭠", "🡐", "🠔", "🠈", "⯇", "⏴", "☚")},
    **{a: ("right",) for a in ("->", "-->", "=>", ">>", "→", "⇒", "➡", "▶", "►", "▷", "⟶",
                               "⟹", "↦", "⇨", "⇢", "⭢", "🡒", "🠖", "🠊", "⯈", "⏵", "➔",
                               "➜", "➙", "➛", "➝", "➞", "➟", "➠", "➢", "➣", "➤", "➥",
                               "➦", "➧", "➨", "⮕", "☛")},
    **{a: ("up",) for a in ("^", "↑", "⇑", "⬆", "▲", "△", "⇧", "⇡", "⭡", "🡑", "🠕",
                            "⯅", "⏶")},
    **{a: ("down",) for a in ("↓", "⇓", "⬇", "▼", "▽", "⇩", "⇣", "⭣", "🡓", "🠗", "⯆",
                              "⏷")},
    **{a: ("up", "left") for a in ("↖", "⇖", "⬉", "🡔")},
    **{a: ("up", "right") for a in ("↗", "⇗", "⬈", "🡕")},
    **{a: ("down", "right") for a in ("↘", "⇘", "⬊", "🡖")},
    **{a: ("down", "left") for a in ("↙", "⇙", "⬋", "🡗")},
}
#: Words that only join or name what a subject is ("Rooms 101-110"); never a subject.
#: (A word list is easier to read and extend as running text.)
_FILLERS = frozenset("""
rooms room rms rm nos no nr numbers number num nums offices office suites suite labs lab
laboratories laboratory classrooms classroom seminar teaching study the a an to and or
for on your you at of in is are this that these those way go turn take follow continue
keep use please via then only all from with see here there corridor corridors hall halls
hallway hallways passage passages side sides end next first second third last
direction directions towards toward walk head proceed enter it its be will find located
also more other nearest salles salle zimmer räume raum habitaciones habitación aulas aula
chambres chambre bureaux bureau despachos despacho uffici ufficio stanze stanza camere
camera de la le les des du d l au aux el los las die der das den dem zu zum zur nach und
et y e i il gli al del vers hacia per und oder ou o sur par por pour für
""".split())  # noqa: SIM905
#: Things that have numbers that are not rooms ("Exit 2", "Lift 3"): names.
_NUMBERED = (r"exits?|gates?|stairs?|staircases?|stairways?|stairwells?|elevators?|lifts?"
             r"|doors?|entrances?|bays?|platforms?|car\s*parks?|parking|lots?|docks?|lines?"
             r"|routes?|bus|tracks?|wards?|beds?|cores?|ausgang|sortie|salida|uscita")
#: Area nouns: "North Wing", "East Entrance" are names, not directions.
_AREAS = (r"wings?|blocks?|buildings?|entrances?|exits?|stairs?|staircases?|lifts?"
          r"|elevators?|corridors?|halls?|hallways?|lobby|lobbies|towers?|annexe?s?|sides?"
          r"|car\s*parks?|parking|gates?|doors?|reception|campus|zones?|cores?|atrium"
          r"|wards?|courts?|courtyard|quad|terrace|concourse|foyer|wings?")
_COMPASS = (r"north|south|east|west|northern|southern|eastern|western|nord|sud|ouest|ost"
            r"|norte|oeste|north-?east|north-?west|south-?east|south-?west")
_BLOCK_WORDS = (r"wing|block|building|bldg|zone|tower|pavilion|pavillon|section|pod|annexe?"
                r"|tract|trakt|ala|bâtiment|batiment|gebäude|edificio|haus|blk|area")
_FLOOR_WORDS = (r"levels?|floors?|storeys?|stor(?:y|ies)|étages?|etages?|plantas?|pisos?"
                r"|stockwerke?|stock|niveaux?|ebenen?|flr|lvl|fl")

_ID = ID_PATTERN
# An id stands alone: no word character (or "word-") just before it, none (or "-word")
# just after it, so "<-601" and "601->" still read as arrows.
_START = r"(?<!\w)(?<!\w-)"
_END = r"(?!\w|-\w)"
_RANGE_SEP = (r"\s*(?:-|~|\.\.|\bto\b|\bthrough\b|\bthru\b|\buntil\b|\btill\b|\bbis\b"
              r"|\bà\b|\bal\b|\ba\b|\bau\b)\s*")
_ARROWS = "|".join(re.escape(a) for a in sorted(_ARROW_DIRS, key=len, reverse=True))


def _alts(words: Iterable[str]) -> str:
    return "|".join(w.replace(" ", r"\s+") for w in sorted(words, key=len, reverse=True))


_TOKEN = re.compile(
    r"(?P<floor>\b(?:" + _FLOOR_WORDS + r")\s*(?:no\.?|nr\.?|#)?\s*(?:-?\d{1,3}|g|b)"
    r"(?:\s*(?:-|to|and|&)\s*-?\d{1,2}(?!\d))*(?![\w-])"
    r"|\b\d{1,3}\s*(?:st|nd|rd|th|e|er|ème|o|º)?\s*(?:" + _FLOOR_WORDS + r")\b"
    r"|\b\d{1,2}/?F\b|\bL\d{1,2}\b|\b(?:ground|main|lower\s+ground|upper\s+ground)\s+"
    r"(?:floor|level)\b|\bbasement\b|\brez[-\s]de[-\s]chauss[ée]e\b|\berdgeschoss\b)"
    r"|(?P<named>\b(?:" + _NUMBERED + r")\s*(?:no\.?|nr\.?|#)?\s*[A-Z]?\d{1,3}[A-Z]?"
    r"(?:\s*(?:-|&|and|,|to)\s*[A-Z]?\d{1,3}[A-Z]?)*(?![\w-]))"
    r"|(?P<cname>\b(?:" + _COMPASS + r")(?:\s+|\s*-\s*)(?:" + _AREAS + r")\b)"
    r"|(?P<block>\b(?:" + _BLOCK_WORDS + r")\s*(?:no\.?|#)?\s*"
    r"(?P<bk1>(?-i:[A-Z]{1,2}\d{0,2})|\d{1,3}(?-i:[A-Z])?)(?![\w-])"
    r"|(?<![\w-])(?-i:(?P<bk2>[A-Z]{1,2}\d?|\d{1,2}))(?:\s+|\s*-\s*)(?:wing|block|building|"
    r"tower|zone|pod)\b)"
    r"|(?P<prefix>\b(?:start|starts|starting|begin|begins|beginning)\s+with\s+(?P<digits>\d+)"
    r"(?!\w))"
    r"|(?P<series>" + _START + r"(?P<sn>\d*[1-9]0+)(?:'?s|\s*-?\s*series)\b"
    r"|" + _START + r"(?P<sp>\d{1,3})(?P<sx>x{1,3}|\*{1,3})(?!\w))"
    r"|(?P<range>" + _START + _ID + _RANGE_SEP + _ID + _END
    + r"|" + _START + _ID + r"\s*-\s*(?-i:[A-Z])(?![\w-]))"
    r"|(?P<id>" + _START + _ID + _END + ")"
    r"|(?P<arrow>" + _ARROWS + r"|(?<![\w<>=-])[<>](?![\w<>=-])|(?<!\w)v(?!\w))"
    r"|(?P<parity>\b(?:odd|even|impairs?|pairs?|ungerade|gerade|impares|pares)\b"
    r"(?:\s+(?:numbers|nos|numéros|nummern|números))?)"
    r"|(?P<floorway>\b(?:" + _alts(_FLOOR_WAYS) + r")\b)"
    r"|(?P<word>\b(?:" + _alts(_WORD_DIRS) + r")\b)"
    r"|(?P<name>[^\W\d_]+(?:['’][^\W\d_]+)?)",
    re.IGNORECASE,
)
_ABBREVIATIONS = re.compile(r"\b(rms|rm|nos|no|nr|bldg|blk|flr|fl|lvl|approx|incl|ste|dept"
                            r"|st|ave|min)\.", re.IGNORECASE)
_ELLIPSIS = re.compile(r"\s*(?:\.{2,3}|…)\s*(?=[A-Za-z]?\d)")  # "101...110", "101 … 110"
_NUMBER_SIGN = re.compile(r"#\s*(?=[A-Za-z]?\d)")  # "#201"
_CLAUSE_SPLIT = re.compile(r"[;|\n\r\t•·]|\.(?![0-9]|[A-Za-z0-9](?![A-Za-z0-9]))")
_RANGE_PARTS = re.compile(r"(" + _ID + r")" + _RANGE_SEP + r"(" + _ID + r")$", re.IGNORECASE)
_WIDE = re.compile(r"\s{2,}")
# Two lists side by side: spaces (two or more) and at most room nouns, no joiner.
_WIDE_GAP = re.compile(r"(?:\s{2,}|\s*[)\]]\s+[(\[]?\s*)(?:(?:rooms?|rms?|nos?|suites?|"
                       r"offices?)\s+)?", re.IGNORECASE)
# "2F" is the second floor, but "Room 1F" and "Rooms 1C, 1F" are rooms.
_ROOM_LIKE_FLOOR = re.compile(r"\d{1,2}F$", re.IGNORECASE)
_AFTER_ROOM_NOUN = re.compile(r"(?:\brooms?|\brms?|\bnos?|\bsuites?)\s*$", re.IGNORECASE)
_LIST_NEXT = re.compile(r"\s*(?:,|&|\band\b|-|\bto\b)\s*\d", re.IGNORECASE)
_SUITE_RANGE = re.compile(r"(" + _ID + r")\s*-\s*([A-Z])$")
_DIGITS = re.compile(r"(?:(?<![\w-])-)?\d{1,3}")


# -- what a clause names --------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class RoomSpec:
    """Rooms a sign names: one id (``low == high``), an inclusive range of ids, every
    room whose bare id starts with ``prefix``, or every room of ``block`` (for the last
    two, ``low``/``high`` are unused); ``parity`` keeps a range's odd or even numbers
    ("Rooms 101-149 odd")."""

    low: RoomId
    high: RoomId
    prefix: str = ""
    block: str = ""
    parity: Literal["", "odd", "even"] = ""

    @property
    def text(self) -> str:
        """The spec as a sign writes it: ``621``, ``601-621``, ``that start with 6``,
        ``wing A``."""
        if self.prefix:
            return prefix_rooms(self.prefix)
        if self.block:
            return f"wing {self.block}"
        return self.low.text if self.low == self.high else f"{self.low.text}-{self.high.text}"

    @property
    def kind(self) -> Literal["id", "range", "prefix", "block"]:
        if self.prefix:
            return "prefix"
        if self.block:
            return "block"
        return "id" if self.low == self.high else "range"

    @property
    def span(self) -> float:
        """How many room numbers it covers, about (to prefer the most specific clause)."""
        if self.kind == "id":
            return 0.0
        if self.kind == "range":
            return self.high.key - self.low.key if self.low.number is not None else math.inf
        return math.inf

    def contains(self, goal: RoomId) -> bool:
        """Whether ``goal`` is among these rooms.

        A range holds the ids whose (number, suite) lies between its ends: 641A is in
        601-650 and 600B in 600A-600C; a goal without a suite is in a suite's range of
        its number (641 in 641A-641L: the suite). Blocks and dotted floors agree where
        both have one (signs drop them). A block spec holds the goal of that block, or
        of a block whose letters it names (wing A: ``A-111``, ``A101``, ``1A-105``).
        """
        if goal.number is None:
            return self.kind == "id" and self.low.matches(goal)
        if self.prefix:
            return goal.bare.startswith(self.prefix)
        if self.block:
            letters = "".join(ch for ch in goal.block if ch.isalpha())
            return goal.block == self.block or (self.block.isalpha() and letters == self.block)
        if self.low == self.high:
            return self.low.matches(goal)
        if not self.low.same_place(goal) or not self.high.same_place(goal):
            return False
        if not goal.suite and self.low.number == self.high.number == goal.number:
            return True
        if self.parity and goal.odd != (self.parity == "odd"):
            return False
        return self.low.order <= goal.order <= self.high.order


@dataclass(frozen=True, slots=True)
class SignWay:
    """One reading of a clause: the rooms lie ``heading`` from the sign (and, for a
    compound clause, ``then`` across it), with probability ``weight``."""

    heading: Heading
    then: Direction | None = None
    weight: float = 1.0


@dataclass(frozen=True, slots=True)
class SignClause:
    """What one clause of a sign says: the rooms it names, where they lie (its readings,
    weights summing to at most 1), the floors it names and whether it sends its rooms
    up or down a floor."""

    rooms: tuple[RoomSpec, ...]
    ways: tuple[SignWay, ...] = ()
    floors: tuple[int, ...] = ()
    floor_way: Literal["up", "down"] | None = None

    @property
    def sure(self) -> SignWay | None:
        """The clause's reading when it has exactly one and is sure of it."""
        if len(self.ways) == 1 and self.ways[0].weight >= 1.0 - 1e-9:
            return self.ways[0]
        return None

    @property
    def direction(self) -> Heading | None:
        """The heading of a sure clause (``None`` for an ambiguous or unread one)."""
        sure = self.sure
        return sure.heading if sure is not None else None

    @property
    def then(self) -> Direction | None:
        sure = self.sure
        return sure.then if sure is not None else None

    def names(self, goal: RoomId) -> bool:
        return any(spec.contains(goal) for spec in self.rooms)


# -- reading --------------------------------------------------------------------------------

def _spec(text: str) -> RoomSpec | None:
    m = _SUITE_RANGE.match(text.strip())
    if m:  # "600A-C": the suites of 600 from A to C
        a = parse_room(m.group(1))
        if a.suite.isalpha() and len(a.suite) == 1 and a.suite < m.group(2):
            return RoomSpec(a, parse_room(a.text[:-1] + m.group(2)))
        return None
    m = _RANGE_PARTS.match(text.strip())
    if m:
        a, b = parse_room(m.group(1)), parse_room(m.group(2))
        joined = "-" in text and " " not in text.strip()
        if a.number is not None and b.number is not None and a.number < b.number:
            # "45-621", "4-108" and "B2-14" are ids with a block (a short building or
            # floor number before a room number of three or more digits, or a lettered
            # block); "6-11", "601-620" and "A101-130" are ranges.
            # A lettered block is a block at any length ("A2-7" is room 7 of block A2,
            # as the room-id grammar reads it; a range of them is "A2-1 to A2-7").
            shorter = len(str(a.number)) < len(str(b.number))
            if not (joined and ((shorter and len(str(b.number)) >= 3) or
                                (a.block.isalpha() and not b.block))):
                return RoomSpec(a, b)
        if (a.number is not None and a.number == b.number and a.suite and b.suite
                and a.suite < b.suite):
            return RoomSpec(a, b)
    room = parse_room(text)
    if room.number is None:
        return None
    return RoomSpec(room, room)


def _floors(text: str) -> tuple[int, ...]:
    t = text.lower()
    if "ground" in t or "rez" in t or "erdgeschoss" in t:
        return (0,)
    if "basement" in t:
        return (-1,)
    if re.search(r"(?:" + _FLOOR_WORDS + r")\s*(?:no\.?|nr\.?|#)?\s*g\b", t):
        return (0,)
    if re.search(r"(?:" + _FLOOR_WORDS + r")\s*(?:no\.?|nr\.?|#)?\s*b\b", t):
        return (-1,)
    values = [int(v) for v in _DIGITS.findall(t)]
    if re.search(r"\d\s*(?:-|to)\s*-?\d", t) and len(values) == 2 and values[0] < values[1] \
            and values[1] - values[0] < 100:
        return tuple(range(values[0], values[1] + 1))
    return tuple(values)


@dataclass(frozen=True, slots=True)
class _Subject:
    """What a token names: rooms (a :class:`RoomSpec`), floors, or a name (no room);
    ``start``/``end``: where it is in the clause."""

    kind: Literal["rooms", "floor", "name"]
    spec: RoomSpec | None = None
    floors: tuple[int, ...] = ()
    start: int = 0
    end: int = 0


@dataclass(frozen=True, slots=True)
class _Parity:
    """"odd" or "even": keeps that parity of the range beside it."""

    odd: bool


@dataclass(frozen=True, slots=True)
class _Dirs:
    """A direction token: one heading, or two at once (a diagonal arrow)."""

    heads: tuple[Heading, ...]


@dataclass(frozen=True, slots=True)
class _FloorWay:
    way: Literal["up", "down"]


def _rooms(spec: RoomSpec) -> _Subject:
    return _Subject("rooms", spec)


def _tokens(clause: str) -> list[_Subject | _Dirs | _FloorWay]:
    out: list[_Subject | _Dirs | _FloorWay | _Parity] = []
    for m in _TOKEN.finditer(clause):
        kind = m.lastgroup or ""
        value = m.group(0)
        n = len(out)
        if kind == "floor" and _ROOM_LIKE_FLOOR.match(value) and (
                _AFTER_ROOM_NOUN.search(clause, 0, m.start())
                or (out and isinstance(out[-1], _Subject) and out[-1].kind == "rooms")
                or _LIST_NEXT.match(clause, m.end())):
            out.append(_rooms(RoomSpec(parse_room(value), parse_room(value))))
        elif kind == "floor":
            out.append(_Subject("floor", floors=_floors(value)))
        elif kind in ("named", "cname"):
            out.append(_Subject("name"))
        elif kind == "block":
            letter = (m.group("bk1") or m.group("bk2") or "").upper()
            out.append(_rooms(RoomSpec(parse_room(letter), parse_room(letter), block=letter)))
        elif kind == "prefix":
            digits = m.group("digits")
            out.append(_rooms(RoomSpec(parse_room(digits), parse_room(digits), prefix=digits)))
        elif kind == "series":
            if m.group("sn"):
                base = m.group("sn")
                zeros = len(base) - len(base.rstrip("0"))
            else:
                zeros = len(m.group("sx"))
                base = m.group("sp") + "0" * zeros
            low = int(base)
            out.append(_rooms(RoomSpec(parse_room(str(low)),
                                       parse_room(str(low + 10 ** zeros - 1)))))
        elif kind in ("range", "id"):
            spec = _spec(value)
            if spec is not None:
                out.append(_rooms(spec))
        elif kind == "arrow":
            heads = _ARROW_DIRS.get(value) or (
                ("down",) if value.lower() == "v" else ("left",) if value == "<" else ("right",))
            out.append(_Dirs(tuple(heads)))
        elif kind == "floorway":
            out.append(_FloorWay(_FLOOR_WAYS[" ".join(value.lower().split())]))
        elif kind == "word":
            out.append(_Dirs((_WORD_DIRS[" ".join(value.lower().split())],)))
        elif kind == "parity":
            out.append(_Parity(value.lower().startswith(("odd", "impair", "ungerade",
                                                        "impar"))))
        elif kind == "name" and value.lower() not in _FILLERS:
            near = _misread_direction(value.lower())
            out.append(_Dirs((near,)) if near is not None else _Subject("name"))
        if len(out) > n and isinstance(out[-1], _Subject):
            out[-1] = dataclasses.replace(out[-1], start=m.start(), end=m.end())
    return _with_parity(out)


def _with_parity(tokens: list[_Subject | _Dirs | _FloorWay | _Parity]
                 ) -> list[_Subject | _Dirs | _FloorWay]:
    """Each "odd"/"even" applied to the range just before it, else the next one."""
    out: list[_Subject | _Dirs | _FloorWay] = []
    pending: _Parity | None = None
    for t in tokens:
        if isinstance(t, _Parity):
            prev = out[-1] if out else None
            if isinstance(prev, _Subject) and prev.spec is not None and prev.spec.kind == "range":
                out[-1] = _parity_of(prev, t)
            else:
                pending = t
            continue
        if pending is not None and isinstance(t, _Subject) and t.spec is not None \
                and t.spec.kind == "range":
            t, pending = _parity_of(t, pending), None
        out.append(t)
    return out


def _parity_of(subject: _Subject, parity: _Parity) -> _Subject:
    assert subject.spec is not None
    spec = dataclasses.replace(subject.spec, parity="odd" if parity.odd else "even")
    return dataclasses.replace(subject, spec=spec)


def _single(word: str) -> str:
    """``word`` with doubled letters written once ("riight" -> "right")."""
    return re.sub(r"(.)\1+", r"\1", word)


#: Direction words long enough to know misread by a letter (one dropped or doubled, an
#: e read as c), and the words OCR runs into them when it loses the spaces.
_KNOWN = {_single(w): h for w, h in _WORD_DIRS.items() if " " not in w and len(w) >= 4}
_RUN_INTO = ("to", "the", "tothe", "on", "onthe", "onyour", "your", "turn", "go", "keep")


def _dropped_short() -> dict[str, Heading]:
    """Four-letter direction words with one letter dropped ("dow", "lft"), where only
    one direction word could have been misread so ("est" is east or west: neither)."""
    out: dict[str, set[Heading]] = {}
    for known, heading in _KNOWN.items():
        if len(known) == 4:
            for i in range(4):
                out.setdefault(known[:i] + known[i + 1:], set()).add(heading)
    return {w: next(iter(h)) for w, h in out.items() if len(h) == 1 and w not in _KNOWN}


_DROPPED_SHORT = _dropped_short()


def _vowelless(word: str) -> bool:
    return not any(ch in "aeiouyäöüéèàáíóú" for ch in word)


#: Words two letters short of a direction word that are words of their own.
_NOT_MISREAD = frozenset({"onward", "onwards", "outward", "outwards", "strait", "delate"})


def _dropped_two() -> dict[str, Heading]:
    """Direction words of five or more letters with two letters dropped, where what is
    left has no vowel ("rht", "rgt", "upwds", "dwnwrds"): no word of any language the
    grammar reads, so OCR damage; or of seven or more, where six or more are left
    ("downwrs", "dowwards"; not "onwards", a word of its own); and only one direction
    word could have been read so. (Short ones that keep a vowel may be words: "bind",
    "node", "wards".)"""
    out: dict[str, set[Heading]] = {}
    for known, heading in _KNOWN.items():
        if len(known) < 5:
            continue
        for i, j in combinations(range(len(known)), 2):
            left = known[:i] + known[i + 1:j] + known[j + 1:]
            for w in {left, _single(left)}:
                if (len(w) >= 3 and _vowelless(w)) or (len(known) >= 7 and len(w) >= 6):
                    out.setdefault(w, set()).add(heading)
    return {w: next(iter(h)) for w, h in out.items()
            if len(h) == 1 and w not in _KNOWN and w not in _DROPPED_SHORT
            and w not in _NOT_MISREAD}


_DROPPED_TWO = _dropped_two()
#: Letters OCR reads for one another inside a word ("lcft", "Ieft", "rlght").
_LOOKALIKE = {"c": "e", "i": "l", "l": "i"}


def _lookalikes(word: str) -> tuple[str, ...]:
    """``word``, ``word`` with every c read as e, then ``word`` with one letter OCR
    confuses read as the other."""
    out = [word, word.replace("c", "e")]
    for i, ch in enumerate(word):
        if ch in _LOOKALIKE:
            out.append(word[:i] + _LOOKALIKE[ch] + word[i + 1:])
    return tuple(out)


@lru_cache(maxsize=4096)
def _misread_direction(word: str) -> Heading | None:
    """The direction word OCR misread as ``word`` (a name otherwise), or ``None``: a
    letter dropped from one of five or more letters, or from one of four that no other
    direction word gives so ("dow", "lft"; not "est"), two dropped where no vowel is left
    ("rht"; "downwrs"), a letter doubled, c for e or i for l (and back), or joining
    words run into it ("totheleft", "thleft")."""
    variants = _lookalikes(word)
    for w in dict.fromkeys(x for v in variants[:2] for x in (_single(v), v)):
        if w in _KNOWN:
            return _KNOWN[w]
        if w != word and w in _WORD_DIRS and " " not in w:  # a short one doubled: "upp"
            return _WORD_DIRS[w]
        for known, heading in _KNOWN.items():
            if len(known) >= 5 and len(w) == len(known) - 1 and any(
                    known[:i] + known[i + 1:] == w for i in range(len(known))):
                return heading
            if w.endswith(known) and (w[:-len(known)] in _RUN_INTO or (
                    len(known) >= 4 and word.endswith(known)
                    and _subsequence(word[:-len(known)], "tothe"))):
                return heading  # "totheleft", or joining words OCR garbled: "thleft"
        if w in _DROPPED_SHORT:
            return _DROPPED_SHORT[w]
        if w in _DROPPED_TWO:
            return _DROPPED_TWO[w]
    for v in variants[2:]:  # a lookalike only as the whole word: "lift" is no "lft"
        if _single(v) in _KNOWN:
            return _KNOWN[_single(v)]
    return None


def _on_map(heading: Heading) -> Direction | None:
    """``heading`` as a map direction, ``None`` for a reader-relative one."""
    for d in DIRECTIONS:
        if d == heading:
            return d
    return None


def _group_ways(heads: Sequence[Heading], diagonal: bool) -> tuple[SignWay, ...]:
    """The readings of directions side by side: one; a ``then`` across it; or (opposite
    ones, a diagonal arrow, three or more) each of them, equally likely."""
    distinct: list[Heading] = []
    for h in heads:
        if h not in distinct:
            distinct.append(h)
    if len(distinct) == 1:
        return (SignWay(distinct[0]),)
    if len(distinct) == 2 and not diagonal:
        first, second = distinct[0], _on_map(distinct[1])
        on_map = _on_map(first)
        if second is not None and (on_map is None or AXIS[on_map] != AXIS[second]):
            return (SignWay(first, second),)
    return tuple(SignWay(h, None, 1.0 / len(distinct)) for h in distinct)


def _scaled(ways: Iterable[SignWay], weight: float) -> list[SignWay]:
    return [SignWay(w.heading, w.then, w.weight * weight) for w in ways]


def _merge(ways: Iterable[SignWay]) -> tuple[SignWay, ...]:
    total: dict[tuple[Heading, Direction | None], float] = {}
    for w in ways:
        total[(w.heading, w.then)] = total.get((w.heading, w.then), 0.0) + w.weight
    return tuple(SignWay(h, t, round(p, 9)) for (h, t), p in total.items() if p > 1e-9)


def _clauses(clause: str) -> list[SignClause]:
    """The clauses one piece of sign text makes (see the module doc for the pairing)."""
    # Runs of subjects (lists) between groups of directions (their readings, tuples).
    seq: list[list[_Subject] | tuple[SignWay, ...]] = []
    heads: list[Heading] = []
    diagonal = False
    floor_way: Literal["up", "down"] | None = None
    for token in [*_tokens(clause), None]:
        if isinstance(token, _Dirs):
            diagonal = diagonal or len(token.heads) > 1
            heads.extend(token.heads)
            continue
        if heads:
            seq.append(_group_ways(heads, diagonal))
            heads, diagonal = [], False
        if isinstance(token, _FloorWay):
            floor_way = token.way
        elif isinstance(token, _Subject):
            last = seq[-1] if seq else None
            if isinstance(last, list):
                last.append(token)
            else:
                seq.append([token])
    if not any(isinstance(x, list) for x in seq):
        return []
    leading = isinstance(seq[0], tuple)
    trailing = isinstance(seq[-1], tuple)
    out: list[SignClause] = []
    for i, run in enumerate(seq):
        if not isinstance(run, list):
            continue
        before = seq[i - 1] if i > 0 else ()
        after = seq[i + 1] if i + 1 < len(seq) else ()
        assert isinstance(before, tuple) and isinstance(after, tuple)
        items = _items(run, clause)
        for j, item in enumerate(items):
            ways: Iterable[SignWay]
            if leading != trailing:  # the clause's directions all lead or all trail
                ways = before if leading else after
            elif leading and len(items) > 1 and j in (0, len(items) - 1):
                ways = before if j == 0 else after  # outward from the middle
            else:  # between two directions, or beside one in the middle: either
                ways = _scaled(before, 0.5) + _scaled(after, 0.5)
            rooms = tuple(s.spec for s in item if s.spec is not None)
            floors = tuple(f for s in item for f in s.floors)
            merged = _merge(ways)
            if not rooms and not floors:
                continue  # a name: what points at it points at no room
            if not merged and not floors and floor_way is None:
                continue  # rooms without a direction tell nothing
            out.append(SignClause(rooms, merged, floors, floor_way))
    return out


def _items(run: list[_Subject], clause: str) -> list[list[_Subject]]:
    """A run of subjects split where it turns from rooms (and floors) to names or back,
    and where a wide gap with no joiner parts two lists ("101-110   111-120")."""
    items: list[list[_Subject]] = []
    for s in run:
        if items and (items[-1][-1].kind == "name") == (s.kind == "name") \
                and not _WIDE_GAP.fullmatch(clause, items[-1][-1].end, s.start):
            items[-1].append(s)
        else:
            items.append([s])
    return items


#: A run of letters (two or more; a digit OCR read for a letter may sit inside it,
#: "Ro0ms") that may have lost the space to a number beside it.
_LETTERS = re.compile(r"[^\W\d_]+(?:\d[^\W\d_]+)*")
#: A dash or comma OCR doubled between the parts of a list or range ("9--15", "13,, 14").
_DOUBLED = re.compile(r"(?<=\w)(?:(-)-|(,)\s*,)(?=\s*\w)")


_NOUN_DASH = re.compile(r"\b(rooms?|rms?|nos?)-(?=\d)", re.IGNORECASE)


def _joiner(word: str) -> bool:
    """Whether ``word`` (lower case) is one a sign writes next to a number: a filler
    ("Rooms", "to"), a direction word or one OCR misread ("rght"), or such words run
    together ("tothe")."""
    if word in _FILLERS or word in _DIRECTION_WORDS or _misread_direction(word) is not None:
        return True
    return any(word[:i] in _FILLERS and _joiner(word[i:]) for i in range(2, len(word) - 1))


def _respace(text: str) -> str:
    """``text`` with the spaces OCR lost between a number and a word put back ("Rooms9-15",
    "9-15right", "114to the left") and its doubled dashes and commas read once: only
    where the word is one a sign writes next to a number (:func:`_joiner`) or has three
    or more letters, a lower-case one among them ("Roms7-15": an id's letters are
    capitals), and is not in capitals (a block's letters, "AB12") unless a long word
    ("ROOMS101"), so ids, floors ("2nd", "L2") and series ("3xx") are read as they
    are."""
    def space(m: re.Match[str]) -> str:
        word = fold_ocr(m.group())  # "Ro0ms" is Rooms
        if len(word) < 2:
            return m.group()
        before = m.start() > 0 and text[m.start() - 1].isdigit()
        after = m.end() < len(text) and text[m.end()].isdigit()
        if before and len(word) > 2 and word[0].isupper() and word[1:].islower() \
                and _joiner(word[1:]):
            return word[0] + " " + word[1:]  # an id's suite, then a word: "800Kto"
        if not (before or after) or (word.isupper() and len(word) < 4) or \
                not word.isalpha() or not (
                _joiner(word.lower()) or (len(word) >= 3 and not word.isupper()
                                          and word.strip("xX"))):
            return m.group()
        return (" " if before else "") + word + (" " if after else "")

    text = _DOUBLED.sub(lambda m: m.group(1) or m.group(2), _LETTERS.sub(space, text))
    # a room noun run into the dash of a range whose low end OCR lost: "Rooms-8 left"
    return _NOUN_DASH.sub(r"\1 -", text)


@lru_cache(maxsize=8192)
def parse_sign(text: str) -> tuple[SignClause, ...]:
    """The clauses of a sign's text that name rooms or floors, with their readings as
    written (headings ``ahead``/``behind`` unresolved; see :func:`read_sign`); cached."""
    text = _ABBREVIATIONS.sub(r"\1 ", fold_ocr(_respace(text.translate(DASHES))))
    text = _ELLIPSIS.sub(" to ", _NUMBER_SIGN.sub("", text))
    out: list[SignClause] = []
    for piece in _CLAUSE_SPLIT.split(text):
        # A line set out in blocks with wide gaps ("Fire exit ←    ← 401–450    451–488 →")
        # is read block by block when every block holds its own subject and direction.
        blocks = [b for b in _WIDE.split(piece) if b.strip()]
        if len(blocks) > 1 and all(_complete(b) for b in blocks):
            for block in blocks:
                out += _clauses(block)
        else:
            out += _clauses(piece)
    return tuple(out)


#: A number standing alone in sign text (no letter, dash or dot joined to it).
_NUMBER = re.compile(r"(?<![\w.-])\d+(?![\w.]|-\d)")
#: A range of plain numbers, or a dash and a number with nothing before ("Rooms -15").
_DASHED = re.compile(r"(?<![\w.-])(\d+)?-(\d+)(?![\w.-])")
#: The share of belief a repair takes from the text as read: a damaged or implausible
#: part of a reading is as likely what its repair says as what was read.
_REPAIR_SHARE = 0.5
#: At most this many texts for one reading (the repairs of several parts multiply).
_MAX_REPAIRS = 16


def _lost_dash(folded: str) -> list[tuple[int, int, list[str]]]:
    """Numbers of ``folded`` that may be ranges whose dash was lost (see :func:`repairs`):
    (start, end, the ranges each may be)."""
    options: list[tuple[int, int, list[str]]] = []
    for m in _NUMBER.finditer(folded):
        n = m.group()
        splits = [f"{n[:i]}-{n[i:]}" for i in range(1, len(n))
                  if n[i] != "0" and int(n[:i]) < int(n[i:]) and len(n) - 2 * i in (0, 1)]
        if splits:
            options.append((m.start(), m.end(), splits))
    # the widths of the numbers that could not have lost a dash
    maybe = {start for start, _, _ in options}
    widths = {len(m.group()) for m in re.finditer(r"\d+", folded) if m.start() not in maybe}
    out = []
    for start, end, splits in options:
        fits = [t for t in splits if t.index("-") in widths]
        if fits and end - start >= max(widths, default=end - start) + 2:
            out.append((start, end, fits))
    return out


#: A number and a dash with nothing after them ("Rooms 1- up"), not an arrow ("1->").
_OPEN_RANGE = re.compile(r"(?<![\w.-])(\d+)-(?![\w>=-])")


def _undoubled(number: str) -> list[str]:
    """``number`` with one of the digits OCR doubled read once."""
    return list(dict.fromkeys(number[:i] + number[i + 1:] for i in range(len(number) - 1)
                              if number[i] == number[i + 1]))


def _with_a_digit(number: str) -> set[int]:
    """The numbers ``number`` is with one digit put in (no leading zero)."""
    return {int(number[:i] + d + number[i:]) for i in range(len(number) + 1)
            for d in "0123456789" if not (i == 0 and d == "0")}


def _damaged_ranges(folded: str) -> list[tuple[int, int, list[str]]]:
    """Ranges of ``folded`` that no sign writes, and what each may have been (see
    :func:`repairs`): (start, end, the ranges)."""
    out: list[tuple[int, int, list[str]]] = []
    numbers = [(o.start(), int(o.group()), len(o.group())) for o in re.finditer(r"\d+", folded)]
    for m in [*_DASHED.finditer(folded), *_OPEN_RANGE.finditer(folded)]:
        others = [n for at, n, _ in numbers if not m.start() <= at < m.end()]
        widths = {w for at, _, w in numbers if not m.start() <= at < m.end()}
        low, high = m.group(1), m.group(2) if m.re is _DASHED else None
        fixed: str | None = None
        if high is None:  # the high end lost: below the sign's next number above
            above = [o for o in others if o > int(low)]
            if above:
                fixed = f"{low}-{min(above) - 1}"
        elif low is None:  # the low end lost: above the sign's numbers below the high one
            if folded[:m.start()].rstrip()[-1:] not in ("", ",", ":") and \
                    not folded[:m.start()].endswith(" "):
                continue
            below = [o for o in others if o < int(high)]
            if below:
                fixed = f"{max(below) + 1}-{high}"
        elif int(low) > int(high):  # falling: a digit doubled in the low end, or lost
            a = int(low)
            undoubled = [u for u in _undoubled(low) if int(u) < int(high)]
            # the high end one digit short: the least number above the low end it can be
            # with a digit put in ("101-16" for 101-106)
            longer = sorted(n for n in _with_a_digit(high) if n > a) \
                if len(high) + 1 == len(low) else []
            above = [o for o in others if o > a]
            if undoubled:
                fixed = f"{undoubled[0]}-{high}"
            elif longer:
                fixed = f"{low}-{longer[0]}"
            elif above:
                fixed = f"{low}-{min(above) - 1}"
            elif int(high) * 10 + 9 > a:
                fixed = f"{low}-{int(high) * 10 + 9}"
        elif widths and len(high) not in widths:  # rising, but a digit too wide
            fits = [u for u in _undoubled(high) if int(u) > int(low)
                    and (len(u) in widths or len(u) <= len(low) + 1)]
            if fits:
                fixed = f"{low}-{fits[0]}"
        if fixed is None and low is not None and high is not None \
                and len(low) + 1 == len(high) >= 3 and int(low) < int(high) \
                and " " not in m.group():
            # read as an id with a block ("37-329") on a sign with a range of plain
            # numbers as wide as its high end, and no other id of that block: or the
            # low end lost a digit, the
            # least number it can be with one put in between the sign's numbers below
            # the high end and the high end (317-329, after 301-315)
            pairs = [(o.group(1) or "", o.group(2)) for o in _DASHED.finditer(folded)
                     if o.start() != m.start()]
            plain = any(len(a) == len(b) == len(high) for a, b in pairs) and \
                not any(a == low for a, _ in pairs)  # a block repeats: "4-108, 4-120"
            below = [o for o in others if o < int(high) and len(str(o)) == len(high)]
            longer = sorted(n for n in _with_a_digit(low)
                            if plain and below and max(below) < n < int(high))
            if longer:
                fixed = f"{longer[0]}-{high}"
        if fixed is not None:
            out.append((m.start(), m.end(), [fixed]))
    return out


#: A full stop between two numbers ("Rooms 7. 8 right"): OCR reads a comma as one.
_STOP_IN_LIST = re.compile(r"(?<=\d)\.(?=\s*\d)")
#: Letters that look like digits standing alone in a list of numbers ("9, IO left").
_LETTERS_IN_LIST = re.compile(r"(?<=\d[,&]\s)[OoIl|]{1,3}(?![\w-])|(?<=\d[,&])[OoIl|]{1,3}"
                              r"(?![\w-])|(?<![\w-])[OoIl|]{1,3}(?=\s?[,&]\s?\d)")
#: A number's last capital that looks like a digit ("Rooms 1Z left").
_DIGIT_SUITE = re.compile(r"(?<![\w.-])(\d+)([OISBZG])(?![\w-])")
#: What is left of a direction word OCR cut short after the rooms it sends ("12 u.").
_FRAGMENT = re.compile(r"(?:(?<=\d)|(?<=\d-))\s?([a-z]{1,2})(?=\s*(?:[.;,|]|$))")
#: The plain direction words a fragment may be left of.
_PLAIN = ("up", "down", "left", "right")


def _misread_punctuation(folded: str) -> list[tuple[int, int, list[str]]]:
    """Commas OCR read as full stops between numbers, and letters standing for digits in
    a list of numbers (see :func:`repairs`)."""
    out = [(m.start(), m.end(), [","]) for m in _STOP_IN_LIST.finditer(folded)]
    out += [(m.start(), m.end(), [as_digits(m.group())])
            for m in _LETTERS_IN_LIST.finditer(folded)]
    if not re.search(r"\d[A-Z](?![\w-])", _DIGIT_SUITE.sub("", folded)):
        # a capital after a number, where no other id of the sign has a suite
        out += [(m.start(), m.end(), [m.group(1) + as_digits(m.group(2))])
                for m in _DIGIT_SUITE.finditer(folded)]
    return out


def _fragments(folded: str) -> list[tuple[int, int, list[str]]]:
    """Direction words cut to a letter or two after a clause's rooms ("Rooms 1-5, 12 u."):
    the plain word the letters are left of, when only one is (see :func:`repairs`)."""
    out = []
    for m in _FRAGMENT.finditer(folded):
        frag = m.group(1)
        if frag in _FILLERS or frag in _WORD_DIRS:
            continue
        words = [w for w in _PLAIN if _subsequence(frag, w)]
        if len(words) == 1:
            out.append((m.start(1), m.end(1), words))
    return out


def _subsequence(part: str, word: str) -> bool:
    letters = iter(word)
    return all(ch in letters for ch in part)


@lru_cache(maxsize=4096)
def repairs(text: str) -> tuple[tuple[str, float], ...]:
    """The texts a sign read with doubt (OCR) may have said, each with its probability
    (summing to 1; the text as read first). Each part that OCR damaged in a way no sign
    is written, or made implausible, may have been what its repair says (share
    :data:`_REPAIR_SHARE`, split evenly over the repairs of that part):

    * a range whose dash was lost reads as one number ("Rooms 9-15" as "Rooms 915",
      "101-106" as "101106"): a number two or more digits wider than every other number
      of the text, that splits into a rising pair, the first of a width the others have
      and the second as wide or a digit wider;
    * a range that falls ("7-1", "1088-110", "101-16"): a digit the low end doubled
      (1088 for 108), else one the high end lost (the least number above the low end it
      can be with a digit put in, when it is a digit short: 106 for "16"; else up to
      just below the next number the sign names above its low end, for a sign parts
      its rooms among its clauses; else to the high end with a digit more);
    * a range whose high end is of a width no other number of the sign has, and read
      once a digit it doubled ("101-1088"), as wide as others are;
    * a range whose low end was lost ("Rooms -15"): from just above the highest number
      the sign names below the high end; whose high end was lost ("Rooms 1- up"): up
      to just below the next number it names above the low end;
    * a full stop between two numbers ("Rooms 7. 8 right") may be a comma, letters that
      look like digits alone in a list ("9, IO") digits, and a capital after a number
      ("1Z") a digit where no other id of the sign has a suite;
    * a letter or two after a clause's rooms ("Rooms 1-5, 12 u."), what is left of the
      one plain direction word (up, down, left, right) they can be left of.

    Text read without doubt is never repaired: a sign may well name room 915 beside
    rooms 1-6."""
    folded = fold_ocr(_respace(text.translate(DASHES)))
    options = sorted(_lost_dash(folded) + _damaged_ranges(folded)
                     + _misread_punctuation(folded) + _fragments(folded))
    out: list[tuple[str, float]] = [(folded, 1.0)]
    taken = 0
    for start, end, fixes in options:
        if start < taken:
            continue  # overlaps a part already repaired
        taken = end
        grown: list[tuple[str, float]] = []
        for t, p in out:
            shift = len(t) - len(folded)  # what the earlier repairs added
            grown.append((t, p * (1.0 - _REPAIR_SHARE)))
            for fix in fixes:
                grown.append((t[:start + shift] + fix + t[end + shift:],
                              p * _REPAIR_SHARE / len(fixes)))
        out = grown
        if len(out) >= _MAX_REPAIRS:
            break
    return tuple(out) if len(out) > 1 else ((text, 1.0),)


def _complete(block: str) -> bool:
    """Whether a block of text holds a subject and a direction of its own."""
    tokens = _tokens(block)
    return any(isinstance(t, _Dirs) for t in tokens) and \
        any(isinstance(t, _Subject) for t in tokens)


def resolve_heading(heading: Heading, *, facing: Direction | None = None,
                    others: Iterable[Direction] = (), axis: Axis | None = None
                    ) -> tuple[Direction, ...]:
    """The map directions a heading can be, equally likely.

    A map direction is itself. ``ahead`` is the sign's ``facing`` (the way its reader
    faces) and ``behind`` the opposite. Without a facing, a reader-relative heading is
    none of ``others`` (the ways the sign's other clauses send their rooms: a sign sends
    different rooms different ways) and lies along ``axis`` (the corridor's, when the
    caller knows it; ignored when the others rule both its ways out); with all four ways
    left it is not read (an empty tuple).
    """
    on_map = _on_map(heading)
    if on_map is not None:
        return (on_map,)
    if facing is not None:
        return (facing,) if heading == "ahead" else (OPPOSITE[facing],)
    ruled_out = set(others)
    left = [d for d in DIRECTIONS if d not in ruled_out]
    along = [d for d in left if axis is not None and AXIS[d] == axis]
    if along:
        left = along
    return tuple(left) if len(left) < len(DIRECTIONS) else ()


@lru_cache(maxsize=8192)
def read_sign(text: str, facing: Direction | None = None, axis: Axis | None = None
              ) -> tuple[SignClause, ...]:
    """:func:`parse_sign` with every reading in map directions (:func:`resolve_heading`):
    a reader-relative heading against ``facing``, else the other clauses' sure ways and
    the corridor's ``axis``; a clause naming the same rooms as another sure one reads as
    that one. A heading with no map direction left is dropped (the clause may then have
    no reading: it gives no evidence)."""
    clauses = parse_sign(text)
    sure: list[tuple[tuple[RoomSpec, ...], Direction]] = []
    for c in clauses:
        way = _on_map(c.sure.heading) if c.rooms and c.sure is not None else None
        if way is not None:
            sure.append((c.rooms, way))
    out: list[SignClause] = []
    for clause in clauses:
        if all(w.heading not in _READER for w in clause.ways):
            out.append(clause)
            continue
        same = {h for rooms, h in sure if rooms == clause.rooms}
        others = [h for rooms, h in sure if rooms != clause.rooms]
        ways: list[SignWay] = []
        for w in clause.ways:
            if w.heading not in _READER:
                ways.append(w)
                continue
            dirs: tuple[Direction, ...]
            if facing is None and len(same) == 1 and w.heading == "ahead":
                dirs = tuple(same)
            else:
                dirs = resolve_heading(w.heading, facing=facing, others=others, axis=axis)
            for d in dirs:
                then = w.then if w.then is not None and AXIS[w.then] != AXIS[d] else None
                ways.append(SignWay(d, then, w.weight / len(dirs)))
        out.append(SignClause(clause.rooms, _merge(ways), clause.floors, clause.floor_way))
    return tuple(out)


def clause_for(text: str, goal: RoomId, facing: Direction | None = None,
               axis: Axis | None = None) -> SignClause | None:
    """The clause of a sign that names ``goal`` and has a reading (read with
    :func:`read_sign`), the most specific when several do (an id before a range, a
    shorter range before a longer one, a block last); ``None`` when none does."""
    best: tuple[float, int, SignClause] | None = None
    for i, clause in enumerate(read_sign(text, facing, axis)):
        if not clause.ways:
            continue
        spans = [spec.span for spec in clause.rooms if spec.contains(goal)]
        if spans and (best is None or (min(spans), i) < best[:2]):
            best = (min(spans), i, clause)
    return best[2] if best is not None else None


def rooms_named(clause: SignClause, rooms: Iterable[str]) -> list[str]:
    """The ids among ``rooms`` (a map's) that ``clause`` names, in their order."""
    return [r for r in rooms if clause.names(parse_room(r))]


# -- writing ---------------------------------------------------------------------------------

_WORDS: dict[Direction, str] = {"up": "upwards", "down": "downwards", "left": "to the left",
                                "right": "to the right"}
_COMPASS_OUT: dict[Direction, str] = {"up": "northward", "down": "south", "left": "westwards",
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
        return f"{noun} {rooms} {_COMPASS_OUT[direction]}"
    if style == "compound":
        return f"{noun} {rooms} {direction}" + (f" {_THEN[then]}" if then else "")
    arrows = {"left": "<-", "right": "->", "up": "^", "down": "v"} if style == "arrows" \
        else {"left": "←", "right": "→", "up": "↑", "down": "↓"}
    if direction == "right":
        return f"{rooms} {arrows[direction]}"
    return f"{arrows[direction]} {rooms}"


def compose_link_clause(what: str, floors: Sequence[int], direction: Direction,
                        style: SignStyle, *, floor_word: str = "Floor") -> str:
    """A clause sending the reader to stairs or lifts: ``what`` ("Lifts", "Stairs") to
    ``floors`` (the floors it serves), sent ``direction``, written as ``style`` writes
    rooms; it reads back as a clause of those floors and that way (no rooms)."""
    lo, hi = min(floors), max(floors)
    span = f"{floor_word}s {lo}-{hi}" if hi > lo else f"{floor_word} {lo}"
    if style in ("words", "prefix", "compass", "compound"):
        way = _COMPASS_OUT[direction] if style == "compass" else \
            direction if style == "compound" else _WORDS[direction]
        return f"{what} to {span.lower()} {way}"
    if style == "short":
        return f"{what}, {span} {direction}."
    arrows = {"left": "<-", "right": "->", "up": "^", "down": "v"} if style == "arrows" \
        else {"left": "←", "right": "→", "up": "↑", "down": "↓"}
    if direction == "right":
        return f"{what}, {span} {arrows[direction]}"
    return f"{arrows[direction]} {what}, {span}"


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
        number, suite = room_key(run[0]) if run else (0, "")
        if len(run) >= min_run and not (suite and number in plain):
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
    number, suite = room_key(room)
    return (number, "suite") if suite else (number // 100, "")
