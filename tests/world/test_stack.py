"""Stacking one map a floor into a building: frames aligned, links placed, bad input refused."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from signnav.cli import main
from signnav.errors import MapFormatError
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap
from signnav.world.mapfile import load_building
from signnav.world.stack import LinkEnd, LinkSpec, parse_link, stack_levels


def _nav2(folder: Path, stem: str, free: np.ndarray, origin: tuple[float, float],
          res: float = 0.5) -> Path:
    """A trinary nav2 map: ``free`` True is white (254), else black."""
    pixels = np.where(free, 254, 0).astype(np.uint8)
    Image.fromarray(pixels, mode="L").save(folder / f"{stem}.pgm")
    (folder / f"{stem}.yaml").write_text(
        f"image: {stem}.pgm\nresolution: {res}\norigin: [{origin[0]}, {origin[1]}, 0.0]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", encoding="utf-8")
    return folder / f"{stem}.yaml"


def _room(rows: int, cols: int) -> np.ndarray:
    free = np.zeros((rows, cols), dtype=bool)
    free[1:-1, 1:-1] = True
    return free


def test_parse_link_reads_metres_and_cells() -> None:
    spec = parse_link("lift:5 1@3.25,4.5 2:7,8")
    assert spec.kind == "lift" and spec.cost == 5
    assert spec.ends == (LinkEnd(1, xy=(3.25, 4.5)), LinkEnd(2, cell=(7, 8)))


@pytest.mark.parametrize("text", ["escalator:5 1:1,1 2:1,1", "lift 1:1,1 2:1,1",
                                  "lift:0 1:1,1 2:1,1", "lift:5 1:1,1", "lift:5 1:1.5,1 2:1,1",
                                  "lift:5 1=1,1 2:1,1", ""])
def test_parse_link_refuses_what_is_not_a_link(text: str) -> None:
    with pytest.raises(MapFormatError):
        parse_link(text)


def test_floors_of_different_sizes_are_placed_by_their_frames(tmp_path: Path) -> None:
    from signnav.world.nav2 import cell_to_world, load_nav2

    # Floor 1: 10 x 12 cells at the origin; floor 2: 6 x 6 cells, 2 m east and 1 m north.
    one = load_nav2(_nav2(tmp_path, "f1", _room(10, 12), (0.0, 0.0)))
    two = load_nav2(_nav2(tmp_path, "f2", _room(6, 6), (2.0, 1.0)))
    b = stack_levels([(2, two), (1, one)], [parse_link("lift:4 1@2.75,2.25 2@2.75,2.25")],
                     name="stack")
    assert b.floors == (1, 2) and b.shape == (10, 12)
    top = b.levels[1].map
    # floor 2 sits 4 cells right and, its top being 1 + 3 m up, 10 - 2 - 6 = 2 rows down.
    assert top.kinds[2, 4] == CellKind.WALL and top.kinds[3, 5] == CellKind.FREE
    assert not top.free[:2].any() and not top.free[:, :4].any()
    (l1, c1), (l2, c2) = b.links[0].cells
    assert (l1, l2) == (0, 1) and c1 == c2
    assert cell_to_world(top, c2) == pytest.approx((2.75, 2.25))
    assert b.meta["frame"]["origin"] == [0.0, 0.0, 0.0]


def test_a_link_on_a_wall_names_the_nearest_free_cell() -> None:
    kinds = np.full((5, 5), CellKind.WALL, dtype=np.int8)
    kinds[1:4, 1:4] = CellKind.FREE
    m = GridMap(name="f", kinds=kinds)
    spec = LinkSpec("stairs", 10, (LinkEnd(1, cell=(0, 2)), LinkEnd(2, cell=(2, 2))))
    with pytest.raises(MapFormatError, match=r"link 1 \(stairs\) on floor 1: cell \[0, 2\] "
                       r"is a wall.*nearest free cell is \[1, 2\]"):
        stack_levels([(1, m), (2, m)], [spec], name="b")
    far = LinkSpec("stairs", 10, (LinkEnd(1, cell=(2, 2)), LinkEnd(3, cell=(2, 2))))
    with pytest.raises(MapFormatError, match="floor 3 is not one of the building's"):
        stack_levels([(1, m), (2, m)], [far], name="b")
    with pytest.raises(MapFormatError, match="outside"):
        stack_levels([(1, m), (2, m)], [parse_link("lift:2 1:9,9 2:2,2")], name="b")


def test_floors_without_a_frame_must_agree_in_size() -> None:
    a = GridMap(name="a", kinds=np.zeros((4, 4), dtype=np.int8))
    b = GridMap(name="b", kinds=np.zeros((4, 5), dtype=np.int8))
    with pytest.raises(MapFormatError, match="must be of one size"):
        stack_levels([(1, a), (2, b)], [], name="x")
    with pytest.raises(MapFormatError, match="given twice"):
        stack_levels([(1, a), (1, a)], [], name="x")


def test_frames_of_different_resolutions_are_refused(tmp_path: Path) -> None:
    from signnav.world.nav2 import load_nav2

    one = load_nav2(_nav2(tmp_path, "f1", _room(6, 6), (0.0, 0.0), res=0.5))
    two = load_nav2(_nav2(tmp_path, "f2", _room(6, 6), (0.0, 0.0), res=0.25))
    with pytest.raises(MapFormatError, match="share one resolution"):
        stack_levels([(1, one), (2, two)], [], name="x")
    off = load_nav2(_nav2(tmp_path, "f3", _room(6, 6), (0.2, 0.0), res=0.5))
    with pytest.raises(MapFormatError, match="fraction of a cell"):
        stack_levels([(1, one), (2, off)], [], name="x")


def _main(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_import_levels_writes_a_building_map_check_accepts(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import json

    f1 = _nav2(tmp_path, "f1", _room(10, 12), (0.0, 0.0))
    f2 = _nav2(tmp_path, "f2", _room(10, 12), (0.0, 0.0))
    out = tmp_path / "b.yaml"
    code, _, err = _main(capsys, "map", "import-levels", "--floor", f"1={f1}", "--floor",
                         f"2={f2}", "--out", str(out), "--link", "stairs:12 1:5,1 2:5,1",
                         "--link", "lift:5 1@5.25,2.25 2@5.25,2.25")
    assert code == 0, err
    assert "2 floors of 10 x 12" in err and "2 links" in err
    b = load_building(out)
    assert not isinstance(b, GridMap)
    assert [link.kind for link in b.links] == ["stairs", "lift"]
    assert b.links[1].cells[0][1] == (5, 10)
    code, text, err = _main(capsys, "map", "check", str(out), "--json")
    assert code == 0, err
    report = json.loads(text)
    assert report["floors"] == [1, 2]
    assert [link["cells"] for link in report["links"]] == [[[1, 5, 1], [2, 5, 1]],
                                                            [[1, 5, 10], [2, 5, 10]]]


@pytest.mark.parametrize(("args", "says"), [
    (["1=F1", "2=F1", "--link", "lift:5 1:0,0 2:5,5"], "is a wall"),
    (["1=F1", "2=F1", "--link", "lift:5 1:5,5 4:5,5"], "floor 4 is not one"),
    (["1=F1", "x=F1"], "FLOOR=MAP"),
    (["1=F1", "2=nowhere.yaml"], "nowhere.yaml"),
    (["1=F1", "2=SMALL"], "share one resolution"),
    (["1=F1"], "at least two floors"),
])
def test_cli_import_levels_bad_input_is_one_line_exit_2(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], says: str) -> None:
    f1 = _nav2(tmp_path, "f1", _room(10, 12), (0.0, 0.0))
    small = _nav2(tmp_path, "s", _room(4, 4), (0.0, 0.0), res=0.25)
    args = [a.replace("F1", str(f1)).replace("SMALL", str(small)) for a in args]
    args = [x for a in args for x in ((a,) if a.startswith("--") or not a[:1].isalnum()
                                      or "=" not in a else ("--floor", a))]
    out = tmp_path / "b.yaml"
    code, _, err = _main(capsys, "map", "import-levels", *args, "--out", str(out))
    assert code == 2, err
    assert says in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not out.exists()
