"""Shared machinery of the model backends: prompts, cache, retries, validation.

A :class:`ChatReasoner` turns each question into chat messages (see
:mod:`signnav.reasoning.prompts`), asks :meth:`ChatReasoner._complete` (one request to
the model, implemented by each backend), parses and validates the JSON answer, and
records calls, tokens and latency in :attr:`usage`. Transient failures (timeouts, 429,
5xx, a server that is down) are retried with exponential backoff, at most
``max_retries`` times; an answer that is not valid JSON of the right schema is asked
again at most ``max_invalid`` times. Then :class:`~signnav.errors.ReasonerError`:
never a hang, never another exception.

A reply is validated at the edge (:func:`completion_of`, pydantic): a reply that is no
chat completion is an invalid answer (asked again, then the policy's fallback, counted
in :attr:`Usage.failures`); ``usage`` fields that are no token counts (a string, a list,
``1e400``) count nothing and are counted in :attr:`Usage.unreadable_usage`.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, TypeVar

from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr, ValidationError

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError, ReasonerError
from signnav.options import build_config, check_fields, option, option_names
from signnav.reasoning.base import (
    ActionChoice,
    ActionStyle,
    HistoryItem,
    RegionPrediction,
    Usage,
)
from signnav.reasoning.cache import ResponseCache, default_cache_dir
from signnav.reasoning.prompts import (
    Messages,
    action_messages,
    goal_messages,
    navgpt_messages,
    region_messages,
)
from signnav.reasoning.schema import (
    ActionAnswer,
    AnswerError,
    GoalAnswer,
    RegionAnswer,
    parse_answer,
)
from signnav.text.goals import extract_goal
from signnav.world.cells import ACTIONS

__all__ = ["ChatConfig", "ChatReasoner", "Completion", "PermanentError",
           "TransientError", "completion_of"]

A = TypeVar("A", RegionAnswer, ActionAnswer, GoalAnswer)
T = TypeVar("T")


class TransientError(Exception):
    """A failure worth retrying (timeout, 429, 5xx, connection refused)."""


class PermanentError(Exception):
    """A failure retrying cannot fix (bad key, unknown model, bad request)."""


@dataclass(frozen=True, slots=True)
class Completion:
    """One answer of a model; ``problem`` says why a reply holds no answer at all (a
    body that is no chat completion), and is what the user is told."""

    text: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    problem: str = ""
    usage_problem: str = ""  # why the reply's token counts were not counted


class _Wire(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True)


class _Part(_Wire):
    type: StrictStr = "text"
    text: StrictStr = ""


class _Message(_Wire):
    content: StrictStr | list[_Part] | None = None


class _Choice(_Wire):
    message: _Message


class _Reply(_Wire):
    choices: list[_Choice] = Field(min_length=1)
    usage: Any = None


_Tokens = Annotated[StrictInt, Field(ge=0, le=10**9)]


class _Usage(_Wire):
    prompt_tokens: _Tokens | None = None
    completion_tokens: _Tokens | None = None


def _first_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    where = ".".join(str(p) for p in err["loc"]) or "the reply"
    return f"{where}: {' '.join(str(err['msg']).split())}"[:160]


def completion_of(reply: bytes | str | dict[str, Any]) -> Completion:
    """A chat-completion reply (its JSON body, or the parsed dict an in-process model
    returns) validated at the edge: the first choice's text and the token counts.

    A reply that is no chat completion is a :class:`Completion` with a ``problem``;
    token counts that are not whole numbers in range are counted as 0, with a
    ``usage_problem``. Never an exception.
    """
    try:
        wire = _Reply.model_validate_json(reply) if isinstance(reply, bytes | str) \
            else _Reply.model_validate(reply)
    except ValidationError as exc:
        return Completion(text="", problem="the server's reply is not a chat completion "
                          f"({_first_error(exc)})")
    content = wire.choices[0].message.content
    text = content if isinstance(content, str) else \
        "".join(p.text for p in content or () if p.type == "text")
    if wire.usage is None:
        return Completion(text=text)
    try:
        usage = _Usage.model_validate(wire.usage)
    except ValidationError as exc:
        return Completion(text=text, usage_problem=f"usage.{_first_error(exc)}")
    return Completion(text=text, prompt_tokens=usage.prompt_tokens or 0,
                      completion_tokens=usage.completion_tokens or 0)


@dataclass(frozen=True, slots=True, kw_only=True)
class ChatConfig:
    """Options every model backend shares.

    Attributes:
        model: Model name sent to the server / shown in records.
        timeout_s: Per-request timeout.
        max_retries: Retries of a transient failure (so at most 1 + this many requests).
        max_invalid: Re-asks after an answer that is not valid JSON of the schema.
        backoff_s: First backoff; doubles each retry, capped at ``backoff_max_s``.
        cache: Keep responses on disk (``cache_dir``, default ~/.cache/signnav/responses).
        max_side: Largest side of the seen-grid crop in prompts.
        max_labels: Most labels listed in prompts (signs first, then the nearest rooms).
        action_style: Prompt ``choose_action`` uses by default: LLM-only or NavGPT.
        view: Window size the NavGPT prompt describes.
        temperature, max_tokens: Sampling options.
    """

    model: str
    timeout_s: float = option(30.0, gt=0)
    max_retries: int = option(3, ge=0)
    max_invalid: int = option(1, ge=0)
    backoff_s: float = option(0.5, ge=0)
    backoff_max_s: float = option(8.0, ge=0)
    cache: bool = True
    cache_dir: str | None = None
    max_side: int = option(48, gt=0)
    max_labels: int = option(60, ge=0)
    action_style: ActionStyle = "llm_only"
    view: int = option(3, gt=0)
    temperature: float = option(0.0, ge=0)
    max_tokens: int = option(256, gt=0)

    def __post_init__(self) -> None:
        if not self.model.strip():
            raise ConfigError("model must not be empty")
        check_fields(self)


def backend_config(own_cls: type) -> type:
    """The options dataclass a model backend registers (to check and list its options):
    its own options (``own_cls``) and, flattened, every :class:`ChatConfig` option."""
    name = own_cls.__name__.removesuffix("Options") + "Config"
    config: type = dataclasses.make_dataclass(name, [("own", own_cls), ("chat", ChatConfig)],
                                              frozen=True, kw_only=True)
    return config


def backend_options(own_cls: type[T], options: Mapping[str, Any], what: str,
                    ) -> tuple[T, dict[str, Any]]:
    """A model backend's own options (``own_cls``) built from ``options``, and the rest,
    for its :class:`ChatConfig`."""
    own = option_names(own_cls)
    rest = {k: v for k, v in options.items() if k not in own}
    return build_config(own_cls, {k: v for k, v in options.items() if k in own}, what), rest


class ChatReasoner:
    """Base of the model backends; subclasses implement :meth:`_complete`."""

    backend = "chat"

    def __init__(self, config: ChatConfig, *, sleep: Callable[[float], None] = time.sleep) -> None:
        self.config = config
        self.name = f"{self.backend}:{config.model}"
        self.usage = Usage()
        self._sleep = sleep
        self._cache = ResponseCache(Path(config.cache_dir) if config.cache_dir
                                    else default_cache_dir()) if config.cache else None

    # -- the backend hook -----------------------------------------------------------------
    def _complete(self, messages: Messages, schema: dict[str, Any], schema_name: str) -> \
            Completion:
        raise NotImplementedError

    def _redact(self, text: str) -> str:
        """``text`` with the backend's secrets masked (none here; the HTTP backend has)."""
        return text

    def _cache_identity(self) -> dict[str, Any]:
        """What besides the messages selects the answer (no credentials)."""
        return {"backend": self.backend, "model": self.config.model,
                "temperature": self.config.temperature, "max_tokens": self.config.max_tokens}

    # -- the questions --------------------------------------------------------------------
    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        messages = region_messages(snapshot, goal, max_side=self.config.max_side,
                                   max_labels=self.config.max_labels)
        answer = self._ask(messages, RegionAnswer)
        target = answer.target
        rows, cols = snapshot.shape
        if target is not None and not (0 <= target[0] < rows and 0 <= target[1] < cols):
            target = None  # off the map: no estimate
        return RegionPrediction(region=answer.region, reasoning=answer.reasoning,
                                pattern=answer.pattern, target=target)

    def choose_action(
        self,
        snapshot: Snapshot,
        goal: str,
        history: Sequence[HistoryItem],
        *,
        style: ActionStyle | None = None,
        view: int | None = None,
    ) -> ActionChoice:
        """The next move. ``style`` picks the prompt: ``llm_only`` (seen grids) or
        ``navgpt`` (observation text and history summary); default from the config."""
        if (style or self.config.action_style) == "navgpt":
            messages = navgpt_messages(snapshot, goal, history, view=view or self.config.view)
        else:
            messages = action_messages(snapshot, goal, max_side=self.config.max_side,
                                       max_labels=self.config.max_labels)
        answer = self._ask(messages, ActionAnswer)
        return ActionChoice(action=ACTIONS[answer.action], reasoning=answer.reasoning)

    def extract_goal(self, command: str) -> str:
        """The model's reading of the command; the rules parser when the model fails."""
        try:
            return self._ask(goal_messages(command), GoalAnswer).goal
        except ReasonerError:
            return extract_goal(command)

    # -- machinery ------------------------------------------------------------------------
    def _ask(self, messages: Messages, model: type[A]) -> A:
        schema = model.wire_schema()
        request = {**self._cache_identity(), "messages": messages, "schema": schema}
        self.usage.calls += 1
        if self._cache is not None:
            hit = self._cache.get(request)
            if hit is not None and isinstance(hit.get("invalid"), str):
                # Asked before and no valid answer came: asking again costs the same and
                # (at temperature 0) gets the same. Delete the cache or give cache=false
                # to ask anew.
                self.usage.cache_hits += 1
                self.usage.failures += 1
                raise ReasonerError(f"{self.name}: {hit['invalid']} (cached from an "
                                    "earlier run)")
            if hit is not None:
                try:
                    answer = parse_answer(self._redact(str(hit.get("text", ""))), model)
                except AnswerError:
                    pass
                else:
                    self.usage.cache_hits += 1
                    return self._redacted(answer)
        problem = ""
        invalid = 0
        while True:
            completion = self._request(messages, schema, model.__name__)
            try:
                if completion.problem:
                    raise AnswerError(completion.problem)
                if not completion.text.strip():
                    raise AnswerError("the model's answer is empty")
                answer = parse_answer(completion.text, model)
            except AnswerError as exc:
                problem = str(exc)
                invalid += 1
                if invalid > self.config.max_invalid:
                    self.usage.failures += 1
                    reason = f"no valid answer after {invalid} tries: {problem}"
                    if self._cache is not None:  # a rerun gets the same verdict, free
                        self._cache.put(request, {"invalid": reason})
                    raise ReasonerError(f"{self.name}: {reason}") from None
                continue
            if self._cache is not None:
                self._cache.put(request, {"text": completion.text,
                                          "prompt_tokens": completion.prompt_tokens,
                                          "completion_tokens": completion.completion_tokens})
            return self._redacted(answer)

    def _redacted(self, answer: A) -> A:
        """``answer`` with its text fields redacted once more, after parsing: a secret
        the server wrote JSON-escaped inside the answer is plain text only now."""
        update = {name: self._redact(value) for name, value in answer
                  if isinstance(value, str) and name != "goal"}
        changed = {k: v for k, v in update.items() if v != getattr(answer, k)}
        return answer.model_copy(update=changed) if changed else answer

    def _request(self, messages: Messages, schema: dict[str, Any], name: str) -> Completion:
        """One completion with bounded retries of transient failures."""
        delay = self.config.backoff_s
        attempt = 0
        while True:
            start = time.perf_counter()
            try:
                completion = self._complete(messages, schema, name)
            except TransientError as exc:
                self.usage.latency_s += time.perf_counter() - start
                if attempt >= self.config.max_retries:
                    self.usage.failures += 1
                    raise ReasonerError(f"{self.name}: gave up after {attempt + 1} "
                                        f"requests: {exc}") from None
                attempt += 1
                self._sleep(min(delay, self.config.backoff_max_s))
                delay *= 2
                continue
            except PermanentError as exc:
                self.usage.latency_s += time.perf_counter() - start
                self.usage.failures += 1
                raise ReasonerError(f"{self.name}: {exc}") from None
            self.usage.latency_s += time.perf_counter() - start
            self.usage.prompt_tokens += completion.prompt_tokens
            self.usage.completion_tokens += completion.completion_tokens
            if completion.usage_problem:
                self.usage.unreadable_usage += 1
            return completion
