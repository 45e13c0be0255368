"""``signnav map check`` and ``signnav map show``."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.console import Console
from rich.text import Text

from signnav.buildings.catalog import resolve_map
from signnav.cli.app import map_app
from signnav.cli.common import emit_json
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
    Console().print(f"[green]ok[/] {path}: {info['name']!r}, {info['rows']} x {info['cols']}, "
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
    console.print(f"[bold]{grid_map.name}[/] ({grid_map.shape[0]} x {grid_map.shape[1]})")
    console.print(draw(grid_map), end="")
    for (r, c), lab in grid_map.labels.items():
        parts = [f"room {lab.room}" if lab.room else "", f"sign {lab.sign!r}" if lab.sign else ""]
        console.print(f"  [{r}, {c}] " + "; ".join(p for p in parts if p))
