"""Estimating a plan's scale from its doors and corridors.

A person reading a plan without a scale bar judges it from what has a known size: the
doors (clear width about 0.9 m) and the corridors (about 2 m). Both are measured in
pixels on the floor's distance transform, without assuming any scale:

* **doors**: the level sets ``{d > r}`` of the distance to the nearest non-floor pixel
  split as ``r`` grows; where one part splits into parts that are each substantial
  (their clearance at least 1.5 times the split's, their area several times its width
  squared), the split is a narrow passage between spaces, of width ``2 r + 1`` (the
  "critical points" of Voronoi room segmentation, found as the merge levels of the
  distance transform's component tree). The most common width is the doors'.
* **corridors**: pixels of the floor's skeleton whose width (twice the distance) stays
  within one bin over a run at least four widths long; the width with the longest total
  run is the corridors'.

The estimate is ``door_m / door``: doors are the most common size-known feature of a
floor and the most standard (clear widths of interior doors run from about 0.8 m in
offices to 1.1 m in hospitals; the default :data:`DOOR_M`, 0.95 m, is within 15% of
both ends). Corridors vary more (1.5 m in offices to 3 m in hospitals), so they judge
the scale (``CORRIDOR_M / corridor``) only on a plan where no door is found. Plans drawn
at a known scale (:mod:`.drawn`; ``tests/buildings/annotate/test_scale.py``) check that
both measures read true widths.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from signnav.buildings.annotate.morphology import skeleton

__all__ = ["CORRIDOR_M", "DOOR_M", "ScaleEstimate", "estimate_scale"]

#: The door width (m) whose measured pixels give the scale (see the module's notes).
DOOR_M = 0.95
#: The corridor's clear width (m), used where no door is found.
CORRIDOR_M = 1.9
_SQUARE = np.ones((3, 3), dtype=bool)
_BIN = 1.12  # log-width bins: widths within 12% share a bin


@dataclass(frozen=True, slots=True)
class ScaleEstimate:
    """Metres a pixel, with the door and corridor widths (pixels) it came from."""

    pixel_m: float | None
    door_px: float | None
    corridor_px: float | None

    def describe(self) -> str:
        if self.pixel_m is None:
            return "no doors or corridors to judge the scale from"
        parts = [f"{self.pixel_m:.3g} m a pixel"]
        if self.door_px is not None:
            parts.append(f"doors {self.door_px:.1f} px")
        if self.corridor_px is not None:
            parts.append(f"corridors {self.corridor_px:.1f} px")
        return ", ".join(parts)


def estimate_scale(floor: NDArray[np.bool_], pixel: float = 1.0, door_m: float = DOOR_M
                   ) -> ScaleEstimate:
    """The scale of ``floor`` (the building's free space), whose pixels are ``pixel``
    plan pixels each (a downsampled plan), doors being ``door_m`` wide; widths are given
    in plan pixels."""
    if floor.any():
        ys, xs = np.nonzero(floor)
        floor = np.pad(floor[ys.min():ys.max() + 1, xs.min():xs.max() + 1], 1)
    dist = ndimage.distance_transform_edt(floor)
    door = _mode(*_passages(dist))
    corridor = _mode(*_corridors(floor, dist))
    door = door * pixel if door is not None else None
    corridor = corridor * pixel if corridor is not None else None
    metres = door_m / door if door else CORRIDOR_M / corridor if corridor else None
    return ScaleEstimate(metres, door, corridor)


def _passages(dist: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(width, count) of the splits of the distance's level sets into substantial parts."""
    top = float(dist.max())
    levels = 1.0 * 1.06 ** np.arange(int(math.log(max(top, 1.0)) / math.log(1.06)) + 1)
    widths: list[float] = []
    counts: list[float] = []
    prev: tuple[NDArray[np.int32], int, float] | None = None
    for r in levels:
        lab, n = ndimage.label(dist > r, _SQUARE)
        if n == 0:
            break
        if prev is not None:
            plab, pn, pr = prev
            parent = np.zeros(n + 1, dtype=np.int64)
            inside = lab > 0
            parent[lab[inside]] = plab[inside]
            area = np.bincount(lab[inside], minlength=n + 1)[1:]
            # a part's clearance reaches 1.5 x the split's where it holds such a pixel
            tall = np.bincount(lab[dist >= 1.5 * pr], minlength=n + 1)[1:] > 0
            big = tall & (area >= 2.0 * (2.0 * pr) ** 2)
            splits = np.bincount(parent[1:][big], minlength=pn + 1) - 1
            k = int((splits > 0).sum())
            if k:
                widths.append(2.0 * pr + 1.0)  # a gap of g pixels splits at r ~ (g - 1) / 2
                counts.append(float(splits[splits > 0].sum()))
        prev = (lab, n, float(r))
    return np.array(widths), np.array(counts)


def _corridors(floor: NDArray[np.bool_], dist: NDArray[np.float64]
               ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(width, total area) of the skeleton's long runs of steady width."""
    skel = skeleton(floor)
    width = np.where(skel, 2.0 * dist, 0.0)
    if not skel.any():
        return np.array([]), np.array([])
    b = np.floor(np.log(np.maximum(width, 1.0)) / math.log(_BIN)).astype(np.int32)
    widths, lengths = [], []
    for k in np.unique(b[skel]):
        run = skel & ((b == k) | (b == k + 1))
        lab, _n = ndimage.label(run, _SQUARE)
        sizes = np.bincount(lab.ravel())[1:]
        w = _BIN ** (k + 0.5)
        long = sizes[sizes >= 4.0 * w]
        if len(long):
            widths.append(w)
            lengths.append(float(long.sum()) * w)  # area: corridors carry floor, rays little
    return np.array(widths), np.array(lengths)


def _mode(values: NDArray[np.float64], weights: NDArray[np.float64]) -> float | None:
    """The most common value (log bins, smoothed), refined to the weighted mean near it;
    widths under 3 pixels are noise (hollow walls, specks)."""
    keep = values >= 3.0
    values, weights = values[keep], weights[keep]
    if not len(values) or weights.sum() <= 0:
        return None
    bins = np.floor(np.log(values) / math.log(_BIN)).astype(np.int32)
    hist = np.bincount(bins, weights=weights).astype(np.float64)
    smooth = np.convolve(np.pad(hist, 1), [1.0, 2.0, 1.0], mode="valid")
    best = int(smooth.argmax())
    near = np.abs(bins - best) <= 1
    return float(np.exp(np.average(np.log(values[near]), weights=weights[near])))
