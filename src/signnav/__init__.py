"""signnav: semantic robot navigation that reads room numbers and signs.

The public API is what ``__all__`` lists; everything else is private. Importing ``signnav``
loads only its errors: each public name loads its module on first use, and the gymnasium
ids of the built-in environments are registered by importing ``signnav.buildings``.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from signnav.agent.memory import AgentMemory, Snapshot
    from signnav.evaluation.metrics import Aggregate, EpisodeRecord, aggregate, spl
    from signnav.evaluation.runner import run_episode
    from signnav.policies import POLICIES, Policy, PolicySetup, Task, make_policy
    from signnav.registry import Registry
    from signnav.text.rooms import room_matches
    from signnav.world.cells import Action, CellKind
    from signnav.world.env import NavEnv
    from signnav.world.episodes import Episode, EpisodeSet, load_episodes, save_episodes
    from signnav.world.grid import GridMap, Label, MapDefaults
    from signnav.world.mapfile import dumps_map, load_map, loads_map, save_map

from signnav.errors import (
    ConfigError,
    EpisodeFormatError,
    GoalError,
    MapFormatError,
    ReasonerError,
    SignnavError,
    UnknownNameError,
)

__version__ = "0.1.0"

# The public names load their module on first use, so that importing one part (a map,
# an env) does not load every policy and reasoning backend.
_LAZY: dict[str, str] = {
    **dict.fromkeys(["AgentMemory", "Snapshot"], "signnav.agent.memory"),
    **dict.fromkeys(["Aggregate", "EpisodeRecord", "aggregate", "spl"],
                    "signnav.evaluation.metrics"),
    "run_episode": "signnav.evaluation.runner",
    **dict.fromkeys(["POLICIES", "Policy", "PolicySetup", "Task", "make_policy"],
                    "signnav.policies"),
    "Registry": "signnav.registry",
    "room_matches": "signnav.text.rooms",
    **dict.fromkeys(["Action", "CellKind"], "signnav.world.cells"),
    "NavEnv": "signnav.world.env",
    **dict.fromkeys(["Episode", "EpisodeSet", "load_episodes", "save_episodes"],
                    "signnav.world.episodes"),
    **dict.fromkeys(["GridMap", "Label", "MapDefaults"], "signnav.world.grid"),
    **dict.fromkeys(["dumps_map", "load_map", "loads_map", "save_map"],
                    "signnav.world.mapfile"),
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'signnav' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


__all__ = [
    "POLICIES",
    "Action",
    "AgentMemory",
    "Aggregate",
    "CellKind",
    "ConfigError",
    "Episode",
    "EpisodeFormatError",
    "EpisodeRecord",
    "EpisodeSet",
    "GoalError",
    "GridMap",
    "Label",
    "MapDefaults",
    "MapFormatError",
    "NavEnv",
    "Policy",
    "PolicySetup",
    "ReasonerError",
    "Registry",
    "SignnavError",
    "Snapshot",
    "Task",
    "UnknownNameError",
    "__version__",
    "aggregate",
    "dumps_map",
    "load_episodes",
    "load_map",
    "loads_map",
    "make_policy",
    "room_matches",
    "run_episode",
    "save_episodes",
    "save_map",
    "spl",
]
