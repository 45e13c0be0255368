"""Line-of-sight observation of a k x k window, vectorised with precomputed ray tables.

A cell of the window is seen when no occupied cell lies strictly between the agent and
it on the Bresenham line from the agent; occupied cells themselves are seen, so walls,
doors and the text on them are read.

Two sensor models (:class:`SensorSpec`, ``--sensor``):

* ``window`` (the paper, the default): every cell of the window in line of sight;
* ``cone:fov=DEG:range=CELLS``: a forward-facing sensor. Of the window it sees only the
  cells within ``range`` cells (centre to centre) whose bearing from the agent is within
  ``fov / 2`` of the agent's heading, in line of sight, plus the agent's own cell. The
  heading is one of the four grid directions (an :class:`~signnav.world.cells.Action`).
  The cone masks are precomputed per (view, fov, range, heading), like the ray tables.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.world.cells import DELTAS, Action, Cell
from signnav.world.grid import GridMap

__all__ = [
    "MAX_VIEW",
    "OUTSIDE",
    "GridSensor",
    "RayTable",
    "SensorSpec",
    "bresenham",
    "check_view",
    "cone_mask",
    "fit_view",
    "parse_sensor",
    "ray_table",
    "visible_window",
]

OUTSIDE = -2  # padding value for cells beyond the map edge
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
    occupied_window: NDArray[np.bool_], inside: NDArray[np.bool_],
    cone: NDArray[np.bool_] | None = None,
) -> NDArray[np.bool_]:
    """Which cells of a window centred on the agent are in line of sight.

    Args:
        occupied_window: (k, k) occupancy around the agent (cells outside the map: any value).
        inside: (k, k) mask of window cells that lie inside the map.
        cone: (k, k) mask of the cells a directional sensor covers (:func:`cone_mask`);
            ``None`` for the whole window.
    """
    k = occupied_window.shape[0]
    table = ray_table(k)
    flat = np.zeros(k * k + 1, dtype=bool)
    flat[:-1] = occupied_window.ravel()
    blocked = flat[table.between].any(axis=1)
    visible: NDArray[np.bool_] = (~blocked).reshape(k, k) & inside
    if cone is not None:
        visible &= cone
    return visible


# -- sensor models ----------------------------------------------------------------------
SensorKind = Literal["window", "cone"]


@dataclass(frozen=True, slots=True, kw_only=True)
class SensorSpec:
    """What the agent sees of its window: all of it, or a forward-facing cone.

    ``fov`` (degrees, full angle) and ``range`` (cells) only matter for ``cone``.
    ``str(spec)`` is the canonical text (``window``, ``cone:fov=120:range=15``).
    """

    kind: SensorKind = "window"
    fov: float = 120.0
    range: float = 15.0

    @property
    def directional(self) -> bool:
        """Whether what is seen depends on the heading (and turning costs a step)."""
        return self.kind == "cone"

    def __str__(self) -> str:
        if self.kind == "window":
            return "window"
        return f"cone:fov={self.fov:g}:range={self.range:g}"


_CONE_KEYS = ("fov", "range")


def parse_sensor(spec: str | SensorSpec | None) -> SensorSpec:
    """A sensor spec (``window``, ``cone``, ``cone:fov=120:range=15``) as a :class:`SensorSpec`."""
    if spec is None:
        return SensorSpec()
    if isinstance(spec, SensorSpec):
        return spec
    name, *parts = str(spec).strip().split(":")
    if name == "window" and not parts:
        return SensorSpec()
    if name != "cone":
        raise ConfigError(f"sensor must be 'window' or 'cone[:fov=DEG][:range=CELLS]', "
                          f"got {spec!r}")
    values: dict[str, Any] = {}
    for part in parts:
        key, sep, value = part.partition("=")
        if not sep or key not in _CONE_KEYS or key in values:
            raise ConfigError(f"cone sensor options are fov=DEG and range=CELLS, once each "
                              f"(got {part!r} in {spec!r})")
        try:
            number = float(value)
        except ValueError:
            raise ConfigError(f"sensor option {key} must be a number, got {value!r}") from None
        values[key] = number
    fov, rng = values.get("fov", 120.0), values.get("range", 15.0)
    if not (0 < fov <= 360) or not math.isfinite(fov):
        raise ConfigError(f"sensor fov must be in (0, 360] degrees, got {fov:g}")
    if not (rng >= 1) or not math.isfinite(rng):
        raise ConfigError(f"sensor range must be at least 1 cell, got {rng:g}")
    return SensorSpec(kind="cone", fov=fov, range=rng)


@lru_cache(maxsize=64)
def cone_mask(view: int, fov: float, range_: float, heading: int) -> NDArray[np.bool_]:
    """(k, k) cells of the window a cone sensor facing ``heading`` covers (read-only).

    A cell is covered when its centre is at most ``range_`` cells from the agent's and
    its bearing is within ``fov / 2`` degrees of the heading; the agent's cell always is.
    """
    k = check_view(view)
    h = k // 2
    dr, dc = np.mgrid[-h:h + 1, -h:h + 1]
    hr, hc = (int(v) for v in DELTAS[int(Action(heading))])
    dist = np.hypot(dr, dc)
    cos = np.divide(dr * hr + dc * hc, dist, out=np.ones_like(dist), where=dist > 0)
    half = math.radians(fov / 2.0)
    mask: NDArray[np.bool_] = (dist <= range_ + 1e-9) & (cos >= math.cos(half) - 1e-9)
    mask[h, h] = True
    mask.setflags(write=False)
    return mask


class GridSensor:
    """Observations of a map around any cell: the simulator's and the robot loop's eyes.

    Args:
        grid_map: The ground-truth (or annotated) map.
        view: Window size k (odd).
        sensor: The sensor model; a directional one needs ``view >= 3``.
    """

    def __init__(self, grid_map: GridMap, *, view: int,
                 sensor: str | SensorSpec | None = None) -> None:
        self.map = grid_map
        self.view = check_view(view)
        self.spec = parse_sensor(sensor)
        if self.spec.directional and self.view < 3:
            raise ConfigError(f"the {self.spec} sensor needs view >= 3 (got {self.view}): "
                              "after a turn the agent must see the cell ahead")
        k = self.view
        h = k // 2
        rows, cols = grid_map.shape
        self._padded = np.full((rows + 2 * h, cols + 2 * h), OUTSIDE, dtype=np.int8)
        self._padded[h:h + rows, h:h + cols] = grid_map.kinds
        self._padded_labels = np.full(self._padded.shape, -1, dtype=np.int32)
        self._padded_labels[h:h + rows, h:h + cols] = grid_map.label_index
        self._label_items = [
            {"room": lab.room or "", "sign": lab.sign or ""} for lab in grid_map.labels.values()
        ]
        self._label_cells = grid_map.label_cells

    def observe(self, position: Cell, heading: Action | int = Action.UP) -> dict[str, Any]:
        """``occupancy``, ``kinds``, ``position`` and ``labels`` seen from ``position``.

        ``heading`` only matters for a directional sensor.
        """
        k = self.view
        r, c = position
        window = self._padded[r:r + k, c:c + k]
        inside = window != OUTSIDE
        cone = cone_mask(k, self.spec.fov, self.spec.range, int(heading)) \
            if self.spec.directional else None
        visible = visible_window(window > 0, inside, cone)
        kinds = np.where(visible, window, -1).astype(np.int8)
        occupancy = np.where(visible, (window > 0).astype(np.int8), -1).astype(np.int8)
        idx = self._padded_labels[r:r + k, c:c + k][visible]
        labels = tuple(
            {"cell": np.array(self._label_cells[i], dtype=np.int64), **self._label_items[i]}
            for i in np.sort(idx[idx >= 0])
        )
        return {
            "occupancy": occupancy,
            "kinds": kinds,
            "position": np.array(position, dtype=np.int64),
            "labels": labels,
        }
