"""What the memory keeps up to date a view at a time equals what a pass over every cell
finds: the explored cells, the frontier, the blocks' counts, the goal's cells."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.agent.memory import BLOCK, AgentMemory
from signnav.planning.frontier import frontier_cells
from signnav.world.env import NavEnv
from tests.helpers import random_walk


def _walk(name: str, steps: int, seed: int = 0) -> tuple[NavEnv, AgentMemory, list[AgentMemory]]:
    walk = random_walk(name, seed)
    rows = walk.memory.shape[0]
    for _ in walk.steps(steps):
        if walk.rng.random() < 0.2:  # a bump into an unknown cell now and then
            r, c = walk.memory.position
            walk.memory.mark_occupied((min(r + 1, rows - 1), c))
    return walk.env, walk.memory, []


@pytest.mark.parametrize("name", ["small-plaza", "large-h-shape"])
def test_kept_grids_equal_a_pass_over_every_cell(name: str) -> None:
    _, memory, _ = _walk(name, 300)
    occ = memory.occupancy
    assert (memory.explored == (occ != -1)).all()
    assert (memory.frontier == frontier_cells(occ)).all()
    assert memory.frontier_count == int(frontier_cells(occ).sum())
    flat = np.flatnonzero(frontier_cells(occ))
    assert (memory.frontier_cells() == flat).all()
    rows, cols = occ.shape
    for r0, r1, c0, c1 in [(0, rows, 0, cols), (3, 70, 5, 97), (10, 11, 0, cols),
                           (BLOCK - 1, BLOCK + 2, 1, BLOCK * 2 + 1), (5, 5, 0, 9)]:
        rr, cc = np.nonzero(memory.explored[r0:r1, c0:c1])
        assert memory.explored_in(r0, r1, c0, c1) == \
            (len(rr), int((rr + r0).sum()), int((cc + c0).sum()))


def test_the_goals_cells_follow_the_labels() -> None:
    _, memory, _ = _walk("large-h-shape", 400)
    rooms = [lab.room for lab in memory.labels.values() if lab.room]
    assert rooms
    for goal in rooms[:5]:
        assert sorted(memory.goal_cells(goal)) == \
            sorted(c for c, lab in memory.labels.items() if lab.room == goal)
        mask = memory.goal_mask(goal)
        assert mask.any() and sorted(map(tuple, np.argwhere(mask))) == \
            sorted(memory.goal_reach(goal))


def test_the_grids_cannot_be_written_past_the_memory() -> None:
    memory = AgentMemory((4, 5))
    for grid in (memory.occupancy, memory.kinds, memory.explored, memory.frontier,
                 memory.visited):
        with pytest.raises(ValueError):
            grid[0, 0] = 1
    seen = np.zeros((4, 5), dtype=bool)
    seen[1:3, 1:4] = True
    occ = np.zeros((4, 5), dtype=np.int8)
    memory.reveal(seen, occ, occ)
    assert (memory.explored == seen).all()
    assert (memory.frontier == frontier_cells(memory.occupancy)).all()
