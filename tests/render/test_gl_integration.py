"""What the renderer does with the real states' data: the scene's crowd mood, the F3 physics
numbers, and a real match's flag textures."""


import numpy as np
import pytest

from game.testing import samples

from .gl_frames import H, W, render

pytestmark = pytest.mark.gl




def changed(a, b) -> int:
    return int((np.abs(a - b).max(axis=2) > 8).sum())


def test_the_crowd_follows_the_scenes_mood_in_one_instanced_draw(renderer, monkeypatch):
    monkeypatch.setattr(renderer, "static_cache", False)
    frame = samples.sample_frame("match", 1.0)
    frame.hud.message = ""

    def at(time, crowd, message=""):
        frame.time, frame.crowd, frame.hud.message = time, crowd, message
        return render(renderer, frame)

    assert changed(at(1.0, "cheering"), at(1.3, "cheering")) > 500  # the fans jump
    assert renderer.stats.by_pass["crowd"] == 1
    assert changed(at(1.0, "still"), at(1.3, "still")) == 0  # not a fan moves
    still = at(1.0, "still")
    goal = at(1.3, "still", "GOAL!")
    hud_rows = slice(0, 110)  # the scoreboard and the message, not the stands
    assert changed(still[110:], goal[110:]) == 0  # still means still, even for a goal
    assert changed(still[hud_rows], goal[hud_rows]) > 0
    assert changed(at(1.0, "idle"), at(1.3, "idle")) == 0  # idle stands ...
    assert changed(at(1.0, "idle", "GOAL!")[110:], at(1.3, "idle", "GOAL!")[110:]) > 500


def test_the_f3_overlay_lists_a_real_worlds_physics_numbers(renderer):
    from game.physics import MatchWorld
    from game.states.pitch import physics_debug

    world = MatchWorld(preset="medium", seed=0)
    for _ in range(3):
        world.step()
    frame = samples.sample_frame("match", 1.0)
    plain = render(renderer, frame)
    frame.debug = physics_debug(world)
    renderer.screen.debug_lines_made = []
    shown = render(renderer, frame)
    lines = renderer.debug_lines(frame)
    for key in ("preset", "solver", "substeps", "iterations", "physics_ms_mean", "max_strain"):
        assert any(line.startswith(key + " ") for line in lines), key
    assert "preset medium" in lines
    assert any(line.startswith("physics ") and line.endswith(" ms") for line in lines)
    s = H / 720
    last = (12 + 22 * (len(lines) - 1)) * s  # the top of the last line
    rows = slice(int(last), int(last + 16 * s))
    assert changed(shown[rows, 10:120], plain[rows, 10:120]) > 20  # every line is drawn


def test_a_real_match_frame_flies_the_keepers_flag_textures(renderer, tmp_path):
    from game.app import App
    from game.render.camera import project
    from game.render.null import NullRenderer
    from game.settings import load_all
    from tests.play.test_integration import match_state

    settings, base, _ = load_all(None, tmp_path / "user.yaml")  # no set_mode: GL stays
    app = App(settings, base, NullRenderer(W, H), headless=True)
    app.load_roster()
    state, a, _ = match_state(app)
    frame = state.view()
    flag = next(c for c in frame.cloths if c.name == "flag_left")
    assert flag.texture == f"textures/flag_{a.id}.png"
    centre = project(frame.camera, flag.positions.mean(axis=0), W, H)
    cx, cy = int(centre[0]), int(centre[1])
    window = (slice(cy - 3, cy + 4), slice(cx - 3, cx + 4))
    textured = render(renderer, frame)[window].reshape(-1, 3).mean(0)
    flag.texture = None  # the plain cloth it flew before: its colour
    plain = render(renderer, frame)[window].reshape(-1, 3).mean(0)
    assert np.abs(textured - plain).max() > 30


def test_an_unchanged_hud_is_not_laid_out_again_and_looks_the_same(renderer, monkeypatch):
    from game.render import ui

    calls = []
    real = ui.draw_hud
    monkeypatch.setattr(ui, "draw_hud", lambda *a: calls.append(1) or real(*a))
    monkeypatch.setattr(renderer, "static_cache", False)  # the same 3D picture every time
    frame = samples.sample_frame("match", 1.0)
    first = render(renderer, frame)
    laid_out = len(calls)
    again = render(renderer, frame)
    assert len(calls) == laid_out  # the same HUD: last frame's quads
    assert changed(first, again) == 0
    frame.hud.score = (3, 1)  # a goal: the scoreboard must change at once
    scored = render(renderer, frame)
    assert len(calls) == laid_out + 1
    assert changed(first[:110], scored[:110]) > 20


def test_a_running_clip_export_shows_a_filling_bar_in_the_replay_hud(renderer, monkeypatch):
    from game.render import ui

    monkeypatch.setattr(renderer, "static_cache", False)
    frame = samples.sample_frame("replay", 1.0)
    frame.hud.progress = None
    plain = render(renderer, frame)
    frame.hud.progress = 0.0
    empty = render(renderer, frame)
    frame.hud.progress = 0.75
    filled = render(renderer, frame)
    h, w = plain.shape[:2]
    assert changed(plain, empty) > 0  # the bar's frame appears
    row = filled[int(h * 0.17 + 48 * ui_scale(renderer) + 7 * ui_scale(renderer))]
    accent = np.round(np.array(ui.ACCENT[:3]) * 255)
    lit = np.abs(row.astype(int) - accent).max(axis=1) <= 40
    left, right = lit[: w // 2].sum(), lit[w // 2:].sum()
    assert left > 50 and right > 10  # three quarters full: past the middle
    frame.hud.progress = 0.25
    quarter = render(renderer, frame)[int(h * 0.17 + 48 * ui_scale(renderer)
                                          + 7 * ui_scale(renderer))]
    lit_q = np.abs(quarter.astype(int) - accent).max(axis=1) <= 40
    assert lit_q[w // 2:].sum() < right  # a quarter full: less of the bar is lit


def ui_scale(renderer) -> float:
    return renderer.height / 720.0
