"""Goal extraction: the room id named by a command ("Go to Room 621" -> "621").

Handles "Go to Room 621", "find room 641L please", "take me to 45-621", "navigate to
office 600B", "Room 12.", "go to room #621", "room number 621", "Go to room 1A-105",
"find 1D-103.C", "room 2.14", en/em dashes in ids ("45–621"): the ids of
:mod:`signnav.text.rooms`' grammar. An id after a word such as "room" wins over a bare
number elsewhere.
"""

from __future__ import annotations

import re

from signnav.errors import GoalError
from signnav.text.rooms import DASHES, ID_PATTERN

__all__ = ["GOAL_ID", "extract_goal", "is_room_id"]

_ID = ID_PATTERN
GOAL_ID = re.compile(r"^" + _ID + r"$", re.IGNORECASE)
_WORDS = (r"(?:room|office|suite|lab|laboratory|classroom|ward|bay|unit|theatre|rm\.?"
          r"|number|no\.?|nr\.?|salle|sala|zimmer|raum)")
_AFTER_WORD = re.compile(
    r"\b" + _WORDS + r"(?:\s+(?:number|no\.?|nr\.?))?\s*[#:]?\s*(" + _ID + r")(?![\w-])",
    re.IGNORECASE,
)
_BARE = re.compile(r"(?<![\w-])(" + _ID + r")(?![\w-])", re.IGNORECASE)


def is_room_id(text: str) -> bool:
    """Whether ``text`` has the shape of a room id (as a model's answer must)."""
    return bool(GOAL_ID.match(text.strip().translate(DASHES)))


def extract_goal(command: str) -> str:
    """The room id in ``command`` (upper case); a :class:`GoalError` when it names none."""
    text = command.strip().translate(DASHES)
    m = _AFTER_WORD.search(text)
    if m is None:
        m = next((b for b in _BARE.finditer(text) if any(ch.isdigit() for ch in b.group(1))),
                 None)
    if m is not None:
        return m.group(1).upper()
    raise GoalError(f"no room id in the command {command!r}; say which room, e.g. 'Go to room 621'")
