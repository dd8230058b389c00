"""The title card that stands in for a video: the name, readable, on the character's colours."""

from __future__ import annotations

import numpy as np
import pytest

from game.media.titlecard import GLYPHS, text_mask, title_card


def test_every_glyph_is_five_by_seven():
    for char, rows in GLYPHS.items():
        assert [len(r) for r in rows.split()] == [5] * 7, char


def test_text_is_drawn_in_capitals_and_unknown_letters_as_a_question_mark():
    assert np.array_equal(text_mask("titan"), text_mask("TITAN"))
    assert np.array_equal(text_mask("é"), text_mask("?"))
    assert text_mask("AB").shape == (7, 11)
    assert text_mask("A")[:, 0].tolist() == [False, True, True, True, True, True, True]


def test_the_card_shows_the_name_in_white_on_the_primary_colour():
    card = title_card("Titan", (640, 360), primary=(1.0, 0.0, 0.0), secondary=(0.0, 1.0, 0.0))
    assert card.shape == (360, 640, 3) and card.dtype == np.uint8
    assert card[0, 0].tolist() == [255, 0, 0]  # top row: the full primary colour
    white = np.all(card == 255, axis=-1)
    rows, cols = np.nonzero(white)
    # The name's ink: five letters scaled up, centred across the card.
    scale = min(640 * 8 // 10 // 29, 360 * 3 // 10 // 7)  # 80% of the width, 30% of the height
    assert scale == 15
    assert white.sum() == text_mask("Titan").sum() * scale**2
    assert abs((cols.min() + cols.max()) / 2 - 320) <= 1
    assert np.any(np.all(card == [0, 255, 0], axis=-1))  # the secondary band


def test_different_names_make_different_cards():
    assert not np.array_equal(title_card("Frost", (160, 90)), title_card("Gale", (160, 90)))


def test_a_card_of_no_size_is_refused():
    with pytest.raises(ValueError, match="0x90"):
        title_card("Blitz", (0, 90))
