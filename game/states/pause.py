"""Pause: a layer over the match. The match below is drawn but not stepped."""

from __future__ import annotations

from typing import TYPE_CHECKING

from game.states.base import MenuState

if TYPE_CHECKING:
    from game.states.host import StateHost


class PauseState(MenuState):
    name = "pause"
    title = "Paused"
    items = ("Resume", "Settings", "Quit to menu")

    def __init__(self, app: StateHost, below):
        super().__init__(app)
        self.below = below

    def update(self, controls, system) -> None:
        if "pause" in system:
            self.app.pop()
            return
        super().update(controls, system)

    def hints(self) -> str:
        from game.states.hints import menu_hints

        return menu_hints(self.app.settings, back="resume")

    def on_pick(self, item: str) -> None:
        if item == "Resume":
            self.app.pop()
        elif item == "Settings":
            from game.states.settings_menu import SettingsMenu

            self.app.push(SettingsMenu(self.app))
        else:
            self.app.pop_to_menu()

    def view(self):
        frame = self.below.view()
        frame.overlay = self.menu_view()
        return frame
