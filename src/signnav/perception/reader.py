"""From camera frames to text placed in the map: find plates, read them, place them.

Each step, for every frame: the plate candidates of its preview
(:func:`~signnav.perception.candidates.find_candidates`) are placed in the grid from the
depth along their bearing (:func:`place`): the occupied cell they hang on, the face of
it they are on, how far away and how obliquely they are seen. A candidate is read only
when it could be read and has not been read as well before:

* it is wholly in the picture (a plate cut by the frame's edge would be read in part:
  "Rooms 601-615 to the" for "... to the right"), big enough (:data:`MIN_HEIGHT_PX`)
  and seen squarely enough (:data:`MAX_ANGLE_DEG`);
* its plate (cell and face) has not been read yet, or only from farther away or more
  obliquely (by a whole :data:`DISTANCE_BAND_M` or :data:`ANGLE_BAND_DEG` band), and no
  reading of it so far was confident (:data:`CONFIDENT`); one read with lines too small
  to trust (:data:`MIN_LINE_PX`) is read again once it shows as much bigger as its
  lines need.

A simulated frame also says where the map's plates show in it
(:attr:`~signnav.world.camera.CameraFrame.plate_views`, from their geometry): such a
frame is looked at only when some plate in it could be read newly (it came into view,
or it was read unsurely and is nearer or squarer now, or read too small and is bigger
now; and it shows at least :data:`MIN_VIEW_PX` tall, within :data:`MAX_ANGLE_DEG`),
and a candidate on no plate is not read. What the reader knows of a plate is what it
knows of the key its candidates were read under, so these checks leave out only frames
it would have found nothing worth reading in, but for a plate read surely under one key
that shows under another (a wide sign whose candidate's middle falls on another cell).
The reading itself always comes from the pixels; a real camera's frames are all looked at.

The crops of every candidate to read in a step go to the OCR engine as one batch. Each
plate's lines become one text (:func:`plate_text`), interpreted as a room id or a sign
(:func:`interpret`); a room id read on a wall is attached to the door beside it, and a
sign to the free cell in front of it. What comes out is a list of :class:`Reading`,
each with its confidence; the agent's memory fuses them over frames.
"""

from __future__ import annotations

import itertools
import math
import re
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from signnav.perception.candidates import Candidate, depth_at, find_candidates, isolate
from signnav.perception.engines import OcrEngine, TextLine
from signnav.perception.glyphs import GLYPH_TOKENS, find_glyphs, mask_glyphs, merge_glyphs
from signnav.text.rooms import DASHES, ID_PATTERN
from signnav.text.signs import direction_words, parse_sign
from signnav.world.camera import CameraFrame, PlateView
from signnav.world.cells import DELTAS, Action, Cell, CellKind, opposite
from signnav.world.plates import face_along

__all__ = [
    "ANGLE_BAND_DEG",
    "CONFIDENT",
    "DISTANCE_BAND_M",
    "MAX_ANGLE_DEG",
    "MIN_HEIGHT_PX",
    "Placement",
    "PlateReader",
    "ReaderStats",
    "Reading",
    "interpret",
    "place",
    "plate_text",
    "restore_spaces",
]

#: A candidate shorter than this (full-resolution pixels, plate and all) is not read:
#: its capitals would be under about 7 pixels, below what the recognisers read.
MIN_HEIGHT_PX = 16.0
#: A line of text shorter than this (full-resolution pixels) is too small to trust; a
#: plate with such a line is read again from nearer.
MIN_LINE_PX = 9.0
#: Plates seen more obliquely than this (degrees from square) are not read.
MAX_ANGLE_DEG = 60.0
#: A plate is read again only from a whole band nearer or squarer than before.
DISTANCE_BAND_M = 1.0
ANGLE_BAND_DEG = 15.0
#: A reading this sure is not improved on.
CONFIDENT = 0.9
#: The most of its plate's height a line of text takes (the detector's lines were at
#: most 0.61 of it over 125 reads in five episodes of three buildings: a plate's margins
#: are drawn in proportion to its text).
LINE_OF_PLATE = 0.75
#: A plate that shows shorter than this (full-resolution pixels, the whole plate at its
#: nearest column) shows no line :data:`MIN_LINE_PX` tall, so a read of it could only
#: be too small to trust: a simulated frame that shows no plate bigger is not looked at.
MIN_VIEW_PX = MIN_LINE_PX / LINE_OF_PLATE
#: Degrees a view's angle may be under a candidate's on it (the candidate's face is
#: snapped to the grid line nearer along the ray).
SNAP_DEG = 1.0
#: Readings less sure than this are dropped (the engines' own floor is 0.5).
MIN_CONFIDENCE = 0.5


#: Grid lines this close to each other along a ray (cells) are told apart by which is
#: seen more squarely.
SNAP_CELLS = 0.1


