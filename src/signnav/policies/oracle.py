"""The oracle: shortest paths on the true map. The upper bound, SPL 1 by construction.

In a building of levels it descends the distance field of every level at once, riding a
link where that is shorter (each ride at its cost, as the shortest length counts it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.planning.bfs import bfs_distances
from signnav.planning.levels import descend, level_distances
from signnav.policies.base import POLICIES, PolicySetup, PolicyStats, Task
from signnav.world.cells import DELTAS, Action
from signnav.world.env import Observation
from signnav.world.grid import GridMap
from signnav.world.levels import Move, MultiLevelMap

__all__ = ["OracleConfig", "OraclePolicy"]


@dataclass(frozen=True, slots=True, kw_only=True)
class OracleConfig:
    """The oracle takes no options."""


class OraclePolicy:
    """Descends the true distance-to-goal field (one multi-source BFS an episode)."""

    knows_levels = True  # it rides links itself

    def __init__(self, world: GridMap | MultiLevelMap) -> None:
        self.world = world
        self.stats = PolicyStats()
        self._dist: NDArray[np.int32] = np.zeros((1, 1), dtype=np.int32)

    def reset(self, task: Task) -> None:
        self.stats = PolicyStats()
        if isinstance(self.world, MultiLevelMap):
            goals = np.argwhere(self.world.goal_mask(task.goal))
            self._dist = level_distances(self.world.free, self.world.links,
                                         [(int(lv), (int(r), int(c))) for lv, r, c in goals])
            return
        goals = np.argwhere(self.world.goal_mask(task.goal))
        self._dist = bfs_distances(self.world.free, [(int(r), int(c)) for r, c in goals])

    def act(self, obs: Observation) -> Move | None:
        r, c = (int(v) for v in obs["position"])
        if isinstance(self.world, MultiLevelMap):
            return descend(self._dist, self.world.link_index, self.world.links,
                           int(obs["level"]), (r, c))
        d = self._dist[r, c]
        if d <= 0:
            return None
        rows, cols = self._dist.shape
        for action in Action:
            nr, nc = r + int(DELTAS[action, 0]), c + int(DELTAS[action, 1])
            if 0 <= nr < rows and 0 <= nc < cols and self._dist[nr, nc] == d - 1:
                return action
        return None


@POLICIES.register("oracle", config=OracleConfig, needs=("ground_truth",),
                   summary="shortest paths on the true map: the upper bound (SPL 1)")
def _make_oracle(setup: PolicySetup, config: OracleConfig) -> OraclePolicy:
    assert setup.ground_truth is not None
    return OraclePolicy(setup.ground_truth)
