"""``straight ahead`` on a sign: the way its reader faces. With a ``facing`` that way;
without one, against the sign's other clauses and the corridor's axis; where neither
decides, only the axis (half each way), or nothing. Never "away from the reader": a sign
read from its back would send the agent the wrong way."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.reasoning.rules import RulesReasoner
from signnav.reasoning.signs import corridor_axis, read_for
from signnav.reasoning.views import reveal
from signnav.text.rooms import parse_room
from signnav.world.mapfile import loads_map

CROSS = """\
format: signnav-map/1
name: cross
grid: |
  #########.#########
  #########.#########
  #########.#########
  #.................#
  #########.#########
legend: {{"#": wall, ".": free}}
labels:
  - {{cell: [3, 9], sign: "{sign}"{facing}}}
  - {{cell: [3, 17], room: "555"}}
"""


def cross(sign: str = "Room 621 straight ahead", facing: str = "") -> str:
    return CROSS.format(sign=sign, facing=f", facing: {facing}" if facing else "")


def test_the_corridor_axis_is_measured_where_the_reader_stands() -> None:
    occ = np.ones((5, 19), dtype=np.int8)
    occ[2, 1:18] = 0  # a corridor along row 2
    assert corridor_axis((2, 9), occ) == 1
    # a sign on the wall beside the corridor is read from the corridor in front of it
    assert corridor_axis((1, 9), occ) == 1
    assert corridor_axis((3, 12), occ) == 1
    # unknown cells count as open
    col = np.full((30, 5), -1, dtype=np.int8)
    col[:, 0] = col[:, 4] = 1
    col[10, :] = 1
    col[10, 2] = 0
    assert corridor_axis((10, 2), col) == 0
    # a square hall tells nothing
    hall = np.ones((9, 9), dtype=np.int8)
    hall[1:8, 1:8] = 0
    assert corridor_axis((4, 4), hall) is None


@pytest.mark.parametrize(("reader", "facing", "want"), [
    ((3, 5), "right", "right"), ((3, 13), "right", "right"),  # read from its back: same
    ((3, 5), "left", "left"), ((3, 13), "left", "left"),
])
def test_with_a_facing_ahead_is_that_way_from_either_side(
        reader: tuple[int, int], facing: str, want: str) -> None:
    m = loads_map(cross(facing=facing))
    pred = RulesReasoner().predict_region(reveal(m, reader, view=9), "621")
    assert pred.region == want and pred.evidence == "sign"
    (sign,) = pred.signs
    assert sign.sure and sign.direction == want


@pytest.mark.parametrize("reader", [(3, 5), (3, 13)])
def test_without_a_facing_ahead_is_the_corridors_axis_half_each_way(
        reader: tuple[int, int]) -> None:
    m = loads_map(cross())
    pred = RulesReasoner().predict_region(reveal(m, reader, view=9), "621")
    (sign,) = pred.signs
    assert not sign.sure
    assert {(w.heading, w.weight) for w in sign.readings} == {("left", 0.5), ("right", 0.5)}
    assert pred.evidence != "sign"  # an unsure sign is evidence, not an answer


def test_the_signs_other_clauses_tell_its_ahead() -> None:
    m = loads_map(cross("Rooms 601-610 to the left; Room 621 straight ahead"))
    for reader in ((3, 5), (3, 13)):
        pred = RulesReasoner().predict_region(reveal(m, reader, view=9), "621")
        assert pred.region == "right" and pred.signs[0].sure


def test_read_for_needs_the_map_only_for_reader_relative_words() -> None:
    occ = np.full((5, 5), -1, dtype=np.int8)
    goal = parse_room("621")
    clause = read_for("Room 621 ->", goal, (2, 2), occ)
    assert clause is not None and clause.direction == "right"
    assert read_for("Room 621 ahead", goal, (2, 2), occ) is None  # no axis, no facing
    clause = read_for("Room 621 behind you", goal, (2, 2), occ, facing="up")
    assert clause is not None and clause.direction == "down"
