#!/usr/bin/env python3
"""Make the shipped textures: the ball and each character's flag, under data/textures/.

Run from the repository root: `python tools/make_textures.py`. The PNGs it writes are committed;
run it again only to change them. Everything is drawn here from code (no downloaded art).
"""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path

import numpy as np

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
import pygame  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "data" / "textures"
FLAG_SIZE = (256, 160)
PHI = (1 + 5 ** 0.5) / 2


def _cyclic(points):
    out = []
    for p in points:
        for k in range(3):
            out.append(p[k:] + p[:k])
    return out


def ball_pixels(width: int = 512, height: int = 256) -> np.ndarray:
    """An equirectangular map of a classic ball: 12 black pentagons, 20 white hexagons, seams.

    Row 0 is the north pole, matching the renderer's sphere (v = 1 at the top).
    """
    ico = [(0.0, s1, s2 * PHI) for s1 in (-1, 1) for s2 in (-1, 1)]
    dod = [(s1, s2, s3) for s1 in (-1, 1) for s2 in (-1, 1) for s3 in (-1, 1)]
    dod += _cyclic([(0.0, s1 / PHI, s2 * PHI) for s1 in (-1, 1) for s2 in (-1, 1)])
    pent = np.array(_cyclic(ico), dtype=np.float64)
    hexa = np.array(dod, dtype=np.float64)
    centres = np.concatenate([pent, hexa])
    centres /= np.linalg.norm(centres, axis=1, keepdims=True)
    r, c = np.mgrid[0:height, 0:width]
    lat = math.pi / 2 - math.pi * (r + 0.5) / height
    lon = 2 * math.pi * (c + 0.5) / width
    d = np.stack([np.cos(lat) * np.cos(lon), np.sin(lat), np.cos(lat) * np.sin(lon)], -1)
    dots = d @ centres.T
    order = np.sort(dots, axis=-1)
    nearest = dots.argmax(-1)
    gap = order[..., -1] - order[..., -2]
    colour = np.where((nearest < len(pent))[..., None], (22, 22, 28), (246, 246, 242))
    colour = colour.astype(np.float64)
    seam = np.clip(gap / 0.018, 0.0, 1.0)[..., None]
    colour = colour * (0.55 + 0.45 * seam)
    pixels = np.empty((height, width, 4), dtype=np.uint8)
    pixels[..., :3] = np.clip(colour, 0, 255).astype(np.uint8)
    pixels[..., 3] = 255
    return pixels


def _surface_from(pixels: np.ndarray) -> pygame.Surface:
    h, w = pixels.shape[:2]
    return pygame.image.frombuffer(np.ascontiguousarray(pixels).tobytes(), (w, h), "RGBA")


def _font(size: int) -> pygame.font.Font:
    name = pygame.font.match_font("dejavusans", bold=True)
    return pygame.font.Font(name, size) if name else pygame.font.Font(None, size)


def _emblem(s: pygame.Surface, letter: str, fg, bg, centre=(128, 80), radius=42) -> None:
    pygame.draw.circle(s, bg, centre, radius)
    pygame.draw.circle(s, fg, centre, radius, 6)
    text = _font(52).render(letter, True, fg)
    s.blit(text, text.get_rect(center=centre))


def flag_titan() -> pygame.Surface:
    s = pygame.Surface(FLAG_SIZE, pygame.SRCALPHA)
    s.fill((150, 18, 28))
    pygame.draw.rect(s, (235, 180, 40), (0, 64, 256, 32))
    _emblem(s, "T", (235, 180, 40), (110, 10, 20))
    return s


def flag_blitz() -> pygame.Surface:
    s = pygame.Surface(FLAG_SIZE, pygame.SRCALPHA)
    s.fill((20, 20, 24))
    pygame.draw.polygon(s, (250, 215, 20), [(0, 160), (256, 0), (256, 160)])
    bolt = [(140, 8), (96, 86), (126, 86), (104, 152), (168, 62), (136, 62), (160, 8)]
    pygame.draw.polygon(s, (255, 255, 255), bolt)
    pygame.draw.polygon(s, (20, 20, 24), bolt, 4)
    return s


