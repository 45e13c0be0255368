"""Gymnasium ids for the built-in environments: ``signnav/<Name>-v0``.

Registration is cheap: the entry point is a string, so no map is loaded until
``gymnasium.make`` is called. The buildings of the multi-floor suite are registered too
(``signnav/MfHLift-v0``, ...): their names are the suite folder's map files, listed, not
read.
"""

from __future__ import annotations

import os
from importlib import resources
from typing import Any

import gymnasium

from signnav.buildings.catalog import ENV_NAMES

__all__ = ["ENV_IDS", "MULTIFLOOR_IDS", "env_id", "make_multifloor_env", "register_envs"]


def env_id(name: str) -> str:
    """``small-h-shape`` -> ``signnav/SmallHShape-v0``."""
    return "signnav/" + "".join(part.capitalize() for part in name.split("-")) + "-v0"


ENV_IDS: dict[str, str] = {env_id(n): n for n in ENV_NAMES}


def _multifloor_names() -> list[str]:
    folder = str(resources.files("signnav") / "data" / "multifloor")
    try:
        files = os.listdir(folder)
    except OSError:
        return []
    return sorted(f.removesuffix(".map.yaml") for f in files if f.endswith(".map.yaml"))


#: The buildings of the multi-floor suite (``signnav bench --suite multifloor``).
MULTIFLOOR_IDS: dict[str, str] = {env_id(n): n for n in _multifloor_names()}


def make_multifloor_env(name: str, **kwargs: Any) -> Any:
    """The Gymnasium entry point of a building of the multi-floor suite."""
    from signnav.buildings.multifloor import multifloor_dir
    from signnav.world.env import NavEnv
    from signnav.world.mapfile import load_building

    return NavEnv(load_building(multifloor_dir() / f"{name}.map.yaml"), **kwargs)


def register_envs() -> None:
    """Register every built-in environment with Gymnasium (idempotent)."""
    for gid, name in ENV_IDS.items():
        if gid in gymnasium.registry:
            continue
        gymnasium.register(id=gid, entry_point="signnav.buildings.catalog:make_env",
                           kwargs={"name": name})
    for gid, name in MULTIFLOOR_IDS.items():
        if gid in gymnasium.registry:
            continue
        gymnasium.register(id=gid, entry_point="signnav.buildings.registration:"
                           "make_multifloor_env", kwargs={"name": name})
