"""``signnav deploy`` through its argv: the example config, episodes, one-line errors."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from signnav.buildings.catalog import load_env_episodes
from signnav.robot.config import load_config
from tests.helpers import ROBOT_EXAMPLE as EXAMPLE
from tests.helpers import cli


@pytest.fixture
def example(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The shipped example, copied, and deploy run in tmp_path (where its log lands)."""
    monkeypatch.chdir(tmp_path)
    return Path(shutil.copy(EXAMPLE, tmp_path / "robot.yaml"))


def test_the_example_config_is_valid() -> None:
    cfg = load_config(EXAMPLE)
    assert cfg.map_name == "small-h-shape" and cfg.cell == (5, 3)
    assert cfg.frame.resolution == 1.0


def test_deploy_sim_reaches_the_room(capsys: pytest.CaptureFixture[str], example: Path) -> None:
    code, out, err = cli(capsys, "deploy", "--config", str(example), "--goal", "Go to room 10",
                         "--robot", "sim", "--json")
    assert code == 0, err
    obj = json.loads(out)
    assert obj["success"] and obj["robot"] == "sim" and obj["path"][0] == [5, 3]
    log = Path("deploy-small-h-shape.jsonl")  # where deploy runs, and it says so
    assert err.splitlines() == [f"wrote {log} (the deployment's log, JSON lines)"]
    events = [json.loads(x) for x in log.read_text().splitlines()]
    assert events[0]["event"] == "config" and events[-1]["event"] == "end"


@pytest.mark.parametrize("env", ["small-h-shape", "small-plaza"])
def test_every_shipped_episode_through_the_cli(capsys: pytest.CaptureFixture[str],
                                               example: Path, env: str) -> None:
    example.write_text(example.read_text().replace("map: small-h-shape", f"map: {env}"))
    for i in range(len(load_env_episodes(env))):
        code, out, err = cli(capsys, "deploy", "--config", str(example), "--episode", str(i),
                             "--robot", "sim", "--log", str(example.parent / f"{i}.jsonl"))
        assert code == 0, err
        assert f"deploy sim on {env}: reached room" in out, out


def test_save_calibration_and_picture(capsys: pytest.CaptureFixture[str], example: Path) -> None:
    cal, png = example.parent / "cal.json", example.parent / "run.png"
    code, _, err = cli(capsys, "deploy", "--config", str(example), "--goal", "Go to room 2",
                       "--save-calibration", str(cal), "--picture", str(png),
                         "--method", "frontier", "--sensor", "cone:fov=120:range=15")
    assert code == 0, err
    assert json.loads(cal.read_text())["cell"] == [5, 3]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the saved calibration can be used instead of standing at a cell
    text = example.read_text().replace("  cell: [5, 3]", "  file: cal.json")
    example.write_text(text)
    code, _, err = cli(capsys, "deploy", "--config", str(example), "--goal", "Go to room 2")
    assert code == 0, err


@pytest.mark.parametrize(
    ("edit", "argv", "needle"),
    [
        (("map: small-h-shape", "map: nowhere.yaml"), [], "map 'nowhere.yaml' is neither"),
        (None, ["--robot", "roomba"], "--robot must be one of ros2, sim, spot"),
        (("cell: [5, 3]", "cell: [0, 0]"), [], "calibration cell [0, 0] is a wall or door"),
        (("cell: [5, 3]", "cell: [50, 3]"), [], "calibration cell [50, 3] is outside"),
        (None, ["--start", "0,0"], "start cell [0, 0] is a wall or door"),
        (("format: signnav-robot/1", "format: signnav-robot/1\nspeed: 3"), [],
         "unknown key 'speed'"),
        (("resolution: 1.0", "resolution: -1.0"), [], "frame.resolution"),
        (("method: signnav", "method: teleport"), [], "unknown method 'teleport'"),
        (("sensor: window", "sensor: radar"), [], "unknown sensor 'radar'; choose one of"),
        (None, ["--goal", "Go to room 999"], "no room '999'"),
        (None, ["--episode", "99"], "--episode must be 0-9"),
        (("hostname: 192.168.80.3", "port: 1"), ["--robot", "spot"], "unknown key 'port'"),
    ],
)
def test_bad_configs_are_one_line_exit_2(capsys: pytest.CaptureFixture[str], example: Path,
                                         edit: tuple[str, str] | None, argv: list[str],
                                         needle: str) -> None:
    if edit is not None:
        text = example.read_text()
        assert edit[0] in text
        example.write_text(text.replace(edit[0], edit[1], 1))
    args = ["deploy", "--config", str(example), *argv]
    if "--goal" not in argv and "--episode" not in argv:
        args += ["--goal", "Go to room 10"]
    code, out, err = cli(capsys, *args)
    assert code == 2, (out, err)
    assert err.startswith("signnav: error: ") and err.count("\n") == 1, err
    assert needle in err, err
    assert "Traceback" not in out + err