@dataclass(frozen=True, slots=True)
class Placement:
    """Where a candidate hangs: the occupied ``cell``, the ``face`` (the direction it
    looks), the position ``u`` (0-1, left to right) on it, the distance (metres along the
    ray) and the angle from square (degrees)."""

    cell: Cell
    face: int
    u: float
    distance_m: float
    angle_deg: float


def place(frame: CameraFrame, column: float, depth_m: float) -> Placement | None:
    """The placement of what full-resolution ``column`` of ``frame`` shows at ``depth_m``
    (metres along the optical axis); ``None`` for no finite depth.

    The point seen lies on a face, so on a grid line: it is snapped to the grid line
    nearest to it along the ray (a depth a few centimetres off, as a depth camera's is,
    still names the right face; near a corner, where both lines are within
    :data:`SNAP_CELLS`, to the one seen more squarely), and the cell is the one on the
    ray's far side of that line."""
    if not math.isfinite(depth_m) or depth_m <= 0:
        return None
    dx, dy = frame.ray(column)
    t = depth_m / frame.cell_m
    px, py = frame.x + t * dx, frame.y + t * dy
    norm = math.hypot(dx, dy)
    ux, uy = dx / norm, dy / norm
    gx, gy = round(px), round(py)
    # How far along the ray each of the two grid lines is from the depth's point (cells);
    # near a corner both are, and the face seen more squarely is the one.
    off_x = abs(px - gx) / max(abs(ux), 1e-9)
    off_y = abs(py - gy) / max(abs(uy), 1e-9)
    near = min(off_x, off_y) + SNAP_CELLS
    vertical = off_x <= near and (off_y > near or abs(ux) >= abs(uy))
    if vertical:  # on a vertical grid line: a left or right face
        cx, cy = (gx if ux > 0 else gx - 1), math.floor(py)
        face = Action.LEFT if ux > 0 else Action.RIGHT
        px = float(gx)
    else:
        cx, cy = math.floor(px), (gy if uy > 0 else gy - 1)
        face = Action.UP if uy > 0 else Action.DOWN
        py = float(gy)
    nr, nc = (int(v) for v in DELTAS[face])
    cos = abs(ux * nc + uy * nr)
    fx, fy = px - cx, py - cy
    u = {Action.LEFT: fy, Action.RIGHT: 1 - fy, Action.UP: 1 - fx, Action.DOWN: fx}[face]
    return Placement(cell=(cy, cx), face=int(face), u=float(min(max(u, 0.0), 1.0)),
                     distance_m=t * norm * frame.cell_m,
                     angle_deg=math.degrees(math.acos(min(1.0, cos))))


# -- text -------------------------------------------------------------------------------
_ROOM_WORD = r"(?:room|rm\.?|office|suite|no\.?)"
_ROOM_PLATE = re.compile(r"^(?:" + _ROOM_WORD + r"\s*[#:.]?\s*)?(" + ID_PATTERN + r")$",
                         re.IGNORECASE)
_LOOSE_ID = re.compile(
    r"^(?:" + _ROOM_WORD + r"\s*[#:.]?\s+)?([A-Za-z0-9]{1,3}-?[A-Za-z0-9]{1,6})$", re.IGNORECASE)
#: Letters OCR reads for digits, repaired between digits of an id ("6O7" is 607).
_DIGIT_LOOKALIKES = str.maketrans({"O": "0", "o": "0", "D": "0", "I": "1", "l": "1",
                                   "i": "1", "|": "1", "S": "5", "s": "5", "B": "8",
                                   "Z": "2", "z": "2"})


def _repair_id(token: str) -> str:
    """Look-alike letters between digits of ``token`` read as the digits they resemble."""
    chars = list(token)
    for i, ch in enumerate(chars):
        if ch.isdigit():
            continue
        left = any(c.isdigit() for c in chars[:i])
        right = any(c.isdigit() for c in chars[i + 1:])
        if left and right:
            chars[i] = ch.translate(_DIGIT_LOOKALIKES)
    return "".join(chars)


#: Words a sign's reader knows: the sign grammar's direction words, and the words
#: signs join them and their rooms with (what OCR runs into them when it loses spaces).
_SIGN_WORDS = direction_words() | frozenset(
    ["to", "the", "room", "rooms", "and", "through", "thru", "your", "turn", "go", "keep",
       "on", "of", "for", "floor", "level", "wing", "exit", "stairs", "lift", "lifts",
       "elevator", "elevators", "with", "start", "starts", "starting", "that"])
_LONGEST_WORD = max(len(w) for w in _SIGN_WORDS)
#: Digits OCR reads for letters inside a lower-case word ("Ro0ms" is "Rooms"; an id's
#: letters are capitals).
_LETTER_LOOKALIKES = str.maketrans({"0": "o", "1": "l", "5": "s"})
_DIGIT_IN_WORD = re.compile(r"(?<=[a-z])[015]+(?=[a-z])")
#: A word in capitals with digits read for some of its letters, and what follows it.
_CAPITALS = re.compile(r"(?<![A-Za-z0-9])([A-Z][A-Z015]*[A-Z015])")
_CAPITAL_LOOKALIKES = (str.maketrans("015", "OIS"), str.maketrans("015", "OLS"))


