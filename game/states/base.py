"""What every screen has: a name, the app it lives in, a step counter, a view."""

from __future__ import annotations

from typing import TYPE_CHECKING

from game.frame import Frame, MenuView
from game.input.actions import Controls

if TYPE_CHECKING:
    from game.states.host import StateHost


class State:
    name = "state"

    def __init__(self, app: StateHost):
        self.app = app
        self.steps = 0  # fixed steps this state has run

    def enter(self) -> None:
        """Called when the state becomes the top of the stack (again)."""

    def update(self, controls: list[Controls], system: frozenset[str]) -> None:
        self.steps += 1

    def view(self) -> Frame:
        return Frame(scene=self.name)


class MenuState(State):
    """A vertical list of items: up/down moves, shoot or Enter picks, Esc goes back."""

    title = ""
    items: tuple[str, ...] = ()

    def __init__(self, app: StateHost):
        super().__init__(app)
        self.selected = 0
        self.message = ""

    def update(self, controls: list[Controls], system: frozenset[str]) -> None:
        super().update(controls, system)
        items = self.menu_items()
        if "menu_up" in system:
            self.selected = (self.selected - 1) % len(items)
        if "menu_down" in system:
            self.selected = (self.selected + 1) % len(items)
        if "menu_left" in system:
            self.on_side(-1)
        if "menu_right" in system:
            self.on_side(1)
        if "confirm" in system or "confirm_any" in system:
            self.app.audio.play("kick", 0.4)
            self.on_pick(items[self.selected])
        elif "back" in system:
            self.on_back()

    def menu_items(self) -> tuple[str, ...]:
        return self.items

    def on_pick(self, item: str) -> None:
        pass

    def on_side(self, direction: int) -> None:
        pass

    def on_back(self) -> None:
        self.app.pop()

    def hints(self) -> str:
        """The key-hint line along the bottom, from the bindings in force."""
        from game.states.hints import menu_hints

        return menu_hints(self.app.settings)

    def menu_view(self) -> MenuView:
        return MenuView(title=self.title, items=self.menu_items(), selected=self.selected,
                        footer=self.message, hints=self.hints())

    def view(self) -> Frame:
        return Frame(scene=self.name, menu=self.menu_view())
