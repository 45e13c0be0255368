"""Episodes are checked against their map, with the file and line of the one that fails."""

from __future__ import annotations

from pathlib import Path

import pytest

from signnav.errors import EpisodeFormatError
from signnav.evaluation.suite import check_episodes
from signnav.world.episodes import Episode, EpisodeSet, load_episodes
from signnav.world.mapfile import load_map
from tests.helpers import CORRIDOR as MAP


def test_episodes_are_checked_against_their_map_with_file_and_line(tmp_path: Path) -> None:
    grid_map = load_map(MAP)
    path = tmp_path / "corridor.episodes.yaml"

    def check(*lines: str) -> None:
        path.write_text("format: signnav-episodes/1\nepisodes:\n" + "".join(
            f"  - {line}\n" for line in lines), encoding="utf-8")
        check_episodes(grid_map, load_episodes(path))

    good = '{start: [1, 1], goal: "103", command: "Go to room 103"}'
    check(good)
    for bad, needle in [
        ('{start: [1, 1], goal: "101", command: "Go to room 103"}',
         "goal '101' but the command 'Go to room 103' names room '103'"),
        ('{start: [0, 0], goal: "103", command: "Go to room 103"}', "is not a free cell"),
        ('{start: [9, 9], goal: "103", command: "Go to room 103"}', "is outside the 3 x 9"),
        ('{start: [1, 1], goal: "999", command: "Go to room 999"}', "has no room '999'"),
        ('{start: [1, 1], goal: "103", command: "Go somewhere"}', "names no room id"),
    ]:
        with pytest.raises(EpisodeFormatError, match=f"{path.name}:4: .*{needle[:20]}"):
            check(good, bad)
    jsonl = tmp_path / "e.jsonl"
    jsonl.write_text('{"start": [1, 1], "goal": "103", "command": "Go to room 103"}\n\n'
                     '{"start": [1, 1], "goal": "1", "command": "Go to room 103"}\n',
                     encoding="utf-8")
    with pytest.raises(EpisodeFormatError, match=r"e.jsonl:3: goal '1'"):
        check_episodes(grid_map, load_episodes(jsonl))
    bare = EpisodeSet([Episode(start=(1, 1), goal="1", command="Go to room 103")])
    with pytest.raises(EpisodeFormatError, match="<episodes>: episode 0: goal"):
        check_episodes(grid_map, bare)

