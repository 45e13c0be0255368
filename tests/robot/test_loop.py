"""The deployment loop on the simulated robot: goals reached despite faults, and the
robot stopped on a fault, Ctrl-C, a timeout; refused waypoints; a replayable log."""

from __future__ import annotations

import json
import math
import signal
from pathlib import Path

import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.errors import RobotError
from signnav.policies.base import PolicyStats, Task
from signnav.robot.base import MoveResult, Robot
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import DeployLimits, DeployLog, deploy, replay_path
from signnav.robot.sim import SimClock, SimFaults, SimulatedRobot
from signnav.world.cells import Action, Cell
from signnav.world.env import Observation
from signnav.world.grid import GridMap
from signnav.world.mapfile import loads_map

ODOM_START = Pose2D(3.0, -2.0, math.radians(30))
FAULTS = SimFaults(drift_m=0.005, yaw_drift_rad=math.radians(0.02), noise_m=0.05, fail=0.05,
                   partial=0.05)


def setup(grid_map: GridMap, cell: Cell, *, faults: SimFaults | None = None, seed: int = 0,
          resolution: float = 1.0) -> tuple[SimulatedRobot, GridFrame, Calibration]:
    frame = GridFrame.from_map(grid_map, resolution=resolution, origin=(2.0, -7.0),
                               heading=0.25)
    robot = SimulatedRobot(ODOM_START, faults=faults, seed=seed, clock=SimClock())
    return robot, frame, Calibration.from_stance(frame, cell, "right", robot.pose())


@pytest.mark.parametrize("env", ["small-h-shape", "large-offices"])
@pytest.mark.parametrize("faults", [None, FAULTS], ids=["clean", "drift+failures"])
def test_every_shipped_episode_is_reached(env: str, faults: SimFaults | None) -> None:
    grid_map = load_env(env)
    for i, ep in enumerate(load_env_episodes(env)):
        robot, frame, cal = setup(grid_map, ep.start, faults=faults, seed=i)
        with robot:
            result = deploy(robot, grid_map, ep.command, frame=frame, calibration=cal,
                            method="ours", clock=robot.clock)
        assert result.success, (env, i, result.reason)
        assert result.path[0] == ep.start
        # Odometry drift is not corrected (no external localisation): the robot really is
        # where its odometry says, give or take the drift injected.
        drift = robot.true_pose.distance(robot.odom)
        assert drift < 2.0, (env, i, drift)
        if faults is not None:
            assert drift > 0  # the odometry did drift


def test_faults_happen_and_are_retried() -> None:
    grid_map = load_env("large-offices")
    ep = load_env_episodes("large-offices")[0]
    robot, frame, cal = setup(grid_map, ep.start, faults=SimFaults(fail=0.2, partial=0.2))
    log = DeployLog(clock=robot.clock)
    result = deploy(robot, grid_map, ep.command, frame=frame, calibration=cal, method="ours",
                    clock=robot.clock, log=log, limits=DeployLimits(max_failed_moves=20))
    assert result.success and result.failed_moves > 0
    moved = [e for e in log.events if e["event"] == "moved"]
    assert {e["detail"] for e in moved if not e["reached"]} >= {
        "move failed: the robot did not move", "stopped short"}


def test_the_robot_is_stopped_on_a_fault(tmp_path: Path) -> None:
    grid_map = load_env("small-h-shape")
    ep = load_env_episodes("small-h-shape")[0]
    robot, frame, cal = setup(grid_map, ep.start, faults=SimFaults(fault_after=3))
    log_path = tmp_path / "log.jsonl"
    log = DeployLog(log_path, clock=robot.clock)
    with pytest.raises(RobotError, match="motor power lost"), robot:
        deploy(robot, grid_map, ep.command, frame=frame, calibration=cal, log=log,
               clock=robot.clock)
    log.close()
    assert robot.stops >= 1 and robot.moves == 3
    events = [json.loads(line) for line in log_path.read_text().splitlines()]
    assert events[-1]["event"] == "stop" and "motor power lost" in events[-1]["why"]


class CtrlC(SimulatedRobot):
    """Ctrl-C (a real SIGINT) arrives during the second move."""

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        if self.moves == 1:
            signal.raise_signal(signal.SIGINT)
        return super().go_to(pose, timeout)


def test_the_robot_is_stopped_on_ctrl_c() -> None:
    grid_map = load_env("small-h-shape")
    ep = load_env_episodes("small-h-shape")[0]
    _, frame, _ = setup(grid_map, ep.start)
    robot = CtrlC(ODOM_START)
    cal = Calibration.from_stance(frame, ep.start, "right", robot.pose())
    log = DeployLog(clock=robot.clock)
    with pytest.raises(KeyboardInterrupt):
        deploy(robot, grid_map, ep.command, frame=frame, calibration=cal, log=log,
               clock=robot.clock)
    assert robot.stops == 1
    assert log.events[-1] == {"t": log.events[-1]["t"], "event": "stop", "why": "interrupted"}


