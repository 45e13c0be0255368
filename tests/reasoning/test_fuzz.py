"""The model-answer parser and backend option strings, fuzzed: a valid answer or one clear
error, in bounded time."""

from __future__ import annotations

import json
from typing import Any

from hypothesis import given
from hypothesis import strategies as st

from signnav.cli.common import reasoner_options
from signnav.errors import ConfigError
from signnav.reasoning import make_reasoner
from signnav.reasoning.schema import (
    ActionAnswer,
    AnswerError,
    GoalAnswer,
    RegionAnswer,
    parse_answer,
)
from tests.helpers import FUZZ, hostile_text, numbers, option_value

# -- the model-answer parser --------------------------------------------------------------
answers = st.one_of(
    hostile_text,
    st.dictionaries(st.sampled_from(["reasoning", "pattern", "region", "action", "goal", "x"]),
                    st.one_of(st.text(max_size=30), numbers,
                              st.sampled_from(["up", "DOWN", " left ", "right", "621"])),
                    max_size=5).map(json.dumps),
    st.builds(lambda pre, obj, post: f"{pre}```json\n{obj}\n```{post}",
              st.text(max_size=30), st.dictionaries(st.text(max_size=8), numbers,
                                                   max_size=3).map(json.dumps),
              st.text(max_size=30)),
    st.integers(0, 5000).map(lambda n: "{" * n + "}" * n),
)


@FUZZ
@given(text=answers, model=st.sampled_from([RegionAnswer, ActionAnswer, GoalAnswer]))
def test_model_answer_parser(text: str, model: type[Any]) -> None:
    try:
        answer = parse_answer(text, model)
    except AnswerError as exc:
        assert "\n" not in str(exc) and len(str(exc)) < 600
        return
    assert isinstance(answer, model)


@FUZZ
@given(items=st.lists(st.one_of(
    st.builds(lambda k, v: f"{k}={v}", st.sampled_from(
        ["max_retries", "timeout_s", "temperature", "cache", "model", "max_tokens",
         "response_format", "view", "action_style", "backoff_s", "bogus", "max-side", ""]),
        option_value),
    st.text(max_size=12)), max_size=4))
def test_backend_option_strings(items: list[str]) -> None:
    try:
        options = reasoner_options("http://127.0.0.1:9/v1", None, None, True, items)
        make_reasoner("openai", **options)
    except ConfigError as exc:
        assert "\n" not in str(exc)

