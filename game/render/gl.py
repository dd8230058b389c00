"""The OpenGL 3.3 core renderer: draws a game.frame.Frame as a floodlit stadium, HUD and menus.

One frame, in order: the crowd (one instanced draw), the static stadium (one buffer, one
draw), sky and lamp glows, or, for a camera that holds still, a copy of that picture; shadows of
keepers, kicker and ball from two towers; the flags' poles (an instanced draw of traced
capsules); the keeper and the kicker (one draw of skinned meshes, game.render.skinning); the
ball; flags and the net from their cloth arrays (each one buffer updated in place); then the 2D
layers. About 10-13 draw calls a match frame. Why passes are drawn per pixel rather than as
meshes: see docs/ARCHITECTURE.md (llvmpipe sets up every primitive on this thread).
"""

from __future__ import annotations

import logging
import os

import OpenGL

# Per-call glGetError checks cost more than the drawing itself at this call rate; set
# SHOOTOUT_GL_DEBUG=1 to have them back while developing.
if not os.environ.get("SHOOTOUT_GL_DEBUG"):
    OpenGL.ERROR_CHECKING = False

import ctypes  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402
from OpenGL import GL  # noqa: E402

from game.frame import Camera, ClothView, Frame  # noqa: E402
from game.render import programs, ui  # noqa: E402
from game.render.batch import UiBatch  # noqa: E402
from game.render.bodies import (  # noqa: E402
    CAPSULE_FLOATS,
    body_rows,
    kicker_parts,
    mood_posed,
)
from game.render.camera import look_at, perspective, project_with, view_projection  # noqa: E402
from game.render.gpu import (  # noqa: E402
    Attribute,
    Counter,
    GpuObjects,
    empty_texture,
    instance_buffer,
    load_image,
    upload_texture,
    vertex_array,
)
from game.render.meshes import (  # noqa: E402
    CROWD_BLOCK,
    crowd_block_quads,
    twine_edges,
    unit_cube,
    uv_sphere,
)
from game.render.shaders import program  # noqa: E402
from game.render.skinning import (  # noqa: E402
    MAX_BONES,
    figures_of,
    joined_mesh,
    untraced_rows,
)
from game.render.stadium import SHADOW_LIGHTS, build_stadium, crowd_centres  # noqa: E402
from game.render.stats import RenderStats  # noqa: E402

DATA_DIR = Path(__file__).resolve().parents[2] / "data"
MAX_CAPSULES = 256
# two triangles -1..1: a quad each glow and each capsule's shadow is stretched over
QUAD_CORNERS = np.array([(-1, -1), (1, -1), (1, 1), (-1, -1), (1, 1), (-1, 1)], np.float32)
SKY_CLEAR = (0.01, 0.015, 0.035)
HUD_PULSE_HZ = 20  # steps per second of the HUD message's pulse and the replay's blink
POLE_COLOUR = (0.82, 0.82, 0.85)
# the fans' shirts: home reds and whites, away blues and yellows, a few neutrals
CROWD_SHIRTS = ((0.85, 0.1, 0.12), (0.95, 0.95, 0.95), (0.7, 0.06, 0.08), (0.12, 0.3, 0.85),
                (0.95, 0.8, 0.1), (0.08, 0.15, 0.45), (0.15, 0.15, 0.15), (0.85, 0.1, 0.12))


class _Program:
    """A linked program and its uniform locations, looked up once."""

    def __init__(self, vert: str, frag: str, name: str, uniforms: tuple[str, ...]) -> None:
        self.id = program(vert, frag, name)
        self.u = {n: GL.glGetUniformLocation(self.id, n) for n in uniforms}


class _ClothSlot:
    """One cloth's GPU buffers: positions updated in place each frame, indices made once."""

    def __init__(self, cloth: ClothView) -> None:
        n = len(cloth.positions)
        self.nodes = n
        self.triangles = np.ascontiguousarray(cloth.triangles, dtype=np.uint32).reshape(-1, 3)
        self.gpu = GpuObjects()
        self.vao = self.gpu.array(GL.glGenVertexArrays(1))
        self.positions = self.gpu.buffer(GL.glGenBuffers(1))
        self.uvs = self.gpu.buffer(GL.glGenBuffers(1))
        GL.glBindVertexArray(self.vao)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.positions)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, n * 12, None, GL.GL_DYNAMIC_DRAW)
        GL.glEnableVertexAttribArray(0)
        GL.glVertexAttribPointer(0, 3, GL.GL_FLOAT, GL.GL_FALSE, 12, ctypes.c_void_p(0))
        uv = (np.zeros((n, 2), np.float32) if cloth.uvs is None
              else np.ascontiguousarray(cloth.uvs, dtype=np.float32))
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.uvs)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, uv.nbytes, uv, GL.GL_STATIC_DRAW)
        GL.glEnableVertexAttribArray(1)
        GL.glVertexAttribPointer(1, 2, GL.GL_FLOAT, GL.GL_FALSE, 8, ctypes.c_void_p(0))
        # one index buffer: the triangles, then the twine (grid edges without quad diagonals)
        lines = twine_edges(np.asarray(cloth.positions, dtype=np.float64), self.triangles)
        self.tri_count = self.triangles.size
        self.line_count = lines.size
        self.ebo = self.gpu.buffer(GL.glGenBuffers(1))
        idx = np.concatenate([self.triangles.ravel(), lines.ravel()]).astype(np.uint32)
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, self.ebo)
        GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, GL.GL_STATIC_DRAW)
        GL.glBindVertexArray(0)
        self.rest = np.array(cloth.positions, dtype=np.float64)
        self.still = np.arange(n)  # nodes that have never moved: at first all, soon the pins
        self.uploads = 0

    def release(self) -> None:
        """Delete the slot's vertex array and its three buffers."""
        self.gpu.release()

    def matches(self, cloth: ClothView) -> bool:
        return len(cloth.positions) == self.nodes and cloth.triangles.size == self.tri_count

    def upload(self, positions: np.ndarray) -> None:
        data = np.ascontiguousarray(positions, dtype=np.float32)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.positions)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)
        self.uploads += 1

    def pole(self, positions: np.ndarray) -> tuple[float, float, float] | None:
        """A flag's pole: under the nodes that have never moved (the ones pinned to it)."""
        still = self.still  # only these can still be pins, so only these are looked at
        self.still = still[np.all(np.abs(positions[still] - self.rest[still]) < 1e-7, axis=1)]
        fixed = positions[self.still] if 0 < len(self.still) < self.nodes else None
        if fixed is None:  # nothing has moved yet: guess the edge nearest the goal's centre
            near = np.abs(positions[:, 0]).min()
            fixed = positions[np.abs(np.abs(positions[:, 0]) - near) < 1e-3]
        return (float(fixed[:, 0].mean()), float(fixed[:, 2].mean()),
                float(fixed[:, 1].max()) + 0.08)


