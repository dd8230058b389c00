"""Intros in the game's flow: full screen before a match (any key skips), looping in select."""

from __future__ import annotations

import threading

import pytest

from game.input.actions import Controls
from game.settings import defaults
from game.states.intro import IntroState
from game.states.roster import built_in, load_roster

IDLE = [Controls(), Controls()]


class _Audio:
    def play(self, *args) -> None:
        pass


class _App:
    """What intro and select ask of the app; `replaced` records the state that took over."""

    def __init__(self, headless: bool = False) -> None:
        self.roster, self.content, self.roster_problems, _ = load_roster()
        self.settings = defaults()
        self.headless = headless
        self.autoplay = False
        self.audio = _Audio()
        self.replaced = []
        self.popped = 0

    def replace(self, state) -> None:
        self.replaced.append(state)

    def pop(self) -> None:
        self.popped += 1

    def next_match_seed(self, peek: bool = False) -> int:
        return 0


@pytest.fixture
def app():
    return _App()


def pick(app, cid):
    return next(p for p in app.roster if p.id == cid)


def run_in_step(intro: IntroState, steps: int, controls=IDLE) -> None:
    """Steps of the game, the decoder kept in step (it has each frame by the time it is due)."""
    for _ in range(steps):
        if intro.player is not None:
            intro.player.update(wait=5.0)
        intro.update(controls, frozenset())


def test_both_keepers_intros_play_in_turn_then_the_match_starts(app):
    baseline = threading.active_count()
    intro = IntroState(app, (pick(app, "titan"), pick(app, "frost")), then=lambda: "match")
    run_in_step(intro, 179)  # titan's 3 s intro: frame 89 is still on screen
    assert intro.shown == ["titan"]
    assert intro.view().video_view.placement == "full"
    run_in_step(intro, 1)  # 180 steps = 3 s: titan's done, frost's starts
    assert intro.shown == ["titan", "frost"]
    assert app.replaced == []
    run_in_step(intro, 180)
    assert app.replaced == ["match"]
    assert threading.active_count() == baseline


def test_any_key_skips_the_intro_playing(app):
    intro = IntroState(app, (pick(app, "gale"), pick(app, "velcro")), then=lambda: "match")
    run_in_step(intro, 10)
    shoot = [Controls(pressed=frozenset({"shoot"})), Controls()]
    intro.update(shoot, frozenset())
    assert intro.shown == ["gale", "velcro"]
    intro.update(IDLE, frozenset({"confirm"}))
    assert app.replaced == ["match"]


def test_built_in_keepers_have_no_intro(app):
    intro = IntroState(app, built_in(), then=lambda: "match")
    intro.update(IDLE, frozenset())
    assert app.replaced == ["match"] and intro.shown == []


def test_character_select_loops_the_highlighted_keepers_intro_in_the_panel(app):
    from game.states.select import CharacterSelect

    baseline = threading.active_count()
    select = CharacterSelect(app, cpu=(None, None))
    first = select.view()
    shown = app.roster[select.choice[0]]
    assert first.video_view is not None and first.video_view.placement == "panel"
    assert first.video == str(shown.character.video)
    assert select.panel.loop and not select.panel.fallback
    select.update([Controls(pressed=frozenset({"right"})), Controls()], frozenset())
    after = select.view()
    assert after.video == str(app.roster[select.choice[0]].character.video) != first.video
    assert threading.active_count() == baseline + 1  # the old panel's thread has ended
    select.update(IDLE, frozenset({"back"}))
    assert app.popped == 1 and threading.active_count() == baseline


def test_locking_in_plays_the_intros_before_the_match(app):
    from game.states.select import CharacterSelect

    select = CharacterSelect(app, cpu=(None, None))
    select.view()
    lock = [Controls(pressed=frozenset({"shoot"}))] * 2
    select.update(lock, frozenset())
    (intro,) = app.replaced
    assert isinstance(intro, IntroState)
    assert select.panel is None  # the panel's player is closed
    intro.close()


class _Match:
    name = "match"

    def __init__(self, app, sides, picks=None):
        self.picks = picks


def test_headless_runs_skip_the_videos(monkeypatch):
    from game.states import match
    from game.states.select import CharacterSelect

    monkeypatch.setattr(match, "MatchState", _Match)
    app = _App(headless=True)
    select = CharacterSelect(app, cpu=(None, None))
    assert select.view().video_view is None
    select.update([Controls(pressed=frozenset({"shoot"}))] * 2, frozenset())
    (state,) = app.replaced
    assert isinstance(state, _Match)  # straight to the match, no intro


def test_a_key_bound_to_nothing_skips_the_intro_too(app):
    intro = IntroState(app, (pick(app, "gale"), pick(app, "velcro")), then=lambda: "match")
    run_in_step(intro, 10)
    intro.update(IDLE, frozenset({"any_key"}))  # what game.input.hub sends for such a key
    assert intro.shown == ["gale", "velcro"]