def test_missing_config_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, _, err = cli(capsys, "deploy", "--config", str(tmp_path / "none.yaml"), "--goal", "1")
    assert code == 2 and "cannot read the robot config" in err and err.count("\n") == 1


def test_spot_without_credentials_is_one_line(capsys: pytest.CaptureFixture[str],
                                              example: Path,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("bosdyn.client")
    monkeypatch.delenv("BOSDYN_CLIENT_USERNAME", raising=False)
    monkeypatch.delenv("BOSDYN_CLIENT_PASSWORD", raising=False)
    code, _, err = cli(capsys, "deploy", "--config", str(example), "--goal", "Go to room 10",
                       "--robot", "spot")
    assert code == 2 and "set the Spot credentials in $BOSDYN_CLIENT_USERNAME" in err
    assert err.count("\n") == 1


def test_ctrl_c_stops_the_robot_and_exits_130(capsys: pytest.CaptureFixture[str],
                                              example: Path,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    import signal

    from signnav.robot.sim import SimulatedRobot

    real_go_to = SimulatedRobot.go_to
    stops: list[int] = []

    def go_to(self: SimulatedRobot, pose: object, timeout: float) -> object:
        if self.moves == 2:
            signal.raise_signal(signal.SIGINT)
        return real_go_to(self, pose, timeout)  # type: ignore[arg-type]

    real_stop = SimulatedRobot.stop

    def stop(self: SimulatedRobot) -> None:
        stops.append(self.moves)
        real_stop(self)

    monkeypatch.setattr(SimulatedRobot, "go_to", go_to)
    monkeypatch.setattr(SimulatedRobot, "stop", stop)
    code, _, err = cli(capsys, "deploy", "--config", str(example), "--goal", "Go to room 10")
    assert code == 130, err
    assert stops and stops[0] == 2  # stopped during the third move, which never ran
    events = [json.loads(x) for x in (example.parent / "deploy-small-h-shape.jsonl")
              .read_text().splitlines()]
    assert events[-1]["event"] == "stop" and events[-1]["why"] == "interrupted"


def test_a_map_files_episodes_as_run_reads_them(capsys: pytest.CaptureFixture[str],
                                                example: Path) -> None:
    """--episode takes a map file's NAME.episodes.yaml, as signnav run --map does."""
    from tests.helpers import write_building

    building = write_building(example.parent, "tiny", width=11, episodes=3)
    text = example.read_text().replace("map: small-h-shape", f"map: {building.name}")
    example.write_text(text.replace("cell: [5, 3]", "cell: [2, 1]"))
    for i in range(3):
        code, out, err = cli(capsys, "deploy", "--config", str(example), "--episode", str(i),
                             "--robot", "sim", "--json")
        assert code == 0, err
        ran = cli(capsys, "run", "--map", str(building), "--episode", str(i), "--json")
        assert ran[0] == 0, ran[2]
        assert json.loads(out)["goal"] == json.loads(ran[1])["goal"]
    (example.parent / "tiny.episodes.yaml").unlink()
    code, _, err = cli(capsys, "deploy", "--config", str(example), "--episode", "0")
    assert code == 2 and err.strip().endswith(
        "--episode needs the map's episodes beside it, as tiny.episodes.yaml "
        "(signnav map annotate writes them)")
