"""The reasoning layer: where the goal probably is, which way to move, which room is meant.

Backends (see :data:`REASONERS`): ``rules`` (embedded, offline, the default),
``openai`` (any OpenAI-compatible chat-completions server) and ``llamacpp`` (a local
GGUF model in-process; the optional ``llama`` extra).
"""

from signnav.reasoning import chat as _chat  # noqa: F401  (registers openai, llamacpp)
from signnav.reasoning.base import (
    REASONERS,
    REGIONS,
    ActionChoice,
    ActionStyle,
    Evidence,
    HistoryItem,
    Reasoner,
    Region,
    RegionPrediction,
    Usage,
    make_reasoner,
)
from signnav.reasoning.describe import describe_observation, summarize_history
from signnav.reasoning.rules import RulesReasoner
from signnav.text.goals import extract_goal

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
    "RulesReasoner",
    "Usage",
    "describe_observation",
    "extract_goal",
    "make_reasoner",
    "summarize_history",
]
