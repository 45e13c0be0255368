"""Score the reading of floors on a corpus: what an agent knew, and the goal's true floor.

A corpus (``signnav-floors/1``, YAML) lists cases::

    format: signnav-floors/1
    cases:
      - {kind: ids, floors: [1, 2], at: 1, seen: {1: [1A-101, 1B-102]}, goal: 1D-208, floor: 2}
      - {kind: signs, floors: [1, 2], at: 1, signs: {1: ["Level 2: Rooms 41-80"]},
         goal: "57", floor: 2}

``floors`` are the building's floor numbers, lowest first; ``at`` the floor the agent is
on; ``seen`` the room ids and ``signs`` the sign texts it has read on each floor; ``kind``
groups the cases in the report. A case is read right when
:func:`signnav.reasoning.floors.read_floor` puts its most probable level on ``floor``.
``benchmarks/floor_reading.py`` prints the shares of the corpora in ``tests/data/floors``.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from signnav.agent.levels import LevelSnapshot
from signnav.errors import ConfigError
from signnav.reasoning.floors import read_floor
from signnav.world.cells import Cell
from signnav.world.files import read_text
from signnav.world.grid import Label

__all__ = ["FORMAT", "case_snapshot", "load_floor_corpus", "read_right", "score_floors"]

FORMAT = "signnav-floors/1"


def case_snapshot(case: Mapping[str, Any]) -> LevelSnapshot:
    """What the agent of ``case`` knows: its floors, and the ids and signs read on each."""
    floors = tuple(int(f) for f in case["floors"])
    labels: list[dict[Cell, Label]] = [{} for _ in floors]
    for column, key in ((0, "seen"), (1, "signs")):
        for floor, texts in (case.get(key) or {}).items():
            if int(floor) not in floors:
                raise ConfigError(f"case {dict(case)!r}: floor {floor} is not in its floors")
            for j, text in enumerate(texts):
                label = Label(room=str(text)) if key == "seen" else Label(sign=str(text))
                labels[floors.index(int(floor))][(j, column)] = label
    at = int(case.get("at", floors[0]))
    return LevelSnapshot(level=floors.index(at), floors=floors, labels=tuple(labels),
                         explored=tuple(0.0 for _ in floors),
                         exhausted=tuple(False for _ in floors))


def read_right(case: Mapping[str, Any]) -> bool:
    """Whether the floor of ``case``'s goal is read right."""
    snapshot = case_snapshot(case)
    reading = read_floor(snapshot, str(case["goal"]))
    return snapshot.floors[reading.level] == int(case["floor"])


def load_floor_corpus(path: str | Path) -> list[dict[str, Any]]:
    """The cases of a ``signnav-floors/1`` file."""
    doc = yaml.safe_load(read_text(Path(path), "floor corpus", ConfigError))
    if not isinstance(doc, dict) or doc.get("format") != FORMAT \
            or not isinstance(doc.get("cases"), list):
        raise ConfigError(f"{path}: a floor corpus starts with 'format: {FORMAT}' and lists "
                          "'cases'")
    return [dict(c) for c in doc["cases"]]


def score_floors(cases: Sequence[Mapping[str, Any]]) -> dict[str, tuple[int, int]]:
    """(read right, cases) for each ``kind`` of case, and for all of them (``all``)."""
    hits: Counter[str] = Counter()
    totals: Counter[str] = Counter()
    for case in cases:
        ok = read_right(case)
        for key in (str(case.get("kind", "ids")), "all"):
            totals[key] += 1
            hits[key] += ok
    return {k: (hits[k], totals[k]) for k in totals}
