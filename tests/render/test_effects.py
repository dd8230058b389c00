"""The power and power-up effects as the player sees them: each one draws near what it acts on,
in a handful of screen quads (cheap on llvmpipe), and a gust's streaks blow its way."""

from __future__ import annotations

import numpy as np
import pytest

from game.render.ui import Canvas, EffectTargets, draw_effects
from game.testing import samples

TARGETS = EffectTargets(ball=(600.0, 400.0, 8.0), trail=((560.0, 430.0), (580.0, 415.0)),
                        keeper=(600.0, 300.0, 680.0, 450.0),
                        hands=((590.0, 330.0, 4.0), (690.0, 330.0, 4.0)))


def quads(effects, direction=0.0, time=1.0, ages=None):
    canvas = Canvas()
    canvas.begin(1280, 720)
    draw_effects(canvas, tuple(effects), direction, time, TARGETS, ages or {})
    return canvas._quads


@pytest.mark.parametrize("effect", samples.EFFECTS)
def test_each_effect_draws_a_few_quads_and_nothing_without_it(effect):
    drawn = quads([effect], direction=1.0, ages={effect: 0.1})
    assert 1 <= len(drawn) <= 60
    assert quads([]) == []


def test_every_effect_at_once_stays_under_a_hundred_and_fifty_quads():
    assert len(quads(samples.EFFECTS, ages=dict.fromkeys(samples.EFFECTS, 0.1))) <= 150


def test_the_glove_glow_sits_on_the_gloves():
    for x0, y0, x1, y1, *_ in quads(["sticky_gloves"]):
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        assert min(abs(cx - 590), abs(cx - 690)) < 1 and abs(cy - 330) < 1


def test_a_gust_streaks_the_way_the_wind_blows():
    def heads(direction, time):
        return np.array([q[2] if direction > 0 else q[0] for q in quads(["gust"], direction,
                                                                          time)[::3]])

    for direction in (1.0, -1.0):
        moved = heads(direction, 1.01) - heads(direction, 1.0)
        wrapped = np.abs(moved) > 200  # a streak that left the screen and came back
        assert np.all(np.sign(moved[~wrapped]) == direction)


def test_a_grow_flash_spreads_out_and_a_shrink_flash_closes_in():
    def outer_width(effect, age):
        drawn = quads([effect], ages={effect: age})
        return max(q[2] for q in drawn) - min(q[0] for q in drawn if q[0] > 0)

    assert outer_width("grow", 0.4) > outer_width("grow", 0.05)
    assert outer_width("shrink", 0.4) < outer_width("shrink", 0.05)


@pytest.mark.gl
@pytest.mark.parametrize("effect", samples.EFFECTS)
def test_each_effect_shows_on_the_real_screen(gl_window, effect):
    from game.render.gl import GLRenderer
    from game.render.window import read_pixels

    renderer = GLRenderer(640, 360)

    def shot(effects):
        frame = samples.moment_frame(1.0, banner_age=None, effects=effects)
        frame.hud = None  # the effects alone
        for k in range(4):  # the ball moves, so a trail has somewhere to be
            frame.time += 1 / 60
            frame.ball.position = np.array([0.2 + 0.2 * k, 0.4 + 0.15 * k, 10.0 - 0.8 * k])
            renderer.draw(frame)
        return read_pixels(640, 360).astype(int)

    plain, shown = shot(()), shot((effect,))
    assert (np.abs(shown - plain).max(axis=2) > 30).sum() > 40
