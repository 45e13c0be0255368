"""``signnav map render``: a PNG of a map in the paper's Fig. 2 style."""

from __future__ import annotations

from typing import Annotated

import typer

from signnav.buildings.catalog import resolve_map
from signnav.cli.app import map_app
from signnav.cli.common import check_picture, draw_picture, note_wrote
from signnav.visualisation.render import render_map


@map_app.command("render")
def render(
    source: Annotated[str, typer.Argument(
        help="A built-in environment name, a signnav-map/1 file or a nav2 map.yaml.")],
    out: Annotated[str, typer.Option("--out", "-o", help="The PNG to write.")] = "map.png",
    no_labels: Annotated[bool, typer.Option("--no-labels", help="Leave room ids out.")] = False,
    dpi: Annotated[int, typer.Option(help="Resolution of the PNG.", min=20, max=600)] = 100,
    rooms: Annotated[bool, typer.Option(
        "--rooms", help="Colour each room's floor behind its door.")] = False,
) -> None:
    """Render a map: walls black, free white, doors brown, signs blue, room ids as text."""
    check_picture("--out", out)
    name, grid_map = resolve_map(source)
    path = draw_picture("--out", out, lambda p: render_map(grid_map, p, labels=not no_labels,
                                                           dpi=dpi, rooms=rooms))
    note_wrote(path, f"{name}, {grid_map.shape[0]} x {grid_map.shape[1]}")
