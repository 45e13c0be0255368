"""How often the floor of a goal is read right from its id, the ids seen, and signs.

Run from the repository root::

    .venv/bin/python benchmarks/floor_reading.py                  # score the corpora
    .venv/bin/python benchmarks/floor_reading.py --rebuild        # redraw the suite corpus

Two corpora in ``tests/data/floors/`` (format ``signnav-floors/1``), each case what an
agent knows when it asks which floor a goal is on (the floors of the building; some room
ids seen on the floors it has visited; the signs it has read there) and the floor the goal
is truly on:

* ``suite.yaml``, drawn from the buildings of the multi-floor suite
  (``signnav bench --suite multifloor``) by ``--rebuild``: for each building, ``ids``
  cases (the agent has seen a handful of room ids on the floor it starts on, no sign;
  the goal is any room of the building), ``bare`` cases (it has read nothing yet: the
  goal's id alone) and ``signs`` cases (it has read only the lift-side directory board);
* ``handmade.yaml``: buildings written by hand, among them a two-floor university
  numbered by building, block and floor (``1A-101`` ... ``1D-208``, suites
  ``1D-103.A`` ... ``1D-103.E``) and the forms of the issue (4205, 1A-203, B2-14, 2.14,
  "Floor 2", "Level 2", "2F", "upstairs").

A case is read right when :func:`signnav.reasoning.floors.read_floor` puts its most
probable level on the goal's floor (:mod:`signnav.reasoning.floor_score`). The target is
at least 98 % on each corpus.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from signnav.reasoning.floor_score import load_floor_corpus, read_right, score_floors

CORPORA = Path(__file__).resolve().parent.parent / "tests" / "data" / "floors"
#: Room ids an agent has seen on its start floor in an ``ids`` case.
SEEN = 6


def rebuild_suite(per_building: int = 24, seed: int = 2424) -> list[dict[str, Any]]:
    """The suite corpus: ``ids`` and ``signs`` cases from each multi-floor building."""
    from signnav.buildings.multifloor import multifloor_dir, multifloor_entries
    from signnav.world.levels import MultiLevelMap
    from signnav.world.mapfile import load_building

    rng = np.random.default_rng(seed)
    cases: list[dict[str, Any]] = []
    for entry in multifloor_entries():
        b = load_building(multifloor_dir() / f"{entry.name}.map.yaml")
        assert isinstance(b, MultiLevelMap)
        floors = list(b.floors)
        rooms = {lv.floor: sorted(lv.map.rooms) for lv in b.levels}
        boards = {lv.floor: [t for t in lv.map.signs.values()
                             if sum(f"{w} " in t for w in ("Floor", "Level")) and ":" in t]
                  for lv in b.levels}
        every = [(f, r) for f in floors for r in rooms[f]]
        for k in rng.choice(len(every), size=min(per_building, len(every)), replace=False):
            floor, goal = every[int(k)]
            at = floors[int(rng.integers(len(floors)))]
            seen = [str(r) for r in rng.choice(rooms[at], size=min(SEEN, len(rooms[at])),
                                               replace=False)]
            cases.append({"building": entry.name, "kind": "ids", "floors": floors, "at": at,
                          "seen": {at: seen}, "goal": goal, "floor": floor})
        for k in rng.choice(len(every), size=min(per_building // 2, len(every)),
                            replace=False):
            floor, goal = every[int(k)]
            at = floors[int(rng.integers(len(floors)))]
            cases.append({"building": entry.name, "kind": "bare", "floors": floors, "at": at,
                          "goal": goal, "floor": floor})
        signed = [f for f in floors if boards[f]]
        if not signed:
            continue
        for k in rng.choice(len(every), size=min(per_building // 2, len(every)),
                            replace=False):
            floor, goal = every[int(k)]
            at = signed[int(rng.integers(len(signed)))]
            cases.append({"building": entry.name, "kind": "signs", "floors": floors, "at": at,
                          "signs": {at: boards[at][:1]}, "goal": goal, "floor": floor})
    return cases


def _dump(cases: list[dict[str, Any]], path: Path, title: str) -> None:
    lines = [f"# {title}", "# Written by benchmarks/floor_reading.py --rebuild; do not edit.",
             "format: signnav-floors/1", "cases:"]
    for case in cases:
        lines.append("  - " + yaml.safe_dump(case, default_flow_style=True, width=10_000,
                                             sort_keys=False).strip())
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rebuild", action="store_true",
                    help="Redraw tests/data/floors/suite.yaml from the suite's buildings.")
    ap.add_argument("--show-misses", action="store_true", help="List the cases read wrong.")
    args = ap.parse_args(argv)
    if args.rebuild:
        _dump(rebuild_suite(), CORPORA / "suite.yaml",
              "The floor of goals in the multi-floor suite's buildings: ids and directories.")
    print(f"{'corpus':10} {'kind':6} {'right':>6} {'cases':>6} {'share':>7}")
    for name in ("suite", "handmade"):
        cases = load_floor_corpus(CORPORA / f"{name}.yaml")
        for kind, (hit, total) in sorted(score_floors(cases).items()):
            print(f"{name:10} {kind:6} {hit:6d} {total:6d} {hit / total:7.1%}")
        if args.show_misses:
            for case in cases:
                if not read_right(case):
                    print("  miss:", case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
