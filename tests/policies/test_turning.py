"""A sensor that sees only ahead: the pilot learns it from what it sees, and signnav
counts each turn as the step it costs, in its paths and in its ranking of frontiers."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from signnav.buildings.catalog import load_env
from signnav.policies import PolicySetup, make_policy
from signnav.policies.base import Task
from signnav.policies.belief import EMPTY, rank_frontiers, turns_to
from signnav.policies.parts import Pilot
from signnav.reasoning import make_reasoner
from signnav.vocabulary import STEPS
from signnav.world.cells import Action
from signnav.world.env import NavEnv


def _task(shape: tuple[int, int], view: int) -> Task:
    return Task(goal="9", command="Go to room 9", shape=shape, view=view, horizon=100)


@pytest.mark.parametrize(("sensor", "directional"), [("window", False),
                                                      ("cone:fov=120:range=15", True)])
def test_the_pilot_learns_from_what_it_sees_whether_it_sees_only_ahead(
        sensor: str, directional: bool) -> None:
    grid_map = load_env("small-plaza")
    env = NavEnv(grid_map, sensor=sensor, goal="9", view=5)
    obs, _ = env.reset(options={"start": (6, 3), "heading": "right"})
    pilot = Pilot()
    pilot.reset(_task(grid_map.shape, 5))
    pilot.step(obs)
    assert pilot.directional is directional
    if directional:
        assert pilot.facing == "right"  # before any move: the one way it sees
        action = pilot.step(env.step(Action.UP)[0])  # a turn: it now faces up
        assert pilot.facing == "up" and action is not None


def test_the_turns_to_a_cell_are_those_of_a_two_legged_path() -> None:
    dr = np.array([0, 0, 5, 5, -3, 0, 4])
    dc = np.array([4, -4, 5, 0, 2, 0, -1])
    assert turns_to("right", dr, dc).tolist() == [0, 1, 1, 1, 1, 0, 2]
    assert turns_to("up", dr, dc).tolist() == [1, 1, 2, 1, 1, 0, 2]
    assert turns_to(None, dr, dc).tolist() == [0, 0, 1, 0, 1, 0, 1]


def _corridor() -> np.ndarray:
    """A known corridor (rows 9-11) across an unknown field, open above and below."""
    occ = np.full((21, 41), -1, dtype=np.int8)
    occ[9:12, :] = 0
    return occ


def test_with_turns_costing_a_step_the_frontier_ahead_is_ranked_first() -> None:
    occ = _corridor()
    # Above and below are alike; the agent faces down, so the frontier below is a turn
    # nearer (the tie otherwise goes to the first cell, above).
    plain = rank_frontiers(occ, EMPTY, (10, 20), view=5)[0].cell
    facing = rank_frontiers(occ, EMPTY, (10, 20), view=5, facing="down", turning=True)[0].cell
    assert plain[0] < 10 < facing[0]


def test_signnav_plans_the_path_with_the_fewest_turns_when_turns_cost_a_step() -> None:
    policy = make_policy("signnav", PolicySetup(reasoner=make_reasoner("rules")))
    policy.reset(_task((21, 41), 5))
    field = np.zeros((21, 41), dtype=np.int8)
    policy.memory.reveal(np.ones_like(field, dtype=bool), field, np.full_like(field, -1))
    policy.memory.position = (0, 0)
    policy.pilot.directional, policy.pilot.facing = True, "right"
    assert policy._toward((15, 30)) == Action.RIGHT
    ways = [next(d for d, s in STEPS.items() if (a[0] + s[0], a[1] + s[1]) == b)
            for a, b in itertools.pairwise(policy._plan)]
    assert len(policy._plan) == 46 and sum(a != b for a, b in itertools.pairwise(ways)) == 1


def test_knowing_no_cell_but_its_own_it_turns_the_way_the_sign_sends_the_goal() -> None:
    # small-h-shape, episode 3: the agent starts on the sign "Rooms 9-15 right" facing a
    # door, and its cone shows no free cell; it turns right and walks on, where the
    # nearest-frontier fallback turned down and left first.
    from signnav.buildings.catalog import load_env_episodes
    from signnav.evaluation.runner import run_episode

    grid_map = load_env("small-h-shape")
    episode = load_env_episodes("small-h-shape")[3]
    rec = run_episode(grid_map, episode, method="signnav", index=3,
                      sensor="cone:fov=120:range=15")
    assert rec.success and rec.path is not None
    assert rec.path[:3] == [(5, 3), (5, 3), (5, 4)] and rec.steps <= 6
