"""Figures and animations of any policy through the belief interface (a fake belief here,
as a policy with a belief over the goal's cell would give)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from signnav.agent.memory import AgentMemory
from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.evaluation.runner import run_episode
from signnav.policies.base import BeliefView, Policy, PolicyStats, Task, read_only
from signnav.policies.frontier import FrontierPolicy
from signnav.visualisation.animation import render_animation
from signnav.visualisation.capture import EpisodeCapture
from signnav.visualisation.figure import crop_window, render_frames_figure
from signnav.vocabulary import Seen
from signnav.world.cells import Action
from signnav.world.env import Observation


class GoalBelief:
    """Frontier exploration that 'believes' the goal is in any unknown cell (a method
    holding a frontier policy, as any method holds the parts it uses)."""

    def __init__(self) -> None:
        self.inner = FrontierPolicy()

    @property
    def stats(self) -> PolicyStats:
        return self.inner.stats

    @property
    def memory(self) -> AgentMemory:
        return self.inner.memory

    def reset(self, task: Task) -> None:
        self.inner.reset(task)

    def act(self, obs: Observation) -> Action | None:
        return self.inner.act(obs)

    def belief_view(self) -> BeliefView | None:
        grid = (self.memory.occupancy == Seen.UNKNOWN).astype(np.float64)
        heading = self.inner.belief_view()
        return BeliefView(kind="goal belief", grid=read_only(grid),
                          subgoal=heading.subgoal if heading else None,
                          answer="belief: the unknown")


def _capture(policy: Policy, env: str = "large-offices") -> tuple:
    capture = EpisodeCapture(max_frames=20)
    record = run_episode(load_env(env), load_env_episodes(env)[0], method=policy,
                         observer=capture)
    return record, capture


def test_any_policy_with_a_belief_is_drawn_with_it(tmp_path: Path) -> None:
    record, capture = _capture(GoalBelief())
    frames = capture.frames(record.path, [1, capture.steps])
    assert [f.kind for f in frames] == ["goal belief"] * 2
    assert frames[0].grid is not None and frames[0].grid.sum() > frames[1].grid.sum()
    with_belief = render_frames_figure(frames, tmp_path / "a.png")
    plain = FrontierPolicy()
    rec2, cap2 = _capture(plain)
    without = render_frames_figure(cap2.frames(rec2.path, [1, cap2.steps]), tmp_path / "b.png")
    with Image.open(with_belief) as a, Image.open(without) as b:
        assert a.size[1] > 1.4 * b.size[1]
    gif = render_animation(capture.frames(record.path, capture.select(10)),
                           tmp_path / "a.gif", total=capture.steps)
    with Image.open(gif) as im:
        assert im.n_frames == 10


def test_crop_window_holds_all_that_was_seen_and_aimed_at() -> None:
    record, capture = _capture(GoalBelief())
    frames = capture.frames(record.path, capture.available()[:3])
    r0, r1, c0, c1 = crop_window(frames)
    seen = np.argwhere(frames[-1].occupancy != -1)
    assert (seen.min(axis=0) >= (r0, c0)).all() and (seen.max(axis=0) < (r1, c1)).all()
    for f in frames:
        for r, c in [*f.path, *([f.subgoal] if f.subgoal else [])]:
            assert r0 <= r < r1 and c0 <= c < c1
    rows, cols = frames[0].occupancy.shape
    assert (r1 - r0) * (c1 - c0) < rows * cols  # early in an episode: a window, not all
