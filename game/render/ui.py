"""Screen-space layout: HUD, menus, pause overlay, results, effects and the F3 debug lines.

Everything 2D is a list of quads in pixels on a `Canvas`. This module decides where every panel
and string goes and at what size, and imports no OpenGL: text is measured with pygame.font (it
works under SDL's dummy driver), so the null renderer lays out the same screens and counts text
that would be cut (`Canvas.cut`, the headless summary's `hud_overflow`). game.render.batch's
UiBatch is the Canvas whose quads name real textures and reach the screen.

Text always fits: a label is shrunk to its box (by default what is left of the screen from its
anchor) down to MIN_TEXT_PX, and `paragraph` wraps onto lines first; a string that still does
not fit is drawn as it is and counted in `cut`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace

import numpy as np
import pygame

from game.frame import FLASH_TIME, HudView, MenuView, PowerBadge

ACCENT = (1.0, 0.78, 0.15, 1.0)
PANEL = (0.02, 0.04, 0.09, 0.78)
WHITE = (1.0, 1.0, 1.0, 1.0)
SHADOW = (0.0, 0.0, 0.0, 0.6)
GOAL_DOT = (0.25, 0.9, 0.35, 1.0)
MISS_DOT = (0.95, 0.22, 0.2, 1.0)
TODO_DOT = (0.55, 0.58, 0.65, 0.55)
GOAL_BANNER = (1.0, 0.86, 0.18)  # gold: the ball is in
MISS_BANNER = (0.35, 0.78, 1.0)  # ice blue: saved, post, wide, over
REFUSED = (0.95, 0.2, 0.18)
MIN_TEXT_PX = 9  # a label shrinks to fit its box, never below this
BANNER_IN = 0.28  # s of the banner's entrance
BANNER_TOP = 160  # 720p units: the banner starts below the scoreboard and its power badges


def disc_pixels(size: int = 64) -> np.ndarray:
    """A white disc with a soft edge (RGBA), the dots' and glows' one image."""
    y, x = np.mgrid[0:size, 0:size]
    r = np.hypot(x - (size - 1) / 2, y - (size - 1) / 2) / (size / 2)
    alpha = np.clip((1.0 - r) * size / 2, 0.0, 1.0)
    pixels = np.full((size, size, 4), 255, dtype=np.uint8)
    pixels[..., 3] = (alpha * 255).astype(np.uint8)
    return pixels


class Metrics:
    """The game's fonts (DejaVu Sans, else pygame's own) and the size strings take in them."""

    def __init__(self) -> None:
        if not pygame.font.get_init():
            pygame.font.init()
        self._fonts: dict[tuple[int, bool], pygame.font.Font] = {}
        self._sizes: dict[tuple[str, int, bool], tuple[int, int]] = {}

    def font(self, size: int, bold: bool = False) -> pygame.font.Font:
        key = (size, bold)
        if key not in self._fonts:
            name = pygame.font.match_font("dejavusans", bold=bold)
            font = pygame.font.Font(name, size) if name else pygame.font.Font(None, size)
            if bold and not name:
                font.set_bold(True)
            self._fonts[key] = font
        return self._fonts[key]

    def size(self, text: str, px: int, bold: bool = False) -> tuple[int, int]:
        """(width, height) in pixels of `text` rendered at px (what font.render would make)."""
        key = (text, px, bold)
        got = self._sizes.get(key)
        if got is None:
            if len(self._sizes) > 8192:  # measured strings come and go (timers): stay small
                self._sizes.clear()
            got = self._sizes[key] = self.font(px, bold).size(text or " ")
        return got


@dataclass
class TextBox:
    """Where one string was drawn, in pixels, and whether it had to be cut."""

    text: str
    x0: float
    y0: float
    x1: float
    y1: float
    cut: bool = False


class Canvas:
    """Quads in pixels (top-left origin) for one frame's screen layer, with every text box.

    A plain Canvas only records (the null renderer's layouts, tests); UiBatch fills in textures.
    """

    def __init__(self, text: Metrics | None = None) -> None:
        self.text = text if text is not None else Metrics()
        self.solid_texture = 0
        self.white_uv = (0.0, 0.0, 0.0, 0.0)
        self.disc_uv = (0.0, 0.0, 0.0, 0.0)
        self._quads: list[tuple] = []
        self.boxes: list[TextBox] = []
        self.width = 1
        self.height = 1

    # -- building ------------------------------------------------------------------------
    def begin(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self._quads = []
        self.boxes = []

    def mark(self) -> tuple[int, int]:
        """Where the next quad and box go: with since(), what one layout added (for reuse)."""
        return len(self._quads), len(self.boxes)

    def since(self, mark: tuple[int, int]) -> tuple[list[tuple], list[TextBox]]:
        return self._quads[mark[0]:], self.boxes[mark[1]:]

    def extend(self, laid_out: tuple[list[tuple], list[TextBox]]) -> None:
        """Quads and boxes laid out on an earlier frame, added again as they were."""
        self._quads.extend(laid_out[0])
        self.boxes.extend(laid_out[1])

    @property
    def cut(self) -> list[TextBox]:
        """The strings drawn so far this frame that did not fit (0 is the goal)."""
        return [b for b in self.boxes if b.cut]

    @property
    def scale(self) -> float:
        return self.height / 720.0

    def text_px(self, size: float) -> int:
        """A label's font size in pixels at this screen's scale (MIN_TEXT_PX at the least)."""
        return max(MIN_TEXT_PX, int(round(size * self.scale)))

    def rect(self, x0: float, y0: float, x1: float, y1: float, colour, texture: int | None = None,
             uv=(0.0, 0.0, 1.0, 1.0)) -> None:
        """A quad; with no texture, solid colour (the atlas's white, whatever uv says)."""
        if not texture:
            texture, uv = self.solid_texture, self.white_uv
        self._quads.append((x0, y0, x1, y1, *uv, *colour, texture))

    def disc(self, cx: float, cy: float, r: float, colour) -> None:
        self.rect(cx - r, cy - r, cx + r, cy + r, colour, self.solid_texture, self.disc_uv)

    def frame_rect(self, x0: float, y0: float, x1: float, y1: float, t: float, colour) -> None:
        """The outline of a rectangle, t pixels thick."""
        self.rect(x0, y0, x1, y0 + t, colour)
        self.rect(x0, y1 - t, x1, y1, colour)
        self.rect(x0, y0 + t, x0 + t, y1 - t, colour)
        self.rect(x1 - t, y0 + t, x1, y1 - t, colour)

    def room(self, x: float, align: str) -> float:
        """How wide a label anchored at x with this alignment may be and stay on screen."""
        margin = 4.0 * self.scale
        if align == "center":
            return 2.0 * max(0.0, min(x, self.width - x) - margin)
        if align == "right":
            return max(0.0, x - margin)
        return max(0.0, self.width - x - margin)

    def fit(self, text: str, size: float, max_width: float, bold: bool = False) -> int:
        """The largest font px, at most size's, at which text is no wider than max_width."""
        px = self.text_px(size)
        w = self.text.size(text, px, bold)[0]
        while w > max_width and px > MIN_TEXT_PX:
            px = max(MIN_TEXT_PX, min(px - 1, int(px * max_width / w)))
            w = self.text.size(text, px, bold)[0]
        return px

    def label(self, text: str, x: float, y: float, size: float, colour=WHITE,
              align: str = "left", bold: bool = False, shadow: bool = True,
              max_width: float | None = None, zoom: float = 1.0,
              px: int | None = None) -> tuple[float, float]:
        """Text with its top at y; x is its left, centre or right edge. Returns (w, h) drawn.

        It shrinks to max_width (and always to the screen's room from x); zoom scales the quad
        about its anchor without a new texture (an entrance animation). px: a size already fitted.
        """
        room = self.room(x, align)
        limit = room if max_width is None else min(max_width, room)
        if px is None:
            px = self.fit(text, size, limit, bold)
        w, h = self.text.size(text, px, bold)
        cut = w > limit + 0.5
        w, h = w * zoom, h * zoom
        if align == "center":
            x -= w / 2
        elif align == "right":
            x -= w
        y0 = y - (zoom - 1.0) * h / zoom / 2  # grow about the line's middle
        x0, x1, y1 = x, x + w, y0 + h
        cut = cut or y0 < -0.5 or y1 > self.height + 0.5 or x0 < -0.5 or x1 > self.width + 0.5
        self.boxes.append(TextBox(text, x0, y0, x1, y1, cut))
        self._text_quad(text, px, bold, x0, y0, x1, y1, colour,
                        max(1.0, px / 16) if shadow else None)
        return w, h

    def paragraph(self, text: str, x: float, y: float, size: float, max_width: float,
                  max_lines: int = 2, colour=WHITE, align: str = "left", bold: bool = False,
                  shadow: bool = True, max_height: float | None = None, backing=None,
                  ) -> tuple[float, float]:
        """Text on one line if it fits at its size, else wrapped onto at most max_lines lines
        of max_width (and max_height in all), shrinking as it must. `backing`: a colour for a
        panel behind the lines (16 px either side, 4 above and below, scaled). Returns
        (widest, height)."""
        lines, px = self.wrap(text, size, max_width, max_lines, bold, max_height)
        if backing is not None and lines:
            wide = max(self.text.size(line, px, bold)[0] for line in lines)
            tall = len(lines) * self.text.size("Ag", px, bold)[1]
            x0 = {"left": x, "right": x - wide}.get(align, x - wide / 2)
            pad = 16 * self.scale
            self.rect(x0 - pad, y - pad / 4, x0 + wide + pad, y + tall + pad / 4, backing)
        widest, top = 0.0, y
        for line in lines:
            w, h = self.label(line, x, top, size, colour, align, bold, shadow, max_width, px=px)
            widest, top = max(widest, w), top + h
        return widest, top - y

    def wrap(self, text: str, size: float, max_width: float, max_lines: int = 2,
             bold: bool = False, max_height: float | None = None) -> tuple[list[str], int]:
        """The lines (at most max_lines) text breaks into at the largest px that fits."""
        px = self.text_px(size)
        words = [w for w in re.split(r"[ \t\r\n]+", text) if w]  # not at no-break spaces
        while True:
            lines: list[str] = []
            for word in words:
                if lines and self.text.size(f"{lines[-1]} {word}", px, bold)[0] <= max_width:
                    lines[-1] = f"{lines[-1]} {word}"
                else:
                    lines.append(word)
            tall = max_height is not None and len(lines) * self.text.size(
                "Ag", px, bold)[1] > max_height + 0.5
            fits = len(lines) <= max_lines and not tall and all(
                self.text.size(line, px, bold)[0] <= max_width for line in lines)
            if fits:
                break
            if px <= MIN_TEXT_PX:  # smallest size: a word longer than the line is broken,
                broken = [piece for word in words  # if that makes the text fit
                          for piece in self._pieces(word, px, bold, max_width)]
                if broken != words:
                    again, _ = self.wrap(" ".join(broken), 0.0,  # 0: MIN_TEXT_PX
                                         max_width, max_lines, bold, max_height)
                    if len(again) <= max_lines and all(
                            self.text.size(line, px, bold)[0] <= max_width for line in again):
                        return again, px
                break
            px = max(MIN_TEXT_PX, int(px * 0.92))
        if len(lines) > max_lines:  # nothing smaller is allowed: the last line takes the rest
            lines = lines[:max_lines - 1] + [" ".join(lines[max_lines - 1:])]
        return lines or [""], px

    def _pieces(self, word: str, px: int, bold: bool, max_width: float) -> list[str]:
        """`word` as it is when it fits max_width at px, else broken into hyphenated pieces
        that do (a name of one 30-letter word in a narrow column)."""
        if self.text.size(word, px, bold)[0] <= max_width or len(word) < 2:
            return [word]
        pieces, rest = [], word
        while rest:
            n = len(rest)
            while n > 1 and self.text.size(rest[:n] + ("-" if n < len(rest) else ""), px,
                                           bold)[0] > max_width:
                n -= 1
            pieces.append(rest[:n] + ("-" if n < len(rest) else ""))
            rest = rest[n:]
        return pieces

    def _text_quad(self, text: str, px: int, bold: bool, x0: float, y0: float, x1: float,
                   y1: float, colour, shadow_offset: float | None) -> None:
        """The string's quad (a plain Canvas has no textures: the quad names none)."""
        self._quads.append((x0, y0, x1, y1, 0.0, 0.0, 0.0, 0.0, *colour, 0))


# -- layouts ---------------------------------------------------------------------------------

SCOREBOARD_HALF = 300  # half the scoreboard's width, in 720p units
NAME_ROOM = 222  # a name's room between the score box and the scoreboard's edge, same units


def draw_hud(ui: Canvas, hud: HudView, aim_px: tuple[float, float] | None, replay: bool,
             time: float) -> None:
    """Scoreboard with kick dots and power badges, the turn line, the power and spin meters,
    the result banner, the power-up toast, an idle countdown and any message."""
    s, w, h = ui.scale, ui.width, ui.height
    cx = w / 2
    top = 14 * s
    half = SCOREBOARD_HALF * s
    ui.rect(cx - half, top, cx + half, top + 84 * s, PANEL)
    ui.rect(cx - half, top, cx + half, top + 3 * s, ACCENT)
    ui.rect(cx - 52 * s, top + 12 * s, cx + 52 * s, top + 58 * s, (0.95, 0.95, 0.97, 1.0))
    for side, anchor, align in ((0, cx - 70 * s, "right"), (1, cx + 70 * s, "left")):
        ui.paragraph(hud.names[side], anchor, top + 10 * s, 22, NAME_ROOM * s, 3, align=align,
                     bold=True, max_height=42 * s)
    ui.label(f"{hud.score[0]} - {hud.score[1]}", cx, top + 15 * s, 30,
             colour=(0.05, 0.07, 0.15, 1.0), align="center", bold=True, shadow=False,
             max_width=96 * s)
    for side, kicks in enumerate(hud.kicks):
        slots = max(5, len(kicks))
        kicks = kicks[-slots:]
        step = min(22 * s, (NAME_ROOM - 4) * s / slots)  # sudden death: the dots close up
        r = min(8 * s, step * 0.4)
        for i in range(slots):
            if i < len(kicks):
                colour = GOAL_DOT if kicks[i] == "goal" else MISS_DOT
            else:
                colour = TODO_DOT
            if side == 0:
                x = cx - 80 * s - (slots - 1 - i) * step
            else:
                x = cx + 80 * s + i * step
            ui.disc(x, top + 62 * s, r, colour)
    for side, badge in enumerate(hud.badges):
        if badge is not None:
            draw_badge(ui, badge, side, top + 90 * s, time)
    if hud.turn:
        px = ui.fit(hud.turn, 24, 0.9 * w)
        tw = ui.text.size(hud.turn, px)[0]
        ui.rect(cx - tw / 2 - 18 * s, h - 64 * s, cx + tw / 2 + 18 * s, h - 22 * s, PANEL)
        ui.label(hud.turn, cx, h - 60 * s, 24, align="center", px=px)
    if hud.power is not None:
        _power_meter(ui, float(hud.power), float(hud.spin))
    if aim_px is not None:
        ax, ay = aim_px
        for dx0, dy0, dx1, dy1 in ((-14, -1.5, -5, 1.5), (5, -1.5, 14, 1.5),
                                   (-1.5, -14, 1.5, -5), (-1.5, 5, 1.5, 14)):
            ui.rect(ax + dx0 * s, ay + dy0 * s, ax + dx1 * s, ay + dy1 * s, ACCENT)
    below = h * 0.17  # where the message goes: under the badges, or under the banner
    if any(badge is not None for badge in hud.badges):
        below = max(below, top + 142 * s)
    if hud.banner:
        below = draw_banner(ui, hud.banner, hud.banner_detail, hud.banner_kind,
                            float(hud.banner_age)) + 10 * s
    if hud.message:
        glow = 0.85 + 0.15 * math.sin(time * 6.0)  # pulse the colour, not the size: one texture
        size = 34.0 if replay or hud.banner else 48.0  # a replay's line is a hint, not a shout
        room = 0.9 * w
        if hud.toast and not hud.banner:  # keep clear of the toast's box on the right
            room = min(room, w - 2 * (min(330 * s, w * 0.36) + 32 * s))
        ui.paragraph(hud.message, cx, below, size, room, 2, backing=PANEL,  # busy crowd behind
                     colour=(ACCENT[0], ACCENT[1] * glow, ACCENT[2], 1), align="center",
                     bold=True)
    if hud.progress is not None:  # a clip export running in the background
        _progress_bar(ui, cx, 200 * s, below + 48 * s, hud.progress)
    if hud.toast and not hud.banner:  # under the badges; the kick's result replaces it
        draw_toast(ui, hud.toast, top + 150 * s)
    if hud.countdown is not None:
        draw_countdown(ui, float(hud.countdown))
    if replay:
        blink = 1.0 if (time % 1.0) < 0.6 else 0.25
        ui.rect(24 * s, 24 * s, 168 * s, 64 * s, PANEL)
        ui.disc(44 * s, 44 * s, 8 * s, (0.95, 0.15, 0.15, blink))
        ui.label("REPLAY", 60 * s, 30 * s, 24, bold=True, max_width=104 * s)


BANNER_STILL = 0.5  # s: from here on the banner no longer moves


def settled(hud: HudView) -> HudView:
    """The HUD with its timers rounded to what can be seen: the banner still after its entrance,
    flashes in 1/20 s steps, cooldowns in tenths (as printed), the countdown per ring light.
    Same picture; a renderer that lays out only what changed then does so at most 20 times a
    second instead of every frame while a timer runs."""
    badges = tuple(None if b is None else replace(
        b, cooldown=math.ceil(b.cooldown * 10 - 1e-6) / 10,
        flash_age=min(FLASH_TIME, math.floor(b.flash_age * 20) / 20) if b.flash else 0.0)
        for b in hud.badges)
    countdown = None if hud.countdown is None else math.ceil(hud.countdown * 12 - 1e-6) / 12
    age = float(hud.banner_age)
    return replace(hud, badges=badges, countdown=countdown,
                   banner_age=age if age < BANNER_STILL else BANNER_STILL)


def _ease_out(t: float) -> float:
    t = min(max(t, 0.0), 1.0)
    return 1.0 - (1.0 - t) ** 3


def draw_banner(ui: Canvas, text: str, detail: str, kind: str, age: float) -> float:
    """The result of a kick, large, across the upper screen (over the crossbar, not the goal
    mouth): a band sweeps in, the word pops in with a little overshoot. Returns its bottom."""
    s, w, h = ui.scale, ui.width, ui.height
    cx = w / 2
    colour = GOAL_BANNER if kind == "goal" else MISS_BANNER
    t = _ease_out(age / BANNER_IN)
    y0 = max(h * 0.2, BANNER_TOP * s)  # under the scoreboard and its badges
    size = 88.0
    px = ui.fit(text, size, 0.8 * w, bold=True)
    word_h = ui.text.size(text, px, True)[1]
    detail_px = ui.fit(detail, 30, 0.86 * w) if detail else 0
    detail_h = ui.text.size(detail, detail_px)[1] if detail else 0
    y1 = y0 + word_h + detail_h + 18 * s
    reach = (w / 2) * t  # the band grows from the middle out
    ui.rect(cx - reach, y0 - 6 * s, cx + reach, y1, (0.0, 0.02, 0.06, 0.62 * t))
    ui.rect(cx - reach, y0 - 6 * s, cx + reach, y0 - 2 * s, (*colour, t))
    ui.rect(cx - reach, y1 - 4 * s, cx + reach, y1, (*colour, t))
    if age < 0.45:  # a flash of the banner's colour as it lands
        ui.rect(0, y0 - 6 * s, w, y1, (*colour, 0.35 * (1.0 - age / 0.45)))
    pop = age / BANNER_IN
    zoom = 0.55 + 0.6 * _ease_out(pop) if pop < 1.0 else 1.0 + 0.1 * max(
        0.0, 1.0 - (pop - 1.0) * 3.0) * math.sin(min(pop - 1.0, 0.34) * 9.2)
    ui.label(text, cx, y0, size, colour=(*colour, min(1.0, 0.25 + t)), align="center",
             bold=True, zoom=min(zoom, 1.1), px=px)
    if detail:
        ui.label(detail, cx, y0 + word_h + 4 * s, 30, colour=(1.0, 1.0, 1.0, t),
                 align="center", px=detail_px)
    return y1


STATUS_WORDS = {"ready": "READY", "on": "ON", "spent": "NONE LEFT", "idle": ""}
STATUS_COLOURS = {"ready": (0.3, 0.95, 0.4), "cooling": (1.0, 0.62, 0.15), "on": ACCENT[:3],
                  "spent": (0.55, 0.58, 0.65), "idle": (0.45, 0.48, 0.55)}


def badge_status(badge: PowerBadge) -> str:
    """The badge's second line: READY / 2.1 s / ON / NONE LEFT (empty while idle)."""
    if badge.status == "cooling":
        return f"{max(badge.cooldown, 0.0):.1f} s"
    return STATUS_WORDS.get(badge.status, badge.status.upper())


def draw_badge(ui: Canvas, badge: PowerBadge, side: int, y: float, time: float) -> None:
    """A player's special power under their half of the scoreboard: its name, the uses left as
    pips, a status line and, after a press, a flash (gold: used; red with the reason: refused)."""
    s, w = ui.scale, ui.width
    cx = w / 2
    x0, x1 = (cx - SCOREBOARD_HALF * s, cx - 6 * s) if side == 0 else (
        cx + 6 * s, cx + SCOREBOARD_HALF * s)
    y1 = y + 48 * s
    idle = badge.status == "idle"
    colour = STATUS_COLOURS.get(badge.status, WHITE[:3])
    ui.rect(x0, y, x1, y1, (PANEL[0], PANEL[1], PANEL[2], 0.5 if idle else PANEL[3]))
    stripe = (x0, x0 + 5 * s) if side == 0 else (x1 - 5 * s, x1)
    ui.rect(stripe[0], y, stripe[1], y1, (*colour, 1.0))
    fade = 1.0 - min(max(badge.flash_age / FLASH_TIME, 0.0), 1.0) if badge.flash else 0.0
    if fade > 0.0:
        flash = ACCENT[:3] if badge.flash == "used" else REFUSED
        ui.rect(x0, y, x1, y1, (*flash, 0.35 * fade))
        ui.frame_rect(x0 - 3 * s * fade, y - 3 * s * fade, x1 + 3 * s * fade,
                      y1 + 3 * s * fade, max(1.0, 3 * s), (*flash, fade))
    text = (0.7, 0.72, 0.78, 1.0) if idle else WHITE
    inner0, inner1 = x0 + 14 * s, x1 - 12 * s
    pip_room = 86 * s
    name_x = inner0 if side == 0 else inner1
    ui.paragraph(badge.name or "Power", name_x, y + 3 * s, 18, inner1 - inner0, 2,
                 colour=text, align="left" if side == 0 else "right", bold=True,
                 max_height=23 * s)
    status = badge_status(badge)
    refused = badge.flash == "refused" and fade > 0.0
    if refused and badge.reason:  # why the press did nothing, in the status line's place
        status = badge.reason
    if refused:
        status_colour = (1.0, 0.55, 0.5, 1.0)
    elif badge.status == "on":
        pulse = 0.7 + 0.3 * math.sin(time * 10.0)
        status_colour = (colour[0], colour[1] * pulse, colour[2], 1.0)
    else:
        status_colour = (*colour, 0.8 if idle else 1.0)
    if status:
        ui.label(status, name_x, y + 27 * s, 15, colour=status_colour, bold=True,
                 align="left" if side == 0 else "right", max_width=inner1 - inner0 - pip_room)
    if badge.status == "cooling" and not refused:  # a bar that empties with the cooldown
        bx0 = inner0 + 60 * s if side == 0 else inner1 - 60 * s - 70 * s
        fill = min(max(badge.cooldown / 5.0, 0.0), 1.0)
        ui.rect(bx0, y + 32 * s, bx0 + 70 * s, y + 38 * s, (1, 1, 1, 0.15))
        ui.rect(bx0, y + 32 * s, bx0 + 70 * s * fill, y + 38 * s, (*colour, 1.0))
    # the uses: a pip each (up to five), else a number; unlimited shows as "any"
    px0 = inner1 - pip_room + 8 * s if side == 0 else inner0
    if badge.uses_left is None:
        ui.label("any", px0 + pip_room - 8 * s if side == 0 else px0, y + 27 * s, 15,
                 colour=text, align="right" if side == 0 else "left", max_width=pip_room)
    elif badge.uses_left <= 5:
        for i in range(5):
            on = i < badge.uses_left
            x = px0 + (i + 0.5) * 15 * s
            ui.disc(x, y + 36 * s, 5.5 * s, (*colour, 1.0) if on else TODO_DOT)
    else:
        ui.label(f"x{badge.uses_left}", px0 + pip_room - 8 * s if side == 0 else px0,
                 y + 27 * s, 15, colour=text, bold=True,
                 align="right" if side == 0 else "left", max_width=pip_room)


TOAST_LINES = 4


def draw_toast(ui: Canvas, text: str, y: float) -> None:
    """A power-up's announcement in a box of its own, right of the scoreboard's column."""
    s, w = ui.scale, ui.width
    box_w = min(330 * s, w * 0.36)
    x1 = w - 16 * s
    x0 = x1 - box_w
    caption_h = ui.text.size("POWER-UP", ui.fit("POWER-UP", 14, box_w, True), True)[1]
    lines, px = ui.wrap(text, 20, box_w - 30 * s, TOAST_LINES, bold=True)
    line_h = ui.text.size("Ag", px, True)[1]
    y1 = y + 12 * s + caption_h + line_h * len(lines) + 8 * s
    ui.rect(x0, y, x1, y1, PANEL)
    ui.rect(x0, y, x0 + 5 * s, y1, ACCENT)
    ui.label("POWER-UP", x0 + 18 * s, y + 6 * s, 14, colour=ACCENT, bold=True,
             max_width=box_w - 30 * s)
    ui.paragraph(text, x0 + 18 * s, y + 8 * s + caption_h, 20, box_w - 30 * s, TOAST_LINES,
                 bold=True)


def draw_countdown(ui: Canvas, seconds: float) -> None:
    """The last seconds before an idle player's kick is taken for them: a big number in a
    ring of twelve lights that go out as the second runs down."""
    s, w, h = ui.scale, ui.width, ui.height
    cx, cy = w / 2, h - 170 * s
    number = max(1, math.ceil(seconds - 1e-6))
    part = seconds - (number - 1)  # 1 .. 0 within this second
    r = 58 * s
    ui.disc(cx, cy, r, (0.02, 0.04, 0.09, 0.8))
    lit = int(math.ceil(12 * min(max(part, 0.0), 1.0)))
    for i in range(12):
        a = -math.pi / 2 + i * math.tau / 12
        colour = (1.0, 0.35, 0.2, 1.0) if i < lit else (0.4, 0.4, 0.45, 0.5)
        ui.disc(cx + math.cos(a) * (r + 9 * s), cy + math.sin(a) * (r + 9 * s), 5 * s, colour)
    px = ui.fit("3", 84, 2 * r, True)
    nh = ui.text.size(str(number), px, True)[1]
    ui.label(str(number), cx, cy - nh / 2, 84, colour=(1.0, 0.9, 0.3, 1.0), align="center",
             bold=True, px=px)
    ui.label("AUTO KICK", cx, cy + r + 18 * s, 16, colour=(1.0, 0.8, 0.6, 1.0), align="center",
             bold=True)


def _progress_bar(ui: Canvas, cx: float, half: float, top: float, progress: float) -> None:
    """A bar 2 * half wide centred on cx, filled to `progress` (clamped to 0..1)."""
    s = ui.scale
    p = min(max(float(progress), 0.0), 1.0)
    ui.rect(cx - half, top, cx + half, top + 14 * s, PANEL)
    ui.rect(cx - half + 2 * s, top + 2 * s, cx - half + 2 * s + (2 * half - 4 * s) * p,
            top + 12 * s, ACCENT)


def _power_meter(ui: Canvas, power: float, spin: float) -> None:
    s, h = ui.scale, ui.height
    x0, x1 = 40 * s, 68 * s
    y1, y0 = h - 90 * s, h - 330 * s
    ui.rect(x0 - 4 * s, y0 - 4 * s, x1 + 4 * s, y1 + 4 * s, PANEL)
    p = min(max(power, 0.0), 1.0)
    steps = 24
    for i in range(int(round(p * steps))):
        t = i / (steps - 1)
        colour = (min(1.0, 2 * t), min(1.0, 2 * (1 - t)) * 0.9 + 0.1, 0.15, 1.0)
        ya = y1 - (i + 1) * (y1 - y0) / steps + 1.5 * s
        yb = y1 - i * (y1 - y0) / steps
        ui.rect(x0, ya, x1, yb, colour)
    ui.label("POWER", (x0 + x1) / 2, y1 + 8 * s, 16, align="center", bold=True)
    # spin: a bar under the meter with a marker
    sx0, sx1, sy = 20 * s, 88 * s, y1 + 36 * s
    ui.rect(sx0, sy, sx1, sy + 8 * s, PANEL)
    mx = (sx0 + sx1) / 2 + min(max(spin, -1.0), 1.0) * (sx1 - sx0) / 2
    ui.rect(mx - 3 * s, sy - 4 * s, mx + 3 * s, sy + 12 * s, ACCENT)
    ui.label("SPIN", (sx0 + sx1) / 2, sy + 14 * s, 14, align="center")


def draw_menu(ui: Canvas, menu: MenuView, left: float | None = None,
              below_hud: bool = False, right: float | None = None) -> None:
    """A title, a column of items with the selected one highlighted, subtitle and footer.

    below_hud: a scoreboard sits at the top (results), so the title starts under it.
    right: nothing of the menu may pass this x (character select's preview panel).
    """
    s, w, h = ui.scale, ui.width, ui.height
    cx = w / 2 if left is None else left
    edge = min(cx, (w if right is None else right) - cx)  # room each side of the centre line
    top = 112 * s if below_hud else h * 0.12
    title_w = 2 * edge - 16 * s
    _, title_h = ui.label(menu.title, cx, top, 64, colour=ACCENT, align="center", bold=True,
                          max_width=title_w)
    y_sub = top + max(82 * s, title_h + 4 * s)
    sub_h = 0.0
    if menu.subtitle:
        _, sub_h = ui.paragraph(menu.subtitle, cx, y_sub, 24, title_w, 2, align="center")
    y = max(h * 0.36, top + 130 * s, y_sub + sub_h + 20 * s)
    row = 54 * s
    # a long list (settings) scrolls with the selection instead of running off the screen,
    # and the panel is as wide as its widest line
    reserve = 100 if menu.hints else 70  # the hint bar along the bottom takes its own room
    fits = max(3, int((h - y - reserve * s) // row))
    first = 0
    if len(menu.items) > fits:
        first = min(max(0, menu.selected - fits // 2), len(menu.items) - fits)
    items = list(enumerate(menu.items))[first:first + fits]
    px = ui.text_px(30)
    widest = max((ui.text.size(item, px, True)[0] for _, item in items), default=0)
    half = min(max(230 * s, widest / 2 + 20 * s), edge - 14 * s)
    rows = max(len(items), 1)
    ui.rect(cx - half - 12 * s, y - 16 * s, cx + half + 12 * s, y + row * rows + 4 * s, PANEL)
    if first > 0:
        ui.rect(cx - 30 * s, y - 12 * s, cx + 30 * s, y - 8 * s, ACCENT)  # more above
    if first + len(items) < len(menu.items):
        ui.rect(cx - 30 * s, y + row * rows - 4 * s, cx + 30 * s, y + row * rows, ACCENT)
    for i, item in items:
        chosen = i == menu.selected
        i -= first
        if chosen:
            ui.rect(cx - half, y + i * row, cx + half, y + i * row + row - 8 * s,
                    (ACCENT[0], ACCENT[1], ACCENT[2], 0.92))
        colour = (0.05, 0.06, 0.12, 1.0) if chosen else WHITE
        ui.label(item, cx, y + i * row + 6 * s, 30, colour=colour, align="center",
                 bold=chosen, shadow=not chosen, max_width=2 * half - 16 * s)
    if menu.progress is not None:  # the loading screen's bar
        _progress_bar(ui, cx, half, y + row * rows + 56 * s, menu.progress)
    if menu.footer:  # just under the items, so it never sits on the HUD's bottom line
        ui.paragraph(menu.footer, cx, y + row * rows + 18 * s, 20, 2 * edge - 16 * s, 2,
                     colour=(0.8, 0.82, 0.9, 1.0), align="center")
    if below_hud:  # a HUD's turn line holds the bottom: the hints go under the panel
        draw_hints(ui, menu.hints, top=y + row * rows + (50 if menu.footer else 16) * s)
    else:
        draw_hints(ui, menu.hints)


Rect = tuple[float, float, float, float]

# -- character select ------------------------------------------------------------------------
# Two panels, P1 on the left and P2 on the right, with the roster between them: each player's
# cursor is a tab in his colour on his side of the roster row it is on. Every panel shows its
# keeper to one fixed scale (PREVIEW_METRES of world from FLOOR up fill the body box), so two
# keepers' heights compare on screen as they do on the pitch, beside a ruler in metres.

PLAYER_COLOURS = ((0.3, 0.62, 1.0, 1.0), (1.0, 0.38, 0.3, 1.0))  # P1 blue, P2 red
PREVIEW_METRES = 2.5  # world metres from the bottom of a body box to its top
FLOOR = -0.1  # world height at the bottom of the body box: the ground sits a little above it
DIM = (0.8, 0.82, 0.9, 1.0)
BAR_BACK = (1.0, 1.0, 1.0, 0.14)


@dataclass
class SelectLayout:
    """Where character select draws, in pixels from the top-left (x0, y0, x1, y1 each)."""

    roster: Rect  # the column of keeper names between the panels
    row: float  # height of one roster row
    video: Rect  # the looping intro, under the roster
    panels: tuple[Rect, Rect]  # P1's and P2's
    bodies: tuple[Rect, Rect]  # each panel's keeper, to scale
    stats: tuple[Rect, Rect]
    powers: tuple[Rect, Rect]
    message: float  # top of the footer message line (F5's result)
    hints: Rect  # the key-hint bar along the bottom


def select_layout(ui: Canvas, items: int) -> SelectLayout:
    """Character select's boxes at this screen size; `items`: how many keepers there are."""
    s, w, h = ui.scale, ui.width, ui.height
    pad = 16 * s
    top, bottom = 84 * s, h - 58 * s
    mid = min(max(0.22 * w, 200 * s), 300 * s)
    panel_w = min((w - mid - 4 * pad) / 2, 520 * s)  # a very wide screen: centred, not stretched
    left = (w - 2 * panel_w - mid - 2 * pad) / 2
    rx0 = left + pad + panel_w
    video_h = mid * 9 / 16
    row = min(46 * s, max(20 * s, (bottom - top - video_h - pad) / max(items, 1)))
    roster = (rx0, top, rx0 + mid, top + row * max(items, 1))
    video = (rx0, roster[3] + pad, rx0 + mid, roster[3] + pad + video_h)
    panels, bodies, stats, powers = [], [], [], []
    for x0 in (left, rx0 + mid + pad):
        x1 = x0 + panel_w
        panels.append((x0, top, x1, bottom))
        inner0, inner1 = x0 + 12 * s, x1 - 12 * s
        body_top = top + 114 * s
        bodies.append((inner0, body_top, inner1, body_top + 190 * s))
        stats.append((inner0, body_top + 194 * s, inner1, body_top + 194 * s + 5 * 26 * s))
        powers.append((inner0, stats[-1][3] + 6 * s, inner1, bottom - 30 * s))
    return SelectLayout(roster, row, video, (panels[0], panels[1]), (bodies[0], bodies[1]),
                        (stats[0], stats[1]), (powers[0], powers[1]), bottom + 4 * s,
                        (0.0, h - 30 * s, float(w), float(h)))


def body_scale(rect: Rect) -> tuple[float, float]:
    """(pixel row of the ground, pixels per metre) in a body box: the same for every keeper."""
    per_m = (rect[3] - rect[1]) / PREVIEW_METRES
    return rect[3] + FLOOR * per_m, per_m


def fitted_size(ui: Canvas, text: str, size: float, width: float, bold: bool = False) -> float:
    """`size`, or the smaller size at which `text` fits in `width` pixels (measured with the
    font, so nothing is rendered into the atlas to find out)."""
    for _ in range(6):
        drawn = ui.text.font(ui.text_px(size), bold).size(text or " ")[0]
        if drawn <= width or ui.text_px(size) <= 8:
            return size
        size *= max(0.5, 0.98 * width / drawn)
    return size


def fit_label(ui: Canvas, text: str, x: float, y: float, size: float, width: float,
              colour=WHITE, align: str = "left", bold: bool = False,
              shadow: bool = True) -> tuple[float, float]:
    """A label shrunk until it fits `width` pixels (its box): Canvas.label with max_width."""
    return ui.label(text, x, y, size, colour, align, bold, shadow, max_width=width)


def wrapped(ui: Canvas, text: str, size: float, width: float, lines: int) -> tuple[list[str],
                                                                                  float]:
    """`text` broken into at most `lines` lines of `width` pixels, shrinking the size until it
    does: (lines, size)."""
    words = text.split()
    for _ in range(8):
        font = ui.text.font(ui.text_px(size))
        out, line = [], ""
        for word in words:
            trial = f"{line} {word}".strip()
            if line and font.size(trial)[0] > width:
                out.append(line)
                line = word
            else:
                line = trial
        if line:
            out.append(line)
        if len(out) <= lines and all(font.size(t)[0] <= width for t in out):
            return out, size
        if ui.text_px(size) <= 8:
            break
        size *= 0.9
    return out[:lines], size


def draw_select(ui: Canvas, menu: MenuView, layout: SelectLayout,
                flags: list[int | None], bodies: bool) -> None:
    """Character select's 2D parts: title, the roster with both cursors, each player's panel
    (name, ready or not, flag, stat bars, power), the F5 message and the key hints.

    flags: each player's flag texture; bodies: the 3D keepers will be drawn (else each panel's
    flag fills its body box)."""
    s, w = ui.scale, ui.width
    fit_label(ui, menu.title, w / 2, 18 * s, 48, w - 32 * s, ACCENT, "center", bold=True)
    _roster(ui, menu, layout)
    for i, pick in enumerate(menu.players[:2]):
        _pick_panel(ui, pick, i, layout, flags[i] if i < len(flags) else None, bodies)
    if menu.footer:
        fit_label(ui, menu.footer, w / 2, layout.message, 18, w - 32 * s, DIM, "center")
    if menu.progress is not None:  # the match's kernels, still loading (game.states.loading):
        # just above the message, between the two players' key hints
        _progress_bar(ui, w / 2, 140 * s, layout.message - 20 * s, menu.progress)
    draw_hints(ui, menu.hints)


def _roster(ui: Canvas, menu: MenuView, layout: SelectLayout) -> None:
    """The keepers' names; a P1 tab left of the row P1's cursor is on, a P2 tab right of
    P2's (solid once locked), and the row framed in the colour of whoever is on it."""
    s = ui.scale
    x0, y0, x1, y1 = layout.roster
    row, tab = layout.row, 40 * s
    ui.rect(x0, y0 - 6 * s, x1, y1 + 6 * s, PANEL)
    cursors = {}
    for i, pick in enumerate(menu.players[:2]):
        cursors.setdefault(pick.cursor, []).append((i, pick))
    for n, name in enumerate(menu.items):
        ry0, ry1 = y0 + n * row + 2 * s, y0 + (n + 1) * row - 2 * s
        on = cursors.get(n, [])
        if on:
            ui.rect(x0 + tab, ry0, x1 - tab, ry1, (1.0, 1.0, 1.0, 0.16))
            for i, pick in on:
                colour = PLAYER_COLOURS[i]
                edge = (x0 + tab, x0 + tab + 4 * s) if i == 0 else (x1 - tab - 4 * s, x1 - tab)
                ui.rect(edge[0], ry0, edge[1], ry1, colour)
                tx0, tx1 = (x0 + 2 * s, x0 + tab - 2 * s) if i == 0 else (x1 - tab + 2 * s,
                                                                          x1 - 2 * s)
                fill = colour if pick.locked else (colour[0], colour[1], colour[2], 0.3)
                ui.rect(tx0, ry0, tx1, ry1, fill)
                fit_label(ui, pick.tag, (tx0 + tx1) / 2, ry0 + (ry1 - ry0 - 18 * s) / 2, 16,
                          tx1 - tx0 - 4 * s, align="center", bold=True)
        size = min(24.0, (ry1 - ry0) / s * 0.75)
        width = x1 - x0 - 2 * tab - 8 * s
        lines, px = ui.wrap(name, size, width, 3, bool(on), max_height=ry1 - ry0)
        tall = len(lines) * ui.text.size(name, px, bool(on))[1]
        ui.paragraph(name, (x0 + x1) / 2, ry0 + max(0.0, (ry1 - ry0 - tall) / 2), size, width,
                     3, WHITE if on else DIM, "center", bold=bool(on), max_height=ry1 - ry0)


def _pick_panel(ui: Canvas, pick, i: int, layout: SelectLayout, flag: int | None,
                bodies: bool) -> None:
    s = ui.scale
    colour = PLAYER_COLOURS[i]
    x0, y0, x1, y1 = layout.panels[i]
    ui.rect(x0, y0, x1, y1, PANEL)
    ui.rect(x0, y0, x1, y0 + 4 * s, colour)
    # header: the tag, who plays, and whether he has locked in
    ui.rect(x0 + 12 * s, y0 + 12 * s, x0 + 58 * s, y0 + 38 * s, colour)
    ui.label(pick.tag, x0 + 35 * s, y0 + 14 * s, 18, align="center", bold=True, shadow=False)
    state = "READY" if pick.locked else "choosing"
    sw, _ = ui.label(state, x1 - 12 * s, y0 + 14 * s, 18, ACCENT if pick.locked else DIM,
                     "right", bold=pick.locked)
    fit_label(ui, pick.who, x0 + 66 * s, y0 + 14 * s, 18, x1 - x0 - 90 * s - sw)
    # the keeper's name, his flag beside it
    bx0, by0, bx1, by1 = layout.bodies[i]
    flag_w = 64 * s
    fit_label(ui, pick.name, x0 + 12 * s, y0 + 42 * s, 30, x1 - x0 - flag_w - 36 * s,
              bold=True)
    lines, size = wrapped(ui, pick.description, 15, x1 - x0 - 24 * s, 2)
    for n, line in enumerate(lines):  # the character's own line from his YAML
        ui.label(line, x0 + 12 * s, y0 + 78 * s + n * size * 1.2 * s, size, DIM)
    if flag is not None:
        if bodies:
            fx1, fy0 = x1 - 12 * s, y0 + 44 * s
            ui.rect(fx1 - flag_w - 2 * s, fy0 - 2 * s, fx1 + 2 * s, fy0 + 32 * s,
                    (0.9, 0.9, 0.9, 1))
            ui.rect(fx1 - flag_w, fy0, fx1, fy0 + 30 * s, WHITE, flag, (0, 1, 1, 0))
        else:  # no 3D keeper to show: his flag, his emblem, fills the body box
            fh = min(by1 - by0, (bx1 - bx0) * 160 / 256)
            fw = fh * 256 / 160
            cx = (bx0 + bx1) / 2
            ui.rect(cx - fw / 2, by0, cx + fw / 2, by0 + fh, WHITE, flag, (0, 1, 1, 0))
    if bodies:
        _ruler(ui, layout.bodies[i], pick.height, colour)
    _stat_bars(ui, pick.stats, layout.stats[i], colour)
    _power(ui, pick, layout.powers[i])
    if pick.hint:
        fit_label(ui, pick.hint, (x0 + x1) / 2, y1 - 26 * s, 16, x1 - x0 - 24 * s, DIM,
                  "center")


def _ruler(ui: Canvas, rect: Rect, height: float, colour) -> None:
    """A metre rule up the body box's left edge (a tick every 0.1 m, numbered every 0.5 m)
    and a line at this keeper's height, on the same scale as the 3D body."""
    s = ui.scale
    ground, per_m = body_scale(rect)
    x = rect[0] + 30 * s
    top_m = int((ground - rect[1]) / per_m * 10) / 10
    ui.rect(x - 1 * s, ground - top_m * per_m, x + 1 * s, ground, (1, 1, 1, 0.5))
    for tenth in range(int(round(top_m * 10)) + 1):
        y = ground - tenth / 10 * per_m
        major = tenth % 5 == 0
        ui.rect(x - (8 if major else 4) * s, y - 0.5 * s, x, y + 0.5 * s, (1, 1, 1, 0.6))
        if major:
            ui.label(f"{tenth / 10:.1f}", x - 10 * s, y - 8 * s, 12, DIM, "right")
    y = ground - height * per_m
    ui.rect(x, y - 1 * s, rect[2] - 8 * s, y + 1 * s, (colour[0], colour[1], colour[2], 0.7))
    ui.label(f"{height:.2f} m", rect[2] - 8 * s, y - 18 * s, 14, colour, "right", bold=True)


def _stat_bars(ui: Canvas, stats, rect: Rect, colour) -> None:
    """One row per number: its label, a bar filled to its place in the range, the number."""
    s = ui.scale
    x0, y0, x1, _ = rect
    label_w, value_w = 84 * s, 74 * s
    for n, stat in enumerate(stats):
        y = y0 + n * 26 * s
        fit_label(ui, stat.label, x0, y + 2 * s, 16, label_w - 6 * s)
        bx0, bx1 = x0 + label_w, x1 - value_w
        ui.rect(bx0, y + 7 * s, bx1, y + 17 * s, BAR_BACK)
        fill = min(max(float(stat.fraction), 0.0), 1.0)
        ui.rect(bx0, y + 7 * s, bx0 + (bx1 - bx0) * fill, y + 17 * s, colour)
        fit_label(ui, stat.text, x1, y + 2 * s, 16, value_w - 6 * s, align="right", bold=True)


def _power(ui: Canvas, pick, rect: Rect) -> None:
    """The power's name and how often it may be used, then its description (wrapped)."""
    s = ui.scale
    x0, y0, x1, y1 = rect
    if not pick.power:
        return
    lines, size = wrapped(ui, pick.power_text, 16, x1 - x0 - 16 * s,
                          max(1, int((y1 - y0 - 32 * s) // (20 * s))))
    y1 = min(y1, y0 + 36 * s + len(lines) * size * 1.2 * s)  # as tall as what it says
    ui.rect(x0, y0, x1, y1, (1.0, 1.0, 1.0, 0.06))
    name_w, _ = fit_label(ui, f"Power: {pick.power}", x0 + 8 * s, y0 + 4 * s, 20,
                          (x1 - x0) * 0.62, ACCENT, bold=True)
    if pick.power_limit:
        fit_label(ui, pick.power_limit, x1 - 8 * s, y0 + 7 * s, 15,
                  x1 - x0 - name_w - 24 * s, DIM, "right")
    for n, line in enumerate(lines):
        ui.label(line, x0 + 8 * s, y0 + 30 * s + n * size * 1.2 * s, size)


def draw_hints(ui: Canvas, hints: str, top: float | None = None) -> None:
    """The keys a screen answers to, in a bar along the bottom of the screen (or, with `top`,
    in a strip as wide as the text with its top there)."""
    if not hints:
        return
    s, w, h = ui.scale, ui.width, ui.height
    if top is None:
        ui.rect(0, h - 30 * s, w, h, (0.0, 0.0, 0.0, 0.55))
        fit_label(ui, hints, w / 2, h - 26 * s, 17, w - 24 * s, DIM, "center")
        return
    size = fitted_size(ui, hints, 17, w - 48 * s)
    half = ui.text.font(ui.text_px(size)).size(hints)[0] / 2 + 12 * s
    ui.rect(w / 2 - half, top, w / 2 + half, top + 30 * s, (0.0, 0.0, 0.0, 0.55))
    ui.label(hints, w / 2, top + 4 * s, size, DIM, "center")


def draw_overlay(ui: Canvas, overlay: MenuView) -> None:
    """The pause layer: the match dimmed behind a centred panel."""
    ui.rect(0, 0, ui.width, ui.height, (0.0, 0.0, 0.02, 0.55))
    draw_menu(ui, overlay, below_hud=True)


def draw_debug(ui: Canvas, lines: list[str]) -> None:
    s = ui.scale
    ui.rect(8 * s, 8 * s, 300 * s, (16 + 22 * len(lines)) * s, (0, 0, 0, 0.6))
    for i, line in enumerate(lines):
        ui.label(line, 16 * s, (12 + 22 * i) * s, 16, colour=(0.7, 1.0, 0.7, 1.0), shadow=False,
                 max_width=280 * s)


# -- effects ---------------------------------------------------------------------------------

FLASH_EFFECT = 0.6  # s an effect's start flashes (a grow or shrink, a speed burst)
FROST = (0.78, 0.92, 1.0)
GLOVE_GLOW = (0.55, 1.0, 0.35)
GROW = (0.4, 1.0, 0.45)
SHRINK = (0.85, 0.45, 1.0)
SPEED = (1.0, 0.85, 0.25)
GUST_STREAKS = 16


@dataclass
class EffectTargets:
    """Where on screen the effects attach this frame (pixels, from the renderer's camera)."""

    ball: tuple[float, float, float] | None = None  # x, y, radius
    trail: tuple[tuple[float, float], ...] = ()  # the ball's last positions, oldest first
    keeper: tuple[float, float, float, float] | None = None  # the keeper's box x0, y0, x1, y1
    hands: tuple[tuple[float, float, float], ...] = ()  # x, y, radius of each glove


def _unit(i: int, salt: float) -> float:
    """A fixed number in [0, 1) per streak (no random state: the same every frame)."""
    v = math.sin(i * 12.9898 + salt * 78.233) * 43758.5453
    return v - math.floor(v)


def draw_effects(ui: Canvas, effects: tuple[str, ...], direction: float, time: float,
                 at: EffectTargets, ages: dict[str, float]) -> None:
    """The power and power-up effects running now, as a few screen quads each (llvmpipe pays
    per pixel, so they stay thin and few: at most about 60 quads with every effect at once).

    ages: seconds since each effect started (for its opening flash).
    """
    s, w, h = ui.scale, ui.width, ui.height
    if "gust" in effects:  # streaks blowing across the screen the way the wind goes
        sign = 1.0 if direction >= 0 else -1.0
        strength = min(1.0, 0.4 + abs(direction))
        for i in range(GUST_STREAKS):
            y = h * (0.08 + 0.84 * _unit(i, 1.0))
            length = w * (0.08 + 0.14 * _unit(i, 2.0))
            speed = 0.6 + 0.8 * _unit(i, 3.0)
            p = (time * speed + _unit(i, 4.0)) % 1.0
            head = -length + p * (w + 2 * length)
            if sign < 0:
                head = w - head
            thick = max(1.5, (2.0 + 2.0 * _unit(i, 5.0)) * s)
            for k in range(3):  # a tapered streak: fainter toward its tail
                a0 = head - sign * length * k / 3
                a1 = head - sign * length * (k + 1) / 3
                alpha = strength * 0.55 * (1.0 - k / 3)
                ui.rect(min(a0, a1), y, max(a0, a1), y + thick, (0.92, 0.96, 1.0, alpha))
    if "slow_ball" in effects and at.ball is not None:  # a frosted trail and a cold halo
        bx, by, br = at.ball
        n = len(at.trail)
        for i, (tx, ty) in enumerate(at.trail):
            k = (i + 1) / (n + 1)
            ui.disc(tx, ty, br * (0.8 + 0.9 * k), (*FROST, 0.1 + 0.3 * k))
        ui.disc(bx, by, br * 2.4, (*FROST, 0.28))
        for i in range(6):  # ice glints turning round the ball
            a = time * 1.5 + i * math.tau / 6
            ui.disc(bx + math.cos(a) * br * 1.9, by + math.sin(a) * br * 1.9,
                    max(1.5 * s, br * 0.22), (1.0, 1.0, 1.0, 0.8))
    if "sticky_gloves" in effects:
        pulse = 0.75 + 0.25 * math.sin(time * 8.0)
        for hx, hy, hr in at.hands:
            hr = max(hr, 3.0 * s)
            ui.disc(hx, hy, hr * 4.5, (*GLOVE_GLOW, 0.3 * pulse))
            ui.disc(hx, hy, hr * 2.2, (*GLOVE_GLOW, 0.6 * pulse))
    if at.keeper is not None:
        x0, y0, x1, y1 = at.keeper
        for name, colour, grow in (("grow", GROW, True), ("shrink", SHRINK, False)):
            if name not in effects:
                continue
            age = ages.get(name, FLASH_EFFECT)
            if age < FLASH_EFFECT:  # rings leaving (grow) or closing in on (shrink) him
                k = age / FLASH_EFFECT
                spread = (0.1 + 0.5 * k) if grow else (0.6 - 0.5 * k)
                mx, my = (x1 - x0) * spread, (y1 - y0) * spread * 0.5
                ui.frame_rect(x0 - mx, y0 - my, x1 + mx, y1 + my, max(2.0, 4 * s),
                              (*colour, 0.9 * (1.0 - k)))
                ui.rect(0, 0, w, h, (*colour, 0.18 * (1.0 - k)))
            _brackets(ui, x0, y0, x1, y1, (*colour, 0.75))  # and while it lasts
        if "speed_burst" in effects:  # speed lines either side of him, flickering
            age = ages.get("speed_burst", FLASH_EFFECT)
            if age < FLASH_EFFECT:
                ui.rect(0, 0, w, h, (*SPEED, 0.14 * (1.0 - age / FLASH_EFFECT)))
            bw, bh = x1 - x0, y1 - y0
            for i in range(8):
                side = -1.0 if i % 2 == 0 else 1.0
                y = y0 + bh * (0.15 + 0.7 * _unit(i, 6.0))
                length = bw * (0.5 + 0.6 * ((time * 7.0 + _unit(i, 7.0)) % 1.0))
                gap = bw * 0.15
                xa = x0 - gap if side < 0 else x1 + gap
                xb = xa + side * length
                ui.rect(min(xa, xb), y, max(xa, xb), y + max(1.5, 3 * s), (*SPEED, 0.7))


def _brackets(ui: Canvas, x0: float, y0: float, x1: float, y1: float, colour) -> None:
    """Corner brackets round a box: the mark of a keeper whose size is not his own."""
    s = ui.scale
    t, arm = max(2.0, 3 * s), min(x1 - x0, y1 - y0) * 0.25
    for x, dx in ((x0, 1), (x1, -1)):
        for y, dy in ((y0, 1), (y1, -1)):
            ui.rect(min(x, x + dx * arm), min(y, y + dy * t), max(x, x + dx * arm),
                    max(y, y + dy * t), colour)
            ui.rect(min(x, x + dx * t), min(y, y + dy * arm), max(x, x + dx * t),
                    max(y, y + dy * arm), colour)


# -- the whole screen's text, for a renderer with no GL ---------------------------------------

def lay_out_text(ui: Canvas, frame) -> list[TextBox]:
    """Every layout that puts text on screen for this frame, in the GL renderer's order
    (game.render.gl's _screen), onto ui; returns the boxes that were cut. The 3D-attached
    parts (the aim marker, effects) carry no text and are left out."""
    w, h = ui.width, ui.height
    ui.begin(w, h)
    if frame.hud is not None and frame.scene in ("match", "replay", "results"):
        draw_hud(ui, frame.hud, None, frame.scene == "replay", frame.time)
    menu = frame.menu
    if menu is not None:
        if frame.scene == "select":  # as gl's _select: the flags' textures do not matter
            bodies = len(frame.keepers) >= len(menu.players[:2])
            draw_select(ui, menu, select_layout(ui, len(menu.items)), [None, None], bodies)
        else:
            draw_menu(ui, menu, below_hud=frame.hud is not None)
    if frame.overlay is not None:
        draw_overlay(ui, frame.overlay)
    return ui.cut
