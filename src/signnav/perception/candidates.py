"""Plate candidates: where in a camera's preview a plate with text may be.

Text is made of strokes that turn: a patch of it has strong brightness changes both
across and along the image rows, where a door edge, a wall corner or the line where a
wall meets the floor changes in one direction only. The detector keeps the pixels whose
local energy is high in both directions, closes them into blobs, and keeps the blobs
that the depth says are the size of a plate (a few centimetres to a metre or two) and
hang at the height plates hang (:data:`PLATE_Z_M`). It runs on every preview and costs
about a millisecond; the OCR engine then reads only the crops it points to.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from signnav.world.camera import CAMERA_Z_M, CameraFrame

__all__ = ["PLATE_Z_M", "Candidate", "find_candidates"]

#: Heights (metres above the floor) a plate's centre may have: door plates hang at
#: 1.2-1.7 m, directional signs up to about 2.4 m.
PLATE_Z_M = (0.8, 2.45)
#: The plate sizes accepted (metres): height, then width.
PLATE_H_M = (0.035, 1.2)
PLATE_W_M = (0.06, 2.5)
#: Local energy (grey levels) a pixel needs in both directions to count as text.
ENERGY = 9.0
#: Margin added round a candidate before it is read (a fraction of its size).
MARGIN = 0.2


@dataclass(frozen=True, slots=True)
class Candidate:
    """A plate-like blob of a frame's preview.

    Attributes:
        box: (x0, y0, x1, y1) in full-resolution pixels, margin included.
        column: Its centre column (full resolution).
        depth_m: Distance along the optical axis (metres), from the depth of its columns.
        height_px: Its height in full-resolution pixels (without the margin).
    """

    box: tuple[int, int, int, int]
    column: float
    depth_m: float
    height_px: float


def _merge(boxes: list[tuple[int, int, int, int]]) -> list[tuple[int, int, int, int]]:
    """Blobs of one plate joined: the words of a line (side by side, overlapping in
    height, closer than 1.5 line heights) and the lines of a sign (one above the other,
    overlapping in width, closer than a line height)."""
    boxes = sorted(boxes)
    changed = True
    while changed and len(boxes) > 1:
        changed = False
        out: list[tuple[int, int, int, int]] = []
        for box in boxes:
            for i, other in enumerate(out):
                if _near(box, other):
                    out[i] = (min(box[0], other[0]), min(box[1], other[1]),
                              max(box[2], other[2]), max(box[3], other[3]))
                    changed = True
                    break
            else:
                out.append(box)
        boxes = out
    return boxes


def _near(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    ha, hb = a[3] - a[1], b[3] - b[1]
    line = max(1, min(ha, hb))
    v_overlap = min(a[3], b[3]) - max(a[1], b[1])
    h_overlap = min(a[2], b[2]) - max(a[0], b[0])
    h_gap = max(a[0], b[0]) - min(a[2], b[2])
    v_gap = max(a[1], b[1]) - min(a[3], b[3])
    side_by_side = v_overlap > 0.5 * line and h_gap < 1.5 * line
    stacked = h_overlap > 0 and v_gap < line
    return side_by_side or stacked


def find_candidates(frame: CameraFrame) -> list[Candidate]:
    """The plate candidates of ``frame``'s preview (full-resolution boxes)."""
    from scipy import ndimage

    img = frame.preview
    if img.ndim != 3 or img.shape[0] < 8 or img.shape[1] < 8:
        return []
    grey = img.astype(np.float32).mean(axis=2)
    gx = np.zeros_like(grey)
    gy = np.zeros_like(grey)
    gx[:, 1:-1] = np.abs(grey[:, 2:] - grey[:, :-2])
    gy[1:-1, :] = np.abs(grey[2:, :] - grey[:-2, :])
    ex = ndimage.uniform_filter(gx, size=5)
    ey = ndimage.uniform_filter(gy, size=5)
    mask = np.minimum(ex, ey) > ENERGY
    depth = frame.depth
    mask &= np.isfinite(depth)[None, :]
    if not mask.any():
        return []
    mask = ndimage.binary_closing(mask, structure=np.ones((3, 5), dtype=bool))
    labels, _ = ndimage.label(mask)
    scale = frame.scale
    f = frame.focal * scale
    h = img.shape[0]
    out = []
    blobs = [(sl[1].start, sl[0].start, sl[1].stop, sl[0].stop)
             for sl in ndimage.find_objects(labels) if sl is not None]
    for x0, y0, x1, y1 in _merge(blobs):
        xs, ys = slice(x0, x1), slice(y0, y1)
        bw, bh = x1 - x0, y1 - y0
        if bw < 3 or bh < 2:
            continue
        cols = depth[xs]
        cols = cols[np.isfinite(cols)]
        if not len(cols):
            continue
        d = float(np.median(cols))
        height_m = bh * d / f
        width_m = bw * d / f
        centre = (ys.start + ys.stop) / 2
        z = CAMERA_Z_M + (h / 2 - centre) * d / f
        if not (PLATE_H_M[0] <= height_m <= PLATE_H_M[1] and PLATE_W_M[0] <= width_m <= PLATE_W_M[1]
                and PLATE_Z_M[0] <= z <= PLATE_Z_M[1]):
            continue
        mx, my = MARGIN * bw + 1, MARGIN * bh + 1
        box = (math.floor((xs.start - mx) / scale), math.floor((ys.start - my) / scale),
               math.ceil((xs.stop + mx) / scale), math.ceil((ys.stop + my) / scale))
        box = (max(0, box[0]), max(0, box[1]), min(frame.width, box[2]),
               min(frame.height, box[3]))
        out.append(Candidate(box=box, column=(xs.start + xs.stop) / 2 / scale, depth_m=d,
                             height_px=bh / scale))
    return out
