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

Floors of a building share a plan, and most number their rooms alike floor to floor:
under the convention believed, ``214`` is above ``114`` and ``1A-203`` above ``1A-103``
(:func:`plan_key` drops the floor from an id). :func:`counterparts` finds the rooms seen
on other floors at the goal's place in the plan: where the goal probably is on its own
floor. That is a hint (a floor's plan can differ), given with how far off it may be.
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
    "Counterpart",
    "FloorReading",
    "LevelPrediction",
    "LevelReasoner",
    "conventions_believed",
    "counterparts",
    "goal_convention",
    "on_floor",
    "plan_key",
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


#: Plan keys: the id's place in the floor plan (the floor dropped), per convention.
PlanKey = tuple[str, int, str]


def plan_key(room: RoomId, convention: str) -> PlanKey | None:
    """``room``'s place in its floor's plan under ``convention`` (a name of
    :data:`CONVENTIONS`): the block without the floor, the number without it, the suite;
    ``None`` when the convention reads no floor from it."""
    if room.number is None:
        return None
    if convention == "dotted floor":
        return (room.block, room.number, room.suite) if room.floor is not None else None
    if convention == "hundreds":
        return (room.block, room.number % 100, room.suite) \
            if _hundreds(room) is not None else None
    if convention == "thousands":
        return (room.block, room.number % 1000, room.suite) \
            if _thousands(room) is not None else None
    if convention == "block digit":
        return (_TRAILING.sub("", room.block), room.number, room.suite) \
            if _block_digits(room) is not None else None
    if convention == "block number":
        return (_LEADING.sub("", room.block), room.number, room.suite) \
            if _block_number(room) is not None else None
    return None


@dataclass(frozen=True, slots=True)
class Counterpart:
    """A room seen on another floor at (or next to) the goal's place in the plan.

    Attributes:
        level: The level it was seen on.
        cell: Its cell (the floors share one frame).
        room: Its id.
        gap: How far its number is from the goal's in the plan (0: the same place).
    """

    level: int
    cell: tuple[int, int]
    room: str
    gap: int


def goal_convention(snapshot: LevelSnapshot, goal: str) -> str | None:
    """The convention believed most (:func:`conventions_believed`) of those that read a
    floor from ``goal``; ``None`` when none does."""
    target = parse_room(goal)
    believed = conventions_believed(snapshot)
    return max((c.name for c in CONVENTIONS if c.read(target) is not None),
               key=lambda n: believed[n], default=None)


def on_floor(goal: str, convention: str, floor: int) -> str | None:
    """The id of the room at ``goal``'s place in the plan on ``floor`` under
    ``convention`` (``214`` on floor 1 is ``114``; ``1A-203`` is ``1A-103``; ``B2-14``
    is ``B1-14``; ``2.14`` is ``1.14``), or ``None`` when it cannot be written."""
    room = parse_room(goal)
    if room.number is None or floor < 0 or plan_key(room, convention) is None:
        return None
    bare = room.bare
    block = room.block
    if convention in ("hundreds", "thousands"):
        unit = 100 if convention == "hundreds" else 1000
        digits = str(room.number)
        if not bare.startswith(digits):
            return None
        bare = str(floor * unit + room.number % unit) + bare[len(digits):]
    elif convention == "dotted floor":
        head, dot, rest = bare.partition(".")
        if not dot or not head.isdigit():
            return None
        bare = f"{floor}.{rest}"
    elif convention == "block digit":
        block = _TRAILING.sub(str(floor), block)
    elif convention == "block number":
        block = _LEADING.sub(str(floor), block)
    return f"{block}-{bare}" if block else bare


def counterparts(snapshot: LevelSnapshot, goal: str, *, max_gap: int = 2
                 ) -> list[Counterpart]:
    """The rooms seen on floors other than the goal's most probable one whose place in
    the plan (:func:`plan_key`, under the convention believed most) is the goal's, or
    within ``max_gap`` numbers of it in the same block; nearest first."""
    target = parse_room(goal)
    name = goal_convention(snapshot, goal)
    if name is None:
        return []
    key = plan_key(target, name)
    if key is None:
        return []
    floor = next(c for c in CONVENTIONS if c.name == name).read(target)
    out: list[Counterpart] = []
    for level, labels in enumerate(snapshot.labels):
        if snapshot.floors[level] == floor:
            continue
        for cell, lab in labels.items():
            if not lab.room:
                continue
            k = plan_key(parse_room(lab.room), name)
            if k is None or k[0] != key[0] or k[2] != key[2]:
                continue
            gap = abs(k[1] - key[1])
            if gap <= max_gap:
                out.append(Counterpart(level, cell, lab.room, gap))
    out.sort(key=lambda c: (c.gap, c.level, c.cell))
    return out
