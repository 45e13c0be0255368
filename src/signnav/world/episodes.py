"""Episodes and the ``signnav-episodes/1`` file format (YAML, or JSON lines).

YAML::

    format: signnav-episodes/1
    map: small-h-shape          # optional: the map the episodes belong to
    episodes:
      - {start: [1, 1], goal: "103", command: "Go to room 103"}

JSON lines: one episode object a line, ``{"start": [1, 1], "goal": "103", "command": "..."}``.
Optional per-episode keys: ``view``, ``horizon``, ``seed``, and ``floor`` (the floor
number the agent starts on, in a building of levels).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, StrictInt, StrictStr, ValidationError

from signnav.errors import EpisodeFormatError, require
from signnav.world.cells import Cell
from signnav.world.files import check_seed, loads_json, read_text
from signnav.world.yamlio import CellPair, YamlDoc, describe_validation_error, yaml_problem

__all__ = ["FORMAT", "Episode", "EpisodeSet", "load_episodes", "save_episodes"]

FORMAT = "signnav-episodes/1"
#: The most episodes one file may hold (the shipped files hold 10; a benchmark reads
#: every episode's fingerprint before it starts).
MAX_EPISODES = 100_000


def _whole(value: object) -> bool:
    return isinstance(value, int | np.integer) and not isinstance(value, bool)


@dataclass(frozen=True, slots=True, kw_only=True)
class Episode:
    """One navigation task: start cell (on ``floor``, in a building of levels), goal room
    id and the command text."""

    start: Cell
    goal: str
    command: str
    view: int | None = None
    horizon: int | None = None
    seed: int | None = None
    floor: int | None = None

    def __post_init__(self) -> None:
        start = self.start
        if not isinstance(start, tuple | list) or len(start) != 2 or not all(
                _whole(v) for v in start):
            raise TypeError(f"Episode(): start must be a (row, col) pair of whole numbers, "
                            f"got {start!r}")
        object.__setattr__(self, "start", (int(start[0]), int(start[1])))
        for name in ("goal", "command"):
            if not isinstance(getattr(self, name), str):
                raise TypeError(f"Episode(): {name} must be a str, got "
                                f"{type(getattr(self, name)).__name__} {getattr(self, name)!r}")
        for name in ("view", "horizon", "seed"):
            value = getattr(self, name)
            if value is not None and not _whole(value):
                raise TypeError(f"Episode(): {name} must be a whole number or None, got "
                                f"{type(value).__name__} {value!r}")

    def to_dict(self) -> dict[str, object]:
        # By hand, not dataclasses.asdict (which deep-copies): a benchmark fingerprints
        # every episode of a file, and a file may hold 100,000.
        d: dict[str, object] = {"start": list(self.start), "goal": self.goal,
                                "command": self.command}
        for key in ("view", "horizon", "seed", "floor"):
            value = getattr(self, key)
            if value is not None:
                d[key] = value
        return d


@dataclass(frozen=True, slots=True)
class EpisodeSet:
    """Episodes; ``source`` and ``lines`` (1-based, one an episode) say where each was
    read from, so that later checks can name the file and the line."""

    episodes: list[Episode] = field(default_factory=list)
    map: str | None = None
    source: str = ""
    lines: tuple[int, ...] = ()

    def where(self, i: int) -> str:
        """``file:line`` of episode ``i`` (``episode i`` when not read from a file)."""
        if self.source and i < len(self.lines):
            return f"{self.source}:{self.lines[i]}"
        return f"{self.source or '<episodes>'}: episode {i}"

    def __len__(self) -> int:
        return len(self.episodes)

    def __getitem__(self, i: int) -> Episode:
        return self.episodes[i]


class _EpisodeModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    start: CellPair
    goal: StrictStr
    command: StrictStr
    view: StrictInt | None = None
    horizon: StrictInt | None = None
    seed: StrictInt | None = None
    floor: StrictInt | None = None


class _SetModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    format: Literal["signnav-episodes/1"]
    map: StrictStr | None = None
    episodes: list[_EpisodeModel]


def _episode(m: _EpisodeModel, where: str) -> Episode:
    if m.seed is not None:
        check_seed(m.seed, f"{where}: seed", EpisodeFormatError)
    return Episode(start=(m.start[0], m.start[1]), goal=m.goal, command=m.command,
                   view=m.view, horizon=m.horizon, seed=m.seed, floor=m.floor)


def _too_many(p: Path) -> EpisodeFormatError:
    return EpisodeFormatError(f"{p}: more than {MAX_EPISODES} episodes; split the file")


def load_episodes(path: str | Path) -> EpisodeSet:
    """Load an episodes file: ``.jsonl`` as JSON lines, anything else as YAML."""
    require(path, (str, os.PathLike), "load_episodes(): path", "a file name (a str or a Path)")
    p = Path(path)
    text = read_text(p, "episodes file", EpisodeFormatError)
    if p.suffix == ".jsonl":
        episodes: list[Episode] = []
        numbers: list[int] = []
        for n, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            if len(episodes) == MAX_EPISODES:
                raise _too_many(p)
            data = loads_json(line, f"{p}:{n}: the line", EpisodeFormatError)
            try:
                one = _EpisodeModel.model_validate(data)
            except ValidationError as exc:
                _, msg = describe_validation_error(exc)
                raise EpisodeFormatError(f"{p}:{n}: {msg}") from None
            episodes.append(_episode(one, f"{p}:{n}"))
            numbers.append(n)
        return EpisodeSet(episodes, source=str(p), lines=tuple(numbers))
    try:
        doc = YamlDoc(text, str(p))
    except yaml.YAMLError as exc:
        raise EpisodeFormatError(yaml_problem(exc, p)) from None
    if not isinstance(doc.data, dict) or doc.data.get("format") != FORMAT:
        raise EpisodeFormatError(f"{p}:1: an episodes file starts with 'format: {FORMAT}'")
    if isinstance(doc.data.get("episodes"), list) and len(doc.data["episodes"]) > MAX_EPISODES:
        raise _too_many(p)
    model = doc.validate(_SetModel, EpisodeFormatError)
    lines = tuple(doc.line_of(("episodes", i)) for i in range(len(model.episodes)))
    return EpisodeSet([_episode(e, f"{p}:{line}") for e, line in zip(model.episodes, lines,
                                                                       strict=True)],
                      map=model.map, source=str(p), lines=lines)


def save_episodes(episodes: EpisodeSet, path: str | Path) -> None:
    """Write ``episodes``: JSON lines for ``.jsonl``, else YAML."""
    require(episodes, EpisodeSet, "save_episodes(): episodes", "an EpisodeSet")
    require(path, (str, os.PathLike), "save_episodes(): path", "a file name (a str or a Path)")
    p = Path(path)
    if p.suffix == ".jsonl":
        p.write_text("".join(json.dumps(e.to_dict(), ensure_ascii=False) + "\n"
                             for e in episodes.episodes), encoding="utf-8")
        return
    lines = [f"format: {FORMAT}"]
    if episodes.map is not None:
        lines.append(f"map: {json.dumps(episodes.map)}")
    lines.append("episodes:" if episodes.episodes else "episodes: []")
    for e in episodes.episodes:
        parts = []
        for k, v in e.to_dict().items():
            text = json.dumps(v, ensure_ascii=False)
            parts.append(f"{k}: {text.replace(',', ', ') if k == 'start' else text}")
        lines.append("  - {" + ", ".join(parts) + "}")
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")
