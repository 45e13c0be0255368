"""Ranking frontiers from what the memory keeps (its frontier, its unknown cells counted
in blocks) gives what passes over every cell give, and the lowering around rooms of
another block is the same bit for bit when it multiplies one line a row or column."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.agent.memory import AgentMemory
from signnav.planning.bfs import bfs
from signnav.policies.belief import (
    DEFAULT,
    EMPTY,
    Bump,
    Cone,
    Evidence,
    HalfPlane,
    Rule,
    Way,
    _elsewhere,
    best_frontier,
    rank_frontiers,
    view_radius,
)
from signnav.vocabulary import Seen
from tests.helpers import random_walk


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
    for weight in (0.0, 0.6, 1.0):
        assert np.array_equal(_elsewhere(belief, rr, cc, cells, radius, weight),
                              _reference_elsewhere(belief, rr, cc, cells, radius, weight))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.integers(1, 160), cols=st.integers(1, 160),
       n=st.integers(1, 40), radius=st.floats(1.0, 8.0), weight=st.sampled_from([0.6, 1.0]))
def test_far_from_every_other_room_nothing_is_lowered_and_near_them_the_same(
        seed: int, rows: int, cols: int, n: int, radius: float, weight: float) -> None:
    # Rooms far apart on a grid much larger than their reach: the factor is worked out
    # only round each group of rooms, and is bit for bit the products over every cell.
    rng = np.random.default_rng(seed)
    lines = rng.integers(0, 3 * max(rows, cols), size=4)
    cells = [(int(rng.choice(lines)) % (3 * rows), int(rng.integers(3 * cols)))
             if rng.random() < 0.5 else
             (int(rng.integers(3 * rows)), int(rng.choice(lines)) % (3 * cols))
             for _ in range(n)]
    belief = rng.random((rows, cols)) * (rng.random((rows, cols)) < 0.8)
    rr = np.arange(rows, dtype=np.float64) * 3 + 1.0
    cc = np.arange(cols, dtype=np.float64) * 3 + 1.0
    assert np.array_equal(_elsewhere(belief, rr, cc, cells, radius, weight),
                          _reference_elsewhere(belief, rr, cc, cells, radius, weight))


def _walked(name: str, steps: int, seed: int) -> AgentMemory:
    walk = random_walk(name, seed)
    walk.memory.unknown_blocks(5)  # kept from here on, as a policy's would be
    for _ in walk.steps(steps):
        pass
    return walk.memory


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


def _reference_best(occ: np.ndarray, evidence: Evidence, position: tuple[int, int], view: int,
                    rule: Rule, exclude: list[tuple[int, int]]) -> tuple[int, int] | None:
    """best_frontier as it was: every candidate's path length, searched out to the bound."""
    params = DEFAULT
    cands = rank_frontiers(occ, evidence, position, view, exclude=exclude, rule=rule)
    choice = cands[0].cell if cands else None
    if len(cands) > 1:
        far = max(abs(c.cell[0] - position[0]) + abs(c.cell[1] - position[1]) for c in cands)
        dist = bfs(occ == Seen.FREE, [position], max_dist=int(params.search_reach * far) + 2).dist
        if any(dist[c.cell] >= 0 for c in cands):
            cands = [c for c in cands if dist[c.cell] >= 0]
        best = -np.inf
        for c in cands:
            d = float(dist[c.cell]) if dist[c.cell] >= 0 else params.unreached_cost * far
            score = -(d + (1.0 - c.share) * c.beyond) if rule != "ratio" else \
                c.mass / (d + view_radius(view) + params.beyond_weight * c.beyond)
            if score > best:
                best, choice = score, c.cell
    return choice


@pytest.mark.parametrize(("name", "seed"), [("large-h-shape", 3), ("large-l-shape", 4),
                                            ("noisy-polycam", 5)])
def test_the_search_that_stops_at_the_bound_chooses_what_the_whole_search_chooses(
        name: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    for steps in (40, 160, 400):
        memory = _walked(name, steps, seed)
        occ = memory.occupancy
        r, c = memory.position
        rows, cols = occ.shape
        far = (int(rng.integers(rows)), int(rng.integers(cols)))
        for evidence in (EMPTY, Evidence(bumps=(Bump((float(far[0]), float(far[1])), 0.1, 8.0),)),
                         Evidence(planes=(HalfPlane((r, c), "up", 0.05),),
                                  ways=(Way((r, c), "right"),))):
            for rule in ("search", "path", "ratio"):
                for view in (5, 15):
                    exclude = [tuple(map(int, x)) for x in np.argwhere(memory.frontier)[::11][:4]]
                    want = _reference_best(occ, evidence, memory.position, view, rule, exclude)
                    assert best_frontier(occ, evidence, memory.position, view, exclude=exclude,
                                         rule=rule, memory=memory) == want
                    assert best_frontier(occ, evidence, memory.position, view, exclude=exclude,
                                         rule=rule) == want


@pytest.mark.parametrize(("name", "seed"), [("large-offices", 6), ("noisy-polycam", 7)])
def test_the_belief_kept_between_ranks_is_the_one_worked_out_afresh(name: str, seed: int
                                                                     ) -> None:
    # The memory keeps the coarse belief while the evidence stays, working out again only
    # the blocks whose unknown cells a view changed: each rank along a walk is the rank
    # from the grid, as the evidence changes now and then.
    walk = random_walk(name, seed)
    memory = walk.memory
    evidence = EMPTY
    for step in walk.steps(120):
        r, c = memory.position
        if step % 25 == 0:
            evidence = Evidence(planes=(HalfPlane((r, c), "left", 0.3),),
                                bumps=(Bump((r + 5.0, c - 9.0)),),
                                elsewhere=((r, max(0, c - 4)), (r, max(0, c - 8))),
                                ways=(Way((r, c), "up"),))
        if step % 3 == 0:
            plain = rank_frontiers(memory.occupancy, evidence, memory.position, 15)
            assert rank_frontiers(memory.occupancy, evidence, memory.position, 15,
                                  memory=memory) == plain
