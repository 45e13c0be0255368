"""The robot interface the deployment loop drives: a pose, a go-to, a stop."""

from __future__ import annotations

from dataclasses import dataclass
from types import TracebackType
from typing import Protocol, runtime_checkable

from signnav.robot.frame import Pose2D

__all__ = ["MoveResult", "Robot"]


@dataclass(frozen=True, slots=True)
class MoveResult:
    """How a ``go_to`` ended: ``reached`` the goal (settled there) or not, and why."""

    reached: bool
    detail: str = ""


@runtime_checkable
class Robot(Protocol):
    """A mobile base commanded with SE(2) goals in its odometry frame.

    ``with robot:`` connects and readies it (power on, stand) and releases it on the
    way out (sit, power off); ``stop()`` halts any motion now and must be safe to call
    at any time, more than once.
    """

    name: str

    def pose(self) -> Pose2D:
        """The body's pose in the odometry frame (``odom_T_body``)."""
        ...

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        """Walk to ``pose`` (odometry frame) and wait until settled or ``timeout`` seconds."""
        ...

    def stop(self) -> None: ...

    def __enter__(self) -> Robot: ...

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None: ...
