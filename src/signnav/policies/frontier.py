"""Frontier exploration (Yamauchi 1997), the paper's Frontier Exploration baseline.

``frontier`` goes to the nearest frontier by path length through known free space;
``frontier-sampled`` follows the paper's wording: it samples one frontier (seeded) and
advances along an A* path to it. Both commit to their target until it stops being a
frontier (known free cells never change, so the planned path stays valid), and both
head straight for the goal once its label is seen. They are one class holding either
explorer (:mod:`signnav.policies.parts`).
"""

from __future__ import annotations

from dataclasses import dataclass

from signnav.agent.memory import AgentMemory
from signnav.policies.base import POLICIES, BeliefView, PolicySetup, PolicyStats, Task
from signnav.policies.parts import FrontierExplorer, Pilot, SampledFrontierExplorer
from signnav.world.cells import Action
from signnav.world.env import Observation

__all__ = ["FrontierConfig", "FrontierPolicy"]


@dataclass(frozen=True, slots=True, kw_only=True)
class FrontierConfig:
    """``frontier`` and ``frontier-sampled`` take no options."""


class FrontierPolicy:
    """Explore with ``explorer`` (the nearest frontier by default) until the goal is seen."""

    def __init__(self, explorer: FrontierExplorer | None = None) -> None:
        self.stats = PolicyStats()
        self.pilot = Pilot(explorer)

    @property
    def memory(self) -> AgentMemory:
        return self.pilot.memory

    def reset(self, task: Task) -> None:
        self.stats = PolicyStats()
        self.pilot.reset(task)

    def act(self, obs: Observation) -> Action | None:
        return self.pilot.step(obs)

    def belief_view(self) -> BeliefView | None:
        """No belief grid; the subgoal is the seen goal or the frontier being explored."""
        return BeliefView(kind="none", subgoal=self.pilot.heading())


@POLICIES.register("frontier", config=FrontierConfig,
                   summary="the nearest frontier through known free space (Yamauchi 1997)")
def _make_frontier(setup: PolicySetup, config: FrontierConfig) -> FrontierPolicy:
    return FrontierPolicy()


@POLICIES.register("frontier-sampled", config=FrontierConfig,
                   summary="a sampled frontier (seeded), reached along an A* path: the "
                           "paper's frontier baseline")
def _make_sampled(setup: PolicySetup, config: FrontierConfig) -> FrontierPolicy:
    return FrontierPolicy(SampledFrontierExplorer())
