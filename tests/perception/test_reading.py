"""What makes plates read well: candidates, placement, lost spaces, fields, the renderer."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from signnav.perception.candidates import find_candidates, text_mask
from signnav.perception.engines import TextLine
from signnav.perception.reader import PlateReader, interpret, place, plate_text, restore_spaces
from signnav.text.signs import parse_sign
from signnav.world.camera import CameraRig, _mips, _sample_plate
from signnav.world.cells import Action, CellKind
from signnav.world.grid import GridMap, Label
from signnav.world.plates import building_style, mount_plates

DOOR = (2, 20)


def _wall(room: str | None = None, sign: str | None = None) -> GridMap:
    """A straight corridor wall (row 2) with doors; the labelled one at :data:`DOOR`."""
    kinds = np.full((30, 41), CellKind.WALL, dtype=np.int8)
    kinds[0:2, :] = CellKind.FREE
    kinds[0:2, 12] = kinds[0:2, 28] = CellKind.WALL  # rooms above, the corridor below
    kinds[3:, :] = CellKind.FREE
    for c in (5, 20, 35):
        kinds[2, c] = CellKind.DOOR
    labels = {}
    if room:
        labels[DOOR] = Label(room=room)
    if sign:
        kinds[2, 19:23] = CellKind.WALL
        labels[(3, 20)] = Label(sign=sign)
    return GridMap(name="test-wall", kinds=kinds, labels=labels)


def _rig(m: GridMap, font: str = "DejaVu Sans") -> CameraRig:
    style = dataclasses.replace(building_style(m.name), font=font, gloss=0.0)
    plates = [dataclasses.replace(p, style=style) for p in mount_plates(m)]
    return CameraRig(m, fov=90, range_cells=24, size=(1280, 720), cameras=1, plates=plates)


def _pose(rig: CameraRig, distance_m: float, angle_deg: float) -> tuple[float, float, float]:
    """Looking at the plate's centre from ``distance_m``, ``angle_deg`` off square."""
    plate = rig.plates[0]
    (r, c), _ = plate.face
    px, py = c + plate.u0 + plate.width_m / rig.cell_m / 2, r + 1.0
    d, a = distance_m / rig.cell_m, math.radians(angle_deg)
    x, y = px + d * math.sin(a), py + d * math.cos(a)
    return x, y, math.atan2(py - y, px - x)


@pytest.mark.parametrize(("distance", "angle"), [(1.0, 45.0), (4.0, 45.0), (4.0, 0.0)])
def test_a_plate_seen_near_or_far_square_or_oblique_is_a_candidate_where_it_hangs(
        distance: float, angle: float) -> None:
    m = _wall(room="607")
    rig = _rig(m)
    frame = rig.frame_at(*_pose(rig, distance, angle))
    found = find_candidates(frame)
    placed = []
    for cand in found:
        col = min(len(frame.depth) - 1, int(cand.column * frame.scale))
        where = place(frame, (col + 0.5) / frame.scale, float(frame.depth[col]))
        if where is not None and 1.3 < cand.z_m < 1.7:
            placed.append(where)
    assert placed, found  # the corridor's slanting wall edges did not swallow it
    hung_on = rig.plates[0].face[0]  # the door, or the wall beside it (the style's)
    assert all(w.cell == hung_on and w.face == Action.DOWN for w in placed)
    assert all(abs(w.angle_deg - angle) < 3 for w in placed)


