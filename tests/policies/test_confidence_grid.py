"""The confidence grid kept as bands (no pass over every cell) is the paper's dense grid:
the same values bit for bit, the same argmax cells and centroid, the same nearest
argmax cell to a centroid that fell in a wall."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.agent import memory as memory_module
from signnav.agent.memory import AgentMemory
from signnav.policies import confidence
from signnav.policies.confidence import ConfidenceGrid, add_region
from signnav.reasoning.base import Region

REGIONS: tuple[Region, ...] = ("up", "down", "left", "right")


def _episode(seed: int, rows: int, cols: int, steps: int, alpha: float
             ) -> Iterator[tuple[ConfidenceGrid, AgentMemory, np.ndarray]]:
    """A random run of answers and views: the banded grid, the memory, and the dense grid
    as the paper's Algorithm 1 computes it (decay, add the region, zero what is seen),
    after each step (the grid and the memory are the same objects each time)."""
    rng = np.random.default_rng(seed)
    grid = ConfidenceGrid((rows, cols), alpha)
    memory = AgentMemory((rows, cols))
    dense = np.zeros((rows, cols))
    for _ in range(steps):
        pos = (int(rng.integers(rows)), int(rng.integers(cols)))
        seen = np.zeros((rows, cols), dtype=bool)
        k = int(rng.integers(0, 4))
        seen[max(0, pos[0] - k):pos[0] + k + 1, max(0, pos[1] - k):pos[1] + k + 1] = True
        occ = (rng.random((rows, cols)) < 0.2).astype(np.int8)
        memory.reveal(seen, occ, occ)
        region = REGIONS[int(rng.integers(4))]
        grid.update(region, pos)
        dense *= alpha
        add_region(dense, region, pos)
        dense[memory.explored] = 0.0
        yield grid, memory, dense


def _check(grid: ConfidenceGrid, memory: AgentMemory, dense: np.ndarray, *, exact: bool
           ) -> None:
    kept = grid.dense(memory.explored)
    rects, n, sum_r, sum_c = grid.argmax(memory)
    if exact:
        assert np.array_equal(kept, dense)
    else:
        np.testing.assert_allclose(kept, dense, rtol=1e-9, atol=1e-12)
        dense = kept  # the separable form's own argmax, rounded its way
    peak = dense.max()
    if peak <= 0.0:
        assert (rects, n) == ([], 0)
        return
    rr, cc = np.nonzero(dense == peak)
    assert (n, sum_r, sum_c) == (len(rr), int(rr.sum()), int(cc.sum()))
    marked = np.zeros(dense.shape, dtype=bool)
    for r0, r1, c0, c1 in rects:
        marked[r0:r1, c0:c1] = True
    assert (marked & ~memory.explored == (dense == peak)).all()
    target = (round(float(rr.mean())), round(float(cc.mean())))
    i = int(np.argmin((rr - target[0]) ** 2 + (cc - target[1]) ** 2))
    assert grid.nearest(memory, rects, target) == (int(rr[i]), int(cc[i]))


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(1, 40), cols=st.integers(1, 40),
       steps=st.integers(1, 40), alpha=st.sampled_from([0.9, 0.5, 0.99]))
def test_the_banded_grid_is_the_dense_grid(seed: int, rows: int, cols: int, steps: int,
                                           alpha: float) -> None:
    for grid, memory, dense in _episode(seed, rows, cols, steps, alpha):
        assert grid.exact
        _check(grid, memory, dense, exact=True)


@pytest.mark.parametrize("seed", range(6))
def test_past_the_budget_the_separable_form_goes_on(seed: int,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(confidence, "TABLE_BUDGET", 4)
    checked = 0
    for grid, memory, dense in _episode(seed, 30, 37, 60, 0.9):
        if not grid.exact:
            _check(grid, memory, dense, exact=False)
            checked += 1
    assert checked


@pytest.mark.parametrize(("seed", "alpha"), [(0, 0.5), (1, 0.9), (2, 0.5)])
def test_the_separable_argmax_over_many_blocks_is_the_dense_ones(
        seed: int, alpha: float, monkeypatch: pytest.MonkeyPatch) -> None:
    # Memory blocks of 8 cells: the argmax's bound over blocks has many blocks to order,
    # and with alpha 0.5 old answers fall below the last bit, so that many pairs of
    # line values tie at the top.
    monkeypatch.setattr(confidence, "TABLE_BUDGET", 4)
    monkeypatch.setattr(memory_module, "BLOCK", 8)
    checked = 0
    for step, (grid, memory, dense) in enumerate(_episode(seed, 61, 83, 160, alpha)):
        assert memory.explored_blocks.block == 8
        if not grid.exact and step % 4 == 0:
            _check(grid, memory, dense, exact=False)
            checked += 1
    assert checked > 20
