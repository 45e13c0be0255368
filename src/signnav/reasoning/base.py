"""The reasoning interface the policies call, its answer types and the backend registry.

Every backend answers the same three questions (Section IV of the paper):

* :meth:`Reasoner.predict_region`: where the goal room probably lies relative to the
  agent (the paper's method);
* :meth:`Reasoner.choose_action`: the next move (the LLM-only and NavGPT baselines);
* :meth:`Reasoner.extract_goal`: the room id a command names.

A backend that cannot give a valid answer raises :class:`~signnav.errors.ReasonerError`;
the policy then falls back to frontier exploration for that step.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal, Protocol, runtime_checkable

from signnav.agent.memory import Snapshot
from signnav.registry import Registry
from signnav.world.cells import Action, Cell

__all__ = [
    "REASONERS",
    "REGIONS",
    "ActionChoice",
    "ActionStyle",
    "Evidence",
    "HistoryItem",
    "Reasoner",
    "Region",
    "RegionPrediction",
    "Usage",
    "make_reasoner",
]

Region = Literal["left", "right", "up", "down"]
REGIONS: tuple[Region, ...] = ("left", "right", "up", "down")
Evidence = Literal["sign", "pattern", "none"]
#: Which prompt a model backend's ``choose_action`` uses: the LLM-only baseline's (the
#: seen grids) or NavGPT's (a text description of the current observation and a bounded
#: history summary). Backends without prompts ignore it.
ActionStyle = Literal["llm_only", "navgpt"]

#: The action that moves into each region (map frame: up = decreasing row).
REGION_ACTION: dict[Region, Action] = {
    "up": Action.UP,
    "down": Action.DOWN,
    "left": Action.LEFT,
    "right": Action.RIGHT,
}


@dataclass(frozen=True, slots=True)
class RegionPrediction:
    """Where the goal probably lies, relative to the agent.

    Attributes:
        region: ``left`` = smaller column than the agent, ``up`` = smaller row, etc.
        reasoning: Short text saying why.
        pattern: The numbering pattern inferred ("numbers increase to the right"), or "".
        target: Best estimate of the goal's cell (clipped to the grid) when the backend
            can place it; ``None`` otherwise. Model backends leave it ``None``.
        evidence: Where ``target``/``region`` came from: a sign (or the goal's own label),
            the numbering pattern, or nothing (exploration heuristic).
        frontier: The frontier cell most worth heading for next (the most belief about
            the goal's place in sight of it per step to reach it); ``None`` when the
            backend does not say. Model backends leave it ``None``.
        candidates: More frontier cells worth heading for, best first, each with the
            belief mass in sight of it (``frontier`` is the first); a planner may re-rank
            them by the true path length. Empty when the backend does not say.
    """

    region: Region
    reasoning: str
    pattern: str
    target: Cell | None = None
    evidence: Evidence = "none"
    frontier: Cell | None = None
    candidates: tuple[tuple[Cell, float], ...] = ()


@dataclass(frozen=True, slots=True)
class ActionChoice:
    """The next move and why."""

    action: Action
    reasoning: str


@dataclass(frozen=True, slots=True)
class HistoryItem:
    """One past step: where the agent was, what it did, and why."""

    position: Cell
    action: Action
    reasoning: str


@dataclass(slots=True)
class Usage:
    """Cumulative counters of one backend (latency in seconds, tokens as reported)."""

    calls: int = 0
    failures: int = 0
    cache_hits: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0

    def reset(self) -> None:
        self.calls = self.failures = self.cache_hits = 0
        self.prompt_tokens = self.completion_tokens = 0
        self.latency_s = 0.0


@runtime_checkable
class Reasoner(Protocol):
    """A reasoning backend. ``name`` identifies it in records ("rules", "openai:gpt-4o-mini")."""

    name: str
    usage: Usage

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction: ...

    def choose_action(
        self,
        snapshot: Snapshot,
        goal: str,
        history: Sequence[HistoryItem],
        *,
        style: ActionStyle | None = None,
        view: int | None = None,
    ) -> ActionChoice: ...

    def extract_goal(self, command: str) -> str: ...


ReasonerFactory = Callable[..., Reasoner]
REASONERS: Registry[ReasonerFactory] = Registry("reasoner")


def make_reasoner(name: str, **config: Any) -> Reasoner:
    """Build the backend registered as ``name`` ("rules", "openai", "llamacpp").

    Keyword arguments go to the backend's config; an unknown one is a
    :class:`~signnav.errors.ConfigError`. No backend touches the network here.
    """
    # Importing the package registers the built-in backends.
    import signnav.reasoning  # noqa: F401

    return REASONERS.get(name)(**config)
