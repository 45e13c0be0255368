"""The paper's method, its baselines and signnav's method: behaviour and guarantees."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError, ReasonerError
from signnav.evaluation.runner import run_episode
from signnav.policies import POLICIES, PolicySetup, make_policy
from signnav.policies.base import Task, method_spec, needs_reasoner
from signnav.policies.confidence import ConfidenceConfig, add_region
from signnav.reasoning import make_reasoner
from signnav.reasoning.base import (
    ActionChoice,
    HistoryItem,
    RegionPrediction,
    Usage,
)
from signnav.world.cells import Action
from signnav.world.episodes import Episode
from signnav.world.grid import GridMap, Label
from signnav.world.mapfile import load_map

# A corridor with rooms 1..9 along its top wall, numbered left to right, and a sign.
CORRIDOR = GridMap(
    name="numbered corridor",
    kinds=np.array([[1] * 21, [1] + [0] * 19 + [1], [1] * 21], dtype=np.int8),
    labels={(0, 2 * i): Label(room=str(i)) for i in range(1, 10)}
    | {(2, 10): Label(sign="Rooms 1-4 left; Rooms 6-9 right")},
)
EPISODE = Episode(start=(1, 10), goal="9", command="Go to room 9")


class FailingReasoner:
    """Every question fails, as a model whose answers never validate would."""

    name = "failing"

    def __init__(self) -> None:
        self.usage = Usage()

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        raise ReasonerError("no valid answer")

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem],
                      *, style: str | None = None, view: int | None = None) -> ActionChoice:
        raise ReasonerError("no valid answer")

    def extract_goal(self, command: str) -> str:
        return command


class WrongReasoner(FailingReasoner):
    """Always answers "left" with a target in the wall: confidently wrong."""

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        return RegionPrediction(region="left", reasoning="wrong", pattern="", target=(0, 0),
                                evidence="sign")

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem],
                      *, style: str | None = None, view: int | None = None) -> ActionChoice:
        return ActionChoice(action=Action.UP, reasoning="into the wall")


class FlippingReasoner(FailingReasoner):
    """Answers "right" on even columns and "left" on odd ones: holds an agent in place."""

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        region = "right" if snapshot.position[1] % 2 == 0 else "left"
        return RegionPrediction(region=region, reasoning="flip", pattern="")


def test_flipping_answers_cannot_trap_the_paper_method() -> None:
    rec = run_episode(CORRIDOR, Episode(start=(1, 4), goal="9", command="9"),
                      method="ours:query=every-step", reasoner=FlippingReasoner(), view=1,
                      horizon=500)
    assert rec.success
    assert rec.extra.get("escapes", 0) >= 1


def test_add_region_is_the_half_plane_relative_to_the_agent() -> None:
    conf = np.zeros((3, 4))
    add_region(conf, "left", (1, 2))
    assert conf.tolist() == [[1, 1, 0, 0]] * 3
    conf = np.zeros((3, 4))
    add_region(conf, "down", (1, 2))
    assert conf.tolist() == [[0] * 4, [0] * 4, [1] * 4]


@pytest.mark.parametrize("bad", [{"alpha": 1.0}, {"alpha": 0.0}, {"steps_per_query": 0},
                                 {"query": "sometimes"}, {"new_rooms": 0}])
def test_confidence_config_rejects_bad_values(bad: dict[str, object]) -> None:
    with pytest.raises(ConfigError):
        ConfidenceConfig(**bad)  # type: ignore[arg-type]


def test_unknown_option_is_a_clear_error() -> None:
    with pytest.raises(ConfigError, match=r"unknown option.*gamma"):
        make_policy("ours:gamma=2", PolicySetup(reasoner=make_reasoner("rules")))


def test_a_spec_is_parsed_once_into_its_name_and_config() -> None:
    spec = method_spec("ours:query=every-step:alpha=0.8")
    assert (spec.name, dict(spec.options)) == ("ours", {"query": "every-step", "alpha": 0.8})
    assert spec.config == ConfidenceConfig(query="every-step", alpha=0.8)
    assert method_spec(spec) is spec  # a parsed spec is passed down as it is
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        method_spec("ours:every-step")
    assert needs_reasoner("ours:alpha=0.5") and not needs_reasoner("frontier")


@pytest.mark.parametrize("method", ["ours", "signnav"])
def test_sign_and_numbering_beat_frontier_on_a_numbered_corridor(method: str) -> None:
    frontier = run_episode(CORRIDOR, EPISODE, method="frontier", view=3)
    rec = run_episode(CORRIDOR, EPISODE, method=method, view=3)
    assert rec.success and rec.llm == "rules"
    assert rec.spl == 1.0 and frontier.spl < 1.0


def test_every_step_asks_every_step_and_the_default_asks_less() -> None:
    every = run_episode(CORRIDOR, EPISODE, method="ours:query=every-step", view=3)
    default = run_episode(CORRIDOR, EPISODE, method="ours", view=3)
    assert every.llm_calls >= every.steps - 1  # the last steps follow the seen goal
    assert default.llm_calls < every.llm_calls
    assert default.spl == every.spl


@pytest.mark.parametrize("method", ["ours", "signnav:rules=false", "llm-only", "navgpt"])
def test_failed_answers_fall_back_to_frontier_and_are_counted(method: str) -> None:
    rec = run_episode(CORRIDOR, EPISODE, method=method, reasoner=FailingReasoner(), view=3,
                      horizon=500)
    assert rec.success
    assert rec.llm_failures == rec.llm_calls > 0
    assert rec.fallback_steps > 0


def test_signnav_reads_the_signs_itself_when_the_model_fails() -> None:
    # The embedded reader still reads "Rooms 6-9 right": no step falls back, and the
    # agent walks straight to room 9.
    rec = run_episode(CORRIDOR, EPISODE, method="signnav", reasoner=FailingReasoner(), view=3,
                      horizon=500)
    assert rec.success and rec.llm_failures == rec.llm_calls > 0
    assert rec.extra["readings"] >= 1 and rec.spl == 1.0


@pytest.mark.parametrize("method", ["ours", "signnav", "signnav:rules=false"])
def test_wrong_answers_cannot_stop_the_method_finishing(method: str) -> None:
    rec = run_episode(CORRIDOR, EPISODE, method=method, reasoner=WrongReasoner(), view=3,
                      horizon=500)
    assert rec.success


def test_llm_only_bumps_are_wasted_steps() -> None:
    rec = run_episode(CORRIDOR, EPISODE, method="llm-only", reasoner=WrongReasoner(), view=3,
                      horizon=20)
    assert rec.reason == "horizon" and set(rec.path) == {(1, 10)}


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31), st.sampled_from([1, 3, 5]))
def test_signnav_solves_random_connected_maps(seed: int, view: int) -> None:
    rng = np.random.default_rng(seed)
    free = rng.random((12, 14)) > 0.3
    free[0, :] = free[-1, :] = free[:, 0] = free[:, -1] = False
    cells = np.argwhere(free)
    if len(cells) < 2:
        return
    from signnav.planning import bfs_distances

    start = (int(cells[0, 0]), int(cells[0, 1]))
    free &= bfs_distances(free, [start]) >= 0
    reach = np.argwhere(free)
    goal = tuple(int(v) for v in reach[len(reach) // 2])
    grid_map = GridMap(name="random", kinds=np.where(free, 0, 1).astype(np.int8),
                       labels={goal: Label(room="42")})  # type: ignore[dict-item]
    rec = run_episode(grid_map, Episode(start=start, goal="42", command="42"),
                      method="signnav", view=view, horizon=5_000)
    assert rec.success


@pytest.mark.parametrize("method", POLICIES.names())
def test_every_method_runs_and_is_reproducible(method: str, corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    ep = Episode(start=(1, 7), goal="101", command="Go to room 101")
    a = run_episode(grid_map, ep, method=method, seed=5)
    b = run_episode(grid_map, ep, method=method, seed=5)
    assert a.path == b.path and a.llm_calls == b.llm_calls
    assert a.reason in {"reached", "horizon", "exhausted"}










def test_a_large_hall_without_labels_is_searched_by_belief_not_by_nearest_frontier() -> None:
    # A 40 x 40 hall with no labels but a sign at the start: its only exit is up at the
    # top right, the goal beyond it. Every aim used up in the hall is re-ranked (none
    # is left to nearest-frontier exploration).
    kinds = np.ones((52, 44), dtype=np.int8)
    kinds[11:51, 2:42] = 0  # the hall
    kinds[1:11, 38] = 0  # the exit corridor, up from the hall's top right
    kinds[1, 20:38] = 0  # and left along the top
    labels = {(0, 20): Label(room="9"), (50, 22): Label(sign="Room 9 up")}
    hall = GridMap(name="hall", kinds=kinds, labels=labels)
    rec = run_episode(hall, Episode(start=(49, 22), goal="9", command="Go to room 9"),
                      method="signnav", view=7, horizon=2000)
    assert rec.success
    assert rec.fallback_steps == 0








def test_a_frontier_cell_no_known_path_reaches_is_not_chosen_over_one_that_is() -> None:
    # A cell seen through a gap (known free, cut off from the agent by unknown cells)
    # borders more unknown than the reachable end of the corridor, but heading for it
    # would fail: the reachable one is chosen.
    occ = np.full((21, 40), -1, dtype=np.int8)
    occ[5:16, :] = 1  # known walls round the corridor
    occ[10, 0:12] = 0  # the corridor the agent is in, open at its right end
    occ[10, 12:15] = -1
    occ[2, 20] = 0  # an isolated free cell in the unknown above, seen through a gap
    policy = make_policy("signnav", PolicySetup(reasoner=make_reasoner("rules")))
    policy.reset(Task(goal="9", command="Go to room 9", shape=occ.shape, view=11, horizon=100))
    policy.memory.reveal(occ != -1, occ, np.full_like(occ, -1))
    policy.memory.position = (10, 2)
    policy._rank()
    assert policy._choice == (10, 11)










