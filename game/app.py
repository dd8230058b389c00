"""The window and the main loop. Owns the order of one frame: events, update, draw, present."""

from __future__ import annotations

import sys
from argparse import Namespace
from pathlib import Path

import pygame

from game.settings import load_settings


def _report(messages: list[str]) -> None:
    for line in messages:
        print(f"shootout: {line}", file=sys.stderr)


def run(args: Namespace, route: str) -> int:
    settings, messages = load_settings(Path(args.config) if args.config else None)
    _report(messages)
    width, height = args.size or (settings["window.width"], settings["window.height"])
    fullscreen = settings["window.fullscreen"] if args.fullscreen is None else args.fullscreen
    if args.screenshot:
        fullscreen = False

    from game.render.placeholder import PlaceholderScene
    from game.render.window import open_window, read_pixels, save_png

    pygame.init()
    try:
        open_window(width, height, fullscreen=fullscreen, vsync=settings["window.vsync"])
    except pygame.error as exc:
        print(f"shootout: cannot open an OpenGL 3.3 window: {exc}", file=sys.stderr)
        return 1
    width, height = pygame.display.get_window_size()
    scene = PlaceholderScene()
    clock = pygame.time.Clock()
    frames = 0
    try:
        while True:
            for event in pygame.event.get():
                if event.type == pygame.QUIT:
                    return 0
                if event.type == pygame.KEYDOWN and event.key == pygame.K_ESCAPE:
                    return 0
                if event.type in (pygame.VIDEORESIZE, pygame.WINDOWSIZECHANGED):
                    width, height = pygame.display.get_window_size()
            scene.draw(width, height)
            frames += 1
            if args.screenshot and frames >= args.frames:
                path = save_png(read_pixels(width, height), args.screenshot)
                print(f"shootout: wrote {path} ({width}x{height})")
                return 0
            pygame.display.flip()
            if settings["window.frame_cap"]:
                clock.tick(settings["window.frame_cap"])
    finally:
        pygame.quit()
