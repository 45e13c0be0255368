"""``signnav map check``, ``show``, ``import-levels`` and ``annotate``."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Annotated, Any, Literal

import typer
from rich.console import Console
from rich.text import Text

from signnav.buildings.catalog import resolve_building
from signnav.cli.app import map_app
from signnav.cli.common import emit_json, kept_if_valid
from signnav.safe_text import safe_markup, safe_text
from signnav.text.signs import SIGN_STYLES
from signnav.words import count
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap
from signnav.world.levels import MultiLevelMap

_STYLE = {CellKind.FREE: ("·", "grey50"), CellKind.WALL: ("█", "white"),
          CellKind.DOOR: ("▒", "dark_orange3")}


def summary(grid_map: GridMap) -> dict[str, object]:
    rows, cols = grid_map.shape
    return {
        "name": grid_map.name,
        "rows": rows,
        "cols": cols,
        "free": int(grid_map.free.sum()),
        "walls": int((grid_map.kinds == CellKind.WALL).sum()),
        "doors": int((grid_map.kinds == CellKind.DOOR).sum()),
        "rooms": len(grid_map.rooms),
        "signs": len(grid_map.signs),
    }


@map_app.command("check")
def check(
    path: Annotated[str, typer.Argument(help="A signnav-map/1 file or a nav2 map.yaml.")],
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON summary.")] = False,
    strict: Annotated[bool, typer.Option(
        "--strict", help="Exit with status 1 when a warning is found.")] = False,
) -> None:
    """Validate a map file (errors name the line and what to change); warn about free
    floor nobody can reach, rooms without a door, doors without a room and room ids no
    command can name, and, in a building of levels, rooms and stairs or lifts no way from
    the start reaches."""
    from signnav.buildings.checks import check_floor, unnameable_rooms

    _, found = resolve_building(path)
    if isinstance(found, MultiLevelMap):
        _check_levels(path, found, as_json=as_json, strict=strict)
        return
    grid_map = found
    info = summary(grid_map)
    report = check_floor(grid_map)
    warnings = report.problems() + unnameable_rooms(grid_map)
    floor = {"unreachable_free": report.unreachable,
             "rooms_without_door": list(report.rooms_without_door),
             "doors_without_room": [list(c) for c in report.doors_without_room]}
    if as_json:
        emit_json({"ok": True, **info, **floor, "warnings": warnings})
    else:
        Console().print(f"[green]ok[/] {safe_markup(path)}: {safe_markup(repr(info['name']))}, "
                        f"{info['rows']} x {info['cols']}, "
                        f"{info['rooms']} rooms, {info['signs']} signs")
    _warn(path, warnings, as_json=as_json, strict=strict)


def _warn(path: str, warnings: list[str], *, as_json: bool, strict: bool) -> None:
    """Print each warning on stderr (JSON carries them itself); ``--strict`` fails on any."""
    if not as_json:
        for w in warnings:
            Console(stderr=True).print(f"warning: {safe_text(path)}: {safe_text(w)}",
                                       markup=False, highlight=False, soft_wrap=True)
    if strict and warnings:
        raise typer.Exit(1)


def _check_levels(path: str, building: MultiLevelMap, *, as_json: bool, strict: bool) -> None:
    from signnav.buildings.checks import check_levels, unnameable_rooms

    report = check_levels(building)
    warnings = report.problems() + [f"floor {lv.floor}: {w}" for lv in building.levels
                                    for w in unnameable_rooms(lv.map)]
    rows, cols = building.shape
    levels = [{"floor": lv.floor, "name": lv.name, **{k: v for k, v in summary(lv.map).items()
                                                        if k not in ("name", "rows", "cols")}}
              for lv in building.levels]
    links = [{"kind": link.kind, "cost": link.cost,
              "cells": [[building.floors[lv], r, c] for lv, (r, c) in link.cells]}
             for link in building.links]
    if as_json:
        emit_json({"ok": True, "name": building.name, "rows": rows, "cols": cols,
                   "floors": list(building.floors), "levels": levels, "links": links,
                   "rooms": len(building.rooms),
                   "signs": sum(len(lv.map.signs) for lv in building.levels),
                   "rooms_unreached": list(report.rooms_unreached), "warnings": warnings})
    else:
        stairs = sum(link.kind == "stairs" for link in building.links)
        Console(soft_wrap=True).print(
            f"[green]ok[/] {safe_markup(path)}: {safe_markup(repr(building.name))}, "
            f"{len(building.levels)} levels (floors "
            f"{', '.join(str(f) for f in building.floors)}) of {rows} x {cols}, "
            f"{len(building.rooms)} rooms, {stairs} stairs, {len(building.links) - stairs} lifts")
    _warn(path, warnings, as_json=as_json, strict=strict)


def draw(grid_map: GridMap, links: Mapping[tuple[int, int], str] | None = None) -> Text:
    """The map as coloured terminal text: rooms in cyan, signs in blue."""
    text = Text()
    labelled = grid_map.label_index >= 0
    for r in range(grid_map.shape[0]):
        for c in range(grid_map.shape[1]):
            char, style = _STYLE[CellKind(int(grid_map.kinds[r, c]))]
            if labelled[r, c]:
                lab = grid_map.labels[(r, c)]
                char, style = ("R", "bold cyan") if lab.room else ("S", "bold blue")
            if links and (r, c) in links:
                char, style = ("L", "bold magenta") if links[(r, c)] == "lift" \
                    else ("=", "bold magenta")
            text.append(char, style=style)
        text.append("\n")
    return text


@map_app.command("show")
def show(path: Annotated[str, typer.Argument(
        help="A signnav-map/1 file or a nav2 map.yaml.")]) -> None:
    """Draw a map in the terminal (each level of a building, its stairs ``=`` and lifts
    ``L``), then list its labels."""
    _, found = resolve_building(path)
    console = Console()
    if isinstance(found, MultiLevelMap):
        console.print(f"[bold]{safe_markup(found.name)}[/] ({len(found.levels)} levels of "
                      f"{found.shape[0]} x {found.shape[1]})")
        for i, level in enumerate(found.levels):
            links = {cell: link.kind for link in found.links for lv, cell in link.cells
                     if lv == i}
            console.print(f"[bold]{safe_markup(level.title)}[/]")
            _show(console, level.map, links)
        return
    console.print(f"[bold]{safe_markup(found.name)}[/] "
                  f"({found.shape[0]} x {found.shape[1]})")
    _show(console, found, {})


def _show(console: Console, grid_map: GridMap, links: Mapping[tuple[int, int], str]) -> None:
    console.print(draw(grid_map, links), end="")
    for (r, c), lab in grid_map.labels.items():
        parts = [f"room {lab.room}" if lab.room else "", f"sign {lab.sign!r}" if lab.sign else ""]
        console.print(f"  [{r}, {c}] " + safe_text("; ".join(p for p in parts if p)),
                      markup=False, highlight=False)


@map_app.command("import-levels")
def import_levels(
    out: Annotated[str, typer.Option("--out", help="The signnav-map/1 building to write.")],
    floors: Annotated[list[str] | None, typer.Option(
        "--floor", help="FLOOR=MAP, once a floor: its number, then a nav2 map.yaml or a "
        "signnav-map/1 file of one floor (e.g. one written by map annotate).")] = None,
    link: Annotated[list[str] | None, typer.Option(
        "--link", help="Stairs or a lift: 'KIND:COST END END ...', an end FLOOR@X,Y (metres "
        "in the map frame) or FLOOR:ROW,COL (a cell of the stacked grid); e.g. "
        "'lift:5 1@3.2,4.5 2@3.2,4.5'. Repeat for each.")] = None,
    name: Annotated[str | None, typer.Option(
        "--name", help="The building's name (default: the --out file's).")] = None,
) -> None:
    """Stack one map a floor into a building of levels, joined by stairs and lifts.

    Floors with a metric frame (nav2 maps, and maps annotated from them) are placed where
    their frames put them and padded with wall; floors without one must be of one size."""
    from pathlib import Path

    from signnav.errors import ConfigError
    from signnav.world.mapfile import load_building, save_building
    from signnav.world.stack import parse_link, stack_levels

    given: list[tuple[int, GridMap]] = []
    sources: list[str] = []
    for item in floors or []:
        number, sep, path = item.partition("=")
        try:
            floor = int(number)
        except ValueError:
            floor = None
        if not sep or floor is None or not path:
            raise ConfigError(f"--floor is FLOOR=MAP (e.g. 1=floor1.yaml), got {item!r}")
        _, found = resolve_building(path)
        if isinstance(found, MultiLevelMap):
            raise ConfigError(f"{path} is already a building of levels; give one floor a map")
        given.append((floor, found))
        sources.append(path)
    target = Path(out)
    if target.suffix not in (".yaml", ".yml"):
        raise ConfigError(f"--out must be a .yaml file, got {out!r}")
    specs = [parse_link(text) for text in link or []]
    building = stack_levels(given, specs, name=name or target.name.removesuffix(target.suffix),
                            names=sources)

    def write_and_check() -> None:
        save_building(building, target)
        load_building(target)

    target.parent.mkdir(parents=True, exist_ok=True)
    kept_if_valid([target], write_and_check)
    rows, cols = building.shape
    Console(stderr=True, soft_wrap=True).print(
        f"wrote {safe_text(target)} ({count(len(building.levels), 'floor')} of {rows} x {cols}, "
        f"{count(len(building.rooms), 'room')}, {count(len(building.links), 'link')})",
        markup=False, highlight=False)
    if not building.links:
        Console(stderr=True, soft_wrap=True).print(
            "warning: no --link given: no floor reaches another", markup=False, highlight=False)


@map_app.command("annotate")
def annotate(
    plan: Annotated[str, typer.Argument(help="A floor-plan image (PNG) or a nav2 map.yaml.")],
    out: Annotated[str, typer.Option("--out", help="The signnav-map/1 file to write; "
                                     "its episodes go beside it as NAME.episodes.yaml.")],
    numbering: Annotated[str, typer.Option(
        "--numbering", help="sequential, odd-even or wings (a hundred per wing).")] = "odd-even",
    seed: Annotated[int, typer.Option("--seed", help="Seed of the signs and episodes.",
                                      min=0)] = 0,
    episodes: Annotated[int, typer.Option("--episodes", help="Episodes to draw.",
                                          max=10_000)] = 10,
    start: Annotated[int, typer.Option("--start", help="First room number.")] = 101,
    prefix: Annotated[str, typer.Option("--prefix", help='Room id prefix, e.g. "45-".')] = "",
    min_fraction: Annotated[float, typer.Option(
        "--min-fraction", help="Goals at least this share of the floor's diameter away.")
    ] = 0.25,
    pixel: Annotated[float | None, typer.Option(
        "--pixel", help="Metres a pixel of an image plan (default: estimated from its doors "
        "and corridors; nav2 maps give their own).")] = None,
    unknown_grey: Annotated[str, typer.Option(
        "--unknown-grey", help="Grey level (0-255) of unknown space in the image, 'auto' "
        "(the grey filling the border, if not the floor's) or 'none'.")] = "auto",
    threshold: Annotated[int, typer.Option(
        "--threshold", help="Pixels darker than this grey are walls (image plans).",
        min=1, max=255)] = 128,
    door_width: Annotated[float | None, typer.Option(
        "--door-width", help="A door's clear width in metres (default 0.95): narrower "
        "passages part rooms, and the scale is judged from it.")] = None,
    max_room: Annotated[float | None, typer.Option(
        "--max-room", help="The largest room in square metres (default 150); larger "
        "spaces are halls.")] = None,
    max_cells: Annotated[int | None, typer.Option(
        "--max-cells", help="The most cells of the map (default 35000; the plan is "
        "downsampled to fit).")] = None,
    sign_density: Annotated[float, typer.Option(
        "--sign-density", help="Share of the junctions that get a sign (0-1).")] = 1.0,
    sign_style: Annotated[str, typer.Option(
        "--sign-style", help="How signs are written: " + ", ".join(SIGN_STYLES) + ".")
    ] = "words",
    view: Annotated[int, typer.Option("--view", help="The agent's view (cells).", min=1)] = 31,
    horizon: Annotated[int | None, typer.Option(
        "--horizon", help="Steps an episode may take (default: 2 a reachable floor cell, "
        "enough to explore it all, at least 2000).", min=1)] = None,
) -> None:
    """Place rooms, doors, numbers, signs and episodes on the walls of a floor plan."""
    from pathlib import Path

    from signnav.buildings.annotate import AnnotateOptions, annotate_file
    from signnav.errors import ConfigError
    from signnav.world.episodes import save_episodes
    from signnav.world.mapfile import save_map

    if sign_style not in SIGN_STYLES:
        raise ConfigError(f"--sign-style must be one of {', '.join(SIGN_STYLES)}, "
                          f"got {sign_style!r}")
    grey = _unknown_grey(unknown_grey)
    sizes = (("door_width", door_width), ("max_room_m2", max_room), ("max_cells", max_cells))
    given: dict[str, Any] = {k: v for k, v in sizes if v is not None}
    options = AnnotateOptions(numbering=numbering,  # type: ignore[arg-type]
                              seed=seed,
                              episodes=episodes, start=start, prefix=prefix,
                              min_fraction=min_fraction, sign_density=sign_density,
                              sign_style=sign_style,
                              view=view, horizon=horizon, **given)
    target = Path(out)
    if target.suffix not in (".yaml", ".yml"):
        raise ConfigError(f"--out must be a .yaml file, got {out!r}")
    building = annotate_file(plan, options, name=target.name.removesuffix(target.suffix),
                             pixel_m=pixel, threshold=threshold, unknown_grey=grey)
    target.parent.mkdir(parents=True, exist_ok=True)
    ep_path = target.with_name(target.name.removesuffix(target.suffix) + ".episodes.yaml")

    def write_and_check() -> None:
        from signnav.evaluation.suite import check_episodes
        from signnav.world.episodes import load_episodes
        from signnav.world.mapfile import load_map

        save_map(building.map, target)
        save_episodes(building.episodes, ep_path)
        # What bench and run will do with them: exit 0 only if that works.
        check_episodes(load_map(target), load_episodes(ep_path))

    kept_if_valid([target, ep_path], write_and_check)
    rows, cols = building.map.shape
    err = Console(stderr=True, soft_wrap=True)
    for note in building.map.meta["generator"].get("notes", []):
        err.print(safe_text(note), markup=False, highlight=False)
    err.print(
        f"wrote {safe_text(target)} ({rows} x {cols}, {count(len(building.map.rooms), 'room')}, "
        f"{count(len(building.map.signs), 'sign')}) and {safe_text(ep_path)} "
        f"({count(len(building.episodes), 'episode')})", markup=False, highlight=False)


def _unknown_grey(text: str) -> int | Literal["auto"] | None:
    from signnav.errors import ConfigError

    if text in ("auto", "none"):
        return "auto" if text == "auto" else None
    try:
        value = int(text)
    except ValueError:
        raise ConfigError(f"--unknown-grey must be a grey level 0-255, 'auto' or 'none', "
                          f"got {text!r}") from None
    if not 0 <= value <= 255:
        raise ConfigError(f"--unknown-grey must be a grey level 0-255, 'auto' or 'none', "
                          f"got {value}")
    return value
