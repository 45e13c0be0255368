"""The action-asking baselines: ``llm-only`` (the paper's LLM Only) and ``navgpt``.

The reasoner picks every next action; there is no planner, so a move into a wall is a
wasted step, as in the paper. A step whose answer is invalid (after the backend's retries)
is taken by frontier exploration instead, over the agent's own memory, and counted.

* ``llm-only`` shows the reasoner everything seen so far (the seen grids) and the last 10
  steps;
* ``navgpt`` (the NavGPT-style baseline, Zhou et al., AAAI 2024) treats navigation as text
  reasoning: it shows only the current observation, turned into words by a model backend,
  with a bounded summary of the last 50 steps; it keeps no map (the paper's point is that
  its summariser loses the numbering patterns a map would keep).

Both are one class, :class:`ActionAskingPolicy`, told what to show.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from signnav.agent.memory import AgentMemory, Snapshot
from signnav.errors import ReasonerError
from signnav.options import check_fields, option
from signnav.policies.base import POLICIES, BeliefView, PolicySetup, PolicyStats, Task
from signnav.policies.parts import FrontierExplorer
from signnav.reasoning.base import ActionStyle, HistoryItem, Reasoner
from signnav.world.cells import Action
from signnav.world.env import Observation

__all__ = ["ActionAskingPolicy", "HistoryConfig", "Shows"]

#: What the reasoner is shown each step: everything seen so far, or the current view only.
Shows = Literal["memory", "view"]


@dataclass(frozen=True, slots=True, kw_only=True)
class HistoryConfig:
    """Options of the action-asking baselines.

    Attributes:
        history: Past steps shown to the model each question (``llm-only`` 10,
            ``navgpt`` 50 when not given).
    """

    history: int | None = option(None, ge=0)

    def __post_init__(self) -> None:
        check_fields(self)


class ActionAskingPolicy:
    """Ask for the next action every step; keep a short history of past steps."""

    def __init__(self, reasoner: Reasoner, *, history: int = 10,
                 style: ActionStyle = "llm_only", shows: Shows = "memory") -> None:
        self.reasoner = reasoner
        self.history_size = history
        #: The prompt style a model backend uses for ``choose_action``.
        self.style: ActionStyle = style
        self.shows: Shows = shows
        self.stats = PolicyStats()
        self.memory = AgentMemory((1, 1))
        self.explorer = FrontierExplorer()  # for steps with no valid answer
        self.history: list[HistoryItem] = []
        self.task: Task | None = None
        self._fell_back = False

    def reset(self, task: Task) -> None:
        self.task = task
        self.stats = PolicyStats()
        self.memory = AgentMemory(task.shape)
        self.explorer.reset(task.seed)
        self.history = []
        self._fell_back = False

    def act(self, obs: Observation) -> Action | None:
        assert self.task is not None, "call reset() before act()"
        self.memory.update(obs)
        self.stats.llm_calls += 1
        self._fell_back = False
        try:
            choice = self.reasoner.choose_action(
                self.question(obs), self.task.goal, self.history[-self.history_size:],
                style=self.style, view=self.task.view,
            )
        except ReasonerError as exc:
            self.stats.failed(exc)
            self.stats.fallback_steps += 1
            self._fell_back = True
            return self.explorer.step(self.memory)
        self.history.append(HistoryItem(position=self.memory.position, action=choice.action,
                                        reasoning=choice.reasoning))
        return choice.action

    def question(self, obs: Observation) -> Snapshot:
        """What the reasoner is shown: everything seen so far, or what is in view now."""
        if self.shows == "memory":
            return self.memory.snapshot()
        assert self.task is not None
        current = AgentMemory(self.task.shape)
        current.update(obs)
        return current.snapshot()

    def belief_view(self) -> BeliefView | None:
        """No belief; the subgoal is the frontier a step without a valid answer headed for
        (that step only)."""
        return BeliefView(kind="none", subgoal=self.explorer.target if self._fell_back
                          else None)


@POLICIES.register("llm-only", config=HistoryConfig, needs=("reasoner",),
                   summary="the paper's LLM Only: the reasoner picks every action from the "
                           "seen grids and the last steps")
def _make_llm_only(setup: PolicySetup, config: HistoryConfig) -> ActionAskingPolicy:
    assert setup.reasoner is not None
    return ActionAskingPolicy(setup.reasoner, history=10 if config.history is None
                              else config.history)


@POLICIES.register("navgpt", config=HistoryConfig, needs=("reasoner",),
                   summary="NavGPT-style: the reasoner picks every action from the current "
                           "view in words and a bounded history; no map")
def _make_navgpt(setup: PolicySetup, config: HistoryConfig) -> ActionAskingPolicy:
    assert setup.reasoner is not None
    return ActionAskingPolicy(setup.reasoner, history=50 if config.history is None
                              else config.history, style="navgpt", shows="view")
