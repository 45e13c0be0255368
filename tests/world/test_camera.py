"""The camera sensor: its spec, where plates hang, what a frame shows."""

from __future__ import annotations

import math

import numpy as np
import pytest

from signnav.buildings.catalog import load_env
from signnav.errors import ConfigError
from signnav.world.camera import CameraRig
from signnav.world.cells import Action, CellKind
from signnav.world.env import NavEnv
from signnav.world.observation import parse_sensor
from signnav.world.plates import building_style, mount_plates
from tests.helpers import corridor_map


@pytest.mark.parametrize(("text", "canonical"), [
    ("camera", "camera:fov=90:range=16:size=1280x720:cameras=4"),
    ("camera:fov=60:cameras=1", "camera:fov=60:range=16:size=1280x720:cameras=1"),
    ("camera:size=320x240:range=8", "camera:fov=90:range=8:size=320x240:cameras=4"),
])
def test_camera_spec_and_its_canonical_text(text: str, canonical: str) -> None:
    spec = parse_sensor(text)
    assert spec.camera and not spec.directional
    assert str(spec) == canonical
    assert parse_sensor(str(spec)) == spec


@pytest.mark.parametrize("bad", ["camera:fov=200", "camera:fov=10", "camera:range=0",
                                 "camera:size=10x10", "camera:size=640", "camera:cameras=0",
                                 "camera:cameras=9", "camera:zoom=2", "camera:fov=abc",
                                 "camera:cameras=1.5", "camera:fov=90:fov=80"])
def test_camera_specs_out_of_range_are_config_errors(bad: str) -> None:
    with pytest.raises(ConfigError):
        parse_sensor(bad)


def test_every_room_of_a_building_gets_a_plate_on_its_corridor_side() -> None:
    m = load_env("large-offices")
    plates = mount_plates(m)
    rooms = {p.label_cell for p in plates if p.kind == "room"}
    assert rooms == {c for c, lab in m.labels.items() if lab.room}
    faces = [p.face for p in plates]
    assert len(faces) == len(set(faces))  # one plate a face
    for p in plates:
        (r, c), d = p.face
        assert m.kinds[r, c] != CellKind.FREE or p.hanging  # (or it hangs in the open)
        front = (r + (d == Action.DOWN) - (d == Action.UP), c + (d == Action.RIGHT)
                 - (d == Action.LEFT))
        assert m.free[front]  # the plate looks into a free cell


def test_building_styles_differ_between_buildings_and_stay_the_same() -> None:
    names = ["small-plaza", "large-offices", "noisy-polycam", "a", "b", "c", "d", "e"]
    styles = [building_style(n) for n in names]
    assert styles == [building_style(n) for n in names]
    assert len({s.font for s in styles}) >= 3


def test_frames_are_deterministic_and_show_the_plate_ahead() -> None:
    m = corridor_map()
    rig = CameraRig(m, fov=90, range_cells=16, size=(320, 180), cameras=4)
    a = rig.frames((2, 10), Action.RIGHT)
    b = rig.frames((2, 10), Action.RIGHT)
    assert len(a) == 4
    assert all(np.array_equal(x.preview, y.preview) for x, y in zip(a, b, strict=True))
    assert np.array_equal(a[3].image, b[3].image)
    assert a[0].preview.shape == (180, 320, 3) and a[0].depth.shape == (320,)
    # Camera 3 looks up the map (the body faces right), straight at door 103.
    assert any(item["room"] == "103" for item in rig.labels_seen([a[3]]))
    # Half a cell (0.25 m) from the cell's centre to the wall's face.
    assert np.isfinite(a[3].depth).all() and a[3].depth.min() == pytest.approx(0.25, abs=0.02)


def test_camera_env_hands_frames_and_the_plates_in_view(corridor_path: object) -> None:
    env = NavEnv(corridor_map(), goal="Go to room 105", start=(2, 3), sensor="camera")
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert len(obs["frames"]) == 4
    truth = corridor_map().labels
    for item in obs["labels"]:
        cell = (int(item["cell"][0]), int(item["cell"][1]))
        assert cell in truth


