"""The multi-floor generator: floors numbered by their conventions, cores, signs, episodes."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.buildings.layouts import LAYOUTS
from signnav.buildings.multifloor import (
    NumberingSpec,
    _blocks,
    directory_text,
    generate_multifloor,
    loads_multifloor_recipe,
)
from signnav.errors import ConfigError
from signnav.world.mapfile import dumps_building, loads_building

RECIPE = """
format: signnav-multifloor/1
name: mf-small
title: Small
size: [40, 50]
seed: 7
floors: {count: 3}
layout: {kind: h, params: {west: 6, east: 42, bar: 18, width: 3}}
rooms: {depth: 5, min_depth: 3, width: [3, 5]}
numbering: {scheme: hundreds}
cores: {lift: {cost: 4}, stairs: {cost: 10, at: [2, 3]}}
signs: {density: 0.7, unsigned: 0.3}
defaults: {view: 11, horizon: 2000}
episodes: {count: 6, seed: 1}
"""


def test_a_building_has_its_floors_cores_and_numbering() -> None:
    b = generate_multifloor(loads_multifloor_recipe(RECIPE))
    m = b.map
    assert m.floors == (1, 2, 3)
    assert [link.kind for link in m.links] == ["lift", "stairs", "stairs"]
    assert all(link.levels == (0, 1, 2) for link in m.links)
    assert m.links[0].cells[0][1] == b.plan.lobby
    for i, level in enumerate(m.levels):
        numbers = {int(r) for r in level.map.rooms}
        assert numbers and all(n // 100 == m.floors[i] for n in numbers)
    # one floor plate: every level has the same walls
    assert all(np.array_equal(lv.map.kinds, m.levels[0].map.kinds) for lv in m.levels)


def test_directories_list_every_floor_beside_the_lift() -> None:
    m = generate_multifloor(loads_multifloor_recipe(RECIPE)).map
    unsigned = m.meta["unsigned_floors"]
    assert unsigned and len(unsigned) < len(m.floors)
    for floor, r, c in m.meta["directories"]:
        level = m.level_of_floor(floor)
        assert level is not None and floor not in unsigned
        text = m.levels[level].map.labels[(r, c)].sign or ""
        assert text.startswith("Floor 1: Rooms 101-") and "Floor 3: Rooms 301-" in text
        lobby = m.defaults.start
        assert lobby is not None and abs(r - lobby[0]) + abs(c - lobby[1]) == 1
    for floor in unsigned:
        level = m.level_of_floor(floor)
        assert level is not None and not m.levels[level].map.signs


def test_most_goals_are_on_another_floor() -> None:
    b = generate_multifloor(loads_multifloor_recipe(RECIPE))
    other = 0
    for ep in b.episodes.episodes:
        assert ep.floor is not None
        start = b.map.level_of_floor(ep.floor)
        assert start is not None and b.map.map_of(start).is_free(ep.start)
        other += b.map.room_levels(ep.goal) != [start]
    assert other >= len(b.episodes) / 2


def test_same_recipe_same_building() -> None:
    a = generate_multifloor(loads_multifloor_recipe(RECIPE))
    b = generate_multifloor(loads_multifloor_recipe(RECIPE))
    assert dumps_building(a.map) == dumps_building(b.map)
    assert a.episodes.episodes == b.episodes.episodes
    again = loads_building(dumps_building(a.map))
    assert dumps_building(again) == dumps_building(a.map)


@pytest.mark.parametrize(("scheme", "floor", "want"), [
    ("hundreds", 2, ["201"]),
    ("thousands", 4, ["4101", "4201", "4301"]),
    ("block-hundreds", 2, ["1A-201", "1B-201", "1C-201"]),
    ("block-floor", 3, ["A3-1", "B3-1", "C3-1"]),
    ("floor-dot", 2, ["2.10"]),
])
def test_each_scheme_names_the_floor(scheme: str, floor: int, want: list[str]) -> None:
    blocks = _blocks(NumberingSpec(scheme=scheme), floor, ["west", "bar", "east"])  # type: ignore[arg-type]
    assert [f"{b.prefix}{b.start}" for b in blocks] == want


def test_a_directory_names_each_floor_once() -> None:
    text = directory_text({1: ["101", "102", "103"], 2: ["201", "203", "204"]}, "Level")
    assert text == "Level 1: Rooms 101-103. Level 2: Rooms 201-204."


def test_stairs_at_a_start_the_plan_lacks_are_refused() -> None:
    bad = RECIPE.replace("at: [2, 3]", "at: [2, 30]")
    with pytest.raises(ConfigError, match="stairs at start 30"):
        generate_multifloor(loads_multifloor_recipe(bad))
    assert "h" in LAYOUTS
