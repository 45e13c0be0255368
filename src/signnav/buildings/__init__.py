"""Buildings: the generator, its checks, the seven built-in environments and their ids."""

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
from signnav.buildings.registration import register_envs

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
