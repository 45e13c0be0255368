"""Goal extraction: the room id named by a command ("Go to Room 621" -> "621")."""

from __future__ import annotations

import re

from signnav.errors import GoalError

__all__ = ["extract_goal"]

# A room id: digits with optional building/floor prefixes ("45-621") and a letter suffix
# ("641A"), or the id after a word such as "room" / "office".
_AFTER_WORD = re.compile(
    r"\b(?:room|office|suite|lab|rm\.?|number|no\.?)\s*#?\s*([A-Za-z]?\d[\w-]*)", re.IGNORECASE
)
_BARE = re.compile(r"(?<![\w-])(\d+(?:-\d+)*[A-Za-z]?|[A-Za-z]\d+[A-Za-z]?)(?![\w-])")


def extract_goal(command: str) -> str:
    """The room id in ``command``; a :class:`GoalError` when it names none."""
    text = command.strip()
    m = _AFTER_WORD.search(text)
    if m:
        return m.group(1).rstrip("-").upper()
    m = _BARE.search(text)
    if m:
        return m.group(1).upper()
    raise GoalError(f"no room id in the command {command!r}; say which room, e.g. 'Go to room 621'")
