"""ROS 2 / nav2 through a running ``rosbridge_server`` (``pip install 'signnav[ros]'``).

Each waypoint is a nav2 ``NavigateToPose`` action goal (``send_action_goal`` over the
rosbridge JSON protocol), waited for until its result or the timeout, and cancelled
(``cancel_action_goal``) on a timeout or ``stop()``. The robot's pose comes from
``/amcl_pose`` (``geometry_msgs/msg/PoseWithCovarianceStamped``) or from ``/tf``
(``tf2_msgs/msg/TFMessage``: the chain map -> ... -> base_link, e.g. map -> odom ->
base_link). Goals and poses are in the ``map`` frame, the frame of a nav2 map, so a
map imported with ``signnav map import`` needs the identity calibration.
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


def pose_of_message(pose: dict[str, Any]) -> Pose2D:
    """A ``geometry_msgs/Pose`` (or ``Transform``) dict as an SE(2) pose."""
    p = pose.get("position", pose.get("translation", {}))
    q = pose.get("orientation", pose.get("rotation", {}))
    x, y, z, w = (float(q.get(k, 0.0)) for k in ("x", "y", "z", "w"))
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return Pose2D(float(p.get("x", 0.0)), float(p.get("y", 0.0)), yaw)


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
        self.connect_timeout = connect_timeout_s
        self._ros: Any = None
        self._client: Any = None
        self._topic: Any = None
        self._lock = threading.Lock()
        self._pose: Pose2D | None = None
        self._got_pose = threading.Event()
        self._tf: dict[str, tuple[str, Pose2D]] = {}  # child -> (parent, parent_T_child)
        self._goal_id: str | None = None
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
        if not self._got_pose.wait(self.connect_timeout):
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
    def _on_amcl(self, message: dict[str, Any]) -> None:
        with self._lock:
            self._pose = pose_of_message(message["pose"]["pose"])
        self._got_pose.set()

    def _on_tf(self, message: dict[str, Any]) -> None:
        with self._lock:
            for t in message.get("transforms", []):
                parent = str(t["header"]["frame_id"]).lstrip("/")
                child = str(t["child_frame_id"]).lstrip("/")
                self._tf[child] = (parent, pose_of_message(t["transform"]))
            pose = self._chain()
            if pose is not None:
                self._pose = pose
        if pose is not None:
            self._got_pose.set()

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
            pose = self._pose
        if pose is None:
            raise RobotError("no robot pose received yet")
        return pose

    # -- motion --------------------------------------------------------------------------
    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        if self._client is None:
            raise RobotError("the ROS 2 robot is not connected: use it inside `with robot:`")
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
        if not done.wait(timeout):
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
