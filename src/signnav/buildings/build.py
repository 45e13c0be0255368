"""Rebuilding the shipped environments from their recipes."""

from __future__ import annotations

from pathlib import Path

from signnav.buildings.catalog import ENV_NAMES, data_dir
from signnav.buildings.generate import Building, generate
from signnav.buildings.recipe import load_recipe
from signnav.world.episodes import save_episodes
from signnav.world.mapfile import save_map

__all__ = ["build_env", "rebuild_all", "recipe_path"]


def recipe_path(name: str, root: Path | None = None) -> Path:
    return (root or data_dir()) / "recipes" / f"{name}.yaml"


def build_env(name: str, root: Path | None = None) -> Building:
    """Generate the built-in environment ``name`` from its recorded recipe (no writing)."""
    return generate(load_recipe(recipe_path(name, root)))


def rebuild_all(out: Path | None = None, names: tuple[str, ...] = ENV_NAMES) -> list[Path]:
    """Regenerate and write the map and episodes files of ``names`` into ``out``."""
    out = out or data_dir()
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name in names:
        b = build_env(name)
        save_map(b.map, out / f"{name}.map.yaml")
        save_episodes(b.episodes, out / f"{name}.episodes.yaml")
        written += [out / f"{name}.map.yaml", out / f"{name}.episodes.yaml"]
    return written
