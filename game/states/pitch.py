"""The pitch as a Frame: ball, keeper capsules, kicker, net and flags, straight from the world.

Cloth positions are handed over as the world's own arrays (views, not copies). Nothing here
depends on the kicker's aim before the strike: the kicker's run-up path is the same for every shot.
"""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from game.frame import BallView, BodyLook, BodyView, Camera, ClothView, Frame, KickerView
from game.match.kick import Kick
from game.match.session import Side

if TYPE_CHECKING:
    from game.states.host import StateHost

# High enough that the kicker, between the camera and the goal, stands below the goal mouth in
# the picture (he hides about 1% of it at the strike; at 1.9 m it was 10%): see kicker_view.
BEHIND_KICKER = Camera(eye=(0.0, 2.6, 17.5), target=(0.0, 1.1, 0.0), fov_y_deg=40.0)
BEHIND_GOAL = Camera(eye=(2.6, 2.3, -5.0), target=(0.0, 0.9, 6.0), fov_y_deg=55.0)
RUNUP_START = np.array([-1.7, 0.0, 13.8])
RUNUP_END = np.array([-0.35, 0.0, 11.3])
RUNUP_FACING = math.atan2(RUNUP_END[0] - RUNUP_START[0], RUNUP_START[2] - RUNUP_END[2])
DATA_DIR = Path(__file__).resolve().parents[2] / "data"
DEFAULT_FLAG = "textures/flag_default.png"  # the flag flown for a keeper without his own
FLAG_NAMES = ("flag_left", "flag_right")
FLAG_COLOURS = ((0.85, 0.15, 0.15), (0.15, 0.3, 0.85))  # only if a texture cannot be read


def flag_texture(content, character_id: str | None) -> str:
    """The texture a character's flag carries: its YAML `flag` (a path under data/ when it lies
    there, else absolute, as a mod's does), or the default flag when it names none or a missing
    file."""
    characters = getattr(content, "characters", None) or {}
    character = characters.get(character_id) if character_id else None
    path = getattr(character, "flag", None)
    if path is None or "flag" in getattr(character, "missing_files", ()):
        return DEFAULT_FLAG
    return _texture_name(str(path))


@lru_cache(maxsize=64)
def _texture_name(path: str) -> str:
    """`path` under data/ as the renderer names it, else as given. Cached: every pitch frame
    asks for both flags, and resolve() walks the file system (about 30 us a flag)."""
    try:
        return Path(path).resolve().relative_to(DATA_DIR).as_posix()
    except ValueError:
        return path


def flag_textures(content, character_ids) -> tuple[str, str]:
    """Left flag for the first side's keeper, right flag for the second's (default flags when a
    screen has no keepers yet)."""
    ids = list(character_ids or ())[:2]
    ids += [None] * (2 - len(ids))
    return flag_texture(content, ids[0]), flag_texture(content, ids[1])


def body_look(character, primary, secondary) -> BodyLook:
    """How a character's body is drawn, from his YAML (`colours`, `look`): `primary` and
    `secondary` (a Side's or a Pick's shirt and gloves) dress a body without a character."""
    colours = dict(getattr(character, "colours", None) or {})
    look = dict(getattr(character, "look", None) or {})
    shirt = tuple(colours.get("shirt", primary))
    gloves = tuple(colours.get("gloves", secondary))
    default = BodyLook()
    return BodyLook(shirt=shirt, shorts=tuple(colours.get("shorts", secondary)),
                    socks=tuple(colours.get("socks", shirt)), gloves=gloves,
                    skin=tuple(colours.get("skin", default.skin)),
                    hair_colour=tuple(colours.get("hair", default.hair_colour)),
                    hair=look.get("hair", default.hair),
                    headgear=look.get("headgear", default.headgear),
                    bulk=float(look.get("bulk", default.bulk)),
                    model=getattr(character, "body_model", None))


