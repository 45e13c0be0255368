"""A robot's camera images: from the SDKs' messages to frames of the grid, read in a
deployment (Spot's image_pb2 responses; sensor_msgs over the fake rosbridge)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from signnav.errors import ConfigError, RobotError
from signnav.robot.calibration import Calibration
from signnav.robot.camera import CameraImage, Capture, image_frame, upright_turns
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import deploy
from signnav.robot.sim import SimulatedRobot

from .camera_world import (
    DOOR,
    ROOM,
    SENSOR,
    STAND,
    facing_up,
    read_to_the_room,
    render,
    rig,
    spot_responses,
    wall_map,
)


@pytest.fixture(scope="module")
def world() -> tuple[Any, GridFrame, Any]:
    m = wall_map()
    return m, GridFrame.from_map(m), rig(m)


def shot_at(world: tuple[Any, GridFrame, Any], pose: Pose2D, **kw: Any) -> CameraImage:
    _, frame, camera = world
    image, depth, focal = render(camera, frame, pose)
    h, w = image.shape[:2]
    return CameraImage(name="cam", image=image, depth_m=depth, fx=focal, fy=focal, cx=w / 2,
                       cy=h / 2, pose=pose, **kw)


# -- frames of the grid ---------------------------------------------------------------------
def test_an_image_becomes_the_frame_the_simulator_would_render_there(world: Any) -> None:
    _, frame, camera = world
    pose = facing_up(frame, STAND)
    odom_T_grid = Pose2D(3.0, -1.0, 0.4)  # the robot's odometry is not the map's frame
    cal = Calibration(odom_T_grid=odom_T_grid)
    shot = shot_at(world, pose)
    shot = CameraImage(**{**{f: getattr(shot, f) for f in shot.__dataclass_fields__},
                          "pose": cal.to_odom(pose)})
    got = image_frame(shot, camera=0, frame=frame, calibration=cal, range_m=12.0)
    sim = camera.frame_at(STAND[1] + 0.5, STAND[0] + 0.5, -math.pi / 2)
    assert (got.x, got.y) == pytest.approx((sim.x, sim.y))
    assert math.cos(got.yaw - sim.yaw) == pytest.approx(1.0)
    assert got.fov == pytest.approx(90.0) and got.z_m == pytest.approx(1.3)
    assert np.array_equal(got.full, sim.image)
    finite = np.isfinite(sim.depth)
    assert np.allclose(got.depth[finite], sim.depth[finite], atol=1e-3)


def test_an_off_centre_principal_point_and_oblong_pixels_are_made_ideal(world: Any) -> None:
    _, frame, _ = world
    shot = shot_at(world, facing_up(frame, STAND))
    ideal = image_frame(shot, camera=0, frame=frame, calibration=Calibration.identity(),
                        range_m=12.0)
    h, w = shot.image.shape[:2]
    # 40 more columns on the right: the principal point is off the picture's centre.
    wide = np.pad(shot.image, ((0, 0), (0, 40), (0, 0)), constant_values=90)
    assert shot.depth_m is not None
    wide_depth = np.pad(shot.depth_m, ((0, 0), (0, 40)), constant_values=1.0)
    # Every row twice: pixels half as tall as wide (fy = 2 fx).
    tall = np.repeat(wide, 2, axis=0)
    tall_depth = np.repeat(wide_depth, 2, axis=0)
    odd = CameraImage(name="odd", image=tall, depth_m=tall_depth, fx=shot.fx, fy=2 * shot.fy,
                      cx=w / 2, cy=h, pose=shot.pose)
    got = image_frame(odd, camera=0, frame=frame, calibration=Calibration.identity(),
                      range_m=12.0)
    assert got.full.shape == ideal.full.shape
    assert np.array_equal(got.full, ideal.full)
    assert got.fov == pytest.approx(ideal.fov)


@pytest.mark.parametrize("k", [0, 1, 2, 3])
def test_a_camera_on_its_side_or_upside_down_is_stood_upright(world: Any, k: int) -> None:
    _, frame, _ = world
    shot = shot_at(world, facing_up(frame, STAND))
    ideal = image_frame(shot, camera=0, frame=frame, calibration=Calibration.identity(),
                        range_m=12.0)
    assert shot.depth_m is not None
    turned = np.ascontiguousarray(np.rot90(shot.image, -k))
    h, w = turned.shape[:2]
    got = image_frame(CameraImage(name="turned", image=turned,
                                  depth_m=np.rot90(shot.depth_m, -k), fx=shot.fx, fy=shot.fy,
                                  cx=w / 2, cy=h / 2, pose=shot.pose, turns=k),
                      camera=0, frame=frame, calibration=Calibration.identity(), range_m=12.0)
    assert np.array_equal(got.full, ideal.full)


def test_upright_turns_follow_where_the_cameras_axes_point() -> None:
    assert upright_turns((1, 0, 0), (0, 0, -1)) == 0  # image down is the world's down
    assert upright_turns((0, 0, -1), (0, 1, 0)) == 3  # image right is down
    assert upright_turns((0, 0, 1), (0, -1, 0)) == 1  # image right is up
    assert upright_turns((-1, 0, 0), (0, 0, 1)) == 2  # upside down


@pytest.mark.parametrize(("change", "needle"), [
    ({"image": np.zeros((4, 4, 3), dtype=np.uint8)}, "too small"),
    ({"image": np.zeros((64, 64), dtype=np.float32)}, "uint8"),
    ({"fx": float("nan")}, "fx is not finite"),
    ({"cx": 900.0}, "do not fit"),
    ({"fx": 0.0}, "do not fit"),
    ({"pose": Pose2D(float("inf"), 0.0, 0.0)}, "pose is not finite"),
    ({"depth_m": np.zeros(5, dtype=np.float32)}, "depth"),
])
def test_an_image_that_cannot_be_a_frame_is_one_line(world: Any, change: dict[str, Any],
                                                      needle: str) -> None:
    _, frame, _ = world
    shot = shot_at(world, facing_up(frame, STAND))
    bad = CameraImage(**{**{f: getattr(shot, f) for f in shot.__dataclass_fields__}, **change})
    with pytest.raises(RobotError, match=needle):
        image_frame(bad, camera=0, frame=frame, calibration=Calibration.identity(),
                    range_m=12.0)


# -- Spot: bosdyn image_pb2 ---------------------------------------------------------------
bosdyn = pytest.importorskip("bosdyn.client")


@pytest.mark.parametrize("sideways", [False, True])
def test_a_spot_image_response_gives_pixels_depth_intrinsics_and_pose(
        world: Any, sideways: bool) -> None:
    from signnav.robot.spot import camera_image

    _, frame, camera = world
    body = facing_up(frame, STAND)
    image, depth, focal = render(camera, frame, body)
    visual, depth_resp = spot_responses(image, depth, focal, body, sideways=sideways)
    shot = camera_image(visual, depth_resp)
    assert shot.name == "frontleft_fisheye_image"
    assert shot.fx == pytest.approx(focal) and shot.turns == (3 if sideways else 0)
    assert (shot.pose.x, shot.pose.y) == pytest.approx((body.x, body.y))
    assert math.cos(shot.pose.yaw - body.yaw) == pytest.approx(1.0)
    assert shot.pitch == pytest.approx(0.0, abs=1e-9)
    assert shot.height_m == pytest.approx(1.3)  # 0.8 m above the body, 0.5 m above gpe
    got = image_frame(shot, camera=0, frame=frame, calibration=Calibration.identity(),
                      range_m=12.0)
    assert np.array_equal(got.full, image)  # upright again, pixel for pixel
    finite = np.isfinite(depth[0]) & (depth[0] < 12)
    preview_cols = (np.arange(got.depth.size) / got.scale).astype(int)
    assert np.allclose(got.depth[finite[preview_cols]], depth[0][preview_cols][
        finite[preview_cols]], atol=2e-3)  # millimetres, as DEPTH_U16 carries them


def test_a_jpeg_picture_decodes(world: Any) -> None:
    from signnav.robot.spot import camera_image

    _, frame, camera = world
    body = facing_up(frame, STAND)
    image, depth, focal = render(camera, frame, body)
    visual, depth_resp = spot_responses(image, depth, focal, body, jpeg=True)
    shot = camera_image(visual, depth_resp)
    assert shot.image.shape == image.shape
    assert np.abs(shot.image.astype(int) - image).mean() < 4  # JPEG at quality 95


@pytest.mark.parametrize(("breakage", "needle"), [
    ("status", "STATUS_IMAGE_DATA_ERROR"),
    ("truncated", "bytes of data"),
    ("jpeg", "does not decode"),
    ("no-intrinsics", "no camera model"),
    ("no-transform", "no odom"),
    ("depth-as-picture", "not a DEPTH_U16"),
])
def test_a_broken_spot_response_is_one_line(world: Any, breakage: str, needle: str) -> None:
    from bosdyn.api import image_pb2

    from signnav.robot.spot import camera_image

    _, frame, camera = world
    body = facing_up(frame, STAND)
    visual, depth_resp = spot_responses(*render(camera, frame, body), body)
    if breakage == "status":
        visual.status = image_pb2.ImageResponse.STATUS_IMAGE_DATA_ERROR
    elif breakage == "truncated":
        visual.shot.image.data = visual.shot.image.data[:1000]
    elif breakage == "jpeg":
        visual.shot.image.format = image_pb2.Image.FORMAT_JPEG
        visual.shot.image.data = b"\xff\xd8 not a jpeg"
    elif breakage == "no-intrinsics":
        visual.source.ClearField("pinhole")
    elif breakage == "no-transform":
        visual.shot.frame_name_image_sensor = "nowhere"
    else:
        depth_resp.shot.image.CopyFrom(visual.shot.image)
    with pytest.raises(RobotError, match=needle):
        camera_image(visual, depth_resp)


# -- a deployment that reads through the robot's cameras --------------------------------------
class CameraSim(SimulatedRobot):
    """A simulated robot with one camera looking ahead; ``faults`` per call of images():
    "ok", "broken" (a picture of the wrong size), "none" (the service failed)."""

    def __init__(self, world: Any, start: Pose2D, faults: list[str] | None = None) -> None:
        super().__init__(start)
        self.world = world
        self.image_faults = list(faults or [])
        self.calls = 0

    def images(self) -> Capture:
        self.calls += 1
        fault = self.image_faults.pop(0) if self.image_faults else "ok"
        if fault == "none":
            raise RobotError("image service unavailable")
        shot = shot_at(self.world, self.true_pose)
        if fault == "broken":
            shot = CameraImage(**{**{f: getattr(shot, f) for f in shot.__dataclass_fields__},
                                  "cx": 5000.0})
        return Capture(images=(shot,), skipped=("back camera: nothing received yet",))


def test_a_robot_without_cameras_cannot_read_its_cameras(world: Any) -> None:
    m, frame, _ = world
    robot = SimulatedRobot(facing_up(frame, STAND))
    with pytest.raises(ConfigError, match="has none"):
        deploy(robot, m, f"Go to room {ROOM}", frame=frame, calibration=Calibration.identity(),
               perception="ocr", sensor=SENSOR)


@pytest.mark.slow
def test_a_deployment_reads_the_plate_through_the_cameras_and_skips_broken_images(
        world: Any, tmp_path: Path) -> None:
    m, frame, _ = world
    robot = CameraSim(world, facing_up(frame, (6, 8)), faults=["none", "broken", "ok"])
    with robot:
        result, events = read_to_the_room(robot, m, frame, tmp_path / "deploy.jsonl")
    start = next(e for e in events if e["event"] == "start")
    assert start["perception"] == "ocr:engine=rapidocr"
    skipped = [e for e in events if e["event"] == "skipped-reading"]
    assert any("image service unavailable" in e["why"] and e["step"] == 1 for e in skipped)
    assert any("do not fit" in e["why"] and e["step"] == 2 for e in skipped)
    assert any("back camera" in e["why"] for e in skipped)
    reads = [e for e in events if e["event"] == "read"]
    assert reads and all(e["step"] >= 3 for e in reads)
    assert any(e["room"] == ROOM and e["cell"] == list(DOOR) and 0 < e["confidence"] <= 1
               for e in reads)
    assert result.success, result.reason
