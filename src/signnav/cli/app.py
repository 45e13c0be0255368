"""The typer application objects every command module attaches to."""

from __future__ import annotations

import typer

__all__ = ["app", "map_app"]

app = typer.Typer(
    name="signnav",
    help="Semantic robot navigation that reads room numbers and signs.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
map_app = typer.Typer(help="Check, show and render map files.", no_args_is_help=True)
app.add_typer(map_app, name="map")
