"""The ``signnav-map/1`` file format (YAML). See docs/map-format.md.

Loading then saving gives the same map. Every error names the file, the line and
what to change.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, StrictInt, StrictStr, ValidationError

from signnav.errors import MapFormatError
from signnav.world.cells import Cell, CellKind
from signnav.world.files import check_cells, read_text
from signnav.world.grid import GridMap, Label, MapDefaults
from signnav.world.yamlio import CellPair, YamlDoc, YamlRefused, describe_validation_error

__all__ = ["DEFAULT_LEGEND", "FORMAT", "MAX_ROOM_ID", "MAX_SIGN", "dumps_map", "load_map",
           "loads_map", "save_map"]

FORMAT = "signnav-map/1"
MAX_ROOM_ID = 32  # characters of a room id (what a model's goal answer may hold, too)
MAX_SIGN = 500  # characters of a sign's text

KindName = Literal["wall", "free", "door"]
DEFAULT_LEGEND: dict[str, KindName] = {"#": "wall", ".": "free", "D": "door"}
_KIND_OF: dict[KindName, CellKind] = {
    "wall": CellKind.WALL,
    "free": CellKind.FREE,
    "door": CellKind.DOOR,
}
_CHAR_OF: dict[CellKind, str] = {CellKind.WALL: "#", CellKind.FREE: ".", CellKind.DOOR: "D"}

class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _LabelModel(_Strict):
    cell: CellPair
    room: StrictStr | None = None
    sign: StrictStr | None = None


class _DefaultsModel(_Strict):
    view: StrictInt | None = None
    horizon: StrictInt | None = None
    start: CellPair | None = None


class _MapModel(_Strict):
    format: Literal["signnav-map/1"]
    name: StrictStr
    grid: StrictStr
    legend: dict[StrictStr, KindName] | None = None
    labels: list[_LabelModel] = []
    defaults: _DefaultsModel = _DefaultsModel()
    meta: dict[str, Any] = {}


def load_map(path: str | Path) -> GridMap:
    """Load a ``signnav-map/1`` file."""
    p = Path(path)
    return loads_map(read_text(p, "map file", MapFormatError), source=str(p))


def loads_map(text: str, *, source: str = "<string>") -> GridMap:
    """Parse ``signnav-map/1`` text; ``source`` names it in error messages."""
    try:
        doc = YamlDoc(text, source)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 1
        problem = getattr(exc, "problem", None) or "invalid YAML"
        # A refusal (an alias, a key twice) says its own fix; a syntax error does not.
        fix = "" if isinstance(exc, YamlRefused) else "; fix the YAML syntax"
        raise MapFormatError(f"{source}:{line}: {problem}{fix}") from None

    def fail(loc: tuple[int | str, ...], message: str, line: int | None = None) -> MapFormatError:
        return MapFormatError(f"{source}:{line or doc.line_of(loc)}: {message}")

    if not isinstance(doc.data, dict):
        raise fail((), f"a map file is a YAML mapping starting with 'format: {FORMAT}'")
    if doc.data.get("format") != FORMAT:
        raise fail(("format",), f"format must be {FORMAT!r} (got {doc.data.get('format')!r})")
    try:
        model = _MapModel.model_validate(doc.data)
    except ValidationError as exc:
        loc, message = describe_validation_error(exc)
        raise fail(loc, message) from None

    legend = dict(DEFAULT_LEGEND)
    if model.legend:
        for char in model.legend:
            if len(char) != 1:
                raise fail(("legend", char), f"legend key {char!r} must be one character")
        legend.update(model.legend)

    # A block scalar ("grid: |") starts its first row on the line after the key.
    grid_line = doc.line_of(("grid",)) + (1 if doc.is_block_scalar(("grid",)) else 0)
    rows = model.grid.split("\n")
    if rows and rows[-1] == "":
        rows.pop()
    if not rows or all(not r for r in rows):
        raise fail(("grid",), "grid is empty; give one line of cells a row")
    width = len(rows[0])
    check_cells(len(rows), width, f"{source}: the grid", MapFormatError)
    for r, row in enumerate(rows):
        if len(row) != width:
            raise fail((), f"grid row {r} has {len(row)} cells but row 0 has {width}; "
                       "every row needs the same length", line=grid_line + r)
    # One code point a cell, decoded and looked up as arrays (a map may have millions).
    codes = np.frombuffer("".join(rows).encode("utf-32-le"), dtype="<u4")
    chars = np.array([ord(c) for c in legend], dtype=np.uint32)
    values = np.array([_KIND_OF[k] for k in legend.values()], dtype=np.int8)
    order = np.argsort(chars)
    chars, values = chars[order], values[order]
    at = np.minimum(np.searchsorted(chars, codes), len(chars) - 1)
    known_cell = chars[at] == codes
    if not known_cell.all():
        first = int(np.argmin(known_cell))
        r, c = divmod(first, width)
        known = ", ".join(repr(k) for k in legend)
        raise fail((), f"grid row {r}, col {c}: character {chr(int(codes[first]))!r} is not in "
                   f"the legend ({known}); add it to 'legend' or use a known one",
                   line=grid_line + r)
    kinds = values[at].reshape(len(rows), width)

    labels: dict[Cell, Label] = {}
    for i, lab in enumerate(model.labels):
        cell = (lab.cell[0], lab.cell[1])
        if not (0 <= cell[0] < kinds.shape[0] and 0 <= cell[1] < kinds.shape[1]):
            raise fail(("labels", i), f"label cell {list(cell)} is outside the grid "
                       f"({kinds.shape[0]} rows x {kinds.shape[1]} cols); "
                       "use zero-based [row, col]")
        if lab.room is None and lab.sign is None:
            raise fail(("labels", i), "a label needs 'room', 'sign', or both")
        if lab.room is not None and not lab.room.strip():
            raise fail(("labels", i), "room id is empty; give the room's number, e.g. \"101\"")
        if lab.room is not None and len(lab.room) > MAX_ROOM_ID:
            raise fail(("labels", i), f"room id is {len(lab.room)} characters long; a room id "
                       f"has at most {MAX_ROOM_ID}")
        if lab.sign is not None and len(lab.sign) > MAX_SIGN:
            raise fail(("labels", i), f"sign text is {len(lab.sign)} characters long; a sign "
                       f"has at most {MAX_SIGN}")
        if cell in labels:
            raise fail(("labels", i), f"cell {list(cell)} already has a label; "
                       "merge them into one label with 'room' and 'sign'")
        labels[cell] = Label(room=lab.room, sign=lab.sign)

    d = model.defaults
    if d.view is not None and (d.view < 1 or d.view % 2 == 0):
        raise fail(("defaults", "view"), f"defaults.view must be an odd number >= 1 (got {d.view})")
    if d.horizon is not None and d.horizon < 1:
        raise fail(("defaults", "horizon"), f"defaults.horizon must be >= 1 (got {d.horizon})")
    start: Cell | None = None
    if d.start is not None:
        start = (d.start[0], d.start[1])
        if not (0 <= start[0] < kinds.shape[0] and 0 <= start[1] < kinds.shape[1]):
            raise fail(("defaults", "start"), f"defaults.start {list(start)} is outside the grid")
        if kinds[start] != CellKind.FREE:
            raise fail(("defaults", "start"), f"defaults.start {list(start)} is not a free cell")
    return GridMap(
        name=model.name,
        kinds=kinds,
        labels=labels,
        defaults=MapDefaults(view=d.view, horizon=d.horizon, start=start),
        meta=model.meta,
    )


# What YAML takes unescaped in a double-quoted scalar (its printable set, less the
# characters it reads as line breaks); JSON's \uXXXX escapes are YAML escapes too.
_UNPRINTABLE = re.compile("[^\t\n\r\x20-\x7e\xa0-\u2027\u202a-\ud7ff\ue000-\ufffd"
                          "\U00010000-\U0010ffff]")


def _yaml_safe(json_text: str) -> str:
    return _UNPRINTABLE.sub(lambda m: f"\\u{ord(m.group()):04x}", json_text)


def _q(text: str) -> str:
    return _yaml_safe(json.dumps(text, ensure_ascii=False))


def dumps_map(grid_map: GridMap) -> str:
    """The canonical ``signnav-map/1`` text of ``grid_map``."""
    chars = np.array([_CHAR_OF[CellKind(k)] for k in range(len(CellKind))])
    lines = [f"format: {FORMAT}", f"name: {_q(grid_map.name)}", "grid: |"]
    lines += ["  " + "".join(row) for row in chars[grid_map.kinds]]
    lines.append('legend: {"#": wall, ".": free, "D": door}')
    if grid_map.labels:
        lines.append("labels:")
        for (r, c), lab in grid_map.labels.items():
            parts = [f"cell: [{r}, {c}]"]
            if lab.room is not None:
                parts.append(f"room: {_q(lab.room)}")
            if lab.sign is not None:
                parts.append(f"sign: {_q(lab.sign)}")
            lines.append("  - {" + ", ".join(parts) + "}")
    d = grid_map.defaults
    dparts = []
    if d.view is not None:
        dparts.append(f"view: {d.view}")
    if d.horizon is not None:
        dparts.append(f"horizon: {d.horizon}")
    if d.start is not None:
        dparts.append(f"start: [{d.start[0]}, {d.start[1]}]")
    if dparts:
        lines.append("defaults: {" + ", ".join(dparts) + "}")
    if grid_map.meta:
        lines.append("meta: " + _yaml_safe(json.dumps(dict(grid_map.meta), ensure_ascii=False,
                                                      sort_keys=True, default=str)))
    return "\n".join(lines) + "\n"


def save_map(grid_map: GridMap, path: str | Path) -> None:
    """Write ``grid_map`` as a ``signnav-map/1`` file."""
    Path(path).write_text(dumps_map(grid_map), encoding="utf-8")
