"""Reading plans as they come (unknown grey, nav2 thresholds, image kinds), and bad plans:
one line naming the file and what was found, exit status 2, nothing written."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from signnav.buildings.annotate import AnnotateOptions, annotate_file, read_plan
from signnav.buildings.annotate.drawn import draw_plan
from signnav.cli import main
from signnav.errors import ConfigError, MapFormatError


def save(path: Path, pixels: np.ndarray, mode: str | None = None) -> Path:
    Image.fromarray(pixels, mode=mode).save(path)
    return path


def nav2(tmp_path: Path, image: str, **keys: object) -> Path:
    doc = {"image": image, "resolution": 0.05, "origin": [0.0, 0.0, 0.0], "negate": 0,
           "occupied_thresh": 0.65, "free_thresh": 0.25, **keys}
    path = tmp_path / "map.yaml"
    path.write_text("\n".join(f"{k}: {v}" for k, v in doc.items()) + "\n")
    return path


def test_a_slam_image_with_grey_unknown_reads_the_grey_as_unknown(tmp_path: Path) -> None:
    plan = draw_plan(pixel_m=0.05, unknown_grey=205)
    src = read_plan(save(tmp_path / "slam.png", plan.image), pixel_m=0.05)
    assert not src.free[plan.image == 205].any()
    assert src.free[plan.image == 255].all()
    assert any("205" in n for n in src.notes)
    # a light grey too, and the building still annotates with a room behind every door
    light = np.where(plan.image == 205, 230, plan.image).astype(np.uint8)
    b = annotate_file(save(tmp_path / "light.png", light), AnnotateOptions(episodes=3))
    assert len(b.map.rooms) == plan.rooms
    none = read_plan(tmp_path / "light.png", unknown_grey=None)
    assert none.free[light == 230].all()


def test_a_nav2_yaml_whose_thresholds_make_unknown_free(tmp_path: Path) -> None:
    plan = draw_plan(pixel_m=0.05, unknown_grey=205)
    pgm = np.where(plan.image == 255, 254, plan.image).astype(np.uint8)
    save(tmp_path / "map.pgm", pgm)
    src = read_plan(nav2(tmp_path, "map.pgm"))
    assert not src.free[pgm == 205].any() and src.free[pgm == 254].all()
    assert "free_thresh 0.25 makes it free" in " ".join(src.notes)
    # map_server's own threshold keeps 205 unknown: nothing to undo, nothing said
    src = read_plan(nav2(tmp_path, "map.pgm", free_thresh=0.196))
    assert not src.free[pgm == 205].any() and src.notes == ()
    b = annotate_file(tmp_path / "map.yaml", AnnotateOptions(episodes=3))
    assert len(b.map.rooms) == plan.rooms
    assert b.map.meta["generator"]["scale"]["stated"] == 0.05


@pytest.mark.parametrize("kind", ["palette", "alpha", "16-bit", "rgb"])
def test_image_kinds_are_read(tmp_path: Path, kind: str) -> None:
    img = draw_plan(pixel_m=0.05, rooms_a_side=4).image
    path = tmp_path / f"{kind}.png"
    if kind == "palette":
        Image.fromarray(img).convert("P").save(path)
    elif kind == "alpha":
        rgba = np.dstack([img, img, img, np.where(img == 255, 0, 255)]).astype(np.uint8)
        Image.fromarray(rgba, mode="RGBA").save(path)
    elif kind == "16-bit":
        Image.fromarray(img.astype(np.uint16) * 257).save(path)
    else:
        Image.fromarray(np.dstack([img] * 3)).save(path)
    src = read_plan(path, pixel_m=0.05)
    assert (src.wall == (img == 0)).all() and (src.free == (img == 255)).all()


def _blank(p: Path) -> Path:
    return save(p / "blank.png", np.full((200, 300), 255, np.uint8))


def _all_wall(p: Path) -> Path:
    return save(p / "wall.png", np.zeros((200, 300), np.uint8))


def _all_free(p: Path) -> Path:
    img = np.full((200, 300), 255, np.uint8)
    img[5, 5] = 250
    return save(p / "free.png", img)


def _tiny(p: Path) -> Path:
    return save(p / "one.png", np.zeros((1, 1), np.uint8))


def _huge_header(p: Path) -> Path:
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    ihdr = struct.pack(">IIBBBBB", 100_000, 100_000, 8, 0, 0, 0, 0)
    path = p / "huge.png"
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IEND", b""))
    return path


def _truncated(p: Path) -> Path:
    good = save(p / "good.png", draw_plan(pixel_m=0.05, rooms_a_side=4).image)
    path = p / "cut.png"
    path.write_bytes(good.read_bytes()[:300])
    return path


def _empty_file(p: Path) -> Path:
    path = p / "empty.png"
    path.write_bytes(b"")
    return path


def _not_an_image(p: Path) -> Path:
    path = p / "notes.png"
    path.write_text("hello")
    return path


def _a_folder(p: Path) -> Path:
    path = p / "plan.png"
    path.mkdir()
    return path


def _unknown_everywhere(p: Path) -> Path:
    img = np.full((200, 300), 205, np.uint8)
    img[50:60, 50:250] = 0  # a wall in the unknown: no floor seen
    return save(p / "unseen.png", img)


def _palette_blank(p: Path) -> Path:
    path = p / "blank-palette.png"
    Image.fromarray(np.full((200, 300), 255, np.uint8)).convert("P").save(path)
    return path


def _sixteen_bit_blank(p: Path) -> Path:
    return save(p / "blank16.png", np.full((200, 300), 40000, np.uint16))


def _transparent(p: Path) -> Path:
    return save(p / "clear.png", np.zeros((200, 300, 4), np.uint8), mode="RGBA")


def _no_rooms(p: Path) -> Path:
    img = np.full((200, 300), 255, np.uint8)
    img[20:180, 20:24] = img[20:180, 276:280] = 0
    img[20:24, 20:280] = img[176:180, 20:280] = 0
    return save(p / "box.png", img)


def _missing_image(p: Path) -> Path:
    return nav2(p, "nowhere.pgm")


def _negative_resolution(p: Path) -> Path:
    save(p / "map.pgm", draw_plan(pixel_m=0.05, rooms_a_side=4).image)
    return nav2(p, "map.pgm", resolution=-0.05)


def _threshold_out_of_range(p: Path) -> Path:
    save(p / "map.pgm", draw_plan(pixel_m=0.05, rooms_a_side=4).image)
    return nav2(p, "map.pgm", occupied_thresh=1.5)


BAD: list[tuple[Callable[[Path], Path], str, list[str]]] = [
    (_blank, "every pixel has the same grey", []),
    (_all_wall, "every pixel has the same grey", []),
    (_all_free, "found no wall", []),
    (_tiny, "1 x 1 pixels", []),
    (_huge_header, "far too many pixels", []),
    (_truncated, "cannot read floor-plan image", []),
    (_no_rooms, "found 0 rooms", ["--pixel", "0.05"]),
    (_empty_file, "cannot read floor-plan image: found an empty file", []),
    (_not_an_image, "found 5 bytes in no image format Pillow reads", []),
    (_a_folder, "a folder, not a floor-plan file", []),
    (_unknown_everywhere, "found 0 rooms", []),
    (_palette_blank, "every pixel has the same grey (255)", []),
    (_sixteen_bit_blank, "every pixel has the same grey", []),
    (_transparent, "every pixel has the same grey (255)", []),
    (_missing_image, "nowhere.pgm", []),
    (_negative_resolution, "'resolution' (metres a cell) must be > 0", []),
    (_threshold_out_of_range, "'occupied_thresh' must be between 0 and 1", []),
]


@pytest.mark.parametrize(("make", "needle", "extra"), BAD, ids=[b[0].__name__ for b in BAD])
def test_a_bad_plan_is_one_line_and_writes_nothing(
        tmp_path: Path, capsys: pytest.CaptureFixture[str],
        make: Callable[[Path], Path], needle: str, extra: list[str]) -> None:
    plan = make(tmp_path)
    out = tmp_path / "out" / "m.yaml"
    code = main(["map", "annotate", str(plan), "--out", str(out), *extra])
    _, err = capsys.readouterr()
    assert code == 2, err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert needle in err and plan.name in err
    assert not out.parent.exists()


def test_bad_options_are_config_errors(tmp_path: Path) -> None:
    plan = save(tmp_path / "p.png", draw_plan(pixel_m=0.05, rooms_a_side=4).image)
    with pytest.raises(ConfigError, match="--door-width"):
        AnnotateOptions(door_width=0.0)
    with pytest.raises(ConfigError, match="--unknown-grey"):
        read_plan(plan, unknown_grey=300)
    with pytest.raises(ConfigError, match="--pixel"):
        read_plan(plan, pixel_m=-1.0)
    with pytest.raises(MapFormatError, match="found 8 rooms; need at least 20"):
        annotate_file(plan, AnnotateOptions(episodes=20), pixel_m=0.05)


def test_cli_options_reach_the_annotation(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    plan = save(tmp_path / "p.png", draw_plan(pixel_m=0.04, rooms_a_side=6).image)
    out = tmp_path / "m.yaml"
    code = main(["map", "annotate", str(plan), "--out", str(out), "--episodes", "3",
                 "--door-width", "0.9", "--max-room", "80", "--unknown-grey", "none",
                 "--horizon", "777", "--sign-style", "arrows"])
    _, err = capsys.readouterr()
    assert code == 0, err
    assert "scale estimated as" in err and "12 rooms" in err
    from signnav.world.mapfile import load_map

    m = load_map(out)
    assert m.meta["generator"]["scale"]["estimated"] == pytest.approx(0.04, rel=0.1)
    assert m.defaults.horizon == 777
    code = main(["map", "annotate", str(plan), "--out", str(out), "--unknown-grey", "x"])
    _, err = capsys.readouterr()
    assert code == 2 and "--unknown-grey" in err
