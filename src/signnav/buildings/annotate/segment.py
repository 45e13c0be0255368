"""The floor of a plan, and its rooms and corridors (at a working resolution of about
0.1 m a pixel).

**Floor.** The outside is what the image border reaches through openings wider than an
entrance (``ENTRANCE_M``): the building's own entrances do not let it in. Slivers
thinner than ``SLIVER_M`` (laser rays through open doors, hollow walls of a drawing)
go, and so does any floor not connected to the building's main (largest) part: it is
reported, not kept as floor nobody can reach.

**Regions** (the distance-transform watershed of room segmentation, as in ROS's
``ipa_room_segmentation``): the floor eroded to ``0.6 * door_width`` falls apart at the
doorways; each part left seeds a region, grown back over the floor by a watershed of
the distance to the walls, so regions meet at the narrowest line of each doorway.

**Rooms and corridors** (the region graph: who opens onto whom). A region *hangs* off the
building when taking it away cuts the regions behind it off the main (largest) region;
with those it forms a candidate room. A candidate of at most ``max_room_m2`` is a room
(several regions of it a suite), unless it is long and thin and has others hanging off
it (a corridor with rooms on it: "a corridor is long, thin and connects"). A region on a
loop (a room with two doors) is a room when it is compact and small; the rest is the
hub: corridors and halls.

**Wide openings.** Wards, open-plan offices and labs open onto a corridor wider than a
door. Inside the hub, areas wider than the corridors (an opening by a disc of
``1.3 x`` the corridors' half width) seed regions of their own and are judged as above,
provided they meet the corridors over at most ``MAX_OPENING_M``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.annotate.morphology import skeleton, watershed

__all__ = ["ENTRANCE_M", "MAX_OPENING_M", "SLIVER_M", "Floor", "Segmentation", "clean_floor",
           "segment"]

#: The outside comes in through openings wider than this (m), an entrance's width.
ENTRANCE_M = 2.0
#: Free space thinner than this (m) is a sliver (a laser ray, a hollow wall).
SLIVER_M = 0.4
#: A room may open onto the corridors over at most this many metres.
MAX_OPENING_M = 4.0
#: A region at least this many times longer than wide is corridor-like (see ``_long``).
_LONG = 4.0
_CROSS = ndimage.generate_binary_structure(2, 1)


@dataclass(frozen=True, slots=True)
class Floor:
    """The building's floor at the working resolution, and what was taken away (pixels):
    the outside, slivers, and floor not connected to the main part."""

    floor: NDArray[np.bool_]
    outside: int
    slivers: int
    detached: int


@dataclass(frozen=True, slots=True)
class Segmentation:
    """Regions (labels > 0 on the floor), the rooms as sets of region labels, and the
    hub's labels (corridors and halls)."""

    labels: NDArray[np.int32]
    rooms: list[frozenset[int]]
    hub: frozenset[int]


def _within(mask: NDArray[np.bool_], radius: float) -> NDArray[np.bool_]:
    """Pixels within ``radius`` of ``mask`` (a dilation by a disc, by distance transform)."""
    if not mask.any():
        return np.zeros(mask.shape, dtype=bool)
    out: NDArray[np.bool_] = ndimage.distance_transform_edt(~mask) <= radius
    return out


def _open(mask: NDArray[np.bool_], radius: float) -> NDArray[np.bool_]:
    """Morphological opening by a disc of ``radius`` pixels."""
    core = ndimage.distance_transform_edt(mask) > radius
    return _within(core, radius) & mask


