"""Annotating an imported floor plan: the generator's rooms, doors, numbers and signs
placed on the walls of a real plan (a PNG drawing or a nav2/ROS SLAM map).

Pipeline, at the plan's own resolution, then on the downsampled grid:

1. **Free space**: the plan's free pixels, minus the outside of a drawing (free space
   touching the image border) and anything not connected to the largest free area.
2. **Regions**: free space eroded by a disc about half a door wide falls apart at the
   doorways; each part that is left seeds a region, grown back geodesically over the
   free pixels (the usual morphological room segmentation). Laser fans through open
   doors of a SLAM map come out as small regions off the corridors, as rooms do.
3. **Grid**: the smallest integer downsampling that keeps the grid within
   ``max_cells`` (the size of the large built-ins); a cell is free when at least half of
   its pixels are and none is a wall; a cell takes the region most of its pixels have.
4. **Rooms**: a region of at most ``max_room_m2`` that touches exactly one other
   region, that one part of the corridors (the hub), is a room. Its cells on the hub are
   walled up but for one, its door (occupied, labelled with the room id, as the
   generator's doors are).
5. **Corridors**: the hub's skeleton (Zhang-Suen thinning, short spurs pruned) is walked
   depth first from the lobby (the widest spot), keeping straight on at junctions, so
   numbers increase along a corridor and continue into the next; a room's place is
   that of the skeleton cell nearest its door, its side (odd/even) the side of the walk
   it is on. ``wings`` numbering gives every branch of the walk its own hundred.
6. **Signs and episodes**: truthful signs (:func:`~signnav.buildings.signs.compose_sign`)
   at the lobby and at skeleton junctions, the checks of :mod:`signnav.buildings.checks`,
   then the episodes drawn as for a generated building.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.checks import check_building
from signnav.buildings.episodes import draw_episodes
from signnav.buildings.floor import RoomSlot
from signnav.buildings.generate import GENERATOR_VERSION, Building, place_signs
from signnav.buildings.layouts import Plan, Rect, Segment
from signnav.buildings.numbering import NumberingBlock, number_rooms
from signnav.buildings.signs import RoomDistances
from signnav.errors import ConfigError, MapFormatError
from signnav.text.signs import SignStyle
from signnav.world.cells import Cell, CellKind
from signnav.world.floorplan import image_occupancy
from signnav.world.grid import GridMap, Label, MapDefaults

__all__ = ["AnnotateOptions", "Numbering", "PlanSource", "annotate", "annotate_file",
           "read_plan"]

Numbering = Literal["sequential", "odd-even", "wings"]
NUMBERINGS: tuple[Numbering, ...] = ("sequential", "odd-even", "wings")
_CROSS = ndimage.generate_binary_structure(2, 1)
_SQUARE = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True, slots=True, kw_only=True)
class AnnotateOptions:
    """How a plan is annotated (sizes in metres)."""

    numbering: Numbering = "odd-even"
    start: int = 101
    prefix: str = ""
    seed: int = 0
    episodes: int = 10
    sign_density: float = 1.0
    sign_style: SignStyle = "words"
    door_width: float = 0.9
    max_room_m2: float = 60.0
    max_cells: int = 250 * 140
    view: int = 31
    horizon: int = 2000
    min_fraction: float = 0.25


@dataclass(frozen=True, slots=True, kw_only=True)
class PlanSource:
    """A plan's pixels: ``free`` (the building's free space) and ``wall`` (drawn or
    scanned walls; unknown space of a SLAM map is neither), ``pixel_m`` metres a pixel."""

    name: str
    free: NDArray[np.bool_]
    wall: NDArray[np.bool_]
    pixel_m: float
    kind: Literal["nav2", "image"]
    source: str
    frame: dict[str, Any] | None = field(default=None)


def read_plan(path: str | Path, *, pixel_m: float = 0.05, threshold: int = 128) -> PlanSource:
    """A nav2 ``map.yaml`` (its resolution is used) or a floor-plan image (``pixel_m``
    metres a pixel; dark pixels are walls, white space outside the outer wall is dropped)."""
    p = Path(path)
    if not p.is_file():
        raise MapFormatError(f"{p}: no such floor-plan file")
    if p.suffix.lower() in (".yaml", ".yml"):
        from signnav.world.nav2 import load_nav2, nav2_unknown_mask

        m = load_nav2(p)
        free = m.kinds == CellKind.FREE
        wall = ~free & ~nav2_unknown_mask(m)
        frame = dict(m.meta["frame"])
        return PlanSource(name=p.stem, free=free, wall=wall, pixel_m=float(frame["resolution"]),
                          kind="nav2", source=p.name, frame=frame)
    if pixel_m <= 0:
        raise ConfigError(f"--pixel must be a positive size in metres, got {pixel_m}")
    wall = image_occupancy(p, threshold)
    if not wall.any():
        raise MapFormatError(f"{p}: no pixel is darker than {threshold}: not a floor plan")
    free = ~wall
    labels, _n = ndimage.label(free, _CROSS)
    border = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    free &= ~np.isin(labels, border[border > 0])
    return PlanSource(name=p.stem, free=free, wall=wall, pixel_m=pixel_m, kind="image",
                      source=p.name)


def annotate_file(path: str | Path, options: AnnotateOptions | None = None, *,
                  name: str | None = None, pixel_m: float = 0.05) -> Building:
    """:func:`annotate` on the plan at ``path``."""
    source = read_plan(path, pixel_m=pixel_m)
    return annotate(source, options or AnnotateOptions(), name=name)


# -- image operations ---------------------------------------------------------------------
def _largest(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    labels, n = ndimage.label(mask, _CROSS)
    if n == 0:
        return mask.copy()
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    out: NDArray[np.bool_] = labels == int(sizes.argmax())
    return out


def _disc(radius: int) -> NDArray[np.bool_]:
    yy, xx = np.mgrid[-radius:radius + 1, -radius:radius + 1]
    out: NDArray[np.bool_] = yy * yy + xx * xx <= radius * radius
    return out


def _grow(labels: NDArray[np.int32], within: NDArray[np.bool_]) -> NDArray[np.int32]:
    """Labels spread one 4-step at a time over ``within`` (geodesic nearest seed)."""
    out = np.where(within, labels, 0).astype(np.int32)
    while True:
        spread = ndimage.grey_dilation(out, footprint=_CROSS)
        todo = within & (out == 0) & (spread > 0)
        if not todo.any():
            return out
        out[todo] = spread[todo]


def _thin(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """Zhang-Suen thinning: an 8-connected one-pixel skeleton of ``mask``."""
    img = mask.copy()
    while True:
        changed = False
        for step in (0, 1):
            p = np.pad(img, 1)
            n = [p[:-2, 1:-1], p[:-2, 2:], p[1:-1, 2:], p[2:, 2:],
                 p[2:, 1:-1], p[2:, :-2], p[1:-1, :-2], p[:-2, :-2]]  # P2..P9
            count = sum(x.astype(np.int8) for x in n)
            ring = [*n, n[0]]
            trans = sum((~ring[i] & ring[i + 1]).astype(np.int8) for i in range(8))
            p2, p4, p6, p8 = n[0], n[2], n[4], n[6]
            if step == 0:
                cond = ~(p2 & p4 & p6) & ~(p4 & p6 & p8)
            else:
                cond = ~(p2 & p4 & p8) & ~(p2 & p6 & p8)
            drop = img & (count >= 2) & (count <= 6) & (trans == 1) & cond
            if drop.any():
                img &= ~drop
                changed = True
        if not changed:
            return img


def _neighbours8(mask: NDArray[np.bool_]) -> NDArray[np.int32]:
    counts = ndimage.convolve(mask.astype(np.int32), np.ones((3, 3), dtype=np.int32),
                              mode="constant")
    out: NDArray[np.int32] = np.where(mask, counts - 1, 0).astype(np.int32)
    return out


def _prune(skel: NDArray[np.bool_], length: int) -> NDArray[np.bool_]:
    """Remove end pixels ``length`` times (spurs of the thinning), unless nothing is left."""
    out = skel.copy()
    for _ in range(length):
        ends = out & (_neighbours8(out) <= 1)
        if ends.all() or not ends.any() or (out & ~ends).sum() < 2:
            break
        out &= ~ends
    return out


# -- the pipeline -----------------------------------------------------------------------
def _factor(shape: tuple[int, int], max_cells: int) -> int:
    h, w = shape
    f = 1
    while -(-h // f) * -(-w // f) > max_cells or max(-(-h // f), -(-w // f)) > 260:
        f += 1
    return f


def _blocks(mask: NDArray[np.bool_], f: int) -> NDArray[np.float64]:
    h, w = mask.shape
    rows, cols = -(-h // f), -(-w // f)
    padded = np.zeros((rows * f, cols * f), dtype=bool)
    padded[:h, :w] = mask
    out: NDArray[np.float64] = padded.reshape(rows, f, cols, f).mean(axis=(1, 3))
    return out


def _block_labels(labels: NDArray[np.int32], f: int) -> NDArray[np.int32]:
    """The most common non-zero label of each block (0 where none)."""
    h, w = labels.shape
    rows, cols = -(-h // f), -(-w // f)
    padded = np.zeros((rows * f, cols * f), dtype=np.int32)
    padded[:h, :w] = labels
    blocks = padded.reshape(rows, f, cols, f).transpose(0, 2, 1, 3).reshape(rows * cols, f * f)
    n = int(labels.max()) + 1
    counts = np.zeros((rows * cols, n), dtype=np.int32)
    idx = np.repeat(np.arange(rows * cols), f * f)
    np.add.at(counts, (idx, blocks.ravel()), 1)
    counts[:, 0] = 0
    best = counts.argmax(axis=1).astype(np.int32)
    best[counts.max(axis=1) == 0] = 0
    out: NDArray[np.int32] = best.reshape(rows, cols)
    return out


def _adjacency(labels: NDArray[np.int32]) -> dict[int, set[int]]:
    """Which labels touch which (4-neighbours; 0 is not a label)."""
    pairs = []
    for a, b in ((labels[:, :-1], labels[:, 1:]), (labels[:-1, :], labels[1:, :])):
        ok = (a > 0) & (b > 0) & (a != b)
        pairs.append(np.stack([a[ok], b[ok]], axis=1))
    adj: dict[int, set[int]] = {int(v): set() for v in np.unique(labels) if v > 0}
    for a, b in np.unique(np.concatenate(pairs), axis=0):
        adj[int(a)].add(int(b))
        adj[int(b)].add(int(a))
    return adj


def _rooms_and_hub(labels: NDArray[np.int32], max_room: int) -> tuple[set[int], set[int]]:
    """(room labels, hub labels). Regions larger than ``max_room`` are hub, and so is a
    small region joining two hub regions (a corridor piece); a small region that touches
    the hub in one region only is a room."""
    areas = np.bincount(labels.ravel())
    adj = _adjacency(labels)
    hub = {r for r in adj if areas[r] > max_room}
    if not adj:  # no region at all: no rooms (the caller says so)
        return set(), set()
    if not hub:
        hub = {max(adj, key=lambda r: (areas[r], -r))}
    while True:
        joins = {r for r in adj if r not in hub and len(adj[r] & hub) >= 2}
        if not joins:
            break
        hub |= joins
    rooms = {r for r in adj if r not in hub and len(adj[r] & hub) == 1}
    return rooms, hub


def _walk(skel: NDArray[np.bool_], start: Cell) -> tuple[NDArray[np.int32], NDArray[np.int32],
                                                          NDArray[np.float64]]:
    """Depth-first walk of the skeleton from ``start``, straight on first at junctions.

    Returns per skeleton cell its visit index, its branch (a new one for every turn off
    at a junction) and its heading (row, col), as arrays (-1 / 0 elsewhere).
    """
    rows, cols = skel.shape
    order = np.full(skel.shape, -1, dtype=np.int32)
    branch = np.full(skel.shape, -1, dtype=np.int32)
    heading = np.zeros((rows, cols, 2), dtype=np.float64)
    steps = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
    stack: list[tuple[Cell, Cell, int, tuple[float, float]]] = [(start, start, 0, (0.0, 1.0))]
    count, branches = 0, 1
    while stack:
        cell, parent, br, head = stack.pop()
        if order[cell] >= 0:
            continue
        order[cell] = count
        count += 1
        branch[cell] = br
        d = (cell[0] - parent[0], cell[1] - parent[1])
        if d != (0, 0):
            norm = math.hypot(*d)
            head = (0.7 * head[0] + 0.3 * d[0] / norm, 0.7 * head[1] + 0.3 * d[1] / norm)
        heading[cell] = head
        nxt = [(cell[0] + dr, cell[1] + dc) for dr, dc in steps
               if 0 <= cell[0] + dr < rows and 0 <= cell[1] + dc < cols
               and skel[cell[0] + dr, cell[1] + dc] and order[cell[0] + dr, cell[1] + dc] < 0]
        # straightest last, so it is popped first and continues the branch
        nxt.sort(key=lambda n: (n[0] - cell[0]) * head[0] + (n[1] - cell[1]) * head[1])
        for i, n in enumerate(nxt):
            straight = i == len(nxt) - 1
            stack.append((n, cell, br if straight else branches, head))
            if not straight:
                branches += 1
    return order, branch, heading


def _wings(room_branch: dict[int, int], parent: dict[int, int], max_wings: int = 9,
           min_rooms: int = 3) -> dict[int, int]:
    """Branch -> wing: branches with few rooms, and beyond ``max_wings`` the smallest,
    join the branch they turn off from."""
    wing = {b: b for b in set(room_branch.values()) | set(parent)}

    def root(b: int) -> int:
        while wing[b] != b:
            b = wing[b]
        return b

    while True:
        counts: dict[int, int] = {}
        for b in room_branch.values():
            counts[root(b)] = counts.get(root(b), 0) + 1
        small = sorted((n, b) for b, n in counts.items() if b in parent)
        few = [b for n, b in small if n < min_rooms]
        if few:
            victim = few[0]
        elif len(counts) > max_wings and small:
            victim = small[0][1]
        else:
            return {b: root(b) for b in wing}
        wing[victim] = root(parent[victim])


@dataclass(frozen=True, slots=True)
class _Grid:
    """The downsampled plan: free cells, their regions, and where it sits in the plan."""

    free: NDArray[np.bool_]
    labels: NDArray[np.int32]
    factor: int
    top: int
    left: int


def _regions(source: PlanSource, o: AnnotateOptions) -> tuple[NDArray[np.bool_],
                                                              NDArray[np.int32]]:
    """(the floor, its regions) at the plan's resolution (steps 1 and 2)."""
    # laser rays through open doors (and slivers of a drawing) thinner than 0.4 m go
    free_px = ndimage.binary_opening(source.free, _disc(max(1, round(0.2 / source.pixel_m))))
    free_px = _largest(free_px)
    if free_px.sum() < 50:
        raise MapFormatError(f"{source.source}: no free space large enough to be a floor")
    radius = max(1, round(0.6 * o.door_width / source.pixel_m))
    seeds, _n = ndimage.label(ndimage.binary_erosion(free_px, _disc(radius)), _CROSS)
    sizes = np.bincount(seeds.ravel())
    seeds[sizes[seeds] < max(4, round(0.05 / source.pixel_m ** 2))] = 0
    return free_px, _grow(seeds.astype(np.int32), free_px)


