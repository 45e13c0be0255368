"""The ``signnav-map/1`` file format (YAML). See docs/map-format.md.

Loading then saving gives the same map. Every error names the file, the line and
what to change.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr, ValidationError

from signnav.errors import MapFormatError, require
from signnav.vocabulary import DIRECTIONS
from signnav.world.cells import Cell, CellKind
from signnav.world.files import check_cells, read_text
from signnav.world.grid import GridMap, Label, MapDefaults
from signnav.world.levels import Level, Link, MultiLevelMap
from signnav.world.yamlio import CellPair, YamlDoc, YamlRefused, describe_validation_error

__all__ = ["DEFAULT_LEGEND", "FORMAT", "MAX_ROOM_ID", "MAX_SIGN", "dumps_building", "dumps_map",
           "load_building", "load_map", "loads_building", "loads_map", "save_building",
           "save_map"]

FORMAT = "signnav-map/1"
#: Control characters (C0/C1 but tab and newline) and noncharacters.
_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ufffe\uffff]")


def _binary(text: str) -> bool:
    """Whether a sign's text is binary data decoded as text, not words: a fifth or more
    of it control characters, or no letter or digit at all among them. (A few control
    characters in real words are shown safely, as every label's text is.)"""
    controls = len(_CONTROL.findall(text))
    return controls > 0 and (controls >= 0.2 * len(text)
                             or not any(ch.isalnum() for ch in _CONTROL.sub("", text)))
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
_LEGEND_LINE = 'legend: {"#": wall, ".": free, "D": door}'

class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _LabelModel(_Strict):
    cell: CellPair
    room: StrictStr | None = None
    sign: StrictStr | None = None
    facing: StrictStr | None = None


class _DefaultsModel(_Strict):
    view: StrictInt | None = None
    horizon: StrictInt | None = None
    start: CellPair | None = None
    floor: StrictInt | None = None  # the start's floor, in a map with levels


class _LevelModel(_Strict):
    floor: StrictInt
    name: StrictStr | None = None
    grid: StrictStr
    labels: list[_LabelModel] = []


LevelCellTriple = Annotated[list[StrictInt], Field(min_length=3, max_length=3)]


class _LinkModel(_Strict):
    kind: Literal["stairs", "lift"]
    cost: StrictInt
    cells: list[LevelCellTriple]


class _MapModel(_Strict):
    format: Literal["signnav-map/1"]
    name: StrictStr
    grid: StrictStr | None = None
    legend: dict[StrictStr, KindName] | None = None
    labels: list[_LabelModel] = []
    levels: list[_LevelModel] | None = None
    links: list[_LinkModel] | None = None
    defaults: _DefaultsModel = _DefaultsModel()
    meta: dict[str, Any] = {}


Fail = Callable[..., MapFormatError]


def _decode_grid(cells: str, legend: dict[str, KindName]) -> tuple[NDArray[np.int8], int | None]:
    """The cell kinds of ``cells`` (one character a cell) by ``legend``, and the index of
    the first character the legend lacks (``None`` when all are known). Looked up as
    arrays, a map may have millions of cells: through a 256-entry table when every
    character is one byte (as the default legend's are), else by code point."""
    if cells.isascii() and all(ord(k) < 128 for k in legend):
        table = np.full(256, -1, dtype=np.int8)
        for char, name in legend.items():
            table[ord(char)] = _KIND_OF[name]
        kinds = table[np.frombuffer(cells.encode("ascii"), dtype=np.uint8)]
        unknown = kinds < 0
    else:
        codes = np.frombuffer(cells.encode("utf-32-le"), dtype="<u4")
        chars = np.array([ord(c) for c in legend], dtype=np.uint32)
        values = np.array([_KIND_OF[k] for k in legend.values()], dtype=np.int8)
        order = np.argsort(chars)
        chars, values = chars[order], values[order]
        at = np.minimum(np.searchsorted(chars, codes), len(chars) - 1)
        kinds = values[at]
        unknown = chars[at] != codes
    if unknown.any():
        return kinds, int(np.argmax(unknown))
    return kinds, None


def load_map(path: str | Path) -> GridMap:
    """Load a ``signnav-map/1`` file of one floor (:func:`load_building` reads levels)."""
    require(path, (str, os.PathLike), "load_map(): path", "a file name (a str or a Path)")
    p = Path(path)
    return loads_map(read_text(p, "map file", MapFormatError), source=str(p))


def loads_map(text: str, *, source: str = "<string>") -> GridMap:
    """Parse ``signnav-map/1`` text of one floor; ``source`` names it in error messages."""
    require(text, str, "loads_map(): text", "the text of a map (a str)")
    building = loads_building(text, source=source)
    if isinstance(building, MultiLevelMap):
        raise MapFormatError(f"{source}:1: the map has {len(building.levels)} levels (floors "
                             f"{', '.join(str(f) for f in building.floors)}); read it with "
                             "load_building, or give one floor")
    return building


def load_building(path: str | Path) -> GridMap | MultiLevelMap:
    """Load a ``signnav-map/1`` file: one floor, or a building of ``levels``."""
    require(path, (str, os.PathLike), "load_building(): path", "a file name (a str or a Path)")
    p = Path(path)
    return loads_building(read_text(p, "map file", MapFormatError), source=str(p))


def loads_building(text: str, *, source: str = "<string>") -> GridMap | MultiLevelMap:
    """Parse ``signnav-map/1`` text: a :class:`GridMap` for a map of one floor (``grid``),
    a :class:`MultiLevelMap` for one with ``levels``."""
    require(text, str, "loads_building(): text", "the text of a map (a str)")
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

    if model.levels is not None:
        return _building(model, legend, doc, fail)
    if model.grid is None:
        raise fail((), "a map needs 'grid' (one floor) or 'levels' (a building of floors)")
    if model.links is not None:
        raise fail(("links",), "links join levels; a map of one floor has none (give 'levels')")
    if model.defaults.floor is not None:
        raise fail(("defaults", "floor"), "defaults.floor names a level; a map of one floor "
                   "has none (remove it, or give 'levels')")
    kinds = _grid(model.grid, legend, doc, fail, ("grid",))
    labels = _labels(model.labels, kinds.shape, fail, ())
    start = _start(model.defaults, kinds, fail)
    d = model.defaults
    return GridMap(
        name=model.name,
        kinds=kinds,
        labels=labels,
        defaults=MapDefaults(view=d.view, horizon=d.horizon, start=start),
        meta=model.meta,
    )


def _grid(grid: str, legend: dict[str, KindName], doc: YamlDoc, fail: Fail,
          loc: tuple[int | str, ...]) -> NDArray[np.int8]:
    """The cell kinds of a ``grid`` block (at ``loc`` in the document)."""
    # A block scalar ("grid: |") starts its first row on the line after the key.
    grid_line = doc.line_of(loc) + (1 if doc.is_block_scalar(loc) else 0)
    rows = grid.split("\n")
    if rows and rows[-1] == "":
        rows.pop()
    if not rows or all(not r for r in rows):
        raise fail(loc, "grid is empty; give one line of cells a row")
    width = len(rows[0])
    check_cells(len(rows), width, f"{doc.source}: the grid", MapFormatError)
    for r, row in enumerate(rows):
        if len(row) != width:
            raise fail((), f"grid row {r} has {len(row)} cells but row 0 has {width}; "
                       "every row needs the same length", line=grid_line + r)
    kinds, bad = _decode_grid("".join(rows), legend)
    if bad is not None:
        r, c = divmod(bad, width)
        known = ", ".join(repr(k) for k in legend)
        raise fail((), f"grid row {r}, col {c}: character {rows[r][c]!r} is not in "
                   f"the legend ({known}); add it to 'legend' or use a known one",
                   line=grid_line + r)
    return kinds.reshape(len(rows), width)


def _labels(models: list[_LabelModel], shape: tuple[int, ...], fail: Fail,
            at: tuple[int | str, ...]) -> dict[Cell, Label]:
    """The labels of one floor (``at`` is where its ``labels`` list sits)."""
    labels: dict[Cell, Label] = {}
    for i, lab in enumerate(models):
        loc = (*at, "labels", i)
        cell = (lab.cell[0], lab.cell[1])
        if not (0 <= cell[0] < shape[0] and 0 <= cell[1] < shape[1]):
            raise fail(loc, f"label cell {list(cell)} is outside the grid "
                       f"({shape[0]} rows x {shape[1]} cols); "
                       "use zero-based [row, col]")
        if lab.room is None and lab.sign is None:
            raise fail(loc, "a label needs 'room', 'sign', or both")
        if lab.room is not None and not lab.room.strip():
            raise fail(loc, "room id is empty; give the room's number, e.g. \"101\"")
        if lab.room is not None and len(lab.room) > MAX_ROOM_ID:
            raise fail(loc, f"room id is {len(lab.room)} characters long; a room id "
                       f"has at most {MAX_ROOM_ID}")
        if lab.sign is not None and len(lab.sign) > MAX_SIGN:
            raise fail(loc, f"sign text is {len(lab.sign)} characters long; a sign "
                       f"has at most {MAX_SIGN}")
        if lab.sign is not None and not lab.sign.strip():
            raise fail(loc, "sign text is empty; write what the sign says, or "
                       "remove 'sign'")
        if lab.sign is not None and _binary(lab.sign):
            raise fail(loc, f"sign text {lab.sign[:24]!r}... looks like binary data "
                       "(control characters, no words); a sign is plain text")
        if lab.facing is not None and lab.facing not in DIRECTIONS:
            raise fail((*loc, "facing"), f"facing must be one of "
                       f"{', '.join(DIRECTIONS)} (the way a reader faces the sign; up is "
                       f"towards row 0), got {lab.facing[:40]!r}")
        if lab.facing is not None and lab.sign is None:
            raise fail((*loc, "facing"), "only a sign has a facing; add the sign's "
                       "text or remove 'facing'")
        if cell in labels:
            raise fail(loc, f"cell {list(cell)} already has a label; "
                       "merge them into one label with 'room' and 'sign'")
        labels[cell] = Label(room=lab.room, sign=lab.sign, facing=lab.facing)
    return labels


def _start(d: _DefaultsModel, kinds: NDArray[np.int8], fail: Fail) -> Cell | None:
    """``defaults``' view and horizon checked, and its start cell (free on ``kinds``)."""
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
    return start


def _building(model: _MapModel, legend: dict[str, KindName], doc: YamlDoc,
              fail: Fail) -> MultiLevelMap:
    """A map with ``levels``: each level's grid and labels, then the links."""
    if model.grid is not None or model.labels:
        raise fail(("grid",) if model.grid is not None else ("labels",),
                   "a map with 'levels' keeps each floor's grid and labels in its level; "
                   "move them there")
    if not model.levels:
        raise fail(("levels",), "levels is empty; give one entry a floor, lowest first")
    levels: list[Level] = []
    shape: tuple[int, int] | None = None
    for i, lm in enumerate(model.levels):
        at: tuple[int | str, ...] = ("levels", i)
        if levels and lm.floor <= levels[-1].floor:
            raise fail((*at, "floor"), f"floor {lm.floor} comes after floor {levels[-1].floor}; "
                       "list the levels from the lowest up, each floor number once")
        kinds = _grid(lm.grid, legend, doc, fail, (*at, "grid"))
        here = (int(kinds.shape[0]), int(kinds.shape[1]))
        if shape is not None and here != shape:
            raise fail((*at, "grid"), f"floor {lm.floor} is {here[0]} x {here[1]} cells but "
                       f"floor {levels[0].floor} is {shape[0]} x {shape[1]}; every level of a "
                       "building has the same size (pad the smaller ones with wall)")
        shape = here
        labels = _labels(lm.labels, here, fail, at)
        levels.append(Level(floor=lm.floor, name=lm.name or "",
                            map=GridMap(name=f"{model.name} floor {lm.floor}", kinds=kinds,
                                        labels=labels)))
    floors = [lv.floor for lv in levels]
    links: list[Link] = []
    taken: dict[tuple[int, Cell], int] = {}
    for i, lk in enumerate(model.links or []):
        at = ("links", i)
        if lk.cost < 1:
            raise fail((*at, "cost"), f"a link's cost is the steps a floor takes, >= 1 "
                       f"(got {lk.cost})")
        cells: list[tuple[int, Cell]] = []
        for j, (floor, r, c) in enumerate(lk.cells):
            where = (*at, "cells", j)
            if floor not in floors:
                raise fail(where, f"link cell [{floor}, {r}, {c}] is on floor {floor}, which "
                           f"the map does not have (its floors: "
                           f"{', '.join(str(f) for f in floors)}); give [FLOOR, ROW, COL]")
            level = floors.index(floor)
            grid_map = levels[level].map
            if not grid_map.in_bounds((r, c)):
                raise fail(where, f"link cell [{floor}, {r}, {c}] is outside floor {floor}'s "
                           f"{grid_map.shape[0]} x {grid_map.shape[1]} grid; use zero-based "
                           "[FLOOR, ROW, COL]")
            if not grid_map.free[r, c]:
                kind = CellKind(int(grid_map.kinds[r, c])).name.lower()
                raise fail(where, f"link cell [{floor}, {r}, {c}] is a {kind} cell; stairs and "
                           "lifts stand on free cells")
            if (level, (r, c)) in taken:
                raise fail(where, f"link cell [{floor}, {r}, {c}] is also in link "
                           f"{taken[(level, (r, c))]}; a cell belongs to one link")
            if any(lv == level for lv, _ in cells):
                raise fail(where, f"link {i} has two cells on floor {floor}; a link has one "
                           "cell a floor")
            taken[(level, (r, c))] = i
            cells.append((level, (r, c)))
        if len(cells) < 2:
            raise fail(at, "a link joins cells on two or more floors; give [FLOOR, ROW, COL] "
                       "of each")
        links.append(Link(kind=lk.kind, cost=lk.cost, cells=tuple(sorted(cells))))
    d = model.defaults
    start_level = 0
    if d.floor is not None:
        if d.floor not in floors:
            raise fail(("defaults", "floor"), f"defaults.floor {d.floor} is not a floor of the "
                       f"map (its floors: {', '.join(str(f) for f in floors)})")
        start_level = floors.index(d.floor)
    start = _start(d, np.asarray(levels[start_level].map.kinds), fail)
    return MultiLevelMap(name=model.name, levels=tuple(levels), links=tuple(links),
                         defaults=MapDefaults(view=d.view, horizon=d.horizon, start=start),
                         start_level=start_level if d.floor is not None else None,
                         meta=model.meta)


# What YAML takes unescaped in a double-quoted scalar (its printable set, less the
# characters it reads as line breaks); JSON's \uXXXX escapes are YAML escapes too.
_UNPRINTABLE = re.compile("[^\t\n\r\x20-\x7e\xa0-\u2027\u202a-\ud7ff\ue000-\ufffd"
                          "\U00010000-\U0010ffff]")


def _yaml_safe(json_text: str) -> str:
    return _UNPRINTABLE.sub(lambda m: f"\\u{ord(m.group()):04x}", json_text)


def _q(text: str) -> str:
    return _yaml_safe(json.dumps(text, ensure_ascii=False))


def _grid_lines(kinds: NDArray[np.int8], indent: str) -> list[str]:
    """The grid's rows, each after ``indent``: built as one byte array (a map may have
    millions of cells), then split into lines."""
    chars = np.frombuffer("".join(_CHAR_OF[CellKind(k)] for k in range(len(CellKind)))
                          .encode("ascii"), dtype=np.uint8)
    rows, cols = kinds.shape
    pad = len(indent)
    block = np.empty((rows, pad + cols + 1), dtype=np.uint8)
    block[:, :pad] = np.frombuffer(indent.encode("ascii"), dtype=np.uint8)
    block[:, pad:-1] = chars[kinds]
    block[:, -1] = ord("\n")
    return block.tobytes().decode("ascii").removesuffix("\n").split("\n")


def _label_lines(labels: Mapping[Cell, Label], indent: str) -> list[str]:
    lines = []
    for (r, c), lab in labels.items():
        parts = [f"cell: [{r}, {c}]"]
        if lab.room is not None:
            parts.append(f"room: {_q(lab.room)}")
        if lab.sign is not None:
            parts.append(f"sign: {_q(lab.sign)}")
        if lab.facing is not None:
            parts.append(f"facing: {lab.facing}")
        lines.append(indent + "- {" + ", ".join(parts) + "}")
    return lines


def _tail(defaults: MapDefaults, meta: Mapping[str, Any], floor: int | None = None) -> list[str]:
    """The ``defaults`` and ``meta`` lines (``floor``: the start's, in a map with levels)."""
    d = defaults
    lines, dparts = [], []
    if d.view is not None:
        dparts.append(f"view: {d.view}")
    if d.horizon is not None:
        dparts.append(f"horizon: {d.horizon}")
    if d.start is not None:
        dparts.append(f"start: [{d.start[0]}, {d.start[1]}]")
    if floor is not None:
        dparts.append(f"floor: {floor}")
    if dparts:
        lines.append("defaults: {" + ", ".join(dparts) + "}")
    if meta:
        lines.append("meta: " + _yaml_safe(json.dumps(dict(meta), ensure_ascii=False,
                                                      sort_keys=True, default=str)))
    return lines


def dumps_map(grid_map: GridMap) -> str:
    """The canonical ``signnav-map/1`` text of ``grid_map``."""
    require(grid_map, GridMap, "dumps_map(): grid_map", "a GridMap (dumps_building writes "
            "levels)")
    lines = [f"format: {FORMAT}", f"name: {_q(grid_map.name)}", "grid: |"]
    lines += _grid_lines(grid_map.kinds, "  ")
    lines.append(_LEGEND_LINE)
    if grid_map.labels:
        lines.append("labels:")
        lines += _label_lines(grid_map.labels, "  ")
    lines += _tail(grid_map.defaults, grid_map.meta)
    return "\n".join(lines) + "\n"


def dumps_building(building: GridMap | MultiLevelMap) -> str:
    """The canonical ``signnav-map/1`` text of a map of one floor or of levels."""
    if isinstance(building, GridMap):
        return dumps_map(building)
    lines = [f"format: {FORMAT}", f"name: {_q(building.name)}", _LEGEND_LINE, "levels:"]
    for level in building.levels:
        lines.append(f"  - floor: {level.floor}")
        if level.name:
            lines.append(f"    name: {_q(level.name)}")
        lines.append("    grid: |")
        lines += _grid_lines(level.map.kinds, "      ")
        if level.map.labels:
            lines.append("    labels:")
            lines += _label_lines(level.map.labels, "      ")
    if building.links:
        lines.append("links:")
        floors = building.floors
        for link in building.links:
            cells = ", ".join(f"[{floors[lv]}, {r}, {c}]" for lv, (r, c) in link.cells)
            lines.append(f"  - {{kind: {link.kind}, cost: {link.cost}, cells: [{cells}]}}")
    floor = None if building.start_level is None else building.floors[building.start_level]
    lines += _tail(building.defaults, building.meta, floor)
    return "\n".join(lines) + "\n"


def save_map(grid_map: GridMap, path: str | Path) -> None:
    """Write ``grid_map`` as a ``signnav-map/1`` file."""
    require(grid_map, GridMap, "save_map(): grid_map", "a GridMap (save_building writes "
            "levels)")
    require(path, (str, os.PathLike), "save_map(): path", "a file name (a str or a Path)")
    Path(path).write_text(dumps_map(grid_map), encoding="utf-8")


def save_building(building: GridMap | MultiLevelMap, path: str | Path) -> None:
    """Write a map of one floor or of levels as a ``signnav-map/1`` file."""
    Path(path).write_text(dumps_building(building), encoding="utf-8")
