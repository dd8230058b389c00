"""Argument types for every command line the game and its tools take: each number is finite and
inside a stated range, or argparse prints the usage and exits 2 (never a traceback).

    p.add_argument("--wind", type=number(-40, 40, "m/s"), nargs=3)
    p.add_argument("--frames", type=count(1, 100_000))
    p.add_argument("--size", type=size)  # or sized(smallest, largest)

May import the standard library only.
"""

from __future__ import annotations

import argparse
import math
import re

MIN_SIZE, MAX_SIZE = (320, 240), (7680, 4320)  # window.width / window.height's ranges


def number(lo: float, hi: float, unit: str = ""):
    """An argparse type: a finite float from lo to hi."""
    words = f"from {lo:g} to {hi:g}" + (f" {unit}" if unit else "")

    def parse(text: str) -> float:
        try:
            value = float(text) if len(text) <= 40 else math.nan
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text[:40]!r} is not a number") from None
        if not (math.isfinite(value) and lo <= value <= hi):
            raise argparse.ArgumentTypeError(f"{text[:40]!r}: must be a finite number {words}")
        return value

    parse.__name__ = "number"
    return parse


def count(lo: int, hi: int):
    """An argparse type: a whole number from lo to hi."""
    def parse(text: str) -> int:
        if not re.fullmatch(r"[+-]?[0-9]{1,19}", text.strip()):
            raise argparse.ArgumentTypeError(f"{text[:40]!r} is not a whole number from {lo} "
                                             f"to {hi}")
        value = int(text)
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"{value}: must be from {lo} to {hi}")
        return value

    parse.__name__ = "count"
    return parse


def sized(smallest: tuple[int, int] = MIN_SIZE, largest: tuple[int, int] = MAX_SIZE):
    """An argparse type: WxH from `smallest` to `largest`."""
    def parse(text: str) -> tuple[int, int]:
        found = re.fullmatch(r"([0-9]{1,5})[xX]([0-9]{1,5})", text.strip())
        if found is None:
            raise argparse.ArgumentTypeError(f"size must look like 1280x720, not {text[:40]!r}")
        w, h = int(found.group(1)), int(found.group(2))
        if not (smallest[0] <= w <= largest[0] and smallest[1] <= h <= largest[1]):
            raise argparse.ArgumentTypeError(
                f"size {w}x{h} is outside {smallest[0]}x{smallest[1]} .. "
                f"{largest[0]}x{largest[1]}")
        return w, h

    parse.__name__ = "size"
    return parse


size = sized()  # a window's or a clip's size: window.width / window.height's ranges
