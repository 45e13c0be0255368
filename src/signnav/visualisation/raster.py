"""Frames as pixels with numpy alone (fast enough for animations of long episodes).

Pictures are drawn as indices into one fixed 256-colour :data:`PALETTE`, so a GIF needs
no colour quantisation: the seen grid (walls black, free white, unknown grey, doors
brown, signs blue, room ids red, the path so far orange, the agent green, the subgoal
magenta) and the belief as a heat map of the probability over cells on a log scale
(one scale for a whole animation: :func:`belief_scale`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from signnav.visualisation.capture import Frame
from signnav.visualisation.style import BELIEF_CMAP, COLOURS, MARKS, UNKNOWN_GREY
from signnav.vocabulary import Seen
from signnav.world.cells import CellKind

__all__ = ["AGENT", "BELIEF_CMAP", "CAPTION", "GOAL", "PALETTE", "PATH", "ROOM", "SIGN",
           "SUBGOAL", "TEXT", "WHITE", "belief_bar", "belief_index", "belief_level",
           "belief_scale", "camera_index", "rgb", "seen_index", "seen_rgb", "upscale"]

# Palette slots: 0-3 seen cell kinds (by kind + 1), then marks and text, then the map.
SIGN, ROOM, PATH, AGENT, SUBGOAL, TEXT, WHITE, CAPTION, NOTE, GOAL = range(4, 14)
_MARKS = {SIGN: MARKS["sign"], ROOM: MARKS["room"], PATH: MARKS["path"],
          AGENT: MARKS["agent"], SUBGOAL: MARKS["subgoal"], TEXT: (0, 0, 0),
          WHITE: (255, 255, 255), CAPTION: (120, 0, 90), NOTE: (70, 70, 70),
          GOAL: MARKS["goal"]}
_BELIEF0, _LEVELS = 16, 208
#: Then a grey ramp for camera pictures (what a robot's camera saw, in grey).
_GREY0, _GREYS = _BELIEF0 + _LEVELS, 256 - _BELIEF0 - _LEVELS


def _palette() -> NDArray[np.uint8]:
    from matplotlib import colormaps

    pal = np.zeros((256, 3), dtype=np.uint8)
    pal[0] = UNKNOWN_GREY
    for kind, colour in COLOURS.items():
        pal[int(kind) + 1] = colour
    for slot, colour in _MARKS.items():
        pal[slot] = colour
    rgba = colormaps[BELIEF_CMAP](np.linspace(0.0, 1.0, _LEVELS))
    pal[_BELIEF0:_BELIEF0 + _LEVELS] = (rgba[:, :3] * 255.0 + 0.5).astype(np.uint8)
    pal[_GREY0:] = np.round(np.linspace(0, 255, _GREYS))[:, None].astype(np.uint8)
    return pal


#: The 256 colours every raster picture indexes.
PALETTE = _palette()


def rgb(index: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """An index picture in RGB."""
    out: NDArray[np.uint8] = PALETTE[index]
    return out


def upscale(image: NDArray[np.uint8], scale: int) -> NDArray[np.uint8]:
    """Each pixel as a ``scale`` x ``scale`` block."""
    if scale == 1:
        return image
    out: NDArray[np.uint8] = np.repeat(np.repeat(image, scale, axis=0), scale, axis=1)
    return out


def seen_index(frame: Frame, scale: int = 1, *, marks: bool = True) -> NDArray[np.uint8]:
    """(rows * scale, cols * scale) palette picture of what the agent had seen at
    ``frame``; with ``marks``, also its path, labels, agent and subgoal."""
    kinds = frame.kinds.astype(np.int64)
    learnt = (frame.occupancy == Seen.OCCUPIED) & (kinds == Seen.UNKNOWN)  # by bumping
    kinds[learnt] = int(CellKind.WALL)
    base = np.clip(kinds + 1, 0, len(CellKind)).astype(np.uint8)
    if not marks:
        return upscale(base, scale)
    if frame.path:
        pts = np.asarray(frame.path, dtype=np.int64)
        base[pts[:, 0], pts[:, 1]] = PATH
    for cell, label in frame.labels.items():
        base[cell] = SIGN if label.sign is not None else ROOM
    img = upscale(base, scale)
    if frame.subgoal is not None:  # a size larger: it rings the agent standing on it
        _mark(img, frame.subgoal, scale, SUBGOAL, grow=1 + max(1, scale // 3))
    _mark(img, frame.position, scale, AGENT)
    return img


def seen_rgb(frame: Frame, scale: int = 1, *, marks: bool = True) -> NDArray[np.uint8]:
    """:func:`seen_index` in RGB."""
    return rgb(seen_index(frame, scale, marks=marks))


def _mark(img: NDArray[np.uint8], cell: tuple[int, int], scale: int, slot: int,
          grow: int = 0) -> None:
    """The cell's block, grown to at least about 6 pixels a side on small scales (and by
    ``grow`` pixels more each way)."""
    pad = max(0, 3 - scale // 2) + grow
    r0, c0 = cell[0] * scale - pad, cell[1] * scale - pad
    r1, c1 = (cell[0] + 1) * scale + pad, (cell[1] + 1) * scale + pad
    img[max(0, r0):max(0, r1), max(0, c0):max(0, c1)] = slot


def belief_scale(grids: list[NDArray[np.floating]]) -> tuple[float, float]:
    """One logarithmic scale (low, high) for the beliefs of an animation: each grid as a
    probability over cells, from the highest any cell gets down
    :data:`~signnav.visualisation.style.BELIEF_DECADES` decades."""
    from signnav.visualisation.capture import normalised
    from signnav.visualisation.style import BELIEF_DECADES

    peak = max((float(normalised(g).max()) for g in grids), default=0.0)
    peak = peak if peak > 0 else 1.0
    return (peak * 10 ** -BELIEF_DECADES, peak)


def belief_level(values: NDArray[np.floating], scale: tuple[float, float]) -> NDArray[np.float64]:
    """Probabilities on the log ``scale`` as 0..1 (below its low end: 0)."""
    low, high = scale
    v = np.maximum(np.asarray(values, dtype=np.float64), low)
    out: NDArray[np.float64] = np.clip(np.log10(v / low) / np.log10(high / low), 0.0, 1.0)
    return out


def belief_index(grid: NDArray[np.floating], scale: int = 1, *,
                 levels: tuple[float, float] | None = None) -> NDArray[np.uint8]:
    """The belief grid, normalised to a probability over cells, as a palette heat map
    on the log scale ``levels`` (:func:`belief_scale`; default: this grid's own)."""
    from signnav.visualisation.capture import normalised

    p = normalised(grid)
    level = belief_level(p, levels or belief_scale([grid]))
    index = (_BELIEF0 + np.clip(level * (_LEVELS - 1) + 0.5, 0, _LEVELS - 1)).astype(np.uint8)
    return upscale(index, scale)


def belief_bar(width: int, height: int) -> NDArray[np.uint8]:
    """A horizontal colour bar of the belief palette, low on the left."""
    row = (_BELIEF0 + np.round(np.linspace(0, _LEVELS - 1, max(width, 1)))).astype(np.uint8)
    out: NDArray[np.uint8] = np.repeat(row[None, :], height, axis=0)
    return out


def camera_index(pictures: Sequence[NDArray[np.uint8]],
                 boxes: Sequence[Sequence[tuple[tuple[int, int, int, int], int]]],
                 height: int) -> NDArray[np.uint8]:
    """Camera pictures (RGB, each with the boxes of what was read on it, in its own
    pixels, and the palette slot to draw each in) side by side in grey, each scaled to
    ``height`` pixels."""
    tiles = []
    for picture, marks in zip(pictures, boxes, strict=True):
        h, w = picture.shape[:2]
        k = height / max(h, 1)
        width = max(1, round(w * k))
        rows = np.minimum((np.arange(height) / k).astype(np.int64), h - 1)
        cols = np.minimum((np.arange(width) / k).astype(np.int64), w - 1)
        grey = picture[rows][:, cols].astype(np.float32).mean(axis=2)
        tile = (_GREY0 + np.round(grey * (_GREYS - 1) / 255.0)).astype(np.uint8)
        for (x0, y0, x1, y1), slot in marks:
            a0, b0 = int(np.clip(x0 * k, 0, width - 1)), int(np.clip(y0 * k, 0, height - 1))
            a1, b1 = int(np.clip(x1 * k, 0, width - 1)), int(np.clip(y1 * k, 0, height - 1))
            tile[b0:b1 + 1, [a0, a1]] = slot
            tile[[b0, b1], a0:a1 + 1] = slot
        tiles.append(tile)
        tiles.append(np.full((height, 2), WHITE, dtype=np.uint8))
    if not tiles:
        return np.zeros((height, 0), dtype=np.uint8)
    out: NDArray[np.uint8] = np.concatenate(tiles[:-1], axis=1)
    return out
