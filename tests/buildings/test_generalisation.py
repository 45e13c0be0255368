"""The generalisation suite: 40+ buildings of new families, a fixed 50/50 split, every
building checked and rebuilt identically from its recorded recipe or annotation."""

from __future__ import annotations

from collections import Counter
from functools import cache

import pytest

from signnav.buildings.catalog import ENV_NAMES
from signnav.buildings.checks import check_building, check_signs
from signnav.buildings.generalisation import SuiteEntry, build_entry, entries, suite_dir
from signnav.evaluation.suite import resolve_env, suite_envs
from signnav.planning.bfs import bfs_distances
from signnav.world.episodes import load_episodes
from signnav.world.grid import GridMap, reach_mask
from signnav.world.mapfile import dumps_map, load_map

ENTRIES = entries()
FAMILIES = {"ring", "double-loaded", "wings", "courtyard", "shapes", "four-digit", "suites",
            "jumps", "sparse-signs", "misleading", "scan-noise", "imported"}


@cache
def shipped(name: str) -> GridMap:
    return load_map(suite_dir() / f"{name}.map.yaml")


def test_at_least_forty_buildings_of_new_families_split_half_and_half() -> None:
    assert len(ENTRIES) >= 40
    names = [e.name for e in ENTRIES]
    assert len(set(names)) == len(names) and not set(names) & set(ENV_NAMES)
    assert {e.family for e in ENTRIES} == FAMILIES
    for family in FAMILIES:
        splits = Counter(e.split for e in ENTRIES if e.family == family)
        assert splits["tune"] == splits["test"] >= 2, family


def test_suite_envs_give_the_splits_grouped_by_family() -> None:
    tune, test, both = (suite_envs("generalisation", s) for s in ("tune", "test", None))
    assert {e.name for e in tune} | {e.name for e in test} == {e.name for e in both}
    assert not {e.name for e in tune} & {e.name for e in test}
    assert {e.group for e in both} == FAMILIES
    spec = resolve_env("ring-compact")
    assert spec.group == "ring" and spec.title == "Compact"


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: e.name)
def test_every_building_is_checked_and_its_episodes_reachable(entry: SuiteEntry) -> None:
    name = entry.name
    m = shipped(name)
    assert m.meta["family"] == entry.family and m.meta["split"] == entry.split
    rows, cols = m.shape
    assert min(rows, cols) >= 40 and rows * cols <= 250 * 140 and max(rows, cols) <= 260
    check_building(m)
    episodes = load_episodes(suite_dir() / f"{name}.episodes.yaml")
    assert len(episodes) == 5
    for ep in episodes:
        reached = bfs_distances(m.free, [ep.start]) >= 0
        assert (reach_mask(m.free, list(m.room_cells(ep.goal))) & reached).any()


def test_misleading_signs_point_wrongly_and_only_where_recorded() -> None:
    stale = [e for e in ENTRIES if e.family == "misleading"]
    for entry in stale:
        m = shipped(entry.name)
        cells = m.meta.get("misleading_signs", [])
        assert cells, entry.name
        assert check_signs(m) == []
        unlisted = GridMap(name=m.name, kinds=m.kinds, labels=m.labels, defaults=m.defaults,
                           meta={k: v for k, v in m.meta.items() if k != "misleading_signs"})
        problems = check_signs(unlisted)
        assert problems and all(any(f"sign at {c}" in p for c in cells) for p in problems)
    others = [e for e in ENTRIES if e.family != "misleading"]
    assert not any(shipped(e.name).meta.get("misleading_signs") for e in others)


@pytest.mark.parametrize("name", ["ring-compact", "atrium-small", "plan-wings"])
def test_a_rebuild_is_identical(name: str) -> None:
    entry = next(e for e in ENTRIES if e.name == name)
    built = build_entry(entry)
    assert dumps_map(built.map) == (suite_dir() / f"{name}.map.yaml").read_text(encoding="utf-8")
    assert built.episodes.episodes == load_episodes(suite_dir() / f"{name}.episodes.yaml").episodes


@pytest.mark.slow
@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: e.name)
def test_every_rebuild_is_identical(entry: SuiteEntry) -> None:
    built = build_entry(entry)
    path = suite_dir() / f"{entry.name}.map.yaml"
    assert dumps_map(built.map) == path.read_text(encoding="utf-8")
