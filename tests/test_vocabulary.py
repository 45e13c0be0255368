"""The one vocabulary: directions, their steps and actions, cones, seen-occupancy codes; and
no second table of them anywhere else in signnav (the text layer's grammar aside)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from signnav.vocabulary import (
    AXIS,
    DIRECTIONS,
    OPPOSITE,
    PERPENDICULAR,
    STEPS,
    Seen,
    direction_of_step,
)
from signnav.world.cells import ACTION_DELTAS, ACTIONS, DELTAS, Action, in_cone

SRC = Path(__file__).resolve().parents[1] / "src" / "signnav"


def test_the_actions_are_the_directions_in_order() -> None:
    assert [ACTIONS[d] for d in DIRECTIONS] == list(Action)
    for d in DIRECTIONS:
        assert ACTION_DELTAS[ACTIONS[d]] == STEPS[d]
        assert tuple(DELTAS[ACTIONS[d]]) == STEPS[d]
        assert direction_of_step(*STEPS[d]) == d
        assert STEPS[OPPOSITE[d]] == (-STEPS[d][0], -STEPS[d][1])
        assert all(AXIS[p] != AXIS[d] for p in PERPENDICULAR[d])
    with pytest.raises(ValueError, match="not a unit step"):
        direction_of_step(1, 1)


def test_the_four_cones_split_the_plane() -> None:
    dr, dc = np.mgrid[-6:7, -6:7]
    cones = np.stack([in_cone(d, dr, dc) for d in DIRECTIONS])
    centre = (dr == 0) & (dc == 0)
    assert (cones.sum(axis=0) == np.where(centre, 0, 1)).all()  # each cell in one cone
    assert in_cone("left", np.array(-2), np.array(-2)) and in_cone("right", np.array(2),
                                                                   np.array(2))
    assert in_cone("up", np.array(-3), np.array(2)) and in_cone("down", np.array(3),
                                                               np.array(-2))


def test_seen_codes() -> None:
    assert [int(s) for s in Seen] == [-1, 0, 1]
    grid = np.full((2, 2), Seen.UNKNOWN, dtype=np.int8)
    grid[0, 0] = Seen.OCCUPIED
    assert (grid == Seen.UNKNOWN).sum() == 3 and grid[0, 0] == Seen.OCCUPIED


# -- nothing is written twice ------------------------------------------------------------
_ELSEWHERE = [p for p in sorted(SRC.rglob("*.py"))
              if p.name != "vocabulary.py" and "text" not in p.relative_to(SRC).parts]
_TABLES = [
    (re.compile(r"\(\s*-1\s*,\s*0\s*\)\s*,\s*\(\s*1\s*,\s*0\s*\)"), "a table of unit steps"),
    (re.compile(r"""["']up["']\s*:\s*\(\s*-1"""), "a table of steps by direction"),
    (re.compile(r"""["']up["']\s*:\s*["']down["']"""), "a table of opposite directions"),
    (re.compile(r"""["']up["']\s*:\s*Action\.UP"""), "a table of actions by direction"),
    (re.compile(r"\b(?:occ|occupancy|seen_occupancy)(?:\[[^\]]*\])?\s*[!=]=\s*-?[01]\b"),
     "a bare seen-occupancy code (use Seen)"),
    (re.compile(r"^UNKNOWN\s*=", re.M), "a second UNKNOWN (use Seen.UNKNOWN)"),
]


@pytest.mark.parametrize("path", _ELSEWHERE, ids=lambda p: str(p.relative_to(SRC)))
def test_no_second_direction_table_or_bare_occupancy_code(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    found = [f"{path.name}:{text.count(chr(10), 0, m.start()) + 1}: {what}"
             for pattern, what in _TABLES for m in pattern.finditer(text)]
    assert not found, found
