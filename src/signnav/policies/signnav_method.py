"""``signnav``: signnav's own method, stronger than the paper's confidence grid.

The paper steers toward the centroid of a half-plane ("the goal is to the left"), which
throws away what a sign or a numbering pattern says about *where along* that side the
goal is. signnav keeps a belief over where the goal can be (:mod:`signnav.policies.belief`
and docs/methods.md), built from the evidence of any backend, and heads for the place
worth seeing next:

1. Once the goal's label is seen, go there (A*, unknown cells traversable), as every
   method does.
2. Otherwise head for the frontier with the most belief in sight of it per step of
   travel (re-ranked by the length of the path to it through known free space).
3. A frontier once reached (or unreachable) is never chosen again; when nothing is left
   to head for, explore the nearest frontier. So, like the paper's method, it inherits
   the completeness of frontier exploration on a connected map.

It asks the backend only when something new is seen (a sign, or a batch of room numbers
not seen at the last question) or its aim is used up, at most ``max_questions`` times an
episode. With a model backend, each question's snapshot is also read by the embedded
rules reader (signs and numbering) and the two are fused: the model's region becomes a
soft half-plane, its target a bump; ``rules=false`` uses the model's answers alone.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, ReasonerError
from signnav.options import build_config
from signnav.planning.astar import astar
from signnav.planning.bfs import bfs
from signnav.policies.base import (
    BeliefView,
    PolicySetup,
    Task,
    first_action,
    method_options,
    register_reasoning_policy,
)
from signnav.policies.belief import (
    EMPTY,
    Evidence,
    Rule,
    goal_belief,
    model_evidence,
    rank_frontiers,
    reading_evidence,
)
from signnav.policies.frontier import FrontierPolicy
from signnav.reasoning.base import Reasoner, RegionPrediction, answers_are_readings
from signnav.reasoning.rules import RulesReasoner
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation

if TYPE_CHECKING:
    from signnav.policies.level_choice import LevelBelief

__all__ = ["BEYOND_WEIGHT", "SignnavConfig", "SignnavPolicy"]

#: How much the expected distance from a frontier to the goal counts against it, in
#: steps of travel per step of expected distance.
BEYOND_WEIGHT = 0.5


@dataclass(frozen=True, slots=True, kw_only=True)
class SignnavConfig:
    """Options of signnav's method.

    Attributes:
        rules: Fuse the embedded rules reading of each question's snapshot with a model
            backend's answer (default). ``False`` uses the backend's answers alone, to
            measure a model. With the rules backend the two are the same reading.
        trust: Prior probability that a model backend's region answer is right; default
            1/3 with ``rules=false`` (barely better than chance, 1/4, until shown
            otherwise: a useless model then costs little and a good one still leads) and
            0.3 fused with the reader (a model reads the same signs the reader has read,
            so its answer is not independent evidence: it is discounted). Fused, it is
            updated during the episode by how often the model agrees with the signs the
            reader has read; with ``rules=false`` nothing checks it.
        new_rooms: This many room numbers not seen at the last question count as new
            information (a new sign always does). Six: with the expected-path ranking
            episodes got shorter and 4 asked 0.055 questions a step on the seven.
        max_questions: Questions to the backend per episode, at most.
        rank: How frontiers are ranked: ``path``, the shortest expected remaining
            path: travel to the frontier, then the expected distance from it to the goal
            under the belief, save where the goal is in sight of it
            (``d + (1 - share) * beyond``); ``ratio`` (the rule before it), the most
            belief in sight per step of travel. Default: ``path`` with the embedded
            reader, ``ratio`` with a model's answers alone (``rules=false``): a region
            answer is a soft cone that moves the belief's expected distance little, and
            with simulated answers at P = 0.9 the path rule scored 0.692 on the seven
            against 0.739.
    """

    rules: bool = True
    trust: float | None = None
    new_rooms: int = 6
    max_questions: int = 24
    rank: Rule | None = None

    def __post_init__(self) -> None:
        if self.trust is not None and not 0.0 < self.trust <= 1.0:
            raise ConfigError(f"trust must be in (0, 1], got {self.trust}")
        if self.new_rooms < 1:
            raise ConfigError(f"new_rooms must be >= 1, got {self.new_rooms}")
        if self.max_questions < 1:
            raise ConfigError(f"max_questions must be >= 1, got {self.max_questions}")


class SignnavPolicy(FrontierPolicy):
    """Head for the frontier with the most belief about the goal's place in sight per step."""

    def __init__(self, reasoner: Reasoner, config: SignnavConfig | None = None) -> None:
        super().__init__()
        self.reasoner = reasoner
        self.config = config or SignnavConfig()
        # The backend is itself the rules reader: its answers are readings.
        self._backend_reads = answers_are_readings(reasoner)
        self._reader = RulesReasoner() if self.config.rules else None
        self._rule: Rule = self.config.rank or ("path" if self.config.rules else "ratio")
        self._init_episode()

    def level_chooser(self) -> LevelBelief:
        """In a building of levels: a belief over levels from the floor read in ids and
        signs, and the model's own answer when it gives one
        (:class:`~signnav.policies.level_choice.LevelBelief`)."""
        from signnav.policies.level_choice import LevelBelief

        return LevelBelief(self.reasoner, rules=self.config.rules)

    def _init_episode(self) -> None:
        self._reading: Evidence = EMPTY
        self._model: Evidence = EMPTY
        self._answer: RegionPrediction | None = None
        self._last_reading: RegionPrediction | None = None
        self._asked_signs = -1
        self._asked_rooms = 0
        self._questions = 0
        self._agree = 0
        self._checked = 0
        self._stale = True
        self._ranked_version = -1
        self._choice: Cell | None = None
        self._target: Cell | None = None
        self._plan: list[Cell] = []
        self._spent: set[Cell] = set()

    def reset(self, task: Task) -> None:
        super().reset(task)
        self._init_episode()


    # -- what the method believes ---------------------------------------------------------
    @property
    def evidence(self) -> Evidence:
        """Everything the belief is built from now."""
        return self._reading + self._model

    def belief(self) -> NDArray[np.float64]:
        """The belief over the goal's cell (unnormalised; 0 on known cells)."""
        assert self.task is not None
        return goal_belief(self.memory.occupancy, self.evidence,
                           radius=float(max(2, self.task.view // 2)))

    @property
    def subgoal(self) -> Cell | None:
        """The frontier the method heads for."""
        return self._target

    def belief_view(self) -> BeliefView | None:
        """The belief over the goal's cell, the frontier the last step headed for (or the
        seen goal) and the backend's last answer."""
        return self.grid_view("goal belief", self.belief(), self._target, self._answer)

    @property
    def trust(self) -> float:
        """The current trust in the backend's region answers (the prior, updated by how
        often they agreed with signs the embedded reader read)."""
        prior = self.config.trust
        if prior is None:
            prior = 0.3 if self._reader is not None else 1.0 / 3.0
        n0 = 2.0  # the prior counts as two answers
        return (prior * n0 + self._agree) / (n0 + self._checked)

    # -- the step -------------------------------------------------------------------------
    def explore(self, obs: Observation) -> Action | None:
        for attempt in range(2):
            if attempt:
                self._stale = True  # re-rank once more with what is known now
            target = self._pick()
            if target is None or target in self._spent:
                break
            action = self._toward(target)
            if action is not None:
                return action
            # Reached without seeing the goal, or cannot be reached: never again.
            self._spent.add(target)
        # Nothing to head for this step: explore the nearest frontier, and rank again
        # next step (an earlier version kept the spent aim until new labels were seen,
        # and explored nearest-first for hundreds of steps on scanned maps).
        self._stale = True
        self.stats.fallback_steps += 1
        return self.explore_frontier()

    def _pick(self) -> Cell | None:
        """The frontier to head for; re-ranked when labels changed or the last one was
        used up. Each aim used up was reached (which sees unknown cells next to it) or
        found unreachable (and is never chosen again), so re-ranking cannot go on for
        ever: the method stays complete, as frontier exploration is. (An earlier bound
        of 3 re-rankings per set of seen labels left it exploring a large hall with no
        labels as the nearest frontier for hundreds of steps.)"""
        version = self.memory.labels_version
        new_labels = version != self._ranked_version
        if not new_labels and not self._stale:
            return self._choice
        self._ranked_version = version
        self._stale = False
        if new_labels and self._reader is not None:
            self._read()
        if self._needs_question():
            self._ask()
        if self._reader is None and self._answer is None:
            # No reading of its own and no valid answer yet: frontier exploration.
            self._choice = None
            return None
        self._rank()
        return self._choice

    # -- reading and asking ---------------------------------------------------------------
    def _read(self) -> None:
        """signnav's own reading of the signs and room numbers it has seen (the embedded
        rules reader: microseconds, no model), redone whenever a new label is seen."""
        assert self._reader is not None and self.task is not None
        reading = self._reader.predict_region(self.memory.snapshot(), self.task.goal)
        self._reading = reading_evidence(reading)
        self._last_reading = reading
        self.stats.extra["readings"] = self.stats.extra.get("readings", 0) + 1

    def _needs_question(self) -> bool:
        """Ask the backend only when something new is seen: the first time, a new sign,
        or a batch of room numbers not seen at the last question; at most
        ``max_questions`` times an episode."""
        if self._questions >= self.config.max_questions:
            return False
        mem = self.memory
        # Asking again when the aim is used up (as `ours` does) scored no better with
        # simulated answers on the seven buildings and cost twice the questions.
        return (self._asked_signs < 0 or mem.signs_seen > self._asked_signs
                or mem.rooms_seen >= self._asked_rooms + self.config.new_rooms)

    def _ask(self) -> None:
        assert self.task is not None
        mem = self.memory
        self._asked_signs, self._asked_rooms = mem.signs_seen, mem.rooms_seen
        self._questions += 1
        self.stats.llm_calls += 1
        try:
            answer = self.reasoner.predict_region(mem.snapshot(), self.task.goal)
        except ReasonerError as exc:
            self.stats.failed(exc)
            return
        self._answer = answer
        if self._backend_reads:
            # The backend is a rules reader: its answer is a reading (the same one the
            # embedded reader made of this snapshot, when that is on).
            if self._reader is None:
                self._reading = reading_evidence(answer)
            return
        reading = self._last_reading if self._reader is not None else None
        if reading is not None and reading.evidence == "sign":
            # The signs say which way: how often the model agrees calibrates its trust.
            self._checked += 1
            self._agree += answer.region == reading.region
        self._model = self._model + model_evidence(answer, mem.position, self.trust)

    # -- heading for the best frontier ----------------------------------------------------
    def _rank(self) -> None:
        """The best frontiers by belief in sight per step, re-ranked by the length of the
        path to them through known free space (walls make Manhattan distance optimistic
        in a building)."""
        assert self.task is not None
        cands = rank_frontiers(self.memory.occupancy, self.evidence, self.memory.position,
                               self.task.view or 3, exclude=self._spent, rule=self._rule)
        self._choice = cands[0].cell if cands else None
        if len(cands) > 1:
            radius = max(2, self.task.view // 2)
            pos = self.memory.position
            far = max(abs(c.cell[0] - pos[0]) + abs(c.cell[1] - pos[1]) for c in cands)
            dist = bfs(self.passable_known, [pos], max_dist=int(1.5 * far) + 2).dist
            best = -1.0
            # A frontier cell the bounded search through known free space does not
            # reach (often one seen through a gap in a scanned wall) is a last resort:
            # heading for one no path reaches fails and spends it.
            if any(dist[c.cell] >= 0 for c in cands):
                cands = [c for c in cands if dist[c.cell] >= 0]
            best = -np.inf
            travel = [float(dist[c.cell]) if dist[c.cell] >= 0 else 3.0 * far for c in cands]
            for d, c in zip(travel, cands, strict=True):
                if self._rule == "path":
                    # travel, then the expected way on, saved where the goal is in sight
                    score = -(d + (1.0 - c.share) * c.beyond)
                else:
                    score = c.mass / (d + radius + BEYOND_WEIGHT * c.beyond)
                if score > best:
                    best, self._choice = score, c.cell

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


def signnav_config(setup: PolicySetup) -> SignnavConfig:
    return build_config(SignnavConfig, setup.options, "method 'signnav'")


method_options("signnav", SignnavConfig)


@register_reasoning_policy("signnav")
def _make_signnav(setup: PolicySetup) -> SignnavPolicy:
    if setup.reasoner is None:
        raise ConfigError("'signnav' needs a reasoner")
    return SignnavPolicy(setup.reasoner, signnav_config(setup))
