"""The sign grammar's public word lists."""

from __future__ import annotations


def test_direction_words_are_the_words_the_grammar_reads_as_directions() -> None:
    from signnav.text.signs import direction_words, parse_sign

    words = direction_words()
    assert {"left", "westwards", "straight", "ahead", "droite"} <= words
    assert all(w == w.lower() and " " not in w for w in words)
    for word, way in (("left", "left"), ("westwards", "left"), ("droite", "right"),
                      ("north", "up")):
        assert [c.direction for c in parse_sign(f"Rooms 601-615 {word}")] == [way], word