def test_text_only_comes_through_the_camera() -> None:
    # A room right beside the agent but behind a wall is in the window, not in a frame.
    env = NavEnv(corridor_map(), goal="105", start=(5, 4), sensor="camera:cameras=1")
    obs, _ = env.reset(seed=0, options={"heading": "right"})
    cells = {(int(i["cell"][0]), int(i["cell"][1])) for i in obs["labels"]}
    assert (1, 4) not in cells  # door 101 is above, behind the agent's single camera


def test_a_frame_renders_its_preview_only_when_asked_and_the_same_either_way() -> None:
    m = corridor_map()
    rig = CameraRig(m, fov=90, range_cells=16, size=(640, 360), cameras=4)
    frames = rig.frames((2, 10), Action.RIGHT)
    assert all("preview" not in f.__dict__ for f in frames)  # depth and views only
    f = frames[3]
    wp, hp = f.preview_size
    again = rig.render(f, f.scale, (0, 0, wp, hp))  # cast anew, not from the frame's rays
    assert np.array_equal(f.preview, again) and f.preview.shape == (hp, wp, 3)


def test_plate_views_say_where_each_plate_shows() -> None:
    m = corridor_map()
    rig = CameraRig(m, fov=90, range_cells=16, size=(1280, 720), cameras=4)
    frames = rig.frames((2, 10), Action.RIGHT)
    for f in frames:
        assert f.plates_seen == tuple(v.plate for v in f.plate_views)
    # Camera 3 looks up the map straight at door 103's plate, half a cell away.
    view, = [v for v in frames[3].plate_views if rig.plates[v.plate].text == "103"]
    plate = rig.plates[view.plate]
    x0, y0, x1, y1 = view.box
    assert 0 <= x0 < 640 < x1 <= 1280 and 0 <= y0 < y1 <= 720  # in the middle
    assert view.distance_m == pytest.approx(0.25, abs=0.02) and view.angle_deg < 5
    assert view.height_px == pytest.approx(frames[3].focal * plate.height_m / 0.25, rel=0.05)
    assert y1 - y0 <= view.height_px + 2  # (clipped to the frame: it is that near)


def test_the_rig_of_a_map_is_built_once_per_process() -> None:
    from signnav.world.camera import shared_rig

    m = corridor_map()
    a = shared_rig(m, fov=90, range_cells=16, size=(320, 180), cameras=4)
    assert shared_rig(m, fov=90, range_cells=16, size=(320, 180), cameras=4) is a
    assert shared_rig(m, fov=90, range_cells=16, size=(320, 180), cameras=2) is not a
    assert shared_rig(corridor_map(), fov=90, range_cells=16, size=(320, 180),
                      cameras=4) is not a  # another map (even an equal one)
    one = NavEnv(m, goal="105", start=(2, 3), sensor="camera:size=320x180")
    two = NavEnv(m, goal="101", start=(4, 3), sensor="camera:size=320x180")
    assert one.sensors[0].rig is two.sensors[0].rig is a


def _front(face: tuple[tuple[int, int], int]) -> tuple[int, int]:
    (r, c), d = face
    return (r + (d == Action.DOWN) - (d == Action.UP), c + (d == Action.RIGHT)
            - (d == Action.LEFT))


def _sight(m: object, face: tuple[tuple[int, int], int]) -> int:
    """Free cells straight in front of ``face`` (at most 3: 1.5 m)."""
    n, cell = 0, face[0]
    while n < 3:
        cell = _front((cell, face[1]))
        if not m.in_bounds(cell) or not m.free[cell]:  # type: ignore[attr-defined]
            break
        n += 1
    return n


@pytest.mark.parametrize("name", ["small-hallways", "small-h-shape", "large-offices"])
def test_no_sign_is_wider_than_the_faces_it_hangs_on_nor_buried_along_a_side_wall(
        name: str) -> None:
    m = load_env(name)
    for p in mount_plates(m):
        if p.kind != "sign":
            continue
        cells = math.ceil(p.u0 + p.width_m / 0.5 - 1e-9)
        (r, c), d = p.face
        dr, dc = {Action.UP: (-1, 0), Action.DOWN: (1, 0), Action.LEFT: (0, -1),
                  Action.RIGHT: (0, 1)}[Action(p.along)]
        faces = [((r + k * dr, c + k * dc), d) for k in range(cells)]
        assert p.u0 >= 0 and p.width_m <= (cells - p.u0) * 0.5 + 1e-9
        for f in faces:
            if p.hanging:  # hung from the ceiling: over free cells on both sides
                assert m.free[f[0]] and m.free[_front(f)], (p.text, f)
                continue
            # every face it covers is a wall looking into a free cell ...
            assert m.kinds[f[0]] == CellKind.WALL and m.free[_front(f)], (p.text, f)
            # ... that is read from as far in front as the face it is centred on
            assert _sight(m, f) >= min(_sight(m, p.face), 3), (p.text, f)
        if p.hanging:
            assert p.z_m - p.height_m / 2 >= 2.03 and p.z_m + p.height_m / 2 < 2.6
        else:
            assert p.z_m + p.height_m / 2 <= 2.05 + 1e-9  # seen whole from a few metres


