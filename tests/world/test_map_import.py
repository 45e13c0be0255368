"""Map imports and exports: nav2 map.yaml + PGM, floor-plan images; rendering; CLI."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

from signnav.buildings.catalog import resolve_map
from signnav.cli import main
from signnav.errors import MapFormatError
from signnav.world.cells import CellKind
from signnav.world.floorplan import load_floorplan
from signnav.world.mapfile import dumps_map, loads_map
from signnav.world.nav2 import cell_to_world, load_nav2, nav2_unknown_mask, save_nav2, world_to_cell
from tests.helpers import DATA

NAV2 = DATA / "nav2"

# (rows, cols, free, occupied, unknown, resolution, origin) of the two ROS 2 maps
NAV2_MAPS = {
    # depot's free_thresh is 0.25, so its grey 205 pixels (p = 0.196) count as free
    "depot": (307, 604, 179481, 5947, 0, 0.05, [0.0, 0.0, 0.0]),
    "tb3_sandbox": (384, 384, 7903, 870, 138683, 0.05, [-10.0, -10.0, 0.0]),
}


@pytest.mark.parametrize("name", sorted(NAV2_MAPS))
def test_nav2_map_loads_with_its_metric_frame(name: str) -> None:
    rows, cols, free, occ, unknown, res, origin = NAV2_MAPS[name]
    m = load_nav2(NAV2 / f"{name}.yaml")
    unk = nav2_unknown_mask(m)
    assert m.shape == (rows, cols)
    assert int(m.free.sum()) == free
    assert int((m.occupied & ~unk).sum()) == occ
    assert int(unk.sum()) == unknown
    assert (m.kinds[unk] == CellKind.WALL).all()  # unknown cells are walls
    assert m.meta["frame"] == {"resolution": res, "origin": origin, "source": "nav2"}
    x, y = cell_to_world(m, (rows - 1, 0))
    assert (x, y) == pytest.approx((origin[0] + res / 2, origin[1] + res / 2))
    assert world_to_cell(m, *cell_to_world(m, (17, 40))) == (17, 40)


@pytest.mark.parametrize("name", sorted(NAV2_MAPS))
def test_nav2_export_is_lossless(name: str, tmp_path: Path) -> None:
    m = load_nav2(NAV2 / f"{name}.yaml")
    image = save_nav2(m, tmp_path / f"{name}.yaml")
    original = np.asarray(Image.open(NAV2 / f"{name}.pgm"))
    assert np.array_equal(np.asarray(Image.open(image)), original)
    ours = yaml.safe_load((tmp_path / f"{name}.yaml").read_text())
    theirs = yaml.safe_load((NAV2 / f"{name}.yaml").read_text())
    for key in ("resolution", "origin", "negate", "occupied_thresh", "free_thresh"):
        assert ours[key] == pytest.approx(theirs[key])
    assert ours["mode"] == theirs.get("mode", "trinary")
    again = load_nav2(tmp_path / f"{name}.yaml")
    assert np.array_equal(again.kinds, m.kinds)
    # through the signnav-map/1 format too: the frame and unknown cells survive in meta
    via_file = loads_map(dumps_map(m))
    assert np.array_equal(nav2_unknown_mask(via_file), nav2_unknown_mask(m))
    save_nav2(via_file, tmp_path / "again.yaml")
    assert np.array_equal(np.asarray(Image.open(tmp_path / "again.pgm")),
                          np.asarray(Image.open(NAV2 / f"{name}.pgm")))


def test_nav2_negate_and_resolve_map(tmp_path: Path) -> None:
    shutil.copy(NAV2 / "tb3_sandbox.pgm", tmp_path / "neg.pgm")
    pixels = 255 - np.asarray(Image.open(tmp_path / "neg.pgm"))
    Image.fromarray(pixels.astype(np.uint8)).save(tmp_path / "neg.pgm")
    doc = yaml.safe_load((NAV2 / "tb3_sandbox.yaml").read_text())
    (tmp_path / "neg.yaml").write_text(yaml.safe_dump({**doc, "image": "neg.pgm", "negate": 1}))
    name, m = resolve_map(str(tmp_path / "neg.yaml"))
    assert name == "neg"
    assert np.array_equal(m.kinds, load_nav2(NAV2 / "tb3_sandbox.yaml").kinds)


def test_nav2_errors_are_one_line(tmp_path: Path) -> None:
    (tmp_path / "bad.yaml").write_text("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(MapFormatError, match="cannot read map image"):
        load_nav2(tmp_path / "bad.yaml")
    (tmp_path / "bad2.yaml").write_text("image: x.pgm\nresolution: fast\norigin: [0, 0, 0]\n")
    with pytest.raises(MapFormatError, match="'resolution' must be a number"):
        load_nav2(tmp_path / "bad2.yaml")


def test_floorplan_crops_downsamples_and_labels() -> None:
    m = load_floorplan(DATA / "floorplans" / "two-rooms.png",
                       sidecar=DATA / "floorplans" / "two-rooms.yaml")
    assert m.shape == (7, 9) and m.name == "two rooms"
    assert "".join(".#D"[k] for k in m.kinds[4]) == "##D###D##"
    assert m.rooms == {"101": ((4, 2),), "102": ((4, 6),)}
    assert m.defaults.start == (5, 4)
    assert m.is_free((5, 3))  # a light anti-aliasing pixel stays free


def test_floorplan_threshold_and_factor(tmp_path: Path) -> None:
    img = np.full((20, 30), 255, dtype=np.uint8)
    img[2:18, 3] = 100   # mid grey wall: dark at threshold 128, light at 90
    img[2:18, 26] = 0
    Image.fromarray(img).save(tmp_path / "p.png")
    m = load_floorplan(tmp_path / "p.png", factor=4)
    assert m.shape == (4, 6)  # 16 x 24 pixels cropped, in 4 x 4 blocks
    assert m.occupied[:, 0].all() and m.occupied[:, -1].all() and m.free[:, 1:-1].all()
    assert load_floorplan(tmp_path / "p.png", threshold=90).shape == (16, 1)


def test_cli_envs_and_render(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["envs", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows[0]["name"] == "small-h-shape"
    assert {"name", "group", "rows", "cols", "rooms", "signs", "view", "horizon"} <= set(rows[0])
    assert main(["envs"]) == 0
    assert "large-offices" in capsys.readouterr().out
    out = tmp_path / "m.png"
    assert main(["map", "render", "small-h-shape", "--out", str(out)]) == 0
    picture = np.asarray(Image.open(out).convert("RGB"))
    assert picture.shape[0] > 100 and (picture == 0).all(axis=-1).any()
    assert main(["map", "render", str(NAV2 / "tb3_sandbox.yaml"), "--out", str(out)]) == 0
    assert main(["map", "render", "no-such-env", "--out", str(out)]) == 2
    assert "no-such-env" in capsys.readouterr().err
