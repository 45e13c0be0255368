"""Boston Dynamics Spot through ``bosdyn-client`` (``pip install 'signnav[spot]'``).

``with SpotRobot(...)``: authenticate with credentials from environment variables (only
there; they are passed to the SDK and never stored, printed or logged), wait for time
sync, refuse to go on while E-stopped, take the body lease (kept alive, returned at the
end), power on and stand. ``go_to`` sends one synchro SE(2) trajectory point in the
odometry frame (``odom``, the frame of the calibration) with a speed limit, then polls
the command feedback until the robot is at the goal and its body settled, or the
timeout passes (then it stops the robot). On the way out it sits and powers off.

The message builders (:func:`se2_goal_command`, :func:`pose_from_state`) are plain
functions over the SDK's protobufs, so tests check frames, poses and yaw without a robot.
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable
from types import TracebackType
from typing import TYPE_CHECKING, Any

from signnav.errors import ConfigError, RobotError
from signnav.robot.base import MoveResult
from signnav.robot.frame import Pose2D

if TYPE_CHECKING:
    from signnav.robot.config import SpotSpec

__all__ = ["SpotRobot", "pose_from_state", "se2_goal_command", "settled"]

LOG = logging.getLogger(__name__)
ODOM = "odom"
BODY = "body"


def _sdk() -> Any:
    try:
        import bosdyn.client  # noqa: F401
    except ImportError:
        raise ConfigError("--robot spot needs the Spot SDK: pip install 'signnav[spot]'") \
            from None
    import bosdyn.client as client

    return client


def se2_goal_command(pose: Pose2D, *, max_speed_mps: float = 0.5,
                     max_turn_rad_s: float = 0.8, frame_name: str = ODOM) -> Any:
    """The ``RobotCommand`` that walks the body to ``pose`` in ``frame_name``.

    A synchro SE(2) trajectory point command (RobotCommandBuilder) whose mobility params
    cap the body's velocity at ``max_speed_mps`` and ``max_turn_rad_s``.
    """
    _sdk()
    from bosdyn.api import geometry_pb2
    from bosdyn.api.spot import robot_command_pb2 as spot_command_pb2
    from bosdyn.client.robot_command import RobotCommandBuilder

    limit = geometry_pb2.SE2VelocityLimit(
        max_vel=geometry_pb2.SE2Velocity(
            linear=geometry_pb2.Vec2(x=max_speed_mps, y=max_speed_mps),
            angular=max_turn_rad_s))
    params = spot_command_pb2.MobilityParams(vel_limit=limit,
                                             locomotion_hint=spot_command_pb2.HINT_AUTO)
    return RobotCommandBuilder.synchro_se2_trajectory_point_command(
        goal_x=pose.x, goal_y=pose.y, goal_heading=pose.yaw, frame_name=frame_name,
        params=params)


def pose_from_state(robot_state: Any, frame_name: str = ODOM) -> Pose2D:
    """``frame_name``_T_body of a ``RobotState`` (its kinematic frame tree snapshot)."""
    _sdk()
    from bosdyn.client.frame_helpers import get_se2_a_tform_b

    tf = get_se2_a_tform_b(robot_state.kinematic_state.transforms_snapshot, frame_name, BODY)
    if tf is None:
        raise RobotError(f"Spot's state has no {frame_name} -> {BODY} transform")
    pose = Pose2D(float(tf.x), float(tf.y), float(tf.angle))
    if not pose.is_finite():
        raise RobotError(f"Spot's {frame_name} -> {BODY} pose is not finite "
                         f"({pose.to_list()}): its odometry cannot be trusted")
    return pose


def settled(feedback_response: Any) -> tuple[bool, str]:
    """(done, why) of a ``RobotCommandFeedbackResponse`` of an SE(2) trajectory command.

    Done and reached: at the goal with the body settled (``why`` is ""). Done and not
    reached: the command stopped processing (``why`` says how). Not done: still walking.
    """
    from bosdyn.api import basic_command_pb2

    traj_fb = basic_command_pb2.SE2TrajectoryCommand.Feedback
    mobility = feedback_response.feedback.synchronized_feedback.mobility_command_feedback
    processing = basic_command_pb2.RobotCommandFeedbackStatus.STATUS_PROCESSING
    if mobility.status != processing:
        name = basic_command_pb2.RobotCommandFeedbackStatus.Status.Name(mobility.status)
        return True, f"command ended with {name}"
    traj = mobility.se2_trajectory_feedback
    if traj.status == traj_fb.STATUS_AT_GOAL and \
            traj.body_movement_status == traj_fb.BODY_STATUS_SETTLED:
        return True, ""
    return False, ""


class SpotRobot:
    """A :class:`~signnav.robot.base.Robot` on Spot.

    Args:
        hostname: The robot's address.
        username_env / password_env: The environment variables holding the credentials.
        sdk_factory: ``bosdyn.client.create_standard_sdk`` (tests pass a stand-in).
        lease_keepalive: ``bosdyn.client.lease.LeaseKeepAlive`` (likewise).
    """

    name = "spot"

    def __init__(self, hostname: str, *, username_env: str = "BOSDYN_CLIENT_USERNAME",
                 password_env: str = "BOSDYN_CLIENT_PASSWORD", client_name: str = "signnav",
                 max_speed_mps: float = 0.5, max_turn_rad_s: float = 0.8,
                 poll_s: float = 0.2, sdk_factory: Callable[[str], Any] | None = None,
                 lease_keepalive: Callable[..., Any] | None = None,
                 sleep: Callable[[float], None] = time.sleep,
                 clock: Callable[[], float] = time.time) -> None:
        self.hostname = hostname
        self.username_env = username_env
        self.password_env = password_env
        self.client_name = client_name
        self.max_speed = max_speed_mps
        self.max_turn = max_turn_rad_s
        self.poll_s = poll_s
        self._sdk_factory = sdk_factory
        self._keepalive_factory = lease_keepalive
        self._sleep = sleep
        self._clock = clock
        self._robot: Any = None
        self._command: Any = None
        self._state: Any = None
        self._lease: Any = None
        self.errors: list[str] = []  # what failed while stopping or shutting down

    @classmethod
    def from_spec(cls, spec: SpotSpec) -> SpotRobot:
        hostname = spec.hostname or os.environ.get("SPOT_HOSTNAME")
        if not hostname:
            raise ConfigError("robot.spot.hostname is not set (nor $SPOT_HOSTNAME)")
        return cls(hostname, username_env=spec.username_env, password_env=spec.password_env,
                   client_name=spec.client_name, max_speed_mps=spec.max_speed_mps,
                   max_turn_rad_s=spec.max_turn_rad_s)

    def __repr__(self) -> str:
        return f"SpotRobot(hostname={self.hostname!r})"

    # -- session -------------------------------------------------------------------------
    def __enter__(self) -> SpotRobot:
        client = _sdk()
        from bosdyn.client.lease import LeaseClient, LeaseKeepAlive
        from bosdyn.client.robot_command import RobotCommandClient, blocking_stand
        from bosdyn.client.robot_state import RobotStateClient

        username = os.environ.get(self.username_env)
        password = os.environ.get(self.password_env)
        if not username or not password:
            raise ConfigError(f"set the Spot credentials in ${self.username_env} and "
                              f"${self.password_env}")
        factory = self._sdk_factory or client.create_standard_sdk
        try:
            sdk = factory(self.client_name)
            robot = sdk.create_robot(self.hostname)
            robot.authenticate(username, password)
            del password
            robot.time_sync.wait_for_sync()
            if robot.is_estopped():
                raise RobotError(f"Spot at {self.hostname} is E-stopped: release the E-stop "
                                 "(and configure an E-stop endpoint) before deploying")
            lease_client = robot.ensure_client(LeaseClient.default_service_name)
            keepalive = self._keepalive_factory or LeaseKeepAlive
            self._lease = keepalive(lease_client, must_acquire=True, return_at_exit=True)
            self._command = robot.ensure_client(RobotCommandClient.default_service_name)
            self._state = robot.ensure_client(RobotStateClient.default_service_name)
            self._robot = robot
            robot.power_on(timeout_sec=20)
            blocking_stand(self._command, timeout_sec=10)
        except RobotError:
            self._shutdown()
            raise
        except client.exceptions.Error as exc:  # the SDK's errors carry no credentials
            self._shutdown()
            raise RobotError(f"Spot at {self.hostname}: {type(exc).__name__}: "
                             f"{_first_line(exc)}") from None
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.stop()
        self._shutdown(sit=True)

    def _shutdown(self, *, sit: bool = False) -> None:
        from bosdyn.client.robot_command import blocking_sit

        if sit and self._command is not None:
            self._try("sit", lambda: blocking_sit(self._command, timeout_sec=10))
        if self._robot is not None:
            self._try("power off", lambda: self._robot.power_off(cut_immediately=False,
                                                                  timeout_sec=20))
        if self._lease is not None:
            self._try("return the lease", self._lease.shutdown)
        self._robot = self._command = self._state = self._lease = None

    def _try(self, what: str, action: Callable[[], object]) -> None:
        try:
            action()
        except Exception as exc:  # shutting down: note it, go on with the rest
            self.errors.append(f"{what}: {type(exc).__name__}: {_first_line(exc)}")
            LOG.warning("Spot: could not %s: %s", what, type(exc).__name__)

    # -- the Robot protocol --------------------------------------------------------------
    def pose(self) -> Pose2D:
        self._ready()
        return pose_from_state(self._state.get_robot_state())

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        self._ready()
        command = se2_goal_command(pose, max_speed_mps=self.max_speed,
                                   max_turn_rad_s=self.max_turn)
        start = self._clock()
        command_id = self._command.robot_command(
            command, end_time_secs=start + timeout,
            timesync_endpoint=self._robot.time_sync.endpoint)
        while self._clock() - start < timeout:
            done, why = settled(self._command.robot_command_feedback(command_id))
            if done:
                return MoveResult(not why, why)
            self._sleep(self.poll_s)
        self.stop()
        return MoveResult(False, f"not settled at the goal after {timeout:g} s")

    def stop(self) -> None:
        if self._command is None:
            return
        from bosdyn.client.robot_command import RobotCommandBuilder

        self._try("stop", lambda: self._command.robot_command(RobotCommandBuilder.stop_command()))

    def _ready(self) -> None:
        if self._robot is None:
            raise RobotError("Spot is not connected: use it inside `with robot:`")


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else ""
