"""What each question of an episode got, recorded, and answered again from the record.

:class:`AnswerTape` wraps a backend and writes down every question it is asked (which
question, where the agent stood) and what came back: the answer, or the reason it
failed. ``signnav bench`` keeps the tape in each episode record, so ``signnav report``
can replay an episode with :class:`ReplayReasoner`, which answers from the tape and asks
nothing of anyone: a replay of a model's episode makes no network request and costs no
model call, and shows what the model said then even when the server answers otherwise
now. A replay whose questions stop matching the tape (another method, another map)
raises :class:`TapeMismatch` rather than inventing an answer.

A tape is plain JSON: ``{"backend": NAME, "readings": BOOL, "asked": [ENTRY, ...]}``
with each entry ``{"q": "region" | "action" | "goal", "at": [ROW, COL] | COMMAND,
"answer": {...}}``, ``{..., "same": true}`` (the answer is the one before it, as it
often is when a method asks every step) or ``{..., "error": REASON}``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict
from typing import Any

from signnav.agent.levels import LevelSnapshot
from signnav.agent.memory import Snapshot
from signnav.errors import ReasonerError, SignnavError
from signnav.reasoning.base import (
    REGIONS,
    ActionChoice,
    ActionStyle,
    GroundTruthReasoner,
    HistoryItem,
    Reasoner,
    RegionPrediction,
    SignReading,
    Usage,
    answers_are_readings,
)
from signnav.reasoning.floors import LevelPrediction, LevelReasoner
from signnav.world.cells import Action, Cell

__all__ = ["AnswerTape", "ReplayReasoner", "TapeMismatch", "tape_questions"]

#: The longest model reasoning kept on a tape (the response cache keeps all of it; the
#: text only captions pictures, it changes no decision).
REASONING_CHARS = 300


class TapeMismatch(SignnavError):
    """A replay asked a question the tape does not hold (it is not the recorded episode)."""


# -- answers as JSON --------------------------------------------------------------------
def _num(value: float) -> float | str:
    return float(value) if math.isfinite(value) else repr(float(value))


def _unnum(value: float | str) -> float:
    return float(value)


def _cell(value: Sequence[int]) -> Cell:
    return (int(value[0]), int(value[1]))


def region_json(p: RegionPrediction) -> dict[str, Any]:
    """``p`` as JSON, leaving out what has its default (most answers carry little)."""
    d: dict[str, Any] = {"region": p.region}
    if p.reasoning:
        d["reasoning"] = p.reasoning[:REASONING_CHARS]
    if p.pattern:
        d["pattern"] = p.pattern
    if p.target is not None:
        d["target"] = list(p.target)
    if p.evidence != "none":
        d["evidence"] = p.evidence
    if p.signs:
        d["signs"] = [{**asdict(s), "cell": list(s.cell)} for s in p.signs]
    if p.pattern_target is not None:
        d["pattern_target"] = [_num(v) for v in p.pattern_target]
    if p.nearest_room is not None:
        d["nearest_room"] = [list(p.nearest_room[0]), _num(p.nearest_room[1])]
    if p.elsewhere:
        d["elsewhere"] = [list(c) for c in p.elsewhere]
    if p.confidence is not None:
        d["confidence"] = _num(p.confidence)
    return d


_EVIDENCE = ("sign", "pattern", "none")


def _region(value: object, *, optional: bool = False) -> Any:
    if optional and value is None:
        return None
    if value not in REGIONS:
        raise ValueError(f"{value!r} is not a region")
    return value


def region_from_json(d: dict[str, Any]) -> RegionPrediction:
    """Read back :func:`region_json` (a ``ValueError`` for anything else: a tape comes
    from a file someone may have edited)."""
    if d.get("evidence", "none") not in _EVIDENCE:
        raise ValueError(f"{d.get('evidence')!r} is not an evidence kind")
    pt = d.get("pattern_target")
    near = d.get("nearest_room")
    conf = d.get("confidence")
    return RegionPrediction(
        region=_region(d["region"]), reasoning=str(d.get("reasoning", "")),
        pattern=str(d.get("pattern", "")),
        target=_cell(d["target"]) if d.get("target") is not None else None,
        evidence=d.get("evidence", "none"),
        signs=tuple(SignReading(cell=_cell(s["cell"]), direction=_region(s["direction"]),
                                then=_region(s.get("then"), optional=True),
                                rooms=str(s.get("rooms", "")),
                                other_blocks=bool(s.get("other_blocks", False)),
                                superseded=bool(s.get("superseded", False)))
                    for s in d.get("signs", [])),
        pattern_target=(_unnum(pt[0]), _unnum(pt[1])) if pt is not None else None,
        nearest_room=(_cell(near[0]), _unnum(near[1])) if near is not None else None,
        elsewhere=tuple(_cell(c) for c in d.get("elsewhere", [])),
        confidence=_unnum(conf) if conf is not None else None)


def tape_questions(tape: dict[str, Any]) -> int:
    """How many questions a tape holds."""
    asked = tape.get("asked", [])
    return len(asked) if isinstance(asked, list) else 0


# -- recording --------------------------------------------------------------------------
class AnswerTape:
    """A backend that writes down every question and what it got (see the module
    docstring). ``name``, ``usage`` and a measuring device's ``attach`` are the wrapped
    backend's."""

    def __init__(self, inner: Reasoner) -> None:
        self.inner = inner
        self.name = inner.name
        self.usage = inner.usage
        self.answers_are_readings = answers_are_readings(inner)
        #: Whether the wrapped backend answers "which level" itself (a model does).
        self.answers_levels = isinstance(inner, LevelReasoner)
        self.asked: list[dict[str, Any]] = []
        self._last: tuple[str, dict[str, Any]] | None = None

    def _answered(self, entry: dict[str, Any], answer: dict[str, Any]) -> None:
        if (entry["q"], answer) == self._last:
            self.asked.append({**entry, "same": True})
        else:
            self.asked.append({**entry, "answer": answer})
            self._last = (entry["q"], answer)

    def attach(self, grid_map: Any, goal: str, seed: int) -> None:
        if isinstance(self.inner, GroundTruthReasoner):
            self.inner.attach(grid_map, goal, seed)

    def to_json(self) -> dict[str, Any]:
        return {"backend": self.name, "readings": self.answers_are_readings,
                "asked": list(self.asked)}

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        entry: dict[str, Any] = {"q": "region", "at": list(snapshot.position)}
        try:
            answer = self.inner.predict_region(snapshot, goal)
        except ReasonerError as exc:
            self.asked.append({**entry, "error": str(exc)})
            raise
        self._answered(entry, region_json(answer))
        return answer

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem], *,
                      style: ActionStyle | None = None, view: int | None = None) -> ActionChoice:
        entry: dict[str, Any] = {"q": "action", "at": list(snapshot.position)}
        try:
            choice = self.inner.choose_action(snapshot, goal, history, style=style, view=view)
        except ReasonerError as exc:
            self.asked.append({**entry, "error": str(exc)})
            raise
        self._answered(entry, {"action": choice.action.name.lower(),
                               "reasoning": choice.reasoning[:REASONING_CHARS]})
        return choice

    def predict_level(self, snapshot: LevelSnapshot, goal: str) -> LevelPrediction:
        if not isinstance(self.inner, LevelReasoner):
            raise ReasonerError(f"{self.name} does not answer which level")
        entry: dict[str, Any] = {"q": "level", "at": [snapshot.floor, sum(snapshot.exhausted)]}
        try:
            answer = self.inner.predict_level(snapshot, goal)
        except ReasonerError as exc:
            self.asked.append({**entry, "error": str(exc)})
            raise
        self._answered(entry, {"level": answer.level,
                               "reasoning": answer.reasoning[:REASONING_CHARS]})
        return answer

    def extract_goal(self, command: str) -> str:
        entry: dict[str, Any] = {"q": "goal", "at": command}
        try:
            goal = self.inner.extract_goal(command)
        except ReasonerError as exc:
            self.asked.append({**entry, "error": str(exc)})
            raise
        self._answered(entry, {"goal": goal})
        return goal


