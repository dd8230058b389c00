"""People as capsules (no GL): keeper part colours, the kicker's run-up and kick, sample keepers.

A row is a, b (the capsule's ends), radius and colour: what casts the bodies' shadows, and what
the skinned meshes (game.render.skinning) are posed from. Keepers arrive already posed by
physics (game.frame.BodyView); the kicker is posed here from KickerView.run_up, because no
physics moves him.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from game.anim import kicker as kicker_clips
from game.anim import overlay, sample, smooth
from game.frame import BodyView, KickerView

SKIN = (0.86, 0.66, 0.52)
HAIR = (0.16, 0.1, 0.06)
BOOT = (0.08, 0.08, 0.08)
CAPSULE_FLOATS = 10  # ax ay az bx by bz radius r g b


def part_colour(name: str, primary, secondary) -> tuple[float, float, float]:
    """Which colour a keeper's part wears: shirt (primary), gloves and shorts (secondary)."""
    n = name.lower()
    if "head" in n or "neck" in n:
        return SKIN
    if any(k in n for k in ("hand", "glove", "fist", "palm")):
        return tuple(secondary)
    if any(k in n for k in ("shin", "lower_leg", "calf", "sock")):  # before "leg" below
        return tuple(0.8 * c for c in primary)
    if any(k in n for k in ("pelvis", "hip", "thigh", "leg", "shorts")):
        return tuple(secondary)
    if any(k in n for k in ("foot", "boot")):
        return BOOT
    return tuple(primary)


def body_rows(body: BodyView) -> np.ndarray:
    """(K, 10) capsule rows for a keeper as physics posed it, coloured part by part."""
    caps = np.asarray(body.capsules, dtype=np.float64).reshape(-1, 7)
    rows = np.empty((len(caps), CAPSULE_FLOATS), dtype=np.float32)
    rows[:, :7] = caps
    names = tuple(body.names) if len(body.names) == len(caps) else ("torso",) * len(caps)
    colours, heads = _dress(names, _rgb(body.primary), _rgb(body.secondary))
    rows[:, 7:] = colours
    if heads:  # hair on the back and top of the head (his front: +z turned by his facing)
        hair = rows[heads].copy()
        r = hair[:, 6:7]
        yaw = float(getattr(body, "facing", 0.0))
        hair[:, [1, 4]] += 0.22 * r
        hair[:, [0, 3]] -= 0.2 * r * math.sin(yaw)
        hair[:, [2, 5]] -= 0.2 * r * math.cos(yaw)
        hair[:, 6:7] = 0.97 * r
        hair[:, 7:] = HAIR
        rows = np.concatenate([rows, hair])
    return rows


def _rgb(colour) -> tuple[float, float, float]:
    return tuple(float(c) for c in colour)


@lru_cache(maxsize=64)
def _dress(names: tuple[str, ...], primary, secondary) -> tuple[np.ndarray, list[int]]:
    """Each part's colour and which rows are heads: the same for a body's whole life."""
    colours = np.array([part_colour(n, primary, secondary) for n in names], dtype=np.float32)
    colours.flags.writeable = False  # shared by every frame that asks
    return colours.reshape(-1, 3), [i for i, n in enumerate(names) if n.lower() == "head"]


Vec = tuple[float, float, float]


def _add(*terms: tuple[float, Vec]) -> Vec:
    """sum of weight * vector over the terms, in plain floats: the kicker's pose is a few
    hundred such sums a frame, and numpy's per-call cost on 3-vectors made it 0.3 ms."""
    x = y = z = 0.0
    for k, (vx, vy, vz) in terms:
        x += k * vx
        y += k * vy
        z += k * vz
    return (x, y, z)


def _unit(v: Vec) -> Vec:
    n = max(math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 1e-9)
    return (v[0] / n, v[1] / n, v[2] / n)


def _leg(hip: Vec, thigh: float, knee: float, fwd: Vec, up: Vec,
         lengths=(0.46, 0.46)) -> tuple[Vec, Vec, Vec]:
    """Knee and ankle of a leg swung `thigh` radians forward with the knee bent `knee` back."""
    k = _add((1.0, hip), (-lengths[0] * math.cos(thigh), up), (lengths[0] * math.sin(thigh), fwd))
    shin = thigh - knee
    a = _add((1.0, k), (-lengths[1] * math.cos(shin), up), (lengths[1] * math.sin(shin), fwd))
    toe = _unit(_add((math.cos(shin * 0.3), fwd), (-0.1, up)))
    return k, a, _add((1.0, a), (0.2, toe))


KICK_START = kicker_clips.KICK_START  # run_up at which the last stride becomes the kick


def kicker_pose(kicker: KickerView) -> np.ndarray:
    """The kicker's capsules: a run-up of strides, then a plant and a swing that meets the ball.

    run_up 0 .. KICK_START runs; KICK_START .. 1 swings the right leg through; 1 .. 1.4 (if the
    state keeps counting) is the follow-through (game.anim.kicker's clips, by run_up). At
    run_up = 1 the right boot is 0.35 m in front of `position` and just off the ground: where
    the state puts the ball.
    """
    return kicker_parts(kicker)[0]


def kicker_parts(kicker: KickerView) -> tuple[np.ndarray, tuple[str, ...]]:
    """kicker_pose's rows and a part name for each (KICKER_PARTS: the skinned body's bones)."""
    return _kicker_rows(_rgb(kicker.position), float(kicker.facing), float(kicker.run_up),
                        _rgb(kicker.primary), str(getattr(kicker, "mood", "")),
                        str(getattr(kicker, "action", "")),
                        float(getattr(kicker, "mood_age", 0.0))), KICKER_PARTS


