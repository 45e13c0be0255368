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

from signnav.agent.memory import AgentMemory, Snapshot
from signnav.errors import ConfigError
from signnav.policies.base import PolicySetup, method_options, register_reasoning_policy
from signnav.policies.llm_only import HistoryConfig, LLMOnlyPolicy, history_options
from signnav.reasoning.base import ActionStyle, Reasoner
from signnav.world.env import Observation

__all__ = ["NavGPTPolicy"]


class NavGPTPolicy(LLMOnlyPolicy):
    """Observation text + bounded history in, reasoning + action out, every step."""

    style: ActionStyle = "navgpt"

    def __init__(self, reasoner: Reasoner, *, history: int = 50) -> None:
        super().__init__(reasoner, history=history)

    def question(self, obs: Observation) -> Snapshot:
        """What is in view now, and nothing else."""
        assert self.task is not None
        current = AgentMemory(self.task.shape)
        current.update(obs)
        return current.snapshot()


@register_reasoning_policy("navgpt")
def _make_navgpt(setup: PolicySetup) -> NavGPTPolicy:
    if setup.reasoner is None:
        raise ConfigError("'navgpt' needs a reasoner")
    return NavGPTPolicy(setup.reasoner, **history_options(setup, "navgpt"))


method_options("navgpt", HistoryConfig)
