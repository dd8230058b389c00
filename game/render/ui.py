"""Screen-space drawing: HUD, menus, pause overlay, results and the F3 debug lines.

Everything 2D is a list of textured quads in pixels; `UiBatch.flush` uploads them with one
glBufferSubData into a buffer made once, and issues one draw per run of quads that share a
texture. Text, the white of solid panels and the dots' disc share one atlas
(game.render.text), so a whole HUD is one draw call; only pictures with textures of their own
(flags, a video) start another.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from OpenGL import GL

from game.frame import HudView, MenuView
from game.render import programs
from game.render.gpu import Attribute, Counter, upload_texture, vertex_array
from game.render.shaders import program
from game.render.text import Atlas, TextCache

MAX_QUADS = 2048
QUAD_FLOATS = 6 * 8

ACCENT = (1.0, 0.78, 0.15, 1.0)
PANEL = (0.02, 0.04, 0.09, 0.78)
WHITE = (1.0, 1.0, 1.0, 1.0)
SHADOW = (0.0, 0.0, 0.0, 0.6)
GOAL_DOT = (0.25, 0.9, 0.35, 1.0)
MISS_DOT = (0.95, 0.22, 0.2, 1.0)
TODO_DOT = (0.55, 0.58, 0.65, 0.55)


def _disc_pixels(size: int = 64) -> np.ndarray:
    y, x = np.mgrid[0:size, 0:size]
    r = np.hypot(x - (size - 1) / 2, y - (size - 1) / 2) / (size / 2)
    alpha = np.clip((1.0 - r) * size / 2, 0.0, 1.0)
    pixels = np.full((size, size, 4), 255, dtype=np.uint8)
    pixels[..., 3] = (alpha * 255).astype(np.uint8)
    return pixels


class UiBatch:
    """Collects quads for one layer of the screen and draws them in submission order."""

    def __init__(self, counter: Counter) -> None:
        self.counter = counter
        self.program = program(programs.UI_VERT, programs.UI_FRAG, "ui")
        self.u_screen = GL.glGetUniformLocation(self.program, "u_screen")
        self.vao, self.vbo, _ = vertex_array(
            None, [Attribute(0, 2, 0), Attribute(1, 2, 2), Attribute(2, 4, 4)], dynamic=True,
            capacity_bytes=MAX_QUADS * QUAD_FLOATS * 4)
        # a 1x1 white texture for 3D passes that draw untextured (the ball with no image)
        self.white = upload_texture(np.full((1, 1, 4), 255, dtype=np.uint8), mipmaps=False)
        self.atlas = Atlas()
        x, y = self.atlas.place(np.full((4, 4, 4), 255, dtype=np.uint8), permanent=True)
        u, v = (x + 2) / self.atlas.size, (y + 2) / self.atlas.size  # inside, so all white
        self.white_uv = (u, v, u, v)
        disc = _disc_pixels()
        self.disc_uv = self.atlas.uv(*self.atlas.place(disc, permanent=True), *disc.shape[1::-1])
        self.text = TextCache(self.atlas)
        self._quads: list[tuple] = []
        self._uploaded: list[tuple] = []  # what the buffer holds now
        self.width = 1
        self.height = 1

    # -- building ------------------------------------------------------------------------
    def begin(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self._quads = []

    def mark(self) -> int:
        """Where the next quad goes: with since(), the quads one layout added (for reuse)."""
        return len(self._quads)

    def since(self, mark: int) -> list[tuple]:
        return self._quads[mark:]

    def extend(self, quads: list[tuple]) -> None:
        """Quads laid out on an earlier frame, added again as they were."""
        self._quads.extend(quads)

    @property
    def scale(self) -> float:
        return self.height / 720.0

    def text_px(self, size: float) -> int:
        """A label's font size in pixels at this screen's scale (8 at the least)."""
        return max(8, int(round(size * self.scale)))

    def rect(self, x0: float, y0: float, x1: float, y1: float, colour, texture: int | None = None,
             uv=(0.0, 0.0, 1.0, 1.0)) -> None:
        """A quad; with no texture, solid colour (the atlas's white, whatever uv says)."""
        if not texture:
            texture, uv = self.atlas.texture, self.white_uv
        self._quads.append((x0, y0, x1, y1, *uv, *colour, texture))

    def disc(self, cx: float, cy: float, r: float, colour) -> None:
        self.rect(cx - r, cy - r, cx + r, cy + r, colour, self.atlas.texture, self.disc_uv)

    def label(self, text: str, x: float, y: float, size: float, colour=WHITE,
              align: str = "left", bold: bool = False, shadow: bool = True) -> tuple[float, float]:
        """Text with its top at y; x is its left, centre or right edge. Returns (w, h) drawn."""
        px = self.text_px(size)
        t = self.text.get(text, px, bold)
        w, h = t.width, t.height
        if align == "center":
            x -= w / 2
        elif align == "right":
            x -= w
        if shadow:
            o = max(1.0, px / 16)
            self.rect(x + o, y + o, x + o + w, y + o + h, SHADOW, t.texture, t.uv)
        self.rect(x, y, x + w, y + h, colour, t.texture, t.uv)
        return w, h

    # -- drawing -------------------------------------------------------------------------
    def flush(self) -> None:
        """Upload this layer's quads in one call and draw one run per texture change."""
        quads = self._quads[:MAX_QUADS]
        self._quads = []
        if not quads:
            return
        if quads != self._uploaded:  # a HUD that did not change is not rebuilt or re-sent
            self._upload(quads)
        GL.glUseProgram(self.program)
        GL.glUniform2f(self.u_screen, float(self.width), float(self.height))
        GL.glBindVertexArray(self.vao)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        textures = [row[12] for row in quads]
        start = 0
        for i in range(1, len(textures) + 1):
            if i == len(textures) or textures[i] != textures[start]:
                GL.glBindTexture(GL.GL_TEXTURE_2D, textures[start])
                self.counter.arrays("ui", GL.GL_TRIANGLES, start * 6, (i - start) * 6)
                start = i
        GL.glBindVertexArray(0)

    def _upload(self, quads: list[tuple]) -> None:
        self._uploaded = quads
        q = np.array([row[:12] for row in quads], dtype=np.float32)
        x0, y0, x1, y1, u0, v0, u1, v1 = (q[:, i] for i in range(8))
        colour = q[:, 8:12]
        corners = [(x0, y0, u0, v0), (x1, y0, u1, v0), (x1, y1, u1, v1),
                   (x0, y0, u0, v0), (x1, y1, u1, v1), (x0, y1, u0, v1)]
        data = np.empty((len(q), 6, 8), dtype=np.float32)
        for i, (cx, cy, cu, cv) in enumerate(corners):
            data[:, i, 0], data[:, i, 1], data[:, i, 2], data[:, i, 3] = cx, cy, cu, cv
            data[:, i, 4:8] = colour
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.vbo)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)


