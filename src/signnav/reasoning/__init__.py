"""The reasoning layer: where the goal probably is, which way to move, which room is meant.

Backends (see :data:`REASONERS`): ``rules`` (embedded, offline, the default),
``openai`` (any OpenAI-compatible chat-completions server), ``llamacpp`` (a local
GGUF model in-process; the optional ``llama`` extra) and ``simulated`` (a measuring
device of known accuracy that reads the true map; never a default). Each registers
itself when imported here; none imports its SDK until used.
"""

from signnav.reasoning import (  # noqa: F401  (register the backends)
    llamacpp,
    openai_compat,
    rules,
    simulated,
)
from signnav.reasoning.base import (
    REASONERS,
    REGIONS,
    ActionChoice,
    ActionStyle,
    EvidenceKind,
    GroundTruthReasoner,
    HistoryItem,
    Reasoner,
    Region,
    RegionPrediction,
    SignReading,
    Usage,
    make_reasoner,
    users_reasoner,
)
from signnav.reasoning.describe import describe_observation, summarize_history
from signnav.reasoning.rules import RulesReasoner
from signnav.text.goals import extract_goal

__all__ = [
    "REASONERS",
    "REGIONS",
    "ActionChoice",
    "ActionStyle",
    "EvidenceKind",
    "GroundTruthReasoner",
    "HistoryItem",
    "Reasoner",
    "Region",
    "RegionPrediction",
    "RulesReasoner",
    "SignReading",
    "Usage",
    "describe_observation",
    "extract_goal",
    "make_reasoner",
    "summarize_history",
    "users_reasoner",
]
