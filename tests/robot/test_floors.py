"""The deployment loop in a building of levels: stairs and lifts as waypoints of their own,
the robot saying which it takes, a lift slow to come, and bad floors."""

from __future__ import annotations

import json
from pathlib import Path
from types import TracebackType

import pytest

from signnav.errors import ConfigError, RobotError
from signnav.robot.base import LinkRider, MoveResult, rides
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import DeployLimits, DeployLog, deploy, replay_floors, replay_path
from signnav.robot.sim import SimClock, SimulatedRobot
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import load_building
from tests.helpers import cli, one_error

TWO = Path(__file__).parents[1] / "data" / "maps" / "two-floors.yaml"
START = (1, 4)


def building() -> MultiLevelMap:
    found = load_building(TWO)
    assert isinstance(found, MultiLevelMap)
    return found


def setup(robot_kw: dict[str, object] | None = None
          ) -> tuple[MultiLevelMap, SimulatedRobot, GridFrame, Calibration]:
    b = building()
    frame = GridFrame.from_map(b, resolution=1.0)
    kw = {"seed": 3, **(robot_kw or {})}
    robot = SimulatedRobot(Pose2D(0.0, 0.0, 0.0), clock=SimClock(),
                           **kw)  # type: ignore[arg-type]
    return b, robot, frame, Calibration.from_stance(frame, START, "right", robot.pose())


@pytest.mark.parametrize("method", ["signnav", "ours", "frontier", "oracle"])
def test_a_room_upstairs_is_reached_by_riding(method: str) -> None:
    b, robot, frame, cal = setup()
    log = DeployLog(clock=robot.clock)
    with robot:
        result = deploy(robot, b, "Go to room 202", frame=frame, calibration=cal,
                        method=method, clock=robot.clock, log=log, view=3, floor=1)
    assert result.success, result.reason
    assert result.levels[0] == 0 and result.levels[-1] == 1
    assert len(result.levels) == len(result.path)
    assert result.rides >= 1 and robot.rides == result.rides and robot.floor == 2
    rides_logged = [e for e in log.events if e["event"] == "ride"]
    assert rides_logged and rides_logged[0]["from_floor"] == 1
    assert rides_logged[0]["to_floor"] == 2
    assert rides_logged[0]["kind"] in ("stairs", "lift")
    # the robot stands where the link's cell on floor 2 is, and the log says which floor
    assert result.to_dict()["levels"] == result.levels
    assert [e.get("floor") for e in log.events if e["event"] == "pose"][-1] == 2


def test_the_log_replays_cells_and_floors(tmp_path: Path) -> None:
    b, robot, frame, cal = setup()
    path = tmp_path / "deploy.jsonl"
    log = DeployLog(path, clock=robot.clock)
    with robot:
        result = deploy(robot, b, "Go to room 202", frame=frame, calibration=cal,
                        method="oracle", clock=robot.clock, log=log)
    log.close()
    assert replay_path(path) == result.path
    assert replay_floors(path) == [b.floors[lv] for lv in result.levels]


def test_a_robot_that_takes_no_lift_uses_the_stairs() -> None:
    b, robot, frame, cal = setup({"lift": False})
    log = DeployLog(clock=robot.clock)
    with robot:
        result = deploy(robot, b, "Go to room 202", frame=frame, calibration=cal,
                        method="oracle", clock=robot.clock, log=log)
    assert result.success
    kinds = {e["kind"] for e in log.events if e["event"] == "ride"}
    assert kinds == {"stairs"}  # the lift is nearer and cheaper, but it cannot call one


def test_a_lift_slow_to_come_is_waited_for_again() -> None:
    # A mean wait of 5 minutes against a limit of 30 s: most calls miss (each seed draws
    # its own waits; every one of them gets there in the end).
    missed_any = 0
    for seed in range(4):
        b, robot, frame, cal = setup({"stairs": False, "lift_wait_s": 300.0, "seed": seed})
        log = DeployLog(clock=robot.clock)
        with robot:
            result = deploy(robot, b, "Go to room 202", frame=frame, calibration=cal,
                            method="oracle", clock=robot.clock, log=log,
                            limits=DeployLimits(ride_timeout_s=30.0, max_failed_moves=500,
                                                timeout_s=1e6))
        assert result.success, seed
        outcomes = [e for e in log.events if e["event"] == "rode"]
        missed = [e for e in outcomes if not e["reached"]]
        assert all(e["floor"] == 1 for e in missed)  # still on floor 1 after a missed lift
        assert all("did not come" in e["detail"] or "too late" in e["detail"]
                   for e in missed)
        assert outcomes[-1]["reached"] and outcomes[-1]["floor"] == 2
        assert result.failed_moves == len(missed) and result.rides == 1
        # each missed call waited the limit out
        assert robot.clock() >= 30.0 * len(missed)
        missed_any += len(missed)
    assert missed_any >= 4


def test_a_robot_that_takes_neither_cannot_be_sent_upstairs() -> None:
    b, robot, frame, cal = setup({"stairs": False, "lift": False})
    with robot, pytest.raises(ConfigError, match="takes neither stairs nor lifts"):
        deploy(robot, b, "Go to room 202", frame=frame, calibration=cal, method="oracle",
               clock=robot.clock)
    assert robot.moves == 0
    # a room on its own floor is still within reach
    b, robot, frame, cal = setup({"stairs": False, "lift": False})
    with robot:
        result = deploy(robot, b, "Go to room 102", frame=frame, calibration=cal,
                        method="signnav", clock=robot.clock)
    assert result.success and result.rides == 0


