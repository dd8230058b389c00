"""The title card: a picture with a character's name, shown where their video cannot play.

Drawn with numpy and a small built-in 5x7 pixel font, so it needs no fonts, no pygame and no GL,
and it works the same under every video driver.
"""

from __future__ import annotations

import numpy as np

# 5x7 glyphs, rows top to bottom separated by spaces; '#' is ink.
GLYPHS: dict[str, str] = {
    "A": ".###. #...# #...# ##### #...# #...# #...#",
    "B": "####. #...# #...# ####. #...# #...# ####.",
    "C": ".###. #...# #.... #.... #.... #...# .###.",
    "D": "####. #...# #...# #...# #...# #...# ####.",
    "E": "##### #.... #.... ####. #.... #.... #####",
    "F": "##### #.... #.... ####. #.... #.... #....",
    "G": ".###. #...# #.... #.### #...# #...# .####",
    "H": "#...# #...# #...# ##### #...# #...# #...#",
    "I": ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",
    "J": "..### ...#. ...#. ...#. ...#. #..#. .##..",
    "K": "#...# #..#. #.#.. ##... #.#.. #..#. #...#",
    "L": "#.... #.... #.... #.... #.... #.... #####",
    "M": "#...# ##.## #.#.# #.#.# #...# #...# #...#",
    "N": "#...# #...# ##..# #.#.# #..## #...# #...#",
    "O": ".###. #...# #...# #...# #...# #...# .###.",
    "P": "####. #...# #...# ####. #.... #.... #....",
    "Q": ".###. #...# #...# #...# #.#.# #..#. .##.#",
    "R": "####. #...# #...# ####. #.#.. #..#. #...#",
    "S": ".#### #.... #.... .###. ....# ....# ####.",
    "T": "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",
    "U": "#...# #...# #...# #...# #...# #...# .###.",
    "V": "#...# #...# #...# #...# #...# .#.#. ..#..",
    "W": "#...# #...# #...# #.#.# #.#.# #.#.# .#.#.",
    "X": "#...# #...# .#.#. ..#.. .#.#. #...# #...#",
    "Y": "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#..",
    "Z": "##### ....# ...#. ..#.. .#... #.... #####",
    "0": ".###. #...# #..## #.#.# ##..# #...# .###.",
    "1": "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###.",
    "2": ".###. #...# ....# ...#. ..#.. .#... #####",
    "3": "####. ....# ....# .###. ....# ....# ####.",
    "4": "...#. ..##. .#.#. #..#. ##### ...#. ...#.",
    "5": "##### #.... ####. ....# ....# #...# .###.",
    "6": ".###. #.... #.... ####. #...# #...# .###.",
    "7": "##### ....# ...#. ..#.. .#... .#... .#...",
    "8": ".###. #...# #...# .###. #...# #...# .###.",
    "9": ".###. #...# #...# .#### ....# ....# .###.",
    " ": "..... ..... ..... ..... ..... ..... .....",
    "-": "..... ..... ..... .###. ..... ..... .....",
    ".": "..... ..... ..... ..... ..... ..... ..#..",
    "'": "..#.. ..#.. ..... ..... ..... ..... .....",
    "!": "..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#..",
    "?": ".###. #...# ....# ...#. ..#.. ..... ..#..",
}
GLYPH_W, GLYPH_H = 5, 7
Colour = tuple[float, float, float]
CARD_COLOURS: tuple[Colour, Colour] = ((0.15, 0.25, 0.55), (0.95, 0.8, 0.2))  # no kit colours


def text_mask(text: str) -> np.ndarray:
    """The text as a boolean (7, 6 * len - 1) ink mask, one cell per font pixel.

    Letters are shown in capitals; a character the font lacks is drawn as '?'.
    """
    text = text.upper() or " "
    cells = np.zeros((GLYPH_H, len(text) * (GLYPH_W + 1) - 1), dtype=bool)
    for i, char in enumerate(text):
        rows = GLYPHS.get(char, GLYPHS["?"]).split()
        glyph = np.array([[c == "#" for c in row] for row in rows], dtype=bool)
        x = i * (GLYPH_W + 1)
        cells[:, x:x + GLYPH_W] = glyph
    return cells


def _as_bytes(colour: tuple[float, float, float]) -> np.ndarray:
    return np.clip(np.round(np.asarray(colour, dtype=np.float64) * 255.0), 0, 255)


def title_card(name: str, size: tuple[int, int], *,
               primary: Colour = CARD_COLOURS[0],
               secondary: Colour = CARD_COLOURS[1]) -> np.ndarray:
    """An (height, width, 3) uint8 picture: the name in white on the character's colours.

    Colours are 0..1 like the rest of the game. The name is scaled by a whole number so its
    pixels stay square and sharp, as large as fits in 80% of the width.
    """
    width, height = size
    if width < 1 or height < 1:
        raise ValueError(f"title card size must be positive, not {width}x{height}")
    # Background: the primary colour, darkening toward the bottom.
    shade = np.linspace(1.0, 0.45, height)[:, None, None]
    card = np.broadcast_to(_as_bytes(primary) * shade, (height, width, 3)).copy()
    # A band of the secondary colour under the name.
    band_top, band_h = int(height * 0.64), max(1, height // 24)
    card[band_top:band_top + band_h] = _as_bytes(secondary)

    mask = text_mask(name)
    scale = max(1, min(int(width * 0.8) // mask.shape[1], int(height * 0.3) // mask.shape[0]))
    ink = np.kron(mask, np.ones((scale, scale), dtype=bool))
    ink = ink[:height, :width]
    top = max(0, int(height * 0.6) - ink.shape[0])
    left = max(0, (width - ink.shape[1]) // 2)
    shadow = max(1, scale // 3)
    for offset, value in ((shadow, 0), (0, 255)):  # a dark drop shadow, then white letters
        y, x = top + offset, left + offset
        region = card[y:y + ink.shape[0], x:x + ink.shape[1]]
        region[ink[:region.shape[0], :region.shape[1]]] = value
    return card.astype(np.uint8)
