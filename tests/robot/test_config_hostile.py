"""A robot config from elsewhere (issue 29 items 2 and 3): hosts, seeds, windows and
sizes are checked where they enter, one line each, before the robot is touched."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers import ROBOT_EXAMPLE as EXAMPLE
from tests.helpers import cli_in_time as cli
from tests.helpers import one_line


def config(tmp_path: Path, old: str, new: str) -> Path:
    text = EXAMPLE.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "robot.yaml"
    path.write_text(text.replace(old, new), encoding="utf-8")
    return path


@pytest.mark.parametrize(("old", "new", "needle"), [
    ("    host: localhost", "    host: '[::1'", "robot.ros2.host '[::1' is no host name"),
    ("    host: localhost", "    host: 'a b'", "robot.ros2.host 'a b' is no host name"),
    ("    host: localhost", "    host: 'user@h'", "is no host name or IP address"),
    ("    hostname: 192.168.80.3", "    hostname: 'http://[x'", "robot.spot.hostname"),
    ("    seed: 0", "    seed: -1", "robot.sim.seed must be a whole number from 0 to"),
    ("    seed: 0", "    seed: 99999999999", "robot.sim.seed must be a whole number"),
    ("  sensor: window", "  sensor: window\n  view: 4", "policy.view must be an odd"),
    ("  resolution: 1.0 ", "  resolution: 1.0e-300 ", "frame.resolution (metres a cell) must"),
    ("  resolution: 1.0 ", "  resolution: 1.0e+300 ", "frame.resolution (metres a cell) must"),
    ("  perception: truth", "  perception: ocr:engine=nope", "policy.perception: unknown"),
    ("  perception: truth", "  perception: ocr", "reads the robot's cameras, and the sim robot"
                                                  " has none"),
    ("    cameras: []", "    cameras: [{image: /cam, height_m: .nan}]", "height_m"),
])
def test_a_config_value_that_cannot_be_used_is_one_line(old: str, new: str, needle: str,
                                                        tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]
                                                        ) -> None:
    path = config(tmp_path, old, new)
    one_line(cli(capsys, "deploy", "--config", str(path), "--goal", "Go to room 10"),
             needle=needle)


@pytest.mark.parametrize("host", ["localhost", "::1", "[::1]", "192.168.1.20", "robot.local"])
def test_hosts_that_are_hosts_are_taken(host: str, tmp_path: Path) -> None:
    from signnav.robot.config import load_config

    load_config(config(tmp_path, "    host: localhost", f"    host: '{host}'"))


def test_a_huge_view_is_the_window_that_sees_the_whole_map(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)  # the deployment's log is written where it runs
    path = config(tmp_path, "  sensor: window", "  sensor: window\n  view: 100001")
    ran = cli(capsys, "deploy", "--config", str(path), "--goal", "Go to room 10", "--json",
              "--log", str(tmp_path / "deploy.jsonl"))
    assert ran.code == 0, ran.err