def test_hallways_signs_hang_on_the_corridors_end_walls_set_to_fit() -> None:
    m = load_env("small-hallways")
    signs = {p.label_cell: p for p in mount_plates(m) if p.kind == "sign"}
    assert set(signs) == {c for c, lab in m.labels.items() if lab.sign}  # all four hang
    # The start's sign and the top corridor's end: on the wall the corridor runs into,
    # one cell wide, the text wrapped onto more, shorter lines than the 26-character
    # lines a wide wall gets ("Rooms / Rooms" was all a camera saw of them).
    for cell, face in (((5, 1), ((5, 0), Action.RIGHT)), ((1, 9), ((1, 10), Action.LEFT))):
        p = signs[cell]
        assert p.face == face and p.width_m <= 0.5 and _sight(m, p.face) == 3
        assert len(p.lines) > 3 and all(len(line) < 26 for line in p.lines)


def test_a_door_at_a_corridors_end_has_its_plate_where_the_corridor_sees_it() -> None:
    # Hallways' 101 is the door the left corridor runs up into: the walls beside it look
    # along the top corridor (a camera sees a plate there only edge-on), so the plate
    # goes on the leaf, square to the corridor.
    m = load_env("small-hallways")
    every = mount_plates(m)
    plates = {p.label_cell: p for p in every if p.kind == "room" and not p.hanging}
    assert plates[(0, 1)].face == ((0, 1), Action.DOWN)
    taken = {p.face for p in every}
    for p in plates.values():  # no free option on the door's open side is read from farther
        _, d = p.face
        door = p.label_cell
        options = [(door, d)] + [((door[0] + dr, door[1] + dc), d)
                                 for dr, dc in ((0, 1), (0, -1), (1, 0), (-1, 0))
                                 if (dr == 0) == (d in (Action.UP, Action.DOWN))]
        options = [f for f in options if m.in_bounds(f[0]) and m.free[_front(f)]
                   and (f[0] == door or m.kinds[f[0]] == CellKind.WALL)
                   and (f == p.face or f not in taken)]
        assert _sight(m, p.face) == max(_sight(m, f) for f in options), p.text


@pytest.mark.slow
def test_a_camera_down_the_corridor_from_the_hallways_start_reads_its_sign() -> None:
    pytest.importorskip("rapidocr_onnxruntime")
    from signnav.perception.engines import make_engine
    from signnav.perception.reader import PlateReader

    m = load_env("small-hallways")
    rig = CameraRig(m, fov=90, range_cells=16, size=(1280, 720), cameras=1)
    frame = rig.frame_at(5.5, 5.5, math.pi)  # at (5, 5), looking left at the start
    signs = [r for r in PlateReader(make_engine("rapidocr")).read([frame], m.kinds)
             if r.sign]
    assert [r.cell for r in signs] == [(5, 1)]
    assert "upwards" in signs[0].sign and "right" in signs[0].sign  # type: ignore[operator]


def _side_door_corridor() -> object:
    """A corridor one cell (0.5 m) wide, row 1, with door 607 in its lower wall."""
    from signnav.world.grid import GridMap, Label

    kinds = np.full((3, 21), CellKind.WALL, dtype=np.int8)
    kinds[1, 1:20] = CellKind.FREE
    kinds[2, 10] = CellKind.DOOR
    return GridMap(name="test-side-door", kinds=kinds, labels={(2, 10): Label(room="607")})


