"""Capture of what the agent knew and believed: exact frames, bounded memory, selection."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.errors import ConfigError
from signnav.evaluation.runner import run_episode
from signnav.policies.base import BeliefView, Believes, Policy
from signnav.policies.frontier import FrontierPolicy
from signnav.visualisation.capture import EpisodeCapture, capture_episode, parse_steps
from signnav.world.cells import Action
from signnav.world.env import Observation
from signnav.world.episodes import Episode


class Recorder:
    """The ground truth for the capture: deep copies of everything at every decision."""

    def __init__(self) -> None:
        self.occupancy: list[np.ndarray] = []
        self.kinds: list[np.ndarray] = []
        self.labels: list[int] = []
        self.views: list[BeliefView | None] = []
        self.grids: list[np.ndarray | None] = []

    def __call__(self, moves: int, policy: Policy, action: Action | None) -> None:
        memory = policy.memory  # type: ignore[attr-defined]
        self.occupancy.append(memory.occupancy.copy())
        self.kinds.append(memory.kinds.copy())
        self.labels.append(len(memory.labels))
        view = policy.belief_view() if isinstance(policy, Believes) else None
        self.views.append(view)
        self.grids.append(None if view is None or view.grid is None else view.grid.copy())


def _both(env: str, index: int, method: str, **kw: object) -> tuple:
    grid_map, episode = load_env(env), load_env_episodes(env)[index]
    capture = EpisodeCapture(**kw)  # type: ignore[arg-type]
    truth = Recorder()

    def observe(moves: int, policy: Policy, action: Action | None) -> None:
        capture(moves, policy, action)
        truth(moves, policy, action)

    record = run_episode(grid_map, episode, method=method, observer=observe, index=index)
    return record, capture, truth


def test_frames_rebuild_every_step_exactly() -> None:
    record, capture, truth = _both("large-offices", 0, "ours", max_frames=1000)
    assert capture.steps == record.steps == len(truth.occupancy)
    frames = capture.frames(record.path, capture.available())
    assert [f.step for f in frames] == list(range(1, record.steps + 1))
    for f in frames:
        i = f.step - 1
        assert np.array_equal(f.occupancy, truth.occupancy[i])
        assert np.array_equal(f.kinds, truth.kinds[i])
        assert len(f.labels) == truth.labels[i]
        assert f.grid is not None and np.allclose(f.grid, truth.grids[i], rtol=1e-6)
        view = truth.views[i]
        assert view is not None and f.subgoal == view.subgoal and f.answer == view.answer
        assert f.path == record.path[:f.step + 1] and f.position == record.path[f.step]
    assert frames[-1].questions == record.llm_calls
    assert sum(f.asked for f in frames) == record.llm_calls


def test_long_episodes_keep_a_bounded_number_of_belief_grids() -> None:
    record, capture, truth = _both("noisy-polycam", 0, "ours:query=every-step", max_frames=20)
    assert record.steps > 500 and record.llm_calls > 500
    kept = capture.available()
    assert len(kept) <= 2 * 20 + 2  # stride-kept, question-kept, the last
    chosen = capture.select(20)
    assert len(chosen) <= 20 and chosen[-1] == record.steps
    frames = capture.frames(record.path, chosen)
    for f in frames:  # the kept grids are the grids of their own steps
        assert np.allclose(f.grid, truth.grids[f.step - 1], rtol=1e-6)
        assert np.array_equal(f.occupancy, truth.occupancy[f.step - 1])
    with pytest.raises(ConfigError, match="was not kept"):
        capture.frames(record.path, [next(s for s in range(1, record.steps) if s not in kept)])


def test_selection_keeps_every_question_and_the_last_step() -> None:
    record, capture = capture_episode(load_env("noisy-polycam"),
                                      load_env_episodes("noisy-polycam")[0], method="ours",
                                      max_frames=30)
    asked = capture.question_steps()
    assert 0 < len(asked) < 30 and record.steps > 300
    chosen = capture.select(30)
    assert set(asked) <= set(chosen) and chosen[-1] == record.steps and len(chosen) == 30


def test_asked_steps_are_kept_and_same_seed_gives_same_frames() -> None:
    env, eps = load_env("large-offices"), load_env_episodes("large-offices")
    runs = [capture_episode(env, eps[1], method="ours", max_frames=10, keep=[5, 50])
            for _ in range(2)]
    (rec_a, cap_a), (rec_b, cap_b) = runs
    assert {5, 50} <= set(cap_a.available())
    fa = cap_a.frames(rec_a.path, cap_a.select(10))
    fb = cap_b.frames(rec_b.path, cap_b.select(10))
    assert [f.step for f in fa] == [f.step for f in fb]
    for a, b in zip(fa, fb, strict=True):
        assert np.array_equal(a.occupancy, b.occupancy) and np.array_equal(a.grid, b.grid)


class NoBelief:
    """A policy without ``belief_view``: pictures still work, without a belief."""

    def __init__(self) -> None:
        self.inner = FrontierPolicy()
        self.stats = self.inner.stats

    @property
    def memory(self):  # type: ignore[no-untyped-def]
        return self.inner.memory

    def reset(self, task) -> None:  # type: ignore[no-untyped-def]
        self.inner.reset(task)
        self.stats = self.inner.stats

    def act(self, obs: Observation) -> Action | None:
        return self.inner.act(obs)


def test_a_policy_without_belief_view_is_drawn_without_a_belief() -> None:
    capture = EpisodeCapture(max_frames=5)
    grid_map = load_env("small-h-shape")
    record = run_episode(grid_map, load_env_episodes("small-h-shape")[0], method=NoBelief(),
                         observer=capture)
    assert not capture.has_belief
    frames = capture.frames(record.path, capture.select(5))
    assert frames and all(f.grid is None and f.kind == "none" and f.subgoal is None
                          for f in frames)


def test_a_policy_without_memory_is_a_clear_error() -> None:
    grid_map = load_env("small-h-shape")
    with pytest.raises(ConfigError, match="keeps no seen grid"):
        capture_episode(grid_map, load_env_episodes("small-h-shape")[0], method="oracle")


def test_steps_outside_the_episode_are_errors() -> None:
    grid_map = load_env("small-plaza")
    record, capture = capture_episode(grid_map, Episode(start=(6, 3), goal="10",
                                                        command="Go to room 10"),
                                      method="frontier")
    with pytest.raises(ConfigError, match="not in the episode"):
        capture.frames(record.path, [record.steps + 1])


@pytest.mark.parametrize("text", ["", "a,b", "0,3", "-1"])
def test_parse_steps_rejects_bad_lists(text: str) -> None:
    with pytest.raises(ConfigError, match="--at-steps"):
        parse_steps(text)


def test_parse_steps_sorts_and_dedupes() -> None:
    assert parse_steps("27, 1,10,10") == [1, 10, 27]