def test_straight_edges_of_any_slant_are_not_text() -> None:
    yy, xx = np.mgrid[0:60, 0:80].astype(np.float64)
    for slope in (0.0, 0.6, 1.0, 3.0):  # a floor line, wall corners, a door edge
        side = np.clip((yy - 30 - slope * (xx - 40)) / math.hypot(1, slope) + 0.5, 0, 1)
        img = np.repeat((200 - 140 * side)[:, :, None], 3, axis=2).astype(np.uint8)
        assert not text_mask(img)[3:-3, 3:-3].any(), slope  # (the image's own edge aside)
    upright = np.full((60, 80, 3), 200, dtype=np.uint8)
    upright[:, 40:] = 30
    assert not text_mask(upright).any()
    strokes = np.full((60, 80, 3), 200, dtype=np.uint8)
    strokes[20:30, 10:40] = np.where((xx[20:30, 10:40] // 3) % 2 == 0, 20, 230)[:, :, None]
    strokes[24:26, 10:40] = 20  # strokes both ways: text-like
    assert text_mask(strokes).any()


def test_a_depth_a_little_off_still_names_the_face_and_a_corner_the_squarer_one() -> None:
    rig = _rig(_wall(room="607"))
    frame = rig.frame_at(20.5, 8.0, -math.pi / 2)  # looking up at the wall's face y = 3
    col = frame.width / 2
    for error in (-0.04, 0.0, 0.04):  # metres
        where = place(frame, col, 2.5 + error)
        assert where is not None and where.cell == (2, 20) and where.face == Action.DOWN
    frame = rig.frame_at(21.0, 8.0, -math.pi / 2)  # the ray meets the face at a corner
    where = place(frame, frame.width / 2, 2.5)
    assert where is not None and where.face == Action.DOWN and where.angle_deg < 1


@pytest.mark.parametrize(("read", "restored"), [
    ("Rooms 601-615to theright", "Rooms 601-615 to the right"),
    ("Rooms220-241totheleft", "Rooms 220-241 to the left"),
    ("Ro0ms318-329downwards", "Rooms 318-329 downwards"),
    ("v605, 609", "v 605, 609"),
    ("RO0MS 101-110 T0 THE LEFT", "ROOMS 101-110 TO THE LEFT"),
    ("Rooms 600A-600C left", "Rooms 600A-600C left"),  # an id's letter stays
    ("Northern Wing 601-610", "Northern Wing 601-610"),  # not wholly sign words: kept
])
def test_lost_spaces_come_back_from_the_signs_words(read: str, restored: str) -> None:
    assert restore_spaces(read) == restored


def test_a_sign_read_without_spaces_points_the_way_it_says() -> None:
    _, sign = interpret("Rooms220-241totheleft")
    assert sign is not None
    (clause,) = parse_sign(sign)
    assert clause.direction == "left" and clause.rooms[0].text == "220-241"


@pytest.mark.parametrize(("text", "room"), [
    ("Ro0m260", "260"), ("Rom218", "218"), ("Ro45-621", "45-621"), ("Ste 200", "200"),
    ("Roon 132", "132"), ("loom 124", "124"), ("Rcom 7", "7"),  # a letter misread
    ("Roan 12", None), ("Rooms 132", None),  # two misread; a word of signs
    ("R00M103", "103"), ("B10C", "B10C"),  # digits for letters of a word, not of an id
    ("N101", "N101"), ("45-621", "45-621"),
    ("805-818", None),  # a range whose arrow was lost, not a room
])
def test_room_words_with_letters_lost_and_ranges(text: str, room: str | None) -> None:
    assert interpret(text)[0] == room


def test_pieces_of_one_row_far_apart_are_fields_of_a_sign() -> None:
    h = 20
    lines = [TextLine((0, 0, 100, h), "^ 506-516", 0.9),
             TextLine((130, 1, 230, h + 1), "523-536 ->", 0.9),
             TextLine((0, 30, 100, 30 + h), "<- 543-554", 0.9)]
    text, _ = plate_text(lines)
    assert text == "^ 506-516; 523-536 ->; <- 543-554"
    clauses = {(c.rooms[0].text, c.direction) for c in parse_sign(text)}
    assert clauses == {("506-516", "up"), ("523-536", "right"), ("543-554", "left")}
    words = [TextLine((0, 0, 60, h), "Rooms", 0.9), TextLine((66, 0, 160, h), "601-615", 0.9)]
    assert plate_text(words)[0] == "Rooms 601-615"  # a word space is not a field break


def test_an_oblique_plate_is_blurred_across_not_down() -> None:
    stripes = np.zeros((64, 64, 3), dtype=np.uint8)
    stripes[::4] = stripes[1::4] = 255  # horizontal stripes, 4 texels a period
    mips = _mips(stripes)
    rows = np.arange(32)
    pv = ((rows + 0.5) / 32)[:, None] * np.ones((1, 8))
    pu = np.linspace(0.3, 0.7, 8)
    on = np.ones((32, 8), dtype=bool)
    d = np.full(8, 1.0)
    f = 200.0  # 2 texels a pixel down the plate, at 1 m
    square = _sample_plate(mips, pu, pv, on, d, np.full(8, 1.0), f, 1.0)
    oblique = _sample_plate(mips, pu, pv, on, d, np.full(8, 0.25), f, 1.0)
    # Down the plate the stripes are as clear seen at 75 degrees as square on.
    assert np.ptp(oblique[:, 0]) > 0.8 * np.ptp(square[:, 0]) > 100
    vertical = np.transpose(stripes, (1, 0, 2)).copy()
    across = _sample_plate(_mips(vertical), np.linspace(0.3, 0.7, 64), pv[:, :1] *
                           np.ones((1, 64)), np.ones((32, 64), dtype=bool), np.full(64, 1.0),
                           np.full(64, 0.25), f, 1.0)
    assert np.ptp(across[:, 0]) < 60  # across it, stripes finer than the footprint merge


def test_the_corner_of_a_door_frame_does_not_keep_the_plate_below_it_from_being_read(
) -> None:
    class Lines:
        name = "fake"

        def __init__(self) -> None:
            self.crops: list[tuple[int, int]] = []

        def read(self, crops: list[np.ndarray]) -> list[list[TextLine]]:
            self.crops += [c.shape[:2] for c in crops]
            return [[] for _ in crops]

    from signnav.world.camera import ImageFrame

    m = _wall(room="1844")
    rig = _rig(m)
    frame = rig.frame_at(*_pose(rig, 4.0, 30.0))
    heights = sorted(c.z_m for c in find_candidates(frame) if c.column > 400)
    assert heights[0] < 1.7 < heights[-1]
    # A real camera's frame (the same pixels and depth, no plates known): both are read.
    photo = ImageFrame.of(frame.image, depth_m=np.repeat(frame.depth, 4), camera=0,
                          x=frame.x, y=frame.y, yaw=frame.yaw, fov=frame.fov,
                          cell_m=frame.cell_m, range_m=frame.range_m)
    engine = Lines()
    PlateReader(engine).read([photo], m.kinds)  # type: ignore[arg-type]
    assert len(engine.crops) >= 2
    # A simulated one: the corner shows no plate, so only the plate's crop is read.
    engine = Lines()
    reader = PlateReader(engine)  # type: ignore[arg-type]
    reader.read([frame], m.kinds)
    assert len(engine.crops) == 1 and reader.stats.off_plate >= 1


def test_plates_of_doors_side_by_side_read_in_one_crop_are_two_readings() -> None:
    from signnav.perception.candidates import Candidate
    from signnav.perception.reader import _door_plates
    from signnav.world.camera import ImageFrame

    # Looking up the map at the wall face y = 3 from 2 m (4 cells): column c shows
    # x = 20 + 4 (c - 320) / 320, so columns 280 and 360 are on cells 19 and 20.
    frame = ImageFrame.of(np.full((360, 640, 3), 128, np.uint8), depth_m=np.full(640, 2.0),
                          camera=0, x=20.0, y=7.0, yaw=-math.pi / 2, fov=90, cell_m=0.5,
                          range_m=8)
    cand = Candidate(box=(200, 100, 440, 200), column=320, depth_m=2.0, height_px=60)
    lines = [TextLine((60, 30, 100, 60), "ROOM 7", 0.95),
             TextLine((140, 30, 180, 60), "ROOM 8", 0.9)]
    plates = _door_plates(frame, cand, lines)
    assert [(w.cell, room) for w, room, _, _ in plates] == [((2, 19), "7"), ((2, 20), "8")]
    sign = [TextLine((60, 30, 180, 60), "Rooms 7-9 left", 0.9)]
    assert _door_plates(frame, cand, sign) == []  # a sign stays a sign


def test_a_plate_beside_a_nearer_wall_may_go_on_behind_it() -> None:
    from signnav.perception.candidates import _occluded

    depth = np.array([1.0] * 10 + [2.0] * 20, dtype=np.float32)  # a wall's corner in front
    assert _occluded(depth, 11, 20, 2.0)  # just beside the corner: cut
    assert _occluded(depth, 8, 20, 2.0)  # the blob reaches over the corner: cut
    assert not _occluded(depth, 15, 25, 2.0)
    assert not _occluded(depth[::-1].copy(), 0, 10, 1.0)  # a corner behind it: whole
    slope = np.linspace(1.0, 1.4, 30).astype(np.float32)  # one oblique wall, no corner
    assert not _occluded(slope, 5, 25, float(np.median(slope[5:25])))


def test_lines_slanted_by_perspective_keep_their_order() -> None:
    # Seen at 30 degrees the lines slant: their boxes are tall and overlap the next one.
    lines = [TextLine((0, 0, 200, 50), "Rooms 703-711 to the", 0.9),
             TextLine((80, 30, 120, 52), "right;", 0.9),
             TextLine((0, 35, 210, 85), "Rooms 725-734 upwards;", 0.9)]
    assert plate_text(lines)[0] == "Rooms 703-711 to the right; Rooms 725-734 upwards;"


def test_a_room_id_read_on_a_wall_before_its_door_is_seen_goes_to_the_door_once_seen() -> None:
    class Plate607:
        name = "fake"

        def read(self, crops: list[np.ndarray]) -> list[list[TextLine]]:
            return [[TextLine((0, 0, c.shape[1], c.shape[0]), "ROOM 607", 0.95)]
                    for c in crops]

    m = _wall(room="607")
    style = dataclasses.replace(building_style(m.name), mount="beside", gloss=0.0)
    plates = [dataclasses.replace(p, style=style) for p in mount_plates(
        dataclasses.replace(m, name="test-wall"))]
    (wall, _), = [p.face for p in plates]
    assert wall != DOOR  # on the wall beside the door
    rig = CameraRig(m, fov=90, range_cells=24, size=(1280, 720), cameras=1,
                    plates=[dataclasses.replace(p, face=(wall, Action.DOWN), style=style)
                            for p in plates])
    frame = rig.frame_at(*_pose(rig, 2.0, 0.0))
    reader = PlateReader(Plate607())  # type: ignore[arg-type]
    unseen = np.full(m.shape, -1, dtype=np.int8)
    first = [r for r in reader.read([frame], unseen) if r.room]  # which door? not known
    assert wall in {r.cell for r in first} and all(r.cell == r.hung_on for r in first)
    seen = unseen.copy()
    seen[DOOR[0], DOOR[1] - 1:DOOR[1] + 2] = m.kinds[DOOR[0], DOOR[1] - 1:DOOR[1] + 2]
    seen[wall] = m.kinds[wall]
    later = reader.read([], seen)  # nothing new in view: the held reading is placed again
    assert [(r.room, r.cell, r.hung_on) for r in later] == [("607", DOOR, wall)]
    assert reader.read([], seen) == []  # once
    # A wall with no door beside it keeps the reading where it was read.
    other = PlateReader(Plate607())  # type: ignore[arg-type]
    walls = m.kinds.copy()
    walls[DOOR] = CellKind.WALL
    kept = [r for r in other.read([frame], walls) if r.room]
    assert wall in {r.cell for r in kept} and all(r.cell == r.hung_on for r in kept)


class _Reads:
    """A fake engine that reads every crop as ``text`` in one line ``line_px`` tall and
    counts the crops it was given."""

    name = "fake"

    def __init__(self, text: str, line_px: int | None = None, conf: float = 0.95) -> None:
        self.text, self.line_px, self.conf, self.crops = text, line_px, conf, 0

    def read(self, crops: list[np.ndarray]) -> list[list[TextLine]]:
        self.crops += len(crops)
        return [[TextLine((0, 0, c.shape[1], self.line_px or c.shape[0]), self.text,
                          self.conf)] for c in crops]


def test_a_frame_whose_plates_were_read_confidently_is_not_looked_at_again() -> None:
    m = _wall(room="1844")
    rig = _rig(m)
    engine = _Reads("ROOM 1844")
    reader = PlateReader(engine)  # type: ignore[arg-type]
    first = reader.read([rig.frame_at(*_pose(rig, 3.0, 0.0))], m.kinds)
    assert [r.room for r in first] == ["1844"] and engine.crops == 1
    nearer = rig.frame_at(*_pose(rig, 1.5, 20.0))
    assert reader.read([nearer], m.kinds) == [] and engine.crops == 1
    assert reader.stats.idle_frames == 1 and "preview" not in nearer.__dict__  # not drawn
    # Unsure, it is read again from a band nearer (and not from the same band).
    engine = _Reads("ROOM 1844", conf=0.6)
    reader = PlateReader(engine)  # type: ignore[arg-type]
    reader.read([rig.frame_at(*_pose(rig, 3.2, 0.0))], m.kinds)
    reader.read([rig.frame_at(*_pose(rig, 3.0, 0.0))], m.kinds)
    assert engine.crops == 1 and reader.stats.idle_frames == 1
    assert [r.room for r in reader.read([rig.frame_at(*_pose(rig, 1.5, 0.0))], m.kinds)] \
        == ["1844"] and engine.crops == 2


def test_a_plate_too_small_to_show_a_readable_line_is_not_looked_at() -> None:
    from signnav.perception.reader import MIN_VIEW_PX

    m = _wall(room="1844")
    small = _rig(m)
    rig = CameraRig(m, fov=90, range_cells=24, size=(320, 180), cameras=1, plates=small.plates)
    plate = rig.plates[0]
    focal = rig.width / 2 / math.tan(math.radians(rig.fov) / 2)
    far = focal * plate.height_m / MIN_VIEW_PX * 1.1  # metres: it shows 0.9 of that
    frame = rig.frame_at(*_pose(rig, far, 0.0))
    view, = frame.plate_views
    assert view.height_px < MIN_VIEW_PX
    engine = _Reads("ROOM 1844")
    reader = PlateReader(engine)  # type: ignore[arg-type]
    assert reader.read([frame], m.kinds) == [] and reader.stats.idle_frames == 1
    # A real camera's frame knows no plates: it is always looked at.
    from signnav.world.camera import ImageFrame

    photo = ImageFrame.of(frame.image, depth_m=frame.depth, camera=0, x=frame.x, y=frame.y,
                          yaw=frame.yaw, fov=frame.fov, cell_m=frame.cell_m,
                          range_m=frame.range_m)
    reader.read([photo], m.kinds)
    assert reader.stats.idle_frames == 1 and reader.stats.frames == 2


def test_a_plate_read_too_small_is_read_again_only_once_it_shows_bigger() -> None:
    m = _wall(room="1844")
    rig = _rig(m)
    from signnav.world.camera import ImageFrame

    def photo(d: float) -> ImageFrame:  # a real camera's frame: no plates known
        frame = rig.frame_at(*_pose(rig, d, 0.0))
        return ImageFrame.of(frame.image, depth_m=np.repeat(frame.depth, 4), camera=0,
                             x=frame.x, y=frame.y, yaw=frame.yaw, fov=frame.fov,
                             cell_m=frame.cell_m, range_m=frame.range_m)

    for simulated in (True, False):
        engine = _Reads("ROOM 1844", line_px=6)  # lines under MIN_LINE_PX: not trusted
        reader = PlateReader(engine)  # type: ignore[arg-type]
        first = 0
        for d in (4.0, 3.9, 3.8):  # about the same size: not read again
            frame = rig.frame_at(*_pose(rig, d, 0.0)) if simulated else photo(d)
            assert reader.read([frame], m.kinds) == []
            first = first or engine.crops
        assert engine.crops == first > 0
        engine.line_px = 12
        frame = rig.frame_at(*_pose(rig, 2.0, 0.0)) if simulated else photo(2.0)
        got = reader.read([frame], m.kinds)  # twice as big
        assert "1844" in [r.room for r in got] and engine.crops > first


def test_a_crop_read_plainly_as_a_room_is_not_searched_for_arrows(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import signnav.perception.reader as reader_module

    searched: list[tuple[int, ...]] = []
    real = reader_module.find_glyphs

    def counting(crop: np.ndarray) -> list[object]:
        searched.append(crop.shape)
        return real(crop)  # type: ignore[return-value]

    monkeypatch.setattr(reader_module, "find_glyphs", counting)
    m = _wall(room="1844")
    rig = _rig(m)
    room = PlateReader(_Reads("ROOM 1844"))  # type: ignore[arg-type]
    assert [r.room for r in room.read([rig.frame_at(*_pose(rig, 2.0, 0.0))], m.kinds)] \
        == ["1844"]
    assert searched == []
    sign = PlateReader(_Reads("Rooms 1801-1850 left"))  # type: ignore[arg-type]
    sign.read([rig.frame_at(*_pose(rig, 2.0, 0.0))], m.kinds)
    assert len(searched) == 1  # a sign's crop is


# -- plates that meet, stand one behind another or beside a sign ----------------------
def _frame(env: str, cell: tuple[int, int], yaw: float) -> object:
    from signnav.buildings.catalog import load_env

    m = load_env(env)
    rig = CameraRig(m, fov=90, range_cells=16, size=(1280, 720), cameras=1)
    return m, rig.frame_at(cell[1] + 0.5, cell[0] + 0.5, yaw)


def test_two_flags_one_behind_the_other_are_two_candidates_at_their_own_depths() -> None:
    # small-h-shape's left corridor, looking up from (7, 1): the flags of rooms 3 and 2
    # project from its left wall at two grid lines; the nearer one's foot is below the
    # farther one's head in the picture, and the wall joins them with no jump in depth.
    _, frame = _frame("small-h-shape", (7, 1), -math.pi / 2)
    flags = [c for c in find_candidates(frame) if c.z_m > 2.0 and not c.cut
             and c.box[0] > 540 and c.box[2] < 720]
    depths = sorted(round(c.depth_m, 2) for c in flags)
    assert 2.25 in depths and 2.75 in depths  # one each, not one of both
    near = next(c for c in flags if round(c.depth_m, 2) == 2.25)
    far = next(c for c in flags if round(c.depth_m, 2) == 2.75)
    assert near.box[1] < far.box[1]


def test_plates_on_two_walls_that_meet_at_a_corner_are_two_candidates() -> None:
    # small-plaza from (7, 1), looking up: room 12's plate on the left wall, seen at
    # 79 degrees, runs into the corner where the top wall with room 3's door begins (no
    # jump in depth, a bend); they are two candidates, and room 3's is not cut.
    _, frame = _frame("small-plaza", (7, 1), -math.pi / 2)
    found = find_candidates(frame)
    three = [c for c in found if c.box[0] < 640 < c.box[2] and abs(c.depth_m - 1.75) < 0.05]
    assert len(three) == 1 and not three[0].cut  # (before: one cut candidate of both)


def test_a_door_plate_beside_a_sign_read_with_it_is_a_reading_of_its_own() -> None:
    from signnav.perception.reader import _plates_beside

    sign = [TextLine((200, 10 + 30 * i, 330, 34 + 30 * i), text, 0.98) for i, text in
            enumerate(["Rooms 1, 2", "up.", "Rooms 3, 12", "left."])]
    plate = TextLine((20, 80, 160, 125), "ROOM3", 0.94)
    rest, beside = _plates_beside([*sign, plate])
    assert beside == [plate] and rest == sign
    assert interpret(plate_text(rest)[0])[1] is not None  # the sign, without the plate
    # A line of the sign's own size, or one above or below it, stays with it.
    same = TextLine((20, 40, 160, 64), "Room 4", 0.95)
    assert _plates_beside([*sign, same]) == ([*sign, same], [])
    under = TextLine((200, 140, 330, 185), "ROOM 3", 0.95)
    assert _plates_beside([*sign, under]) == ([*sign, under], [])


def test_lines_read_as_plates_of_their_own_need_a_whole_room_word() -> None:
    from signnav.perception.reader import _strict_room

    assert _strict_room("ROOM3") == "3" and _strict_room("Room 607") == "607"
    assert _strict_room("Roo1") is None and _strict_room("Ro01") is None
    assert _strict_room("B156") == "B156"
    assert interpret("Rom218")[0] == "218"  # a whole plate's text is still repaired


def test_a_plate_on_a_wall_between_two_doors_goes_to_the_one_without_a_plate_of_its_own(
        ) -> None:
    from signnav.perception.reader import Placement, _attach

    kinds = np.full((3, 5), CellKind.WALL, dtype=np.int8)
    kinds[1, :] = CellKind.FREE
    kinds[2, 1] = kinds[2, 3] = CellKind.DOOR  # wall (2, 2) between two doors
    where = Placement(cell=(2, 2), face=int(Action.UP), u=0.55, distance_m=1.5,
                      angle_deg=10.0)
    nearer = _attach(where, True, kinds, "11")
    other = (2, 1) if nearer == (2, 3) else (2, 3)
    assert _attach(where, True, kinds, "11", {nearer: "12"}) == other
    assert _attach(where, True, kinds, "11", {nearer: "11"}) == nearer
    assert _attach(where, True, kinds, "11", {other: "12"}) == nearer
