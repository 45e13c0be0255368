"""Rooms a person would see: furniture is not a wall, a narrowing parts two spaces, a
corridor is a long steady strip, rooms open off it through doors or wide openings (also
with two doors), and the corridors stay connected."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image, ImageDraw
from scipy import ndimage

from signnav.buildings.annotate import AnnotateOptions, annotate_file
from signnav.buildings.annotate.drawn import draw_plan
from signnav.buildings.annotate.morphology import prune, prune_spurs, skeleton, tips
from signnav.buildings.annotate.segment import bridge, regions, structural_floor
from signnav.buildings.checks import check_floor, check_reachable
from signnav.planning.bfs import bfs_distances


def test_furniture_is_filled_but_a_free_standing_wall_is_not() -> None:
    floor = np.ones((60, 80), dtype=bool)
    floor[20:30, 10:25] = False  # a desk, 1.0 x 1.5 m at 0.1 m a pixel
    floor[40, 5:75] = False  # a partition wall 7 m long, free at both ends
    shape = structural_floor(floor, 0.1)
    assert shape[20:30, 10:25].all()
    assert not shape[40, 5:75].any()


def test_a_narrowing_parts_two_spaces_a_widening_does_not() -> None:
    # a 3 m corridor, a 6 m ward off it through a 2 m opening (0.1 m a pixel)
    floor = np.zeros((120, 200), dtype=bool)
    floor[10:40, 10:190] = True  # the corridor
    floor[50:110, 60:140] = True  # the ward
    floor[40:50, 90:110] = True  # its opening
    dist = ndimage.distance_transform_edt(floor)
    labels = regions(floor, dist, door_px=9.5)
    assert labels[25, 20] != labels[80, 100]
    assert labels[25, 20] == labels[25, 180]


def _naive_prune(skel: np.ndarray, length: int) -> np.ndarray:
    out = skel.copy()
    for _ in range(length):
        ends = tips(out)
        if ends.all() or not ends.any() or (out & ~ends).sum() < 2:
            break
        out &= ~ends
    return out


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31 - 1), st.integers(1, 30))
def test_pruning_removes_end_pixels_as_the_image_wide_pass_does(seed: int, length: int) -> None:
    rng = np.random.default_rng(seed)
    mask = ndimage.binary_opening(rng.random((50, 60)) < 0.55)
    skel = skeleton(mask)
    assert (prune(skel, length) == _naive_prune(skel, length)).all()


def test_spurs_go_and_a_line_keeps_its_length() -> None:
    skel = np.zeros((40, 100), dtype=bool)
    skel[20, 5:95] = True  # a corridor's centre line
    skel[8:20, 40] = True  # a branch into a room off its side
    skel[21:26, 90] = True  # a short branch near its end
    out = prune_spurs(skel, 15)
    assert out[20, 5:95].all()
    assert not out[8:19, 40].any() and not out[22:26, 90].any()


def test_bridge_finds_the_rooms_between_two_parts_of_the_hub() -> None:
    # hub parts 1 and 5; rooms 2, 3 in a chain between them, room 4 a dead end
    adj = {1: {2, 4}, 2: {1, 3}, 3: {2, 5}, 4: {1}, 5: {3}}
    assert sorted(bridge(adj, {1}, {5}, {2, 3, 4})) == [2, 3]
    assert bridge(adj, {1}, {5}, {4}) == []


def _save(img: np.ndarray, path: Path) -> Path:
    Image.fromarray(img).save(path)
    return path


def test_wards_with_wide_openings_are_rooms(tmp_path: Path) -> None:
    plan = draw_plan(pixel_m=0.05, rooms_a_side=5, wards=1, ward_opening_m=3.0)
    b = annotate_file(_save(plan.image, tmp_path / "wards.png"), AnnotateOptions(episodes=4),
                      pixel_m=0.05)
    assert len(b.map.rooms) == plan.rooms
    assert check_floor(b.map).unreachable == 0


def test_a_room_with_two_doors_is_a_room_while_the_corridors_stay_connected(
        tmp_path: Path) -> None:
    """Corridors A (top) and B (bottom) with six offices each on their outer side; between
    them two halls side by side, each with a door onto A and one onto B (0.05 m a pixel,
    doors 0.9 m). Each hall is room-like, but walling both off would cut B off: one stays
    corridor, the other is a room with two doors."""
    img = Image.new("L", (700, 560), 255)
    d = ImageDraw.Draw(img)
    d.rectangle([20, 20, 680, 540], outline=0, width=6)
    for y in (150, 200, 330, 380):
        d.line([20, y, 680, y], fill=0, width=4)
    for x in (130, 240, 350, 460, 570):
        d.line([x, 20, x, 150], fill=0, width=4)
        d.line([x, 380, x, 540], fill=0, width=4)
    d.line([350, 200, 350, 330], fill=0, width=4)  # the two halls
    for x0 in (60, 170, 280, 390, 500, 610):  # the offices' doors
        d.rectangle([x0, 146, x0 + 18, 154], fill=255)
        d.rectangle([x0, 376, x0 + 18, 384], fill=255)
    for x0 in (150, 500):  # each hall onto A and onto B
        d.rectangle([x0, 196, x0 + 18, 204], fill=255)
        d.rectangle([x0, 326, x0 + 18, 334], fill=255)
    path = tmp_path / "halls.png"
    img.save(path)
    b = annotate_file(path, AnnotateOptions(episodes=2), pixel_m=0.05)
    m = b.map
    assert check_floor(m).unreachable == 0 and check_reachable(m) == []
    assert len(m.rooms) == 13  # the twelve offices and one hall
    reached = bfs_distances(m.free, [m.defaults.start]) >= 0
    rows, _cols = m.shape
    assert reached[int(rows * 0.62):int(rows * 0.7)].any()  # corridor B


def _ring_with_rooms() -> tuple[np.ndarray, np.ndarray]:
    """A ring corridor 3 cells wide round a 40 x 40 block; its top side cut into three
    rooms in a row (only the outer two touch the rest of the ring)."""
    free = np.zeros((50, 50), dtype=bool)
    free[5:45, 5:45] = True
    free[8:42, 8:42] = False
    rooms = np.where(free, 0, -1).astype(np.int32)
    rooms[5:8, 12:22], rooms[5:8, 22:30], rooms[5:8, 30:40] = 1, 2, 3
    return free, rooms


def test_rooms_that_cut_a_ring_corridor_go_back_to_it() -> None:
    from signnav.buildings.annotate.pipeline import _reach_rooms

    free, rooms = _ring_with_rooms()
    out = _reach_rooms(free, rooms, cell_m=0.4)
    assert (out[free] == 0).all()  # the ring's side is corridor again, nothing walled off


def test_a_room_behind_rooms_joins_the_one_it_shares_most_with() -> None:
    from signnav.buildings.annotate.pipeline import _reach_rooms

    free = np.zeros((30, 40), dtype=bool)
    free[20:23, 2:38] = True  # a corridor
    free[8:20, 10:30] = True  # two offices on it, a store behind both
    rooms = np.where(free, 0, -1).astype(np.int32)
    rooms[14:20, 10:22], rooms[14:20, 22:30], rooms[8:14, 10:30] = 1, 2, 3
    out = _reach_rooms(free, rooms, cell_m=0.4)
    # the store opens into both (walking through it saves nothing): it is office 1's
    assert set(np.unique(out[8:14, 10:30]).tolist()) == {1}
    assert (out[14:20, 22:30] == 2).all() and (out[20:23, 2:38] == 0).all()
    # a store behind one office only joins it, one room deeper too
    rooms2 = rooms.copy()
    rooms2[8:11, 10:30] = 4
    out2 = _reach_rooms(free, rooms2, cell_m=0.4)
    assert set(np.unique(out2[8:14, 10:22]).tolist()) == {1}
