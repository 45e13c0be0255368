"""The level choosers of the methods that read floors (see :mod:`signnav.policies.floors`).

* :class:`AskLevel` (``ours``): a faithful per-level extension of Algorithm 1. Where the
  paper asks "which region" and heads for the answer's argmax, this asks the reasoner
  "which level" at the same moments (its first step, new information, the level it
  searched exhausted) and searches the level it answers; on that level Algorithm 1 runs
  as it does on a single floor. The answer is taken as it is, without its doubt.
* :class:`LevelBelief` (``signnav``): a belief over levels: the rules reading of the
  goal's floor with its doubt (:func:`signnav.reasoning.floors.read_floor`), a model
  backend's answer as soft evidence weighed by trust, the levels searched to the end
  ruled out. It stays on its level while that level holds at least
  :data:`STAY_SHARE` of the most probable one's belief, and otherwise heads for the most
  probable level. It also says where on its floor the goal probably is
  (:meth:`LevelBelief.places`): at the rooms seen on other floors at the goal's place in
  the plan (:func:`signnav.reasoning.floors.counterparts`), floors sharing a plan.
"""

from __future__ import annotations

import contextlib

from signnav.agent.levels import LevelMemory, LevelSnapshot
from signnav.errors import ReasonerError
from signnav.policies.base import Task
from signnav.policies.floors import nearest_open
from signnav.reasoning.base import Reasoner
from signnav.reasoning.floors import (
    FloorReading,
    LevelPrediction,
    LevelReasoner,
    counterparts,
    goal_convention,
    on_floor,
    read_floor,
)
from signnav.text.floors import command_floors
from signnav.world.cells import Cell

__all__ = ["PLAN_SPREAD", "STAY_SHARE", "AskLevel", "LevelBelief", "LevelPrediction",
           "LevelReasoner", "answers_levels", "ask_level"]

#: signnav stays on its level while it holds at least this share of the belief of the
#: most probable level: a level half searched is not left for one barely more likely.
STAY_SHARE = 0.5
#: The prior trust in a model's "which level" answer (the rules reading is fused with it).
MODEL_TRUST = 0.5
#: How far from a counterpart on another floor the goal may be, in cells: this many a
#: number the counterpart's is off the goal's in the plan, on top of the view radius
#: (set by hand: a room is a few cells wide).
PLAN_SPREAD = 3.0


def answers_levels(reasoner: object) -> bool:
    """Whether ``reasoner`` answers "which level" itself (a model; a tape of one)."""
    return isinstance(reasoner, LevelReasoner) and bool(getattr(reasoner, "answers_levels",
                                                                True))


def ask_level(reasoner: object, snapshot: LevelSnapshot, goal: str) -> LevelPrediction:
    """``reasoner``'s answer to "which level": its own when it answers the question, else
    the embedded rules reading's (which every backend stands on for what it cannot say)."""
    if answers_levels(reasoner):
        assert isinstance(reasoner, LevelReasoner)
        return reasoner.predict_level(snapshot, goal)
    reading = read_floor(snapshot, goal)
    return LevelPrediction(reading.level, reading.reasoning, reading.probs)


