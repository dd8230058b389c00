"""Every GL object the renderer makes has an owner that deletes it: nothing grows over scene
switches, a replaced cloth frees its buffers, and close() leaves the context as it found it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from game.frame import ClothView
from game.testing import samples

from .gl_frames import render

pytestmark = pytest.mark.gl

MARGIN = 64  # names above the next free one that are checked too


def _highest(gen, delete) -> int:
    """Beyond every name in use: GL hands out names above the ones it has (tried, then freed)."""
    name = int(gen())
    delete(name)
    return name + MARGIN


def live_objects() -> dict[str, int]:
    """How many buffers, vertex arrays, textures, framebuffers and programs exist now."""
    from OpenGL import GL

    kinds = {
        "buffers": (GL.glIsBuffer, lambda: GL.glGenBuffers(1),
                    lambda n: GL.glDeleteBuffers(1, [n])),
        "arrays": (GL.glIsVertexArray, lambda: GL.glGenVertexArrays(1),
                   lambda n: GL.glDeleteVertexArrays(1, [n])),
        "textures": (GL.glIsTexture, lambda: GL.glGenTextures(1),
                     lambda n: GL.glDeleteTextures([n])),
        "framebuffers": (GL.glIsFramebuffer, lambda: GL.glGenFramebuffers(1),
                         lambda n: GL.glDeleteFramebuffers(1, [n])),
        "programs": (GL.glIsProgram, GL.glCreateProgram, GL.glDeleteProgram),
    }
    return {kind: sum(bool(alive(n)) for n in range(1, _highest(gen, delete)))
            for kind, (alive, gen, delete) in kinds.items()}


def grid_cloth(columns: int, rows: int) -> ClothView:
    """A flat net-named cloth of a given size (a size change means a new GPU slot)."""
    x, y = np.meshgrid(np.linspace(-3.66, 3.66, columns), np.linspace(0.0, 2.44, rows))
    positions = np.stack([x, y, np.full_like(x, -1.0)], -1).reshape(-1, 3)
    return ClothView(name="net", positions=positions,
                     triangles=samples.grid_triangles(columns, rows))


def test_a_renderer_closed_leaves_no_gl_object_behind(gl_window):
    from game.render.gl import GLRenderer

    before = live_objects()
    renderer = GLRenderer(640, 360)
    for scene in ("match", "select", "replay"):
        render(renderer, samples.sample_frame(scene, 0.5))
    made = live_objects()
    assert made["buffers"] > before["buffers"] and made["programs"] > before["programs"]
    renderer.close()
    assert live_objects() == before


def test_a_thousand_scene_switches_leave_no_objects_behind(gl_window):
    from game.render.gl import GLRenderer

    renderer = GLRenderer(640, 360)
    frame = samples.sample_frame("match", 0.5)
    small, large = grid_cloth(8, 6), grid_cloth(12, 9)
    frames = [replace(frame, cloths=[small, *frame.cloths[1:]]),
              replace(frame, cloths=[large, *frame.cloths[1:]])]
    for f in frames:  # everything made once: both sizes seen
        render(renderer, f)
    settled = live_objects()
    slot = renderer.cloth.slots["net"]
    for switch in range(1000):
        f = frames[switch % 2]
        if switch % 100 == 0:
            render(renderer, f)  # the whole draw, now and then
        else:
            renderer.cloth.slot(f.cloths[0])  # the cloth pass's slot lookup, which replaces slots
    assert renderer.cloth.slots["net"] is not slot  # the slot really was replaced, many times
    assert live_objects() == settled
    renderer.close()


def test_a_replaced_cloth_slot_frees_its_buffers(gl_window):
    from OpenGL import GL

    from game.render.gl import GLRenderer

    renderer = GLRenderer(640, 360)
    old = renderer.cloth.slot(grid_cloth(8, 6))
    names = (old.positions, old.uvs, old.ebo)
    assert all(GL.glIsBuffer(n) for n in names) and GL.glIsVertexArray(old.vao)
    renderer.cloth.slot(grid_cloth(12, 9))
    assert not any(GL.glIsBuffer(n) for n in names) and not GL.glIsVertexArray(old.vao)
    renderer.close()
