"""The scikit-image operations annotation uses, typed (scikit-image's are not), and the
small skeleton helpers built on them."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

__all__ = ["neighbours8", "prune", "prune_spurs", "skeleton", "tips", "watershed"]


def skeleton(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """The 8-connected one-pixel skeleton of ``mask`` (Zhang-Suen thinning)."""
    from skimage.morphology import skeletonize

    out: NDArray[np.bool_] = np.asarray(skeletonize(mask),  # type: ignore[no-untyped-call]
                                        dtype=np.bool_)
    return out


def watershed(height: NDArray[np.float64], markers: NDArray[np.int32],
              mask: NDArray[np.bool_]) -> NDArray[np.int32]:
    """Markers flooded over ``mask`` in order of ``height`` (4-connected)."""
    from skimage.segmentation import watershed as flood

    out: NDArray[np.int32] = np.asarray(
        flood(height, markers, mask=mask, connectivity=1),  # type: ignore[no-untyped-call]
        dtype=np.int32)
    return out


def neighbours8(mask: NDArray[np.bool_]) -> NDArray[np.int32]:
    """How many of each ``mask`` pixel's 8 neighbours are in ``mask`` (0 elsewhere)."""
    counts = ndimage.convolve(mask.astype(np.int32), np.ones((3, 3), dtype=np.int32),
                              mode="constant")
    out: NDArray[np.int32] = np.where(mask, counts - 1, 0).astype(np.int32)
    return out


#: The 8 neighbours of a pixel in order round it (row, column offsets).
_RING = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))


def tips(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """The end pixels of a one-pixel skeleton: those whose neighbours in ``mask`` form at
    most one unbroken arc round them (a line's last pixel, also where it touches the line
    it leaves at a corner), isolated pixels included."""
    padded = np.pad(mask, 1)
    h, w = mask.shape
    ring = [padded[1 + dr:1 + dr + h, 1 + dc:1 + dc + w] for dr, dc in _RING]
    arcs = sum((~ring[k] & ring[(k + 1) % 8]).astype(np.int32) for k in range(8))
    out: NDArray[np.bool_] = mask & (arcs <= 1) & (neighbours8(mask) < 8)
    return out


def prune(skel: NDArray[np.bool_], length: int) -> NDArray[np.bool_]:
    """Remove the :func:`tips` ``length`` times (spurs of the thinning), unless nothing
    is left; only the pixels round those removed are looked at again each time."""
    out = skel.copy()
    if length <= 0 or not out.any():
        return out
    rows, cols = out.shape
    padded = np.pad(out, 2)
    wide = cols + 4
    flat = padded.ravel()
    ring = np.array([dr * wide + dc for dr, dc in _RING])
    alive = int(flat.sum())
    ends = np.flatnonzero(tips(padded).ravel())
    for _ in range(length):
        if not len(ends) or len(ends) == alive or alive - len(ends) < 2:
            break
        flat[ends] = False
        alive -= len(ends)
        touched = np.unique((ends[:, None] + ring[None, :]).ravel())
        touched = touched[flat[touched]]
        around = flat[touched[:, None] + ring[None, :]]
        arcs = (~around & np.roll(around, -1, axis=1)).sum(axis=1)
        ends = touched[(arcs <= 1) & (around.sum(axis=1) < 8)]
    result: NDArray[np.bool_] = flat.reshape(rows + 4, wide)[2:-2, 2:-2].copy()
    return result


def _tree(mask: NDArray[np.bool_], start: tuple[int, int], steps: int | None = None
          ) -> dict[tuple[int, int], tuple[int, int]]:
    """Breadth-first tree (pixel -> the pixel it was reached from) over the 8-connected
    ``mask`` pixels from ``start`` (which need not be in ``mask``), ``steps`` deep."""
    rows, cols = mask.shape
    back = {start: start}
    queue = [start]
    depth = 0
    while queue and (steps is None or depth < steps):
        nxt = []
        for r, c in queue:
            for dr in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    rr, cc = r + dr, c + dc
                    if 0 <= rr < rows and 0 <= cc < cols and mask[rr, cc] \
                            and (rr, cc) not in back:
                        back[(rr, cc)] = (r, c)
                        nxt.append((rr, cc))
        queue = nxt
        depth += 1
    return back


def _straight_on(q: tuple[int, int], end: tuple[int, int], heading: tuple[int, int]
                 ) -> tuple[float, tuple[int, int]]:
    """How far ``q`` lies straight on from ``end`` along ``heading``: ahead less aside."""
    hr, hc = heading
    norm = max(1e-9, math.hypot(hr, hc))
    dr, dc = q[0] - end[0], q[1] - end[1]
    along = (dr * hr + dc * hc) / norm
    return along - abs(dr * hc - dc * hr) / norm, q


def prune_spurs(skel: NDArray[np.bool_], length: int) -> NDArray[np.bool_]:
    """``skel`` without its spurs shorter than ``length`` pixels: its :func:`tips` are
    removed ``length`` times, then each end left regrows along the branch of what was
    removed beyond it that goes farthest straight on (ahead less aside), so a line keeps
    its full length and the side branches (into rooms and bays) go."""
    if length <= 0 or not skel.any():
        return skel.copy()
    ys, xs = np.nonzero(skel)
    top, left = max(0, int(ys.min()) - 1), max(0, int(xs.min()) - 1)
    box = (slice(top, int(ys.max()) + 2), slice(left, int(xs.max()) + 2))
    sub = skel[box]
    core = prune(sub, length)
    removed = sub & ~core
    out = core.copy()
    for er, ec in np.argwhere(tips(core)) if removed.any() else []:
        end = (int(er), int(ec))
        # the line's heading at this end, from the pixels of the line behind it
        behind = _tree(core, end, steps=max(3, length // 4))
        far = max(behind, key=lambda q: (q[0] - end[0]) ** 2 + (q[1] - end[1]) ** 2)
        hr, hc = end[0] - far[0], end[1] - far[1]
        ahead = _tree(removed, end)
        if len(ahead) <= 1:
            continue
        best = max(ahead, key=lambda q: _straight_on(q, end, (hr, hc)))
        while best != end:
            out[best] = True
            best = ahead[best]
    full = np.zeros(skel.shape, dtype=bool)
    full[box] = out
    return full
