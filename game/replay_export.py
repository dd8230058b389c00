"""A saved replay as an MP4 clip: re-simulate each kick, draw every step, encode the pictures.

The kicks are played again from their records exactly as the replay screen plays them
(`game.states.replay.ReplayShow`: the same camera behind the goal, the same slow motion, banner
and scoreboard, one clip frame per 1/60 s screen frame), so the clip is the replay the player
watched, re-simulated bit for bit, not a screen recording.

It wires the layers together, as game.app does, so it lives beside app rather than inside one:
it builds the frames with game.states.replay.ReplayShow (which plays game.match), encodes them
with game.media, and takes its pictures from `draw(frame) -> (height, width, 3) uint8`, handed
in; only the command line (`python -m game.replay_export`, `python main.py --replay FILE
--export CLIP`) makes that draw from game.render (lazily, after choosing the offscreen route).
"""

from __future__ import annotations

import argparse
import logging
import os
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from game.frame import Frame
from game.media.export import CLIP_SIZE, Progress, export_clip
from game.physics import FRAME_DT
from game.replay import replay_kicks

CLIP_FPS = round(1.0 / FRAME_DT)  # one clip frame per physics step: real speed

Draw = Callable[[Frame], np.ndarray]


def _rules_before(match, record):
    """The match's shootout record up to this kick, from the earlier kicks' recorded outcomes,
    so the clip's scoreboard shows what the replay screen showed."""
    from game.match.rules import Shootout

    index, kicker = record.setup.index, record.setup.kicker
    rules = Shootout(first=kicker if index % 2 == 0 else 1 - kicker)
    for earlier in match.kicks:
        if earlier.setup.index < index and not rules.finished:
            rules.record(earlier.outcome == "goal")
    return rules


def _shows(kicks, power_of=None, content=None, powerups=None, world_factory=None):
    """A game.states.replay.ReplayShow per kick: the replay screen's own frames."""
    from game.states.replay import ReplayShow

    for match, record in kicks:
        yield ReplayShow(record.setup, record.inputs, record.activations, match.sides,
                         _rules_before(match, record), power_of=power_of, powerups=powerups,
                         content=content, world_factory=world_factory)


def replay_steps(kicks: list[tuple[object, object]], power_of=None, powerups=None,
                 world_factory=None) -> int:
    """Frames the clip will have: the replay screen's frames for each kick (found by playing
    the kicks' physics once without drawing)."""
    total = 0
    for show in _shows(kicks, power_of, powerups=powerups, world_factory=world_factory):
        total += 1
        while show.advance():
            total += 1
    return total


def replay_frames(kicks: list[tuple[object, object]], power_of=None,
                  world_factory: Callable | None = None, content=None,
                  powerups=None) -> Iterator[Frame]:
    """Every frame of every kick as the replay screen draws it (game.states.replay.ReplayShow:
    the same camera, slow motion, banner and scoreboard), one clip frame per screen frame.

    content: game.content's, for each keeper's flag (None: the shipped characters').
    world_factory: the kicks' worlds (None: the replay scene's, as on the replay screen).
    """
    if content is None:
        from game.content import load_content

        content = load_content()
    if powerups is None:
        powerups = dict(content.powerups)
    for number, show in enumerate(_shows(kicks, power_of, content, powerups, world_factory),
                                  start=1):
        label = "Replay" if len(kicks) == 1 else f"Replay: kick {number} of {len(kicks)}"
        yield show.frame(label)
        while show.advance():
            yield show.frame(label)


def export_replay(replay, path: str | os.PathLike, size: tuple[int, int], draw: Draw, *,
                  only_last: bool = False, power_of=None, world_factory: Callable | None = None,
                  progress: Progress | None = None,
                  cancelled: Callable[[], bool] | None = None, content=None) -> Path | None:
    """Render the replay's kicks (or only the last) to an H.264 clip at 60 fps, each kick as the
    replay screen shows it.

    content: game.content's, for the keepers' flags and the power-ups (None: the shipped ones).
    Returns the clip's path, or None if cancelled (no clip written, an older one kept).
    """
    kicks = replay_kicks(replay, only_last)
    if not kicks:
        raise ValueError("the replay has no kicks to export")
    if content is None:
        from game.content import load_content

        content = load_content()
    powerups = dict(content.powerups)
    pictures = (draw(frame) for frame in replay_frames(kicks, power_of, world_factory, content,
                                                       powerups))
    return export_clip(pictures, path, size, CLIP_FPS,
                       total_frames=replay_steps(kicks, power_of, powerups, world_factory),
                       progress=progress, cancelled=cancelled)


