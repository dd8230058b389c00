"""Screen-space drawing: HUD, menus, pause overlay, results and the F3 debug lines.

Everything 2D is a list of textured quads in pixels; `UiBatch.flush` uploads them with one
glBufferSubData into a buffer made once, and issues one draw per run of quads that share a
texture. Text, the white of solid panels and the dots' disc share one atlas
(game.render.text), so a whole HUD is one draw call; only pictures with textures of their own
(flags, a video) start another.
"""

from __future__ import annotations

import math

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
    fits = max(3, int((h - y - 70 * s) // row))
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


Rect = tuple[float, float, float, float]


def preview_rect(ui: UiBatch) -> Rect:
    """The character-select preview panel, in pixels from the top-left: x0, y0, x1, y1."""
    s, w, h = ui.scale, ui.width, ui.height
    x0 = w * 0.56
    return (x0, h * 0.24, x0 + min(540 * s, w - x0 - 16 * s), h * 0.24 + 430 * s)


def preview_layout(ui: UiBatch, body: bool, video: bool) -> tuple[Rect | None, Rect | None,
                                                                     Rect | None]:
    """Where the preview panel puts the keeper's 3D figure, his looping intro and his flag.

    Both: the figure stands in a column on the left, the video (16:9) and the flag under it
    fill the right. One alone fills the panel above the name line. Returns (body, video, flag)
    rectangles, None for what is not shown.
    """
    s = ui.scale
    x0, y0, x1, y1 = preview_rect(ui)
    pad = 20 * s
    ix0, iy0, ix1, iy1 = x0 + pad, y0 + pad, x1 - pad, y1 - 70 * s
    if body and video:
        split = ix0 + (ix1 - ix0) * 0.34
        vx0 = split + 12 * s
        vh = (ix1 - vx0) * 9 / 16
        flag = (ix1 - 112 * s, iy0 + vh + 16 * s, ix1, iy0 + vh + 86 * s)
        return (ix0, iy0, split, iy1), (vx0, iy0, ix1, iy0 + vh), flag
    flag = (x1 - 130 * s, y0 + 18 * s, x1 - 18 * s, y0 + 88 * s)
    if body:
        return (ix0, iy0, ix1, iy1), None, flag
    if video:
        return None, (ix0, iy0, ix1, iy1), None
    return None, None, None


def draw_preview_panel(ui: UiBatch, name: str, flag_texture: int | None,
                       large_flag: bool = False, flag_rect: Rect | None = None) -> None:
    """The panel behind the 3D preview: frame, the character's flag and name.

    large_flag: no body to show, so the flag fills the panel (it is the character's emblem);
    otherwise the flag goes in flag_rect (preview_layout's), or is left out when that is None.
    """
    s = ui.scale
    x0, y0, x1, y1 = preview_rect(ui)
    ui.rect(x0, y0, x1, y1, PANEL)
    ui.rect(x0, y0, x1, y0 + 3 * s, ACCENT)
    if flag_texture is not None and large_flag:
        fw = (x1 - x0) - 80 * s
        fh = fw * 160 / 256
        fx, fy = x0 + 40 * s, y0 + 40 * s
        ui.rect(fx - 4 * s, fy - 4 * s, fx + fw + 4 * s, fy + fh + 4 * s, (0.9, 0.9, 0.9, 1))
        ui.rect(fx, fy, fx + fw, fy + fh, WHITE, flag_texture, (0, 1, 1, 0))
    elif flag_texture is not None and flag_rect is not None:
        ui.rect(*flag_rect, WHITE, flag_texture, (0, 1, 1, 0))
    ui.label(name, x0 + 20 * s, y1 - 50 * s, 32, bold=True)


def draw_picks(ui: UiBatch, flags: list[int | None]) -> None:
    """Each player's current pick as a small flag in the preview panel's bottom-right corner."""
    s = ui.scale
    x0, y0, x1, y1 = preview_rect(ui)
    for i, tex in enumerate(flags):
        fx = x1 - (len(flags) - i) * 86 * s - 4 * s
        fy = y1 - 52 * s
        ui.label(f"P{i + 1}", fx + 36 * s, fy - 22 * s, 16, align="center", bold=True)
        ui.rect(fx - 2 * s, fy - 2 * s, fx + 74 * s, fy + 46 * s, (0.9, 0.9, 0.9, 1.0))
        if tex is not None:
            ui.rect(fx, fy, fx + 72 * s, fy + 44 * s, WHITE, tex, (0, 1, 1, 0))


def draw_overlay(ui: UiBatch, overlay: MenuView) -> None:
    """The pause layer: the match dimmed behind a centred panel."""
    ui.rect(0, 0, ui.width, ui.height, (0.0, 0.0, 0.02, 0.55))
    draw_menu(ui, overlay, below_hud=True)


def draw_debug(ui: UiBatch, lines: list[str]) -> None:
    s = ui.scale
    ui.rect(8 * s, 8 * s, 300 * s, (16 + 22 * len(lines)) * s, (0, 0, 0, 0.6))
    for i, line in enumerate(lines):
        ui.label(line, 16 * s, (12 + 22 * i) * s, 16, colour=(0.7, 1.0, 0.7, 1.0), shadow=False)
