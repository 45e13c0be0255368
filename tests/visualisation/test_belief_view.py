"""The read-only belief interface of the policies that have one."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.evaluation.runner import run_episode
from signnav.planning.frontier import frontier_cells
from signnav.policies.base import BeliefView, Believes, Policy
from signnav.policies.confidence import ConfidenceGridPolicy
from signnav.world.cells import Action


def _views(method: str, env: str = "large-offices", index: int = 0) -> list[tuple]:
    seen: list[tuple] = []

    def observe(moves: int, policy: Policy, action: Action | None) -> None:
        assert isinstance(policy, Believes)
        view = policy.belief_view()
        memory = policy.memory  # type: ignore[attr-defined]
        conf = policy.conf.copy() if isinstance(policy, ConfidenceGridPolicy) else None
        seen.append((view, memory.occupancy.copy(), memory.goal_mask(goal).copy(), conf))

    grid_map = load_env(env)
    episode = load_env_episodes(env)[index]
    goal = episode.goal
    run_episode(grid_map, episode, method=method, observer=observe)
    return seen


def test_ours_shows_its_confidence_grid_read_only() -> None:
    views = _views("ours")
    assert views
    for view, _occ, _goal, conf in views:
        assert isinstance(view, BeliefView) and view.kind == "confidence"
        assert conf is not None  # the policy's grid C when the view was taken
        assert view.grid is not None and view.grid.shape == conf.shape
        assert np.array_equal(view.grid, conf)
        with pytest.raises(ValueError):
            view.grid[0, 0] = 1.0
        assert view.answer.startswith("region=")
    assert any(v.subgoal is not None for v, *_ in views)


def test_frontier_subgoal_is_a_frontier_or_the_seen_goal() -> None:
    views = _views("frontier")
    for view, occ, goal_mask, _ in views:
        assert view.kind == "none" and view.grid is None and view.answer == ""
        assert view.subgoal is not None
        assert frontier_cells(occ)[view.subgoal] or goal_mask[view.subgoal]
    assert goal_mask_reached(views)


def goal_mask_reached(views: list[tuple]) -> bool:
    """The last decisions head for the seen goal."""
    view, _, goal_mask, _ = views[-1]
    return bool(goal_mask[view.subgoal])
