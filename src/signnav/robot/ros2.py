"""ROS 2 / nav2 through a running ``rosbridge_server`` (``pip install 'signnav[ros]'``).

Each waypoint is a nav2 ``NavigateToPose`` action goal (``send_action_goal`` over the
rosbridge JSON protocol), waited for until its result or the timeout, and cancelled
(``cancel_action_goal``) on a timeout or ``stop()``. The robot's pose comes from
``/amcl_pose`` (``geometry_msgs/msg/PoseWithCovarianceStamped``) or from ``/tf``
(``tf2_msgs/msg/TFMessage``: the chain map -> ... -> base_link, e.g. map -> odom ->
base_link). Goals and poses are in the ``map`` frame, the frame of a nav2 map, so a
map imported with ``signnav map import`` needs the identity calibration.

A pose message that is malformed or not finite (NaN, inf, a zero quaternion, a string
where a number goes), or a message handler that fails, is a fault: it is kept, wakes
whatever waits, and every later ``pose()`` or ``go_to()`` raises :class:`RobotError`
with it, so the run stops in one line and nothing is sent from a pose that cannot be
trusted. A later good message does not clear it.
"""

from __future__ import annotations

import contextlib
import math
import threading
from types import TracebackType
from typing import TYPE_CHECKING, Any, Literal

from signnav.errors import ConfigError, RobotError
from signnav.robot.base import MoveResult
from signnav.robot.frame import Pose2D
from signnav.world.files import check_number

if TYPE_CHECKING:
    from signnav.robot.config import Ros2Spec

__all__ = ["Ros2Robot", "goal_message", "pose_of_message"]

_SUCCEEDED = 4  # action_msgs/msg/GoalStatus


def _roslibpy() -> Any:
    try:
        import roslibpy
    except ImportError:
        raise ConfigError("--robot ros2 needs roslibpy: pip install 'signnav[ros]'") from None
    return roslibpy


def goal_message(pose: Pose2D, frame_id: str = "map") -> dict[str, Any]:
    """The ``NavigateToPose`` goal that drives to ``pose`` in ``frame_id``."""
    return {
        "pose": {
            "header": {"frame_id": frame_id},
            "pose": {
                "position": {"x": pose.x, "y": pose.y, "z": 0.0},
                "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(pose.yaw / 2),
                                "w": math.cos(pose.yaw / 2)},
            },
        },
        "behavior_tree": "",
    }


def pose_of_message(pose: Any) -> Pose2D:
    """A ``geometry_msgs/Pose`` (or ``Transform``) dict as an SE(2) pose.

    Raises :class:`RobotError` for a message that is not one: a field missing or not a
    finite number, or a zero quaternion. A quaternion need not be normalised.
    """
    if not isinstance(pose, dict):
        raise RobotError(f"a pose is a mapping with position and orientation, got "
                         f"{type(pose).__name__}")
    p = pose.get("position", pose.get("translation"))
    q = pose.get("orientation", pose.get("rotation"))
    if not isinstance(p, dict) or not isinstance(q, dict):
        raise RobotError("a pose needs position (or translation) and orientation (or "
                         "rotation) mappings")
    x, y, z, w = (check_number(q.get(k, 0.0), f"orientation.{k}", RobotError)
                  for k in ("x", "y", "z", "w"))
    norm = x * x + y * y + z * z + w * w
    if not (norm > 1e-12 and math.isfinite(norm)):
        raise RobotError(f"orientation ({x}, {y}, {z}, {w}) is not a rotation")
    # atan2 of the rotated x axis: right for any non-zero quaternion, unit or not
    yaw = math.atan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z)
    return Pose2D(check_number(p.get("x", 0.0), "position.x", RobotError),
                  check_number(p.get("y", 0.0), "position.y", RobotError), yaw)


