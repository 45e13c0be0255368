"""Sign text as OCR reads it (``--text-noise``): what was damaged is read back where the
damage leaves one reading, and a reading read with doubt may be repaired, with its doubt.
"""

from __future__ import annotations

import pytest

from signnav.text.rooms import fold_ocr, parse_room
from signnav.text.signs import clause_for, read_sign, repairs


def _ways(text: str, goal: str) -> list[tuple[str, float]]:
    clause = clause_for(text, parse_room(goal))
    return [] if clause is None else [(w.heading, w.weight) for w in clause.ways]


@pytest.mark.parametrize(("text", "goal", "want"), [
    ("Rooms9-15rght.", "12", "right"),  # both spaces lost round the range
    ("Room 109-114to the ight.", "110", "right"),
    ("Rooms 105, 106tothe ight", "106", "right"),
    ("Rms101-110 left", "105", "left"),
    ("ROOMS101-110 LEFT", "105", "left"),  # a long word in capitals
    ("Rooms 800A-800Kto the left.", "800K", "left"),  # a suite, then a word
    ("Rooms 9--15 right,", "12", "right"),  # a doubled dash
])
def test_spaces_ocr_lost_and_characters_it_doubled_are_read_back(
        text: str, goal: str, want: str) -> None:
    assert _ways(text, goal) == [(want, 1.0)]


@pytest.mark.parametrize(("text", "rooms", "floors"), [
    ("Rooms 3xx up", "300-399", ()), ("Room AB12 left", "AB12", ()),
    ("Rooms 100s left", "100-199", ()), ("Room 641A left", "641A", ()),
    ("Stairs to L2 up", "", (2,)), ("Lift to 2nd floor, 3rd floor left", "", (2, 3)),
])
def test_ids_floors_and_series_keep_their_letters(text: str, rooms: str,
                                                  floors: tuple[int, ...]) -> None:
    # no space is put between a block's capitals, an ordinal or a series and its number
    (clause,) = read_sign(text)
    assert ",".join(spec.text for spec in clause.rooms) == rooms and clause.floors == floors
    if "AB12" in text:
        assert clause.rooms[0].low.block == "AB"


@pytest.mark.parametrize(("text", "want"), [
    ("Rooms 101-I06 up", "Rooms 101-106 up"),  # a capital I before digits only
    ("Rooms 1-G left", "Rooms 1-6 left"),  # a lone letter at a range's end
    ("Rooms I-6 left", "Rooms 1-6 left"),
    ("Rooms 9-1S right", "Rooms 9-15 right"),  # only the digit makes it run upward
    ("Rooms 600A-B, 641S, 7-10, B2-14", "Rooms 600A-B, 641S, 7-10, B2-14"),  # real ids
])
def test_a_letter_ocr_read_for_a_digit_at_a_range_is_the_digit(text: str, want: str) -> None:
    assert fold_ocr(text) == want


@pytest.mark.parametrize(("word", "want"), [
    ("rht", "right"), ("rgt", "right"), ("Ieft", "left"), ("rlght", "right"),
])
def test_a_direction_word_misread_by_two_letters_or_a_lookalike_still_gives_its_way(
        word: str, want: str) -> None:
    assert [w.heading for c in read_sign(f"Rooms 9, 10 {word}.") for w in c.ways] == [want]


@pytest.mark.parametrize("word", ["lift", "bind", "wards", "node", "hint"])
def test_a_word_is_not_taken_for_a_misread_direction(word: str) -> None:
    # two letters dropped only where no vowel is left; a lookalike only as a whole word
    assert not [w for c in read_sign(f"Rooms 9, 10 {word}") for w in c.ways]


def test_a_number_the_sign_makes_implausible_may_be_a_range_that_lost_its_dash() -> None:
    assert repairs("Rooms 1-6 left. Rooms 915 right.") == (
        ("Rooms 1-6 left. Rooms 915 right.", 0.5), ("Rooms 1-6 left. Rooms 9-15 right.", 0.5))
    assert dict(repairs("Rooms 101106 up; Rooms 109-114 right"))[
        "Rooms 101-106 up; Rooms 109-114 right"] == 0.5
    # a number as wide as the sign's others stands as read
    for plain in ("Rooms 16 left. Rooms 9-15 right.", "Rooms 13, 14 down"):
        assert repairs(plain) == ((plain, 1.0),)


