"""What a benchmark runs: environments, methods, episodes, as an ordered list of jobs.

A job is one (environment, method, episode). Jobs are ordered by environment, then
method (both in the order given), then episode, so a shard (``--shard I/N``: every N-th
job, starting at the I-th) is the same set whatever machine computes it.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from signnav.errors import ConfigError, EpisodeFormatError, GoalError
from signnav.world.episodes import EpisodeSet, load_episodes
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import dumps_building, load_building

__all__ = [
    "GROUPS",
    "GROUP_TITLES",
    "SPLIT_SUITES",
    "SUITES",
    "EnvSpec",
    "Job",
    "JobKey",
    "builtin_env",
    "check_episodes",
    "env_title",
    "episode_fingerprints",
    "file_env",
    "group_order",
    "group_title",
    "load_spec",
    "make_jobs",
    "parse_shard",
    "resolve_env",
    "shard_jobs",
    "suite_envs",
]

GROUPS = ("small", "large", "noisy", "other")
GROUP_TITLES = {"small": "Small", "large": "Large", "noisy": "Noisy", "other": "Other"}
# The suites ``--suite`` knows; each is a tuple of built-in environment names (resolved
# lazily, so the catalog is only imported when a suite is asked for).
SUITES = ("paper", "generalisation", "real", "multifloor")
#: The suites split once into ``tune`` and ``test`` halves (``--split``).
SPLIT_SUITES = ("generalisation", "multifloor")

JobKey = tuple[str, str, int]  # (env, method, episode)


@dataclass(frozen=True, slots=True, kw_only=True)
class EnvSpec:
    """An environment a benchmark runs on, as something a worker process can load.

    ``map_path``/``episodes_path`` are ``None`` for a built-in environment (the catalog
    loads it by ``name``); otherwise they name a ``signnav-map/1`` file and its
    ``signnav-episodes/1`` file.
    """

    name: str
    group: str = "other"
    title: str = ""
    map_path: str | None = None
    episodes_path: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "group": self.group, "title": self.title or self.name,
                "map_path": self.map_path, "episodes_path": self.episodes_path}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> EnvSpec:
        return cls(name=str(d["name"]), group=str(d.get("group", "other")),
                   title=str(d.get("title") or d["name"]), map_path=d.get("map_path"),
                   episodes_path=d.get("episodes_path"))


@dataclass(frozen=True, slots=True)
class Job:
    """One episode of one method on one environment."""

    env: EnvSpec
    method: str
    episode: int

    @property
    def key(self) -> JobKey:
        return (self.env.name, self.method, self.episode)


def group_order(envs: list[EnvSpec]) -> list[str]:
    """The groups of ``envs``: the built-in ones in :data:`GROUPS` order, then any other
    (a generalisation family) in the order its first environment comes."""
    seen = [e.group for e in envs]
    known = [g for g in GROUPS if g in seen]
    return known + list(dict.fromkeys(g for g in seen if g not in GROUPS))


def group_title(group: str) -> str:
    """``large`` -> ``Large``; ``double-loaded`` -> ``Double-loaded``."""
    return GROUP_TITLES.get(group) or group[:1].upper() + group[1:]


def env_title(name: str, group: str) -> str:
    """The table label of an environment: ``large-l-shape`` -> ``L-Shape``."""
    stem = name.removeprefix(group + "-") if group != "other" else name
    return "-".join(part[:1].upper() + part[1:] for part in stem.split("-"))


def builtin_env(name: str) -> EnvSpec:
    """The spec of a built-in environment of :mod:`signnav.buildings.catalog`."""
    from signnav.buildings.catalog import env_info

    group = str(env_info(name).group)
    if group not in GROUPS:
        group = "other"
    return EnvSpec(name=name, group=group, title=env_title(name, group))


def file_env(map_path: str | Path, episodes_path: str | Path | None = None, *,
             name: str | None = None, group: str | None = None) -> EnvSpec:
    """The spec of a map file and its episodes file.

    Without ``episodes_path`` the episodes are looked up beside the map as
    ``<stem>.episodes.yaml`` (or ``.jsonl``). Without ``group`` the map's
    ``meta: {group: ...}`` names it (``small``, ``large`` or ``noisy``), else ``other``.
    """
    mp = Path(map_path)
    # A path that is there but no file (a FIFO, a symlink loop) is left to the reader,
    # whose one line says what it is.
    if not os.path.lexists(mp):
        raise ConfigError(f"{mp}: no such map file")
    if episodes_path is None:
        stem = mp.name.removesuffix(mp.suffix)
        # NAME.yaml or NAME.map.yaml (as the shipped buildings are named) -> NAME.episodes.*
        stems = [stem] + ([stem.removesuffix(".map")] if stem.endswith(".map") else [])
        found = [mp.with_name(s + suffix) for s in stems
                 for suffix in (".episodes.yaml", ".episodes.yml", ".episodes.jsonl")
                 if os.path.lexists(mp.with_name(s + suffix))]
        if found:
            episodes_path = found[0]
        else:
            raise ConfigError(f"{mp}: benchmarking a map file needs its episodes beside it, "
                              f"as {stem}.episodes.yaml")
    ep = Path(episodes_path)
    if not os.path.lexists(ep):
        raise ConfigError(f"{ep}: no such episodes file")
    if group is None:
        declared = load_building(mp).meta.get("group")
        group = declared if isinstance(declared, str) and declared in GROUPS else "other"
    if group not in GROUPS:
        raise ConfigError(f"group must be one of {', '.join(GROUPS)}, got {group!r}")
    name = name or mp.name.removesuffix(mp.suffix)
    return EnvSpec(name=name, group=group, title=env_title(name, group),
                   map_path=os.path.realpath(mp), episodes_path=os.path.realpath(ep))


def resolve_env(text: str) -> EnvSpec:
    """``--env`` value: a built-in environment name, or a map file (episodes beside it)."""
    path = Path(text)
    if path.suffix in (".yaml", ".yml") and os.path.lexists(path):
        return file_env(path)
    try:
        from signnav.buildings.catalog import ENV_NAMES
    except ImportError:  # the catalog is not installed
        raise ConfigError(f"unknown environment {text!r} (no built-in catalog; "
                          "give a map file with its .episodes.yaml beside it)") from None
    if text in ENV_NAMES:
        return builtin_env(text)
    from signnav.buildings.generalisation import entries

    found = [e for e in entries() if e.name == text]
    if found:
        return _generalisation_env(found[0].name, found[0].family)
    valid = ", ".join(ENV_NAMES)
    raise ConfigError(f"unknown environment {text!r}; choose one of: {valid} (or a building "
                      "of the generalisation suite, or a map file)")


def _generalisation_env(name: str, family: str, root: Path | None = None) -> EnvSpec:
    from signnav.buildings.generalisation import suite_dir

    root = root or suite_dir()
    return EnvSpec(name=name, group=family, title=env_title(name, family),
                   map_path=str(root / f"{name}.map.yaml"),
                   episodes_path=str(root / f"{name}.episodes.yaml"))


def suite_envs(suite: str, split: str | None = None) -> list[EnvSpec]:
    """The environments of a named suite: ``paper`` (the paper's seven),
    ``generalisation`` (its ``tune`` or ``test`` split, or both; group = family), or
    ``real`` (real SLAM maps annotated with fixed options)."""
    if suite not in SUITES:
        raise ConfigError(f"unknown suite {suite!r}; choose one of: {', '.join(SUITES)}")
    if split is not None and suite not in SPLIT_SUITES:
        raise ConfigError(f"--split needs --suite {' or '.join(SPLIT_SUITES)}")
    if suite == "paper":
        from signnav.buildings.catalog import ENV_NAMES

        return [builtin_env(name) for name in ENV_NAMES]
    if suite == "real":
        from signnav.buildings.real import real_dir, real_entries

        return [_generalisation_env(e.name, e.family, real_dir()) for e in real_entries()]
    from signnav.buildings.generalisation import SPLITS, entries, suite_dir

    if split is not None and split not in SPLITS:
        raise ConfigError(f"--split must be one of {', '.join(SPLITS)}, got {split!r}")
    root = suite_dir()
    if suite == "multifloor":
        from signnav.buildings.multifloor import multifloor_dir

        root = multifloor_dir()
    return [_generalisation_env(e.name, e.family, root)
            for e in entries(root) if split is None or e.split == split]


@lru_cache(maxsize=32)
def load_spec(spec: EnvSpec) -> tuple[GridMap | MultiLevelMap, EpisodeSet]:
    """The map (one floor, or a building of levels) and episodes of ``spec``, loaded once
    per process and checked together."""
    grid_map: GridMap | MultiLevelMap
    if spec.map_path is None:
        from signnav.buildings.catalog import load_env, load_env_episodes

        grid_map, episodes = load_env(spec.name), load_env_episodes(spec.name)
    else:
        assert spec.episodes_path is not None
        grid_map, episodes = load_building(spec.map_path), load_episodes(spec.episodes_path)
    check_episodes(grid_map, episodes)
    return grid_map, episodes


def check_episodes(grid_map: GridMap | MultiLevelMap, episodes: EpisodeSet) -> None:
    """Every episode fits ``grid_map``: its start is a free cell (of its floor, in a
    building of levels), its command names its goal, and the map has that room. Errors
    name the episodes file and line."""
    from signnav.text.goals import extract_goal

    rows, cols = grid_map.shape
    for i, ep in enumerate(episodes.episodes):
        where = episodes.where(i)
        r, c = ep.start
        floor_map = grid_map
        if isinstance(grid_map, MultiLevelMap):
            level = grid_map.start_level or 0
            if ep.floor is not None:
                found = grid_map.level_of_floor(ep.floor)
                if found is None:
                    raise EpisodeFormatError(
                        f"{where}: floor {ep.floor} is not a floor of {grid_map.name!r} "
                        f"(its floors: {', '.join(str(f) for f in grid_map.floors)})")
                level = found
            floor_map = grid_map.map_of(level)
        elif ep.floor is not None:
            raise EpisodeFormatError(f"{where}: floor {ep.floor}, but {grid_map.name!r} is a "
                                     "map of one floor; remove 'floor'")
        if not (0 <= r < rows and 0 <= c < cols):
            raise EpisodeFormatError(f"{where}: start {list(ep.start)} is outside the "
                                     f"{rows} x {cols} map {grid_map.name!r}")
        if not floor_map.free[r, c]:
            raise EpisodeFormatError(f"{where}: start {list(ep.start)} is not a free cell "
                                     f"of {grid_map.name!r}")
        try:
            named = extract_goal(ep.command)
        except GoalError:
            raise EpisodeFormatError(f"{where}: the command {_clip(ep.command)} names no "
                                     "room id") from None
        goal = ep.goal.strip().upper()
        if goal and named != goal:
            raise EpisodeFormatError(f"{where}: goal {_clip(ep.goal)} but the command "
                                     f"{_clip(ep.command)} names room {_clip(named)}; make "
                                     "them agree")
        if not grid_map.has_room(named):
            raise EpisodeFormatError(f"{where}: map {grid_map.name!r} has no room "
                                     f"{_clip(named)}")


def _clip(text: str, n: int = 60) -> str:
    shown = repr(text)
    return shown if len(shown) <= n else shown[: n - 4] + "...'"


def episode_fingerprints(spec: EnvSpec) -> tuple[str, ...]:
    """A fingerprint of each episode of ``spec`` together with its map, as they are now.

    A benchmark keys its records by it: a record made before the map or the episode was
    edited no longer counts, and the episode is run again.
    """
    grid_map, episodes = load_spec(spec)
    base = hashlib.sha256(dumps_building(grid_map).encode("utf-8"))
    out = []
    for episode in episodes.episodes:
        h = base.copy()
        h.update(json.dumps(episode.to_dict(), sort_keys=True, ensure_ascii=False).encode())
        out.append(h.hexdigest()[:16])
    return tuple(out)


def make_jobs(envs: list[EnvSpec], methods: list[str], episodes: int | None = None) -> list[Job]:
    """Every (env, method, episode), in env order, then method order, then episode.

    ``episodes`` caps the episodes per environment (the first N); ``None`` takes all.
    """
    if episodes is not None and episodes < 1:
        raise ConfigError(f"--episodes must be at least 1, got {episodes}")
    names = [e.name for e in envs]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise ConfigError(f"environment given twice: {', '.join(sorted(dup))}")
    if len(set(methods)) != len(methods):
        raise ConfigError(f"a method is given twice in {','.join(methods)}")
    jobs: list[Job] = []
    for env in envs:
        count = len(load_spec(env)[1])
        if episodes is not None:
            count = min(count, episodes)
        jobs.extend(Job(env, method, i) for method in methods for i in range(count))
    return jobs


def parse_shard(text: str) -> tuple[int, int]:
    """``"I/N"`` (1 <= I <= N) as ``(I, N)``."""
    try:
        left, right = text.split("/")
        index, count = int(left), int(right)
    except ValueError:
        raise ConfigError(f"--shard must be I/N (e.g. 1/4), got {text!r}") from None
    if count < 1 or not 1 <= index <= count:
        raise ConfigError(f"--shard I/N needs 1 <= I <= N, got {text!r}")
    return index, count


def shard_jobs(jobs: list[Job], index: int, count: int) -> list[Job]:
    """Shard ``index`` of ``count`` (1-based): every ``count``-th job from the ``index``-th."""
    return jobs[index - 1 :: count]
