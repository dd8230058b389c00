#!/usr/bin/env python3
"""Shootout: a two-player couch penalty shootout. `python main.py --help` lists the options."""

from __future__ import annotations

import argparse
import sys
import time

STARTED = time.perf_counter()  # the loading screen's "time to the menu" counts from here

STATES = ("menu", "select", "match", "replay", "pause", "settings", "results")


MAX_SCREENSHOT_FRAMES = 10_000  # frames a screenshot may run first (under 3 minutes of play)
MAX_KICKS = 10_000  # kicks an autoplay run may ask for (the 200-kick soak is the longest used)
MAX_SEED = 2**63 - 1


def _game_types():
    """The bounded argparse types (game.cli_args), imported lazily: nothing heavy before parse."""
    from game import cli_args

    return cli_args


def parse_size(text: str) -> tuple[int, int]:
    return _game_types().size(text)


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
    p.add_argument("--frames", type=_game_types().count(1, MAX_SCREENSHOT_FRAMES), default=1,
                   metavar="N", help="with --screenshot: frames to run before the picture "
                   f"(default 1, at most {MAX_SCREENSHOT_FRAMES})")
    head = p.add_argument_group("headless runs (no window, no GL; print one JSON summary)")
    head.add_argument("--headless", action="store_true",
                      help="run under SDL's dummy driver with no window")
    head.add_argument("--autoplay", action="store_true",
                      help="CPU against CPU through menu, select, match, replay and results")
    head.add_argument("--kicks", type=_game_types().count(1, MAX_KICKS), metavar="N",
                      help="with --autoplay: play whole matches until N kicks have been taken "
                      f"(at most {MAX_KICKS})")
    head.add_argument("--seed", type=_game_types().count(-MAX_SEED, MAX_SEED), default=0,
                      metavar="S", help="seed of the matches played (default 0)")
    head.add_argument("--script", metavar="FILE",
                      help="feed key events by frame from FILE (format: README, Headless runs)")
    p.add_argument("--quit-at-title", action="store_true",
                   help="start, reach the title menu (a window: and its physics kernels), print "
                        "the startup report as JSON and quit (python -m game.bench startup)")
    p.add_argument("--save-replay", metavar="FILE", help="write the replay of the match(es)")
    p.add_argument("--replay", metavar="FILE", help="play a replay file back")
    p.add_argument("--export", metavar="CLIP",
                   help="with --replay: render it to an H.264 MP4 clip and quit (no display "
                        "needed; --size sets the clip's size, default 1280x720)")
    return p


def _unwritable(target: str | None) -> str | None:
    """Why a file cannot be written at `target` (a folder, a missing folder), or None."""
    from pathlib import Path

    if target is None:
        return None
    path = Path(target)
    if path.is_dir():
        return "is a folder; name a file"
    if path.name in ("", ".", ".."):
        return "names no file"
    if path.parent != Path("") and not path.parent.is_dir() and path.parent.exists():
        return f"{path.parent} is not a folder"
    return None


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    args.started = STARTED
    from game import logs

    logs.setup()  # every problem the game logs: one `shootout: ...` line on stderr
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
    if args.quit_at_title and (args.screenshot or args.export or args.replay or args.script
                               or args.autoplay):
        parser.error("--quit-at-title goes with nothing but --headless, --config, --data, "
                     "--size and the window options")
    if args.export and not args.replay:
        parser.error("--export needs --replay FILE (the replay to render)")
    if args.export and (args.headless or args.screenshot):
        parser.error("--export renders with GL offscreen: not with --headless or --screenshot")
    for option, target in (("--screenshot", args.screenshot), ("--export", args.export),
                           ("--save-replay", args.save_replay)):
        problem = _unwritable(target)
        if problem:
            parser.error(f"{option} {target}: {problem}")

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
    display_env.import_pygame()  # before anything else imports it: see there

    if args.export:
        from game.replay_export import export_command

        return export_command(args)

    from game.app import run

    return run(args, route)


if __name__ == "__main__":
    sys.exit(main())