KICKER_PARTS = ("torso", "head", "hair", "pelvis", "thigh_r", "shin_r", "foot_r", "thigh_l",
                "shin_l", "foot_l", "upper_arm_r", "forearm_r", "upper_arm_l", "forearm_l")


def kicker_channels(run_up: float, action: str = "", mood: str = "",
                    mood_age: float = 0.0) -> dict[str, float]:
    """His joints this frame: the legs' clip by the run-up (game.anim.kicker.motion), a mood's
    clip over it, faded in over MOOD_FADE s."""
    clip, t = kicker_clips.motion(run_up, action)
    pose = sample(clip, t)
    if mood in ("celebrate", "slump"):
        top = sample(kicker_clips.CELEBRATE if mood == "celebrate" else kicker_clips.SLUMP,
                     mood_age)
        pose = overlay(pose, top, smooth(mood_age / kicker_clips.MOOD_FADE))
    return pose


@lru_cache(maxsize=8)
def _kicker_rows(position, yaw: float, s: float, primary, mood: str = "", action: str = "",
                 mood_age: float = 0.0) -> np.ndarray:
    """kicker_pose's rows for one pose (a kicker standing at the mark asks for the same one
    every frame until the run-up starts). Every part keeps its length from pose to pose, so
    the skinned mesh (game.render.skinning) is made once."""
    # facing 0 runs toward -z (the goal); a positive facing turns toward +x, the kicker's right
    fwd = (math.sin(yaw), 0.0, -math.cos(yaw))
    right = (math.cos(yaw), 0.0, math.sin(yaw))
    up = (0.0, 1.0, 0.0)
    base = tuple(float(c) for c in position)
    shirt = primary
    shorts = (0.95, 0.95, 0.95)
    sock = tuple(0.85 * c for c in shirt)
    c = kicker_channels(s, action, mood, mood_age)
    g = c.get
    r_thigh, r_knee, l_thigh, l_knee = g("thigh_r", 0.0), g("knee_r", 0.0), g("thigh_l", 0.0), \
        g("knee_l", 0.0)
    lean, bob, arm_r, arm_l, spread = g("lean", 0.0), g("bob", 0.0), g("arm_r", 0.0), \
        g("arm_l", 0.0), g("spread", 0.0)
    arms_up, arms_hang, nod = g("arms_up", 0.0), g("arms_hang", 0.0), g("nod", 0.0)
    pelvis = _add((1.0, base), (0.95 + bob, up))
    chest = _add((1.0, pelvis), (0.48 * math.cos(lean), up), (0.48 * math.sin(lean), fwd))
    neck = _add((1.0, chest), (0.06, up))
    head = _add((1.0, neck), (0.17 * math.cos(nod), up), (0.03 + 0.17 * math.sin(nod), fwd))
    rows = []

    def cap(a, b, r, colour):
        rows.append((*a, *b, r, *colour))

    cap(pelvis, chest, 0.17, shirt)
    cap(head, head, 0.115, SKIN)
    hair = _add((1.0, head), (0.028, up), (-0.03, fwd))
    cap(hair, hair, 0.112, HAIR)
    cap(_add((1.0, pelvis), (-0.09, right)), _add((1.0, pelvis), (0.09, right)), 0.15, shorts)
    for side, thigh, knee in ((1.0, r_thigh, r_knee), (-1.0, l_thigh, l_knee)):
        hip = _add((1.0, pelvis), (0.1 * side, right), (-0.05, up))
        kn, ankle, toe = _leg(hip, thigh, knee, fwd, up)
        cap(hip, kn, 0.085, shorts)
        cap(kn, ankle, 0.065, sock)
        cap(ankle, toe, 0.055, BOOT)
    for side, swing in ((1.0, arm_r), (-1.0, arm_l)):
        shoulder = _add((1.0, chest), (0.22 * side, right), (-0.04, up))
        out = _add((side * math.sin(spread * 0.8), right))
        elbow = _add((1.0, shoulder), (0.3, _unit(_add(
            (-math.cos(swing) * math.cos(spread * 0.8), up), (math.sin(swing), fwd),
            (1.0, out)))))
        fore = _unit(_add((-0.6, up), (0.55 * math.copysign(1, swing), fwd), (0.6, out)))
        upper = _unit(_add((1.0, elbow), (-1.0, shoulder)))
        for weight, want_upper, want_fore in (
                (arms_up, _add((0.85, up), (side * 0.5, right)),
                 _add((0.9, up), (side * 0.35, right))),
                (arms_hang, _add((-1.0, up), (0.25, fwd)),
                 _add((-1.0, up), (0.2, fwd)))):  # a V, or hanging
            if weight > 0.0:
                upper = _unit(_add((1.0 - weight, upper), (weight, _unit(want_upper))))
                fore = _unit(_add((1.0 - weight, fore), (weight, _unit(want_fore))))
        elbow = _add((1.0, shoulder), (0.3, upper))
        hand = _add((1.0, elbow), (0.28, fore))
        cap(shoulder, elbow, 0.06, shirt)
        cap(elbow, hand, 0.05, SKIN)
    out = np.array(rows, dtype=np.float32)
    out.flags.writeable = False  # cached: callers copy (np.concatenate) and never write
    return out