# -- layouts ---------------------------------------------------------------------------------

def draw_hud(ui: UiBatch, hud: HudView, aim_px: tuple[float, float] | None, replay: bool,
             time: float) -> None:
    """Scoreboard with kick dots, the turn line, the power and spin meters and any message."""
    s, w, h = ui.scale, ui.width, ui.height
    cx = w / 2
    top = 14 * s
    ui.rect(cx - 300 * s, top, cx + 300 * s, top + 84 * s, PANEL)
    ui.rect(cx - 300 * s, top, cx + 300 * s, top + 3 * s, ACCENT)
    ui.rect(cx - 52 * s, top + 12 * s, cx + 52 * s, top + 58 * s, (0.95, 0.95, 0.97, 1.0))
    ui.label(hud.names[0], cx - 70 * s, top + 12 * s, 22, align="right", bold=True)
    ui.label(hud.names[1], cx + 70 * s, top + 12 * s, 22, align="left", bold=True)
    ui.label(f"{hud.score[0]} - {hud.score[1]}", cx, top + 15 * s, 30,
             colour=(0.05, 0.07, 0.15, 1.0), align="center", bold=True, shadow=False)
    for side, kicks in enumerate(hud.kicks):
        slots = max(5, len(kicks))
        kicks = kicks[-slots:]
        r = 8 * s
        for i in range(slots):
            if i < len(kicks):
                colour = GOAL_DOT if kicks[i] == "goal" else MISS_DOT
            else:
                colour = TODO_DOT
            step = 22 * s
            if side == 0:
                x = cx - 80 * s - (slots - 1 - i) * step
            else:
                x = cx + 80 * s + i * step
            ui.disc(x, top + 62 * s, r, colour)
    if hud.turn:
        tw = ui.text.get(hud.turn, ui.text_px(24)).width
        ui.rect(cx - tw / 2 - 18 * s, h - 64 * s, cx + tw / 2 + 18 * s, h - 22 * s, PANEL)
        ui.label(hud.turn, cx, h - 60 * s, 24, align="center")
    if hud.power is not None:
        _power_meter(ui, float(hud.power), float(hud.spin))
    if aim_px is not None:
        ax, ay = aim_px
        for dx0, dy0, dx1, dy1 in ((-14, -1.5, -5, 1.5), (5, -1.5, 14, 1.5),
                                   (-1.5, -14, 1.5, -5), (-1.5, 5, 1.5, 14)):
            ui.rect(ax + dx0 * s, ay + dy0 * s, ax + dx1 * s, ay + dy1 * s, ACCENT)
    if hud.message:
        glow = 0.85 + 0.15 * math.sin(time * 6.0)  # pulse the colour, not the size: one texture
        size = 34.0 if replay else 72.0  # a replay's line is a hint, not a shout
        wide = ui.text.get(hud.message, ui.text_px(size), True).width
        if wide > 0.9 * w:  # a long line ("Replay (shoot to skip) - ...") shrinks to fit
            size = max(20.0, size * 0.9 * w / wide)
        ui.label(hud.message, cx, h * 0.17, size,
                 colour=(ACCENT[0], ACCENT[1] * glow, ACCENT[2], 1), align="center", bold=True)
    if hud.progress is not None:  # a clip export running in the background
        _progress_bar(ui, cx, 200 * s, h * 0.17 + 48 * s, hud.progress)
    if replay:
        blink = 1.0 if (time % 1.0) < 0.6 else 0.25
        ui.rect(24 * s, 24 * s, 168 * s, 64 * s, PANEL)
        ui.disc(44 * s, 44 * s, 8 * s, (0.95, 0.15, 0.15, blink))
        ui.label("REPLAY", 60 * s, 30 * s, 24, bold=True)


