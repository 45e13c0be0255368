"""Plate candidates: where in a camera's preview a plate with text may be.

Text is made of strokes that turn: a patch of it has strong brightness changes both
across and along the image rows, and in no one direction, where a door edge, a wall
corner or the line where a wall meets the floor (seen straight or slanting) changes
across one direction only. The detector keeps the pixels whose local energy is high
both across and along the rows and whose gradients are not coherent (the structure
tensor's coherence, Bigun & Granlund 1987, below :data:`COHERENCE`: a straight edge of
any slant is near 1, strokes of text far below), closes them into blobs, drops the blobs
that cannot be part of a plate (specks, or hanging where no plate hangs), joins the
blobs of one plate (lines and words close together on one surface: no jump in depth
between them),
and keeps the joined blobs that the depth says are the size of a plate (a few
centimetres to a metre or two) and hang at the height plates hang (:data:`PLATE_Z_M`).
It runs on every preview and costs a few milliseconds; the OCR engine then reads only
the crops it points to.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.world.camera import CameraFrame

__all__ = ["PLATE_Z_M", "Candidate", "depth_at", "find_candidates", "isolate", "text_mask"]

#: Heights (metres above the floor) a plate's centre may have: door plates hang at
#: 1.2-1.7 m, directional signs up to about 2.4 m.
PLATE_Z_M = (0.8, 2.45)
#: The plate sizes accepted (metres): height, then width.
PLATE_H_M = (0.035, 1.2)
PLATE_W_M = (0.06, 2.5)
#: Local energy (grey levels) a pixel needs in both directions to count as text.
ENERGY = 9.0
#: Gradient coherence (0 for no one direction .. 1 for one) above which a pixel is on
#: an edge, not on text.
COHERENCE = 0.7
#: A change of depth from one preview column to the next larger than this fraction is
#: the edge of a surface (along one flat face, however oblique, it changes smoothly).
DEPTH_AGREE = 0.12
#: Where each pixel's depth is known: a bend in a row's inverse depth (its second
#: difference across columns) larger than this fraction of it is a crease, where two
#: surfaces meet (a flag plate and the wall it projects from; a corridor's side wall and
#: its end wall): along one flat vertical face the inverse depth changes linearly.
CREASE = 0.01
#: Two blobs are on one flat face where the inverse depths of one's text keep, at their
#: median, within this fraction of the line (over columns) that the other's fit.
PLANE_AGREE = 0.03
#: ... and a row of columns is one flat face where no more than this share of them is off
#: the line their inverse depths fit.
FLAT_OUTLIERS = 0.1
#: A blob this close (preview pixels) to the frame's edge may run off it.
EDGE_PX = 3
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
        cut: Whether it runs off the frame (part of the plate is not in the picture).
        z_m: The height of its centre above the floor (metres).
        text_depths: Where the frame knows each pixel's depth: the depth of its text's
            pixels in each of its preview columns from ``text_x0`` (the nearest column
            with text where one has none); empty where the column's depth is its depth.
    """

    box: tuple[int, int, int, int]
    column: float
    depth_m: float
    height_px: float
    cut: bool = False
    z_m: float = 0.0
    text_depths: tuple[float, ...] = ()
    text_x0: int = 0


Box = tuple[int, int, int, int]


def _merge(boxes: list[Box], depth: NDArray[np.float32] | None = None,
           pixels: NDArray[np.float32] | None = None, mask: NDArray[np.bool_] | None = None
           ) -> list[Box]:
    """Blobs of one plate joined: the words of a line (side by side, overlapping in
    height, closer than 1.5 line heights) and the lines of a sign (one above the other,
    overlapping in width, closer than a line height), on one surface (with ``depth``,
    the columns' depths, no jump in depth across the columns of the two and one flat
    face (:func:`_on_plane`): plates on two walls, or one seen past the edge of another
    wall, stay apart; with ``pixels``, each
    pixel's depth, the same of the two boxes' own rows, and where both span a column
    their depths agree: a plate hanging in the open and one on the wall behind it stay
    apart)."""
    jumps = np.zeros(1, dtype=np.int64)
    if depth is not None and len(depth) > 1 and pixels is None:
        jumps = np.concatenate([[0], np.cumsum(_jumps(depth))])

    def one_surface(a: Box, b: Box) -> bool:
        lo, hi = min(a[0], b[0]), max(a[2], b[2]) - 1  # jumps between columns lo..hi
        if pixels is not None and mask is not None:
            return _one_surface(pixels, mask, a, b)
        if depth is None or hi <= lo:
            return True
        hi = min(hi, len(jumps) - 1)
        if jumps[hi] - jumps[min(lo, hi)] != 0:
            return False
        # One flat face, not two that meet at a corner with no jump in depth (a plate
        # on a side wall and one on the wall that closes it off).
        return _flat(np.asarray(depth[lo:hi + 1], dtype=np.float64))

    items = sorted(boxes)
    changed = True
    while changed and len(items) > 1:
        changed = False
        out: list[Box] = []
        for box in items:
            for i, other in enumerate(out):
                if _near(box, other) and one_surface(box, other):
                    out[i] = (min(box[0], other[0]), min(box[1], other[1]),
                              max(box[2], other[2]), max(box[3], other[3]))
                    changed = True
                    break
            else:
                out.append(box)
        items = out
    return items


