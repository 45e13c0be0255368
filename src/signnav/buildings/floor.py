"""Carving a :class:`~signnav.buildings.layouts.Plan` into cells: corridors, then rooms.

Rooms are enclosed rectangles off a corridor, entered through one door cell in the
corridor wall (the room id is written on the door). ``depth == 0`` gives door-only rooms:
a labelled door in the corridor wall with no interior drawn, as on the small maps.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from signnav.buildings.layouts import Plan, Segment
from signnav.vocabulary import STEPS
from signnav.world.cells import Cell, CellKind

__all__ = ["RoomSlot", "RoomStyle", "carve"]


@dataclass(frozen=True, slots=True, kw_only=True)
class RoomStyle:
    """Room sizes: ``depth`` away from the corridor (shrinks to ``min_depth`` to fit),
    ``width`` along it drawn from ``[width[0], width[1]]``."""

    depth: int
    min_depth: int
    width: tuple[int, int]


@dataclass(frozen=True, slots=True)
class RoomSlot:
    """A placed room: its door, corridor segment index, side and walking-order key."""

    door: Cell
    segment: int
    side: Literal["left", "right"]
    order: int


# outward direction (+1/-1 across the corridor) of each side, per heading
_OUTWARD: dict[str, dict[str, int]] = {
    "E": {"left": -1, "right": 1},
    "W": {"left": 1, "right": -1},
    "S": {"left": 1, "right": -1},
    "N": {"left": -1, "right": 1},
}


_SIDES: dict[str, tuple[Literal["left", "right"], ...]] = {
    "both": ("left", "right"), "left": ("left",), "right": ("right",), "none": ()
}


def carve(plan: Plan, style: RoomStyle, rng: np.random.Generator
          ) -> tuple[NDArray[np.int8], list[RoomSlot]]:
    """Carve corridors and open areas, then line the segments with rooms (in plan order)."""
    kinds = np.full(plan.shape, CellKind.WALL, dtype=np.int8)
    for seg in plan.segments:
        r = seg.rect
        kinds[r.r0:r.r1, r.c0:r.c1] = CellKind.FREE
    for a in plan.open_areas:
        kinds[a.r0:a.r1, a.c0:a.c1] = CellKind.FREE
    slots: list[RoomSlot] = []
    for i, seg in enumerate(plan.segments):
        for side in _SIDES[seg.sides]:
            slots += _line_side(kinds, i, seg, side, style, rng)
    return kinds, slots


def _line_side(kinds: NDArray[np.int8], index: int, seg: Segment, side: Literal["left", "right"],
               style: RoomStyle, rng: np.random.Generator) -> list[RoomSlot]:
    out = _OUTWARD[seg.heading][side]
    r = seg.rect
    grid = kinds if seg.horizontal else kinds.T  # work in (across, along) coordinates
    if seg.horizontal:
        a0, a1 = r.c0, r.c1
        line = r.r0 - 1 if out < 0 else r.r1
    else:
        a0, a1 = r.r0, r.r1
        line = r.c0 - 1 if out < 0 else r.c1
    n_across, n_along = grid.shape
    if not 0 <= line < n_across:
        return []
    forward = seg.heading in ("E", "S")
    slots: list[RoomSlot] = []
    x = a0
    wmin, wmax = style.width
    # How many wall cells run outward from the line at each position along it, counted
    # up to the deepest room's block (depth, its back wall, and the line itself): a room
    # of depth d fits at [x, x + w) when the runs from x - 1 to x + w are all >= d + 2.
    # Rooms placed on this side only ever change runs behind the next one's block.
    reach = min(style.depth + 2, line + 1 if out < 0 else n_across - line)
    slab = grid[line - reach + 1:line + 1][::-1] if out < 0 else grid[line:line + reach]
    walls = np.cumprod(slab == CellKind.WALL, axis=0).sum(axis=0)
    # The deepest room the map's edge leaves room for (its back wall inside the grid).
    edge = line - 1 if out < 0 else n_across - line - 2
    while x < a1:
        w = int(rng.integers(wmin, wmax + 1))
        if style.depth == 0:
            if _door_only_fits(grid, line, x, out):
                grid[line, x] = CellKind.DOOR
                slots.append(_slot(seg, index, side, line, x, forward))
                x += w + 1
            else:
                x += 1
            continue
        w = min(w, a1 - x)
        if w < wmin:
            break
        placed = False
        if x - 1 >= 0 and x + w < n_along:
            # The deepest room that fits: every block is all wall up to its depth.
            d = min(style.depth, edge, int(walls[x - 1:x + w + 1].min()) - 2)
            if d >= style.min_depth:
                lo, hi = (line - d - 1, line) if out < 0 else (line, line + d + 1)
                ilo, ihi = (lo + 1, line) if out < 0 else (line + 1, hi)
                grid[ilo:ihi, x:x + w] = CellKind.FREE
                door = x + w // 2
                grid[line, door] = CellKind.DOOR
                slots.append(_slot(seg, index, side, line, door, forward))
                placed = True
        x = x + w + 1 if placed else x + 1
    return slots


def _door_only_fits(grid: NDArray[np.int8], line: int, x: int, out: int) -> bool:
    """A door-only room: a wall cell with exactly one free 4-neighbour (the corridor)
    and no door beside it."""
    if grid[line, x] != CellKind.WALL:
        return False
    n_across, n_along = grid.shape
    free = 0
    for da, dx in STEPS.values():
        a, b = line + da, x + dx
        if not (0 <= a < n_across and 0 <= b < n_along):
            continue
        free += grid[a, b] == CellKind.FREE
        if grid[a, b] == CellKind.DOOR:
            return False
    return free == 1 and grid[line - out, x] == CellKind.FREE


def _slot(seg: Segment, index: int, side: Literal["left", "right"], line: int, along: int,
          forward: bool) -> RoomSlot:
    door = (line, along) if seg.horizontal else (along, line)
    return RoomSlot(door=door, segment=index, side=side, order=along if forward else -along)
