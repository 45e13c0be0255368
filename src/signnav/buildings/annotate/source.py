"""Reading a plan to annotate: which pixels are floor, wall and unknown, and its scale.

Two kinds of plan come in:

* a **nav2 / ROS map** (``map.yaml`` and its image): pixels are classified as map_server
  does (trinary or scale mode: ``p > occupied_thresh`` wall, ``p < free_thresh`` free,
  between unknown; raw mode: percentages). Its resolution is the stated scale.
* a **floor-plan image** (PNG, PGM, JPEG): dark pixels (grey below ``threshold``) are
  walls; a SLAM map saved as an image keeps its unknown space as one grey level, which
  is detected (below) or given (``unknown_grey``). Its scale is ``pixel_m`` when given,
  else estimated later from its doors and corridors (:mod:`.scale`).

The **unknown grey** is the grey that fills the image's border where it is not wall
(the space a SLAM map never saw surrounds the building), when that grey is distinct
from the brightest common grey (the floor). A nav2 yaml whose ``free_thresh`` makes that
grey free (map_saver writes unknown as 205, ``p = 0.196``; a yaml with ``free_thresh``
0.25 calls it free) has it read as unknown all the same, and a note says so: otherwise
the outside of the building reads as floor.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, MapFormatError
from signnav.world.yamlio import open_image

__all__ = ["PlanSource", "UnknownGrey", "read_plan"]

#: ``"auto"`` (detect), ``None`` (no unknown grey) or a grey value 0-255.
UnknownGrey = Literal["auto"] | int | None

#: A grey level is "common" when at least this share of the non-wall pixels has it.
_COMMON = 0.01
#: The unknown grey must be at least this much darker than the floor's grey.
_DISTINCT = 8.0


@dataclass(frozen=True, slots=True, kw_only=True)
class PlanSource:
    """A plan's pixels: ``free`` (floor), ``wall`` (drawn or scanned walls) and, neither,
    unknown space; ``pixel_m`` metres a pixel when the plan states it (a nav2 yaml or
    ``--pixel``), else ``None`` (estimated when annotating)."""

    name: str
    free: NDArray[np.bool_]
    wall: NDArray[np.bool_]
    pixel_m: float | None
    kind: Literal["nav2", "image"]
    source: str
    frame: dict[str, Any] | None = field(default=None)
    notes: tuple[str, ...] = ()


def read_plan(path: str | Path, *, pixel_m: float | None = None, threshold: int = 128,
              unknown_grey: UnknownGrey = "auto") -> PlanSource:
    """A nav2 ``map.yaml`` (its resolution is its scale) or a floor-plan image (``pixel_m``
    metres a pixel, or ``None`` to estimate it); see the module's notes."""
    p = Path(path)
    if not p.is_file():
        raise MapFormatError(f"{p}: " + ("a folder, not a floor-plan file" if p.is_dir()
                                          else "no such floor-plan file"))
    if pixel_m is not None and not pixel_m > 0:
        raise ConfigError(f"--pixel must be a positive size in metres, got {pixel_m:g}")
    if not 1 <= threshold <= 255:
        raise ConfigError(f"--threshold must be a grey level 1-255, got {threshold}")
    if isinstance(unknown_grey, int) and not 0 <= unknown_grey <= 255:
        raise ConfigError(f"--unknown-grey must be a grey level 0-255, 'auto' or 'none', "
                          f"got {unknown_grey}")
    if p.suffix.lower() in (".yaml", ".yml"):
        return _read_nav2(p, unknown_grey)
    grey = _image_grey(p)
    wall = grey < threshold
    unknown, notes = _unknown(grey, ~wall, unknown_grey, p.name)
    free = ~wall & ~unknown
    _check_classes(p.name, grey, free, wall)
    return PlanSource(name=p.stem, free=free, wall=wall, pixel_m=pixel_m, kind="image",
                      source=p.name, notes=notes)