def _downsample(source: PlanSource, free_px: NDArray[np.bool_], regions: NDArray[np.int32],
                max_cells: int) -> _Grid:
    """The floor cropped to itself (a block of margin) and downsampled (step 3)."""
    f = _factor(free_px.shape, max_cells)
    ys, xs = np.nonzero(free_px)
    top, left = max(0, int(ys.min()) - f), max(0, int(xs.min()) - f)
    bottom, right = int(ys.max()) + f + 1, int(xs.max()) + f + 1
    crop = (slice(top, bottom), slice(left, right))
    f = _factor((bottom - top, right - left), max_cells)
    free = (_blocks(free_px[crop], f) >= 0.5) & (_blocks(source.wall[crop], f) == 0)
    free = _largest(free)
    labels = np.where(free, _block_labels(regions[crop], f), 0).astype(np.int32)
    if (free & (labels == 0)).any():  # blocks whose free pixels lost their seed
        labels = _grow(labels, free)
    return _Grid(free=free, labels=labels, factor=f, top=top, left=left)


def _seal_rooms(grid: _Grid, rooms: set[int], hub_labels: set[int]
                ) -> tuple[NDArray[np.int8], NDArray[np.bool_], dict[Cell, Cell]]:
    """(cell kinds, the corridors, door -> the corridor cell in front of it) (step 4):
    every room walled off but for one door in the middle of its opening."""
    free, labels = grid.free, grid.labels
    kinds = np.where(free, CellKind.FREE, CellKind.WALL).astype(np.int8)
    hub = free & np.isin(labels, sorted(hub_labels))
    near_hub = ndimage.binary_dilation(hub, _CROSS) & ~hub
    doors: list[Cell] = []
    for r in sorted(rooms):
        room = labels == r
        opening = np.argwhere(near_hub & room)
        if not len(opening):
            continue
        rim = room & ndimage.binary_dilation(free & ~room, _CROSS)
        kinds[rim] = CellKind.WALL
        centre = opening.mean(axis=0)
        i = int(((opening - centre) ** 2).sum(axis=1).argmin())
        door = (int(opening[i][0]), int(opening[i][1]))
        kinds[door] = CellKind.DOOR
        doors.append(door)
    corridor = _largest(hub & (kinds == CellKind.FREE))
    kinds[hub & ~corridor] = CellKind.WALL
    front = {d: c for d in doors for c in _fronts(d, corridor)[:1]}
    for d in doors:
        if d not in front:
            kinds[d] = CellKind.WALL
    return kinds, corridor, front