def _profile(pixels: NDArray[np.float32], box: Box) -> NDArray[np.float64]:
    """The depth of each column of ``box`` over the box's own rows (their median)."""
    x0, y0, x1, y1 = box
    block = pixels[max(0, y0):max(y0 + 1, y1), max(0, x0):x1].astype(np.float64)
    out: NDArray[np.float64] = np.median(np.where(np.isfinite(block), block, 1e9), axis=0)
    return np.where(out >= 1e9, np.inf, out)


def _one_surface(pixels: NDArray[np.float32], mask: NDArray[np.bool_], a: Box, b: Box
                 ) -> bool:
    """Whether boxes ``a`` and ``b`` are on one surface, by the depths of their text
    pixels (:func:`_ink`): where both span a column they agree, and across the columns
    of the two the depth does not jump."""
    pa, pb = _ink(pixels, mask, a), _ink(pixels, mask, b)
    lo, hi = max(a[0], b[0]), min(a[2], b[2])
    if hi > lo:  # columns both span: one surface there
        da, db = pa[lo - a[0]:hi - a[0]], pb[lo - b[0]:hi - b[0]]
        both = np.isfinite(da) & np.isfinite(db)
        if bool(np.any(np.abs(da[both] - db[both])
                       > DEPTH_AGREE * np.minimum(da[both], db[both]))):
            return False
    x0, x1 = min(a[0], b[0]), max(a[2], b[2])
    cols = np.full(x1 - x0, np.inf)
    cols[b[0] - x0:b[2] - x0] = pb
    cols[a[0] - x0:a[2] - x0] = np.where(np.isfinite(pa), pa, cols[a[0] - x0:a[2] - x0])
    cols = cols[np.isfinite(cols)]
    if len(cols) >= 2 and bool(np.any(_jumps(cols))):
        return False
    # One flat face: the smaller's text on the plane of the larger's (a flag plate that
    # meets the wall behind at its edge is on no plane of that wall's).
    big, small = (a, b) if (a[2] - a[0]) >= (b[2] - b[0]) else (b, a)
    pbig, psmall = (pa, pb) if big is a else (pb, pa)
    return _on_plane(np.arange(big[0], big[2]), pbig, np.arange(small[0], small[2]), psmall)


def _flat(cols: NDArray[np.float64]) -> bool:
    """Whether the columns' depths ``cols`` (side by side) are of one flat vertical face:
    their inverse depths on one line, but for :data:`FLAT_OUTLIERS` of them, within
    :data:`PLANE_AGREE`."""
    x = np.flatnonzero(np.isfinite(cols) & (cols > 0))
    if len(x) < 3:
        return True
    inv = 1.0 / cols[x]
    slope, icpt = (float(v) for v in np.polyfit(x.astype(np.float64), inv, 1))
    line = slope * x + icpt
    off = np.abs(inv - line) > PLANE_AGREE * np.maximum(line, 1e-9)
    return bool(off.mean() <= FLAT_OUTLIERS)


def _on_plane(x_fit: NDArray[np.int64], d_fit: NDArray[np.float64], x: NDArray[np.int64],
              d: NDArray[np.float64]) -> bool:
    """Whether depths ``d`` at columns ``x`` lie, at their median, on the vertical plane
    that depths ``d_fit`` at columns ``x_fit`` fit (its inverse depth is linear in the
    column), within :data:`PLANE_AGREE`; true where either has too few columns to tell."""
    ok_fit, ok = np.isfinite(d_fit) & (d_fit > 0), np.isfinite(d) & (d > 0)
    if ok_fit.sum() < 2 or not ok.any():
        return True
    xf, inv_f = x_fit[ok_fit].astype(np.float64), 1.0 / d_fit[ok_fit]
    if np.ptp(xf) < 2:
        slope, icpt = 0.0, float(np.median(inv_f))
    else:
        slope, icpt = (float(v) for v in np.polyfit(xf, inv_f, 1))
    inv = 1.0 / d[ok]
    line = slope * x[ok].astype(np.float64) + icpt
    return bool(np.median(np.abs(inv - line) / np.maximum(line, 1e-9)) <= PLANE_AGREE)