# -- replaying --------------------------------------------------------------------------
class ReplayReasoner:
    """Answers from a tape, in order, and asks nothing of anyone.

    Each question must be the tape's next one (the same question asked where the agent
    stood then); anything else raises :class:`TapeMismatch`. :attr:`left` is how many
    recorded questions the replay has not asked.
    """

    def __init__(self, tape: dict[str, Any]) -> None:
        asked = tape.get("asked")
        if not isinstance(asked, list):
            raise TapeMismatch("the record holds no answers to replay")
        self.name = str(tape.get("backend", "replay"))
        self.answers_are_readings = bool(tape.get("readings", False))
        self.usage = Usage()
        self._asked: list[dict[str, Any]] = asked
        self.answers_levels = any(isinstance(e, dict) and e.get("q") == "level" for e in asked)
        self._next = 0
        self._last: dict[str, Any] | None = None
        self._last_q = ""

    @property
    def left(self) -> int:
        return len(self._asked) - self._next

    def _take(self, question: str, at: object) -> dict[str, Any]:
        n = self._next
        if n >= len(self._asked):
            raise TapeMismatch(f"the replay asked question {n + 1} ({question} at {at}); "
                               f"the record holds {len(self._asked)}")
        entry = self._asked[n]
        if not isinstance(entry, dict) or entry.get("q") != question or entry.get("at") != at:
            got = (entry.get("q"), entry.get("at")) if isinstance(entry, dict) else entry
            raise TapeMismatch(f"the replay's question {n + 1} is {question} at {at}; the "
                               f"record's is {got[0]} at {got[1]}"
                               if isinstance(got, tuple) else
                               f"question {n + 1} of the record is not a question")
        self._next += 1
        self.usage.calls += 1
        if "error" in entry:
            self.usage.failures += 1
            raise ReasonerError(str(entry["error"]))
        answer = self._last if entry.get("same") is True else entry.get("answer")
        if not isinstance(answer, dict) or (entry.get("same") is True
                                            and self._last_q != question):
            raise TapeMismatch(f"question {n + 1} of the record has no answer")
        self._last, self._last_q = answer, question
        return answer

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        answer = self._take("region", list(snapshot.position))
        try:
            pred = region_from_json(answer)
        except (KeyError, TypeError, ValueError, IndexError, OverflowError):
            raise TapeMismatch(f"question {self._next} of the record is not a region "
                               "answer") from None
        rows, cols = snapshot.shape
        cells = [*([pred.target] if pred.target else []), *(s.cell for s in pred.signs),
                 *([pred.nearest_room[0]] if pred.nearest_room else []), *pred.elsewhere]
        if any(not (0 <= r < rows and 0 <= c < cols) for r, c in cells):
            raise TapeMismatch(f"question {self._next} of the record names a cell off the "
                               f"{rows} x {cols} map")
        return pred

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem], *,
                      style: ActionStyle | None = None, view: int | None = None) -> ActionChoice:
        answer = self._take("action", list(snapshot.position))
        try:
            return ActionChoice(action=Action[str(answer["action"]).upper()],
                                reasoning=str(answer.get("reasoning", "")))
        except (KeyError, TypeError, ValueError):
            raise TapeMismatch(f"question {self._next} of the record is not an action "
                               "answer") from None

    def predict_level(self, snapshot: LevelSnapshot, goal: str) -> LevelPrediction:
        answer = self._take("level", [snapshot.floor, sum(snapshot.exhausted)])
        level = answer.get("level")
        if isinstance(level, bool) or not isinstance(level, int) \
                or not 0 <= level < len(snapshot.floors):
            raise TapeMismatch(f"question {self._next} of the record is not a level of the "
                               "building")
        return LevelPrediction(level, str(answer.get("reasoning", "")))

    def extract_goal(self, command: str) -> str:
        return str(self._take("goal", command).get("goal", ""))
