"""The settings screen, generated from game.settings.DECLARATIONS: one row per setting.

Left/right changes a value (a number by its declared step, a choice to the next, a flag flips);
shoot / Enter on a key row waits for a key, refusing one that is already bound (to either
player, or to the menu keys). Esc saves the player's file atomically and applies it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import pygame

from game.settings import DECLARATIONS, Setting, bound_elsewhere, is_menu_key, key_code
from game.states.base import MenuState
from game.states.hints import key_label, menu_hints, setting_label

if TYPE_CHECKING:
    from game.states.host import StateHost


def _show(setting: Setting, value) -> str:
    if setting.kind == "bool":
        return "on" if value else "off"
    if setting.kind == "float":
        return f"{value:.2f}"
    if setting.kind == "key":
        return key_label(value)
    return str(value)


def row_label(setting: Setting, value) -> str:
    """A settings row as words: 'Player 2 - move left: Left', 'Master volume: 0.80'."""
    return f"{setting_label(setting)}: {_show(setting, value)}"


def changed(setting: Setting, value, direction: int):
    """The value one press of left (-1) or right (+1) gives."""
    if setting.kind == "bool":
        return not value
    if setting.kind == "choice":
        i = setting.choices.index(value)
        return setting.choices[(i + direction) % len(setting.choices)]
    if setting.kind == "int":
        step = int(setting.step or 1)
        return int(min(setting.maximum, max(setting.minimum, value + direction * step)))
    if setting.kind == "float":
        step = setting.step or 0.05
        return round(min(setting.maximum, max(setting.minimum, value + direction * step)), 4)
    return value


def binding_clash(values, key: str, name: str) -> str | None:
    """Why `name` cannot be bound to the setting `key`, or None when it can."""
    code = key_code(name)
    if code is None:
        return f"{name!r} is not a key pygame knows"
    if is_menu_key(name):
        return f"{key_label(name)} is a menu key"
    other = bound_elsewhere(values, key, name)
    if other is not None:
        return f"{key_label(name)} is already bound to {setting_label(other)}"
    return None


class SettingsMenu(MenuState):
    name = "settings"
    title = "Settings"

    def __init__(self, app: StateHost):
        super().__init__(app)
        self.values = dict(app.settings)
        self.waiting_for_key: str | None = None

    def menu_items(self) -> tuple[str, ...]:
        rows = []
        for s in DECLARATIONS:
            if s.key == self.waiting_for_key:
                rows.append(f"{setting_label(s)}: press a key...")
            else:
                rows.append(row_label(s, self.values[s.key]))
        return tuple(rows) + ("Save and back",)

    def hints(self) -> str:
        if self.waiting_for_key is not None:
            return "Press the new key   Esc: keep the old one"
        s = self._setting()
        pick = "rebind" if s is not None and s.kind == "key" else "select"
        side = "change" if s is not None and s.kind != "key" else ""
        return menu_hints(self.app.settings, side=side, pick=pick, back="save and back")

    def update(self, controls, system) -> None:
        if self.waiting_for_key is not None:
            self.steps += 1
            if "back" in system:
                self.waiting_for_key = None
                self.message = "unchanged"
            elif self.app.input.last_key is not None:
                self.rebind(self.waiting_for_key, pygame.key.name(self.app.input.last_key))
            return
        self.app.input.last_key = None
        super().update(controls, system)

    def rebind(self, key: str, name: str) -> None:
        clash = binding_clash(self.values, key, name)
        if clash:
            self.message = f"{clash}; press another key or Esc"
            self.app.input.last_key = None
            return
        self.values[key] = name
        self.waiting_for_key = None
        self.message = f"bound to {key_label(name)}"

    def _setting(self) -> Setting | None:
        return DECLARATIONS[self.selected] if self.selected < len(DECLARATIONS) else None

    def on_side(self, direction: int) -> None:
        s = self._setting()
        if s is not None and s.kind != "key":
            self.values[s.key] = changed(s, self.values[s.key], direction)
            if s.key in ("window.width", "window.height", "window.fullscreen"):
                self.app.preview_window(self.values)  # seen at once; saved on leaving

    def on_pick(self, item: str) -> None:
        s = self._setting()
        if s is None:
            self.on_back()
        elif s.kind == "key":
            self.waiting_for_key = s.key
            self.app.input.last_key = None
            self.message = "press the new key (Esc keeps the old one)"
        else:
            self.on_side(1)

    def on_back(self) -> None:
        self.app.apply_settings(self.values)
        self.app.pop()
