"""`python -m game.bench render [--json] [--window]`: the match scene at 1280x720.

Without --window, on the offscreen Mesa route (below). With --window, in a real window on this
display, frames made as the game's window loop makes them (events, a step, the draw, the swap,
the frame cap), each part timed: events_ms, sim_ms / cpu_ms, submit_ms, wait_ms (llvmpipe
rasterising, fenced before the swap), present_ms (the swap), cap_ms, and frame_ms_p50 / p95 /
p99 frame to frame; targets: 60 fps and p95 at most 20 ms. restored_fraction is the share of
the screen a frame copied back from the still camera's picture (1.0: all of it) and
back_buffer_kept whether the window keeps its back buffer across a swap, which lets a frame
put back only what the last one drew over (game.render.regions; --full-copy: never).
--compare alternates blocks of --block frames drawn that way and with the whole picture
copied, and reports both under "compare" with their fps_ratio: one run, the same load. No
display: it says how to run it under Xvfb and exits with 2. Offscreen:

Each frame: one simulation step, the Frame updated from it, `GLRenderer.draw`, a buffer swap.
Reports
- fps: frames per wall-clock second, every frame drawn to the end: after each swap the frame
  is fenced and the one before it waited for (game.render.window.FrameFence), since a swap on
  the offscreen route presents nothing and would let llvmpipe run frames together; llvmpipe
  rasterises on its own threads, so one frame's CPU work overlaps the last one's pixels;
- cpu_ms: this process's main-thread CPU time per frame before the swap, which is simulation +
  Python + GL submission (Mesa's vertex work runs on the submitting thread), split into sim_ms
  and render_cpu_ms; render_wall_ms is the draw call's wall time (it includes waits on llvmpipe);
- cpu_ms_median and cpu_ms_p95 of the same per-frame numbers (a mean can hide slow frames);
- draw_calls per frame (and for a frame drawn as a moving camera draws it, stadium live);
- skinned_vertices and bones: the skinned bodies' vertices and bone matrices in a frame (the
  keeper and the kicker, one draw: game.render.skinning), dressed as a match dresses them:
  Titan in goal and Frost kicking, from their YAML looks and shipped .glb models, the keeper
  posed by physics and his clips, the kicker by his (run-up, strike, follow-through, looped);
- cpu_ms_moving_camera and fps_moving_camera: a further --moving-frames frames drawn as a
  moving camera draws them (stadium, crowd, sky and lamps live), as in a replay.
A still camera (the match's, behind the kicker) reuses a picture of the stadium, crowd and sky
drawn once (see game.render.gl); --no-cache draws them every frame instead.
The simulation is the match scene's world as a match makes it (game.match.session.make_world:
net, flags, keeper, ball, sleeping, no diagnostics; a shot every ~2 s in a 3 m/s crosswind),
or with --no-physics the sample frame's flags waved by a formula.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import statistics
import sys
import time

from game.cli_args import MAX_SIZE, count, sized
from game.settings import PRESETS
from game.timestep import FRAME_DT

TARGETS = {"fps": 60.0, "cpu_ms": 4.0, "draw_calls": 50}
WINDOW_TARGETS = {"fps": 60.0, "frame_ms_p95": 20.0}  # issue 19: what the player gets
SHOTS = ((28.0, 2.4, 1.6), (24.0, -2.8, 0.6), (30.0, 0.8, 2.1), (26.0, -1.5, 1.9))


def _sample_simulation(frame):
    from game.testing import samples

    clock = {"t": 0.0}
    flags = [c for c in frame.cloths if c.name.startswith("flag")]

    def step() -> None:
        clock["t"] += FRAME_DT
        for cloth, fresh in zip(flags, samples.waving_flags(clock["t"]), strict=True):
            cloth.positions[:] = fresh.positions  # in place, as physics arrays are
        frame.time = clock["t"]

    return step, "sample flags (--no-physics)"


KEEPER, KICKER = "titan", "frost"  # the shipped characters the bench's bodies are


def _physics_simulation(frame, preset: str):
    from dataclasses import replace

    from game.content import load_content
    from game.frame import BodyView, ClothView
    from game.match.kick import KickSetup
    from game.match.session import make_world
    from game.physics import Shot
    from game.states.backdrop import watch
    from game.states.pitch import body_look

    # the bodies as a match draws them (game.states.pitch.side_look): the shipped characters'
    # looks, their glTF models (data/models/*.glb) included, the keeper with his own numbers
    characters = load_content().characters
    keeper_char, kicker_char = characters[KEEPER], characters[KICKER]
    # the world a match kick gets, from the match's own factory (game.match.session.make_world:
    # the match scene's parts, sleeping and culling, no diagnostics), here with a 3 m/s
    # crosswind so the cloths stay busy
    world = make_world(KickSetup(index=0, kicker=0, seed=0,
                                 keeper=keeper_char.keeper_numbers(), wind=(3.0, 0.0, 0.6),
                                 preset=preset))
    watch(world, frame.camera)  # culling sees what this camera sees, as in a match
    cloths = [ClothView(name="net", positions=world.net.positions,
                        triangles=world.net.triangles)]
    for i, flag in enumerate(world.flags):
        cloths.append(ClothView(name=flag.name, positions=flag.positions,
                                triangles=flag.triangles, uvs=flag.uvs,
                                texture=f"textures/flag_{('titan', 'frost')[i % 2]}.png"))
    frame.cloths = cloths
    keeper = frame.keepers[0]
    frame.keepers = [BodyView(capsules=world.keeper_capsules, names=world.keeper_part_names,
                              primary=keeper.primary, secondary=keeper.secondary,
                              look=body_look(keeper_char, keeper.primary, keeper.secondary))]
    kicker = replace(frame.kicker, look=body_look(kicker_char, frame.kicker.primary,
                                                  frame.kicker.primary))
    state = {"n": 0, "shot": 0}

    def new_kick() -> None:
        world.reset()
        speed, x, y = SHOTS[state["shot"] % len(SHOTS)]
        state["shot"] += 1
        world.keeper_dive(("left", "right", "up", "none")[state["shot"] % 4])
        world.kick(Shot(speed, x, y, spin=(0.0, 0.0, 0.0)))
        state["n"] = 0

    new_kick()

    def step() -> None:
        world.step()
        state["n"] += 1
        if world.settled or state["n"] > 120:
            new_kick()
        frame.ball.position = world.ball_position
        frame.ball.orientation = world.ball_orientation
        frame.keepers[0].capsules = world.keeper_capsules
        frame.keepers[0].state = world.keeper_state
        # the kicker runs up, strikes and follows through again and again (his clips)
        frame.kicker = replace(kicker, run_up=(state["n"] * FRAME_DT / 1.2) % 1.4)
        frame.time += FRAME_DT

    return step, f"match scene world, game.physics ({preset})"


NO_DISPLAY = ("--window needs a display (DISPLAY or WAYLAND_DISPLAY is unset). Under a virtual X "
              "server:\n  xvfb-run -a -s \"-screen 0 1280x720x24\" python -m game.bench render "
              "--window")


def _window_bench(args, renderer, frame, step, simulation: str) -> dict:
    """Frames as the game's window loop makes them (game.app._run_window): events, a step,
    the draw, the swap, the frame cap; each part timed, the rasteriser's share fenced out.

    With --compare, blocks of --block frames alternate between the game's way (a still camera
    puts back only what the last frame drew over, where the window keeps its back buffer) and
    the old one (the whole picture copied each frame), and both are reported side by side."""
    import pygame

    from game.render.regions import area
    from game.render.window import back_buffer_kept, wait_until_drawn
    from game.settings import defaults

    cap_fps = defaults()["window.frame_cap"] if args.frame_cap is None else args.frame_cap
    kept = back_buffer_kept() and not args.full_copy
    clock = pygame.time.Clock()
    quit_asked = False
    w, h = args.size

    def one(record: dict | None) -> None:
        nonlocal quit_asked
        t0 = time.perf_counter()
        for event in pygame.event.get():
            quit_asked = quit_asked or event.type == pygame.QUIT
        t1 = time.perf_counter()
        c1 = time.thread_time()
        step()
        c2 = time.thread_time()
        t2 = time.perf_counter()
        renderer.draw(frame)
        c3 = time.thread_time()
        t3 = time.perf_counter()
        # what the swap would wait for: every pixel of this frame rasterised
        wait_until_drawn()
        t4 = time.perf_counter()
        pygame.display.flip()
        t5 = time.perf_counter()
        if cap_fps:
            clock.tick(cap_fps)
        t6 = time.perf_counter()
        if record is not None:
            parts = record["parts"]
            for key, value in (("events", t1 - t0), ("sim", c2 - c1), ("cpu", c3 - c1),
                               ("submit", t3 - t2), ("wait", t4 - t3), ("present", t5 - t4),
                               ("cap", t6 - t5)):
                parts[key].append(value * 1000.0)
            record["frame"].append((t6 - record["last"]) * 1000.0)
            record["last"] = t6
            record["calls"].append(renderer.stats.draw_calls)
            restored = renderer.restored
            record["restored"].append(1.0 if restored is None else area(restored) / (w * h))

    def fresh() -> dict:
        return {"parts": {k: [] for k in ("events", "sim", "cpu", "submit", "wait", "present",
                                          "cap")},
                "frame": [], "calls": [], "restored": [], "last": 0.0}

    for _ in range(30):  # warm up: first-sight buffers, text textures, numba caches
        one(None)
    modes = {"partial": kept, "full_copy": False} if args.compare else {"game": kept}
    records = {name: fresh() for name in modes}
    block = args.block if args.compare else args.frames
    done = 0
    while done < args.frames and not quit_asked:
        for name, mode in modes.items():
            renderer.kept_back_buffer = mode
            record = records[name]
            one(None)  # the first frame of a block puts back the whole picture: not counted
            record["last"] = time.perf_counter()
            for _ in range(min(block, args.frames - done)):
                one(record)
        done += block
    renderer.kept_back_buffer = kept
    results = {name: _window_result(rec, args, simulation, cap_fps, renderer)
               for name, rec in records.items()}
    if not args.compare:
        return results["game"]
    result = dict(results["partial"])
    result["compare"] = {name: {k: r[k] for k in COMPARED} for name, r in results.items()}
    result["compare"]["fps_ratio"] = round(results["partial"]["fps"]
                                           / max(results["full_copy"]["fps"], 1e-9), 3)
    return result


COMPARED = ("fps", "frame_ms_p50", "frame_ms_p95", "frame_ms_p99", "cpu_ms", "submit_ms",
            "wait_ms", "present_ms", "restored_fraction", "draw_calls", "frames")


def _window_result(record: dict, args, simulation: str, cap_fps: int, renderer) -> dict:
    parts, frame_ms = record["parts"], record["frame"]
    mean = statistics.mean
    n = len(frame_ms)
    w, h = args.size
    result = {
        "scene": "match", "size": f"{w}x{h}", "frames": n, "simulation": simulation,
        "fps": round(n / (sum(frame_ms) / 1000.0), 1),
        "cpu_ms": round(mean(parts["cpu"]), 3),
        "cpu_ms_median": round(statistics.median(parts["cpu"]), 3),
        "cpu_ms_p95": round(_percentile(parts["cpu"], 0.95), 3),
        "cpu_ms_moving_camera": None, "fps_moving_camera": None,
        "sim_ms": round(mean(parts["sim"]), 3),
        "render_cpu_ms": round(mean(parts["cpu"]) - mean(parts["sim"]), 3),
        "render_wall_ms": round(mean(parts["submit"]), 3),
        "events_ms": round(mean(parts["events"]), 3),
        "submit_ms": round(mean(parts["submit"]), 3),
        "wait_ms": round(mean(parts["wait"]), 3),
        "present_ms": round(mean(parts["present"]), 3),
        "cap_ms": round(mean(parts["cap"]), 3),
        "frame_ms": round(mean(frame_ms), 3),
        "frame_ms_p50": round(_percentile(frame_ms, 0.5), 3),
        "frame_ms_p95": round(_percentile(frame_ms, 0.95), 3),
        "frame_ms_p99": round(_percentile(frame_ms, 0.99), 3),
        "draw_calls": max(record["calls"]),
        "draw_calls_moving_camera": None,
        "stadium_cached": not args.no_cache,
        # the share of the screen put back from the still camera's picture a frame (1.0: all
        # of it, the old way, or a back buffer the window does not keep)
        "restored_fraction": round(mean(record["restored"]), 3),
        "back_buffer_kept": renderer.kept_back_buffer,
        "spectators": renderer.spectators,
        "spectators_in_view": None, "crowd_draws_moving_camera": None,
        "route": f"window ({os.environ.get('SDL_VIDEODRIVER', '')}, "
                 f"{os.environ.get('PYOPENGL_PLATFORM') or 'glx'})",
        "frame_cap": cap_fps,
        "lp_num_threads": os.environ.get("LP_NUM_THREADS"),
        "load_average": _load_average(),
        "targets": WINDOW_TARGETS,
    }
    result["meets_targets"] = bool(result["fps"] >= WINDOW_TARGETS["fps"]
                                   and result["frame_ms_p95"] <= WINDOW_TARGETS["frame_ms_p95"])
    return result


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[int(q * (len(ordered) - 1))] if ordered else 0.0


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m game.bench render", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--frames", type=count(1, 100_000), default=300)
    p.add_argument("--moving-frames", type=count(0, 100_000), default=120,
                   help="frames drawn as a moving camera draws them (0: skip)")
    p.add_argument("--size", type=sized((16, 16), MAX_SIZE), default=(1280, 720),
                   metavar="WxH")
    p.add_argument("--preset", choices=PRESETS, default="medium",
                   help="physics preset (default medium)")
    p.add_argument("--no-physics", action="store_true", help="render only: sample flags")
    p.add_argument("--no-cache", action="store_true",
                   help="draw the stadium live every frame (as a moving camera does)")
    p.add_argument("--window", action="store_true",
                   help="a real window on this display, paced as the game paces it")
    p.add_argument("--frame-cap", type=count(0, 1000), default=None, metavar="FPS",
                   help="with --window: the most frames a second (default: the game's "
                   "window.frame_cap setting; 0: none)")
    p.add_argument("--compare", action="store_true",
                   help="with --window: alternate blocks of frames drawn the game's way and "
                   "with the whole still picture copied each frame (the old way); both "
                   "reported under 'compare'")
    p.add_argument("--block", type=count(1, 100_000), default=50,
                   help="with --compare: frames a block (default 50)")
    p.add_argument("--full-copy", action="store_true",
                   help="with --window: copy the whole still picture each frame, as before")
    args = p.parse_args(argv)
    w, h = args.size

    from game import display_env

    route = "window" if args.window else "offscreen"
    if args.window and not display_env.has_display():
        print(NO_DISPLAY, file=sys.stderr)
        return 2
    display_env.choose(route)
    display_env.quiet_audio_if_headless(route)
    import pygame

    from game.render.gl import GLRenderer
    from game.render.window import FrameFence, open_window
    from game.testing import samples

    pygame.init()
    open_window(w, h, vsync=False, resizable=False)
    renderer = GLRenderer(w, h)
    renderer.static_cache = not args.no_cache
    frame = samples.sample_frame("match", 0.0)
    if args.no_physics:
        step, simulation = _sample_simulation(frame)
    else:
        step, simulation = _physics_simulation(frame, args.preset)
    if args.window:
        result = _window_bench(args, renderer, frame, step, simulation)
        pygame.quit()
        return _print(result, args.json)
    fence = FrameFence(in_flight=1)
    for _ in range(30):  # warm up: first-sight buffers, text textures, numba caches
        step()
        renderer.draw(frame)
        pygame.display.flip()
        fence.presented()
    fence.drain()
    def run(frames: int) -> tuple[list[float], list[float], list[float], list[int]]:
        """Per frame: simulation CPU ms, CPU ms up to the swap, draw wall ms, draw calls."""
        sim, cpu, wall_draw, calls = [], [], [], []
        for _ in range(frames):
            c0 = time.thread_time()
            step()
            c1 = time.thread_time()
            d0 = time.perf_counter()
            renderer.draw(frame)
            wall_draw.append((time.perf_counter() - d0) * 1000.0)
            c2 = time.thread_time()
            sim.append((c1 - c0) * 1000.0)
            cpu.append((c2 - c0) * 1000.0)
            calls.append(renderer.stats.draw_calls)
            p0 = time.perf_counter()
            pygame.display.flip()
            fence.presented()
            present.append((time.perf_counter() - p0) * 1000.0)
            ends.append(time.perf_counter())
        fence.drain()
        return sim, cpu, wall_draw, calls

    present: list[float] = []
    ends: list[float] = []
    t0 = time.perf_counter()
    sim, cpu, wall_draw, calls = run(args.frames)
    wall = time.perf_counter() - t0
    frame_ms = [(b - a) * 1000.0 for a, b in zip([t0] + ends[:-1], ends, strict=True)]
    present = present[:args.frames]
    renderer.static_cache = False  # as a moving camera draws: everything live
    renderer.draw(frame)
    live = copy.copy(renderer.stats)  # draw updates stats in place
    t1 = time.perf_counter()
    moving_cpu = run(args.moving_frames)[1]
    moving_wall = time.perf_counter() - t1
    pygame.quit()
    mean = statistics.mean
    sim, wall_draw, calls = sim[:args.frames], wall_draw[:args.frames], calls[:args.frames]
    result = {
        "scene": "match", "size": f"{w}x{h}", "frames": args.frames, "simulation": simulation,
        "fps": round(args.frames / wall, 1),
        "cpu_ms": round(mean(cpu), 3),
        "cpu_ms_median": round(statistics.median(cpu), 3),
        "cpu_ms_p95": round(_percentile(cpu, 0.95), 3),
        "cpu_ms_moving_camera": round(mean(moving_cpu), 3) if moving_cpu else None,
        "fps_moving_camera": round(len(moving_cpu) / moving_wall, 1) if moving_cpu else None,
        "sim_ms": round(mean(sim), 3),
        "render_cpu_ms": round(mean(cpu) - mean(sim), 3),
        "render_wall_ms": round(mean(wall_draw), 3),
        "present_ms": round(mean(present), 3),
        "frame_ms_p50": round(_percentile(frame_ms, 0.5), 3),
        "frame_ms_p95": round(_percentile(frame_ms, 0.95), 3),
        "frame_ms_p99": round(_percentile(frame_ms, 0.99), 3),
        "draw_calls": max(calls),
        "draw_calls_moving_camera": live.draw_calls,
        "stadium_cached": not args.no_cache,
        "spectators": renderer.spectators,
        "spectators_in_view": live.instances.get("crowd", 0) * 8,
        "crowd_draws_moving_camera": live.by_pass.get("crowd", 0),
        "route": "offscreen EGL (a swap presents nothing; frames fenced)",
        "load_average": _load_average(),
        # the keeper and the kicker as skinned meshes (game.render.skinning), one draw
        "skinned_vertices": live.skinned_vertices,
        "bones": live.bones,
        "targets": TARGETS,
    }
    result["meets_targets"] = bool(result["fps"] >= TARGETS["fps"]
                                   and result["cpu_ms"] <= TARGETS["cpu_ms"]
                                   and result["draw_calls"] <= TARGETS["draw_calls"])
    return _print(result, args.json)


def _print(result: dict, as_json: bool) -> int:
    if as_json:
        print(json.dumps(result))
    else:
        for k, v in result.items():
            print(f"{k:16} {v}")
    return 0


def _load_average() -> list[float] | None:
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return None


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
