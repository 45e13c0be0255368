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

With cameras (:class:`Ros2Camera`, ``robot.ros2.cameras``; for ``--perception ocr``) it
subscribes to each camera's ``sensor_msgs/msg/Image`` topic, its
``sensor_msgs/msg/CameraInfo`` and its depth image (registered to the picture, as a
depth camera driver publishes it: ``16UC1`` millimetres or ``32FC1`` metres), keeps the
latest of each, and ``images()`` reads them (:func:`camera_image_of_messages`): the
pixels as rosbridge sends them (base64 in JSON), the intrinsics of ``k``, the camera's
pose from the robot's and the camera's mount on the base. A camera that sent nothing
yet, or a message that does not decode, is a skipped reading, not a fault: images do
not steer the robot.
"""

from __future__ import annotations

import base64
import binascii
import contextlib
import math
import threading
from collections.abc import Sequence
from dataclasses import dataclass, field
from types import TracebackType
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, RobotError
from signnav.robot.base import MoveResult
from signnav.robot.camera import CameraImage, Capture
from signnav.robot.frame import Pose2D
from signnav.world.camera import CAMERA_Z_M
from signnav.world.files import check_number

if TYPE_CHECKING:
    from signnav.robot.config import Ros2Spec

__all__ = ["Ros2Camera", "Ros2Robot", "camera_image_of_messages", "goal_message",
           "image_of_message", "intrinsics_of_message", "pose_of_message"]

_SUCCEEDED = 4  # action_msgs/msg/GoalStatus
#: Camera topics are sent at most this often (milliseconds), one message queued: the
#: loop reads the latest picture once a step.
IMAGE_THROTTLE_MS = 200


@dataclass(frozen=True, slots=True, kw_only=True)
class Ros2Camera:
    """One camera of a ROS 2 robot.

    Attributes:
        image: Its ``sensor_msgs/msg/Image`` topic.
        info: Its ``sensor_msgs/msg/CameraInfo`` topic.
        depth: Its depth image registered to the picture, or ``None``.
        mount: Where it sits on the base (``base_link_T_camera`` on the floor plane:
            x, y in metres and the yaw of its optical axis).
        height_m: Its height above the floor.
    """

    image: str = "/camera/image_raw"
    info: str = "/camera/camera_info"
    depth: str | None = "/camera/depth/image_raw"
    mount: Pose2D = field(default_factory=lambda: Pose2D(0.0, 0.0, 0.0))
    height_m: float = CAMERA_Z_M


#: sensor_msgs/Image encodings read: (channels, dtype, channel order).
_ENCODINGS: dict[str, tuple[int, str, str]] = {
    "rgb8": (3, "u1", "rgb"), "bgr8": (3, "u1", "bgr"), "rgba8": (4, "u1", "rgb"),
    "bgra8": (4, "u1", "bgr"), "mono8": (1, "u1", ""), "8uc1": (1, "u1", ""),
    "8uc3": (3, "u1", "bgr"), "mono16": (1, "u2", ""), "16uc1": (1, "u2", ""),
    "32fc1": (1, "f4", ""),
}


def image_of_message(msg: Any, what: str = "image") -> NDArray[Any]:
    """The pixels of a ``sensor_msgs/Image`` as rosbridge sends it (``data`` base64, or a
    list of bytes): (H, W, 3) or (H, W) uint8 for a picture, (H, W) uint16 or float32
    for depth. Raises :class:`RobotError` for a message that is not one."""
    if not isinstance(msg, dict):
        raise RobotError(f"{what}: not a sensor_msgs/Image message")
    h, w, step = msg.get("height"), msg.get("width"), msg.get("step")
    encoding = msg.get("encoding")
    if not all(isinstance(v, int) and not isinstance(v, bool) and v > 0
               for v in (h, w, step)) or not isinstance(encoding, str):
        raise RobotError(f"{what}: height, width and step must be positive integers and "
                         "encoding a string")
    assert isinstance(h, int) and isinstance(w, int) and isinstance(step, int)
    known = _ENCODINGS.get(encoding.lower())
    if known is None:
        raise RobotError(f"{what}: encoding {encoding!r} is not read (use one of "
                         f"{', '.join(sorted(_ENCODINGS))})")
    n, kind, order = known
    data = msg.get("data")
    try:
        raw = base64.b64decode(data, validate=True) if isinstance(data, str) else \
            bytes(data) if isinstance(data, list) else None
    except (binascii.Error, ValueError, TypeError):
        raw = None
    if raw is None:
        raise RobotError(f"{what}: data is neither base64 nor a list of bytes")
    dtype = np.dtype(kind).newbyteorder(">" if msg.get("is_bigendian") else "<")
    row = w * n * dtype.itemsize
    if step < row or len(raw) < step * h:
        raise RobotError(f"{what}: {len(raw)} bytes with step {step} for a {w} x {h} "
                         f"{encoding} image (want {row * h} at least)")
    rows = np.frombuffer(raw[:step * h], dtype=np.uint8).reshape(h, step)[:, :row]
    values = np.ascontiguousarray(rows).view(dtype).reshape(h, w, n)
    if kind == "u1":
        values = values[:, :, :3] if n >= 3 else values[:, :, 0]
        if order == "bgr":
            values = values[:, :, ::-1]
        return np.ascontiguousarray(values.astype(np.uint8))
    return values[:, :, 0].astype(np.float32 if kind == "f4" else np.uint16)


def intrinsics_of_message(info: Any, what: str = "camera info") -> tuple[float, ...]:
    """(fx, fy, cx, cy, width, height) of a ``sensor_msgs/CameraInfo`` (its ``k``)."""
    if not isinstance(info, dict):
        raise RobotError(f"{what}: not a sensor_msgs/CameraInfo message")
    k = info.get("k", info.get("K"))
    if not isinstance(k, list) or len(k) != 9:
        raise RobotError(f"{what}: k must be the 9 numbers of the camera matrix")
    fx, fy, cx, cy = (check_number(k[i], f"{what} k[{i}]", RobotError) for i in (0, 4, 2, 5))
    w = check_number(info.get("width", 0), f"{what} width", RobotError)
    h = check_number(info.get("height", 0), f"{what} height", RobotError)
    return fx, fy, cx, cy, w, h


def camera_image_of_messages(image: Any, info: Any, depth: Any | None, *, pose: Pose2D,
                             camera: Ros2Camera) -> CameraImage:
    """The :class:`~signnav.robot.camera.CameraImage` of one camera's latest messages,
    ``pose`` being the robot's (map frame)."""
    pixels = image_of_message(image, camera.image)
    if pixels.dtype != np.uint8:
        raise RobotError(f"{camera.image}: a depth encoding is not a picture")
    fx, fy, cx, cy, w, h = intrinsics_of_message(info, camera.info)
    if w and h and (int(w), int(h)) != (pixels.shape[1], pixels.shape[0]):
        # The camera info is of another resolution: scale the intrinsics to the picture.
        sx, sy = pixels.shape[1] / w, pixels.shape[0] / h
        fx, cx, fy, cy = fx * sx, cx * sx, fy * sy, cy * sy
    depth_m: NDArray[np.float32] | None = None
    if depth is not None:
        assert camera.depth is not None
        values = image_of_message(depth, camera.depth)
        if values.dtype == np.uint8:
            raise RobotError(f"{camera.depth}: not a 16UC1 or 32FC1 depth image")
        depth_m = values.astype(np.float32) / np.float32(1000.0) \
            if values.dtype == np.uint16 else values.astype(np.float32)
    return CameraImage(name=camera.image, image=pixels, depth_m=depth_m, fx=fx, fy=fy,
                       cx=cx, cy=cy, pose=pose * camera.mount, height_m=camera.height_m)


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
                 connect_timeout_s: float = 5.0, cameras: Sequence[Ros2Camera] = ()) -> None:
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
        self.cameras = tuple(cameras)
        self._camera_topics: list[Any] = []
        self._latest: dict[tuple[int, str], Any] = {}  # (camera, image|info|depth) -> msg

    @classmethod
    def from_spec(cls, spec: Ros2Spec) -> Ros2Robot:
        return cls(spec.host, spec.port, action=spec.action, action_type=spec.action_type,
                   pose_source=spec.pose_source, pose_topic=spec.pose_topic,
                   tf_topic=spec.tf_topic, map_frame=spec.map_frame,
                   base_frame=spec.base_frame, connect_timeout_s=spec.connect_timeout_s,
                   cameras=[Ros2Camera(image=c.image, info=c.info, depth=c.depth,
                                       mount=Pose2D(c.mount[0], c.mount[1],
                                                    math.radians(c.mount[2])),
                                       height_m=c.height_m) for c in spec.cameras])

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
        self._subscribe_cameras(roslibpy, ros)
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
            for topic in [self._topic, *self._camera_topics]:
                if topic is not None:
                    topic.unsubscribe()
            ros.close()
        except Exception:  # closing a dead connection: nothing left to do
            pass
        finally:
            ros.factory._stop = True

    # -- cameras -------------------------------------------------------------------------
    def _subscribe_cameras(self, roslibpy: Any, ros: Any) -> None:
        self._camera_topics = []
        for i, cam in enumerate(self.cameras):
            for kind, name, msg_type in (("image", cam.image, "sensor_msgs/msg/Image"),
                                         ("info", cam.info, "sensor_msgs/msg/CameraInfo"),
                                         ("depth", cam.depth, "sensor_msgs/msg/Image")):
                if name is None:
                    continue
                topic = roslibpy.Topic(ros, name, msg_type, throttle_rate=IMAGE_THROTTLE_MS,
                                       queue_length=1)
                topic.subscribe(lambda msg, key=(i, kind): self._keep(key, msg))
                self._camera_topics.append(topic)

    def _keep(self, key: tuple[int, str], msg: Any) -> None:
        with self._lock:  # decoded in images(): a broken one is a skipped reading there
            self._latest[key] = msg

    def images(self) -> Capture:
        """The latest picture of every camera (see the module docstring)."""
        if not self.cameras:
            return Capture(skipped=("ros2: no cameras configured (robot.ros2.cameras)",))
        pose = self.pose()
        with self._lock:
            latest = dict(self._latest)
        images: list[CameraImage] = []
        skipped: list[str] = []
        for i, cam in enumerate(self.cameras):
            wanted = [("image", cam.image), ("info", cam.info)] + \
                ([("depth", cam.depth)] if cam.depth is not None else [])
            missing = [name for kind, name in wanted if (i, kind) not in latest]
            if missing:
                skipped.append(f"{missing[0]}: nothing received yet")
                continue
            try:
                images.append(camera_image_of_messages(
                    latest[(i, "image")], latest[(i, "info")], latest.get((i, "depth")),
                    pose=pose, camera=cam))
            except Exception as exc:  # one broken message: skip it, keep the others
                why = " ".join(str(exc).split())[:200] or type(exc).__name__
                skipped.append(why if isinstance(exc, RobotError)
                               else f"{cam.image}: {type(exc).__name__}: {why}")
        return Capture(images=tuple(images), skipped=tuple(skipped))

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