def _progress_bar(ui: UiBatch, cx: float, half: float, top: float, progress: float) -> None:
    """A bar 2 * half wide centred on cx, filled to `progress` (clamped to 0..1)."""
    s = ui.scale
    p = min(max(float(progress), 0.0), 1.0)
    ui.rect(cx - half, top, cx + half, top + 14 * s, PANEL)
    ui.rect(cx - half + 2 * s, top + 2 * s, cx - half + 2 * s + (2 * half - 4 * s) * p,
            top + 12 * s, ACCENT)


def _power_meter(ui: UiBatch, power: float, spin: float) -> None:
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


def draw_menu(ui: UiBatch, menu: MenuView, left: float | None = None,
              below_hud: bool = False) -> None:
    """A title, a column of items with the selected one highlighted, subtitle and footer.

    below_hud: a scoreboard sits at the top (results), so the title starts under it.
    """
    s, w, h = ui.scale, ui.width, ui.height
    cx = w / 2 if left is None else left
    top = 112 * s if below_hud else h * 0.12
    ui.label(menu.title, cx, top, 64, colour=ACCENT, align="center", bold=True)
    if menu.subtitle:
        ui.label(menu.subtitle, cx, top + 82 * s, 24, align="center")
    y = max(h * 0.36, top + 130 * s)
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
    widest = max((ui.text.get(item, px, True).width for _, item in items), default=0)
    half = max(230 * s, widest / 2 + 20 * s)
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
                 bold=chosen, shadow=not chosen)
    if menu.progress is not None:  # the loading screen's bar
        _progress_bar(ui, cx, half, y + row * rows + 56 * s, menu.progress)
    if menu.footer:  # just under the items, so it never sits on the HUD's bottom line
        ui.label(menu.footer, cx, y + row * rows + 18 * s, 20,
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


def select_layout(ui: UiBatch, items: int) -> SelectLayout:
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


def fitted_size(ui: UiBatch, text: str, size: float, width: float, bold: bool = False) -> float:
    """`size`, or the smaller size at which `text` fits in `width` pixels (measured with the
    font, so nothing is rendered into the atlas to find out)."""
    for _ in range(6):
        drawn = ui.text.font(ui.text_px(size), bold).size(text or " ")[0]
        if drawn <= width or ui.text_px(size) <= 8:
            return size
        size *= max(0.5, 0.98 * width / drawn)
    return size


def fit_label(ui: UiBatch, text: str, x: float, y: float, size: float, width: float,
              colour=WHITE, align: str = "left", bold: bool = False,
              shadow: bool = True) -> tuple[float, float]:
    """A label shrunk until it fits `width` pixels (its box), else as ui.label draws it."""
    return ui.label(text, x, y, fitted_size(ui, text, size, width, bold), colour, align, bold,
                    shadow)


def wrapped(ui: UiBatch, text: str, size: float, width: float, lines: int) -> tuple[list[str],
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


def draw_select(ui: UiBatch, menu: MenuView, layout: SelectLayout,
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
    draw_hints(ui, menu.hints)


def _roster(ui: UiBatch, menu: MenuView, layout: SelectLayout) -> None:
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
        fit_label(ui, name, (x0 + x1) / 2, ry0 + (ry1 - ry0 - size * 1.2 * s) / 2, size,
                  x1 - x0 - 2 * tab - 8 * s, WHITE if on else DIM, "center", bold=bool(on))


def _pick_panel(ui: UiBatch, pick, i: int, layout: SelectLayout, flag: int | None,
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


def _ruler(ui: UiBatch, rect: Rect, height: float, colour) -> None:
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


def _stat_bars(ui: UiBatch, stats, rect: Rect, colour) -> None:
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


def _power(ui: UiBatch, pick, rect: Rect) -> None:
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


def draw_hints(ui: UiBatch, hints: str, top: float | None = None) -> None:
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


def draw_overlay(ui: UiBatch, overlay: MenuView) -> None:
    """The pause layer: the match dimmed behind a centred panel."""
    ui.rect(0, 0, ui.width, ui.height, (0.0, 0.0, 0.02, 0.55))
    draw_menu(ui, overlay, below_hud=True)


def draw_debug(ui: UiBatch, lines: list[str]) -> None:
    s = ui.scale
    ui.rect(8 * s, 8 * s, 300 * s, (16 + 22 * len(lines)) * s, (0, 0, 0, 0.6))
    for i, line in enumerate(lines):
        ui.label(line, 16 * s, (12 + 22 * i) * s, 16, colour=(0.7, 1.0, 0.7, 1.0), shadow=False)
