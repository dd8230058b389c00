"""Compiling and linking GLSL 330 core programs with errors that say which shader failed."""

from __future__ import annotations

from OpenGL import GL


class ShaderError(RuntimeError):
    pass


def _compile(kind: int, source: str, name: str) -> int:
    shader = GL.glCreateShader(kind)
    GL.glShaderSource(shader, source)
    GL.glCompileShader(shader)
    if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
        log = GL.glGetShaderInfoLog(shader).decode(errors="replace")
        GL.glDeleteShader(shader)
        raise ShaderError(f"{name}: shader does not compile:\n{log}")
    return shader


def program(vertex: str, fragment: str, name: str = "shader") -> int:
    """Compile and link a vertex + fragment program; raises ShaderError with the driver's log."""
    vs = _compile(GL.GL_VERTEX_SHADER, vertex, name + ".vert")
    fs = _compile(GL.GL_FRAGMENT_SHADER, fragment, name + ".frag")
    prog = GL.glCreateProgram()
    GL.glAttachShader(prog, vs)
    GL.glAttachShader(prog, fs)
    GL.glLinkProgram(prog)
    GL.glDeleteShader(vs)
    GL.glDeleteShader(fs)
    if not GL.glGetProgramiv(prog, GL.GL_LINK_STATUS):
        log = GL.glGetProgramInfoLog(prog).decode(errors="replace")
        raise ShaderError(f"{name}: program does not link:\n{log}")
    return prog
