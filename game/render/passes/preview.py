"""The preview pass: a keeper standing in a box of the select screen, at ui.body_scale's fixed
pixels per metre, drawn with the bodies pass's capsules and skinned meshes."""

from __future__ import annotations

import numpy as np
from OpenGL import GL

from game.frame import Camera
from game.render import ui
from game.render.bodies import body_rows
from game.render.camera import view_projection
from game.render.passes.bodies import MAX_CAPSULES, BodiesPass
from game.render.skinning import figures_of, untraced_rows

PREVIEW_FOV = 6.0  # degrees: near-orthographic
PREVIEW_TURN = 20.0  # degrees the camera is turned for depth


class PreviewPass:
    """Owns no GL objects of its own: it draws through the bodies pass into a scissored box."""

    def __init__(self, bodies: BodiesPass) -> None:
        self.bodies = bodies
        self.painted: list[tuple[int, int, int, int]] = []  # this frame's boxes, x0 y0 x1 y1

    def begin(self) -> None:
        self.painted = []

    def release(self) -> None:
        """Nothing of its own to delete (the bodies pass owns what it draws with)."""

    def draw(self, body, rect, width: int, height: int) -> None:
        """One keeper in a box at ui.body_scale's fixed pixels per metre, feet on its ground
        line: a near-orthographic camera (a narrow field of view from far off), turned a little
        for depth, so his height in pixels is his height in metres times the same factor for
        every keeper. `width`, `height`: the screen's, restored afterwards."""
        every = body_rows(body)
        rows = every[:MAX_CAPSULES]
        traced = untraced_rows(body, every)
        x0, y0, x1, y1 = rect
        vx, vy = int(x0), int(height - y1)
        vw, vh = int(x1 - x0), int(y1 - y0)
        if vw < 2 or vh < 2:
            return
        centre_x = float(np.mean(rows[:, [0, 3]]))
        centre_z = float(np.mean(rows[:, [2, 5]]))
        half = ui.PREVIEW_METRES / 2
        fov = PREVIEW_FOV
        distance = half / np.tan(np.radians(fov / 2))
        turn = np.radians(PREVIEW_TURN)
        target = (centre_x, ui.FLOOR + half, centre_z)
        eye = (target[0] + np.sin(turn) * distance, target[1], target[2] + np.cos(turn) * distance)
        cam = Camera(eye=eye, target=target, fov_y_deg=fov)
        vp = view_projection(cam, vw, vh).astype(np.float32)
        self.painted.append((vx, vy, vx + vw, vy + vh))
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(vx, vy, vw, vh)
        GL.glViewport(vx, vy, vw, vh)
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_BLEND)
        if len(traced):
            self.bodies.upload_capsules(traced)
            self.bodies.capsules(vp, traced, eye)
        self.bodies.skinned_bodies(vp, figures_of([body], None))
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_BLEND)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glViewport(0, 0, width, height)