def side_look(content, side: Side) -> BodyLook:
    """A side's keeper (or kicker) as his character looks, or in the side's colours."""
    characters = getattr(content, "characters", None) or {}
    return body_look(characters.get(side.character), side.primary, side.secondary)


FOLLOW_THROUGH = 0.45  # s after the strike the kicking leg swings on (run_up 1 -> 1.4)
WALK_AWAY = np.array([-0.98, 0.0, 0.2])  # then he jogs off toward a touchline ...
WALK_SPEED, WALK_DISTANCE = 3.0, 3.2  # m/s, m: ... out of the camera's line to the goal
CELEBRATE_AFTER = 1.6  # m walked before he throws his arms up (or hangs his head)


def kicker_view(kick: Kick, side: Side, look: BodyLook | None = None) -> KickerView:
    """The kicker's run-up, strike and follow-through, and then his jog out of the camera's line
    to the goal, celebrating or slumped once the kick is decided."""
    since = kick.since_strike
    mood = ""
    if kick.decided and kick.outcome is not None:
        mood = "celebrate" if kick.outcome.kind == "goal" else "slump"
    if since is None or since < FOLLOW_THROUGH:
        mood = ""  # the kick swings through first; he reacts as he turns away
        t = kick.runup if since is None else 1.0 + 0.4 * since / FOLLOW_THROUGH
        pos = RUNUP_START + (RUNUP_END - RUNUP_START) * min(t, 1.0)
        return KickerView(position=tuple(float(v) for v in pos), facing=RUNUP_FACING, run_up=t,
                          primary=side.primary, mood=mood, look=look)
    walked = min(WALK_DISTANCE, WALK_SPEED * (since - FOLLOW_THROUGH))
    mood_age = since - FOLLOW_THROUGH - CELEBRATE_AFTER / WALK_SPEED
    if walked < CELEBRATE_AFTER:
        mood, mood_age = "", 0.0  # arms up only once he is off the line to the goal
    # away from the side he shot at: the result camera closes in on that side of the goal
    way = WALK_AWAY.copy()  # toward -x for a shot to the right or the middle ...
    if kick.shot is not None and kick.shot.aim_x < 0.0:
        way[0] = -way[0]  # ... toward +x for one to the left
    pos = RUNUP_END + way * walked
    # the walk-away clip's strides while he moves (game.anim.kicker), standing once he is there
    arrived = walked >= WALK_DISTANCE
    stride = 0.0 if arrived else walked / 1.6
    facing = math.atan2(way[0], -way[2])
    return KickerView(position=tuple(float(v) for v in pos), facing=facing, run_up=stride,
                      primary=side.primary, mood=mood, look=look,
                      action="stand" if arrived else "walk_away", mood_age=max(mood_age, 0.0))


PUSH_IN = 0.9  # s the camera takes to close in on the decision
PUSH_EYE = np.array([0.0, 1.9, 8.5])  # where it closes in to, from the focus


