"""The moment a kick ends: the result is seen (banner, score at the crossing), heard (at the
decision), replayed truthfully (score before the kick, the same banner, the F9 clip = the replay
watched), and nothing hides it (the kicker leaves the camera's line to the goal)."""

from __future__ import annotations

import pygame
import pytest

from game.input.actions import Controls
from game.match.kick import RESULT_BEAT, RESULT_SKIP_AFTER
from game.match.session import MatchSession, Side
from game.render.bodies import kicker_pose
from game.states.match import MatchState
from game.states.menu import TitleMenu
from game.states.pitch import BEHIND_KICKER, kicker_view, result_camera
from game.states.replay import KickReplay, ReplayShow

from .helpers import key, make_app, run_frames
from .mouth_cover import hidden_share

IDLE = [Controls(), Controls()]
STEPS_PER_S = 60


def cpu_match(app, seed=2, **sides):
    app.push(TitleMenu(app))
    match = MatchState(app, (Side("A", cpu=sides.get("a", "normal")),
                             Side("B", cpu=sides.get("b", "normal"))), seed=seed)
    app.push(match)
    return match


def play_to_decision(match, limit=60 * 40):
    """Fixed steps of the match state until its kick is decided; the HUD at that step."""
    kick = match.session.kick
    for _ in range(limit):
        match.update(IDLE, frozenset())
        if kick.decided:
            return kick
    raise AssertionError("the kick was never decided")


def test_the_banner_and_the_score_come_at_the_decision_and_stay_for_the_beat(tmp_path):
    app = make_app(tmp_path)
    match = cpu_match(app)
    before = match.session.rules.score
    kick = play_to_decision(match)
    hud = match.view().hud
    outcome = kick.outcome.kind
    assert hud.banner in {"GOAL!", "SAVED!", "POST!", "CROSSBAR!", "WIDE!", "OVER!"}
    assert hud.banner_kind == ("goal" if outcome == "goal" else "miss")
    assert hud.banner_detail  # who scored or saved
    kicker_side = kick.kicker
    expected = list(before)
    expected[kicker_side] += int(outcome == "goal")
    assert list(hud.score) == expected  # counted on screen at the crossing ...
    assert match.session.rules.score == before  # ... before the kick's record is made
    assert len(hud.kicks[kicker_side]) == len(match.session.rules.dots()[kicker_side]) + 1
    shown = 0
    while kick.phase != "done":
        match.update(IDLE, frozenset())
        shown += 1
    assert shown == round(RESULT_BEAT * STEPS_PER_S)  # the beat, to the step


def test_shoot_cuts_the_beat_short_only_after_half_a_second(tmp_path):
    app = make_app(tmp_path)
    match = cpu_match(app)
    kick = play_to_decision(match)
    match.session.cpu_kicker = match.session.cpu_keeper = None  # people from here on
    shoot = Controls(pressed=frozenset({"shoot"}))
    early = round(RESULT_SKIP_AFTER * STEPS_PER_S) - 2
    for _ in range(early):
        match.session.step([shoot, Controls()])
        assert kick.phase == "flight"  # too early to skip: the result is seen first
    match.session.step([Controls(), Controls()])
    match.session.step([shoot, Controls()])
    assert kick.phase == "done"


def test_the_crowd_is_heard_at_the_decision_not_after_it(tmp_path):
    app = make_app(tmp_path)
    match = cpu_match(app)
    kick = match.session.kick
    while not kick.decided:
        app.audio.played.clear()
        match.update(IDLE, frozenset())
    crowd = "crowd_cheer" if kick.outcome.kind == "goal" else "crowd_groan"
    assert crowd in app.audio.played  # on the very step the kick was decided
    app.audio.played.clear()
    match.update(IDLE, frozenset())
    assert crowd not in app.audio.played  # and once


def test_the_replay_shows_the_score_before_the_kick_then_the_banner(tmp_path):
    app = make_app(tmp_path)
    match = cpu_match(app)
    for _ in range(60 * 60):  # two kicks: the second one's replay has a score to show
        match.update(IDLE, frozenset())
        if len(match.session.results) == 1 and isinstance(app.top, KickReplay):
            app.pop()
        if len(match.session.results) == 2:
            break
    assert isinstance(app.top, KickReplay)
    replay = app.top
    rules = match.session.rules
    before = rules.board(upto=1)
    assert replay.view().hud.score == before[0] and replay.view().hud.kicks == before[1]
    assert replay.view().hud.banner == ""
    while not replay.kick.decided:
        replay.update(IDLE, frozenset())
    hud = replay.view().hud
    assert hud.banner and (hud.score, hud.kicks) == rules.board(upto=2)
    assert app.record.kicks[-1]["replay_score"] == list(before[0])


