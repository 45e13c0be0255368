"""The robot interface the deployment loop drives: a pose, a go-to, a stop; and, for a
robot that changes floor, which stairs and lifts it can take and a ride on one."""

from __future__ import annotations

from dataclasses import dataclass
from types import TracebackType
from typing import Protocol, runtime_checkable

from signnav.robot.frame import Pose2D
from signnav.world.levels import LINK_KINDS, LinkKind

__all__ = ["LinkRider", "MoveResult", "Robot", "rides"]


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


@runtime_checkable
class LinkRider(Protocol):
    """A robot that changes floor: it says which links it can take (``stairs``: it
    climbs them; ``lift``: it calls one and rides it) and takes one.

    A robot without these methods takes neither; in a building of levels the deployment
    loop then keeps it to the floors it can reach without them.
    """

    def can_ride(self, kind: LinkKind) -> bool:
        """Whether the robot can take stairs (``"stairs"``) or call a lift (``"lift"``)."""
        ...

    def ride(self, kind: LinkKind, from_floor: int, to_floor: int, arrive: Pose2D,
             timeout: float) -> MoveResult:
        """From where it stands (the link's cell on ``from_floor``), take the stairs or
        call the lift and ride it to ``to_floor``, arriving at ``arrive`` (odometry
        frame) within ``timeout`` seconds. ``reached`` False: it is still on
        ``from_floor`` (the lift did not come in time, the stairs were blocked)."""
        ...


def rides(robot: object) -> tuple[LinkKind, ...]:
    """The kinds of link ``robot`` can take (none for a robot that is no
    :class:`LinkRider`)."""
    if not isinstance(robot, LinkRider):
        return ()
    return tuple(kind for kind in LINK_KINDS if robot.can_ride(kind))
