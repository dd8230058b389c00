"""`python -m game.bench render [--json]`: the match scene at 1280x720 on the offscreen Mesa route.

Reports frames per second (wall clock, each frame presented with a buffer swap, so llvmpipe's
rasterising is inside it), CPU milliseconds per frame spent in this process before the swap
(simulation step + building the Frame + Python + GL submission) and draw calls per frame.
The simulation is the real game.physics.MatchWorld when it exists, else the sample's waving flags.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

TARGETS = {"fps": 60.0, "cpu_ms": 4.0, "draw_calls": 50}


def _simulation():
    """A step function and a frame builder: the real physics if present, else the sample."""
    from game.render import samples

    frame = samples.sample_frame("match", 0.0)
    try:
        from game.physics import MatchWorld  # noqa: F401
    except ImportError:
        MatchWorld = None  # noqa: N806
    if MatchWorld is not None:
        return _physics_simulation(MatchWorld, frame)

    clock = {"t": 0.0}
    flags = [c for c in frame.cloths if c.name.startswith("flag")]

    def step() -> None:
        clock["t"] += 1 / 60
        for cloth, fresh in zip(flags, samples._flags(clock["t"]), strict=True):
            cloth.positions[:] = fresh.positions  # in place, as physics arrays are
        frame.time = clock["t"]

    return step, frame, "sample (no game.physics yet)"


def _physics_simulation(match_world, frame):
    from game.frame import ClothView
    from game.physics import KeeperSpec, Shot

    world = match_world(preset="medium", keeper=KeeperSpec(1.88, 0.8, 4.0, 6.0, 0.2),
                        wind=(2.0, 0.0, 0.0), seed=0)
    world.reset()
    world.kick(Shot(28.0, 2.4, 1.6, spin=(0.0, 0.0, 0.0)))
    cloths = [ClothView(name="net", positions=world.net.positions,
                        triangles=world.net.triangles)]
    for i, flag in enumerate(world.flags):
        cloths.append(ClothView(name=f"flag_{i}", positions=flag.positions,
                                triangles=flag.triangles, uvs=flag.uvs,
                                texture=f"textures/flag_{('titan', 'frost')[i % 2]}.png"))
    frame.cloths = cloths
    state = {"n": 0}

    def step() -> None:
        world.step()
        state["n"] += 1
        if world.settled or state["n"] > 150:
            world.reset()
            world.kick(Shot(28.0, 2.4, 1.6, spin=(0.0, 0.0, 0.0)))
            state["n"] = 0
        frame.ball.position = world.ball_position
        frame.ball.orientation = world.ball_orientation
        frame.time += 1 / 60

    return step, frame, "game.physics.MatchWorld (medium)"


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m game.bench render", description=__doc__)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--frames", type=int, default=300)
    p.add_argument("--size", default="1280x720")
    args = p.parse_args(argv)
    w, h = (int(v) for v in args.size.lower().split("x"))

    from game import display_env

    display_env.choose("offscreen")
    display_env.quiet_audio_if_headless("offscreen")
    import pygame

    from game.render.gl import GLRenderer
    from game.render.window import open_window

    pygame.init()
    open_window(w, h, vsync=False, resizable=False)
    renderer = GLRenderer(w, h)
    step, frame, simulation = _simulation()
    for _ in range(20):  # warm up: first-sight buffers, text textures, numba compiles
        step()
        renderer.draw(frame)
        pygame.display.flip()
    cpu, calls = [], []
    t0 = time.perf_counter()
    for _ in range(args.frames):
        c0 = time.perf_counter()
        step()
        renderer.draw(frame)
        cpu.append((time.perf_counter() - c0) * 1000.0)
        calls.append(renderer.stats.draw_calls)
        pygame.display.flip()
    wall = time.perf_counter() - t0
    pygame.quit()
    result = {
        "scene": "match", "size": f"{w}x{h}", "frames": args.frames, "simulation": simulation,
        "fps": round(args.frames / wall, 1),
        "cpu_ms": round(statistics.mean(cpu), 3),
        "cpu_ms_p95": round(sorted(cpu)[int(0.95 * (len(cpu) - 1))], 3),
        "draw_calls": max(calls),
        "crowd_instances": renderer.stats.instances.get("crowd", 0),
        "targets": TARGETS,
    }
    result["meets_targets"] = bool(result["fps"] >= TARGETS["fps"]
                                   and result["cpu_ms"] <= TARGETS["cpu_ms"]
                                   and result["draw_calls"] <= TARGETS["draw_calls"])
    if args.json:
        print(json.dumps(result))
    else:
        for k, v in result.items():
            print(f"{k:16} {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
