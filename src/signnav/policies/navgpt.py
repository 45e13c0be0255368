"""``navgpt``: the NavGPT-style baseline of the paper (Zhou et al., AAAI 2024).

NavGPT treats navigation as text reasoning: at each step the current observation is
turned into words, the model sees it with the instruction and a bounded summary of its
past steps, and answers with a reasoning trace and the next action. It keeps no map:
the snapshot it is asked about holds only the current observation (the paper's point
is that its summariser loses the numbering patterns a map would keep). A step whose
answer is invalid (after the backend's retries) is taken by frontier exploration, over
the agent's own memory, and counted.
"""

from __future__ import annotations

from signnav.agent.memory import AgentMemory
from signnav.errors import ConfigError, ReasonerError
from signnav.policies.base import PolicySetup, Task, register_reasoning_policy
from signnav.policies.frontier import FrontierPolicy
from signnav.reasoning.base import HistoryItem, Reasoner
from signnav.world.cells import Action
from signnav.world.env import Observation

__all__ = ["NavGPTPolicy"]


class NavGPTPolicy(FrontierPolicy):
    """Observation text + bounded history in, reasoning + action out, every step."""

    def __init__(self, reasoner: Reasoner, *, history: int = 50) -> None:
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
        current = AgentMemory(self.task.shape)  # what is in view now, and nothing else
        current.update(obs)
        self.stats.llm_calls += 1
        try:
            choice = self.reasoner.choose_action(
                current.snapshot(), self.task.goal, self.history[-self.history_size:],
                style="navgpt", view=self.task.view,
            )
        except ReasonerError:
            self.stats.llm_failures += 1
            self.stats.fallback_steps += 1
            return self.explore(obs)
        self.history.append(HistoryItem(position=self.memory.position, action=choice.action,
                                        reasoning=choice.reasoning))
        return choice.action


@register_reasoning_policy("navgpt")
def _make_navgpt(setup: PolicySetup) -> NavGPTPolicy:
    if setup.reasoner is None:
        raise ConfigError("'navgpt' needs a reasoner")
    unknown = set(setup.options) - {"history"}
    if unknown:
        raise ConfigError(f"unknown option(s) for 'navgpt': {sorted(unknown)}; valid: ['history']")
    return NavGPTPolicy(setup.reasoner, **{k: int(v) for k, v in setup.options.items()})