def _number(corridor: NDArray[np.bool_], front: dict[Cell, Cell], o: AnnotateOptions,
            cell_m: float) -> tuple[Plan, dict[Cell, str]]:
    """The plan (lobby, sign sites, starts, one segment a wing) and the room ids (step 5)."""
    clearance = ndimage.distance_transform_edt(corridor)
    skel = _prune(_thin(corridor), max(2, round(1.5 / cell_m)))
    skel_cells = np.argwhere(skel)
    best = skel_cells[int(clearance[skel].argmax())]
    lobby = (int(best[0]), int(best[1]))
    order, branch, heading = _walk(skel, lobby)
    ids = np.where(skel, np.arange(skel.size).reshape(skel.shape) + 1, 0).astype(np.int32)
    nearest = _grow(ids, corridor) - 1

    doors = list(front)
    places: list[tuple[Literal["left", "right"], int]] = []
    room_branch: dict[int, int] = {}
    for k, d in enumerate(doors):
        at = divmod(int(nearest[front[d]]), skel.shape[1])
        if order[at] < 0:  # a skeleton piece the walk did not reach
            at = (int(skel_cells[0][0]), int(skel_cells[0][1]))
        hr, hc = heading[at]
        vr, vc = d[0] - at[0], d[1] - at[1]
        places.append(("left" if hr * vc - hc * vr > 0 else "right", int(order[at])))
        room_branch[k] = int(branch[at])
    parent = _branch_parents(skel, order, branch)
    wing_of = _wings(room_branch, parent) if o.numbering == "wings" else \
        {b: 0 for b in set(room_branch.values()) | set(parent)}
    wing_ids = sorted(set(wing_of.values()),
                      key=lambda w: min((places[k][1] for k in range(len(doors))
                                         if wing_of[room_branch[k]] == w), default=1 << 30))
    seg_of = {w: i for i, w in enumerate(wing_ids)}
    rows, cols = corridor.shape
    everywhere = Rect(0, rows, 0, cols)
    segments = tuple(Segment(f"wing{i + 1}", "E", everywhere) for i in range(len(wing_ids)))
    slots = [RoomSlot(door=d, segment=seg_of[wing_of[room_branch[k]]], side=places[k][0],
                      order=places[k][1]) for k, d in enumerate(doors)]
    if o.numbering == "wings":
        blocks = [NumberingBlock(wings=(seg.wing,), scheme="odd-even",
                                 start=(i + 1) * 100 + o.start % 100, prefix=o.prefix)
                  for i, seg in enumerate(segments)]
    else:
        blocks = [NumberingBlock(wings=tuple(s.wing for s in segments),
                                 scheme="sequential" if o.numbering == "sequential"
                                 else "odd-even", start=o.start, prefix=o.prefix)]
    junctions = skel & (_neighbours8(skel) >= 3)
    sites = _sites(junctions, lobby, spacing=max(3, round(2.0 / cell_m)))
    ends = [(int(r), int(c)) for r, c in np.argwhere(skel & (_neighbours8(skel) == 1))]
    plan = Plan((rows, cols), segments, (), lobby, tuple(sites), tuple([*sites, *ends]))
    return plan, number_rooms(plan, slots, blocks)


