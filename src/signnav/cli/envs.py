"""``signnav envs``: the built-in environments."""

from __future__ import annotations

from dataclasses import asdict
from typing import Annotated

import typer
from rich import box
from rich.console import Console
from rich.table import Table

from signnav.buildings.catalog import list_envs
from signnav.cli.app import app
from signnav.cli.common import emit_json
from signnav.safe_text import safe_markup


@app.command("envs")
def envs(
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON list.")] = False,
    suite: Annotated[str | None, typer.Option(
        "--suite", help="List a suite's buildings instead: generalisation, real or "
                        "multifloor.")] = None,
) -> None:
    """List the built-in environments (the paper's seven buildings), or a suite's."""
    if suite is not None and suite != "paper":
        _suite(suite, as_json)
        return
    infos = list_envs()
    if as_json:
        emit_json([asdict(i) for i in infos])
        return
    table = Table(box=box.SIMPLE_HEAD)
    table.add_column("name", no_wrap=True)
    for col in ("group", "rows", "cols", "rooms", "signs", "view", "horizon"):
        table.add_column(col, no_wrap=True, justify="left" if col == "group" else "right")
    for i in infos:
        table.add_row(*(safe_markup(v) for v in (i.name, i.group, i.rows, i.cols, i.rooms,
                                                 i.signs, i.view, i.horizon)))
    Console().print(table)


def _suite(suite: str, as_json: bool) -> None:
    """The buildings of a suite with their family and split (rooms and signs counted as
    for the built-in environments)."""
    from signnav.buildings.generalisation import entries
    from signnav.buildings.multifloor import multifloor_entries
    from signnav.evaluation.suite import load_spec, suite_envs

    split = {e.name: e.split for e in (*entries(), *multifloor_entries())}
    rows = []
    for spec in suite_envs(suite):  # checks the name
        m = load_spec(spec)[0]
        rows.append({"name": spec.name, "family": spec.group, "split": split.get(spec.name, ""),
                     "rows": m.shape[0], "cols": m.shape[1], "rooms": len(m.rooms),
                     "signs": len(m.signs)})
    if as_json:
        emit_json(rows)
        return
    table = Table(box=box.SIMPLE_HEAD)
    for col in ("name", "family", "split", "rows", "cols", "rooms", "signs"):
        table.add_column(col, no_wrap=True,
                         justify="left" if col in ("name", "family", "split") else "right")
    for r in rows:
        table.add_row(*(safe_markup(r[c]) for c in ("name", "family", "split", "rows", "cols",
                                            "rooms", "signs")))
    Console().print(table)
