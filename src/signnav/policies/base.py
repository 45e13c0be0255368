"""The policy interface, the policy registry, and the shared memory-keeping base class."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from signnav.agent.memory import AgentMemory
from signnav.errors import require
from signnav.options import build_config, check_options
from signnav.planning.bfs import nearest_path
from signnav.registry import Registry, join_spec, split_spec
from signnav.world.cells import ACTION_DELTAS, Action, Cell, action_between
from signnav.world.env import Observation
from signnav.world.grid import GridMap
from signnav.world.levels import Move, MultiLevelMap

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner

__all__ = [
    "DEFAULT_METHOD",
    "POLICIES",
    "BeliefView",
    "Believes",
    "MemoryPolicy",
    "Policy",
    "PolicySetup",
    "PolicyStats",
    "Task",
    "build_policy",
    "make_policy",
    "method_name",
    "method_options",
    "needs_reasoner",
    "register_reasoning_policy",
    "split_method",
]


@dataclass(frozen=True, slots=True, kw_only=True)
class Task:
    """What a policy is told at the start of an episode."""

    goal: str  # the room id
    command: str  # the instruction text
    shape: tuple[int, int]  # the map's size (the seen grids have it)
    view: int
    horizon: int
    seed: int = 0
    #: The floor number of each level, lowest first, in a building of levels (what a
    #: lift's panel shows); ``()`` on a single floor.
    floors: tuple[int, ...] = ()


@dataclass(slots=True)
class PolicyStats:
    """Counters a policy keeps for the episode record."""

    llm_calls: int = 0
    llm_failures: int = 0
    fallback_steps: int = 0  # steps decided by frontier exploration instead of the reasoner
    extra: dict[str, Any] = field(default_factory=dict)
    last_failure: str = ""  # why the last failed question failed, for pictures and people

    def failed(self, error: Exception) -> None:
        """Count a question that got no valid answer, and keep why."""
        self.llm_failures += 1
        self.last_failure = str(error)


@runtime_checkable
class Policy(Protocol):
    """A navigation policy: ``reset`` once an episode, then ``act`` each step.

    ``act`` returns the next action, or ``None`` when the policy has nothing left to do
    (the map is explored and the goal was not found).
    """

    stats: PolicyStats

    def reset(self, task: Task) -> None: ...

    def act(self, obs: Observation) -> Move | None: ...


@dataclass(frozen=True, slots=True, kw_only=True)
class PolicySetup:
    """Everything a policy factory may use.

    ``ground_truth`` is only for privileged policies (``oracle``); every other policy
    knows the world only through its observations.
    """

    reasoner: Reasoner | None = None
    ground_truth: GridMap | MultiLevelMap | None = None
    options: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, slots=True, kw_only=True)
class BeliefView:
    """What a policy believes at its last decision, for pictures and people (read-only).

    Attributes:
        kind: What ``grid`` holds: ``"confidence"`` (the paper's confidence grid),
            ``"goal belief"`` (belief over the goal's cell), or ``"none"``.
        grid: A map-shaped read-only array of that belief, or ``None``.
        subgoal: Where the last decision headed: the subgoal, the chosen frontier, or the
            seen goal; ``None`` when it headed nowhere in particular.
        answer: The reasoner's last answer as a short caption ("region=left
            pattern=..."), or "" when the policy asks none.
    """

    kind: str = "none"
    grid: NDArray[np.float64] | None = None
    subgoal: Cell | None = None
    answer: str = ""


@runtime_checkable
class Believes(Protocol):
    """A policy that can say what it believes (optional: pictures work without it)."""

    def belief_view(self) -> BeliefView | None: ...


def read_only(grid: NDArray[np.float64]) -> NDArray[np.float64]:
    """A read-only view of ``grid`` (the policy keeps writing the original)."""
    view = grid.view()
    view.flags.writeable = False
    return view


PolicyFactory = Callable[[PolicySetup], Policy]
POLICIES: Registry[PolicyFactory] = Registry("method")
#: The method ``signnav run``, ``signnav deploy``, a robot config and ``run_episode`` use
#: when none is named: signnav's own, the strongest on every suite (SPL 0.92 on the
#: paper's seven, 0.87 on the buildings never tuned on), offline with the embedded
#: ``rules`` reasoner, and asking a model only about 0.04 times a step when one is given.
DEFAULT_METHOD = "signnav"


_NEEDS_REASONER: set[str] = set()
_OPTION_TYPES: dict[str, type] = {}


def method_options(name: str, config_cls: type) -> None:
    """Declare the options dataclass of method ``name``: :func:`split_method` then checks
    a spec's options against it (names and types) before any work starts."""
    _OPTION_TYPES[name] = config_cls


def register_reasoning_policy(name: str) -> Callable[[PolicyFactory], PolicyFactory]:
    """Register a policy that asks a reasoner (the runner supplies ``rules`` if none given)."""
    _NEEDS_REASONER.add(name)
    return POLICIES.register(name)


def split_method(spec: str) -> tuple[str, dict[str, Any]]:
    """A method spec ``NAME[:KEY=VALUE]...`` as (name, options).

    ``ours:query=every-step:alpha=0.8`` is ``("ours", {"query": "every-step", "alpha":
    0.8})``; values that read as numbers become numbers. The name must be registered.
    """
    name, options = split_spec(spec, "method option")
    POLICIES.get(name)
    if name in _OPTION_TYPES:  # names, types and ranges, before any work
        build_config(_OPTION_TYPES[name], options, f"method {name!r}")
        options = check_options(_OPTION_TYPES[name], options, f"method {name!r}")
    return name, options


def method_name(spec: str) -> str:
    """The one spelling of a method spec, its name in records and tables:
    ``ours:alpha=0.50`` and ``ours:alpha=0.5`` are one method, ``ours:alpha=0.5``; so are
    ``ours:query=every-step:alpha=0.8`` and ``ours:alpha=0.8:query=every-step``."""
    return join_spec(*split_method(spec))


def build_policy(method: str | Policy, *, reasoner: Reasoner | None,
                 ground_truth: GridMap | MultiLevelMap | None,
                 options: Mapping[str, Any] | None = None) -> tuple[str, Policy, Reasoner | None]:
    """The policy a method spec names (or ``method`` itself), its name for records, and
    the reasoner it asks: ``rules`` when the method needs one and none is given."""
    if not isinstance(method, str):
        return type(method).__name__, method, reasoner
    name = method_name(method)
    if reasoner is None and needs_reasoner(method):
        from signnav.reasoning import make_reasoner

        reasoner = make_reasoner("rules")
    policy = make_policy(method, PolicySetup(reasoner=reasoner, ground_truth=ground_truth,
                                             options=dict(options or {})))
    return name, policy, reasoner


def needs_reasoner(spec: str) -> bool:
    """Whether the policy a method spec names asks a reasoner."""
    return split_method(spec)[0] in _NEEDS_REASONER


def make_policy(name: str, setup: PolicySetup | None = None) -> Policy:
    """Build the policy a method spec names (``ours``, ``ours:query=every-step``)."""
    require(name, str, "make_policy(): name", "a method spec such as 'ours' (a str)")
    require(setup, (PolicySetup, type(None)), "make_policy(): setup", "a PolicySetup or None")
    base, options = split_method(name)
    setup = setup or PolicySetup()
    if options:
        setup = PolicySetup(reasoner=setup.reasoner, ground_truth=setup.ground_truth,
                            options={**setup.options, **options})
    return POLICIES.get(base)(setup)


def first_action(path: list[Cell]) -> Action | None:
    """The action taking the first step of ``path`` (``None`` for a path of one cell)."""
    if len(path) < 2:
        return None
    return action_between(path[0], path[1])


class MemoryPolicy:
    """Base for policies that fold observations into :class:`AgentMemory`.

    It also handles the endgame every method shares (Algorithm 1, line 6): once the
    goal's label has been seen, follow a shortest path to it through the seen grid,
    treating unknown cells as traversable and re-planning when a planned cell turns out
    to be occupied. Subclasses implement :meth:`explore`.
    """

    def __init__(self) -> None:
        self.stats = PolicyStats()
        self.task: Task | None = None
        self.memory = AgentMemory((1, 1))
        self._goal_path: list[Cell] = []
        self._goal_version = -1
        self._goal_mask: NDArray[np.bool_] | None = None
        self._last_action: Action | None = None
        self._endgame = False  # the last decision headed for the seen goal
        self.decisions = 0  # calls of act() this episode

    def reset(self, task: Task) -> None:
        self.task = task
        self.memory = AgentMemory(task.shape)
        self.stats = PolicyStats()
        self._goal_path = []
        self._goal_version = -1
        self._goal_mask = None
        self._last_action = None
        self._endgame = False
        self.decisions = 0

    def act(self, obs: Observation) -> Action | None:
        assert self.task is not None, "call reset() before act()"
        self.decisions += 1
        before = self.memory.position
        self.memory.update(obs)
        if self._last_action is not None and self.memory.position == before:
            # The move bumped into something: with a tiny view that is the only way to
            # learn that the cell is occupied.
            dr, dc = ACTION_DELTAS[self._last_action]
            cell = (before[0] + dr, before[1] + dc)
            rows, cols = self.memory.shape
            if 0 <= cell[0] < rows and 0 <= cell[1] < cols and self.memory.occupancy[cell] == -1:
                self.memory.occupancy[cell] = 1
        action = self._toward_goal()
        self._endgame = action is not None
        if action is None:
            action = self.explore(obs)
        self._last_action = action
        return action

    def step_into_unknown(self) -> Action | None:
        """A move from the agent's cell into an unknown 4-neighbour (for tiny views)."""
        r, c = self.memory.position
        rows, cols = self.memory.shape
        for action in Action:
            dr, dc = ACTION_DELTAS[action]
            if 0 <= r + dr < rows and 0 <= c + dc < cols and \
                    self.memory.occupancy[r + dr, c + dc] == -1:
                return action
        return None

    def explore(self, obs: Observation) -> Action | None:
        """Choose a step when the goal has not been seen yet."""
        raise NotImplementedError

    # -- shared helpers -------------------------------------------------------------------
    @property
    def goal_target(self) -> Cell | None:
        """The seen goal cell the last decision headed for (``None`` while exploring)."""
        return self._goal_path[-1] if self._endgame and self._goal_path else None

    @property
    def passable_known(self) -> NDArray[np.bool_]:
        """Known free cells."""
        result: NDArray[np.bool_] = self.memory.occupancy == 0
        return result

    @property
    def passable_optimistic(self) -> NDArray[np.bool_]:
        """Cells not known to be occupied (unknown counts as traversable)."""
        result: NDArray[np.bool_] = self.memory.occupancy != 1
        return result

    def follow(self, path: list[Cell]) -> list[Cell]:
        """``path`` advanced to the agent's cell, or ``[]`` if the agent has left it."""
        pos = self.memory.position
        if len(path) > 1 and path[1] == pos:
            return path[1:]
        if path and path[0] == pos:
            return path
        return []

    def blocked(self, path: list[Cell]) -> bool:
        """Whether a cell of ``path`` is now known to be occupied."""
        occ = self.memory.occupancy
        return any(occ[c] == 1 for c in path[1:])

    def _toward_goal(self) -> Action | None:
        assert self.task is not None
        version = self.memory.labels_version
        if version != self._goal_version:
            self._goal_version = version
            self._goal_mask = self.memory.goal_mask(self.task.goal)
            self._goal_path = []
        if self._goal_mask is None or not self._goal_mask.any():
            return None
        self._goal_path = self.follow(self._goal_path)
        if not self._goal_path or self.blocked(self._goal_path):
            found = nearest_path(self.passable_optimistic, self.memory.position, self._goal_mask)
            self._goal_path = found or []
        return first_action(self._goal_path)
