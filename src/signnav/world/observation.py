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
* ``camera[:fov=DEG][:range=CELLS][:size=WxH][:cameras=N]``: occupancy and cell kinds
  from the whole window (a robot has a lidar), text only through ``N`` cameras spread
  round the body (:mod:`signnav.world.camera`). The observation's ``frames`` holds one
  :class:`~signnav.world.camera.CameraFrame` a camera, and its ``labels`` are the plates
  some camera shows (what a perfect reader would read: the ``truth`` perception); a
  reader of the frames (``--perception ocr``) replaces them with what it read.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError
from signnav.options import check_fields, option
from signnav.registry import Registry
from signnav.vocabulary import Seen
from signnav.world.cells import DELTAS, Action, Cell
from signnav.world.grid import GridMap

if TYPE_CHECKING:
    from signnav.world.camera import CameraRig

__all__ = [
    "CAMERA_DEFAULTS",
    "CAMERA_LIMITS",
    "MAX_VIEW",
    "OUTSIDE",
    "SENSORS",
    "ConeOptions",
    "GridSensor",
    "RayTable",
    "SensorSpec",
    "WindowOptions",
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
SensorKind = Literal["window", "cone", "camera"]

#: The camera's defaults: four 90-degree cameras round the body (front, right, back,
#: left, as on a Spot), 1280 x 720 each (a 7 cm capital is 11 pixels tall at 4 m, enough
#: to read; at 640 x 360 plates are read to about 2 m), seeing 16 cells (8 m at 0.5 m).
CAMERA_DEFAULTS: dict[str, Any] = {"fov": 90.0, "range": 16.0, "size": (1280, 720),
                                   "cameras": 4}
#: What a camera spec may ask for: a pinhole of 20-170 degrees, 1-64 cells, 64 x 48 to
#: 1920 x 1080 pixels, 1-8 cameras.
CAMERA_LIMITS = {"fov": (20.0, 170.0), "range": (1.0, 64.0), "width": (64, 1920),
                 "height": (48, 1080), "cameras": (1, 8)}


@dataclass(frozen=True, slots=True, kw_only=True)
class SensorSpec:
    """What the agent sees of its window: all of it, a forward-facing cone, or the
    window's occupancy with text through cameras.

    ``fov`` (degrees, full angle) and ``range`` (cells) matter for ``cone`` and
    ``camera``; ``size`` (width, height in pixels) and ``cameras`` for ``camera``.
    ``str(spec)`` is the canonical text (``window``, ``cone:fov=120:range=15``,
    ``camera:fov=90:range=16:size=1280x720:cameras=4``).
    """

    kind: SensorKind = "window"
    fov: float = 120.0
    range: float = 15.0
    size: tuple[int, int] = (1280, 720)
    cameras: int = 4

    @property
    def directional(self) -> bool:
        """Whether what is seen depends on the heading (and turning costs a step)."""
        return self.kind == "cone"

    @property
    def camera(self) -> bool:
        """Whether text comes through cameras."""
        return self.kind == "camera"

    def __str__(self) -> str:
        if self.kind == "window":
            return "window"
        if self.kind == "camera":
            return (f"camera:fov={self.fov:g}:range={self.range:g}:"
                    f"size={self.size[0]}x{self.size[1]}:cameras={self.cameras}")
        return f"cone:fov={self.fov:g}:range={self.range:g}"


@dataclass(frozen=True, slots=True, kw_only=True)
class CameraOptions:
    """Options of the ``camera`` sensor (defaults and ranges: :data:`CAMERA_DEFAULTS`,
    :data:`CAMERA_LIMITS`).

    Attributes:
        fov: Each camera's horizontal field of view, degrees.
        range: How far text can be read, cells.
        size: Each camera's picture, WIDTHxHEIGHT pixels.
        cameras: How many cameras round the body (front first, then clockwise).
    """

    fov: float = option(CAMERA_DEFAULTS["fov"], ge=CAMERA_LIMITS["fov"][0],
                        le=CAMERA_LIMITS["fov"][1])
    range: float = option(CAMERA_DEFAULTS["range"], ge=CAMERA_LIMITS["range"][0],
                          le=CAMERA_LIMITS["range"][1])
    size: str = "x".join(str(v) for v in CAMERA_DEFAULTS["size"])
    cameras: int = option(CAMERA_DEFAULTS["cameras"], ge=CAMERA_LIMITS["cameras"][0],
                          le=CAMERA_LIMITS["cameras"][1])

    def __post_init__(self) -> None:
        check_fields(self)

    def pixels(self) -> tuple[int, int]:
        """``size`` as (width, height), checked."""
        w, x, h = self.size.lower().partition("x")
        if not x or not w.strip().isdigit() or not h.strip().isdigit():
            raise ConfigError(f"camera size must be WIDTHxHEIGHT in pixels, e.g. 640x360 "
                              f"(got {self.size!r})")
        for name, value in (("width", int(w)), ("height", int(h))):
            lo, hi = CAMERA_LIMITS[name]
            if not lo <= value <= hi:
                raise ConfigError(f"camera {name} must be in {lo:g}-{hi:g} pixels, got {value}")
        return int(w), int(h)


@dataclass(frozen=True, slots=True, kw_only=True)
class WindowOptions:
    """The ``window`` sensor takes no options: it sees the whole k x k window."""


@dataclass(frozen=True, slots=True, kw_only=True)
class ConeOptions:
    """Options of the ``cone`` sensor.

    Attributes:
        fov: The cone's full angle, degrees.
        range: How far it sees, cells (within the window).
    """

    fov: float = option(120.0, gt=0, le=360)
    range: float = option(15.0, ge=1)

    def __post_init__(self) -> None:
        check_fields(self)


#: The sensor models, by name: a factory from its options to a :class:`SensorSpec`.
SENSORS: Registry[Callable[[Any], SensorSpec]] = Registry("sensor")
SENSORS.add("window", lambda options: SensorSpec(), config=WindowOptions,
            summary="line of sight over the whole k x k window (the paper's)")
SENSORS.add("cone", lambda options: SensorSpec(kind="cone", fov=options.fov,
                                               range=options.range),
            config=ConeOptions, summary="a forward-facing cone of the window; turning in "
                                        "place costs a step")
SENSORS.add("camera", lambda options: SensorSpec(kind="camera", fov=options.fov,
                                                 range=options.range, size=options.pixels(),
                                                 cameras=options.cameras),
            config=CameraOptions, summary="the window's occupancy, and text only where the "
                                          "cameras round the body see it (perception)")


def parse_sensor(spec: str | SensorSpec | None) -> SensorSpec:
    """A sensor spec (``window``, ``cone``, ``cone:fov=120:range=15``) as a :class:`SensorSpec`."""
    if spec is None:
        return SensorSpec()
    if isinstance(spec, SensorSpec):
        return spec
    parsed = SENSORS.parse(str(spec).strip())
    return SENSORS.get(parsed.name)(parsed.config)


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
        # The window simulated: one larger than the map sees no more (and would cost its
        # square in memory), one past MAX_VIEW is an error.
        self.view = fit_view(view, grid_map.shape)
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
            {"room": lab.room or "", "sign": lab.sign or "", "facing": lab.facing or ""}
            for lab in grid_map.labels.values()
        ]
        self._label_cells = grid_map.label_cells
        self.rig: CameraRig | None = None
        if self.spec.camera:
            from signnav.world.camera import shared_rig

            self.rig = shared_rig(grid_map, fov=self.spec.fov, range_cells=self.spec.range,
                                  size=self.spec.size, cameras=self.spec.cameras)

    def observe(self, position: Cell, heading: Action | int = Action.UP) -> dict[str, Any]:
        """``occupancy``, ``kinds``, ``position`` and ``labels`` seen from ``position``
        (and ``frames`` with a camera).

        ``heading`` matters for a directional sensor and for the cameras.
        """
        k = self.view
        r, c = position
        window = self._padded[r:r + k, c:c + k]
        inside = window != OUTSIDE
        cone = cone_mask(k, self.spec.fov, self.spec.range, int(heading)) \
            if self.spec.directional else None
        visible = visible_window(window > 0, inside, cone)
        kinds = np.where(visible, window, Seen.UNKNOWN).astype(np.int8)
        occupancy = np.where(visible, (window > 0).astype(np.int8), Seen.UNKNOWN).astype(np.int8)
        obs: dict[str, Any] = {
            "occupancy": occupancy,
            "kinds": kinds,
            "position": np.array(position, dtype=np.int64),
        }
        if self.rig is not None:
            frames = self.rig.frames(position, heading)
            obs["frames"] = frames
            obs["labels"] = self.rig.labels_seen(frames)
            return obs
        idx = self._padded_labels[r:r + k, c:c + k][visible]
        obs["labels"] = tuple(
            {"cell": np.array(self._label_cells[i], dtype=np.int64), **self._label_items[i]}
            for i in np.sort(idx[idx >= 0])
        )
        return obs
