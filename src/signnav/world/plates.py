"""Where a building's text hangs and what it looks like: door plates and wall signs.

Every label of a map becomes a :class:`Plate` mounted on one face of an occupied cell,
the way the camera (:mod:`signnav.world.camera`) draws it:

* a **room id** on a door cell goes on the door's corridor side, either on the door leaf
  or on the wall cell beside the door (the building's style decides), at about 1.5 m;
* a **sign** on a free cell goes on a wall face that looks into that cell, or, failing
  that, on the nearest wall straight ahead in one of the four directions; a sign whose
  label says which way its reader faces (``facing``, where the map has it) goes on the
  wall ahead of that reader. A sign is wider than a cell, so it spans several faces of
  one straight wall.

A building has a style (:class:`PlateStyle`): one font of :data:`FONT_FILES`, plate and
text colours, plate sizes, the room plate's wording, door-leaf or beside-the-door
mounting. The style is a pure function of the map's name, so the same building always
looks the same, and different buildings look different, as real ones do. The fonts are
the ones matplotlib ships (DejaVu Sans, Sans Bold, Serif, Sans Mono, STIX General), so
the rendering is the same on every machine that installs signnav.

Lengths are in metres; a cell is :func:`cell_metres` wide (the map's metric frame, else
:data:`DEFAULT_CELL_M`).
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from signnav.world.cells import DELTAS, Action, Cell, CellKind, opposite
from signnav.world.grid import GridMap

__all__ = [
    "DEFAULT_CELL_M",
    "FONT_FILES",
    "TEXELS_PER_M",
    "Plate",
    "PlateStyle",
    "building_style",
    "cell_metres",
    "face_along",
    "font_path",
    "mount_plates",
    "plate_lines",
    "plate_texture",
]

#: Metres a cell when the map has no metric frame: a 4-cell corridor is 2 m wide and a
#: door cell 0.5 m, as the built-in buildings are drawn.
DEFAULT_CELL_M = 0.5
#: Texture resolution of a plate (texels a metre): 1 mm of glyph stroke is still 0.4
#: texels, and a plate 1 m away on a 640-pixel, 90-degree camera is about 1 texel a
#: pixel, so nothing closer than that is drawn from a blurred texture.
TEXELS_PER_M = 400.0
#: The heights (metres) the camera model uses: ceiling, door top, plate centres.
WALL_M = 2.6
DOOR_TOP_M = 2.1
ROOM_PLATE_Z_M = 1.5
SIGN_Z_M = 1.75
#: Longest line of a sign (characters) before it wraps, as sign makers set them.
SIGN_LINE_CHARS = 26

#: The font files of the built-in building styles (matplotlib's own copies).
FONT_FILES: dict[str, str] = {
    "DejaVu Sans": "DejaVuSans.ttf",
    "DejaVu Sans Bold": "DejaVuSans-Bold.ttf",
    "DejaVu Serif": "DejaVuSerif.ttf",
    "DejaVu Sans Mono": "DejaVuSansMono.ttf",
    "STIX General": "STIXGeneral.ttf",
}

Face = tuple[Cell, int]  # (occupied cell, the Action its face looks towards)


def font_path(name: str) -> Path:
    """The TrueType file of font ``name``: a key of :data:`FONT_FILES` or a path."""
    if name in FONT_FILES:
        import matplotlib

        return Path(matplotlib.get_data_path()) / "fonts" / "ttf" / FONT_FILES[name]
    return Path(name)


def cell_metres(grid_map: GridMap) -> float:
    """Metres a cell: the map's metric frame (``meta.frame.resolution``), else 0.5."""
    frame = grid_map.meta.get("frame") if isinstance(grid_map.meta, Mapping) else None
    if isinstance(frame, Mapping):
        res = frame.get("resolution")
        if isinstance(res, int | float) and not isinstance(res, bool) \
                and math.isfinite(res) and 0.01 <= res <= 5:
            return float(res)
    return DEFAULT_CELL_M


# -- building styles --------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class PlateStyle:
    """How one building sets its plates (colours are RGB 0-255)."""

    font: str
    plate: tuple[int, int, int]
    text: tuple[int, int, int]
    room_glyph_m: float  # height of a room plate's capitals
    sign_glyph_m: float  # height of a sign's capitals
    room_words: Literal["id", "Room id", "ROOM id"]
    mount: Literal["door", "beside"]
    gloss: float  # 0 matte .. 1 glossy (glare at some angles)


