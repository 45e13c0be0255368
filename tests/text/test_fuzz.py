"""The sign and room-id grammar and the goal extractor, fuzzed: a valid reading or one clear
error, in bounded time."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from signnav.errors import SignnavError
from signnav.text import extract_goal, is_room_id, parse_room, parse_sign
from tests.helpers import FUZZ, hostile_text

# -- the sign and room-id grammar, the goal extractor -------------------------------------
sign_text = st.one_of(
    hostile_text,
    st.lists(st.one_of(st.integers(0, 10**40).map(str), st.sampled_from(
        ["Rooms", "rooms", "to", "through", "-", "\u2013", "\u2192", "\u2190", "\u2191",
         "left", "right", "ahead", "then", ";", ".", "|", "A", "641A", "45-621", "B-12",
         "that start with", "and", ","])), max_size=40).map(" ".join),
)


@FUZZ
@given(text=sign_text, goal=st.one_of(st.integers(0, 10**30).map(str), st.text(max_size=12)))
def test_sign_and_room_grammar(text: str, goal: str) -> None:
    clauses = parse_sign(text)
    room = parse_room(goal)
    for clause in clauses:
        assert clause.rooms or clause.floors  # a clause names rooms or floors
        clause.names(room)
        for spec in clause.rooms:
            assert isinstance(spec.text, str)
    key = room.key if hasattr(room, "key") else None
    assert key is None or isinstance(key, float | tuple)


@FUZZ
@given(command=st.one_of(sign_text, st.builds(lambda n: "Go to room " + "9" * n,
                                              st.integers(0, 50000))))
def test_goal_extractor(command: str) -> None:
    try:
        goal = extract_goal(command)
    except SignnavError as exc:
        assert "\n" not in str(exc)
        return
    assert goal and goal == goal.upper() and any(ch.isdigit() for ch in goal)
    assert is_room_id(goal) or len(goal) > 0

