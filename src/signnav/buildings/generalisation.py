"""The generalisation suite: buildings of families unlike the seven, split once into
``tune`` and ``test`` halves.

``signnav/data/generalisation/suite.yaml`` (``signnav-suite/1``) lists every building
with its family and split; that file is the split, fixed before any tuning. Each
building is built from a recorded file in ``recipes/``: a generator recipe
(``signnav-recipe/1``), or an annotation of an imported floor plan in ``plans/``
(``signnav-annotate/1``, see :mod:`signnav.buildings.annotate`). The built maps and
episodes are shipped beside them (``<name>.map.yaml``, ``<name>.episodes.yaml``, family
and split in the map's meta); ``python -m signnav.buildings.generalisation`` rebuilds
them and the tests check a rebuild is identical.
"""

from __future__ import annotations

import dataclasses
import sys
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field

from signnav.buildings.annotate import AnnotateOptions, Numbering, annotate_file
from signnav.buildings.generate import Building, generate
from signnav.buildings.multifloor import FORMAT as MULTIFLOOR
from signnav.buildings.multifloor import (
    MultiFloorBuilding,
    generate_multifloor,
    loads_multifloor_recipe,
)
from signnav.buildings.recipe import loads_recipe
from signnav.errors import ConfigError
from signnav.text.signs import SignStyle
from signnav.world.episodes import save_episodes
from signnav.world.files import read_text
from signnav.world.mapfile import save_building
from signnav.world.yamlio import YamlDoc, yaml_problem

__all__ = ["SPLITS", "SuiteEntry", "build_entry", "entries", "rebuild", "suite_dir"]

Split = Literal["tune", "test"]
SPLITS: tuple[Split, ...] = ("tune", "test")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SuiteEntry(_Strict):
    """One building of the suite."""

    name: str
    family: str
    split: Split


class _Suite(_Strict):
    format: Literal["signnav-suite/1"]
    name: str
    buildings: list[SuiteEntry]


class _SignsSpec(_Strict):
    density: float = Field(default=1.0, ge=0.0, le=1.0)
    style: SignStyle = "words"


class AnnotateSpec(_Strict):
    """A recorded annotation of an imported plan (``signnav-annotate/1``)."""

    format: Literal["signnav-annotate/1"]
    name: str
    title: str
    plan: str  # relative to the suite folder
    pixel: float = 0.05
    numbering: Numbering = "odd-even"
    start: int = 101
    prefix: str = ""
    seed: int
    episodes: int = 5
    signs: _SignsSpec = _SignsSpec()
    view: int = 31
    horizon: int | None = None  # None: 2 a reachable floor cell, >= 2000


def suite_dir() -> Path:
    return Path(str(resources.files("signnav") / "data" / "generalisation"))


def _read(path: Path) -> YamlDoc:
    try:
        return YamlDoc(read_text(path, "suite file", ConfigError), str(path))
    except yaml.YAMLError as exc:
        raise ConfigError(yaml_problem(exc, path)) from None


@cache
def entries(root: Path | None = None) -> tuple[SuiteEntry, ...]:
    """The suite's buildings, in the order of ``suite.yaml``."""
    path = (root or suite_dir()) / "suite.yaml"
    doc = _read(path)
    return tuple(doc.validate(_Suite, ConfigError).buildings)


def build_entry(entry: SuiteEntry, root: Path | None = None) -> Building | MultiFloorBuilding:
    """Build ``entry`` from its recorded recipe or annotation (no writing); ``root`` is
    the suite's folder (default the generalisation suite's). A ``signnav-multifloor/1``
    recipe builds a building of floors (:mod:`signnav.buildings.multifloor`)."""
    base = root or suite_dir()
    path = base / "recipes" / f"{entry.name}.yaml"
    doc = _read(path)
    fmt = doc.data.get("format") if isinstance(doc.data, dict) else None
    if fmt == "signnav-annotate/1":
        spec = doc.validate(AnnotateSpec, ConfigError)
        options = AnnotateOptions(numbering=spec.numbering, start=spec.start,
                                  prefix=spec.prefix, seed=spec.seed, episodes=spec.episodes,
                                  sign_density=spec.signs.density, sign_style=spec.signs.style,
                                  view=spec.view, horizon=spec.horizon)
        building = annotate_file(base / spec.plan, options, name=spec.name, pixel_m=spec.pixel)
        title = spec.title
    elif fmt == MULTIFLOOR:
        floors = generate_multifloor(
            loads_multifloor_recipe(read_text(path, "recipe", ConfigError), source=str(path)))
        meta = {**floors.map.meta, "suite": _suite_name(base), "family": entry.family,
                "split": entry.split}
        return dataclasses.replace(floors, map=dataclasses.replace(floors.map, meta=meta))
    else:
        recipe = loads_recipe(read_text(path, "recipe", ConfigError), source=str(path))
        building = generate(recipe)
        title = recipe.title
    meta = {**building.map.meta, "title": title, "suite": _suite_name(base),
            "family": entry.family, "split": entry.split}
    grid_map = dataclasses.replace(building.map, meta=meta)
    return dataclasses.replace(building, map=grid_map)


def _suite_name(root: Path) -> str:
    doc = _read(root / "suite.yaml")
    return doc.validate(_Suite, ConfigError).name


def rebuild(names: tuple[str, ...] = (), out: Path | None = None, root: Path | None = None
            ) -> list[Path]:
    """Rebuild the named buildings (default: all) of the suite in ``root`` (default the
    generalisation suite) into ``out`` (default: the suite folder)."""
    root = root or suite_dir()
    out = out or root
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for entry in entries(root):
        if names and entry.name not in names:
            continue
        b = build_entry(entry, root)
        save_building(b.map, out / f"{entry.name}.map.yaml")
        save_episodes(b.episodes, out / f"{entry.name}.episodes.yaml")
        written += [out / f"{entry.name}.map.yaml", out / f"{entry.name}.episodes.yaml"]
    return written


if __name__ == "__main__":
    for p in rebuild(tuple(sys.argv[1:])):
        print(p)
