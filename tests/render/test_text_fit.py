"""Text that always fits: every screen at 800x600 up to 3840x2160, laid out by the real GL
renderer (and by the null renderer that headless runs use), with the longest names, powers and
power-ups; and an atlas under churn that never overwrites a string on screen."""

from __future__ import annotations

import numpy as np
import pytest

from game.render.ui import MIN_TEXT_PX, Canvas, lay_out_text
from game.testing import samples
from tests.render.texts import SIZES, SYNTHETIC, frames


def inside(box, w, h) -> bool:
    return box.x0 >= -0.5 and box.y0 >= -0.5 and box.x1 <= w + 0.5 and box.y1 <= h + 0.5


@pytest.mark.parametrize("long", [False, True], ids=["shipped", "synthetic"])
@pytest.mark.parametrize("size", SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_every_screen_lays_out_its_text_inside_the_screen_without_gl(size, long):
    w, h = size
    canvas = Canvas()
    canvas.width, canvas.height = w, h
    for frame in frames(long):
        cut = lay_out_text(canvas, frame)
        assert cut == [], f"{frame.scene} at {w}x{h}: {[b.text for b in cut]}"
        assert canvas.boxes, frame.scene  # it did lay text out
        for box in canvas.boxes:
            assert inside(box, w, h), (frame.scene, box)


def test_a_string_too_long_for_any_size_is_counted_as_cut():
    canvas = Canvas()
    canvas.width, canvas.height = 800, 600
    frame = samples.sample_frame("match", 1.0)
    frame.hud.names = ("W" * 400, "Frost")
    cut = lay_out_text(canvas, frame)
    assert [b.text for b in cut] == ["W" * 400]


def test_a_long_name_shrinks_to_its_half_of_the_scoreboard():
    canvas = Canvas()
    canvas.width, canvas.height = 1280, 720
    frame = samples.sample_frame("match", 1.0)
    frame.hud.names = (SYNTHETIC, "Frost")
    lay_out_text(canvas, frame)
    lines = [b for b in canvas.boxes if b.text and b.text in SYNTHETIC]
    (short,) = [b for b in canvas.boxes if b.text == "Frost"]
    assert " ".join(b.text for b in lines) == SYNTHETIC  # wrapped, every word kept
    assert 2 <= len(lines) <= 3
    for line in lines:
        assert line.x1 <= 1280 / 2 - 70 + 0.5 and line.x0 >= 1280 / 2 - 300  # its own half
        assert MIN_TEXT_PX <= line.y1 - line.y0 < short.y1 - short.y0  # smaller type
    assert lines[-1].y1 <= 14 + 62 - 8  # above the kick dots


def test_the_null_renderer_counts_frames_with_cut_text():
    from game.render.null import NullRenderer

    null = NullRenderer(800, 600)
    frame = samples.sample_frame("match", 1.0)
    null.draw(frame)
    null.draw(frame)
    assert null.overflow_frames == 0
    frame.hud.names = ("W" * 400, "Frost")
    null.draw(frame)
    null.draw(frame)
    assert null.overflow_frames == 2 and null.cut_texts[0].text == "W" * 400


# -- on real GL ---------------------------------------------------------------------------------

def _framebuffer(w: int, h: int):
    from OpenGL import GL

    fbo = GL.glGenFramebuffers(1)
    colour, depth = GL.glGenRenderbuffers(2)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, colour)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, w, h)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, w, h)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                 GL.GL_RENDERBUFFER, colour)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT,
                                 GL.GL_RENDERBUFFER, depth)
    assert GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) == GL.GL_FRAMEBUFFER_COMPLETE
    return fbo, (colour, depth)


