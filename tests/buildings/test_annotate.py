"""``signnav map annotate``: rooms, doors, numbers, signs and episodes on imported plans."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageDraw

from signnav.buildings.annotate import AnnotateOptions, annotate_file
from signnav.buildings.checks import check_reachable, check_signs
from signnav.buildings.generalisation import suite_dir
from signnav.cli import main
from signnav.errors import MapFormatError
from signnav.planning.bfs import bfs_distances
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap, reach_mask
from signnav.world.mapfile import load_map

WILLOW = suite_dir() / "plans" / "willow-2010-02-18-0.10.yaml"


def draw_plan(path: Path, *, rooms: bool = True) -> Path:
    """A corridor 2 m wide with five rooms (5 m x 4 m) on each side, 0.05 m a pixel,
    each with a 0.9 m door gap onto the corridor."""
    img = Image.new("L", (640, 230), 255)
    d = ImageDraw.Draw(img)
    d.rectangle([34, 10, 546, 220], outline=0, width=6)
    if rooms:
        for i in range(5):
            x0 = 40 + i * 100
            for y0, y1, door_y in ((10, 95, 95), (135, 220, 135)):
                d.rectangle([x0, y0, x0 + 100, y1], outline=0, width=4)
                d.rectangle([x0 + 41, door_y - 4, x0 + 59, door_y + 4], fill=255)
    img.save(path)
    return path


def assert_sound(m: GridMap) -> None:
    assert check_reachable(m) == [] and check_signs(m) == []
    free = m.free
    for room, cells in m.rooms.items():
        (cell,) = cells
        assert m.kinds[cell] == CellKind.DOOR, room
        assert reach_mask(free, [cell]).any(), room


def test_a_drawn_plan_gets_a_room_behind_every_door(tmp_path: Path) -> None:
    b = annotate_file(draw_plan(tmp_path / "plan.png"), AnnotateOptions(episodes=4))
    m = b.map
    assert len(m.rooms) == 10
    assert_sound(m)
    assert sorted(m.rooms, key=int)[0] == "101" and m.signs
    rows, cols = m.shape
    assert rows * cols <= 250 * 140
    # odd numbers on one side of the corridor, even on the other
    top = {int(r) % 2 for r, (cell,) in m.rooms.items() if cell[0] < rows // 2}
    bottom = {int(r) % 2 for r, (cell,) in m.rooms.items() if cell[0] >= rows // 2}
    assert len(top) == len(bottom) == 1 and top != bottom
    reached = bfs_distances(m.free, [b.episodes[0].start]) >= 0
    for ep in b.episodes:
        assert reached[ep.start]
        assert (reach_mask(m.free, list(m.room_cells(ep.goal))) & reached).any()


def test_sequential_numbering_runs_along_the_corridor(tmp_path: Path) -> None:
    b = annotate_file(draw_plan(tmp_path / "plan.png"),
                      AnnotateOptions(numbering="sequential", start=1, episodes=3))
    ids = sorted(int(r) for r in b.map.rooms)
    assert ids == list(range(1, 11))
    by_col = sorted((cells[0][1], int(r)) for r, cells in b.map.rooms.items())
    numbers = [n for _, n in by_col]
    # rooms further along the corridor have higher numbers, whichever end it starts from
    assert abs(np.corrcoef(range(10), numbers)[0, 1]) > 0.8


def test_a_plan_without_rooms_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(MapFormatError, match="found 0 rooms"):
        annotate_file(draw_plan(tmp_path / "box.png", rooms=False), pixel_m=0.05)
    with pytest.raises(MapFormatError, match="found no doors or corridors to judge the scale"):
        annotate_file(draw_plan(tmp_path / "box.png", rooms=False))


def test_willow_garage_slam_map() -> None:
    b = annotate_file(WILLOW, AnnotateOptions(episodes=5, seed=3))
    m = b.map
    rows, cols = m.shape
    assert rows * cols <= 250 * 140 and max(rows, cols) <= 260
    assert len(m.rooms) >= 20 and len(m.signs) >= 5
    assert_sound(m)
    assert m.meta["frame"]["resolution"] == pytest.approx(0.4)
    assert len(b.episodes) == 5
    for ep in b.episodes:
        reached = bfs_distances(m.free, [ep.start]) >= 0
        assert (reach_mask(m.free, list(m.room_cells(ep.goal))) & reached).any()


def test_wings_numbering_gives_wings_their_own_hundreds() -> None:
    m = annotate_file(WILLOW, AnnotateOptions(numbering="wings", start=1, prefix="3-",
                                              episodes=2)).map
    hundreds = {int(r.removeprefix("3-")) // 100 for r in m.rooms}
    assert all(r.startswith("3-") for r in m.rooms) and len(hundreds) >= 3


def test_cli_annotate_then_run_an_episode(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    plan = draw_plan(tmp_path / "plan.png")
    out = tmp_path / "maps" / "plan.yaml"
    code = main(["map", "annotate", str(plan), "--out", str(out), "--episodes", "3",
                 "--seed", "4"])
    _, err = capsys.readouterr()
    assert code == 0, err
    assert "10 rooms" in err and (tmp_path / "maps" / "plan.episodes.yaml").is_file()
    assert len(load_map(out).rooms) == 10
    code = main(["run", "--map", str(out), "--episode", "2", "--method", "signnav"])
    stdout, err = capsys.readouterr()
    assert code == 0, err
    assert "signnav on plan: reached room" in stdout


@pytest.mark.parametrize(("make", "needle"), [
    (lambda p: p / "missing.png", "no such floor-plan file"),
    (lambda p: (p / "notes.png").write_text("not an image") and p / "notes.png",
     "cannot read floor-plan image"),
    (lambda p: draw_plan(p / "box.png", rooms=False), "judge the scale from"),
])
def test_cli_annotate_errors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                          make: object, needle: str) -> None:
    plan = make(tmp_path)  # type: ignore[operator]
    code = main(["map", "annotate", str(plan), "--out", str(tmp_path / "m.yaml")])
    _, err = capsys.readouterr()
    assert code == 2
    assert needle in err and err.count("\n") == 1 and "Traceback" not in err


def test_run_episode_of_a_map_without_episodes_is_one_line(
        corridor_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["run", "--map", str(corridor_path), "--episode", "0"])
    _, err = capsys.readouterr()
    assert code == 2 and "needs the map's episodes beside it" in err and err.count("\n") == 1