def _smooth(t: float) -> float:
    t = min(max(t, 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


def result_focus(kick: Kick) -> np.ndarray:
    """What the result beat's camera closes in on: where the ball crossed the goal line (in the
    net for a goal), or the ball itself near the goal (a save, the post, a miss), kept inside a
    box around the goal so a ball flying off does not drag the camera away."""
    world = kick.world
    crossing = getattr(world, "crossing", None)
    if crossing is not None and kick.outcome is not None and kick.outcome.kind == "goal":
        point = np.array([float(crossing[0]), float(crossing[1]), -0.6])
    else:
        point = np.asarray(world.ball_position, dtype=np.float64).copy()
    point = np.clip(point, (-4.2, 0.4, -1.2), (4.2, 2.4, 2.0))
    return point + (GOAL_CENTRE - point) * 0.25  # a little of the goal around it


GOAL_CENTRE = np.array([0.0, 1.0, -0.5])


def result_camera(base: Camera, kick: Kick) -> Camera:
    """`base` until the kick is decided; then it closes in on the decision over PUSH_IN s."""
    if not kick.decided:
        return base
    f = _smooth(kick.result_age / PUSH_IN)
    if f <= 0.0:
        return base
    focus = result_focus(kick)
    eye = np.asarray(base.eye) + (focus * (0.5, 0.0, 0.0) + PUSH_EYE - np.asarray(base.eye)) * f
    target = np.asarray(base.target) + (focus - np.asarray(base.target)) * f
    return Camera(eye=tuple(float(v) for v in eye), target=tuple(float(v) for v in target),
                  up=base.up, fov_y_deg=base.fov_y_deg)


def cloth_views(world, textures: tuple[str, str] = (DEFAULT_FLAG, DEFAULT_FLAG)
                ) -> list[ClothView]:
    """The net and the flags as views of the world's arrays; flag i carries textures[i]."""
    views = []
    if getattr(world, "net", None) is not None:  # a preset may leave the net out
        views.append(ClothView("net", world.net.positions, world.net.triangles))
    flags = getattr(world, "flags", None) or ()
    if not isinstance(flags, list | tuple):
        flags = (flags,)
    for name, flag, texture, colour in zip(FLAG_NAMES, flags, textures, FLAG_COLOURS,
                                           strict=False):
        views.append(ClothView(name, flag.positions, flag.triangles,
                               uvs=getattr(flag, "uvs", None), texture=texture, colour=colour))
    return views


def pitch_frame(scene: str, kick: Kick, sides: tuple[Side, Side], camera: Camera,
                content=None) -> Frame:
    """The pitch this step. `content` (game.content's) gives each side's keeper his flag."""
    world = kick.world
    keeper_side = sides[kick.keeper]
    names = tuple(getattr(world, "keeper_part_names", ()))
    capsules = np.asarray(world.keeper_capsules)
    mood, mood_age = "", 0.0
    if kick.decided and kick.outcome is not None:  # the keeper's reaction (game.render.bodies)
        mood = "slump" if kick.outcome.kind == "goal" else "celebrate"
        mood_age = float(kick.result_age)
    keeper = BodyView(capsules=capsules, names=names or tuple(f"part{i}" for i in range(
        len(capsules))), primary=keeper_side.primary, secondary=keeper_side.secondary,
        state=str(getattr(world, "keeper_state", "stand")), label=keeper_side.name,
        look=side_look(content, keeper_side), mood=mood, mood_age=mood_age)
    return Frame(
        scene=scene, camera=camera,
        ball=BallView(position=np.asarray(world.ball_position),
                      orientation=np.asarray(world.ball_orientation)),
        keepers=[keeper],
        kicker=kicker_view(kick, sides[kick.kicker], side_look(content, sides[kick.kicker])),
        cloths=cloth_views(world, flag_textures(content, (s.character for s in sides))),
        wind=tuple(float(w) for w in kick.setup.wind),
        crowd=getattr(getattr(world, "scene", None), "crowd", "idle"),
        time=float(world.time))


def physics_debug(world) -> dict[str, float | int | str]:
    """The world's F3 numbers (game.physics' debug_stats: preset, solver, substeps, iterations,
    physics_ms, physics_ms_mean, max_strain), rounded for the overlay; {} for a stand-in world."""
    stats = getattr(world, "debug_stats", None)
    if stats is None:
        return {}
    out: dict[str, float | int | str] = {}
    for key, value in stats().items():
        out[key] = round(value, 3) if isinstance(value, float) else value
    return out


def debug_overlay(app: StateHost, world, /, **extra) -> dict[str, float | int | str] | None:
    """The F3 overlay of a pitch screen: the world's numbers, the screen's own `extra`, then the
    app's (frame rate, memory); None while F3 is off."""
    if not getattr(app, "debug", False):
        return None
    return {**physics_debug(world), **extra, **app.debug_numbers()}
