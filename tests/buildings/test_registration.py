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


def test_the_multifloor_buildings_are_registered() -> None:
    from signnav.buildings.multifloor import multifloor_dir, multifloor_entries
    from signnav.buildings.registration import MULTIFLOOR_IDS

    built = [e.name for e in multifloor_entries()
             if (multifloor_dir() / f"{e.name}.map.yaml").is_file()]
    assert sorted(MULTIFLOOR_IDS.values()) == sorted(built)
    assert env_id("mf-h-lift") in MULTIFLOOR_IDS
    assert MULTIFLOOR_IDS[env_id("mf-h-lift")] == "mf-h-lift"
    register_envs()
    assert set(MULTIFLOOR_IDS) <= set(gymnasium.registry)


@pytest.mark.parametrize("gid", sorted(__import__(
    "signnav.buildings.registration", fromlist=["MULTIFLOOR_IDS"]).MULTIFLOOR_IDS))
def test_multifloor_env_contract(gid: str) -> None:
    env = gymnasium.make(gid)
    check_env(env.unwrapped, skip_render_check=True)
    assert env.action_space.n == 6  # type: ignore[attr-defined]
    obs, _ = env.reset(seed=3)
    assert obs["level"] == 0 and "links" in obs
    assert _rollout(gid, 7) == _rollout(gid, 7)
