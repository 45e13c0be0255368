"""Sign text: reading, writing, and the truthful-sign check."""

from __future__ import annotations

import numpy as np

from signnav.buildings.checks import check_reachable, check_signs
from signnav.buildings.signs import RoomDistances, compose_sign
from signnav.text.rooms import room_key
from signnav.text.signs import format_rooms, parse_sign, rooms_named
from signnav.world.cells import CellKind
from signnav.world.grid import GridMap, Label, MapDefaults
from signnav.world.mapfile import loads_map


def _named(text: str, rooms: list[str]) -> list[list[str]]:
    return [rooms_named(c, rooms) for c in parse_sign(text)]


def test_parses_the_papers_spot_signs() -> None:
    text = ("Rooms 607-609, 611-615, 621 to the right; "
            "Rooms 631-633, 641, 646 to the left.")
    rooms = ["607", "608", "609", "610", "611", "615", "621", "631", "633", "641", "646"]
    assert [c.direction for c in parse_sign(text)] == ["right", "left"]
    assert _named(text, rooms) == [["607", "608", "609", "611", "615", "621"],
                                   ["631", "633", "641", "646"]]
    assert parse_sign("Rooms 607-609, 611-615, 621, 631-633, 644-646 upwards.")[0].direction == "up"
    assert [c.direction for c in parse_sign("Rooms 1-7 down. Rooms 8-13 up.")] == ["down", "up"]


def test_parses_arrows_and_suffixes_and_skips_headers() -> None:
    text = "Elevators. <- 101-115 | 600A-600C, 641L -> | v 7 | ^ 9"
    assert [c.direction for c in parse_sign(text)] == ["left", "right", "down", "up"]
    assert _named(text, ["600A", "600B", "600C", "641L", "7"])[1] == \
        ["600A", "600B", "600C", "641L"]


def test_ranges_name_rooms_by_number_and_suffix() -> None:
    rooms = ["600A", "600B", "617", "600C", "601", "45-621", "622"]
    assert _named("600A-600C ->", rooms) == [["600A", "600B", "600C"]]
    assert _named("601-621 ->", rooms) == [["617", "601", "45-621"]]
    assert _named("621 ->", rooms) == [["45-621"]]
    assert room_key("45-641L") == (641, "L")


def test_format_rooms_makes_ranges_within_families() -> None:
    all_rooms = ["600A", "600B", "600C", "601", "602", "603", "605", "701", "702", "703"]
    group = ["600A", "600B", "600C", "601", "602", "603", "701", "702", "703"]
    assert format_rooms(group, all_rooms) == "600A-600C, 601-603, 701-703"
    assert format_rooms(["601", "603"], all_rooms) == "601, 603"
    # a suite range would also name room 600 (the suite), so its rooms are listed
    assert format_rooms(group, [*all_rooms, "600"]) == "600A, 600B, 600C, 601-603, 701-703"
    text = format_rooms(group, all_rooms)
    assert sorted(_named(text + " ->", all_rooms)[0]) == sorted(group)


CORRIDOR = """\
format: signnav-map/1
name: corridor
grid: |
  #D#D#D#D#
  #.......#
  #########
labels:
  - {cell: [0, 1], room: "101"}
  - {cell: [0, 3], room: "103"}
  - {cell: [0, 5], room: "105"}
  - {cell: [0, 7], room: "107"}
  - {cell: [1, 4], sign: "Rooms 101, 103 to the left; Rooms 105, 107 to the right."}
defaults: {start: [1, 4]}
"""


def test_truthful_sign_passes_and_lying_sign_is_caught() -> None:
    m = loads_map(CORRIDOR)
    assert check_signs(m) == [] and check_reachable(m) == []
    labels = dict(m.labels)
    labels[(1, 4)] = Label(sign="Room 101 to the right; Room 999 up.")
    liar = GridMap("liar", m.kinds, labels, m.defaults)
    problems = check_signs(liar)
    assert any("sends room 101 right" in p for p in problems)
    assert any("lacks" in p for p in problems)


def test_unreachable_room_is_reported() -> None:
    kinds = np.array(loads_map(CORRIDOR).kinds)
    kinds[1, 6] = CellKind.WALL
    m = GridMap("cut", kinds, {(0, 7): Label(room="107")}, MapDefaults(start=(1, 1)))
    assert check_reachable(m) == ["room 107 at [0, 7] cannot be reached from [1, 1]"]


def test_composed_sign_is_truthful_in_every_style() -> None:
    m = loads_map(CORRIDOR)
    dist = RoomDistances(m.free, m.rooms)
    for style in ("words", "short", "arrows"):
        text = compose_sign(dist, (1, 2), style=style)  # type: ignore[arg-type]
        assert text is not None
        signed = GridMap("s", m.kinds, {**{c: lab for c, lab in m.labels.items() if lab.room},
                                        (1, 2): Label(sign=text)}, m.defaults)
        assert check_signs(signed) == [], text
    assert compose_sign(dist, (1, 2), style="words") == \
        "Room 101 to the left; Rooms 103-107 to the right."
