"""Room ids as buildings write them: one grammar, its parts, sorting and matching.

A room id is ``[block-][floor.]number[suite]``:

* ``621``, ``8``: a number;
* ``641A``, ``1D-103.C``, ``103.2``: a **suite** of a number, a letter after it or a
  letter or one or two digits after a dot;
* ``45-621``, ``4-108``, ``1A-105``, ``B2-14``, ``E1-203``, ``B-12``, ``B12``, ``A101``:
  a **block** before the number (a building, wing, block or floor part: letters and
  digits, then a dash; letters alone may run into the number), which signs often drop;
* ``2.14``, ``12.105``: a **floor**, a dot, then the room's number on that floor (one or
  two digits before the dot, two or three after it).

Ids compare in canonical form: upper case, no spaces, every dash (``–``, ``—``, ``−``)
written ``-``. :data:`ID_PATTERN` is the same grammar for ids in running text (commands,
sign text): one grammar serves labels, goals and signs.

One matching rule serves the whole package: two ids name the same room when their
numbers and suites are equal and their blocks (and floors written with a dot) agree
where both have one, so the goal ``621`` matches the label ``45-621`` and the goal
``45-621`` matches a sign's ``621``; ``641`` is not ``641A``; ``A-111`` is not
``D-111``. Ids without a number ("Lobby") match only themselves.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from signnav.errors import require

__all__ = [
    "DASHES",
    "ID_PATTERN",
    "RoomId",
    "as_digits",
    "bare_id",
    "fold_ocr",
    "normalise_room",
    "parse_room",
    "room_key",
    "room_matches",
]

#: Translation table writing every dash-like character as ``-``.
DASHES = str.maketrans({"\u2013": "-", "\u2014": "-", "\u2012": "-", "\u2212": "-",
                        "\u2010": "-", "\u2011": "-"})
_SPACE = re.compile(r"\s+")


def _grammar(named: bool) -> str:
    """The room-id grammar as a regular expression (upper case; see the module doc).

    ``named``: with the named groups ``block``, ``letters``, ``floor``, ``number`` and
    ``suite`` (to parse one id), else without (to find ids inside longer patterns)."""
    def group(name: str, body: str) -> str:
        return f"(?P<{name}>{body})" if named else f"(?:{body})"

    part = r"(?:[A-Z]{1,3}\d{0,3}|\d{1,4}[A-Z]{0,2})"
    block = group("block", part + r"(?:-" + part + r")*") + "-"
    letters = group("letters", r"[A-Z]{1,3}") + r"(?=\d)"
    floor = group("floor", r"\d{1,2}") + r"\.(?=\d{2,3}(?!\d))"
    number = group("number", r"\d+")
    suite = group("suite", r"[A-Z](?![A-Z])|\.[A-Z0-9]{1,2}(?![A-Z0-9])")
    return f"(?:{block}|{letters})?(?:{floor})?{number}(?:{suite})?"


#: A room id in running text (unanchored, no groups): the language of :func:`parse_room`;
#: compile it with ``re.IGNORECASE``.
ID_PATTERN = _grammar(named=False)
_ROOM = re.compile(r"^" + _grammar(named=True) + r"$")
_LAST = 1 << 30  # sort position of ids without a number


#: Letters OCR reads in a digit's place, and the digit ("6O1" is 601, "62l" is 621).
_AS_DIGIT = str.maketrans({"O": "0", "o": "0", "I": "1", "l": "1", "|": "1", "S": "5",
                           "B": "8", "Z": "2", "G": "6"})


def as_digits(text: str) -> str:
    """``text`` with every letter OCR reads in a digit's place read as that digit
    ("IO" -> "10", "1Z" -> "12")."""
    return text.translate(_AS_DIGIT)


#: Digits OCR reads in a letter's place ("1eft" is left, "Ro0ms" is Rooms).
_AS_LETTER = str.maketrans({"0": "o", "1": "l", "5": "s", "8": "b", "2": "z", "6": "g"})
_RUN = re.compile(r"[0-9A-Za-z|]+")
_DIGITISH = frozenset("0123456789")
_ORDINAL = re.compile(r"^\d+(?:st|nd|rd|th)$")


def _fold_run(run: str) -> str:
    digits = sum(ch in _DIGITISH for ch in run)
    letters = sum(ch.isalpha() for ch in run)
    out = list(run)
    if digits >= 2:
        for i, ch in enumerate(run):
            between = 0 < i < len(run) - 1 and run[i - 1] in _DIGITISH \
                and run[i + 1] in _DIGITISH
            # a last lower-case o or l after a digit is a misread digit (a suite's letter
            # is upper case, and may be I or O)
            last = i == len(run) - 1 and i > 0 and run[i - 1] in _DIGITISH and ch in "ol|"
            if ch in "OoIl|SBZG" and (between or last):
                out[i] = ch.translate(_AS_DIGIT)
    if digits and len(run) > 1 and run[1] in _DIGITISH and (
            run[0] in "ol|" or (run[0] in "IO" and run[1:].isdigit())):
        # and a first one before a digit ("l2" is 12, "7-l0" is 7-10), or a capital I or
        # O before digits only ("101-I06": buildings leave I and O out of their blocks'
        # letters, for they read as 1 and 0)
        out[0] = run[0].translate(_AS_DIGIT)
    elif digits >= 2:
        pass
    elif digits and (letters >= 3 or (letters >= 2 and run.lower() == run
                                      and not _ORDINAL.match(run))):
        # (a word of lower-case letters may be short, "d0n", "0wn": an id's letters are
        # upper case, and "2nd" is an ordinal)
        for i, ch in enumerate(run):
            before = run[i - 1].isalpha() if i > 0 else False
            after = run[i + 1].isalpha() if i + 1 < len(run) else False
            if ch in "012568" and ((before and after) or (i == 0 and after)):
                out[i] = ch.translate(_AS_LETTER)
    return "".join(out)


#: A lone letter that looks like a digit at one end of a range of numbers ("1-G", "I-6").
_RANGE_END = re.compile(r"(?<=\d-)[OoIl|SBZG](?![\w-])|(?<![\w-])[OoIl|](?=-\d)")
#: A range whose high end carries a letter that looks like a digit ("7-1S"): read as its
#: digit when only that makes the range run upward (a suite's letter is on both ends).
_RANGE_SUITE = re.compile(r"(?<![\w-])(\d+)-(\d+)([OISBZG])(?![\w-])")


def _range_suite(m: re.Match[str]) -> str:
    low, high, letter = m.group(1), m.group(2), m.group(3)
    folded = high + letter.translate(_AS_DIGIT)
    if int(low) >= int(high) and int(low) < int(folded):
        return f"{low}-{folded}"
    return m.group()


def fold_ocr(text: str) -> str:
    """``text`` with the characters OCR confuses put back where their neighbours tell:
    a letter between digits (or a lower-case o or l last after one) is the digit it looks like
    ("6O1-62l" -> "601-621"), as is a lone one at a range's end ("1-G", "I-6") or last
    on a range's high end when only the digit makes it run upward ("7-1S"), and a digit
    inside a word of three or more letters the letter ("1eft" -> "left"). Text that OCR
    did not touch is left as it is."""
    text = _RUN.sub(lambda m: _fold_run(m.group()), text)
    text = _RANGE_END.sub(lambda m: m.group().translate(_AS_DIGIT), text)
    return _RANGE_SUITE.sub(_range_suite, text)


def normalise_room(room: str) -> str:
    """Canonical form of a room id for comparison: upper case, no spaces, ``-`` dashes."""
    return _SPACE.sub("", room).translate(DASHES).upper()


@dataclass(frozen=True, slots=True)
class RoomId:
    """A parsed room id; ``number`` is ``None`` when the id has no number ("Lobby").

    Attributes:
        text: The canonical id.
        block: The building, wing or block part before the number ("1A", "45", "B"; "").
        number: The room's number.
        suite: A suite of that number ("A" of 641A, "C" of 1D-103.C; "").
        floor: The floor when the id writes one with a dot ("2.14": 2), else ``None``;
            :attr:`level` also reads the usual hundreds.
    """

    text: str
    block: str
    number: int | None
    suite: str
    floor: int | None = None

    @property
    def bare(self) -> str:
        """The id without its block, as signs write it: ``45-621`` -> ``621``."""
        if not self.block or self.number is None:
            return self.text
        return self.text[len(self.block):].lstrip("-")

    @property
    def level(self) -> int | None:
        """The floor the id says: a dotted floor ("2.14": 2), else the hundreds of a
        number of three or more digits (the usual convention: 214 and 1A-214 are on
        floor 2, 6061 on 60), else ``None``."""
        if self.floor is not None:
            return self.floor
        if self.number is not None and self.number >= 100:
            return self.number // 100
        return None

    @property
    def order(self) -> tuple[int, str]:
        """Sort key along the numbering: (number, suite); ids without a number sort last."""
        if self.number is None:
            return (_LAST, self.text)
        return (self.number, self.suite)

    @property
    def key(self) -> float:
        """A position along the numbering as a float: 641A -> 641.04, 641 -> 641.0."""
        if self.number is None:
            return float("nan")
        return self.number + (_suite_rank(self.suite) / 27 if self.suite else 0.0)

    @property
    def odd(self) -> bool:
        return bool(self.number is not None and self.number % 2)

    def same_place(self, other: RoomId) -> bool:
        """Whether the two ids can be of one block and floor: blocks, and floors written
        with a dot, agree where both have one."""
        return ((not self.block or not other.block or self.block == other.block)
                and (self.floor is None or other.floor is None or self.floor == other.floor))

    def matches(self, other: RoomId) -> bool:
        """Same room: same number and suite, and :meth:`same_place`."""
        if self.number is None or other.number is None:
            return self.text == other.text
        return (self.number == other.number and self.suite == other.suite
                and self.same_place(other))


def _suite_rank(suite: str) -> int:
    """A suite's place after its number: A-Z are 1-26, a digit its value."""
    ch = suite[0]
    return int(ch) if ch.isdigit() else ord(ch) - 64


@lru_cache(maxsize=16384)
def parse_room(text: str) -> RoomId:
    """Parse a room id (see the module doc; read through :func:`fold_ocr`); cached per
    text."""
    t = normalise_room(fold_ocr(text))
    m = _ROOM.match(t)
    if m is None or len(m.group("number")) > 15:  # longer: no number a float holds exactly
        return RoomId(t, "", None, "")
    block = m.group("block") or m.group("letters") or ""
    floor = m.group("floor")
    suite = (m.group("suite") or "").lstrip(".")
    return RoomId(t, block, int(m.group("number")), suite,
                  int(floor) if floor is not None else None)


def bare_id(room: str) -> str:
    """The id without its block: ``45-621`` -> ``621``."""
    return parse_room(room).bare


def room_key(room: str) -> tuple[int, str]:
    """Sort key of a room id's bare id: (number, suite); ids without a number sort last."""
    return parse_room(bare_id(room)).order


def room_matches(label: str, goal: str) -> bool:
    """Whether the room id ``label`` names the goal room ``goal`` (see the module doc)."""
    require(label, str, "room_matches(): label", "a room id (a str)")
    require(goal, str, "room_matches(): goal", "a room id (a str)")
    return parse_room(label).matches(parse_room(goal))
