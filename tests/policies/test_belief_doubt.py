"""signnav's belief with doubt and blocks: an unsure sign spreads the belief over its
readings, a wing's numbering is evidence about that wing only, and frontiers are ranked
by the expected remaining search."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.policies.belief import (
    EMPTY,
    Mixture,
    best_frontier,
    goal_belief,
    rank_frontiers,
    reading_evidence,
    search_left,
)
from signnav.reasoning.base import RegionPrediction, SignReading
from signnav.reasoning.rules import RulesReasoner, other_place
from signnav.reasoning.views import reveal
from signnav.text.rooms import parse_room
from signnav.text.signs import SignWay
from signnav.world.grid import GridMap, Label


def test_an_unsure_sign_spreads_the_belief_over_its_readings() -> None:
    halves = (SignWay("left", None, 0.5), SignWay("right", None, 0.5))
    unsure = SignReading((10, 20), "left", rooms="Room 9 ahead", ways=halves)
    sure = SignReading((10, 20), "left", rooms="Room 9 <-")
    pred = RegionPrediction(region="left", reasoning="", pattern="", signs=(unsure,))
    evidence = reading_evidence(pred)
    assert evidence.mixtures == (Mixture((10, 20), (("left", None, 0.5),
                                                    ("right", None, 0.5))),)
    assert evidence.planes == () and evidence.ways == ()  # no sure direction
    occ = np.full((21, 41), -1, dtype=np.int8)
    spread = goal_belief(occ, evidence, radius=6)
    assert spread[10, 5] == pytest.approx(spread[10, 35])  # either way, as likely
    assert spread[10, 5] > spread[0, 20]  # along the corridor's axis, not across it
    one = goal_belief(occ, reading_evidence(RegionPrediction(
        region="left", reasoning="", pattern="", signs=(sure,))), radius=6)
    assert one[10, 5] / one[10, 35] > 40  # a sure sign: one side
    # a reading that is only half sure keeps half the belief as it was
    half = Mixture((10, 20), (("left", None, 0.5),))
    evidence_half = reading_evidence(RegionPrediction(
        region="left", reasoning="", pattern="",
        signs=(SignReading((10, 20), "left", ways=(SignWay("left", None, 0.5),)),)))
    assert evidence_half.mixtures == (half,)
    b = goal_belief(occ, evidence_half, radius=6)
    assert 1.0 < b[10, 5] / b[10, 35] < 3.0


WINGS = GridMap(
    name="wings",
    kinds=np.array([[1] * 23, [1] + [0] * 21 + [1], [1] * 23], dtype=np.int8),
    labels={(0, 2 + 2 * k): Label(room=f"D-10{k + 1}") for k in range(8)}
    | {(2, 3 + 2 * k): Label(room=f"D-11{k}") for k in range(4)},
)


def test_a_wings_numbering_is_evidence_about_that_wing_only() -> None:
    assert other_place(parse_room("D-101"), parse_room("A-111"))
    assert not other_place(parse_room("A-101"), parse_room("A-111"))
    assert other_place(parse_room("3.05"), parse_room("2.14"))
    assert other_place(parse_room("207"), parse_room("112"))
    assert not other_place(parse_room("45-118"), parse_room("112"))
    snap = reveal(WINGS, (1, 11), view=5, walked=[(1, c) for c in range(1, 22)])
    pred = RulesReasoner().predict_region(snap, "A-111")
    # D's rooms extrapolate nowhere for A-111: no pattern, and they say A is elsewhere
    assert pred.pattern == "" and pred.pattern_target is None and pred.nearest_room is None
    rooms = set(WINGS.labels)
    assert rooms <= set(pred.elsewhere) and len(rooms) == 12
    # and so does D's line on along its corridor (row 1), where more of D's rooms are
    assert {r for r, _ in set(pred.elsewhere) - rooms} == {1}
    own = RulesReasoner().predict_region(snap, "D-120")
    assert own.pattern and not own.elsewhere


def test_the_expected_remaining_path_does_not_walk_away_from_the_belief() -> None:
    # A corridor along row 10; its left end, 30 cells from the agent, opens on most of
    # the belief (the numbering puts the goal far left); its right end is 4 cells away
    # and opens on a little. Belief per step takes the near end, and would take the next
    # near frontier after it, and the next (the way the agent walked 40 steps down a
    # corridor away from the belief); the expected remaining path takes the far one.
    occ = np.ones((21, 81), dtype=np.int8)
    occ[2:19, 0:20] = -1  # unknown beyond the left end
    occ[9:12, 70:74] = -1  # and a little beyond the right end
    occ[10, 20:70] = 0
    pred = RegionPrediction(region="left", reasoning="", pattern="",
                            pattern_target=(10.0, 5.0))
    evidence = reading_evidence(pred)
    at = (10, 65)
    path = rank_frontiers(occ, evidence, at, view=9, rule="path")[0].cell
    ratio = rank_frontiers(occ, evidence, at, view=9, rule="ratio")[0].cell
    search = rank_frontiers(occ, evidence, at, view=9, rule="search")[0].cell
    assert path == (10, 20) and ratio == (10, 69)
    assert search == path  # gathered far off, the belief is walked to as by the path rule


def test_the_search_left_is_half_the_sweep_of_the_beliefs_area() -> None:
    counts = np.full((4, 5), 9)  # blocks of 9 unknown cells each
    flat = np.full((4, 5), 9.0)
    assert search_left(flat, counts, flat.sum(), view=9) == pytest.approx(180 / 2 / 9)
    gathered = np.zeros((4, 5))
    gathered[1, 2] = 9.0  # all of it on one block: 9 cells
    assert search_left(gathered, counts, 9.0, view=9) == pytest.approx(9 / 2 / 9)
    mostly = flat * 1e-3
    mostly[1, 2] = 9.0
    assert search_left(gathered, counts, 9.0, view=9) < \
        search_left(mostly, counts, mostly.sum(), view=9) < 180 / 2 / 9


def test_with_nothing_known_the_frontier_that_shows_more_is_searched_first() -> None:
    # A corridor along row 15 from column 60 to 99, the agent at column 81; its left part
    # runs through a seen block of walls, and an opening at column 93 looks onto the
    # unknown above. No evidence: the belief is flat. By the expected remaining path the
    # left end (21 steps; its view mostly seen walls, but nearer the middle of the
    # unknown) and the opening (13 steps, 1.5 times as much unknown in sight) come within
    # a step of each other, and the path rule heads for the middle; a share in sight is
    # worth the search it saves, so the search rule looks through the opening first.
    occ = -np.ones((31, 121), dtype=np.int8)
    occ[14:17, 60:100] = 1
    occ[4:27, 60:80] = 1
    occ[15, 60:100] = 0
    occ[14, 93] = 0
    at = (15, 81)
    assert best_frontier(occ, EMPTY, at, 9, rule="path") == (15, 60)
    assert best_frontier(occ, EMPTY, at, 9, rule="search") == (14, 93)


def _sign_read(*confidences: float) -> SignReading:
    """The rules reader's reading of a corridor sign read ``confidences`` times (OCR)."""
    from signnav.agent.memory import AgentMemory

    kinds = np.zeros((3, 21), dtype=np.int8)
    kinds[0, :] = kinds[2, :] = 1
    memory = AgentMemory(kinds.shape)
    occ = kinds.copy()
    memory.reveal(np.ones(kinds.shape, dtype=bool), occ, kinds, {})
    for conf in confidences:
        memory.update({"occupancy": occ, "kinds": kinds, "position": np.array([1, 10]),
                       "labels": ({"cell": np.array([1, 10]), "room": "",
                                   "sign": "Rooms 601-615 to the left", "confidence": conf},)})
    (sign,) = RulesReasoner().predict_region(memory.snapshot(), "607").signs
    return sign


