"""The paper's method, its baselines and signnav's method: behaviour and guarantees."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from signnav.agent.memory import Snapshot
from signnav.errors import ConfigError, ReasonerError
from signnav.evaluation.runner import run_episode
from signnav.policies import POLICIES, PolicySetup, make_policy
from signnav.policies.base import Task, needs_reasoner, split_method
from signnav.policies.belief import (
    EMPTY,
    NEAREST_FLOOR,
    OTHER_BLOCK_MIXED,
    SIGN_OUTSIDE,
    SUPERSEDED_OUTSIDE,
    SUPERSEDED_REGAIN,
    WAY_FLOOR,
    WAY_SPREAD,
    Evidence,
    HalfPlane,
    Way,
    goal_belief,
    model_evidence,
    rank_frontiers,
    reading_evidence,
    superseded,
)
from signnav.policies.confidence import ConfidenceConfig, add_region
from signnav.policies.signnav_method import SignnavPolicy
from signnav.reasoning import make_reasoner
from signnav.reasoning.base import (
    ActionChoice,
    HistoryItem,
    RegionPrediction,
    SignReading,
    Usage,
)
from signnav.world.cells import Action
from signnav.world.episodes import Episode
from signnav.world.grid import GridMap, Label
from signnav.world.mapfile import load_map

# A corridor with rooms 1..9 along its top wall, numbered left to right, and a sign.
CORRIDOR = GridMap(
    name="numbered corridor",
    kinds=np.array([[1] * 21, [1] + [0] * 19 + [1], [1] * 21], dtype=np.int8),
    labels={(0, 2 * i): Label(room=str(i)) for i in range(1, 10)}
    | {(2, 10): Label(sign="Rooms 1-4 left; Rooms 6-9 right")},
)
EPISODE = Episode(start=(1, 10), goal="9", command="Go to room 9")


class FailingReasoner:
    """Every question fails, as a model whose answers never validate would."""

    name = "failing"

    def __init__(self) -> None:
        self.usage = Usage()

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        raise ReasonerError("no valid answer")

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem],
                      *, style: str | None = None, view: int | None = None) -> ActionChoice:
        raise ReasonerError("no valid answer")

    def extract_goal(self, command: str) -> str:
        return command


class WrongReasoner(FailingReasoner):
    """Always answers "left" with a target in the wall: confidently wrong."""

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        return RegionPrediction(region="left", reasoning="wrong", pattern="", target=(0, 0),
                                evidence="sign")

    def choose_action(self, snapshot: Snapshot, goal: str, history: Sequence[HistoryItem],
                      *, style: str | None = None, view: int | None = None) -> ActionChoice:
        return ActionChoice(action=Action.UP, reasoning="into the wall")


class FlippingReasoner(FailingReasoner):
    """Answers "right" on even columns and "left" on odd ones: holds an agent in place."""

    def predict_region(self, snapshot: Snapshot, goal: str) -> RegionPrediction:
        region = "right" if snapshot.position[1] % 2 == 0 else "left"
        return RegionPrediction(region=region, reasoning="flip", pattern="")


def test_flipping_answers_cannot_trap_the_paper_method() -> None:
    rec = run_episode(CORRIDOR, Episode(start=(1, 4), goal="9", command="9"),
                      method="ours:query=every-step", reasoner=FlippingReasoner(), view=1,
                      horizon=500)
    assert rec.success
    assert rec.extra.get("escapes", 0) >= 1


def test_add_region_is_the_half_plane_relative_to_the_agent() -> None:
    conf = np.zeros((3, 4))
    add_region(conf, "left", (1, 2))
    assert conf.tolist() == [[1, 1, 0, 0]] * 3
    conf = np.zeros((3, 4))
    add_region(conf, "down", (1, 2))
    assert conf.tolist() == [[0] * 4, [0] * 4, [1] * 4]


@pytest.mark.parametrize("bad", [{"alpha": 1.0}, {"alpha": 0.0}, {"steps_per_query": 0},
                                 {"query": "sometimes"}, {"new_rooms": 0}])
def test_confidence_config_rejects_bad_values(bad: dict[str, object]) -> None:
    with pytest.raises(ConfigError):
        ConfidenceConfig(**bad)  # type: ignore[arg-type]


def test_unknown_option_is_a_clear_error() -> None:
    with pytest.raises(ConfigError, match=r"unknown option.*gamma"):
        make_policy("ours:gamma=2", PolicySetup(reasoner=make_reasoner("rules")))


def test_split_method() -> None:
    assert split_method("ours") == ("ours", {})
    assert split_method("ours:query=every-step:alpha=0.8") == (
        "ours", {"query": "every-step", "alpha": 0.8})
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        split_method("ours:every-step")
    assert needs_reasoner("ours:alpha=0.5") and not needs_reasoner("frontier")


@pytest.mark.parametrize("method", ["ours", "signnav"])
def test_sign_and_numbering_beat_frontier_on_a_numbered_corridor(method: str) -> None:
    frontier = run_episode(CORRIDOR, EPISODE, method="frontier", view=3)
    rec = run_episode(CORRIDOR, EPISODE, method=method, view=3)
    assert rec.success and rec.llm == "rules"
    assert rec.spl == 1.0 and frontier.spl < 1.0


def test_every_step_asks_every_step_and_the_default_asks_less() -> None:
    every = run_episode(CORRIDOR, EPISODE, method="ours:query=every-step", view=3)
    default = run_episode(CORRIDOR, EPISODE, method="ours", view=3)
    assert every.llm_calls >= every.steps - 1  # the last steps follow the seen goal
    assert default.llm_calls < every.llm_calls
    assert default.spl == every.spl


@pytest.mark.parametrize("method", ["ours", "signnav:rules=false", "llm-only", "navgpt"])
def test_failed_answers_fall_back_to_frontier_and_are_counted(method: str) -> None:
    rec = run_episode(CORRIDOR, EPISODE, method=method, reasoner=FailingReasoner(), view=3,
                      horizon=500)
    assert rec.success
    assert rec.llm_failures == rec.llm_calls > 0
    assert rec.fallback_steps > 0


def test_signnav_reads_the_signs_itself_when_the_model_fails() -> None:
    # The embedded reader still reads "Rooms 6-9 right": no step falls back, and the
    # agent walks straight to room 9.
    rec = run_episode(CORRIDOR, EPISODE, method="signnav", reasoner=FailingReasoner(), view=3,
                      horizon=500)
    assert rec.success and rec.llm_failures == rec.llm_calls > 0
    assert rec.extra["readings"] >= 1 and rec.spl == 1.0


@pytest.mark.parametrize("method", ["ours", "signnav", "signnav:rules=false"])
def test_wrong_answers_cannot_stop_the_method_finishing(method: str) -> None:
    rec = run_episode(CORRIDOR, EPISODE, method=method, reasoner=WrongReasoner(), view=3,
                      horizon=500)
    assert rec.success


def test_llm_only_bumps_are_wasted_steps() -> None:
    rec = run_episode(CORRIDOR, EPISODE, method="llm-only", reasoner=WrongReasoner(), view=3,
                      horizon=20)
    assert rec.reason == "horizon" and set(rec.path) == {(1, 10)}


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31), st.sampled_from([1, 3, 5]))
def test_signnav_solves_random_connected_maps(seed: int, view: int) -> None:
    rng = np.random.default_rng(seed)
    free = rng.random((12, 14)) > 0.3
    free[0, :] = free[-1, :] = free[:, 0] = free[:, -1] = False
    cells = np.argwhere(free)
    if len(cells) < 2:
        return
    from signnav.planning import bfs_distances

    start = (int(cells[0, 0]), int(cells[0, 1]))
    free &= bfs_distances(free, [start]) >= 0
    reach = np.argwhere(free)
    goal = tuple(int(v) for v in reach[len(reach) // 2])
    grid_map = GridMap(name="random", kinds=np.where(free, 0, 1).astype(np.int8),
                       labels={goal: Label(room="42")})  # type: ignore[dict-item]
    rec = run_episode(grid_map, Episode(start=start, goal="42", command="42"),
                      method="signnav", view=view, horizon=5_000)
    assert rec.success


@pytest.mark.parametrize("method", POLICIES.names())
def test_every_method_runs_and_is_reproducible(method: str, corridor_path: Path) -> None:
    grid_map = load_map(corridor_path)
    ep = Episode(start=(1, 7), goal="101", command="Go to room 101")
    a = run_episode(grid_map, ep, method=method, seed=5)
    b = run_episode(grid_map, ep, method=method, seed=5)
    assert a.path == b.path and a.llm_calls == b.llm_calls
    assert a.reason in {"reached", "horizon", "exhausted"}


def test_belief_follows_signs() -> None:
    occ = np.full((5, 9), -1, dtype=np.int8)
    left = Evidence(planes=(HalfPlane((2, 4), "left", SIGN_OUTSIDE),))
    belief = goal_belief(occ, left)
    assert belief[2, 0] == 1.0 and belief[2, 8] == pytest.approx(0.02)
    occ[1:4, 2:7] = 0  # a known room around the sign; frontiers on both sides
    ranked = rank_frontiers(occ, left, (2, 4), view=3)
    assert ranked and ranked[0].cell[1] < 4


def test_a_later_sign_on_the_way_supersedes_the_first() -> None:
    # A hall's sign says "up" (its only exit); at the top a second sign names the goal
    # and says "left": the way starts up, but the goal may be anywhere left, even
    # below the hall. A sign sending the goal straight back keeps the first (between).
    hall = SignReading((20, 10), "up")
    top = SignReading((2, 10), "left")
    back = SignReading((2, 10), "down")
    aside = SignReading((20, 2), "up")  # not on the first sign's way
    assert superseded([hall, top]) == [True, False]
    assert superseded([hall, back]) == [False, False]
    assert superseded([hall, aside]) == [False, False]
    pred = RegionPrediction(region="up", reasoning="", pattern="", signs=(hall, top))
    planes = reading_evidence(pred).planes
    assert [(p.direction, p.outside, p.regain) for p in planes] == [
        ("up", SUPERSEDED_OUTSIDE, SUPERSEDED_REGAIN), ("left", SIGN_OUTSIDE, None)]
    # The later sign's way goes on along its line; the superseded one's does not.
    assert reading_evidence(pred).ways == (Way((2, 10), "left"),)
    occ = np.full((30, 20), -1, dtype=np.int8)
    belief = goal_belief(occ, dataclasses.replace(reading_evidence(pred), ways=()))
    # Below the hall, on the left: the superseded sign's wrong side, which regains
    # belief the farther it is aside from the sign (a way round a block).
    length = SUPERSEDED_REGAIN * (30 + 20)
    assert belief[25, 9] == pytest.approx(
        SUPERSEDED_OUTSIDE + (1 - SUPERSEDED_OUTSIDE) * (1 - np.exp(-1 / length)))
    assert SUPERSEDED_OUTSIDE < belief[25, 9] < belief[25, 5] < belief[25, 0] < belief[5, 5]
    assert belief[5, 5] == 1.0
    assert belief[25, 15] < belief[25, 5]  # the later sign's wrong side


def test_a_signs_way_runs_along_its_line() -> None:
    # "Room 9 up" at (20, 10): the way starts up the sign's column and more often goes on
    # than turns, so the belief above the sign is highest near its column.
    pred = RegionPrediction(region="up", reasoning="", pattern="",
                            signs=(SignReading((20, 10), "up"),))
    evidence = reading_evidence(pred)
    assert evidence.ways == (Way((20, 10), "up"),)
    belief = goal_belief(np.full((30, 40), -1, dtype=np.int8), evidence, radius=8)
    assert belief[5, 10] == pytest.approx(1 + WAY_FLOOR)
    assert belief[5, 10] > belief[5, 10 + int(WAY_SPREAD * 8)] > belief[5, 30]
    assert belief[5, 30] == pytest.approx(WAY_FLOOR, rel=1e-3)  # far aside: the floor
    assert belief[25, 10] == pytest.approx((1 + WAY_FLOOR) * SIGN_OUTSIDE)  # wrong side
    # A model's answer that reports the sign carries the same way as a reading of it.
    assert model_evidence(pred, (20, 20), trust=0.5).ways == evidence.ways


def test_of_two_frontiers_as_far_the_one_on_the_signs_line_is_taken() -> None:
    # A corridor along row 20 with two openings up, at columns 10 and 30; the sign at
    # (20, 10) says up. From (20, 22) the opening at 30 is nearer, and without the way
    # it would be taken first; the way makes the sign's own opening worth more.
    occ = np.full((31, 41), -1, dtype=np.int8)
    occ[19, :] = occ[21, :] = 1
    occ[20, :] = 0
    occ[19, 10] = occ[19, 30] = 0
    pred = RegionPrediction(region="up", reasoning="", pattern="",
                            signs=(SignReading((20, 10), "up"),))
    evidence = reading_evidence(pred)
    assert rank_frontiers(occ, evidence, (20, 22), view=11)[0].cell == (19, 10)
    plain = dataclasses.replace(evidence, ways=())
    assert rank_frontiers(occ, plain, (20, 22), view=11)[0].cell == (19, 30)


def test_a_large_hall_without_labels_is_searched_by_belief_not_by_nearest_frontier() -> None:
    # A 40 x 40 hall with no labels but a sign at the start: its only exit is up at the
    # top right, the goal beyond it. Every aim used up in the hall is re-ranked (none
    # is left to nearest-frontier exploration).
    kinds = np.ones((52, 44), dtype=np.int8)
    kinds[11:51, 2:42] = 0  # the hall
    kinds[1:11, 38] = 0  # the exit corridor, up from the hall's top right
    kinds[1, 20:38] = 0  # and left along the top
    labels = {(0, 20): Label(room="9"), (50, 22): Label(sign="Room 9 up")}
    hall = GridMap(name="hall", kinds=kinds, labels=labels)
    rec = run_episode(hall, Episode(start=(49, 22), goal="9", command="Go to room 9"),
                      method="signnav", view=7, horizon=2000)
    assert rec.success
    assert rec.fallback_steps == 0


def _open_field() -> NDArray[np.int8]:
    """A known strip (rows 0-2) on top of a 60-wide unknown field: 60 frontier cells."""
    occ = np.full((30, 60), -1, dtype=np.int8)
    occ[0:3, :] = 0
    return occ


def test_spent_frontier_cells_are_left_out_before_the_best_are_taken() -> None:
    occ = _open_field()
    first = rank_frontiers(occ, EMPTY, (1, 30), view=5, count=8)
    spent = {c.cell for c in first}
    again = rank_frontiers(occ, EMPTY, (1, 30), view=5, count=8, exclude=spent)
    assert len(again) == 8 and not spent & {c.cell for c in again}


def test_signnav_does_not_fall_back_while_unspent_frontiers_are_left() -> None:
    # The 32 best frontier cells are spent (reached, or found unreachable); the method
    # still heads for one of the others instead of exploring nearest-first.
    policy = SignnavPolicy(make_reasoner("rules"))
    policy.reset(Task(goal="9", command="Go to room 9", shape=(30, 60), view=5, horizon=100))
    policy.memory.occupancy[:] = _open_field()
    policy.memory.position = (1, 30)
    top = rank_frontiers(policy.memory.occupancy, EMPTY, (1, 30), view=5)
    assert len(top) == 32
    policy._spent.update(c.cell for c in top)
    policy._rank()
    assert policy._choice is not None and policy._choice not in policy._spent


def test_a_frontier_cell_no_known_path_reaches_is_not_chosen_over_one_that_is() -> None:
    # A cell seen through a gap (known free, cut off from the agent by unknown cells)
    # borders more unknown than the reachable end of the corridor, but heading for it
    # would fail: the reachable one is chosen.
    occ = np.full((21, 40), -1, dtype=np.int8)
    occ[5:16, :] = 1  # known walls round the corridor
    occ[10, 0:12] = 0  # the corridor the agent is in, open at its right end
    occ[10, 12:15] = -1
    occ[2, 20] = 0  # an isolated free cell in the unknown above, seen through a gap
    policy = SignnavPolicy(make_reasoner("rules"))
    policy.reset(Task(goal="9", command="Go to room 9", shape=occ.shape, view=11, horizon=100))
    policy.memory.occupancy[:] = occ
    policy.memory.position = (10, 2)
    policy._rank()
    assert policy._choice == (10, 11)


def test_the_belief_gathers_round_the_room_numbered_nearest_the_goal() -> None:
    # Room 6061 was seen at (10, 30); the goal 6069 is probably within about 12 cells.
    pred = RegionPrediction(region="up", reasoning="", pattern="",
                            nearest_room=((10, 30), 12.0))
    bumps = reading_evidence(pred).bumps
    assert [(b.centre, b.floor, b.sigma) for b in bumps] == [((10.0, 30.0), NEAREST_FLOOR,
                                                              15.0)]
    belief = goal_belief(np.full((40, 60), -1, dtype=np.int8), reading_evidence(pred))
    assert belief[10, 30] == pytest.approx(1 + NEAREST_FLOOR)
    assert belief[10, 30] > belief[10, 45] > belief[35, 5] > NEAREST_FLOOR - 1e-9


def test_rooms_of_another_block_push_the_search_elsewhere() -> None:
    occ = np.full((5, 40), -1, dtype=np.int8)
    occ[1:4, 15:25] = 0  # a known stretch of corridor in the middle
    plain = goal_belief(occ)
    assert plain[2, 5] == plain[2, 34] == 1.0
    # Rooms 110-118 were seen on the right: a goal 207 is probably on the left.
    other = Evidence(elsewhere=((0, 30), (0, 33), (0, 36)))
    belief = goal_belief(occ, other, radius=5)
    assert belief[2, 34] < 0.5 < belief[2, 5]
    ranked = rank_frontiers(occ, other, (2, 20), view=11)
    assert ranked[0].cell[1] < 20


def test_rooms_of_one_other_block_are_one_piece_of_evidence() -> None:
    # A sign says the goal is left; eight rooms of another block line the corridor on
    # the way (the sign also sends their block left). Multiplied as independent
    # evidence they pushed the belief beside them below the sign's wrong side; each
    # cell is lowered by its nearest room, never more than one room's weight.
    occ = np.full((5, 60), -1, dtype=np.int8)
    rooms = tuple((0, c) for c in range(14, 30, 2))
    evidence = Evidence(planes=(HalfPlane((2, 30), "left", SIGN_OUTSIDE),), elsewhere=rooms,
                        elsewhere_weight=OTHER_BLOCK_MIXED)
    belief = goal_belief(occ, evidence, radius=8)
    assert belief[2, 22] >= 1.0 - OTHER_BLOCK_MIXED - 1e-9
    assert belief[2, 22] > 10 * belief[2, 40]  # the sign's side beats its wrong side
    one = goal_belief(occ, dataclasses.replace(evidence, elsewhere=((0, 22),)), radius=8)
    assert belief[2, 22] == pytest.approx(one[2, 22])  # the nearest room alone counts


def test_a_frontier_toward_the_belief_beats_one_away_from_it() -> None:
    # A long corridor, known in the middle; the sign says the goal is left. Both ends are
    # frontiers with the same view; the left one is nearer the belief's bulk.
    occ = np.full((3, 60), -1, dtype=np.int8)
    occ[:, 20:40] = 0
    left = Evidence(planes=(HalfPlane((1, 30), "left", SIGN_OUTSIDE),))
    ranked = {c.cell: c for c in rank_frontiers(occ, left, (1, 30), view=5)}
    west = [c for cell, c in ranked.items() if cell[1] == 20]
    east = [c for cell, c in ranked.items() if cell[1] == 39]
    assert west and (not east or west[0].beyond < east[0].beyond)


def test_rules_reports_other_blocks_and_whether_a_sign_tells_them_apart() -> None:
    from signnav.agent.memory import AgentMemory
    from signnav.world.env import NavEnv

    kinds = np.ones((5, 41), dtype=np.int8)
    kinds[1:4, 1:40] = 0
    labels: dict[tuple[int, int], Label] = {
        (0, 13 + 3 * i): Label(room=str(110 + i)) for i in range(5)}
    wing = GridMap(name="wing", kinds=kinds, labels=labels)
    signed = GridMap(name="wing", kinds=kinds, labels={**labels, (4, 12): Label(
        sign="Rooms 201-210 to the left")})
    mixed = GridMap(name="wing", kinds=kinds, labels={**labels, (4, 12): Label(
        sign="Rooms 110-114, 201-210 to the left")})
    for grid_map, goal, expect in [(wing, "207", {(0, 13), (0, 16)}), (wing, "112", set()),
                                   (signed, "207", {(0, 13), (0, 16)})]:
        env = NavEnv(grid_map, goal="110", view=11)
        obs, _ = env.reset(options={"start": (2, 12)})
        memory = AgentMemory(grid_map.shape)
        memory.update(obs)
        pred = make_reasoner("rules").predict_region(memory.snapshot(), goal)
        assert set(pred.elsewhere) == expect, goal
        # A sign that names the goal's block alone outweighs the blocks seen.
        if grid_map is signed:
            assert pred.signs and not pred.signs[0].other_blocks
            assert reading_evidence(pred).elsewhere_weight == 0.0
    env = NavEnv(mixed, goal="110", view=11)
    obs, _ = env.reset(options={"start": (2, 12)})
    memory = AgentMemory(mixed.shape)
    memory.update(obs)
    pred = make_reasoner("rules").predict_region(memory.snapshot(), "207")
    assert pred.signs and pred.signs[0].other_blocks
    assert reading_evidence(pred).elsewhere_weight > 0.0
