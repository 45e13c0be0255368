"""Job planning: one fixed order, and shards that partition it."""

from __future__ import annotations

import pytest

from signnav.errors import ConfigError
from signnav.evaluation.suite import (
    EnvSpec,
    env_title,
    make_jobs,
    parse_shard,
    resolve_env,
    shard_jobs,
    suite_envs,
)


def test_jobs_are_ordered_by_env_then_method_then_episode(buildings: list[EnvSpec]) -> None:
    jobs = make_jobs(buildings, ["oracle", "frontier"])
    assert [j.key for j in jobs[:5]] == [("tiny-a", "oracle", i) for i in range(4)] + [
        ("tiny-a", "frontier", 0)]
    assert len(jobs) == (4 + 3 + 4) * 2
    assert jobs[-1].key == ("wide-c", "frontier", 3)


def test_episodes_caps_each_environment(buildings: list[EnvSpec]) -> None:
    jobs = make_jobs(buildings, ["frontier"], episodes=3)
    assert len(jobs) == 3 + 3 + 3
    with pytest.raises(ConfigError, match="at least 1"):
        make_jobs(buildings, ["frontier"], episodes=0)


@pytest.mark.parametrize("count", [1, 2, 3, 5, 40])
def test_shards_partition_the_jobs(buildings: list[EnvSpec], count: int) -> None:
    jobs = make_jobs(buildings, ["frontier", "oracle"])
    shards = [shard_jobs(jobs, i, count) for i in range(1, count + 1)]
    keys = [j.key for s in shards for j in s]
    assert sorted(keys) == sorted(j.key for j in jobs) and len(set(keys)) == len(keys)
    assert shard_jobs(jobs, 1, count) == shard_jobs(list(jobs), 1, count)


def test_parse_shard() -> None:
    assert parse_shard("2/4") == (2, 4)
    for bad in ["0/4", "5/4", "1/0", "x", "1/2/3", "a/b"]:
        with pytest.raises(ConfigError, match="--shard"):
            parse_shard(bad)


def test_duplicates_are_refused(buildings: list[EnvSpec]) -> None:
    with pytest.raises(ConfigError, match="given twice"):
        make_jobs([buildings[0], buildings[0]], ["frontier"])
    with pytest.raises(ConfigError, match="given twice"):
        make_jobs(buildings, ["frontier", "frontier"])


def test_titles() -> None:
    assert env_title("large-l-shape", "large") == "L-Shape"
    assert env_title("noisy-polycam", "noisy") == "Polycam"
    assert env_title("my-map", "other") == "My-Map"


def test_map_file_needs_its_episodes(tmp_path: object, buildings: list[EnvSpec]) -> None:
    spec = buildings[0]
    assert spec.map_path is not None
    assert resolve_env(spec.map_path).episodes_path == spec.episodes_path
    assert resolve_env(spec.map_path).group == "small"  # the map's meta: {group: small}
    assert resolve_env(str(buildings[1].map_path)).group == "other"  # no meta group
    from pathlib import Path

    lone = Path(spec.map_path).with_name("lone.yaml")
    lone.write_text(Path(spec.map_path).read_text())
    with pytest.raises(ConfigError, match=r"lone\.episodes\.yaml"):
        resolve_env(str(lone))


def test_suite_paper_is_the_catalog(fake_catalog: list[str]) -> None:
    envs = suite_envs("paper")
    assert [e.name for e in envs] == fake_catalog
    assert [e.group for e in envs] == ["small", "noisy"]
    with pytest.raises(ConfigError, match="unknown suite 'nope'; choose one of: paper"):
        suite_envs("nope")
    with pytest.raises(ConfigError, match="unknown environment 'nope'; choose one of: small-x"):
        resolve_env("nope")
