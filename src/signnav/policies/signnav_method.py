"""``signnav``: signnav's own method, stronger than the paper's confidence grid.

The paper steers toward the centroid of a half-plane ("the goal is to the left"), which
throws away what a sign or a numbering pattern says about *where along* that side the
goal is. signnav asks the reasoner for a place instead of a side:

1. Once the goal's label is seen, go there (A*, unknown cells traversable), as every
   method does.
2. When the reasoner can place the goal (a sign naming it, or the room numbering seen so
   far), head for that estimate with A* through the seen grid, unknown cells
   traversable, re-planning when a planned cell turns out to be occupied. The goal label
   usually comes into view on the way.
3. When nothing places the goal, explore: the nearest frontier on the side the reasoner
   points to, else the nearest frontier anywhere (so, like the paper's method, it
   inherits the completeness of frontier exploration on a connected map).

It asks the reasoner again only when something new was seen (a label), when the estimate
was reached or seen to be wrong, or when the plan to it failed; on the paper's buildings
that is a few questions per hundred steps.
"""

from __future__ import annotations

import numpy as np

from signnav.errors import ConfigError, ReasonerError
from signnav.planning.astar import astar
from signnav.planning.bfs import bfs
from signnav.policies.base import PolicySetup, Task, first_action, register_reasoning_policy
from signnav.policies.frontier import FrontierPolicy
from signnav.reasoning.base import Reasoner, RegionPrediction
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation

__all__ = ["SignnavPolicy"]


class SignnavPolicy(FrontierPolicy):
    """Go to where the reasoner places the goal; explore the side it points to otherwise."""

    #: Questions allowed per set of seen labels: bounds the re-asking when estimates are
    #: used up, so exploration always resumes (and the method stays complete).
    max_asks_per_version = 3

    def __init__(self, reasoner: Reasoner) -> None:
        super().__init__()
        self.reasoner = reasoner
        self._answer: RegionPrediction | None = None
        self._asked_version = -1
        self._stale = True
        self._target: Cell | None = None
        self._plan: list[Cell] = []
        self._spent: set[Cell] = set()
        self._asks_this_version = 0
        self._ranked_for: RegionPrediction | None = None
        self._choice: Cell | None = None

    def reset(self, task: Task) -> None:
        super().reset(task)
        self._answer = None
        self._asked_version = -1
        self._stale = True
        self._target = None
        self._plan = []
        self._spent = set()
        self._asks_this_version = 0
        self._ranked_for = None
        self._choice = None

    def explore(self, obs: Observation) -> Action | None:
        for attempt in range(2):
            if attempt:
                self._stale = True  # ask once more with what is known now
            target = self._pick(self._ask())
            if target is None or target in self._spent:
                break
            action = self._toward(target)
            if action is not None:
                return action
            # Reached without seeing the goal, or cannot be reached: never again.
            self._spent.add(target)
        self.stats.fallback_steps += 1
        return self.explore_frontier()

    def _pick(self, answer: RegionPrediction | None) -> Cell | None:
        """The frontier to head for: the reasoner's candidates re-ranked by the length of
        the path to them through known free space (walls make the reasoner's Manhattan
        ranking optimistic); its single ``frontier`` when it gives no candidates."""
        if answer is None:
            return None
        if answer is not self._ranked_for:
            self._ranked_for = answer
            self._choice = answer.frontier
            cands = [(c, m) for c, m in answer.candidates if c not in self._spent]
            if len(cands) > 1:
                assert self.task is not None
                radius = max(2, self.task.view // 2)
                pos = self.memory.position
                far = max(abs(c[0] - pos[0]) + abs(c[1] - pos[1]) for c, _ in cands)
                dist = bfs(self.passable_known, [pos], max_dist=int(1.5 * far) + 2).dist
                best = -1.0
                for cell, mass in cands:
                    d = float(dist[cell]) if dist[cell] >= 0 else 3.0 * far
                    if mass / (d + radius) > best:
                        best, self._choice = mass / (d + radius), cell
        return self._choice

    # -- asking ---------------------------------------------------------------------------
    def _ask(self) -> RegionPrediction | None:
        """The reasoner's answer: asked again when labels changed, or (a bounded number of
        times per set of labels) when the last estimate was used up."""
        version = self.memory.labels_version
        if version != self._asked_version:
            self._asks_this_version = 0
        elif not self._stale or self._asks_this_version >= self.max_asks_per_version:
            return self._answer
        assert self.task is not None
        self._asked_version = version
        self._asks_this_version += 1
        self._stale = False
        self.stats.llm_calls += 1
        try:
            self._answer = self.reasoner.predict_region(self.memory.snapshot(), self.task.goal)
        except ReasonerError:
            self.stats.llm_failures += 1
            self._answer = None
        return self._answer

    # -- heading for an estimate ----------------------------------------------------------
    def _snap(self, target: Cell) -> Cell | None:
        """``target``, or the nearest cell to it not known to be occupied."""
        occ = self.memory.occupancy
        if occ[target] != 1:
            return target
        rows, cols = occ.shape
        for radius in range(1, max(rows, cols)):
            r0, r1 = max(0, target[0] - radius), min(rows, target[0] + radius + 1)
            c0, c1 = max(0, target[1] - radius), min(cols, target[1] + radius + 1)
            open_ = np.argwhere(occ[r0:r1, c0:c1] != 1)
            if len(open_):
                d = (open_[:, 0] + r0 - target[0]) ** 2 + (open_[:, 1] + c0 - target[1]) ** 2
                i = int(np.argmin(d))
                return (int(open_[i, 0]) + r0, int(open_[i, 1]) + c0)
        return None

    def _toward(self, estimate: Cell) -> Action | None:
        target = self._snap(estimate)
        if target is None or target == self.memory.position:
            return None
        if target == self._target:
            path = self.follow(self._plan)
            if len(path) >= 2 and not self.blocked(path):
                self._plan = path
                return first_action(path)
        path_or_none = astar(self.passable_known, self.memory.position, target) \
            if self.memory.occupancy[target] == 0 else \
            astar(self.passable_optimistic, self.memory.position, target)
        if path_or_none is None or len(path_or_none) < 2:
            self._target, self._plan = None, []
            return None
        self._target, self._plan = target, path_or_none
        return first_action(path_or_none)


@register_reasoning_policy("signnav")
def _make_signnav(setup: PolicySetup) -> SignnavPolicy:
    if setup.reasoner is None:
        raise ConfigError("'signnav' needs a reasoner")
    if setup.options:
        raise ConfigError(f"'signnav' takes no options (got {sorted(setup.options)})")
    return SignnavPolicy(setup.reasoner)
