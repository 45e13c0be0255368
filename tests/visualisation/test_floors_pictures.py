"""Pictures of an episode in a building of levels: the capture keeps each level apart, a
frame is of the agent's level with its floor, and ``signnav run`` draws them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from signnav.evaluation.runner import run_episode
from signnav.visualisation.capture import EpisodeCapture
from signnav.world.episodes import Episode
from signnav.world.levels import MultiLevelMap
from signnav.world.mapfile import load_building
from tests.helpers import cli, one_error

TWO = Path(__file__).parents[1] / "data" / "maps" / "two-floors.yaml"
EPISODE = Episode(start=(1, 4), goal="202", command="Go to room 202", floor=1)


def building() -> MultiLevelMap:
    found = load_building(TWO)
    assert isinstance(found, MultiLevelMap)
    return found


def captured(method: str = "signnav") -> tuple[MultiLevelMap, EpisodeCapture, list[int],
                                               list[tuple[int, int]]]:
    b = building()
    capture = EpisodeCapture()
    record = run_episode(b, EPISODE, method=method, view=3, observer=capture)
    assert record.success and record.extra["levels"][-1] == 1
    return b, capture, record.extra["levels"], record.path


@pytest.mark.parametrize("method", ["signnav", "frontier"])
def test_each_frame_is_of_the_level_the_agent_decided_on(method: str) -> None:
    b, capture, levels, path = captured(method)
    frames = capture.frames(path, capture.available(), levels)
    assert {f.level for f in frames} == {0, 1}
    for f in frames:
        assert f.floor == b.floors[f.level] and f.where == f"floor {f.floor}"
        # the frame's labels are its level's only: floor 1 shows 10x ids, floor 2 20x
        rooms = {str(lab.room) for lab in f.labels.values() if lab.room}
        assert all(r.startswith(str(f.floor)) for r in rooms), (f.step, rooms)
        # the path drawn is of the agent's visit to that level, ending where it stood
        last = max(i for i in range(min(f.step, len(path) - 1) + 1) if levels[i] == f.level)
        first = last
        while first > 0 and levels[first - 1] == f.level:
            first -= 1
        assert f.path == path[first:last + 1] and f.position == path[last]
    # a level's seen grid is its own: the first frame on floor 2 has not seen floor 1's
    # whole corridor, though the last frame on floor 1 had
    first_up = next(f for f in frames if f.level == 1)
    last_down = [f for f in frames if f.level == 0][-1]
    assert (first_up.occupancy >= 0).sum() < (last_down.occupancy >= 0).sum()


def test_without_levels_the_path_is_the_episode_prefix() -> None:
    _, capture, _, path = captured()
    frames = capture.frames(path, [1, capture.steps])
    assert frames[-1].path == path[:capture.steps + 1]
    with pytest.raises(ValueError, match="levels has 2 entries"):
        capture.frames(path, [1], [0, 1])


def _run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    return cli(capsys, "run", "--map", str(TWO), "--goal", "Go to room 202", "--view", "3",
               *args)


def test_run_draws_a_building(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pic, fig, gif = tmp_path / "p.png", tmp_path / "f.png", tmp_path / "a.gif"
    code, out, err = _run(capsys, "--floor", "1", "--json", "--picture", str(pic),
                          "--figure", str(fig), "--animation", str(gif))
    assert code == 0, err
    record = json.loads(out)
    assert record["success"] and record["extra"]["levels"][0] == 0
    assert record["extra"]["levels"][-1] == 1
    for path in (pic, fig, gif):
        assert path.stat().st_size > 0, path
    # the picture has one panel a level: it is wider than it is tall, as two maps side by
    # side of a 4 x 9 floor are
    with Image.open(pic) as im:
        assert im.width > im.height
    with Image.open(gif) as im:
        assert im.n_frames >= 2


def test_run_starts_on_the_floor_asked(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "--floor", "2", "--json")
    assert code == 0, err
    record = json.loads(out)
    assert set(record["extra"]["levels"]) == {1} and record["extra"]["rides"] == 0


@pytest.mark.parametrize(("args", "match"), [
    (["--floor", "9"], "--floor 9 is not a floor of 'two floors' (its floors: 1, 2)"),
    (["--floor", "2", "--start", "0,0"], "is not a free cell"),
])
def test_run_bad_floors_are_one_line(capsys: pytest.CaptureFixture[str], args: list[str],
                                     match: str) -> None:
    code, _, err = _run(capsys, *args)
    assert match in one_error(code, err)


def test_a_floor_on_a_single_floor_map_is_one_line(capsys: pytest.CaptureFixture[str]
                                                   ) -> None:
    code, _, err = cli(capsys, "run", "--env", "small-h-shape", "--episode", "0",
                       "--floor", "2")
    assert "has one floor" in one_error(code, err)


def test_the_building_picture_marks_each_level(tmp_path: Path) -> None:
    from signnav.visualisation.episode import building_episode_figure

    b = building()
    record = run_episode(b, EPISODE, method="oracle")
    fig = building_episode_figure(b, record.path, record.extra["levels"], goal="202")
    try:
        titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
        assert titles == ["Ground floor", "Floor 2 (goal)"]
        # each panel carries its stairs and lift marks, and the path walked on it
        for ax in fig.axes[:2]:
            marks = {t.get_text() for t in ax.texts}
            assert {"=", "L"} <= marks
            assert any(len(line.get_xdata()) > 1 for line in ax.lines)
    finally:
        from matplotlib import pyplot as plt

        plt.close(fig)
    with pytest.raises(ValueError, match="levels has"):
        building_episode_figure(b, record.path, [0], goal="202")
    assert np.asarray(record.extra["levels"]).max() == 1