def _respell_capitals(text: str) -> str:
    """Words in capitals with digits read for letters, put right where the letters make
    a word a sign or a plate uses ("R00M103" is "ROOM103"); anything else, an id such
    as "B10C" among it, is left as read."""
    def fix(m: re.Match[str]) -> str:
        token = m.group(1)
        for end in range(len(token), 1, -1):
            head = token[:end]
            if not any(ch.isdigit() for ch in head):
                continue
            for table in _CAPITAL_LOOKALIKES:
                word = head.translate(table)
                if word.lower() in _SIGN_WORDS or word.lower() in _ROOM_WORDS:
                    return word + token[end:]
        return token
    return _CAPITALS.sub(fix, text)
#: A word of two or more letters run into a number, or a number into such a word.
_WORD_NUMBER = re.compile(r"(?<=[A-Za-z]{2})(?=\d)|(?<=\d)(?=[A-Za-z]{2})"
                          r"|(?<=(?<![A-Za-z])v)(?=\d)")  # and the arrow "v" run into one
_LETTERS = re.compile(r"[A-Za-z]+")


def _split_words(run: str) -> str:
    """``run`` (letters) as the sign words it is made of, spaced ("totheleft" is
    "to the left"); unchanged unless it is wholly made of them."""
    low = run.lower()
    if low in _SIGN_WORDS:
        return run
    n = len(low)
    best: list[list[int] | None] = [None] * (n + 1)  # fewest words ending at i
    best[0] = []
    for i in range(1, n + 1):
        for j in range(max(0, i - _LONGEST_WORD), i):
            prev = best[j]
            if prev is not None and low[j:i] in _SIGN_WORDS and (
                    best[i] is None or len(prev) + 1 < len(best[i] or [])):
                best[i] = [*prev, i]
    cuts = best[n]
    if not cuts:
        return run
    starts = [0, *cuts[:-1]]
    return " ".join(run[a:b] for a, b in zip(starts, cuts, strict=True))


def restore_spaces(text: str) -> str:
    """Sign text with the spaces OCR lost put back, as far as the sign's words tell:
    digits read inside a word are the letters they look like ("Ro0ms", "R00MS"),
    a word of two or more letters and a number run together are parted ("Rooms220",
    "615to"; an id's single letter, as in "600A" or "B12", stays; the arrow "v" is
    parted from one: "v605"), and a run of letters
    wholly made of sign words is split into them ("totheleft", "theright")."""
    out = _respell_capitals(
        _DIGIT_IN_WORD.sub(lambda m: m.group(0).translate(_LETTER_LOOKALIKES), text))
    out = _WORD_NUMBER.sub(" ", out)
    return _LETTERS.sub(lambda m: _split_words(m.group(0)), out)


#: A word before a number: a room word with letters lost ("Ro 607", "Rom607")?
_WORD_BEFORE = re.compile(r"^([A-Za-z]{2,6})\s*[#:.]?\s*(?=[A-Za-z]?\d)")
_ROOM_WORDS = ("room", "office", "suite")
_NUMBER_PAIR = re.compile(r"^(\d+)-(\d+)$")


def _lost_room_word(word: str) -> bool:
    """Whether ``word`` is a room word with letters lost or one letter misread: its
    first letter, then the rest in order ("ro", "rom", "rm" of "room"), or all its
    letters with one read as another ("Roon", the "m" read as "n"; "loom")."""
    low = word.lower()
    for full in _ROOM_WORDS:
        if len(low) == len(full) and sum(a != b for a, b in zip(low, full,
                                                               strict=True)) == 1:
            return True
        if low[0] == full[0] and len(low) < len(full):
            it = iter(full[1:])
            if all(ch in it for ch in low[1:]):
                return True
    return False


def _room_of(clean: str) -> str | None:
    m = _ROOM_PLATE.match(clean)
    if m is None:
        loose = _LOOSE_ID.match(clean)
        if loose is not None:
            m = _ROOM_PLATE.match(_repair_id(loose.group(1)))
    if m is None or not any(ch.isdigit() for ch in m.group(1)):
        return None
    pair = _NUMBER_PAIR.match(m.group(1))
    if pair is not None and not (len(pair.group(1)) < len(pair.group(2))
                                 and len(pair.group(2)) >= 3):
        return None  # "805-818" is a range (of a sign whose arrow was lost), as signs read
    return m.group(1).upper()


