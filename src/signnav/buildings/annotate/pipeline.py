"""Annotating an imported floor plan: rooms, doors, numbers, signs and episodes placed
on a real plan (a drawn plan or a nav2/ROS SLAM map), as the generator places them.

1. **Read** the plan (:mod:`.source`): floor, wall and unknown pixels, its stated scale.
2. **Scale**: estimated from the doors and corridors (:mod:`.scale`); used when the plan
   states none, else compared with the stated one.
3. **Floor** at a working resolution of about ``WORK_M`` (:func:`.segment.clean_floor`):
   the outside, slivers and floor not connected to the building dropped, and counted.
4. **Rooms and corridors** (:func:`.segment.segment`).
5. **Grid**: the floor cropped and downsampled to at most ``max_cells`` cells; each room
   walled off but for one door in the middle of its opening onto the corridors (the
   door cell is occupied and carries the room id, as the generator's doors do). Floor no
   one can reach (a corridor piece cut off, a room whose door lost its corridor) becomes
   wall and is counted.
6. **Numbers** along the corridors (:mod:`.walk`), truthful signs at the lobby and the
   junctions, the checks of :mod:`signnav.buildings.checks`, then episodes between
   reachable cells with a horizon of ``HORIZON_PER_CELL`` steps a reachable cell (at
   least ``MIN_HORIZON``): long enough to explore the whole floor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.annotate.morphology import skeleton
from signnav.buildings.annotate.scale import DOOR_M, ScaleEstimate, estimate_scale
from signnav.buildings.annotate.segment import (
    CORRIDOR_MAX_M,
    CORRIDOR_MIN_M,
    ENTRANCE_M,
    bridge,
    clean_floor,
    connected_parts,
    largest,
    segment,
)
from signnav.buildings.annotate.source import PlanSource, UnknownGrey, read_plan
from signnav.buildings.annotate.walk import Numbering, number_plan
from signnav.buildings.checks import check_building
from signnav.buildings.episodes import draw_episodes
from signnav.buildings.generate import GENERATOR_VERSION, Building, place_signs
from signnav.buildings.signs import RoomDistances
from signnav.errors import ConfigError, MapFormatError
from signnav.planning.bfs import bfs, bfs_distances
from signnav.text.signs import SignStyle
from signnav.vocabulary import STEPS
from signnav.world.cells import Cell, CellKind
from signnav.world.grid import GridMap, Label, MapDefaults

__all__ = ["HORIZON_PER_CELL", "MIN_HORIZON", "NUMBERINGS", "WORK_M", "AnnotateOptions", "annotate",
           "annotate_file"]

NUMBERINGS: tuple[Numbering, ...] = ("sequential", "odd-even", "wings")
#: Metres a pixel of the working resolution the rooms are found at.
WORK_M = 0.1
#: An episode's horizon, in steps a reachable floor cell: a walk that visits every cell
#: of a connected floor (a depth-first tour of a spanning tree) takes fewer than two steps
#: a cell, so no method that explores the whole floor once runs out of steps. At least
#: the built-in buildings' 2000.
HORIZON_PER_CELL = 2
MIN_HORIZON = 2000
#: Plans larger than this (pixels) are judged for scale on a downsampled copy.
_ESTIMATE_PIXELS = 1_500_000
#: A map no larger than this on its longer side is in the ``small`` group.
_SMALL_SIDE = 40
_CROSS = ndimage.generate_binary_structure(2, 1)
#: A part of the hub this many cells or larger is worth a room to keep it reachable.
_MIN_PART = 4
#: Rooms that only other rooms open onto are a passage of the corridors when the way
#: through them is at most this share of the way round by the corridors (and saves at
#: least a corridor's run, ``CORRIDOR_MIN_M``): a ring's side, not a suite's inner room.
_SHORTCUT = 0.75


@dataclass(frozen=True, slots=True, kw_only=True)
class AnnotateOptions:
    """How a plan is annotated (sizes in metres). ``horizon`` ``None`` is
    :data:`HORIZON_PER_CELL` steps a reachable floor cell, at least :data:`MIN_HORIZON`."""

    numbering: Numbering = "odd-even"
    start: int = 101
    prefix: str = ""
    seed: int = 0
    episodes: int = 10
    sign_density: float = 1.0
    sign_style: SignStyle = "words"
    door_width: float = DOOR_M
    max_room_m2: float = 150.0
    max_cells: int = 250 * 140
    view: int = 31
    horizon: int | None = None
    min_fraction: float = 0.25

    def __post_init__(self) -> None:
        checks = [("episodes", self.episodes >= 1, "at least 1"),
                  ("door-width", 0.3 <= self.door_width <= 5.0, "between 0.3 and 5 m"),
                  ("max-room", 1.0 <= self.max_room_m2 <= 10_000.0, "between 1 and 10000 m2"),
                  ("max-cells", 400 <= self.max_cells <= 4_000_000,
                   "between 400 and 4000000"),
                  ("sign-density", 0.0 <= self.sign_density <= 1.0, "between 0 and 1"),
                  ("min-fraction", 0.0 <= self.min_fraction < 1.0, "in [0, 1)"),
                  ("view", self.view >= 1, "at least 1"),
                  ("horizon", self.horizon is None or self.horizon >= 1, "at least 1")]
        for name, ok, what in checks:
            if not ok:
                value = getattr(self, {"door-width": "door_width", "max-room": "max_room_m2",
                                       "max-cells": "max_cells",
                                       "sign-density": "sign_density",
                                       "min-fraction": "min_fraction"}.get(name, name))
                raise ConfigError(f"--{name} must be {what}, got {value}")
        if self.numbering not in NUMBERINGS:
            raise ConfigError(f"--numbering must be one of {', '.join(NUMBERINGS)}, "
                              f"got {self.numbering!r}")


def annotate_file(path: str | Path, options: AnnotateOptions | None = None, *,
                  name: str | None = None, pixel_m: float | None = None,
                  threshold: int = 128, unknown_grey: UnknownGrey = "auto") -> Building:
    """:func:`annotate` on the plan at ``path`` (see :func:`.source.read_plan`)."""
    source = read_plan(path, pixel_m=pixel_m, threshold=threshold, unknown_grey=unknown_grey)
    return annotate(source, options or AnnotateOptions(), name=name)


# -- grids -------------------------------------------------------------------------------
def _blocks(mask: NDArray[np.bool_], f: int) -> NDArray[np.float64]:
    """The share of ``mask`` in each ``f`` x ``f`` block (the last ones padded)."""
    if f == 1:
        return mask.astype(np.float64)
    h, w = mask.shape
    rows, cols = -(-h // f), -(-w // f)
    padded = np.zeros((rows * f, cols * f), dtype=bool)
    padded[:h, :w] = mask
    out: NDArray[np.float64] = padded.reshape(rows, f, cols, f).mean(axis=(1, 3))
    return out


def _down(free: NDArray[np.bool_], wall: NDArray[np.bool_], f: int
          ) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """(free, wall) blocks: free when at least half free and no wall, wall when any."""
    w = _blocks(wall, f) > 0
    return (_blocks(free, f) >= 0.5) & ~w, w


def _block_labels(labels: NDArray[np.int32], f: int) -> NDArray[np.int32]:
    """The most common non-zero label of each block (0 where none)."""
    h, w = labels.shape
    rows, cols = -(-h // f), -(-w // f)
    padded = np.zeros((rows * f, cols * f), dtype=np.int32)
    padded[:h, :w] = labels
    blocks = padded.reshape(rows, f, cols, f).transpose(0, 2, 1, 3).reshape(rows * cols, f * f)
    blocks = np.sort(blocks, axis=1)
    # the most common value of each sorted row: the longest run
    best = np.zeros(rows * cols, dtype=np.int32)
    best_n = np.zeros(rows * cols, dtype=np.int32)
    run = np.ones(rows * cols, dtype=np.int32)
    for j in range(f * f):
        if j:
            same = blocks[:, j] == blocks[:, j - 1]
            run = np.where(same, run + 1, 1)
        better = (blocks[:, j] > 0) & (run > best_n)
        best = np.where(better, blocks[:, j], best)
        best_n = np.where(better, run, best_n)
    out: NDArray[np.int32] = best.reshape(rows, cols)
    return out


def _carve(floor: NDArray[np.bool_], g: int) -> NDArray[np.bool_]:
    """Blocks the floor's skeleton (thickened to keep 4-steps) runs through: downsampling
    must not close a narrow passage the working grid has open."""
    if g == 1:
        return floor.copy()
    skel = ndimage.binary_dilation(skeleton(floor), _CROSS) & floor
    out: NDArray[np.bool_] = _blocks(skel, g) > 0
    return out


def _final_factor(shape: tuple[int, int], max_cells: int, work: int) -> int:
    """The smallest multiple of ``work`` keeping the grid within ``max_cells`` (and 260 a
    side)."""
    h, w = shape
    f = work
    while -(-h // f) * -(-w // f) > max_cells or max(-(-h // f), -(-w // f)) > 260:
        f += work
    return f


@dataclass(frozen=True, slots=True)
class _Grid:
    """The downsampled plan: free cells, their room (0 the corridors, -1 not floor), and
    where it sits in the plan."""

    free: NDArray[np.bool_]
    rooms: NDArray[np.int32]
    factor: int  # plan pixels a cell
    top: int  # plan pixels
    left: int


def _scale(source: PlanSource, door_m: float) -> tuple[float, ScaleEstimate, list[str]]:
    """(metres a pixel to use, the estimate, notes)."""
    k = max(1, math.ceil(math.sqrt(source.free.size / _ESTIMATE_PIXELS)))
    free, _wall = _down(source.free, source.wall, k)
    # a provisional scale that closes openings of 6 pixels to the outside
    prelim = clean_floor(free, ENTRANCE_M / 6.0).floor
    est = estimate_scale(prelim, pixel=k, door_m=door_m)
    notes = []
    if source.pixel_m is not None:
        used = source.pixel_m
        if est.pixel_m is not None and not 0.67 <= est.pixel_m / used <= 1.5:
            notes.append(f"{source.source}: the doors and corridors look like "
                         f"{est.pixel_m:.3g} m a pixel, not the {used:g} given; "
                         "check the scale")
    elif est.pixel_m is None:
        raise MapFormatError(f"{source.source}: found no doors or corridors to judge the "
                             "scale from; give it with --pixel")
    else:
        used = est.pixel_m
        notes.append(f"{source.source}: scale estimated as {est.describe()} "
                     "(give --pixel to set it)")
    return used, est, notes


def _floor_grid(source: PlanSource, pixel_m: float, o: AnnotateOptions
                ) -> tuple[_Grid, dict[str, float]]:
    """The rooms and corridors, downsampled to the final grid (steps 3-5 before
    sealing), and the square metres of floor dropped, by why."""
    work = max(1, int(WORK_M / pixel_m + 1e-9))
    free_w, wall_w = _down(source.free, source.wall, work)
    cell_w = pixel_m * work
    fl = clean_floor(free_w, cell_w)
    px_m2 = cell_w * cell_w
    dropped = {"outside": fl.outside * px_m2, "slivers": fl.slivers * px_m2,
               "detached": fl.detached * px_m2}
    if fl.floor.sum() * px_m2 < 4.0 * o.door_width ** 2:
        raise MapFormatError(f"{source.source}: found no floor large enough for a building "
                             f"({fl.floor.sum() * px_m2:.1f} m2 of free space at "
                             f"{pixel_m:.3g} m a pixel)")
    seg = segment(fl.floor, cell_w, door_width=o.door_width, max_room_m2=o.max_room_m2)
    ys, xs = np.nonzero(fl.floor)
    factor = _final_factor((int(ys.max() - ys.min() + 3) * work,
                            int(xs.max() - xs.min() + 3) * work), o.max_cells, work)
    g = factor // work
    top, left = max(0, int(ys.min()) - g), max(0, int(xs.min()) - g)
    bottom, right = int(ys.max()) + g + 1, int(xs.max()) + g + 1
    crop = (slice(top, bottom), slice(left, right))
    floor = fl.floor[crop]
    free, _w = _down(floor, wall_w[crop], g)
    free |= _carve(floor, g) & (_blocks(floor, g) >= 0.25)
    kept = largest(free)
    dropped["detached"] += float((free & ~kept).sum()) * (cell_w * g) ** 2
    labels = np.where(kept, _block_labels(seg.labels[crop], g), 0).astype(np.int32)
    if (kept & (labels == 0)).any():
        _d, (rr, cc) = ndimage.distance_transform_edt(labels == 0, return_indices=True)
        labels = np.where(kept & (labels == 0), labels[rr, cc], labels).astype(np.int32)
    room_of = np.zeros(int(seg.labels.max()) + 1, dtype=np.int32)
    for i, room in enumerate(seg.rooms, start=1):
        room_of[sorted(room)] = i
    rooms = _join_hub(kept, np.where(kept, room_of[labels], -1).astype(np.int32))
    rooms = _reach_rooms(kept, rooms, cell_w * g)
    return _Grid(free=kept, rooms=rooms, factor=factor, top=top * work, left=left * work), \
        dropped


def _join_hub(free: NDArray[np.bool_], rooms: NDArray[np.int32]) -> NDArray[np.int32]:
    """``rooms`` (0 the hub) less the rooms that are the only way between parts of the
    hub on the final grid (downsampling can close a passage the working grid had open
    beside a room): while a part of the hub of ``_MIN_PART`` cells or more is cut off from
    the largest, the rooms on the shortest way between them go back to the hub."""
    rooms = rooms.copy()
    while True:
        parts, n = ndimage.label(free & (rooms == 0), _CROSS)
        if n <= 1:
            return rooms
        sizes = np.bincount(parts.ravel())
        sizes[0] = 0
        main = int(sizes.argmax())
        # nodes: the hub's parts as -1, -2, ..., the rooms by their number
        nodes = np.where(parts > 0, -parts, np.where(rooms > 0, rooms, 0))
        adj: dict[int, set[int]] = {int(v): set() for v in np.unique(nodes) if v != 0}
        for a, b in ((nodes[:, :-1], nodes[:, 1:]), (nodes[:-1, :], nodes[1:, :])):
            ok = (a != 0) & (b != 0) & (a != b)
            for x, y in np.unique(np.stack([a[ok], b[ok]], axis=1), axis=0).tolist():
                adj[x].add(y)
                adj[y].add(x)
        big = {-k for k in range(1, n + 1) if k != main and sizes[k] >= _MIN_PART}
        path = bridge(adj, {-main}, big, {int(r) for r in np.unique(rooms) if r > 0})
        if not path:
            return rooms
        rooms[np.isin(rooms, path)] = 0


def _room_pairs(rooms: NDArray[np.int32]) -> dict[tuple[int, int], int]:
    """How many 4-neighbour cell pairs each two rooms (or a room and the hub, 0) share."""
    out: dict[tuple[int, int], int] = {}
    for a, b in ((rooms[:, :-1], rooms[:, 1:]), (rooms[:-1, :], rooms[1:, :])):
        ok = (a >= 0) & (b >= 0) & (a != b)
        pairs = np.sort(np.stack([a[ok], b[ok]], axis=1), axis=1)
        keys, counts = np.unique(pairs, axis=0, return_counts=True)
        for (x, y), n in zip(keys.tolist(), counts.tolist(), strict=True):
            out[(x, y)] = out.get((x, y), 0) + n
    return out


def _reach_rooms(free: NDArray[np.bool_], rooms: NDArray[np.int32], cell_m: float
                 ) -> NDArray[np.int32]:
    """``rooms`` (0 the hub) with a way into each: a room gets one door, onto the
    corridors, so a room that touches no corridor (it opens only into other rooms)
    would be walled off and lost. For each group of such rooms, with the rooms it opens
    into that do touch the corridors: when the way through them between two of those is
    a shortcut of the corridors (at most ``_SHORTCUT`` of the way round, saving at least
    ``CORRIDOR_MIN_M``: a ring's side, a corridor cut into rooms), the rooms on that way
    go back to the corridors; otherwise each of its rooms joins the room with a door it
    shares the longest border with (an inner room of a suite), and those behind them the
    next round."""
    rooms = rooms.copy()
    min_saving, max_width = CORRIDOR_MIN_M / cell_m, CORRIDOR_MAX_M / cell_m
    for _ in range(int(rooms.max()) + 1):
        pairs = _room_pairs(np.where(free, rooms, -1))
        adj: dict[int, set[int]] = {}
        for x, y in pairs:
            adj.setdefault(x, set()).add(y)
            adj.setdefault(y, set()).add(x)
        ids = sorted(int(r) for r in np.unique(rooms[free]) if r > 0)
        nested = [r for r in ids if 0 not in adj.get(r, set())]
        if not nested:
            break
        touching = [r for r in ids if 0 in adj.get(r, set())]
        if not touching:
            rooms[np.isin(rooms, nested)] = 0  # nothing opens onto corridors: corridor
            break
        cut: list[int] = []
        for group in connected_parts(adj, set(nested)):
            doors = sorted({y for x in group for y in adj[x] if y > 0 and y not in group})
            cut = _shortcut(free, rooms, group, doors, min_saving, max_width)
            if cut:
                break
        if cut:
            rooms[np.isin(rooms, cut)] = 0
            continue
        # no shortcut: each room next to a room with a door joins it (the next round
        # takes those behind them)
        for r in nested:
            into = [(pairs[(min(d, r), max(d, r))], -d) for d in touching if d in adj[r]]
            if into:
                rooms[rooms == r] = -max(into)[1]
    return rooms


def _shortcut(free: NDArray[np.bool_], rooms: NDArray[np.int32], group: set[int],
              doors: list[int], min_saving: float, max_width: float) -> list[int]:
    """The rooms on the best shortcut of the corridors through ``group`` between two
    of ``doors`` (rooms that touch the corridors), or ``[]``."""
    hub = free & (rooms == 0)
    near = ndimage.binary_dilation(hub, _CROSS)
    through = hub | np.isin(rooms, [*group, *doors])
    best: tuple[float, list[int]] = (0.0, [])
    for i, a in enumerate(doors):
        sources = [(int(r), int(c)) for r, c in np.argwhere(hub & ndimage.binary_dilation(
            rooms == a, _CROSS))]
        round_ = bfs(hub, sources).dist
        short = bfs(through, sources)
        for b in doors[i + 1:]:
            ends = hub & ndimage.binary_dilation(rooms == b, _CROSS) & near
            d_short = short.dist[ends & (short.dist >= 0)]
            if not len(d_short):
                continue
            d_round = round_[ends & (round_ >= 0)]
            far = float(d_round.min()) if len(d_round) else math.inf
            cut = float(d_short.min())
            if far - cut >= min_saving and cut <= _SHORTCUT * far and far - cut > best[0]:
                end = tuple(int(v) for v in np.argwhere(ends & (short.dist == cut))[0])
                path = short.path_to((end[0], end[1]))
                on = {int(rooms[c]) for c in path if rooms[c] > 0}
                # a room with a door of its own stays a room unless it is as narrow as
                # a corridor (an open-plan office the way runs through keeps its number)
                keep = {r for r in on - group if not _narrow(rooms == r, max_width)}
                if keep != on - group:
                    best = (far - cut, sorted(on - keep))
    return best[1]


def _narrow(room: NDArray[np.bool_], max_width: float) -> bool:
    """Whether ``room`` is nowhere wider than ``max_width`` cells."""
    box = ndimage.find_objects(room.astype(np.int32))[0]
    if box is None:
        return True
    inside = np.pad(room[box], 1)
    return 2.0 * float(ndimage.distance_transform_edt(inside).max()) <= max_width


def _seal(grid: _Grid) -> tuple[NDArray[np.int8], NDArray[np.bool_], dict[Cell, Cell], int]:
    """(cell kinds, the corridors, door -> the corridor cell in front of it, cells made
    wall because no one could reach them): every room walled off but for one door in the
    middle of its widest opening onto the corridors."""
    free, rooms = grid.free, grid.rooms
    kinds = np.where(free, CellKind.FREE, CellKind.WALL).astype(np.int8)
    hub = free & (rooms == 0)
    near_hub = ndimage.binary_dilation(hub, _CROSS) & ~hub
    doors: list[Cell] = []
    for r in range(1, int(rooms.max()) + 1):
        room = rooms == r
        if not room.any():
            continue
        opening = near_hub & room
        if not opening.any():
            continue
        parts, _n = ndimage.label(opening, np.ones((3, 3), dtype=bool))
        widest = int(np.bincount(parts.ravel())[1:].argmax()) + 1
        cells = np.argwhere(parts == widest)
        rim = room & ndimage.binary_dilation(free & ~room, _CROSS)
        kinds[rim] = CellKind.WALL
        centre = cells.mean(axis=0)
        i = int(((cells - centre) ** 2).sum(axis=1).argmin())
        door = (int(cells[i][0]), int(cells[i][1]))
        kinds[door] = CellKind.DOOR
        doors.append(door)
    corridor = largest(hub & (kinds == CellKind.FREE))
    front = {d: c for d in doors for c in _fronts(d, corridor)[:1]}
    for d in doors:
        if d not in front:
            kinds[d] = CellKind.WALL
    # floor that neither the corridors reach nor a door opens: wall
    open_ = kinds == CellKind.FREE
    parts, _n = ndimage.label(open_, _CROSS)
    door_mask = kinds == CellKind.DOOR
    keep = np.unique(parts[ndimage.binary_dilation(door_mask, _CROSS) & open_])
    keep = np.union1d(keep, np.unique(parts[corridor]))
    lost = open_ & ~np.isin(parts, keep[keep > 0])
    kinds[lost] = CellKind.WALL
    return kinds, corridor, front, int(lost.sum())


def _fronts(door: Cell, corridor: NDArray[np.bool_]) -> list[Cell]:
    rows, cols = corridor.shape
    out = []
    for dr, dc in STEPS.values():
        r, c = door[0] + dr, door[1] + dc
        if 0 <= r < rows and 0 <= c < cols and corridor[r, c]:
            out.append((r, c))
    return out


def annotate(source: PlanSource, options: AnnotateOptions, *, name: str | None = None
             ) -> Building:
    """The plan in ``source`` as a checked building with rooms, signs and episodes."""
    o = options
    title = name or source.name
    pixel_m, est, notes = _scale(source, o.door_width)
    grid, dropped = _floor_grid(source, pixel_m, o)
    cell_m = pixel_m * grid.factor
    kinds, corridor, front, lost = _seal(grid)
    dropped["cut off"] = lost * cell_m * cell_m
    found = int(grid.rooms.max())
    if not front:
        raise MapFormatError(f"{source.source}: found {found} rooms, none opening onto the "
                             f"corridors; need at least 1 (door width {o.door_width:g} m, "
                             f"largest room {o.max_room_m2:g} m2, {pixel_m:.3g} m a pixel: "
                             "check --door-width, --max-room and --pixel)")
    if len(front) < o.episodes:
        raise MapFormatError(f"{source.source}: found {len(front)} rooms; need at least "
                             f"{o.episodes} (one goal an episode): lower --episodes, or "
                             f"check --door-width ({o.door_width:g} m), --max-room "
                             f"({o.max_room_m2:g} m2) and the scale ({pixel_m:.3g} m a pixel)")
    plan, room_ids = number_plan(corridor, front, numbering=o.numbering, start=o.start,
                                 prefix=o.prefix, cell_m=cell_m)

    labels: dict[Cell, Label] = {cell: Label(room=rid) for cell, rid in room_ids.items()}
    free = kinds == CellKind.FREE
    distances = RoomDistances(free, {rid: [c] for c, rid in room_ids.items()})
    keep = np.random.default_rng(o.seed).random(len(plan.sign_sites)) < o.sign_density
    labels |= place_signs(distances, plan.lobby, plan.sign_sites, keep, style=o.sign_style,
                          header="Elevators.")
    reach = int((bfs_distances(free, [plan.lobby]) >= 0).sum())
    horizon = o.horizon if o.horizon is not None else max(MIN_HORIZON, HORIZON_PER_CELL * reach)
    rows, cols = kinds.shape
    meta: dict[str, Any] = {
        "title": title,
        "group": "small" if max(rows, cols) <= _SMALL_SIDE else "large",
        "generator": {
            "annotate": source.source, "seed": o.seed, "version": GENERATOR_VERSION,
            "numbering": o.numbering, "factor": grid.factor,
            "pixel_m": round(pixel_m, 6),
            "scale": {"stated": source.pixel_m,
                      "estimated": None if est.pixel_m is None else round(est.pixel_m, 6),
                      "door_px": None if est.door_px is None else round(est.door_px, 2),
                      "corridor_px": None if est.corridor_px is None
                      else round(est.corridor_px, 2)},
            "dropped_m2": {k: round(v, 2) for k, v in dropped.items()},
            "notes": [*source.notes, *notes],
        },
        "landmarks": {"elevators": list(plan.lobby)},
    }
    if source.frame is not None:
        meta["frame"] = _cropped_frame(source, grid.top, grid.left, rows * grid.factor,
                                       grid.factor)
    grid_map = GridMap(name=title, kinds=kinds, labels=labels,
                       defaults=MapDefaults(view=o.view, horizon=horizon, start=plan.lobby),
                       meta=meta)
    check_building(grid_map)
    try:
        episodes = draw_episodes(grid_map, plan, count=o.episodes, seed=o.seed,
                                 min_fraction=o.min_fraction, corridor=corridor)
    except ConfigError as exc:
        raise MapFormatError(f"{source.source}: found {len(front)} rooms; {exc}") from None
    return Building(map=grid_map, episodes=episodes, plan=plan)


def _cropped_frame(source: PlanSource, top: int, left: int, padded_rows: int, f: int
                   ) -> dict[str, Any]:
    """The nav2 frame of the cropped, downsampled grid (origin = its lower-left corner)."""
    assert source.frame is not None
    res = float(source.frame["resolution"])
    x0, y0, yaw = (float(v) for v in source.frame["origin"])
    h = source.free.shape[0]
    u, v = left * res, (h - top - padded_rows) * res
    return {"resolution": res * f,
            "origin": [x0 + u * math.cos(yaw) - v * math.sin(yaw),
                       y0 + u * math.sin(yaw) + v * math.cos(yaw), yaw],
            "source": "nav2"}
