"""Small helpers shared by command modules: argument parsing and map resolution."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any

from signnav.errors import ConfigError, MapFormatError
from signnav.registry import parse_value
from signnav.world.cells import Cell
from signnav.world.grid import GridMap
from signnav.world.mapfile import load_map

__all__ = ["emit_json", "parse_cell", "reasoner_options", "resolve_map", "writable_path"]


def parse_cell(text: str, what: str = "--start") -> Cell:
    """``"R,C"`` as a cell; a one-line error otherwise."""
    parts = text.replace(" ", "").split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        return (int(parts[0]), int(parts[1]))
    except ValueError:
        raise ConfigError(f"{what} must be ROW,COL (e.g. 3,4), got {text!r}") from None


def resolve_map(map_path: str | None, env: str | None) -> tuple[str, GridMap]:
    """The map named by ``--map FILE`` or ``--env NAME`` (exactly one of them)."""
    if (map_path is None) == (env is None):
        raise ConfigError("give exactly one of --map FILE or --env NAME")
    if env is not None:
        from signnav.buildings.catalog import load_env

        return env, load_env(env)
    assert map_path is not None
    if not Path(map_path).exists():
        try:
            from signnav.buildings.catalog import resolve_map as resolve_builtin
        except ImportError:
            raise MapFormatError(f"{map_path}: no such map file") from None
        return resolve_builtin(map_path)
    grid_map = load_map(map_path)
    return grid_map.name, grid_map


def emit_json(obj: Any) -> None:
    """One JSON document on stdout."""
    sys.stdout.write(json.dumps(obj, ensure_ascii=False) + "\n")


def reasoner_options(
    base_url: str | None, model: str | None, api_key: str | None, no_cache: bool,
    llm_options: list[str] | None,
) -> dict[str, Any]:
    """Backend keyword options from the common flags (KEY=VALUE for the rest)."""
    opts: dict[str, Any] = {}
    for item in llm_options or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ConfigError(f"--llm-option must be KEY=VALUE, got {item!r}")
        opts[key.strip().replace("-", "_")] = parse_value(value.strip())
    if base_url:
        opts["base_url"] = base_url
    if model:
        opts["model"] = model
    if api_key:
        opts["api_key"] = api_key
    if no_cache:
        opts["cache"] = False
    return opts


def writable_path(text: str, what: str) -> Path:
    """``text`` as a file path that can be written (checked before any work is done)."""
    path = Path(text)
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise ConfigError(f"{what} {text}: is a folder; give a file name")
    if not parent.is_dir():
        raise ConfigError(f"{what} {text}: no folder {str(parent)!r} to write into")
    if not os.access(parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise ConfigError(f"{what} {text}: not writable (permission denied)")
    return path
