"""An episode's answers, recorded and replayed: the replay asks nobody and does the same."""

from __future__ import annotations

import json

import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.evaluation.runner import run_episode
from signnav.reasoning import make_reasoner
from signnav.reasoning.base import Reasoner, RegionPrediction, SignReading
from signnav.reasoning.tape import (
    ReplayReasoner,
    TapeMismatch,
    region_from_json,
    region_json,
)


def test_a_region_answer_survives_json_whole() -> None:
    full = RegionPrediction(
        region="left", reasoning="r", pattern="numbers increase to the left", target=(3, 4),
        evidence="sign", signs=(SignReading(cell=(1, 2), direction="up", then="left",
                                            rooms="601-609", other_blocks=True,
                                            superseded=True),),
        pattern_target=(2.5, -1.25), nearest_room=((5, 6), 3.5),
        elsewhere=((7, 8), (9, 10)), confidence=0.75)
    bare = RegionPrediction(region="down", reasoning="", pattern="")
    for answer in (full, bare):
        assert region_from_json(json.loads(json.dumps(region_json(answer)))) == answer
    assert region_json(bare) == {"region": "down"}  # defaults are left out


@pytest.mark.parametrize(("env", "index", "method", "llm"), [
    ("large-offices", 2, "signnav", "rules"),  # rules answers: signs, patterns, blocks
    ("large-offices", 2, "ours", "rules"),
    ("small-plaza", 3, "ours:query=every-step", "simulated:accuracy=0.6"),
    ("small-h-shape", 1, "llm-only", "simulated:accuracy=0.8"),  # choose_action answers
])
def test_a_replay_from_the_tape_is_the_episode(env: str, index: int, method: str,
                                               llm: str) -> None:
    grid_map, episode = load_env(env), load_env_episodes(env)[index]
    record = run_episode(grid_map, episode, method=method, reasoner=make_reasoner(llm),
                         index=index)
    tape = json.loads(json.dumps(record.answers))  # as results.jsonl stores it
    assert len(tape["asked"]) == record.llm_calls > 0
    assert tape["readings"] is (llm == "rules")
    replay = ReplayReasoner(tape)
    again = run_episode(grid_map, episode, method=method, reasoner=replay, index=index,
                        keep_answers=False)
    assert (again.path, again.steps, again.llm_calls) == (record.path, record.steps,
                                                          record.llm_calls)
    assert replay.left == 0 and again.answers == {}


def test_a_tape_replayed_on_another_episode_is_refused() -> None:
    grid_map, episodes = load_env("small-plaza"), load_env_episodes("small-plaza")
    record = run_episode(grid_map, episodes[3], method="ours:query=every-step", index=3)
    with pytest.raises(TapeMismatch, match="question 1 is region at"):
        run_episode(grid_map, episodes[4], method="ours:query=every-step", index=4,
                    reasoner=ReplayReasoner(record.answers))
    with pytest.raises(TapeMismatch, match="no answers"):
        ReplayReasoner({})


def test_failed_answers_are_recorded_with_their_reason_and_replayed_as_failures(
        flaky: type[Reasoner]) -> None:
    grid_map, episode = load_env("small-plaza"), load_env_episodes("small-plaza")[3]
    record = run_episode(grid_map, episode, method="ours:query=every-step", reasoner=flaky(),
                         index=3)
    errors = [a for a in record.answers["asked"] if "error" in a]
    assert errors and record.llm_failures == len(errors)
    assert errors[0]["error"] == "flaky: no valid answer after 2 tries: not JSON"
    again = run_episode(grid_map, episode, method="ours:query=every-step", index=3,
                        reasoner=ReplayReasoner(record.answers))
    assert (again.path, again.llm_failures, again.fallback_steps) == (
        record.path, record.llm_failures, record.fallback_steps)


@pytest.mark.parametrize("edit", [
    lambda a: a.update(region="north"),
    lambda a: a.update(target=[10**6, 3]),
    lambda a: a.update(evidence="a hunch"),
    lambda a: a.update(elsewhere=[[-1, 0]]),
    lambda a: a.pop("region"),
])
def test_an_edited_tape_is_refused_not_a_crash(edit: object) -> None:
    """A tape comes from a file: an answer no backend could give is a mismatch."""
    grid_map, episode = load_env("small-plaza"), load_env_episodes("small-plaza")[3]
    record = run_episode(grid_map, episode, method="ours:query=every-step", index=3)
    tape = json.loads(json.dumps(record.answers))
    edit(tape["asked"][0]["answer"])  # type: ignore[operator]
    with pytest.raises(TapeMismatch, match="question 1 of the record"):
        run_episode(grid_map, episode, method="ours:query=every-step", index=3,
                    reasoner=ReplayReasoner(tape))
