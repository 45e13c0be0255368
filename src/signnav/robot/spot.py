"""Boston Dynamics Spot through ``bosdyn-client`` (``pip install 'signnav[spot]'``).

``with SpotRobot(...)``: authenticate with credentials from environment variables (only
there; they are passed to the SDK and never stored, printed or logged), wait for time
sync, refuse to go on while E-stopped, take the body lease (kept alive, returned at the
end), power on and stand. ``go_to`` sends one synchro SE(2) trajectory point in the
odometry frame (``odom``, the frame of the calibration) with a speed limit, then polls
the command feedback until the robot is at the goal and its body settled, or the
timeout passes (then it stops the robot). On the way out it sits and powers off.

``images()`` (for ``--perception ocr``) asks the image service for every camera's
picture and its depth (``get_image`` with one request a source, by default the five
body cameras with their ``*_depth_in_visual_frame`` sources) and reads each
``ImageResponse`` as the SDK gives it (:func:`camera_image`): the pixels (JPEG or raw
RGB / grey), the depth (raw ``DEPTH_U16`` over the source's ``depth_scale``), the
pinhole intrinsics of the ``ImageSource``, and where the camera was from the shot's
own frame tree snapshot (odom -> the image sensor's frame; its height from the ground
plane estimate ``gpe`` where the snapshot has it). A response that is not OK, or not
readable, is a skipped reading, never a fault.

The message builders (:func:`se2_goal_command`, :func:`pose_from_state`,
:func:`camera_image`) are plain functions over the SDK's protobufs, so tests check
frames, poses, yaw and pictures without a robot.
"""

from __future__ import annotations

import logging
import math
import os
import time
from collections.abc import Callable, Sequence
from types import TracebackType
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from signnav.errors import ConfigError, RobotError
from signnav.robot.base import MoveResult
from signnav.robot.camera import CameraImage, Capture, upright_turns
from signnav.robot.frame import Pose2D

if TYPE_CHECKING:
    from signnav.robot.config import SpotSpec

__all__ = ["BODY_CAMERAS", "SpotRobot", "camera_image", "pose_from_state",
           "se2_goal_command", "settled"]

LOG = logging.getLogger(__name__)
ODOM = "odom"
BODY = "body"
GROUND = "gpe"
#: Spot's five body cameras, each with the depth the robot aligns to its picture.
BODY_CAMERAS: tuple[tuple[str, str | None], ...] = tuple(
    (f"{name}_fisheye_image", f"{name}_depth_in_visual_frame")
    for name in ("frontleft", "frontright", "left", "right", "back"))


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


def _pixels(image: Any, what: str) -> NDArray[Any]:
    """The pixels of an ``image_pb2.Image``: (rows, cols, 3) or (rows, cols) uint8, or
    (rows, cols) uint16 for depth."""
    from bosdyn.api import image_pb2

    img = image_pb2.Image
    rows, cols = int(image.rows), int(image.cols)
    data = bytes(image.data)
    if not data:
        raise RobotError(f"{what}: no image data")
    if image.format == img.FORMAT_JPEG:
        import io

        from PIL import Image, UnidentifiedImageError

        try:
            with Image.open(io.BytesIO(data)) as pic:
                grey = pic.mode in ("L", "I;16")
                out = np.asarray(pic.convert("L" if grey else "RGB"))
        except (UnidentifiedImageError, OSError, ValueError) as exc:
            raise RobotError(f"{what}: the JPEG does not decode ({exc})") from None
        return out
    if image.format != img.FORMAT_RAW:
        name = img.Format.Name(image.format) if image.format in img.Format.values() \
            else str(image.format)
        raise RobotError(f"{what}: image format {name} is not read (ask for JPEG or RAW)")
    formats: dict[int, tuple[int, np.dtype[Any]]] = {
        img.PIXEL_FORMAT_GREYSCALE_U8: (1, np.dtype(np.uint8)),
        img.PIXEL_FORMAT_RGB_U8: (3, np.dtype(np.uint8)),
        img.PIXEL_FORMAT_RGBA_U8: (4, np.dtype(np.uint8)),
        img.PIXEL_FORMAT_DEPTH_U16: (1, np.dtype("<u2")),
        img.PIXEL_FORMAT_GREYSCALE_U16: (1, np.dtype("<u2"))}
    known = formats.get(int(image.pixel_format))
    if known is None:
        raise RobotError(f"{what}: pixel format {image.pixel_format} is not read")
    n, dtype = known
    size = rows * cols * n * dtype.itemsize
    if rows < 1 or cols < 1 or len(data) != size:
        raise RobotError(f"{what}: {len(data)} bytes of data for a {cols} x {rows} image "
                         f"of {n} channel(s) (want {size})")
    values: NDArray[Any] = np.frombuffer(data, dtype=dtype).reshape(rows, cols, n)
    if image.pixel_format == img.PIXEL_FORMAT_GREYSCALE_U16:
        high: NDArray[Any] = (values[:, :, 0] >> 8).astype(np.uint8)
        return high
    return values[:, :, 0] if n == 1 else values[:, :, :3]


