"""A building from one map a floor: the floors stacked in one frame, joined by links.

A robot's maps of a building's floors are usually made one at a time (one nav2
``map.yaml`` a floor, each its own size), and the stairs and lifts are points someone
noted on each. :func:`stack_levels` puts the floors into one building
(:class:`~signnav.world.levels.MultiLevelMap`):

* when every floor has a metric frame (``meta["frame"]``: nav2's ``resolution`` and
  ``origin``, as :func:`~signnav.world.nav2.load_nav2` and ``map annotate`` keep it) of one
  resolution and one heading, each floor is placed where its frame puts it in a shared
  grid covering them all, padded with wall; the building keeps the shared frame;
* otherwise every floor must already be of one size (they are stacked as they are).

A link's ends are given per floor as a cell of the stacked grid (:class:`LinkEnd` with
``cell``) or a point in metres in the map frame (``xy``, which needs the frame). An end on
a wall, a floor the building does not have, a floor the link names twice: one
:class:`~signnav.errors.MapFormatError` naming it (the nearest free cell is suggested).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from itertools import pairwise
from typing import Any

import numpy as np

from signnav.errors import MapFormatError
from signnav.world.cells import Cell, CellKind
from signnav.world.grid import GridMap, MapDefaults
from signnav.world.levels import LINK_KINDS, Level, LevelCell, Link, LinkKind, MultiLevelMap

__all__ = ["LinkEnd", "LinkSpec", "parse_link", "stack_levels"]

#: How far (in cells) two frames' lattices may disagree before a floor is refused.
_LATTICE_TOL = 0.05


@dataclass(frozen=True, slots=True)
class LinkEnd:
    """One floor's end of a link: a cell of the stacked grid, or a point in metres."""

    floor: int
    cell: Cell | None = None
    xy: tuple[float, float] | None = None


@dataclass(frozen=True, slots=True)
class LinkSpec:
    """Stairs or a lift to add: its kind, its cost in steps a floor, its ends."""

    kind: LinkKind
    cost: int
    ends: tuple[LinkEnd, ...]


_END = re.compile(r"^(-?\d+)(@|:)(-?[\d.eE+-]+),(-?[\d.eE+-]+)$")


def parse_link(text: str) -> LinkSpec:
    """``"lift:5 1@3.2,4.5 2@3.2,4.5"`` (metres) or ``"stairs:12 1:40,7 2:40,7"``
    (cells, row then column): kind, cost a floor, then one end a floor."""
    parts = text.split()
    head = parts[0].split(":") if parts else [""]
    kinds = ", ".join(LINK_KINDS)
    if len(head) != 2 or head[0] not in LINK_KINDS:
        raise MapFormatError(f"link {text!r}: start with KIND:COST ({kinds}; the steps a "
                             "floor), e.g. 'lift:5 1@3.2,4.5 2@3.2,4.5'")
    try:
        cost = int(head[1])
    except ValueError:
        cost = 0
    if cost < 1:
        raise MapFormatError(f"link {text!r}: the cost is a whole number of steps >= 1, "
                             f"got {head[1]!r}")
    ends = []
    for part in parts[1:]:
        m = _END.match(part)
        if m is None:
            raise MapFormatError(f"link {text!r}: an end is FLOOR@X,Y (metres) or "
                                 f"FLOOR:ROW,COL (a cell), got {part!r}")
        floor = int(m.group(1))
        try:
            a, b = float(m.group(3)), float(m.group(4))
        except ValueError:
            raise MapFormatError(f"link {text!r}: {part!r} is not two numbers") from None
        if m.group(2) == "@":
            if not (math.isfinite(a) and math.isfinite(b)):
                raise MapFormatError(f"link {text!r}: {part!r} is not a point")
            ends.append(LinkEnd(floor, xy=(a, b)))
        else:
            if not (a.is_integer() and b.is_integer()):
                raise MapFormatError(f"link {text!r}: a cell is two whole numbers, got {part!r}")
            ends.append(LinkEnd(floor, cell=(int(a), int(b))))
    if len(ends) < 2:
        raise MapFormatError(f"link {text!r}: a link joins at least two floors (one end each)")
    return LinkSpec(kind=head[0], cost=cost, ends=tuple(ends))