def annotate(source: PlanSource, options: AnnotateOptions, *, name: str | None = None
             ) -> Building:
    """The plan in ``source`` as a checked building with rooms, signs and episodes."""
    o = options
    if o.episodes < 1:
        raise ConfigError(f"--episodes must be at least 1, got {o.episodes}")
    title = name or source.name
    free_px, regions = _regions(source, o)
    grid = _downsample(source, free_px, regions, o.max_cells)
    cell_m = source.pixel_m * grid.factor
    rooms, hub = _rooms_and_hub(grid.labels, max(2, round(o.max_room_m2 / cell_m ** 2)))
    if not rooms:
        raise MapFormatError(f"{source.source}: no rooms found (no small region opens onto "
                             f"the corridors through a door about {o.door_width:g} m wide)")
    kinds, corridor, front = _seal_rooms(grid, rooms, hub)
    if not front:
        raise MapFormatError(f"{source.source}: no rooms found that open onto the corridors")
    plan, room_ids = _number(corridor, front, o, cell_m)

    labels: dict[Cell, Label] = {cell: Label(room=rid) for cell, rid in room_ids.items()}
    distances = RoomDistances(kinds == CellKind.FREE, {rid: [c] for c, rid in room_ids.items()})
    keep = np.random.default_rng(o.seed).random(len(plan.sign_sites)) < o.sign_density
    labels |= place_signs(distances, plan.lobby, plan.sign_sites, keep, style=o.sign_style,
                          header="Elevators.")
    meta: dict[str, Any] = {
        "title": title,
        "group": "large",
        "generator": {"annotate": source.source, "seed": o.seed, "version": GENERATOR_VERSION,
                      "numbering": o.numbering, "factor": grid.factor},
        "landmarks": {"elevators": list(plan.lobby)},
    }
    if source.frame is not None:
        meta["frame"] = _cropped_frame(source, grid.top, grid.left,
                                       kinds.shape[0] * grid.factor, grid.factor)
    grid_map = GridMap(name=title, kinds=kinds, labels=labels,
                       defaults=MapDefaults(view=o.view, horizon=o.horizon, start=plan.lobby),
                       meta=meta)
    check_building(grid_map)
    episodes = draw_episodes(grid_map, plan, count=o.episodes, seed=o.seed,
                             min_fraction=o.min_fraction, corridor=corridor)
    return Building(map=grid_map, episodes=episodes, plan=plan)


