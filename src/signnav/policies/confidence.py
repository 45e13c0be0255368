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
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, ReasonerError
from signnav.options import build_config
from signnav.planning.astar import astar
from signnav.policies.base import (
    BeliefView,
    PolicySetup,
    Task,
    first_action,
    method_options,
    register_reasoning_policy,
)
from signnav.policies.frontier import FrontierPolicy
from signnav.reasoning.base import Reasoner, Region, RegionPrediction
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation

if TYPE_CHECKING:
    from signnav.policies.level_choice import AskLevel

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

    alpha: float = 0.9
    steps_per_query: int = 1
    query: QueryPolicy = "on-new-information"
    new_rooms: int = 8
    max_questions: int = 64

    def __post_init__(self) -> None:
        if not 0.0 < self.alpha < 1.0:
            raise ConfigError(f"alpha must be in (0, 1), got {self.alpha}")
        if self.new_rooms < 1:
            raise ConfigError(f"new_rooms must be >= 1, got {self.new_rooms}")
        if self.max_questions < 1:
            raise ConfigError(f"max_questions must be >= 1, got {self.max_questions}")
        if self.steps_per_query < 1:
            raise ConfigError(f"steps_per_query must be >= 1, got {self.steps_per_query}")
        if self.query not in ("every-step", "on-new-information"):
            raise ConfigError(f"query must be 'every-step' or 'on-new-information', "
                              f"got {self.query!r}")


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


class ConfidenceGridPolicy(FrontierPolicy):
    """The paper's method; frontier exploration is its fallback."""

    def __init__(self, reasoner: Reasoner, config: ConfidenceConfig) -> None:
        super().__init__()
        self.reasoner = reasoner
        self.config = config
        self.conf = np.zeros((1, 1))
        self._answer: RegionPrediction | None = None
        self._asked_version = -1
        self._since_query = 0
        self._subgoal: Cell | None = None
        self._unreachable = False
        self._asked_signs = -1
        self._asked_rooms = 0
        self._plan: list[Cell] = []
        self._recent: deque[Cell] = deque(maxlen=12)
        self._escape = False
        self._escape_started = False

    def level_chooser(self) -> AskLevel:
        """In a building of levels: search the level the reasoner answers to "which
        level", taken as it is (:class:`~signnav.policies.level_choice.AskLevel`)."""
        from signnav.policies.level_choice import AskLevel

        return AskLevel(self.reasoner)

    def reset(self, task: Task) -> None:
        super().reset(task)
        self.conf = np.zeros(task.shape, dtype=np.float64)
        self._answer = None
        self._asked_version = -1
        self._asked_signs = -1
        self._asked_rooms = 0
        self._since_query = 0
        self._subgoal = None
        self._unreachable = False
        self._plan = []
        self._recent.clear()
        self._escape = False
        self._escape_started = False

    def belief_view(self) -> BeliefView | None:
        """The confidence grid C, the subgoal (its argmax centroid, or the frontier or
        seen goal the last step headed for instead) and the last answer."""
        return self.grid_view("confidence", self.conf, self._subgoal, self._answer)

    # -- Algorithm 1 ----------------------------------------------------------------------
    def explore(self, obs: Observation) -> Action | None:
        self._recent.append(self.memory.position)
        if self._escape or self._stuck():
            # Answers that flip as the agent steps back and forth can hold the centroid
            # between two cells for ever; a frontier excursion breaks the loop (and keeps
            # the method complete). It ends when that frontier is reached.
            action = super().explore(obs)
            self._escape = len(self._path) > 2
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
            return super().explore(obs)
        self.conf *= self.config.alpha
        add_region(self.conf, answer.region, self.memory.position)
        self.conf[self.memory.explored] = 0.0
        subgoal = self._centroid_subgoal()
        if subgoal is None or subgoal == self.memory.position:
            self.stats.fallback_steps += 1
            self._subgoal = None
            return super().explore(obs)
        path = self._plan_to(subgoal)
        # "Became unreachable": the last step had a plan, this one cannot make one.
        self._unreachable = path is None and self._subgoal is not None
        if path is None or len(path) < 2:
            self.stats.fallback_steps += 1
            self._subgoal = None
            return super().explore(obs)
        self._subgoal = subgoal
        self._plan = path
        return first_action(path)

    def _stuck(self) -> bool:
        """Whether the last steps went back and forth over a couple of cells."""
        return len(self._recent) == self._recent.maxlen and len(set(self._recent)) <= 3

    def _needs_question(self) -> bool:
        if self._answer is None or self.config.query == "every-step":
            return self._since_query >= self.config.steps_per_query or self._answer is None
        if self._since_query < self.config.steps_per_query or \
                self.stats.llm_calls >= self.config.max_questions:
            return False
        mem = self.memory
        # New information: a sign not seen before, or a batch of new room numbers (one
        # new door at a time rarely changes the answer; a batch may show a pattern).
        if mem.signs_seen != self._asked_signs or \
                mem.rooms_seen >= self._asked_rooms + self.config.new_rooms:
            return True
        # The subgoal was reached, or can no longer be reached.
        return self._unreachable or self._subgoal == mem.position

    def _region(self) -> RegionPrediction | None:
        self._since_query += 1
        if not self._needs_question():
            return self._answer
        self._since_query = 0
        self._asked_version = self.memory.labels_version
        self._asked_signs = self.memory.signs_seen
        self._asked_rooms = self.memory.rooms_seen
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
        if self.memory.occupancy[target] != 1:
            return target
        # The centroid fell in a wall: snap to the nearest argmax cell that is not one.
        open_ = self.memory.occupancy[rows, cols] != 1
        if not open_.any():
            return None
        rows, cols = rows[open_], cols[open_]
        i = int(np.argmin((rows - target[0]) ** 2 + (cols - target[1]) ** 2))
        return (int(rows[i]), int(cols[i]))

    def _plan_to(self, subgoal: Cell) -> list[Cell] | None:
        """A* on the seen grid, unknown cells traversable; re-planned every step."""
        if subgoal == self._subgoal:
            path = self.follow(self._plan)
            if len(path) >= 2 and not self.blocked(path):
                return path
        return astar(self.passable_optimistic, self.memory.position, subgoal)


def confidence_config(setup: PolicySetup) -> ConfidenceConfig:
    return build_config(ConfidenceConfig, setup.options, "method 'ours'")


@register_reasoning_policy("ours")
def _make_ours(setup: PolicySetup) -> ConfidenceGridPolicy:
    if setup.reasoner is None:
        raise ConfigError("'ours' needs a reasoner (for example make_reasoner('rules'))")
    return ConfidenceGridPolicy(setup.reasoner, confidence_config(setup))


method_options("ours", ConfidenceConfig)
