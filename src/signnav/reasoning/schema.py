"""The answers a model must give, validated with pydantic, and JSON found in free text."""

from __future__ import annotations

import json
import re
from typing import Any, Literal, TypeVar

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from signnav.reasoning.goals import is_room_id

__all__ = ["ActionAnswer", "AnswerError", "GoalAnswer", "RegionAnswer", "parse_answer"]


class AnswerError(ValueError):
    """A model's text holds no valid answer."""


class _Answer(BaseModel):
    # Extra keys are ignored (a model may add some); they never reach the agent.
    model_config = ConfigDict(extra="ignore", frozen=True)


def _lower(value: object) -> object:
    return value.strip().lower() if isinstance(value, str) else value


class RegionAnswer(_Answer):
    reasoning: str = Field(default="", max_length=4000)
    pattern: str = Field(default="", max_length=1000)
    region: Literal["left", "right", "up", "down"]

    _norm = field_validator("region", mode="before")(_lower)


class ActionAnswer(_Answer):
    reasoning: str = Field(default="", max_length=4000)
    action: Literal["up", "down", "left", "right"]

    _norm = field_validator("action", mode="before")(_lower)


class GoalAnswer(_Answer):
    goal: str = Field(min_length=1, max_length=32)

    @field_validator("goal")
    @classmethod
    def _room_id(cls, value: str) -> str:
        if not is_room_id(value):
            raise ValueError(f"{value!r} is not a room id")
        return value.strip().upper()


A = TypeVar("A", bound=_Answer)
_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.DOTALL)


def _objects(text: str) -> list[Any]:
    """Every JSON object in ``text``, in order (a fenced block first)."""
    candidates = [m.group(1) for m in _FENCE.finditer(text)] + [text]
    decoder = json.JSONDecoder()
    found: list[Any] = []
    for chunk in candidates:
        i = chunk.find("{")
        while i != -1:
            try:
                obj, end = decoder.raw_decode(chunk, i)
            except json.JSONDecodeError:
                i = chunk.find("{", i + 1)
                continue
            if isinstance(obj, dict):
                found.append(obj)
            i = chunk.find("{", end)
    return found


def parse_answer(text: str, model: type[A]) -> A:
    """The first JSON object in ``text`` that validates as ``model``; else :class:`AnswerError`."""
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
