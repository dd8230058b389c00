"""What each scene's physics costs, and what sleeping saves in the match (numbers, never asserted).

`scene_costs()` returns one dict (`python -m game.bench physics` puts it under "scenes" and
prints `report_lines`): for every shipped scene (data/scenes/), milliseconds of physics per
60 Hz frame and node-substeps per frame once it has run for a second (cloths that can sleep are
asleep by then); and for the match with sleeping on and off, with the ball at rest, with the
ball in flight (a kick into the net, timed from the strike for 1.5 s), and at rest in a 3 m/s
crosswind (the net flutters there, so it never sleeps). Timings are the best of a few batches,
the median beside it: the machine is shared, so they are noisy.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from game.physics import Shot
from game.physics.scene_world import compose_world, scene_work
from game.scene_files import SCENE_NAMES, default_scenes
from game.settings import PRESETS

WARM_FRAMES = 60  # a second of play before timing: cloths at rest have fallen asleep
SHOT = Shot(30.0, 2.0, 1.6)  # into the side of the net, over the keeper's shoulder
FLIGHT_FRAMES = 90  # timed from the strike: flight, impact, the ball settling in the net
CROSSWIND = (3.0, 0.0, 0.0)  # the match's largest per-kick wind (game.match.session.MAX_WIND)


def _timed(world, frames: int) -> tuple[float, int]:
    """(ms per frame, node-substeps per frame) over `frames` steps."""
    work0 = scene_work(world)["total"]
    start = time.perf_counter()
    for _ in range(frames):
        world.step()
    ms = (time.perf_counter() - start) * 1e3 / frames
    return ms, (scene_work(world)["total"] - work0) // frames


def _best(samples: list[tuple[float, int]]) -> dict:
    times = [s[0] for s in samples]
    return {"ms_per_frame": round(min(times), 4),
            "ms_per_frame_median": round(statistics.median(times), 4),
            "node_substeps_per_frame": samples[0][1]}


def scene_cost(name: str, preset: str, frames: int, batches: int) -> dict:
    """One scene as shipped, after a second of warm-up."""
    effects = default_scenes().get(name)
    if not effects.has_physics:
        return {"ms_per_frame": 0.0, "ms_per_frame_median": 0.0, "node_substeps_per_frame": 0,
                "declares": "nothing: no world is built"}
    world = compose_world(effects, preset=preset)
    for _ in range(WARM_FRAMES):
        world.step()
    out = _best([_timed(world, frames) for _ in range(batches)])
    parts = [p for p, on in (("net", effects.net), ("ball", effects.ball),
                             ("keeper", effects.keeper)) if on]
    parts += [f"{effects.flags} flag{'s' * (effects.flags != 1)}"] if effects.flags else []
    out["declares"] = ", ".join(parts) + f"; wind {effects.wind.mode}"
    out["asleep"] = sorted(c for c, clock in world.schedule.clocks.items() if clock.asleep) \
        if world.schedule is not None else []
    return out


def match_case(sleeping: bool, preset: str, case: str, frames: int, batches: int) -> dict:
    """The match with sleeping on or off: "rest", "flight" (a kick) or "windy" (at rest)."""
    effects = default_scenes().get("match").with_changes(sleeping=sleeping)
    wind = CROSSWIND if case == "windy" else None
    samples = []
    world = compose_world(effects, preset=preset, wind=wind)
    for _ in range(batches):
        world.reset()
        for _ in range(WARM_FRAMES):
            world.step()
        if case == "flight":
            world.kick(SHOT)
            samples.append(_timed(world, FLIGHT_FRAMES))
        else:
            samples.append(_timed(world, frames))
    out = _best(samples)
    if case == "flight":
        out["outcome"] = world.outcome.kind if world.outcome is not None else None
    return out


def scene_costs(quick: bool = False, preset: str = "medium", frames: int | None = None,
                batches: int | None = None) -> dict:
    """Every scene's cost, and the match with sleeping on and off (one JSON-ready dict)."""
    frames = frames or (60 if quick else 180)
    batches = batches or (2 if quick else 5)
    result: dict = {"preset": preset, "timed_frames": frames, "batches": batches,
                    "note": "best of the batches (median beside it); the machine is shared",
                    "scenes": {}, "match_sleeping": {}}
    for name in SCENE_NAMES:
        result["scenes"][name] = scene_cost(name, preset, frames, batches)
    for case in ("rest", "flight", "windy"):
        on = match_case(True, preset, case, frames, batches)
        off = match_case(False, preset, case, frames, batches)
        result["match_sleeping"][case] = {
            "on": on, "off": off,
            "saving": round(1.0 - on["ms_per_frame"] / off["ms_per_frame"], 3)
            if off["ms_per_frame"] > 0 else 0.0}
    return result


CASE_WORDS = {"rest": "ball at rest (calm)", "flight": f"ball in flight ({SHOT.speed:g} m/s "
              f"into the net, {FLIGHT_FRAMES} frames from the strike)",
              "windy": f"ball at rest, {CROSSWIND[0]:g} m/s crosswind"}


def report_lines(result: dict) -> list[str]:
    """The scenes section of the physics benchmark's text report."""
    lines = [f"scenes ({result['preset']} preset, after {WARM_FRAMES} frames; "
             f"{result['note']}):"]
    for name, s in result["scenes"].items():
        asleep = f", asleep: {', '.join(s['asleep'])}" if s.get("asleep") else ""
        lines.append(f"  {name:<9} {s['ms_per_frame']:7.3f} ms/frame "
                     f"(median {s['ms_per_frame_median']:.3f}) "
                     f"{s['node_substeps_per_frame']:>7} node-substeps/frame  "
                     f"[{s['declares']}{asleep}]")
    lines.append("match, sleeping on vs off:")
    for case, c in result["match_sleeping"].items():
        lines.append(f"  {CASE_WORDS[case]}: on {c['on']['ms_per_frame']:.3f} ms "
                     f"({c['on']['node_substeps_per_frame']} node-substeps), off "
                     f"{c['off']['ms_per_frame']:.3f} ms "
                     f"({c['off']['node_substeps_per_frame']}): saves {c['saving'] * 100:.0f}%")
    return lines


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m game.bench scenes")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quick", action="store_true", help="fewer frames (a rough number, fast)")
    p.add_argument("--preset", choices=PRESETS, default="medium")
    args = p.parse_args(argv)
    result = scene_costs(args.quick, args.preset)
    print(json.dumps(result) if args.json else "\n".join(report_lines(result)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
