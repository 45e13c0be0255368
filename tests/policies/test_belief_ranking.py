"""Ranking frontiers from what the memory keeps (its frontier, its unknown cells counted
in blocks) gives what passes over every cell give, and the lowering around rooms of
another block is the same bit for bit when it multiplies one line a row or column."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.agent.memory import AgentMemory
from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.policies.belief import (
    EMPTY,
    Bump,
    Cone,
    Evidence,
    HalfPlane,
    Way,
    _elsewhere,
    rank_frontiers,
)
from signnav.world.env import NavEnv


def _reference_elsewhere(belief: np.ndarray, rr: np.ndarray, cc: np.ndarray,
                         cells: list[tuple[int, int]], radius: float, weight: float
                         ) -> np.ndarray:
    pts = np.asarray(cells, dtype=np.float64)
    s2 = 2.0 * radius**2
    near_r = np.exp(-((rr[None, :] - pts[:, 0:1]) ** 2) / s2)
    near_c = np.exp(-((cc[None, :] - pts[:, 1:2]) ** 2) / s2)
    out: np.ndarray = belief * (1.0 - weight * np.max(near_r[:, :, None] * near_c[:, None, :],
                                                       axis=0))
    return out


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(1, 30), cols=st.integers(1, 30),
       n=st.integers(1, 25), radius=st.floats(1.0, 20.0))
def test_the_lowering_round_other_rooms_is_the_full_products_max(
        seed: int, rows: int, cols: int, n: int, radius: float) -> None:
    rng = np.random.default_rng(seed)
    # rooms along corridors: few distinct rows or columns
    lines = rng.integers(0, max(rows, cols), size=3)
    cells = [(int(rng.choice(lines)) % rows, int(rng.integers(cols))) if rng.random() < 0.5
             else (int(rng.integers(rows)), int(rng.choice(lines)) % cols) for _ in range(n)]
    belief = rng.random((rows, cols))
    rr = np.arange(rows, dtype=np.float64) * 1.7 + 0.5
    cc = np.arange(cols, dtype=np.float64) * 1.7 + 0.5
    assert np.array_equal(_elsewhere(belief, rr, cc, cells, radius, 0.6),
                          _reference_elsewhere(belief, rr, cc, cells, radius, 0.6))


def _walked(name: str, steps: int, seed: int) -> AgentMemory:
    m = load_env(name)
    ep = load_env_episodes(name)[0]
    env = NavEnv(m, goal=ep.command, start=ep.start)
    obs, _ = env.reset(seed=0)
    memory = AgentMemory(m.shape)
    memory.update(obs)
    memory.unknown_blocks(5)  # kept from here on, as a policy's would be
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        obs, *_ = env.step(int(rng.integers(4)))
        memory.update(obs)
    return memory


@pytest.mark.parametrize(("name", "seed"), [("large-h-shape", 0), ("large-offices", 1),
                                            ("noisy-polycam", 2)])
def test_ranking_from_the_memory_is_ranking_from_the_grid(name: str, seed: int) -> None:
    memory = _walked(name, 250, seed)
    occ = memory.occupancy
    for block in (1, 3, 5):
        b = memory.unknown_blocks(block)
        rows, cols = occ.shape
        padded = np.zeros((b.shape[0] * block, b.shape[1] * block), dtype=np.int64)
        padded[:rows, :cols] = occ == -1
        assert np.array_equal(b, padded.reshape(b.shape[0], block, b.shape[1], block)
                              .sum(axis=(1, 3)))
    r, c = memory.position
    # rooms of another block: the ones seen, else a few cells along the agent's row
    rooms = [cell for cell, lab in memory.labels.items() if lab.room][:12] or \
        [(r, max(0, c - k)) for k in (3, 6, 9)]
    some = Evidence(planes=(HalfPlane((r, c), "left", 0.3),
                            HalfPlane((r, c), "down", 0.5, 0.2)),
                    bumps=(Bump((r + 10.0, c - 20.0)),), elsewhere=tuple(rooms),
                    cones=(Cone((r, c), "up", 0.4),), ways=(Way((r, c), "left"),))
    frontier = np.argwhere(memory.frontier)
    exclude = [tuple(map(int, c)) for c in frontier[::7][:5]]
    for evidence in (EMPTY, some):
        for view in (3, 15, 31):
            plain = rank_frontiers(occ, evidence, memory.position, view, exclude=exclude)
            kept = rank_frontiers(occ, evidence, memory.position, view, exclude=exclude,
                                  memory=memory)
            assert plain and kept == plain