@pytest.mark.gl
@pytest.mark.parametrize("size", SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_the_gl_renderer_draws_every_screen_with_no_text_cut(gl_window, size):
    from OpenGL import GL

    from game.render.gl import GLRenderer

    w, h = size
    fbo, buffers = _framebuffer(w, h)
    try:
        renderer = GLRenderer(w, h)
        for long in (False, True):
            for frame in frames(long):
                renderer.draw(frame)
                boxes = renderer.ui.boxes
                assert boxes and all(inside(b, w, h) for b in boxes), frame.scene
                assert renderer.ui.cut == [], [b.text for b in renderer.ui.cut]
        assert renderer.overflow_frames == 0
        # and the screen really shows the banner where its box says (not cleared, not cut)
        moment = frames(False)[len(samples.SCENES)]
        renderer.draw(moment)
        (banner,) = [b for b in renderer.ui.boxes if b.text == moment.hud.banner]
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        x0, x1 = int(banner.x0), int(banner.x1)
        y0, y1 = int(banner.y0), int(banner.y1)
        data = GL.glReadPixels(x0, h - y1, x1 - x0, y1 - y0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
        patch = np.frombuffer(data, np.uint8).reshape(y1 - y0, x1 - x0, 3).astype(int)
        blue = (patch[..., 2] > 200) & (patch[..., 0] < 140)  # the miss colour, ice blue
        assert blue.mean() > 0.1
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteRenderbuffers(2, buffers)
        GL.glDeleteFramebuffers(1, [fbo])


@pytest.mark.gl
@pytest.mark.parametrize("refill", [None, 1.0], ids=["early-restart", "only-when-full"])
def test_under_atlas_churn_every_drawn_string_reads_its_own_texels(gl_window, monkeypatch,
                                                                    refill):
    """A small atlas and new strings every frame: it fills and starts again many times; each
    frame, every text quad drawn (those kept from earlier frames too) must point at texels
    holding exactly its own string. only-when-full: the atlas fills up in mid-frame."""
    from OpenGL import GL

    from game.render import batch as batch_module
    from game.render import text as text_module
    from game.render.gl import GLRenderer
    from game.render.text import Atlas

    monkeypatch.setattr(batch_module, "Atlas", lambda: Atlas(256))
    if refill is not None:
        monkeypatch.setattr(text_module, "REFILL_AT", refill)
    renderer = GLRenderer(640, 360)
    ui = renderer.ui
    assert ui.atlas.size == 256
    drawn: dict[int, tuple[str, int, bool]] = {}
    real_quad = ui._text_quad

    def text_quad(text, px, bold, *rest):
        before = len(ui._quads)
        real_quad(text, px, bold, *rest)
        for quad in ui._quads[before:]:
            drawn[id(quad)] = (text, px, bold)

    monkeypatch.setattr(ui, "_text_quad", text_quad)
    checked = []
    real_flush = ui.flush

    def flush():
        quads = list(ui._quads)
        texels = None
        for quad in quads:
            key = drawn.get(id(quad))
            if key is None or quad[12] != ui.atlas.texture:
                continue  # a panel, a disc, or a string with a texture of its own
            if texels is None:
                GL.glBindTexture(GL.GL_TEXTURE_2D, ui.atlas.texture)
                raw = GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
                size = ui.atlas.size
                texels = np.frombuffer(raw, np.uint8).reshape(size, size, 4)[..., 3]
            text, px, bold = key
            expected = ui.text.font(px, bold).render(text or " ", True, (255, 255, 255))
            import pygame

            alpha = pygame.surfarray.array_alpha(expected).T
            size = ui.atlas.size
            u0, v_top, u1, v_bottom = quad[4:8]
            x, y = round(u0 * size), round(v_bottom * size)
            got = texels[y:y + alpha.shape[0], x:x + alpha.shape[1]][::-1]
            assert got.shape == alpha.shape and np.array_equal(got, alpha), text
            checked.append(text)
        real_flush()

    monkeypatch.setattr(ui, "flush", flush)
    names = ("Titan", "Frost")
    evicted = []
    for i in range(60):
        frame = samples.moment_frame(1.0 + i / 60, banner_age=1.0, effects=(), names=names)
        frame.hud.toast = f"Power-up number {i} for Frost (keeper)"
        frame.hud.banner_detail = f"detail line {i}"
        frame.hud.turn = f"Kick {i}: Frost to kick"
        renderer.draw(frame)
        evicted.append(ui.text.evicted)
    assert evicted[-1] > 0 and len(set(evicted)) > 3  # the atlas started again several times
    assert checked.count("Titan") >= 60 and checked.count("Frost") >= 60