DEFAULT_FLAG = "textures/flag_default.png"
# F3 keys the overlay's first lines already show from the renderer's own numbers
SHOWN_BY_RENDERER = ("physics_ms", "frame_ms", "draw_calls")


def _is_flag(cloth: ClothView) -> bool:
    """Flags carry uvs (or a texture, or a flag's name); anything else is net twine."""
    return cloth.uvs is not None or bool(cloth.texture) or cloth.name.startswith("flag")


CROWD_RADIUS = 3.2  # metres: a block of seats fits in a sphere this big round its centre


def _in_view(vp: np.ndarray, centres: np.ndarray, radius: float) -> np.ndarray:
    """Which spheres touch the view frustum (planes from the view-projection's rows)."""
    m = vp.astype(np.float64)
    planes = np.array([m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[3] + m[2],
                       m[3] - m[2]])
    planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
    dist = centres @ planes[:, :3].T + planes[:, 3]
    return np.all(dist > -radius, axis=1)


def _excitement(frame: Frame) -> float:
    """How much the crowd jumps, from the scene's `Frame.crowd`: "still" never moves (not even
    for a goal), "cheering" jumps all the time, "idle" stands until the HUD shouts a goal.

    Only a jumping crowd needs drawing every frame; a standing one is part of the still
    camera's cached picture.
    """
    mood = getattr(frame, "crowd", "idle")
    if mood == "still":
        return 0.0
    if mood == "cheering":
        return 1.0
    if frame.hud is not None and ("GOAL" in frame.hud.message.upper()
                                  or frame.hud.banner_kind == "goal"):
        return 1.0
    return 0.0


def _model(position, orientation, radius: float) -> np.ndarray:
    m = np.identity(4)
    m[:3, :3] = np.asarray(orientation, dtype=np.float64).reshape(3, 3) * radius
    m[:3, 3] = position
    return m


def _light_dirs() -> tuple[np.ndarray, np.ndarray]:
    centre = np.array([0.0, 1.0, 5.0])
    dirs = []
    for lamp in SHADOW_LIGHTS:
        d = np.asarray(lamp) - centre
        dirs.append(d / np.linalg.norm(d))
    return dirs[0], dirs[1]