def test_a_range_no_sign_writes_is_repaired_from_the_signs_other_numbers() -> None:
    # the low end lost: from just above the sign's highest number below the high end
    assert dict(repairs("Rooms 1-8 left. Rooms -11 up. Rooms 13-15 down."))[
        "Rooms 1-8 left. Rooms 9-11 up. Rooms 13-15 down."] == 0.5
    # falling: a digit the low end doubled; else the high end lost one (put back)
    assert dict(repairs("Rooms 1088-110 left"))["Rooms 108-110 left"] == 0.5
    assert dict(repairs("Rooms 101-16 up; Rooms 108-110 left"))[
        "Rooms 101-106 up; Rooms 108-110 left"] == 0.5
    assert dict(repairs("Rooms 1-3 up. Rooms 7-1 right."))["Rooms 1-3 up. Rooms 7-19 right."] \
        == 0.5
    # an id with a block is no range
    assert repairs("Rooms 45-601 to 45-621 left; Rooms 45-701-45-710 up") == (
        ("Rooms 45-601 to 45-621 left; Rooms 45-701-45-710 up", 1.0),)
    for text in ("Rooms 1-6 left. Rooms 915 right.", "Rooms 1088-110 left"):
        assert sum(p for _, p in repairs(text)) == pytest.approx(1.0)


@pytest.mark.parametrize(("word", "want"), [
    ("dowwards", "down"),  # a letter dropped and one doubled
    ("downwrs", "down"),  # two dropped from a long word, six or more left
    ("thleft", "left"),  # joining words OCR garbled, run into it
])
def test_a_long_direction_word_damaged_twice_still_gives_its_way(word: str, want: str) -> None:
    assert [w.heading for c in read_sign(f"Rooms 9, 10 {word}.") for w in c.ways] == [want]


@pytest.mark.parametrize("word", ["onwards", "outward", "cleft", "bright"])
def test_words_of_their_own_near_a_direction_word_give_no_way(word: str) -> None:
    assert not [w for c in read_sign(f"Rooms 9, 10 {word}") for w in c.ways]


@pytest.mark.parametrize(("text", "want"), [
    # a comma read as a full stop between numbers, digits read as letters in a list
    ("Rooms 7. 8 right.", "Rooms 7, 8 right."),
    ("Rooms 9, IO left.", "Rooms 9, 10 left."),
    ("Rooms 1, 2 up. Rooms 3, 1Z left.", "Rooms 1, 2 up. Rooms 3, 12 left."),
    # what is left of a direction word cut short after the rooms
    ("Rooms 1-5, 12 u. Room 6 right.", "Rooms 1-5, 12 up. Room 6 right."),
    # a range OCR damaged: its high end lost, a doubled digit, a block it never had
    ("Rooms 1- up. Rooms 4-6 down.", "Rooms 1-3 up. Rooms 4-6 down."),
    ("Rooms 101-1088 left; Rooms 109-114 down", "Rooms 101-108 left; Rooms 109-114 down"),
    ("Rooms 301-315 up; Rooms 37-329 down", "Rooms 301-315 up; Rooms 317-329 down"),
])
def test_more_damage_no_sign_is_written_with_is_repaired(text: str, want: str) -> None:
    assert dict(repairs(text)).get(want) == 0.5


@pytest.mark.parametrize("text", [
    "Rooms 641A, 1Z left",  # a suite where another id has one
    "Rooms 45-601, 45-621 left; Rooms 4-108, 4-120 up",  # ids with a block
    "Rooms 102-110 -> 112-118",  # an arrow is no lost high end
])
def test_what_signs_are_written_with_is_not_repaired(text: str) -> None:
    assert repairs(text) == ((text, 1.0),)
