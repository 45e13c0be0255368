"""Every registered gymnasium id passes the same contract test."""

from __future__ import annotations

import pickle

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from signnav.buildings.registration import ENV_IDS, env_id, register_envs

register_envs()


def test_ids_follow_the_naming_scheme() -> None:
    assert env_id("small-h-shape") == "signnav/SmallHShape-v0"
    assert len(ENV_IDS) == 7
    register_envs()  # idempotent
    assert all(i in gymnasium.registry for i in ENV_IDS)


def _rollout(env_name: str, seed: int) -> list[tuple[object, ...]]:
    env = gymnasium.make(env_name)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    trace: list[tuple[object, ...]] = [tuple(obs["position"])]
    for _ in range(40):
        obs, reward, term, trunc, _ = env.step(int(rng.integers(4)))
        trace.append((tuple(obs["position"]), reward, term, trunc, len(obs["labels"])))
        if term or trunc:
            break
    env.close()
    return trace


@pytest.mark.parametrize("gid", sorted(ENV_IDS))
def test_env_contract(gid: str) -> None:
    env = gymnasium.make(gid)
    check_env(env.unwrapped, skip_render_check=True)
    assert _rollout(gid, 7) == _rollout(gid, 7)
    clone = pickle.loads(pickle.dumps(env.unwrapped))
    a, _ = clone.reset(seed=3)
    b, _ = env.unwrapped.reset(seed=3)
    assert np.array_equal(a["occupancy"], b["occupancy"])
    assert np.array_equal(a["position"], b["position"])
