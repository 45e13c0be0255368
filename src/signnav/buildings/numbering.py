"""Room numbering schemes: the conventions real buildings follow (and break).

A :class:`NumberingBlock` names the rooms of some wings, walked in plan order, so numbers
increase along each corridor and continue round corners into the next wing:

* ``sequential``: 1, 2, 3, ... whatever the side;
* ``odd-even``: odd numbers on the walker's left, even on the right, still increasing;
* ``suite``: one base number with letter suffixes, 600A, 600B, 600C, ...

Every id gets the block's ``prefix`` (a floor or building number, "6-" or "45-").
``anomalies`` put a given id at a given position of the block's order (the paper's
office has room 617 among 600A-600C); sequential counters elsewhere skip those ids.
"""

from __future__ import annotations

import string
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

from signnav.buildings.floor import RoomSlot
from signnav.buildings.layouts import Plan
from signnav.errors import ConfigError
from signnav.world.cells import Cell

__all__ = ["Anomaly", "NumberingBlock", "Scheme", "number_rooms"]

Scheme = Literal["sequential", "odd-even", "suite"]


@dataclass(frozen=True, slots=True, kw_only=True)
class Anomaly:
    """Room ``index`` (0-based, in walking order) of a block is named ``id`` instead."""

    index: int
    id: str


@dataclass(frozen=True, slots=True, kw_only=True)
class NumberingBlock:
    wings: tuple[str, ...]
    scheme: Scheme
    start: int
    prefix: str = ""
    anomalies: tuple[Anomaly, ...] = field(default=())


def _bare(room_id: str) -> str:
    return room_id.rsplit("-", 1)[-1]


def number_rooms(plan: Plan, slots: Sequence[RoomSlot], blocks: Sequence[NumberingBlock]
                 ) -> dict[Cell, str]:
    """Room id of each door, by the numbering blocks. Rooms of wings no block names stay
    unnamed (and are not part of the map's room set)."""
    reserved = {_bare(a.id) for b in blocks for a in b.anomalies}
    seen_wings: set[str] = set()
    ids: dict[Cell, str] = {}
    for block in blocks:
        dup = seen_wings & set(block.wings)
        if dup:
            raise ConfigError(f"wing(s) {sorted(dup)} are numbered by two blocks")
        seen_wings |= set(block.wings)
        order = [s for w in block.wings for s in sorted(
            (s for s in slots if plan.segments[s.segment].wing == w),
            key=lambda s: (s.segment, s.order, s.side))]
        anomalies = {a.index: a.id for a in block.anomalies}
        counter = block.start - 1
        letters = iter(string.ascii_uppercase)
        for i, slot in enumerate(order):
            if i in anomalies:
                ids[slot.door] = anomalies[i]
                continue
            if block.scheme == "suite":
                try:
                    ids[slot.door] = f"{block.prefix}{block.start}{next(letters)}"
                except StopIteration:
                    raise ConfigError(f"suite {block.start} has more than 26 rooms") from None
                continue
            while True:
                counter += 1
                if block.scheme == "odd-even":
                    want = 1 if slot.side == "left" else 0
                    if counter % 2 != want:
                        counter += 1
                if str(counter) not in reserved:
                    break
            ids[slot.door] = f"{block.prefix}{counter}"
    taken: dict[str, Cell] = {}
    for cell, rid in ids.items():
        if rid in taken:
            raise ConfigError(f"room id {rid!r} is given twice (doors {taken[rid]} and {cell}); "
                              "change the numbering blocks' starts")
        taken[rid] = cell
    return ids
