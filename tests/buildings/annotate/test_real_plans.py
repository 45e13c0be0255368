"""The real plans annotate to buildings: floor all reachable, rooms inside the building,
every room numbered on a door, the scale judged right (issue 22's targets)."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest

from signnav.buildings.annotate import AnnotateOptions, annotate_file, read_plan
from signnav.buildings.checks import check_floor, check_reachable, check_signs, room_floors
from signnav.buildings.generalisation import rebuild
from signnav.buildings.generate import Building
from signnav.buildings.real import real_dir, real_entries
from signnav.planning.bfs import bfs_distances
from signnav.world.cells import CellKind
from signnav.world.episodes import load_episodes
from signnav.world.grid import reach_mask
from signnav.world.mapfile import dumps_map, load_map

PLANS = real_dir() / "plans"


@cache
def annotated(name: str) -> Building:
    return annotate_file(PLANS / name, AnnotateOptions(episodes=10, seed=5))


def assert_a_building(b: Building) -> None:
    m = b.map
    assert check_reachable(m) == [] and check_signs(m) == []
    report = check_floor(m)
    assert report.unreachable == 0
    assert report.rooms_without_door == () and report.doors_without_room == ()
    for room, cells in m.rooms.items():
        assert all(m.kinds[c] == CellKind.DOOR for c in cells), room
    reached = bfs_distances(m.free, [m.defaults.start]) >= 0
    for ep in b.episodes:
        assert reached[ep.start]
        assert (reach_mask(m.free, list(m.room_cells(ep.goal))) & reached).any()
    assert m.defaults.horizon is not None and m.defaults.horizon >= 2 * int(reached.sum())


@pytest.mark.slow
def test_the_aws_hospital_keeps_its_outside_out() -> None:
    b = annotated("hospital-aws.yaml")
    assert_a_building(b)
    m = b.map
    assert len(m.rooms) >= 18  # its wards, the rooms of the middle blocks, the corners
    # every room's floor and door lies on what the map saw as floor (254), not on the
    # unknown grey outside that the yaml's free_thresh calls free
    source = read_plan(PLANS / "hospital-aws.yaml")
    f = int(m.meta["generator"]["factor"])
    frame = m.meta["frame"]
    res, (x0, y0, _yaw) = float(frame["resolution"]), frame["origin"]
    left = round((x0 - (-13.4)) / 0.05)
    top = source.free.shape[0] - round((y0 - (-35.7)) / 0.05) - m.shape[0] * f
    assert res == pytest.approx(0.05 * f)
    floors = room_floors(m)
    inside = source.free
    for k, (room, cells) in enumerate(m.rooms.items(), start=1):
        rr, cc = np.nonzero(floors == k)
        rr, cc = np.append(rr, cells[0][0]), np.append(cc, cells[0][1])
        py, px = top + rr * f + f // 2, left + cc * f + f // 2
        share = inside[py.clip(0, inside.shape[0] - 1), px.clip(0, inside.shape[1] - 1)].mean()
        assert share >= 0.5, room
    notes = " ".join(m.meta["generator"]["notes"])
    assert "read grey 205 as unknown" in notes


@pytest.mark.slow
def test_the_willow_slam_map() -> None:
    b = annotated("willow-2010-02-18-0.10.yaml")
    assert_a_building(b)
    assert len(b.map.rooms) >= 28


@pytest.mark.slow
def test_the_stage_hospital_drawing_without_a_scale(stage_plan: Path) -> None:
    b = annotate_file(stage_plan, AnnotateOptions(episodes=10, seed=5))
    assert_a_building(b)
    m = b.map
    assert len(m.rooms) >= 60
    scale = m.meta["generator"]["scale"]
    assert scale["stated"] is None
    assert scale["estimated"] == pytest.approx(0.045, rel=0.15)
    # the outside (most of the white page) is dropped, not made a room
    assert m.meta["generator"]["dropped_m2"]["outside"] > 1000


@pytest.mark.slow
@pytest.mark.parametrize("entry", real_entries(), ids=lambda e: e.name)
def test_the_real_suite_rebuilds_identically(entry: object, tmp_path: Path) -> None:
    name = entry.name  # type: ignore[attr-defined]
    rebuild((name,), out=tmp_path, root=real_dir())
    built = (tmp_path / f"{name}.map.yaml").read_text(encoding="utf-8")
    assert built == (real_dir() / f"{name}.map.yaml").read_text(encoding="utf-8")
    assert load_episodes(tmp_path / f"{name}.episodes.yaml").episodes == \
        load_episodes(real_dir() / f"{name}.episodes.yaml").episodes
    m = load_map(real_dir() / f"{name}.map.yaml")
    assert dumps_map(m) == built
