"""Keyboard, gamepads and scripted input turned into per-player actions.

Owns the key bindings in use, the pressed-sets (kept from events, because under SDL's dummy driver
`pygame.key.get_pressed()` never sees posted events), gamepad hot-plug, and the script format for
headless runs. May import pygame's event and joystick modules and game.settings; nothing else.
"""

from game.input.actions import Controls, PlayerInput
from game.input.hub import SYSTEM_KEYS, InputHub

__all__ = ["Controls", "PlayerInput", "InputHub", "SYSTEM_KEYS"]
