"""The stadium renderer on real Mesa GL: what should be on screen is where the camera puts it."""

from dataclasses import replace

import numpy as np
import pytest

from game.testing import samples

pytestmark = pytest.mark.gl

W, H = 640, 360


@pytest.fixture(scope="module")
def renderer(gl_window):
    from game.render.gl import GLRenderer

    assert gl_window.get_size() == (W, H)
    return GLRenderer(W, H)


def render(renderer, frame) -> np.ndarray:
    from game.render.window import read_pixels

    renderer.draw(frame)
    return read_pixels(W, H).astype(int)


def at(pixels, xy) -> np.ndarray:
    x, y = int(round(xy[0])), int(round(xy[1]))
    assert 0 <= x < W and 0 <= y < H, f"{xy} is off screen"
    return pixels[y, x]


def is_grass(rgb) -> bool:
    r, g, b = (int(c) for c in rgb)
    return g > r + 25 and g > b + 25


@pytest.mark.parametrize("scene", samples.SCENES)
def test_every_scene_draws_a_picture_within_the_draw_call_budget(renderer, scene):
    pixels = render(renderer, samples.sample_frame(scene, 1.0))
    assert pixels.std() > 20  # a picture, not a cleared screen
    assert 0 < renderer.stats.draw_calls <= 50
    grass = np.mean([is_grass(p) for p in pixels[int(H * 0.8)::7, ::7].reshape(-1, 3)])
    if scene in ("match", "replay", "menu"):
        assert grass > 0.3  # the pitch fills the lower part of the picture


def test_pause_dims_the_match_behind_its_menu(renderer):
    match = render(renderer, samples.sample_frame("match", 1.0))
    paused = render(renderer, samples.sample_frame("pause", 1.0))
    bottom = slice(int(H * 0.8), H)
    assert paused[bottom].mean() < 0.7 * match[bottom].mean()
    assert renderer.stats.by_pass["ui"] > 1  # the HUD, then the pause layer over it


def test_the_goal_posts_are_white_where_the_camera_projects_them(renderer):
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    pixels = render(renderer, frame)
    for x in (-3.72, 3.72):
        for y in (0.6, 1.8):
            rgb = at(pixels, project(frame.camera, (x, y, 0.05), W, H))  # front face
            assert rgb.min() > 150 and rgb.max() - rgb.min() < 40, (x, y, rgb)
    rgb = at(pixels, project(frame.camera, (0.0, 2.50, 0.05), W, H))  # crossbar
    assert rgb.min() > 150, rgb
    # beside the post, on the pitch in front of the goal, it is grass, not white
    assert is_grass(at(pixels, project(frame.camera, (-5.5, 0.0, 1.5), W, H)))


def test_the_ball_is_drawn_where_the_camera_projects_it(renderer):
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    centre = project(frame.camera, frame.ball.position, W, H)
    with_ball = render(renderer, frame)
    frame.ball.position = np.array([0.0, -5.0, 11.0])  # under the pitch
    without = render(renderer, frame)
    x, y = int(round(centre[0])), int(round(centre[1]))
    patch = np.abs(with_ball[y - 1:y + 2, x - 1:x + 2] - without[y - 1:y + 2, x - 1:x + 2])
    assert patch.max() > 60  # the ball changes what is at its projected centre
    assert not is_grass(at(with_ball, centre))
    assert is_grass(at(without, centre))


def test_the_balls_texture_turns_with_its_orientation(renderer):
    from game.frame import Camera
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    ball = np.array([0.0, 0.11, 11.0])
    frame.kicker, frame.keepers = None, []
    frame.ball.position = ball
    frame.camera = Camera(eye=(0.0, 0.4, 11.8), target=tuple(ball), fov_y_deg=30.0)
    frame.ball.orientation = np.identity(3)
    still = render(renderer, frame)
    c, s = np.cos(0.7), np.sin(0.7)  # turned 40 degrees about its vertical axis
    frame.ball.orientation = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    turned = render(renderer, frame)
    x, y, _ = project(frame.camera, ball, W, H)
    r = 20  # pixels: well inside the ball's disc from this close
    disc = (slice(int(y) - r, int(y) + r), slice(int(x) - r, int(x) + r))
    assert np.abs(turned[disc] - still[disc]).max(axis=2).mean() > 20  # the panels moved
    assert np.abs(turned[:40] - still[:40]).max() <= 2  # and nothing else did


def test_a_keeper_wears_his_shirt_where_his_torso_is(renderer):
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    frame.kicker = None  # nobody between the camera and the goal
    keeper = frame.keepers[0]
    keeper.primary = (0.1, 0.2, 0.95)  # a blue shirt
    torso = keeper.capsules[list(keeper.names).index("torso")]
    middle = (torso[0:3] + torso[3:6]) / 2
    rgb = at(render(renderer, frame), project(frame.camera, middle, W, H))
    assert rgb[2] > rgb[0] + 40 and rgb[2] > rgb[1] + 20, rgb


