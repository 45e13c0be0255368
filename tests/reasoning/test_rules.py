"""The rules reasoner: signs, numbering, fallback, speed, and the reasoning test set."""

from __future__ import annotations

import numpy as np
import pytest

from signnav.agent.memory import AgentMemory, Snapshot
from signnav.errors import ConfigError
from signnav.reasoning import REASONERS, Reasoner, RulesReasoner, make_reasoner
from signnav.reasoning.base import answers_are_readings
from signnav.reasoning.score import load_cases, score
from signnav.reasoning.views import reveal
from signnav.text.goals import extract_goal
from signnav.world.cells import Action
from signnav.world.grid import GridMap, Label
from signnav.world.mapfile import load_map
from tests.helpers import REASONING_DATA as DATA


def test_rules_extracts_the_goal_as_the_text_layer_does() -> None:
    for command in ("Go to Room 621", "take me to 45\u2013621", "go to room #641L"):
        assert RulesReasoner().extract_goal(command) == extract_goal(command)


# -- the reasoning test set ------------------------------------------------------------
def test_reasoning_test_set_has_enough_hand_made_views() -> None:
    cases = load_cases(DATA)
    assert len(cases) >= 60
    cats = {c.category for c in cases}
    assert cats == {"sign", "pattern", "ambiguous"}


def test_true_answers_agree_with_the_maps() -> None:
    """Each hand-written answer points to the half-plane holding the goal's door."""
    for path in sorted(DATA.glob("*.yaml")):
        grid_map = load_map(path)
        for case in grid_map.meta["cases"]:
            goal = extract_goal(case["goal"])
            cells = grid_map.room_cells(goal)
            if not cells:
                continue
            r, c = case["at"]
            gr, gc = cells[0]
            ok = {"left": gc < c, "right": gc > c, "up": gr < r, "down": gr > r}
            assert ok[case["answer"]], f"{path.stem}/{case['id']}"
            # the goal itself is not in view: that would make the case trivial
            view = reveal(grid_map, (r, c), view=case["view"])
            assert not view.goal_cells(goal), f"{path.stem}/{case['id']} sees its goal"


def test_rules_scores_at_least_95_percent_on_determined_cases() -> None:
    report = score(RulesReasoner(), load_cases(DATA))
    ok, n = report.accuracy(["sign", "pattern"])
    assert n >= 50
    assert ok / n >= 0.95, [r for r in report.results if r.predicted != r.answer]


# -- behaviour -------------------------------------------------------------------------
def view_of(name: str, at: tuple[int, int], view: int = 5, **kw: object) -> Snapshot:
    return reveal(load_map(DATA / f"{name}.yaml"), at, view=view, **kw)  # type: ignore[arg-type]


def test_sign_prediction_fields() -> None:
    pred = RulesReasoner().predict_region(view_of("spot-45", (3, 20)), "621")
    assert pred.region == "right" and pred.evidence == "sign"
    assert pred.target is not None and pred.target[1] > 20
    assert "sign" in pred.reasoning


def test_pattern_prediction_fields() -> None:
    pred = RulesReasoner().predict_region(view_of("corridor-odd-even", (2, 3), 7), "109")
    assert pred.region == "right" and pred.evidence == "pattern"
    assert "increase to the right" in pred.pattern
    assert pred.target is not None and 14 <= pred.target[1] <= 20


def test_goal_in_view() -> None:
    snap = view_of("corridor-odd-even", (2, 3), 7)
    assert snap.labels[(4, 6)].room == "104"
    pred = RulesReasoner().predict_region(snap, "104")
    assert pred.target == (4, 6) and pred.region == "right" and "in view" in pred.reasoning


def test_fallback_points_at_the_unexplored_side() -> None:
    pred = RulesReasoner().predict_region(view_of("no-labels", (7, 3)), "1101")
    assert (pred.region, pred.evidence, pred.target) == ("right", "none", None)


