"""``signnav deploy``: drive a robot (simulated, Spot, or ROS 2 via rosbridge) to a room."""

from __future__ import annotations

import math
from typing import Annotated

import typer
from rich.console import Console

from signnav.cli.app import app
from signnav.cli.common import (
    check_picture,
    draw_picture,
    emit_json,
    map_episodes,
    note_view,
    note_wrote,
    parse_cell,
    writable_path,
)
from signnav.errors import ConfigError, SignnavError
from signnav.safe_text import safe_markup
from signnav.words import count


@app.command()
def deploy(
    config: Annotated[str, typer.Option("--config", help="A signnav-robot/1 config file.")],
    goal: Annotated[str | None, typer.Option(
        "--goal", help='The command, e.g. "Go to room 621".')] = None,
    robot: Annotated[str, typer.Option("--robot", help="sim, spot or ros2.")] = "sim",
    episode: Annotated[int | None, typer.Option(
        "--episode", help="Start and goal of an episode of the config's map (a built-in "
                          "environment's, or those in NAME.episodes.yaml beside a map file).")
    ] = None,
    start: Annotated[str | None, typer.Option(
        "--start", help="Calibration cell ROW,COL (where the robot stands now).")] = None,
    floor: Annotated[int | None, typer.Option(
        "--floor", help="In a building of levels: the floor the robot stands on now (else "
                        "calibration.floor, else the episode's, else the lowest).")] = None,
    facing: Annotated[str | None, typer.Option(
        "--facing", help="up, down, left, right, or a yaw in degrees (map frame).")] = None,
    method: Annotated[str | None, typer.Option(
        "--method", help="Override policy.method (default: signnav).")] = None,
    sensor: Annotated[str | None, typer.Option("--sensor", help="Override policy.sensor.")
                      ] = None,
    perception: Annotated[str | None, typer.Option(
        "--perception", help="Override policy.perception: truth (the map's text) or "
                             "ocr[:engine=NAME] (the robot's cameras read).")] = None,
    log: Annotated[str | None, typer.Option(
        "--log", help="JSON-lines log to append to (else the config's log:, else "
                      "deploy-MAP.jsonl where deploy runs).")] = None,
    save_calibration: Annotated[str | None, typer.Option(
        "--save-calibration", help="Write the calibration taken at the start to this file.")
    ] = None,
    seed: Annotated[int | None, typer.Option(
        "--seed", help="Seed of the simulated robot's faults (else robot.sim.seed).",
        min=0)] = None,
    picture: Annotated[str | None, typer.Option(
        "--picture", help="Draw the map and the cells visited to this PNG.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Deploy a navigation policy on a robot, cell by cell, until it reaches the room."""
    from signnav.robot.config import load_config
    from signnav.robot.session import ROBOTS, run_deployment

    if robot not in ROBOTS:
        raise ConfigError(f"--robot must be one of {', '.join(ROBOTS.names())}, got {robot!r}")
    if picture is not None:
        check_picture("--picture", picture)
    if save_calibration is not None:
        writable_path(save_calibration, "--save-calibration")
    cfg = load_config(config)
    note_view(cfg.spec.policy.view, cfg.map, "policy.view")
    from signnav.evaluation.outfolder import refuse_records

    for flag, path in (("--log", log or cfg.log), ("--save-calibration", save_calibration)):
        if path is not None:
            refuse_records(path, flag)
    log_path = writable_path(log or cfg.log or f"deploy-{_file_stem(cfg.map_name)}.jsonl",
                             "--log")
    cell = parse_cell(start) if start is not None else None
    command = goal
    if episode is not None:
        from signnav.buildings.catalog import ENV_NAMES

        built_in = cfg.spec.map in ENV_NAMES
        episodes = map_episodes(cfg.spec.map if built_in else None,
                                None if built_in else cfg.base / cfg.spec.map)
        if not 0 <= episode < len(episodes):
            raise ConfigError(f"--episode must be 0-{len(episodes) - 1} for {cfg.spec.map}, "
                              f"got {episode}")
        cell = cell or episodes[episode].start
        command = command or episodes[episode].command
        if floor is None and start is None:  # the episode's start cell, on its floor
            floor = episodes[episode].floor
    if command is None:
        raise ConfigError('give --goal "Go to room N" (or --episode I)')
    yaw: str | float | None = facing
    if facing is not None:
        try:
            yaw = float(facing)
        except ValueError:
            yaw = facing
        if isinstance(yaw, float) and not math.isfinite(yaw):
            raise ConfigError(f"--facing must be up, down, left, right or a yaw in degrees, "
                              f"got {facing!r}")
    try:
        result = run_deployment(cfg, robot, command, cell=cell, facing=yaw,
                                log_path=log_path, save_calibration=save_calibration,
                                method=method, sensor=sensor, perception=perception,
                                seed=seed, floor=floor)
    except SignnavError as exc:
        if log_path.is_file():  # the log says what happened up to the failure
            exc.args = (f"{exc} (the log: {log_path})", *exc.args[1:])
        raise
    note_wrote(log_path, "the deployment's log, JSON lines")
    if save_calibration is not None:
        note_wrote(save_calibration, "the calibration taken at the start")
    if picture is not None:
        from signnav.visualisation.episode import render_building_episode, render_episode
        from signnav.world.levels import MultiLevelMap

        title = (f"deploy {robot} on {cfg.map_name}: room {result.goal}, {result.reason}, "
                 f"{result.moves} moves")
        building = cfg.map
        if isinstance(building, MultiLevelMap):
            note_wrote(draw_picture("--picture", picture, lambda p: render_building_episode(
                building, result.path, result.levels, p, goal=result.goal, title=title)))
        else:
            note_wrote(draw_picture("--picture", picture, lambda p: render_episode(
                building, result.path, p, goal=result.goal, title=title)))
    if as_json:
        emit_json({"robot": robot, "map": cfg.map_name, **result.to_dict()})
        return
    verdict = ("[green]reached[/]" if result.success
               else f"[red]stopped ({safe_markup(result.reason)})[/]")
    Console(soft_wrap=True).print(
        f"deploy {robot} on {safe_markup(cfg.map_name)}: {verdict} room "
        f"{safe_markup(result.goal)} after {result.steps} "
        f"steps ({result.moves} waypoints sent, {result.failed_moves} not reached, "
        f"{result.refused} refused"
        + (f", {count(result.rides, 'ride')} on stairs or lifts" if result.levels else "")
        + f") in {result.elapsed_s:.1f} s")


def _file_stem(name: str) -> str:
    """A map's name as part of a file name (a path's last part, without odd characters)."""
    stem = name.replace("\\", "/").rsplit("/", 1)[-1].removesuffix(".yaml")
    return "".join(ch if ch.isalnum() or ch in "-_." else "-" for ch in stem) or "map"