#: Plate colour schemes seen in real buildings: (plate, text).
_SCHEMES: tuple[tuple[tuple[int, int, int], tuple[int, int, int]], ...] = (
    ((24, 52, 110), (245, 245, 245)),   # navy, white
    ((20, 20, 20), (240, 240, 240)),    # black, white
    ((235, 235, 228), (25, 25, 25)),    # white, black
    ((30, 95, 60), (245, 245, 240)),    # green, white
    ((190, 190, 185), (20, 20, 30)),    # brushed aluminium, dark
    ((120, 24, 30), (250, 240, 230)),   # maroon, cream
)


_WORDINGS: tuple[Literal["id", "Room id", "ROOM id"], ...] = ("id", "Room id", "ROOM id")
_MOUNTS: tuple[Literal["door", "beside"], ...] = ("door", "beside")


def _digest(*parts: object) -> int:
    text = "\x1f".join(str(p) for p in parts)
    return int.from_bytes(hashlib.sha256(text.encode("utf-8")).digest()[:8], "big")


def building_style(name: str) -> PlateStyle:
    """The plate style of the building named ``name`` (a pure function of the name)."""
    h = _digest("style", name)
    fonts = list(FONT_FILES)
    plate, text = _SCHEMES[(h >> 8) % len(_SCHEMES)]
    return PlateStyle(
        font=fonts[h % len(fonts)],
        plate=plate,
        text=text,
        room_glyph_m=(0.07, 0.08, 0.09)[(h >> 16) % 3],
        sign_glyph_m=(0.07, 0.08)[(h >> 20) % 2],
        room_words=_WORDINGS[(h >> 24) % 3],
        mount=_MOUNTS[(h >> 28) % 2],
        gloss=((h >> 32) % 5) / 8.0,
    )


# -- plates -----------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class Plate:
    """One plate: its text, where it hangs and how big it is.

    Attributes:
        label_cell: The map cell whose label it shows (what a perfect reader reports).
        kind: ``"room"`` or ``"sign"``.
        text: The label's text (the room id, or the sign).
        lines: The lines printed on it.
        face: (occupied cell, direction its face looks) of its left-most face.
        along: The direction, on the wall, from its left edge to its right edge.
        u0: Left edge, in cells from the left edge of ``face`` (0-1).
        width_m / height_m: Its size; ``z_m`` the height of its centre.
        style: The building's style.
    """

    label_cell: Cell
    kind: Literal["room", "sign"]
    text: str
    lines: tuple[str, ...]
    face: Face
    along: int
    u0: float
    width_m: float
    height_m: float
    z_m: float
    style: PlateStyle


def face_along(direction: int) -> int:
    """The direction from left to right on a face that looks towards ``direction``,
    as a reader standing in front of it (looking the other way) sees it."""
    return int({Action.UP: Action.LEFT, Action.DOWN: Action.RIGHT,
                Action.LEFT: Action.DOWN, Action.RIGHT: Action.UP}[Action(direction)])


_CLAUSE = re.compile(r"(?<=[;.|])\s+")


def plate_lines(text: str, kind: str, style: PlateStyle) -> tuple[str, ...]:
    """The lines printed for a label: a room id in the building's wording, or a sign
    broken at its clauses and wrapped at :data:`SIGN_LINE_CHARS` at spaces."""
    if kind == "room":
        words = {"id": "{}", "Room id": "Room {}", "ROOM id": "ROOM {}"}[style.room_words]
        return (words.format(text),)
    lines: list[str] = []
    for clause in _CLAUSE.split(text.strip()):
        line = ""
        for word in clause.split():
            if line and len(line) + 1 + len(word) > SIGN_LINE_CHARS:
                lines.append(line)
                line = word
            else:
                line = f"{line} {word}" if line else word
        if line:
            lines.append(line)
    return tuple(lines) or (text.strip(),)


@cache
def _font(name: str, size: int) -> object:
    from PIL import ImageFont

    return ImageFont.truetype(str(font_path(name)), size)


def _glyph_px(style: PlateStyle, kind: str) -> int:
    glyph = style.room_glyph_m if kind == "room" else style.sign_glyph_m
    return max(8, round(glyph * TEXELS_PER_M / 0.73))  # capitals are ~0.73 of the size


def _text_size(lines: tuple[str, ...], font_name: str, size: int) -> tuple[int, int, int]:
    """(width, line pitch, height) in texels of ``lines`` set in the font."""
    font = _font(font_name, size)
    widths = [math.ceil(font.getlength(line)) for line in lines]  # type: ignore[attr-defined]
    pitch = round(size * 1.25)
    return max(widths), pitch, pitch * len(lines)