def _read_nav2(p: Path, unknown_grey: UnknownGrey) -> PlanSource:
    from signnav.world.nav2 import read_nav2

    n = read_nav2(p)
    free, wall = n.free.copy(), n.occupied.copy()
    notes: list[str] = []
    if n.mode != "raw":
        # only a grey the yaml calls free can be the outside read as floor
        unknown, found = _unknown(n.value, free, unknown_grey, p.name)
        if unknown.any():
            level = round(float(np.median(n.value[unknown])))
            why = (f"free_thresh {n.free_thresh:g} makes it free" if unknown_grey == "auto"
                   else "as --unknown-grey says")
            notes.append(f"{p.name}: read grey {level} as unknown ({why}; it fills the "
                         "image border, the space the map never saw)")
            free &= ~unknown
        elif unknown_grey != "auto":
            notes += found
    _check_classes(p.name, n.value, free, wall)
    frame = {"resolution": n.resolution, "origin": list(n.origin), "source": "nav2"}
    return PlanSource(name=p.stem, free=free, wall=wall, pixel_m=n.resolution, kind="nav2",
                      source=p.name, frame=frame, notes=tuple(notes))


def _image_grey(p: Path) -> NDArray[np.float64]:
    """The image's grey levels 0-255: colour averaged, transparency read as white,
    16-bit and float images scaled to 8 bits."""
    with open_image(p, "floor-plan image") as img:
        mode = img.mode
        if mode in ("I;16", "I;16B", "I;16L", "I", "F"):
            raw = np.asarray(img, dtype=np.float64)
            top = 65535.0 if mode.startswith("I;16") or raw.max() > 255 else 255.0
            grey: NDArray[np.float64] = np.clip(raw * (255.0 / top), 0, 255)
            return grey
        if mode == "L":
            plain: NDArray[np.float64] = np.asarray(img, dtype=np.uint8).astype(np.float64)
            return plain
        rgba = np.asarray(img.convert("RGBA"), dtype=np.uint8)
    alpha = rgba[..., 3] / 255.0
    mean = rgba[..., :3].sum(axis=-1, dtype=np.float64) / 3.0
    out: NDArray[np.float64] = mean * alpha + 255.0 * (1.0 - alpha)
    return out


def _border(a: NDArray[Any]) -> NDArray[Any]:
    return np.concatenate([a[0], a[-1], a[:, 0], a[:, -1]])


def _unknown(grey: NDArray[np.float64], candidates: NDArray[np.bool_],
             unknown_grey: UnknownGrey, name: str) -> tuple[NDArray[np.bool_], tuple[str, ...]]:
    """(the unknown pixels among ``candidates``, notes): the grey filling the border."""
    none = np.zeros(grey.shape, dtype=bool)
    if unknown_grey is None or not candidates.any():
        return none, ()
    levels = np.rint(grey).astype(np.int32)
    counts = np.bincount(levels[candidates], minlength=256)
    common = np.flatnonzero(counts >= _COMMON * candidates.sum())
    floor = int(common.max()) if len(common) else int(levels[candidates].max())
    if unknown_grey == "auto":
        edge = _border(levels)[_border(candidates)]
        if not len(edge):
            return none, ()
        level = int(np.bincount(edge).argmax())
        if not level <= floor - _DISTINCT:
            return none, ()
    else:
        level = int(unknown_grey)
        if not (levels == level).any():
            return none, (f"{name}: no pixel has the grey {level} given as unknown",)
    tolerance = max(1.0, min(10.0, (floor - level) / 4.0))
    unknown: NDArray[np.bool_] = candidates & (np.abs(grey - level) <= tolerance)
    # greys darker than the unknown are unknown too (a SLAM map's unsure space)
    unknown |= candidates & (grey < level)
    return unknown, (f"{name}: read grey {level} as unknown",)


def _check_classes(name: str, grey: NDArray[np.float64], free: NDArray[np.bool_],
                   wall: NDArray[np.bool_]) -> None:
    h, w = grey.shape[:2]
    if h < 8 or w < 8:
        raise MapFormatError(f"{name}: the plan is {w} x {h} pixels; too small to hold a "
                             "building")
    if float(grey.max()) - float(grey.min()) < 1.0:
        raise MapFormatError(f"{name}: every pixel has the same grey ({grey.flat[0]:.0f}): "
                             "a blank image, not a floor plan")
    if not wall.any():
        raise MapFormatError(f"{name}: found no wall (no pixel darker than the wall "
                             "threshold): not a floor plan")
    if not free.any():
        raise MapFormatError(f"{name}: found no floor (every pixel is wall or unknown)")
