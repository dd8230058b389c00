"""Events in, actions out: key bindings, gamepads (hot-plugged), system keys.

Keyboard and gamepads mix freely: each gamepad is given to the first player without one when it is
plugged in (JOYDEVICEADDED), and lets go of everything when unplugged (JOYDEVICEREMOVED). Both a
player's keys and their pad drive the same actions.
"""

from __future__ import annotations

from collections.abc import Mapping

import pygame

from game.input.actions import Controls, PlayerInput
from game.settings import ACTIONS, PLAYERS, SYSTEM_KEYS, key_code

# Gamepad layout (SDL's joystick numbering on common XInput pads).
PAD_BUTTONS = {0: "shoot", 1: "special", 2: "special", 4: "spin_left", 5: "spin_right"}
PAD_SYSTEM_BUTTONS = {6: "back", 7: "pause"}
DEADZONE = 0.5


class InputHub:
    """Owns every player's pressed-set and the system presses of the current step."""

    def __init__(self, bindings: Mapping[str, Mapping[str, str]]):
        self.players = [PlayerInput() for _ in PLAYERS]
        self.system: set[str] = set()
        self.last_key: int | None = None  # for the settings screen's "press a key"
        self.pads: dict[int, int] = {}  # joystick instance id -> player index
        self._joysticks: dict[int, object] = {}
        self.messages: list[str] = []
        self.rebind(bindings)

    def rebind(self, bindings: Mapping[str, Mapping[str, str]]) -> None:
        """bindings: player -> action -> key name (Settings.bindings for each player)."""
        self.keymap: dict[int, tuple[int, str]] = {}
        for index, player in enumerate(PLAYERS):
            for action in ACTIONS:
                code = key_code(bindings[player][action])
                if code is not None:
                    self.keymap[code] = (index, action)
        self.system_map = {key_code(name): action for name, action in SYSTEM_KEYS.items()}
        for player in self.players:
            player.release_all()

    # events -------------------------------------------------------------------------------
    def handle(self, event: pygame.event.Event) -> None:
        kind = event.type
        if kind == pygame.KEYDOWN:
            self.last_key = event.key
            self.system.add("any_key")  # every key, bound or not (skipping an intro)
            if event.key in self.keymap:
                index, action = self.keymap[event.key]
                self.players[index].press(action)
                if action == "shoot":
                    self.system.add("confirm_any")
                self.system.add("menu_" + action)
            elif event.key in self.system_map:
                self.system.add(self.system_map[event.key])
        elif kind == pygame.KEYUP:
            if event.key in self.keymap:
                index, action = self.keymap[event.key]
                self.players[index].release(action)
        elif kind == pygame.JOYDEVICEADDED:
            self._plug(event.device_index)
        elif kind == pygame.JOYDEVICEREMOVED:
            self._unplug(event.instance_id)
        elif kind in (pygame.JOYBUTTONDOWN, pygame.JOYBUTTONUP):
            self._pad_button(event.instance_id, event.button, kind == pygame.JOYBUTTONDOWN)
        elif kind == pygame.JOYAXISMOTION:
            self._pad_axis(event.instance_id, event.axis, event.value)
        elif kind == pygame.JOYHATMOTION:
            self._pad_hat(event.instance_id, event.value)
        elif kind == pygame.QUIT:
            self.system.add("quit")

    def _plug(self, device_index: int) -> None:
        try:
            stick = pygame.joystick.Joystick(device_index)
        except pygame.error as exc:
            self.messages.append(f"gamepad {device_index} could not be opened: {exc}")
            return
        instance = stick.get_instance_id()
        taken = set(self.pads.values())
        free = [i for i in range(len(self.players)) if i not in taken]
        if not free:
            self.messages.append(f"gamepad {stick.get_name()!r}: both players already have one")
            return
        self._joysticks[instance] = stick
        self.pads[instance] = free[0]
        self.messages.append(f"gamepad {stick.get_name()!r} -> {PLAYERS[free[0]]}")

    def _unplug(self, instance: int) -> None:
        index = self.pads.pop(instance, None)
        self._joysticks.pop(instance, None)
        if index is not None:
            self.players[index].release_source(f"pad{instance}")
            self.messages.append(f"gamepad of {PLAYERS[index]} unplugged")

    def _pad_set(self, instance: int, action: str, down: bool) -> None:
        index = self.pads.get(instance)
        if index is None:
            return
        source = f"pad{instance}"
        if down:
            held_before = action in self.players[index].held
            self.players[index].press(action, source)
            if not held_before:
                self.system.add("menu_" + action)
                if action == "shoot":
                    self.system.add("confirm_any")
        else:
            self.players[index].release(action, source)

    def _pad_button(self, instance: int, button: int, down: bool) -> None:
        if down:
            self.system.add("any_key")
        if button in PAD_BUTTONS:
            self._pad_set(instance, PAD_BUTTONS[button], down)
        elif down and button in PAD_SYSTEM_BUTTONS and instance in self.pads:
            self.system.add(PAD_SYSTEM_BUTTONS[button])

    def _pad_axis(self, instance: int, axis: int, value: float) -> None:
        if axis == 0:
            self._pad_set(instance, "left", value < -DEADZONE)
            self._pad_set(instance, "right", value > DEADZONE)
        elif axis == 1:  # SDL: down is positive
            self._pad_set(instance, "up", value < -DEADZONE)
            self._pad_set(instance, "down", value > DEADZONE)

    def _pad_hat(self, instance: int, value: tuple[int, int]) -> None:
        x, y = value
        self._pad_set(instance, "left", x < 0)
        self._pad_set(instance, "right", x > 0)
        self._pad_set(instance, "up", y > 0)  # hats: up is positive
        self._pad_set(instance, "down", y < 0)

    # once per fixed step -------------------------------------------------------------------
    def take(self) -> tuple[list[Controls], frozenset[str]]:
        """Each player's controls and the system presses for this step (both consumed)."""
        controls = [p.take() for p in self.players]
        system = frozenset(self.system)
        self.system.clear()
        return controls, system
