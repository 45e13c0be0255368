"""A model asked "which level": the prompt and schema, its answer checked, taped, replayed."""

from __future__ import annotations

import json

import pytest

from signnav.agent.levels import LevelMemory
from signnav.errors import ReasonerError
from signnav.policies.base import Task
from signnav.policies.level_choice import LevelBelief, answers_levels
from signnav.reasoning import make_reasoner
from signnav.reasoning.floor_score import case_snapshot
from signnav.reasoning.tape import AnswerTape, ReplayReasoner
from tests.helpers import FakeServer, Reply, chat_body


def model(server: FakeServer) -> object:
    return make_reasoner("openai", base_url=server.url, api_key="sk-test-0123456789",
                         model="test-model", cache=False, timeout_s=2.0, max_retries=0,
                         backoff_s=0.01, sleep=lambda s: None)


SNAP = case_snapshot({"floors": [1, 2, 3], "at": 1, "seen": {1: ["1A-101", "1B-104"]},
                      "signs": {1: ["Floor 3: Rooms 1A-301 to 1D-320"]}})


def test_the_level_question_says_the_floors_and_what_was_read(server: FakeServer) -> None:
    server.script(Reply(body=chat_body(json.dumps({"reasoning": "the board", "floor": 3}))))
    r = model(server)
    assert answers_levels(r)
    answer = r.predict_level(SNAP, "1C-305")  # type: ignore[attr-defined]
    assert (answer.level, answer.reasoning) == (2, "the board")
    req = server.requests[0]
    schema = req["response_format"]["json_schema"]["schema"]
    assert schema["properties"]["floor"] == {"type": "integer"}
    assert schema["required"] == ["reasoning", "floor"]
    user = req["messages"][1]["content"]
    assert "floors, lowest first: 1, 2, 3" in user and "on floor 1" in user
    assert '"sign": "Floor 3: Rooms 1A-301 to 1D-320"' in user and '"room": "1A-101"' in user
    assert "<data>" in user and "1C-305" in user


def test_a_floor_the_building_lacks_is_no_answer(server: FakeServer) -> None:
    server.script(Reply(body=chat_body(json.dumps({"reasoning": "", "floor": 7}))))
    with pytest.raises(ReasonerError, match="floor 7"):
        model(server).predict_level(SNAP, "1C-305")  # type: ignore[attr-defined]


def test_level_answers_are_taped_and_replayed(server: FakeServer) -> None:
    server.script(Reply(body=chat_body(json.dumps({"reasoning": "r", "floor": 2}))))
    tape = AnswerTape(model(server))  # type: ignore[arg-type]
    assert answers_levels(tape)
    assert tape.predict_level(SNAP, "1C-205").level == 1
    replay = ReplayReasoner(tape.to_json())
    assert answers_levels(replay) and replay.predict_level(SNAP, "1C-205").level == 1
    assert replay.left == 0


def test_the_rules_backend_is_not_asked_which_level() -> None:
    tape = AnswerTape(make_reasoner("rules"))
    assert not answers_levels(tape)
    chooser = LevelBelief(tape)
    memory = LevelMemory((1, 2, 3))
    chooser.reset(Task(goal="305", command="Go to 305", shape=(3, 3), view=3, horizon=9,
                       seed=0, floors=memory.floors))
    assert chooser.choose(memory, "305") == 2
    assert chooser.questions == 0 and tape.asked == []
