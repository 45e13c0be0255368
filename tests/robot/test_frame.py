"""GridFrame, Pose2D and Calibration: exact round trips, the ROS map convention, yaw."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from signnav.errors import ConfigError
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D, wrap_angle
from signnav.world.cells import Action
from signnav.world.mapfile import load_map
from signnav.world.nav2 import cell_to_world, load_nav2, world_to_cell

NAV2 = Path(__file__).parents[1] / "data" / "nav2"

finite = st.floats(-1e3, 1e3, allow_nan=False)
angles = st.floats(-10.0, 10.0, allow_nan=False)
poses = st.builds(Pose2D, finite, finite, angles)


def close(a: Pose2D, b: Pose2D, tol: float = 1e-6) -> bool:
    return math.hypot(a.x - b.x, a.y - b.y) < tol and abs(wrap_angle(a.yaw - b.yaw)) < tol


@given(poses, poses, poses)
def test_composition_is_associative_and_inverse_undoes_it(a: Pose2D, b: Pose2D,
                                                          c: Pose2D) -> None:
    assert close((a * b) * c, a * (b * c), 1e-6)
    assert close(a * a.inverse(), Pose2D(0, 0, 0), 1e-6)
    assert close(a.inverse() * (a * b), b, 1e-6)


@given(st.floats(-1e-3, 100.0), st.floats(-50, 50), st.floats(-50, 50),
       st.floats(-math.pi, math.pi), st.integers(1, 60), st.integers(1, 60), st.data())
def test_cell_pose_cell_round_trip_is_exact(res: float, x0: float, y0: float, heading: float,
                                            rows: int, cols: int, data: st.DataObject) -> None:
    if res <= 0.01:
        res = 0.05
    frame = GridFrame(rows=rows, cols=cols, resolution=res, origin_x=x0, origin_y=y0,
                      heading=heading)
    cell = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    pose = frame.cell_pose(cell)
    assert frame.cell_of(pose.x, pose.y) == cell
    r, c = frame.cell_coords(pose.x, pose.y)
    assert (r, c) == pytest.approx(cell, abs=1e-6)


def test_ros_convention_lower_left_origin_rows_flipped() -> None:
    frame = GridFrame(rows=3, cols=4, resolution=0.5, origin_x=10.0, origin_y=20.0)
    assert frame.cell_centre((2, 0)) == pytest.approx((10.25, 20.25))  # bottom-left cell
    assert frame.cell_centre((0, 3)) == pytest.approx((11.75, 21.25))  # top-right cell
    assert frame.yaw_of(Action.RIGHT) == pytest.approx(0.0)
    assert frame.yaw_of(Action.UP) == pytest.approx(math.pi / 2)
    assert frame.yaw_of(Action.LEFT) == pytest.approx(math.pi)
    assert frame.yaw_of(Action.DOWN) == pytest.approx(-math.pi / 2)
    turned = GridFrame(rows=3, cols=4, heading=math.pi / 2)
    assert turned.yaw_of(Action.RIGHT) == pytest.approx(math.pi / 2)
    for a in Action:
        assert turned.direction_of(turned.yaw_of(a) + 0.3) is a


@pytest.mark.parametrize("name", ["depot", "tb3_sandbox"])
def test_a_nav2_map_keeps_its_frame(name: str) -> None:
    grid_map = load_nav2(NAV2 / f"{name}.yaml")
    frame = GridFrame.from_map(grid_map)
    rows, cols = grid_map.shape
    rng = np.random.default_rng(0)
    for r, c in zip(rng.integers(0, rows, 50), rng.integers(0, cols, 50), strict=True):
        cell = (int(r), int(c))
        assert frame.cell_centre(cell) == pytest.approx(cell_to_world(grid_map, cell))
        assert world_to_cell(grid_map, *frame.cell_centre(cell)) == cell


def test_a_map_without_a_frame_needs_a_resolution(corridor_path: Path) -> None:
    with pytest.raises(ConfigError, match="no metric frame"):
        GridFrame.from_map(load_map(corridor_path))
    with pytest.raises(ConfigError, match="resolution must be > 0"):
        GridFrame(rows=2, cols=2, resolution=0.0)


def test_nearest_free_cell(corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    frame = GridFrame.from_map(grid_map, resolution=2.0)
    x, y = frame.cell_centre((1, 3))
    cell, off = frame.nearest_free(grid_map.free, x + 0.6, y - 1.5)  # over the door row
    assert cell == (1, 3) and off == pytest.approx(math.hypot(0.6, 1.5))


@given(poses, st.sampled_from(["up", "down", "left", "right", 37.5]))
def test_calibration_maps_the_stance_cell_onto_the_odometry_pose(odom: Pose2D,
                                                                 facing: str | float) -> None:
    frame = GridFrame(rows=9, cols=9, resolution=0.7, origin_x=-3.0, origin_y=2.0,
                      heading=0.4)
    cal = Calibration.from_stance(frame, (4, 6), facing, odom)
    stance = cal.to_grid(odom)
    assert frame.cell_of(stance.x, stance.y) == (4, 6)
    back = cal.to_odom(stance)
    assert close(back, odom, 1e-6)
    # one cell to the right in the grid is resolution metres away in odometry too
    right = cal.to_odom(frame.cell_pose((4, 7)))
    assert right.distance(odom) == pytest.approx(0.7)


def test_calibration_worked_example() -> None:
    frame = GridFrame(rows=10, cols=10, resolution=1.0)
    # standing at (9, 0) (centre 0.5, 0.5), facing up (+y), odometry reads (5, 5, 0)
    cal = Calibration.from_stance(frame, (9, 0), "up", Pose2D(5.0, 5.0, 0.0))
    goal = cal.to_odom(frame.cell_pose((8, 0), Action.UP))  # one cell up = +y of the map
    assert (goal.x, goal.y, goal.yaw) == pytest.approx((6.0, 5.0, 0.0))  # = body +x


def test_calibration_save_and_load(tmp_path: Path) -> None:
    frame = GridFrame(rows=5, cols=5, resolution=0.5)
    cal = Calibration.from_stance(frame, (2, 2), 90.0, Pose2D(1.0, -2.0, 0.3))
    cal.save(tmp_path / "cal.json")
    loaded = Calibration.load(tmp_path / "cal.json")
    assert close(loaded.odom_T_grid, cal.odom_T_grid, 1e-5)
    assert loaded.cell == (2, 2) and loaded.facing == 90.0
    (tmp_path / "bad.json").write_text('{"format": "other"}')
    with pytest.raises(ConfigError, match="not a signnav-calibration/1 file"):
        Calibration.load(tmp_path / "bad.json")
    with pytest.raises(ConfigError, match="outside"):
        Calibration.from_stance(frame, (5, 0), "up", Pose2D(0, 0, 0))
    with pytest.raises(ConfigError, match="facing must be"):
        Calibration.from_stance(frame, (1, 1), "north", Pose2D(0, 0, 0))
