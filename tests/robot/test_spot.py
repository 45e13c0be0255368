"""The Spot adapter: the real bosdyn command messages, frames, poses and yaw; no robot.

The robot-side services are stand-ins defined here (a fake is fine inside a unit test):
they answer with the SDK's real protobuf messages, so the adapter's parsing is real.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("bosdyn.client")

from bosdyn.api import basic_command_pb2, geometry_pb2, robot_command_pb2, robot_state_pb2
from bosdyn.api.spot import robot_command_pb2 as spot_command_pb2

from signnav.errors import ConfigError, RobotError
from signnav.robot.calibration import Calibration
from signnav.robot.config import load_config
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.session import run_deployment
from signnav.robot.spot import SpotRobot, pose_from_state, se2_goal_command, settled
from tests.helpers import ROBOT_EXAMPLE as EXAMPLE

SECRET = "hunter2-do-not-log"
TRAJ = basic_command_pb2.SE2TrajectoryCommand.Feedback


def state_at(x: float, y: float, yaw: float) -> Any:
    """A RobotState whose frame tree puts the body at (x, y, yaw) in odom."""
    state = robot_state_pb2.RobotState()
    snap = state.kinematic_state.transforms_snapshot
    snap.child_to_parent_edge_map["odom"].parent_frame_name = ""
    edge = snap.child_to_parent_edge_map["body"]
    edge.parent_frame_name = "odom"
    edge.parent_tform_child.CopyFrom(geometry_pb2.SE3Pose(
        position=geometry_pb2.Vec3(x=x, y=y, z=0.5),
        rotation=geometry_pb2.Quaternion(w=math.cos(yaw / 2), z=math.sin(yaw / 2))))
    return state


def test_goal_command_is_a_synchro_se2_point_in_odom() -> None:
    cmd = se2_goal_command(Pose2D(1.25, -3.5, 2.0), max_speed_mps=0.4, max_turn_rad_s=0.6)
    assert isinstance(cmd, robot_command_pb2.RobotCommand)
    req = cmd.synchronized_command.mobility_command.se2_trajectory_request
    assert req.se2_frame_name == "odom"
    (point,) = req.trajectory.points
    assert point.pose.position.x == pytest.approx(1.25)
    assert point.pose.position.y == pytest.approx(-3.5)
    assert point.pose.angle == pytest.approx(2.0)
    params = spot_command_pb2.MobilityParams()
    assert cmd.synchronized_command.mobility_command.params.Unpack(params)
    assert params.vel_limit.max_vel.linear.x == pytest.approx(0.4)
    assert params.vel_limit.max_vel.angular == pytest.approx(0.6)


def test_pose_from_a_real_frame_tree_snapshot() -> None:
    pose = pose_from_state(state_at(2.0, -1.0, 0.75))
    assert (pose.x, pose.y, pose.yaw) == pytest.approx((2.0, -1.0, 0.75))


def test_a_calibrated_cell_becomes_an_odom_goal_with_the_yaw_of_the_move() -> None:
    frame = GridFrame(rows=11, cols=11, resolution=1.0)
    # Spot stands at cell (5, 3) facing right (+x of the map); odometry says (10, 20, 90 deg).
    cal = Calibration.from_stance(frame, (5, 3), "right", pose_from_state(
        state_at(10.0, 20.0, math.pi / 2)))
    from signnav.world.cells import Action

    goal = cal.to_odom(frame.cell_pose((4, 3), Action.UP))  # one cell up the grid
    cmd = se2_goal_command(goal)
    point = cmd.synchronized_command.mobility_command.se2_trajectory_request.trajectory.points[0]
    # up the grid is +y of the map, which the calibration turned onto -x of odom
    assert point.pose.position.x == pytest.approx(9.0)
    assert point.pose.position.y == pytest.approx(20.0)
    assert point.pose.angle == pytest.approx(math.pi)


def feedback(status: int = basic_command_pb2.RobotCommandFeedbackStatus.STATUS_PROCESSING,
             traj: int = TRAJ.STATUS_IN_PROGRESS, body: int = TRAJ.BODY_STATUS_MOVING) -> Any:
    resp = robot_command_pb2.RobotCommandFeedbackResponse()
    mob = resp.feedback.synchronized_feedback.mobility_command_feedback
    mob.status = status
    mob.se2_trajectory_feedback.status = traj
    mob.se2_trajectory_feedback.body_movement_status = body
    return resp


def test_settled_reads_trajectory_feedback() -> None:
    assert settled(feedback()) == (False, "")
    assert settled(feedback(traj=TRAJ.STATUS_AT_GOAL)) == (False, "")  # still moving
    assert settled(feedback(traj=TRAJ.STATUS_AT_GOAL, body=TRAJ.BODY_STATUS_SETTLED)) == (True, "")
    overridden = basic_command_pb2.RobotCommandFeedbackStatus.STATUS_COMMAND_OVERRIDDEN
    done, why = settled(feedback(status=overridden))
    assert done and "STATUS_COMMAND_OVERRIDDEN" in why


# -- a stand-in robot speaking the SDK's messages ---------------------------------------
class FakeCommands:
    def __init__(self, robot: FakeSpot) -> None:
        self.robot = robot
        self.sent: list[Any] = []

    def robot_command(self, command: Any, end_time_secs: float | None = None, **_: Any) -> int:
        self.sent.append(command)
        req = command.synchronized_command.mobility_command.se2_trajectory_request
        if req.trajectory.points:
            p = req.trajectory.points[0].pose
            self.robot.pending = (p.position.x, p.position.y, p.angle)
            self.robot.polls = 0
        return len(self.sent)

    def robot_command_feedback(self, command_id: int, **_: Any) -> Any:
        cmd = self.sent[command_id - 1]
        mob = cmd.synchronized_command.mobility_command
        resp = robot_command_pb2.RobotCommandFeedbackResponse()
        fb = resp.feedback.synchronized_feedback.mobility_command_feedback
        fb.status = basic_command_pb2.RobotCommandFeedbackStatus.STATUS_PROCESSING
        if mob.HasField("stand_request"):
            fb.stand_feedback.status = basic_command_pb2.StandCommand.Feedback.STATUS_IS_STANDING
        elif mob.HasField("sit_request"):
            fb.sit_feedback.status = basic_command_pb2.SitCommand.Feedback.STATUS_IS_SITTING
        else:
            self.robot.polls += 1
            if self.robot.polls < 2 or self.robot.stuck:
                return feedback()
            self.robot.at = self.robot.pending
            return feedback(traj=TRAJ.STATUS_AT_GOAL, body=TRAJ.BODY_STATUS_SETTLED)
        return resp


class FakeState:
    def __init__(self, robot: FakeSpot) -> None:
        self.robot = robot

    def get_robot_state(self) -> Any:
        return state_at(*self.robot.at)


class FakeTimeSync:
    endpoint = "timesync"

    def __init__(self, robot: FakeSpot) -> None:
        self.robot = robot

    def wait_for_sync(self) -> None:
        self.robot.calls.append("time_sync")


class FakeImages:
    """The image service: what a camera on the body at the robot's odometry pose sees of
    :func:`~tests.robot.camera_world.wall_map` (the identity calibration), as the SDK's
    ``ImageResponse`` messages. ``faults``, one per call: "down" (the call fails),
    "truncated" (the picture's data cut short), "empty" (no response at all)."""

    def __init__(self, robot: FakeSpot) -> None:
        self.robot = robot
        self.requests: list[list[str]] = []
        self.faults: list[str] = []
        self._world: tuple[Any, Any] | None = None

    def get_image(self, requests: list[Any]) -> list[Any]:
        from bosdyn.client.exceptions import UnableToConnectToRobotError

        from .camera_world import render, rig, spot_responses, wall_map

        self.requests.append([r.image_source_name for r in requests])
        fault = self.faults.pop(0) if self.faults else "ok"
        if fault == "down":
            raise UnableToConnectToRobotError(None, "no route")
        if fault == "empty":
            return []
        if self._world is None:
            m = wall_map()
            self._world = (GridFrame.from_map(m), rig(m))
        frame, camera = self._world
        body = Pose2D(*self.robot.at)
        responses = spot_responses(*render(camera, frame, body), body, sideways=True)
        if fault == "truncated":
            responses[0].shot.image.data = responses[0].shot.image.data[:99]
        asked = self.requests[-1]
        return [r for r in responses if r.source.name in asked]


class FakeSpot:
    def __init__(self, *, estopped: bool = False, stuck: bool = False) -> None:
        self.calls: list[str] = []
        self.estopped = estopped
        self.stuck = stuck
        self.at = (4.0, 1.0, 0.0)
        self.pending = self.at
        self.polls = 0
        self.commands = FakeCommands(self)
        self.time_sync = FakeTimeSync(self)
        self.credentials: tuple[str, str] | None = None
        self.images = FakeImages(self)

    # the SDK's Sdk and Robot
    def create_robot(self, hostname: str) -> FakeSpot:
        self.calls.append(f"create_robot {hostname}")
        return self

    def authenticate(self, username: str, password: str) -> None:
        self.credentials = (username, password)
        self.calls.append("authenticate")

    def is_estopped(self) -> bool:
        return self.estopped

    def ensure_client(self, name: str) -> Any:
        self.calls.append(f"client {name}")
        return {"robot-command": self.commands, "robot-state": FakeState(self),
                "image": self.images}.get(name, name)

    def power_on(self, timeout_sec: float) -> None:
        self.calls.append("power_on")

    def power_off(self, cut_immediately: bool, timeout_sec: float) -> None:
        self.calls.append(f"power_off cut={cut_immediately}")


class FakeLease:
    def __init__(self, robot: FakeSpot, client: Any, **kw: Any) -> None:
        robot.calls.append(f"lease {client} {sorted(kw.items())}")
        self.robot = robot

    def shutdown(self) -> None:
        self.robot.calls.append("lease returned")


@pytest.fixture
def creds(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("BOSDYN_CLIENT_USERNAME", "operator")
    monkeypatch.setenv("BOSDYN_CLIENT_PASSWORD", SECRET)


def spot(fake: FakeSpot) -> SpotRobot:
    t = [0.0]

    def sleep(s: float) -> None:
        t[0] += s

    return SpotRobot("192.0.2.7", sdk_factory=lambda name: fake,
                     lease_keepalive=lambda client, **kw: FakeLease(fake, client, **kw),
                     sleep=sleep, clock=lambda: t[0])


def test_session_order_and_shutdown(creds: None) -> None:
    fake = FakeSpot()
    with spot(fake) as robot:
        assert robot.pose() == Pose2D(4.0, 1.0, 0.0)
        result = robot.go_to(Pose2D(5.0, 1.0, 0.5), timeout=5.0)
        assert result.reached and fake.at == (5.0, 1.0, 0.5)
    assert fake.credentials == ("operator", SECRET)
    order = [c.split()[0] for c in fake.calls]
    assert order.index("authenticate") < order.index("time_sync") < order.index("lease") \
        < order.index("power_on")
    assert fake.calls[-2:] == ["power_off cut=False", "lease returned"]
    kinds = [c.synchronized_command.mobility_command.WhichOneof("command")
             for c in fake.commands.sent if c.HasField("synchronized_command")]
    assert kinds == ["stand_request", "se2_trajectory_request", "sit_request"]
    assert any(c.full_body_command.HasField("stop_request") for c in fake.commands.sent)


def test_a_move_that_never_settles_times_out_and_stops(creds: None) -> None:
    fake = FakeSpot(stuck=True)
    with spot(fake) as robot:
        n = len(fake.commands.sent)
        result = robot.go_to(Pose2D(5.0, 1.0, 0.0), timeout=1.0)
        assert not result.reached and "not settled" in result.detail
        assert fake.commands.sent[n + 1].full_body_command.HasField("stop_request")


def test_estop_refuses_to_start(creds: None) -> None:
    fake = FakeSpot(estopped=True)
    with pytest.raises(RobotError, match="E-stopped"), spot(fake):
        pass
    assert "power_on" not in fake.calls


def test_credentials_only_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("BOSDYN_CLIENT_USERNAME", raising=False)
    monkeypatch.delenv("BOSDYN_CLIENT_PASSWORD", raising=False)
    needle = r"\$BOSDYN_CLIENT_USERNAME and \$BOSDYN_CLIENT_PASSWORD"
    with pytest.raises(ConfigError, match=needle), spot(FakeSpot()):
        pass


def test_a_spot_deployment_never_logs_the_password(
        creds: None, tmp_path: Path, caplog: pytest.LogCaptureFixture,
        capsys: pytest.CaptureFixture[str]) -> None:
    caplog.set_level(logging.DEBUG)
    fake = FakeSpot()
    fake.at = (7.0, -2.0, 0.3)
    log = tmp_path / "spot.jsonl"
    result = run_deployment(load_config(EXAMPLE), "spot", "Go to room 10", robot=spot(fake),
                            log_path=log, method="oracle")
    assert result.success and result.moves >= 1
    text = log.read_text() + caplog.text + "".join(capsys.readouterr())
    assert '"robot": "spot"' in log.read_text()
    assert SECRET not in text and "operator" not in text
    assert SECRET not in repr(spot(fake))


FRONT = (("frontleft_fisheye_image", "frontleft_depth_in_visual_frame"),)


def test_images_come_from_the_image_service_as_its_responses(creds: None) -> None:
    from .camera_world import STAND, wall_map

    fake = FakeSpot()
    frame = GridFrame.from_map(wall_map())
    pose = frame.cell_pose(STAND)
    fake.at = (pose.x, pose.y, math.pi / 2)
    fake.images.faults = ["down", "truncated", "empty"]
    with spot(fake) as robot:
        robot.cameras = FRONT
        down, truncated, empty, ok = (robot.images() for _ in range(4))
    assert fake.images.requests[0] == ["frontleft_fisheye_image",
                                       "frontleft_depth_in_visual_frame"]
    assert not down.images and "spot image service: UnableToConnectToRobotError" in \
        down.skipped[0]
    assert not truncated.images and "bytes of data" in truncated.skipped[0]
    assert not empty.images and "no image in the answer" in empty.skipped[0]
    (shot,) = ok.images
    assert shot.turns == 3 and shot.name == "frontleft_fisheye_image"  # mounted on its side
    assert shot.pose.x == pytest.approx(pose.x) and shot.height_m == pytest.approx(1.3)


@pytest.mark.slow
def test_a_spot_deployment_reads_room_plates_through_its_cameras(creds: None,
                                                                 tmp_path: Path) -> None:
    from .camera_world import DOOR, ROOM, read_to_the_room, wall_map

    m = wall_map()
    frame = GridFrame.from_map(m)
    fake = FakeSpot()
    start = frame.cell_pose((6, 8))
    fake.at = (start.x, start.y, math.pi / 2)
    fake.images.faults = ["down", "truncated"]
    with spot(fake) as robot:
        robot.cameras = FRONT
        result, events = read_to_the_room(robot, m, frame, tmp_path / "spot.jsonl")
    skipped = [e["why"] for e in events if e["event"] == "skipped-reading"]
    assert any("UnableToConnectToRobotError" in w for w in skipped)
    assert any("bytes of data" in w for w in skipped)
    reads = [e for e in events if e["event"] == "read"]
    assert any(e["room"] == ROOM and e["cell"] == list(DOOR) for e in reads), reads
    assert result.success
