"""Room ids: parsing, sorting and matching a goal against an id.

A room id is ``[prefix-]number[suffix]``: ``621``; ``641A`` (a suite: the letter sits in
its number's place); ``45-621`` (a building or floor prefix, which signs drop); ``B12``
(a letter prefix). Ids compare in canonical form: upper case, no spaces, every dash
(``–``, ``—``, ``−``) written ``-``.

One matching rule serves the whole package: two ids name the same room when their
numbers and suffixes are equal and their prefixes agree where both have one, so the goal
``621`` matches the label ``45-621`` and the goal ``45-621`` matches a sign's ``621``;
``641`` is not ``641A``. Ids without a number ("Lobby") match only themselves.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

__all__ = [
    "DASHES",
    "ID_PATTERN",
    "RoomId",
    "bare_id",
    "normalise_room",
    "parse_room",
    "room_key",
    "room_matches",
]

#: Translation table writing every dash-like character as ``-``.
DASHES = str.maketrans({"\u2013": "-", "\u2014": "-", "\u2012": "-", "\u2212": "-",
                        "\u2010": "-", "\u2011": "-"})
_SPACE = re.compile(r"\s+")
# The room-id grammar, written once: an optional prefix (up to three letters, a dash
# optional, then any groups of digits each ending in a dash: ``B-``, ``B12-``, ``45-``,
# ``1-2-``), the room's number, and an optional letter (``641A``).
_PREFIX = r"(?:[A-Za-z]{1,3}-?)?(?:\d+-)*"
_NUMBER = r"\d+"
_SUFFIX = r"[A-Za-z]?"
#: A room id in running text (unanchored), any case: the grammar :func:`parse_room` reads.
ID_PATTERN = _PREFIX + _NUMBER + _SUFFIX
_ROOM = re.compile(rf"^(?P<prefix>{_PREFIX})(?P<number>{_NUMBER})(?P<suffix>{_SUFFIX})$")
_LAST = 1 << 30  # sort position of ids without a number


def normalise_room(room: str) -> str:
    """Canonical form of a room id for comparison: upper case, no spaces, ``-`` dashes."""
    return _SPACE.sub("", room).translate(DASHES).upper()


@dataclass(frozen=True, slots=True)
class RoomId:
    """A parsed room id; ``number`` is ``None`` when the id has no number ("Lobby")."""

    text: str
    prefix: str
    number: int | None
    suffix: str

    @property
    def bare(self) -> str:
        """The id without a building/floor prefix, as signs write it: ``45-621`` -> ``621``."""
        return self.text.rsplit("-", 1)[-1]

    @property
    def order(self) -> tuple[int, str]:
        """Sort key along the numbering: (number, suffix); ids without a number sort last."""
        if self.number is None:
            return (_LAST, self.text)
        return (self.number, self.suffix)

    @property
    def key(self) -> float:
        """A position along the numbering as a float: 641A -> 641.04, 641 -> 641.0."""
        if self.number is None:
            return float("nan")
        return self.number + ((ord(self.suffix) - 64) / 27 if self.suffix else 0.0)

    @property
    def odd(self) -> bool:
        return bool(self.number is not None and self.number % 2)

    def matches(self, other: RoomId) -> bool:
        """Same room: same number and suffix, and the same prefix where both have one."""
        if self.number is None or other.number is None:
            return self.text == other.text
        return (self.number == other.number and self.suffix == other.suffix
                and (not self.prefix or not other.prefix or self.prefix == other.prefix))


@lru_cache(maxsize=16384)
def parse_room(text: str) -> RoomId:
    """Parse a room id; cached per text."""
    t = normalise_room(text)
    m = _ROOM.match(t)
    if m is None or len(m.group("number")) > 15:  # longer: no number a float holds exactly
        return RoomId(t, "", None, "")
    prefix = m.group("prefix").removesuffix("-")
    return RoomId(t, prefix, int(m.group("number")), m.group("suffix"))


def bare_id(room: str) -> str:
    """The id without a building/floor prefix: ``45-621`` -> ``621``."""
    return parse_room(room).bare


def room_key(room: str) -> tuple[int, str]:
    """Sort key of a room id's bare id: (number, suffix); ids without a number sort last."""
    return parse_room(bare_id(room)).order


def room_matches(label: str, goal: str) -> bool:
    """Whether the room id ``label`` names the goal room ``goal`` (see the module doc)."""
    return parse_room(label).matches(parse_room(goal))