def test_a_door_in_a_narrow_corridors_side_wall_also_has_a_flag_plate_both_ways() -> None:
    m = _side_door_corridor()
    plates = [p for p in mount_plates(m) if p.label_cell == (2, 10)]
    flags = [p for p in plates if p.hanging]
    assert len(plates) == 3 and len(flags) == 2  # its plate beside the door, and a flag
    assert {f.face[1] for f in flags} == {Action.LEFT, Action.RIGHT}  # read either way
    for f in flags:
        assert m.free[f.face[0]] and m.free[_front(f.face)]  # it hangs in the corridor
        assert f.z_m - f.height_m / 2 >= 2.03 and f.width_m <= 0.3 + 1e-9  # head room
    # Seen down the corridor from both ends: the flag, in the rows it hangs in, is
    # nearer than the wall behind it, and the truth hands its label over.
    rig = CameraRig(m, fov=90, range_cells=24, size=(640, 360), cameras=1)
    for x, yaw in ((4.5, 0.0), (16.5, math.pi)):
        frame = rig.frame_at(x, 1.5, yaw)
        assert frame.pixel_depth is not None
        nearer = frame.pixel_depth < frame.depth[None, :] - 0.1
        rows = np.flatnonzero(nearer.any(axis=1))
        assert len(rows) and rows.max() < frame.pixel_depth.shape[0] / 2  # above the eye
        assert any(item["room"] == "607" for item in rig.labels_seen([frame]))
    # No map without plates in the open gets a pixel depth: its frames are as before.
    assert rig.frame_at(4.5, 1.5, 0.0).pixel_depth is not None
    assert CameraRig(corridor_map(), fov=90, range_cells=16, size=(320, 180),
                     cameras=1).frames((2, 10), Action.RIGHT)[0].pixel_depth is None


class _Reads:
    """A stand-in engine (unit tests only): every crop reads as ``text``."""

    def __init__(self, text: str) -> None:
        self.text, self.crops = text, 0

    def read(self, crops: list[np.ndarray]) -> list[list[object]]:
        from signnav.perception.engines import TextLine

        self.crops += len(crops)
        return [[TextLine((0, 0, c.shape[1], c.shape[0]), self.text, 0.95)] for c in crops]


def test_a_plate_in_the_open_has_a_plate_view_where_it_shows_so_the_gate_looks_at_it(
        ) -> None:
    from signnav.perception.reader import MAX_ANGLE_DEG, PlateReader

    m = _side_door_corridor()
    rig = CameraRig(m, fov=90, range_cells=24, size=(1280, 720), cameras=1)
    flags = {i for i, p in enumerate(rig.plates) if p.hanging}
    for x, yaw in ((4.5, 0.0), (16.5, math.pi)):
        frame = rig.frame_at(x, 1.5, yaw)
        views = [v for v in frame.plate_views if v.plate in flags]
        assert len(views) == 1  # the side facing the camera, not the blank back
        view = views[0]
        assert view.angle_deg < 1 and 2.5 < view.distance_m < 3.5  # square, 5-7 cells off
        # Its box holds the pixels where the flag hangs in front of the far wall.
        assert frame.pixel_depth is not None
        rows, cols = np.nonzero(frame.pixel_depth < frame.depth[None, :] - 0.1)
        s = frame.scale
        assert view.box[0] <= cols.min() / s + 1 and (cols.max() + 1) / s <= view.box[2] + 1
        assert view.box[1] <= rows.min() / s + 1 and (rows.max() + 1) / s <= view.box[3] + 1
        # The door's own plate, on the wall beside it, is seen edge-on from down the
        # corridor: without the flag's view the gate would not look at this frame.
        assert all(v.angle_deg > MAX_ANGLE_DEG + 1 for v in frame.plate_views
                   if v.plate not in flags)
        engine = _Reads("607")
        reader = PlateReader(engine)  # type: ignore[arg-type]
        got = reader.read([frame], m.kinds)
        assert [(r.room, r.cell) for r in got] == [("607", (2, 10))] and engine.crops == 1
        # Read confidently: the next frame, a little nearer, is not looked at.
        nearer = rig.frame_at(x + (0.3 if yaw == 0.0 else -0.3), 1.5, yaw)
        assert reader.read([nearer], m.kinds) == [] and engine.crops == 1
        assert reader.stats.idle_frames == 1 and "preview" not in nearer.__dict__


