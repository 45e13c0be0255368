"""Frames as pixels with numpy alone (fast enough for animations of long episodes).

The seen grid: walls black, free white, unknown grey, doors brown, signs blue, room ids
red, the path so far orange, the agent green, the subgoal magenta. The belief: a heat map
through a matplotlib colour map's lookup table, unknown-free scaling to the frame's peak.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from signnav.visualisation.capture import Frame
from signnav.visualisation.render import COLOURS
from signnav.world.cells import CellKind

__all__ = ["AGENT", "PATH", "ROOM", "SIGN", "SUBGOAL", "UNKNOWN_GREY", "belief_rgb",
           "colormap_lut", "seen_rgb", "upscale"]

UNKNOWN_GREY = (150, 150, 150)
SIGN = (31, 95, 214)
ROOM = (200, 16, 26)
PATH = (255, 140, 0)
AGENT = (0, 170, 60)
SUBGOAL = (220, 0, 220)
BELIEF_CMAP = "viridis"


def _lut() -> NDArray[np.uint8]:
    """Colour of each seen kind, indexed by kind + 1 (so unknown = -1 is row 0)."""
    lut = np.zeros((len(CellKind) + 1, 3), dtype=np.uint8)
    lut[0] = UNKNOWN_GREY
    for kind, rgb in COLOURS.items():
        lut[int(kind) + 1] = rgb
    return lut


_KIND_LUT = _lut()


def upscale(image: NDArray[np.uint8], scale: int) -> NDArray[np.uint8]:
    """Each pixel as a ``scale`` x ``scale`` block."""
    if scale == 1:
        return image
    out: NDArray[np.uint8] = np.repeat(np.repeat(image, scale, axis=0), scale, axis=1)
    return out


def seen_rgb(frame: Frame, scale: int = 1, *, marks: bool = True) -> NDArray[np.uint8]:
    """(rows * scale, cols * scale, 3) picture of what the agent had seen at ``frame``;
    with ``marks``, also its path, labels, agent and subgoal."""
    kinds = frame.kinds.astype(np.int64)
    kinds[(frame.occupancy == 1) & (kinds < 0)] = int(CellKind.WALL)  # learnt by bumping
    base = _KIND_LUT[np.clip(kinds + 1, 0, len(_KIND_LUT) - 1)]
    if not marks:
        return upscale(base, scale)
    if frame.path:
        pts = np.asarray(frame.path, dtype=np.int64)
        base[pts[:, 0], pts[:, 1]] = PATH
    for cell, label in frame.labels.items():
        base[cell] = SIGN if label.sign is not None else ROOM
    img = upscale(base, scale)
    if frame.subgoal is not None:
        _mark(img, frame.subgoal, scale, SUBGOAL, grow=1)
    _mark(img, frame.position, scale, AGENT, grow=1)
    return img


def _mark(img: NDArray[np.uint8], cell: tuple[int, int], scale: int,
          rgb: tuple[int, int, int], grow: int) -> None:
    """A block one cell (plus ``grow`` pixels each side, at least a cell) around ``cell``."""
    pad = max(grow, scale // 2)
    r0, c0 = cell[0] * scale - pad, cell[1] * scale - pad
    r1, c1 = (cell[0] + 1) * scale + pad, (cell[1] + 1) * scale + pad
    img[max(0, r0):max(0, r1), max(0, c0):max(0, c1)] = rgb


def colormap_lut(name: str = BELIEF_CMAP) -> NDArray[np.uint8]:
    """(256, 3) RGB of a matplotlib colour map."""
    from matplotlib import colormaps

    rgba = colormaps[name](np.linspace(0.0, 1.0, 256))
    lut: NDArray[np.uint8] = (rgba[:, :3] * 255.0 + 0.5).astype(np.uint8)
    return lut


def belief_rgb(grid: NDArray[np.floating], scale: int = 1, *, vmax: float | None = None,
               lut: NDArray[np.uint8] | None = None) -> NDArray[np.uint8]:
    """The belief grid as a heat map, 0 at the colour map's bottom, ``vmax`` at its top."""
    top = float(grid.max()) if vmax is None else vmax
    norm = grid / top if top > 0 else np.zeros_like(grid)
    index = np.clip(norm * 255.0 + 0.5, 0, 255).astype(np.uint8)
    table = colormap_lut() if lut is None else lut
    return upscale(table[index], scale)
