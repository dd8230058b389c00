"""The title menu: two players, versus the CPU, CPU demo, settings, quit. Each CPU item keeps
its own difficulty (three levels), changed with left / right on that item, which says so."""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

from game.match.cpu import LEVELS
from game.states.backdrop import Backdrop
from game.states.base import MenuState

if TYPE_CHECKING:
    from game.states.host import StateHost

LEVEL_HINT = "Left / right: CPU difficulty (easy, normal, hard)"
AUTOPLAY_WAIT = 20  # steps the autoplay director lingers on a menu, so it is drawn


class TitleMenu(MenuState):
    name = "menu"
    title = "Shootout"

    def __init__(self, app: StateHost):
        super().__init__(app)
        self.levels = {1: 1, 2: 1}  # menu item -> index into LEVELS (normal to start)
        self.backdrop = Backdrop("menu", preset=app.settings["physics.preset"])

    def enter(self) -> None:
        self.app.mark_menu_reached()

    def level_of(self, item: int) -> str:
        """The difficulty the CPU item `item` (1 or 2) starts its match at."""
        return LEVELS[self.levels[item]]

    def menu_items(self) -> tuple[str, ...]:
        return ("Two players", f"Versus CPU: < {self.level_of(1)} >",
                f"CPU versus CPU: < {self.level_of(2)} >", "Settings", "Quit")

    def update(self, controls, system) -> None:
        if self.app.autoplay and self.steps >= AUTOPLAY_WAIT:
            if self.app.record.autoplay_done():
                self.app.quit()
                return
            self.selected = 2
            system = system | {"confirm"}
        self.backdrop.step(self.app)
        super().update(controls, system)

    def menu_view(self):
        view = super().menu_view()
        if self.selected in self.levels and not self.message:
            view = replace(view, footer=LEVEL_HINT)
        return view

    def view(self):
        return self.backdrop.dress(super().view())

    def hints(self) -> str:
        from game.states.hints import menu_hints

        return menu_hints(self.app.settings, side="CPU level" if self.selected in (1, 2) else "")

    def on_side(self, direction: int) -> None:
        if self.selected in self.levels:
            self.levels[self.selected] = (self.levels[self.selected] + direction) % len(LEVELS)

    def on_pick(self, item: str) -> None:
        from game.states.select import CharacterSelect

        if self.selected == 0:
            self.app.push(CharacterSelect(self.app, cpu=(None, None)))
        elif self.selected == 1:
            self.app.push(CharacterSelect(self.app, cpu=(None, self.level_of(1))))
        elif self.selected == 2:
            level = self.level_of(2)
            self.app.push(CharacterSelect(self.app, cpu=(level, level)))
        elif self.selected == 3:
            from game.states.settings_menu import SettingsMenu

            self.app.push(SettingsMenu(self.app))
        else:
            self.app.quit()

    def on_back(self) -> None:
        self.app.quit()