class _Walker:
    """A robot that walks and does not ride (no can_ride/ride), like the Spot and ROS 2
    adapters."""

    name = "walker"

    def __init__(self) -> None:
        self.inner = SimulatedRobot(Pose2D(0.0, 0.0, 0.0), clock=SimClock())

    def pose(self) -> Pose2D:
        return self.inner.pose()

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        return self.inner.go_to(pose, timeout)

    def stop(self) -> None:
        self.inner.stop()

    def __enter__(self) -> _Walker:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.stop()


def test_a_robot_that_does_not_ride_says_so() -> None:
    walker = _Walker()
    assert not isinstance(walker, LinkRider) and rides(walker) == ()
    assert isinstance(walker.inner, LinkRider) and rides(walker.inner) == ("stairs", "lift")
    b = building()
    frame = GridFrame.from_map(b, resolution=1.0)
    cal = Calibration.from_stance(frame, START, "right", walker.pose())
    with walker, pytest.raises(ConfigError, match="walker takes neither"):
        deploy(walker, b, "Go to room 202", frame=frame, calibration=cal, method="oracle")


def test_a_start_floor_the_building_lacks_is_refused() -> None:
    b, robot, frame, cal = setup()
    with robot, pytest.raises(ConfigError, match="floor 7 is not a floor"):
        deploy(robot, b, "Go to room 202", frame=frame, calibration=cal, floor=7)


def test_the_simulated_stairs_and_lift_take_their_time() -> None:
    clock = SimClock()
    robot = SimulatedRobot(Pose2D(0.0, 0.0, 0.0), clock=clock, stairs_s=10.0, lift_s=2.0,
                           lift_wait_s=0.0)
    up = Pose2D(1.0, 2.0, 0.0)
    done = robot.ride("stairs", 1, 3, up, timeout=100.0)
    assert done.reached and clock() == pytest.approx(20.0) and robot.floor == 3
    assert robot.odom == up and robot.true_pose.distance(up) == pytest.approx(0.0)
    done = robot.ride("lift", 3, 1, Pose2D(0.0, 0.0, 0.0), timeout=100.0)
    assert done.reached and clock() == pytest.approx(24.0) and robot.floor == 1
    # a lift that takes too long to come: the robot waited out the timeout where it was
    slow = SimulatedRobot(Pose2D(0.0, 0.0, 0.0), clock=SimClock(), lift_wait_s=1e6, seed=1)
    missed = slow.ride("lift", 1, 2, up, timeout=30.0)
    assert not missed.reached and "did not come within 30 s" in missed.detail
    assert slow.clock() == pytest.approx(30.0) and slow.odom == Pose2D(0.0, 0.0, 0.0)
    assert slow.floor is None
    no_lift = SimulatedRobot(Pose2D(0.0, 0.0, 0.0), lift=False)
    assert not no_lift.can_ride("lift") and no_lift.can_ride("stairs")
    with pytest.raises(RobotError, match="cannot take the lift"):
        no_lift.ride("lift", 1, 2, up, timeout=30.0)


def _config(tmp_path: Path, extra: str = "") -> Path:
    cfg = tmp_path / "robot.yaml"
    cfg.write_text(f"format: signnav-robot/1\nmap: {TWO}\nframe: {{resolution: 1.0}}\n"
                   f"calibration: {{cell: [1, 4], facing: right}}\n{extra}", encoding="utf-8")
    return cfg


def test_deploy_cli_on_a_building(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    cfg = _config(tmp_path, "robot:\n  sim: {lift: false}\n")
    code, out, err = cli(capsys, "deploy", "--config", str(cfg), "--goal", "Go to room 202",
                         "--json", "--picture", str(tmp_path / "d.png"))
    assert code == 0, err
    record = json.loads(out)
    assert record["success"] and record["rides"] == 1 and record["levels"][-1] == 1
    assert (tmp_path / "d.png").stat().st_size > 0
    events = [json.loads(line) for line in (tmp_path / "deploy-two-floors.jsonl")
              .read_text(encoding="utf-8").splitlines()]
    assert {e["kind"] for e in events if e["event"] == "ride"} == {"stairs"}


@pytest.mark.parametrize(("args", "extra", "match"), [
    (["--floor", "7"], "", "--floor 7 is not a floor"),
    ([], "robot:\n  sim: {lift: false, stairs: false}\n", "takes neither stairs nor lifts"),
    (["--floor", "2", "--start", "0,0"], "", "is a wall or door"),
])
def test_deploy_cli_bad_floors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                            monkeypatch: pytest.MonkeyPatch, args: list[str],
                                            extra: str, match: str) -> None:
    monkeypatch.chdir(tmp_path)
    cfg = _config(tmp_path, extra)
    code, _, err = cli(capsys, "deploy", "--config", str(cfg), "--goal", "Go to room 202",
                       *args)
    assert match in one_error(code, err)


def test_a_calibration_floor_the_building_lacks_is_refused(tmp_path: Path) -> None:
    from signnav.robot.config import load_config

    cfg = tmp_path / "robot.yaml"
    cfg.write_text(f"format: signnav-robot/1\nmap: {TWO}\nframe: {{resolution: 1.0}}\n"
                   "calibration: {cell: [1, 4], floor: 3}\n", encoding="utf-8")
    with pytest.raises(ConfigError, match=r"calibration\.floor 3 is not a floor"):
        load_config(cfg)
