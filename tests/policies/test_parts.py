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


class _ReaderFromAfar:
    """A unit test's stand-in for a camera reader: a door's plate is read only from
    ``band`` cells straight out in front of it (and says so in ``read_from``)."""

    def __init__(self, grid_map: GridMap, band: tuple[int, int], *, says: bool = True,
                 misses: str = "", rival: tuple[str, str] = ("", "")) -> None:
        from signnav.perception import PerceptionSpec

        self.spec = PerceptionSpec()
        self.map, self.band, self.says, self.misses = grid_map, band, says, misses
        self.rival = rival  # (id, another id read of it more surely)
        self.read_at: list[tuple[int, int]] = []

    def reset(self, shape: tuple[int, int]) -> None:
        self.read_at = []

    def perceive(self, obs: dict[str, object]) -> dict[str, object]:
        r, c = (int(v) for v in np.asarray(obs["position"]))
        labels = []
        for (lr, lc), label in self.map.labels.items():
            if lc == c and self.band[0] <= abs(lr - r) <= self.band[1] and \
                    label.room != self.misses:
                labels.append({"cell": (lr, lc), "room": label.room or "", "sign": "",
                               "facing": ""})
                if label.room == self.rival[0]:
                    labels[-1]["confidence"] = 0.5
                    labels.append({"cell": (lr, lc), "room": self.rival[1], "sign": "",
                                   "facing": "", "confidence": 0.95})
                self.read_at.append((r, c))
        out = {**obs, "labels": tuple(labels)}
        if self.says:
            out["read_from"] = (float(self.band[0]), float(self.band[1]))
        return out

    def stats(self) -> dict[str, object]:
        return {}


def _hall_with_doors() -> GridMap:
    kinds = np.ones((10, 9), dtype=np.int8)
    kinds[1:9, 1:8] = 0
    kinds[0, 4] = kinds[9, 2] = 2  # doors in the top and the bottom wall
    return GridMap(name="hall", kinds=kinds,
                   labels={(0, 4): Label(room="9"), (9, 2): Label(room="8")})


def test_a_search_that_ends_without_the_goal_read_goes_to_read_the_unread_doors() -> None:
    from signnav.evaluation.runner import run_episode
    from signnav.world.episodes import Episode

    grid_map = _hall_with_doors()
    episode = Episode(start=(8, 2), goal="9", command="Go to room 9", view=21, horizon=200)
    for method in ("frontier", "signnav"):
        # The whole hall is in view at once: the search has nothing left at its first
        # steps, and neither plate is read from the start (too near the one, aside the
        # other). Without a reading distance the method gives up there, as before.
        blind = _ReaderFromAfar(grid_map, (4, 6), says=False)
        record = run_episode(grid_map, episode, method=method, perception=blind)
        assert (record.success, record.reason) == (False, "exhausted")
        assert not blind.read_at
        # Told from how far plates are read, it goes to stand in front of the doors
        # whose id it has not read, reads room 9's plate there and goes to it.
        eyes = _ReaderFromAfar(grid_map, (4, 6))
        record = run_episode(grid_map, episode, method=method, perception=eyes)
        assert record.success and record.reason == "reached", method
        assert any(c == 4 and 4 <= r <= 6 for r, c in eyes.read_at)
        assert record.path[-1] == (1, 4)


def test_the_door_lookout_gives_up_when_every_unread_door_was_looked_at() -> None:
    from signnav.evaluation.runner import run_episode
    from signnav.world.episodes import Episode

    grid_map = _hall_with_doors()
    episode = Episode(start=(8, 2), goal="9", command="Go to room 9", view=21, horizon=200)
    eyes = _ReaderFromAfar(grid_map, (4, 6), misses="9")  # it never reads the goal's plate
    record = run_episode(grid_map, episode, method="frontier", perception=eyes)
    # Room 8 read, room 9's door stood in front of and nothing read: it gives up.
    assert (record.success, record.reason) == (False, "exhausted")
    assert record.steps < 30 and any(c == 2 for _, c in eyes.read_at)


def test_a_plate_once_read_as_the_goal_is_checked_before_giving_up() -> None:
    from signnav.evaluation.runner import run_episode
    from signnav.world.episodes import Episode

    grid_map = _hall_with_doors()
    episode = Episode(start=(8, 2), goal="9", command="Go to room 9", view=21, horizon=200)
    # Room 9's plate is read as "9" (0.5) and as "6" (0.95): its door is room 6 to the
    # agent, a door whose id was read; but one reading named the goal, so it goes there.
    eyes = _ReaderFromAfar(grid_map, (4, 6), rival=("9", "6"))
    record = run_episode(grid_map, episode, method="frontier", perception=eyes)
    assert record.success and record.path[-1] == (1, 4)