def test_injection_signs_change_nothing() -> None:
    r = RulesReasoner()
    for at in [(3, 4), (3, 7), (3, 10)]:
        pred = r.predict_region(view_of("injection", at, 7), "808")
        assert pred.region == "right", pred


def test_choose_action_steps_toward_the_region() -> None:
    r = RulesReasoner()
    snap = view_of("spot-45", (15, 20))
    choice = r.choose_action(snap, "621", [])
    assert choice.action is Action.UP
    snap = view_of("corridor-odd-even", (2, 3), 7)
    assert r.choose_action(snap, "109", []).action is Action.RIGHT
    # goal in view: the first step of a path to it
    assert r.choose_action(snap, "104", []).action in (Action.RIGHT, Action.DOWN)


def test_registry_and_protocol() -> None:
    assert {"rules", "openai", "llamacpp"} <= set(REASONERS.names())
    r = make_reasoner("rules")
    assert isinstance(r, Reasoner) and r.name == "rules"
    with pytest.raises(ConfigError):
        make_reasoner("rules", temperature=0)
    with pytest.raises(Exception, match="choose one of"):
        make_reasoner("gpt5")
    r.predict_region(view_of("plaza", (7, 7)), "410")
    assert r.usage.calls == 1
    r.usage.reset()
    assert r.usage.calls == 0


def _big_memory() -> tuple[AgentMemory, GridMap]:
    """A 251 x 137 floor with corridors every 10 rows and ~600 labelled doors."""
    rows, cols = 251, 137
    kinds = np.ones((rows, cols), dtype=np.int8)
    labels: dict[tuple[int, int], Label] = {}
    for i, r in enumerate(range(5, rows - 5, 10)):
        kinds[r:r + 2, 1:cols - 1] = 0
        for j, c in enumerate(range(2, cols - 2, 5)):
            kinds[r - 1, c] = kinds[r + 2, c] = 2
            labels[(r - 1, c)] = Label(room=f"{i + 1}{2 * j + 1:02d}")
            labels[(r + 2, c)] = Label(room=f"{i + 1}{2 * j + 2:02d}")
    kinds[5:rows - 5, 1:3] = 0
    grid_map = GridMap(name="big", kinds=kinds, labels=labels)
    memory = AgentMemory(grid_map.shape)
    seen = np.zeros(grid_map.shape, dtype=bool)
    seen[:, :90] = True
    memory.reveal(seen, grid_map.occupied.astype(np.int8), grid_map.kinds, labels)
    memory.position = (125, 40)
    return memory, grid_map


def test_label_index_is_rebuilt_only_when_labels_change() -> None:
    memory, _ = _big_memory()
    r = RulesReasoner()
    r.predict_region(memory.snapshot(), "1233")
    first = r._seen
    r.predict_region(memory.snapshot(), "1233")
    assert r._seen is first
    memory.labels[(0, 0)] = Label(sign="1201-1299 ->")
    pred = r.predict_region(memory.snapshot(), "1233")
    assert r._seen is not first and pred.region == "right" and pred.evidence == "sign"


def test_choose_action_accepts_the_prompt_style() -> None:
    snap = view_of("spot-45", (15, 20))
    choice = RulesReasoner().choose_action(snap, "621", [], style="navgpt", view=5)
    assert choice.action is Action.UP


def test_the_room_numbered_nearest_the_goal_and_how_far_the_goal_is_from_it() -> None:
    # From (2, 3) rooms 101-104 are in view; 104 is nearest 109 in number. The pattern
    # along the bottom wall shows 2 cells a number (102 at column 2, 104 at column 6), so
    # 109 is about 5 x 2 = 10 cells from 104 (it is at (1, 18): 12 columns on).
    pred = RulesReasoner().predict_region(view_of("corridor-odd-even", (2, 3), 7), "109")
    assert pred.nearest_room is not None
    cell, far = pred.nearest_room
    assert cell == (4, 6)
    assert far == pytest.approx(10.0)
    # Without a number, nothing is nearest.
    assert RulesReasoner().predict_region(
        view_of("corridor-odd-even", (2, 3), 7), "Lab").nearest_room is None


