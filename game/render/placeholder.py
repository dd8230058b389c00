"""A first scene for the foundations: a floodlit-night sky and a pitch seen from the penalty mark.

Enough to prove the core-profile route end to end (shader, VBO, VAO, depth); the stadium renderer
replaces it.
"""

from __future__ import annotations

import ctypes

import numpy as np
from OpenGL import GL

from game.render.shaders import program

CLEAR_COLOUR = (0.04, 0.06, 0.12)  # night sky above the stands

_VERT = """
#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec3 colour;
out vec3 v_colour;
void main() { v_colour = colour; gl_Position = vec4(position, 0.0, 1.0); }
"""
_FRAG = """
#version 330 core
in vec3 v_colour;
out vec4 frag;
void main() { frag = vec4(v_colour, 1.0); }
"""


class PlaceholderScene:
    """Grass on the lower half of the screen and a white goal frame on it."""

    def __init__(self) -> None:
        self.program = program(_VERT, _FRAG, "placeholder")
        grass = (0.13, 0.45, 0.16)
        white = (0.95, 0.95, 0.95)
        quads = [
            ((-1.0, -1.0), (1.0, -0.05), grass),  # pitch up to the horizon
            ((-0.45, -0.05), (-0.43, 0.30), white),  # left post
            ((0.43, -0.05), (0.45, 0.30), white),  # right post
            ((-0.45, 0.28), (0.45, 0.30), white),  # crossbar
        ]
        vertices = []
        for (x0, y0), (x1, y1), c in quads:
            for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)):
                vertices.append((x, y, *c))
        data = np.array(vertices, dtype=np.float32)
        self.count = len(data)
        self.vao = GL.glGenVertexArrays(1)
        self.vbo = GL.glGenBuffers(1)
        GL.glBindVertexArray(self.vao)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.vbo)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, data.nbytes, data, GL.GL_STATIC_DRAW)
        stride = 5 * 4
        GL.glEnableVertexAttribArray(0)
        GL.glVertexAttribPointer(0, 2, GL.GL_FLOAT, GL.GL_FALSE, stride, ctypes.c_void_p(0))
        GL.glEnableVertexAttribArray(1)
        GL.glVertexAttribPointer(1, 3, GL.GL_FLOAT, GL.GL_FALSE, stride, ctypes.c_void_p(8))
        GL.glBindVertexArray(0)

    def draw(self, width: int, height: int) -> None:
        GL.glViewport(0, 0, width, height)
        GL.glClearColor(*CLEAR_COLOUR, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glUseProgram(self.program)
        GL.glBindVertexArray(self.vao)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, self.count)
        GL.glBindVertexArray(0)
