#!/usr/bin/env python3
"""Make every character's intro video: `python tools/make_intros.py [--only ID ...]`.

Each intro is drawn procedurally (pygame surfaces, no display needed) from the character's own
YAML: name, colours and power come from `game.content`, and the file goes where the YAML's
`video:` field says (data/videos/<id>.mp4 for the shipped five). It is encoded with PyAV to
H.264 through `game.media.ClipWriter`, so a cancelled run never leaves a broken video behind.

3 s at 30 fps, 640x360: a few tens of KB each. Re-run after changing a character's look.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import numpy as np  # noqa: E402
import pygame  # noqa: E402

from game.content import Character, load_content  # noqa: E402
from game.media import ClipWriter  # noqa: E402

SIZE = (640, 360)
FPS = 30
SECONDS = 3.0
CRF = 26  # visually clean for flat colours, and small


def _rgb(colour: tuple[float, float, float], scale: float = 1.0) -> tuple[int, int, int]:
    return tuple(int(max(0, min(255, round(c * scale * 255)))) for c in colour)


def _ease_out(t: float) -> float:
    """0 -> 1 quickly, then settling: the name arrives with a slide that slows down."""
    t = max(0.0, min(1.0, t))
    return 1.0 - (1.0 - t) ** 3


class IntroPainter:
    """Draws one character's intro frame by frame; fonts are made once."""

    def __init__(self, character: Character, size: tuple[int, int] = SIZE) -> None:
        pygame.font.init()
        self.character = character
        self.size = size
        width, height = size
        self.shirt = character.colours.get("shirt", (0.2, 0.3, 0.6))
        self.shorts = character.colours.get("shorts", (0.1, 0.1, 0.1))
        self.gloves = character.colours.get("gloves", (0.95, 0.85, 0.2))
        self.name_font = pygame.font.Font(None, height // 4)
        self.small_font = pygame.font.Font(None, height // 12)
        self.name = self.name_font.render(character.name.upper(), True, _rgb(self.gloves))
        self.name_shadow = self.name_font.render(character.name.upper(), True, (0, 0, 0))
        power = character.power.name if character.power else ""
        self.power = self.small_font.render(f"POWER: {power.upper()}", True, (255, 255, 255))

    def frame(self, n: int) -> np.ndarray:
        """Frame n as a (height, width, 3) uint8 array, top row first."""
        width, height = self.size
        t = n / FPS
        surface = pygame.Surface(self.size)
        surface.fill(_rgb(self.shirt, 0.55))
        # Diagonal stripes in the shirt colour, sliding: the motion x264 has to follow.
        stripe = height // 6
        shift = int(t * 60) % (2 * stripe)
        for x in range(-height - 2 * stripe, width + 2 * stripe, 2 * stripe):
            x0 = x + shift
            pygame.draw.polygon(surface, _rgb(self.shirt),
                                [(x0, 0), (x0 + stripe, 0), (x0 + stripe - height, height),
                                 (x0 - height, height)])
        # The goal, in white, as the keeper sees it from the penalty mark.
        goal = pygame.Rect(width // 8, height // 6, width * 3 // 4, height // 2)
        pygame.draw.lines(surface, (240, 240, 240), False,
                          [goal.bottomleft, goal.topleft, goal.topright, goal.bottomright], 6)
        # A band of the shorts colour along the ground.
        pygame.draw.rect(surface, _rgb(self.shorts), (0, height * 2 // 3, width, height // 3))
        # The ball rolls in from the left and stops at the goal mouth, spinning as it goes.
        roll = _ease_out(t / 1.6)
        radius = height // 14
        bx = int(-radius + roll * (width * 0.5 + radius))
        by = height * 2 // 3 - radius
        pygame.draw.circle(surface, (250, 250, 250), (bx, by), radius)
        angle = roll * 4 * math.pi
        for k in range(3):
            a = angle + k * 2 * math.pi / 3
            spot = (int(bx + 0.55 * radius * math.cos(a)), int(by + 0.55 * radius * math.sin(a)))
            pygame.draw.circle(surface, (30, 30, 30), spot, max(2, radius // 4))
        # The name slides in from the right, then the power fades up under it.
        slide = _ease_out((t - 0.4) / 0.9)
        nx = int(width - slide * (width + self.name.get_width()) / 2)
        ny = height // 2 - self.name.get_height() // 2 - height // 10
        surface.blit(self.name_shadow, (nx + 4, ny + 4))
        surface.blit(self.name, (nx, ny))
        self.power.set_alpha(int(255 * max(0.0, min(1.0, (t - 1.4) / 0.5))))
        surface.blit(self.power, ((width - self.power.get_width()) // 2, height * 3 // 4))
        # Fade to black over the last half second, so the cut to the match is soft.
        fade = max(0.0, min(1.0, (SECONDS - t) / 0.5))
        pixels = pygame.surfarray.array3d(surface).transpose(1, 0, 2)
        if fade < 1.0:
            pixels = (pixels * fade).astype(np.uint8)
        return np.ascontiguousarray(pixels, dtype=np.uint8)


def intro_path(character: Character, data_dir: Path) -> Path:
    """Where the character's YAML says its video lives (data/videos/<id>.mp4 by default)."""
    if character.video is not None:
        return Path(character.video)
    return data_dir / "videos" / f"{character.id}.mp4"


def make_intro(character: Character, path: Path, size: tuple[int, int] = SIZE) -> Path:
    painter = IntroPainter(character, size)
    frames = round(SECONDS * FPS)
    with ClipWriter(path, size, fps=FPS, total_frames=frames, crf=CRF, preset="slow") as clip:
        for n in range(frames):
            clip.write(painter.frame(n))
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", metavar="ID", help="just these character ids")
    parser.add_argument("--data", type=Path, default=ROOT / "data",
                        help="content folder to read characters from (default: data/)")
    args = parser.parse_args(argv)
    content = load_content(base_dir=args.data)
    wanted = args.only or sorted(content.characters)
    unknown = [cid for cid in wanted if cid not in content.characters]
    if unknown:
        print(f"no such character: {', '.join(unknown)} (have: "
              f"{', '.join(sorted(content.characters))})", file=sys.stderr)
        return 2
    for cid in wanted:
        character = content.characters[cid]
        path = make_intro(character, intro_path(character, args.data))
        print(f"{cid}: {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path} "
              f"({path.stat().st_size / 1024:.0f} KB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