def test_the_reader_marks_the_signs_a_later_one_supersedes() -> None:
    # A hall's sign says "up" for room 9; at the top of the way a second sign says "left":
    # the reader marks the first superseded (the belief then softens it), and answers
    # with the later one.
    kinds = np.ones((24, 14), dtype=np.int8)
    kinds[1:23, 6] = 0  # a corridor up
    kinds[1, 1:13] = 0  # and one along the top
    labels = {(20, 7): Label(sign="Room 9 up"), (2, 7): Label(sign="Room 9 left")}
    grid_map = GridMap(name="way", kinds=kinds, labels=labels)
    memory = AgentMemory(grid_map.shape)
    occ = np.where(kinds == 0, 0, 1).astype(np.int8)
    memory.reveal(np.ones(kinds.shape, dtype=bool), occ, np.full_like(occ, -1), labels)
    memory.position = (21, 6)
    pred = RulesReasoner().predict_region(memory.snapshot(), "9")
    marks = {s.cell: s.superseded for s in pred.signs}
    assert marks == {(20, 7): True, (2, 7): False}
    assert pred.region == "left" and answers_are_readings(RulesReasoner())


def _reference_explore_region(occ: np.ndarray, position: tuple[int, int]) -> str:
    """The exploring answer as it was worked out: prefix sums over the whole grid."""
    from signnav.planning.frontier import frontier_cells
    from signnav.world.cells import in_cone

    weights = (occ == -1).astype(np.float64)
    rows, cols = weights.shape
    pr, pc = position
    by_row, by_col = np.cumsum(weights, axis=1), np.cumsum(weights, axis=0)
    r_idx, c_idx = np.arange(rows), np.arange(cols)
    adr, adc = np.abs(r_idx - pr), np.abs(c_idx - pc)
    left_end, right_start = pc - adr, pc + np.maximum(adr, 1)
    up_end, down_start = pr - adc - 1, pr + adc + 1
    row_total, col_total = by_row[:, -1], by_col[-1, :]
    ok = (left_end >= 0) & (left_end < pc)
    left = float(by_row[r_idx[ok], left_end[ok]].sum())
    ok = right_start < cols
    right = float((row_total[ok] - by_row[r_idx[ok], right_start[ok] - 1]).sum())
    ok = up_end >= 0
    up = float(by_col[up_end[ok], c_idx[ok]].sum())
    ok = down_start < rows
    down = float((col_total[ok] - by_col[down_start[ok] - 1, c_idx[ok]]).sum())
    scores = {"left": left, "right": right, "up": up, "down": down}
    fr, fc = np.nonzero(frontier_cells(occ))
    candidates = [reg for reg in scores if in_cone(reg, fr - pr, fc - pc).any()]
    if not candidates:
        return f"up {0.0}"
    best = max(candidates, key=lambda reg: scores[reg])
    return f"{best} {scores[best]:.0f}"


@pytest.mark.parametrize("seed", range(4))
def test_the_exploring_answer_counts_the_cones_from_the_known_cells(seed: int) -> None:
    # The cones' unknown cells are their areas less the known cells in them: the same
    # counts as prefix sums over every cell (a campus's grid is not summed whole).
    rng = np.random.default_rng(seed)
    reasoner = RulesReasoner()
    for _ in range(150):
        rows, cols = (int(n) for n in rng.integers(1, 40, 2))
        occ = np.full((rows, cols), -1, dtype=np.int8)
        r0, c0 = int(rng.integers(rows)), int(rng.integers(cols))
        h, w = int(rng.integers(0, rows)), int(rng.integers(0, cols))
        occ[r0:r0 + h, c0:c0 + w] = rng.choice(np.array([0, 1], dtype=np.int8),
                                               size=occ[r0:r0 + h, c0:c0 + w].shape)
        position = (int(rng.integers(rows)), int(rng.integers(cols)))
        snap = Snapshot(occupancy=occ, kinds=occ, labels={}, explored=occ != -1,
                        visited=np.zeros((rows, cols), dtype=bool), position=position)
        region, why = reasoner._explore_region(snap)
        want = _reference_explore_region(occ, position)
        assert want.split()[0] == region
        if "cells)" in why:
            assert f"({want.split()[1]} cells)" in why


