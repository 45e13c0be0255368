"""ROS ``map_server`` / nav2 maps: a ``map.yaml`` plus an image (PGM, PNG).

Loading follows map_server: a pixel's occupancy is ``p = (255 - v) / 255`` (or
``v / 255`` with ``negate: 1``); ``p > occupied_thresh`` is occupied, ``p < free_thresh``
free, anything between unknown. Unknown cells become walls (the agent cannot plan
through them), and are remembered in ``meta["nav2"]["unknown"]`` (run-length encoded)
together with any grey pixel values other than the ones map_saver writes
(``meta["nav2"]["pixels"]``), so that :func:`save_nav2` writes the image back pixel for
pixel. The metric frame
(``resolution`` in metres a cell, ``origin`` = pose of the lower-left pixel) is kept in
``meta["frame"]`` for the robot layer; :func:`cell_to_world` and :func:`world_to_cell`
convert. Row 0 of the grid is the top row of the image.

Modes: ``trinary`` (the default) and ``scale`` classify as above; ``raw`` reads values
as occupancy percentages (0-100, anything else unknown).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from numpy.typing import NDArray
from PIL import Image

from signnav.errors import MapFormatError
from signnav.world.cells import Cell, CellKind
from signnav.world.files import check_number, read_text
from signnav.world.grid import GridMap
from signnav.world.yamlio import open_image, safe_load, yaml_problem

__all__ = ["Nav2Image", "cell_to_world", "load_nav2", "nav2_unknown_mask", "read_nav2", "save_nav2",
           "world_to_cell"]

Mode = Literal["trinary", "scale", "raw"]
_FREE, _OCC, _UNKNOWN = 254, 0, 205  # what map_saver writes in trinary mode
#: The finest and coarsest cell a nav2 map may declare (metres): 0.1 mm and 1 km. Past
#: them a size in metres (a door, a robot) is no number of cells a grid can hold.
MIN_RESOLUTION_M, MAX_RESOLUTION_M = 1e-4, 1e3


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _number(data: dict[str, Any], key: str, path: Path, default: float | None = None) -> float:
    value = data.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value):
        raise MapFormatError(f"{path}: '{key}' must be a number (got {_short(value)})")
    return float(value)


def _rle(mask: NDArray[np.bool_]) -> list[list[int]]:
    flat = np.concatenate([[False], mask.ravel(), [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(flat))
    return [[int(a), int(b - a)] for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _unrle(runs: object, shape: tuple[int, int]) -> NDArray[np.bool_]:
    # The runs come from a map's meta, which anyone may have written.
    flat = np.zeros(shape[0] * shape[1], dtype=bool)
    if not isinstance(runs, list) or not all(
            isinstance(run, list) and len(run) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in run)
            for run in runs):
        raise MapFormatError("meta.nav2: the runs of unknown or grey cells must be "
                             "[[start, length], ...] of whole numbers >= 0")
    for start, length in runs:
        flat[start:start + length] = True
    return flat.reshape(shape)


@dataclass(frozen=True, slots=True)
class Nav2Image:
    """A nav2 map's image as map_server classifies it, with the yaml's settings.

    ``value`` is each pixel's grey (the mean of its colour channels), ``pixels`` the
    image as read; ``free``, ``occupied`` and ``unknown`` follow the yaml's thresholds
    and mode.
    """

    path: Path
    image: Path
    pixels: NDArray[np.uint8]
    value: NDArray[np.float64]
    free: NDArray[np.bool_]
    occupied: NDArray[np.bool_]
    unknown: NDArray[np.bool_]
    resolution: float
    origin: list[float]
    mode: Mode
    negate: int
    occupied_thresh: float
    free_thresh: float


def read_nav2(path: str | Path) -> Nav2Image:
    """Read a nav2 ``map.yaml`` and classify its image's pixels as map_server does."""
    p = Path(path)
    try:
        data = safe_load(read_text(p, "map yaml", MapFormatError))
    except yaml.YAMLError as exc:
        raise MapFormatError(yaml_problem(exc, p)) from None
    if not isinstance(data, dict) or "image" not in data:
        raise MapFormatError(f"{p}: a nav2 map yaml needs 'image', 'resolution' and 'origin'")
    resolution = _number(data, "resolution", p)
    if not resolution > 0:
        raise MapFormatError(f"{p}: 'resolution' (metres a cell) must be > 0 (got {resolution:g})")
    check_number(resolution, f"{p}: 'resolution' (metres a cell)", MapFormatError,
                 low=MIN_RESOLUTION_M, high=MAX_RESOLUTION_M)
    origin = data.get("origin")
    if not (isinstance(origin, list) and len(origin) == 3
            and all(isinstance(v, int | float) and not isinstance(v, bool)
                    and math.isfinite(v) for v in origin)):
        raise MapFormatError(f"{p}: 'origin' must be [x, y, yaw] (got {_short(origin)})")
    raw_negate = data.get("negate", 0)
    if raw_negate not in (0, 1) or isinstance(raw_negate, float):
        raise MapFormatError(f"{p}: 'negate' must be 0 or 1 (got {_short(raw_negate)})")
    negate = int(raw_negate)
    occ_t = _number(data, "occupied_thresh", p, 0.65)
    free_t = _number(data, "free_thresh", p, 0.196)
    for key, t in (("occupied_thresh", occ_t), ("free_thresh", free_t)):
        if not 0.0 <= t <= 1.0:
            raise MapFormatError(f"{p}: '{key}' must be between 0 and 1 (got {t:g})")
    if not free_t < occ_t:
        raise MapFormatError(f"{p}: 'free_thresh' ({free_t:g}) must be below "
                             f"'occupied_thresh' ({occ_t:g})")
    mode = data.get("mode", "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise MapFormatError(f"{p}: mode must be trinary, scale or raw (got {mode!r})")
    if not isinstance(data["image"], str) or not data["image"].strip():
        raise MapFormatError(f"{p}: 'image' must name the map's image file "
                             f"(got {_short(data['image'])})")
    image_path = Path(str(data["image"]))
    if not image_path.is_absolute():
        image_path = p.parent / image_path
    try:
        with open_image(image_path) as img:
            pixels = np.asarray(img.convert("RGBA" if img.mode in ("RGBA", "LA", "P")
                                            else img.mode if img.mode in ("L", "RGB") else "L"))
    except MapFormatError as exc:
        raise MapFormatError(f"{p}: {exc}") from None
    value = pixels[..., :3].mean(axis=-1) if pixels.ndim == 3 else pixels.astype(np.float64)
    if mode == "raw":
        occupied = (value > occ_t * 100) & (value <= 100)
        free = value < free_t * 100
    else:
        occ = value / 255.0 if negate else (255.0 - value) / 255.0
        occupied = occ > occ_t
        free = occ < free_t
    return Nav2Image(path=p, image=image_path, pixels=pixels, value=value, free=free,
                     occupied=occupied, unknown=~(occupied | free), resolution=resolution,
                     origin=[float(v) for v in origin], mode=mode, negate=negate,
                     occupied_thresh=occ_t, free_thresh=free_t)


def load_nav2(path: str | Path) -> GridMap:
    """Load a nav2 ``map.yaml`` and its image as a :class:`GridMap`."""
    n = read_nav2(path)
    pixels, value, free, unknown = n.pixels, n.value, n.free, n.unknown
    canonical = _canonical(free, unknown, n.negate)
    odd = (value != canonical) if pixels.ndim == 2 else np.zeros(value.shape, dtype=bool)
    extra = {str(int(v)): _rle(odd & (pixels == v)) for v in np.unique(pixels[odd])} \
        if odd.any() else {}
    kinds = np.where(free, CellKind.FREE, CellKind.WALL).astype(np.int8)
    meta = {
        "frame": {"resolution": n.resolution, "origin": list(n.origin), "source": "nav2"},
        "nav2": {"image": n.image.name, "mode": n.mode, "negate": n.negate,
                 "occupied_thresh": n.occupied_thresh, "free_thresh": n.free_thresh,
                 "unknown": _rle(unknown), "pixels": extra},
    }
    return GridMap(name=n.path.stem, kinds=kinds, meta=meta)


def _canonical(free: NDArray[np.bool_], unknown: NDArray[np.bool_], negate: int
               ) -> NDArray[np.uint8]:
    """The pixel values map_saver writes for free, occupied and unknown cells."""
    pixels = np.where(free, _FREE, _OCC).astype(np.uint8)
    pixels[unknown] = _UNKNOWN
    if negate:
        pixels = (255 - pixels).astype(np.uint8)
    return pixels


def nav2_unknown_mask(grid_map: GridMap) -> NDArray[np.bool_]:
    """Cells the nav2 map called unknown (all ``False`` for other maps)."""
    runs = grid_map.meta.get("nav2", {}).get("unknown", [])
    return _unrle(runs, grid_map.shape)


def save_nav2(grid_map: GridMap, path: str | Path, *, image: str | None = None) -> Path:
    """Write ``grid_map`` as a nav2 ``map.yaml`` plus a trinary PGM beside it.

    The frame and thresholds come from ``meta`` (defaults: 0.05 m, origin 0, map_saver's
    0.65 / 0.196). Returns the image path.
    """
    p = Path(path)
    nav = dict(grid_map.meta.get("nav2", {}))
    frame = dict(grid_map.meta.get("frame", {}))
    negate = int(nav.get("negate", 0))
    unknown = nav2_unknown_mask(grid_map)
    pixels = _canonical(grid_map.free, unknown, negate)
    for v, runs in nav.get("pixels", {}).items():
        pixels[_unrle(runs, grid_map.shape)] = int(v)
    img_name = image or f"{p.stem}.pgm"
    img_path = p.parent / img_name
    Image.fromarray(pixels, mode="L").save(img_path)
    origin = frame.get("origin", [0.0, 0.0, 0.0])
    doc = {
        "image": img_name,
        "mode": nav.get("mode", "trinary"),
        "resolution": float(frame.get("resolution", 0.05)),
        "origin": [float(v) for v in origin],
        "negate": negate,
        "occupied_thresh": float(nav.get("occupied_thresh", 0.65)),
        "free_thresh": float(nav.get("free_thresh", 0.196)),
    }
    p.write_text(yaml.safe_dump(doc, sort_keys=False, default_flow_style=None), encoding="utf-8")
    return img_path


def _frame(grid_map: GridMap) -> tuple[float, float, float, float]:
    frame = grid_map.meta.get("frame")
    if not frame:
        raise MapFormatError(f"map {grid_map.name!r} has no metric frame (meta.frame: "
                             "resolution, origin)")
    x, y, yaw = (float(v) for v in frame["origin"])
    return float(frame["resolution"]), x, y, yaw


def cell_to_world(grid_map: GridMap, cell: Cell) -> tuple[float, float]:
    """Metric (x, y) of the centre of ``cell`` in the map frame."""
    res, x0, y0, yaw = _frame(grid_map)
    rows = grid_map.shape[0]
    u, v = (cell[1] + 0.5) * res, (rows - 1 - cell[0] + 0.5) * res
    return (x0 + u * math.cos(yaw) - v * math.sin(yaw), y0 + u * math.sin(yaw) + v * math.cos(yaw))


def world_to_cell(grid_map: GridMap, x: float, y: float) -> Cell:
    """The cell containing the metric point (x, y)."""
    res, x0, y0, yaw = _frame(grid_map)
    dx, dy = x - x0, y - y0
    u = dx * math.cos(yaw) + dy * math.sin(yaw)
    v = -dx * math.sin(yaw) + dy * math.cos(yaw)
    rows = grid_map.shape[0]
    return (rows - 1 - math.floor(v / res), math.floor(u / res))
