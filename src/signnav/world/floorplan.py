"""Floor-plan images (PNG/JPEG) to grids, as the paper's authors turned scans into maps.

Dark pixels (grey value below ``threshold``; transparent pixels count as white) are
occupied. The image is cropped to the bounding box of its occupied pixels, then
block-downsampled by an integer ``factor``: a block with any occupied pixel is
occupied. Room and sign labels, and door cells, come from a YAML sidecar
(``signnav-floorplan/1``)::

    format: signnav-floorplan/1
    name: third floor
    threshold: 128          # optional, overrides the argument
    factor: 4               # optional, overrides the argument
    labels:
      - {pixel: [412, 96], room: "301"}    # [x, y] in the original image
      - {cell: [10, 4], sign: "Rooms 301-309 to the left."}   # [row, col] in the grid
    doors:
      - {pixel: [412, 96]}                 # this cell is a door (occupied)
    defaults: {view: 31, horizon: 2000, start: [40, 12]}
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import yaml
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr

from signnav.errors import MapFormatError
from signnav.world.cells import Cell, CellKind
from signnav.world.files import check_cells, check_number, read_text
from signnav.world.grid import GridMap, Label, MapDefaults
from signnav.world.yamlio import YamlDoc, open_image, yaml_problem

__all__ = ["FORMAT", "image_occupancy", "load_floorplan"]

FORMAT = "signnav-floorplan/1"
Pair = Annotated[list[StrictInt], Field(min_length=2, max_length=2)]
_BAND_PIXELS = 1 << 20  # pixels of a plan converted to grey values at once


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _Where(_Strict):
    pixel: Pair | None = None
    cell: Pair | None = None


class _LabelModel(_Where):
    room: StrictStr | None = None
    sign: StrictStr | None = None


class _Defaults(_Strict):
    view: StrictInt | None = None
    horizon: StrictInt | None = None
    start: Pair | None = None


class _Sidecar(_Strict):
    format: Literal["signnav-floorplan/1"]
    name: StrictStr | None = None
    threshold: StrictInt | None = Field(default=None, ge=1, le=255)
    factor: StrictInt | None = Field(default=None, ge=1)
    labels: list[_LabelModel] = []
    doors: list[_Where] = []
    defaults: _Defaults = _Defaults()


def image_occupancy(path: str | Path, threshold: int = 128) -> NDArray[np.bool_]:
    """``True`` where the image's pixel is dark (grey value < ``threshold``).

    The grey value is the mean of R, G and B over white by the pixel's alpha,
    ``mean * a / 255 + 255 * (1 - a / 255)``, computed a band of rows at a time so that
    a large plan costs its RGBA bytes and a bit a pixel, not 50 bytes a pixel at once.
    """
    check_number(threshold, "the threshold", MapFormatError, low=1, high=255, integer=True)
    with open_image(path, "floor-plan image") as img:
        rgba = np.asarray(img.convert("RGBA"))
    result: NDArray[np.bool_] = np.empty(rgba.shape[:2], dtype=bool)
    band = max(1, _BAND_PIXELS // rgba.shape[1])
    for top in range(0, rgba.shape[0], band):
        part = rgba[top:top + band].astype(np.float64)
        grey = part[..., :3].mean(axis=-1)
        alpha = part[..., 3] / 255.0
        result[top:top + band] = grey * alpha + 255.0 * (1.0 - alpha) < threshold
    return result


def load_floorplan(image: str | Path, *, sidecar: str | Path | None = None,
                   threshold: int = 128, factor: int = 1, name: str | None = None) -> GridMap:
    """A grid from a floor-plan image and (optionally) its YAML sidecar."""
    side = _read_sidecar(Path(sidecar)) if sidecar is not None else None
    src = str(sidecar) if sidecar is not None else str(image)
    if side is not None:
        threshold = side.threshold or threshold
        factor = side.factor or factor
    if factor < 1:
        raise MapFormatError(f"{src}: factor must be a whole number >= 1 (got {factor})")
    occ = image_occupancy(image, threshold)
    if not occ.any():
        raise MapFormatError(f"{image}: no pixel is darker than threshold {threshold}; "
                             "raise the threshold or check the image")
    ys, xs = np.nonzero(occ)
    top, left = int(ys.min()), int(xs.min())
    occ = occ[top:int(ys.max()) + 1, left:int(xs.max()) + 1]
    h, w = occ.shape
    factor = min(factor, max(h, w))  # a block the size of the drawing already covers it
    rows, cols = -(-h // factor), -(-w // factor)
    check_cells(rows * factor, cols * factor, f"{src}: the drawing in blocks of {factor}",
                MapFormatError)
    padded = np.zeros((rows * factor, cols * factor), dtype=bool)
    padded[:h, :w] = occ
    blocks = padded.reshape(rows, factor, cols, factor).any(axis=(1, 3))
    kinds = np.where(blocks, CellKind.WALL, CellKind.FREE).astype(np.int8)

    def to_cell(where: _Where, what: str) -> Cell:
        if (where.pixel is None) == (where.cell is None):
            raise MapFormatError(f"{src}: {what} needs exactly one of 'pixel: [x, y]' or "
                                 "'cell: [row, col]'")
        if where.pixel is not None:
            x, y = where.pixel
            cell = ((y - top) // factor, (x - left) // factor)
        else:
            assert where.cell is not None
            cell = (where.cell[0], where.cell[1])
        if not (0 <= cell[0] < rows and 0 <= cell[1] < cols):
            raise MapFormatError(f"{src}: {what} at {list(cell)} is outside the {rows} x {cols} "
                                 "grid (after cropping to the drawing)")
        return cell

    labels: dict[Cell, Label] = {}
    defaults = MapDefaults()
    if side is not None:
        for i, door in enumerate(side.doors):
            kinds[to_cell(door, f"door {i}")] = CellKind.DOOR
        for i, lab in enumerate(side.labels):
            if lab.room is None and lab.sign is None:
                raise MapFormatError(f"{src}: label {i} needs 'room', 'sign', or both")
            cell = to_cell(lab, f"label {i}")
            old = labels.get(cell)
            room = lab.room if lab.room is not None else old.room if old else None
            sign = lab.sign if lab.sign is not None else old.sign if old else None
            labels[cell] = Label(room=room, sign=sign)
        dd = side.defaults
        start = (dd.start[0], dd.start[1]) if dd.start is not None else None
        defaults = MapDefaults(view=dd.view, horizon=dd.horizon, start=start)
    meta = {"floorplan": {"image": Path(image).name, "threshold": threshold, "factor": factor,
                          "crop": [top, left]}}
    title = name or (side.name if side is not None and side.name else Path(image).stem)
    return GridMap(name=title, kinds=kinds, labels=labels, defaults=defaults, meta=meta)


def _read_sidecar(path: Path) -> _Sidecar:
    try:
        doc = YamlDoc(read_text(path, "sidecar", MapFormatError), str(path))
    except yaml.YAMLError as exc:
        raise MapFormatError(yaml_problem(exc, path)) from None
    if not isinstance(doc.data, dict) or doc.data.get("format") != FORMAT:
        raise MapFormatError(f"{path}:1: a floor-plan sidecar starts with 'format: {FORMAT}'")
    return doc.validate(_Sidecar, MapFormatError)
