"""``llm-only``: the paper's LLM Only baseline.

The reasoner picks every next action from the goal, the agent's position and the seen
grids; there is no planner, so a move into a wall is a wasted step, as in the paper. A
step whose answer is invalid (after the backend's retries) is taken by frontier
exploration instead, and counted.
"""

from __future__ import annotations

from dataclasses import dataclass

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError, ReasonerError
from signnav.options import build_config
from signnav.policies.base import PolicySetup, Task, method_options, register_reasoning_policy
from signnav.policies.frontier import FrontierPolicy
from signnav.reasoning.base import ActionStyle, HistoryItem, Reasoner
from signnav.world.cells import Action
from signnav.world.env import Observation

__all__ = ["HistoryConfig", "LLMOnlyPolicy"]


@dataclass(frozen=True, slots=True, kw_only=True)
class HistoryConfig:
    """Options of the action-asking baselines.

    Attributes:
        history: Past steps shown to the model each question (``llm-only`` 10,
            ``navgpt`` 50 when not given).
    """

    history: int | None = None

    def __post_init__(self) -> None:
        if self.history is not None and self.history < 0:
            raise ConfigError(f"history must be >= 0, got {self.history}")


class LLMOnlyPolicy(FrontierPolicy):
    """Ask for the next action every step; keep a short history of past steps."""

    #: The prompt style a model backend uses for ``choose_action``.
    style: ActionStyle = "llm_only"

    def __init__(self, reasoner: Reasoner, *, history: int = 10) -> None:
        super().__init__()
        self.reasoner = reasoner
        self.history_size = history
        self.history: list[HistoryItem] = []

    def reset(self, task: Task) -> None:
        super().reset(task)
        self.history = []

    def act(self, obs: Observation) -> Action | None:
        assert self.task is not None, "call reset() before act()"
        self.memory.update(obs)
        self.stats.llm_calls += 1
        try:
            choice = self.reasoner.choose_action(
                self.question(obs), self.task.goal, self.history[-self.history_size:],
                style=self.style, view=self.task.view,
            )
        except ReasonerError as exc:
            self.stats.failed(exc)
            self.stats.fallback_steps += 1
            return self.explore(obs)
        self.history.append(HistoryItem(position=self.memory.position, action=choice.action,
                                        reasoning=choice.reasoning))
        return choice.action

    def question(self, obs: Observation) -> Snapshot:
        """What the reasoner is shown: everything seen so far."""
        return self.memory.snapshot()


def history_options(setup: PolicySetup, name: str) -> dict[str, int]:
    """The ``history`` option of the action-asking baselines, checked."""
    config = build_config(HistoryConfig, setup.options, f"method {name!r}")
    return {} if config.history is None else {"history": config.history}


@register_reasoning_policy("llm-only")
def _make_llm_only(setup: PolicySetup) -> LLMOnlyPolicy:
    if setup.reasoner is None:
        raise ConfigError("'llm-only' needs a reasoner")
    return LLMOnlyPolicy(setup.reasoner, **history_options(setup, "llm-only"))


method_options("llm-only", HistoryConfig)
