"""The game's screens build their worlds from their scenes; a replay seen from another camera
(with its flags culled) still reproduces the match's kick bit for bit."""

from __future__ import annotations

from game.input.actions import Controls
from game.match.session import MatchSession, Side, make_replay_world, replay_kick
from game.states.backdrop import Backdrop, watch
from game.states.pitch import BEHIND_GOAL, BEHIND_KICKER

IDLE = [Controls(), Controls()]


def test_each_screen_builds_only_what_its_scene_declares():
    menu, settings, results = Backdrop("menu"), Backdrop("settings"), Backdrop("results")
    assert settings.world is None and settings.cloth_views() == []
    assert menu.world.net is None and len(menu.world.flags) == 1
    assert [v.name for v in results.cloth_views()] == ["net", "flag_left", "flag_right"]
    for _ in range(40):
        menu.step()
        settings.step()
        results.step()
    assert menu.crowd_steps == 40 and settings.crowd_steps == 0  # crowd: idle vs still
    assert menu.world.component_steps["flag_left"] > 0
    assert results.world.schedule.asleep("net")  # calm: asleep after 0.5 s


def test_the_match_world_comes_from_the_match_scene_and_its_replay_is_bit_identical():
    session = MatchSession((Side("A", cpu="hard"), Side("B", cpu="hard")), seed=8, preset="low")
    world = session.kick.world
    assert world.schedule is not None and world.net is not None and len(world.flags) == 2
    result = None
    while result is None:
        watch(session.kick.world, BEHIND_KICKER)
        result = session.step(IDLE)
    playback = replay_kick(result.setup, result.inputs, world_factory=make_replay_world)
    kick = next(playback)
    watch(kick.world, BEHIND_GOAL)  # the replay camera: the flags beside it are out of view
    for _ in playback:  # the same Kick is yielded after every step
        pass
    assert [float(v).hex() for v in kick.world.ball_position] == result.ball_hex
    assert kick.world.outcome.kind == result.outcome
    # the flags beside the replay camera are culled (or asleep, as in calm air): never more work
    assert kick.world.schedule.camera.eye == BEHIND_GOAL.eye
    steps = kick.world.component_steps
    match_steps = session.kick.world.component_steps
    assert steps["flag_left"] <= match_steps["flag_left"]



def test_the_screens_hand_their_scene_to_the_renderer(tmp_path):
    from game.states.match import MatchState
    from game.states.menu import TitleMenu
    from tests.play.helpers import make_app, run_frames

    app = make_app(tmp_path)
    menu = TitleMenu(app)
    app.push(menu)
    run_frames(app, 10)
    frame = app.renderer.last
    assert frame.scene == "menu" and [c.name for c in frame.cloths] == ["flag_left"]
    assert frame.crowd == "idle"
    assert menu.backdrop.world.component_steps["flag_left"] > 0
    assert "net" not in menu.backdrop.world.component_steps
    match = MatchState(app, (Side("A"), Side("B")), seed=1)
    app.push(match)
    run_frames(app, 3)
    frame = app.renderer.last
    assert frame.scene == "match" and [c.name for c in frame.cloths][0] == "net"
    camera = match.session.kick.world.schedule.camera
    assert camera.eye == BEHIND_KICKER.eye
    assert camera.aspect == app.settings["window.width"] / app.settings["window.height"]
