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


def _leg(hip: np.ndarray, thigh: float, knee: float, fwd: np.ndarray, up: np.ndarray,
         lengths=(0.46, 0.46)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Knee and ankle of a leg swung `thigh` radians forward with the knee bent `knee` back."""
    k = hip + lengths[0] * (-up * math.cos(thigh) + fwd * math.sin(thigh))
    shin = thigh - knee
    a = k + lengths[1] * (-up * math.cos(shin) + fwd * math.sin(shin))
    return k, a, a + 0.2 * _unit(fwd * math.cos(shin * 0.3) - up * 0.1)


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


def _unit(v: np.ndarray) -> np.ndarray:
    return v / max(float(np.linalg.norm(v)), 1e-9)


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
    fwd = np.array([math.sin(yaw), 0.0, -math.cos(yaw)])
    right = np.array([math.cos(yaw), 0.0, math.sin(yaw)])
    up = np.array([0.0, 1.0, 0.0])
    base = np.asarray(position, dtype=np.float64)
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
    pelvis = base + up * (0.95 + bob)
    chest = pelvis + up * 0.48 * math.cos(lean) + fwd * 0.48 * math.sin(lean)
    neck = chest + up * 0.06
    head = neck + up * (0.17 * math.cos(nod)) + fwd * (0.03 + 0.17 * math.sin(nod))
    rows = []

    def cap(a, b, r, colour):
        rows.append((*a, *b, r, *colour))

    cap(pelvis, chest, 0.17, shirt)
    cap(head, head, 0.115, SKIN)
    hair = head + up * 0.028 - fwd * 0.03
    cap(hair, hair, 0.112, HAIR)
    cap(pelvis - right * 0.09, pelvis + right * 0.09, 0.15, shorts)
    for side, thigh, knee in ((1.0, r_thigh, r_knee), (-1.0, l_thigh, l_knee)):
        hip = pelvis + right * 0.1 * side - up * 0.05
        kn, ankle, toe = _leg(hip, thigh, knee, fwd, up)
        cap(hip, kn, 0.085, shorts)
        cap(kn, ankle, 0.065, sock)
        cap(ankle, toe, 0.055, BOOT)
    for side, swing in ((1.0, arm_r), (-1.0, arm_l)):
        shoulder = chest + right * 0.22 * side - up * 0.04
        out = right * side * math.sin(spread * 0.8)
        elbow = shoulder + 0.3 * _unit(-up * math.cos(swing) * math.cos(spread * 0.8)
                                       + fwd * math.sin(swing) + out)
        fore = _unit(-up * 0.6 + fwd * 0.55 * math.copysign(1, swing) + out * 0.6)
        upper = _unit(elbow - shoulder)
        for weight, want_upper, want_fore in (
                (arms_up, up * 0.85 + right * side * 0.5, up * 0.9 + right * side * 0.35),
                (arms_hang, -up + fwd * 0.25, -up + fwd * 0.2)):  # a V, or hanging
            if weight > 0.0:
                upper = _unit(upper + (_unit(want_upper) - upper) * weight)
                fore = _unit(fore + (_unit(want_fore) - fore) * weight)
        elbow = shoulder + 0.3 * upper
        hand = elbow + 0.28 * fore
        cap(shoulder, elbow, 0.06, shirt)
        cap(elbow, hand, 0.05, SKIN)
    out = np.array(rows, dtype=np.float32)
    out.flags.writeable = False  # cached: callers copy (np.concatenate) and never write
    return out
