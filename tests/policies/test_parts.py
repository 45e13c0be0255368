"""The parts methods hold: the pilot and its endgame, frontier explorers, the question
schedule; and the methods themselves hold parts rather than inherit from each other."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np

from signnav.agent.memory import AgentMemory
from signnav.policies import POLICIES, PolicySetup, Task, make_policy
from signnav.policies.parts import (
    FrontierExplorer,
    GoalFollower,
    Pilot,
    QuestionSchedule,
    SampledFrontierExplorer,
)
from signnav.reasoning import make_reasoner
from signnav.vocabulary import Seen
from signnav.world.cells import Action
from signnav.world.env import NavEnv
from signnav.world.grid import GridMap, Label

SRC = Path(__file__).resolve().parents[2] / "src" / "signnav" / "policies"


def _corridor() -> GridMap:
    kinds = np.ones((3, 12), dtype=np.int8)
    kinds[1, 1:11] = 0
    return GridMap(name="c", kinds=kinds, labels={(0, 10): Label(room="9")})


def _task(grid_map: GridMap, view: int = 3) -> Task:
    return Task(goal="9", command="Go to room 9", shape=grid_map.shape, view=view, horizon=50)


def test_the_pilot_explores_until_the_goal_is_seen_then_heads_for_it() -> None:
    grid_map = _corridor()
    env = NavEnv(grid_map, view=3)
    obs, _ = env.reset(options={"start": (1, 1), "goal": "9"})
    pilot = Pilot()
    pilot.reset(_task(grid_map))
    asked = []
    while not env.at_goal:
        action = pilot.step(obs, lambda: asked.append(1) or pilot.fall_back())
        assert action is not None
        if pilot.goal.active:
            assert pilot.heading((0, 0)) == pilot.goal.target == (1, 10)
        else:
            assert pilot.heading((0, 0)) == pilot.explorer.target  # the explorer decided
        obs, *_ = env.step(action)
    assert asked and pilot.decisions == env.steps


def test_a_bump_teaches_the_pilot_that_the_cell_is_occupied() -> None:
    grid_map = _corridor()
    env = NavEnv(grid_map, view=1)
    obs, _ = env.reset(options={"start": (1, 1), "goal": "9"})
    pilot = Pilot()
    pilot.reset(_task(grid_map, view=1))
    pilot.step(obs, lambda: Action.UP)  # into the wall
    obs, *_ = env.step(Action.UP)
    pilot.step(obs, lambda: Action.RIGHT)
    assert pilot.memory.occupancy[0, 1] == Seen.OCCUPIED


def test_the_goal_follower_is_idle_until_the_goal_is_seen() -> None:
    memory = AgentMemory((3, 12))
    follower = GoalFollower()
    assert follower.step(memory, "9") is None and follower.target is None


def test_a_goal_label_found_wrong_on_arrival_is_not_headed_for_again() -> None:
    # Room 9 read on the wall at (0, 5) before its door (0, 10) was seen (a door plate
    # read from afar), and placed at the door once seen: standing beside the wall with the
    # episode going on says the wall is not the goal, so the agent heads for the door.
    grid_map = _corridor()
    env = NavEnv(grid_map, view=3)
    obs, _ = env.reset(options={"start": (1, 5), "goal": "9"})
    obs["labels"] = tuple({"cell": np.array(cell), "room": "9", "sign": "", "confidence": 0.8}
                          for cell in ((0, 5), (0, 10)))
    memory = AgentMemory(grid_map.shape)
    memory.update(obs)
    follower = GoalFollower()
    assert follower.step(memory, "9") == Action.RIGHT  # not None: "arrived"
    assert follower.target is not None and follower.target[1] == 10
    obs, *_ = env.step(Action.RIGHT)
    memory.update(obs)
    assert follower.step(memory, "9") == Action.RIGHT  # and not back to the wall


def test_both_explorers_reach_every_frontier_of_a_corridor() -> None:
    grid_map = _corridor()
    for explorer in (FrontierExplorer(), SampledFrontierExplorer()):
        env = NavEnv(grid_map, view=3)
        obs, _ = env.reset(options={"start": (1, 1), "goal": "9"})
        memory = AgentMemory(grid_map.shape)
        explorer.reset(seed=1)
        for _ in range(40):
            memory.update(obs)
            action = explorer.step(memory)
            if action is None:
                break
            obs, *_ = env.step(action)
        assert (memory.occupancy[1, 1:11] == Seen.FREE).all()


def test_the_schedule_asks_on_new_information_only_and_at_most_max_questions() -> None:
    memory = AgentMemory((3, 3))
    schedule = QuestionSchedule(new_rooms=2, max_questions=3)
    assert schedule.due(memory)  # the first question
    schedule.asking(memory)
    assert not schedule.due(memory)
    assert schedule.due(memory, also=True)  # the method's own reason
    memory.rooms_seen = 1
    assert not schedule.due(memory)
    memory.rooms_seen = 2  # a batch of room numbers
    assert schedule.due(memory)
    schedule.asking(memory)
    memory.signs_seen = 1  # any new sign
    assert schedule.due(memory)
    schedule.asking(memory)
    memory.signs_seen = 2
    assert schedule.asked == 3 and not schedule.due(memory)  # none left


def test_no_method_subclasses_another_or_reads_anothers_private_state() -> None:
    for path in sorted(SRC.glob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef) and node.name.endswith("Policy"):
                bases = [ast.unparse(b) for b in node.bases]
                assert bases in ([], ["Protocol"]), f"{path.name}: {node.name}({bases})"
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and \
                    not node.attr.startswith("__"):
                owner = node.value
                assert isinstance(owner, ast.Name) and owner.id in ("self", "cls"), \
                    f"{path.name}:{node.lineno}: reads {ast.unparse(node)}"
    for name in POLICIES.names():  # and each registered method really is a policy
        setup = PolicySetup(reasoner=make_reasoner("rules"), ground_truth=_corridor())
        assert hasattr(make_policy(name, setup), "act")
