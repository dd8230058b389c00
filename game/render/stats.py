"""What a renderer reports about its last frame; shared by the GL and the null renderer, and
free of OpenGL so the null renderer (and the dummy-driver tests) can use it."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class RenderStats:
    """What the last frame cost: draw calls (all of them, by pass), the drawing thread's CPU
    milliseconds in `draw` (cpu_ms) and the wall milliseconds `draw` took (draw_ms, which also
    counts waiting, e.g. for llvmpipe's worker threads)."""

    draw_calls: int = 0
    cpu_ms: float = 0.0
    draw_ms: float = 0.0
    by_pass: dict[str, int] = field(default_factory=dict)
    instances: dict[str, int] = field(default_factory=dict)
    fps: float = 0.0
    frame_ms: float = 0.0
    skinned_vertices: int = 0  # vertices of the skinned bodies drawn (game.render.skinning)
    bones: int = 0  # bone matrices those bodies were posed by