def test_an_unsure_reading_weighs_less_and_certain_ones_make_the_sign_sure() -> None:
    once = _sign_read(0.6)
    assert not once.sure and once.readings == (SignWay("left", None, 0.6),)
    assert _sign_read(0.6, 0.6).readings[0].weight == pytest.approx(0.84)
    assert _sign_read(0.999, 0.999, 0.999).sure  # read well, again and again
    # the belief keeps what an unsure reading does not say: 0.6 moves it less than 0.9
    occ = np.full((3, 21), -1, dtype=np.int8)

    def lean(sign: SignReading) -> float:
        b = goal_belief(occ, reading_evidence(RegionPrediction(
            region="left", reasoning="", pattern="", signs=(sign,))), radius=6)
        return float(b[1, 2] / b[1, 18])

    assert 1.0 < lean(once) < lean(_sign_read(0.9)) < lean(_sign_read(0.999, 0.999, 0.999))


def test_the_search_left_sweeps_as_wide_as_what_is_counted_in_sight() -> None:
    # Flat belief on blocks of one cell: the effective area is the unknown cells' count.
    # A 3-cell window counts 5 cells across in sight of a frontier (its view radius is at
    # least 2), so its sweep is 5 wide; a 9-cell window's is 9.
    occ = -np.ones((9, 15), dtype=np.int8)
    occ[4, 3:12] = 0
    area = int((occ == -1).sum())
    for view, width in ((3, 5), (9, 9)):
        path = {c.cell: c.beyond for c in rank_frontiers(occ, EMPTY, (4, 7), view, rule="path")}
        for c in rank_frontiers(occ, EMPTY, (4, 7), view, rule="search"):
            assert c.beyond - path[c.cell] == pytest.approx(0.5 * area / width)
