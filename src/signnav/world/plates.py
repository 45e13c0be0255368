"""Where a building's text hangs and what it looks like: door plates and wall signs.

Every label of a map becomes a :class:`Plate` mounted on one face of an occupied cell,
the way the camera (:mod:`signnav.world.camera`) draws it:

* a **room id** on a door cell goes on the door's corridor side, on the wall cell beside
  the door or on the door leaf (the building's style decides which it prefers), at about
  1.5 m, but on whichever of them is read from farthest in front: a door a corridor runs
  into has its plate on the leaf, square to the corridor, not on the wall beside it,
  which looks along a side corridor and is seen only edge-on (of those read as far, one
  with no sign on the face beside it: a plate against a sign is read as part of it);
* a **sign** on a free cell goes on a wall face that looks into that cell or into a free
  cell beside it (the wall beside a corridor's mouth, facing the plaza it opens onto),
  or on the nearest wall straight ahead in one of the four directions: of those, the
  face read from farthest in front (a corridor's end wall, not its side wall), then the
  nearer, then the wall ahead of its reader (``facing``, where the map has it). It spans
  only faces of that wall read from as far (never a side wall round the corner, where
  the camera would see it buried), and it is set to fit them: its clauses wrapped onto
  shorter lines, and set smaller only where no wrapping fits (:func:`sign_layout`).
  Signs are hung before door plates: they need the walls read from afar, and a door
  plate has its leaf to fall back on;
* where no wall is read from :data:`READ_M` in front, a plate **hangs in the open**,
  above head room (:data:`HEAD_ROOM_M`): a door in the side wall of a narrow corridor
  also gets a double-sided flag plate projecting from the wall at its jamb, square to
  the corridor, and a sign with no such wall near its cell hangs from the ceiling on
  its cell's edge, square to the longest free line through the cell (``hanging``).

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

from signnav.world.cells import ACTIONS, DELTAS, Action, Cell, CellKind, opposite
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
    "sign_layout",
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
#: A sign is set narrower (its lines wrapped shorter, down to this many characters)
#: and, if it must, smaller, so that it fits the wall it hangs on.
SIGN_MIN_LINE_CHARS = 8
#: ... or wrapped longer (up to this many characters) where it is too tall.
SIGN_MAX_LINE_CHARS = 60
#: A sign is at most this tall (metres), and its top at most this high: a sign maker
#: hangs it where a standing reader (and a robot's camera) sees it whole from a few
#: metres.
SIGN_MAX_HEIGHT_M = 0.6
SIGN_TOP_M = 2.05
#: A plate can be read whole and squarely from the free cells straight in front of its
#: face: this many metres of them are enough (a camera 1-1.5 m away sees a plate whole).
#: Faces with fewer (a side wall of a corridor one cell wide) are read only at a
#: grazing angle, if at all.
READ_M = 1.5
#: A plate that hangs in the open, where no wall near its door or its cell is read from
#: :data:`READ_M` in front (a corridor one cell wide, a plaza's middle), keeps its
#: lower edge this high: head room, as building codes ask of anything that projects
#: into a corridor (2.03 m). A door's plate then also projects from the wall beside the
#: door, printed on both sides, standing out :data:`PROJECTING_M` (a flag sign), read from
#: down the corridor; a sign hangs from the ceiling, at most :data:`HANGING_MAX_HEIGHT_M`
#: tall, square to the longest free line through its cell.
HEAD_ROOM_M = 2.05
PROJECTING_M = 0.3
HANGING_MAX_HEIGHT_M = 0.45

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
        hanging: Whether it hangs in the open (a door's flag plate, a sign hung from
            the ceiling) rather than on a wall: ``face`` is then a face of a free cell,
            the grid line between it and the free cell it looks into, and its back is
            blank (a double-sided plate is two plates, one each way).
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
    hanging: bool = False


def face_along(direction: int) -> int:
    """The direction from left to right on a face that looks towards ``direction``,
    as a reader standing in front of it (looking the other way) sees it."""
    return int({Action.UP: Action.LEFT, Action.DOWN: Action.RIGHT,
                Action.LEFT: Action.DOWN, Action.RIGHT: Action.UP}[Action(direction)])


_CLAUSE = re.compile(r"(?<=[;.|])\s+")


def plate_lines(text: str, kind: str, style: PlateStyle, chars: int = SIGN_LINE_CHARS
                ) -> tuple[str, ...]:
    """The lines printed for a label: a room id in the building's wording, or a sign
    broken at its clauses and wrapped at ``chars`` characters at spaces."""
    if kind == "room":
        words = {"id": "{}", "Room id": "Room {}", "ROOM id": "ROOM {}"}[style.room_words]
        return (words.format(text),)
    lines: list[str] = []
    for clause in _CLAUSE.split(text.strip()):
        line = ""
        for word in clause.split():
            if line and len(line) + 1 + len(word) > chars:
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


def _sight(grid_map: GridMap, face: Face) -> float:
    """Metres of free cells in a straight line in front of ``face``, up to
    :data:`READ_M`: how squarely and from how far a plate on it can be read."""
    cell, direction = face
    cell_m = cell_metres(grid_map)
    limit = max(1, math.ceil(READ_M / cell_m))
    n, c = 0, _step(cell, direction)
    while n < limit and grid_map.in_bounds(c) and _free(grid_map, c):
        n, c = n + 1, _step(c, direction)
    return min(n * cell_m, READ_M)


def _readable_run(grid_map: GridMap, face: Face, cells: int, used: set[Face]) -> list[Face]:
    """Up to ``cells`` faces of one straight wall round ``face`` (it included, grown
    alternately right and left), each an exposed wall, free, and read from as far in
    front as ``face`` is (up to :data:`READ_M`): a sign on them is seen from the space
    ``face`` looks into, not buried along a side wall. Left to right."""
    cell, direction = face
    along = face_along(direction)
    need = _sight(grid_map, face)

    def ok(c: Cell) -> bool:
        f = (c, direction)
        return _exposed(grid_map, c, direction) and grid_map.kinds[c] == CellKind.WALL \
            and f not in used and _sight(grid_map, f) >= need
    run = [cell]
    right, left, grow_right = True, True, True
    while len(run) < cells and (right or left):
        if grow_right and right:
            nxt = _step(run[-1], along)
            if ok(nxt):
                run.append(nxt)
            else:
                right = False
        elif left:
            nxt = _step(run[0], int(opposite(along)))
            if ok(nxt):
                run.insert(0, nxt)
            else:
                left = False
        grow_right = not grow_right
    return [(c, direction) for c in run]


def _sign_faces(grid_map: GridMap, cell: Cell, facing: int | None
                ) -> list[tuple[Face, int]]:
    """The wall faces a sign on the free ``cell`` may hang on, with how many cells off
    the cell a reader placing it in front of its face puts it: a face that looks into
    the cell (0), one that looks into a free cell beside it from a wall diagonal to it
    (1: the wall beside a corridor's mouth, facing the plaza it opens onto), and the
    nearest wall straight ahead within three cells (1-2). Best first: read from farthest
    in front (:func:`_sight`: a corridor's end wall, not its side wall), then the nearer,
    then the wall ahead of the sign's reader (``facing``), else the wall a longest free
    line looks at."""
    order: list[int]
    if facing is not None:
        order = [facing] + [d for d in range(4) if d != facing]
    else:  # the longest free line behind the face first
        order = sorted(range(4), key=lambda d: (-_line(grid_map, cell, int(opposite(d))), d))

    def wall_face(wall: Cell, looks: int) -> bool:
        return _exposed(grid_map, wall, looks) and grid_map.kinds[wall] == CellKind.WALL
    found: list[tuple[float, int, int, Face]] = []
    for reach in range(1, 4):
        for rank, d in enumerate(order):
            wall = _step(cell, d, reach)
            if not all(grid_map.is_free(_step(cell, d, i)) for i in range(reach)):
                continue
            looks = int(opposite(d))  # the face looks back at the reader
            if wall_face(wall, looks):
                found.append((-_sight(grid_map, (wall, looks)), reach - 1, rank, (wall, looks)))
            if reach == 1 and grid_map.in_bounds(wall) and _free(grid_map, wall):
                for e in range(4):  # the walls beside the free cell next to ``cell``
                    if e in (d, int(opposite(d))):
                        continue
                    side = _step(wall, e)
                    if wall_face(side, int(opposite(e))):
                        face = (side, int(opposite(e)))
                        found.append((-_sight(grid_map, face), 1, rank, face))
    best: dict[Face, tuple[float, int, int]] = {}
    for sight, off, rank, face in found:
        best[face] = min(best.get(face, (sight, off, rank)), (sight, off, rank))
    ranked = sorted(best.items(), key=lambda kv: (kv[1][0], kv[1][1], kv[1][2]))
    return [(face, off) for face, (_, off, _) in ranked]


def _fit(layouts: list[tuple[str, ...]], kind: str, style: PlateStyle, width_m: float,
         height_m: float) -> tuple[tuple[str, ...], float, float]:
    """Of ``layouts`` (lines), the one whose letters come out largest set within
    ``width_m`` x ``height_m`` (the first of equals): (lines, width, height)."""
    best: tuple[float, tuple[str, ...], float, float] | None = None
    for lines in layouts:
        w, h = _plate_size(lines, kind, style)
        scale = min(1.0, width_m / w, height_m / h)
        if best is None or scale > best[0] + 1e-9:
            best = (scale, lines, w * scale, h * scale)
        if scale >= 1.0:
            break
    assert best is not None
    return best[1], best[2], best[3]


def sign_layout(text: str, style: PlateStyle, width_m: float,
                height_m: float = SIGN_MAX_HEIGHT_M) -> tuple[tuple[str, ...], float, float]:
    """How a sign maker sets ``text`` within ``width_m`` x ``height_m``: (lines, width,
    height in metres). Its clauses are wrapped at :data:`SIGN_LINE_CHARS`, or at shorter
    lines where that is too wide (down to :data:`SIGN_MIN_LINE_CHARS`), or longer where
    it is too tall (up to :data:`SIGN_MAX_LINE_CHARS`), and set smaller only where no
    wrapping fits: the layout whose letters come out largest."""
    layouts: list[tuple[str, ...]] = []
    for chars in [SIGN_LINE_CHARS, *range(SIGN_LINE_CHARS + 1, SIGN_MAX_LINE_CHARS + 1),
                  *range(SIGN_LINE_CHARS - 1, SIGN_MIN_LINE_CHARS - 1, -1)]:
        lines = plate_lines(text, "sign", style, chars)
        if not layouts or lines != layouts[-1]:
            layouts.append(lines)
    return _fit(layouts, "sign", style, width_m, height_m)


def _open_run(grid_map: GridMap, face: Face, cells: int) -> list[Face]:
    """Up to ``cells`` faces of free cells along one grid line round ``face`` (a face
    of a free cell, looking into a free cell), each with free cells on both sides of the
    line: where a sign can hang from the ceiling. Left to right."""
    cell, direction = face
    along = face_along(direction)

    def ok(c: Cell) -> bool:
        front = _step(c, direction)
        return grid_map.in_bounds(c) and grid_map.in_bounds(front) and _free(grid_map, c) \
            and _free(grid_map, front)
    run = [cell]
    right, left, grow_right = True, True, True
    while len(run) < cells and (right or left):
        if grow_right and right:
            nxt = _step(run[-1], along)
            right = ok(nxt)
            if right:
                run.append(nxt)
        elif left:
            nxt = _step(run[0], int(opposite(along)))
            left = ok(nxt)
            if left:
                run.insert(0, nxt)
        grow_right = not grow_right
    return [(c, direction) for c in run]


def _line(grid_map: GridMap, cell: Cell, direction: int, limit: int = 64) -> int:
    """Free cells in a straight line from ``cell`` towards ``direction`` (it excluded)."""
    n, c = 0, cell
    while n < limit and _free(grid_map, _step(c, direction)):
        c, n = _step(c, direction), n + 1
    return n


def mount_plates(grid_map: GridMap, facing: Mapping[Cell, int] | None = None
                 ) -> tuple[Plate, ...]:
    """Every plate of ``grid_map``: where each label hangs (see the module docstring).

    ``facing`` gives, for sign cells that have one, the direction their reader faces
    (default: the labels' own ``facing``, where the map has it). Signs are hung first
    (they need the walls read from afar, a corridor's end wall; a door's plate has the
    door leaf to fall back on). A label that has nowhere to hang
    (a room id on a free cell, a sign with no wall within three cells and no free line
    to hang across) gets no plate: the camera cannot see it.
    """
    style = building_style(grid_map.name)
    cell_m = cell_metres(grid_map)
    used: set[Face] = set()
    plates: list[Plate] = []
    if facing is None:
        facing = {cell: int(ACTIONS[label.facing]) for cell, label in grid_map.labels.items()
                  if label.facing is not None}
    doors = _door_counts(grid_map)
    for cell, label in grid_map.labels.items():
        if label.sign:
            plate = _sign_plate(grid_map, cell, label.sign, style, cell_m, used,
                                facing.get(cell))
            if plate is not None:
                plates.append(plate)
    signs = frozenset(used)
    for cell, label in grid_map.labels.items():
        if label.room:
            plates.extend(_room_plates(grid_map, cell, label.room, style, cell_m, used,
                                       doors, signs))
    return tuple(plates)


def _room_plates(grid_map: GridMap, cell: Cell, room: str, style: PlateStyle, cell_m: float,
                 used: set[Face], doors: tuple[NDArray[np.int32], NDArray[np.int64]],
                 signs: frozenset[Face] = frozenset()) -> list[Plate]:
    """A door's plate on the door's corridor side: on the wall beside the latch (the
    reader's right of the door), else beside the other jamb, or on the leaf, in the
    building style's order, but on whichever of them is read from farthest in front
    (:func:`_sight`): a door at a corridor's end, whose walls beside look along a side
    corridor, has its plate on the leaf, seen square from down the corridor; of those
    read as far, one not on the face beside a sign (``signs``, the faces signs hang
    on). Where none
    is read from :data:`READ_M` in front (a door in the side wall of a corridor narrower
    than that), a flag plate projects from the wall beside the door as well
    (:func:`_flag_plates`)."""
    if grid_map.kinds[cell] == CellKind.FREE:
        return []
    sides = [d for d in range(4) if _exposed(grid_map, cell, d)]
    if not sides:
        return []
    regions, counts = doors
    score = {d: int(counts[regions[_step(cell, d)]]) for d in sides}
    direction = max(sides, key=lambda d: (score[d], -d))
    lines = plate_lines(room, "room", style)
    width_m, height_m = _plate_size(lines, "room", style)
    width_m = min(width_m, 0.9 * cell_m)
    along = face_along(direction)
    back = int(opposite(along))
    options: list[tuple[Face, float]] = [((cell, direction), 0.5 - width_m / cell_m / 2)]
    if grid_map.kinds[cell] == CellKind.DOOR:
        walls = [((wall, direction), max(0.0, edge_u)) for wall, edge_u in (
            (_step(cell, along), 0.08), (_step(cell, back), 0.92 - width_m / cell_m))
            if _exposed(grid_map, wall, direction) and grid_map.kinds[wall] == CellKind.WALL]
        options = walls + options if style.mount == "beside" else options + walls
    options = [o for o in options if o[0] not in used]
    if not options:
        return []

    def clear(face: Face) -> bool:  # no sign on the face beside it, along the wall
        (c0, d0) = face
        return not any((_step(c0, a), d0) in signs for a in (along, back))
    # The first of the best: read from farthest, then clear of a sign (a sign maker
    # leaves a sign its space: a plate beside it would be read as one with it).
    face, u0 = max(options, key=lambda o: (_sight(grid_map, o[0]), clear(o[0])))
    used.add(face)
    out = [Plate(label_cell=cell, kind="room", text=room, lines=lines, face=face,
                 along=along, u0=u0, width_m=width_m, height_m=height_m,
                 z_m=ROOM_PLATE_Z_M, style=style)]
    if grid_map.kinds[cell] == CellKind.DOOR and _sight(grid_map, face) < READ_M:
        out.extend(_flag_plates(grid_map, cell, direction, room, style, cell_m, used))
    return out


def _flag_plates(grid_map: GridMap, door: Cell, direction: int, room: str,
                 style: PlateStyle, cell_m: float, used: set[Face]) -> list[Plate]:
    """A flag plate for ``door``: it projects :data:`PROJECTING_M` from the wall at the
    door's jamb (the latch side first) into the corridor, square to the corridor and
    above head room (:data:`HEAD_ROOM_M`), printed on both sides, so that it is read
    from down the corridor either way. Its text is set in one line or its words one a
    line, whichever is larger. Two plates (one each way), or none where the corridor
    does not go on past the jamb."""
    words = plate_lines(room, "room", style)
    split = tuple(w for line in words for w in line.split())
    layouts = [words] if split == words else [words, split]
    lines, w, h = _fit(layouts, "room", style, PROJECTING_M, SIGN_MAX_HEIGHT_M / 2)
    gap = 0.02 / cell_m  # the bracket: it stands off the wall
    span = w / cell_m
    n = max(1, math.ceil(gap + span - 1e-9))
    front = _step(door, direction)
    toward_wall = int(opposite(direction))
    for side in (face_along(direction), int(opposite(face_along(direction)))):
        near = [_step(front, direction, k) for k in range(n)]  # from the wall out
        far = [_step(c, side) for c in near]
        if not all(grid_map.in_bounds(c) and _free(grid_map, c) for c in near + far):
            continue
        faces = [((c, int(opposite(side))), c) for c in far] + [((c, side), c) for c in near]
        if any(f in used for f, _ in faces):
            continue
        out = []
        for cells, looks in ((far, int(opposite(side))), (near, side)):
            along = face_along(looks)
            if along == toward_wall:  # left to right runs in to the wall
                first, u0 = cells[-1], n - gap - span
            else:
                first, u0 = cells[0], gap
            used.update((c, looks) for c in cells)
            out.append(Plate(label_cell=door, kind="room", text=room, lines=lines,
                             face=(first, looks), along=along, u0=u0, width_m=w,
                             height_m=h, z_m=HEAD_ROOM_M + h / 2, style=style,
                             hanging=True))
        return out
    return []


def _sign_plate(grid_map: GridMap, cell: Cell, sign: str, style: PlateStyle, cell_m: float,
                used: set[Face], facing: int | None) -> Plate | None:
    """A sign on the face of :func:`_sign_faces` read from farthest in front, spanning
    the cells of that wall read from as far (:func:`_readable_run`), set to fit them
    (:func:`sign_layout`); among faces read as well, the one that puts it nearest its
    cell, then the one where its letters come out largest. Never wider than the faces it
    hangs on. Where no such wall is read from
    :data:`READ_M` in front, the sign hangs from the ceiling at its cell instead
    (:func:`_hanging_sign`), if it can."""
    width_m, _ = _plate_size(plate_lines(sign, "sign", style), "sign", style)
    span = max(1, math.ceil(width_m / cell_m + 0.2))
    faces: list[tuple[Face, int]]
    if grid_map.kinds[cell] != CellKind.FREE:  # a sign on a wall cell: on its free side
        faces = [((cell, d), 0) for d in range(4) if _exposed(grid_map, cell, d)]
    else:
        faces = _sign_faces(grid_map, cell, facing)
    best: tuple[tuple[float, int, float, int], list[Face], tuple[str, ...], float, float] \
        | None = None
    for rank, (face, off) in enumerate(faces):
        if face in used:
            continue
        run = _readable_run(grid_map, face, span, used) \
            if grid_map.kinds[face[0]] == CellKind.WALL else [face]
        lines, w, h = sign_layout(sign, style, (len(run) - 0.1) * cell_m)
        letters = round(h / _plate_size(lines, "sign", style)[1], 2)
        key = (_sight(grid_map, face), -off, letters, -rank)
        if best is None or key > best[0]:
            best = (key, run, lines, w, h)
    if (best is None or best[0][0] < READ_M) and grid_map.kinds[cell] == CellKind.FREE:
        hanging = _hanging_sign(grid_map, cell, sign, style, cell_m, used, facing, span)
        if hanging is not None:
            return hanging
    if best is None:
        return None
    _, run, lines, w, h = best
    used.update(run)
    width_cells = w / cell_m
    return Plate(label_cell=cell, kind="sign", text=sign, lines=lines, face=run[0],
                 along=face_along(run[0][1]), u0=(len(run) - width_cells) / 2,
                 width_m=w, height_m=h, z_m=min(SIGN_Z_M, SIGN_TOP_M - h / 2), style=style)


def _hanging_sign(grid_map: GridMap, cell: Cell, sign: str, style: PlateStyle,
                  cell_m: float, used: set[Face], facing: int | None, span: int
                  ) -> Plate | None:
    """A sign hung from the ceiling at the free ``cell``, on the cell's edge away from
    its readers, square to the longest free line through the cell that they come
    along (the one ahead of its reader, ``facing``, among equals), above head room,
    across the free cells of that edge, set to fit them. Single-sided."""
    limit = max(1, math.ceil(2 * READ_M / cell_m))
    best: tuple[tuple[int, int], Face] | None = None
    for d in range(4):  # the readers stand towards d and look back at it
        behind = _step(cell, int(opposite(d)))
        if not (grid_map.in_bounds(behind) and _free(grid_map, behind)):
            continue
        face = (behind, d)
        if face in used:
            continue
        key = (_line(grid_map, cell, d, limit), int(facing is not None
                                                     and d == int(opposite(facing))))
        if best is None or key > best[0]:
            best = (key, face)
    if best is None:
        return None
    run = [f for f in _open_run(grid_map, best[1], span) if f not in used]
    if best[1] not in run:
        return None
    lines, w, h = sign_layout(sign, style, (len(run) - 0.1) * cell_m, HANGING_MAX_HEIGHT_M)
    used.update(run)
    return Plate(label_cell=cell, kind="sign", text=sign, lines=lines, face=run[0],
                 along=face_along(run[0][1]), u0=(len(run) - w / cell_m) / 2,
                 width_m=w, height_m=h, z_m=HEAD_ROOM_M + h / 2, style=style, hanging=True)