def interpret(text: str) -> tuple[str | None, str | None]:
    """(room id, sign) of a plate's text: a door plate names one room ("607",
    "Room 607", "Rom 607" with the room word's letters lost, "Roon 607" or "loom 607"
    with one misread; "805-818" is a range, as
    signs read it, not a room); anything longer with a number in it is a sign, its lost
    spaces restored (:func:`restore_spaces`); the rest is nothing."""
    clean = " ".join(text.translate(DASHES).split())
    if not clean:
        return None, None
    clean = _respell_capitals(
        _DIGIT_IN_WORD.sub(lambda m: m.group(0).translate(_LETTER_LOOKALIKES), clean))
    word = _WORD_BEFORE.match(clean)
    room = None
    if word is not None and _lost_room_word(word.group(1)):
        room = _room_of(clean[word.end():])
    room = room or _room_of(clean)
    if room is not None:
        return room, None
    if len(clean) >= 6 and any(ch.isdigit() for ch in clean):
        return None, restore_spaces(clean)
    return None, None


_CLAUSE_END = re.compile(r"[;.|]$")
_CLAUSE_START = re.compile(r"^(?:[A-Z]|<|←|→|↑|↓|\^)")


#: Two pieces of one line further apart than this (in line heights) are two fields of
#: a sign ("601-610 -> | <- 620-630" with its bar lost), not two words of one.
FIELD_GAP = 0.6


def _rows(lines: Sequence[TextLine]) -> list[list[TextLine]]:
    """``lines`` grouped into rows, top to bottom, each left to right. A piece joins a
    row beside it (sharing no column with the row's pieces) whose nearest piece it
    overlaps in height by a third of the shorter; lines of a sign one above the other
    share columns, so they stay apart even seen obliquely, where perspective slants
    them and their boxes grow taller and overlap."""
    rows: list[list[TextLine]] = []

    def joins(row: list[TextLine], line: TextLine) -> bool:
        a = line.box
        if any(min(a[2], t.box[2]) > max(a[0], t.box[0]) for t in row):
            return False
        near = min(row, key=lambda t: min(abs(t.box[0] - a[2]), abs(a[0] - t.box[2])))
        b = near.box
        overlap = min(a[3], b[3]) - max(a[1], b[1])
        return overlap > min(a[3] - a[1], b[3] - b[1]) / 3

    for line in sorted(lines, key=lambda t: (t.box[1] + t.box[3], t.box[0])):
        for row in rows:
            if joins(row, line):
                row.append(line)
                break
        else:
            rows.append([line])
    rows.sort(key=lambda row: float(np.mean([t.box[1] + t.box[3] for t in row])))
    return [sorted(row, key=lambda t: t.box[0]) for row in rows]


def plate_text(lines: Sequence[TextLine]) -> tuple[str, float]:
    """The lines of one plate as one text, and its confidence (the length-weighted mean
    of the lines'). Pieces of one row far apart (:data:`FIELD_GAP`) are separate fields
    (an arrow or a bar found by its shape is no field: its box is the glyph's ink, narrower
    than its place in the line),
    and a row that starts with a capital or an arrow, after one that does not end a
    clause, starts a new clause: both breaks become "; " (a lost bar or semicolon comes
    back)."""
    if not lines:
        return "", 0.0
    ordered: list[TextLine] = []
    text = ""
    for row in _rows(lines):
        row_text = row[0].text
        for prev, piece in itertools.pairwise(row):
            height = max(1, min(prev.box[3] - prev.box[1], piece.box[3] - piece.box[1]))
            far = piece.box[0] - prev.box[2] > FIELD_GAP * height and not (
                prev.text in GLYPH_TOKENS or piece.text in GLYPH_TOKENS)
            row_text += ("; " if far and not _CLAUSE_END.search(prev.text) else " ") + piece.text
        if not text:
            text = row_text
        elif _CLAUSE_END.search(text) or not _CLAUSE_START.match(row_text):
            text += " " + row_text
        else:
            text += "; " + row_text
        ordered.extend(row)
    weights = np.array([max(1, len(t.text)) for t in ordered], dtype=np.float64)
    conf = float(np.dot(weights, [t.confidence for t in ordered]) / weights.sum())
    return text, conf


# -- readings ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class Reading:
    """Text read off one plate in one frame, placed in the grid."""

    cell: Cell  # where the memory keeps it: a door, a wall, or the free cell of a sign
    room: str | None
    sign: str | None
    confidence: float
    text: str  # as read
    hung_on: Cell  # the occupied cell the plate was seen on
    face: int
    distance_m: float
    angle_deg: float
    camera: int
    box: tuple[int, int, int, int]  # in the camera's full-resolution frame

    def as_label(self) -> dict[str, object]:
        """The observation item the agent's memory folds in."""
        return {"cell": np.array(self.cell, dtype=np.int64), "room": self.room or "",
                "sign": self.sign or "", "confidence": self.confidence}


