"""Frontier exploration (Yamauchi 1997), the paper's Frontier Exploration baseline.

``frontier`` goes to the nearest frontier by path length through known free space;
``frontier-sampled`` follows the paper's wording: it samples one frontier (seeded) and
advances along an A* path to it. Both commit to their target until it stops being a
frontier (known free cells never change, so the planned path stays valid), and both
head straight for the goal once its label is seen.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.options import build_config
from signnav.planning.astar import astar
from signnav.planning.bfs import nearest_path
from signnav.planning.frontier import frontier_cells
from signnav.policies.base import (
    POLICIES,
    BeliefView,
    MemoryPolicy,
    PolicySetup,
    Task,
    first_action,
    method_options,
    read_only,
)
from signnav.reasoning.base import RegionPrediction
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation

__all__ = ["FrontierConfig", "FrontierPolicy", "SampledFrontierPolicy", "nearest_frontier_path"]


@dataclass(frozen=True, slots=True, kw_only=True)
class FrontierConfig:
    """``frontier`` and ``frontier-sampled`` take no options."""


def nearest_frontier_path(policy: MemoryPolicy) -> list[Cell] | None:
    """Path through known free space to the nearest frontier cell, or ``None``."""
    frontiers = frontier_cells(policy.memory.occupancy)
    if not frontiers.any():
        return None
    return nearest_path(policy.passable_known, policy.memory.position, frontiers)


class FrontierPolicy(MemoryPolicy):
    """Go to the nearest frontier; re-select when it is no longer a frontier."""

    def __init__(self) -> None:
        super().__init__()
        self._path: list[Cell] = []
        self._frontier_at = -1  # the decision that last took a frontier step

    def reset(self, task: Task) -> None:
        super().reset(task)
        self._path = []
        self._frontier_at = -1

    def belief_view(self) -> BeliefView | None:
        """No belief grid; the subgoal is the seen goal or the frontier being explored."""
        return BeliefView(kind="none", subgoal=self.heading())

    def grid_view(self, kind: str, grid: NDArray[np.float64], aim: Cell | None,
                  answer: RegionPrediction | None) -> BeliefView:
        """A view of a method's belief ``grid``: the subgoal is where the last step headed
        (the seen goal or a frontier step) or else the method's own ``aim``; the caption is
        the backend's last ``answer``."""
        subgoal = self.heading()
        if subgoal is None and not self._endgame and self._frontier_at != self.decisions:
            subgoal = aim
        caption = "" if answer is None else answer_caption(answer)
        return BeliefView(kind=kind, grid=read_only(grid), subgoal=subgoal, answer=caption)

    def heading(self) -> Cell | None:
        """Where the last decision headed if it was the endgame or a frontier step."""
        target = self.goal_target
        if target is None and self._frontier_at == self.decisions and self._path:
            target = self._path[-1]
        return target

    def _target_alive(self) -> bool:
        if not self._path:
            return False
        r, c = self._path[-1]
        occ = self.memory.occupancy
        rows, cols = occ.shape
        return any(0 <= r + dr < rows and 0 <= c + dc < cols and occ[r + dr, c + dc] == -1
                   for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)))

    def explore(self, obs: Observation) -> Action | None:
        return self.explore_frontier()

    def explore_frontier(self) -> Action | None:
        """One step of nearest-frontier exploration (methods built on this fall back to it)."""
        self._frontier_at = self.decisions
        self._path = self.follow(self._path)
        if len(self._path) < 2 or not self._target_alive():
            self._path = nearest_frontier_path(self) or []
            if len(self._path) == 1:
                # Standing on a frontier (only possible with a 1 x 1 view): step into
                # the unknown next to it.
                self._path = []
                return self.step_into_unknown()
        return first_action(self._path)


class SampledFrontierPolicy(FrontierPolicy):
    """Sample one frontier cell (seeded) and advance along an A* path to it."""

    def reset(self, task: Task) -> None:
        super().reset(task)
        self._rng = np.random.default_rng(task.seed)

    def explore(self, obs: Observation) -> Action | None:
        self._frontier_at = self.decisions
        self._path = self.follow(self._path)
        if len(self._path) >= 2 and self._target_alive():
            return first_action(self._path)
        frontiers = frontier_cells(self.memory.occupancy)
        if frontiers[self.memory.position]:
            return self.step_into_unknown()
        cells = np.argwhere(frontiers)
        passable = self.passable_known
        while len(cells):
            i = int(self._rng.integers(len(cells)))
            target = (int(cells[i, 0]), int(cells[i, 1]))
            path = astar(passable, self.memory.position, target)
            if path is not None and len(path) >= 2:
                self._path = path
                return first_action(path)
            cells = np.delete(cells, i, axis=0)
        self._path = []
        return None


@POLICIES.register("frontier")
def _make_frontier(setup: PolicySetup) -> FrontierPolicy:
    build_config(FrontierConfig, setup.options, "method 'frontier'")
    return FrontierPolicy()


@POLICIES.register("frontier-sampled")
def _make_sampled(setup: PolicySetup) -> SampledFrontierPolicy:
    build_config(FrontierConfig, setup.options, "method 'frontier-sampled'")
    return SampledFrontierPolicy()


method_options("frontier", FrontierConfig)
method_options("frontier-sampled", FrontierConfig)


def answer_caption(answer: RegionPrediction) -> str:
    """A region answer as a caption: the region and what it rests on (a sign, the
    numbering and its pattern), or, for an answer that gives no evidence (a model's, an
    exploring guess), its reason in brief."""
    head = f"region={answer.region}"
    if answer.evidence == "sign":
        return f"{head} (from a sign)"
    if answer.evidence == "pattern":
        return f"{head} (from the numbering" + (f": {answer.pattern})" if answer.pattern
                                                 else ")")
    why = " ".join(answer.reasoning.split())
    if len(why) > 90:
        why = why[:87] + "..."
    return f"{head} (no evidence given" + (f"; {why})" if why else ")")
