"""`python -m game.bench video [--json] [--frames N]`: the cost of video in the game, at 720p.

Measures, on a 1280x720 H.264 clip made here (moving stripes and grain, so the encoder works):
- decode: PyAV decode + conversion to RGB, ms per frame (what the player's thread spends);
- upload: glTexSubImage2D of one frame into the preallocated texture, ms per frame, finished
  with glFinish (offscreen Mesa EGL, the same route as the gl tests);
- export: ClipWriter encoding 720p RGB frames to H.264, frames per second;
- replay -> clip: one replayed kick exported at 720p through the game's GL renderer, frames per
  second, all of it (re-simulated physics, drawing, glReadPixels, encoding).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from game.cli_args import count

SIZE = (1280, 720)
FPS = 60


def _pictures(count: int, size: tuple[int, int]) -> list[np.ndarray]:
    """Moving diagonal stripes with light grain: more detail than flat colour, like a scene."""
    width, height = size
    y, x = np.mgrid[0:height, 0:width]
    rng = np.random.default_rng(0)
    pictures = []
    for n in range(count):
        stripes = ((x + y + 8 * n) // 40) % 2
        base = np.where(stripes[..., None], [200, 60, 50], [40, 60, 160]).astype(np.int16)
        grain = rng.integers(-3, 4, (height, width, 1), dtype=np.int16)
        pictures.append(np.clip(base + grain, 0, 255).astype(np.uint8))
    return pictures


def bench_export(pictures: list[np.ndarray], path: Path) -> float:
    from game.media import ClipWriter

    start = time.perf_counter()
    with ClipWriter(path, SIZE, fps=FPS) as clip:
        for picture in pictures:
            clip.write(picture)
    return len(pictures) / (time.perf_counter() - start)


def bench_decode(path: Path) -> tuple[list[float], list[np.ndarray]]:
    from game.media import open_video

    container, stream, info = open_video(path)
    times, images = [], []
    try:
        frames = container.decode(stream)
        while True:
            start = time.perf_counter()
            try:
                frame = next(frames)
            except StopIteration:
                break
            image = frame.to_ndarray(format="rgb24")
            times.append((time.perf_counter() - start) * 1000.0)
            images.append(image)
    finally:
        container.close()
    return times, images


def one_kick_replay():
    """A replay of one CPU kick, recorded on the match package's quick stand-in world."""
    from game import replay as replay_files
    from game.input.actions import Controls
    from game.match.session import MatchSession, Side
    from game.testing import standin

    session = MatchSession((Side("A", cpu="hard"), Side("B", cpu="hard")), seed=3,
                           world_factory=standin.world_for)
    idle = [Controls(), Controls()]
    while session.kick.phase != "done":
        session.step(idle)
    return replay_files.Replay("standin", [replay_files.match_from_session(session)])


def bench_replay_export(folder: Path) -> tuple[float | None, int]:
    """Replay to clip at 720p in the current GL context: physics + draw + read-back + encode."""
    from game.replay_export import context_draw, export_replay, replay_kicks, replay_steps

    replay = one_kick_replay()
    draw = context_draw(SIZE)
    frames = replay_steps(replay_kicks(replay))
    start = time.perf_counter()
    export_replay(replay, folder / "replay.mp4", SIZE, draw)
    return frames / (time.perf_counter() - start), frames


def bench_upload(images: list[np.ndarray], folder: Path | None = None
                 ) -> tuple[list[float] | None, str, tuple[float | None, int]]:
    """Upload times in ms (or None and why GL was not there), and the replay export's fps."""
    from game import display_env

    try:
        display_env.choose("offscreen")
        import pygame

        from game.render.window import open_window

        pygame.display.init()
        open_window(*SIZE, vsync=False, resizable=False)
        from game.render.video_texture import VideoTexture, finish, renderer_name

        renderer = renderer_name()
        texture = VideoTexture(*SIZE)
        texture.upload(images[0])  # first use: driver allocation, not the steady state
        finish()
        times = []
        for image in images:
            start = time.perf_counter()
            texture.upload(image)
            finish()
            times.append((time.perf_counter() - start) * 1000.0)
        texture.delete()
        replay = bench_replay_export(folder) if folder is not None else (None, 0)
        pygame.display.quit()
        return times, renderer, replay
    except Exception as exc:  # a bench without GL still reports decode and export
        return None, f"no GL: {exc.__class__.__name__}: {exc}", (None, 0)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m game.bench video", description=__doc__)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--frames", type=count(0, 100_000), default=120,
                        help="frames in the test clip")
    parser.add_argument("--no-replay", dest="replay", action="store_false",
                        help="skip exporting a replayed kick (physics + GL renderer)")
    args = parser.parse_args(argv)
    if args.frames < 2:
        parser.error("--frames must be at least 2")

    pictures = _pictures(args.frames, SIZE)
    with tempfile.TemporaryDirectory(prefix="bench_video_") as folder:
        clip = Path(folder) / "bench_720p.mp4"
        export_fps = bench_export(pictures, clip)
        clip_kb = os.path.getsize(clip) / 1024
        decode, images = bench_decode(clip)
        upload, gl_note, (replay_fps, replay_frames) = bench_upload(
            images, Path(folder) if args.replay else None)

    def median(values: list[float] | None) -> float | None:
        return round(statistics.median(values), 3) if values else None

    result = {
        "size": f"{SIZE[0]}x{SIZE[1]}",
        "frames": len(decode),
        "decode_ms_per_frame": median(decode),
        "decode_ms_p95": round(float(np.percentile(decode, 95)), 3),
        "upload_ms_per_frame": median(upload),
        "upload_ms_p95": round(float(np.percentile(upload, 95)), 3) if upload else None,
        "decode_plus_upload_ms_per_frame": (round(median(decode) + median(upload), 3)
                                            if upload else None),
        "export_fps": round(export_fps, 1),
        "export_clip_kb": round(clip_kb, 1),
        "gl": gl_note,
        "replay_export_fps": round(replay_fps, 1) if replay_fps else None,
        "replay_export_frames": replay_frames,
    }
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"video at {result['size']}, {result['frames']} frames")
    print(f"  decode + RGB     {result['decode_ms_per_frame']:.2f} ms/frame median "
          f"(p95 {result['decode_ms_p95']:.2f})")
    if upload:
        print(f"  texture upload   {result['upload_ms_per_frame']:.2f} ms/frame median "
              f"(p95 {result['upload_ms_p95']:.2f})  [{gl_note}]")
        print(f"  decode + upload  {result['decode_plus_upload_ms_per_frame']:.2f} ms/frame")
    else:
        print(f"  texture upload   not measured ({gl_note})")
    print(f"  export (encode)  {result['export_fps']:.1f} frames/s "
          f"({result['export_clip_kb']:.0f} KB for {args.frames} frames)")
    if replay_fps:
        print(f"  replay -> clip   {result['replay_export_fps']:.1f} frames/s "
              f"(one kick, {replay_frames} frames: physics + draw + read-back + encode)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
