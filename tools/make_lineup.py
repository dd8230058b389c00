#!/usr/bin/env python3
"""Draw the shipped keepers side by side in front of the goal: docs/keepers.png (the README's
picture), through the game's own GL renderer on the offscreen Mesa route (no display needed).

Run from the repository root: `python tools/make_lineup.py [--output PATH] [--size WxH]`. Each
keeper stands as physics poses him (game.physics.keeper), drawn as the game draws him
(game.render.skinning), in his YAML's kit and look, shortest to tallest.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
os.environ["SDL_VIDEODRIVER"] = "offscreen"
os.environ["PYOPENGL_PLATFORM"] = "egl"

SPACING = 1.45  # m between the keepers along the goal line


def lineup_frame(content):
    """A Frame of every character's keeper standing in a row before the goal, in height order."""
    from game.frame import BodyView, Camera, Frame
    from game.physics import KeeperSpec
    from game.physics.keeper import PART_NAMES, KeeperBody
    from game.states.pitch import body_look
    from game.testing import samples

    characters = sorted(content.characters.values(), key=lambda c: c.height)
    keepers = []
    for i, ch in enumerate(characters):
        caps = KeeperBody(KeeperSpec(**ch.keeper_numbers())).capsules.copy()
        caps[:, [0, 3]] += (i - (len(characters) - 1) / 2) * SPACING
        colours = ch.colours
        keepers.append(BodyView(caps, PART_NAMES, colours["shirt"], colours["gloves"],
                                label=ch.name, look=body_look(ch, colours["shirt"],
                                                              colours["gloves"])))
    camera = Camera(eye=(0.0, 1.4, 8.4), target=(0.0, 1.0, 0.0), fov_y_deg=40.0)
    frame = Frame(scene="results", camera=camera, keepers=keepers, crowd="still",
                  cloths=[samples.net_cloth()])
    return frame


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--output", default=str(ROOT / "docs" / "keepers.png"))
    p.add_argument("--size", default="1280x480", help="WxH")
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    import pygame

    from game.content import load_content
    from game.render.gl import GLRenderer
    from game.render.window import open_window, read_pixels, save_png

    pygame.display.init()
    try:
        open_window(width, height, vsync=False, resizable=False)
        renderer = GLRenderer(width, height)
        frame = lineup_frame(load_content())
        for _ in range(2):  # the second draw uses the stadium's still-camera picture
            renderer.draw(frame)
        path = save_png(read_pixels(width, height), args.output)
        print(f"make_lineup: wrote {path} ({width}x{height}, "
              f"{', '.join(k.label for k in frame.keepers)})")
    finally:
        pygame.quit()
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
