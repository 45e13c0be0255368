"""An example method, ``toward-region``: ask the reasoner which way the goal lies when
something new is seen, and explore the nearest frontier on that side (any side when it
has none there). One file, one registration (docs/extending.md)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from signnav.errors import ReasonerError
from signnav.options import check_fields, option
from signnav.planning.bfs import nearest_path
from signnav.planning.frontier import frontier_cells
from signnav.policies import POLICIES, BeliefView, PolicySetup, PolicyStats, Task
from signnav.policies.parts import Pilot, QuestionSchedule, first_action, passable_known
from signnav.reasoning.base import Reasoner, RegionPrediction
from signnav.world.cells import Action, in_cone
from signnav.world.env import Observation


@dataclass(frozen=True, slots=True, kw_only=True)
class TowardRegionConfig:
    """Options of ``toward-region``.

    Attributes:
        new_rooms: Room numbers not seen at the last question that make it ask again.
        max_questions: Questions an episode, at most.
    """

    new_rooms: int = option(4, ge=1)
    max_questions: int = option(16, ge=1)

    def __post_init__(self) -> None:
        check_fields(self)


class TowardRegionPolicy:
    """The nearest frontier in the region the reasoner names; the pilot does the rest."""

    def __init__(self, reasoner: Reasoner, config: TowardRegionConfig) -> None:
        self.reasoner = reasoner
        self.stats = PolicyStats()
        self.pilot = Pilot()  # memory, bumps, the endgame, the frontier fallback
        self.schedule = QuestionSchedule(config.new_rooms, config.max_questions)
        self.task: Task | None = None
        self.answer: RegionPrediction | None = None

    def reset(self, task: Task) -> None:
        self.task, self.stats, self.answer = task, PolicyStats(), None
        self.pilot.reset(task)
        self.schedule.reset()

    def act(self, obs: Observation) -> Action | None:
        return self.pilot.step(obs, self._explore)

    def belief_view(self) -> BeliefView:
        return BeliefView(subgoal=self.pilot.heading())

    def _explore(self) -> Action | None:
        memory = self.pilot.memory
        if self.schedule.due(memory):
            assert self.task is not None
            self.schedule.asking(memory)
            self.stats.llm_calls += 1
            try:
                self.answer = self.reasoner.predict_region(memory.snapshot(), self.task.goal)
            except ReasonerError:
                self.stats.llm_failures += 1
        if self.answer is not None:
            rows, cols = np.indices(memory.shape)
            side = frontier_cells(memory.occupancy) & in_cone(
                self.answer.region, rows - memory.position[0], cols - memory.position[1])
            if side.any():
                path = nearest_path(passable_known(memory.occupancy), memory.position, side)
                if path is not None and len(path) >= 2:
                    return first_action(path)
        self.stats.fallback_steps += 1
        return self.pilot.fall_back()


@POLICIES.register("toward-region", config=TowardRegionConfig, needs=("reasoner",),
                   summary="the nearest frontier on the side the reasoner names (an example)")
def make_toward_region(setup: PolicySetup, config: TowardRegionConfig) -> TowardRegionPolicy:
    assert setup.reasoner is not None
    return TowardRegionPolicy(setup.reasoner, config)
