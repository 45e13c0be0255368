"""How the rules reader weighs text read with doubt (OCR, ``--text-noise``): a reading
may be repaired with its doubt, every reading of a sign votes, and a room number its
neighbours contradict is doubted; text read without doubt is read as it is."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.agent.memory import AgentMemory, Snapshot
from signnav.reasoning.rules import RulesReasoner

SIGN = (1, 10)


def _corridor(items: list[dict[str, object]], *, rows: int = 3, cols: int = 21) -> Snapshot:
    """A seen corridor (row 1) and what was read in it: label items as an observation
    gives them (``confidence`` for text read with doubt)."""
    kinds = np.zeros((rows, cols), dtype=np.int8)
    kinds[0, :] = kinds[-1, :] = 1
    memory = AgentMemory(kinds.shape)
    memory.reveal(np.ones(kinds.shape, dtype=bool), kinds.copy(), kinds, {})
    for item in items:
        cell = item.pop("cell")
        memory.update({"occupancy": kinds, "kinds": kinds, "position": np.array(SIGN),
                       "labels": ({"cell": np.array(cell), "room": "", "sign": "",
                                   **item},)})
    return memory.snapshot()


def _sign_ways(snapshot: Snapshot, goal: str) -> list[tuple[str, float]]:
    signs = RulesReasoner().predict_region(snapshot, goal).signs
    return [(w.heading, round(w.weight, 6)) for s in signs for w in s.readings] + \
        [(s.direction, 1.0) for s in signs if s.sure]


def test_a_reading_with_doubt_is_repaired_with_its_doubt_and_a_sure_one_is_not() -> None:
    text = "Rooms 1-6 left. Rooms 915 right."
    # read with doubt: "915" among rooms 1-6 may be 9-15 that lost its dash: half of it
    doubted = _corridor([{"cell": SIGN, "sign": text, "confidence": 0.9}])
    assert _sign_ways(doubted, "10") == [("right", pytest.approx(0.45))]
    # the same text on a sign read for sure names room 915, not room 10
    assert _sign_ways(_corridor([{"cell": SIGN, "sign": text}]), "10") == []


def test_every_reading_of_a_sign_the_agent_lingers_by_votes() -> None:
    # the first of twelve views read the goal's clause; eleven later ones lost it
    views = [{"cell": SIGN, "sign": "Rooms 601-615 to the left", "confidence": 0.9}] + [
        {"cell": SIGN, "sign": f"Rooms 6{i:02d}-615 to the lef{'t' * i}", "confidence": 0.9}
        for i in range(8, 19)]
    assert _sign_ways(_corridor(views), "604") == [("left", pytest.approx(0.9))]


def test_a_room_number_its_neighbours_contradict_is_doubted() -> None:
    # 800A ... 800D along the corridor; one reading of the next door lost its suite
    # and doubled a digit: 45-8006 would be another hundred, "the goal is not here"
    rooms = [{"cell": (0, 2 + 3 * i), "room": f"45-800{s}"} for i, s in enumerate("ABCD")]
    misread = {"cell": (2, 8), "room": "45-8006"}

    def elsewhere(confidence: float | None) -> list[tuple[int, int]]:
        extra = {} if confidence is None else {"confidence": confidence}
        snap = _corridor([dict(r) for r in rooms] + [{**misread, **extra}])
        return list(RulesReasoner().predict_region(snap, "45-800K").elsewhere)

    assert (2, 8) not in elsewhere(0.9)  # read with doubt: doubted
    assert (2, 8) in elsewhere(None)  # read for sure: another hundred, as written
