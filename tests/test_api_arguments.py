"""The public Python API checks its arguments where they enter and names the one that is
wrong (issue 30 item 7): each case the issue lists raises a TypeError/ValueError (or a
Gymnasium error, for the env contract) whose message names the argument."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from signnav import Action, Episode, GridMap, Label, NavEnv, load_map, run_episode, spl
from signnav.world.env import InvalidActionError, ResetNeededError


@pytest.fixture
def grid_map(corridor_path: Path) -> GridMap:
    return load_map(corridor_path)


EPISODE = Episode(start=(1, 1), goal="103", command="Go to room 103")


@pytest.mark.parametrize(("kwargs", "error", "needle"), [
    ({"reasoner": "rules"}, TypeError, r"reasoner must be a Reasoner.*make_reasoner\('rules'\)"),
    ({"reasoner": 3}, TypeError, "reasoner must be a Reasoner"),
    ({"method": 3}, TypeError, "method must be a method spec"),
    ({"options": ["alpha=1"]}, TypeError, "options must be a mapping"),
    ({"seed": -1}, ValueError, "seed must be a whole number from 0"),
    ({"seed": 1.5}, ValueError, "seed must be a whole number from 0"),
    ({"index": -2}, ValueError, "index must be a whole number >= 0"),
    ({"env_name": 5}, TypeError, "env_name must be a str"),
    ({"observer": "print"}, TypeError, "observer must be callable"),
    ({"view": 4}, ValueError, "view must be an odd whole number"),
    ({"horizon": 0}, ValueError, "horizon must be a whole number >= 1"),
])
def test_run_episode_names_the_argument(grid_map: GridMap, kwargs: dict[str, Any],
                                        error: type[Exception], needle: str) -> None:
    with pytest.raises(error, match=needle):
        run_episode(grid_map, EPISODE, **{"method": "ours", **kwargs})


def test_run_episode_names_the_map_and_episode() -> None:
    with pytest.raises(TypeError, match="grid_map must be a GridMap"):
        run_episode("corridor.yaml", EPISODE)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="episode must be an Episode"):
        run_episode(load_map(Path(__file__).parent / "data" / "maps" / "corridor.yaml"),
                    {"start": [1, 1]})  # type: ignore[arg-type]


@pytest.mark.parametrize(("kwargs", "error", "needle"), [
    ({"goal": 10}, TypeError, "goal must be a room id or a command"),
    ({"goal": ["103"]}, TypeError, "goal must be a room id or a command"),
    ({"start": (1.5, 2)}, ValueError, "start must be a .row, col. pair of whole numbers"),
    ({"start": "1,1"}, ValueError, "start must be a .row, col. pair of whole numbers"),
    ({"view": 2.0}, ValueError, "view must be an odd whole number"),
    ({"horizon": 1.5}, ValueError, "horizon must be a whole number"),
])
def test_navenv_names_the_argument(grid_map: GridMap, kwargs: dict[str, Any],
                                   error: type[Exception], needle: str) -> None:
    with pytest.raises(error, match=needle):
        NavEnv(grid_map, **kwargs)


def test_navenv_wants_a_map() -> None:
    with pytest.raises(TypeError, match="grid_map must be a GridMap"):
        NavEnv("small-h-shape")  # type: ignore[arg-type]


def test_step_before_reset_is_gymnasiums_reset_needed(grid_map: GridMap) -> None:
    env = NavEnv(grid_map)
    with pytest.raises(gymnasium.error.ResetNeeded, match=r"before calling env\.reset"):
        env.step(0)
    with pytest.raises(ResetNeededError):  # and a signnav error, for the CLI
        env.step(0)


@pytest.mark.parametrize("action", ["left", 1.5, 3.0, True, np.bool_(True), -1, 4, 7, None,
                                    [1], np.array([1, 2]), np.float64(2.0)])
def test_a_value_that_is_no_action_is_an_invalid_action(grid_map: GridMap,
                                                        action: Any) -> None:
    env = NavEnv(grid_map)
    env.reset(options={"start": (1, 1)})
    with pytest.raises(gymnasium.error.InvalidAction, match="action must be 0-3") as info:
        env.step(action)
    assert isinstance(info.value, ValueError)  # and a ConfigError: one line in the CLI
    assert env.steps == 0 and env.position == (1, 1)  # nothing happened


@pytest.mark.parametrize("action", [3, np.int64(3), np.array(3), Action.RIGHT])
def test_every_form_of_an_action_steps(grid_map: GridMap, action: Any) -> None:
    env = NavEnv(grid_map)
    env.reset(options={"start": (1, 1)})
    env.step(action)
    assert env.position == (1, 2) and env.steps == 1


def test_navenv_still_passes_gymnasiums_checker(grid_map: GridMap) -> None:
    check_env(NavEnv(grid_map), skip_render_check=True)
    env = gymnasium.wrappers.OrderEnforcing(NavEnv(grid_map))
    with pytest.raises(gymnasium.error.ResetNeeded):
        env.step(0)


def test_reset_goal_must_be_text(grid_map: GridMap) -> None:
    with pytest.raises(TypeError, match=r"options\['goal'\] must be"):
        NavEnv(grid_map).reset(options={"goal": 103})


def test_float_cell_kinds_are_refused_not_truncated() -> None:
    with pytest.raises(TypeError, match="kinds must be an integer array"):
        GridMap(name="f", kinds=np.array([[0.0, 1.7], [0.0, 0.0]]))
    with pytest.raises(ValueError, match="kinds must be CellKind values"):
        GridMap(name="w", kinds=np.array([[0, 257]]))  # not wrapped round to a wall
    with pytest.raises(TypeError, match="name must be a str"):
        GridMap(name=5, kinds=np.zeros((2, 2), dtype=np.int8))  # type: ignore[arg-type]
    assert GridMap(name="ok", kinds=[[0, 1], [2, 0]]).shape == (2, 2)  # type: ignore[arg-type]


@pytest.mark.parametrize(("kwargs", "needle"), [
    ({"start": (1.5, 1)}, "start must be a .row, col. pair"),
    ({"start": 5}, "start must be a .row, col. pair"),
    ({"goal": 103}, "goal must be a str"),
    ({"command": None}, "command must be a str"),
    ({"seed": 1.0}, "seed must be a whole number or None"),
    ({"view": "3"}, "view must be a whole number or None"),
])
def test_episode_names_the_field(kwargs: dict[str, Any], needle: str) -> None:
    fields = {"start": (1, 1), "goal": "103", "command": "Go to room 103", **kwargs}
    with pytest.raises(TypeError, match=needle):
        Episode(**fields)


def test_an_episode_start_given_as_a_list_is_a_cell() -> None:
    assert Episode(start=[2, 3], goal="1", command="Go to room 1").start == (2, 3)  # type: ignore[arg-type]


def test_label_names_the_field() -> None:
    with pytest.raises(TypeError, match="room must be a str"):
        Label(room=101)  # type: ignore[arg-type]


def test_spl_of_the_issue_is_refused() -> None:
    with pytest.raises(ValueError, match="shortest must be >= 0"):
        spl(True, -5, 3)  # was -1.67


def test_invalid_action_is_one_line_through_the_api_errors() -> None:
    assert issubclass(InvalidActionError, gymnasium.error.InvalidAction)
    from signnav.errors import SignnavError

    assert issubclass(InvalidActionError, SignnavError)
    assert issubclass(ResetNeededError, SignnavError)


def test_a_building_of_levels_takes_six_actions_and_refuses_the_rest() -> None:
    from signnav.world.levels import LevelAction, MultiLevelMap
    from signnav.world.mapfile import load_building

    building = load_building(Path(__file__).resolve().parent / "data" / "maps"
                             / "two-floors.yaml")
    assert isinstance(building, MultiLevelMap)
    env = NavEnv(building, goal="Go to room 202")
    env.reset(seed=0)
    for action in (6, 1.5, "ascend", True):
        with pytest.raises(InvalidActionError, match=r"0-3 .*4 \(ascend\) or 5 \(descend"):
            env.step(action)
    assert env.steps == 0
    env.step(LevelAction.ASCEND)  # a level action is an action here (a bump off a link)
    assert env.steps >= 1


def _calls() -> list[tuple[str, Any, str]]:
    from signnav import (
        EpisodeSet,
        aggregate,
        dumps_map,
        load_episodes,
        loads_map,
        make_policy,
        room_matches,
        save_episodes,
        save_map,
    )
    from signnav.reasoning import make_reasoner
    from signnav.world.mapfile import load_building, loads_building

    return [
        ("load_map(): path", lambda: load_map(5), "a file name"),
        ("load_map(): path", lambda: load_map(None), "a file name"),
        ("load_building(): path", lambda: load_building(b"x.yaml"), "a file name"),
        ("loads_map(): text", lambda: loads_map(5), "the text of a map"),
        ("loads_building(): text", lambda: loads_building(b"format: x"), "the text of a map"),
        ("dumps_map(): grid_map", lambda: dumps_map(5), "a GridMap"),
        ("save_map(): grid_map", lambda: save_map(5, "x.yaml"), "a GridMap"),
        ("load_episodes(): path", lambda: load_episodes(5), "a file name"),
        ("save_episodes(): episodes", lambda: save_episodes([EPISODE], "x.episodes.yaml"),
         "an EpisodeSet"),
        ("save_episodes(): path", lambda: save_episodes(EpisodeSet(episodes=[]), 5),
         "a file name"),
        ("aggregate(): records", lambda: aggregate(5), "an iterable of EpisodeRecord"),
        ("aggregate(): each of records", lambda: aggregate([1]), "an EpisodeRecord"),
        ("room_matches(): label", lambda: room_matches(5, "1"), "a room id"),
        ("room_matches(): goal", lambda: room_matches("1", None), "a room id"),
        ("make_policy(): spec", lambda: make_policy(5), "a method spec"),
        ("make_policy(): setup", lambda: make_policy("ours", 5), "a PolicySetup or None"),
        ("make_reasoner(): name", lambda: make_reasoner(5), "a backend spec"),
    ]


@pytest.mark.parametrize("index", range(len(_calls())))
def test_every_public_entry_point_names_the_argument(index: int, tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)  # nothing is written, and never into the repository
    what, call, wanted = _calls()[index]
    with pytest.raises(TypeError, match=rf"^{re.escape(what)} must be {re.escape(wanted)}"):
        call()
    assert not list(tmp_path.iterdir())


def test_run_episode_names_what_is_no_perception(grid_map: GridMap) -> None:
    with pytest.raises(TypeError, match="run_episode\\(\\): perception must be a spec"):
        run_episode(grid_map, EPISODE, method="frontier", perception=5)


@pytest.mark.parametrize("shape", [5, (3,), (3, 0), (2.0, 3), (True, 3), "ab", None])
def test_agent_memory_names_a_shape_that_is_none(shape: Any) -> None:
    from signnav import AgentMemory

    with pytest.raises(TypeError, match=r"AgentMemory\(\): shape must be \(rows, cols\)"):
        AgentMemory(shape)


def test_agent_memory_takes_a_shape_of_numpy_whole_numbers() -> None:
    from signnav import AgentMemory

    assert AgentMemory((np.int64(3), np.int64(4))).shape == (3, 4)
