"""`python -m game.sim shot --speed S --aim X Y [...] --json`: simulate one kick, print the result.

Exit codes: 0 done, 2 bad arguments (argparse prints the usage).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np

from game.cli_args import number
from game.physics import FRAME_DT, PRESETS, KeeperSpec, MatchWorld, PhysicsPreset, Shot
from game.physics.constants import BALL_RADIUS, GOAL_LINE_BACK
from game.physics.keeper import DIVES
from game.physics.scene_world import compose_world
from game.physics.world import energy_report
from game.scene_files import default_scenes

MAX_AIM = 20.0  # m: well past the posts and the bar, still a shot at the goal
MAX_SPIN = 200.0  # rad/s: about 32 turns a second, far past any real kick's
MAX_WIND = 40.0  # m/s: a gale (scenes and replays allow the same)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m game.sim",
                                description="Simulate kicks headless with the game's physics.")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("shot", help="one kick from the penalty mark")
    s.add_argument("--speed", type=float, required=True, metavar="S", help="m/s, 1 to 60")
    s.add_argument("--aim", type=number(-MAX_AIM, MAX_AIM, "m"), nargs=2, required=True,
                   metavar=("X", "Y"), help="point on the goal plane: metres from the centre "
                   f"(posts at +-3.66), height; each within +-{MAX_AIM:g} m")
    s.add_argument("--spin", type=number(-MAX_SPIN, MAX_SPIN, "rad/s"), nargs=3,
                   default=(0.0, 0.0, 0.0), metavar=("WX", "WY", "WZ"),
                   help=f"rad/s, each within +-{MAX_SPIN:g} (+WY curls the ball toward -x)")
    s.add_argument("--wind", type=number(-MAX_WIND, MAX_WIND, "m/s"), nargs=3,
                   default=(0.0, 0.0, 0.0), metavar=("UX", "UY", "UZ"),
                   help=f"m/s, each within +-{MAX_WIND:g}")
    s.add_argument("--gust", type=float, default=0.0, help="gust share 0..1")
    s.add_argument("--dive", choices=DIVES, default="none",
                   help="the keeper's dive, chosen at the kick (left = -x)")
    s.add_argument("--preset", choices=tuple(PRESETS), default="medium")
    s.add_argument("--seconds", type=float, default=None, metavar="T",
                   help="simulate exactly T seconds (default: until the kick is settled)")
    s.add_argument("--json", action="store_true", help="print one JSON object")
    return p


def check(p: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Reject values that parse but make no sense (exit 2 with the usage, like argparse)."""
    numbers = [args.speed, *args.aim, *args.spin, *args.wind, args.gust]
    if args.seconds is not None:
        numbers.append(args.seconds)
    if not all(math.isfinite(v) for v in numbers):
        p.error("every number must be finite")
    if not 1.0 <= args.speed <= 60.0:
        p.error(f"--speed {args.speed}: must be from 1 to 60 m/s")
    if args.seconds is not None and not 0 < args.seconds <= 60:
        p.error(f"--seconds {args.seconds}: must be more than 0 and at most 60")
    if not 0.0 <= args.gust <= 1.0:
        p.error(f"--gust {args.gust}: must be from 0 to 1")


def went_through_net(world: MatchWorld) -> bool:
    """The ball is behind the goal line and outside everything the net encloses.

    The net is closed except for the mouth, so a ball that entered the goal and is now behind
    the line but outside the net's bounds went through it. (A ball that bounces back out of the
    mouth is in front of the line and does not count.)
    """
    net = world.net
    crossing = world.crossing
    if net is None or crossing is None or not world.entered_goal:
        return False
    pos = world.ball_position
    if pos[2] > GOAL_LINE_BACK:
        return False
    lo = net.positions.min(axis=0)
    hi = net.positions.max(axis=0)
    return bool((pos < lo - BALL_RADIUS).any() or (pos > hi + BALL_RADIUS).any())


def simulate(args: argparse.Namespace) -> dict:
    """The command's kick, from its parsed arguments."""
    return run_shot(Shot(args.speed, args.aim[0], args.aim[1], spin=tuple(args.spin)),
                    dive=args.dive, wind=tuple(args.wind), gust=args.gust,
                    preset=args.preset, seconds=args.seconds)


def run_shot(shot: Shot, dive: str = "none", wind: tuple[float, float, float] = (0.0, 0.0, 0.0),
             gust: float = 0.0, preset: str | PhysicsPreset = "medium",
             seconds: float | None = None) -> dict:
    """Simulate one kick at any preset (or preset variant) and report it: the cheap way to run
    a scenario at a given setting (tools, checks, accuracy sweeps).

    The world is the match's (the match scene, game.physics.scene_world.compose_world): its
    cloths start relaxed, as in a match, so `net_bulge` is the bulge of the net the game plays
    (issue 15; a net only hung still creeps, and that creep was counted as bulge)."""
    world = compose_world(default_scenes().get("match"), preset=preset, keeper=KeeperSpec(),
                          wind=wind)
    world.set_wind(wind, gust)
    world.kick(shot)
    world.keeper_dive(dive)
    limit = seconds if seconds is not None else (
        world.preset.kick_timeout + world.preset.settle_after)
    frames = 0
    substeps = []
    events = []
    escaped = False
    spent = 0.0
    bulge = 0.0  # largest net node displacement from rest (m)
    depth = 0.0  # deepest ball centre behind the goal plane z = 0 (m)
    ledgers = []  # each frame's energy ledger (None where it was not kept)
    while frames * FRAME_DT < limit - 1e-9:
        t0 = time.perf_counter()
        world.step()
        spent += time.perf_counter() - t0
        frames += 1
        substeps.append(world.last_substeps)
        events += [e._asdict() for e in world.events]
        escaped = escaped or went_through_net(world)
        ledgers.append(world.last_ledger)
        if world.net is not None:
            moved = world.net.positions - world.net.rest_positions
            bulge = max(bulge, float(np.sqrt((moved * moved).sum(axis=1)).max()))
        if world.entered_goal:
            depth = max(depth, -float(world.ball_position[2]))
        if seconds is None and world.settled:
            break
    outcome = world.outcome
    pos = world.ball_position
    crossing = world.crossing
    return {
        "outcome": outcome.kind if outcome else None,
        "outcome_time": outcome.time if outcome else None,
        "outcome_detail": outcome.detail if outcome else None,
        "finite": world.nonfinite_frames == 0 and bool(np.isfinite(pos).all()),
        "ball_escaped": escaped,
        "max_strain_structural": world.max_strain_structural,
        "max_strain_shear": world.max_strain_shear,
        "max_strain_flags": world.max_strain_flags,
        "max_penetration": world.max_penetration,
        "net_bulge": bulge,
        "ball_depth": depth,
        "energy": energy_report(ledgers),
        "ball_final_position": [float(v) for v in pos],
        "crossing": list(crossing) if crossing else None,
        "frames": frames,
        "substeps_per_frame": float(np.mean(substeps)) if substeps else 0.0,
        "substeps_max": int(max(substeps)) if substeps else 0,
        "sim_ms_per_frame": 1000.0 * spent / max(frames, 1),
        "cloth_resets": sum(c.resets for c in world.cloths),
        "keeper_state": world.keeper_state,
        "events": events,
        "warnings": world.warnings,
        "preset": world.preset.name,
    }


def main(argv: list[str]) -> int:
    p = parser()
    args = p.parse_args(argv)
    check(p, args)
    result = simulate(args)
    if args.json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            if key != "events":
                print(f"{key}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