def test_a_traced_capsule_covers_its_radius_and_no_more_in_its_own_colour(renderer):
    from game.frame import BodyView
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    frame.kicker, frame.ball = None, None
    a, b, r = np.array([-2.0, 1.0, 6.0]), np.array([2.0, 1.0, 6.0]), 0.3  # lying across
    red = (0.9, 0.05, 0.05)
    # a part the skinned mesh has no shape for ("bar") is drawn as its traced capsule
    frame.keepers = [BodyView(capsules=np.array([[*a, *b, r]]), names=("bar",),
                              primary=red, secondary=red)]
    pixels = render(renderer, frame)
    up = np.array([0.0, 1.0, 0.0])
    for x in (-1.0, 0.0, 1.0):  # along the side
        centre = np.array([x, 1.0, 6.0])
        inside = at(pixels, project(frame.camera, centre + 0.8 * r * up, W, H))
        assert inside[0] > 2 * inside[1] and inside[0] > 2 * inside[2], inside
        outside = at(pixels, project(frame.camera, centre + 1.3 * r * up, W, H))
        assert not (outside[0] > 2 * outside[1] and outside[0] > 2 * outside[2]), outside
    # a cap: the round end reaches r past b along the axis, and not 1.3 r
    tip = at(pixels, project(frame.camera, b + np.array([0.8 * r, 0.0, 0.0]), W, H))
    assert tip[0] > 2 * tip[1], tip
    past = at(pixels, project(frame.camera, b + np.array([1.3 * r, 0.0, 0.0]), W, H))
    assert not past[0] > 2 * past[1], past


