"""``signnav run``: one episode, summarised (or as one JSON object with ``--json``)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.console import Console

from signnav.cli.app import app
from signnav.cli.common import (
    PerceptionOption,
    SensorOption,
    TextNoiseOption,
    check_picture,
    draw_picture,
    emit_json,
    map_episodes,
    note_view,
    note_wrote,
    parse_cell,
    reasoner_options,
    resolve_building,
    start_floor,
    writable_path,
)
from signnav.errors import ConfigError
from signnav.evaluation.runner import run_episode
from signnav.perception import parse_perception
from signnav.policies import POLICIES
from signnav.policies.base import DEFAULT_METHOD, Policy, method_spec, needs_reasoner
from signnav.reasoning.base import Reasoner
from signnav.registry import Spec
from signnav.safe_text import safe_markup
from signnav.text.ocr import parse_text_noise
from signnav.world.episodes import Episode
from signnav.world.levels import Move, MultiLevelMap
from signnav.world.observation import parse_sensor

if TYPE_CHECKING:
    from signnav.evaluation.metrics import EpisodeRecord
    from signnav.visualisation.capture import EpisodeCapture


@app.command()
def run(
    map_path: Annotated[str | None, typer.Option("--map", help="A signnav-map/1 file.")] = None,
    env: Annotated[str | None, typer.Option("--env", help="A built-in environment.")] = None,
    episode: Annotated[int | None, typer.Option(
        "--episode", help="Index of a shipped episode of --env.")] = None,
    goal: Annotated[str | None, typer.Option(
        "--goal", help='The command, e.g. "Go to room 621".')] = None,
    start: Annotated[str | None, typer.Option("--start", help="Start cell ROW,COL.")] = None,
    floor: Annotated[int | None, typer.Option(
        "--floor", help="In a building of levels: the floor number to start on (default: "
                        "the episode's, else the building's start floor).")] = None,
    method: Annotated[str, typer.Option(
        "--method", help=f"Navigation method: {', '.join(POLICIES.names())} "
                         "(NAME:KEY=VALUE...; default: signnav; signnav methods lists "
                         "the options).")] = DEFAULT_METHOD,
    llm: Annotated[str, typer.Option(
        "--llm", help="Reasoning backend: rules (offline default), openai or llamacpp.")] = "rules",
    base_url: Annotated[str | None, typer.Option(
        "--base-url", help="openai: server URL (or OPENAI_BASE_URL).")] = None,
    model: Annotated[str | None, typer.Option("--model", help="Model name.")] = None,
    llm_option: Annotated[list[str] | None, typer.Option(
        "--llm-option", help="KEY=VALUE for the backend; repeatable.")] = None,
    view: Annotated[int | None, typer.Option("--view", help="Window size k (odd).")] = None,
    horizon: Annotated[int | None, typer.Option("--horizon", help="Step limit T.")] = None,
    sensor: SensorOption = "window",
    perception: PerceptionOption = "truth",
    text_noise: TextNoiseOption = "none",
    seed: Annotated[int | None, typer.Option("--seed", help="Random seed.", min=0)] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    picture: Annotated[str | None, typer.Option(
        "--picture", help="Also draw the map and the path taken to this PNG.")] = None,
    figure: Annotated[str | None, typer.Option(
        "--figure", help="Also draw what the agent saw and believed at some steps (PNG).")] = None,
    at_steps: Annotated[str | None, typer.Option(
        "--at-steps", help="Steps for --figure, e.g. 1,10,27 (default: 3 evenly spaced "
                           "and the last).")] = None,
    animation: Annotated[str | None, typer.Option(
        "--animation", help="Also animate the episode (.gif, or .mp4 with imageio-ffmpeg); "
                            "with --sensor camera, what the cameras saw under the map.")
    ] = None,
    frames: Annotated[int, typer.Option(
        "--frames", help="At most this many animation frames.")] = 120,
    watch: Annotated[bool, typer.Option(
        "--watch", help="Redraw what the agent knows in the terminal as it moves.")] = False,
    watch_delay: Annotated[float, typer.Option(
        "--watch-delay", help="Seconds between --watch redraws.")] = 0.05,
) -> None:
    """Run one navigation episode and print how it went."""
    spec = method_spec(method)  # an unknown method or a bad option fails before any work
    keep = _picture_options(figure, at_steps, animation, frames)
    for flag, value in (("--picture", picture), ("--figure", figure)):
        if value is not None:
            check_picture(flag, value)
    for flag, value in (("--picture", picture), ("--figure", figure),
                        ("--animation", animation)):
        if value is not None:
            writable_path(value, flag)
    sensor_spec = parse_sensor(sensor)
    perception_spec = parse_perception(perception)
    if perception_spec.kind != "truth" and not sensor_spec.camera:
        raise ConfigError(f"--perception {perception_spec} reads camera frames: use it with "
                          f"--sensor camera (got --sensor {sensor_spec})")
    noise = parse_text_noise(text_noise)
    name, grid_map = resolve_building(map_path, env)
    note_view(view, grid_map)
    floor = start_floor(grid_map, floor)
    index = 0
    if episode is not None:
        episodes = map_episodes(env, map_path)
        if not 0 <= episode < len(episodes):
            raise ConfigError(f"--episode must be 0-{len(episodes) - 1} for {name}, "
                              f"got {episode}")
        ep = episodes[episode]
        index = episode
        if goal is not None or start is not None or floor is not None:
            ep = Episode(start=parse_cell(start) if start is not None else ep.start,
                         goal=ep.goal, command=goal or ep.command, view=ep.view,
                         horizon=ep.horizon, seed=ep.seed,
                         floor=floor if floor is not None else ep.floor)
    else:
        if goal is None:
            raise ConfigError('give --goal "Go to room N" (or --env NAME --episode I)')
        cell = parse_cell(start) if start is not None else grid_map.defaults.start
        if cell is None:
            raise ConfigError(f"map {name!r} has no default start; give --start ROW,COL")
        ep = Episode(start=cell, goal="", command=goal, floor=floor)
    reasoner = _reasoner(llm, spec,
                         reasoner_options(base_url, model, None, False, llm_option))
    capture = None
    eyes: Any = perception_spec
    if figure is not None or animation is not None:
        from signnav.visualisation.capture import CameraTap, EpisodeCapture

        tap = None
        if animation is not None and sensor_spec.camera:  # the camera view beside the map
            from signnav.perception import make_perception

            eyes = tap = CameraTap(make_perception(perception_spec, sensor=sensor_spec))
        capture = EpisodeCapture(max_frames=frames, keep=keep, camera=tap)
    console = Console(soft_wrap=True)
    with _watcher(console, watch and not as_json, f"{spec.text} on {name}", watch_delay) as view_:
        observers = [o for o in (capture, view_) if o is not None]

        def observe(moves: int, policy: Policy, action: Move | None) -> None:
            for o in observers:
                o(moves, policy, action)

        record = run_episode(grid_map, ep, method=spec, reasoner=reasoner, view=view,
                             horizon=horizon, seed=seed, env_name=name, index=index,
                             observer=observe if observers else None,
                             sensor=sensor_spec, perception=eyes,
                             text_noise=noise)
    if capture is not None:
        _draw(capture, record, name, figure, keep, animation, frames)
    if picture is not None:
        from signnav.visualisation.episode import render_episode

        title = (f"{record.method} on {name}: room {record.goal}, {record.steps} steps "
                 f"(shortest {record.shortest}), SPL {record.spl:.2f}")
        if isinstance(grid_map, MultiLevelMap):
            from signnav.visualisation.episode import render_building_episode

            note_wrote(draw_picture("--picture", picture, lambda p: render_building_episode(
                grid_map, record.path, record.extra.get("levels", []), p, goal=record.goal,
                title=title)))
        else:
            note_wrote(draw_picture("--picture", picture, lambda p: render_episode(
                grid_map, record.path, p, goal=record.goal, title=title)))
    if as_json:
        emit_json(record.to_dict())
        return
    verdict = ("[green]reached[/]" if record.success
               else f"[red]failed ({safe_markup(record.reason)})[/]")
    console.print(
        f"{safe_markup(record.method)} on {safe_markup(name)}: {verdict} room "
        f"{safe_markup(record.goal)} in {record.steps} steps "
        f"(shortest {record.shortest}), SPL {record.spl:.2f}"
        + (f", {record.llm_calls} questions to {safe_markup(record.llm)}"
           if record.llm_calls else "")
        + f", {record.ms_per_step:.2f} ms/step"
    )


def _picture_options(figure: str | None, at_steps: str | None, animation: str | None,
                     frames: int) -> list[int]:
    """The steps --at-steps names (checked before the episode runs)."""
    if at_steps is not None and figure is None:
        raise ConfigError("--at-steps needs --figure FILE.png")
    if frames < 2:
        raise ConfigError(f"--frames must be at least 2, got {frames}")
    if animation is not None:
        from signnav.visualisation.animation import check_animation_path

        check_animation_path(animation)
    if at_steps is None:
        return []
    from signnav.visualisation.capture import parse_steps

    return parse_steps(at_steps)


class _NoWatch:
    def __enter__(self) -> None:
        return None

    def __exit__(self, *exc: object) -> None:
        return None


def _watcher(console: Console, enabled: bool, title: str, delay: float) -> Any:
    """A terminal view to use as an observer (``None`` inside when not watching)."""
    if not enabled:
        return _NoWatch()
    from signnav.visualisation.terminal import TerminalView
    from signnav.world.files import check_number

    check_number(delay, "--watch-delay (seconds)", low=0, high=60)

    return TerminalView(console, title=title, delay=delay)


def _draw(capture: EpisodeCapture, record: EpisodeRecord, name: str, figure: str | None,
          keep: list[int], animation: str | None, frames: int) -> None:
    """Write the --figure and --animation of a captured episode."""
    from signnav.visualisation.capture import even_steps

    if capture.steps == 0:
        raise ConfigError(f"the episode took no steps ({record.reason}): nothing to draw")
    title = (f"{record.method} on {name}: room {record.goal}, {record.steps} steps "
             f"(shortest {record.shortest}), SPL {record.spl:.2f}")
    levels = record.extra.get("levels") or None  # a building's: the level of each cell
    try:
        if figure is not None:
            from signnav.visualisation.figure import render_frames_figure

            if keep and keep[-1] > capture.steps:
                raise ConfigError(f"--at-steps {keep[-1]} is past the episode's last step "
                                  f"({capture.steps})")
            steps = keep or even_steps(capture.available(), 4)
            note_wrote(render_frames_figure(capture.frames(record.path, steps, levels), figure,
                                            title=title, goal=record.goal),
                       "steps " + ", ".join(map(str, steps)))
        if animation is not None:
            from signnav.visualisation.animation import render_animation

            shown = capture.select(frames)
            note_wrote(render_animation(capture.frames(record.path, shown, levels), animation,
                                        total=capture.steps, title=f"{record.method} on {name}"),
                       f"{len(shown)} frames of {capture.steps} steps")
    except OSError as exc:
        raise ConfigError(f"cannot write a picture: {exc.strerror or exc}") from None


def _reasoner(llm: str, method: Spec, options: dict[str, Any]) -> Reasoner | None:
    """The reasoning backend for methods that ask one (``None`` for the others)."""
    if not needs_reasoner(method):
        return None
    from signnav.reasoning import make_reasoner

    return make_reasoner(llm, **options)
