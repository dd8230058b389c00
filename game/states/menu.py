"""The title menu: two players, versus the CPU (three levels), CPU demo, settings, quit."""

from __future__ import annotations

from game.match.cpu import LEVELS
from game.states.backdrop import Backdrop
from game.states.base import MenuState

AUTOPLAY_WAIT = 20  # steps the autoplay director lingers on a menu, so it is drawn


class TitleMenu(MenuState):
    name = "menu"
    title = "Shootout"

    def __init__(self, app):
        super().__init__(app)
        self.level = 1
        self.backdrop = Backdrop("menu", preset=app.settings["physics.preset"])

    def enter(self) -> None:
        self.app.mark_menu_reached()

    def menu_items(self) -> tuple[str, ...]:
        level = LEVELS[self.level]
        return ("Two players", f"Versus CPU: {level}", f"CPU versus CPU: {level}", "Settings",
                "Quit")

    def update(self, controls, system) -> None:
        if self.app.autoplay and self.steps >= AUTOPLAY_WAIT:
            if self.app.autoplay_done():
                self.app.quit()
                return
            self.selected = 2
            system = system | {"confirm"}
        self.backdrop.step(self.app)
        super().update(controls, system)

    def view(self):
        return self.backdrop.dress(super().view())

    def hints(self) -> str:
        from game.states.hints import menu_hints

        return menu_hints(self.app.settings, side="CPU level" if self.selected in (1, 2) else "")

    def on_side(self, direction: int) -> None:
        if self.selected in (1, 2):
            self.level = (self.level + direction) % len(LEVELS)

    def on_pick(self, item: str) -> None:
        from game.states.select import CharacterSelect

        level = LEVELS[self.level]
        if self.selected == 0:
            self.app.push(CharacterSelect(self.app, cpu=(None, None)))
        elif self.selected == 1:
            self.app.push(CharacterSelect(self.app, cpu=(None, level)))
        elif self.selected == 2:
            self.app.push(CharacterSelect(self.app, cpu=(level, level)))
        elif self.selected == 3:
            from game.states.settings_menu import SettingsMenu

            self.app.push(SettingsMenu(self.app))
        else:
            self.app.quit()

    def on_back(self) -> None:
        self.app.quit()
