"""The generator: every layout builds a checked building; seeds reproduce; schemes hold."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.buildings.checks import check_reachable, check_signs
from signnav.buildings.generate import generate, generate_map
from signnav.buildings.layouts import LAYOUTS
from signnav.buildings.recipe import AnomalySpec, Recipe, loads_recipe
from signnav.errors import ConfigError

LAYOUT_PARAMS = {
    "corridor": {"size": [21, 70], "params": {"row": 9, "width": 3}},
    "h": {"size": [60, 60], "params": {"west": 10, "east": 46, "bar": 28, "width": 3}},
    "ladder": {"size": [45, 70], "params": {"rails": [10, 32], "rungs": [30], "width": 3}},
    "plaza": {"size": [70, 45], "params": {"plaza": [25, 45, 12, 33], "spine": 21, "width": 3}},
    "l": {"size": [60, 90], "params": {"wing": 10, "arms": [40], "width": 3, "connectors": []}},
    "t": {"size": [80, 60], "params": {"main": 28, "branches": [30], "width": 3}},
    "office": {"size": [60, 90], "params": {"ring": [10, 46, 10, 76], "width": 3}},
    "u": {"size": [60, 70], "params": {"west": 10, "east": 56, "bar": 46, "width": 3}},
    "courtyard": {"size": [70, 70], "params": {"ring": [12, 54, 12, 54], "width": 3,
                                                "spurs": ["S"]}},
}


def recipe(kind: str, *, seed: int = 5, noise: bool = False, scheme: str = "odd-even") -> Recipe:
    spec = LAYOUT_PARAMS[kind]
    noise_line = "noise: {blobs: 10, gaps: 4}\n" if noise else ""
    return loads_recipe(f"""
format: signnav-recipe/1
name: test-{kind}
title: Test {kind}
group: large
size: {spec['size']}
seed: {seed}
layout: {{kind: {kind}, params: {spec['params']}}}
rooms: {{depth: 8, min_depth: 4, width: [4, 6]}}
numbering:
  - {{wings: [main, west, bar, east, rail1, rail2, north, plaza-n, plaza-e, plaza-s, plaza-w,
              south, wing, arm1, ring, branch1-west, branch1-east, spur-s], scheme: {scheme},
     start: 101}}
signs: {{density: 1.0, style: words}}
{noise_line}defaults: {{view: 15, horizon: 2000}}
episodes: {{count: 3, seed: 1, min_fraction: 0.2}}
""")


def test_every_layout_has_a_test_recipe() -> None:
    assert set(LAYOUTS.names()) == set(LAYOUT_PARAMS)


@pytest.mark.parametrize("kind", sorted(LAYOUT_PARAMS))
def test_layout_builds_a_checked_building(kind: str) -> None:
    b = generate(recipe(kind))
    assert b.map.shape == tuple(LAYOUT_PARAMS[kind]["size"])
    assert len(b.map.rooms) >= 6 and b.map.signs
    assert check_reachable(b.map) == [] and check_signs(b.map) == []
    assert len(b.episodes) == 3


@pytest.mark.parametrize("kind", ["h", "office"])
def test_noise_keeps_rooms_reachable_and_signs_true(kind: str) -> None:
    clean, _ = generate_map(recipe(kind))
    noisy, _ = generate_map(recipe(kind, noise=True))
    assert not np.array_equal(clean.kinds, noisy.kinds)
    assert set(noisy.rooms) == set(clean.rooms)
    assert check_reachable(noisy) == [] and check_signs(noisy) == []


def test_same_seed_same_building_other_seed_other_building() -> None:
    a, _ = generate_map(recipe("h", seed=3))
    b, _ = generate_map(recipe("h", seed=3))
    c, _ = generate_map(recipe("h", seed=4))
    assert np.array_equal(a.kinds, b.kinds) and a.labels == b.labels
    assert not np.array_equal(a.kinds, c.kinds)


def test_odd_even_numbers_sides_and_increase_along_the_corridor() -> None:
    m, plan = generate_map(recipe("corridor"))
    row = plan.segments[0].rect.r0
    north = sorted((c, int(lab.room)) for (r, c), lab in m.labels.items()
                   if lab.room and r == row - 1)
    south = sorted((c, int(lab.room)) for (r, c), lab in m.labels.items()
                   if lab.room and r > row)
    assert all(n % 2 == 1 for _, n in north) and all(n % 2 == 0 for _, n in south)
    for side in (north, south):
        numbers = [n for _, n in side]
        assert numbers == sorted(numbers)


def test_suite_scheme_with_anomaly() -> None:
    text = recipe("corridor").model_dump_json()
    r = Recipe.model_validate_json(text)
    block = r.numbering[0].model_copy(update={"scheme": "suite", "start": 600,
                                              "anomalies": [AnomalySpec(index=2, id="617")]})
    m, _ = generate_map(r.model_copy(update={"numbering": [block]}))
    assert {"600A", "600B", "617", "600C"} <= set(m.rooms)


def test_bad_recipe_is_a_config_error() -> None:
    with pytest.raises(ConfigError):
        loads_recipe("format: signnav-recipe/1\nname: x\n")