def _frame(grid_map: GridMap) -> tuple[float, float, float, float] | None:
    frame = grid_map.meta.get("frame")
    if not isinstance(frame, dict):
        return None
    try:
        x, y, yaw = (float(v) for v in frame["origin"])
        return float(frame["resolution"]), x, y, yaw
    except (KeyError, TypeError, ValueError):
        return None


def _place(maps: Sequence[GridMap], names: Sequence[str]
           ) -> tuple[list[tuple[int, int]], tuple[int, int], dict[str, Any] | None]:
    """Each floor's (row, col) offset in the shared grid, its size, and its frame."""
    frames = [_frame(m) for m in maps]
    if all(f is not None for f in frames):
        res, _, _, yaw = frames[0]  # type: ignore[misc]
        for f, name in zip(frames, names, strict=True):
            assert f is not None
            if not math.isclose(f[0], res, rel_tol=1e-6):
                raise MapFormatError(f"{name}: its cells are {f[0]:g} m, the first floor's "
                                     f"{res:g} m; stacked floors share one resolution")
            if not math.isclose(f[3], yaw, abs_tol=1e-6):
                raise MapFormatError(f"{name}: its frame turns {f[3]:g} rad, the first "
                                     f"floor's {yaw:g} rad; stacked floors share one heading")
        if abs(yaw) > 1e-9:
            raise MapFormatError(f"{names[0]}: a turned frame (yaw {yaw:g} rad) cannot be "
                                 "stacked; give the floors' maps unturned")
        lefts = [f[1] / res for f in frames if f is not None]
        bottoms = [f[2] / res for f in frames if f is not None]
        for lf, b, name in zip(lefts, bottoms, names, strict=True):
            off = (lf - lefts[0], b - bottoms[0])
            if any(abs(v - round(v)) > _LATTICE_TOL for v in off):
                raise MapFormatError(f"{name}: its origin is off the first floor's grid by "
                                     "a fraction of a cell; stacked floors share one grid")
        left = min(lefts)
        top = max(b + m.shape[0] for b, m in zip(bottoms, maps, strict=True))
        offsets = [(round(top - (b + m.shape[0])), round(lf - left))
                   for lf, b, m in zip(lefts, bottoms, maps, strict=True)]
        rows = max(r + m.shape[0] for (r, _), m in zip(offsets, maps, strict=True))
        cols = max(c + m.shape[1] for (_, c), m in zip(offsets, maps, strict=True))
        frame = {"resolution": res, "origin": [left * res, (top - rows) * res, 0.0],
                 "source": str(maps[0].meta["frame"].get("source", "nav2"))}
        return offsets, (rows, cols), frame
    shape = maps[0].shape
    for m, name in zip(maps, names, strict=True):
        if m.shape != shape:
            raise MapFormatError(
                f"{name} is {m.shape[0]} x {m.shape[1]} but {names[0]} is {shape[0]} x "
                f"{shape[1]}: floors without a metric frame (meta.frame) must be of one "
                "size to be stacked")
    return [(0, 0)] * len(maps), shape, None


def _padded(m: GridMap, offset: tuple[int, int], shape: tuple[int, int],
            frame: dict[str, Any] | None) -> GridMap:
    dr, dc = offset
    if (dr, dc) == (0, 0) and m.shape == shape:
        return m if frame is None else replace(m, meta={**m.meta, "frame": frame})
    kinds = np.full(shape, CellKind.WALL, dtype=np.int8)
    kinds[dr:dr + m.shape[0], dc:dc + m.shape[1]] = m.kinds
    labels = {(r + dr, c + dc): lab for (r, c), lab in m.labels.items()}
    start = m.defaults.start
    defaults = replace(m.defaults, start=None if start is None else (start[0] + dr,
                                                                     start[1] + dc))
    # The nav2 pixel record is of the unpadded image: it does not describe this grid.
    meta = {k: v for k, v in m.meta.items() if k != "nav2"}
    if frame is not None:
        meta["frame"] = frame
    return GridMap(name=m.name, kinds=kinds, labels=labels, defaults=defaults, meta=meta)


