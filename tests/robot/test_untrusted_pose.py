"""A robot stops on a pose it cannot trust (issue 30 item 1).

Every way a NaN, an infinity or a malformed message can reach the deployment loop (the
config's frame and calibration, the simulated robot's start, a calibration file, a pose
from the robot, a ROS 2 message, a Spot state) ends with the robot stopped, **no waypoint
sent** from that pose, one line and exit status 2 through the CLI. Each test counts the
waypoints that went out.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path
from typing import Any

import pytest

from signnav.cli import main
from signnav.errors import ConfigError, RobotError
from signnav.robot.base import MoveResult
from signnav.robot.calibration import Calibration
from signnav.robot.frame import GridFrame, Pose2D
from signnav.robot.loop import DeployLog, deploy
from signnav.robot.sim import SimulatedRobot
from signnav.world.mapfile import load_map

EXAMPLE = Path(__file__).parents[2] / "examples" / "robot-small-h-shape.yaml"
NAN, INF = float("nan"), float("inf")


@pytest.fixture
def example(tmp_path: Path) -> Path:
    return Path(shutil.copy(EXAMPLE, tmp_path / "robot.yaml"))


@pytest.fixture
def waypoints(monkeypatch: pytest.MonkeyPatch) -> list[Pose2D]:
    """Every waypoint the simulated robot is sent (through the CLI too)."""
    sent: list[Pose2D] = []
    real = SimulatedRobot.go_to

    def go_to(self: SimulatedRobot, pose: Pose2D, timeout: float) -> MoveResult:
        sent.append(pose)
        return real(self, pose, timeout)

    monkeypatch.setattr(SimulatedRobot, "go_to", go_to)
    return sent


def deploy_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(["deploy", *argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return code, out, err


def logged_commands(log: Path) -> int:
    if not log.exists():
        return 0
    return sum(json.loads(line)["event"] == "command" for line in log.read_text().splitlines())


# -- the config and the files it names -------------------------------------------------
@pytest.mark.parametrize(("old", "new", "needle"), [
    ("origin: [0.0, 0.0]", "origin: [.nan, 0.0]", "frame.origin"),
    ("origin: [0.0, 0.0]", "origin: [0.0, .inf]", "frame.origin"),
    ("origin: [0.0, 0.0]", "origin: [-.inf, 0.0]", "frame.origin"),
    ("heading_deg: 0.0", "heading_deg: .nan", "frame.heading_deg"),
    ("heading_deg: 0.0", "heading_deg: .inf", "frame.heading_deg"),
    ("resolution: 1.0", "resolution: .inf", "frame.resolution"),
    ("odom_start: [3.0, -2.0, 30.0]", "odom_start: [.nan, -2.0, 30.0]", "odom_start"),
    ("odom_start: [3.0, -2.0, 30.0]", "odom_start: [3.0, .inf, 30.0]", "odom_start"),
    ("odom_start: [3.0, -2.0, 30.0]", "odom_start: [3.0, -2.0, .nan]", "odom_start"),
    ("facing: right", "facing: .nan", "calibration.facing"),
    ("facing: right", "facing: .inf", "calibration.facing"),
    ("facing: right", "facing: 1.0e+400", "calibration.facing"),
    ("max_step_m: 1.5", "max_step_m: .inf", "limits.max_step_m"),
    ("relocalise_m: 0.75", "relocalise_m: .nan", "limits.relocalise_m"),
    ("timeout_s: 1800", "timeout_s: .inf", "limits.timeout_s"),
    ("speed_mps: 0.5", "speed_mps: .inf", "speed_mps"),
    ("drift_m: 0.005", "drift_m: .nan", "drift_m"),
    ("port: 9090", "port: 9090\n    connect_timeout_s: .inf", "connect_timeout_s"),
    ("max_speed_mps: 0.5", "max_speed_mps: .inf", "max_speed_mps"),
])
def test_a_non_finite_config_value_sends_no_waypoint(
        capsys: pytest.CaptureFixture[str], example: Path, waypoints: list[Pose2D],
        old: str, new: str, needle: str) -> None:
    text = example.read_text()
    assert old in text
    example.write_text(text.replace(old, new, 1))
    code, _, err = deploy_cli(capsys, "--config", str(example), "--goal", "Go to room 10")
    assert code == 2 and err.count("\n") == 1, err
    message = err.split("robot.yaml", 1)[-1]  # (the test's folder has "finite" in its name)
    assert needle in message and "finite" in message, err
    assert waypoints == []
    assert logged_commands(example.parent / "deploy-small-h-shape.jsonl") == 0


@pytest.mark.parametrize("bad", ["NaN", "Infinity", "-Infinity", "1e999", '"x"', "null"])
def test_a_calibration_file_that_is_not_finite_sends_no_waypoint(
        capsys: pytest.CaptureFixture[str], example: Path, waypoints: list[Pose2D],
        bad: str) -> None:
    (example.parent / "cal.json").write_text(
        '{"format": "signnav-calibration/1", "odom_T_grid": [' + bad + ', 0.0, 0.0], '
        '"cell": [5, 3], "facing": "right"}')
    example.write_text(example.read_text().replace("  cell: [5, 3]", "  file: cal.json"))
    code, _, err = deploy_cli(capsys, "--config", str(example), "--goal", "Go to room 10")
    assert code == 2 and err.count("\n") == 1 and "odom_T_grid" in err, err
    assert waypoints == []


@pytest.mark.parametrize("facing", ["NaN", "Infinity"])
def test_a_calibration_file_facing_that_is_not_finite_is_refused(
        capsys: pytest.CaptureFixture[str], example: Path, waypoints: list[Pose2D],
        facing: str) -> None:
    (example.parent / "cal.json").write_text(
        '{"format": "signnav-calibration/1", "odom_T_grid": [0.0, 0.0, 0.0], '
        f'"cell": [5, 3], "facing": {facing}}}')
    example.write_text(example.read_text().replace("  cell: [5, 3]", "  file: cal.json"))
    code, _, err = deploy_cli(capsys, "--config", str(example), "--goal", "Go to room 10")
    assert code == 2 and "facing" in err, err
    assert waypoints == []


def test_a_huge_view_is_cut_as_run_cuts_it(capsys: pytest.CaptureFixture[str],
                                           example: Path) -> None:
    example.write_text(example.read_text().replace("  sensor: window",
                                                   "  sensor: window\n  view: 999999999"))
    code, out, err = deploy_cli(capsys, "--config", str(example), "--goal", "Go to room 10")
    assert code == 0, err
    assert "policy.view 999999999 is simulated as 21" in err and "reached room 10" in out
    for bad in ("4", "0", "-3"):  # an even or non-positive window is refused, as by run
        example.write_text(example.read_text().replace("view: 999999999", f"view: {bad}")
                           .replace(f"view: {int(bad) + 0}", f"view: {bad}"))
        text = example.read_text()
        example.write_text("\n".join(line if not line.startswith("  view:")
                                     else f"  view: {bad}" for line in text.splitlines()))
        code, _, err = deploy_cli(capsys, "--config", str(example), "--goal", "Go to room 10")
        assert code == 2 and "view" in err and err.count("\n") == 1, err


# -- the loop itself, with the checks above bypassed ---------------------------------------
class FlakyRobot:
    """A simulated robot whose pose goes bad after ``good`` readings (a broken sensor)."""

    name = "flaky"

    def __init__(self, start: Pose2D, bad: Any, good: int) -> None:
        self.inner = SimulatedRobot(start)
        self.bad = bad
        self.good = good
        self.readings = 0
        self.sent: list[Pose2D] = []
        self.stops = 0

    def pose(self) -> Pose2D:
        self.readings += 1
        if self.readings > self.good:
            if isinstance(self.bad, BaseException):
                raise self.bad
            return self.bad  # type: ignore[no-any-return]
        return self.inner.pose()

    def go_to(self, pose: Pose2D, timeout: float) -> MoveResult:
        self.sent.append(pose)
        return self.inner.go_to(pose, timeout)

    def stop(self) -> None:
        self.stops += 1

    def __enter__(self) -> FlakyRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


BAD_POSES = [Pose2D(NAN, 1.0, 0.0), Pose2D(1.0, INF, 0.0), Pose2D(1.0, 1.0, NAN),
             Pose2D(-INF, NAN, INF), Pose2D(1e300, 1e300, 0.0)]


@pytest.mark.parametrize("bad", [*BAD_POSES, TypeError("pose 'nope' is not a mapping"),
                                 KeyError("position")])
@pytest.mark.parametrize("good", [0, 1, 3])  # the goal is 3 moves away
def test_a_pose_gone_bad_mid_run_stops_the_robot_with_no_waypoint_from_it(
        corridor_path: Path, bad: Any, good: int) -> None:
    grid_map = load_map(corridor_path)
    frame = GridFrame.from_map(grid_map, resolution=1.0)
    robot = FlakyRobot(frame.cell_pose((1, 1)), bad, good)
    log = DeployLog()
    with pytest.raises(RobotError) as info:
        deploy(robot, grid_map, "Go to room 103", frame=frame,
               calibration=Calibration.identity(), method="frontier", log=log)
    assert "\n" not in str(info.value)
    # One waypoint a trusted reading, none after the bad one, and the robot stopped.
    assert len(robot.sent) == good
    assert len(robot.sent) == len([e for e in log.events if e["event"] == "command"])
    assert robot.readings == good + 1 and robot.stops >= 1
    assert all(math.isfinite(v) for p in robot.sent for v in (p.x, p.y, p.yaw))
    assert log.events[-1]["event"] == "stop" and log.events[-1]["why"].startswith("RobotError")
    json.dumps(log.events, allow_nan=False)  # the log holds no NaN (it stays JSON)


def test_a_calibration_built_by_hand_from_nan_sends_no_waypoint(corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    frame = GridFrame.from_map(grid_map, resolution=1.0)
    with pytest.raises(ConfigError, match="odom_T_grid"):
        Calibration(odom_T_grid=Pose2D(NAN, 0.0, 0.0))
    with pytest.raises(RobotError, match="not finite"):
        Calibration.from_stance(frame, (1, 1), "right", Pose2D(NAN, 0.0, 0.0))
    robot = FlakyRobot(frame.cell_pose((1, 1)), None, 10**6)
    bad = object.__new__(Calibration)  # as if built around the checks
    object.__setattr__(bad, "odom_T_grid", Pose2D(0.0, NAN, 0.0))
    object.__setattr__(bad, "cell", None)
    object.__setattr__(bad, "facing", None)
    with pytest.raises(RobotError, match="not finite"):
        deploy(robot, grid_map, "Go to room 103", frame=frame, calibration=bad,
               method="frontier")
    assert robot.sent == [] and robot.stops >= 1


@pytest.mark.parametrize("kw", [{"origin": (NAN, 0.0)}, {"origin": (0.0, INF)},
                                {"heading": NAN}, {"heading": INF}, {"resolution": NAN}])
def test_a_frame_that_is_not_finite_is_refused(corridor_path: Path, kw: Any) -> None:
    with pytest.raises(ConfigError, match="finite"):
        GridFrame.from_map(load_map(corridor_path), **{"resolution": 1.0, **kw})


def test_the_simulated_robot_refuses_non_finite_poses() -> None:
    with pytest.raises(ConfigError, match="finite"):
        SimulatedRobot(Pose2D(NAN, 0.0, 0.0))
    robot = SimulatedRobot(Pose2D(0.0, 0.0, 0.0))
    with pytest.raises(RobotError, match="finite"):
        robot.go_to(Pose2D(1.0, INF, 0.0), 5.0)
    assert robot.pose() == Pose2D(0.0, 0.0, 0.0)


@pytest.mark.parametrize("value", [[NAN, 0, 0], [0, INF, 0], [0, 0, -INF], ["1", 2, 3],
                                   [True, 0, 0], [0, 0], None, "nope"])
def test_pose_from_a_list_refuses_what_is_not_three_finite_numbers(value: Any) -> None:
    with pytest.raises(ConfigError, match="pose"):
        Pose2D.from_list(value)


# -- Spot, with the SDK's real messages ----------------------------------------------------
@pytest.mark.parametrize("bad", [(NAN, 1.0, 0.0), (4.0, INF, 0.0), (4.0, 1.0, NAN)])
def test_a_spot_state_that_is_not_finite_is_refused(bad: tuple[float, float, float]) -> None:
    pytest.importorskip("bosdyn.client")
    from signnav.robot.spot import pose_from_state

    from .test_spot import state_at

    with pytest.raises(RobotError, match="not finite"):
        pose_from_state(state_at(*bad))


@pytest.mark.parametrize("moves", [0, 2])
def test_a_spot_whose_odometry_goes_nan_sends_no_more_commands(
        moves: int, monkeypatch: pytest.MonkeyPatch, corridor_path: Path) -> None:
    pytest.importorskip("bosdyn.client")
    monkeypatch.setenv("BOSDYN_CLIENT_USERNAME", "operator")
    monkeypatch.setenv("BOSDYN_CLIENT_PASSWORD", "secret")
    from .test_spot import FakeSpot, spot

    grid_map = load_map(corridor_path)
    frame = GridFrame.from_map(grid_map, resolution=1.0)
    fake = FakeSpot()
    start = frame.cell_pose((1, 1))
    fake.at = (start.x, start.y, start.yaw)
    real = fake.commands.robot_command

    def robot_command(command: Any, end_time_secs: float | None = None, **kw: Any) -> int:
        n = real(command, end_time_secs, **kw)
        req = command.synchronized_command.mobility_command.se2_trajectory_request
        if req.trajectory.points and trajectories() >= moves:
            fake.pending = (NAN, NAN, 0.0)  # the state reads NaN once this move settles
        return n

    def trajectories() -> int:
        return sum(c.synchronized_command.mobility_command.HasField("se2_trajectory_request")
                   for c in fake.commands.sent if c.HasField("synchronized_command"))

    monkeypatch.setattr(fake.commands, "robot_command", robot_command)
    if moves == 0:
        fake.at = (NAN, 1.0, 0.0)
    with pytest.raises(RobotError, match="not finite"), spot(fake) as robot:
        deploy(robot, grid_map, "Go to room 103", frame=frame,
               calibration=Calibration.identity(), method="frontier")
    assert trajectories() == moves  # none sent after the state went NaN
    assert any(c.full_body_command.HasField("stop_request") for c in fake.commands.sent)
