"""Navigation methods behind one interface, each registered once in :data:`POLICIES`.

A method is a small class over the parts of :mod:`signnav.policies.parts` (the pilot with
its endgame, a frontier explorer, a question schedule) and, for signnav's own method, the
belief of :mod:`signnav.policies.belief`. docs/extending.md shows how to add one.
"""

from signnav.policies import (  # noqa: F401  (register the built-ins)
    confidence,
    frontier,
    llm_only,
    oracle,
    signnav_method,
)
from signnav.policies.base import (
    DEFAULT_METHOD,
    POLICIES,
    BeliefView,
    Believes,
    Policy,
    PolicySetup,
    PolicyStats,
    Task,
    build_policy,
    make_policy,
    method_spec,
    needs_reasoner,
)

__all__ = ["DEFAULT_METHOD", "POLICIES", "BeliefView", "Believes", "Policy", "PolicySetup",
           "PolicyStats", "Task", "build_policy", "make_policy", "method_spec", "needs_reasoner"]
