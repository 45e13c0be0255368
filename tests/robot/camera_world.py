"""A small building the robot tests' cameras look at, and its pictures as robots send them.

The simulator's camera renders what a robot at a map pose would see (:func:`render`);
the Spot and rosbridge fakes wrap those pixels, the depth and the intrinsics in the real
message types (:func:`spot_responses`, :func:`ros_messages`).
"""

from __future__ import annotations

import base64
import dataclasses
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from signnav.robot.frame import GridFrame, Pose2D
from signnav.world.camera import CameraRig
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap, Label
from signnav.world.plates import building_style, mount_plates

#: The labelled door, and where a robot stands to read it (two cells below, facing up).
DOOR = (2, 8)
ROOM = "607"
STAND = (4, 8)
SIZE = (640, 360)
CELL_M = 1.0
SENSOR = f"camera:fov=90:range=12:size={SIZE[0]}x{SIZE[1]}:cameras=1"


def wall_map() -> GridMap:
    """A corridor (rows 3-6) below a wall of three rooms' doors (row 2); room 607 at
    :data:`DOOR`."""
    kinds = np.full((8, 17), CellKind.WALL, dtype=np.int8)
    kinds[0:2, 1:16] = CellKind.FREE
    kinds[0:2, 5] = kinds[0:2, 11] = CellKind.WALL  # three rooms, one door each
    kinds[3:7, 1:16] = CellKind.FREE  # the corridor their plates face
    for c in (3, 8, 13):
        kinds[2, c] = CellKind.DOOR
    return GridMap(name="camera-wall", kinds=kinds, labels={DOOR: Label(room=ROOM)},
                   meta={"frame": {"resolution": CELL_M, "origin": [0.0, 0.0, 0.0]}})


def rig(grid_map: GridMap) -> CameraRig:
    style = dataclasses.replace(building_style(grid_map.name), font="DejaVu Sans", gloss=0.0)
    plates = [dataclasses.replace(p, style=style) for p in mount_plates(grid_map)]
    return CameraRig(grid_map, fov=90, range_cells=12, size=SIZE, cameras=1, plates=plates)


def render(camera: CameraRig, frame: GridFrame, pose: Pose2D
           ) -> tuple[NDArray[np.uint8], NDArray[np.float32], float]:
    """(RGB pixels, per-pixel depth in metres, focal in pixels) that a camera at the map
    pose ``pose`` (its optical axis along the yaw) sees."""
    r, c = frame.cell_coords(pose.x, pose.y)
    shot = camera.frame_at(c + 0.5, r + 0.5, -(pose.yaw - frame.heading))
    image = np.ascontiguousarray(shot.image)
    w, h = shot.width, shot.height
    cols = np.minimum((np.arange(w) * shot.scale).astype(np.int64), len(shot.depth) - 1)
    depth = np.repeat(shot.depth[cols][None, :], h, axis=0).astype(np.float32)
    return image, depth, shot.focal


