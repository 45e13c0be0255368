"""The floor of a plan, and its rooms and corridors (at a working resolution of about
0.1 m a pixel).

**Floor.** The outside is what the image border reaches through openings wider than an
entrance (``ENTRANCE_M``): the building's own entrances do not let it in. Slivers
thinner than ``SLIVER_M`` (laser rays through open doors, hollow walls of a drawing)
go, and so does any floor not connected to the building's main (largest) part: it is
reported, not kept as floor nobody can reach.

**Shape.** Rooms are judged on the floor with its furniture taken out: obstacles standing
free on the floor (desks, beds, a pillar: holes in the floor of at most
``FURNITURE_M2``) are filled, so they neither split a room nor make its middle look like
a corridor. The fill is for judging shapes only; the floor stays as it was.

**Regions.** The distance to the walls has a ridge along every space and a saddle at
every narrowing between spaces. Its basins (a watershed from every ridge maximum, as in
the distance-transform segmentation of ROS's ``ipa_room_segmentation``) are merged
across each saddle unless the saddle is a *narrowing*: narrower than a door and a half
(``DOOR_SPLIT`` door widths), or than ``NARROWING`` of both spaces it joins (a ward's
2 m opening off a 3 m corridor; an office's door). Each space is then one region.

**Rooms and corridors** (the region graph: who opens onto whom). A region *hangs* off the
building when taking it away cuts the regions behind it off the main (largest) region;
with those it forms a candidate room. A candidate of at most ``max_room_m2`` is a room
(several regions of it a suite), unless it is long and thin and has others hanging off
it (a corridor with rooms on it: "a corridor is long, thin and connects"). A region on a
loop (a room with two doors) is a room unless it is long and thin, provided the corridors
stay connected without it: a room is walled off but for one door, so a region that is
the only way between two parts of the corridors stays corridor.

**Corridors and wide openings.** Wards, open-plan offices and labs open onto a corridor
wider than a door. The corridors are found on the rest's skeleton (the Voronoi graph of
the walls): long runs whose width stays steady (:func:`corridor_lines`), each rebuilt as
the discs its skeleton carries, so a corridor ends at the line of its walls. What lies
off them is judged as above, provided it meets them over at most ``MAX_OPENING_M`` and
is wider than its opening (a bay of a corridor is the corridor's).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.annotate.morphology import prune_spurs, skeleton, watershed

__all__ = ["ENTRANCE_M", "FURNITURE_M2", "MAX_OPENING_M", "SLIVER_M", "Floor",
           "Segmentation", "adjacency", "bridge", "clean_floor", "connected_parts",
           "corridor_lines", "largest", "regions", "segment", "structural_floor"]

#: The outside comes in through openings wider than this (m), an entrance's width.
ENTRANCE_M = 2.0
#: Free space thinner than this (m) is a sliver (a laser ray, a hollow wall).
SLIVER_M = 0.4
#: A room may open onto the corridors over at most this many metres.
MAX_OPENING_M = 4.0
#: Obstacles standing free on the floor up to this size (m2, m across) are furniture.
FURNITURE_M2 = 4.0
FURNITURE_M = 2.5
#: A passage narrower than this many door widths separates two spaces.
DOOR_SPLIT = 1.2
#: A passage narrower than this share of both spaces' widths separates them.
NARROWING = 0.7
#: The smallest room (m2): a store or a washroom.
MIN_ROOM_M2 = 2.0
#: A space with two rooms this large (m2) off it is a hall, not a suite.
HALL_ROOM_M2 = 6.0
#: A corridor is at most this wide (m); wider spaces are halls.
CORRIDOR_MAX_M = 4.5
#: A corridor's skeleton run is at least this long (m) and ``_RUN`` widths.
CORRIDOR_MIN_M = 5.0
#: Widths along a corridor's skeleton stay within this factor.
_STEADY = 1.6
#: Skeleton branches shorter than this (m) are side branches (into rooms and bays), not
#: corridors: a room's depth.
SPUR_M = 6.0
#: A region whose area is this many times its squared width is long (a strip about
#: 6.5 times longer than wide); a corridor's skeleton run is this many widths long.
_LONG = 8.0
_RUN = 4.0
#: A space open along its whole width is still a room when this many times deeper than
#: its opening (a row of offices drawn without their front walls), else a bay.
_DEEP = 1.25
#: A piece whose depth runs within about 45 degrees of its corridor's line continues it.
_AHEAD = 0.7
_CROSS = ndimage.generate_binary_structure(2, 1)
_SQUARE = np.ones((3, 3), dtype=bool)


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


def structural_floor(floor: NDArray[np.bool_], cell_m: float) -> NDArray[np.bool_]:
    """``floor`` with the obstacles that stand free on it filled: holes in it of at most
    :data:`FURNITURE_M2` and :data:`FURNITURE_M` across (a free-standing partition wall
    is longer), the shape a person reads the rooms from."""
    holes = ndimage.binary_fill_holes(floor) & ~floor
    labels, n = ndimage.label(holes, _CROSS)
    if n == 0:
        return floor.copy()
    size = np.bincount(labels.ravel()).astype(np.float64) * cell_m * cell_m
    span = np.zeros(n + 1)
    for i, box in enumerate(ndimage.find_objects(labels), start=1):
        if box is not None:
            span[i] = max(box[0].stop - box[0].start, box[1].stop - box[1].start) * cell_m
    small = (size <= FURNITURE_M2) & (span <= FURNITURE_M)
    small[0] = False
    out: NDArray[np.bool_] = floor | small[labels]
    return out


def segment(floor: NDArray[np.bool_], cell_m: float, *, door_width: float,
            max_room_m2: float) -> Segmentation:
    """Rooms and corridors of ``floor`` (see the module's notes)."""
    shape = structural_floor(floor, cell_m)
    dist = ndimage.distance_transform_edt(shape)
    door = door_width / cell_m
    labels = regions(shape, dist, door_px=door)
    max_room = max_room_m2 / cell_m ** 2
    min_room = MIN_ROOM_M2 / cell_m ** 2
    rooms, hub = _classify(labels, dist, max_room, min_room=min_room)
    labels, rooms, hub = _wide_rooms(labels, dist, rooms, hub, cell_m=cell_m, door_px=door,
                                     max_room=max_room, min_room=min_room)
    labels = np.where(floor, labels, 0).astype(np.int32)
    return Segmentation(labels=labels, rooms=rooms, hub=hub)


def regions(shape: NDArray[np.bool_], dist: NDArray[np.float64], *, door_px: float
            ) -> NDArray[np.int32]:
    """One region a space of ``shape``: the basins of the distance to the walls, merged
    across every saddle that is not a narrowing (see the module's notes)."""
    top_px = ndimage.maximum_filter(dist, size=3)
    peaks, n = ndimage.label(shape & (dist >= top_px) & (dist > 0), _SQUARE)
    if n == 0:
        return shape.astype(np.int32)
    basins = watershed(-dist, peaks.astype(np.int32), shape)
    basins = np.where(shape & (basins == 0), 0, basins).astype(np.int32)
    top = np.zeros(n + 1)
    top[1:] = ndimage.maximum(dist, basins, np.arange(1, n + 1))
    # each pair of touching basins and its saddle: the highest pass between them
    firsts, seconds, passes = [], [], []
    for a, b, da, db in ((basins[:, :-1], basins[:, 1:], dist[:, :-1], dist[:, 1:]),
                         (basins[:-1, :], basins[1:, :], dist[:-1, :], dist[1:, :])):
        ok = (a > 0) & (b > 0) & (a != b)
        firsts.append(np.minimum(a[ok], b[ok]))
        seconds.append(np.maximum(a[ok], b[ok]))
        passes.append(np.minimum(da[ok], db[ok]))
    key = np.concatenate(firsts).astype(np.int64) * (n + 1) + np.concatenate(seconds)
    height = np.concatenate(passes)
    if not len(key):
        return basins
    order = np.lexsort((-height, key))
    key, height = key[order], height[order]
    first = np.ones(len(key), dtype=bool)
    first[1:] = key[1:] != key[:-1]
    key, height = key[first], height[first]
    # merge, highest saddle first (a component tree of the distance's level sets)
    parent = np.arange(n + 1)
    door_r = DOOR_SPLIT * door_px / 2.0

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = int(parent[x])
        return x

    for i in np.argsort(-height, kind="stable"):
        x, y = find(int(key[i] // (n + 1))), find(int(key[i] % (n + 1)))
        if x == y:
            continue
        low = min(top[x], top[y])
        s = float(height[i])
        if low <= door_r or not (s < door_r or s < NARROWING * low):
            parent[y] = x
            top[x] = max(top[x], top[y])
    roots = np.array([find(i) for i in range(n + 1)])
    roots[0] = 0
    _u, relabel = np.unique(roots, return_inverse=True)
    out: NDArray[np.int32] = relabel.astype(np.int32)[basins]
    return out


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


def connected_parts(adj: Mapping[int, Iterable[int]], keep: set[int]) -> list[set[int]]:
    """The connected parts of the regions ``keep``."""
    seen: set[int] = set()
    out = []
    for r in sorted(keep):
        if r in seen:
            continue
        part, stack = {r}, [r]
        seen.add(r)
        while stack:
            x = stack.pop()
            for s in adj[x]:
                if s in keep and s not in seen:
                    seen.add(s)
                    part.add(s)
                    stack.append(s)
        out.append(part)
    return out


def bridge(adj: Mapping[int, Iterable[int]], main: set[int], others: set[int],
           passable: set[int]) -> list[int]:
    """The ``passable`` nodes on a shortest path from ``main`` to any of ``others`` that
    runs through ``passable`` nodes only (empty when there is none)."""
    back: dict[int, int] = {m: m for m in main}
    queue = sorted(main)
    while queue:
        nxt = []
        for x in queue:
            for y in sorted(adj[x]):
                if y in back:
                    continue
                if y in others:
                    path = []
                    while x not in main:
                        path.append(x)
                        x = back[x]
                    return path
                if y in passable:
                    back[y] = x
                    nxt.append(y)
        queue = nxt
    return []


def _connected(adj: dict[int, dict[int, int]], rooms: list[frozenset[int]]
               ) -> list[frozenset[int]]:
    """``rooms`` less those the corridors need: while the hub falls apart, the rooms on
    the shortest way through rooms from its largest part to another go back to it."""
    rooms = list(rooms)
    while True:
        taken = set().union(*rooms) if rooms else set()
        parts = sorted(connected_parts(adj, set(adj) - taken), key=lambda p: (-len(p), min(p)))
        if len(parts) <= 1:
            return rooms
        path = bridge(adj, parts[0], set().union(*parts[1:]), taken)
        if not path:
            return rooms
        rooms = [room for room in rooms if not room & set(path)]


def _classify(labels: NDArray[np.int32], dist: NDArray[np.float64], max_room: float, *,
              min_room: float, fixed: tuple[frozenset[int], ...] = (),
              wide: dict[int, tuple[float, float]] | None = None,
              max_contact: float = np.inf
              ) -> tuple[list[frozenset[int]], frozenset[int]]:
    """(rooms, hub) of the region graph (see the module's notes). ``fixed`` rooms stay
    rooms; with ``wide`` (region -> its depth from the corridors and how wide it opens
    onto them, pixels), only those regions may become new rooms, each opening over at
    most ``max_contact`` pixels, and narrower there than inside or deeper than open."""
    adj = adjacency(labels)
    if not adj:
        return [], frozenset()
    n = int(labels.max()) + 1
    area = np.bincount(labels.ravel(), minlength=n).astype(np.float64)
    inside = labels > 0
    # a region's width: twice its 90th percentile distance to the walls (a strip of width
    # w gives 0.9 w), robust to the wide spots of a junction and to furniture
    wide90 = np.ones(n)
    wide90[1:] = 2.0 * np.maximum(np.asarray(ndimage.labeled_comprehension(
        dist[inside], labels[inside], np.arange(1, n), lambda d: np.percentile(d, 90),
        np.float64, 0.0)), 0.5)
    peak = np.zeros(n)
    peak[1:] = np.asarray(ndimage.maximum(dist[inside], labels[inside], np.arange(1, n)))
    taken = set().union(*fixed) if fixed else set()
    core = max((r for r in adj if r not in taken), key=lambda r: (area[r], -r), default=None)
    if core is None:
        return list(fixed), frozenset()

    def long(r: int) -> bool:
        return bool(area[r] >= _LONG * wide90[r] ** 2)

    live = {r: {s: k for s, k in nb.items() if s not in taken} for r, nb in adj.items()
            if r not in taken}
    hang_of = {r: {r} | _cut_off(live, core, r) for r in live if r != core}
    hall_room = HALL_ROOM_M2 / MIN_ROOM_M2 * min_room
    halls = set()
    for r, hang in hang_of.items():
        below = hang - {r}
        kids = [float(area[sorted(p)].sum()) for p in connected_parts(live, below)]
        rooms_of_its_own = sum(k >= min_room for k in kids)
        if rooms_of_its_own >= 3 or sum(k >= hall_room for k in kids) >= 2 \
                or (rooms_of_its_own and long(r)):
            halls.add(r)  # a hall or a corridor with rooms off it
    candidates: list[tuple[float, int, set[int]]] = []
    for r, hang in hang_of.items():
        if (wide is not None and r not in wide) or hang & halls:
            continue
        size = float(area[sorted(hang)].sum())
        if not min_room <= size <= max_room:
            continue
        rest = {s: k for s, k in live[r].items() if s not in hang}
        if not rest:
            continue
        if wide is not None:
            depth, opening = wide[r]
            if opening > max_contact:
                continue
            if opening >= NARROWING * 2.0 * peak[sorted(hang)].max() and depth < _DEEP * opening:
                continue  # a bay of the corridor, open along its width
        if len(rest) >= 2 and area[r] >= 2.0 * _LONG * wide90[r] ** 2:
            continue  # a passage between corridors
        candidates.append((size, r, hang))
    rooms = list(fixed)
    assigned = set(taken)
    for _size, _r, hang in sorted(candidates, key=lambda t: (-t[0], t[1])):
        if not hang & assigned:
            rooms.append(frozenset(hang))
            assigned |= hang
    rooms = [*fixed, *_connected(adj, rooms[len(fixed):])]
    assigned = set().union(*rooms) if rooms else set()
    hub = frozenset(r for r in adj if r not in assigned)
    return rooms, hub


def corridor_lines(mask: NDArray[np.bool_], dist: NDArray[np.float64], cell_m: float, *,
                   door_px: float) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """The corridors' centre lines in ``mask``: runs of its skeleton (pruned of the
    thinning's spurs) at least :data:`CORRIDOR_MIN_M` and ``_RUN`` widths long whose
    width (twice ``dist``, smoothed over a metre of skeleton) stays within ``_STEADY``,
    between a door and a half and :data:`CORRIDOR_MAX_M`; with each line pixel's radius,
    the smaller of its distance to the walls and half that steady width (an opening in
    the corridor's wall does not widen it)."""
    none = np.zeros(mask.shape)
    skel = prune_spurs(skeleton(mask), round(SPUR_M / cell_m))
    if not skel.any():
        return skel, none
    # the mean width over the skeleton within a metre (a box filter: separable, fast)
    k = 2 * round(1.0 / cell_m) + 1
    total = ndimage.uniform_filter(np.where(skel, 2.0 * dist, 0.0), k, mode="constant")
    count = ndimage.uniform_filter(skel.astype(np.float64), k, mode="constant")
    width = np.where(skel, total / np.maximum(count, 1e-12), 0.0)
    lo, hi = DOOR_SPLIT * door_px, CORRIDOR_MAX_M / cell_m
    if lo >= hi:
        return np.zeros(mask.shape, dtype=bool), none
    cand = skel & (width >= lo) & (width <= hi)
    logw = np.log(np.maximum(width, 1.0))
    band = math.log(_STEADY)
    step = band / 3.0
    out = np.zeros(mask.shape, dtype=bool)
    for j in range(math.floor(math.log(lo) / step) - 2, math.ceil(math.log(hi) / step) + 1):
        run = cand & (logw >= j * step) & (logw < j * step + band)
        lab, n = ndimage.label(run, _SQUARE)
        if n == 0:
            continue
        size = np.bincount(lab.ravel()).astype(np.float64)
        w = math.exp(j * step + band / 2.0)
        ok = size >= max(_RUN * w, CORRIDOR_MIN_M / cell_m)
        ok[0] = False
        out |= ok[lab]
    radius = np.where(out, np.minimum(dist, width / 2.0), 0.0)
    return out, radius


def _strips(lines: NDArray[np.bool_], radius: NDArray[np.float64], mask: NDArray[np.bool_]
            ) -> NDArray[np.bool_]:
    """The union of the discs of ``radius`` the centre ``lines`` carry: the corridors they
    run along, ending at the line of their walls."""
    near, (rr, cc) = ndimage.distance_transform_edt(~lines, return_indices=True)
    out: NDArray[np.bool_] = mask & (near <= radius[rr, cc] + 0.75)
    return out


def _opening(ys: NDArray[np.intp], xs: NDArray[np.intp], fy: NDArray[np.intp],
             fx: NDArray[np.intp], ly: NDArray[np.intp], lx: NDArray[np.intp]
             ) -> tuple[bool, float]:
    """(whether a piece runs on in the direction of the corridor line nearest its
    opening: the end of a corridor past its last line, not a room off its side; how wide
    it opens onto the corridor, along that line, pixels), from the piece's pixels on the
    corridor (``ys``, ``xs``), its farthest pixels from it (``fy``, ``fx``) and the
    corridor lines' pixels (``ly``, ``lx``)."""
    if not len(ys) or not len(fy) or len(ly) < 2:
        return False, 0.0
    cy, cx = ys.mean(), xs.mean()
    near = np.argsort((ly - cy) ** 2 + (lx - cx) ** 2)[:max(2, min(len(ly), 12))]
    # the line's direction there: the principal axis of its nearest pixels
    pts = np.stack([ly[near], lx[near]], axis=1).astype(np.float64)
    pts -= pts.mean(axis=0)
    axis = np.linalg.svd(pts, full_matrices=False)[2][0]
    along = ys * axis[0] + xs * axis[1]
    width = float(along.max() - along.min() + 1.0)
    way = np.array([fy.mean() - cy, fx.mean() - cx])
    size = float(np.hypot(*way))
    return size > 0 and abs(float(way @ axis)) / size > _AHEAD, width


def _wide_rooms(labels: NDArray[np.int32], dist: NDArray[np.float64],
                rooms: list[frozenset[int]], hub: frozenset[int], *, cell_m: float,
                door_px: float, max_room: float, min_room: float
                ) -> tuple[NDArray[np.int32], list[frozenset[int]], frozenset[int]]:
    """Split what lies off the hub's corridors into regions and judge them again."""
    if not hub:
        return labels, rooms, hub
    hub_px = np.isin(labels, sorted(hub))
    lines, radius = corridor_lines(hub_px, dist, cell_m, door_px=door_px)
    if not lines.any():
        return labels, rooms, hub
    off = hub_px & ~_strips(lines, radius, hub_px)
    sliver = max(1.0, SLIVER_M / cell_m)
    pieces, n = ndimage.label(_open(off, sliver), _CROSS)
    if n == 0:
        return labels, rooms, hub
    size = np.bincount(pieces.ravel())
    keep = size >= min_room
    keep[0] = False
    base = int(labels.max())
    relabel = np.zeros(len(size), dtype=np.int32)
    relabel[keep] = np.arange(base + 1, base + 1 + int(keep.sum()), dtype=np.int32)
    new = relabel[pieces]
    if (new > 0).any():
        # the slivers the opening took off a piece's edges are the piece's (those that
        # touch it: a flood over the floor, not through a wall)
        new = watershed(np.zeros(new.shape), new, off).astype(np.int32)
    out = np.where(new > 0, new, labels).astype(np.int32)
    # how deep each piece reaches from the corridors
    reach = ndimage.distance_transform_edt(~(hub_px & (new == 0)))
    ids = np.arange(base + 1, base + 1 + int(keep.sum()))
    deep = np.asarray(ndimage.maximum(reach, new, ids)) if len(ids) else np.zeros(0)
    wide = {}
    on_corridor = ndimage.binary_dilation(hub_px & (new == 0), _CROSS)
    ly, lx = np.nonzero(lines)
    boxes = ndimage.find_objects(new)
    for i, d in zip(ids.tolist(), np.atleast_1d(deep).tolist(), strict=True):
        box = boxes[i - 1] if i - 1 < len(boxes) else None
        if box is None:
            wide[i] = (float(d), 0.0)
            continue
        piece = new[box] == i
        ys, xs = np.nonzero(piece & on_corridor[box])
        far = reach[box]
        fy, fx = np.nonzero(piece & (far >= far[piece].max() - 0.5))
        y0, x0 = box[0].start, box[1].start
        ahead, width = _opening(ys + y0, xs + x0, fy + y0, fx + x0, ly, lx)
        wide[i] = (0.0 if ahead else float(d), width)
    # rooms of the first pass keep their regions; the hub is judged anew
    rooms2, hub2 = _classify(out, dist, max_room, min_room=min_room, fixed=tuple(rooms),
                             wide=wide, max_contact=MAX_OPENING_M / cell_m)
    return out, rooms2, hub2
