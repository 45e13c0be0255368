"""What a benchmark runs: environments, methods, episodes, as an ordered list of jobs.

A job is one (environment, method, episode). Jobs are ordered by environment, then
method (both in the order given), then episode, so a shard (``--shard I/N``: every N-th
job, starting at the I-th) is the same set whatever machine computes it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from signnav.errors import ConfigError
from signnav.world.episodes import EpisodeSet, load_episodes
from signnav.world.grid import GridMap
from signnav.world.mapfile import load_map

__all__ = [
    "GROUPS",
    "GROUP_TITLES",
    "SUITES",
    "EnvSpec",
    "Job",
    "JobKey",
    "builtin_env",
    "env_title",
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
SUITES = ("paper", "generalisation")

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
    if not mp.is_file():
        raise ConfigError(f"{mp}: no such map file")
    if episodes_path is None:
        stem = mp.name.removesuffix(mp.suffix)
        for suffix in (".episodes.yaml", ".episodes.yml", ".episodes.jsonl"):
            candidate = mp.with_name(stem + suffix)
            if candidate.is_file():
                episodes_path = candidate
                break
        else:
            raise ConfigError(f"{mp}: benchmarking a map file needs its episodes beside it, "
                              f"as {stem}.episodes.yaml")
    ep = Path(episodes_path)
    if not ep.is_file():
        raise ConfigError(f"{ep}: no such episodes file")
    if group is None:
        declared = load_map(mp).meta.get("group")
        group = declared if isinstance(declared, str) and declared in GROUPS else "other"
    if group not in GROUPS:
        raise ConfigError(f"group must be one of {', '.join(GROUPS)}, got {group!r}")
    name = name or mp.name.removesuffix(mp.suffix)
    return EnvSpec(name=name, group=group, title=env_title(name, group),
                   map_path=str(mp.resolve()), episodes_path=str(ep.resolve()))


def resolve_env(text: str) -> EnvSpec:
    """``--env`` value: a built-in environment name, or a map file (episodes beside it)."""
    path = Path(text)
    if path.suffix in (".yaml", ".yml") and path.exists():
        return file_env(path)
    try:
        from signnav.buildings.catalog import ENV_NAMES
    except ImportError:  # the catalog is not installed
        raise ConfigError(f"unknown environment {text!r} (no built-in catalog; "
                          "give a map file with its .episodes.yaml beside it)") from None
    if text not in ENV_NAMES:
        valid = ", ".join(ENV_NAMES)
        raise ConfigError(f"unknown environment {text!r}; choose one of: {valid} "
                          "(or give a map file)")
    return builtin_env(text)


def suite_envs(suite: str, split: str | None = None) -> list[EnvSpec]:
    """The environments of a named suite: ``paper`` (the paper's seven), or
    ``generalisation`` (its ``tune`` or ``test`` split, or both; group = family)."""
    if suite not in SUITES:
        raise ConfigError(f"unknown suite {suite!r}; choose one of: {', '.join(SUITES)}")
    if split is not None and suite != "generalisation":
        raise ConfigError("--split needs --suite generalisation")
    if suite == "paper":
        from signnav.buildings.catalog import ENV_NAMES

        return [builtin_env(name) for name in ENV_NAMES]
    from signnav.buildings.generalisation import SPLITS, entries, suite_dir

    if split is not None and split not in SPLITS:
        raise ConfigError(f"--split must be one of {', '.join(SPLITS)}, got {split!r}")
    root = suite_dir()
    return [EnvSpec(name=e.name, group=e.family, title=env_title(e.name, e.family),
                    map_path=str(root / f"{e.name}.map.yaml"),
                    episodes_path=str(root / f"{e.name}.episodes.yaml"))
            for e in entries() if split is None or e.split == split]


@lru_cache(maxsize=32)
def load_spec(spec: EnvSpec) -> tuple[GridMap, EpisodeSet]:
    """The map and episodes of ``spec``, loaded once per process."""
    if spec.map_path is None:
        from signnav.buildings.catalog import load_env, load_env_episodes

        return load_env(spec.name), load_env_episodes(spec.name)
    assert spec.episodes_path is not None
    return load_map(spec.map_path), load_episodes(spec.episodes_path)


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
