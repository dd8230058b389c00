#!/usr/bin/env python3
"""Shootout: a two-player couch penalty shootout. `python main.py --help` lists the options."""

from __future__ import annotations

import argparse
import sys
import time

STARTED = time.perf_counter()  # the loading screen's "time to the menu" counts from here

STATES = ("menu", "select", "match", "replay", "pause", "settings", "results")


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
    p.add_argument("--user-settings", metavar="FILE",
                   help="your settings file (default: ~/.config/shootout/settings.yaml)")
    p.add_argument("--data", metavar="DIR", action="append", default=[],
                   help="an extra content (mod) folder; may be given more than once")
    p.add_argument("--size", type=parse_size, metavar="WxH", help="window size, e.g. 1280x720")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--fullscreen", action="store_true", default=None, help="start fullscreen")
    mode.add_argument("--windowed", dest="fullscreen", action="store_false",
                      help="start in a window")
    p.add_argument("--screenshot", metavar="PATH",
                   help="render with the real GL pipeline (no display needed), write a PNG, quit")
    p.add_argument("--state", choices=STATES, default="match",
                   help="with --screenshot: the screen to photograph (default match, mid-kick)")
    p.add_argument("--frames", type=int, default=1, metavar="N",
                   help="with --screenshot: frames to run before the picture (default 1)")
    head = p.add_argument_group("headless runs (no window, no GL; print one JSON summary)")
    head.add_argument("--headless", action="store_true",
                      help="run under SDL's dummy driver with no window")
    head.add_argument("--autoplay", action="store_true",
                      help="CPU against CPU through menu, select, match, replay and results")
    head.add_argument("--kicks", type=int, metavar="N",
                      help="with --autoplay: play whole matches until N kicks have been taken")
    head.add_argument("--seed", type=int, default=0, metavar="S",
                      help="seed of the matches played (default 0)")
    head.add_argument("--script", metavar="FILE",
                      help="feed key events by frame from FILE (format: README, Headless runs)")
    p.add_argument("--save-replay", metavar="FILE", help="write the replay of the match(es)")
    p.add_argument("--replay", metavar="FILE", help="play a replay file back")
    p.add_argument("--export", metavar="CLIP",
                   help="with --replay: render it to an H.264 MP4 clip and quit (no display "
                        "needed; --size sets the clip's size, default 1280x720)")
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    args.started = STARTED
    if args.frames < 1:
        parser.error("--frames must be at least 1")
    if args.kicks is not None and args.kicks < 1:
        parser.error("--kicks must be at least 1")
    if args.seed < 0:  # seeds feed numpy's SeedSequence, which takes no negative numbers
        parser.error("--seed must be 0 or more")
    if args.headless and args.screenshot:
        parser.error("--headless and --screenshot do not go together (a screenshot needs GL)")
    if args.headless and args.autoplay and args.script:
        parser.error("--autoplay and --script do not go together")
    if (args.autoplay or args.script or args.kicks) and not args.headless:
        parser.error("--autoplay, --kicks and --script need --headless")
    if args.export and not args.replay:
        parser.error("--export needs --replay FILE (the replay to render)")
    if args.export and (args.headless or args.screenshot):
        parser.error("--export renders with GL offscreen: not with --headless or --screenshot")

    # The GL platform must be chosen before anything imports OpenGL.
    from game import display_env

    if args.headless:
        route = "dummy"
    elif args.screenshot or args.export:
        route = "offscreen"
    elif display_env.has_display():
        route = "window"
    else:
        print("No display found (DISPLAY / WAYLAND_DISPLAY unset). To see the game without one:\n"
              "  python main.py --screenshot shot.png\n"
              "  python main.py --headless --autoplay", file=sys.stderr)
        return 1
    display_env.choose(route)
    display_env.quiet_audio_if_headless(route)

    if args.export:
        from game.media.replay_export import export_command

        return export_command(args)

    from game.app import run

    return run(args, route)


if __name__ == "__main__":
    sys.exit(main())