def _fronts(door: Cell, corridor: NDArray[np.bool_]) -> list[Cell]:
    rows, cols = corridor.shape
    out = []
    for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        r, c = door[0] + dr, door[1] + dc
        if 0 <= r < rows and 0 <= c < cols and corridor[r, c]:
            out.append((r, c))
    return out


def _branch_parents(skel: NDArray[np.bool_], order: NDArray[np.int32],
                    branch: NDArray[np.int32]) -> dict[int, int]:
    """Branch -> the branch it turns off from (the earliest-visited neighbour's)."""
    parent: dict[int, int] = {}
    rows, cols = skel.shape
    first: dict[int, Cell] = {}
    for r, c in np.argwhere(order >= 0):
        b = int(branch[r, c])
        if b not in first or order[r, c] < order[first[b]]:
            first[b] = (int(r), int(c))
    for b, (r, c) in first.items():
        if b == 0:
            continue
        nb = [(order[rr, cc], int(branch[rr, cc]))
              for rr in range(max(0, r - 1), min(rows, r + 2))
              for cc in range(max(0, c - 1), min(cols, c + 2))
              if order[rr, cc] >= 0 and int(branch[rr, cc]) != b]
        parent[b] = min(nb)[1] if nb else 0
    return parent


def _sites(junctions: NDArray[np.bool_], lobby: Cell, spacing: int) -> list[Cell]:
    """One sign site per cluster of junction cells, none within ``spacing`` of the lobby."""
    grown = ndimage.binary_dilation(junctions, _SQUARE, iterations=max(1, spacing // 2))
    clusters, n = ndimage.label(grown, _SQUARE)
    out: list[Cell] = []
    for k in range(1, n + 1):
        cells = np.argwhere(junctions & (clusters == k))
        if not len(cells):
            continue
        centre = cells.mean(axis=0)
        best = cells[int(((cells - centre) ** 2).sum(axis=1).argmin())]
        cell = (int(best[0]), int(best[1]))
        if abs(cell[0] - lobby[0]) + abs(cell[1] - lobby[1]) > spacing:
            out.append(cell)
    return out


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
