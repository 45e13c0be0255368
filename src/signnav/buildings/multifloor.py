"""Buildings of several floors: one floor plate repeated up a core of lifts and stairs.

A ``signnav-multifloor/1`` recipe names a layout (:mod:`signnav.buildings.layouts`) carved
once and repeated on each floor (as the typical floors of a real building repeat their
plate), a lift core at the lobby and stair cores at corridor ends, and how each floor's
rooms are numbered:

* ``hundreds``: by the first digit, 101 ... 140 on floor 1, 201 ... on floor 2;
* ``thousands``: four digits, floor then wing then room, 4205 = floor 4, wing 2, room 05;
* ``block-hundreds``: a building and block (wing) letter before a number whose first digit
  is the floor, 1A-203 = building 1, block A, floor 2, room 03;
* ``block-floor``: the block letter and the floor before the number, B2-14 = block B,
  floor 2, room 14;
* ``floor-dot``: the floor, a dot, the room's number on it, 2.14.

Signage: on a floor with signs, the lobby (the lift) and a ``density`` share of the
junctions have truthful signs for that floor's rooms, and a directory board on the wall
beside the lift lists every floor's rooms ("Floor 2: Rooms 201-239"); an ``unsigned``
share of the floors has no sign at all. Episodes start in the ground-floor lobby, at
junctions and in corridors of any floor; at least ``other_floor`` of them have their goal
on another floor than the start.

Each step takes its own ``np.random.Generator`` spawned from the recipe's seed.
"""

from __future__ import annotations

import math
import string
import sys
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from signnav.buildings.checks import check_building
from signnav.buildings.floor import carve
from signnav.buildings.generate import place_signs
from signnav.buildings.layouts import LAYOUTS, Plan
from signnav.buildings.numbering import NumberingBlock, number_rooms
from signnav.buildings.recipe import LayoutSpec, RoomStyleSpec
from signnav.buildings.signs import RoomDistances, sign_groups
from signnav.errors import ConfigError
from signnav.planning.levels import level_distances
from signnav.text.rooms import bare_id, parse_room, room_key
from signnav.text.signs import (
    SignStyle,
    compose_clause,
    compose_link_clause,
    compose_sign_text,
    format_rooms,
)
from signnav.world.cells import DELTAS, Cell, CellKind
from signnav.world.episodes import Episode, EpisodeSet
from signnav.world.files import read_text
from signnav.world.grid import GridMap, Label, MapDefaults, reach_mask
from signnav.world.levels import Level, Link, MultiLevelMap
from signnav.world.yamlio import validate_yaml

if TYPE_CHECKING:
    from signnav.buildings.generalisation import SuiteEntry

__all__ = ["FORMAT", "SCHEMES", "MultiFloorBuilding", "MultiFloorRecipe", "block_rooms",
           "directory_text", "generate_multifloor", "load_multifloor_recipe",
           "loads_multifloor_recipe", "multifloor_dir", "multifloor_entries",
           "rebuild_multifloor"]

FORMAT = "signnav-multifloor/1"
Scheme = Literal["hundreds", "thousands", "block-hundreds", "block-floor", "floor-dot"]
SCHEMES: tuple[Scheme, ...] = ("hundreds", "thousands", "block-hundreds", "block-floor",
                               "floor-dot")
