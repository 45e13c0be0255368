"""``signnav``: signnav's own method, stronger than the paper's confidence grid.

The paper steers toward the centroid of a half-plane ("the goal is to the left"), which
throws away what a sign or a numbering pattern says about *where along* that side the
goal is. signnav keeps a belief over where the goal can be (:mod:`signnav.policies.belief`
and docs/methods.md), built from the evidence of any backend, and heads for the place
worth seeing next:

1. Once the goal's label is seen, go there (A*, unknown cells traversable), as every
   method does.
2. Otherwise head for the frontier with the shortest expected remaining search: the
   travel to it (the length of the path through known free space, for the best few),
   then, unless the goal is in sight of it, the expected distance on to the goal under
   the belief and the sweep of the belief still to do there.
3. A frontier once reached (or unreachable) is never chosen again; when nothing is left
   to head for, explore the nearest frontier. So, like the paper's method, it inherits
   the completeness of frontier exploration on a connected map.

It asks the backend only when something new is seen (a sign, or a batch of room numbers
not seen at the last question), at most ``max_questions`` times an episode. With a model
backend, each question's snapshot is also read by the embedded rules reader (signs and
numbering; handed to the method through its setup) and the two are fused: the model's
region becomes a soft half-plane, its target a bump; ``rules=false`` uses the model's
answers alone. Every number the belief uses is an option (:class:`BeliefParams`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory
from signnav.errors import ReasonerError
from signnav.options import check_fields, option
from signnav.planning.astar import astar
from signnav.planning.turns import turn_path
from signnav.policies.base import (
    POLICIES,
    BeliefView,
    PolicySetup,
    PolicyStats,
    Task,
    answer_caption,
    read_only,
)
from signnav.policies.belief import (
    EMPTY,
    BeliefParams,
    Bump,
    Evidence,
    Rule,
    best_frontier,
    goal_belief,
    model_evidence,
    reading_evidence,
    view_radius,
)
from signnav.policies.parts import (
    Pilot,
    QuestionSchedule,
    first_action,
    follow,
    passable_known,
)
from signnav.reasoning.base import Reasoner, RegionPrediction, answers_are_readings
from signnav.vocabulary import STEPS, Seen
from signnav.world.cells import ACTIONS, Action, Cell, in_cone
from signnav.world.env import Observation

if TYPE_CHECKING:
    from signnav.policies.level_choice import LevelBelief

__all__ = ["SignnavConfig", "SignnavPolicy"]


@dataclass(frozen=True, slots=True, kw_only=True)
class SignnavConfig:
    """Options of signnav's method (and, flattened, every field of :class:`BeliefParams`).

    Attributes:
        rules: Fuse the embedded rules reading of each question's snapshot with a model
            backend's answer (default). ``False`` uses the backend's answers alone, to
            measure a model. With the rules backend the two are the same reading.
        trust: Prior probability that a model backend's region answer is right; default
            ``trust_alone`` (1/3) with ``rules=false`` (barely better than chance, 1/4,
            until shown otherwise: a useless model then costs little and a good one still
            leads) and ``trust_fused`` (0.3) fused with the reader (a model reads the same
            signs the reader has read, so its answer is not independent evidence: it is
            discounted). Fused, it is updated during the episode by how often the model
            agrees with the signs the reader has read; with ``rules=false`` nothing
            checks it.
        new_rooms: This many room numbers not seen at the last question count as new
            information (a new sign always does). Six: with the expected-path ranking
            episodes got shorter and 4 asked 0.055 questions a step on the seven.
        max_questions: Questions to the backend per episode, at most.
        rank: How frontiers are ranked: ``search``, the shortest expected remaining
            search: travel to the frontier, then, save where the goal is in sight of
            it, the expected distance from it to the goal under the belief and the
            search still to do there (half the sweep of the belief's effective area by
            the view): ``d + (1 - share) * (beyond + left)``, so a share of the belief
            in sight is worth the search it saves, and a flat belief is searched where
            a frontier shows most, not from its middle; ``path`` (the rule before it),
            the same without the search left, the expected remaining path; ``ratio``
            (the rule before that), the most belief in sight per step of travel.
            Default: ``search`` with the embedded reader, ``ratio`` with a model's
            answers alone (``rules=false``): a region answer is a soft cone that moves
            the belief's expected distance little, and with simulated answers at
            P = 0.9 the path rule scored 0.692 on the seven against 0.739.
        belief: The belief's numbers.
    """

    rules: bool = True
    trust: float | None = option(None, gt=0, le=1)
    new_rooms: int = option(6, ge=1)
    max_questions: int = option(24, ge=1)
    rank: Rule | None = None
    belief: BeliefParams = field(default_factory=BeliefParams)

    def __post_init__(self) -> None:
        check_fields(self)


class SignnavPolicy:
    """Head for the frontier with the shortest expected remaining search for the goal; a
    frontier explorer is its fallback, the embedded reader its own eyes."""

    def __init__(self, reasoner: Reasoner, config: SignnavConfig | None = None, *,
                 reader: Reasoner | None = None) -> None:
        self.reasoner = reasoner
        self.config = config or SignnavConfig()
        self.params = self.config.belief
        self.stats = PolicyStats()
        self.pilot = Pilot()
        self.schedule = QuestionSchedule(self.config.new_rooms, self.config.max_questions)
        self.task: Task | None = None
        # The backend is itself a rules reader: its answers are readings.
        self._backend_reads = answers_are_readings(reasoner)
        if self.config.rules and reader is None:
            raise ValueError("signnav reads the signs itself: give it a reader (the rules "
                             "reasoner), or build it with make_policy('signnav', setup)")
        self._reader = reader if self.config.rules else None
        self._rule: Rule = self.config.rank or ("search" if self.config.rules else "ratio")
        self._init_episode()

    def level_chooser(self) -> LevelBelief:
        """In a building of levels: a belief over levels from the floor read in ids and
        signs, and the model's own answer when it gives one
        (:class:`~signnav.policies.level_choice.LevelBelief`)."""
        from signnav.policies.level_choice import LevelBelief

        return LevelBelief(self.reasoner, rules=self.config.rules, reader=self._reader)

    def _init_episode(self) -> None:
        self._hint: Evidence = EMPTY
        self._hinted: list[tuple[Cell, float]] = []
        self._reading: Evidence = EMPTY
        self._model: Evidence = EMPTY
        self._answer: RegionPrediction | None = None
        self._last_reading: RegionPrediction | None = None
        self._agree = 0
        self._checked = 0
        self._stale = True
        self._ranked_version = -1
        self._choice: Cell | None = None
        self._target: Cell | None = None
        self._plan: list[Cell] = []
        self._spent: set[Cell] = set()

    @property
    def memory(self) -> AgentMemory:
        return self.pilot.memory

    def reset(self, task: Task) -> None:
        self.task = task
        self.stats = PolicyStats()
        self.pilot.reset(task)
        self.schedule.reset()
        self._init_episode()

    def act(self, obs: Observation) -> Action | None:
        assert self.task is not None, "call reset() before act()"
        return self.pilot.step(obs, self._explore)

    # -- what the method believes ---------------------------------------------------------
    def hint(self, places: list[tuple[Cell, float]]) -> None:
        """Where the goal probably is on this floor, as known from elsewhere (a building's
        other floors, :class:`~signnav.policies.floors.TakesHints`): a bump round each
        place, as wide as its spread, over ``nearest_floor``."""
        if places == self._hinted:
            return
        self._hinted = list(places)
        self._hint = Evidence(bumps=tuple(
            Bump((float(r), float(c)), self.params.nearest_floor, spread)
            for (r, c), spread in places))
        self._stale = True

    @property
    def evidence(self) -> Evidence:
        """Everything the belief is built from now."""
        evidence = self._reading + self._model
        return evidence + self._hint if self._hinted else evidence

    def belief(self) -> NDArray[np.float64]:
        """The belief over the goal's cell (unnormalised; 0 on known cells)."""
        assert self.task is not None
        return goal_belief(self.memory.occupancy, self.evidence,
                           radius=float(view_radius(self.task.view, self.params)),
                           params=self.params)

    @property
    def subgoal(self) -> Cell | None:
        """The frontier the method heads for."""
        return self._target

    def belief_view(self) -> BeliefView | None:
        """The belief over the goal's cell, the frontier the last step headed for (or the
        seen goal) and the backend's last answer."""
        return BeliefView(kind="goal belief", grid=read_only(self.belief()),
                          subgoal=self.pilot.heading(self._target),
                          answer=answer_caption(self._answer))

    @property
    def trust(self) -> float:
        """The current trust in the backend's region answers (the prior, updated by how
        often they agreed with signs the embedded reader read)."""
        prior = self.config.trust
        if prior is None:
            prior = self.params.trust_fused if self._reader is not None else \
                self.params.trust_alone
        n0 = self.params.trust_weight
        return (prior * n0 + self._agree) / (n0 + self._checked)

    # -- the step -------------------------------------------------------------------------
    def _explore(self) -> Action | None:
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
        if self.pilot.directional:
            # A sensor that sees only ahead may leave the agent knowing no cell but its
            # own (at the start, facing a wall): face the unknown way the goal most
            # probably lies.
            action = self._face_belief()
            if action is not None:
                self._stale = True
                return action
        # Nothing to head for this step: explore the nearest frontier, and rank again
        # next step (an earlier version kept the spent aim until new labels were seen,
        # and explored nearest-first for hundreds of steps on scanned maps).
        self._stale = True
        self.stats.fallback_steps += 1
        return self.pilot.fall_back()

    def _face_belief(self) -> Action | None:
        """A turn toward the unknown neighbour of the agent's cell in whose quarter of
        the plane (:func:`~signnav.world.cells.in_cone`) the belief holds most, when it
        has one and the agent does not face it already; ``None`` otherwise."""
        memory = self.memory
        r, c = memory.position
        rows, cols = memory.shape
        ways = [d for d, (dr, dc) in STEPS.items()
                if 0 <= r + dr < rows and 0 <= c + dc < cols
                and memory.occupancy[r + dr, c + dc] == Seen.UNKNOWN]
        if not ways:
            return None
        belief = self.belief()
        d_row = np.broadcast_to((np.arange(rows) - r)[:, None], belief.shape)
        d_col = np.broadcast_to((np.arange(cols) - c)[None, :], belief.shape)
        mass = {d: float(belief[in_cone(d, d_row, d_col)].sum()) for d in ways}
        best = max(ways, key=lambda d: mass[d])  # the first of the best
        if best == self.pilot.facing or mass[best] <= 0:
            return None
        return ACTIONS[best]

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
        # Asking again when the aim is used up (as `ours` does) scored no better with
        # simulated answers on the seven buildings and cost twice the questions.
        if self.schedule.due(self.memory):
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
        self._reading = reading_evidence(reading, self.params)
        self._last_reading = reading
        self.stats.extra["readings"] = self.stats.extra.get("readings", 0) + 1

    def _ask(self) -> None:
        assert self.task is not None
        mem = self.memory
        self.schedule.asking(mem)
        self.stats.llm_calls += 1
        try:
            answer = self.reasoner.predict_region(mem.snapshot(), self.task.goal)
        except ReasonerError as exc:
            self.stats.failed(exc)
            return
        self._answer = answer
        if self._backend_reads:
            # The backend reads signs and numbering itself: its answer is a reading (the
            # same one the embedded reader made of this snapshot, when that is on).
            if self._reader is None:
                self._reading = reading_evidence(answer, self.params)
            return
        reading = self._last_reading if self._reader is not None else None
        if reading is not None and reading.evidence == "sign":
            # The signs say which way: how often the model agrees calibrates its trust.
            self._checked += 1
            self._agree += answer.region == reading.region
        self._model = self._model + model_evidence(answer, mem.position, self.trust,
                                                   self.params)

    # -- heading for the best frontier ----------------------------------------------------
    def _rank(self) -> None:
        assert self.task is not None
        self._choice = best_frontier(self.memory.occupancy, self.evidence, self.memory.position,
                                     self.task.view, exclude=self._spent, params=self.params,
                                     rule=self._rule, memory=self.memory,
                                     facing=self.pilot.facing,
                                     turning=self.pilot.directional)

    def _toward(self, target: Cell) -> Action | None:
        """A step along a path through known free space to the frontier ``target``
        (``None`` when it is reached, unreachable, or not a known free cell). Known free
        cells never change, so a planned path stays valid until it is walked."""
        memory = self.memory
        if target == memory.position or memory.occupancy[target] != Seen.FREE:
            return None
        if target == self._target:
            path = follow(self._plan, memory.position)
            if len(path) >= 2:
                self._plan = path
                return first_action(path)
        if self.pilot.directional:
            # Each turn costs a step: the path with the fewest steps, turns counted.
            path_or_none = turn_path(passable_known(memory.occupancy), memory.position,
                                     self.pilot.facing, target)
        else:
            path_or_none = astar(passable_known(memory.occupancy), memory.position, target)
        if path_or_none is None or len(path_or_none) < 2:
            self._target, self._plan = None, []
            return None
        self._target, self._plan = target, path_or_none
        return first_action(path_or_none)


@POLICIES.register("signnav", config=SignnavConfig, needs=("reasoner", "reader"),
                   summary="signnav's method: a belief over the goal's cell from what it "
                           "reads and is told, the frontier with the shortest expected "
                           "remaining search; it asks little")
def _make_signnav(setup: PolicySetup, config: SignnavConfig) -> SignnavPolicy:
    assert setup.reasoner is not None
    return SignnavPolicy(setup.reasoner, config, reader=setup.reader)
