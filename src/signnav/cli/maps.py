"""``signnav map check`` and ``signnav map show``."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.console import Console
from rich.text import Text

from signnav.buildings.catalog import resolve_map
from signnav.cli.app import map_app
from signnav.cli.common import emit_json
from signnav.safe_text import safe_markup, safe_text
from signnav.words import count
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap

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
) -> None:
    """Validate a map file (errors name the line and what to change)."""
    _, grid_map = resolve_map(path)
    info = summary(grid_map)
    if as_json:
        emit_json({"ok": True, **info})
        return
    Console().print(f"[green]ok[/] {safe_markup(path)}: {safe_markup(repr(info['name']))}, "
                    f"{info['rows']} x {info['cols']}, "
                    f"{info['rooms']} rooms, {info['signs']} signs")


def draw(grid_map: GridMap) -> Text:
    """The map as coloured terminal text: rooms in cyan, signs in blue."""
    text = Text()
    labelled = grid_map.label_index >= 0
    for r in range(grid_map.shape[0]):
        for c in range(grid_map.shape[1]):
            char, style = _STYLE[CellKind(int(grid_map.kinds[r, c]))]
            if labelled[r, c]:
                lab = grid_map.labels[(r, c)]
                char, style = ("R", "bold cyan") if lab.room else ("S", "bold blue")
            text.append(char, style=style)
        text.append("\n")
    return text


@map_app.command("show")
def show(path: Annotated[str, typer.Argument(
        help="A signnav-map/1 file or a nav2 map.yaml.")]) -> None:
    """Draw a map in the terminal, then list its labels."""
    _, grid_map = resolve_map(path)
    console = Console()
    console.print(f"[bold]{safe_markup(grid_map.name)}[/] "
                  f"({grid_map.shape[0]} x {grid_map.shape[1]})")
    console.print(draw(grid_map), end="")
    for (r, c), lab in grid_map.labels.items():
        parts = [f"room {lab.room}" if lab.room else "", f"sign {lab.sign!r}" if lab.sign else ""]
        console.print(f"  [{r}, {c}] " + safe_text("; ".join(p for p in parts if p)),
                      markup=False, highlight=False)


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
    pixel: Annotated[float, typer.Option(
        "--pixel", help="Metres a pixel of an image plan (nav2 maps give their own).")] = 0.05,
) -> None:
    """Place rooms, doors, numbers, signs and episodes on the walls of a floor plan."""
    from pathlib import Path

    from signnav.buildings.annotate import NUMBERINGS, AnnotateOptions, annotate_file
    from signnav.errors import ConfigError
    from signnav.world.episodes import save_episodes
    from signnav.world.mapfile import save_map

    if numbering not in NUMBERINGS:
        raise ConfigError(f"--numbering must be one of {', '.join(NUMBERINGS)}, "
                          f"got {numbering!r}")
    options = AnnotateOptions(numbering=numbering, seed=seed,
                              episodes=episodes, start=start, prefix=prefix,
                              min_fraction=min_fraction)
    target = Path(out)
    if target.suffix not in (".yaml", ".yml"):
        raise ConfigError(f"--out must be a .yaml file, got {out!r}")
    building = annotate_file(plan, options, name=target.name.removesuffix(target.suffix),
                             pixel_m=pixel)
    target.parent.mkdir(parents=True, exist_ok=True)
    save_map(building.map, target)
    ep_path = target.with_name(target.name.removesuffix(target.suffix) + ".episodes.yaml")
    save_episodes(building.episodes, ep_path)
    rows, cols = building.map.shape
    Console(stderr=True, soft_wrap=True).print(
        f"wrote {safe_text(target)} ({rows} x {cols}, {count(len(building.map.rooms), 'room')}, "
        f"{count(len(building.map.signs), 'sign')}) and {safe_text(ep_path)} "
        f"({count(len(building.episodes), 'episode')})", markup=False, highlight=False)