def _corridor_memory(rooms: dict[tuple[int, int], str]) -> AgentMemory:
    """A 5 x 60 grid, all unknown but for the rooms' labels, the agent in the middle."""
    memory = AgentMemory((5, 60))
    memory.labels.update({cell: Label(room=room) for cell, room in rooms.items()})
    memory.labels_version += len(rooms)
    memory.position = (2, 40)
    return memory


def test_another_lettered_blocks_rooms_say_its_corridor_runs_on_as_that_block() -> None:
    # 1B-102 ... 1B-104 along a corridor, numbered leftward every 3 cells: the rest of
    # block B (105 on) lies on to the left, out to the grid's edge, and only one number
    # (1B-101) is left to the right of 1B-102; so the goal of block C is not there either
    rooms = {(0, 36): "1B-102", (4, 33): "1B-103", (0, 30): "1B-104"}
    pred = RulesReasoner().predict_region(_corridor_memory(rooms).snapshot(), "1C-106")
    beyond = set(pred.elsewhere) - set(rooms)
    assert beyond, "the block's line is evidence too"
    assert {r for r, _ in beyond} == {2}  # along the corridor's middle row
    cols = sorted(c for _, c in beyond)
    assert cols[0] <= 2 and max(c for c in cols if c < 30) >= 27  # left, to the edge
    right = [c for c in cols if c > 36]
    assert right and max(right) <= 36 + 4  # one number: within a number's cells
    # Of the goal's own block the rooms are the pattern, not evidence against.
    same = RulesReasoner().predict_region(_corridor_memory(rooms).snapshot(), "1B-110")
    assert same.elsewhere == ()


def test_only_lettered_blocks_runs_are_drawn_on() -> None:
    # Hundreds run on into one another round corners (6xx, then 7xx) and the rules
    # reader fits the goal's hundred by them: their rooms are evidence, not their line.
    rooms = {(0, 36): "102", (4, 33): "103", (0, 30): "104"}
    pred = RulesReasoner().predict_region(_corridor_memory(rooms).snapshot(), "306")
    assert set(pred.elsewhere) == set(rooms)


@pytest.mark.parametrize(("sign", "above"), [
    # the first room (1.11) named the same way as the last ones (1.51-1.63), and not the
    # numbers between: the numbering wraps round a ring, 1.11 comes after 1.63
    ("Rooms 1.11, 1.51-1.63 to the left; Rooms 1.13-1.49 upwards.", True),
    # one run from the first to the last: nothing says the numbers wrap
    ("Rooms 1.11-1.63 to the left.", False),
])
def test_a_sign_that_shows_the_numbers_wrap_round_a_ring(sign: str, above: bool) -> None:
    memory = AgentMemory((60, 30))
    # rooms 1.57 and 1.59 up a wall, a number every 3 cells, numbers rising upward
    memory.labels.update({(36, 5): Label(room="1.57"), (30, 5): Label(room="1.59"),
                          (34, 20): Label(sign=sign)})
    memory.labels_version += 3
    memory.position = (34, 15)
    pred = RulesReasoner().predict_region(memory.snapshot(), "1.11")
    assert pred.pattern_target is not None
    # round the ring 1.11 is three numbers past 1.59 (above it); along a line, 48 below
    assert (pred.pattern_target[0] < 30) == above
    if above:
        assert pred.pattern_target[0] > 30 - 4 * 3 * 2
