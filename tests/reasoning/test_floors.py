"""Reading a goal's floor from its id, the ids seen on each floor, signs and searched floors."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from signnav.errors import ConfigError
from signnav.reasoning.floor_score import (
    case_snapshot,
    load_floor_corpus,
    read_right,
    score_floors,
)
from signnav.reasoning.floors import conventions_believed, read_floor

CORPORA = Path(__file__).parents[1] / "data" / "floors"


def snap(floors: list[int], goal_seen: dict[int, list[str]] | None = None, *, at: int | None = None,
         signs: dict[int, list[str]] | None = None) -> Any:
    return case_snapshot({"floors": floors, "at": at if at is not None else floors[0],
                          "seen": goal_seen or {}, "signs": signs or {}})


@pytest.mark.parametrize("name", ["suite", "handmade"])
def test_the_floor_is_read_right_on_the_corpora(name: str) -> None:
    """The issue's target: >= 98 % on the suite's ids and signs, and on the hand-made ones
    (among them the real two-floor university, 1A-101 ... 1D-208 with suites)."""
    cases = load_floor_corpus(CORPORA / f"{name}.yaml")
    assert len(cases) >= 80
    for kind, (hit, total) in score_floors(cases).items():
        assert hit / total >= 0.98, (kind, hit, total)


@pytest.mark.parametrize(("goal", "floor"), [
    ("1A-101", 1), ("1D-208", 2), ("1D-103.A", 1), ("1D-103.E", 1), ("1C-210", 2),
])
def test_a_block_and_floor_numbering_reads_the_floor_digit_not_the_building(
        goal: str, floor: int) -> None:
    # 1A-203: building 1, block A, floor 2. Seen on the ground floor only, "the leading 1
    # is the floor" fits what was seen as well as "the hundreds are the floor"; the goal
    # is still read by its hundreds, the commoner convention.
    seen = {1: ["1A-101", "1A-104", "1B-102", "1D-103.A"]}
    for at, ids in ((1, seen), (1, {})):
        reading = read_floor(snap([1, 2], ids, at=at), goal)
        assert (1, 2)[reading.level] == floor
        assert reading.evidence == "ids" and reading.confidence < 1.0


def test_the_convention_is_learnt_from_the_ids_seen() -> None:
    floors = list(range(1, 13))
    # Nothing seen: 1205 reads by its hundreds, floor 12.
    assert floors[read_floor(snap(floors), "1205").level] == 12
    # On floor 1 the rooms are 1101, 1104, 1203: the thousands are the floor.
    seen = {1: ["1101", "1104", "1203", "1310"]}
    believed = conventions_believed(snap(floors, seen))
    assert believed["thousands"] > 0.9 > believed["hundreds"]
    assert floors[read_floor(snap(floors, seen), "1205").level] == 1
    assert floors[read_floor(snap(floors, seen), "7205").level] == 7


@pytest.mark.parametrize(("goal", "floors", "floor"), [
    ("4205", [1, 2, 3, 4, 5], 4), ("B2-14", [1, 2, 3], 2), ("2.14", [1, 2, 3], 2),
    ("1A-203", [1, 2, 3], 2), ("014", [0, 1, 2], 0), ("45-621", [5, 6, 7], 6),
])
def test_the_forms_of_ids_that_name_a_floor(goal: str, floors: list[int], floor: int) -> None:
    assert floors[read_floor(snap(floors), goal).level] == floor


def test_signs_put_the_goal_on_their_floors_or_above() -> None:
    floors = [1, 2, 3]
    board = read_floor(snap(floors, signs={1: ["Floor 1: Rooms 1-40. Floor 3: Rooms 81-99."]}),
                       "95")
    assert board.level == 2 and board.evidence == "sign" and board.confidence > 0.9
    up = read_floor(snap(floors, at=2, signs={2: ["Rooms 81-99 upstairs"]}), "95")
    assert up.level == 2
    down = read_floor(snap(floors, at=2, signs={2: ["Rooms 1-40 downstairs"]}), "12")
    assert down.level == 0
    # A sign about other rooms says nothing of this one.
    other = read_floor(snap(floors, signs={1: ["Floor 3: Rooms 81-99"]}), "12")
    assert other.evidence == "none" and max(other.probs) - min(other.probs) < 1e-9


def test_a_searched_floor_is_ruled_out_and_a_command_floor_settles_it() -> None:
    from dataclasses import replace

    s = snap([1, 2, 3], {1: ["101", "102"]})
    searched = replace(s, exhausted=(False, True, False))
    before, after = read_floor(s, "214"), read_floor(searched, "214")
    assert before.level == 1 and after.level != 1
    assert after.probs[1] < before.probs[1] / 20
    said = read_floor(s, "14", command_floor=3)
    assert said.level == 2 and said.evidence == "command"


def test_a_reading_is_a_distribution_with_its_doubt() -> None:
    reading = read_floor(snap([1, 2, 3, 4]), "305")
    assert sum(reading.probs) == pytest.approx(1.0)
    assert reading.level == 2 and 0.5 < reading.confidence < 1.0
    assert all(p > 0 for p in reading.probs)  # a building may break its rule


def test_a_bad_corpus_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "c.yaml"
    bad.write_text("format: other\ncases: []\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="signnav-floors/1"):
        load_floor_corpus(bad)
    with pytest.raises(ConfigError, match="not in its floors"):
        read_right({"floors": [1, 2], "seen": {3: ["301"]}, "goal": "301", "floor": 2})