def test_plaza_signs_hang_beside_its_corridors_mouths_or_from_the_ceiling() -> None:
    m = load_env("small-plaza")
    signs = {p.label_cell: p for p in mount_plates(m) if p.kind == "sign"}
    assert set(signs) == {c for c, lab in m.labels.items() if lab.sign}  # all of them
    # The signs where a corridor opens onto the plaza: on the wall beside its mouth,
    # facing the plaza (one cell off their own, read from across the plaza) ...
    assert signs[(4, 3)].face[1] == Action.DOWN and signs[(4, 3)].face[0] in {(3, 2), (3, 4)}
    assert signs[(8, 3)].face[1] == Action.UP and signs[(8, 3)].face[0] in {(9, 2), (9, 4)}
    assert not signs[(4, 3)].hanging and not signs[(8, 3)].hanging
    # ... and the one in the plaza's middle, with no wall near it, from the ceiling,
    # above head room, on its cell's edge, read facing the way its label says (up).
    p = signs[(6, 3)]
    assert p.hanging and p.z_m - p.height_m / 2 >= 2.03
    (r, c), d = p.face
    assert d == Action.DOWN and r == 5  # the edge between rows 5 and 6, read from below
    dr, dc = {Action.UP: (-1, 0), Action.DOWN: (1, 0), Action.LEFT: (0, -1),
              Action.RIGHT: (0, 1)}[Action(p.along)]
    run = math.ceil(p.u0 + p.width_m / 0.5 - 1e-9)
    # A reader placing it in front of the face it sees: its cell's, among them.
    assert (6, 3) in {_front(((r + k * dr, c + k * dc), d)) for k in range(run)}
    # From below it is handed over; from above, only its blank back shows.
    rig = CameraRig(m, fov=90, range_cells=16, size=(640, 360), cameras=1)
    below = rig.frame_at(3.5, 11.5, -math.pi / 2)
    above = rig.frame_at(3.5, 2.5, math.pi / 2)
    def sign_cells(frame: object) -> set[tuple[int, int]]:
        return {(int(i["cell"][0]), int(i["cell"][1])) for i in rig.labels_seen([frame])
                if i["sign"]}
    assert (6, 3) in sign_cells(below) and (6, 3) not in sign_cells(above)


@pytest.mark.slow
def test_a_flag_plate_is_read_from_either_end_of_the_corridor_and_placed_at_its_door() -> None:
    pytest.importorskip("rapidocr_onnxruntime")
    from signnav.perception.engines import make_engine
    from signnav.perception.reader import PlateReader

    m = _side_door_corridor()
    rig = CameraRig(m, fov=90, range_cells=24, size=(1280, 720), cameras=1)
    engine = make_engine("rapidocr")
    for x, yaw in ((4.5, 0.0), (16.5, math.pi)):
        rooms = [r for r in PlateReader(engine).read([rig.frame_at(x, 1.5, yaw)], m.kinds)
                 if r.room]
        assert [(r.room, r.cell) for r in rooms] == [("607", (2, 10))], (x, rooms)
        assert m.free[rooms[0].hung_on]  # it hung in the corridor


@pytest.mark.parametrize("env", ["small-h-shape", "small-hallways", "small-plaza"])
def test_a_door_plate_is_not_hung_against_a_sign_where_its_leaf_reads_as_well(env: str
                                                                                ) -> None:
    m = load_env(env)
    plates = mount_plates(m)
    signs = {p.face for p in plates if p.kind == "sign" and not p.hanging}
    taken = {p.face for p in plates}
    for p in plates:
        if p.kind != "room" or p.hanging or p.face[0] == p.label_cell:
            continue  # on the leaf
        (r, c), d = p.face
        beside = {((r + dr, c + dc), d) for dr, dc in ((0, 1), (0, -1), (1, 0), (-1, 0))}
        leaf = (p.label_cell, d)
        if beside & signs:  # against a sign: only where its leaf is taken or reads less far
            assert leaf in taken or _sight(m, leaf) < _sight(m, p.face), (p.text, p.face)
    if env == "small-h-shape":  # room 3's wall is beside the start corridor's end sign
        three = next(p for p in plates if p.text == "3" and not p.hanging)
        assert three.face == ((3, 0), Action.RIGHT)  # its leaf, not (4, 0) beside the sign
