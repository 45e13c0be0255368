"""The answers a model must give, validated with pydantic, and JSON found in free text."""

from __future__ import annotations

import json
import re
from typing import Any, Literal, TypeVar

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from signnav.reasoning.base import REGIONS
from signnav.text.goals import is_room_id
from signnav.vocabulary import DIRECTIONS, Direction

__all__ = ["MAX_ANSWER_CHARS", "ActionAnswer", "AnswerError", "GoalAnswer", "RegionAnswer",
           "parse_answer"]

#: The longest answer text parsed (characters). An answer of the default 256 tokens is
#: about a thousand; a longer one is refused before any JSON is looked for in it.
MAX_ANSWER_CHARS = 100_000
#: Objects tried in one answer: each start of "{" is a parse attempt, and a hostile
#: answer can hold a hundred thousand of them.
_MAX_ATTEMPTS = 64


class AnswerError(ValueError):
    """A model's text holds no valid answer."""


class _Answer(BaseModel):
    # Extra keys are ignored (a model may add some); they never reach the agent.
    model_config = ConfigDict(extra="ignore", frozen=True)


def _lower(value: object) -> object:
    return value.strip().lower() if isinstance(value, str) else value


def _short(limit: int) -> Any:
    def clip(value: object) -> object:
        return value[:limit] if isinstance(value, str) else value
    return clip


def _cell_or_none(value: object) -> object:
    """An optional ``[row, col]`` estimate: anything else is dropped, not an error (the
    region is the answer; a target is extra evidence)."""
    if (isinstance(value, list | tuple) and len(value) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
            and all(0 <= v < 1_000_000 for v in value)):
        return (int(value[0]), int(value[1]))
    return None


class RegionAnswer(_Answer):
    reasoning: str = ""
    pattern: str = ""
    region: Literal["left", "right", "up", "down"]  # REGIONS, in their order
    target: tuple[int, int] | None = None

    _norm = field_validator("region", mode="before")(_lower)
    _clip_r = field_validator("reasoning", mode="before")(_short(2000))
    _clip_p = field_validator("pattern", mode="before")(_short(500))
    _cell = field_validator("target", mode="before")(_cell_or_none)

    @staticmethod
    def wire_schema() -> dict[str, Any]:
        schema = _object({"reasoning": {"type": "string"}, "pattern": {"type": "string"},
                          "region": {"type": "string", "enum": list(REGIONS)}})
        # Optional: the model's estimate of the goal's cell, [row, col].
        schema["properties"]["target"] = {"type": "array", "items": {"type": "integer"},
                                          "minItems": 2, "maxItems": 2}
        return schema


class ActionAnswer(_Answer):
    reasoning: str = ""
    action: Direction

    _norm = field_validator("action", mode="before")(_lower)
    _clip_r = field_validator("reasoning", mode="before")(_short(2000))

    @staticmethod
    def wire_schema() -> dict[str, Any]:
        return _object({"reasoning": {"type": "string"},
                        "action": {"type": "string", "enum": list(DIRECTIONS)}})


class GoalAnswer(_Answer):
    goal: str = Field(min_length=1, max_length=32)

    @staticmethod
    def wire_schema() -> dict[str, Any]:
        return _object({"goal": {"type": "string"}})

    @field_validator("goal")
    @classmethod
    def _room_id(cls, value: str) -> str:
        if not is_room_id(value):
            raise ValueError(f"{value!r} is not a room id")
        return value.strip().upper()


def _object(properties: dict[str, Any]) -> dict[str, Any]:
    # The schema sent to servers: every key required, in answer order (reasoning
    # before the decision), and no length limits, which blow up llama.cpp's grammar
    # compiler; lengths are enforced when the answer is validated.
    return {"type": "object", "properties": properties, "required": list(properties),
            "additionalProperties": False}


A = TypeVar("A", bound=_Answer)
_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.DOTALL)


def _objects(text: str) -> list[Any]:
    """The JSON objects in ``text``, in order (a fenced block first). At most
    :data:`_MAX_ATTEMPTS` starts are tried (each costs at most the text's length, and
    the text is at most :data:`MAX_ANSWER_CHARS`); an object nested too deeply for the
    parser is none."""
    candidates = [m.group(1) for m in _FENCE.finditer(text)] + [text]
    decoder = json.JSONDecoder()
    found: list[Any] = []
    attempts = 0
    for chunk in candidates:
        i = chunk.find("{")
        while i != -1 and attempts < _MAX_ATTEMPTS:
            attempts += 1
            try:
                obj, end = decoder.raw_decode(chunk, i)
            except (json.JSONDecodeError, RecursionError):
                i = chunk.find("{", i + 1)
                continue
            if isinstance(obj, dict):
                found.append(obj)
            i = chunk.find("{", end)
    return found


def parse_answer(text: str, model: type[A]) -> A:
    """The first JSON object in ``text`` that validates as ``model``; else :class:`AnswerError`.

    An answer longer than :data:`MAX_ANSWER_CHARS` is refused before it is searched.
    """
    if len(text) > MAX_ANSWER_CHARS:
        raise AnswerError(f"the answer is {len(text):,} characters; signnav reads at most "
                          f"{MAX_ANSWER_CHARS}")
    objects = _objects(text)
    if not objects:
        raise AnswerError(f"no JSON object in the answer {_clip(text)!r}")
    last: ValidationError | None = None
    for obj in objects:
        try:
            return model.model_validate(obj)
        except ValidationError as exc:
            last = exc
    assert last is not None
    err = last.errors()[0]
    raise AnswerError(f"answer does not fit the schema ({'.'.join(map(str, err['loc']))}: "
                      f"{err['msg']}): {_clip(text)!r}")


def _clip(text: str, n: int = 120) -> str:
    t = " ".join(text.split())
    return t if len(t) <= n else t[: n - 3] + "..."
