"""Arrows and bars found by their shape: on plates set in the building fonts, light on
dark and dark on light, and never in the letters of words or ids."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from signnav.perception.engines import TextLine
from signnav.perception.glyphs import find_glyphs, mask_glyphs, merge_glyphs
from signnav.perception.reader import plate_text
from signnav.text.signs import parse_sign
from signnav.world.plates import PlateStyle, plate_lines, plate_texture

DARK = PlateStyle(font="DejaVu Sans", plate=(20, 20, 20), text=(240, 240, 240),
                  room_glyph_m=0.07, sign_glyph_m=0.08, room_words="ROOM id", mount="door",
                  gloss=0.0)
LIGHT = dataclasses.replace(DARK, plate=(226, 226, 220), text=(30, 30, 30))


def plate(text: str, style: PlateStyle, kind: str = "sign") -> np.ndarray:
    """The plate with a margin of wall round it, as a crop of the reader's shows it."""
    tex = np.asarray(plate_texture(plate_lines(text, kind, style), kind, style))
    return np.pad(tex, ((12, 12), (12, 12), (0, 0)), constant_values=190)


def kinds(crop: np.ndarray) -> list[str]:
    return sorted(g.kind for g in find_glyphs(crop))


@pytest.mark.parametrize("font", ["DejaVu Sans", "DejaVu Sans Bold", "DejaVu Serif",
                                  "DejaVu Sans Mono", "STIX General"])
@pytest.mark.parametrize("style", [DARK, LIGHT])
def test_unicode_arrows_and_bars_are_found_in_every_font(font: str, style: PlateStyle) -> None:
    crop = plate("↓ 805-809 | ↑ 826-832 | ← 844-854", dataclasses.replace(style, font=font))
    found = kinds(crop)
    assert [k for k in found if k != "bar"] == ["down", "left", "up"], found


@pytest.mark.parametrize("font", ["DejaVu Sans", "DejaVu Sans Bold", "DejaVu Sans Mono"])
def test_ascii_arrows_and_chevrons_are_found(font: str) -> None:
    crop = plate("705-710 -> | ^ 726-738 | <- 747-757", dataclasses.replace(LIGHT, font=font))
    assert [k for k in kinds(crop) if k != "bar"] == ["left", "right", "up"]


@pytest.mark.parametrize("text", ["Rooms 601-615 to the left", "Lifts to level 4 via the hall",
                                  "Rooms 101-116 upwards", "Room 711 to the right"])
def test_letters_in_words_are_not_glyphs(text: str) -> None:
    for style in (DARK, LIGHT):
        assert find_glyphs(plate(text, style)) == [], text


@pytest.mark.parametrize("room", ["1134", "B-12", "45-621", "600A", "111"])
def test_room_ids_have_no_glyphs(room: str) -> None:
    for style in (DARK, LIGHT):
        assert [g for g in find_glyphs(plate(room, style, "room")) if g.kind != "bar"] == []


def test_masked_glyphs_are_gone_and_come_back_in_their_places() -> None:
    crop = plate("← 844-854", DARK)
    glyphs = find_glyphs(crop)
    (arrow,) = glyphs
    masked = mask_glyphs(crop, glyphs)
    x0, y0, x1, y1 = arrow.box
    assert crop[y0:y1, x0:x1].max() > 200 and masked[y0:y1, x0:x1].max() < 60
    assert np.array_equal(masked[:, x1 + 4:], crop[:, x1 + 4:])  # the digits untouched
    # A recogniser that read the whole line, the arrow's place left blank.
    line = TextLine((x0 - 2, y0 - 4, crop.shape[1] - 14, y1 + 4), "844-854", 0.95)
    text, conf = plate_text(merge_glyphs([line], glyphs))
    assert [c.direction for c in parse_sign(text)] == ["left"], text
    assert 0.9 <= conf <= 0.95


def test_a_line_with_a_glyph_inside_is_cut_at_its_space() -> None:
    glyph = find_glyphs(plate("805-809 →", LIGHT))[0]
    x0, y0, x1, y1 = glyph.box
    w = x1 - x0
    # "601-610 [->] 620-630" read as one line, the glyph in the middle.
    line = TextLine((x0 - 7 * w, y0, x1 + 7 * w, y1), "601-610 620-630", 0.9)
    pieces = merge_glyphs([line], [glyph])
    assert [p.text for p in sorted(pieces, key=lambda p: p.box[0])] == \
        ["601-610", "→", "620-630"]