class GLRenderer:
    """Draws frames into the current GL context's framebuffer (the window, or a test's FBO)."""

    def __init__(self, width: int, height: int, data_dir: Path | None = None) -> None:
        self.width, self.height = width, height
        self.data_dir = Path(data_dir) if data_dir else DATA_DIR
        self.counter = Counter()
        self.stats = RenderStats()
        self._textures: dict[str, int | None] = {}
        self._cloths: dict[str, _ClothSlot] = {}
        self._last_draw: float | None = None
        self._debug_lines: list[str] = []
        self._videos: dict[str, Any] = {}  # VideoView.key -> game.render.video_texture
        self._panel_video: tuple[float, float, float, float] | None = None  # select's layout
        self.select_layout: ui.SelectLayout | None = None  # the last select screen's boxes
        self._hud_key: tuple | None = None  # what the HUD showed last frame (see _hud)
        self._hud_quads: list[tuple] = []
        # the still-camera background (see draw); static_cache = False always draws it live
        self.static_cache = True
        self._last_camera: tuple | None = None
        self._vp: np.ndarray | None = None  # view-projection of _last_camera
        self._background_key: tuple | None = None
        self._background: tuple[int, int, int] | None = None
        self._background_buffers: list[int] = []
        self._debug_at = -1.0
        self.key0, self.key1 = _light_dirs()
        self.gpu = GpuObjects()  # the stadium's, the programs' and the fixed buffers' names
        self._build_programs()
        self._build_scene()
        self.ui = UiBatch(self.counter)
        self.overflow_frames = 0  # frames on which some text did not fit (the goal is none)
        self.cut_texts: list[ui.TextBox] = []  # the last such frame's cut strings
        self._ball_trail: list[tuple[float, float]] = []  # the ball on screen, recent frames
        self._effect_started: dict[str, float] = {}  # effect -> frame.time it appeared
        # the skinned bodies' meshes on the GPU, by the meshes they join (a few at a time)
        self._skinned: dict[tuple, tuple[int, list[int], int, int]] = {}

    def close(self) -> None:
        """Delete every GL object this renderer made (call with its context current); the
        renderer cannot draw afterwards. Each holder releases its own: cloth slots, skinned
        meshes, video textures, loaded textures, the background target, the UI batch, and the
        stadium, programs and fixed buffers (`self.gpu`)."""
        for slot in self._cloths.values():
            slot.release()
        self._cloths.clear()
        for vao, buffers, _, _ in self._skinned.values():
            GL.glDeleteVertexArrays(1, [vao])
            GL.glDeleteBuffers(len(buffers), buffers)
        self._skinned.clear()
        for video in self._videos.values():
            video.delete()
        self._videos.clear()
        textures = [t for t in self._textures.values() if t]
        if textures:
            GL.glDeleteTextures(textures)
        self._textures.clear()
        if self._background is not None:
            GL.glDeleteFramebuffers(1, [self._background[0]])
            GL.glDeleteTextures(self._background_buffers)
            self._background, self._background_buffers = None, []
        self.ui.release()
        self.gpu.release()

    # -- setup ---------------------------------------------------------------------------
    def _build_programs(self) -> None:
        keys = ("u_key0", "u_key1")
        self.p_static = _Program(programs.STATIC_VERT, programs.COLOUR_FRAG, "static",
                                 ("u_vp", *keys))
        self.p_capsule = _Program(programs.CAPSULE_VERT, programs.CAPSULE_FRAG, "capsule",
                                  ("u_vp", "u_eye", *keys))
        self.p_skin = _Program(programs.SKIN_VERT, programs.COLOUR_FRAG, "skin",
                               ("u_vp", "u_bones", *keys))
        self.p_shadow = _Program(programs.SHADOW_VERT, programs.SHADOW_FRAG, "shadow",
                                 ("u_vp", "u_lamp", "u_shadow_alpha"))
        self.p_ball = _Program(programs.BALL_VERT, programs.BALL_FRAG, "ball",
                               ("u_vp", "u_model", "u_texture", *keys))
        self.p_cloth = _Program(programs.CLOTH_VERT, programs.CLOTH_FRAG, "cloth",
                                ("u_vp", "u_colour", "u_texture", *keys))
        self.p_twine = _Program(programs.TWINE_VERT, programs.TWINE_FRAG, "twine",
                                ("u_vp", "u_colour"))
        self.p_crowd = _Program(programs.CROWD_VERT, programs.CROWD_FRAG, "crowd",
                                ("u_vp", "u_time", "u_excite", "u_shirts"))
        self.p_glow = _Program(programs.GLOW_VERT, programs.GLOW_FRAG, "glow",
                               ("u_view", "u_proj"))
        self.p_background = _Program(programs.BACKGROUND_VERT, programs.BACKGROUND_FRAG,
                                     "background", ("u_colour", "u_depth"))
        self.p_sky = _Program(programs.SKY_VERT, programs.COLOUR_FRAG, "sky", ("u_inv_vp", "u_eye"))
        GL.glUseProgram(self.p_crowd.id)
        GL.glUniform3fv(self.p_crowd.u["u_shirts"], len(CROWD_SHIRTS),
                        np.array(CROWD_SHIRTS, dtype=np.float32))
        for p in (self.p_static, self.p_capsule, self.p_skin, self.p_ball, self.p_cloth):
            GL.glUseProgram(p.id)
            GL.glUniform3f(p.u["u_key0"], *self.key0)
            GL.glUniform3f(p.u["u_key1"], *self.key1)
        GL.glUseProgram(0)
        for value in list(vars(self).values()):
            if isinstance(value, _Program):
                self.gpu.program(value.id)

    def _build_scene(self) -> None:
        stadium = build_stadium()
        # shared corners shaded once: llvmpipe runs the vertex shader on this thread
        unique, index = np.unique(stadium.static, axis=0, return_inverse=True)
        self.static_count = len(index)
        self.static_vao = self.gpu.vertex_array(
            unique, [Attribute(0, 3, 0), Attribute(1, 3, 3), Attribute(2, 3, 6),
                     Attribute(3, 1, 9)], indices=index.ravel())
        fans, fan_idx = crowd_block_quads()
        self.spectator_indices = len(fan_idx)
        self.crowd_size = len(stadium.crowd)
        self.crowd_vao = self.gpu.vertex_array(fans, [Attribute(0, 3, 0)], indices=fan_idx)
        self.crowd_blocks = stadium.crowd
        self.crowd_centres = crowd_centres(stadium.crowd)
        self.crowd_vbo = self.gpu.buffer(instance_buffer(
            self.crowd_vao, [Attribute(4, 3, 0), Attribute(5, 2, 3), Attribute(6, 1, 5)],
            stadium.crowd.nbytes))
        self._crowd_key: bytes | None = None
        self.crowd_visible = 0
        self.spectators = self.crowd_size * CROWD_BLOCK
        self.glow_count = len(stadium.glows)
        self.glow_vao = self.gpu.vertex_array(QUAD_CORNERS, [Attribute(0, 2, 0)])
        self.gpu.buffer(instance_buffer(self.glow_vao, [Attribute(1, 4, 0), Attribute(2, 3, 4)],
                                        0, stadium.glows))
        # one instance buffer of capsules, read by the bodies' boxes and the shadows' quads
        self.capsule_vbo = self.gpu.buffer(GL.glGenBuffers(1))
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.capsule_vbo)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, MAX_CAPSULES * CAPSULE_FLOATS * 4, None,
                        GL.GL_DYNAMIC_DRAW)
        self.capsule_vao, self.capsule_index_count = self._capsule_boxes()
        self.shadow_vao = self._shadow_quads()
        verts, idx = uv_sphere()
        self.ball_index_count = len(idx)
        self.ball_vao = self.gpu.vertex_array(verts, [Attribute(0, 3, 0), Attribute(1, 3, 3),
                                                      Attribute(2, 2, 6)], indices=idx)
        self.sky_vao = self.gpu.array(GL.glGenVertexArrays(1))

    def _capsule_boxes(self) -> tuple[int, int]:
        """The unit cube, wound outward, that CAPSULE_VERT fits round each capsule."""
        verts, idx = unit_cube()
        vao = self.gpu.vertex_array(verts, [Attribute(0, 3, 0)], indices=idx)
        self._capsule_instances(vao)
        return vao, len(idx)

    def _shadow_quads(self) -> int:
        """One ground quad a capsule (corners -1..1), placed by SHADOW_VERT from the capsule."""
        vao = self.gpu.vertex_array(QUAD_CORNERS, [Attribute(0, 2, 0)])
        self._capsule_instances(vao)
        return vao

    def _capsule_instances(self, vao: int) -> None:
        """Attach the capsule rows (ends, radius, colour; one per instance) to a VAO, at the
        locations programs.CAPSULE_ROWS declares."""
        GL.glBindVertexArray(vao)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.capsule_vbo)
        stride = CAPSULE_FLOATS * 4
        for loc, size, offset in ((2, 3, 0), (3, 3, 3), (4, 1, 6), (5, 3, 7)):
            GL.glEnableVertexAttribArray(loc)
            GL.glVertexAttribPointer(loc, size, GL.GL_FLOAT, GL.GL_FALSE, stride,
                                     ctypes.c_void_p(offset * 4))
            GL.glVertexAttribDivisor(loc, 1)
        GL.glBindVertexArray(0)

    def texture(self, relative: str, repeat: bool = False) -> int | None:
        """A texture from data/ loaded with pygame's image loader, once; None if unreadable."""
        if relative in self._textures:
            return self._textures[relative]
        path = self.data_dir / relative
        tex = None
        try:
            tex = upload_texture(load_image(path), repeat=repeat)
        except Exception as exc:  # OSError, ValueError, pygame.error: any unreadable file
            logging.getLogger(__name__).warning("texture %s: %s; drawing it plain", path, exc)
        self._textures[relative] = tex
        return tex

    def resize(self, width: int, height: int) -> None:
        self.width, self.height = max(1, int(width)), max(1, int(height))

    # -- one frame -----------------------------------------------------------------------
    def draw(self, frame: Frame) -> None:
        start = time.perf_counter()
        cpu_start = time.thread_time()
        if self._last_draw is not None:
            dt = start - self._last_draw
            self.stats.frame_ms = dt * 1000.0
            if dt > 0:
                fps = 1.0 / dt
                self.stats.fps = fps if self.stats.fps == 0 else 0.9 * self.stats.fps + 0.1 * fps
        self._last_draw = start
        self.counter.reset()
        w, h = self.width, self.height
        target = int(GL.glGetIntegerv(GL.GL_DRAW_FRAMEBUFFER_BINDING))
        cam = frame.camera
        excite = _excitement(frame)
        # The stadium, crowd, sky and lamps only change when the camera does (or the crowd
        # jumps). Once the camera holds still, they are drawn once into an offscreen picture
        # with its depth, and each frame starts from a copy of it: the slow part of a frame
        # on a software rasteriser is then done once per camera, not once per frame.
        key = (tuple(cam.eye), tuple(cam.target), tuple(cam.up), float(cam.fov_y_deg), w, h,
               excite)
        still = key == self._last_camera
        self._last_camera = key
        if not still or self._vp is None:  # the matrices follow the camera, not the frame
            self._view = look_at(cam.eye, cam.target, cam.up)
            self._proj = perspective(cam.fov_y_deg, w / max(h, 1))
            self._vp = (self._proj @ self._view).astype(np.float32)
        vp = self._vp
        if self.static_cache and still and excite == 0.0:
            if self._background_key != key:
                self._draw_background(vp, cam, frame, excite)
                self._background_key = key
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
            self._frame_state(w, h, clear=GL.GL_STENCIL_BUFFER_BIT)
            self._copy_background(target)
        else:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
            self._frame_state(w, h)
            self._scenery(vp, cam, frame, excite)
        in_world = frame.scene != "select"
        keepers = [mood_posed(k) for k in frame.keepers] if in_world else []
        rows, traced = self._capsule_rows(frame, keepers)
        self._shadows(vp, rows, frame)
        self._capsules(vp, rows[:traced], cam.eye)
        self.stats.skinned_vertices = self.stats.bones = 0
        if in_world:
            self._skinned_bodies(vp, figures_of(keepers, frame.kicker))
        if frame.ball is not None and in_world:
            self._ball(vp, frame)
        self._cloth_slots(frame, draw_vp=vp)  # select too: its backdrop's flags fly behind
        self._screen(frame)
        self.stats.draw_calls = self.counter.calls
        self.stats.by_pass = dict(self.counter.by_pass)
        self.stats.instances = dict(self.counter.instances)
        self.stats.cpu_ms = (time.thread_time() - cpu_start) * 1000.0
        self.stats.draw_ms = (time.perf_counter() - start) * 1000.0

    def _frame_state(self, w: int, h: int, clear: int | None = None) -> None:
        GL.glViewport(0, 0, w, h)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glClearColor(*SKY_CLEAR, 1.0)
        GL.glClearStencil(0)
        GL.glDepthMask(GL.GL_TRUE)
        if clear is None:
            clear = GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT
        GL.glClear(clear)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_LEQUAL)
        GL.glDisable(GL.GL_CULL_FACE)  # bodies and the ball turn it on for themselves
        GL.glDisable(GL.GL_BLEND)

    def _scenery(self, vp: np.ndarray, cam: Camera, frame: Frame, excite: float) -> None:
        """Everything that does not move with the play: crowd, stadium, sky, lamp glows."""
        # near to far, so the depth test throws away hidden pixels before they are shaded
        self._crowd(vp, frame, excite)
        self._static(vp)
        self._sky(cam, vp)
        self._glows()

    def _draw_background(self, vp: np.ndarray, cam: Camera, frame: Frame,
                         excite: float) -> None:
        w, h = self.width, self.height
        if self._background is None or self._background[1:] != (w, h):
            self._make_background(w, h)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self._background[0])
        self._frame_state(w, h)
        self._scenery(vp, cam, frame, excite)

    def _make_background(self, w: int, h: int) -> None:
        """An offscreen colour + depth/stencil target the size of the screen (made on resize).

        Both are textures, so the copy each frame is a draw that samples them (queued like any
        draw) rather than a blit, which llvmpipe performs by waiting for the frame in flight.
        """
        if self._background is not None:
            fbo, _, _ = self._background
            GL.glDeleteFramebuffers(1, [fbo])
            GL.glDeleteTextures(self._background_buffers)
        fbo = GL.glGenFramebuffers(1)
        colour = empty_texture(w, h, filtering=GL.GL_NEAREST)
        depth = empty_texture(w, h, GL.GL_DEPTH24_STENCIL8, GL.GL_DEPTH_STENCIL,
                              GL.GL_UNSIGNED_INT_24_8, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D,
                                  colour, 0)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT,
                                  GL.GL_TEXTURE_2D, depth, 0)
        self._background = (int(fbo), w, h)
        self._background_buffers = [int(colour), int(depth)]

    def _copy_background(self, target: int) -> None:
        """Start the frame from the still camera's picture: its colours and its depths."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, target)
        GL.glViewport(0, 0, self.width, self.height)
        GL.glDisable(GL.GL_BLEND)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)  # depth writes need the test on; this one always passes
        GL.glDepthMask(GL.GL_TRUE)
        prog = self.p_background
        GL.glUseProgram(prog.id)
        GL.glUniform1i(prog.u["u_colour"], 0)
        GL.glUniform1i(prog.u["u_depth"], 1)
        colour, depth = self._background_buffers
        GL.glActiveTexture(GL.GL_TEXTURE1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, depth)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glBindTexture(GL.GL_TEXTURE_2D, colour)
        GL.glBindVertexArray(self.sky_vao)
        self.counter.arrays("background", GL.GL_TRIANGLES, 0, 3)
        self.counter.background_copies += 1
        GL.glDepthFunc(GL.GL_LEQUAL)

    # -- passes --------------------------------------------------------------------------
    def _sky(self, cam: Camera, vp: np.ndarray) -> None:
        GL.glDepthMask(GL.GL_FALSE)
        GL.glUseProgram(self.p_sky.id)
        inv = np.linalg.inv(vp.astype(np.float64)).astype(np.float32)
        GL.glUniformMatrix4fv(self.p_sky.u["u_inv_vp"], 1, GL.GL_TRUE, inv)
        GL.glUniform3f(self.p_sky.u["u_eye"], *cam.eye)
        GL.glBindVertexArray(self.sky_vao)
        self.counter.arrays("sky", GL.GL_TRIANGLE_STRIP, 0, 16)
        GL.glDepthMask(GL.GL_TRUE)

    def _static(self, vp: np.ndarray) -> None:
        GL.glUseProgram(self.p_static.id)
        GL.glUniformMatrix4fv(self.p_static.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glBindVertexArray(self.static_vao)
        self.counter.elements("stadium", GL.GL_TRIANGLES, self.static_count)

    def _crowd(self, vp: np.ndarray, frame: Frame, excite: float) -> None:
        GL.glUseProgram(self.p_crowd.id)
        GL.glUniformMatrix4fv(self.p_crowd.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glUniform1f(self.p_crowd.u["u_time"], float(frame.time))
        GL.glUniform1f(self.p_crowd.u["u_excite"], excite)
        key = vp.tobytes()
        if key != self._crowd_key:  # the camera moved: send only the blocks it can see
            self._crowd_key = key
            seen = self.crowd_blocks[_in_view(vp, self.crowd_centres, CROWD_RADIUS)]
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.crowd_vbo)
            GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, seen.nbytes, seen)
            self.crowd_visible = len(seen)
        if self.crowd_visible == 0:
            return
        GL.glBindVertexArray(self.crowd_vao)
        self.counter.elements_instanced("crowd", GL.GL_TRIANGLES, self.spectator_indices,
                                        self.crowd_visible)

    def _capsule_rows(self, frame: Frame, keepers: list) -> tuple[np.ndarray, int]:
        """Every capsule that casts a shadow, and how many of them (the first) are traced:
        the flags' poles and any body part the skinned mesh has no shape for. `keepers`: the
        frame's keepers as drawn (none in select: they stand in its panels, not on the pitch)."""
        parts, bodies = [], []
        if frame.scene != "select":
            bodies += [body_rows(k) for k in keepers]
            if frame.kicker is not None:
                bodies.append(kicker_parts(frame.kicker)[0])
            parts += [r for k in keepers if len(r := untraced_rows(k))]
        for cloth in frame.cloths:
            if _is_flag(cloth):
                slot = self._slot(cloth)
                x, z, top = slot.pole(np.asarray(cloth.positions))
                parts.append(np.array([(x, 0.0, z, x, top, z, 0.03, *POLE_COLOUR)],
                                      dtype=np.float32))
        traced = sum(len(p) for p in parts)
        parts += bodies
        if not parts:
            return np.zeros((0, CAPSULE_FLOATS), dtype=np.float32), 0
        return np.concatenate(parts)[:MAX_CAPSULES], min(traced, MAX_CAPSULES)

    def _upload_capsules(self, rows: np.ndarray) -> None:
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.capsule_vbo)
        data = np.ascontiguousarray(rows, dtype=np.float32)
        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)

    def _shadows(self, vp: np.ndarray, rows: np.ndarray, frame: Frame) -> None:
        """Bodies' and the ball's shadows on the grass, one pass per tower (SHADOW_VERT); the
        stencil keeps two capsules from darkening one pixel twice for the same tower."""
        ball = frame.ball if frame.scene != "select" else None
        if ball is not None:
            r = float(ball.radius)
            p = np.asarray(ball.position, dtype=np.float32)
            rows = np.concatenate([rows, np.array([(*p, *p, r, 0, 0, 0)], np.float32)])
        self._upload_capsules(rows)
        if len(rows) == 0:
            return
        prog = self.p_shadow
        GL.glUseProgram(prog.id)
        GL.glUniformMatrix4fv(prog.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glEnable(GL.GL_STENCIL_TEST)
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE)
        GL.glBindVertexArray(self.shadow_vao)
        for i, (lamp, alpha) in enumerate(zip(SHADOW_LIGHTS, (0.42, 0.30), strict=True)):
            GL.glStencilFunc(GL.GL_NOTEQUAL, i + 1, 0xFF)
            GL.glUniform3f(prog.u["u_lamp"], *lamp)
            GL.glUniform1f(prog.u["u_shadow_alpha"], alpha)
            self.counter.arrays_instanced("shadow", GL.GL_TRIANGLES, 6, len(rows))
        GL.glDisable(GL.GL_STENCIL_TEST)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glDisable(GL.GL_BLEND)

    def _capsules(self, vp: np.ndarray, rows: np.ndarray, eye) -> None:
        n = len(rows)
        if n == 0:
            return
        prog = self.p_capsule
        GL.glUseProgram(prog.id)
        GL.glUniformMatrix4fv(prog.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glUniform3f(prog.u["u_eye"], *(float(c) for c in eye))
        GL.glBindVertexArray(self.capsule_vao)
        # Only the box's far faces: they cover the same pixels as its near ones, so each pixel
        # is traced once, and they are still there when the eye is inside a box (a camera
        # beside a capsule), where every near face would be behind it.
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(GL.GL_FRONT)
        self.counter.elements_instanced("bodies", GL.GL_TRIANGLES, self.capsule_index_count, n)
        GL.glDisable(GL.GL_CULL_FACE)

    def _skinned_bodies(self, vp: np.ndarray, figures) -> None:
        """Every skinned body of the frame in as few draws as their bones allow (one for a
        match's keeper and kicker): their meshes joined in one buffer, made once for the bodies
        on screen, and their bones in one uniform array of at most MAX_BONES."""
        batch: list = []
        for f in figures:
            if batch and sum(len(b.bones) for b in batch) + len(f.bones) > MAX_BONES:
                self._skinned_draw(vp, batch)
                batch = []
            batch.append(f)
        if batch:
            self._skinned_draw(vp, batch)

    def _skinned_draw(self, vp: np.ndarray, figures) -> None:
        key = tuple(f.key for f in figures)
        slot = self._skinned.get(key)
        if slot is None:
            mesh = joined_mesh(figures)
            vao, vbo, ebo = vertex_array(
                mesh.vertices, [Attribute(0, 3, 0), Attribute(1, 3, 3), Attribute(2, 3, 6),
                                Attribute(3, 2, 9), Attribute(4, 1, 11)],
                indices=mesh.triangles.ravel())
            slot = (vao, [vbo, ebo], mesh.triangles.size, len(mesh.vertices))
            if len(self._skinned) >= 8:  # a few looks at once (select, a match)
                old = self._skinned.pop(next(iter(self._skinned)))
                GL.glDeleteVertexArrays(1, [old[0]])
                GL.glDeleteBuffers(len(old[1]), old[1])
            self._skinned[key] = slot
        bones = np.concatenate([f.bones for f in figures]).astype(np.float32)
        prog = self.p_skin
        GL.glUseProgram(prog.id)
        GL.glUniformMatrix4fv(prog.u["u_vp"], 1, GL.GL_TRUE, vp)
        GL.glUniformMatrix4fv(prog.u["u_bones"], len(bones), GL.GL_TRUE, bones)
        GL.glBindVertexArray(slot[0])
        GL.glEnable(GL.GL_CULL_FACE)  # closed parts wound outward: their far sides never show
        GL.glCullFace(GL.GL_BACK)
        self.counter.elements("bodies", GL.GL_TRIANGLES, slot[2])
        GL.glDisable(GL.GL_CULL_FACE)
        self.stats.skinned_vertices += slot[3]
        self.stats.bones += len(bones)

    def _ball(self, vp: np.ndarray, frame: Frame) -> None:
        ball = frame.ball
        prog = self.p_ball
        GL.glUseProgram(prog.id)
        GL.glUniformMatrix4fv(prog.u["u_vp"], 1, GL.GL_TRUE, vp)
        model = _model(ball.position, ball.orientation, float(ball.radius)).astype(np.float32)
        GL.glUniformMatrix4fv(prog.u["u_model"], 1, GL.GL_TRUE, model)
        GL.glUniform1i(prog.u["u_texture"], 0)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        # uploaded at the first ball drawn, not at start: the title draws none (issue 19)
        texture = self.texture("textures/ball.png", repeat=True)
        GL.glBindTexture(GL.GL_TEXTURE_2D, texture or self.ui.white)
        GL.glBindVertexArray(self.ball_vao)
        GL.glEnable(GL.GL_CULL_FACE)  # a closed sphere wound outward: its far half never shows
        GL.glCullFace(GL.GL_BACK)
        self.counter.elements("ball", GL.GL_TRIANGLES, self.ball_index_count)
        GL.glDisable(GL.GL_CULL_FACE)

    def _slot(self, cloth: ClothView) -> _ClothSlot:
        slot = self._cloths.get(cloth.name)
        if slot is None or not slot.matches(cloth):
            if slot is not None:
                slot.release()  # the name now holds a different cloth: its old buffers go
            slot = _ClothSlot(cloth)  # first sight of this cloth (or a different cloth)
            self._cloths[cloth.name] = slot
        return slot

    def _cloth_slots(self, frame: Frame, draw_vp: np.ndarray | None) -> None:
        """Flags opaque first, then the net's twine, blended."""
        if draw_vp is None:
            return
        prog = self.p_cloth
        GL.glUseProgram(prog.id)
        GL.glUniformMatrix4fv(prog.u["u_vp"], 1, GL.GL_TRUE, draw_vp)
        GL.glUniform1i(prog.u["u_texture"], 0)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        nets = []
        for cloth in frame.cloths:
            slot = self._slot(cloth)
            slot.upload(cloth.positions)
            if _is_flag(cloth):
                # a flag: its texture (or the default flag's when it names one that is
                # missing); with no texture at all, plain cloth in its colour
                tex, tint = None, (1.0, 1.0, 1.0)
                if cloth.texture:
                    tex = self.texture(cloth.texture) or self.texture(DEFAULT_FLAG)
                if tex is None:
                    tint = tuple(cloth.colour)
                GL.glUniform4f(prog.u["u_colour"], *tint, 1.0)
                GL.glBindTexture(GL.GL_TEXTURE_2D, tex or self.ui.white)
                GL.glBindVertexArray(slot.vao)
                self.counter.elements("flag", GL.GL_TRIANGLES, slot.tri_count)
            else:
                nets.append((cloth, slot))
        if not nets:
            return
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        prog = self.p_twine
        GL.glUseProgram(prog.id)
        GL.glUniformMatrix4fv(prog.u["u_vp"], 1, GL.GL_TRUE, draw_vp)
        for cloth, slot in nets:
            GL.glBindVertexArray(slot.vao)
            r, g, b = cloth.colour
            GL.glUniform4f(prog.u["u_colour"], r * 0.92, g * 0.92, b * 0.92, 0.95)
            self.counter.elements("net", GL.GL_LINES, slot.line_count, slot.tri_count)
        GL.glDisable(GL.GL_BLEND)

    def _glows(self) -> None:
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_ONE, GL.GL_ONE)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glUseProgram(self.p_glow.id)
        view = self._view.astype(np.float32)
        proj = self._proj.astype(np.float32)
        GL.glUniformMatrix4fv(self.p_glow.u["u_view"], 1, GL.GL_TRUE, view)
        GL.glUniformMatrix4fv(self.p_glow.u["u_proj"], 1, GL.GL_TRUE, proj)
        GL.glBindVertexArray(self.glow_vao)
        self.counter.arrays_instanced("glow", GL.GL_TRIANGLES, 6, self.glow_count)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glDisable(GL.GL_BLEND)

    # -- 2D ------------------------------------------------------------------------------
    def _screen(self, frame: Frame) -> None:
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        batch = self.ui
        w, h = self.width, self.height
        batch.begin(w, h)
        self._panel_video = None  # set by _select: its intro's box under the roster
        self._effects(batch, frame)
        if frame.hud is not None and frame.scene in ("match", "replay", "results"):
            aim_px = None
            if frame.hud.aim is not None:
                x, y, _ = project_with(self._proj @ self._view,
                                       (frame.hud.aim[0], frame.hud.aim[1], 0.0), w, h)
                aim_px = (x, y)
            self._hud(batch, frame, aim_px)
        if frame.menu is not None:
            if frame.scene in ("menu", "settings", "results"):
                batch.rect(0, 0, w, h, (0.0, 0.0, 0.03, 0.35))
            if frame.scene == "select":
                batch.rect(0, 0, w, h, (0.0, 0.0, 0.03, 0.45))
                self._select(frame, batch)
            else:
                ui.draw_menu(batch, frame.menu, below_hud=frame.hud is not None)
        view = getattr(frame, "video_view", None)  # game.frame.VideoView, from game.media
        if view is not None:
            self._video(batch, view)
        if frame.overlay is not None:
            batch.flush()
            ui.draw_overlay(batch, frame.overlay)
        if frame.debug is not None:
            ui.draw_debug(batch, self.debug_lines(frame))
        cut = batch.cut
        if cut:
            self.overflow_frames += 1
            self.cut_texts = cut
        batch.flush()
        GL.glDisable(GL.GL_BLEND)
        GL.glEnable(GL.GL_DEPTH_TEST)

    def _effects(self, batch: UiBatch, frame: Frame) -> None:
        """The running effects' screen quads (game.render.ui.draw_effects), under the HUD."""
        now = frame.time
        started = self._effect_started
        for name in list(started):
            if name not in frame.effects:
                del started[name]
        for name in frame.effects:
            started.setdefault(name, now)
        w, h = batch.width, batch.height
        vp = self._vp
        targets = ui.EffectTargets()
        if frame.ball is not None and frame.scene in ("match", "replay"):
            centre = np.asarray(frame.ball.position, dtype=np.float64)
            x, y, depth = project_with(vp, centre, w, h)
            if depth > 0 and math.isfinite(x):
                _, ty, _ = project_with(vp, centre + (0.0, frame.ball.radius, 0.0), w, h)
                radius = max(2.0, abs(y - ty))
                trail = self._ball_trail
                if not trail or math.hypot(x - trail[-1][0], y - trail[-1][1]) > 1.0:
                    trail.append((x, y))
                del trail[:-8]
                targets.ball = (x, y, radius)
                targets.trail = tuple(trail[:-1])
        else:
            self._ball_trail.clear()
        if not frame.effects:
            return
        if frame.keepers and frame.scene in ("match", "replay"):
            body = frame.keepers[0]
            caps = np.asarray(body.capsules, dtype=np.float64)
            ends = np.concatenate([caps[:, 0:3], caps[:, 3:6]])
            clip = np.c_[ends, np.ones(len(ends))] @ vp.T.astype(np.float64)
            front = clip[:, 3] > 1e-6
            if front.any():
                ndc = clip[front, :2] / clip[front, 3:4]
                px = (ndc[:, 0] + 1) * 0.5 * w
                py = (1 - ndc[:, 1]) * 0.5 * h
                targets.keeper = (float(px.min()), float(py.min()), float(px.max()),
                                  float(py.max()))
                hands = []
                for i, name in enumerate(body.names):
                    if "hand" in name or "glove" in name:
                        mid = (caps[i, 0:3] + caps[i, 3:6]) / 2
                        hx, hy, d = project_with(vp, mid, w, h)
                        if d > 0:
                            _, ry, _ = project_with(vp, mid + (0.0, caps[i, 6], 0.0), w, h)
                            hands.append((hx, hy, max(3.0, abs(hy - ry))))
                targets.hands = tuple(hands)
        ages = {name: now - t for name, t in started.items()}
        ui.draw_effects(batch, frame.effects, frame.effect_dir, now, targets, ages)

    def _hud(self, batch: UiBatch, frame: Frame, aim_px) -> None:
        """The HUD's quads, laid out again only when what they show changed.

        Laying the HUD out is most of the renderer's Python per frame; a HUD that reads the same
        (every HudView field, the aim's pixel, the screen size, the message's pulse and the
        replay's blink, which step HUD_PULSE_HZ times a second, and no text texture evicted)
        reuses last frame's quads, and
        UiBatch.flush then sees the same quads and uploads nothing.
        """
        hud, replay = ui.settled(frame.hud), frame.scene == "replay"
        animated = hud.message or replay or any(
            b is not None and (b.status == "on" or b.flash) for b in hud.badges)
        clock = math.floor(frame.time * HUD_PULSE_HZ) / HUD_PULSE_HZ if animated else 0.0
        key = (list(vars(hud).values()), aim_px, replay, batch.width, batch.height, clock,
               batch.text.evicted)  # a text texture deleted since: lay out (and make) again
        try:
            same = key == self._hud_key
        except ValueError:  # an array-valued field: compare no further, lay it out again
            same = False
        if same:
            batch.extend(self._hud_quads)
            return
        mark = batch.mark()
        ui.draw_hud(batch, hud, aim_px, replay, clock)
        self._hud_quads, self._hud_key = batch.since(mark), key

    def _video(self, batch: UiBatch, view) -> None:
        """A video's current picture: full screen (letterboxed) or in the select panel.

        One VideoTexture per VideoView.key, sized once; it uploads only when `serial` changes.
        """
        from game.render.video_texture import VideoTexture

        h_img, w_img = view.image.shape[:2]
        tex = self._videos.get(view.key)
        if tex is None or (tex.width, tex.height) != (w_img, h_img):
            if tex is not None:
                tex.delete()
            tex = VideoTexture(w_img, h_img)
            self._videos[view.key] = tex
        tex.show_view(view)
        if view.placement == "panel":
            x0, y0, x1, y1 = self._panel_video or ui.select_layout(batch, 0).video
        else:
            x0, y0, x1, y1 = 0.0, 0.0, float(batch.width), float(batch.height)
            batch.rect(x0, y0, x1, y1, (0.0, 0.0, 0.0, 1.0))
        scale = min((x1 - x0) / w_img, (y1 - y0) / h_img)
        w, h = w_img * scale, h_img * scale
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        # texture row 0 is the picture's top: v = 0 at the top of the quad
        batch.rect(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2, ui.WHITE, tex.texture,
                   (0.0, 0.0, 1.0, 1.0))

    def _select(self, frame: Frame, batch: UiBatch) -> None:
        """Character select: the roster with both cursors, a panel per player, and each
        player's keeper (frame.keepers, in player order) standing in his panel to one scale."""
        menu = frame.menu
        layout = ui.select_layout(batch, len(menu.items))
        self.select_layout = layout  # where it was drawn, for tests and tools
        flags = [self.texture(f"textures/flag_{p.character}.png") or self.texture(DEFAULT_FLAG)
                 for p in menu.players[:2]]
        bodies = frame.keepers[:2] if len(frame.keepers) >= len(menu.players[:2]) else []
        ui.draw_select(batch, menu, layout, flags, bool(bodies))
        self._panel_video = layout.video
        batch.flush()
        for body, rect in zip(bodies, layout.bodies, strict=False):
            self._body_to_scale(body, rect)

    def _body_to_scale(self, body, rect) -> None:
        """One keeper in a box at ui.body_scale's fixed pixels per metre, feet on its ground
        line: a near-orthographic camera (a narrow field of view from far off), turned a little
        for depth, so his height in pixels is his height in metres times the same factor for
        every keeper."""
        rows = body_rows(body)[:MAX_CAPSULES]
        traced = untraced_rows(body)
        x0, y0, x1, y1 = rect
        vx, vy = int(x0), int(self.height - y1)
        vw, vh = int(x1 - x0), int(y1 - y0)
        if vw < 2 or vh < 2:
            return
        centre_x = float(np.mean(rows[:, [0, 3]]))
        centre_z = float(np.mean(rows[:, [2, 5]]))
        half = ui.PREVIEW_METRES / 2
        fov = 6.0
        distance = half / np.tan(np.radians(fov / 2))
        turn = np.radians(20.0)
        target = (centre_x, ui.FLOOR + half, centre_z)
        eye = (target[0] + np.sin(turn) * distance, target[1], target[2] + np.cos(turn) * distance)
        cam = Camera(eye=eye, target=target, fov_y_deg=fov)
        vp = view_projection(cam, vw, vh).astype(np.float32)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(vx, vy, vw, vh)
        GL.glViewport(vx, vy, vw, vh)
        GL.glClear(GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDisable(GL.GL_BLEND)
        if len(traced):
            self._upload_capsules(traced)
            self._capsules(vp, traced, eye)
        self._skinned_bodies(vp, figures_of([body], None))
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_BLEND)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glViewport(0, 0, self.width, self.height)

    def debug_lines(self, frame: Frame) -> list[str]:
        """F3 lines, re-made four times a second so their textures are not rebuilt each frame."""
        now = time.perf_counter()
        if now - self._debug_at >= 0.25 or not self._debug_lines:
            self._debug_at = now
            d = frame.debug or {}
            lines = [f"fps {self.stats.fps:5.1f}", f"frame {self.stats.frame_ms:5.2f} ms",
                     f"cpu {self.stats.cpu_ms:5.2f} ms (draw {self.stats.draw_ms:5.2f} wall)",
                     f"draw calls {self.stats.draw_calls}"]
            if "physics_ms" in d:
                lines.append(f"physics {float(d['physics_ms']):5.2f} ms")
            for k, v in d.items():
                if k not in SHOWN_BY_RENDERER:
                    lines.append(f"{k} {v:.2f}" if isinstance(v, float) else f"{k} {v}")
            self._debug_lines = lines
        return self._debug_lines
