"""``signnav methods``, ``signnav backends``, ``signnav sensors``: what is registered, one
line each with its options (from the options dataclasses), or ``--json``."""

from __future__ import annotations

from typing import Annotated, Any

import typer
from rich.console import Console

from signnav.cli.app import app
from signnav.cli.common import emit_json
from signnav.options import REQUIRED, describe_options
from signnav.registry import Entry, Registry, format_value
from signnav.safe_text import safe_markup

__all__ = ["plugin_lines"]


def _entries(registry: Registry[Any]) -> list[dict[str, Any]]:
    rows = []
    for entry in registry.entries():
        options = describe_options(entry.config) if entry.config is not None else []
        rows.append({"name": entry.name, "summary": entry.summary,
                     "needs": sorted(entry.needs),
                     "options": [{"name": o.name, "default": o.default, "takes": o.takes,
                                  "doc": o.doc} for o in options]})
    return rows


def _line(entry: Entry[Any]) -> str:
    options = describe_options(entry.config) if entry.config is not None else []
    shown = ", ".join(o.name + (" " if o.default is REQUIRED else
                                f"={format_value(o.default)} ") + f"({o.takes})"
                      for o in options)
    needs = " (asks a reasoner)" if "reasoner" in entry.needs else ""
    return f"{entry.name}: {entry.summary}{needs}" + (f"; options: {shown}" if shown else
                                                        "; no options")


def plugin_lines(registry: Registry[Any]) -> list[str]:
    """One line per plug-in of ``registry``: its name, what it is, its options."""
    return [_line(e) for e in registry.entries()]


def _show(registry: Registry[Any], as_json: bool) -> None:
    if as_json:
        emit_json(_entries(registry))
        return
    console = Console(soft_wrap=True)
    for line in plugin_lines(registry):
        console.print(safe_markup(line))


JSON = Annotated[bool, typer.Option("--json", help="Print a JSON list.")]


@app.command("methods")
def methods(as_json: JSON = False) -> None:
    """List the navigation methods and their options (--method NAME:KEY=VALUE...)."""
    from signnav.policies import POLICIES

    _show(POLICIES, as_json)


@app.command("backends")
def backends(as_json: JSON = False) -> None:
    """List the reasoning backends and their options (--llm NAME, --llm-option KEY=VALUE)."""
    from signnav.reasoning import REASONERS

    _show(REASONERS, as_json)


@app.command("sensors")
def sensors(as_json: JSON = False) -> None:
    """List the sensor models and their options (--sensor NAME:KEY=VALUE...)."""
    from signnav.world.observation import SENSORS

    _show(SENSORS, as_json)


@app.command("perceptions")
def perceptions(as_json: JSON = False) -> None:
    """List what the agent may make of its camera frames (--perception NAME:KEY=VALUE...)."""
    from signnav.perception import PERCEPTIONS

    _show(PERCEPTIONS, as_json)
