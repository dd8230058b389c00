"""The UI pass: the 2D layers over the picture (effects, HUD, menus, the select screen, video,
overlay, the F3 numbers), all in one UiBatch (one texture for text, panels and dots)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from OpenGL import GL

from game.frame import Frame
from game.render import ui
from game.render.batch import UiBatch
from game.render.camera import project_with
from game.render.gpu import Counter
from game.render.passes.preview import PreviewPass
from game.render.passes.shared import DEFAULT_FLAG
from game.render.stats import RenderStats

HUD_PULSE_HZ = 20  # steps per second of the HUD message's pulse and the replay's blink
# F3 keys the overlay's first lines already show from the renderer's own numbers
SHOWN_BY_RENDERER = ("physics_ms", "frame_ms", "draw_calls")


class ScreenPass:
    """Owns the UI batch (its buffers and text textures) and the video textures."""

    def __init__(self, counter: Counter, stats: RenderStats, preview: PreviewPass,
                 texture: Callable[[str], int | None]) -> None:
        self.stats = stats
        self.preview = preview
        self.texture = texture
        self.batch = UiBatch(counter)
        self.videos: dict[str, Any] = {}  # VideoView.key -> game.render.video_texture
        self._panel_video: tuple[float, float, float, float] | None = None  # select's layout
        self.select_layout: ui.SelectLayout | None = None  # the last select screen's boxes
        self._hud_key: tuple | None = None  # what the HUD showed last frame (see _hud)
        self._hud_quads: list[tuple] = []
        self.overflow_frames = 0  # frames on which some text did not fit (the goal is none)
        self.cut_texts: list[ui.TextBox] = []  # the last such frame's cut strings
        self._ball_trail: list[tuple[float, float]] = []  # the ball on screen, recent frames
        self._effect_started: dict[str, float] = {}  # effect -> frame.time it appeared
        self.debug_lines_made: list[str] = []
        self._debug_at = -1.0

    def release(self) -> None:
        for video in self.videos.values():
            video.delete()
        self.videos.clear()
        self.batch.release()

    def draw(self, frame: Frame, view: np.ndarray, proj: np.ndarray, vp: np.ndarray,
             w: int, h: int) -> None:
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        batch = self.batch
        batch.begin(w, h)
        self._panel_video = None  # set by _select: its intro's box under the roster
        self._effects(batch, frame, vp)
        if frame.hud is not None and frame.scene in ("match", "replay", "results"):
            aim_px = None
            if frame.hud.aim is not None:
                x, y, _ = project_with(proj @ view, (frame.hud.aim[0], frame.hud.aim[1], 0.0),
                                       w, h)
                aim_px = (x, y)
            self._hud(batch, frame, aim_px)
        if frame.menu is not None:
            if frame.scene in ("menu", "settings", "results"):
                batch.rect(0, 0, w, h, (0.0, 0.0, 0.03, 0.35))
            if frame.scene == "select":
                batch.rect(0, 0, w, h, (0.0, 0.0, 0.03, 0.45))
                self._select(frame, batch, w, h)
            else:
                ui.draw_menu(batch, frame.menu, below_hud=frame.hud is not None)
        view_video = getattr(frame, "video_view", None)  # game.frame.VideoView, game.media
        if view_video is not None:
            self._video(batch, view_video)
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

    def _effects(self, batch: UiBatch, frame: Frame, vp: np.ndarray) -> None:
        """The running effects' screen quads (game.render.ui.draw_effects), under the HUD."""
        now = frame.time
        started = self._effect_started
        for name in list(started):
            if name not in frame.effects:
                del started[name]
        for name in frame.effects:
            started.setdefault(name, now)
        w, h = batch.width, batch.height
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
        tex = self.videos.get(view.key)
        if tex is None or (tex.width, tex.height) != (w_img, h_img):
            if tex is not None:
                tex.delete()
            tex = VideoTexture(w_img, h_img)
            self.videos[view.key] = tex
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

    def _select(self, frame: Frame, batch: UiBatch, w: int, h: int) -> None:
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
            self.preview.draw(body, rect, w, h)

    def debug_lines(self, frame: Frame) -> list[str]:
        """F3 lines, re-made four times a second so their textures are not rebuilt each frame
        (an empty `debug_lines_made` makes them again at once)."""
        now = time.perf_counter()
        if now - self._debug_at >= 0.25 or not self.debug_lines_made:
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
            self.debug_lines_made = lines
        return self.debug_lines_made
