"""Choosing the floor: signnav's belief over levels, ours' answer, signs to the lifts."""

from __future__ import annotations

import pytest

from signnav.agent.levels import LevelMemory, LevelSnapshot
from signnav.errors import ReasonerError
from signnav.evaluation.runner import run_episode
from signnav.policies.base import Task
from signnav.policies.level_choice import AskLevel, LevelBelief, LevelPrediction
from signnav.world.episodes import Episode
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import loads_building


def task(goal: str, floors: tuple[int, ...]) -> Task:
    return Task(goal=goal, command=f"Go to room {goal}", shape=(3, 3), view=3, horizon=100,
                seed=0, floors=floors)


def test_signnav_heads_for_the_floor_the_id_names_and_stays_on_its_own() -> None:
    chooser = LevelBelief(None)
    memory = LevelMemory((1, 2, 3))
    chooser.reset(task("305", memory.floors))
    assert chooser.choose(memory, "305") == 2
    assert chooser.reading is not None and chooser.reading.evidence == "ids"
    chooser.reset(task("114", memory.floors))
    assert chooser.choose(memory, "114") == 0
    # Its own floor searched to the end, it leaves for the next most likely.
    memory.exhausted[0] = True
    chooser._seen = (-1, -1, -1, -1)
    assert chooser.choose(memory, "114") != 0
    assert chooser.questions == 0  # the rules reading asks no one


class _Model:
    def __init__(self, answers: list[int | Exception]) -> None:
        self.answers = answers
        self.asked = 0

    def predict_level(self, snapshot: LevelSnapshot, goal: str) -> LevelPrediction:
        self.asked += 1
        answer = self.answers.pop(0)
        if isinstance(answer, Exception):
            raise answer
        return LevelPrediction(answer, "the model says so")


def test_ours_takes_the_models_answer_as_it_is_and_keeps_it_when_asking_fails() -> None:
    model = _Model([2, ReasonerError("down")])
    chooser = AskLevel(model)
    memory = LevelMemory((1, 2, 3))
    chooser.reset(task("114", memory.floors))
    assert chooser.choose(memory, "114") == 2  # against the id: ours does not doubt
    assert chooser.choose(memory, "114") == 2 and model.asked == 1  # nothing new: not asked
    memory.exhausted[1] = True  # something new: asked again, and the question fails
    assert chooser.choose(memory, "114") == 2 and model.asked == 2
    assert chooser.questions == 2


def test_signnav_weighs_a_models_answer_with_the_rules_reading() -> None:
    model = _Model([0])
    chooser = LevelBelief(model)
    memory = LevelMemory((1, 2, 3))
    chooser.reset(task("305", memory.floors))
    # The id says floor 3 (with 95 % of the mass); a model that says floor 1 is weighed
    # at its trust and does not overturn it.
    assert chooser.choose(memory, "305") == 2 and model.asked == 1
    assert chooser.probs[2] > chooser.probs[0] > chooser.probs[1]


def _corridor(lift_col: int, sign: str) -> MultiLevelMap:
    grid = ("      ###############################\n"
            "      #.............................#\n"
            "      ###############D###############\n"
            "      ##############...##############\n"
            "      ###############################\n")
    levels = "".join(
        f"  - floor: {f}\n    grid: |\n{grid}    labels:\n"
        f"      - {{cell: [2, 15], room: \"{f}01\"}}\n"
        + (f"      - {{cell: [1, 15], sign: \"{sign}\"}}\n" if f == 1 else "")
        for f in (1, 2))
    text = ("format: signnav-map/1\nname: corridor\nlegend: {\"#\": wall, \".\": free, "
            "\"D\": door}\nlevels:\n" + levels.replace("      #", "      #")
            + f"links:\n  - {{kind: lift, cost: 3, cells: [[1, 1, {lift_col}], "
            f"[2, 1, {lift_col}]]}}\ndefaults: {{view: 3, horizon: 400, start: [1, 15]}}\n")
    text = text.replace("    grid: |\n      ", "    grid: |\n      ")
    found = loads_building(text)
    assert isinstance(found, MultiLevelMap)
    return found


@pytest.mark.parametrize(("lift", "way"), [(1, "left"), (29, "right")])
def test_a_sign_to_the_lifts_is_followed(lift: int, way: str) -> None:
    b = _corridor(lift, f"Rooms 101 downwards; Lifts to floors 1-2 to the {way}.")
    ep = Episode(start=(1, 15), goal="201", command="Go to room 201", floor=1)
    record = run_episode(b, ep, method="signnav", view=3)
    assert record.success and record.extra["rides"] == 1
    ground = [c for c, lv in zip(record.path, record.extra["levels"], strict=True) if lv == 0]
    cols = [c[1] for c in ground]
    # straight to the lift: never a step the other way along the corridor
    assert (max(cols) <= 15) if way == "left" else (min(cols) >= 15)
    assert record.spl > 0.95


def test_a_floor_the_command_names_settles_the_choice() -> None:
    memory = LevelMemory((1, 2, 3))
    for chooser in (LevelBelief(None), AskLevel(_Model([0]))):
        t = Task(goal="14", command="Go to room 14 on floor 3", shape=(3, 3), view=3,
                 horizon=100, seed=0, floors=memory.floors)
        chooser.reset(t)
        assert chooser.choose(memory, "14") == 2
    assert chooser.questions == 0  # ours asks nothing it was told


def test_a_command_naming_a_floor_the_building_lacks_is_refused() -> None:
    from signnav.errors import GoalError
    from signnav.world.env import NavEnv

    env = NavEnv(_corridor(1, "Rooms 101 downwards."))
    with pytest.raises(GoalError, match=r"names floor 7.*its floors: 1, 2"):
        env.reset(options={"goal": "Go to room 201 on floor 7"})
    env.reset(options={"goal": "Go to room 201 on floor 2"})


def test_an_episode_naming_a_floor_the_building_lacks_is_refused_by_its_line() -> None:
    from signnav.errors import EpisodeFormatError
    from signnav.evaluation.suite import check_episodes
    from signnav.world.episodes import EpisodeSet

    b = _corridor(1, "Rooms 101 downwards.")
    good = Episode(start=(1, 15), goal="201", command="Go to room 201 on floor 2", floor=1)
    check_episodes(b, EpisodeSet([good], source="e.yaml", lines=(3,)))
    bad = Episode(start=(1, 15), goal="201", command="Go to room 201 on floor 5", floor=1)
    with pytest.raises(EpisodeFormatError, match=r"e.yaml:3: .*names floor 5"):
        check_episodes(b, EpisodeSet([bad], source="e.yaml", lines=(3,)))
