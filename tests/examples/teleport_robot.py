"""An example robot adapter, ``teleport``: a robot that is wherever it is sent, at once
(perfect odometry, no faults). An adapter is a :class:`~signnav.robot.base.Robot` and a
factory registered in :data:`~signnav.robot.session.ROBOTS` (docs/extending.md)."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from types import TracebackType

from signnav.robot.base import MoveResult, Robot
from signnav.robot.config import DeployConfig
from signnav.robot.frame import Pose2D
from signnav.robot.session import ROBOTS
from signnav.world.cells import Cell


class TeleportRobot:
    """A :class:`Robot` whose pose is the last goal it was sent to."""

    name = "teleport"

    def __init__(self, start: Pose2D) -> None:
        self._pose = start
        self.moves = 0
        self._clock = itertools.count()

    def pose(self) -> Pose2D:
        return self._pose

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        self._pose = pose
        self.moves += 1
        return MoveResult(reached=True)

    def stop(self) -> None:
        pass

    def clock(self) -> float:
        return float(next(self._clock))  # one second a reading

    def __enter__(self) -> Robot:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.stop()


@ROBOTS.register("teleport", summary="a robot that is wherever it is sent (an example)")
def make_teleport(config: DeployConfig, cell: Cell | None, seed: int | None,
                  ) -> tuple[Robot, Callable[[], float]]:
    robot = TeleportRobot(Pose2D(0.0, 0.0, 0.0))
    return robot, robot.clock
