"""The picked keepers' intro videos, full screen, before a match; any key skips the one playing.

Playback runs on the state's own step clock (steps / 60 s), not the wall clock: fixed steps
track real time in the game, and a run stays the same step for step. A keeper with a broken or
missing video shows its title card for a moment instead (game.media reports it once).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from game.frame import Frame
from game.states.base import State
from game.timestep import FRAME_DT

if TYPE_CHECKING:
    from game.states.host import StateHost


def player_for(pick, clock: Callable[[], float], loop: bool):
    """A game.media VideoPlayer for a roster Pick, or None for a built-in keeper (no video)."""
    character = getattr(pick, "character", None)
    if character is None:
        return None
    from game.media import VideoPlayer

    return VideoPlayer.for_character(character, loop=loop, clock=clock)


class IntroState(State):
    """Each pick's intro in turn, then `then()` takes this state's place (the match)."""

    name = "intro"

    def __init__(self, app: StateHost, picks, then: Callable[[], State]):
        super().__init__(app)
        self.then = then
        self.queue = [p for p in picks if getattr(p, "character", None) is not None]
        self.player = None
        self.shown: list[str] = []  # ids of the intros started, in order
        self._next()

    def clock(self) -> float:
        return self.steps * FRAME_DT

    def _next(self) -> None:
        if self.player is not None:
            self.player.close()
        self.player = None
        while self.queue and self.player is None:
            pick = self.queue.pop(0)
            self.player = player_for(pick, self.clock, loop=False)
            if self.player is not None:
                self.shown.append(pick.id)

    def update(self, controls, system) -> None:
        super().update(controls, system)
        if "quit" in system:
            self.close()
            return
        any_key = any(c.pressed for c in controls) or bool(system)
        if self.player is not None and any_key:
            self.player.skip()
        if self.player is not None:
            self.player.update()
            if self.player.finished:
                self._next()
        if self.player is None:
            self.app.replace(self.then())

    def close(self) -> None:
        """End the playing intro's thread (leaving the state any way other than finishing)."""
        if self.player is not None:
            self.player.close()

    def view(self) -> Frame:
        frame = Frame(scene="intro")
        if self.player is not None:
            frame.video = str(self.player.path)
            frame.video_view = self.player.view("full")
        return frame
