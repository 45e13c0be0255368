"""Line-of-sight observation of a k x k window, vectorised with precomputed ray tables.

A cell of the window is seen when no occupied cell lies strictly between the agent and
it on the Bresenham line from the agent; occupied cells themselves are seen, so walls,
doors and the text on them are read.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.world.cells import Cell

__all__ = ["MAX_VIEW", "RayTable", "bresenham", "check_view", "fit_view", "ray_table",
           "visible_window"]

#: The largest window simulated: its ray table (k^3 entries) stays about 100 MB.
MAX_VIEW = 241


def check_view(view: object) -> int:
    """``view`` as a window size, or a :class:`ConfigError` saying what is allowed."""
    if isinstance(view, bool) or not isinstance(view, int | np.integer) or view < 1 \
            or view % 2 == 0:
        raise ConfigError(f"view must be an odd whole number >= 1 (got {view!r}); "
                          "the window is centred on the agent")
    return int(view)


def fit_view(view: int, shape: tuple[int, int]) -> int:
    """The window actually simulated for ``view`` on a map of ``shape``.

    A window of ``2 * max(rows, cols) - 1`` cells already sees the whole map from any
    cell, so a larger one sees nothing more: it is cut to that size (same observations,
    far less work). A window still larger than :data:`MAX_VIEW` is a
    :class:`ConfigError`.
    """
    k = min(check_view(view), 2 * max(shape) - 1)
    if k > MAX_VIEW:
        raise ConfigError(f"view {view} is too large to simulate on a {shape[0]} x {shape[1]} "
                          f"map; at most {MAX_VIEW}")
    return k


def bresenham(r0: int, c0: int, r1: int, c1: int) -> list[Cell]:
    """Cells of the Bresenham line from (r0, c0) to (r1, c1), both ends included."""
    cells = []
    dr, dc = abs(r1 - r0), abs(c1 - c0)
    sr = 1 if r1 > r0 else -1
    sc = 1 if c1 > c0 else -1
    err = dc - dr
    r, c = r0, c0
    while True:
        cells.append((r, c))
        if (r, c) == (r1, c1):
            return cells
        e2 = 2 * err
        if e2 > -dr:
            err -= dr
            c += sc
        if e2 < dc:
            err += dc
            r += sr


@dataclass(frozen=True, slots=True)
class RayTable:
    """For each window cell, the flat window indices strictly between it and the centre.

    ``between`` has shape (k*k, L); unused slots hold ``k*k``, an index that always
    reads as "not blocking".
    """

    view: int
    between: NDArray[np.intp]


@lru_cache(maxsize=16)
def ray_table(view: int) -> RayTable:
    """The ray table of a ``view`` x ``view`` window (cached per size)."""
    k = check_view(view)
    h = k // 2
    rays: list[list[int]] = []
    for r in range(k):
        for c in range(k):
            line = bresenham(h, h, r, c)[1:-1]
            rays.append([rr * k + cc for rr, cc in line])
    width = max(1, max(len(x) for x in rays))
    between = np.full((k * k, width), k * k, dtype=np.intp)
    for i, ray in enumerate(rays):
        between[i, : len(ray)] = ray
    between.setflags(write=False)
    return RayTable(view=k, between=between)


def visible_window(
    occupied_window: NDArray[np.bool_], inside: NDArray[np.bool_]
) -> NDArray[np.bool_]:
    """Which cells of a window centred on the agent are in line of sight.

    Args:
        occupied_window: (k, k) occupancy around the agent (cells outside the map: any value).
        inside: (k, k) mask of window cells that lie inside the map.
    """
    k = occupied_window.shape[0]
    table = ray_table(k)
    flat = np.zeros(k * k + 1, dtype=bool)
    flat[:-1] = occupied_window.ravel()
    blocked = flat[table.between].any(axis=1)
    visible: NDArray[np.bool_] = (~blocked).reshape(k, k) & inside
    return visible
