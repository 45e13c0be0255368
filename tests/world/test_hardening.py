"""Hostile input to the world's loaders and the observation: files that are not UTF-8, YAML
nested too deeply, views larger than the map, decompression bombs, long room ids, nav2
values out of range."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from signnav.errors import ConfigError, MapFormatError
from signnav.text.rooms import parse_room
from signnav.world.env import NavEnv
from signnav.world.mapfile import load_map, loads_map
from signnav.world.nav2 import load_nav2
from signnav.world.observation import MAX_VIEW, fit_view
from tests.helpers import CORRIDOR as MAP
from tests.helpers import cli, one_error


# -- 3. input that is not UTF-8 -----------------------------------------------------------
def test_a_map_that_is_not_utf8_is_one_line(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes(MAP.read_bytes().replace(b"Small corridor", "Flur für".encode("latin-1")))
    with pytest.raises(MapFormatError, match=r"latin1.yaml:2: map file is not UTF-8 text"):
        load_map(bad)
    for argv in (["map", "check", str(bad)], ["run", "--map", str(bad), "--goal", "103"]):
        assert "not UTF-8" in one_error(*cli(capsys, *argv)[::2])


def test_yaml_nested_too_deeply_is_a_map_error() -> None:
    with pytest.raises(MapFormatError, match="nest"):  # libyaml: "maximum nesting depth"
        loads_map("format: signnav-map/1\nmeta: " + "[" * 20000 + "]" * 20000 + "\n")


# -- 6. sizes -----------------------------------------------------------------------------
def test_a_view_larger_than_the_map_is_cut_with_a_note(
        capsys: pytest.CaptureFixture[str]) -> None:
    grid_map = load_map(MAP)  # 3 x 9
    assert fit_view(1001, grid_map.shape) == 17
    assert fit_view(3, grid_map.shape) == 3
    big = NavEnv(grid_map, view=1001)
    small = NavEnv(grid_map, view=17)
    a, _ = big.reset(seed=0, options={"start": (1, 1), "goal": "103"})
    b, _ = small.reset(seed=0, options={"start": (1, 1), "goal": "103"})
    assert np.array_equal(a["occupancy"], b["occupancy"])
    with pytest.raises(ConfigError, match=f"at most {MAX_VIEW}"):
        fit_view(MAX_VIEW + 2, (500, 500))
    code, _, err = cli(capsys, "run", "--map", str(MAP), "--goal", "103", "--view", "1001")
    assert code == 0
    assert err == ("signnav: note: --view 1001 is simulated as 17: a 17 x 17 window already "
                   "sees all of the 3 x 9 map\n")


def test_a_decompression_bomb_is_refused(tmp_path: Path) -> None:
    Image.fromarray(np.full((200, 200), 254, dtype=np.uint8)).save(tmp_path / "m.png")
    (tmp_path / "m.yaml").write_text("image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n",
                                     encoding="utf-8")
    assert load_nav2(tmp_path / "m.yaml").shape == (200, 200)
    import signnav.world.yamlio as yamlio

    limit = yamlio.MAX_IMAGE_PIXELS
    try:
        yamlio.MAX_IMAGE_PIXELS = 100 * 100
        with pytest.raises(MapFormatError, match="200 x 200 pixels; signnav reads at most"):
            load_nav2(tmp_path / "m.yaml")
    finally:
        yamlio.MAX_IMAGE_PIXELS = limit
    (tmp_path / "junk.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\x00" * 64)
    (tmp_path / "j.yaml").write_text("image: junk.png\nresolution: 0.05\norigin: [0, 0, 0]\n",
                                     encoding="utf-8")
    with pytest.raises(MapFormatError, match="cannot read map image"):
        load_nav2(tmp_path / "j.yaml")


def test_long_room_ids_are_refused_and_long_numbers_are_no_numbers() -> None:
    text = MAP.read_text(encoding="utf-8").replace('room: "101"', f'room: "{"1" * 5000}"')
    with pytest.raises(MapFormatError, match="room id is 5000 characters long"):
        loads_map(text)
    room = parse_room("1" * 400)
    assert room.number is None and math.isnan(room.key)
    assert parse_room("641A").number == 641


# -- 7. values accepted that should not be ------------------------------------------------
@pytest.mark.parametrize(("extra", "needle"), [
    ("resolution: 0", "'resolution' (metres a cell) must be > 0"),
    ("resolution: -0.05", "must be > 0"),
    ("resolution: .nan", "'resolution' must be a number"),
    ("occupied_thresh: 0.1\nfree_thresh: 0.5", "'free_thresh' (0.5) must be below"),
    ("occupied_thresh: 1.5", "'occupied_thresh' must be between 0 and 1"),
    ("negate: 7", "'negate' must be 0 or 1 (got 7)"),
])
def test_nav2_values_are_checked(tmp_path: Path, extra: str, needle: str) -> None:
    Image.fromarray(np.full((5, 5), 254, dtype=np.uint8)).save(tmp_path / "m.png")
    lines = {"image": "m.png", "resolution": "0.05", "origin": "[0, 0, 0]"}
    for line in extra.splitlines():
        key, _, value = line.partition(": ")
        lines[key] = value
    (tmp_path / "m.yaml").write_text("".join(f"{k}: {v}\n" for k, v in lines.items()),
                                     encoding="utf-8")
    with pytest.raises(MapFormatError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        load_nav2(tmp_path / "m.yaml")

