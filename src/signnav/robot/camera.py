"""A robot's camera images as the perception reads them (``--perception ocr`` on a robot).

A robot adapter with cameras (:class:`CameraRobot`) answers ``images()`` with a
:class:`Capture`: one :class:`CameraImage` a camera that gave a usable picture (its
pixels, its depth aligned to them, its pinhole intrinsics and where it was, in the
odometry frame), and one line for each camera that gave none or a broken one. The
deployment loop turns each image into a :class:`~signnav.world.camera.ImageFrame` in
the grid (:func:`image_frame`) and hands the frames to the same reader the simulator's
camera feeds; a camera that gave nothing is a logged skipped reading, never a fault:
the robot goes on with the text it has.

:func:`image_frame` brings a real camera to the ideal pinhole the reader assumes: the
picture is turned upright by quarter turns (Spot's front cameras are mounted on their
side), cut round its principal point so that point is the centre, and stretched to
square pixels; the depth goes through the same steps. A camera pitched up or down
keeps its bearing per column (what placing a plate needs) and its depth is taken to
the floor plane; what pitch does to the rows is not modelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from signnav.errors import RobotError
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.world.camera import CAMERA_Z_M, ImageFrame

__all__ = ["CameraImage", "CameraRobot", "Capture", "image_frame", "upright_turns"]

#: Smallest picture (pixels a side) worth reading, and the largest (a 16K sensor).
MIN_SIDE_PX = 8
MAX_SIDE_PX = 16384
#: Pixels whose aspect (fy / fx) is off square by less than this are taken as square.
SQUARE_TOLERANCE = 0.01


@dataclass(frozen=True, slots=True, kw_only=True)
class CameraImage:
    """One camera's picture, as a robot's SDK gives it.

    Attributes:
        name: The camera (an image source, a topic).
        image: (H, W, 3) RGB or (H, W) grey, uint8.
        depth_m: Metres along the optical axis, per pixel, aligned with ``image`` (any
            resolution covering the same view); 0, NaN or inf where there is none.
            ``None`` for a camera without depth (nothing it shows can be placed).
        fx, fy, cx, cy: Pinhole intrinsics, pixels of ``image``.
        pose: The camera in the odometry frame, on the floor plane: its position and
            the yaw of its optical axis.
        pitch: How far the optical axis points below the horizontal (radians).
        turns: Quarter turns counter-clockwise that stand ``image`` upright
            (:func:`upright_turns`).
        height_m: The camera's height above the floor.
    """

    name: str
    image: NDArray[np.uint8]
    depth_m: NDArray[np.float32] | None
    fx: float
    fy: float
    cx: float
    cy: float
    pose: Pose2D
    pitch: float = 0.0
    turns: int = 0
    height_m: float = CAMERA_Z_M


@dataclass(frozen=True, slots=True)
class Capture:
    """What one ``images()`` call got: the usable images, and why each other camera
    gave none (one line each)."""

    images: tuple[CameraImage, ...] = ()
    skipped: tuple[str, ...] = ()


@runtime_checkable
class CameraRobot(Protocol):
    """A robot whose cameras the deployment loop can read."""

    name: str

    def images(self) -> Capture:
        """The latest picture of every camera; never raises for a camera that gave none."""
        ...


def upright_turns(right: tuple[float, float, float], down: tuple[float, float, float]) -> int:
    """Quarter turns counter-clockwise (``np.rot90``'s ``k``) that stand a picture upright,
    from where the camera's x axis (image right) and y axis (image down) point in a frame
    whose z is up: the turn after which the image's down points most nearly down."""
    # After k turns the image's down is, in camera axes: +y, -x, -y, +x.
    downs = (down[2], -right[2], -down[2], right[2])
    return int(np.argmin(downs))


def _turn(image: NDArray[Any], fx: float, fy: float, cx: float, cy: float,
          turns: int) -> tuple[NDArray[Any], float, float, float, float]:
    """``image`` turned ``turns`` quarter turns counter-clockwise, with its intrinsics."""
    h, w = image.shape[:2]
    k = turns % 4
    out = np.rot90(image, k)
    if k == 1:  # (u, v) -> (v, w - u)
        return out, fy, fx, cy, w - cx
    if k == 2:
        return out, fx, fy, w - cx, h - cy
    if k == 3:  # (u, v) -> (h - v, u)
        return out, fy, fx, h - cy, cx
    return out, fx, fy, cx, cy


def _resize(values: NDArray[Any], rows: int, cols: int) -> NDArray[Any]:
    """Nearest-neighbour resampling to (rows, cols)."""
    h, w = values.shape[:2]
    ri = np.minimum(((np.arange(rows) + 0.5) * h / rows).astype(np.int64), h - 1)
    ci = np.minimum(((np.arange(cols) + 0.5) * w / cols).astype(np.int64), w - 1)
    out: NDArray[Any] = values[ri][:, ci]
    return out


def _check(shot: CameraImage) -> None:
    img = shot.image
    if not isinstance(img, np.ndarray) or img.dtype != np.uint8 or img.ndim not in (2, 3) \
            or (img.ndim == 3 and img.shape[2] not in (1, 3, 4)):
        raise RobotError(f"camera {shot.name}: the image is not (H, W) or (H, W, 3) uint8")
    h, w = img.shape[:2]
    if not (MIN_SIDE_PX <= h <= MAX_SIDE_PX and MIN_SIDE_PX <= w <= MAX_SIDE_PX):
        raise RobotError(f"camera {shot.name}: a {w} x {h} image is too small or too large")
    for name in ("fx", "fy", "cx", "cy", "pitch", "height_m"):
        if not math.isfinite(getattr(shot, name)):
            raise RobotError(f"camera {shot.name}: {name} is not finite")
    if not (shot.fx > 0 and shot.fy > 0 and 0 < shot.cx < w and 0 < shot.cy < h):
        raise RobotError(f"camera {shot.name}: intrinsics fx={shot.fx:g} fy={shot.fy:g} "
                         f"cx={shot.cx:g} cy={shot.cy:g} do not fit a {w} x {h} image")
    if not shot.pose.is_finite():
        raise RobotError(f"camera {shot.name}: its pose is not finite")
    if shot.depth_m is not None and (not isinstance(shot.depth_m, np.ndarray)
                                     or shot.depth_m.ndim != 2 or shot.depth_m.size == 0):
        raise RobotError(f"camera {shot.name}: the depth is not an (H, W) array")


def image_frame(shot: CameraImage, *, camera: int, frame: GridFrame,
                calibration: Calibration, range_m: float) -> ImageFrame:
    """``shot`` as a frame of the grid (see the module docstring).

    Raises :class:`RobotError` for an image that cannot be one: not uint8 pixels, too
    small, intrinsics or a pose that are not finite or do not fit the picture.
    """
    _check(shot)
    image, fx, fy, cx, cy = _turn(shot.image, shot.fx, shot.fy, shot.cx, shot.cy, shot.turns)
    h, w = image.shape[:2]
    depth = None
    if shot.depth_m is not None:
        d = np.asarray(shot.depth_m, dtype=np.float32)
        d = np.rot90(d, shot.turns % 4)
        depth = _resize(d, h, w).astype(np.float32)
        depth = np.where(np.isfinite(depth) & (depth > 0), depth, np.inf).astype(np.float32)
        depth *= np.float32(math.cos(shot.pitch))  # to the floor plane
    # The principal point to the centre: keep what lies symmetric about it.
    hw = math.floor(min(cx, w - cx))
    hh = math.floor(min(cy, h - cy))
    x0, y0 = round(cx) - hw, round(cy) - hh
    x0, y0 = max(0, x0), max(0, y0)
    x1, y1 = min(w, x0 + 2 * hw), min(h, y0 + 2 * hh)
    if x1 - x0 < MIN_SIDE_PX or y1 - y0 < MIN_SIDE_PX:
        raise RobotError(f"camera {shot.name}: its principal point ({cx:g}, {cy:g}) is too "
                         "near the edge of the picture")
    image = image[y0:y1, x0:x1]
    if depth is not None:
        depth = depth[y0:y1, x0:x1]
    # Square pixels: the rows stretched by fx / fy.
    if abs(fy / fx - 1.0) > SQUARE_TOLERANCE:
        rows = max(MIN_SIDE_PX, round(image.shape[0] * fx / fy))
        image = _resize(image, rows, image.shape[1])
        if depth is not None:
            depth = _resize(depth, rows, depth.shape[1])
    width = image.shape[1]
    fov = math.degrees(2.0 * math.atan((width / 2) / fx))
    here = calibration.to_grid(shot.pose)
    r, c = frame.cell_coords(here.x, here.y)
    # The camera's grid yaw: x along the columns, y down the rows (world yaw is
    # counter-clockwise, up the rows).
    yaw = -(here.yaw - frame.heading)
    return ImageFrame.of(np.ascontiguousarray(image), depth_m=depth, camera=camera,
                         x=c + 0.5, y=r + 0.5, yaw=yaw, fov=fov, cell_m=frame.resolution,
                         range_m=range_m, z_m=shot.height_m)
