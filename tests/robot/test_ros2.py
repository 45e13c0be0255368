"""The ROS 2 adapter against a fake rosbridge (JSON over a WebSocket on 127.0.0.1)."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("roslibpy")
pytest.importorskip("websockets")

from signnav.cli import main
from signnav.errors import RobotError
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import deploy
from signnav.robot.ros2 import Ros2Robot, pose_of_message
from signnav.world.mapfile import load_map
from tests.helpers import free_port

from .fake_rosbridge import FakeRosbridge


def robot(bridge: FakeRosbridge, **kw: object) -> Ros2Robot:
    return Ros2Robot("127.0.0.1", bridge.port, connect_timeout_s=5.0, **kw)  # type: ignore[arg-type]


def test_navigate_to_pose_goal_feedback_result_and_amcl_pose() -> None:
    with FakeRosbridge(start=(1.0, 2.0, 0.0)) as bridge, robot(bridge) as r:
        assert r.pose() == pytest.approx(Pose2D(1.0, 2.0, 0.0))
        result = r.go_to(Pose2D(3.0, 2.5, math.pi / 2), timeout=5.0)
        assert result.reached, result.detail
        assert r.pose().x == pytest.approx(3.0) and r.pose().yaw == pytest.approx(math.pi / 2)
        assert r.feedback == [{"distance_remaining": 0.5}]
    (sub,) = bridge.ops("subscribe")
    assert sub["topic"] == "/amcl_pose"
    (goal,) = bridge.ops("send_action_goal")
    assert goal["action"] == "/navigate_to_pose"
    assert goal["action_type"] == "nav2_msgs/action/NavigateToPose"
    pose = goal["args"]["pose"]
    assert pose["header"]["frame_id"] == "map"
    assert pose["pose"]["position"] == {"x": 3.0, "y": 2.5, "z": 0.0}
    assert pose_of_message(pose["pose"]).yaw == pytest.approx(math.pi / 2)
    assert bridge.ops("unsubscribe")


def test_a_goal_that_does_not_finish_is_cancelled() -> None:
    with FakeRosbridge(hang=True) as bridge, robot(bridge) as r:
        result = r.go_to(Pose2D(1.0, 0.0, 0.0), timeout=0.3)
        assert not result.reached and "cancelled" in result.detail
    (goal,) = bridge.ops("send_action_goal")
    (cancel,) = bridge.ops("cancel_action_goal")
    assert cancel["id"] == goal["id"] and cancel["action"] == "/navigate_to_pose"


def test_an_aborted_goal_is_not_reached() -> None:
    with FakeRosbridge(abort=True) as bridge, robot(bridge) as r:
        result = r.go_to(Pose2D(1.0, 0.0, 0.0), timeout=5.0)
        assert not result.reached and "status 6" in result.detail


def test_pose_from_the_tf_chain_map_odom_base_link() -> None:
    with FakeRosbridge(start=(4.0, -1.0, 1.0), pose_source="tf") as bridge, \
            robot(bridge, pose_source="tf") as r:
        pose = r.pose()
        assert (pose.x, pose.y, pose.yaw) == pytest.approx((4.0, -1.0, 1.0))
    assert bridge.ops("subscribe")[0]["topic"] == "/tf"


def test_the_deployment_loop_drives_nav2_to_the_room(corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    frame = GridFrame.from_map(grid_map, resolution=0.5, origin=(10.0, 5.0), heading=0.3)
    start = frame.cell_pose((1, 1))
    with FakeRosbridge(start=(start.x, start.y, start.yaw)) as bridge, robot(bridge) as r:
        result = deploy(r, grid_map, "Go to room 103", frame=frame,
                        calibration=Calibration.identity(), method="frontier")
    assert result.success and result.path[0] == (1, 1) and result.path[-1] == (1, 4)
    goals = bridge.ops("send_action_goal")
    assert len(goals) == result.moves == 3
    last = goals[-1]["args"]["pose"]["pose"]["position"]
    x, y = frame.cell_centre((1, 4))
    assert (last["x"], last["y"]) == pytest.approx((x, y))


def test_an_unreachable_bridge_is_a_robot_error() -> None:
    with pytest.raises(RobotError, match=r"cannot reach rosbridge at ws://127\.0\.0\.1:"), \
            Ros2Robot("127.0.0.1", free_port(), connect_timeout_s=0.5):
        pass


def test_cli_unreachable_bridge_is_one_line_exit_2(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    cfg = tmp_path / "robot.yaml"
    cfg.write_text(f"""format: signnav-robot/1
map: small-h-shape
frame: {{resolution: 1.0}}
calibration: {{cell: [5, 3]}}
robot:
  ros2: {{host: 127.0.0.1, port: {free_port()}, connect_timeout_s: 0.5}}
