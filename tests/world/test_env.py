"""The NavEnv contract: the Gymnasium checker, seeding, rewards, bumps, horizon."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from signnav.errors import ConfigError, GoalError
from signnav.world.cells import Action
from signnav.world.env import NavEnv
from signnav.world.mapfile import load_map


@pytest.fixture
def env(corridor_path: Path) -> NavEnv:
    return NavEnv(load_map(corridor_path), goal="Go to room 103")


def test_passes_gymnasium_checker(env: NavEnv) -> None:
    check_env(env, skip_render_check=True)


def test_reaching_the_goal(env: NavEnv) -> None:
    obs, info = env.reset(options={"start": (1, 1)})
    assert info["goal"] == "103" and obs["goal"] == "Go to room 103"
    rewards = []
    for _ in range(3):
        obs, reward, terminated, truncated, info = env.step(Action.RIGHT)
        rewards.append(reward)
    assert rewards == [-1.0, -1.0, 0.0]
    assert terminated and not truncated and info["success"]
    assert obs["position"].tolist() == [1, 4]


def test_bump_counts_as_a_step(env: NavEnv) -> None:
    env.reset(options={"start": (1, 1)})
    _, reward, *_ , info = env.step(Action.UP)
    assert info["position"] == (1, 1) and info["steps"] == 1 and reward == -1.0


def test_horizon_truncates(corridor_path: Path) -> None:
    env = NavEnv(load_map(corridor_path), goal="103", horizon=2)
    env.reset(options={"start": (1, 7)})
    env.step(Action.LEFT)
    *_, terminated, truncated, _ = env.step(Action.LEFT)
    assert truncated and not terminated


def test_random_start_is_seeded() -> None:
    from signnav.world.mapfile import loads_map

    m = loads_map("format: signnav-map/1\nname: open\ngrid: |\n  ######\n  #....#\n  #....#\n"
                  "  ##D###\nlabels:\n  - {cell: [3, 2], room: '1'}\n")
    starts = [NavEnv(m).reset(seed=s)[1]["position"] for s in (1, 1, 2, 3, 4)]
    assert starts[0] == starts[1]
    assert len(set(starts)) > 1


def test_same_seed_same_episode(corridor_path: Path) -> None:
    m = load_map(corridor_path)
    runs = []
    for _ in range(2):
        env = NavEnv(m, goal="101")
        obs, _ = env.reset(seed=123, options={"start": (1, 7)})
        trace = [obs["position"].tolist()]
        rng = np.random.default_rng(7)
        for a in rng.integers(0, 4, 20):
            obs, *_ = env.step(int(a))
            trace.append(obs["position"].tolist())
        runs.append(trace)
    assert runs[0] == runs[1]


def test_env_pickles(env: NavEnv) -> None:
    env.reset(options={"start": (1, 1)})
    clone = pickle.loads(pickle.dumps(env))
    assert clone.position == env.position


def test_bad_inputs_are_clear_errors(env: NavEnv) -> None:
    with pytest.raises(GoalError, match="no room '999'; closest ids"):
        env.reset(options={"goal": "Go to room 999"})
    with pytest.raises(GoalError, match="no room id"):
        env.reset(options={"goal": "go somewhere nice"})
    with pytest.raises(ConfigError, match="not a free cell"):
        env.reset(options={"start": (0, 0)})
    with pytest.raises(ConfigError, match="unknown reset option"):
        env.reset(options={"begin": (1, 1)})
    env.reset(options={"start": (1, 1)})
    with pytest.raises(ConfigError, match="action must be 0-3"):
        env.step(7)
