"""Sensor models: the whole window (the paper) or a forward-facing cone that costs turns."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from signnav.buildings.catalog import load_env, load_env_episodes
from signnav.cli import main
from signnav.errors import ConfigError, UnknownNameError
from signnav.evaluation.bench import run_bench
from signnav.evaluation.executors import JobConfig, SerialExecutor
from signnav.evaluation.runner import EpisodeSettings, run_episode
from signnav.evaluation.suite import builtin_env
from signnav.world.cells import Action
from signnav.world.env import NavEnv
from signnav.world.mapfile import load_map
from signnav.world.observation import (
    GridSensor,
    SensorSpec,
    cone_mask,
    parse_sensor,
    visible_window,
)


@pytest.mark.parametrize(
    ("text", "spec"),
    [
        ("window", SensorSpec()),
        ("cone", SensorSpec(kind="cone", fov=120.0, range=15.0)),
        ("cone:fov=90:range=5", SensorSpec(kind="cone", fov=90.0, range=5.0)),
        ("cone:range=7.5", SensorSpec(kind="cone", fov=120.0, range=7.5)),
    ],
)
def test_parse_sensor_and_canonical_text(text: str, spec: SensorSpec) -> None:
    parsed = parse_sensor(text)
    assert parsed == spec
    assert parse_sensor(str(parsed)) == parsed


@pytest.mark.parametrize("bad", ["lidar", "window:fov=3", "cone:fov=0", "cone:fov=400",
                                 "cone:range=0.5", "cone:fov", "cone:depth=3",
                                 "cone:fov=x", "cone:fov=90:fov=80"])
def test_bad_sensor_specs_are_config_errors(bad: str) -> None:
    with pytest.raises((ConfigError, UnknownNameError)):
        parse_sensor(bad)


def test_cone_of_a_3x3_window_facing_right() -> None:
    mask = cone_mask(3, 120.0, 15.0, int(Action.RIGHT))
    expected = np.array([[0, 0, 1],
                         [0, 1, 1],
                         [0, 0, 1]], dtype=bool)
    assert (mask == expected).all()
    up = cone_mask(3, 120.0, 15.0, int(Action.UP))
    assert (up == expected.T[::-1]).all()  # the same cone turned to face up
    assert not mask.flags.writeable


def test_cone_range_is_a_disc_and_fov_360_sees_all_of_it() -> None:
    mask = cone_mask(31, 360.0, 15.0, int(Action.DOWN))
    dr, dc = np.mgrid[-15:16, -15:16]
    assert (mask == (np.hypot(dr, dc) <= 15)).all()
    assert cone_mask(31, 360.0, 30.0, 0).all()


def test_cone_sees_a_subset_of_the_window() -> None:
    grid_map = load_env("small-plaza")
    window = GridSensor(grid_map, view=5)
    cone = GridSensor(grid_map, view=5, sensor="cone:fov=120:range=2")
    for r, c in np.argwhere(grid_map.free)[:40]:
        for heading in Action:
            w = window.observe((int(r), int(c)), heading)
            k = cone.observe((int(r), int(c)), heading)
            seen_w, seen_k = w["occupancy"] != -1, k["occupancy"] != -1
            assert not (seen_k & ~seen_w).any()
            assert seen_k[2, 2]  # the agent's own cell
            assert (k["occupancy"][seen_k] == w["occupancy"][seen_k]).all()
            assert len(k["labels"]) <= len(w["labels"])


def test_window_sensor_is_line_of_sight_over_the_whole_window() -> None:
    grid_map = load_env("small-hallways")
    sensor = GridSensor(grid_map, view=3)
    r, c = (int(v) for v in np.argwhere(grid_map.free)[0])
    obs = sensor.observe((r, c), Action.LEFT)  # the heading changes nothing
    window = np.full((3, 3), 1, dtype=np.int8)
    inside = np.zeros((3, 3), dtype=bool)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            rr, cc = r + dr, c + dc
            if 0 <= rr < grid_map.shape[0] and 0 <= cc < grid_map.shape[1]:
                window[dr + 1, dc + 1] = grid_map.kinds[rr, cc] > 0
                inside[dr + 1, dc + 1] = True
    assert ((obs["occupancy"] != -1) == visible_window(window > 0, inside)).all()


def test_turning_in_place_costs_a_step_only_with_a_cone(corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    cone = NavEnv(grid_map, sensor="cone:fov=120:range=15", goal="103")
    cone.reset(options={"start": (1, 1), "heading": "up"})
    _, _, _, _, info = cone.step(Action.RIGHT)
    assert cone.position == (1, 1) and cone.steps == 1 and info["heading"] == "right"
    cone.step(Action.RIGHT)
    assert cone.position == (1, 2) and cone.steps == 2
    cone.step(Action.LEFT)  # a 180-degree turn is one step too
    assert cone.position == (1, 2) and cone.heading is Action.LEFT and cone.steps == 3

    window = NavEnv(grid_map, goal="103")
    window.reset(options={"start": (1, 1), "heading": "up"})
    window.step(Action.RIGHT)
    assert window.position == (1, 2) and window.steps == 1 and window.heading is Action.RIGHT


def test_cone_needs_a_window_of_at_least_3(corridor_path: Path) -> None:
    with pytest.raises(ConfigError, match="view >= 3"):
        NavEnv(load_map(corridor_path), view=1, sensor="cone")
    with pytest.raises(ConfigError, match="heading must be"):
        NavEnv(load_map(corridor_path), goal="103").reset(options={"heading": "north"})


@pytest.mark.parametrize("method", ["frontier", "ours", "signnav"])
def test_every_paper_method_still_reaches_the_goal_with_a_cone(method: str) -> None:
    grid_map = load_env("small-h-shape")
    for i, ep in enumerate(load_env_episodes("small-h-shape")[:4]):
        cone = run_episode(grid_map, ep, method=method, index=i, sensor="cone:fov=120:range=15")
        window = run_episode(grid_map, ep, method=method, index=i)
        assert cone.success, (method, i, cone.reason)
        assert cone.steps >= cone.shortest
        assert window.success


def test_a_bench_folder_keeps_one_sensor(tmp_path: Path) -> None:
    envs = [builtin_env("small-h-shape")]
    cone = JobConfig(settings=EpisodeSettings(sensor="cone:fov=120:range=15"))
    first = run_bench(tmp_path, envs=envs, methods=["frontier"], episodes=2, config=cone,
                      executor=SerialExecutor())
    assert first.ran == 2
    again = run_bench(tmp_path, envs=envs, methods=["frontier"], episodes=2, config=cone,
                      executor=SerialExecutor())
    assert again.ran == 0 and again.skipped == 2
    with pytest.raises(ConfigError,
                       match="--sensor cone:fov=120:range=15; this run uses --sensor window"):
        run_bench(tmp_path, envs=envs, methods=["frontier"], episodes=2,
                  config=JobConfig(), executor=SerialExecutor())


def test_cli_sensor_option(capsys: pytest.CaptureFixture[str], corridor_path: Path) -> None:
    code = main(["run", "--map", str(corridor_path), "--goal", "103", "--start", "1,1",
                 "--sensor", "cone:fov=90:range=4"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "reached room 103" in out
    code = main(["run", "--map", str(corridor_path), "--goal", "103", "--sensor", "sonar"])
    out, err = capsys.readouterr()
    assert code == 2 and err.count("\n") == 1 and "unknown sensor" in err
