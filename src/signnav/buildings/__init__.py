"""Buildings: the generator, its checks, the seven built-in environments and their ids.

Importing this package registers the built-in environments' gymnasium ids
(``signnav/SmallHShape-v0``, ...; :mod:`signnav.buildings.registration`), so
``gymnasium.make`` finds them, and ``gymnasium.register_envs(signnav.buildings)`` reads
as gymnasium 1.x asks. No map is loaded until an environment is made, and the names
below load their module on first use: importing the catalog does not load the
generator.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from signnav.buildings.registration import register_envs

if TYPE_CHECKING:
    from signnav.buildings.catalog import (
        ENV_NAMES,
        EnvInfo,
        env_info,
        list_envs,
        load_env,
        load_env_episodes,
        make_env,
        resolve_map,
    )
    from signnav.buildings.checks import check_building, check_reachable, check_signs
    from signnav.buildings.generate import Building, generate
    from signnav.buildings.recipe import Recipe, load_recipe

_LAZY: dict[str, str] = {
    **dict.fromkeys(["ENV_NAMES", "EnvInfo", "env_info", "list_envs", "load_env",
                     "load_env_episodes", "make_env", "resolve_map"],
                    "signnav.buildings.catalog"),
    **dict.fromkeys(["check_building", "check_reachable", "check_signs"],
                    "signnav.buildings.checks"),
    **dict.fromkeys(["Building", "generate"], "signnav.buildings.generate"),
    **dict.fromkeys(["Recipe", "load_recipe"], "signnav.buildings.recipe"),
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'signnav.buildings' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


register_envs()

__all__ = [
    "ENV_NAMES",
    "Building",
    "EnvInfo",
    "Recipe",
    "check_building",
    "check_reachable",
    "check_signs",
    "env_info",
    "generate",
    "list_envs",
    "load_env",
    "load_env_episodes",
    "load_recipe",
    "make_env",
    "register_envs",
    "resolve_map",
]
