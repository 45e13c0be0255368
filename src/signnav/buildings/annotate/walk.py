"""Numbering an annotated plan as its owner would: the corridors' skeleton walked from
the lobby, straight on at junctions, so numbers run along each corridor (odd on one
side, even on the other) and continue into the next; ``wings`` numbering gives every
branch of the walk with enough rooms its own hundred. Sign sites are the skeleton's
junctions (one a cluster), starts its junctions and ends.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.annotate.morphology import neighbours8, prune, skeleton, watershed
from signnav.buildings.floor import RoomSlot
from signnav.buildings.layouts import Plan, Rect, Segment
from signnav.buildings.numbering import NumberingBlock, number_rooms
from signnav.world.cells import Cell

__all__ = ["Numbering", "number_plan"]

Numbering = Literal["sequential", "odd-even", "wings"]
_SQUARE = np.ones((3, 3), dtype=bool)
_STEPS = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]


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
        nxt = [(cell[0] + dr, cell[1] + dc) for dr, dc in _STEPS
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
    wing = {b: b for b in set(room_branch.values()) | set(parent) | set(parent.values())}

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


def _branch_parents(order: NDArray[np.int32], branch: NDArray[np.int32]
                    ) -> tuple[dict[int, int], dict[int, int]]:
    """(branch -> the branch it turns off from (the earliest-visited neighbour's),
    branch -> the visit index where it turns off)."""
    parent: dict[int, int] = {}
    attach: dict[int, int] = {}
    rows, cols = order.shape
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
        attach[b] = int(min(nb)[0]) if nb else int(order[r, c])
    return parent, attach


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


def _first(skel: NDArray[np.bool_], corridor: NDArray[np.bool_], lobby: Cell) -> Cell:
    """Where numbering starts: the end of the skeleton nearest the lobby along the
    corridors (so a corridor is numbered from one end to the other), the lobby on a
    ring with no end."""
    from signnav.planning.bfs import bfs_distances

    ends = np.argwhere(skel & (neighbours8(skel) == 1))
    if not len(ends):
        return lobby
    dist = bfs_distances(corridor, [lobby])
    reach = [(int(dist[r, c]), int(r), int(c)) for r, c in ends if dist[r, c] >= 0]
    if not reach:
        return lobby
    _d, r, c = min(reach)
    return (r, c)


def number_plan(corridor: NDArray[np.bool_], front: dict[Cell, Cell], *, numbering: Numbering,
                start: int, prefix: str, cell_m: float) -> tuple[Plan, dict[Cell, str]]:
    """The plan (lobby, sign sites, starts, one segment a wing) and the room ids."""
    clearance = ndimage.distance_transform_edt(corridor)
    skel = prune(skeleton(corridor), max(2, round(1.5 / cell_m)))
    skel_cells = np.argwhere(skel)
    best = skel_cells[int(clearance[skel].argmax())]
    lobby = (int(best[0]), int(best[1]))
    order, branch, heading = _walk(skel, _first(skel, corridor, lobby))
    ids = np.where(skel, np.arange(skel.size).reshape(skel.shape) + 1, 0)
    # each corridor cell's nearest skeleton cell, along the corridor (a flood from all)
    nearest = watershed(np.zeros(skel.shape), ids.astype(np.int32), corridor) - 1

    parent, attach = _branch_parents(order, branch)
    size = np.bincount(branch[branch >= 0].ravel())
    spur = max(3, round(3.0 / cell_m))  # a branch this short is a bay of its corridor
    doors = list(front)
    places: list[tuple[Literal["left", "right"], int]] = []
    room_branch: dict[int, int] = {}
    for k, d in enumerate(doors):
        f = front[d]
        at = divmod(int(nearest[f]), skel.shape[1])
        if order[at] < 0:  # a skeleton piece the walk did not reach
            at = (int(skel_cells[0][0]), int(skel_cells[0][1]))
        hr, hc = heading[at]
        vr, vc = d[0] - at[0], d[1] - at[1]
        b = int(branch[at])
        # a room on a short spur takes its place where the spur leaves its corridor
        along = attach[b] if b in attach and size[b] <= spur else int(order[at])
        places.append(("left" if hr * vc - hc * vr > 0 else "right",
                       along * 4096 + int(order[at]) % 4096))
        room_branch[k] = b if b not in attach or size[b] > spur else parent[b]
    wing_of = _wings(room_branch, parent) if numbering == "wings" else \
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
    if numbering == "wings":
        blocks = [NumberingBlock(wings=(seg.wing,), scheme="odd-even",
                                 start=(i + 1) * 100 + start % 100, prefix=prefix)
                  for i, seg in enumerate(segments)]
    else:
        blocks = [NumberingBlock(wings=tuple(s.wing for s in segments),
                                 scheme="sequential" if numbering == "sequential"
                                 else "odd-even", start=start, prefix=prefix)]
    junctions = skel & (neighbours8(skel) >= 3)
    sites = _sites(junctions, lobby, spacing=max(3, round(2.0 / cell_m)))
    ends = [(int(r), int(c)) for r, c in np.argwhere(skel & (neighbours8(skel) == 1))]
    plan = Plan((rows, cols), segments, (), lobby, tuple(sites), tuple([*sites, *ends]))
    return plan, number_rooms(plan, slots, blocks)
