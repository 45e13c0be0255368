"""What the generator writes, the parser reads: composed signs parse back to the same
clauses, and every clause of every shipped sign gives the direction the generator meant."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from signnav.buildings.catalog import ENV_NAMES, load_env
from signnav.buildings.checks import check_signs
from signnav.buildings.recipe import load_recipe
from signnav.buildings.signs import (
    RoomDistances,
    compose_sign,
    prefix_blocks,
    sign_groups,
    write_sign,
)
from signnav.text.rooms import parse_room
from signnav.text.signs import DIRECTIONS, SIGN_STYLES, Direction, clause_for, parse_sign
from signnav.world.grid import GridMap, Label

_ACROSS: dict[Direction, tuple[Direction, Direction]] = {
    "up": ("left", "right"), "down": ("left", "right"),
    "left": ("up", "down"), "right": ("up", "down")}


@st.composite
def _signs(draw: st.DrawFn) -> tuple[dict[Direction, list[str]], dict[Direction, Direction | None],
                                     list[str]]:
    """Random rooms (plain, suites, 1-4 digits, maybe one floor prefix) sent random ways."""
    numbers = draw(st.lists(st.one_of(st.integers(1, 60), st.integers(100, 999),
                                      st.integers(1000, 9999)),
                            min_size=1, max_size=25, unique=True))
    rooms: list[str] = []
    for n in numbers:
        # ("2F" alone on a sign reads as the second floor: no suite F of a one- or
        # two-digit number here)
        suites = draw(st.sampled_from(["", "", "AB", "ABCDE", "CFQ" if n >= 100 else "CGQ"]))
        rooms += [f"{n}{s}" for s in suites] if suites else [str(n)]
        if suites and draw(st.booleans()):
            rooms.append(str(n))  # the suite's plain number is a room too
    prefix = draw(st.sampled_from(["", "", "45-", "4-"]))
    rooms = [prefix + r for r in rooms]
    ways = draw(st.lists(st.sampled_from(DIRECTIONS), min_size=len(rooms),
                         max_size=len(rooms)))
    groups: dict[Direction, list[str]] = {d: [] for d in DIRECTIONS}
    for room, way in zip(rooms, ways, strict=True):
        groups[way].append(room)
    thens = {d: draw(st.sampled_from([None, *_ACROSS[d]])) for d in DIRECTIONS}
    return groups, thens, rooms


@settings(max_examples=300, deadline=None)
@given(sign=_signs(), style=st.sampled_from(SIGN_STYLES))
def test_every_composed_sign_parses_back(
    sign: tuple[dict[Direction, list[str]], dict[Direction, Direction | None], list[str]],
    style: str,
) -> None:
    groups, thens, rooms = sign
    text = write_sign(groups, rooms, style, thens=thens, header="Floor 6.")  # type: ignore[arg-type]
    assert text is not None
    # the header is kept as a floor, and gives no room a direction
    assert parse_sign(text)[0].floors == (6,) and not parse_sign(text)[0].rooms
    clauses = [c for c in parse_sign(text) if c.rooms]
    # one parsed clause per written clause (a prefix block is a clause of its own)
    written = sum(len(prefix_blocks(g, rooms)[0]) + bool(prefix_blocks(g, rooms)[1])
                  if style == "prefix" else 1 for g in groups.values() if g)
    assert len(clauses) == written, text
    for way, group in groups.items():
        for room in group:
            clause = clause_for(text, parse_room(room))
            assert clause is not None, (room, text)
            assert clause.direction == way, (room, text)
            assert clause.then == (thens[way] if style == "compound" else None), text
    # no clause names a room of another group
    for clause in clauses:
        named = [r for r in rooms if clause.names(parse_room(r))]
        assert named and all(r in groups[clause.direction] for r in named), (clause, text)  # type: ignore[index]


@pytest.mark.parametrize("name", ENV_NAMES)
def test_every_shipped_clause_gives_the_generators_direction(name: str) -> None:
    m = load_env(name)
    style = load_recipe(_recipe(name)).signs.style
    distances = RoomDistances(m.free, m.rooms)
    for cell, text in m.signs.items():
        groups = sign_groups(distances, cell)
        assert len(parse_sign(text)) == sum(1 for g in groups.values() if g), text
        for way, group in groups.items():
            for room in group:
                clause = clause_for(text, parse_room(room))
                assert clause is not None and clause.direction == way, (name, cell, room, text)
        assert text.endswith(write_sign(groups, list(m.rooms), style) or "")


def _recipe(name: str) -> str:
    from importlib.resources import files
    return str(files("signnav.data") / "envs" / "recipes" / f"{name}.yaml")


@pytest.mark.parametrize("name", ENV_NAMES)
def test_every_style_writes_truthful_signs_that_read_back(name: str) -> None:
    m = load_env(name)
    distances = RoomDistances(m.free, m.rooms)
    rooms = {c: lab for c, lab in m.labels.items() if lab.room}
    for style in SIGN_STYLES:
        labels = dict(rooms)
        for cell in m.signs:
            text = compose_sign(distances, cell, style=style)
            assert text is not None
            labels[cell] = Label(sign=text)
            for way, group in sign_groups(distances, cell).items():
                for room in group:
                    clause = clause_for(text, parse_room(room))
                    assert clause is not None and clause.direction == way, (style, text)
        assert check_signs(GridMap(name, m.kinds, labels, m.defaults), distances) == [], style
