"""The result of a shootout; Enter (or a pad's start button) goes back to the title menu.

Shoot does not leave this screen on purpose: a keeper still hammering the dive key after the
last kick would otherwise skip the result.
"""

from __future__ import annotations

from game.frame import Frame, HudView, MenuView
from game.match.session import MatchSession
from game.states.backdrop import Backdrop
from game.states.base import State
from game.states.scene import flag_textures

AUTOPLAY_WAIT = 30


class ResultsState(State):
    name = "results"

    def __init__(self, app, session: MatchSession):
        super().__init__(app)
        self.session = session
        self.backdrop = Backdrop("results", preset=app.settings["physics.preset"])
        self.app.end_match(session)
        self.app.audio.play("whistle")

    def update(self, controls, system) -> None:
        super().update(controls, system)
        self.backdrop.step(self.app)
        if system & {"confirm", "back", "pause"} or (
                self.app.autoplay and self.steps >= AUTOPLAY_WAIT):
            self.app.pop_to_menu()

    def view(self) -> Frame:
        rules, sides = self.session.rules, self.session.sides
        a, b = rules.score
        winner = sides[rules.winner].name if rules.winner is not None else "Nobody"
        how = "in sudden death" if rules.went_to_sudden_death else (
            "early" if rules.ended_early else "after five kicks each")
        flags = flag_textures(self.app.content, (side.character for side in sides))
        frame = Frame(scene="results",
                      hud=HudView(score=(a, b), kicks=rules.dots(),
                                  names=(sides[0].name, sides[1].name)),
                      menu=MenuView(title=f"{winner} wins {max(a, b)}-{min(a, b)}",
                                    subtitle=f"decided {how}", items=("Continue",),
                                    footer="Enter to continue"))
        return self.backdrop.dress(frame, flags)
