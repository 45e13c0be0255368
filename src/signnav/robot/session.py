"""One deployment from a config: make the robot, calibrate it, run the loop, log it all."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

from signnav.errors import ConfigError
from signnav.perception import Perception
from signnav.registry import Registry
from signnav.robot.base import Robot
from signnav.robot.calibration import Calibration
from signnav.robot.config import DeployConfig
from signnav.robot.loop import DeployLog, DeployResult, deploy
from signnav.robot.sim import SimClock, SimulatedRobot
from signnav.world.cells import Cell
from signnav.world.env import resolve_goal

__all__ = ["ROBOTS", "make_robot", "run_deployment"]


#: A robot adapter's factory: the checked config, the start cell (when given) and a seed
#: for a simulated robot's faults; it returns the robot and the clock the loop reads.
RobotFactory = Callable[[DeployConfig, Cell | None, int | None], tuple[Robot, Callable[[], float]]]
#: Every robot adapter, by the name ``--robot`` takes; its settings are the config file's
#: ``robot.NAME`` section.
ROBOTS: Registry[RobotFactory] = Registry("robot")


def make_robot(config: DeployConfig, kind: str, *, cell: Cell | None = None,
               seed: int | None = None) -> tuple[Robot, Callable[[], float]]:
    """The robot ``kind`` of the config, and the clock the loop should read.

    ``seed`` overrides ``robot.sim.seed`` (the simulated robot's faults)."""
    return ROBOTS.get(kind)(config, cell, seed)


@ROBOTS.register("sim", summary="a simulated robot with odometry drift, noise and failed "
                                "moves (robot.sim); no hardware")
def _sim(config: DeployConfig, cell: Cell | None, seed: int | None
         ) -> tuple[Robot, Callable[[], float]]:
    spec = config.spec.robot.sim
    start = spec.start()
    if config.saved is not None:  # stand the simulated robot where the file says
        if cell is None:
            raise ConfigError(f"{config.source}: the simulated robot needs a start cell: "
                              "give calibration.cell or --start")
        facing = config.spec.calibration.facing if config.saved.facing is None \
            else config.saved.facing
        from signnav.robot.calibration import facing_yaw
        from signnav.robot.frame import Pose2D

        x, y = config.frame.cell_centre(cell)
        start = config.saved.to_odom(Pose2D(x, y, facing_yaw(config.frame, facing)))
    clock = SimClock()
    return SimulatedRobot(start, faults=spec.faults(),
                          seed=spec.seed if seed is None else seed,
                          speed_mps=spec.speed_mps, clock=clock, stairs=spec.stairs,
                          lift=spec.lift, stairs_s=spec.stairs_s, lift_s=spec.lift_s,
                          lift_wait_s=spec.lift_wait_s), clock


@ROBOTS.register("spot", summary="Boston Dynamics Spot through bosdyn-client (robot.spot; "
                                 "the spot extra)")
def _spot(config: DeployConfig, cell: Cell | None, seed: int | None
          ) -> tuple[Robot, Callable[[], float]]:
    from signnav.robot.spot import SpotRobot

    return SpotRobot.from_spec(config.spec.robot.spot), time.monotonic


@ROBOTS.register("ros2", summary="a ROS 2 robot with nav2 through rosbridge_server "
                                 "(robot.ros2; the ros extra)")
def _ros2(config: DeployConfig, cell: Cell | None, seed: int | None
          ) -> tuple[Robot, Callable[[], float]]:
    from signnav.robot.ros2 import Ros2Robot

    return Ros2Robot.from_spec(config.spec.robot.ros2), time.monotonic


def _perception(robot: Robot, spec: str) -> Perception | None:
    """The reader of ``robot``'s cameras that ``spec`` asks for (``None`` for ``truth``),
    made, its engine loaded and the robot checked before the robot is touched."""
    from signnav.perception import make_perception, parse_perception
    from signnav.robot.camera import CameraRobot

    parsed = parse_perception(spec)
    if parsed.kind == "truth":
        return None
    if not isinstance(robot, CameraRobot):
        raise ConfigError(f"--perception {parsed} reads the robot's cameras, and the "
                          f"{robot.name} robot has none")
    return make_perception(parsed)


def run_deployment(
    config: DeployConfig,
    kind: str,
    command: str,
    *,
    cell: Cell | None = None,
    facing: str | float | None = None,
    robot: Robot | None = None,
    clock: Callable[[], float] | None = None,
    log_path: str | Path | None = None,
    save_calibration: str | Path | None = None,
    method: str | None = None,
    sensor: str | None = None,
    perception: str | None = None,
    seed: int | None = None,
    floor: int | None = None,
) -> DeployResult:
    """Deploy ``kind`` (or the given ``robot``) to the room ``command`` names.

    ``cell`` and ``facing`` override the config's calibration stance (``cell`` must be a
    free cell), ``floor`` its ``calibration.floor`` (a building's), ``perception`` the
    config's ``policy.perception``, ``seed`` the simulated robot's. Everything is checked
    before the robot is touched.
    """
    resolve_goal(config.map, command)
    floor = config.check_floor(floor)
    if cell is not None:
        start: Cell | None = config.check_cell(cell, "start cell", floor)
    elif config.cell is not None:
        start = config.check_cell(config.cell, "calibration cell", floor)
    elif config.saved is None:
        raise ConfigError(f"{config.source}: give calibration.cell or --start")
    else:
        start = None
    facing = facing if facing is not None else config.spec.calibration.facing
    policy = config.spec.policy
    from signnav.policies.base import method_spec, needs_reasoner

    spec = method_spec(method or policy.method)
    reasoner = None
    if needs_reasoner(spec):
        from signnav.reasoning import make_reasoner

        # Settings read from the config file: its endpoint never gets the user's key.
        reasoner = make_reasoner(policy.llm, settings_from=config.source, **policy.llm_options)
    if robot is None:
        robot, default_clock = make_robot(config, kind, cell=start, seed=seed)
        clock = clock or default_clock
    eyes = _perception(robot, perception or policy.perception)
    clock = clock or time.monotonic
    log = DeployLog(log_path or config.log, clock=clock)
    try:
        with robot:
            if config.saved is not None:
                calibration = config.saved
            else:
                assert start is not None
                calibration = Calibration.from_stance(config.frame, start, facing,
                                                      robot.pose())
            if save_calibration is not None:
                calibration.save(save_calibration)
            log.write("config", robot=kind, config=config.public())
            return deploy(robot, config.map, command, frame=config.frame,
                          calibration=calibration, method=spec, reasoner=reasoner,
                          sensor=sensor or policy.sensor,
                          perception=eyes, view=policy.view,
                          limits=config.limits, log=log, clock=clock, floor=floor)
    finally:
        log.close()