def flag_frost() -> pygame.Surface:
    s = pygame.Surface(FLAG_SIZE, pygame.SRCALPHA)
    for y in range(160):
        t = y / 159
        s.fill((int(60 + 80 * t), int(150 + 60 * t), 235), (0, y, 256, 1))
    cx, cy = 128, 80
    for k in range(6):
        a = k * math.pi / 3
        ex, ey = cx + 58 * math.cos(a), cy + 58 * math.sin(a)
        pygame.draw.line(s, (255, 255, 255), (cx, cy), (ex, ey), 8)
        for off in (0.55, 0.8):
            bx, by = cx + 58 * off * math.cos(a), cy + 58 * off * math.sin(a)
            for turn in (-0.7, 0.7):
                pygame.draw.line(s, (255, 255, 255), (bx, by),
                                 (bx + 16 * math.cos(a + turn), by + 16 * math.sin(a + turn)), 6)
    return s


def flag_gale() -> pygame.Surface:
    s = pygame.Surface(FLAG_SIZE, pygame.SRCALPHA)
    s.fill((24, 130, 60))
    pygame.draw.rect(s, (245, 245, 245), (0, 0, 256, 22))
    pygame.draw.rect(s, (245, 245, 245), (0, 138, 256, 22))
    for i, r in enumerate((58, 40, 22)):
        rect = pygame.Rect(0, 0, 2 * r, 2 * r)
        rect.center = (128 + i * 6, 80)
        pygame.draw.arc(s, (245, 245, 245), rect, 0.3, 5.2, 9)
    return s


def flag_velcro() -> pygame.Surface:
    s = pygame.Surface(FLAG_SIZE, pygame.SRCALPHA)
    s.fill((110, 30, 140))
    for i in range(8):
        for j in range(5):
            if (i + j) % 2 == 0:
                pygame.draw.rect(s, (245, 140, 25), (i * 32, j * 32, 32, 32))
    _emblem(s, "V", (255, 255, 255), (110, 30, 140), radius=40)
    return s


def flag_default() -> pygame.Surface:
    s = pygame.Surface(FLAG_SIZE, pygame.SRCALPHA)
    s.fill((235, 235, 240))
    pygame.draw.rect(s, (40, 60, 120), (0, 0, 256, 160), 14)
    ball = _surface_from(ball_pixels(128, 64))
    pygame.draw.circle(s, (20, 20, 24), (128, 80), 44)
    disc = pygame.transform.smoothscale(ball, (84, 84))
    mask = pygame.Surface((84, 84), pygame.SRCALPHA)
    pygame.draw.circle(mask, (255, 255, 255, 255), (42, 42), 41)
    disc.blit(mask, (0, 0), special_flags=pygame.BLEND_RGBA_MIN)
    s.blit(disc, (86, 38))
    return s


FLAGS = {"titan": flag_titan, "blitz": flag_blitz, "frost": flag_frost, "gale": flag_gale,
         "velcro": flag_velcro, "default": flag_default}


def save_png(surface: pygame.Surface, path: Path) -> None:
    """Write a PNG under a temporary name, then rename it: a stopped run leaves no broken one.

    The temporary name ends in .png too, since pygame picks the format from the name.
    """
    tmp = path.with_name(f".{path.stem}.tmp.png")
    pygame.image.save(surface, str(tmp))
    os.replace(tmp, path)


def main() -> int:
    pygame.font.init()
    OUT.mkdir(parents=True, exist_ok=True)
    save_png(_surface_from(ball_pixels()), OUT / "ball.png")
    for name, make in FLAGS.items():
        save_png(make(), OUT / f"flag_{name}.png")
    print(f"wrote ball.png and {len(FLAGS)} flags to {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