def test_the_f9_clip_is_the_replay_the_player_watched(tmp_path):
    """ReplayShow (what game.replay_export encodes) gives the same frames as the replay
    screen: same camera, ball, scoreboard and banner, frame for frame, from about a second
    (slowed) before the strike."""
    app = make_app(tmp_path)
    session = MatchSession((Side("A", cpu="hard"), Side("B", cpu="hard")), seed=5)
    while session.step(IDLE) is None:
        pass
    result = session.results[-1]
    screen = KickReplay(app, result, session.sides, session.rules)
    show = ReplayShow(result.setup, result.inputs, result.activations, session.sides,
                      session.rules, powerups=app.powerups, content=app.content)
    seen, made, phases = [], [], []
    app.push(TitleMenu(app))
    app.push(screen)
    while app.top is screen:
        view = screen.view()
        seen.append((view.camera, tuple(view.ball.position), view.hud.score, view.hud.banner))
        screen.update(IDLE, frozenset())
    while True:
        frame = show.frame()
        made.append((frame.camera, tuple(frame.ball.position), frame.hud.score,
                     frame.hud.banner))
        phases.append(show.kick.phase)
        if not show.advance():
            break
    assert made == seen
    slowed = phases.index("runup")  # the aim and the meter went by in fast forward
    strike = next(i for i, p in enumerate(phases) if p == "flight")
    assert strike - slowed >= 60  # about a second on screen before the strike
    assert any(banner for *_, banner in made)  # the same banner as the match


@pytest.mark.slow
def test_from_the_strike_on_the_kicker_hides_under_10_percent_of_the_goal_mouth(tmp_path):
    """For a test set of shots (every outcome, both sides, camera push-in included) the
    kicker's body covers under 10% of the goal mouth's pixels in the match camera, frame by
    frame from the strike until the kick ends."""
    worst = 0.0
    outcomes, sides = set(), set()
    for seed in range(14):
        levels = ("hard", "easy") if seed % 2 else ("easy", "hard")
        session = MatchSession((Side("A", cpu=levels[0]), Side("B", cpu=levels[1])), seed=seed)
        kick = session.kick
        while kick.phase != "done":
            session.step(IDLE)
            if kick.struck:
                camera = result_camera(BEHIND_KICKER, kick)
                view = kicker_view(kick, session.sides[kick.kicker])
                share = hidden_share(camera, kicker_pose(view), step=8)
                worst = max(worst, share)
        outcomes.add(kick.outcome.kind)
        sides.add(kick.shot.aim_x < 0)
    assert len(outcomes) >= 2 and sides == {True, False}  # goals and misses, left and right
    assert worst < 0.10, worst


def test_idle_people_keep_their_kick_unless_timeouts_are_on(tmp_path):
    session = MatchSession((Side("A"), Side("B")), seed=1)
    for _ in range(30 * STEPS_PER_S):  # half a minute with nobody touching anything
        session.step(IDLE)
    assert session.kick.phase == "aim" and session.kick.timeout_left is None
    timed = MatchSession((Side("A"), Side("B")), seed=1, timeouts=(8.0, 3.0))
    kick = timed.kick
    shown = []
    from game.states.hud import countdown

    while kick.phase == "aim":
        shown.append(countdown(kick))
        timed.step(IDLE)
    assert kick.phase == "power"
    assert shown[0] is None  # no countdown until the last 3 s ...
    visible = [c for c in shown if c is not None]
    assert abs(len(visible) - 3 * STEPS_PER_S) <= 1  # ... then every step of them
    assert visible[0] > 2.95 and visible[-1] < 0.02


def test_a_cpu_kicker_is_never_timed(tmp_path):
    session = MatchSession((Side("A", cpu="easy"), Side("B")), seed=1, timeouts=(8.0, 3.0))
    assert session.kick.setup.timeouts == (None, None)


def test_losing_focus_pauses_a_match(tmp_path):
    app = make_app(tmp_path)
    app.headless = False  # a window that can lose focus (the renderer stays the null one)
    match = cpu_match(app)
    run_frames(app, 3)
    run_frames(app, 1, {0: [pygame.event.Event(pygame.WINDOWFOCUSLOST)]})
    assert app.top.name == "pause" and app.top.below is match


def test_a_special_press_is_answered_used_or_refused(tmp_path):
    app = make_app(tmp_path)
    app.push(TitleMenu(app))
    roster = {c.id: c for c in app.roster}
    frost = roster["frost"]  # Cold Snap: two uses a match
    match = MatchState(app, (Side("A"), frost.side("B", None)), seed=3)
    app.push(match)
    kick = match.session.kick
    pressed = app.settings["controls.player2.special"]
    app.audio.played.clear()
    run_frames(app, 2, {0: [key(pressed)], 1: [key(pressed, down=False)]})
    badge = app.renderer.last.hud.badges[1]
    assert badge.name == "Cold Snap" and badge.flash == "used" and badge.status == "on"
    assert badge.uses_left == 1 and "power" in app.audio.played
    app.audio.played.clear()
    run_frames(app, 2, {0: [key(pressed)], 1: [key(pressed, down=False)]})
    badge = app.renderer.last.hud.badges[1]
    assert badge.flash == "refused" and badge.reason == "already on"
    assert "refused" in app.audio.played
    assert kick.presses[-1][2] is False
