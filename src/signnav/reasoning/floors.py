"""Which level the goal is on: read from its id, the ids seen on each floor, and signs.

A building numbers its floors into its room ids by a convention the reader does not know
beforehand: the hundreds (214 on floor 2), the thousands (4205 on floor 4), a dotted floor
(2.14), a digit of the block (B2-14 on floor 2), the leading number of the block. Each
convention reads a floor from an id's parts (the room-id grammar's block, number and
dotted floor: :func:`signnav.text.rooms.parse_room`); a convention is believed as far as
it reads the floors the agent has seen rooms on (it always knows its own floor), starting
from a prior that favours the common ones. The goal's floor is then each convention's
reading of the goal, weighted by that belief, with a little doubt left for every level.

Signs weigh in on top: a clause that names the goal and floors ("Floor 2: Rooms 201-239",
a directory board) puts it on those floors; ``upstairs``/``downstairs`` above or below the
sign's floor. A floor the agent searched to the end without seeing the goal is ruled out.
A floor the command names ("room 14 on floor 2") settles it.

The reading is evidence with its doubt (a probability a level), never a plan.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, Protocol, runtime_checkable

from signnav.agent.levels import LevelSnapshot
from signnav.text.rooms import RoomId, parse_room
from signnav.text.signs import parse_sign

__all__ = [
    "CONVENTIONS",
    "FloorReading",
    "LevelPrediction",
    "LevelReasoner",
    "conventions_believed",
    "read_floor",
]

FloorEvidence = Literal["command", "sign", "ids", "none"]

#: How often a convention's reading of a seen room's floor is right when the convention
#: is the building's (a few rooms break any rule), and how often by chance when it is not.
_HIT, _MISS = 0.9, 0.1
#: Rooms of one floor are not independent witnesses (they share the floor's numbering):
#: one floor's rooms count as at most this many observations.
_PER_FLOOR = 6.0
#: The doubt every reading keeps, spread over the levels (a building may break its rule).
_DOUBT = 0.05
#: How much a sign naming the goal and some floors leaves to the other floors.
_SIGN_ELSEWHERE = 0.02
#: What is left of a level searched to the end without seeing the goal.
_EXHAUSTED = 1e-3

_TRAILING = re.compile(r"(\d+)$")
_LEADING = re.compile(r"^(\d+)")


def _dotted(room: RoomId) -> int | None:
    return room.floor


def _hundreds(room: RoomId) -> int | None:
    if room.floor is not None or room.number is None:
        return None
    return room.number // 100


def _thousands(room: RoomId) -> int | None:
    if room.floor is not None or room.number is None or room.number < 1000:
        return None
    return room.number // 1000


def _block_digits(room: RoomId) -> int | None:
    m = _TRAILING.search(room.block)
    return int(m.group(1)) if m and not room.block.isdigit() else None


def _block_number(room: RoomId) -> int | None:
    m = _LEADING.match(room.block)
    return int(m.group(1)) if m else None


@dataclass(frozen=True, slots=True)
class LevelPrediction:
    """A backend's answer to "which level is the goal on": a level (index), why, and how
    sure it is when it says (``probs``: a probability a level)."""

    level: int
    reasoning: str = ""
    probs: tuple[float, ...] | None = None


@runtime_checkable
class LevelReasoner(Protocol):
    """A backend that answers "which level" itself (a model, or a measuring device)."""

    def predict_level(self, snapshot: LevelSnapshot, goal: str) -> LevelPrediction: ...


@dataclass(frozen=True, slots=True)
class Convention:
    """A way a building writes the floor into its ids, and how common it is."""

    name: str
    read: Callable[[RoomId], int | None]
    prior: float


#: The conventions, with priors from how buildings usually number: the hundreds most
#: often; a dotted floor is written only by buildings that mean it.
CONVENTIONS: tuple[Convention, ...] = (
    Convention("dotted floor", _dotted, 0.9),
    Convention("hundreds", _hundreds, 0.5),
    Convention("thousands", _thousands, 0.15),
    Convention("block digit", _block_digits, 0.15),
    Convention("block number", _block_number, 0.1),
)


@dataclass(frozen=True, slots=True)
class FloorReading:
    """Where the goal's level is read to be.

    Attributes:
        probs: A probability for each level (summing to 1).
        evidence: The strongest evidence used: the command, a sign, the ids, or none.
        reasoning: A short account for people.
    """

    probs: tuple[float, ...]
    evidence: FloorEvidence
    reasoning: str

    @property
    def level(self) -> int:
        """The most probable level (the lowest of equals)."""
        return max(range(len(self.probs)), key=lambda i: (self.probs[i], -i))

    @property
    def confidence(self) -> float:
        return self.probs[self.level]


def conventions_believed(snapshot: LevelSnapshot) -> dict[str, float]:
    """Each convention's belief after the rooms seen on each floor (summing to 1)."""
    logs: dict[str, float] = {}
    for conv in CONVENTIONS:
        total = math.log(conv.prior)
        for level, labels in enumerate(snapshot.labels):
            floor = snapshot.floors[level]
            rooms = [parse_room(lab.room) for lab in labels.values() if lab.room]
            rooms = [r for r in rooms if r.number is not None]
            if not rooms:
                continue
            weight = min(1.0, _PER_FLOOR / len(rooms))
            hits = sum(conv.read(r) == floor for r in rooms)
            total += weight * (hits * math.log(_HIT) + (len(rooms) - hits) * math.log(_MISS))
        logs[conv.name] = total
    top = max(logs.values())
    odds = {k: math.exp(v - top) for k, v in logs.items()}
    norm = sum(odds.values())
    return {k: v / norm for k, v in odds.items()}