def largest(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """The largest 4-connected part of ``mask``."""
    labels, n = ndimage.label(mask, _CROSS)
    if n == 0:
        return mask.copy()
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    out: NDArray[np.bool_] = labels == int(sizes.argmax())
    return out


def clean_floor(free: NDArray[np.bool_], cell_m: float) -> Floor:
    """The building's floor in ``free`` (pixels ``cell_m`` metres wide): outside, slivers
    and detached pieces taken away."""
    total = int(free.sum())
    r = ENTRANCE_M / 2.0 / cell_m
    core = ndimage.distance_transform_edt(free) > r
    labels, _n = ndimage.label(core, _CROSS)
    edge = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    edge = edge[edge > 0]
    inside = free
    if len(edge):
        outside = _within(np.isin(labels, edge), r + 1.5) & free
        # a building whose floor runs off the image everywhere keeps it
        if (free & ~outside).sum() >= 0.02 * total:
            inside = free & ~outside
    n_outside = total - int(inside.sum())
    solid = _open(inside, max(1.0, SLIVER_M / 2.0 / cell_m))
    main = largest(solid)
    return Floor(floor=main, outside=n_outside, slivers=int(inside.sum() - solid.sum()),
                 detached=int(solid.sum() - main.sum()))


def segment(floor: NDArray[np.bool_], cell_m: float, *, door_width: float,
            max_room_m2: float, corridor_m: float | None) -> Segmentation:
    """Rooms and corridors of ``floor`` (see the module's notes)."""
    dist = ndimage.distance_transform_edt(floor)
    seeds, _n = ndimage.label(dist > 0.6 * door_width / cell_m, _CROSS)
    seeds = _drop_small(seeds, max(4, round(0.25 / cell_m ** 2)))
    labels = watershed(-dist, seeds, floor).astype(np.int32)
    labels = _fill(labels, floor)
    max_room = max_room_m2 / cell_m ** 2
    rooms, hub = _classify(labels, dist, max_room)
    if corridor_m is None:
        corridor_m = _corridor_width(np.isin(labels, sorted(hub)), dist) * cell_m
    labels, rooms, hub = _wide_rooms(labels, dist, rooms, hub, cell_m=cell_m,
                                     door_width=door_width, max_room=max_room,
                                     corridor_m=corridor_m)
    return Segmentation(labels=labels, rooms=rooms, hub=hub)


def _drop_small(seeds: NDArray[np.int32], min_size: int) -> NDArray[np.int32]:
    sizes = np.bincount(seeds.ravel())
    keep = sizes >= min_size
    keep[0] = False
    relabel = np.zeros(len(sizes), dtype=np.int32)
    relabel[keep] = np.arange(1, int(keep.sum()) + 1, dtype=np.int32)
    out: NDArray[np.int32] = relabel[seeds]
    return out


def _fill(labels: NDArray[np.int32], floor: NDArray[np.bool_]) -> NDArray[np.int32]:
    """Floor left without a label (a part no seed reached) joins its nearest label."""
    missing = floor & (labels == 0)
    if not missing.any():
        return labels
    if not (labels > 0).any():
        out = np.where(floor, 1, 0).astype(np.int32)
        return out
    _d, (rr, cc) = ndimage.distance_transform_edt(labels == 0, return_indices=True)
    filled = np.where(missing, labels[rr, cc], labels).astype(np.int32)
    return filled


def adjacency(labels: NDArray[np.int32]) -> dict[int, dict[int, int]]:
    """Label -> {touching label: how many 4-neighbour pairs touch} (0 is no label)."""
    pairs = []
    for a, b in ((labels[:, :-1], labels[:, 1:]), (labels[:-1, :], labels[1:, :])):
        ok = (a > 0) & (b > 0) & (a != b)
        pairs.append(np.stack([a[ok], b[ok]], axis=1))
    adj: dict[int, dict[int, int]] = {int(v): {} for v in np.unique(labels) if v > 0}
    both = np.concatenate(pairs)
    if len(both):
        both = np.sort(both, axis=1)
        uniq, counts = np.unique(both, axis=0, return_counts=True)
        for (a, b), k in zip(uniq.tolist(), counts.tolist(), strict=True):
            adj[a][b] = k
            adj[b][a] = k
    return adj


def _cut_off(adj: dict[int, dict[int, int]], core: int, removed: int) -> set[int]:
    """Regions no longer connected to ``core`` once ``removed`` is taken away."""
    seen = {core, removed}
    stack = [core]
    while stack:
        r = stack.pop()
        for s in adj[r]:
            if s not in seen:
                seen.add(s)
                stack.append(s)
    return set(adj) - seen


def _classify(labels: NDArray[np.int32], dist: NDArray[np.float64], max_room: float,
              fixed: tuple[frozenset[int], ...] = (), wide: set[int] | None = None,
              max_contact: float = np.inf) -> tuple[list[frozenset[int]], frozenset[int]]:
    """(rooms, hub) of the region graph (see the module's notes). ``fixed`` rooms stay
    rooms; with ``wide``, only those regions may become new rooms, each touching the
    rest over at most ``max_contact`` pixel sides."""
    adj = adjacency(labels)
    if not adj:
        return [], frozenset()
    n = int(labels.max()) + 1
    area = np.bincount(labels.ravel(), minlength=n).astype(np.float64)
    inside = labels > 0
    # a region's width: four times the median distance to its walls (a strip of width
    # w has median w / 4), robust to the wide spots and laser fans of a scanned corridor
    med = np.ones(n)
    med[1:] = np.maximum(np.asarray(ndimage.median(dist[inside], labels[inside],
                                                   np.arange(1, n))), 0.5)
    taken = set().union(*fixed) if fixed else set()
    core = max((r for r in adj if r not in taken), key=lambda r: (area[r], -r), default=None)
    if core is None:
        return list(fixed), frozenset()

    def long(regions: set[int], ratio: float = _LONG) -> bool:
        size = float(area[sorted(regions)].sum())
        width = 4.0 * float(np.average(med[sorted(regions)], weights=area[sorted(regions)]))
        return size >= ratio * width * width

    live = {r: {s: k for s, k in nb.items() if s not in taken} for r, nb in adj.items()
            if r not in taken}
    candidates: list[tuple[float, int, set[int]]] = []
    for r in live:
        if r == core or (wide is not None and r not in wide):
            continue
        hang = {r} | _cut_off(live, core, r)
        size = float(area[sorted(hang)].sum())
        if size > max_room:
            continue
        rest = {s: k for s, k in live[r].items() if s not in hang}
        if not rest or sum(rest.values()) > max_contact:
            continue
        if len(rest) >= 2 or len(hang) > 1:
            # on a loop, or with rooms of its own: a corridor if long and thin
            if long({r}):
                continue
        elif long({r}, 1.5 * _LONG):
            continue  # a dead-end corridor, not a room
        candidates.append((size, r, hang))
    rooms = list(fixed)
    assigned = set(taken)
    for _size, _r, hang in sorted(candidates, key=lambda t: (-t[0], t[1])):
        if not hang & assigned:
            rooms.append(frozenset(hang))
            assigned |= hang
    hub = frozenset(r for r in adj if r not in assigned)
    return rooms, hub


def _corridor_width(hub: NDArray[np.bool_], dist: NDArray[np.float64]) -> float:
    """The hub's typical width (pixels): twice the median distance on its skeleton."""
    skel = skeleton(hub)
    if not skel.any():
        return 2.0 * float(dist[hub].max()) if hub.any() else 1.0
    return 2.0 * float(np.median(dist[skel]))


def _wide_rooms(labels: NDArray[np.int32], dist: NDArray[np.float64],
                rooms: list[frozenset[int]], hub: frozenset[int], *, cell_m: float,
                door_width: float, max_room: float, corridor_m: float
                ) -> tuple[NDArray[np.int32], list[frozenset[int]], frozenset[int]]:
    """Split the hub's wider-than-corridor areas off as regions and judge them again."""
    if not hub:
        return labels, rooms, hub
    hub_px = np.isin(labels, sorted(hub))
    radius = max(1.3 * corridor_m / 2.0, 0.75 * door_width) / cell_m
    wide = _open(hub_px, radius)
    if not wide.any():
        return labels, rooms, hub
    wide_lab, n_wide = ndimage.label(wide, _CROSS)
    narrow_lab, n_narrow = ndimage.label(hub_px & ~_within(wide, 2.0), _CROSS)
    if n_wide + n_narrow < 2:
        return labels, rooms, hub
    base = int(labels.max())
    markers = np.zeros(labels.shape, dtype=np.int32)
    markers[narrow_lab > 0] = narrow_lab[narrow_lab > 0] + base
    markers[wide_lab > 0] = wide_lab[wide_lab > 0] + base + n_narrow
    split = watershed(-dist, markers, hub_px).astype(np.int32)
    out = np.where(hub_px, split, labels).astype(np.int32)
    out = _fill(np.where(hub_px & (split == 0), 0, out).astype(np.int32), labels > 0)
    new_wide = set(range(base + n_narrow + 1, base + n_narrow + n_wide + 1))
    # rooms of the first pass keep their regions; the hub is judged anew
    rooms2, hub2 = _classify(out, dist, max_room, fixed=tuple(rooms), wide=new_wide,
                             max_contact=MAX_OPENING_M / cell_m)
    return out, rooms2, hub2
