"""Recipes: the recorded inputs a built-in building is generated from (``signnav-recipe/1``).

A recipe file names a layout and its parameters, room sizes, numbering blocks, signage,
optional scan noise, the map's episode defaults and how its episodes are drawn, and the
seed. Rebuilding a recipe gives the shipped map and episodes bit for bit.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from signnav.buildings.catalog import Group
from signnav.buildings.floor import RoomStyle
from signnav.buildings.noise import NoiseModel
from signnav.buildings.numbering import Anomaly, NumberingBlock, Scheme
from signnav.errors import ConfigError
from signnav.text.signs import SignStyle
from signnav.world.files import read_text
from signnav.world.yamlio import validate_yaml

__all__ = ["FORMAT", "Recipe", "load_recipe", "loads_recipe"]

FORMAT = "signnav-recipe/1"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class LayoutSpec(_Strict):
    kind: str
    params: dict[str, Any] = {}


class RoomStyleSpec(_Strict):
    depth: int = Field(ge=0)
    min_depth: int = Field(ge=0)
    width: tuple[int, int]

    def style(self) -> RoomStyle:
        return RoomStyle(depth=self.depth, min_depth=self.min_depth, width=self.width)


class AnomalySpec(_Strict):
    index: int = Field(ge=0)
    id: str


class BlockSpec(_Strict):
    wings: list[str]
    scheme: Scheme
    start: int
    prefix: str = ""
    anomalies: list[AnomalySpec] = []

    def block(self) -> NumberingBlock:
        return NumberingBlock(wings=tuple(self.wings), scheme=self.scheme, start=self.start,
                              prefix=self.prefix,
                              anomalies=tuple(Anomaly(index=a.index, id=a.id)
                                              for a in self.anomalies))


class SignSpec(_Strict):
    density: float = Field(ge=0.0, le=1.0)
    style: SignStyle = "words"
    lobby_header: str = "Elevators."
    # share of junction signs (at least one when > 0) that are stale: a sign from another
    # junction, wrong here for some rooms (recorded in the map's meta: misleading_signs)
    misleading: float = Field(default=0.0, ge=0.0, le=1.0)


class DefaultsSpec(_Strict):
    view: int
    horizon: int


class EpisodeSpec(_Strict):
    count: int = 10
    seed: int
    min_fraction: float = Field(default=0.25, ge=0.0, le=1.0)


class Recipe(_Strict):
    """A validated recipe."""

    format: Literal["signnav-recipe/1"]
    name: str
    title: str
    group: Group
    size: tuple[int, int]
    seed: int
    layout: LayoutSpec
    rooms: RoomStyleSpec
    numbering: list[BlockSpec]
    signs: SignSpec
    noise: NoiseModel | None = None  # validated as is: unknown keys are errors
    defaults: DefaultsSpec
    episodes: EpisodeSpec


def loads_recipe(text: str, *, source: str = "<string>") -> Recipe:
    return validate_yaml(text, Recipe, ConfigError, source)


def load_recipe(path: str | Path) -> Recipe:
    p = Path(path)
    return loads_recipe(read_text(p, "recipe", ConfigError), source=str(p))