def test_a_capsule_whose_box_holds_the_eye_is_still_drawn(renderer):
    from game.frame import BodyView, Camera

    frame = samples.sample_frame("match", 1.0)
    frame.kicker, frame.ball = None, None
    frame.camera = Camera(eye=(0.0, 2.7, 20.0), target=(0.0, 2.7, 0.0))
    # the axis 0.8 m below and 0.8 m ahead of the eye, radius 1: the eye is 1.13 m from the
    # axis (outside the capsule) but inside the box round it; straight ahead meets it at 0.2 m
    red = (0.9, 0.05, 0.05)
    frame.keepers = [BodyView(capsules=np.array([[-2.0, 1.9, 19.2, 2.0, 1.9, 19.2, 1.0]]),
                              names=("bar",), primary=red, secondary=red)]
    centre = render(renderer, frame)[H // 2, W // 2]
    assert centre[0] > 2 * centre[1] and centre[0] > 2 * centre[2], centre


def test_the_ball_casts_a_shadow_along_each_towers_rays_and_nowhere_else(renderer):
    from game.render.camera import project
    from game.render.stadium import SHADOW_LIGHTS

    frame = samples.sample_frame("match", 1.0)
    frame.keepers, frame.kicker = [], None  # only the ball casts a shadow
    ball = np.array([1.5, 1.2, 8.0])  # in the air, clear of the net and the goal
    frame.ball.position = ball
    frame.ball.radius = 0.6  # a shadow some pixels wide at this distance
    lit = render(renderer, frame)
    frame.ball.position = np.array([0.0, -5.0, 11.0])  # under the pitch: no shadow at all
    bare = render(renderer, frame)
    for lamp in SHADOW_LIGHTS:
        lamp = np.asarray(lamp)
        t = lamp[1] / (lamp[1] - ball[1])  # the lamp's ray through the ball meets y = 0
        ground = lamp + (ball - lamp) * t
        shade = at(lit, project(frame.camera, ground, W, H))
        assert shade.sum() < 0.85 * at(bare, project(frame.camera, ground, W, H)).sum()
        # 2 m to the side of the lamp's ray (3 shadow radii), the grass is as with no ball
        across = np.array([lamp[2] - ground[2], 0.0, ground[0] - lamp[0]])
        sides = [ground + k * across / np.linalg.norm(across) for k in (2.0, -2.0)]
        on_screen = [np.array(project(frame.camera, p, W, H)[:2]) for p in sides]
        ball_xy = np.array(project(frame.camera, ball, W, H)[:2])
        xy = max(on_screen, key=lambda q: np.linalg.norm(q - ball_xy))  # not behind the ball
        assert np.abs(at(lit, xy) - at(bare, xy)).max() <= 2


def test_a_shot_into_the_net_changes_its_pixels_through_one_buffer(renderer):
    from game.render.camera import project

    frame = samples.sample_frame("replay", 1.0)
    net = next(c for c in frame.cloths if c.name == "net")
    rest = samples.net_cloth(struck=False).positions
    struck = samples.net_cloth(struck=True).positions
    moved = np.linalg.norm(struck - rest, axis=1) > 0.05
    assert moved.sum() > 10  # the shot really pushed the net out
    frame.ball.position = np.array([0.0, -5.0, 11.0])  # only the net differs between pictures
    net.positions[:] = rest
    before = render(renderer, frame)
    slot = renderer.cloth.slots["net"]
    buffer, uploads = slot.positions, slot.uploads
    net.positions[:] = struck  # in place, as physics updates its arrays
    after = render(renderer, frame)
    assert renderer.cloth.slots["net"].positions == buffer  # the same buffer, updated in place
    assert renderer.cloth.slots["net"].uploads == uploads + 1
    pts = np.array([project(frame.camera, p, W, H)[:2] for p in struck[moved]])
    (x0, y0), (x1, y1) = pts.min(0) - 4, pts.max(0) + 4
    region = (slice(max(int(y0), 0), int(y1)), slice(max(int(x0), 0), int(x1)))
    changed = np.abs(after[region] - before[region]).max(axis=2) > 40
    assert changed.sum() > 100


def test_a_flags_texture_colours_appear_on_screen(renderer):
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    flag = next(c for c in frame.cloths if c.name == "flag_right")
    middle = flag.positions.mean(axis=0)
    cx, cy, _ = project(frame.camera, middle, W, H)
    window = (slice(int(cy) - 6, int(cy) + 7), slice(int(cx) - 9, int(cx) + 10))

    def mean_colour(texture: str) -> np.ndarray:
        flag.texture = texture
        return render(renderer, frame)[window].reshape(-1, 3).mean(0)

    frost = mean_colour("textures/flag_frost.png")  # ice blue with a white snowflake
    titan = mean_colour("textures/flag_titan.png")  # red with a gold band
    assert frost[2] > frost[0] + 40  # blue dominates where the frost flag flies
    assert titan[0] > titan[2] + 40  # red dominates where the titan flag flies


def test_the_crowd_is_thousands_of_spectators_in_one_instanced_draw(renderer, monkeypatch):
    from OpenGL import GL

    from game.render.meshes import CROWD_BLOCK

    calls = []
    real = GL.glDrawElementsInstanced

    def counting(mode, count, kind, offset, instances):
        calls.append((count, instances))
        return real(mode, count, kind, offset, instances)

    monkeypatch.setattr(GL, "glDrawElementsInstanced", counting)
    monkeypatch.setattr(renderer, "static_cache", False)  # draw the crowd this frame
    render(renderer, samples.sample_frame("match", 1.0))
    crowd = [c for c in calls if c[0] == renderer.stadium.spectator_indices]
    assert len(crowd) == 1
    stadium = renderer.stadium
    assert crowd[0][1] == stadium.crowd_visible <= stadium.crowd_size  # culled to the view
    assert crowd[0][1] * CROWD_BLOCK >= 2000  # still thousands of fans in the picture
    assert renderer.stats.by_pass["crowd"] == 1


def test_hud_text_is_rendered_once_into_the_atlas_and_the_hud_is_one_draw(renderer,
                                                                          monkeypatch):
    from OpenGL import GL

    frame = samples.sample_frame("match", 1.0)
    render(renderer, frame)
    made = []
    real = GL.glGenTextures
    monkeypatch.setattr(GL, "glGenTextures", lambda n: made.append(n) or real(n))
    text = renderer.ui.text
    created, writes = text.created, renderer.ui.atlas.writes
    render(renderer, frame)
    assert made == [] and text.created == created and renderer.ui.atlas.writes == writes
    assert renderer.stats.by_pass["ui"] == 1  # text, panels and dots: one texture, one draw
    frame.hud.message = "SAVED!"
    render(renderer, frame)
    # a new string is written into the atlas: no texture is made for it
    assert text.created == created + 1 and renderer.ui.atlas.writes == writes + 1
    assert made == []


def test_a_full_atlas_spills_mid_frame_and_starts_again_between_frames(gl_window):
    from game.render.gl import GLRenderer
    from game.render.text import ATLAS_SIZE

    small = GLRenderer(W, H)
    frame = samples.sample_frame("match", 1.0)
    render(small, frame)
    before = render(small, frame)  # the still camera's picture, as every later frame draws it
    text = small.ui.text
    # strings of one height fill shelves across the atlas until one does not fit
    i = 0
    while text.spilled == 0:
        entry = text.get(f"filler {i:05d} " * 4, 40)
        i += 1
        assert i < ATLAS_SIZE  # it must fill at some point
    assert entry.own and text.evicted == 0  # mid-frame nothing on screen is written over
    held = len(text)
    after = render(small, frame)  # the next frame starts the atlas again, lays the HUD out
    assert text.evicted >= held and text.spilled == 0
    assert np.abs(after - before).max() <= 2


def test_a_string_larger_than_the_atlas_gets_a_texture_of_its_own(renderer):
    from game.render.text import ATLAS_SIZE

    atlas = renderer.ui.atlas
    big = renderer.ui.text.get("W" * (ATLAS_SIZE // 20), 60)
    assert big.width > atlas.size and big.own and big.texture != atlas.texture


def test_resize_draws_into_the_new_size(renderer):
    from game.render.gl import SKY_CLEAR

    try:
        renderer.resize(W // 2, H // 2)
        pixels = render(renderer, samples.sample_frame("match", 1.0))
    finally:
        renderer.resize(W, H)
    clear = np.round(np.array(SKY_CLEAR) * 255)
    assert np.abs(pixels[5, W - 5] - clear).max() <= 1  # outside the viewport: only cleared
    assert pixels[H // 2:, : W // 2].std() > 20  # the scene fills the bottom-left quarter


def test_the_f3_overlay_shows_fps_frame_time_draw_calls_and_physics_time(renderer):
    frame = samples.sample_frame("match", 1.0)
    plain = render(renderer, frame)
    before = replace(renderer.stats)  # the overlay reports the last finished frame
    frame.debug = {"physics_ms": 1.25, "substeps": 8}
    renderer.screen.debug_lines_made = []  # make it read this frame's numbers now
    shown = render(renderer, frame)
    lines = list(renderer.screen.debug_lines_made)  # this frame's lines (no re-make since)
    assert lines[0].startswith("fps") and lines[1].startswith("frame")  # this draw's own
    assert f"draw calls {before.draw_calls}" in lines
    assert "physics  1.25 ms" in lines and "substeps 8" in lines
    # the drawing thread's CPU time and the draw's wall time, both measured (no race between
    # the two clocks is asserted: that would be a timed test)
    assert before.cpu_ms > 0 and before.draw_ms > 0
    assert lines[2] == f"cpu {before.cpu_ms:5.2f} ms (draw {before.draw_ms:5.2f} wall)"
    corner = (slice(10, 60), slice(10, 120))
    assert np.abs(shown[corner] - plain[corner]).max() > 60  # drawn in the top-left corner


def test_a_flag_without_a_texture_flies_in_its_own_colour(renderer):
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    flag = next(c for c in frame.cloths if c.name == "flag_right")
    flag.texture, flag.colour = None, (0.9, 0.1, 0.1)  # as a state that gives only a colour
    cx, cy, _ = project(frame.camera, flag.positions.mean(axis=0), W, H)
    patch = render(renderer, frame)[int(cy) - 3:int(cy) + 4, int(cx) - 5:int(cx) + 6]
    mean = patch.reshape(-1, 3).mean(0)
    assert mean[0] > mean[1] + 40 and mean[0] > mean[2] + 40  # red, not net twine


def test_a_video_picture_fills_the_screen_and_is_uploaded_once_per_new_picture(renderer):
    pytest.importorskip("game.render.video_texture")
    from types import SimpleNamespace

    frame = samples.sample_frame("menu", 1.0)
    image = np.zeros((90, 160, 3), dtype=np.uint8)
    image[:45] = (250, 20, 20)  # red top half, blue bottom half: the picture stays upright
    image[45:] = (20, 20, 250)
    frame.video_view = SimpleNamespace(key="intro.mp4", image=image, serial=1, placement="full")
    pixels = render(renderer, frame)
    top, bottom = pixels[H // 4, W // 2], pixels[3 * H // 4, W // 2]
    assert top[0] > 200 and top[2] < 60 and bottom[2] > 200 and bottom[0] < 60
    texture = renderer.screen.videos["intro.mp4"]
    uploads = texture.uploads
    render(renderer, frame)  # same serial: nothing uploaded
    assert texture.uploads == uploads


def test_a_still_camera_reuses_the_stadium_picture_and_looks_the_same(renderer, monkeypatch):
    frame = samples.sample_frame("match", 1.0)
    monkeypatch.setattr(renderer, "static_cache", False)
    live = render(renderer, frame)
    live_calls = renderer.stats.draw_calls
    monkeypatch.setattr(renderer, "static_cache", True)
    render(renderer, frame)  # the camera held still: the background is drawn once here
    cached = render(renderer, frame)
    assert renderer.counter.background_copies == 1
    assert "stadium" not in renderer.stats.by_pass and "crowd" not in renderer.stats.by_pass
    assert renderer.stats.draw_calls < live_calls
    close = (np.abs(cached - live).max(axis=2) <= 2).mean()
    assert close > 0.995  # the same picture, give or take rounding in a few pixels
    frame.camera.eye = (0.5, 2.7, 20.0)  # the camera moves: drawn live again
    render(renderer, frame)
    assert renderer.stats.by_pass["stadium"] == 1 and renderer.counter.background_copies == 0