@dataclass(slots=True)
class ReaderStats:
    """Counters and timings of a reader (seconds)."""

    frames: int = 0
    idle_frames: int = 0  # frames in which no plate could be read newly: not looked at
    candidates: int = 0
    reads: int = 0  # crops sent to the engine
    skipped: int = 0  # candidates not readable (small, oblique) or read as well before
    off_plate: int = 0  # candidates of simulated frames that show no plate: not read
    readings: int = 0  # reads that gave a room id or a sign
    find_s: float = 0.0
    render_s: float = 0.0
    glyph_s: float = 0.0
    ocr_s: float = 0.0
    skipped_frames: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, float | int]:
        return {"frames": self.frames, "idle_frames": self.idle_frames,
                "candidates": self.candidates, "reads": self.reads,
                "skipped": self.skipped, "off_plate": self.off_plate,
                "readings": self.readings,
                "find_s": round(self.find_s, 4), "render_s": round(self.render_s, 4),
                "glyph_s": round(self.glyph_s, 4), "ocr_s": round(self.ocr_s, 4)}


#: Candidates on one face are told apart by the height they hang at, in bands this tall
#: (metres): a door plate at 1.5 m and the corner of the door's frame at 2.1 m are two.
HEIGHT_BAND_M = 0.3
_Key = tuple[Cell, int, int]


def _key(where: Placement, cand: Candidate) -> _Key:
    """What one plate is known by: its face, and the band of height it hangs in."""
    return where.cell, where.face, round(cand.z_m / HEIGHT_BAND_M)


