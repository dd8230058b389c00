"""`python -m game.render.preview --state match --out shot.png`: a sample frame through real GL.

A developer's camera: renders one of game.render.samples' frames on the offscreen route (no
display needed) and writes a PNG, so anyone can look at what the renderer draws.
"""

from __future__ import annotations

import argparse
import sys


def main(argv: list[str] | None = None) -> int:
    from game.render.samples import SCENES

    p = argparse.ArgumentParser(prog="python -m game.render.preview", description=__doc__)
    p.add_argument("--state", choices=SCENES + ("all",), default="match")
    p.add_argument("--out", default="shot.png",
                   help="PNG path; with --state all, a folder for <state>.png files")
    p.add_argument("--size", default="1280x720", help="WxH (default 1280x720)")
    p.add_argument("--time", type=float, default=1.0, help="seconds into the sample scene")
    p.add_argument("--frames", type=int, default=2, help="frames drawn before the picture")
    p.add_argument("--debug", action="store_true", help="show the F3 overlay")
    args = p.parse_args(argv)
    try:
        w, h = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        p.error(f"--size must look like 1280x720, not {args.size!r}")

    from game import display_env

    display_env.choose("offscreen")
    display_env.quiet_audio_if_headless("offscreen")
    from pathlib import Path

    import pygame

    from game.render.gl import GLRenderer
    from game.render.samples import sample_frame
    from game.render.window import open_window, read_pixels, save_png

    pygame.init()
    open_window(w, h, vsync=False, resizable=False)
    renderer = GLRenderer(w, h)
    states = SCENES if args.state == "all" else (args.state,)
    for state in states:
        out = Path(args.out) / f"{state}.png" if args.state == "all" else Path(args.out)
        for i in range(max(1, args.frames)):
            frame = sample_frame(state, args.time + i / 60)
            if args.debug:
                frame.debug = {"physics_ms": 0.41}
            renderer.draw(frame)
        save_png(read_pixels(w, h), out)
        s = renderer.stats
        print(f"{out}: {w}x{h}, {s.draw_calls} draw calls, {s.cpu_ms:.2f} ms CPU")
    pygame.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
