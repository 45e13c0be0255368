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

__all__ = ["POLICIES", "BeliefView", "Believes", "MemoryPolicy", "Policy", "PolicySetup",
           "PolicyStats", "Task", "make_policy"]
