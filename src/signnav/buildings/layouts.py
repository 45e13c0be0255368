"""Building layouts: where the corridors, lobbies and sign sites of a floor go.

A layout is a pure function ``(shape, **params) -> Plan``. It only decides geometry in
corridor terms; :mod:`signnav.buildings.floor` carves rooms along the corridors and
:mod:`signnav.buildings.numbering` names them. Each corridor is a :class:`Segment`
walked in one heading, which fixes the order rooms are numbered in and which side of
it is "left" (odd numbers in the odd/even scheme).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

from signnav.registry import Registry
from signnav.world.cells import Cell

__all__ = ["LAYOUTS", "Compass", "Plan", "Rect", "Segment"]

#: The way a corridor is walked, as a compass point (north is up).
Compass = Literal["N", "S", "E", "W"]
Sides = Literal["both", "left", "right", "none"]


@dataclass(frozen=True, slots=True)
class Rect:
    """Rows ``[r0, r1)`` and columns ``[c0, c1)``."""

    r0: int
    r1: int
    c0: int
    c1: int

    @property
    def centre(self) -> Cell:
        return ((self.r0 + self.r1 - 1) // 2, (self.c0 + self.c1 - 1) // 2)


@dataclass(frozen=True, slots=True)
class Segment:
    """A straight corridor, walked in ``heading``; rooms line the ``sides`` given."""

    wing: str
    heading: Compass
    rect: Rect
    sides: Sides = "both"

    @property
    def horizontal(self) -> bool:
        return self.heading in ("E", "W")


@dataclass(frozen=True, slots=True)
class Plan:
    """A floor's geometry before rooms: corridors, open areas, lobby and sign sites.

    Attributes:
        shape: (rows, cols) of the map.
        segments: Corridors in numbering order.
        open_areas: Lobbies and plazas carved free (rooms line them only via segments).
        lobby: Where the elevators are: the default start and always a sign site.
        sign_sites: Candidate sign cells other than the lobby (junctions, wing entrances).
        starts: Extra realistic start cells (corridor ends, wing entrances).
    """

    shape: tuple[int, int]
    segments: tuple[Segment, ...]
    open_areas: tuple[Rect, ...]
    lobby: Cell
    sign_sites: tuple[Cell, ...]
    starts: tuple[Cell, ...] = field(default=())


LayoutFn = Callable[..., Plan]
LAYOUTS: Registry[LayoutFn] = Registry("layout")


def _h(r0: int, c0: int, c1: int, w: int) -> Rect:
    return Rect(r0, r0 + w, c0, c1)


def _v(c0: int, r0: int, r1: int, w: int) -> Rect:
    return Rect(r0, r1, c0, c0 + w)


def _mid(a: int, w: int) -> int:
    return a + (w - 1) // 2


@LAYOUTS.register("corridor")
def corridor(shape: tuple[int, int], *, row: int, width: int, margin: int = 1) -> Plan:
    """One straight double-loaded corridor running east, lobby in the middle."""
    _rows, cols = shape
    rect = _h(row, margin, cols - margin, width)
    lobby = (_mid(row, width), cols // 2)
    ends = ((_mid(row, width), margin), (_mid(row, width), cols - margin - 1))
    return Plan(shape, (Segment("main", "E", rect),), (), lobby, ends, ends)


@LAYOUTS.register("h")
def h_shape(shape: tuple[int, int], *, west: int, east: int, bar: int, width: int,
            margin: int = 1, lobby_half: tuple[int, int] = (0, 0)) -> Plan:
    """Two parallel north-south wings joined by a crossbar, lobby mid-bar.

    Walking order: down the west wing, east along the bar, down the east wing.
    ``lobby_half`` (rows, cols) widens the bar's middle into a lobby.
    """
    rows, _cols = shape
    top, bottom = margin, rows - margin
    bar_rect = _h(bar, west + width, east, width)
    mid_c = (west + width + east) // 2
    lobby = (_mid(bar, width), mid_c)
    areas: tuple[Rect, ...] = ()
    if lobby_half[0] or lobby_half[1]:
        areas = (Rect(bar - lobby_half[0], bar + width + lobby_half[0],
                      mid_c - lobby_half[1], mid_c + lobby_half[1] + 1),)
    segs = (
        Segment("west", "S", _v(west, top, bottom, width)),
        Segment("bar", "E", bar_rect),
        Segment("east", "S", _v(east, top, bottom, width)),
    )
    jw = (_mid(bar, width), _mid(west, width))
    je = (_mid(bar, width), _mid(east, width))
    starts = (jw, je, (top, _mid(west, width)), (bottom - 1, _mid(east, width)),
              (bottom - 1, _mid(west, width)), (top, _mid(east, width)))
    return Plan(shape, segs, areas, lobby, (jw, je), starts)


@LAYOUTS.register("ladder")
def ladder(shape: tuple[int, int], *, rails: list[int], rungs: list[int], width: int,
           margin: int = 1) -> Plan:
    """Parallel east-west hallways (rails) joined by north-south connectors (rungs)."""
    _rows, cols = shape
    segs: list[Segment] = []
    for i, r in enumerate(rails):
        segs.append(Segment(f"rail{i + 1}", "E", _h(r, margin, cols - margin, width)))
    for j, c in enumerate(rungs):
        for i in range(len(rails) - 1):
            segs.append(Segment(f"rung{j + 1}", "S", _v(c, rails[i] + width, rails[i + 1], width)))
    sites = tuple((_mid(r, width), _mid(c, width)) for r in rails for c in rungs)
    lobby = sites[len(sites) // 2] if sites else (_mid(rails[0], width), cols // 2)
    return Plan(shape, tuple(segs), (), lobby, tuple(s for s in sites if s != lobby), sites)


@LAYOUTS.register("plaza")
def plaza(shape: tuple[int, int], *, plaza: list[int], width: int, spine: int,
          margin: int = 1) -> Plan:
    """An open plaza (``plaza`` = r0, r1, c0, c1) with a corridor north and south of it."""
    rows, _cols = shape
    p = Rect(*plaza)
    segs = (
        Segment("north", "S", _v(spine, margin, p.r0, width)),
        Segment("plaza-n", "E", Rect(p.r0, p.r0 + 1, p.c0, p.c1), "left"),
        Segment("plaza-e", "S", Rect(p.r0, p.r1, p.c1 - 1, p.c1), "left"),
        Segment("plaza-s", "W", Rect(p.r1 - 1, p.r1, p.c0, p.c1), "left"),
        Segment("plaza-w", "N", Rect(p.r0, p.r1, p.c0, p.c0 + 1), "left"),
        Segment("south", "S", _v(spine, p.r1, rows - margin, width)),
    )
    lobby = p.centre
    sites = ((p.r0, _mid(spine, width)), (p.r1 - 1, _mid(spine, width)))
    starts = ((margin, _mid(spine, width)), (rows - margin - 1, _mid(spine, width)), *sites)
    return Plan(shape, segs, (p,), lobby, sites, starts)


@LAYOUTS.register("l")
def l_shape(shape: tuple[int, int], *, wing: int, arms: list[int], width: int,
            connectors: list[int], margin: int = 1) -> Plan:
    """A north-south wing at column ``wing`` turning into east-west ``arms`` at its foot.

    The wing runs from the top down to the last arm; every arm runs east from the wing
    to the far edge; ``connectors`` (columns) join neighbouring arms. Numbering walks
    down the wing and on along the first listed arm, so numbers continue round the corner.
    """
    _rows, cols = shape
    last = max(arms)
    segs: list[Segment] = [Segment("wing", "S", _v(wing, margin, last + width, width))]
    for i, r in enumerate(arms):
        segs.append(Segment(f"arm{i + 1}", "E", _h(r, wing + width, cols - margin, width)))
    top_arm, bottom_arm = min(arms), max(arms)
    for j, c in enumerate(connectors):
        segs.append(Segment(f"link{j + 1}", "S", _v(c, top_arm + width, bottom_arm, width)))
    sites: list[Cell] = [(_mid(r, width), _mid(wing, width)) for r in arms]
    for c in connectors:
        sites += [(_mid(r, width), _mid(c, width)) for r in (top_arm, bottom_arm)]
    lobby = sites[0]
    starts = (*sites, (margin, _mid(wing, width)),
              *((_mid(r, width), cols - margin - 1) for r in arms))
    return Plan(shape, tuple(segs), (), lobby, tuple(sites[1:]), starts)


@LAYOUTS.register("t")
def t_shape(shape: tuple[int, int], *, main: int, branches: list[int], width: int,
            margin: int = 1, lobby_half: tuple[int, int] = (0, 0)) -> Plan:
    """A north-south main corridor with east-west branches crossing it (a T, or a comb).

    Walking order: up the main corridor from the lobby at its foot, then each branch
    west half (walked west) and east half (walked east).
    """
    rows, cols = shape
    segs: list[Segment] = [Segment("main", "N", _v(main, margin, rows - margin, width))]
    sites: list[Cell] = []
    for i, r in enumerate(branches):
        segs.append(Segment(f"branch{i + 1}-west", "W", _h(r, margin, main, width)))
        segs.append(Segment(f"branch{i + 1}-east", "E", _h(r, main + width, cols - margin, width)))
        sites.append((_mid(r, width), _mid(main, width)))
    lobby = (rows - margin - 1 - lobby_half[0], _mid(main, width))
    areas: tuple[Rect, ...] = ()
    if lobby_half[0] or lobby_half[1]:
        areas = (Rect(rows - margin - 2 * lobby_half[0] - 1, rows - margin,
                      main - lobby_half[1], main + width + lobby_half[1]),)
    starts = (*sites, *((_mid(r, width), margin) for r in branches),
              *((_mid(r, width), cols - margin - 1) for r in branches), (margin, _mid(main, width)))
    return Plan(shape, tuple(segs), areas, lobby, tuple(sites), starts)


@LAYOUTS.register("office")
def office(shape: tuple[int, int], *, ring: list[int], width: int, cross: bool = True,
           lobby_half: tuple[int, int] = (0, 0), direction: Literal["cw", "ccw"] = "cw") -> Plan:
    """A ring (loop) corridor with rooms inside and out; optionally a cross of corridors
    through the core meeting at the elevator lobby. ``ring`` = top, bottom, left, right
    (the first row/column of each ring corridor). The ring is numbered clockwise
    (``direction="cw"``) from the top-left corner.
    """
    top, bottom, left, right = ring
    w = width
    cw = direction == "cw"
    ring_segs = [
        Segment("ring", "E" if cw else "W", _h(top, left, right + w, w)),
        Segment("ring", "S" if cw else "N", _v(right, top + w, bottom, w)),
        Segment("ring", "W" if cw else "E", _h(bottom, left, right + w, w)),
        Segment("ring", "N" if cw else "S", _v(left, top + w, bottom, w)),
    ]
    if not cw:
        ring_segs = [ring_segs[0], ring_segs[3], ring_segs[2], ring_segs[1]]
    mid_r = (top + bottom) // 2
    mid_c = (left + right) // 2
    segs = list(ring_segs)
    sites: list[Cell] = [(_mid(top, w), _mid(left, w)), (_mid(top, w), _mid(right, w)),
                         (_mid(bottom, w), _mid(right, w)), (_mid(bottom, w), _mid(left, w))]
    areas: tuple[Rect, ...] = ()
    lobby = (_mid(mid_r, w), _mid(mid_c, w))
    if cross:
        segs += [
            Segment("north", "N", _v(mid_c, top + w, mid_r, w)),
            Segment("south", "S", _v(mid_c, mid_r + w, bottom, w)),
            Segment("west", "W", _h(mid_r, left + w, mid_c, w)),
            Segment("east", "E", _h(mid_r, mid_c + w, right, w)),
        ]
        sites += [(_mid(top, w), _mid(mid_c, w)), (_mid(bottom, w), _mid(mid_c, w)),
                  (_mid(mid_r, w), _mid(left, w)), (_mid(mid_r, w), _mid(right, w))]
        # the crossing itself (no segment covers it), widened into a lobby if asked
        areas = (Rect(mid_r - lobby_half[0], mid_r + w + lobby_half[0],
                      mid_c - lobby_half[1], mid_c + w + lobby_half[1]),)
    else:
        lobby = sites[0]
    return Plan(shape, tuple(segs), areas, lobby, tuple(s for s in sites if s != lobby),
                tuple(sites))


@LAYOUTS.register("u")
def u_shape(shape: tuple[int, int], *, west: int, east: int, bar: int, width: int,
            margin: int = 1) -> Plan:
    """A U: two north-south wings joined by a bar along their feet, lobby mid-bar.

    Walking order: down the west wing, east along the bar, up the east wing, so numbers
    run round the U.
    """
    top = margin
    segs = (
        Segment("west", "S", _v(west, top, bar, width)),
        Segment("bar", "E", _h(bar, west, east + width, width)),
        Segment("east", "N", _v(east, top, bar, width)),
    )
    jw, je = (_mid(bar, width), _mid(west, width)), (_mid(bar, width), _mid(east, width))
    lobby = (_mid(bar, width), (west + east + width) // 2)
    starts = (jw, je, (top, _mid(west, width)), (top, _mid(east, width)))
    return Plan(shape, segs, (), lobby, (jw, je), starts)


@LAYOUTS.register("courtyard")
def courtyard(shape: tuple[int, int], *, ring: list[int], width: int,
              spurs: list[str] | None = None, margin: int = 1) -> Plan:
    """A corridor round an open atrium (courtyard): rooms line the outer side only, the
    atrium inside is open floor; ``spurs`` (``N``, ``S``, ``E``, ``W``) add a corridor from
    the middle of that side out to the edge. ``ring`` = top, bottom, left, right.
    Numbered clockwise from the top-left corner, then the spurs in the order given.
    """
    rows, cols = shape
    top, bottom, left, right = ring
    w = width
    segs = [
        Segment("ring", "E", _h(top, left, right + w, w), "left"),
        Segment("ring", "S", _v(right, top + w, bottom, w), "left"),
        Segment("ring", "W", _h(bottom, left, right + w, w), "left"),
        Segment("ring", "N", _v(left, top + w, bottom, w), "left"),
    ]
    atrium = Rect(top + w, bottom, left + w, right)
    mid_r, mid_c = (top + bottom) // 2, (left + right) // 2
    sites: list[Cell] = [(_mid(top, w), _mid(left, w)), (_mid(top, w), _mid(right, w)),
                         (_mid(bottom, w), _mid(right, w)), (_mid(bottom, w), _mid(left, w))]
    starts: list[Cell] = list(sites)
    for side in spurs or []:
        if side == "N":
            segs.append(Segment("spur-n", "N", _v(mid_c, margin, top, w)))
            sites.append((_mid(top, w), _mid(mid_c, w)))
            starts.append((margin, _mid(mid_c, w)))
        elif side == "S":
            segs.append(Segment("spur-s", "S", _v(mid_c, bottom + w, rows - margin, w)))
            sites.append((_mid(bottom, w), _mid(mid_c, w)))
            starts.append((rows - margin - 1, _mid(mid_c, w)))
        elif side == "E":
            segs.append(Segment("spur-e", "E", _h(mid_r, right + w, cols - margin, w)))
            sites.append((_mid(mid_r, w), _mid(right, w)))
            starts.append((_mid(mid_r, w), cols - margin - 1))
        elif side == "W":
            segs.append(Segment("spur-w", "W", _h(mid_r, margin, left, w)))
            sites.append((_mid(mid_r, w), _mid(left, w)))
            starts.append((_mid(mid_r, w), margin))
        else:
            raise TypeError(f"spurs take N, S, E or W, not {side!r}")
    lobby = atrium.centre
    return Plan(shape, tuple(segs), (atrium,), lobby, tuple(sites), tuple(starts))