_COMMANDS = ("Go to room {}", "Navigate to room {}", "Find room {}", "Take me to room {}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class FloorsSpec(_Strict):
    count: int = Field(ge=2, le=6)
    first: int = 1  # the lowest floor's number


class NumberingSpec(_Strict):
    scheme: Scheme
    order: Literal["odd-even", "sequential"] = "odd-even"
    building: str = "1"  # block-hundreds: the building number before the block letter
    first: int = 1  # the first room's number on a floor (its two last digits)


class LiftSpec(_Strict):
    cost: int = Field(ge=1)


class StairsSpec(_Strict):
    cost: int = Field(ge=1)
    at: list[int] = Field(min_length=1)  # indices into the plan's starts (corridor ends)


class CoresSpec(_Strict):
    lift: LiftSpec | None = None
    stairs: StairsSpec | None = None


class FloorSignsSpec(_Strict):
    density: float = Field(ge=0.0, le=1.0)
    style: SignStyle = "words"
    unsigned: float = Field(default=0.0, ge=0.0, le=1.0)  # share of floors with no sign
    directories: bool = True
    lobby_header: str = "Lifts."
    floor_word: str = "Floor"
    # junction signs also send the reader to the lift and the nearest stairs
    # ("Lifts to floors 1-4 to the right")
    to_cores: bool = True


class DefaultsSpec(_Strict):
    view: int
    horizon: int


class EpisodesSpec(_Strict):
    count: int = 10
    seed: int
    min_fraction: float = Field(default=0.25, ge=0.0, le=1.0)
    other_floor: float = Field(default=0.6, ge=0.0, le=1.0)


class MultiFloorRecipe(_Strict):
    """A validated ``signnav-multifloor/1`` recipe."""

    format: Literal["signnav-multifloor/1"]
    name: str
    title: str
    size: tuple[int, int]
    seed: int
    floors: FloorsSpec
    layout: LayoutSpec
    rooms: RoomStyleSpec
    numbering: NumberingSpec
    cores: CoresSpec
    signs: FloorSignsSpec
    defaults: DefaultsSpec
    episodes: EpisodesSpec


def loads_multifloor_recipe(text: str, *, source: str = "<string>") -> MultiFloorRecipe:
    return validate_yaml(text, MultiFloorRecipe, ConfigError, source)


def load_multifloor_recipe(path: str | Path) -> MultiFloorRecipe:
    p = Path(path)
    return loads_multifloor_recipe(read_text(p, "recipe", ConfigError), source=str(p))


@dataclass(frozen=True, slots=True)
class MultiFloorBuilding:
    map: MultiLevelMap
    episodes: EpisodeSet
    plan: Plan


def _wings(plan: Plan) -> list[str]:
    return list(dict.fromkeys(seg.wing for seg in plan.segments))


def _blocks(spec: NumberingSpec, floor: int, wings: list[str]) -> list[NumberingBlock]:
    """The numbering blocks of one floor under ``spec``."""
    scheme, order, n0 = spec.scheme, spec.order, spec.first
    if scheme == "hundreds":
        return [NumberingBlock(wings=tuple(wings), scheme=order, start=floor * 100 + n0)]
    if scheme == "floor-dot":  # the floor, a dot, the room's number on it (two digits)
        return [NumberingBlock(wings=tuple(wings), scheme=order, start=max(n0, 10),
                               prefix=f"{floor}.")]
    if len(wings) > 9 or (scheme != "thousands" and len(wings) > 26):
        raise ConfigError(f"numbering {scheme!r} names at most 9 wings, the plan has {len(wings)}")
    out = []
    for i, wing in enumerate(wings):
        letter = string.ascii_uppercase[i]
        if scheme == "thousands":
            out.append(NumberingBlock(wings=(wing,), scheme=order,
                                      start=floor * 1000 + (i + 1) * 100 + n0))
        elif scheme == "block-hundreds":
            out.append(NumberingBlock(wings=(wing,), scheme=order, start=floor * 100 + n0,
                                      prefix=f"{spec.building}{letter}-"))
        else:
            out.append(NumberingBlock(wings=(wing,), scheme=order, start=n0,
                                      prefix=f"{letter}{floor}-"))
    return out


def _beside(kinds: np.ndarray, cell: Cell, taken: set[Cell]) -> Cell | None:
    """A wall cell 4-adjacent to ``cell`` (a directory board hangs there), else a free one,
    not in ``taken``; searched in the order of the actions."""
    rows, cols = kinds.shape
    for want in (CellKind.WALL, CellKind.FREE):
        for dr, dc in DELTAS:
            r, c = cell[0] + int(dr), cell[1] + int(dc)
            if 0 <= r < rows and 0 <= c < cols and kinds[r, c] == want and (r, c) not in taken:
                return (r, c)
    return None


def _blocked(scheme: Scheme) -> bool:
    """Whether a floor's rooms are numbered in blocks whose bare numbers repeat (so a
    sign names each room with its block, as 1A-101 to 1A-114)."""
    return scheme in ("block-hundreds", "block-floor")


def block_rooms(group: list[str], all_rooms: list[str]) -> str:
    """``group`` as a sign names rooms of several blocks: each block's runs of
    :func:`format_rooms` written with the block ("1A-101 to 1A-106, 1A-108, 1B-101")."""
    by_block: dict[str, list[str]] = {}
    for room in all_rooms:
        by_block.setdefault(parse_room(room).text[:-len(bare_id(room))], []).append(room)
    members = set(group)
    parts: list[str] = []
    for block, rooms in by_block.items():
        mine = [r for r in rooms if r in members]
        if not mine:
            continue
        for part in format_rooms(mine, rooms).split(", "):
            low, _, high = part.partition("-")
            parts.append(f"{block}{low} to {block}{high}" if high else f"{block}{low}")
    return ", ".join(parts)


def _block_signs(distances: RoomDistances, plan: Plan, keep: np.ndarray,
                 spec: FloorSignsSpec) -> dict[Cell, Label]:
    """Truthful signs at the lobby and the junctions kept, naming rooms with their block."""
    out: dict[Cell, Label] = {}
    rooms = list(distances.rooms)
    for i, cell in enumerate([plan.lobby, *plan.sign_sites]):
        if i > 0 and not keep[i - 1]:
            continue
        groups = sign_groups(distances, cell)
        ordered = sorted(((d, g) for d, g in groups.items() if g),
                         key=lambda kv: min(room_key(bare_id(r)) for r in kv[1]))
        clauses = [compose_clause(block_rooms(g, rooms), d, spec.style) for d, g in ordered]
        if clauses:
            out[cell] = Label(sign=compose_sign_text(
                clauses, spec.style, header=spec.lobby_header if i == 0 else ""))
    return out


def _core_clauses(labels: dict[Cell, Label], free: np.ndarray, links: tuple[Link, ...],
                  floors: list[int], spec: FloorSignsSpec) -> dict[Cell, Label]:
    """``labels`` with each sign sending its reader on to the lift and the nearest stairs
    too (as "Lifts to floors 1-4 to the right"), by the corridor that keeps shortening
    the way there; a sign at the core itself names only the others."""
    cores = {"Lifts": [lk for lk in links if lk.kind == "lift"],
             "Stairs": [lk for lk in links if lk.kind == "stairs"]}
    cells = {what: [lk.cells[0][1] for lk in found] for what, found in cores.items() if found}
    names = {what: [f"{what}#{i}" for i in range(len(found))] for what, found in cells.items()}
    distances = RoomDistances(free, {name: [cell] for what, found in cells.items()
                                     for name, cell in zip(names[what], found, strict=True)})
    out = dict(labels)
    for cell, label in labels.items():
        if not label.sign:
            continue
        extra = []
        for what, found in cells.items():
            if cell in found:
                continue
            site = distances.at(cell)
            best = min(names[what], key=site.distance)
            runs = site.runs(best)
            if not np.isfinite(site.distance(best)) or not runs:
                continue
            way = max(runs, key=runs.__getitem__)
            extra.append(compose_link_clause(what, floors, way, spec.style,
                                             floor_word=spec.floor_word))
        if extra:
            text = label.sign.rstrip(".")
            joiner = " | " if spec.style in ("arrows", "unicode") else " " \
                if spec.style == "short" else "; "
            tail = "." if spec.style not in ("arrows", "unicode", "short") else ""
            out[cell] = Label(room=label.room, sign=text + joiner + joiner.join(extra) + tail,
                              facing=label.facing)
    return out


def directory_text(floors: dict[int, list[str]], word: str) -> str:
    """A lift-side directory board: each floor and its rooms, lowest first
    ("Floor 1: Rooms 101-139. Floor 2: Rooms 201-239.")."""
    blocked = any(bare_id(r) != r for rooms in floors.values() for r in rooms)
    parts = [f"{word} {floor}: Rooms "
             + (block_rooms(rooms, rooms) if blocked else format_rooms(rooms, rooms))
             for floor, rooms in sorted(floors.items()) if rooms]
    return ". ".join(parts) + "."


def generate_multifloor(recipe: MultiFloorRecipe) -> MultiFloorBuilding:
    """Generate, check and draw the episodes of a multi-floor ``recipe``."""
    rng_rooms, rng_signs, rng_floors = np.random.default_rng(recipe.seed).spawn(3)
    try:
        plan = LAYOUTS.get(recipe.layout.kind)(recipe.size, **recipe.layout.params)
    except TypeError as exc:
        raise ConfigError(f"recipe {recipe.name!r}: bad layout params ({exc})") from None
    kinds, slots = carve(plan, recipe.rooms.style(), rng_rooms)
    wings = _wings(plan)
    floors = [recipe.floors.first + i for i in range(recipe.floors.count)]
    ids_of = {f: number_rooms(plan, slots, _blocks(recipe.numbering, f, wings)) for f in floors}
    named = set(ids_of[floors[0]])
    for slot in slots:
        if slot.door not in named:
            kinds[slot.door] = CellKind.WALL
    spec = recipe.signs
    unsigned = rng_floors.random(len(floors)) < spec.unsigned
    if unsigned.all() and spec.unsigned < 1.0:
        unsigned[int(rng_floors.integers(len(floors)))] = False
    free = kinds == CellKind.FREE
    links = _cores(recipe, plan, len(floors))
    rooms_of = {f: sorted(ids.values()) for f, ids in ids_of.items()}
    levels: list[Level] = []
    directories: list[list[int]] = []
    for i, floor in enumerate(floors):
        ids = ids_of[floor]
        labels: dict[Cell, Label] = {cell: Label(room=rid) for cell, rid in ids.items()}
        keep = rng_signs.random(len(plan.sign_sites)) < spec.density
        if not unsigned[i]:
            distances = RoomDistances(free, {rid: [cell] for cell, rid in ids.items()})
            if _blocked(recipe.numbering.scheme):
                labels |= _block_signs(distances, plan, keep, spec)
            else:
                labels |= place_signs(distances, plan.lobby, plan.sign_sites, keep,
                                      style=spec.style, header=spec.lobby_header)
            if spec.to_cores:
                labels = _core_clauses(labels, free, links, floors, spec)
            # the one floor plate has been checked: every sign of this floor is truthful
            check_building(GridMap(name=f"{recipe.name} floor {floor}", kinds=kinds,
                                   labels=labels, defaults=MapDefaults(start=plan.lobby)))
            if spec.directories and recipe.cores.lift is not None:
                board = _beside(kinds, plan.lobby, set(labels))
                if board is not None:
                    labels[board] = Label(sign=directory_text(rooms_of, spec.floor_word))
                    directories.append([floor, *board])
        levels.append(Level(floor=floor, map=GridMap(name=f"{recipe.name} floor {floor}",
                                                     kinds=kinds, labels=labels)))
    meta: dict[str, object] = {
        "title": recipe.title,
        "generator": {"recipe": recipe.name, "seed": recipe.seed, "format": FORMAT},
        "numbering": recipe.numbering.scheme,
        "unsigned_floors": [f for f, u in zip(floors, unsigned, strict=True) if u],
        "directories": directories,
    }
    building = MultiLevelMap(
        name=recipe.name, levels=tuple(levels), links=links,
        defaults=MapDefaults(view=recipe.defaults.view, horizon=recipe.defaults.horizon,
                             start=plan.lobby), start_level=0, meta=meta)
    episodes = draw_level_episodes(building, plan, recipe.episodes)
    return MultiFloorBuilding(map=building, episodes=episodes, plan=plan)


def _cores(recipe: MultiFloorRecipe, plan: Plan, count: int) -> tuple[Link, ...]:
    """The lift at the lobby and the stairs at the corridor ends the recipe names, each
    serving every floor."""
    links: list[Link] = []
    used: set[Cell] = set()
    if recipe.cores.lift is not None:
        links.append(Link("lift", recipe.cores.lift.cost,
                          tuple((lv, plan.lobby) for lv in range(count))))
        used.add(plan.lobby)
    if recipe.cores.stairs is not None:
        for i in recipe.cores.stairs.at:
            if not 0 <= i < len(plan.starts):
                raise ConfigError(f"recipe {recipe.name!r}: stairs at start {i}, but the plan "
                                  f"has {len(plan.starts)} starts")
            cell = plan.starts[i]
            if cell in used:
                continue
            used.add(cell)
            links.append(Link("stairs", recipe.cores.stairs.cost,
                              tuple((lv, cell) for lv in range(count))))
    if not links:
        raise ConfigError(f"recipe {recipe.name!r} has no lift and no stairs")
    return tuple(links)


def draw_level_episodes(building: MultiLevelMap, plan: Plan, spec: EpisodesSpec
                        ) -> EpisodeSet:
    """``spec.count`` episodes: starts at the ground-floor lobby, at junctions and in
    corridors of any floor; goals at least ``min_fraction`` of the building's diameter
    away (rides counted); the first ``ceil(other_floor * count)`` of a shuffled order
    have their goal on another floor than the start."""
    rng = np.random.default_rng(spec.seed)
    free = building.free
    n = len(building.levels)
    lobby = (0, plan.lobby)
    from_lobby = level_distances(free, building.links, [lobby])
    far = np.unravel_index(int(from_lobby.argmax()), from_lobby.shape)
    diam = int(level_distances(free, building.links,
                               [(int(far[0]), (int(far[1]), int(far[2])))]).max())
    view = building.defaults.view or 3
    min_len = max(spec.min_fraction * diam, view // 2 + 2)
    corridor = np.zeros(building.shape, dtype=bool)
    for seg in plan.segments:
        r = seg.rect
        corridor[r.r0:r.r1, r.c0:r.c1] = True
    corridor &= free[0]
    corridor_cells = [(int(r), int(c)) for r, c in np.argwhere(corridor)]
    landmarks = [c for c in (*plan.sign_sites, *plan.starts) if free[0][c]]
    rooms = sorted(building.rooms)
    room_level = {room: building.rooms[room][0][0] for room in rooms}
    masks = {room: reach_mask(free[room_level[room]], [c for _, c in building.rooms[room]])
             for room in rooms}
    want_other = np.zeros(spec.count, dtype=bool)
    want_other[:math.ceil(spec.other_floor * spec.count)] = True
    rng.shuffle(want_other)
    used: set[str] = set()
    episodes: list[Episode] = []
    for i in range(spec.count * 50):
        if len(episodes) == spec.count:
            break
        kind = i % 3 if i < spec.count else int(rng.integers(3))
        level = 0 if kind == 0 else int(rng.integers(n))
        if kind == 0:
            start = plan.lobby
        elif kind == 1:
            start = landmarks[int(rng.integers(len(landmarks)))]
        else:
            start = corridor_cells[int(rng.integers(len(corridor_cells)))]
        other = bool(want_other[len(episodes)])
        dist = level_distances(free, building.links, [(level, start)])
        candidates = []
        for room in rooms:
            lv = room_level[room]
            if room in used or (lv != level) != other:
                continue
            d = dist[lv][masks[room]]
            d = d[d >= 0]
            if len(d) and d.min() >= min_len:
                candidates.append(room)
        if not candidates:
            continue
        goal = candidates[int(rng.integers(len(candidates)))]
        used.add(goal)
        command = _COMMANDS[int(rng.integers(len(_COMMANDS)))].format(goal)
        episodes.append(Episode(start=start, goal=goal, command=command,
                                floor=building.floors[level]))
    if len(episodes) < spec.count:
        raise ConfigError(f"building {building.name!r}: only {len(episodes)} of {spec.count} "
                          f"episodes have a goal at least {min_len:.0f} steps away; lower "
                          "min_fraction or draw fewer episodes")
    return EpisodeSet(episodes, map=building.name)


def multifloor_dir() -> Path:
    """The folder of the multi-floor suite (``signnav bench --suite multifloor``)."""
    return Path(str(resources.files("signnav") / "data" / "multifloor"))


def multifloor_entries() -> tuple[SuiteEntry, ...]:
    """The suite's buildings, in the order of its ``suite.yaml``."""
    from signnav.buildings.generalisation import entries

    return entries(multifloor_dir())


def rebuild_multifloor(names: tuple[str, ...] = ()) -> list[Path]:
    """Rebuild the named buildings (default: all) into the suite folder."""
    from signnav.buildings.generalisation import rebuild

    return rebuild(names, root=multifloor_dir())


if __name__ == "__main__":
    for p in rebuild_multifloor(tuple(sys.argv[1:])):
        print(p)
