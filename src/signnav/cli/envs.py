"""``signnav envs``: the built-in environments."""

from __future__ import annotations

from typing import Annotated

import typer
from rich import box
from rich.console import Console
from rich.table import Table

from signnav.buildings.catalog import list_envs
from signnav.cli.app import app
from signnav.cli.common import emit_json


@app.command("envs")
def envs(
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON list.")] = False,
) -> None:
    """List the built-in environments (the paper's seven buildings)."""
    infos = list_envs()
    if as_json:
        emit_json([i.to_dict() for i in infos])
        return
    table = Table(box=box.SIMPLE_HEAD)
    table.add_column("name", no_wrap=True)
    for col in ("group", "rows", "cols", "rooms", "signs", "view", "horizon"):
        table.add_column(col, no_wrap=True, justify="left" if col == "group" else "right")
    for i in infos:
        table.add_row(i.name, i.group, str(i.rows), str(i.cols), str(i.rooms), str(i.signs),
                      str(i.view), str(i.horizon))
    Console().print(table)