class Ros2Robot:
    """A :class:`~signnav.robot.base.Robot` driven by nav2 over rosbridge."""

    name = "ros2"

    def __init__(self, host: str = "localhost", port: int = 9090, *,
                 action: str = "/navigate_to_pose",
                 action_type: str = "nav2_msgs/action/NavigateToPose",
                 pose_source: Literal["amcl", "tf"] = "amcl", pose_topic: str = "/amcl_pose",
                 tf_topic: str = "/tf", map_frame: str = "map", base_frame: str = "base_link",
                 connect_timeout_s: float = 5.0) -> None:
        self.host, self.port = host, port
        self.action, self.action_type = action, action_type
        self.pose_source = pose_source
        self.pose_topic, self.tf_topic = pose_topic, tf_topic
        self.map_frame, self.base_frame = map_frame, base_frame
        self.connect_timeout = check_number(connect_timeout_s, "ros2 connect_timeout_s",
                                            low=0.0, low_open=True)
        self._ros: Any = None
        self._client: Any = None
        self._topic: Any = None
        self._lock = threading.Lock()
        self._pose: Pose2D | None = None
        self._got_pose = threading.Event()
        self._tf: dict[str, tuple[str, Pose2D]] = {}  # child -> (parent, parent_T_child)
        self._goal_id: str | None = None
        self._fault: str | None = None  # a bad message or a failed handler: stops the run
        self._moving: threading.Event | None = None  # set to wake a go_to on a fault
        self.feedback: list[dict[str, Any]] = []

    @classmethod
    def from_spec(cls, spec: Ros2Spec) -> Ros2Robot:
        return cls(spec.host, spec.port, action=spec.action, action_type=spec.action_type,
                   pose_source=spec.pose_source, pose_topic=spec.pose_topic,
                   tf_topic=spec.tf_topic, map_frame=spec.map_frame,
                   base_frame=spec.base_frame, connect_timeout_s=spec.connect_timeout_s)

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self.port}"

    # -- session -------------------------------------------------------------------------
    def __enter__(self) -> Ros2Robot:
        roslibpy = _roslibpy()
        ros = roslibpy.Ros(self.host, self.port, transport="asyncio")
        try:
            ros.run(timeout=self.connect_timeout)
        except Exception:
            ros.factory._stop = True  # give up: no reconnect attempts in the background
            raise RobotError(f"cannot reach rosbridge at {self.url} within "
                             f"{self.connect_timeout:g} s; is rosbridge_server running?") \
                from None
        self._ros = ros
        if self.pose_source == "amcl":
            self._topic = roslibpy.Topic(ros, self.pose_topic,
                                         "geometry_msgs/msg/PoseWithCovarianceStamped")
            self._topic.subscribe(self._on_amcl)
        else:
            self._topic = roslibpy.Topic(ros, self.tf_topic, "tf2_msgs/msg/TFMessage")
            self._topic.subscribe(self._on_tf)
        self._client = roslibpy.ActionClient(ros, self.action, self.action_type)
        got = self._got_pose.wait(self.connect_timeout)
        if self._fault is not None:
            self._close()
            raise RobotError(self._fault)
        if not got:
            where = self.pose_topic if self.pose_source == "amcl" else \
                f"{self.tf_topic} ({self.map_frame} -> {self.base_frame})"
            self._close()
            raise RobotError(f"no robot pose on {where} from {self.url} within "
                             f"{self.connect_timeout:g} s")
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.stop()
        self._close()

    def _close(self) -> None:
        ros, self._ros = self._ros, None
        if ros is None:
            return
        try:
            if self._topic is not None:
                self._topic.unsubscribe()
            ros.close()
        except Exception:  # closing a dead connection: nothing left to do
            pass
        finally:
            ros.factory._stop = True

    # -- pose ----------------------------------------------------------------------------
    def _on_amcl(self, message: Any) -> None:
        try:
            if not isinstance(message, dict) or not isinstance(message.get("pose"), dict):
                raise RobotError("no pose.pose in the message")
            pose = pose_of_message(message["pose"].get("pose"))
        except Exception as exc:  # a handler must never fail silently: it stops the run
            self._fail(f"{self.pose_topic}", exc)
            return
        with self._lock:
            self._pose = pose
        self._got_pose.set()

    def _on_tf(self, message: Any) -> None:
        try:
            transforms = message.get("transforms") if isinstance(message, dict) else None
            if not isinstance(transforms, list):
                raise RobotError("no list of transforms in the message")
            parsed = []
            for t in transforms:
                if not isinstance(t, dict) or not isinstance(t.get("header"), dict) \
                        or not isinstance(t.get("child_frame_id"), str) \
                        or not isinstance(t["header"].get("frame_id"), str):
                    raise RobotError("a transform needs header.frame_id and child_frame_id")
                parsed.append((t["child_frame_id"].lstrip("/"),
                               t["header"]["frame_id"].lstrip("/"),
                               pose_of_message(t.get("transform"))))
        except Exception as exc:  # as in _on_amcl
            self._fail(f"{self.tf_topic}", exc)
            return
        with self._lock:
            for child, parent, parent_T_child in parsed:
                self._tf[child] = (parent, parent_T_child)
            pose = self._chain()
            if pose is not None:
                self._pose = pose
        if pose is not None:
            self._got_pose.set()

    def _fail(self, topic: str, exc: BaseException) -> None:
        """Keep the first fault and wake whoever waits on the robot."""
        why = " ".join(str(exc).split())[:200] or type(exc).__name__
        with self._lock:
            if self._fault is None:
                self._fault = (f"ros2: a message on {topic} from {self.url} cannot be trusted "
                               f"({why}); stopped: nothing is sent from it")
            moving = self._moving
        self._got_pose.set()
        if moving is not None:
            moving.set()

    def _chain(self) -> Pose2D | None:
        """map_T_base from the latest transforms, or ``None`` while the chain is broken."""
        frame, pose = self.base_frame.lstrip("/"), Pose2D(0.0, 0.0, 0.0)
        for _ in range(16):
            if frame == self.map_frame.lstrip("/"):
                return pose
            if frame not in self._tf:
                return None
            frame, parent_T_child = self._tf[frame]
            pose = parent_T_child * pose
        return None

    def pose(self) -> Pose2D:
        with self._lock:
            pose, fault = self._pose, self._fault
        if fault is not None:
            raise RobotError(fault)
        if pose is None:
            raise RobotError("no robot pose received yet")
        return pose

    # -- motion --------------------------------------------------------------------------
    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        if self._client is None:
            raise RobotError("the ROS 2 robot is not connected: use it inside `with robot:`")
        if self._fault is not None:
            raise RobotError(self._fault)
        roslibpy = _roslibpy()
        done = threading.Event()
        outcome: dict[str, Any] = {}

        def on_result(result: Any) -> None:
            outcome["status"] = _status(result)
            done.set()

        def on_error(error: Any) -> None:
            outcome["status"] = _status(error)
            outcome["error"] = True
            done.set()

        goal_id = self._client.send_goal(roslibpy.Goal(goal_message(pose, self.map_frame)),
                                         on_result, self.feedback.append, on_error)
        self._goal_id = goal_id
        with self._lock:
            self._moving = done
        try:
            finished = done.wait(timeout)
        finally:
            with self._lock:
                self._moving = None
        if self._fault is not None:  # a bad pose came while moving: stop it now
            self._cancel()
            raise RobotError(self._fault)
        if not finished:
            self._cancel()
            return MoveResult(False, f"{self.action} did not finish within {timeout:g} s; "
                                     "cancelled")
        self._goal_id = None
        status = outcome.get("status")
        if status == _SUCCEEDED and not outcome.get("error"):
            return MoveResult(True, "")
        return MoveResult(False, f"{self.action} ended with status {status}")

    def _cancel(self) -> None:
        goal_id, self._goal_id = self._goal_id, None
        if goal_id is not None and self._client is not None:
            self._client.cancel_goal(goal_id)

    def stop(self) -> None:
        # Stopping must never raise; the connection may be gone.
        with contextlib.suppress(Exception):
            self._cancel()


def _status(result: Any) -> int | None:
    status = result.get("status") if hasattr(result, "get") else None
    value = getattr(status, "value", status)
    return int(value) if isinstance(value, int) else None
