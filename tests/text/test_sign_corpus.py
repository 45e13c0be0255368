"""Signs as real buildings write them (tests/data/signs/corpus.yaml): at least 98% read
right, and no clause that is ambiguous or unread gives a sure direction."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from signnav.text.rooms import parse_room
from signnav.text.signs import clause_for, parse_sign
from signnav.vocabulary import DIRECTIONS, Axis

CORPUS = Path(__file__).resolve().parents[1] / "data" / "signs" / "corpus.yaml"
_AXES: dict[str, Axis] = {"vertical": 0, "horizontal": 1}


def _entries() -> list[dict[str, Any]]:
    doc = yaml.safe_load(CORPUS.read_text(encoding="utf-8"))
    assert doc["format"] == "signnav-sign-corpus/1"
    entries: list[dict[str, Any]] = doc["signs"]
    return entries


def meaning(text: str) -> dict[str, float]:
    """``right`` -> {right: 1}; ``left|right`` -> half each; ``right:0.5``; ``none`` -> {}."""
    if text == "none":
        return {}
    parts = text.split("|")
    out: dict[str, float] = {}
    for part in parts:
        way, _, weight = part.partition(":")
        assert way in DIRECTIONS, text
        out[way] = float(weight) if weight else 1.0 / len(parts)
    return out


def reading(entry: dict[str, Any], goal: str) -> dict[str, float]:
    """What the reader makes of the sign for ``goal``: each way's probability."""
    axis = _AXES[entry["corridor"]] if "corridor" in entry else None
    clause = clause_for(entry["text"], parse_room(goal), entry.get("facing"), axis)
    out: dict[str, float] = {}
    for way in clause.ways if clause is not None else ():
        out[way.heading] = out.get(way.heading, 0.0) + way.weight
    return out


def same(a: dict[str, float], b: dict[str, float]) -> bool:
    return a.keys() == b.keys() and all(abs(a[k] - b[k]) < 1e-6 for k in a)


def read_right(entry: dict[str, Any]) -> bool:
    floors = sorted({f for c in parse_sign(entry["text"]) for f in c.floors})
    return floors == sorted(entry.get("floors", [])) and all(
        same(reading(entry, goal), meaning(want)) for goal, want in entry["read"].items())


def test_the_corpus_is_large_and_varied() -> None:
    entries = _entries()
    assert len(entries) >= 150
    assert len({e["text"] for e in entries}) >= 140
    kinds = [meaning(w) for e in entries for w in e["read"].values()]
    assert sum(not k for k in kinds) >= 30  # signs that say nothing about a room
    assert sum(len(k) > 1 or 0 < sum(k.values()) < 1 for k in kinds) >= 10  # ambiguous


def test_at_least_98_percent_of_the_corpus_reads_right() -> None:
    entries = _entries()
    wrong = [(e["text"], {g: reading(e, g) for g in e["read"]}) for e in entries
             if not read_right(e)]
    assert len(wrong) <= 0.02 * len(entries), wrong


def test_no_ambiguous_or_unread_clause_gives_a_sure_direction() -> None:
    for entry in _entries():
        for goal, want in entry["read"].items():
            expected = meaning(want)
            if len(expected) == 1 and sum(expected.values()) == 1.0:
                continue  # a sure reading
            got = reading(entry, goal)
            assert not (len(got) == 1 and abs(sum(got.values()) - 1.0) < 1e-6), \
                (entry["text"], goal, got)


@pytest.mark.parametrize("text", ["", " ", "\x00\x01\x02", "→" * 500, "1-" * 250,
                                  "Rooms " + "1" * 400, "A" * 500, "(" * 300 + "101 ->"])
def test_odd_text_reads_quickly_and_safely(text: str) -> None:
    clauses = parse_sign(text)
    assert all(0.0 <= sum(w.weight for w in c.ways) <= 1.0 + 1e-9 for c in clauses)
