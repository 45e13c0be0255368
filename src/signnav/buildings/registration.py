"""Gymnasium ids for the built-in environments: ``signnav/<Name>-v0``.

Registration is cheap: the entry point is a string, so no map is loaded until
``gymnasium.make`` is called.
"""

from __future__ import annotations

import gymnasium

from signnav.buildings.catalog import ENV_NAMES

__all__ = ["ENV_IDS", "env_id", "register_envs"]


def env_id(name: str) -> str:
    """``small-h-shape`` -> ``signnav/SmallHShape-v0``."""
    return "signnav/" + "".join(part.capitalize() for part in name.split("-")) + "-v0"


ENV_IDS: dict[str, str] = {env_id(n): n for n in ENV_NAMES}


def register_envs() -> None:
    """Register every built-in environment with Gymnasium (idempotent)."""
    for gid, name in ENV_IDS.items():
        if gid in gymnasium.registry:
            continue
        gymnasium.register(id=gid, entry_point="signnav.buildings.catalog:make_env",
                           kwargs={"name": name})
