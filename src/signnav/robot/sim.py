"""A kinematic simulated robot with seeded faults, to test the deployment loop without one.

The robot has a true pose and an odometry estimate, both in its odometry frame, equal at
the start. ``go_to`` drives until the *odometry* reads the goal (give or take
``noise_m``); the true motion is the measured one plus a random walk of ``drift_m`` and
``yaw_drift_rad`` per square-root metre travelled, so the two drift apart as odometry
does. A move may fail (the robot stays), stop part way, or time out (it covers
``speed_mps * timeout``); ``fault_after`` raises a :class:`RobotError` on that move,
as a lost motor power would. Time is simulated (:class:`SimClock`): nothing sleeps.

In a building of levels it takes stairs and lifts (:class:`~signnav.robot.base.LinkRider`;
``stairs`` and ``lift`` say which it can): stairs take ``stairs_s`` seconds a floor; a
lift first has to come, after a wait drawn from an exponential distribution of mean
``lift_wait_s`` (a busy lift is slow to come), then takes ``lift_s`` seconds a floor. A
ride that would take longer than its timeout does not happen: the robot waited the
timeout out and is still on its floor. A ride ends at the pose the loop asked for (the
link's cell on the new floor), odometry and true pose moved alike (a lift carries the
robot; it does not walk).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import TracebackType

import numpy as np

from signnav.errors import ConfigError, RobotError
from signnav.robot.base import MoveResult
from signnav.robot.frame import Pose2D, wrap_angle
from signnav.world.files import check_number
from signnav.world.levels import LinkKind

__all__ = ["SimClock", "SimFaults", "SimulatedRobot"]


class SimClock:
    """Simulated seconds: the loop reads it, the simulated robot advances it."""

    def __init__(self, start: float = 0.0) -> None:
        self.t = start

    def __call__(self) -> float:
        return self.t

    def advance(self, seconds: float) -> None:
        self.t += max(0.0, seconds)


@dataclass(frozen=True, slots=True, kw_only=True)
class SimFaults:
    """What goes wrong, and how often (all off by default)."""

    drift_m: float = 0.0  # odometry position random walk, metres per sqrt(metre)
    yaw_drift_rad: float = 0.0  # odometry yaw random walk, radians per sqrt(metre)
    noise_m: float = 0.0  # std of where a move settles around its goal
    fail: float = 0.0  # probability a move fails outright (the robot stays put)
    partial: float = 0.0  # probability a move stops part way
    fault_after: int | None = None  # raise RobotError on this move (1-based)

    def __post_init__(self) -> None:
        for name in ("drift_m", "yaw_drift_rad", "noise_m"):
            value = getattr(self, name)
            if not (value >= 0 and math.isfinite(value)):
                raise ConfigError(f"sim {name} must be >= 0 (got {value!r})")
        for name in ("fail", "partial"):
            value = getattr(self, name)
            if not 0 <= value < 1:
                raise ConfigError(f"sim {name} must be a probability in [0, 1) (got {value!r})")
        if self.fault_after is not None and self.fault_after < 1:
            raise ConfigError(f"sim fault_after must be >= 1 (got {self.fault_after!r})")


class SimulatedRobot:
    """A :class:`~signnav.robot.base.Robot` that moves in a straight line, with faults.

    Args:
        start: The pose (odometry frame) it starts at; its odometry reads it exactly.
        faults: What goes wrong.
        seed: Seed of its own ``np.random.Generator``.
        speed_mps: Walking speed; a turn in place takes ``yaw / turn_rate`` seconds.
        clock: The simulated clock it advances (a new one by default).
    """

    name = "sim"

    def __init__(self, start: Pose2D, *, faults: SimFaults | None = None, seed: int = 0,
                 speed_mps: float = 0.5, turn_rate: float = 1.0,
                 clock: SimClock | None = None, stairs: bool = True, lift: bool = True,
                 stairs_s: float = 15.0, lift_s: float = 4.0, lift_wait_s: float = 20.0
                 ) -> None:
        check_number(speed_mps, "sim speed_mps", low=0.0, low_open=True)
        check_number(turn_rate, "sim turn_rate", low=0.0, low_open=True)
        check_number(stairs_s, "sim stairs_s (seconds a floor)", low=0.0, low_open=True)
        check_number(lift_s, "sim lift_s (seconds a floor)", low=0.0, low_open=True)
        check_number(lift_wait_s, "sim lift_wait_s (mean seconds a lift takes to come)",
                     low=0.0)
        self.takes: dict[str, bool] = {"stairs": bool(stairs), "lift": bool(lift)}
        self.stairs_s = stairs_s
        self.lift_s = lift_s
        self.lift_wait_s = lift_wait_s
        #: The floor it is on: ``None`` until a ride sets it.
        self.floor: int | None = None
        self.rides = 0
        if not start.is_finite():
            raise ConfigError(f"the simulated robot's start pose must be finite (got "
                              f"{start.to_list()})")
        self.true_pose = start
        self.odom = start
        self.faults = faults or SimFaults()
        self.rng = np.random.default_rng(seed)
        self.speed = speed_mps
        self.turn_rate = turn_rate
        self.clock = clock or SimClock()
        self.moves = 0
        self.stops = 0
        self.active = False

    def __enter__(self) -> SimulatedRobot:
        self.active = True
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.stop()
        self.active = False

    def pose(self) -> Pose2D:
        return self.odom

    def stop(self) -> None:
        self.stops += 1

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        if not pose.is_finite() or not timeout > 0:  # a real base refuses such a goal
            raise RobotError(f"sim: refused a goal that is not finite ({pose.to_list()}, "
                             f"timeout {timeout!r})")
        failed = self._begin("move failed")
        if failed is not None:
            return failed
        f = self.faults
        start = self.odom
        dist = start.distance(pose)
        turn = abs(wrap_angle(pose.yaw - start.yaw))
        duration = dist / self.speed + turn / self.turn_rate
        fraction, detail = 1.0, ""
        if f.partial and self.rng.random() < f.partial:
            fraction, detail = float(self.rng.uniform(0.1, 0.6)), "stopped short"
        if duration * fraction > timeout:
            fraction, detail = timeout / duration, f"timed out after {timeout:g} s"
        if fraction < 1.0:
            target = Pose2D(start.x + fraction * (pose.x - start.x),
                            start.y + fraction * (pose.y - start.y),
                            wrap_angle(start.yaw + fraction * wrap_angle(pose.yaw - start.yaw)))
        else:
            n = self.rng.normal(0.0, 1.0, size=3) * [f.noise_m, f.noise_m, f.noise_m / 2]
            target = Pose2D(pose.x + n[0], pose.y + n[1], wrap_angle(pose.yaw + n[2]))
        self._move_to(target)
        self.clock.advance(duration * fraction)
        return MoveResult(fraction >= 1.0, detail)

    def _begin(self, failure: str) -> MoveResult | None:
        """Count a move (or ride) and draw its faults: a lost motor power raises, a
        failed move is its result (the robot stays); ``None`` when it goes ahead."""
        self.moves += 1
        f = self.faults
        if f.fault_after is not None and self.moves >= f.fault_after:
            raise RobotError(f"simulated fault on move {self.moves}: motor power lost")
        if f.fail and self.rng.random() < f.fail:
            self.clock.advance(1.0)
            return MoveResult(False, f"{failure}: the robot did not move")
        return None

    def can_ride(self, kind: LinkKind) -> bool:
        return self.takes.get(kind, False)

    def ride(self, kind: LinkKind, from_floor: int, to_floor: int, arrive: Pose2D,
             timeout: float) -> MoveResult:
        if not arrive.is_finite() or not timeout > 0:
            raise RobotError(f"sim: refused a ride to a pose that is not finite "
                             f"({arrive.to_list()}, timeout {timeout!r})")
        if not self.can_ride(kind):
            raise RobotError(f"sim: this robot cannot take the {kind}")
        failed = self._begin(f"the {kind} ride failed")
        if failed is not None:
            return failed
        floors = abs(to_floor - from_floor)
        if kind == "lift":
            wait = float(self.rng.exponential(self.lift_wait_s)) if self.lift_wait_s else 0.0
            duration = wait + floors * self.lift_s
            if duration > timeout:
                self.clock.advance(timeout)
                if wait > timeout:
                    return MoveResult(False, f"the lift did not come within {timeout:g} s")
                return MoveResult(False, f"the lift came after {wait:.0f} s, too late to "
                                         f"ride {floors} floor(s) within {timeout:g} s")
            detail = f"waited {wait:.0f} s for the lift"
        else:
            duration = floors * self.stairs_s
            if duration > timeout:
                self.clock.advance(timeout)
                return MoveResult(False, f"the stairs take {duration:.0f} s, more than "
                                         f"{timeout:g} s")
            detail = ""
        step = self.odom.inverse() * arrive  # carried, not walked: no drift
        self.true_pose = self.true_pose * step
        self.odom = arrive
        self.floor = to_floor
        self.rides += 1
        self.clock.advance(duration)
        return MoveResult(True, detail)

    def _move_to(self, odom_goal: Pose2D) -> None:
        """Odometry now reads ``odom_goal``; the true pose moved by the same body-frame
        motion, plus drift."""
        step = self.odom.inverse() * odom_goal
        travelled = math.hypot(step.x, step.y)
        f = self.faults
        if travelled and (f.drift_m or f.yaw_drift_rad):
            scale = math.sqrt(travelled)
            e = self.rng.normal(0.0, 1.0, size=3) * [f.drift_m * scale, f.drift_m * scale,
                                                     f.yaw_drift_rad * scale]
            step = step * Pose2D(float(e[0]), float(e[1]), float(e[2]))
        self.true_pose = self.true_pose * step
        self.odom = odom_goal
