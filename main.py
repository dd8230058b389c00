#!/usr/bin/env python3
"""Shootout: a two-player couch penalty shootout. `python main.py --help` lists the options."""

from __future__ import annotations

import argparse
import sys


def parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 1280x720, not {text!r}") from None
    if not (320 <= w <= 7680 and 240 <= h <= 4320):
        raise argparse.ArgumentTypeError(f"size {w}x{h} is outside 320x240 .. 7680x4320")
    return w, h


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="main.py",
        description="Shootout: a 3D couch penalty shootout with mass-spring cloth physics.",
    )
    p.add_argument("--config", metavar="FILE", help="defaults file (default: config.yaml)")
    p.add_argument("--size", type=parse_size, metavar="WxH", help="window size, e.g. 1280x720")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--fullscreen", action="store_true", default=None, help="start fullscreen")
    mode.add_argument("--windowed", dest="fullscreen", action="store_false",
                      help="start in a window")
    p.add_argument("--screenshot", metavar="PATH",
                   help="render with the real GL pipeline (no display needed), write a PNG, quit")
    p.add_argument("--frames", type=int, default=1, metavar="N",
                   help="with --screenshot: frames to run before the picture (default 1)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.frames < 1:
        build_parser().error("--frames must be at least 1")

    # The GL platform must be chosen before anything imports OpenGL.
    from game import display_env

    if args.screenshot:
        route = "offscreen"
    elif display_env.has_display():
        route = "window"
    else:
        print("No display found (DISPLAY / WAYLAND_DISPLAY unset). To see the game without one:\n"
              "  python main.py --screenshot shot.png", file=sys.stderr)
        return 1
    display_env.choose(route)
    display_env.quiet_audio_if_headless(route)

    from game.app import run

    return run(args, route)


if __name__ == "__main__":
    sys.exit(main())
