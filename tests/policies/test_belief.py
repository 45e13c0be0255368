"""The belief over the goal's cell and the ranking of frontiers by it (signnav's method),
built from any reasoner's evidence; every number from :class:`BeliefParams` (``P``)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from numpy.typing import NDArray

from signnav.policies import PolicySetup, make_policy
from signnav.policies.base import Task
from signnav.policies.belief import DEFAULT as P
from signnav.policies.belief import (
    EMPTY,
    Evidence,
    HalfPlane,
    Way,
    goal_belief,
    model_evidence,
    rank_frontiers,
    reading_evidence,
)
from signnav.reasoning import make_reasoner
from signnav.reasoning.base import (
    RegionPrediction,
    SignReading,
)
from signnav.reasoning.signs import superseded
from signnav.world.grid import GridMap, Label


def test_belief_follows_signs() -> None:
    occ = np.full((5, 9), -1, dtype=np.int8)
    left = Evidence(planes=(HalfPlane((2, 4), "left", P.sign_outside),))
    belief = goal_belief(occ, left)
    assert belief[2, 0] == 1.0 and belief[2, 8] == pytest.approx(0.02)
    occ[1:4, 2:7] = 0  # a known room around the sign; frontiers on both sides
    ranked = rank_frontiers(occ, left, (2, 4), view=3)
    assert ranked and ranked[0].cell[1] < 4


def test_a_later_sign_on_the_way_supersedes_the_first() -> None:
    # A hall's sign says "up" (its only exit); at the top a second sign names the goal
    # and says "left": the way starts up, but the goal may be anywhere left, even
    # below the hall. A sign sending the goal straight back keeps the first (between).
    hall = SignReading((20, 10), "up")
    top = SignReading((2, 10), "left")
    back = SignReading((2, 10), "down")
    aside = SignReading((20, 2), "up")  # not on the first sign's way
    assert superseded([hall, top]) == [True, False]
    assert superseded([hall, back]) == [False, False]
    assert superseded([hall, aside]) == [False, False]
    # The reader decides (the belief only uses its mark):
    marked = tuple(dataclasses.replace(s, superseded=done)
                   for s, done in zip((hall, top), superseded([hall, top]), strict=True))
    pred = RegionPrediction(region="up", reasoning="", pattern="", signs=marked)
    planes = reading_evidence(pred).planes
    assert [(p.direction, p.outside, p.regain) for p in planes] == [
        ("up", P.superseded_outside, P.superseded_regain), ("left", P.sign_outside, None)]
    # The later sign's way goes on along its line; the superseded one's does not.
    assert reading_evidence(pred).ways == (Way((2, 10), "left"),)
    occ = np.full((30, 20), -1, dtype=np.int8)
    belief = goal_belief(occ, dataclasses.replace(reading_evidence(pred), ways=()))
    # Below the hall, on the left: the superseded sign's wrong side, which regains
    # belief the farther it is aside from the sign (a way round a block).
    length = P.superseded_regain * (30 + 20)
    assert belief[25, 9] == pytest.approx(
        P.superseded_outside + (1 - P.superseded_outside) * (1 - np.exp(-1 / length)))
    assert P.superseded_outside < belief[25, 9] < belief[25, 5] < belief[25, 0] < belief[5, 5]
    assert belief[5, 5] == 1.0
    assert belief[25, 15] < belief[25, 5]  # the later sign's wrong side


def test_a_signs_way_runs_along_its_line() -> None:
    # "Room 9 up" at (20, 10): the way starts up the sign's column and more often goes on
    # than turns, so the belief above the sign is highest near its column.
    pred = RegionPrediction(region="up", reasoning="", pattern="",
                            signs=(SignReading((20, 10), "up"),))
    evidence = reading_evidence(pred)
    assert evidence.ways == (Way((20, 10), "up"),)
    belief = goal_belief(np.full((30, 40), -1, dtype=np.int8), evidence, radius=8)
    assert belief[5, 10] == pytest.approx(1 + P.way_floor)
    assert belief[5, 10] > belief[5, 10 + int(P.way_spread * 8)] > belief[5, 30]
    assert belief[5, 30] == pytest.approx(P.way_floor, rel=1e-3)  # far aside: the floor
    assert belief[25, 10] == pytest.approx((1 + P.way_floor) * P.sign_outside)  # wrong side
    # A model's answer that reports the sign carries the same way as a reading of it.
    assert model_evidence(pred, (20, 20), trust=0.5).ways == evidence.ways


def test_of_two_frontiers_as_far_the_one_on_the_signs_line_is_taken() -> None:
    # A corridor along row 20 with two openings up, at columns 10 and 30; the sign at
    # (20, 10) says up. From (20, 22) the opening at 30 is nearer, and without the way
    # it would be taken first; the way makes the sign's own opening worth more.
    occ = np.full((31, 41), -1, dtype=np.int8)
    occ[19, :] = occ[21, :] = 1
    occ[20, :] = 0
    occ[19, 10] = occ[19, 30] = 0
    pred = RegionPrediction(region="up", reasoning="", pattern="",
                            signs=(SignReading((20, 10), "up"),))
    evidence = reading_evidence(pred)
    assert rank_frontiers(occ, evidence, (20, 22), view=11)[0].cell == (19, 10)
    plain = dataclasses.replace(evidence, ways=())
    assert rank_frontiers(occ, plain, (20, 22), view=11)[0].cell == (19, 30)


def _open_field() -> NDArray[np.int8]:
    """A known strip (rows 0-2) on top of a 60-wide unknown field: 60 frontier cells."""
    occ = np.full((30, 60), -1, dtype=np.int8)
    occ[0:3, :] = 0
    return occ


def test_spent_frontier_cells_are_left_out_before_the_best_are_taken() -> None:
    occ = _open_field()
    first = rank_frontiers(occ, EMPTY, (1, 30), view=5, count=8)
    spent = {c.cell for c in first}
    again = rank_frontiers(occ, EMPTY, (1, 30), view=5, count=8, exclude=spent)
    assert len(again) == 8 and not spent & {c.cell for c in again}


def test_the_belief_gathers_round_the_room_numbered_nearest_the_goal() -> None:
    # Room 6061 was seen at (10, 30); the goal 6069 is probably within about 12 cells.
    pred = RegionPrediction(region="up", reasoning="", pattern="",
                            nearest_room=((10, 30), 12.0))
    bumps = reading_evidence(pred).bumps
    assert [(b.centre, b.floor, b.sigma) for b in bumps] == [((10.0, 30.0), P.nearest_floor,
                                                              15.0)]
    belief = goal_belief(np.full((40, 60), -1, dtype=np.int8), reading_evidence(pred))
    assert belief[10, 30] == pytest.approx(1 + P.nearest_floor)
    assert belief[10, 30] > belief[10, 45] > belief[35, 5] > P.nearest_floor - 1e-9


def test_rooms_of_another_block_push_the_search_elsewhere() -> None:
    occ = np.full((5, 40), -1, dtype=np.int8)
    occ[1:4, 15:25] = 0  # a known stretch of corridor in the middle
    plain = goal_belief(occ)
    assert plain[2, 5] == plain[2, 34] == 1.0
    # Rooms 110-118 were seen on the right: a goal 207 is probably on the left.
    other = Evidence(elsewhere=((0, 30), (0, 33), (0, 36)))
    belief = goal_belief(occ, other, radius=5)
    assert belief[2, 34] < 0.5 < belief[2, 5]
    ranked = rank_frontiers(occ, other, (2, 20), view=11, rule="ratio")
    assert ranked[0].cell[1] < 20
    # the expected path takes no frontier on the right either (here one beside the agent)
    assert rank_frontiers(occ, other, (2, 20), view=11)[0].cell[1] <= 20


def test_rooms_of_one_other_block_are_one_piece_of_evidence() -> None:
    # A sign says the goal is left; eight rooms of another block line the corridor on
    # the way (the sign also sends their block left). Multiplied as independent
    # evidence they pushed the belief beside them below the sign's wrong side; each
    # cell is lowered by its nearest room, never more than one room's weight.
    occ = np.full((5, 60), -1, dtype=np.int8)
    rooms = tuple((0, c) for c in range(14, 30, 2))
    evidence = Evidence(planes=(HalfPlane((2, 30), "left", P.sign_outside),), elsewhere=rooms,
                        elsewhere_weight=P.other_block_mixed)
    belief = goal_belief(occ, evidence, radius=8)
    assert belief[2, 22] >= 1.0 - P.other_block_mixed - 1e-9
    assert belief[2, 22] > 10 * belief[2, 40]  # the sign's side beats its wrong side
    one = goal_belief(occ, dataclasses.replace(evidence, elsewhere=((0, 22),)), radius=8)
    assert belief[2, 22] == pytest.approx(one[2, 22])  # the nearest room alone counts


def test_a_frontier_toward_the_belief_beats_one_away_from_it() -> None:
    # A long corridor, known in the middle; the sign says the goal is left. Both ends are
    # frontiers with the same view; the left one is nearer the belief's bulk.
    occ = np.full((3, 60), -1, dtype=np.int8)
    occ[:, 20:40] = 0
    left = Evidence(planes=(HalfPlane((1, 30), "left", P.sign_outside),))
    ranked = {c.cell: c for c in rank_frontiers(occ, left, (1, 30), view=5)}
    west = [c for cell, c in ranked.items() if cell[1] == 20]
    east = [c for cell, c in ranked.items() if cell[1] == 39]
    assert west and (not east or west[0].beyond < east[0].beyond)


def test_rules_reports_other_blocks_and_whether_a_sign_tells_them_apart() -> None:
    from signnav.agent.memory import AgentMemory
    from signnav.world.env import NavEnv

    kinds = np.ones((5, 41), dtype=np.int8)
    kinds[1:4, 1:40] = 0
    labels: dict[tuple[int, int], Label] = {
        (0, 13 + 3 * i): Label(room=str(110 + i)) for i in range(5)}
    wing = GridMap(name="wing", kinds=kinds, labels=labels)
    signed = GridMap(name="wing", kinds=kinds, labels={**labels, (4, 12): Label(
        sign="Rooms 201-210 to the left")})
    mixed = GridMap(name="wing", kinds=kinds, labels={**labels, (4, 12): Label(
        sign="Rooms 110-114, 201-210 to the left")})
    for grid_map, goal, expect in [(wing, "207", {(0, 13), (0, 16)}), (wing, "112", set()),
                                   (signed, "207", {(0, 13), (0, 16)})]:
        env = NavEnv(grid_map, goal="110", view=11)
        obs, _ = env.reset(options={"start": (2, 12)})
        memory = AgentMemory(grid_map.shape)
        memory.update(obs)
        pred = make_reasoner("rules").predict_region(memory.snapshot(), goal)
        assert set(pred.elsewhere) == expect, goal
        # A sign that names the goal's block alone outweighs the blocks seen.
        if grid_map is signed:
            assert pred.signs and not pred.signs[0].other_blocks
            assert reading_evidence(pred).elsewhere_weight == 0.0
    env = NavEnv(mixed, goal="110", view=11)
    obs, _ = env.reset(options={"start": (2, 12)})
    memory = AgentMemory(mixed.shape)
    memory.update(obs)
    pred = make_reasoner("rules").predict_region(memory.snapshot(), "207")
    assert pred.signs and pred.signs[0].other_blocks
    assert reading_evidence(pred).elsewhere_weight > 0.0


def test_signnav_does_not_fall_back_while_unspent_frontiers_are_left() -> None:
    # The 32 best frontier cells are spent (reached, or found unreachable); the method
    # still heads for one of the others instead of exploring nearest-first.
    policy = make_policy("signnav", PolicySetup(reasoner=make_reasoner("rules")))
    policy.reset(Task(goal="9", command="Go to room 9", shape=(30, 60), view=5, horizon=100))
    field = _open_field()
    policy.memory.reveal(field != -1, field, np.full_like(field, -1))
    policy.memory.position = (1, 30)
    top = rank_frontiers(policy.memory.occupancy, EMPTY, (1, 30), view=5)
    assert len(top) == 32
    policy._spent.update(c.cell for c in top)
    policy._rank()
    assert policy._choice is not None and policy._choice not in policy._spent