def test_the_robot_is_stopped_at_the_timeout() -> None:
    grid_map = load_env("large-offices")
    ep = load_env_episodes("large-offices")[0]
    robot, frame, cal = setup(grid_map, ep.start)
    result = deploy(robot, grid_map, ep.command, frame=frame, calibration=cal,
                    limits=DeployLimits(timeout_s=20.0), clock=robot.clock)
    assert result.reason == "timeout" and not result.success
    assert robot.stops == 1
    assert 20.0 <= robot.clock() <= 20.0 + 1e-6 + 2.0 / robot.speed
    # the last move was cut to the time left
    assert result.elapsed_s == pytest.approx(robot.clock())


class Scripted:
    """A policy that plays back actions (then stops)."""

    def __init__(self, actions: list[Action]) -> None:
        self.actions = list(actions)
        self.stats = PolicyStats()
        self.seen: list[tuple[int, int]] = []

    def reset(self, task: Task) -> None:
        pass

    def act(self, obs: Observation) -> Action | None:
        self.seen.append((int(obs["position"][0]), int(obs["position"][1])))
        return self.actions.pop(0) if self.actions else None


EDGE = loads_map("""format: signnav-map/1
name: edge
grid: |
  ....
  .##.
labels:
  - {cell: [0, 3], room: "7"}
defaults: {view: 3, horizon: 50}
""")


def test_out_of_map_and_wall_waypoints_are_refused_and_not_sent() -> None:
    robot, frame, cal = setup(EDGE, (0, 0))
    policy = Scripted([Action.UP, Action.LEFT, Action.RIGHT, Action.DOWN, Action.RIGHT,
                       Action.RIGHT])
    log = DeployLog(clock=robot.clock)
    result = deploy(robot, EDGE, "Go to room 7", frame=frame, calibration=cal, method=policy,
                    log=log, clock=robot.clock)
    assert result.success and result.refused == 3 and result.moves == 3
    refused = [(e["cell"], e["why"]) for e in log.events if e["event"] == "refused"]
    assert refused == [([-1, 0], "outside the map"), ([0, -1], "outside the map"),
                       ([1, 1], "not a free cell of the map")]
    assert policy.seen[:3] == [(0, 0), (0, 0), (0, 0)]  # the robot stayed put
    assert robot.moves == 3


def test_a_waypoint_beyond_max_step_is_refused() -> None:
    robot, frame, cal = setup(EDGE, (0, 0), resolution=2.0)
    result = deploy(robot, EDGE, "Go to room 7", frame=frame, calibration=cal,
                    method=Scripted([Action.RIGHT]), limits=DeployLimits(max_step_m=1.0),
                    clock=robot.clock)
    assert result.reason == "exhausted" and result.refused == 1 and robot.moves == 0


def test_too_many_failed_moves_stop_the_robot() -> None:
    robot, frame, cal = setup(EDGE, (0, 0), faults=SimFaults(fail=0.999))
    result = deploy(robot, EDGE, "Go to room 7", frame=frame, calibration=cal, method="ours",
                    limits=DeployLimits(max_failed_moves=4), clock=robot.clock)
    assert result.reason == "failed-moves" and result.failed_moves == 4 and robot.stops == 1


class Kidnapped(SimulatedRobot):
    def pose(self) -> Pose2D:
        return Pose2D(500.0, 500.0, 0.0) if self.moves else super().pose()


def test_a_robot_far_from_every_free_cell_is_lost() -> None:
    _, frame, _ = setup(EDGE, (0, 0))
    robot = Kidnapped(ODOM_START)
    cal = Calibration.from_stance(frame, (0, 0), "right", robot.pose())
    with pytest.raises(RobotError, match="robot is lost"):
        deploy(robot, EDGE, "Go to room 7", frame=frame, calibration=cal, method="frontier",
               clock=robot.clock)
    assert robot.stops == 1


def test_the_log_replays_the_path(tmp_path: Path) -> None:
    grid_map = load_env("small-plaza")
    ep = load_env_episodes("small-plaza")[1]
    robot, frame, cal = setup(grid_map, ep.start, faults=FAULTS)
    log = DeployLog(tmp_path / "run.jsonl", clock=robot.clock)
    result = deploy(robot, grid_map, ep.command, frame=frame, calibration=cal, log=log,
                    clock=robot.clock)
    log.close()
    assert result.success
    assert replay_path(tmp_path / "run.jsonl") == result.path
    events = [json.loads(x)["event"] for x in (tmp_path / "run.jsonl").read_text().splitlines()]
    assert events[0] == "start" and events[-2:] == ["stop", "end"]
    assert events.count("command") == result.moves


def test_a_cone_sensor_turns_in_place_before_moving() -> None:
    grid_map = load_env("small-h-shape")
    ep = load_env_episodes("small-h-shape")[3]
    robot, frame, cal = setup(grid_map, ep.start)
    log = DeployLog(clock=robot.clock)
    result = deploy(robot, grid_map, ep.command, frame=frame, calibration=cal,
                    sensor="cone:fov=120:range=15", log=log, clock=robot.clock)
    assert result.success
    commands = [e for e in log.events if e["event"] == "command"]
    turns = [e for e in commands if e["turn"]]
    assert turns
    for e in turns:  # a turn keeps the cell and changes only the yaw
        assert e["grid"][:2] == pytest.approx(list(frame.cell_centre(tuple(e["cell"]))))


def test_robot_protocol() -> None:
    assert isinstance(SimulatedRobot(ODOM_START), Robot)
