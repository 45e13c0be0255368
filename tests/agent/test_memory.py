"""``AgentMemory``: what the agent has seen, folded in from observations."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from signnav.agent.memory import AgentMemory
from signnav.vocabulary import Seen
from signnav.world.env import NavEnv
from signnav.world.mapfile import load_map


def test_memory_starts_unknown_and_keeps_what_was_seen(corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    env = NavEnv(grid_map, view=3)
    obs, _ = env.reset(seed=0, options={"start": (1, 1), "goal": "103"})
    memory = AgentMemory(grid_map.shape)
    assert (memory.occupancy == Seen.UNKNOWN).all() and not memory.explored.any()
    assert memory.update(obs) == bool(obs["labels"])
    assert memory.position == (1, 1) and memory.visited[1, 1]
    seen = memory.explored.copy()
    assert seen[0:3, 0:3].all() and not seen[:, 3:].any()  # the 3 x 3 window
    assert np.array_equal(memory.occupancy[seen], grid_map.occupied[seen].astype(np.int8))
    obs, *_ = env.step(3)  # right
    memory.update(obs)
    assert (memory.explored >= seen).all()  # nothing seen is forgotten
    assert memory.snapshot().position == (1, 2)
