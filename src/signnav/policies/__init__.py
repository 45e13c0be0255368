"""Navigation policies behind one interface, in the :data:`POLICIES` registry."""

from signnav.policies import (  # noqa: F401  (register the built-ins)
    confidence,
    frontier,
    llm_only,
    navgpt,
    oracle,
    signnav_method,
)
from signnav.policies.base import (
    DEFAULT_METHOD,
    POLICIES,
    BeliefView,
    Believes,
    MemoryPolicy,
    Policy,
    PolicySetup,
    PolicyStats,
    Task,
    make_policy,
)

__all__ = ["DEFAULT_METHOD", "POLICIES", "BeliefView", "Believes", "MemoryPolicy", "Policy",
           "PolicySetup", "PolicyStats", "Task", "make_policy"]