""")
    code = main(["deploy", "--config", str(cfg), "--goal", "Go to room 10", "--robot", "ros2",
                 "--log", str(tmp_path / "deploy.jsonl")])
    out, err = capsys.readouterr()
    assert code == 2 and err.count("\n") == 1 and "cannot reach rosbridge" in err, err
    assert "Traceback" not in out + err


# -- cameras: sensor_msgs/Image, CameraInfo and depth over rosbridge ---------------------
def camera_feed(broken: str = "") -> object:
    """The fake bridge's camera: what the robot at its map pose sees of the wall map, as
    rosbridge JSON; ``broken`` spoils one message as a faulty driver would."""
    from .camera_world import render, rig, ros_messages, wall_map

    m = wall_map()
    frame, camera = GridFrame.from_map(m), rig(m)

    def feed(pose: tuple[float, float, float]) -> dict[str, object]:
        msgs = ros_messages(*render(camera, frame, Pose2D(*pose)))
        if broken == "data":
            msgs["/camera/image_raw"]["data"] = msgs["/camera/image_raw"]["data"][:400]
        elif broken == "encoding":
            msgs["/camera/image_raw"]["encoding"] = "yuv422_yuy2"
        elif broken == "info":
            msgs["/camera/camera_info"]["k"] = [1.0, 2.0]
        return msgs  # type: ignore[return-value]
    return feed


def test_camera_topics_give_the_picture_its_depth_and_intrinsics() -> None:
    from signnav.robot.ros2 import Ros2Camera

    from .camera_world import STAND, render, rig, wall_map

    m = wall_map()
    frame = GridFrame.from_map(m)
    pose = frame.cell_pose(STAND)
    start = (pose.x, pose.y, math.pi / 2)
    with FakeRosbridge(start=start, camera=camera_feed()) as bridge, \
            robot(bridge, cameras=[Ros2Camera()]) as r:
        for _ in range(50):  # the camera's first messages arrive after the pose
            capture = r.images()
            if capture.images:
                break
            time.sleep(0.1)
    (shot,) = capture.images
    image, depth, focal = render(rig(m), frame, Pose2D(*start))
    assert np.array_equal(shot.image, image)
    assert shot.depth_m is not None
    assert np.allclose(np.nan_to_num(shot.depth_m, posinf=0.0), np.nan_to_num(
        np.where(np.isfinite(depth), depth, 0.0)))
    assert (shot.fx, shot.cx, shot.cy) == pytest.approx((focal, 320.0, 180.0))
    assert shot.pose.yaw == pytest.approx(math.pi / 2)
    topics = {s["topic"]: s for s in bridge.ops("subscribe")}
    assert topics["/camera/image_raw"]["type"] == "sensor_msgs/msg/Image"
    assert topics["/camera/camera_info"]["type"] == "sensor_msgs/msg/CameraInfo"
    assert topics["/camera/depth/image_raw"]["queue_length"] == 1


@pytest.mark.parametrize(("broken", "needle"), [
    ("data", "bytes with step"),
    ("encoding", "encoding 'yuv422_yuy2' is not read"),
    ("info", "k must be the 9 numbers"),
])
def test_a_broken_camera_message_is_a_skipped_reading_not_a_fault(broken: str,
                                                                  needle: str) -> None:
    from signnav.robot.ros2 import Ros2Camera

    with FakeRosbridge(start=(8.5, 3.5, math.pi / 2), camera=camera_feed(broken)) as bridge, \
            robot(bridge, cameras=[Ros2Camera()]) as r:
        for _ in range(50):
            capture = r.images()
            if "nothing received yet" not in " ".join(capture.skipped):
                break
            time.sleep(0.1)
        assert not capture.images and needle in capture.skipped[0], capture.skipped
        assert r.pose().x == pytest.approx(8.5)  # the robot goes on: not a fault
        assert r.go_to(Pose2D(8.5, 4.5, math.pi / 2), timeout=5.0).reached


def test_a_camera_that_sends_nothing_is_a_skipped_reading() -> None:
    from signnav.robot.ros2 import Ros2Camera

    with FakeRosbridge() as bridge, robot(bridge, cameras=[Ros2Camera(depth=None)]) as r:
        capture = r.images()
    assert capture.images == ()
    assert capture.skipped == ("/camera/image_raw: nothing received yet",)


@pytest.mark.slow
def test_a_nav2_deployment_reads_room_plates_through_its_camera(tmp_path: Path) -> None:
    from signnav.robot.ros2 import Ros2Camera

    from .camera_world import DOOR, ROOM, read_to_the_room, wall_map

    m = wall_map()
    frame = GridFrame.from_map(m)
    start = frame.cell_pose((6, 8))
    with FakeRosbridge(start=(start.x, start.y, math.pi / 2), camera=camera_feed()) as bridge, \
            robot(bridge, cameras=[Ros2Camera()]) as r:
        for _ in range(50):
            if r.images().images:
                break
            time.sleep(0.1)
        result, events = read_to_the_room(r, m, frame, tmp_path / "ros.jsonl")
    reads = [e for e in events if e["event"] == "read"]
    assert any(e["room"] == ROOM and e["cell"] == list(DOOR) for e in reads), reads
    assert result.success
