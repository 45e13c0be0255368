"""Buildings of levels: the map format's ``levels`` and ``links``, the world that moves
along them, and shortest paths that count each ride at its cost."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.errors import ConfigError, GoalError, MapFormatError
from signnav.planning.bfs import shortest_length
from signnav.planning.levels import (
    descend,
    level_distances,
    level_shortest_length,
    wave_distances,
)
from signnav.world.cells import Action
from signnav.world.env import NavEnv
from signnav.world.grid import GridMap
from signnav.world.levels import Level, LevelAction, Link, MultiLevelMap, as_levels
from signnav.world.mapfile import dumps_building, load_building, loads_building, loads_map
from tests.helpers import cli_in_time as cli
from tests.helpers import one_line

TWO = Path(__file__).parents[1] / "data" / "maps" / "two-floors.yaml"


def building() -> MultiLevelMap:
    found = load_building(TWO)
    assert isinstance(found, MultiLevelMap)
    return found


def test_the_example_loads_with_its_levels_and_links() -> None:
    b = building()
    assert b.floors == (1, 2) and b.shape == (4, 9)
    assert b.levels[0].name == "Ground floor" and b.levels[1].title == "Floor 2"
    assert [(lk.kind, lk.cost) for lk in b.links] == [("stairs", 6), ("lift", 3)]
    assert b.links[0].cells == ((0, (1, 7)), (1, (1, 7)))
    assert b.room_levels("202") == [1] and b.room_levels("101") == [0]
    assert b.defaults.start == (1, 4) and b.start_level == 0


def test_a_building_round_trips_canonically() -> None:
    text = dumps_building(building())
    again = loads_building(text)
    assert isinstance(again, MultiLevelMap)
    assert dumps_building(again) == text
    assert again.links == building().links


def test_a_single_floor_file_is_unchanged(corridor_path: Path) -> None:
    text = corridor_path.read_text()
    one = loads_building(text)
    assert isinstance(one, GridMap)
    assert dumps_building(one) == dumps_building(loads_map(text))


def test_load_map_refuses_levels_in_one_line() -> None:
    with pytest.raises(MapFormatError, match="has 2 levels"):
        loads_map(TWO.read_text(), source="b.yaml")


def _with(old: str, new: str) -> str:
    text = TWO.read_text()
    assert old in text
    return text.replace(old, new)


@pytest.mark.parametrize(("text", "needle"), [
    (_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 1, 7], [3, 1, 7]]"),
     "is on floor 3, which the map does not have"),
    (_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 1, 7], [2, 9, 7]]"), "is outside floor 2"),
    (_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 1, 7], [2, 0, 0]]"), "is a wall cell"),
    (_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 1, 7], [1, 1, 6]]"), "two cells on floor 1"),
    (_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 2, 1], [2, 1, 7]]"), "also in link"),
    (_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 1, 7]]"), "two or more floors"),
    (_with("cost: 6", "cost: 0"), "cost is the steps a floor takes"),
    (_with("kind: stairs", "kind: ladder"), "kind"),
    (_with("  - floor: 2\n    grid: |\n      #########",
           "  - floor: 2\n    grid: |\n      ##########"), "every row needs the same length"),
    (_with("  - floor: 2\n    grid: |\n      #########\n",
           "  - floor: 2\n    grid: |\n"), "floor 2 is 3 x 9 cells but floor 1 is 4 x 9"),
    (_with("  - floor: 2\n", "  - floor: 1\n"), "list the levels from the lowest up"),
    (_with("floor: 1}", "floor: 7}"), "defaults.floor 7 is not a floor"),
    (_with("levels:\n", "grid: |\n  #\nlevels:\n"), "keeps each floor's grid"),
])
def test_bad_levels_say_where_and_what(text: str, needle: str) -> None:
    with pytest.raises(MapFormatError, match=needle) as info:
        loads_building(text, source="b.yaml")
    assert str(info.value).startswith("b.yaml:") and "\n" not in str(info.value)


def test_a_link_in_a_single_floor_map_is_refused(corridor_path: Path) -> None:
    text = corridor_path.read_text() + "links: []\n"
    with pytest.raises(MapFormatError, match="a map of one floor has none"):
        loads_building(text)


def test_map_check_of_a_bad_link_is_one_line_exit_2(capsys: pytest.CaptureFixture[str],
                                                    tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(_with("[[1, 1, 7], [2, 1, 7]]", "[[1, 1, 7], [2, 0, 0]]"))
    line = one_line(cli(capsys, "map", "check", str(bad)), needle="is a wall cell")
    assert f"{bad}:" in line


def test_map_check_reports_a_floor_no_link_reaches(capsys: pytest.CaptureFixture[str],
                                                   tmp_path: Path) -> None:
    lonely = tmp_path / "lonely.yaml"
    text = TWO.read_text()
    text = text[:text.index("links:")] + text[text.index("defaults:"):]
    lonely.write_text(text)
    ran = cli(capsys, "map", "check", str(lonely), "--strict")
    assert ran.code == 1
    assert "2 rooms cannot be reached from the start by any stairs or lift: 201, 202" in ran.err
    ok = cli(capsys, "map", "check", str(TWO), "--strict")
    assert ok.code == 0 and "2 levels (floors 1, 2)" in ok.out


# -- the world ----------------------------------------------------------------------------
def test_the_env_observes_the_current_level_and_rides_links() -> None:
    env = NavEnv(building(), goal="Go to room 202")
    obs, info = env.reset(seed=0, options={"start": (2, 2)})
    assert obs["level"] == 0 and info["floor"] == 1
    assert [item["kind"] for item in obs["links"]] == ["lift"]
    assert env.action_space.n == 6
    obs, reward, *_ = env.step(LevelAction.ASCEND)  # not on the lift: a bump
    assert obs["level"] == 0 and reward == -1.0 and env.steps == 1
    env.step(Action.LEFT)
    obs, reward, terminated, _, info = env.step(LevelAction.ASCEND)
    assert obs["level"] == 1 and info["floor"] == 2 and reward == -3.0 and env.steps == 5
    assert tuple(obs["position"]) == (2, 1) and not terminated
    obs, reward, *_ = env.step(LevelAction.ASCEND)  # the top of the lift
    assert obs["level"] == 1 and env.steps == 6
    obs, *_ = env.step(LevelAction.DESCEND)
    assert obs["level"] == 0 and env.steps == 9


def test_the_env_starts_on_the_floor_asked() -> None:
    env = NavEnv(building(), goal="Go to room 101")
    obs, info = env.reset(seed=0, options={"start": (1, 4), "floor": 2})
    assert obs["level"] == 1 and info["floor"] == 2
    with pytest.raises(ConfigError, match="floor 5 is not a floor"):
        env.reset(options={"floor": 5})


def test_a_goal_on_no_level_is_a_goal_error() -> None:
    env = NavEnv(building(), goal="Go to room 303")
    with pytest.raises(GoalError, match="has no room '303'"):
        env.reset(seed=0)


def test_gymnasium_checks_the_multi_level_env() -> None:
    check_env(NavEnv(building(), goal="Go to room 202"), skip_render_check=True)


def test_a_single_floor_env_has_no_level_keys(corridor_path: Path) -> None:
    from signnav.world.mapfile import load_map

    env = NavEnv(load_map(corridor_path), goal="103")
    obs, info = env.reset(seed=0)
    assert "level" not in obs and "links" not in obs and "floor" not in info
    assert env.action_space.n == 4
    with pytest.raises(ConfigError, match="action must be 0-3"):
        env.step(4)


# -- planning -----------------------------------------------------------------------------
def test_rides_count_at_their_cost() -> None:
    b = building()
    goal = b.goal_mask("202")
    # the lift (4 steps to it, 3 up, 4 on floor 2) beats the stairs (3, 6 up, 3)
    assert level_shortest_length(b.free, b.links, (0, (1, 4)), goal) == 4 + 3 + 4
    dist = level_distances(b.free, b.links, [(0, (1, 4))])
    assert dist[1][1, 7] == 3 + 6  # by stairs from (1, 4): 3 steps, 6 up


def test_the_oracle_path_has_the_shortest_length() -> None:
    b = building()
    env = NavEnv(b, goal="Go to room 202")
    env.reset(seed=0, options={"start": (1, 4)})
    targets = np.argwhere(env.goal_masks)
    dist = level_distances(b.free, b.links, [(int(lv), (int(r), int(c)))
                                             for lv, r, c in targets])
    while not env.at_goal:
        move = descend(dist, b.link_index, b.links, env.level, env.position)
        assert move is not None
        env.step(move)
    assert env.steps == level_shortest_length(b.free, b.links, (0, (1, 4)), env.goal_masks)


@st.composite
def floors(draw: st.DrawFn) -> np.ndarray:
    rows, cols = draw(st.integers(2, 9)), draw(st.integers(2, 9))
    cells = draw(st.lists(st.booleans(), min_size=rows * cols, max_size=rows * cols))
    return np.array(cells, dtype=bool).reshape(rows, cols)


@settings(max_examples=60, deadline=None)
@given(floors(), st.data())
def test_one_level_is_breadth_first_search(free: np.ndarray, data: st.DataObject) -> None:
    cells = [(int(r), int(c)) for r, c in np.argwhere(free)]
    if not cells:
        return
    start = data.draw(st.sampled_from(cells))
    goal = np.zeros_like(free)
    goal[data.draw(st.sampled_from(cells))] = True
    assert level_shortest_length(free[None], [], (0, start), goal[None]) == \
        shortest_length(free, start, goal)


@settings(max_examples=60, deadline=None)
@given(floors(), st.data())
def test_late_seeds_are_the_nearest_seed_plus_its_start(free: np.ndarray,
                                                        data: st.DataObject) -> None:
    from signnav.planning.bfs import bfs_distances

    cells = [(int(r), int(c)) for r, c in np.argwhere(free)]
    if not cells:
        return
    seeds = data.draw(st.dictionaries(st.sampled_from(cells), st.integers(0, 6), min_size=1,
                                      max_size=4))
    want = np.full(free.shape, -1)
    for cell, at in seeds.items():
        d = bfs_distances(free, [cell])
        d = np.where(d >= 0, d + at, -1)
        want = np.where((want < 0) | ((d >= 0) & (d < want)), d, want)
    assert np.array_equal(wave_distances(free, seeds), want)


def test_as_levels_views_a_floor_as_a_building_of_one(corridor_path: Path) -> None:
    from signnav.world.mapfile import load_map

    one = as_levels(load_map(corridor_path))
    assert len(one.levels) == 1 and one.links == () and one.floors == (1,)


def test_a_building_refuses_levels_of_two_sizes() -> None:
    a = GridMap(name="a", kinds=np.zeros((2, 2), dtype=np.int8))
    b = GridMap(name="b", kinds=np.zeros((3, 2), dtype=np.int8))
    with pytest.raises(ValueError, match="same size"):
        MultiLevelMap(name="x", levels=(Level(1, a), Level(2, b)))
    with pytest.raises(ValueError, match="not a free cell"):
        MultiLevelMap(name="x", levels=(Level(1, a), Level(2, a)),
                      links=(Link("lift", 2, ((0, (0, 0)), (1, (5, 5)))),))


def test_an_episodes_file_keeps_each_start_floor(tmp_path: Path) -> None:
    from signnav.world.episodes import Episode, EpisodeSet, load_episodes, save_episodes

    eps = EpisodeSet([Episode(start=(1, 2), goal="214", command="Go to 214", floor=2),
                      Episode(start=(3, 4), goal="101", command="Go to 101")], map="b")
    for name in ("e.yaml", "e.jsonl"):
        save_episodes(eps, tmp_path / name)
        back = load_episodes(tmp_path / name)
        assert [e.floor for e in back.episodes] == [2, None]
        assert [e.start for e in back.episodes] == [(1, 2), (3, 4)]
