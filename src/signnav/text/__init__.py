"""The one text layer: room ids, the sign grammar and goal commands.

A leaf of the package (it imports nothing from signnav but :mod:`signnav.errors`): the
world, the building generator and the reasoners all read and write text through it.

* :mod:`signnav.text.rooms`: room ids (:class:`RoomId`), sorting and matching;
* :mod:`signnav.text.signs`: the sign grammar, read (:func:`parse_sign`) and written
  (:func:`compose_clause`);
* :mod:`signnav.text.goals`: the room a command names (:func:`extract_goal`).
"""

from __future__ import annotations

from signnav.text.goals import extract_goal, is_room_id
from signnav.text.rooms import RoomId, bare_id, normalise_room, parse_room, room_key, room_matches
from signnav.text.signs import (
    SIGN_STYLES,
    Direction,
    Heading,
    RoomSpec,
    SignClause,
    SignStyle,
    clause_for,
    compose_clause,
    compose_sign_text,
    format_rooms,
    parse_sign,
    rooms_named,
)

__all__ = [
    "SIGN_STYLES",
    "Direction",
    "Heading",
    "RoomId",
    "RoomSpec",
    "SignClause",
    "SignStyle",
    "bare_id",
    "clause_for",
    "compose_clause",
    "compose_sign_text",
    "extract_goal",
    "format_rooms",
    "is_room_id",
    "normalise_room",
    "parse_room",
    "parse_sign",
    "room_key",
    "room_matches",
    "rooms_named",
]