def _plate_size(lines: tuple[str, ...], kind: str, style: PlateStyle) -> tuple[float, float]:
    size = _glyph_px(style, kind)
    w, _pitch, h = _text_size(lines, style.font, size)
    margin = 0.8 * size
    return (w + 2 * margin) / TEXELS_PER_M, (h + 1.2 * margin) / TEXELS_PER_M


@cache
def plate_texture(lines: tuple[str, ...], kind: str, style: PlateStyle
                  ) -> NDArray[np.uint8]:
    """The plate as an RGB image at :data:`TEXELS_PER_M` (read-only, cached)."""
    from PIL import Image, ImageDraw

    size = _glyph_px(style, kind)
    width_m, height_m = _plate_size(lines, kind, style)
    w, h = max(4, round(width_m * TEXELS_PER_M)), max(4, round(height_m * TEXELS_PER_M))
    image = Image.new("RGB", (w, h), style.plate)
    draw = ImageDraw.Draw(image)
    font = _font(style.font, size)
    _, pitch, th = _text_size(lines, style.font, size)
    border = max(2, size // 10)
    edge = tuple(int(0.6 * a + 0.4 * b) for a, b in zip(style.plate, style.text, strict=True))
    draw.rectangle((border, border, w - 1 - border, h - 1 - border), outline=edge,
                   width=max(1, border // 2))
    y = (h - th) / 2 + 0.1 * size
    for line in lines:
        lw = font.getlength(line)  # type: ignore[attr-defined]
        draw.text(((w - lw) / 2, y), line, font=font, fill=style.text)  # type: ignore[arg-type]
        y += pitch
    tex = np.asarray(image, dtype=np.uint8).copy()
    tex.setflags(write=False)
    return tex


# -- mounting ---------------------------------------------------------------------------
def _free(grid_map: GridMap, cell: Cell) -> bool:
    return grid_map.is_free(cell)


def _step(cell: Cell, direction: int, n: int = 1) -> Cell:
    return (cell[0] + n * int(DELTAS[direction, 0]), cell[1] + n * int(DELTAS[direction, 1]))


def _door_counts(grid_map: GridMap) -> tuple[NDArray[np.int32], NDArray[np.int64]]:
    """Free regions (4-connected; doors close them) and how many doors border each.

    A room has one door or two; a corridor many: the side of a door whose region has
    more doors is its corridor side."""
    from scipy import ndimage

    free = grid_map.kinds == CellKind.FREE
    regions, n = ndimage.label(free)
    door = grid_map.kinds == CellKind.DOOR
    counts = np.zeros(n + 1, dtype=np.int64)
    padded = np.pad(regions, 1)
    rr, cc = np.nonzero(door)
    ids = np.concatenate([padded[rr + 1 + int(dr), cc + 1 + int(dc)] for dr, dc in DELTAS])
    which = np.tile(rr * door.shape[1] + cc, len(DELTAS))
    pairs = np.unique(np.stack([ids, which]), axis=1)
    np.add.at(counts, pairs[0], 1)
    counts[0] = 0
    return regions.astype(np.int32), counts


def _exposed(grid_map: GridMap, cell: Cell, direction: int) -> bool:
    """Whether the face of occupied ``cell`` towards ``direction`` looks into a free cell."""
    return grid_map.in_bounds(cell) and not _free(grid_map, cell) and \
        _free(grid_map, _step(cell, direction))


def _wall_run(grid_map: GridMap, face: Face, along: int, cells: int) -> bool:
    """Whether ``cells`` faces from ``face`` along ``along`` are all exposed walls."""
    cell, direction = face
    for i in range(cells):
        c = _step(cell, along, i)
        if not _exposed(grid_map, c, direction) or grid_map.kinds[c] != CellKind.WALL:
            return False
    return True


def _sign_face(grid_map: GridMap, cell: Cell, facing: int | None, span: int
               ) -> tuple[Face, int] | None:
    """Where a sign of ``span`` cells on the free ``cell`` hangs: (left face, left shift)."""
    order: list[int]
    if facing is not None:
        order = [facing] + [d for d in range(4) if d != facing]
    else:  # the wall that a longest free line looks at: read from farthest away
        def sight(d: int) -> int:
            back = Action(int(opposite(d)))
            n, c = 0, cell
            while grid_map.is_free(_step(c, back)) and n < 64:
                c, n = _step(c, back), n + 1
            return n
        order = sorted(range(4), key=lambda d: (-sight(d), d))
    for reach in range(1, 4):
        for d in order:
            wall = _step(cell, d, reach)
            if not all(grid_map.is_free(_step(cell, d, i)) for i in range(reach)):
                continue
            looks = int(opposite(d))  # the face looks back at the reader
            if not _exposed(grid_map, wall, looks):
                continue
            along = face_along(looks)
            back = int(opposite(along))
            for shift in range(span):  # centre it on the cell when the wall allows
                first = _step(wall, back, (span - 1) // 2 - shift if span > 1 else 0)
                if _wall_run(grid_map, (first, looks), along, span):
                    return (first, looks), 0
            if _wall_run(grid_map, (wall, looks), along, 1):
                return (wall, looks), 0
    return None


def mount_plates(grid_map: GridMap, facing: Mapping[Cell, int] | None = None
                 ) -> tuple[Plate, ...]:
    """Every plate of ``grid_map``: where each label hangs (see the module docstring).

    ``facing`` gives, for sign cells that have one, the direction their reader faces.
    A label that has nowhere to hang (a room id on a free cell, a sign with no wall
    within three cells) gets no plate: the camera cannot see it.
    """
    style = building_style(grid_map.name)
    cell_m = cell_metres(grid_map)
    used: set[Face] = set()
    plates: list[Plate] = []
    facing = facing or {}
    doors = _door_counts(grid_map)
    for cell, label in grid_map.labels.items():
        if label.room:
            plate = _room_plate(grid_map, cell, label.room, style, cell_m, used, doors)
            if plate is not None:
                plates.append(plate)
        if label.sign:
            plate = _sign_plate(grid_map, cell, label.sign, style, cell_m, used,
                                facing.get(cell))
            if plate is not None:
                plates.append(plate)
    return tuple(plates)


def _room_plate(grid_map: GridMap, cell: Cell, room: str, style: PlateStyle, cell_m: float,
                used: set[Face], doors: tuple[NDArray[np.int32], NDArray[np.int64]]
                ) -> Plate | None:
    if grid_map.kinds[cell] == CellKind.FREE:
        return None
    sides = [d for d in range(4) if _exposed(grid_map, cell, d)]
    if not sides:
        return None
    regions, counts = doors
    score = {d: int(counts[regions[_step(cell, d)]]) for d in sides}
    direction = max(sides, key=lambda d: (score[d], -d))
    lines = plate_lines(room, "room", style)
    width_m, height_m = _plate_size(lines, "room", style)
    width_m = min(width_m, 0.9 * cell_m)
    along = face_along(direction)
    back = int(opposite(along))
    face: Face = (cell, direction)
    u0 = 0.5 - width_m / cell_m / 2
    if style.mount == "beside" and grid_map.kinds[cell] == CellKind.DOOR:
        # On the wall beside the latch (the reader's right of the door), near the door,
        # else on the other side; both taken, on the leaf.
        for side, edge_u in ((along, 0.08), (back, 0.92 - width_m / cell_m)):
            wall = _step(cell, side)
            if (wall, direction) not in used and _exposed(grid_map, wall, direction) \
                    and grid_map.kinds[wall] == CellKind.WALL:
                face, u0 = (wall, direction), max(0.0, edge_u)
                break
    if face in used:
        return None
    used.add(face)
    return Plate(label_cell=cell, kind="room", text=room, lines=lines, face=face,
                 along=along, u0=u0, width_m=width_m, height_m=height_m,
                 z_m=ROOM_PLATE_Z_M, style=style)


def _sign_plate(grid_map: GridMap, cell: Cell, sign: str, style: PlateStyle, cell_m: float,
                used: set[Face], facing: int | None) -> Plate | None:
    lines = plate_lines(sign, "sign", style)
    width_m, height_m = _plate_size(lines, "sign", style)
    span = max(1, math.ceil(width_m / cell_m + 0.2))
    if grid_map.kinds[cell] != CellKind.FREE:  # a sign on a wall cell: on its free side
        sides = [d for d in range(4) if _exposed(grid_map, cell, d)]
        if not sides:
            return None
        found: tuple[Face, int] | None = ((cell, sides[0]), 0)
    else:
        found = _sign_face(grid_map, cell, facing, span)
    if found is None:
        return None
    face, _ = found
    along = face_along(face[1])
    run = 1
    while run < span and _wall_run(grid_map, face, along, run + 1):
        run += 1
    width_cells = min(width_m / cell_m, run - 0.1)
    scale = width_cells * cell_m / width_m
    faces = [(_step(face[0], along, i), face[1]) for i in range(run)]
    if any(f in used for f in faces):
        return None
    used.update(faces)
    u0 = (run - width_cells) / 2
    return Plate(label_cell=cell, kind="sign", text=sign, lines=lines, face=face,
                 along=along, u0=u0, width_m=width_cells * cell_m,
                 height_m=height_m * scale, z_m=SIGN_Z_M, style=style)
