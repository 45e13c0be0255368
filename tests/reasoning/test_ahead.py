"""``straight ahead`` on a sign: the way along the corridor through it, away from the reader."""

from __future__ import annotations

import numpy as np

from signnav.agent.memory import AgentMemory
from signnav.reasoning.rules import RulesReasoner
from signnav.reasoning.signs import resolve_ahead
from signnav.reasoning.views import _observe, reveal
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
legend: {"#": wall, ".": free}
labels:
  - {cell: [3, 9], sign: "Room 621 straight ahead"}
  - {cell: [3, 17], room: "555"}
"""


def test_ahead_runs_along_the_corridor_away_from_the_reader() -> None:
    occ = np.ones((5, 19), dtype=np.int8)
    occ[2, 1:18] = 0  # a corridor along row 2
    assert resolve_ahead((2, 9), (2, 3), occ) == "right"
    assert resolve_ahead((2, 9), (2, 15), occ) == "left"
    # a reader across the corridor gets its longer arm
    assert resolve_ahead((2, 12), (1, 12), occ) == "left"
    # unknown cells count as open: the corridor is the longer way through the sign
    col = np.full((30, 5), -1, dtype=np.int8)
    col[:, 0] = col[:, 4] = 1
    col[10, :] = 1
    col[10, 2] = 0
    assert resolve_ahead((10, 2), (14, 2), col) == "up"
    assert resolve_ahead((10, 2), (6, 2), col) == "down"


def test_rules_read_ahead_from_where_the_sign_is_read() -> None:
    m = loads_map(CROSS)
    assert RulesReasoner().predict_region(reveal(m, (3, 5), view=9), "621").region == "right"
    assert RulesReasoner().predict_region(reveal(m, (3, 13), view=9), "621").region == "left"


def test_ahead_keeps_its_way_once_the_sign_is_passed() -> None:
    m = loads_map(CROSS)
    memory = AgentMemory(m.shape)
    r = RulesReasoner()
    for col in (5, 6, 7, 8, 9, 10, 11, 12, 13, 14):
        memory.update(_observe(m, (3, col), 9))  # room 555 comes into view at column 13
        pred = r.predict_region(memory.snapshot(), "621")
        assert pred.region == "right", (col, pred)
