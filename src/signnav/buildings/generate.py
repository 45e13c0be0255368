"""The building generator: recipe -> map + episodes, checked.

Pipeline: layout plan -> corridors and rooms carved -> rooms numbered -> optional scan
noise -> signs written at the lobby and at a ``density`` share of the junctions (so some
stretches have none) -> checks (reachability, truthful signs) -> episodes drawn.
Each step takes its own ``np.random.Generator`` spawned from the recipe's seed, so a
change to one step's draws leaves the others alone.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.buildings.checks import check_building
from signnav.buildings.episodes import draw_episodes
from signnav.buildings.floor import carve
from signnav.buildings.layouts import LAYOUTS, Plan
from signnav.buildings.noise import apply_noise
from signnav.buildings.numbering import number_rooms
from signnav.buildings.recipe import Recipe
from signnav.buildings.signs import RoomDistances, compose_sign, sign_facing
from signnav.errors import ConfigError
from signnav.planning.bfs import bfs_distances
from signnav.text.signs import SignStyle, parse_sign, rooms_named
from signnav.world.cells import Cell, CellKind
from signnav.world.episodes import EpisodeSet
from signnav.world.grid import GridMap, Label, MapDefaults

__all__ = ["GENERATOR_VERSION", "Building", "generate", "generate_map", "place_signs"]

GENERATOR_VERSION = 1


@dataclass(frozen=True, slots=True)
class Building:
    map: GridMap
    episodes: EpisodeSet
    plan: Plan


def _plan(recipe: Recipe) -> Plan:
    fn = LAYOUTS.get(recipe.layout.kind)
    try:
        plan = fn(recipe.size, **recipe.layout.params)
    except TypeError as exc:
        raise ConfigError(f"recipe {recipe.name!r}: bad layout params ({exc})") from None
    return plan


def generate_map(recipe: Recipe) -> tuple[GridMap, Plan]:
    """The checked map of ``recipe`` and the plan it was carved from."""
    rng_rooms, rng_noise, rng_signs = np.random.default_rng(recipe.seed).spawn(3)
    plan = _plan(recipe)
    kinds, slots = carve(plan, recipe.rooms.style(), rng_rooms)
    ids = number_rooms(plan, slots, [b.block() for b in recipe.numbering])
    # doors no block names are plain wall
    for slot in slots:
        if slot.door not in ids:
            kinds[slot.door] = CellKind.WALL
    rooms = {rid: [cell] for cell, rid in ids.items()}
    sites: list[Cell] = [plan.lobby, *plan.sign_sites]
    if recipe.noise is not None:
        kinds = apply_noise(kinds, recipe.noise, rng_noise,
                            protect=[*sites, *plan.starts], rooms=rooms, start=plan.lobby)
    free = kinds == CellKind.FREE
    labels: dict[Cell, Label] = {cell: Label(room=rid) for cell, rid in ids.items()}
    distances = RoomDistances(free, rooms)
    keep = rng_signs.random(len(plan.sign_sites)) < recipe.signs.density
    labels |= place_signs(distances, plan.lobby, plan.sign_sites, keep,
                          style=recipe.signs.style, header=recipe.signs.lobby_header)
    misleading: list[Cell] = []
    if recipe.signs.misleading > 0:
        misleading = _stale_signs(labels, sites, distances, recipe, list(rooms))
    meta: dict[str, object] = {
        "title": recipe.title,
        "group": recipe.group,
        "generator": {"recipe": recipe.name, "seed": recipe.seed, "version": GENERATOR_VERSION},
        "landmarks": {"elevators": list(plan.lobby)},
    }
    if misleading:
        meta["misleading_signs"] = [list(c) for c in misleading]
    grid_map = GridMap(
        name=recipe.name, kinds=kinds, labels=labels,
        defaults=MapDefaults(view=recipe.defaults.view, horizon=recipe.defaults.horizon,
                             start=plan.lobby),
        meta=meta,
    )
    check_building(grid_map, distances)
    return grid_map, plan


def place_signs(distances: RoomDistances, lobby: Cell, sites: Sequence[Cell],
                keep: NDArray[np.bool_], *, style: SignStyle, header: str
                ) -> dict[Cell, Label]:
    """Truthful signs at the lobby (opening with ``header``) and at the ``sites`` kept,
    each facing the way a reader coming from the lobby faces (:func:`sign_facing`)."""
    out: dict[Cell, Label] = {}
    from_lobby = bfs_distances(distances.free, [lobby])
    for i, cell in enumerate([lobby, *sites]):
        if i > 0 and not keep[i - 1]:
            continue
        text = compose_sign(distances, cell, style=style, header=header if i == 0 else "")
        if text:
            out[cell] = Label(sign=text, facing=sign_facing(distances.free, from_lobby, cell))
    return out


def _stale_signs(labels: dict[Cell, Label], sites: list[Cell], distances: RoomDistances,
                 recipe: Recipe, rooms: list[str]) -> list[Cell]:
    """Make a ``misleading`` share (at least one) of the junction signs stale: each shows
    the sign of another site that sends some rooms a way that does not shorten the path
    from here."""
    rng = np.random.default_rng([recipe.seed, 7])
    signed = [c for c in sites[1:] if c in labels]
    count = min(len(signed), max(1, round(recipe.signs.misleading * len(signed))))
    chosen = [signed[int(i)] for i in sorted(rng.choice(len(signed), size=count, replace=False))]
    out: list[Cell] = []
    for cell in chosen:
        others = [c for c in sites[1:] if c != cell]
        for k in rng.permutation(len(others)):
            text = compose_sign(distances, others[int(k)], style=recipe.signs.style)
            if text and _misleads(text, cell, distances, rooms):
                labels[cell] = Label(sign=text)
                out.append(cell)
                break
    return out


def _misleads(text: str, cell: Cell, distances: RoomDistances, rooms: list[str]) -> bool:
    """Whether ``text`` at ``cell`` sends some room a way that does not shorten its path."""
    for clause in parse_sign(text):
        for room in rooms_named(clause, rooms):
            if clause.direction not in distances.at(cell).shortening(room):
                return True
    return False


def generate(recipe: Recipe) -> Building:
    """Generate, check and draw the episodes of ``recipe``."""
    grid_map, plan = generate_map(recipe)
    spec = recipe.episodes
    episodes = draw_episodes(grid_map, plan, count=spec.count, seed=spec.seed,
                             min_fraction=spec.min_fraction)
    return Building(map=grid_map, episodes=episodes, plan=plan)