def _nearest_free(m: GridMap, cell: Cell) -> Cell | None:
    free = np.argwhere(m.free)
    if not len(free):
        return None
    d = np.abs(free - np.asarray(cell)).sum(axis=1)
    r, c = free[int(np.argmin(d))]
    return int(r), int(c)


def stack_levels(floors: Sequence[tuple[int, GridMap]], links: Sequence[LinkSpec], *,
                 name: str, names: Sequence[str] | None = None) -> MultiLevelMap:
    """The building of ``floors`` (floor number, map; any order) joined by ``links``.

    ``names`` name each floor's source in errors (default the maps' names). The start is
    the lowest floor's, if it has one.
    """
    if len(floors) < 2:
        raise MapFormatError("a building of levels needs at least two floors' maps")
    order = sorted(range(len(floors)), key=lambda i: floors[i][0])
    numbers = [floors[i][0] for i in order]
    for a, b in pairwise(numbers):
        if a == b:
            raise MapFormatError(f"floor {a} is given twice")
    maps = [floors[i][1] for i in order]
    labels = [names[i] if names is not None else floors[i][1].name for i in order]
    offsets, shape, frame = _place(maps, labels)
    padded = [_padded(m, off, shape, frame) for m, off in zip(maps, offsets, strict=True)]
    levels = tuple(Level(floor=f, map=m) for f, m in zip(numbers, padded, strict=True))
    built = []
    for k, spec in enumerate(links):
        cells: list[LevelCell] = []
        for end in spec.ends:
            if end.floor not in numbers:
                raise MapFormatError(f"link {k + 1}: floor {end.floor} is not one of the "
                                     f"building's ({', '.join(map(str, numbers))})")
            lv = numbers.index(end.floor)
            m = padded[lv]
            if end.cell is not None:
                cell = end.cell
            else:
                assert end.xy is not None
                if frame is None:
                    raise MapFormatError(f"link {k + 1}: floor {end.floor}'s end is in metres "
                                         "but the floors have no metric frame; give a cell "
                                         "(FLOOR:ROW,COL)")
                from signnav.world.nav2 import world_to_cell

                cell = world_to_cell(m, *end.xy)
            where = f"link {k + 1} ({spec.kind}) on floor {end.floor}"
            if not (0 <= cell[0] < shape[0] and 0 <= cell[1] < shape[1]):
                raise MapFormatError(f"{where}: cell {list(cell)} is outside the "
                                     f"{shape[0]} x {shape[1]} grid")
            if not m.is_free(cell):
                near = _nearest_free(m, cell)
                hint = f" (the nearest free cell is {list(near)})" if near else ""
                raise MapFormatError(f"{where}: cell {list(cell)} is a "
                                     f"{CellKind(int(m.kinds[cell])).name.lower()}, not free "
                                     f"floor{hint}")
            if any(lv == seen for seen, _ in cells):
                raise MapFormatError(f"link {k + 1} names floor {end.floor} twice")
            cells.append((lv, cell))
        cells.sort(key=lambda lc: lc[0])
        built.append(Link(kind=spec.kind, cost=spec.cost, cells=tuple(cells)))
    first = padded[0]
    defaults = MapDefaults(view=first.defaults.view, horizon=first.defaults.horizon,
                           start=first.defaults.start)
    meta: dict[str, Any] = {"generator": {"stacked": list(labels)}}
    if frame is not None:
        meta["frame"] = frame
    try:
        return MultiLevelMap(name=name, levels=levels, links=tuple(built), defaults=defaults,
                             start_level=0, meta=meta)
    except ValueError as exc:
        raise MapFormatError(str(exc)) from None
