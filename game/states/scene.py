"""The pitch as a Frame: ball, keeper capsules, kicker, net and flags, straight from the world.

Cloth positions are handed over as the world's own arrays (views, not copies). Nothing here
depends on the kicker's aim before the strike: the kicker's run-up path is the same for every shot.
"""

from __future__ import annotations

import math

import numpy as np

from game.frame import BallView, BodyView, Camera, ClothView, Frame, KickerView
from game.match.kick import Kick
from game.match.session import Side

BEHIND_KICKER = Camera(eye=(0.0, 1.9, 17.5), target=(0.0, 1.1, 0.0), fov_y_deg=40.0)
BEHIND_GOAL = Camera(eye=(2.6, 2.3, -5.0), target=(0.0, 0.9, 6.0), fov_y_deg=55.0)
RUNUP_START = np.array([-1.7, 0.0, 13.8])
RUNUP_END = np.array([-0.35, 0.0, 11.3])
RUNUP_FACING = math.atan2(RUNUP_END[0] - RUNUP_START[0], RUNUP_START[2] - RUNUP_END[2])


def kicker_view(kick: Kick, side: Side) -> KickerView:
    t = kick.runup
    pos = RUNUP_START + (RUNUP_END - RUNUP_START) * t
    return KickerView(position=tuple(float(v) for v in pos), facing=RUNUP_FACING, run_up=t,
                      primary=side.primary)


def cloth_views(world) -> list[ClothView]:
    views = []
    if getattr(world, "net", None) is not None:  # a preset may leave the net out
        views.append(ClothView("net", world.net.positions, world.net.triangles))
    flags = getattr(world, "flags", None) or ()
    if not isinstance(flags, list | tuple):
        flags = (flags,)
    for name, flag in zip(("flag_left", "flag_right"), flags, strict=False):
        views.append(ClothView(name, flag.positions, flag.triangles,
                               uvs=getattr(flag, "uvs", None),
                               colour=(0.85, 0.15, 0.15) if name == "flag_left" else
                               (0.15, 0.3, 0.85)))
    return views


def pitch_frame(scene: str, kick: Kick, sides: tuple[Side, Side], camera: Camera) -> Frame:
    world = kick.world
    keeper_side = sides[kick.keeper]
    names = tuple(getattr(world, "keeper_part_names", ()))
    capsules = np.asarray(world.keeper_capsules)
    keeper = BodyView(capsules=capsules, names=names or tuple(f"part{i}" for i in range(
        len(capsules))), primary=keeper_side.primary, secondary=keeper_side.secondary,
        state=str(getattr(world, "keeper_state", "stand")), label=keeper_side.name)
    return Frame(
        scene=scene, camera=camera,
        ball=BallView(position=np.asarray(world.ball_position),
                      orientation=np.asarray(world.ball_orientation)),
        keepers=[keeper], kicker=kicker_view(kick, sides[kick.kicker]),
        cloths=cloth_views(world), wind=tuple(float(w) for w in kick.setup.wind),
        time=float(world.time))
