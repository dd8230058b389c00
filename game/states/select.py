"""Character select: each player cycles with their own left/right and locks in with shoot.

CPU sides pick at random (seeded) at once. F5 reloads the characters from their YAML files, so a
modder sees an edit without restarting.
"""

from __future__ import annotations

import numpy as np

from game.frame import BodyView, Frame, MenuView
from game.input.actions import Controls
from game.states.backdrop import Backdrop
from game.states.base import State
from game.states.scene import flag_textures

AUTOPLAY_WAIT = 20


class CharacterSelect(State):
    name = "select"

    def __init__(self, app, cpu: tuple[str | None, str | None]):
        super().__init__(app)
        self.cpu = cpu
        roster = app.roster
        rng = np.random.default_rng([app.next_match_seed(peek=True), 7])
        self.choice = [int(rng.integers(len(roster))) if cpu[i] else i % len(roster)
                       for i in range(2)]
        self.locked = [cpu[0] is not None, cpu[1] is not None]
        self.message = ""
        self.backdrop = Backdrop("select", preset=app.settings["physics.preset"])
        self.panel = None  # game.media VideoPlayer looping the highlighted keeper's intro
        self.panel_id = ""
        self._bodies: dict[str, BodyView] = {}  # character id -> its standing keeper

    def update(self, controls: list[Controls], system: frozenset[str]) -> None:
        super().update(controls, system)
        self.backdrop.step(self.app)
        roster = self.app.roster
        if "reload" in system:
            self.app.load_roster()
            roster = self.app.roster
            self.choice = [c % len(roster) for c in self.choice]
            self._bodies.clear()  # a keeper's numbers may have been edited
            self.message = "; ".join(self.app.roster_problems[:3]) or "characters reloaded"
        if "back" in system:
            self.close_panel()
            self.app.pop()
            return
        for i, c in enumerate(controls):
            if self.locked[i]:
                if "special" in c.pressed and self.cpu[i] is None:
                    self.locked[i] = False
                continue
            if "left" in c.pressed:
                self.choice[i] = (self.choice[i] - 1) % len(roster)
            if "right" in c.pressed:
                self.choice[i] = (self.choice[i] + 1) % len(roster)
            if "shoot" in c.pressed:
                self.locked[i] = True
                self.app.audio.play("kick", 0.5)
        if self.app.autoplay and self.steps >= AUTOPLAY_WAIT:
            self.locked = [True, True]
        if all(self.locked):
            self._start()

    def _start(self) -> None:
        from game.states.match import MatchState

        roster = self.app.roster
        sides = []
        for i in range(2):
            pick = roster[self.choice[i]]
            who = f"Player {i + 1}" + (f" (CPU {self.cpu[i]})" if self.cpu[i] else "")
            sides.append(pick.side(f"{who}: {pick.name}", self.cpu[i]))
        picks = (roster[self.choice[0]], roster[self.choice[1]])

        def match() -> MatchState:
            return MatchState(self.app, (sides[0], sides[1]), picks=picks)

        self.close_panel()
        if self.app.headless or self.app.autoplay:
            self.app.replace(match())  # nobody watching: straight to the kick
            return
        from game.states.intro import IntroState

        self.app.replace(IntroState(self.app, picks, then=match))

    def close_panel(self) -> None:
        if self.panel is not None:
            self.panel.close()
        self.panel, self.panel_id = None, ""

    def panel_view(self, shown):
        """The highlighted keeper's intro, looping in the preview panel (not in headless runs)."""
        if self.app.headless:
            return None
        if shown.id != self.panel_id:
            from game.states.intro import STEP_SECONDS, player_for

            self.close_panel()
            self.panel = player_for(shown, lambda: self.steps * STEP_SECONDS, loop=True)
            self.panel_id = shown.id
        if self.panel is None:
            return None
        self.panel.update()
        return self.panel.view("panel")

    def preview_body(self, pick) -> BodyView | None:
        """The highlighted keeper standing, as physics poses him (game.physics.keeper), sized
        from his character's numbers and in his colours: the preview panel's 3D figure."""
        body = self._bodies.get(pick.id)
        if body is None:
            try:
                from game.physics import KeeperSpec
                from game.physics.keeper import PART_NAMES, KeeperBody
            except ImportError:
                return None
            try:
                capsules = KeeperBody(KeeperSpec(**pick.keeper)).capsules.copy()
            except (TypeError, ValueError):  # numbers the physics refuses: no figure, no crash
                return None
            body = BodyView(capsules=capsules, names=PART_NAMES, primary=pick.primary,
                            secondary=pick.secondary, state="stand", label=pick.name)
            self._bodies[pick.id] = body
        return body

    def view(self) -> Frame:
        roster = self.app.roster
        names = tuple(p.name for p in roster)
        status = []
        for i in range(2):
            pick = roster[self.choice[i]]
            mark = " (ready)" if self.locked[i] else ""
            who = f"CPU {self.cpu[i]}" if self.cpu[i] else f"Player {i + 1}"
            status.append(f"{who}: {pick.name}{mark}")
        open_ = [i for i in range(2) if not self.locked[i]]
        shown = roster[self.choice[open_[0] if open_ else 0]]
        picks = tuple(roster[c].id for c in self.choice)
        body = self.preview_body(shown)
        menu = MenuView(
            title="Choose your keeper", items=names, selected=self.choice[open_[0] if open_ else 0],
            subtitle="   ".join(status), footer=self.message or "F5 reloads the characters",
            preview=shown.id, picks=picks)
        frame = self.backdrop.dress(Frame(scene="select", keepers=[body] if body else [],
                                          menu=menu), flag_textures(self.app.content, picks))
        frame.video_view = self.panel_view(shown)
        if frame.video_view is not None:
            frame.video = frame.video_view.key
        return frame