def isolate(frame: CameraFrame, cand: Candidate, crop: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """``crop`` (``cand``'s full-resolution pixels) with what is not at the depth of its
    text (a plate hanging in front of it or behind it, or the wall behind a hanging
    plate, where the frame knows each pixel's depth) painted out in the colour of what
    is, as a camera with a depth image segments a plate from what is round it."""
    pixels = frame.pixel_depth
    if pixels is None or not cand.text_depths or crop.size == 0:
        return crop
    s = frame.scale
    x0, y0 = max(0, cand.box[0]), max(0, cand.box[1])
    h, w = crop.shape[:2]
    rows = np.clip(((np.arange(h) + y0 + 0.5) * s).astype(np.int64), 0, pixels.shape[0] - 1)
    cols = np.clip(((np.arange(w) + x0 + 0.5) * s).astype(np.int64), 0, pixels.shape[1] - 1)
    ink = np.asarray(cand.text_depths, dtype=np.float64)
    want = ink[np.clip(cols - cand.text_x0, 0, len(ink) - 1)]
    d = pixels[rows[:, None], cols[None, :]].astype(np.float64)
    keep = np.abs(d - want[None, :]) <= DEPTH_AGREE * np.minimum(d, want[None, :])
    if keep.all() or not keep.any():
        return crop
    out = crop.copy()
    out[~keep] = np.median(crop[keep], axis=0).astype(np.uint8)
    return out


def _ink(pixels: NDArray[np.float32], mask: NDArray[np.bool_], box: Box
         ) -> NDArray[np.float64]:
    """The depth of the text pixels (``mask``) of each column of ``box``, their median
    (``inf`` for a column with none)."""
    x0, y0, x1, y1 = box
    block = np.where(mask[y0:y1, x0:x1] & np.isfinite(pixels[y0:y1, x0:x1]),
                     pixels[y0:y1, x0:x1], np.nan).astype(np.float64)
    out = np.full(block.shape[1], np.inf)
    has = ~np.all(np.isnan(block), axis=0)
    if has.any():
        out[has] = np.nanmedian(block[:, has], axis=0)
    return out


def _ink_depths(pixels: NDArray[np.float32], mask: NDArray[np.bool_], box: Box
                ) -> tuple[float, ...]:
    """The depth of the surface the text of ``box`` is on, in each of its columns: from
    the median depth of the text pixels of its middle columns, followed out column by
    column to the text pixels nearest in depth (a surface seen obliquely changes depth
    smoothly; text of another surface in the box, nearer or farther, is not followed);
    a column without text near that depth keeps its neighbour's. Empty for no text."""
    x0, y0, x1, y1 = box
    block = np.where(mask[y0:y1, x0:x1] & np.isfinite(pixels[y0:y1, x0:x1]),
                     pixels[y0:y1, x0:x1], np.nan).astype(np.float64)
    n = block.shape[1]
    mid = n // 2
    seed = block[:, max(0, mid - 2):mid + 3]
    if np.all(np.isnan(seed)):
        seed = block
    if np.all(np.isnan(seed)):
        return ()
    start = float(np.nanmedian(seed))
    out = np.full(n, start)
    for order in (range(mid, n), range(mid - 1, -1, -1)):
        prev = start
        for k in order:
            col = block[:, k]
            col = col[~np.isnan(col)]
            if len(col):
                near = col[np.argmin(np.abs(col - prev))]
                if abs(near - prev) <= DEPTH_AGREE * min(near, prev):
                    prev = float(near)
            out[k] = prev
    return tuple(float(v) for v in out)


def _depth_edges(pixels: NDArray[np.float32], jumps: bool = True) -> NDArray[np.bool_]:
    """The pixels beside a jump in depth (:data:`DEPTH_AGREE`) to a neighbour (unless not
    ``jumps``), and those on a crease (:data:`CREASE`), where two surfaces meet at an
    angle with no jump."""
    p = np.where(np.isfinite(pixels), pixels, 1e9).astype(np.float64)
    out = np.zeros(p.shape, dtype=bool)
    if jumps:
        across = np.abs(np.diff(p, axis=1)) > DEPTH_AGREE * np.minimum(p[:, 1:], p[:, :-1])
        down = np.abs(np.diff(p, axis=0)) > DEPTH_AGREE * np.minimum(p[1:], p[:-1])
        out[:, 1:] |= across
        out[:, :-1] |= across
        out[1:] |= down
        out[:-1] |= down
    if p.shape[1] >= 3:
        inv = 1.0 / p
        bend = np.abs(inv[:, 2:] - 2 * inv[:, 1:-1] + inv[:, :-2]) > CREASE * inv[:, 1:-1]
        out[:, 1:-1] |= bend
    return out


def depth_at(frame: CameraFrame, cand: Candidate, preview_column: int) -> float:
    """The depth (metres) of what ``cand`` shows in ``preview_column``: the column's,
    or, where the frame knows each pixel's depth, its text's at its middle
    (:attr:`Candidate.text_depths`), elsewhere the median over the candidate's rows
    (a plate hanging in the open is nearer than the wall the column's depth sees)."""
    pixels = frame.pixel_depth
    if pixels is None:
        return float(frame.depth[preview_column])
    k = preview_column - cand.text_x0
    if 0 <= k < len(cand.text_depths):
        return cand.text_depths[k]  # its text's own pixels
    s = frame.scale
    y0 = max(0, min(pixels.shape[0] - 1, math.floor(cand.box[1] * s)))
    y1 = max(y0 + 1, min(pixels.shape[0], math.ceil(cand.box[3] * s)))
    return float(np.median(pixels[y0:y1, preview_column]))


def _jumps(cols: NDArray[np.floating]) -> NDArray[np.bool_]:
    """Where the depth jumps from one column to the next (an edge of a surface, not the
    smooth change along one flat face however oblique): more than :data:`DEPTH_AGREE`
    of the nearer; a column that sees nothing counts as far away."""
    c = np.where(np.isfinite(cols), cols, 1e9).astype(np.float64)
    near = np.minimum(c[1:], c[:-1])
    out: NDArray[np.bool_] = np.abs(np.diff(c)) > DEPTH_AGREE * near
    return out


def _near(a: Box, b: Box) -> bool:
    ha, hb = a[3] - a[1], b[3] - b[1]
    line = max(1, min(ha, hb))
    v_overlap = min(a[3], b[3]) - max(a[1], b[1])
    h_overlap = min(a[2], b[2]) - max(a[0], b[0])
    h_gap = max(a[0], b[0]) - min(a[2], b[2])
    v_gap = max(a[1], b[1]) - min(a[3], b[3])
    side_by_side = v_overlap > 0.5 * line and h_gap < 1.5 * line
    stacked = h_overlap > 0 and v_gap < line
    return side_by_side or stacked


def _occluded(depth: NDArray[np.floating], x0: int, x1: int, plate_m: float) -> bool:
    """Whether a nearer surface's edge stands in or just beside the columns ``x0..x1``
    of a candidate at ``plate_m`` (its median depth): a jump in depth (:func:`_jumps`)
    whose near side is nearer than the plate. The plate may go on behind that surface."""
    cols = depth[max(0, x0 - EDGE_PX):x1 + EDGE_PX].astype(np.float64)
    if len(cols) < 2:
        return False
    c = np.where(np.isfinite(cols), cols, 1e9)
    near = np.minimum(c[1:], c[:-1])
    return bool(np.any(_jumps(cols) & (near < plate_m * (1 - DEPTH_AGREE))))


def text_mask(img: NDArray[np.uint8]) -> NDArray[np.bool_]:
    """The pixels of an RGB image that look like text (see the module docstring)."""
    from scipy import ndimage

    grey = img.astype(np.float32).mean(axis=2)
    sx = np.zeros_like(grey)
    sy = np.zeros_like(grey)
    sx[:, 1:-1] = grey[:, 2:] - grey[:, :-2]
    sy[1:-1, :] = grey[2:, :] - grey[:-2, :]
    ex = ndimage.uniform_filter(np.abs(sx), size=5)
    ey = ndimage.uniform_filter(np.abs(sy), size=5)
    jxx = ndimage.uniform_filter(sx * sx, size=5)
    jyy = ndimage.uniform_filter(sy * sy, size=5)
    jxy = ndimage.uniform_filter(sx * sy, size=5)
    coherence = np.sqrt((jxx - jyy) ** 2 + 4 * jxy ** 2) / (jxx + jyy + 1e-3)
    mask: NDArray[np.bool_] = (np.minimum(ex, ey) > ENERGY) & (coherence < COHERENCE)
    return mask


def find_candidates(frame: CameraFrame) -> list[Candidate]:
    """The plate candidates of ``frame``'s preview (full-resolution boxes)."""
    from scipy import ndimage

    img = frame.preview
    if img.ndim != 3 or img.shape[0] < 8 or img.shape[1] < 8:
        return []
    depth = frame.depth
    pixels = frame.pixel_depth
    mask = text_mask(img) & (np.isfinite(depth)[None, :] if pixels is None
                             else np.isfinite(pixels))
    if not mask.any():
        return []
    mask = ndimage.binary_closing(mask, structure=np.ones((3, 5), dtype=bool))
    if pixels is not None:  # blobs end where the depth jumps: a hanging plate's edge
        mask &= ~_depth_edges(pixels)
    elif len(depth) >= 3:  # ... and at a crease, where two walls meet at a corner
        mask &= ~_depth_edges(np.asarray(depth, dtype=np.float32)[None, :], jumps=False)
    labels, _ = ndimage.label(mask)
    scale = frame.scale
    f = frame.focal * scale
    h = img.shape[0]

    def measure(box: Box) -> tuple[float, float, float, float, float] | None:
        """(median depth, nearest, farthest (metres), height, width (preview pixels))."""
        cols = depth[box[0]:box[2]] if pixels is None else \
            np.asarray(_ink_depths(pixels, mask, box), dtype=np.float64)
        cols = cols[np.isfinite(cols)]
        if not len(cols):
            return None
        return float(np.median(cols)), float(cols.min()), float(cols.max()), \
            (box[3] - box[1]), (box[2] - box[0])

    def z_of(box: Box, d: float) -> float:
        return float(frame.z_m + (h / 2 - (box[1] + box[3]) / 2) * d / f)

    parts: list[Box] = []
    for sl in ndimage.find_objects(labels):
        if sl is None:
            continue
        box = (sl[1].start, sl[0].start, sl[1].stop, sl[0].stop)
        m = measure(box)
        if m is None or m[3] < 2 or m[4] < 2:
            continue  # a speck of noise
        d, _near_m, _far_m, bh, _bw = m
        top = frame.z_m + (h / 2 - box[1]) * d / f
        bottom = frame.z_m + (h / 2 - box[3]) * d / f
        if bh * d / f > PLATE_H_M[1] or bottom > PLATE_Z_M[1] or top < PLATE_Z_M[0]:
            continue  # too tall for a plate, or wholly above or below where plates hang
        parts.append(box)
    out = []
    for box in _merge(parts, depth, pixels, mask):
        x0, y0, x1, y1 = box
        bw, bh = x1 - x0, y1 - y0
        if bw < 3 or bh < 2:
            continue
        m = measure(box)
        if m is None:
            continue
        d = m[0]
        height_m = bh * d / f
        width_m = bw * d / f
        z = z_of(box, d)
        if not (PLATE_H_M[0] <= height_m <= PLATE_H_M[1] and PLATE_W_M[0] <= width_m <= PLATE_W_M[1]
                and PLATE_Z_M[0] <= z <= PLATE_Z_M[1]):
            continue
        mx, my = MARGIN * bw + 1, MARGIN * bh + 1
        full = (math.floor((x0 - mx) / scale), math.floor((y0 - my) / scale),
                math.ceil((x1 + mx) / scale), math.ceil((y1 + my) / scale))
        full = (max(0, full[0]), max(0, full[1]), min(frame.width, full[2]),
                min(frame.height, full[3]))
        # Within the filters' reach of the edge, the text may go on beyond it; beside
        # a nearer surface (a wall's corner in front of it), it may go on behind that.
        cut = x0 <= EDGE_PX or y0 <= EDGE_PX or x1 >= img.shape[1] - EDGE_PX \
            or y1 >= h - EDGE_PX or _occluded(
                depth if pixels is None else _profile(pixels, (0, y0, len(depth), y1)),
                x0, x1, d)
        out.append(Candidate(box=full, column=(x0 + x1) / 2 / scale, depth_m=d,
                             height_px=bh / scale, cut=cut, z_m=z,
                             text_depths=() if pixels is None else _ink_depths(
                                 pixels, mask, box), text_x0=x0))
    return out
