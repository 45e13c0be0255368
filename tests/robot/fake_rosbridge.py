"""A small fake rosbridge server for the tests: the rosbridge v2 JSON protocol over a
WebSocket on 127.0.0.1, with a pretend nav2 behind it.

It answers ``subscribe`` to the pose topic (``/amcl_pose``, or ``/tf`` with map -> odom
-> base_link) by publishing the robot's pose, and ``send_action_goal`` on
``/navigate_to_pose`` with feedback, a pose update and a result (or, with ``hang``,
nothing until a ``cancel_action_goal``). With ``bad_pose`` it publishes that message (a
broken sensor's: NaN, inf, malformed) in place of the pose from the ``bad_after``-th
publication on. With ``camera`` (a function of the robot's map pose giving topic ->
message) it publishes those messages when they are subscribed to and after each goal,
before the goal's result (a camera's ``sensor_msgs/Image``, its camera info and its
depth, as rosbridge sends them). It records every message it gets. It listens on
a free port of 127.0.0.1 only, and stops by itself after ``lifetime_s`` at the latest.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import math
import threading
from collections.abc import Callable
from typing import Any

import websockets
from websockets.asyncio.server import ServerConnection, serve


def _quaternion(yaw: float) -> dict[str, float]:
    return {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)}


def _yaw(q: dict[str, float]) -> float:
    return math.atan2(2.0 * (q["w"] * q["z"] + q["x"] * q["y"]),
                      1.0 - 2.0 * (q["y"] ** 2 + q["z"] ** 2))


class FakeRosbridge:
    def __init__(self, *, start: tuple[float, float, float] = (0.0, 0.0, 0.0),
                 pose_source: str = "amcl", hang: bool = False, abort: bool = False,
                 odom_offset: tuple[float, float, float] = (1.0, -2.0, 0.5),
                 bad_pose: Any = None, bad_after: int = 0,
                 camera: Callable[[tuple[float, float, float]], dict[str, Any]] | None = None,
                 lifetime_s: float = 60.0) -> None:
        self.pose = start  # map frame
        self.pose_source = pose_source
        self.hang = hang
        self.abort = abort
        self.odom_offset = odom_offset  # map_T_odom, for the tf chain
        self.lifetime_s = lifetime_s
        self.bad_pose = bad_pose  # published as the pose message from publication bad_after on
        self.bad_after = bad_after
        self.camera = camera
        self.camera_topics: set[str] = set()  # subscribed to
        self.published = 0
        self.received: list[dict[str, Any]] = []
        self.port = 0
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._ready = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name="fake-rosbridge")

    # -- lifecycle -------------------------------------------------------------------------
    def __enter__(self) -> FakeRosbridge:
        self._thread.start()
        if not self._ready.wait(10):
            raise RuntimeError("fake rosbridge did not start")
        return self

    def __exit__(self, *exc: object) -> None:
        if self._loop is not None and self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
        self._thread.join(10)

    def _run(self) -> None:
        asyncio.run(self._main())

    async def _main(self) -> None:
        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        async with serve(self._handle, "127.0.0.1", 0) as server:
            self.port = next(iter(server.sockets)).getsockname()[1]
            self._ready.set()
            with contextlib.suppress(TimeoutError):  # the lifetime is up: stop by itself
                await asyncio.wait_for(self._stop.wait(), self.lifetime_s)

    def ops(self, op: str) -> list[dict[str, Any]]:
        return [m for m in self.received if m.get("op") == op]

    # -- protocol --------------------------------------------------------------------------
    async def _handle(self, ws: ServerConnection) -> None:
        try:
            async for raw in ws:
                message = json.loads(raw)
                self.received.append(message)
                op = message.get("op")
                if op == "subscribe" and message.get("topic") in ("/amcl_pose", "/tf"):
                    await self._publish_pose(ws)
                elif op == "subscribe":
                    self.camera_topics.add(message.get("topic", ""))
                    await self._publish_camera(ws, {message.get("topic", "")})
                elif op == "send_action_goal":
                    await self._goal(ws, message)
                elif op == "cancel_action_goal":
                    await ws.send(json.dumps({
                        "op": "action_result", "id": message["id"],
                        "action": message["action"], "values": {}, "status": 5,
                        "result": False}))
        except websockets.ConnectionClosed:
            return

    async def _publish_pose(self, ws: ServerConnection) -> None:
        self.published += 1
        if self.bad_pose is not None and self.published > self.bad_after:
            topic = "/amcl_pose" if self.pose_source == "amcl" else "/tf"
            await ws.send(json.dumps({"op": "publish", "topic": topic, "msg": self.bad_pose}))
            return
        x, y, yaw = self.pose
        if self.pose_source == "amcl":
            msg: dict[str, Any] = {"header": {"frame_id": "map"}, "pose": {
                "pose": {"position": {"x": x, "y": y, "z": 0.0},
                         "orientation": _quaternion(yaw)},
                "covariance": [0.0] * 36}}
            await ws.send(json.dumps({"op": "publish", "topic": "/amcl_pose", "msg": msg}))
            return
        ox, oy, oyaw = self.odom_offset  # map_T_odom; odom_T_base = inverse(map_T_odom) * pose
        c, s = math.cos(oyaw), math.sin(oyaw)
        bx, by = c * (x - ox) + s * (y - oy), -s * (x - ox) + c * (y - oy)
        transforms = [
            {"header": {"frame_id": "map"}, "child_frame_id": "odom",
             "transform": {"translation": {"x": ox, "y": oy, "z": 0.0},
                           "rotation": _quaternion(oyaw)}},
            {"header": {"frame_id": "odom"}, "child_frame_id": "base_link",
             "transform": {"translation": {"x": bx, "y": by, "z": 0.0},
                           "rotation": _quaternion(yaw - oyaw)}},
        ]
        await ws.send(json.dumps({"op": "publish", "topic": "/tf",
                                  "msg": {"transforms": transforms}}))

    async def _publish_camera(self, ws: ServerConnection, topics: set[str]) -> None:
        if self.camera is None:
            return
        for topic, msg in self.camera(self.pose).items():
            if topic in topics:
                await ws.send(json.dumps({"op": "publish", "topic": topic, "msg": msg}))

    async def _goal(self, ws: ServerConnection, message: dict[str, Any]) -> None:
        if self.hang:
            return
        target = message["args"]["pose"]["pose"]
        await ws.send(json.dumps({"op": "action_feedback", "id": message["id"],
                                  "action": message["action"],
                                  "values": {"distance_remaining": 0.5}}))
        if self.abort:
            await ws.send(json.dumps({"op": "action_result", "id": message["id"],
                                      "action": message["action"], "values": {},
                                      "status": 6, "result": False}))
            return
        self.pose = (target["position"]["x"], target["position"]["y"],
                     _yaw(target["orientation"]))
        await self._publish_pose(ws)
        await self._publish_camera(ws, self.camera_topics)
        await ws.send(json.dumps({"op": "action_result", "id": message["id"],
                                  "action": message["action"], "values": {"result": {}},
                                  "status": 4, "result": True}))
