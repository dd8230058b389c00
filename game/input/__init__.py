"""Keyboard, gamepads and scripted input turned into per-player actions.

Owns the key bindings in use, the pressed-sets (kept from events, because under SDL's dummy driver
`pygame.key.get_pressed()` never sees posted events), gamepad hot-plug, and the script format for
headless runs. May import pygame's event and joystick modules and game.settings; nothing else.

This file imports nothing: `game.input.actions` (Controls, PlayerInput) is plain data that
game.match uses, and importing it must not load `hub` (pygame).
"""
