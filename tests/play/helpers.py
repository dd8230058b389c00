"""An in-process App under the dummy driver with a NullRenderer, driven by posted key events."""

from __future__ import annotations

from pathlib import Path

import pygame

from game.app import App, FixedSteps
from game.render.null import NullRenderer
from game.settings import load_all


def make_app(tmp_path: Path, **kwargs) -> App:
    pygame.display.init()
    pygame.display.set_mode((320, 240))
    settings, base, _ = load_all(None, tmp_path / "user.yaml")
    app = App(settings, base, NullRenderer(320, 240), headless=True,
              user_settings=tmp_path / "user.yaml", **kwargs)
    app.load_roster()
    app.physics_source = "test"
    return app


def key(name: str, down: bool = True) -> pygame.event.Event:
    return pygame.event.Event(pygame.KEYDOWN if down else pygame.KEYUP,
                              key=pygame.key.key_code(name), mod=0, unicode="", scancode=0)


def run_frames(app: App, n: int, events_at: dict[int, list] | None = None) -> None:
    """n frames of one fixed step each; events_at: frame offset -> events handled before it."""
    clock = FixedSteps()
    for i in range(n):
        for event in (events_at or {}).get(i, ()):
            app.handle(event)
        app.frame(clock.advance(clock.dt))


def tap(app: App, name: str) -> None:
    """Press and release a key within one frame, then run that frame."""
    run_frames(app, 1, {0: [key(name), key(name, down=False)]})
