"""The seven built-in environments of the paper, shipped as map + episodes files.

Files live in ``signnav/data/envs/``: ``<name>.map.yaml`` (``signnav-map/1``),
``<name>.episodes.yaml`` (``signnav-episodes/1``) and ``recipes/<name>.yaml`` (the
recipe and seed they were generated from; ``python -m signnav.buildings rebuild``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml

from signnav.errors import MapFormatError, UnknownNameError
from signnav.registry import closest
from signnav.world.env import NavEnv
from signnav.world.episodes import EpisodeSet, load_episodes
from signnav.world.files import read_text
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import loads_building, loads_map
from signnav.world.yamlio import safe_load

__all__ = [
    "ENV_NAMES",
    "EnvInfo",
    "data_dir",
    "env_info",
    "list_envs",
    "load_env",
    "load_env_episodes",
    "make_env",
    "resolve_building",
    "resolve_map",
]

ENV_NAMES: tuple[str, ...] = (
    "small-h-shape",
    "small-hallways",
    "small-plaza",
    "large-h-shape",
    "large-l-shape",
    "large-offices",
    "noisy-polycam",
)

#: The paper's groups of environments (Table I).
Group = Literal["small", "large", "noisy"]


@dataclass(frozen=True)
class EnvInfo:
    """What ``signnav envs`` lists about a built-in environment."""

    name: str
    group: Group
    rows: int
    cols: int
    rooms: int
    signs: int
    view: int
    horizon: int
    title: str


def data_dir() -> Path:
    """The folder holding the shipped environment files."""
    return Path(str(resources.files("signnav") / "data" / "envs"))


def _check_name(name: str) -> str:
    if name not in ENV_NAMES:
        near = ", ".join(closest(name, list(ENV_NAMES)))
        raise UnknownNameError(f"unknown environment {name!r} (did you mean {near}?); "
                               f"choose one of: {', '.join(ENV_NAMES)}")
    return name


@cache
def load_env(name: str) -> GridMap:
    """The built-in map ``name`` (cached; maps are immutable)."""
    path = data_dir() / f"{_check_name(name)}.map.yaml"
    return loads_map(path.read_text(encoding="utf-8"), source=str(path))


def load_env_episodes(name: str) -> EpisodeSet:
    """The 10 fixed episodes of the built-in environment ``name``."""
    return load_episodes(data_dir() / f"{_check_name(name)}.episodes.yaml")


def env_info(name: str) -> EnvInfo:
    m = load_env(name)
    group: Group = m.meta.get("group", "large")
    return EnvInfo(name=name, group=group, rows=m.shape[0], cols=m.shape[1],
                   rooms=len(m.rooms), signs=len(m.signs), view=m.defaults.view or 3,
                   horizon=m.defaults.horizon or 0, title=str(m.meta.get("title", name)))


def list_envs() -> list[EnvInfo]:
    return [env_info(n) for n in ENV_NAMES]


def _is_nav2_yaml(path: Path) -> bool:
    if path.suffix not in (".yaml", ".yml"):
        return False
    try:
        data = safe_load(read_text(path, "map file", MapFormatError))
    except (MapFormatError, yaml.YAMLError):
        return False  # read as a signnav-map/1 file, whose reader says what is wrong
    return isinstance(data, dict) and "image" in data and "resolution" in data


def resolve_map(name_or_path: str) -> tuple[str, GridMap]:
    """A built-in environment name, a ``signnav-map/1`` file or a nav2 ``map.yaml``
    -> (display name, map)."""
    name, found = resolve_building(name_or_path)
    if isinstance(found, MultiLevelMap):
        raise MapFormatError(f"{name_or_path}: the map has {len(found.levels)} levels; this "
                             "command takes a map of one floor")
    return name, found


def resolve_building(name_or_path: str) -> tuple[str, GridMap | MultiLevelMap]:
    """:func:`resolve_map`, and a ``signnav-map/1`` file of levels too."""
    if name_or_path in ENV_NAMES:
        return name_or_path, load_env(name_or_path)
    path = Path(name_or_path)
    if not os.path.lexists(path):  # (a symlink loop exists, and its reader says so)
        near = ", ".join(closest(name_or_path, list(ENV_NAMES)))
        raise UnknownNameError(f"{name_or_path!r} is neither a built-in environment "
                               f"(closest: {near}) nor an existing map file")
    if _is_nav2_yaml(path):
        from signnav.world.nav2 import load_nav2

        m = load_nav2(path)
        return m.name, m
    b = loads_building(read_text(path, "map file", MapFormatError), source=str(path))
    return b.name, b


def make_env(name: str, **kwargs: Any) -> NavEnv:
    """The Gymnasium entry point: a :class:`NavEnv` on the built-in map ``name``."""
    return NavEnv(load_env(name), **kwargs)
