"""The floor a command names: "Go to room 14 on floor 2", "1D-208, level 2", "2nd floor".

Read with the sign grammar's words for floors (:mod:`signnav.text.signs`: ``Floor 2``,
``Level 2``, ``2F``, ``2nd floor``, ``Ground floor``, ...).
"""

from __future__ import annotations

from signnav.text.signs import parse_sign

__all__ = ["command_floors"]


def command_floors(command: str) -> tuple[int, ...]:
    """The floor numbers ``command`` names, in order, each once (``()`` for none)."""
    out: list[int] = []
    for clause in parse_sign(command):
        for floor in clause.floors:
            if floor not in out:
                out.append(floor)
    return tuple(out)