def gl_draw(size: tuple[int, int]) -> Draw:
    """An offscreen GL window of the clip's size and the game's renderer drawing into it.

    main.py has already chosen the offscreen route (SDL offscreen + EGL) before any OpenGL import.
    """
    import pygame

    from game.render.window import open_window

    pygame.display.init()
    open_window(*size, vsync=False, resizable=False, title="Shootout export")
    return context_draw(size)


def context_draw(size: tuple[int, int]) -> Draw:
    """The game's renderer drawing into the current GL context and reading the pixels back."""
    from game.render.gl import GLRenderer
    from game.render.window import read_pixels

    width, height = size
    renderer = GLRenderer(width, height)

    def draw(frame: Frame) -> np.ndarray:
        renderer.draw(frame)
        return read_pixels(width, height)

    return draw


def export_command(args) -> int:
    """`python main.py --replay FILE --export CLIP [--size WxH]`: 0 written, 2 bad input,
    130 cancelled (Ctrl+C, or SIGTERM from the game's background export)."""
    import signal
    import sys

    from game import replay as replay_files

    log = logging.getLogger(__name__)

    try:
        replay = replay_files.load(Path(args.replay))
    except replay_files.ReplayError as exc:
        log.error("%s", exc)
        return 2
    size = tuple(args.size) if args.size else CLIP_SIZE
    if size[0] % 2 or size[1] % 2:
        log.error(f"--size {size[0]}x{size[1]}: an H.264 clip needs an even width and "
                  f"height, e.g. {size[0] // 2 * 2}x{size[1] // 2 * 2}")
        return 2
    only_last = bool(getattr(args, "only_last", False))
    kicks = replay_kicks(replay, only_last)
    if not kicks:
        log.error(f"{args.replay}: the replay has no kicks to export")
        return 2
    clip = Path(args.export)
    if clip.suffix.lower() != ".mp4":
        log.error(f"--export {clip}: the clip is H.264 MP4, so name it .mp4")
        return 2

    def stop(signum, _frame):
        raise KeyboardInterrupt  # unwinds through ClipWriter, which deletes its temporary file

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGHUP, stop)  # a closed terminal: the same clean stop
    from game.media.export import ProgressBar

    counted = [0]
    if getattr(args, "progress", "bar") == "machine":
        def report(done: int, total: int) -> None:  # for BackgroundExport's reader
            print(f"progress {done} {total}", flush=True)
    else:
        report = ProgressBar(f"export {clip.name}")

    def bar(done: int, total: int) -> None:
        counted[0] = done
        report(done, total)

    try:
        from game.content import load_content

        content = load_content()  # once: the powers and the flags both come from it
        draw = gl_draw(size)
        written = export_replay(replay, clip, size, draw, power_of=content.power_of,
                                progress=bar, content=content, only_last=only_last)
    except KeyboardInterrupt:
        sys.stderr.write("\n")  # below the progress bar's line
        log.error(f"export cancelled; no clip written to {clip}")
        return 130
    except OSError as exc:
        log.error(f"cannot write {clip}: {exc.strerror or exc}")
        return 2
    except ValueError as exc:  # a kick the physics refuses that game.replay.load let through
        log.error(f"{args.replay}: a kick cannot be played ({exc}); no clip written to "
                  f"{clip}")
        return 2
    frames = counted[0]
    print(f"wrote {written}: {frames} frames, {size[0]}x{size[1]}, {frames / CLIP_FPS:.2f} s, "
          f"{len(kicks)} kick{'s' if len(kicks) != 1 else ''}")
    return 0


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 1280x720, not {text!r}") from None
    return width, height


def main(argv: list[str] | None = None) -> int:
    """`python -m game.replay_export`: what the game's background export runs."""
    parser = argparse.ArgumentParser(prog="python -m game.replay_export",
                                     description="Render a replay file to an MP4 clip.")
    parser.add_argument("--replay", required=True, metavar="FILE")
    parser.add_argument("--export", required=True, metavar="CLIP")
    parser.add_argument("--size", type=_size, metavar="WxH")
    parser.add_argument("--progress", choices=("bar", "machine"), default="bar",
                        help="a terminal bar, or a 'progress DONE TOTAL' line per frame")
    parser.add_argument("--only-last", action="store_true",
                        help="only the file's last kick (the earlier ones give its score)")
    args = parser.parse_args(argv)
    from game import display_env, logs

    logs.setup()
    display_env.choose("offscreen")  # before anything imports OpenGL
    return export_command(args)


if __name__ == "__main__":
    raise SystemExit(main())
