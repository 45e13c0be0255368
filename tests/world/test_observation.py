"""Line of sight: Bresenham lines and hand-checked windows."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.errors import ConfigError
from signnav.world.env import NavEnv
from signnav.world.mapfile import loads_map
from signnav.world.observation import bresenham, check_view, ray_table, visible_window


def test_bresenham_endpoints_and_steps() -> None:
    line = bresenham(0, 0, 2, 5)
    assert line[0] == (0, 0) and line[-1] == (2, 5)
    assert len(line) == 6  # one cell per column for a shallow line
    assert bresenham(3, 3, 3, 3) == [(3, 3)]
    assert bresenham(0, 0, -2, 0) == [(0, 0), (-1, 0), (-2, 0)]


@pytest.mark.parametrize("bad", [0, 2, -3, 4.0, "3", True])
def test_view_must_be_odd_positive_int(bad: object) -> None:
    with pytest.raises(ConfigError, match="odd whole number"):
        check_view(bad)


def test_ray_table_shape() -> None:
    t = ray_table(5)
    assert t.between.shape[0] == 25
    # The centre and its 8 neighbours have nothing between them and the agent.
    for r in range(1, 4):
        for c in range(1, 4):
            assert (t.between[r * 5 + c] == 25).all()


def test_wall_hides_what_is_behind_it_but_is_itself_seen() -> None:
    occ = np.zeros((5, 5), dtype=bool)
    occ[2, 3] = True  # a wall right of the agent (agent at centre 2,2)
    vis = visible_window(occ, np.ones((5, 5), dtype=bool))
    assert vis[2, 3]  # the wall is seen
    assert not vis[2, 4]  # the cell behind it is not
    assert vis[2, 0] and vis[0, 2] and vis[4, 4]


def test_outside_cells_are_never_visible() -> None:
    inside = np.ones((3, 3), dtype=bool)
    inside[0, :] = False
    vis = visible_window(np.zeros((3, 3), dtype=bool), inside)
    assert not vis[0].any() and vis[1:].all()


HAND = """format: signnav-map/1
name: hand
grid: |
  #######
  #.....#
  #.#...#
  #.....#
  #######
labels:
  - {cell: [2, 2], sign: "pillar sign"}
  - {cell: [1, 5], room: "7"}
"""


def test_env_window_hand_checked() -> None:
    env = NavEnv(loads_map(HAND), goal="7", view=5)
    obs, _ = env.reset(options={"start": (3, 3)})
    occ = obs["occupancy"]
    # Agent at (3, 3): window rows 1..5, cols 1..5. Pillar at (2, 2) -> window (1, 1).
    assert occ[2, 2] == 0  # the agent's own cell
    assert occ[1, 1] == 1  # the pillar is seen
    assert occ[0, 0] == -1  # (1, 1) lies behind the pillar
    assert occ[3, :].tolist() == [1, 1, 1, 1, 1]  # bottom wall (map row 4), all seen
    assert occ[4, :].tolist() == [-1] * 5  # map row 5 does not exist
    assert {lab["sign"] for lab in obs["labels"]} >= {"pillar sign"}
    assert any(lab["room"] == "7" for lab in obs["labels"])  # (1, 5) -> window (0, 4)
