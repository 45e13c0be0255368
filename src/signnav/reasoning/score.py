"""Score a reasoner on a reasoning test set: hand-made partial views with the true region.

A test set is a folder of ``signnav-map/1`` files whose ``meta.cases`` list the views::

    meta:
      cases:
        - {"id": "a", "at": [2, 3], "goal": "109", "view": 7, "answer": "right",
           "category": "pattern", "walked": [[2, 1], [2, 3]], "note": "..."}

``category`` is ``sign`` (a sign in view decides), ``pattern`` (the numbering seen
decides) or ``ambiguous`` (nothing seen decides; scored but reported apart). ``goal``
may be a room id or a command. Run ``python -m signnav.reasoning.score DIR`` or
``signnav reasoning score DIR``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError, ReasonerError, SignnavError
from signnav.reasoning.base import Reasoner, Region
from signnav.reasoning.views import reveal, walk
from signnav.safe_text import safe_text
from signnav.text.goals import extract_goal
from signnav.world.files import MAX_CELLS, list_files
from signnav.world.mapfile import load_map

__all__ = ["Case", "CaseResult", "ScoreReport", "load_cases", "main", "score"]

Category = Literal["sign", "pattern", "ambiguous"]
#: The most cases a test set may hold, and the most cells all their views may cover
#: together (each case is a partial view of its whole map, held until it is scored).
MAX_CASES = 10_000
MAX_CASE_CELLS = MAX_CELLS


class _CaseModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    id: str
    at: list[int] = Field(min_length=2, max_length=2)
    goal: str
    view: int = 5
    answer: Region
    category: Category
    walked: list[Annotated[list[int], Field(min_length=2, max_length=2)]] = []
    note: str = ""


@dataclass(frozen=True, slots=True)
class Case:
    """One partial view with its true answer."""

    name: str  # "<file stem>/<id>"
    snapshot: Snapshot
    goal: str  # the room id
    answer: Region
    category: Category
    note: str


@dataclass(frozen=True, slots=True)
class CaseResult:
    case: str
    category: Category
    answer: Region
    predicted: Region | None  # None: the backend failed
    reasoning: str


@dataclass(frozen=True, slots=True)
class ScoreReport:
    results: tuple[CaseResult, ...]

    def accuracy(self, categories: Sequence[Category]) -> tuple[int, int]:
        chosen = [r for r in self.results if r.category in categories]
        return sum(r.predicted == r.answer for r in chosen), len(chosen)

    def summary(self) -> dict[str, object]:
        out: dict[str, object] = {}
        cats: tuple[Category, ...] = ("sign", "pattern", "ambiguous")
        for cat in cats:
            ok, n = self.accuracy([cat])
            out[cat] = {"correct": ok, "cases": n}
        ok, n = self.accuracy(["sign", "pattern"])
        out["determined"] = {"correct": ok, "cases": n, "accuracy": ok / n if n else 0.0}
        return out


def load_cases(folder: str | Path) -> list[Case]:
    """Every case of every ``*.yaml`` map in ``folder`` (sorted by file name), or of the
    one map file ``folder`` names.

    The folder is listed by :func:`~signnav.world.files.list_files` (regular files only,
    a bounded number of entries, no subfolder entered); a case whose cells lie off its
    map, or that is not a free cell, is a one-line :class:`ConfigError`.
    """
    root = Path(folder)
    if root.is_dir():
        files = list_files(root, (".yaml",), "reasoning cases", ConfigError)
    elif os.path.lexists(root):  # a file (its reader says if it is none)
        files = [root]
    else:
        raise ConfigError(f"{root}: no such folder or file of reasoning cases")
    if not files:
        raise ConfigError(f"{root}: no *.yaml reasoning cases found")
    cases: list[Case] = []
    cells = 0
    for path in files:
        grid_map = load_map(path)
        raw = grid_map.meta.get("cases")
        if not isinstance(raw, list) or not raw:
            raise ConfigError(f"{path}: meta.cases must list the views to score")
        for i, item in enumerate(raw):
            where = f"{path}: meta.cases[{i}]"
            try:
                c = _CaseModel.model_validate(item)
            except ValidationError as exc:
                err = exc.errors()[0]
                loc = ".".join(str(x) for x in err["loc"])
                raise ConfigError(f"{where}.{loc}: {err['msg']}") from None
            cells += grid_map.kinds.size
            if len(cases) == MAX_CASES or cells > MAX_CASE_CELLS:
                raise ConfigError(f"{where}: a test set holds at most {MAX_CASES} cases "
                                  f"and views of {MAX_CASE_CELLS:,} cells in all; split it")
            at = (c.at[0], c.at[1])
            waypoints = [(w[0], w[1]) for w in c.walked]
            for what, cell in [("at", at), *(("walked", w) for w in waypoints)]:
                if not grid_map.in_bounds(cell):
                    raise ConfigError(f"{where}.{what}: cell {list(cell)} is outside the "
                                      f"{grid_map.shape[0]} x {grid_map.shape[1]} map")
            try:
                walked = walk(waypoints) if waypoints else []
                snapshot = reveal(grid_map, at, view=c.view, walked=walked)
            except ConfigError as exc:
                raise ConfigError(f"{where}: {exc}") from None
            cases.append(Case(name=f"{path.stem}/{c.id}", snapshot=snapshot,
                              goal=extract_goal(c.goal) if " " in c.goal else c.goal,
                              answer=c.answer, category=c.category, note=c.note))
    return cases


def score(reasoner: Reasoner, cases: Sequence[Case]) -> ScoreReport:
    """Ask ``reasoner`` every case; a backend failure counts as a wrong answer."""
    results = []
    for case in cases:
        try:
            pred = reasoner.predict_region(case.snapshot, case.goal)
            predicted: Region | None = pred.region
            why = pred.reasoning
        except ReasonerError as exc:
            predicted, why = None, f"backend failed: {exc}"
        results.append(CaseResult(case.name, case.category, case.answer, predicted, why))
    return ScoreReport(tuple(results))


def format_report(report: ScoreReport, *, verbose: bool = False) -> str:
    lines = []
    for r in report.results:
        if verbose or (r.predicted != r.answer and r.category != "ambiguous"):
            mark = "ok  " if r.predicted == r.answer else "MISS"
            # A case's name and a model's reasoning are shown, never obeyed by the terminal.
            lines.append(f"{mark} {safe_text(r.case):<28} {r.category:<9} want {r.answer:<5} "
                         f"got {r.predicted or 'error':<5}  {safe_text(r.reasoning)}")
    s = report.summary()
    for cat in ("sign", "pattern", "ambiguous"):
        d = s[cat]
        assert isinstance(d, dict)
        lines.append(f"{cat:<10} {d['correct']}/{d['cases']}")
    det = s["determined"]
    assert isinstance(det, dict)
    lines.append(f"determined {det['correct']}/{det['cases']} = {100 * det['accuracy']:.1f}%")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``python -m signnav.reasoning.score DIR [--llm NAME] [--json] [-v]``."""
    from signnav.reasoning.base import make_reasoner

    parser = argparse.ArgumentParser(prog="python -m signnav.reasoning.score",
                                     description="Score a reasoner on a reasoning test set.")
    parser.add_argument("folder")
    parser.add_argument("--llm", default="rules")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("-v", "--verbose", action="store_true")
    args = parser.parse_args(argv)
    try:
        report = score(make_reasoner(args.llm), load_cases(args.folder))
    except SignnavError as exc:
        print(f"signnav: error: {safe_text(exc)}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps({"summary": report.summary(),
                          "results": [r.__dict__ if hasattr(r, "__dict__") else
                                      {k: getattr(r, k) for k in r.__slots__}
                                      for r in report.results]}, indent=2))
    else:
        print(format_report(report, verbose=args.verbose))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
