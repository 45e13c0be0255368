"""ROS 2: a bridge publishing NaN, inf or malformed poses sends no NavigateToPose goal from
them, and a message handler that fails stops the run in one line (issue 30 item 1)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("roslibpy")
pytest.importorskip("websockets")

from signnav.cli import main
from signnav.errors import ConfigError, RobotError
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame
from signnav.robot.loop import deploy
from signnav.robot.ros2 import Ros2Robot, pose_of_message
from signnav.world.mapfile import load_map

from .fake_rosbridge import FakeRosbridge

NAN, INF = float("nan"), float("inf")
Q = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}


def amcl(position: Any, orientation: Any = Q) -> dict[str, Any]:
    return {"header": {"frame_id": "map"},
            "pose": {"pose": {"position": position, "orientation": orientation},
                     "covariance": [0.0] * 36}}


#: What a broken sensor or bridge may publish on /amcl_pose.
BAD_AMCL = {
    "nan x": amcl({"x": NAN, "y": 0.0, "z": 0.0}),
    "inf y": amcl({"x": 0.0, "y": INF, "z": 0.0}),
    "nan yaw": amcl({"x": 0.0, "y": 0.0, "z": 0.0}, {"x": 0.0, "y": 0.0, "z": NAN, "w": 1.0}),
    "null x": amcl({"x": None, "y": 0.0, "z": 0.0}),
    "string x": amcl({"x": "1.0", "y": 0.0, "z": 0.0}),
    "no position": amcl(None),
    "zero quaternion": amcl({"x": 0.0, "y": 0.0, "z": 0.0},
                            {"x": 0.0, "y": 0.0, "z": 0.0, "w": 0.0}),
    "pose is a string": {"header": {}, "pose": "nope"},
    "no pose": {"header": {}},
    "a list": [1, 2, 3],
}
BAD_TF = {
    "nan translation": {"transforms": [
        {"header": {"frame_id": "map"}, "child_frame_id": "base_link",
         "transform": {"translation": {"x": NAN, "y": 0.0, "z": 0.0}, "rotation": Q}}]},
    "transforms not a list": {"transforms": "nope"},
    "no child frame": {"transforms": [{"header": {"frame_id": "map"},
                                       "transform": {"translation": {}, "rotation": Q}}]},
}


def robot(bridge: FakeRosbridge, **kw: Any) -> Ros2Robot:
    return Ros2Robot("127.0.0.1", bridge.port, connect_timeout_s=3.0, **kw)


@pytest.fixture
def corridor(corridor_path: Path) -> tuple[Any, GridFrame]:
    grid_map = load_map(corridor_path)
    return grid_map, GridFrame.from_map(grid_map, resolution=0.5, origin=(10.0, 5.0),
                                        heading=0.3)


@pytest.mark.parametrize("name", sorted(BAD_AMCL))
def test_a_bad_first_pose_sends_no_goal(name: str) -> None:
    with FakeRosbridge(bad_pose=BAD_AMCL[name]) as bridge:
        with pytest.raises(RobotError) as info, robot(bridge):
            pass
        assert bridge.ops("send_action_goal") == []
    assert "\n" not in str(info.value) and "/amcl_pose" in str(info.value)


@pytest.mark.parametrize("name", sorted(BAD_AMCL))
def test_a_pose_gone_bad_after_the_first_goal_sends_no_more(
        name: str, corridor: tuple[Any, GridFrame]) -> None:
    grid_map, frame = corridor
    start = frame.cell_pose((1, 1))
    with FakeRosbridge(start=(start.x, start.y, start.yaw), bad_pose=BAD_AMCL[name],
                       bad_after=1) as bridge:
        with pytest.raises(RobotError, match="/amcl_pose"), robot(bridge) as r:
            deploy(r, grid_map, "Go to room 103", frame=frame,
                   calibration=Calibration.identity(), method="frontier")
        # the first goal went out from the good pose; none from the bad one
        assert len(bridge.ops("send_action_goal")) == 1


@pytest.mark.parametrize("name", sorted(BAD_TF))
def test_a_bad_transform_sends_no_goal(name: str) -> None:
    with FakeRosbridge(pose_source="tf", bad_pose=BAD_TF[name]) as bridge:
        with pytest.raises(RobotError, match="/tf"), robot(bridge, pose_source="tf"):
            pass
        assert bridge.ops("send_action_goal") == []


def _ros2_config(tmp_path: Path, port: int, corridor_path: Path) -> Path:
    config = tmp_path / "robot.yaml"
    config.write_text(f"""format: signnav-robot/1
map: {corridor_path}
frame: {{resolution: 0.5, origin: [10.0, 5.0], heading_deg: 0.0}}
calibration: {{identity: true}}
policy: {{method: frontier}}
robot:
  ros2: {{host: 127.0.0.1, port: {port}, connect_timeout_s: 3}}
""")
    return config


@pytest.mark.parametrize("name", ["nan x", "pose is a string", "zero quaternion"])
def test_through_deploy_a_bad_pose_is_one_line_and_exit_2(
        name: str, tmp_path: Path, corridor_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    with FakeRosbridge(start=(10.75, 5.75, 0.0), bad_pose=BAD_AMCL[name],
                       bad_after=1) as bridge:
        config = _ros2_config(tmp_path, bridge.port, corridor_path)
        code = main(["deploy", "--config", str(config), "--robot", "ros2", "--goal",
                     "Go to room 103", "--start", "1,1", "--log", str(tmp_path / "deploy.jsonl")])
        out, err = capsys.readouterr()
        assert code == 2 and err.startswith("signnav: error: ") and err.count("\n") == 1, err
        assert "Traceback" not in out + err and "/amcl_pose" in err
        assert len(bridge.ops("send_action_goal")) <= 1  # only from the good first pose


def test_an_infinite_connect_timeout_is_refused() -> None:
    for value in (INF, NAN, 0.0, -1.0):
        with pytest.raises(ConfigError, match="connect_timeout_s"):
            Ros2Robot("127.0.0.1", 9090, connect_timeout_s=value)


def test_pose_of_message_accepts_an_unnormalised_quaternion() -> None:
    yaw = 0.7
    q = {"x": 0.0, "y": 0.0, "z": 3 * math.sin(yaw / 2), "w": 3 * math.cos(yaw / 2)}
    pose = pose_of_message({"position": {"x": 1.0, "y": 2.0, "z": 0.0}, "orientation": q})
    assert (pose.x, pose.y, pose.yaw) == pytest.approx((1.0, 2.0, yaw))
