"""The policy interface, the method registry, and how a method spec becomes a policy.

A method registers once, in :data:`POLICIES`: its name, its options dataclass (fields,
types, ranges: :mod:`signnav.options`), a line for people and what it needs from the
evaluation loop (``reasoner``: a backend to ask; ``reader``: the embedded rules reader,
to read signs itself; ``ground_truth``: the true map)::

    @POLICIES.register("ours", config=ConfidenceConfig, needs=("reasoner",),
                       summary="the paper's confidence grid (Algorithm 1)")
    def _make(setup: PolicySetup, config: ConfidenceConfig) -> Policy:
        return ConfidenceGridPolicy(setup.reasoner, config)

A spec ``NAME[:KEY=VALUE]...`` is parsed once into a :class:`~signnav.registry.Spec`
(:func:`method_spec`) and passed down; :func:`make_policy` gives the factory what its
registration says it needs.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, require
from signnav.registry import Registry, Spec
from signnav.world.cells import Cell
from signnav.world.env import Observation
from signnav.world.grid import GridMap
from signnav.world.levels import Move, MultiLevelMap

if TYPE_CHECKING:
    from signnav.reasoning.base import Reasoner, RegionPrediction

__all__ = [
    "DEFAULT_METHOD",
    "POLICIES",
    "BeliefView",
    "Believes",
    "Policy",
    "PolicySetup",
    "PolicyStats",
    "Task",
    "answer_caption",
    "build_policy",
    "make_policy",
    "method_spec",
    "needs_reasoner",
    "read_only",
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
    """Everything a method's factory may be given (what its registration ``needs``).

    Attributes:
        reasoner: The backend a method asks (``needs=("reasoner",)``).
        reader: The embedded rules reader, for a method that reads the signs and room
            numbers it has seen itself (``needs=("reader",)``); a fresh one per policy.
        ground_truth: The true map, for privileged policies only (the ``oracle``); every
            other policy knows the world only through its observations.
        options: Method options given apart from the spec (a spec's own options win).
    """

    reasoner: Reasoner | None = None
    reader: Reasoner | None = None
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


def answer_caption(answer: RegionPrediction | None) -> str:
    """A region answer as a belief view's caption: the region and what it rests on (a
    sign, the numbering and its pattern), or, for an answer that gives no evidence (a
    model's, an exploring guess), its reason in brief; "" for no answer."""
    if answer is None:
        return ""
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


def read_only(grid: NDArray[np.float64]) -> NDArray[np.float64]:
    """A read-only view of ``grid`` (the policy keeps writing the original)."""
    view = grid.view()
    view.flags.writeable = False
    return view


#: A method's factory: the setup its registration asks for, and its options built.
PolicyFactory = Callable[[PolicySetup, Any], Policy]
#: Every navigation method, by name.
POLICIES: Registry[PolicyFactory] = Registry("method")
#: The method ``signnav run``, ``signnav deploy``, a robot config and ``run_episode`` use
#: when none is named: signnav's own, the strongest on every suite (SPL 0.92 on the
#: paper's seven, 0.87 on the buildings never tuned on), offline with the embedded
#: ``rules`` reasoner, and asking a model only about 0.04 times a step when one is given.
DEFAULT_METHOD = "signnav"


def method_spec(spec: str | Spec, **options: Any) -> Spec:
    """A method spec (``ours``, ``ours:query=every-step:alpha=0.8``) parsed and checked:
    the name registered, each option known, of its type and in its range, before any
    work starts. ``options`` are further options (the spec's own win)."""
    return POLICIES.parse(spec, **options)


def needs_reasoner(spec: str | Spec) -> bool:
    """Whether the method a spec names asks a reasoner."""
    name = spec.name if isinstance(spec, Spec) else method_spec(spec).name
    return "reasoner" in POLICIES.entry(name).needs


def make_policy(spec: str | Spec, setup: PolicySetup | None = None) -> Policy:
    """The policy a method spec names, given what its registration says it needs (a
    missing reasoner or true map is a :class:`ConfigError`; the reader is made here)."""
    require(spec, (str, Spec), "make_policy(): spec", "a method spec such as 'ours' (a str)")
    require(setup, (PolicySetup, type(None)), "make_policy(): setup", "a PolicySetup or None")
    setup = setup or PolicySetup()
    parsed = method_spec(spec, **setup.options)
    entry = POLICIES.entry(parsed.name)
    what = POLICIES.describe(parsed.name)
    if "reasoner" in entry.needs and setup.reasoner is None:
        raise ConfigError(f"{what} needs a reasoner (for example make_reasoner('rules'))")
    if "ground_truth" in entry.needs and setup.ground_truth is None:
        raise ConfigError(f"{what} needs the true map (PolicySetup.ground_truth)")
    if "reader" in entry.needs and setup.reader is None:
        from signnav.reasoning import make_reasoner

        setup = replace(setup, reader=make_reasoner("rules"))
    return entry.factory(setup, parsed.config)


def build_policy(method: str | Spec | Policy, *, reasoner: Reasoner | None,
                 ground_truth: GridMap | MultiLevelMap | None,
                 options: Mapping[str, Any] | None = None) -> tuple[str, Policy, Reasoner | None]:
    """The policy a method spec names (or ``method`` itself), its name for records (the
    spec's canonical text) and the reasoner it asks: ``rules`` when the method needs one
    and none is given."""
    if not isinstance(method, str | Spec):
        return type(method).__name__, method, reasoner
    spec = method_spec(method, **dict(options or {}))
    if reasoner is None and needs_reasoner(spec):
        from signnav.reasoning import make_reasoner

        reasoner = make_reasoner("rules")
    policy = make_policy(spec, PolicySetup(reasoner=reasoner, ground_truth=ground_truth))
    return spec.text, policy, reasoner
