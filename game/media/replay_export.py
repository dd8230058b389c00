"""A saved replay as an MP4 clip: re-simulate each kick, draw every step, encode the pictures.

The kicks are played again from their records exactly as the replay screen plays them
(`game.match.session.replay_kick`, the same camera behind the kicker, one frame per 1/60 s
physics step), so the clip shows the kick itself, bit for bit, not a screen recording.

No OpenGL here: the caller hands in `draw(frame) -> (height, width, 3) uint8` (in the game, the
GL renderer drawing offscreen and reading the pixels back). This module may import the replay,
match and scene modules that build frames, and game.media; the renderer is handed in.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from game.frame import Frame, HudView
from game.media.export import CLIP_SIZE, Progress, export_clip
from game.physics import FRAME_DT

CLIP_FPS = round(1.0 / FRAME_DT)  # one clip frame per physics step: real speed

Draw = Callable[[Frame], np.ndarray]


def replay_kicks(replay, only_last: bool = False) -> list[tuple[object, object]]:
    """(match, kick record) pairs in the order they were played."""
    kicks = [(match, record) for match in replay.matches for record in match.kicks]
    return kicks[-1:] if only_last else kicks


def replay_steps(kicks: list[tuple[object, object]]) -> int:
    """Frames the clip will have: one per recorded input step."""
    return sum(len(record.inputs) for _, record in kicks)


def replay_frames(kicks: list[tuple[object, object]], power_of=None,
                  world_factory: Callable | None = None, content=None) -> Iterator[Frame]:
    """Every step of every kick as the Frame the replay screen would draw.

    content: game.content's, for each keeper's flag (None: the shipped characters').
    """
    from game.match.session import make_world, replay_kick
    from game.states.scene import BEHIND_KICKER, pitch_frame

    if content is None:
        from game.content import load_content

        content = load_content()
    factory = world_factory or make_world
    for number, (match, record) in enumerate(kicks, start=1):
        playback = replay_kick(record.setup, record.inputs, world_factory=factory,
                               activations=record.activations, power_of=power_of)
        for kick in playback:
            frame = pitch_frame("replay", kick, match.sides, BEHIND_KICKER, content)
            frame.hud = HudView(message=f"Replay: kick {number} of {len(kicks)}",
                                aim=kick.public_aim,
                                names=(match.sides[0].name, match.sides[1].name))
            yield frame


def export_replay(replay, path: str | os.PathLike, size: tuple[int, int], draw: Draw, *,
                  only_last: bool = False, power_of=None, world_factory: Callable | None = None,
                  progress: Progress | None = None,
                  cancelled: Callable[[], bool] | None = None, content=None) -> Path | None:
    """Render the replay's kicks (or only the last) to an H.264 clip at 60 fps.

    content: game.content's, for the keepers' flags (None: the shipped characters').
    Returns the clip's path, or None if cancelled (no clip written, an older one kept).
    """
    kicks = replay_kicks(replay, only_last)
    if not kicks:
        raise ValueError("the replay has no kicks to export")
    pictures = (draw(frame)
                for frame in replay_frames(kicks, power_of, world_factory, content))
    return export_clip(pictures, path, size, CLIP_FPS, total_frames=replay_steps(kicks),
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

    try:
        replay = replay_files.load(Path(args.replay))
    except replay_files.ReplayError as exc:
        print(f"shootout: {exc}", file=sys.stderr)
        return 2
    size = tuple(args.size) if args.size else CLIP_SIZE
    if size[0] % 2 or size[1] % 2:
        print(f"shootout: --size {size[0]}x{size[1]}: an H.264 clip needs an even width and "
              f"height, e.g. {size[0] // 2 * 2}x{size[1] // 2 * 2}", file=sys.stderr)
        return 2
    kicks = replay_kicks(replay)
    if not kicks:
        print(f"shootout: {args.replay}: the replay has no kicks to export", file=sys.stderr)
        return 2
    clip = Path(args.export)
    if clip.suffix.lower() != ".mp4":
        print(f"shootout: --export {clip}: the clip is H.264 MP4, so name it .mp4",
              file=sys.stderr)
        return 2

    def stop(signum, _frame):
        raise KeyboardInterrupt  # unwinds through ClipWriter, which deletes its temporary file

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGHUP, stop)  # a closed terminal: the same clean stop
    from game.media.export import ProgressBar

    if getattr(args, "progress", "bar") == "machine":
        def bar(done: int, total: int) -> None:  # for BackgroundExport's reader
            print(f"progress {done} {total}", flush=True)
    else:
        bar = ProgressBar(f"export {clip.name}")
    try:
        from game.content import load_content

        content = load_content()  # once: the powers and the flags both come from it
        draw = gl_draw(size)
        written = export_replay(replay, clip, size, draw, power_of=content.power_of,
                                progress=bar, content=content)
    except KeyboardInterrupt:
        print(f"\nshootout: export cancelled; no clip written to {clip}", file=sys.stderr)
        return 130
    except OSError as exc:
        print(f"shootout: cannot write {clip}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except ValueError as exc:  # a kick the physics refuses that game.replay.load let through
        print(f"shootout: {args.replay}: a kick cannot be played ({exc}); no clip written to "
              f"{clip}", file=sys.stderr)
        return 2
    frames = replay_steps(kicks)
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
    """`python -m game.media.replay_export`: what the game's background export runs."""
    parser = argparse.ArgumentParser(prog="python -m game.media.replay_export",
                                     description="Render a replay file to an MP4 clip.")
    parser.add_argument("--replay", required=True, metavar="FILE")
    parser.add_argument("--export", required=True, metavar="CLIP")
    parser.add_argument("--size", type=_size, metavar="WxH")
    parser.add_argument("--progress", choices=("bar", "machine"), default="bar",
                        help="a terminal bar, or a 'progress DONE TOTAL' line per frame")
    args = parser.parse_args(argv)
    from game import display_env

    display_env.choose("offscreen")  # before anything imports OpenGL
    return export_command(args)


if __name__ == "__main__":
    raise SystemExit(main())