def _intrinsics(source: Any, what: str) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) of an ``ImageSource`` (its pinhole model, or the pinhole part of a
    distorted one: the distortion is not undone)."""
    model = source.WhichOneof("camera_models")
    if model is None:
        raise RobotError(f"{what}: the image source gives no camera model (intrinsics)")
    intrinsics = getattr(source, model).intrinsics
    if model != "pinhole":
        intrinsics = intrinsics.pinhole_intrinsics
    return (float(intrinsics.focal_length.x), float(intrinsics.focal_length.y),
            float(intrinsics.principal_point.x), float(intrinsics.principal_point.y))


def camera_image(visual: Any, depth: Any | None = None, *, frame_name: str = ODOM
                 ) -> CameraImage:
    """The :class:`~signnav.robot.camera.CameraImage` of an ``ImageResponse`` (and of the
    response of its ``*_depth_in_visual_frame`` source, when given).

    Raises :class:`RobotError` for a response that is not one: a status that is not OK,
    data that does not decode or fit its size, no intrinsics, no transform from
    ``frame_name`` to the image sensor in the shot's snapshot.
    """
    _sdk()
    from bosdyn.api import image_pb2
    from bosdyn.client.frame_helpers import get_a_tform_b

    name = visual.source.name or visual.shot.frame_name_image_sensor or "camera"
    if visual.status != image_pb2.ImageResponse.STATUS_OK:
        raise RobotError(f"{name}: the image service answered "
                         f"{image_pb2.ImageResponse.Status.Name(visual.status)}")
    pixels = _pixels(visual.shot.image, name)
    if pixels.dtype != np.uint8:
        raise RobotError(f"{name}: a depth image is not a picture")
    fx, fy, cx, cy = _intrinsics(visual.source, name)
    shot = visual.shot
    tf = get_a_tform_b(shot.transforms_snapshot, frame_name, shot.frame_name_image_sensor,
                       validate=False)
    if tf is None:
        raise RobotError(f"{name}: the shot's frame tree has no {frame_name} -> "
                         f"{shot.frame_name_image_sensor!r} transform")
    rot = tf.rotation
    axis = rot.transform_point(0.0, 0.0, 1.0)
    right = rot.transform_point(1.0, 0.0, 0.0)
    down = rot.transform_point(0.0, 1.0, 0.0)
    ground = get_a_tform_b(shot.transforms_snapshot, GROUND, shot.frame_name_image_sensor,
                           validate=False)
    height = float(ground.z if ground is not None else tf.z)
    pose = Pose2D(float(tf.x), float(tf.y), math.atan2(axis[1], axis[0]))
    depth_m: NDArray[np.float32] | None = None
    if depth is not None:
        dname = depth.source.name or f"{name} depth"
        if depth.status != image_pb2.ImageResponse.STATUS_OK:
            raise RobotError(f"{dname}: the image service answered "
                             f"{image_pb2.ImageResponse.Status.Name(depth.status)}")
        raw = _pixels(depth.shot.image, dname)
        if raw.dtype == np.uint8 or raw.ndim != 2:
            raise RobotError(f"{dname}: not a DEPTH_U16 image")
        scale = float(depth.source.depth_scale) or 1000.0
        depth_m = (raw.astype(np.float32) / np.float32(scale))
    return CameraImage(name=name, image=pixels, depth_m=depth_m, fx=fx, fy=fy, cx=cx, cy=cy,
                       pose=pose, pitch=math.atan2(-axis[2], math.hypot(axis[0], axis[1])),
                       turns=upright_turns(right, down), height_m=height)


class SpotRobot:
    """A :class:`~signnav.robot.base.Robot` on Spot.

    Args:
        hostname: The robot's address.
        username_env / password_env: The environment variables holding the credentials.
        sdk_factory: ``bosdyn.client.create_standard_sdk`` (tests pass a stand-in).
        lease_keepalive: ``bosdyn.client.lease.LeaseKeepAlive`` (likewise).
        cameras: The image sources ``images()`` asks for: (picture, its depth or
            ``None``) each (default :data:`BODY_CAMERAS`).
    """

    name = "spot"

    def __init__(self, hostname: str, *, username_env: str = "BOSDYN_CLIENT_USERNAME",
                 password_env: str = "BOSDYN_CLIENT_PASSWORD", client_name: str = "signnav",
                 max_speed_mps: float = 0.5, max_turn_rad_s: float = 0.8,
                 poll_s: float = 0.2, sdk_factory: Callable[[str], Any] | None = None,
                 lease_keepalive: Callable[..., Any] | None = None,
                 sleep: Callable[[float], None] = time.sleep,
                 clock: Callable[[], float] = time.time,
                 cameras: Sequence[tuple[str, str | None]] = BODY_CAMERAS) -> None:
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
        self._image: Any = None
        self.cameras = tuple((str(v), None if d is None else str(d)) for v, d in cameras)
        self.errors: list[str] = []  # what failed while stopping or shutting down

    @classmethod
    def from_spec(cls, spec: SpotSpec) -> SpotRobot:
        hostname = spec.hostname or os.environ.get("SPOT_HOSTNAME")
        if not hostname:
            raise ConfigError("robot.spot.hostname is not set (nor $SPOT_HOSTNAME)")
        return cls(hostname, username_env=spec.username_env, password_env=spec.password_env,
                   client_name=spec.client_name, max_speed_mps=spec.max_speed_mps,
                   max_turn_rad_s=spec.max_turn_rad_s,
                   cameras=[(c.image, c.depth) for c in spec.cameras])

    def __repr__(self) -> str:
        return f"SpotRobot(hostname={self.hostname!r})"

    # -- session -------------------------------------------------------------------------
    def __enter__(self) -> SpotRobot:
        client = _sdk()
        from bosdyn.client.image import ImageClient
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
            if self.cameras:
                self._image = robot.ensure_client(ImageClient.default_service_name)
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
        self._robot = self._command = self._state = self._lease = self._image = None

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

    def images(self) -> Capture:
        """Every camera's picture and depth now (see the module docstring); a camera
        that gave none, or the image service failing, is a skipped line, never raised."""
        self._ready()
        if not self.cameras or self._image is None:
            return Capture(skipped=("spot: no cameras configured (robot.spot.cameras)",))
        from bosdyn.client.image import build_image_request

        sources = [s for pair in self.cameras for s in pair if s is not None]
        try:
            responses = self._image.get_image([build_image_request(s) for s in sources])
        except Exception as exc:  # the service failed: nothing read this step
            return Capture(skipped=(f"spot image service: {type(exc).__name__}: "
                                    f"{_first_line(exc)}",))
        by_source = {r.source.name: r for r in responses}
        images: list[CameraImage] = []
        skipped: list[str] = []
        for visual, depth in self.cameras:
            missing = [s for s in (visual, depth) if s is not None and s not in by_source]
            if missing:
                skipped.append(f"{missing[0]}: no image in the answer")
                continue
            try:
                images.append(camera_image(by_source[visual],
                                           by_source.get(depth) if depth else None))
            except Exception as exc:  # one broken image: skip it, keep the others
                why = str(exc) if isinstance(exc, RobotError) else \
                    f"{type(exc).__name__}: {_first_line(exc)}"
                skipped.append(f"{visual}: {why}"[:300] if not why.startswith(visual)
                               else why[:300])
        return Capture(images=tuple(images), skipped=tuple(skipped))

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