class _Asks:
    """When a chooser asks again: something new was seen since the last question (a level
    reached for the first time, a sign, a batch of room numbers, a level exhausted)."""

    new_rooms = 8

    def __init__(self) -> None:
        self.questions = 0
        self._seen: tuple[int, int, int, int] = (-1, -1, -1, -1)

    def _key(self, memory: LevelMemory) -> tuple[int, int, int, int]:
        signs = rooms = visited = 0
        for m in memory.memories:
            if m is not None:
                visited += 1
                signs += m.signs_seen
                rooms += m.rooms_seen
        return (visited, signs, rooms // self.new_rooms, sum(memory.exhausted))

    def due(self, memory: LevelMemory) -> bool:
        key = self._key(memory)
        if key == self._seen:
            return False
        self._seen = key
        return True

    def reset(self, task: Task) -> None:
        self.questions = 0
        self._seen = (-1, -1, -1, -1)


class AskLevel(_Asks):
    """``ours``: search the level the reasoner answers (see the module doc)."""

    def __init__(self, reasoner: object) -> None:
        super().__init__()
        self.reasoner = reasoner
        self._answer: int | None = None
        self._named: int | None = None

    def reset(self, task: Task) -> None:
        super().reset(task)
        self._goal = task.goal
        self._answer = None
        named = command_floors(task.command)
        self._named = task.floors.index(named[0]) if len(named) == 1 \
            and named[0] in task.floors else None

    def choose(self, memory: LevelMemory, goal: str) -> int:
        if self._named is not None:  # the command names the floor: nothing to ask
            return nearest_open(memory, self._named)
        if self.due(memory):
            self.questions += 1
            with contextlib.suppress(ReasonerError):  # keep the last answer (none: stay)
                self._answer = ask_level(self.reasoner, memory.snapshot(), goal).level
        answer = self._answer if self._answer is not None else memory.level
        return nearest_open(memory, answer)


class LevelBelief(_Asks):
    """``signnav``: head for the level the belief favours (see the module doc)."""

    def __init__(self, reasoner: object, *, rules: bool = True,
                 reader: Reasoner | None = None) -> None:
        super().__init__()
        self.reasoner = reasoner
        self.rules = rules
        #: The rules reader (signnav's embedded one) that reads a floor's numbering for
        #: :meth:`places`; ``None``: only rooms seen at the goal's place count.
        self.reader = reader
        self.reading: FloorReading | None = None
        self.probs: tuple[float, ...] = ()
        self._model: tuple[float, ...] | None = None
        self._command_floor: int | None = None
        self._places_key: tuple[str, int, int] | None = None
        self._places: list[tuple[Cell, float]] = []

    def reset(self, task: Task) -> None:
        super().reset(task)
        self.reading = None
        self.probs = ()
        self._model = None
        named = command_floors(task.command)
        self._command_floor = named[0] if len(named) == 1 else None
        self._places_key = None
        self._places = []

    def choose(self, memory: LevelMemory, goal: str) -> int:
        if self.due(memory) or not self.probs:
            snapshot = memory.snapshot()
            self.reading = read_floor(snapshot, goal, command_floor=self._command_floor)
            if answers_levels(self.reasoner):
                self._ask_model(snapshot, goal)
            self.probs = self._fuse(snapshot)
        here = memory.level
        best = max(range(len(self.probs)), key=lambda i: (self.probs[i], -abs(i - here)))
        if not memory.exhausted[here] and self.probs[here] >= STAY_SHARE * self.probs[best]:
            return here
        return nearest_open(memory, best)

    def places(self, memory: LevelMemory, goal: str, level: int, radius: float
               ) -> list[tuple[Cell, float]]:
        """Where on ``level`` the goal probably is, floors sharing a plan (each place a
        cell and a spread in cells; ``radius`` is the view radius): the rooms seen on
        other floors at its place in the plan; else, with a reader, where the numbering
        seen on the floor explored most puts the room at the goal's place there (twice
        the radius wide). ``[]`` when neither says."""
        key = (goal, memory.labels_version(), level)
        if key == self._places_key:
            return self._places
        self._places_key = key
        snapshot = memory.snapshot()
        floor = memory.floors[level]
        found = [c for c in counterparts(snapshot, goal) if memory.floors[c.level] != floor]
        best = min((c.gap for c in found), default=None)
        self._places = [(c.cell, radius + PLAN_SPREAD * c.gap) for c in found
                        if c.gap == best]
        if not self._places and self.reader is not None:
            self._places = self._numbered_place(memory, snapshot, goal, level, radius)
        return self._places

    def _numbered_place(self, memory: LevelMemory, snapshot: LevelSnapshot, goal: str,
                        level: int, radius: float) -> list[tuple[Cell, float]]:
        convention = goal_convention(snapshot, goal)
        rooms = [(sum(1 for lab in labels.values() if lab.room), lv)
                 for lv, labels in enumerate(snapshot.labels) if lv != level]
        if convention is None or not rooms:
            return []
        count, lv = max(rooms)
        floor_memory = memory.memories[lv]
        there = on_floor(goal, convention, memory.floors[lv])
        if count < 2 or floor_memory is None or there is None:
            return []
        assert self.reader is not None
        try:
            answer = self.reader.predict_region(floor_memory.snapshot(), there)
        except ReasonerError:
            return []
        if answer.pattern_target is None:
            return []
        rows, cols = floor_memory.shape
        r, c = answer.pattern_target  # unclipped: the grid's edge is as near as it gets
        return [((min(max(round(r), 0), rows - 1), min(max(round(c), 0), cols - 1)),
                 2.0 * radius)]

    def _ask_model(self, snapshot: LevelSnapshot, goal: str) -> None:
        assert isinstance(self.reasoner, LevelReasoner)
        self.questions += 1
        try:
            answer = self.reasoner.predict_level(snapshot, goal)
        except ReasonerError:
            return
        n = len(snapshot.floors)
        if answer.probs is not None and len(answer.probs) == n:
            self._model = answer.probs
        elif 0 <= answer.level < n:
            rest = (1.0 - MODEL_TRUST) / max(1, n - 1)
            self._model = tuple(MODEL_TRUST if i == answer.level else rest for i in range(n))

    def _fuse(self, snapshot: LevelSnapshot) -> tuple[float, ...]:
        assert self.reading is not None
        n = len(snapshot.floors)
        probs = list(self.reading.probs) if self.rules or self._model is None else [1.0] * n
        if self._model is not None:
            probs = [p * m for p, m in zip(probs, self._model, strict=True)]
            probs = [p * (1e-3 if snapshot.exhausted[i] else 1.0) for i, p in enumerate(probs)]
        total = sum(probs)
        return tuple(p / total for p in probs) if total > 0 else tuple([1.0 / n] * n)


