"""The result of a shootout; Enter or shoot goes back to the title menu, after a guard time.

Nothing leaves the screen for its first GUARD_STEPS, so a keeper still hammering the dive key
after the last kick does not skip the result; Esc and P do nothing here (they used to throw the
result away before it was read).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from game.frame import Frame, HudView, MenuView
from game.match.session import MatchSession
from game.states.backdrop import Backdrop
from game.states.base import State
from game.states.pitch import flag_textures

if TYPE_CHECKING:
    from game.states.host import StateHost

AUTOPLAY_WAIT = 30
GUARD_STEPS = 60  # 1 s at 60 steps a second before Enter or shoot leaves


class ResultsState(State):
    name = "results"

    def __init__(self, app: StateHost, session: MatchSession):
        super().__init__(app)
        self.session = session
        self.backdrop = Backdrop("results", preset=app.settings["physics.preset"])
        self.app.end_match(session)
        self.app.audio.play("whistle")

    def update(self, controls, system) -> None:
        super().update(controls, system)
        self.backdrop.step(self.app)
        leave = self.steps > GUARD_STEPS and bool(system & {"confirm", "confirm_any"})
        if leave or (self.app.autoplay and self.steps >= AUTOPLAY_WAIT):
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
                                    footer="Enter or shoot to continue"))
        return self.backdrop.dress(frame, flags)
