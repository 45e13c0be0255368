"""Arrows and bars found by their shape, for the glyphs a text recogniser has no class for.

A recogniser trained on words reads the digits and letters of a sign well and its arrows
badly: it drops a bar ("|", the field separator of arrow signs) or reads it as "1", reads
"^" as "~", "<-" as "-", and misses "↓" outright. So the glyphs that carry a sign's
directions are found in the crop by their shape, before the recogniser sees it
(:func:`find_glyphs`), painted out of the crop (:func:`mask_glyphs`), and put back into
the text the recogniser read at their places (:func:`merge_glyphs`).

The crop is binarised against its plate (ink: the pixels far from the plate's colour,
whatever the polarity) and cut into connected components. Each component is measured
against the text beside it (its row's cap height and baseline, from the digits and
letters around it):

* a **bar**: thin, solid, upright, as tall as the capitals or more, reaching below the
  baseline or standing apart (a "1" has a flag, an "l" or an "I" stands in a word);
* an **arrow** (←→↑↓): long one way, with a shaft (a thin run through the component's
  middle) at one end and a head at the other that grows from a tip (a "T" or a "t" has
  its bar at its very end), the head symmetric about the shaft;
* a **chevron** (<, >, ^, v): two strokes meeting at an apex, two runs of ink at one
  side and one at the other; "^" hangs high in the line, "v" sits on the baseline; a
  dash just before ">" or after "<" makes one arrow with it ("->", "<-").

A chevron or an arrow counts only standing apart from its neighbours by a space (a
letter inside a word is close to the next): a "v" in "level" or a "t" in "to" is text.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from signnav.perception.engines import TextLine

__all__ = ["GLYPH_TOKENS", "Glyph", "find_glyphs", "mask_glyphs", "merge_glyphs"]

#: The crop is scaled up until it is this tall (pixels), so that small glyphs have
#: strokes of a few pixels; never by more than :data:`MAX_SCALE`.
WORK_HEIGHT_PX = 400
MAX_SCALE = 4.0
#: Ink differs from the plate by at least this (grey levels).
MIN_CONTRAST = 30.0
#: A glyph stands apart from the next component by this much of the cap height.
SPACE = 0.22
#: A bar that does not reach below the baseline stands apart by more: a word space (the
#: "ll" of "hall" are closer).
BAR_SPACE = 0.35
#: A glyph has at least this much ink (a fraction of the cap height squared: a thin
#: caret at 4 m has about 0.09).
MIN_INK = 0.03
#: How sure a glyph found by shape is (the confidence its text line gets).
GLYPH_CONFIDENCE = 0.9

TOKENS = {"left": "←", "right": "→", "up": "↑", "down": "↓", "bar": "|"}
#: The text of a glyph's piece (:func:`merge_glyphs`).
GLYPH_TOKENS = frozenset(TOKENS.values())


@dataclass(frozen=True, slots=True)
class Glyph:
    """A glyph found by its shape: ``kind`` (left, right, up, down, bar), its box in
    crop pixels, and the ink pixels of it (a mask of the box, crop resolution)."""

    kind: str
    box: tuple[int, int, int, int]
    ink: NDArray[np.bool_]

    @property
    def token(self) -> str:
        return TOKENS[self.kind]


@dataclass(frozen=True, slots=True)
class _Part:
    sl: tuple[slice, slice]
    mask: NDArray[np.bool_]  # the component's own pixels in its box

    @property
    def x0(self) -> int:
        return int(self.sl[1].start)

    @property
    def x1(self) -> int:
        return int(self.sl[1].stop)

    @property
    def y0(self) -> int:
        return int(self.sl[0].start)

    @property
    def y1(self) -> int:
        return int(self.sl[0].stop)

    @property
    def h(self) -> int:
        return self.y1 - self.y0

    @property
    def w(self) -> int:
        return self.x1 - self.x0


def _ink(crop: NDArray[np.uint8]) -> tuple[NDArray[np.bool_], float, NDArray[np.float64]]:
    """(ink mask at the work scale, the scale, the plate's colour)."""
    from scipy import ndimage  # (loaded when first used)

    img = crop.astype(np.float64)
    h, w = img.shape[:2]
    k = float(min(MAX_SCALE, max(1.0, WORK_HEIGHT_PX / max(h, 1))))
    centre = img[h // 5: h - h // 5 or h, w // 5: w - w // 5 or w].reshape(-1, 3)
    grey_c = centre.mean(axis=1)
    plate_grey = float(np.median(grey_c))
    plate = np.median(centre[np.abs(grey_c - plate_grey) < 20], axis=0) \
        if np.any(np.abs(grey_c - plate_grey) < 20) else centre.mean(axis=0)
    grey = img.mean(axis=2)
    if k > 1.0:
        grey = ndimage.zoom(grey, k, order=1)
    diff = np.abs(grey - plate_grey)
    # The threshold between plate and ink: Otsu's, on the differences in the middle.
    inner = diff[diff.shape[0] // 5: -(diff.shape[0] // 5) or None,
                 diff.shape[1] // 5: -(diff.shape[1] // 5) or None]
    t = max(MIN_CONTRAST, _otsu(inner.ravel()))
    ink = diff > t
    # Only what lies on the plate: the plate-coloured region round the middle with the
    # text's holes filled (the wall beside it and the plate's frame line drop out).
    labels, n = ndimage.label(~ink)
    if n:
        mid = labels[labels.shape[0] // 3: 2 * labels.shape[0] // 3,
                     labels.shape[1] // 3: 2 * labels.shape[1] // 3]
        counts = np.bincount(mid.ravel(), minlength=n + 1)
        counts[0] = 0
        region = ndimage.binary_fill_holes(labels == int(np.argmax(counts)))
        if region.mean() > 0.15:
            # Ink at the plate's very edge is the edge's (its anti-aliasing, a frame).
            ink &= ndimage.binary_erosion(region, iterations=3)
    return ink, k, plate


def _otsu(values: NDArray[np.float64]) -> float:
    if values.size == 0:
        return MIN_CONTRAST
    hist, edges = np.histogram(values, bins=64, range=(0.0, 256.0))
    p = hist.astype(np.float64) / max(1, hist.sum())
    omega = np.cumsum(p)
    mids = (edges[:-1] + edges[1:]) / 2
    mu = np.cumsum(p * mids)
    total = mu[-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        between = (total * omega - mu) ** 2 / (omega * (1 - omega))
    between = np.nan_to_num(between)
    return float(mids[int(np.argmax(between))])


def _runs(line: NDArray[np.bool_]) -> int:
    """The number of runs of ink along a line of pixels."""
    return int(line[0]) + int(np.count_nonzero(line[1:] & ~line[:-1]))


def _column_runs(m: NDArray[np.bool_]) -> NDArray[np.int64]:
    """The number of runs of ink down each column of ``m``."""
    runs: NDArray[np.int64] = m[0].astype(np.int64) + np.count_nonzero(m[1:] & ~m[:-1], axis=0)
    return runs


def _extent(mask: NDArray[np.bool_], axis: int) -> NDArray[np.float64]:
    """Per column (axis 0) or row (axis 1): the span of ink across it, 0-1 of the box."""
    m = mask if axis == 0 else mask.T
    n = m.shape[0]
    has = m.any(axis=0)
    first = np.argmax(m, axis=0)
    last = n - 1 - np.argmax(m[::-1], axis=0)
    return np.where(has, (last - first + 1) / n, 0.0)


def _arrow(part: _Part, along: int) -> str | None:
    """"head-last" / "head-first" for an arrow along columns (``along`` 0: a horizontal
    one, its head at the right or left) or rows (1: head at the bottom or top)."""
    mask = part.mask
    e = _extent(mask, along)  # across the shaft, for each position along it
    n = len(e)
    if n < 6:
        return None
    # The shaft: thin against the head (a blurred shaft is thick, but half the head).
    thin = e <= max(0.3, min(0.6 * float(e.max()), 1.3 * float(np.median(e))))
    # The shaft runs through the middle of the box.
    m = mask if along == 0 else mask.T
    rows = np.arange(m.shape[0])[:, None]
    with np.errstate(invalid="ignore"):
        centre = (m * rows).sum(axis=0) / np.maximum(m.sum(axis=0), 1) / max(1, m.shape[0] - 1)
    for head_last in (True, False):
        ee = e if head_last else e[::-1]
        tt = thin if head_last else thin[::-1]
        cc = centre if head_last else centre[::-1]
        tail = int(np.argmin(tt)) if not tt.all() else n  # thin positions from the tail end
        if tail < 0.3 * n or not np.all(np.abs(cc[:tail] - 0.5) < 0.3):
            continue  # (in perspective the shaft slants a little)
        head = ee[tail:]
        if len(head) < 2 or head.max() < 0.6:
            continue
        peak = int(np.argmax(head))
        if head[-1] > 0.6 * head[peak] or peak >= len(head) - max(1, n // 12):
            continue  # no tip: a T's bar, an L's foot
        slope = head[peak + 1:]
        if ((slope > 0.3 * head[peak]) & (slope < 0.9 * head[peak])).mean() < 0.4:
            continue  # a bar across a stem (a 4), not a head narrowing to its tip
        # The head is symmetric about the shaft: as much ink on either side of the
        # line the shaft comes in on.
        hm = m[:, tail:] if head_last else m[:, : n - tail]
        mid = float(np.median(cc[max(0, tail - 3):tail])) * (m.shape[0] - 1) + 0.5
        above = int(hm[: int(mid)].sum())
        below = int(hm[int(np.ceil(mid)):].sum())
        if min(above, below) < 0.5 * max(above, below):
            continue
        return "head-last" if head_last else "head-first"
    return None


def _chevron(part: _Part) -> str | None:
    """Where a chevron's apex points (right, left, up, down), if the part is one: two
    arms, apart across the open half and closing in to one short run at the apex, as
    much ink on either side of its axis."""
    mask = part.mask
    if min(mask.shape) < 4 or mask.mean() > 0.6:
        return None
    for way, m in (("right", mask), ("left", mask[:, ::-1]), ("down", mask.T),
                   ("up", mask.T[:, ::-1])):
        across, n = m.shape  # the arms open at column 0 and meet at column n - 1
        runs = _column_runs(m)
        # Apart across the open half (its very edge aside: in perspective, or at the
        # ends of its strokes, one arm may reach past the other).
        arms = runs[n // 10: max(n // 10 + 1, 6 * n // 10)]
        if (arms == 2).mean() < 0.5:
            continue
        apex = m[:, n - max(1, n // 8):]
        if np.median(runs[n - max(2, n // 6):]) > 1 or apex.any(axis=1).sum() > 0.5 * across:
            continue
        at = np.nonzero(apex.any(axis=1))[0]
        if not len(at) or abs(float(at.mean()) / max(1, across - 1) - 0.5) > 0.1:
            continue  # the arms meet off the middle: a 7, a Z
        cols = [i for i in range(n) if runs[i] == 2]
        gaps = []
        for i in cols:
            rows = np.nonzero(m[:, i])[0]
            jump = np.nonzero(np.diff(rows) > 1)[0]
            gaps.append(float(rows[jump[0] + 1] - rows[jump[0]]) if len(jump) else 0.0)
        if len(gaps) < 2 or gaps[-1] > 0.7 * gaps[0]:
            continue  # the arms do not close in
        upper = int(m[: across // 2].sum())
        lower = int(m[(across + 1) // 2:].sum())
        if min(upper, lower) < 0.6 * max(upper, lower):
            continue
        return way
    return None


def _lines_at(text: list[_Part], x: float, p: _Part) -> tuple[float, float]:
    """The cap line and the baseline at column ``x``, from the letters ``text`` beside
    it (extended along their slant when there are two); ``p``'s own without any."""
    if not text:
        return float(p.y0), float(p.y1)
    if len(text) == 1 or abs((text[1].x0 + text[1].x1) - (text[0].x0 + text[0].x1)) < 2:
        return float(np.mean([q.y0 for q in text])), float(np.mean([q.y1 for q in text]))
    a, b = text
    xa, xb = (a.x0 + a.x1) / 2, (b.x0 + b.x1) / 2
    t = (x - xa) / (xb - xa)
    return a.y0 + t * (b.y0 - a.y0), a.y1 + t * (b.y1 - a.y1)


def find_glyphs(crop: NDArray[np.uint8]) -> list[Glyph]:
    """The arrows and bars of ``crop`` (RGB uint8), left to right in each row."""
    from scipy import ndimage  # (loaded when first used)

    if crop.ndim != 3 or min(crop.shape[:2]) < 8:
        return []
    ink, k, _ = _ink(crop)
    labels, n = ndimage.label(ink, structure=np.ones((3, 3), dtype=bool))
    if n == 0 or n > 400:
        return []
    parts = [_Part(sl, labels[sl] == i + 1) for i, sl in enumerate(ndimage.find_objects(labels))
             if sl is not None]
    H, W = ink.shape
    parts = [p for p in parts if p.x0 > 0 and p.y0 > 0 and p.x1 < W and p.y1 < H
             and p.mask.sum() >= 6]
    if not parts:
        return []
    # The cap height: the median height of the largest parts (the letters and digits;
    # specks of noise are many and small).
    most = max(int(p.mask.sum()) for p in parts)
    cap = float(np.median([p.h for p in parts if p.mask.sum() >= 0.25 * most]))
    parts = [p for p in parts if p.h <= 3.0 * cap and p.w <= 6.0 * cap]
    found: list[tuple[str, list[_Part]]] = []
    used: set[int] = set()
    order = sorted(range(len(parts)), key=lambda i: parts[i].x0)

    def row_of(p: _Part) -> list[_Part]:
        return [q for q in parts if q is not p and min(q.y1, p.y1) - max(q.y0, p.y0)
                > 0.3 * min(q.h, p.h, cap)]

    def letters(row: list[_Part]) -> list[_Part]:
        return [q for q in row if 0.75 * cap <= q.h <= 1.1 * cap]

    def apart(group: list[_Part], row: list[_Part], space: float = SPACE) -> bool:
        x0, x1 = min(p.x0 for p in group), max(p.x1 for p in group)
        others = [q for q in row if q not in group]
        gap_l = min((x0 - q.x1 for q in others if q.x1 <= x0 + 1), default=np.inf)
        gap_r = min((q.x0 - x1 for q in others if q.x0 >= x1 - 1), default=np.inf)
        return bool(gap_l >= space * cap and gap_r >= space * cap)

    for i in order:
        if i in used:
            continue
        p = parts[i]
        if p.mask.sum() < MIN_INK * cap * cap:
            continue  # a speck, or a dot
        row = row_of(p)
        # The baseline and cap line beside it, from the nearest letters (a row slants
        # in perspective).
        text = sorted(letters(row), key=lambda q: abs((q.x0 + q.x1) - (p.x0 + p.x1)))[:2]
        top, base = _lines_at(text, (p.x0 + p.x1) / 2, p)
        local = base - top
        fill = float(p.mask.mean())
        descends = p.h >= 1.12 * cap and p.y1 - base >= 0.1 * cap
        if p.w <= 0.3 * p.h and fill >= 0.8 and p.h >= 0.85 * cap and (
                descends or apart([p], row, BAR_SPACE)):
            found.append(("bar", [p]))
            used.add(i)
            continue
        if p.w >= 1.1 * p.h and p.w >= 0.5 * cap and p.h >= 0.3 * cap:
            way = _arrow(p, 0)
            if way is not None and apart([p], row):
                found.append(("right" if way == "head-last" else "left", [p]))
                used.add(i)
                continue
        if p.h >= 1.3 * p.w and p.h >= 0.55 * cap:
            way = _arrow(p, 1)
            if way is not None and apart([p], row):
                found.append(("down" if way == "head-last" else "up", [p]))
                used.add(i)
                continue
        if p.h > 1.1 * cap or p.h < 0.25 * cap:
            continue
        way = _chevron(p)
        if way is None:
            continue
        if way in ("up", "down"):
            high = p.y1 <= top + 0.65 * local
            low = abs(p.y1 - base) <= 0.15 * local
            if ((way == "up" and high) or (way == "down" and low)) and apart([p], row):
                found.append((way, [p]))
                used.add(i)
            continue
        # "->" / "<-": a dash on the open side, at the chevron's middle height.
        group = [p]
        for j in order:
            q = parts[j]
            if j in used or q is p or q.w < 1.5 * q.h or q.h > 0.35 * cap:
                continue
            mid = (q.y0 + q.y1) / 2
            if not p.y0 < mid < p.y1:
                continue
            gap = p.x0 - q.x1 if way == "right" else q.x0 - p.x1
            if -2 <= gap <= SPACE * cap:
                group.append(q)
                used.add(j)
                break
        if apart(group, row):
            found.append((way, group))
            used.add(i)
    out: list[Glyph] = []
    for kind, group in found:
        x0 = min(g.x0 for g in group)
        y0 = min(g.y0 for g in group)
        x1 = max(g.x1 for g in group)
        y1 = max(g.y1 for g in group)
        full = np.zeros((y1 - y0, x1 - x0), dtype=bool)
        for g in group:
            full[g.y0 - y0:g.y1 - y0, g.x0 - x0:g.x1 - x0] |= g.mask
        box = (int(x0 / k), int(y0 / k), int(np.ceil(x1 / k)), int(np.ceil(y1 / k)))
        bh, bw = box[3] - box[1], box[2] - box[0]
        rows = np.minimum((np.arange(bh) * k).astype(np.int64), full.shape[0] - 1)
        cols = np.minimum((np.arange(bw) * k).astype(np.int64), full.shape[1] - 1)
        small = full[rows][:, cols]
        out.append(Glyph(kind=kind, box=box, ink=np.asarray(small, dtype=bool)))
    return out


def mask_glyphs(crop: NDArray[np.uint8], glyphs: Sequence[Glyph]) -> NDArray[np.uint8]:
    """``crop`` with the glyphs' ink (and a pixel round it) painted the plate's colour,
    so that the recogniser reads the text without them."""
    from scipy import ndimage  # (loaded when first used)

    if not glyphs:
        return crop
    _, _, plate = _ink(crop)
    out = crop.copy()
    h, w = crop.shape[:2]
    for g in glyphs:
        x0, y0 = g.box[0], g.box[1]
        ink = ndimage.binary_dilation(np.pad(g.ink, 2), iterations=2)
        ys, xs = np.nonzero(ink)
        ys, xs = ys + y0 - 2, xs + x0 - 2
        keep = (ys >= 0) & (ys < h) & (xs >= 0) & (xs < w)
        out[ys[keep], xs[keep]] = plate.astype(np.uint8)
    return out


def merge_glyphs(lines: Sequence[TextLine], glyphs: Sequence[Glyph]) -> list[TextLine]:
    """The recogniser's ``lines`` (read with the glyphs painted out) and the glyphs as
    one list of pieces, each glyph a piece of its own, as tall as the line it stands in.

    A line that a glyph stands inside is cut at the space the glyph left (the nearest
    to where it stands, taking the characters as even in width); a glyph at a line's
    end (a detector's box reaches a little past its text) only trims the line's box."""
    pieces = list(lines)
    for g in sorted(glyphs, key=lambda g: g.box[0]):
        gx = (g.box[0] + g.box[2]) / 2
        gy0, gy1 = g.box[1], g.box[3]
        at_line: int | None = None
        best = (0.0, 0.0)
        for i, line in enumerate(pieces):
            x0, y0, x1, y1 = line.box
            share = (min(y1, gy1) - max(y0, gy0)) / max(1, min(y1 - y0, gy1 - gy0))
            if share <= 1 / 3:
                continue
            # The line it shares most of its height with (rows slant in perspective, and
            # a glyph at a row's end may reach into the next row's box), then the nearest.
            score = (round(share, 1), -_gap(line.box, g.box))
            if at_line is None or score > best:
                at_line, best = i, score
        if at_line is not None:
            line = pieces[at_line]
            x0, y0, x1, y1 = line.box
            gy0, gy1 = y0, y1
            if x0 < g.box[2] and g.box[0] < x1:  # in it, or its box reaching over
                pieces[at_line:at_line + 1] = _cut(line, g, gx)
        pieces.append(TextLine((g.box[0], gy0, g.box[2], gy1), g.token, GLYPH_CONFIDENCE))
    return pieces


def _cut(line: TextLine, g: Glyph, gx: float) -> list[TextLine]:
    """``line`` with glyph ``g`` standing inside it at column ``gx``: cut at the space
    nearest to it, or, with none near, its box trimmed off the glyph."""
    x0, y0, x1, y1 = line.box
    text = line.text
    at = (gx - x0) / max(1, x1 - x0) * len(text)
    spaces = [j for j, ch in enumerate(text) if ch == " " and abs(j + 0.5 - at) <= 2.5]
    if spaces:
        cut = min(spaces, key=lambda j: abs(j + 0.5 - at))
        new = [TextLine((x0, y0, int(g.box[0]), y1), text[:cut].strip(), line.confidence),
               TextLine((int(g.box[2]), y0, x1, y1), text[cut:].strip(), line.confidence)]
        return [t for t in new if t.text]
    if at < len(text) / 2:
        return [TextLine((max(x0, g.box[2]), y0, x1, y1), text, line.confidence)]
    return [TextLine((x0, y0, min(x1, g.box[0]), y1), text, line.confidence)]


def _gap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> int:
    """How far apart two boxes are along the rows (0 when they overlap)."""
    return max(0, a[0] - b[2], b[0] - a[2])