def _band(at: Placement | PlateView) -> tuple[int, int]:
    """The (distance, angle) band a plate is seen from, as :data:`DISTANCE_BAND_M` and
    :data:`ANGLE_BAND_DEG` count them: a reading's placement, or a frame's view of it."""
    return (int(at.distance_m // DISTANCE_BAND_M), int(at.angle_deg // ANGLE_BAND_DEG))


def frame_problem(frame: CameraFrame) -> str:
    """Why a frame cannot be read ("" when it can): empty, black, or all glare."""
    img = frame.preview
    if img.ndim != 3 or img.size == 0 or frame.width < 8 or frame.height < 8:
        return "empty frame"
    mean = float(img.mean())
    if mean < 6:
        return "black frame"
    if mean > 248:
        return "frame all glare"
    return ""


class PlateReader:
    """Reads the plates a step's frames show (see the module docstring).

    Args:
        engine: The OCR engine.
    """

    def __init__(self, engine: OcrEngine) -> None:
        self.engine = engine
        self.stats = ReaderStats()
        self._best: dict[_Key, tuple[tuple[int, int], float]] = {}
        #: Room ids read on a cell whose door is not seen yet (:func:`_attach`), placed
        #: again once the cells beside the plate are seen.
        self._pending: list[tuple[Placement, Reading]] = []
        #: Plates read too small to trust: the height (px) a candidate must show next.
        self._small: dict[_Key, float] = {}
        #: Simulated frames only: the keys of the candidates each plate showed as, and
        #: the height its view must reach where one was read too small.
        self._plate_keys: dict[int, list[_Key]] = {}
        self._view_need: dict[tuple[int, _Key], float] = {}
        #: The room id first read on each door's leaf (a door has one plate).
        self._leaves: dict[Cell, str] = {}

    def reset(self) -> None:
        """Forget what was read (a new episode)."""
        self._best = {}
        self._pending = []
        self._small = {}
        self._plate_keys = {}
        self._view_need = {}
        self._leaves = {}
        self.stats = ReaderStats()

    def _settle(self, kinds: NDArray[np.int8]) -> list[Reading]:
        """The held room ids whose door the seen ``kinds`` now tell, placed there (one
        on a wall with no door beside it stays where it is)."""
        out: list[Reading] = []
        held: list[tuple[Placement, Reading]] = []
        for where, reading in self._pending:
            cell = _attach(where, True, kinds, reading.room, self._leaves)
            if cell is None:
                held.append((where, reading))
            elif cell != reading.cell:
                out.append(replace(reading, cell=cell))
        self._pending = held
        return out

    def read(self, frames: Sequence[CameraFrame], kinds: NDArray[np.int8]) -> list[Reading]:
        """The readings of one step's ``frames``; ``kinds`` is the agent's seen cell kinds
        (-1 unknown), used to attach a room id read on a wall to its door."""
        todo: list[tuple[CameraFrame, Candidate, Placement]] = []
        placed: list[tuple[tuple[PlateView, ...], Candidate, Placement]] = []
        keys: set[_Key] = set()
        settled = self._settle(kinds) if self._pending else []
        for frame in frames:
            self.stats.frames += 1
            views = frame.plate_views
            if views is not None and not any(self._could_read(v) for v in views):
                self.stats.idle_frames += 1  # nothing in it could be read newly
                continue
            problem = frame_problem(frame)
            if problem:
                self.stats.skipped_frames.append(f"camera {frame.camera}: {problem}")
                continue
            t0 = time.perf_counter()
            # Largest first: a plate's own blob, not a fragment of its edge, reads it.
            found = sorted(find_candidates(frame), key=lambda k: -(k.box[2] - k.box[0])
                           * (k.box[3] - k.box[1]))
            self.stats.find_s += time.perf_counter() - t0
            self.stats.candidates += len(found)
            for cand in found:
                col = min(len(frame.depth) - 1, max(0, int(cand.column * frame.scale)))
                # The ray through the middle of the preview column whose depth is used.
                where = place(frame, (col + 0.5) / frame.scale, depth_at(frame, cand, col))
                if where is not None and views:
                    placed.append((views, cand, where))
                if where is None or not self._worth(where, cand) or \
                        _key(where, cand) in keys:
                    self.stats.skipped += 1
                    continue
                if views is not None and not any(_overlap(v.box, cand.box) for v in views):
                    self.stats.off_plate += 1  # shows no plate: nothing to read in it
                    continue
                keys.add(_key(where, cand))
                todo.append((frame, cand, where))
        if not todo:
            self._attribute(placed, {})
            self.stats.readings += len(settled)
            return settled
        t0 = time.perf_counter()
        crops = [isolate(frame, cand, frame.crop(cand.box)) for frame, cand, _ in todo]
        t1 = time.perf_counter()
        results = self.engine.read(crops)
        t2 = time.perf_counter()
        # Arrows found by their shape (the recogniser misreads them): the crops that show
        # any are read again with them painted out, and that reading is taken where it
        # gives more of a sign's clauses a direction (bars alone carry none). A plate read
        # plainly as a room stays one, so its crop is not searched for arrows at all.
        found_glyphs = {i: find_glyphs(crops[i]) for i, lines in enumerate(results)
                        if interpret(plate_text(lines)[0])[0] is None}
        arrows = [i for i, g in found_glyphs.items() if any(x.kind != "bar" for x in g)]
        t3 = time.perf_counter()
        masked = self.engine.read([mask_glyphs(crops[i], found_glyphs[i]) for i in arrows]) \
            if arrows else []
        for i, lines in zip(arrows, masked, strict=True):
            with_glyphs = merge_glyphs(lines, found_glyphs[i])
            if _directed(with_glyphs) > _directed(results[i]):
                results[i] = with_glyphs
        t4 = time.perf_counter()
        self.stats.render_s += t1 - t0
        self.stats.glyph_s += t3 - t2
        self.stats.ocr_s += (t2 - t1) + (t4 - t3)
        self.stats.reads += len(crops)
        readings: list[Reading] = list(settled)
        held: list[tuple[Placement, Reading]] = []
        grow: dict[_Key, float] = {}
        step: list[tuple[Placement, Reading]] = []
        for (frame, cand, where), lines in zip(todo, results, strict=True):
            key = _key(where, cand)
            small = [line.box[3] - line.box[1] for line in lines
                     if line.text not in GLYPH_TOKENS]
            if small and min(small) < MIN_LINE_PX:
                # Too small to trust: read again once it shows big enough, from nearer.
                grow[key] = MIN_LINE_PX / max(1, min(small))
                self._small[key] = cand.height_px * grow[key]
                continue
            self._small.pop(key, None)
            lines, beside = _plates_beside(lines)
            text, conf = plate_text(lines)
            room, sign = interpret(text)
            old = self._best.get(key)
            if (room is None and sign is None) or conf < MIN_CONFIDENCE:
                self._best[key] = (_band(where), old[1] if old else 0.0)
                continue
            self._best[key] = (_band(where), max(conf, old[1] if old else 0.0))
            plates = _door_plates(frame, cand, lines) if sign is not None else []
            found_plates: list[tuple[Placement, str | None, float, str]] = \
                list(plates) or [(where, room, conf, text)]
            found_plates += _placed_lines(frame, cand, beside)
            for w, r, c, t in found_plates:  # (the plates of doors side by side, read
                # in one crop, are one reading each)
                step.append((w, Reading(cell=w.cell, room=r, sign=None if plates else sign,
                                        confidence=c, text=t, hung_on=w.cell, face=w.face,
                                        distance_m=w.distance_m, angle_deg=w.angle_deg,
                                        camera=frame.camera, box=cand.box)))
        # The ids read on door leaves first: a plate on the wall beside goes to a door
        # whose leaf has none of its own (:func:`_attach`).
        rows, cols = kinds.shape
        for w, reading in step:
            (r0, c0), room = w.cell, reading.room
            if room is not None and 0 <= r0 < rows and 0 <= c0 < cols \
                    and kinds[r0, c0] == CellKind.DOOR:
                self._leaves.setdefault(w.cell, room)
        for w, reading in step:
            cell = _attach(w, reading.room is not None, kinds, reading.room, self._leaves)
            if cell is None:  # on its wall for now, and at its door once that is seen
                held.append((w, reading))
            readings.append(replace(reading, cell=cell or w.cell))
        self._pending.extend(held)
        self._attribute(placed, grow)
        self.stats.readings += len(readings)
        return readings

    def _worth(self, where: Placement, cand: Candidate) -> bool:
        """Whether the candidate could be read and has not been read as well already."""
        if cand.cut or cand.height_px < MIN_HEIGHT_PX or where.angle_deg > MAX_ANGLE_DEG:
            return False
        key = _key(where, cand)
        if cand.height_px < self._small.get(key, 0.0):
            return False
        old = self._best.get(key)
        if old is None:
            return True
        return _improves(old, _band(where))

    # -- when a frame is worth reading at all (simulated frames) -------------------------
    def _could_read(self, view: PlateView) -> bool:
        """Whether the plate ``view`` shows could be read newly in its frame: big and
        square enough, and not yet read as well (by the readings of the candidates it
        showed as before, :meth:`_attribute`). Its view is at least as near, square and
        big as any candidate on it, so a frame whose views all say no holds no
        candidate of theirs worth reading (:meth:`_worth`)."""
        if view.height_px < MIN_VIEW_PX or view.angle_deg > MAX_ANGLE_DEG + SNAP_DEG:
            return False
        keys = self._plate_keys.get(view.plate)
        if not keys:
            return True  # never read: it came into view
        band = _band(view)
        for key in keys:
            entry = self._best.get(key)
            if key in self._small:
                if view.height_px >= self._view_need.get((view.plate, key), 0.0):
                    return True  # grown enough for its lines to be trusted
            elif entry is None or (entry[1] < CONFIDENT and (
                    band[0] < entry[0][0] or band[1] < entry[0][1])):
                return True  # unsure, and nearer or squarer now (the reader decides)
        return False

    def _attribute(self, placed: Sequence[tuple[Sequence[PlateView], Candidate, Placement]],
                   grow: dict[_Key, float]) -> None:
        """The plate a candidate with a reading record showed takes its key (the reading
        of it, or that it was read too small to trust: ``grow``, the factor it has to
        grow by): the plate whose columns its middle column is in, the column the
        reader places it by, so what the reader knows of a key is what the gate knows
        of that plate."""
        for views, cand, where in placed:
            key = _key(where, cand)
            if key not in self._best and key not in self._small:
                continue
            _, y0, _, y1 = cand.box
            for v in views:
                if v.box[0] <= cand.column < v.box[2] and v.box[1] < y1 and y0 < v.box[3]:
                    known = self._plate_keys.setdefault(v.plate, [])
                    if key not in known:
                        known.append(key)
                    if key in grow:
                        self._view_need[(v.plate, key)] = v.height_px * grow[key]


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _improves(old: tuple[tuple[int, int], float], band: tuple[int, int]) -> bool:
    """Whether a plate read before (``old``: its band, its best confidence) is worth
    reading again from ``band``: it was never read confidently, and ``band`` is a whole
    band nearer or squarer, and no farther or more oblique."""
    (dist, ang), conf = old
    new_dist, new_ang = band
    if conf >= CONFIDENT:
        return False
    return (new_dist < dist and new_ang <= ang) or (new_ang < ang and new_dist <= dist)


def _directed(lines: Sequence[TextLine]) -> int:
    """How many clauses of a sign the text of ``lines`` gives a direction (0 for a room
    plate or no text)."""
    _, sign = interpret(plate_text(lines)[0])
    return sum(1 for clause in parse_sign(sign) if clause.direction) if sign else 0


#: Lines of one plate are set in one size: a line this many times taller or shorter
#: than the rest is set on another plate.
SIZE_APART = 1.3


_LEAD = re.compile(r"^([A-Z]+)(?=\d)")


def _strict_room(text: str) -> str | None:
    """The room a line names as it stands: an id, or a room word and an id (no room
    word with letters lost: "Roo1" is the start of a sign's "Rooms 1, 2" cut off, not
    room ROO1 nor room 1)."""
    room = _room_of(" ".join(text.translate(DASHES).split()))
    lead = _LEAD.match(room or "")
    if lead and len(lead.group(1)) >= 2 and any(lead.group(1).lower() in w
                                                 for w in _ROOM_WORDS):
        return None
    return room


def _plates_beside(lines: Sequence[TextLine]) -> tuple[list[TextLine], list[TextLine]]:
    """(the lines of the plate a crop shows, those of a room plate beside it): a line
    that names a room (:func:`_strict_room`), set in another size than the rest
    (:data:`SIZE_APART`) and wholly to their left or right, is a door's plate hung
    beside a sign and taken in with it (a sign on the wall next to a door), read on
    its own; the rest are the sign."""
    rooms = [t for t in lines if t.confidence >= MIN_CONFIDENCE and t.text not in GLYPH_TOKENS
             and _strict_room(t.text) is not None]
    rest = [t for t in lines if t not in rooms]
    sized = [t.box[3] - t.box[1] for t in rest if t.text not in GLYPH_TOKENS]
    if not rooms or not sized:
        return list(lines), []
    size = float(np.median(sized))
    x0, x1 = min(t.box[0] for t in rest), max(t.box[2] for t in rest)
    beside = [t for t in rooms if (t.box[2] <= x0 or t.box[0] >= x1) and not (
        size / SIZE_APART <= t.box[3] - t.box[1] <= size * SIZE_APART)]
    return [t for t in lines if t not in beside], beside


def _placed_lines(frame: CameraFrame, cand: Candidate, lines: Sequence[TextLine]
                  ) -> list[tuple[Placement, str, float, str]]:
    """Each of ``lines`` (of ``cand``'s crop) a room plate of its own, placed by the
    column of its middle: (placement, room, confidence, text)."""
    x0 = max(0, cand.box[0])
    out = []
    for line in lines:
        room = _strict_room(line.text)
        if room is None or line.confidence < MIN_CONFIDENCE:
            continue
        column = x0 + (line.box[0] + line.box[2]) / 2
        col = min(len(frame.depth) - 1, max(0, int(column * frame.scale)))
        where = place(frame, (col + 0.5) / frame.scale, depth_at(frame, cand, col))
        if where is not None:
            out.append((where, room, line.confidence, line.text))
    return out


def _door_plates(frame: CameraFrame, cand: Candidate, lines: Sequence[TextLine]
                 ) -> list[tuple[Placement, str, float, str]]:
    """The room plates of doors side by side that one candidate took in together
    ("ROOM 7" and "ROOM 8" of two neighbouring doors read as "ROOM 7; ROOM 8"): when
    the text points nowhere (no clause of a sign) and some of its lines each name one
    room, each of those is a reading of its own, placed by the column of its line.
    (placement, room, confidence, text) for each; empty when the text is a sign."""
    text = plate_text(lines)[0]
    if parse_sign(restore_spaces(text)):
        return []
    return _placed_lines(frame, cand, lines)


def _attach(where: Placement, is_room: bool, kinds: NDArray[np.int8],
            room: str | None = None, leaves: Mapping[Cell, str] | None = None) -> Cell | None:
    """The cell a reading belongs to: a room id on a door stays there, one on a wall
    goes to the door beside it on the same face (the nearer side first); a sign goes
    to the free cell in front of its face. ``None`` for a room id whose cell, or a cell
    beside it on the face, is not seen yet (read from afar, beyond what the lidar has
    seen): the door it names may be either, so the reader keeps it on the cell it hangs
    on for now and places it again at its door once that is seen (the policies head
    for a seen goal but no longer for a cell found not to be the goal's). A room id
    seen on the face of a free cell hangs in the open (a flag plate projecting from the
    wall at a door's jamb, square to the corridor): its door is beside the line it hangs
    on, at the end of it nearer the plate, on either side of the line.

    A door has one plate: where ``leaves`` (the room ids read on door leaves so far)
    has another id on the leaf of the door on one side of a wall plate, and there is a
    door on the other side, the plate is that other door's (a plate on a wall between
    two doors, as wide as the wall, tells its side by little else)."""
    r, c = where.cell
    dr, dc = (int(v) for v in DELTAS[where.face])
    rows, cols = kinds.shape
    if not is_room:
        front = (r + dr, c + dc)
        return front if 0 <= front[0] < rows and 0 <= front[1] < cols else where.cell
    if 0 <= r < rows and 0 <= c < cols and kinds[r, c] == CellKind.DOOR:
        return where.cell
    along = face_along(where.face)
    sides = [opposite(along), along] if where.u < 0.5 else [along, opposite(along)]
    unseen = 0 <= r < rows and 0 <= c < cols and kinds[r, c] < 0
    if 0 <= r < rows and 0 <= c < cols and kinds[r, c] == CellKind.FREE:
        for cell in ((r, c), (r + dr, c + dc)):  # the line's two sides, at its near end
            sr, sc = cell[0] + int(DELTAS[sides[0], 0]), cell[1] + int(DELTAS[sides[0], 1])
            if 0 <= sr < rows and 0 <= sc < cols:
                if kinds[sr, sc] == CellKind.DOOR:
                    return (sr, sc)
                unseen = unseen or kinds[sr, sc] < 0
        return None if unseen else where.cell
    doors = []
    for side in sides:
        sr, sc = r + int(DELTAS[side, 0]), c + int(DELTAS[side, 1])
        if 0 <= sr < rows and 0 <= sc < cols:
            if kinds[sr, sc] == CellKind.DOOR:
                doors.append((sr, sc))
            elif not doors:
                unseen = unseen or kinds[sr, sc] < 0
    if doors and room is not None and leaves:
        free = [d for d in doors if leaves.get(d, room) == room]
        if free and free[0] != doors[0]:
            return free[0]  # the nearer door has a plate of its own, on its leaf
    if doors:
        return doors[0]
    return None if unseen else where.cell