def read_floor(snapshot: LevelSnapshot, goal: str, *, command_floor: int | None = None
               ) -> FloorReading:
    """The goal's level, with its doubt, from what ``snapshot`` holds (see the module doc).

    ``command_floor`` is a floor the command itself names.
    """
    floors = snapshot.floors
    n = len(floors)
    if command_floor is not None and command_floor in floors:
        probs = [_EXHAUSTED] * n
        probs[floors.index(command_floor)] = 1.0
        return FloorReading(_norm(probs), "command", f"the command names floor {command_floor}")
    target = parse_room(goal)
    believed = conventions_believed(snapshot)
    mass = [0.0] * n
    said: dict[int, float] = {}
    for conv in CONVENTIONS:
        floor = conv.read(target)
        if floor is None or floor not in floors:
            continue
        mass[floors.index(floor)] += believed[conv.name]
        said[floor] = said.get(floor, 0.0) + believed[conv.name]
    evidence: FloorEvidence = "none"
    reasons: list[str] = []
    if sum(mass) > 0:
        evidence = "ids"
        best = max(said, key=lambda f: said[f])
        reasons.append(f"{goal} reads as floor {best} ({said[best] / sum(mass):.0%} of the "
                       "conventions the seen ids support)")
        probs = [(1.0 - _DOUBT) * m / sum(mass) + _DOUBT / n for m in mass]
    else:
        probs = [1.0 / n] * n
    for level, labels in enumerate(snapshot.labels):
        for lab in labels.values():
            if not lab.sign:
                continue
            for clause in parse_sign(lab.sign):
                if not clause.names(target):
                    continue
                if clause.floors:
                    named = set(clause.floors)
                    if named & set(floors):
                        probs = [p * (1.0 if floors[i] in named else _SIGN_ELSEWHERE)
                                 for i, p in enumerate(probs)]
                        evidence = "sign"
                        reasons.append(f"a sign on floor {floors[level]} puts {goal} on floor "
                                       + "/".join(str(f) for f in sorted(named)))
                elif clause.floor_way is not None:
                    up = clause.floor_way == "up"
                    probs = [p * (1.0 if (i > level if up else i < level) else _SIGN_ELSEWHERE)
                             for i, p in enumerate(probs)]
                    evidence = "sign"
                    reasons.append(f"a sign on floor {floors[level]} sends {goal} "
                                   f"{'upstairs' if up else 'downstairs'}")
    probs = [p * (_EXHAUSTED if snapshot.exhausted[i] else 1.0) for i, p in enumerate(probs)]
    if snapshot.exhausted[snapshot.level] or any(snapshot.exhausted):
        done = [str(floors[i]) for i, e in enumerate(snapshot.exhausted) if e]
        reasons.append(f"searched floor{'s' if len(done) > 1 else ''} {', '.join(done)}")
    reading = FloorReading(_norm(probs), evidence, "; ".join(reasons) or "nothing read")
    return reading


def _norm(probs: list[float]) -> tuple[float, ...]:
    total = sum(probs)
    if total <= 0:
        return tuple(1.0 / len(probs) for _ in probs)
    return tuple(p / total for p in probs)
