"""The game's own checks on a physics setting: does the net the game plays take the ball?

The work-precision front (game.bench.accuracy) ranks settings by how close one shot comes to a
converged reference. A preset must also pass what a player sees, on the net a match really
builds (the match scene's world, its net relaxed as game.match.session.make_world relaxes it):
a 30 m/s shot into the middle bulges the net at least half a metre and ends at least half a
metre behind the line (issue 15, tests/physics/test_contact.py), every shot of PLAY_SHOTS ends
behind the line between the posts (the net took it and kept it), and no net node sinks 2 cm or
more into the ball. The accuracy report runs these for the presets and the cheaper settings
around the default, so a preset is picked from the front among the settings that pass.
"""

from __future__ import annotations

import numpy as np

from game.physics import FRAME_DT, Shot
from game.physics.constants import GOAL_HALF_WIDTH
from game.physics.presets import DEFAULT_PRESET, PRESETS, PhysicsPreset
from game.physics.scene_world import compose_world
from game.physics.world import MatchWorld
from game.scene_files import default_scenes

SECONDS = 2.5  # after the kick: where the ball is then is "where the net left it"
MIDDLE = Shot(30.0, 0.0, 1.2)  # the 30 m/s shot into the middle of the back net
PLAY_SHOTS = (MIDDLE, Shot(30.0, 2.5, 1.0), Shot(30.0, -1.5, 0.5), Shot(23.0, 0.0, 1.0),
              Shot(45.0, 3.2, 2.1))  # the last: the deepest penetration measured (top corner)
MIN_BULGE = 0.5  # m, the middle shot's largest net displacement from rest
MIN_DEPTH = 0.5  # m behind the line, the middle shot, after SECONDS
MAX_PENETRATION = 0.02  # m


def match_world(preset: PhysicsPreset) -> MatchWorld:
    """The world a match plays, at `preset`, without the keeper (a shot at the middle would
    hit him) and without wind (a net only hung still creeps; that creep would count as bulge)."""
    effects = default_scenes().get("match").with_changes(keeper=False)
    return compose_world(effects, preset=preset, wind=(0.0, 0.0, 0.0))


def check_shot(preset: PhysicsPreset, shot: Shot, seconds: float = SECONDS) -> dict:
    """One shot on the match's net: the referee's call, the net's largest displacement from
    rest (m), where the ball is after `seconds` (x, z: negative z is behind the line) and the
    deepest a net node sank into the ball (m)."""
    world = match_world(preset)
    world.kick(shot)
    bulge = 0.0
    for _ in range(int(round(seconds / FRAME_DT))):
        world.step()
        moved = world.net.positions - world.net.rest_positions
        bulge = max(bulge, float(np.sqrt((moved * moved).sum(axis=1)).max()))
    x, _, z = world.ball_position
    return {"shot": [shot.speed, shot.aim_x, shot.aim_y],
            "outcome": world.outcome.kind if world.outcome else "none", "bulge_m": bulge,
            "ball_x_m": float(x), "ball_z_m": float(z),
            "penetration_m": float(world.max_penetration)}


def kept(check: dict) -> bool:
    """The ball is in the goal after SECONDS: a goal, behind the line, between the posts."""
    return (check["outcome"] == "goal" and check["ball_z_m"] < 0.0
            and abs(check["ball_x_m"]) < GOAL_HALF_WIDTH)


def verdict(checks: list[dict]) -> dict[str, bool]:
    """Each check passed or not; `checks[0]` is the middle shot."""
    middle = checks[0]
    return {"bulge": middle["bulge_m"] >= MIN_BULGE, "deep": middle["ball_z_m"] <= -MIN_DEPTH,
            "kept": all(kept(c) for c in checks),
            "held": all(c["penetration_m"] < MAX_PENETRATION for c in checks)}


def run_checks(preset: PhysicsPreset, shots: tuple[Shot, ...] = PLAY_SHOTS) -> dict:
    if shots[0] != MIDDLE:
        raise ValueError("the first shot is the middle shot the bulge and depth checks read")
    checks = [check_shot(preset, s) for s in shots]
    v = verdict(checks)
    return {"substeps": preset.substeps, "iterations": preset.iterations,
            "solver": preset.solver, "checks": checks, "verdict": v, "passes": all(v.values())}


def table(rows: dict[str, dict]) -> list[str]:
    """Markdown rows: one per setting, the middle shot's numbers, every shot's end point."""
    lines = ["| setting | substeps x rounds | middle: bulge (m) | middle: ball z (m) | "
             "ball z after 2.5 s, each shot (m) | worst penetration (m) | passes | fails |",
             "|---|---|---|---|---|---|---|---|"]
    for label, r in rows.items():
        c = r["checks"]
        fails = ", ".join(k for k, ok in r["verdict"].items() if not ok) or "-"
        ends = " / ".join(f"{s['ball_z_m']:.2f}" for s in c)
        worst = max(s["penetration_m"] for s in c)
        lines.append(f"| {label} | {r['substeps']} x {r['iterations']} | "
                     f"{c[0]['bulge_m']:.3f} | {c[0]['ball_z_m']:.3f} | {ends} | {worst:.4f} | "
                     f"{'yes' if r['passes'] else 'no'} | {fails} |")
    return lines


ROUNDS = (2, 3, 4, 6, 8, 16)  # the default's substeps with other rounds (low is 1, medium 4)


def settings() -> dict[str, PhysicsPreset]:
    """What the report checks: the shipped presets, and the default with fewer and more rounds
    (the cheaper settings the front offers beside it)."""
    out = {f"preset {name}": preset for name, preset in PRESETS.items()}
    base = PRESETS[DEFAULT_PRESET]
    for n in ROUNDS:
        if n != base.iterations:
            out[f"{DEFAULT_PRESET}, {n} rounds"] = base.with_changes(iterations=n)
    return out


def fewest_rounds_passing(rows: dict[str, dict]) -> int | None:
    """The fewest rounds, at the default's substeps and solver, of a checked setting that
    passes every check (None: none does)."""
    base = PRESETS[DEFAULT_PRESET]
    passing = [r["iterations"] for r in rows.values() if r["passes"]
               and r["substeps"] == base.substeps and r["solver"] == base.solver]
    return min(passing) if passing else None
