"""``signnav``: signnav's own method, stronger than the paper's confidence grid.

The paper steers toward the centroid of a half-plane ("the goal is to the left"), which
throws away what a sign or a numbering pattern says about *where along* that side the
goal is. signnav keeps a belief over where the goal can be (see
:mod:`signnav.reasoning.belief` and docs/methods.md) and heads for the place worth
seeing next:

1. Once the goal's label is seen, go there (A*, unknown cells traversable), as every
   method does.
2. Otherwise head for the frontier the reasoner ranks best (the most belief about the
   goal's place in sight of it per step), after re-ranking its candidates by the length
   of the path to them through known free space.
3. A frontier once reached (or unreachable) is never chosen again; when the reasoner has
   nothing left to offer, explore the nearest frontier. So, like the paper's method, it
   inherits the completeness of frontier exploration on a connected map.

It asks the reasoner again when a label not seen before comes into view, or (a bounded
number of times per set of seen labels) when its frontier was used up.
"""

from __future__ import annotations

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
    def _toward(self, target: Cell) -> Action | None:
        """A step along a path through known free space to the frontier ``target``
        (``None`` when it is reached, unreachable, or not a known free cell). Known free
        cells never change, so a planned path stays valid until it is walked."""
        if target == self.memory.position or self.memory.occupancy[target] != 0:
            return None
        if target == self._target:
            path = self.follow(self._plan)
            if len(path) >= 2:
                self._plan = path
                return first_action(path)
        path_or_none = astar(self.passable_known, self.memory.position, target)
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