# -- Spot: image_pb2 ------------------------------------------------------------------------
def spot_responses(image: NDArray[np.uint8], depth: NDArray[np.float32], focal: float,
                   body: Pose2D, *, name: str = "frontleft_fisheye_image",
                   sideways: bool = False, jpeg: bool = False) -> list[Any]:
    """The ``ImageResponse`` pair (picture, depth in its frame) Spot's image service gives
    for a camera on the body looking along the body's x axis, 1.3 m above the ground;
    ``sideways``: the camera is mounted rolled a quarter turn, as Spot's front cameras
    are (its picture arrives on its side)."""
    from bosdyn.api import geometry_pb2, image_pb2
    from bosdyn.client.math_helpers import Quat, SE3Pose

    sensor = f"{name}_sensor"
    snapshot = geometry_pb2.FrameTreeSnapshot()
    odom_T_body = SE3Pose(body.x, body.y, 0.0, Quat.from_yaw(body.yaw))
    # Optical axes: z forward (body x), x right (-body y), y down (-body z).
    rot = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    if sideways:  # rolled about the optical axis: image right is the world's down
        roll = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        rot = rot @ roll
        image = np.ascontiguousarray(np.rot90(image, 1))
        depth = np.ascontiguousarray(np.rot90(depth, 1))
    body_T_camera = SE3Pose(0.0, 0.0, 0.8, Quat.from_matrix(rot))
    edges = snapshot.child_to_parent_edge_map
    edges["odom"].parent_frame_name = ""
    for child, parent, tf in (("body", "odom", odom_T_body),
                              ("gpe", "body", SE3Pose(0.0, 0.0, -0.5, Quat())),
                              (sensor, "body", body_T_camera)):
        edges[child].parent_frame_name = parent
        edges[child].parent_tform_child.CopyFrom(tf.to_proto())
    h, w = image.shape[:2]
    fx = fy = focal
    cx, cy = w / 2, h / 2
    out = []
    for source, pixels in ((name, image), (name.replace("fisheye_image", "depth_in_visual_frame"),
                                           depth)):
        resp = image_pb2.ImageResponse(status=image_pb2.ImageResponse.STATUS_OK)
        resp.source.name = source
        resp.source.rows, resp.source.cols = h, w
        intr = resp.source.pinhole.intrinsics
        intr.focal_length.x, intr.focal_length.y = fx, fy
        intr.principal_point.x, intr.principal_point.y = cx, cy
        shot = resp.shot
        shot.transforms_snapshot.CopyFrom(snapshot)
        shot.frame_name_image_sensor = sensor
        shot.image.rows, shot.image.cols = h, w
        if pixels.dtype == np.uint8:
            if jpeg:
                import io

                from PIL import Image

                buf = io.BytesIO()
                Image.fromarray(pixels).save(buf, format="JPEG", quality=95)
                shot.image.format = image_pb2.Image.FORMAT_JPEG
                shot.image.data = buf.getvalue()
            else:
                shot.image.format = image_pb2.Image.FORMAT_RAW
                shot.image.pixel_format = image_pb2.Image.PIXEL_FORMAT_RGB_U8
                shot.image.data = pixels.tobytes()
        else:
            resp.source.depth_scale = 1000.0
            mm = np.where(np.isfinite(pixels), np.round(pixels * 1000.0), 0)
            shot.image.format = image_pb2.Image.FORMAT_RAW
            shot.image.pixel_format = image_pb2.Image.PIXEL_FORMAT_DEPTH_U16
            shot.image.data = np.clip(mm, 0, 65535).astype("<u2").tobytes()
        out.append(resp)
    return out


# -- ROS 2: sensor_msgs over rosbridge JSON -------------------------------------------------
def ros_messages(image: NDArray[np.uint8], depth: NDArray[np.float32], focal: float,
                 ) -> dict[str, dict[str, Any]]:
    """topic -> message of a camera, as rosbridge sends them: ``rgb8`` pixels and
    ``32FC1`` depth with their bytes in base64, and the camera info's ``k``."""
    h, w = image.shape[:2]
    d = np.where(np.isfinite(depth), depth, 0.0).astype("<f4")
    header = {"frame_id": "camera_optical", "stamp": {"sec": 0, "nanosec": 0}}
    return {
        "/camera/image_raw": {"header": header, "height": h, "width": w, "encoding": "rgb8",
                              "is_bigendian": 0, "step": 3 * w,
                              "data": base64.b64encode(image.tobytes()).decode("ascii")},
        "/camera/depth/image_raw": {"header": header, "height": h, "width": w,
                                    "encoding": "32FC1", "is_bigendian": 0, "step": 4 * w,
                                    "data": base64.b64encode(d.tobytes()).decode("ascii")},
        "/camera/camera_info": {"header": header, "height": h, "width": w,
                                "distortion_model": "plumb_bob", "d": [0.0] * 5,
                                "k": [focal, 0.0, w / 2, 0.0, focal, h / 2, 0.0, 0.0, 1.0]},
    }


def read_to_the_room(robot: Any, grid_map: GridMap, frame: GridFrame, log_path: Any
                     ) -> tuple[Any, list[dict[str, Any]]]:
    """Deploy ``robot`` to :data:`ROOM` reading its cameras (``signnav``, the real OCR
    engine); the result and the log's events."""
    import json

    import pytest

    pytest.importorskip("rapidocr_onnxruntime")  # the real engine reads the plates
    from signnav.robot.calibration import Calibration
    from signnav.robot.loop import DeployLimits, DeployLog, deploy

    log = DeployLog(log_path)
    try:
        result = deploy(robot, grid_map, f"Go to room {ROOM}", frame=frame,
                        calibration=Calibration.identity(), method="signnav",
                        perception="ocr", sensor=SENSOR, log=log,
                        limits=DeployLimits(max_steps=12))
    finally:
        log.close()
    return result, [json.loads(x) for x in log_path.read_text().splitlines()]


def facing_up(frame: GridFrame, cell: tuple[int, int]) -> Pose2D:
    """The map pose at ``cell``'s centre looking up the map (towards row 0)."""
    x, y = frame.cell_centre(cell)
    return Pose2D(x, y, frame.heading + math.pi / 2)
