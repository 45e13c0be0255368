"""``ours``: the paper's confidence-grid method (Algorithm 1, Section IV).

Each step: fold the observation in; if the goal's label is seen, go there (A*); else ask
the reasoner for a region, decay the confidence grid (``C <- alpha * C``), add 1 to every
cell of the predicted region relative to the agent, reset explored cells to 0, take the
centroid of the argmax cells as the subgoal (snapped to a reachable cell when it falls
in a wall), fall back to the nearest frontier when the subgoal is the agent's own cell,
plan with A* on the seen grid (unknown cells traversable) and take the first step.

Query policies (:data:`QueryPolicy`):

* ``every-step``: ask at every step, as in the paper;
* ``on-new-information`` (default): ask again only when the seen labels changed (a new
  sign, or ``new_rooms`` new room numbers since the last question) or the current
  subgoal was reached or became unreachable; in between, the last answer is reused in
  the confidence update. On the seven buildings this asks about 30 times less often
  than ``every-step`` for the same SPL (docs/methods.md).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory
from signnav.errors import ReasonerError
from signnav.options import check_fields, option
from signnav.planning.astar import astar
from signnav.policies.base import (
    POLICIES,
    BeliefView,
    PolicySetup,
    PolicyStats,
    Task,
    answer_caption,
    read_only,
)
from signnav.policies.parts import (
    Pilot,
    QuestionSchedule,
    blocked,
    first_action,
    follow,
    passable_optimistic,
)
from signnav.reasoning.base import Reasoner, Region, RegionPrediction
from signnav.vocabulary import Seen
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation

__all__ = ["ConfidenceConfig", "ConfidenceGridPolicy", "QueryPolicy", "add_region"]

QueryPolicy = Literal["every-step", "on-new-information"]


@dataclass(frozen=True, slots=True, kw_only=True)
class ConfidenceConfig:
    """Options of the paper's method.

    Attributes:
        alpha: Exponential decay of the confidence grid each update, in (0, 1).
        steps_per_query: Ask at most once every this many steps (the authors'
            simulation moved 3 cells a query; Algorithm 1 asks every step).
        query: When to ask the reasoner (see module docstring).
        new_rooms: With ``on-new-information``, this many room numbers not seen at the
            last question count as new information (any new sign always does).
        max_questions: With ``on-new-information``, questions per episode at most; then
            the last answer is reused (``every-step`` asks every step, as the paper).
    """

    alpha: float = option(0.9, gt=0, lt=1)
    steps_per_query: int = option(1, ge=1)
    query: QueryPolicy = "on-new-information"
    new_rooms: int = option(8, ge=1)
    max_questions: int = option(64, ge=1)

    def __post_init__(self) -> None:
        check_fields(self)


def add_region(conf: NDArray[np.float64], region: Region, position: Cell) -> None:
    """Add 1 to every cell of ``region`` relative to ``position`` (in place)."""
    r, c = position
    if region == "up":
        conf[:r, :] += 1.0
    elif region == "down":
        conf[r + 1:, :] += 1.0
    elif region == "left":
        conf[:, :c] += 1.0
    else:
        conf[:, c + 1:] += 1.0


class ConfidenceGridPolicy:
    """The paper's method: a confidence grid over the reasoner's regions, its centroid
    the subgoal; it holds a frontier explorer as its fallback."""

    def __init__(self, reasoner: Reasoner, config: ConfidenceConfig) -> None:
        self.reasoner = reasoner
        self.config = config
        self.stats = PolicyStats()
        self.pilot = Pilot()
        self.schedule = QuestionSchedule(config.new_rooms, config.max_questions)
        self.task: Task | None = None
        self.conf = np.zeros((1, 1))
        self._answer: RegionPrediction | None = None
        self._since_query = 0
        self._subgoal: Cell | None = None
        self._unreachable = False
        self._plan: list[Cell] = []
        self._recent: deque[Cell] = deque(maxlen=12)
        self._escape = False
        self._escape_started = False

    @property
    def memory(self) -> AgentMemory:
        return self.pilot.memory

    def reset(self, task: Task) -> None:
        self.task = task
        self.stats = PolicyStats()
        self.pilot.reset(task)
        self.schedule.reset()
        self.conf = np.zeros(task.shape, dtype=np.float64)
        self._answer = None
        self._since_query = 0
        self._subgoal = None
        self._unreachable = False
        self._plan = []
        self._recent.clear()
        self._escape = False
        self._escape_started = False

    def act(self, obs: Observation) -> Action | None:
        assert self.task is not None, "call reset() before act()"
        return self.pilot.step(obs, self._explore)

    def belief_view(self) -> BeliefView | None:
        """The confidence grid C, the subgoal (its argmax centroid, or the frontier or
        seen goal the last step headed for instead) and the last answer."""
        return BeliefView(kind="confidence", grid=read_only(self.conf),
                          subgoal=self.pilot.heading(self._subgoal),
                          answer=answer_caption(self._answer))

    # -- Algorithm 1 ----------------------------------------------------------------------
    def _explore(self) -> Action | None:
        memory = self.memory
        self._recent.append(memory.position)
        if self._escape or self._stuck():
            # Answers that flip as the agent steps back and forth can hold the centroid
            # between two cells for ever; a frontier excursion breaks the loop (and keeps
            # the method complete). It ends when that frontier is reached.
            action = self.pilot.fall_back()
            self._escape = len(self.pilot.explorer.path) > 2
            self.stats.fallback_steps += 1
            self.stats.extra["escapes"] = self.stats.extra.get("escapes", 0) + (
                0 if self._escape_started else 1)
            self._escape_started = self._escape
            self._recent.clear()
            return action
        answer = self._region()
        if answer is None:  # the reasoner failed: frontier exploration for this step
            self.stats.fallback_steps += 1
            self._subgoal = None
            return self.pilot.fall_back()
        self.conf *= self.config.alpha
        add_region(self.conf, answer.region, memory.position)
        self.conf[memory.explored] = 0.0
        subgoal = self._centroid_subgoal()
        if subgoal is None or subgoal == memory.position:
            self.stats.fallback_steps += 1
            self._subgoal = None
            return self.pilot.fall_back()
        path = self._plan_to(subgoal)
        # "Became unreachable": the last step had a plan, this one cannot make one.
        self._unreachable = path is None and self._subgoal is not None
        if path is None or len(path) < 2:
            self.stats.fallback_steps += 1
            self._subgoal = None
            return self.pilot.fall_back()
        self._subgoal = subgoal
        self._plan = path
        return first_action(path)

    def _stuck(self) -> bool:
        """Whether the last steps went back and forth over a couple of cells."""
        return len(self._recent) == self._recent.maxlen and len(set(self._recent)) <= 3

    def _needs_question(self) -> bool:
        config = self.config
        if self._answer is None or config.query == "every-step":
            return self._since_query >= config.steps_per_query or self._answer is None
        memory = self.memory
        # Also when the subgoal was reached, or can no longer be reached.
        used_up = self._unreachable or self._subgoal == memory.position
        return self._since_query >= config.steps_per_query and \
            self.schedule.due(memory, also=used_up)

    def _region(self) -> RegionPrediction | None:
        self._since_query += 1
        if not self._needs_question():
            return self._answer
        self._since_query = 0
        self.schedule.asking(self.memory)
        self.stats.llm_calls += 1
        try:
            assert self.task is not None
            self._answer = self.reasoner.predict_region(self.memory.snapshot(), self.task.goal)
        except ReasonerError as exc:
            self.stats.failed(exc)
            self._answer = None
        return self._answer

    def _centroid_subgoal(self) -> Cell | None:
        conf = self.conf
        peak = conf.max()
        if peak <= 0.0:
            return None
        rows, cols = np.nonzero(conf == peak)
        target = (round(float(rows.mean())), round(float(cols.mean())))
        occupancy = self.memory.occupancy
        if occupancy[target] != Seen.OCCUPIED:
            return target
        # The centroid fell in a wall: snap to the nearest argmax cell that is not one.
        open_ = occupancy[rows, cols] != Seen.OCCUPIED
        if not open_.any():
            return None
        rows, cols = rows[open_], cols[open_]
        i = int(np.argmin((rows - target[0]) ** 2 + (cols - target[1]) ** 2))
        return (int(rows[i]), int(cols[i]))

    def _plan_to(self, subgoal: Cell) -> list[Cell] | None:
        """A* on the seen grid, unknown cells traversable; re-planned every step."""
        memory = self.memory
        if subgoal == self._subgoal:
            path = follow(self._plan, memory.position)
            if len(path) >= 2 and not blocked(path, memory.occupancy):
                return path
        return astar(passable_optimistic(memory.occupancy), memory.position, subgoal)


@POLICIES.register("ours", config=ConfidenceConfig, needs=("reasoner",),
                   summary="the paper's confidence grid over the reasoner's regions "
                           "(Algorithm 1)")
def _make_ours(setup: PolicySetup, config: ConfidenceConfig) -> ConfidenceGridPolicy:
    assert setup.reasoner is not None
    return ConfidenceGridPolicy(setup.reasoner, config)
