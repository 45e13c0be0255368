"""The signnav-map/1 format: golden files, round trips, and every error path."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.errors import MapFormatError
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap, Label, MapDefaults
from signnav.world.mapfile import dumps_map, load_map, loads_map, save_map

GOLDEN = Path(__file__).parents[1] / "data" / "maps" / "golden-canonical.yaml"


def test_issue_example_loads_exactly(corridor_path: Path) -> None:
    m = load_map(corridor_path)
    assert m.name == "Small corridor"
    assert m.shape == (3, 9)
    assert m.kinds[2, 2] == CellKind.DOOR and m.kinds[1, 1] == CellKind.FREE
    assert m.labels[(2, 2)] == Label(room="101")
    assert m.labels[(1, 1)] == Label(sign="Rooms 101-103 to the right")
    assert m.defaults == MapDefaults(view=3, horizon=200, start=(1, 1))


def test_golden_file_is_canonical() -> None:
    text = GOLDEN.read_text()
    assert dumps_map(loads_map(text)) == text


def test_round_trip_keeps_meta_and_labels(tmp_path: Path) -> None:
    m = load_map(GOLDEN)
    save_map(m, tmp_path / "out.yaml")
    again = load_map(tmp_path / "out.yaml")
    assert np.array_equal(again.kinds, m.kinds)
    assert again.labels == m.labels
    assert again.defaults == m.defaults
    assert again.meta == {"frame": {"origin": [0.0, 0.0, 0.0], "resolution": 0.5}}


def test_custom_legend_merges_with_defaults() -> None:
    m = loads_map('format: signnav-map/1\nname: x\ngrid: |\n  #X#\n  #.#\nlegend: {"X": door}\n')
    assert m.kinds[0, 1] == CellKind.DOOR and m.kinds[1, 1] == CellKind.FREE


@st.composite
def grid_maps(draw: st.DrawFn) -> GridMap:
    rows = draw(st.integers(1, 8))
    cols = draw(st.integers(1, 8))
    kinds = np.array(draw(st.lists(st.sampled_from([0, 1, 2]), min_size=rows * cols,
                                   max_size=rows * cols)), dtype=np.int8).reshape(rows, cols)
    cells = draw(st.lists(st.tuples(st.integers(0, rows - 1), st.integers(0, cols - 1)),
                          unique=True, max_size=5))
    text = st.text(alphabet=st.characters(blacklist_categories=["Cs", "Cc"]), min_size=1,
                   max_size=12).filter(str.strip)
    labels = {c: Label(room=draw(st.one_of(st.none(), text)), sign=draw(text)) for c in cells}
    return GridMap(name=draw(text), kinds=kinds, labels=labels)


@settings(max_examples=60, deadline=None)
@given(grid_maps())
def test_dump_load_round_trip_property(m: GridMap) -> None:
    again = loads_map(dumps_map(m))
    assert again.name == m.name
    assert np.array_equal(again.kinds, m.kinds)
    assert again.labels == m.labels


BASE = """format: signnav-map/1
name: Bad
grid: |
  #####
  #...#
  #####
"""


@pytest.mark.parametrize(
    ("text", "line", "needle"),
    [
        (BASE + "colour: red\n", 7, "unknown key 'colour'"),
        (BASE.replace("#...#", "#.x.#"), 5, "character 'x' is not in the legend"),
        (BASE.replace("#...#", "#....#"), 5, "row 1 has 6 cells but row 0 has 5"),
        (BASE + "labels:\n  - {cell: [9, 1], room: '1'}\n", 8, "outside the grid"),
        (BASE + "labels:\n  - {cell: [1, 1], room: 101}\n", 8, "must be a string"),
        (BASE + "labels:\n  - {cell: [1, 1]}\n", 8, "needs 'room', 'sign'"),
        (BASE + "labels:\n  - {cell: [1, 1], room: 'a'}\n  - {cell: [1, 1], sign: 'b'}\n", 9,
         "already has a label"),
        ("format: signnav-map/1\nname: Bad\ngrid: ''\n", 3, "grid is empty"),
        ("format: signnav-map/2\nname: Bad\ngrid: '#'\n", 1, "format must be"),
        ("name: Bad\ngrid: '#'\n", 1, "format must be"),
        ("format: signnav-map/1\ngrid: '#'\n", 1, "missing required key 'name'"),
        (BASE + "defaults: {view: 4}\n", 7, "odd number"),
        (BASE + "defaults: {start: [0, 0]}\n", 7, "not a free cell"),
        (BASE + "legend: {'ab': wall}\n", 7, "one character"),
        (BASE + "extra: [\n", 8, "fix the YAML syntax"),
    ],
)
def test_errors_name_file_line_and_fix(tmp_path: Path, text: str, line: int, needle: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(MapFormatError) as err:
        load_map(path)
    message = str(err.value)
    assert message.startswith(f"{path}:{line}: "), message
    assert needle in message
    assert "\n" not in message


def test_missing_file_is_a_map_error(tmp_path: Path) -> None:
    with pytest.raises(MapFormatError, match="cannot read"):
        load_map(tmp_path / "nope.yaml")
