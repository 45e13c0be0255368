"""A sign faces a way: ``facing`` in ``signnav-map/1`` (optional, per sign label), read and
written by the map file, set by the generator, seen by the agent; and ``map check``
warns about room ids that no command can name."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from signnav.buildings.catalog import ENV_NAMES, load_env
from signnav.buildings.checks import unnameable_rooms
from signnav.cli import main
from signnav.errors import MapFormatError
from signnav.planning.bfs import bfs_distances
from signnav.vocabulary import DIRECTIONS, OPPOSITE, STEPS
from signnav.world.env import NavEnv
from signnav.world.grid import Label
from signnav.world.mapfile import dumps_map, loads_map

MAP = """\
format: signnav-map/1
name: facing
grid: |
  #######
  #.....#
  ##D#D##
labels:
  - {{cell: [2, 2], room: "{room}"}}
  - {{cell: [2, 4], room: "1A-105"}}
  - {{cell: [1, 1], sign: "Rooms 1A-105 straight ahead"{facing}}}
defaults: {{start: [1, 1]}}
"""


def text(facing: str = ", facing: right", room: str = "101") -> str:
    return MAP.format(facing=facing, room=room)


def test_facing_is_read_written_and_round_trips() -> None:
    m = loads_map(text())
    assert m.labels[(1, 1)].facing == "right"
    assert m.labels[(2, 4)].facing is None
    again = dumps_map(m)
    assert "facing: right" in again and loads_map(again).labels == m.labels
    assert loads_map(text(facing="")).labels[(1, 1)].facing is None


@pytest.mark.parametrize(("facing", "message"), [
    (", facing: sideways", "facing must be one of up, down, left, right"),
    (", facing: North", "facing must be one of up, down, left, right"),
    (", facing: 3", "labels.2.facing"),
])
def test_a_facing_that_is_not_a_direction_is_an_error_with_its_line(facing: str,
                                                                    message: str) -> None:
    with pytest.raises(MapFormatError, match=message) as err:
        loads_map(text(facing=facing), source="m.yaml")
    assert str(err.value).startswith("m.yaml:10:")


def test_only_a_sign_has_a_facing() -> None:
    bad = text().replace('room: "101"}', 'room: "101", facing: up}')
    with pytest.raises(MapFormatError, match="only a sign has a facing"):
        loads_map(bad)
    with pytest.raises(ValueError, match="only a sign"):
        Label(room="101", facing="up")


def test_the_agent_sees_a_signs_facing() -> None:
    env = NavEnv(loads_map(text()), view=3)
    obs, _ = env.reset(seed=0)
    seen = {tuple(int(v) for v in lab["cell"]): lab for lab in obs["labels"]}
    assert seen[(1, 1)]["facing"] == "right"
    assert env.observation_space["labels"].feature_space["facing"].contains("right")


@pytest.mark.parametrize("name", ENV_NAMES)
def test_every_generated_sign_faces_the_way_a_reader_from_the_lobby_walks(name: str) -> None:
    m = load_env(name)
    lobby = m.defaults.start
    assert lobby is not None
    dist = bfs_distances(m.free, [lobby])
    for cell, label in m.labels.items():
        if label.sign is None:
            continue
        assert label.facing in DIRECTIONS, (name, cell)
        if cell == lobby:
            continue
        back = STEPS[OPPOSITE[label.facing]]
        behind = (cell[0] + back[0], cell[1] + back[1])
        assert dist[behind] == dist[cell] - 1, (name, cell, label.facing)


def test_map_check_warns_about_ids_no_command_can_name(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(text(room="Lobby"), encoding="utf-8")
    assert main(["map", "check", str(path), "--json"]) == 0
    out, err = capsys.readouterr()
    warnings = json.loads(out)["warnings"]
    assert warnings == unnameable_rooms(loads_map(text(room="Lobby")))
    assert len(warnings) == 1  # 1A-105 is a real id that a command names
    assert main(["map", "check", str(path)]) == 0  # on stderr without --json
    out, err = capsys.readouterr()
    assert "room id 'Lobby' at [2, 2] cannot be a goal" in err and out.startswith("ok")


def test_no_shipped_room_id_is_unnameable() -> None:
    for name in ENV_NAMES:
        assert unnameable_rooms(load_env(name)) == [], name


@pytest.mark.parametrize(("sign", "message"), [
    ('"  "', "sign text is empty"),
    ('"\\u0000\\u0001\\u0002\\u0003 x"', "looks like binary data"),
    ('"\\u0007\\u0008 \\u001b"', "looks like binary data"),
    ('"' + "x" * 501 + '"', "at most 500"),
])
def test_bad_sign_text_is_one_line_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                          sign: str, message: str) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(text().replace('"Rooms 1A-105 straight ahead"', sign), encoding="utf-8")
    assert main(["map", "check", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_predict_json_shows_each_signs_readings_and_weights(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(text(facing=""), encoding="utf-8")
    assert main(["predict", "--map", str(path), "--at", "1,1", "--goal", "1A-105",
                 "--view", "3", "--json"]) == 0
    (sign,) = json.loads(capsys.readouterr().out)["signs"]
    assert sign["cell"] == [1, 1] and sign["sure"] is False
    assert {(r["direction"], r["weight"]) for r in sign["readings"]} == \
        {("left", 0.5), ("right", 0.5)}  # the corridor's axis, either way
    path.write_text(text(), encoding="utf-8")
    assert main(["predict", "--map", str(path), "--at", "1,1", "--goal", "1A-105",
                 "--view", "3", "--json"]) == 0
    (sign,) = json.loads(capsys.readouterr().out)["signs"]
    assert sign["sure"] is True and sign["readings"] == [
        {"direction": "right", "then": None, "weight": 1.0}]
