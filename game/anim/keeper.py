"""The keeper's clips: what his joints do in each state, as offsets from the pose physics gives.

Channels (game.physics.keeper.KeeperBody.pose applies them; 0 everywhere is the physics pose
exactly). Body layer: `drop` (m the pelvis sinks, at a 1.88 m keeper's size), `lean` (rad the
trunk pitches toward the kicker about the pelvis), `nod` (rad the head drops forward),
`hip_out_l` / `hip_out_r` (rad a leg swings out sideways), `hip_fwd_l` / `hip_fwd_r` (rad it
swings forward), `knee_l` / `knee_r` (rad the knee bends: the hip-to-ankle span of two equal
halves shrinks by cos(knee / 2)), `rise` (0..1 of a get-up: physics turns the lying body upright
and lifts the pelvis to standing by it). Arms: `arms` (0..1: how far the clip's arm
direction overrides the one physics steers), `raise_` (as physics' arm_direction: 0 hands low
and out, 1 over the head, below 0 hanging), `forward` (added toward the kicker), `elbow` (rad:
the shoulder-to-hand span shrinks by cos(elbow / 2)). A body plays two layers at once, each
cross-faded on its own and their channels added: the state's clip, and the touch's (CATCH,
PARRY) on top of it.

Side convention: "right" is +x, the keeper's own left (he faces +z): the low dive to the right
lifts his right leg (-x, on top once he lies on his left side). The dive's phases `push` and
`flight` are the keeper's own numbers (PUSH_TIME, the flight time from his take-off speed and
height), handed to the clip by physics; the push-off to landing window moves only his legs
(the parts that decide a save, trunk, arms and hands, stay exactly where physics puts them).
"""

from __future__ import annotations

from game.anim.clips import Clip, key

READY_KNEE, READY_LEAN, READY_DROP = 0.35, 0.12, 0.02

READY = Clip("ready", (("bounce", 0.9),), (
    key("bounce", 0.0, drop=READY_DROP, lean=READY_LEAN, knee_l=READY_KNEE, knee_r=READY_KNEE,
        hip_out_l=0.05, hip_out_r=0.05),
    key("bounce", 0.5, drop=READY_DROP + 0.012, lean=READY_LEAN + 0.03,
        knee_l=READY_KNEE + 0.1, knee_r=READY_KNEE + 0.1),
), loop=True)

# moving toward +x: the leading leg (his left, +x) reaches out, the other closes to it
SIDE_STEP_RIGHT = Clip("side_step_right", (("shuffle", 0.32),), (
    key("shuffle", 0.0, drop=READY_DROP, lean=READY_LEAN, hip_out_l=0.28, hip_out_r=0.02,
        knee_l=0.3, knee_r=0.45),
    key("shuffle", 0.5, drop=READY_DROP + 0.015, lean=READY_LEAN, hip_out_l=0.04,
        hip_out_r=0.12, knee_l=0.45, knee_r=0.3),
), loop=True)
SIDE_STEP_LEFT = SIDE_STEP_RIGHT.mirrored("side_step_left")

LAND_TIME = 0.35  # s of a dive's or a jump's landing, after the flight
_DIVE_PHASES = (("push", None), ("flight", None), ("land", LAND_TIME))
_FROM_READY = {"drop": READY_DROP, "lean": READY_LEAN, "knee_l": READY_KNEE,
               "knee_r": READY_KNEE, "hip_out_l": 0.05, "hip_out_r": 0.05}

DIVE_LOW_RIGHT = Clip("dive_low_right", _DIVE_PHASES, (
    key("push", 0.0, **_FROM_READY),
    # the push leg (his left, under him) drives straight; the top leg lifts
    key("push", 1.0, drop=0.0, lean=0.0, knee_l=0.05, knee_r=0.6, hip_out_l=0.02,
        hip_out_r=0.35),
    key("flight", 0.5, knee_l=0.25, knee_r=0.45, hip_out_l=0.05, hip_out_r=0.25),
    key("flight", 1.0, knee_l=0.35, knee_r=0.3, hip_out_l=0.05, hip_out_r=0.08),
    key("land", 1.0, knee_l=0.7, knee_r=0.55, hip_fwd_l=0.35, hip_fwd_r=0.25, hip_out_l=0.0,
        hip_out_r=0.05),
))
DIVE_LOW_LEFT = DIVE_LOW_RIGHT.mirrored("dive_low_left")

DIVE_HIGH_RIGHT = Clip("dive_high_right", _DIVE_PHASES, (
    key("push", 0.0, **_FROM_READY),
    # a high dive drives up off the far leg with the near knee thrown up
    key("push", 1.0, drop=0.0, lean=0.0, knee_l=0.9, knee_r=0.05, hip_fwd_l=0.45,
        hip_out_l=0.1, hip_out_r=0.05),
    key("flight", 0.4, knee_l=0.5, knee_r=0.4, hip_fwd_l=0.2, hip_out_l=0.05,
        hip_out_r=0.3),
    key("flight", 1.0, knee_l=0.35, knee_r=0.3, hip_fwd_l=0.0, hip_out_l=0.05,
        hip_out_r=0.1),
    key("land", 1.0, knee_l=0.7, knee_r=0.55, hip_fwd_l=0.35, hip_fwd_r=0.25, hip_out_l=0.0,
        hip_out_r=0.05),
))
DIVE_HIGH_LEFT = DIVE_HIGH_RIGHT.mirrored("dive_high_left")

JUMP = Clip("jump", _DIVE_PHASES, (
    key("push", 0.0, **_FROM_READY),
    key("push", 0.45, drop=0.07, lean=0.08, knee_l=0.8, knee_r=0.8, hip_out_l=0.05,
        hip_out_r=0.05),
    key("push", 1.0, drop=0.0, lean=0.0, knee_l=0.05, knee_r=0.05, hip_out_l=0.03,
        hip_out_r=0.03),
    key("flight", 0.5, knee_l=0.9, knee_r=0.7, hip_fwd_l=0.3, hip_fwd_r=0.15),
    key("flight", 1.0, knee_l=0.2, knee_r=0.2, hip_fwd_l=0.0, hip_fwd_r=0.0, lean=0.0,
        drop=0.0),
    key("land", 0.4, drop=0.06, knee_l=0.7, knee_r=0.7, lean=0.15),
    key("land", 1.0, drop=READY_DROP, knee_l=READY_KNEE, knee_r=READY_KNEE, lean=READY_LEAN),
))

GET_UP_TIME = 0.8  # s from lying on his side to standing
GET_UP = Clip("get_up", (("up", GET_UP_TIME),), (
    key("up", 0.0, rise=0.0, knee_l=0.7, knee_r=0.55, hip_fwd_l=0.35, hip_fwd_r=0.25),
    key("up", 0.45, rise=0.5, knee_l=1.3, knee_r=1.1, hip_fwd_l=0.5, hip_fwd_r=0.3, lean=0.45),
    key("up", 1.0, rise=1.0, knee_l=0.1, knee_r=0.1, hip_fwd_l=0.0, hip_fwd_r=0.0, lean=0.05),
))

# the arm layer, after the ball met him: a catch pulls it in (the ball rides with his hands and
# the kick is decided by the catch), a parry gives with the ball once it is gone (PARRY_WAIT
# later: a ball still at his hands meets them where the dive put them)
PARRY_WAIT = 0.15  # s
CATCH = Clip("catch", (("in", 0.3),), (
    key("in", 0.0, elbow=0.0),
    key("in", 1.0, elbow=1.4),
))
PARRY = Clip("parry", (("wait", PARRY_WAIT), ("give", 0.12), ("back", 0.35)), (
    key("wait", 1.0, elbow=0.0),
    key("give", 1.0, elbow=0.5),
    key("back", 1.0, elbow=0.1),
))

# after the decision, standing: fists pumped in a V, or bent over, arms hanging
CELEBRATE = Clip("celebrate", (("up", 0.35), ("pump", 0.5)), (
    key("up", 0.0, arms=0.0, raise_=0.0, lean=READY_LEAN, knee_l=READY_KNEE,
        knee_r=READY_KNEE, drop=READY_DROP),
    key("up", 1.0, arms=1.0, raise_=0.82, elbow=0.2, lean=-0.12, knee_l=0.1, knee_r=0.1,
        drop=0.0),
    key("pump", 0.5, raise_=0.92, elbow=0.7, lean=-0.08, knee_l=0.4, knee_r=0.4, drop=0.04),
    key("pump", 1.0, raise_=0.82, elbow=0.2, lean=-0.12, knee_l=0.1, knee_r=0.1, drop=0.0),
))
# bent over, hands on his knees, head down
SLUMP = Clip("slump", (("down", 0.7),), (
    key("down", 0.0, arms=0.0, raise_=0.0, lean=READY_LEAN, nod=0.0, knee_l=READY_KNEE,
        knee_r=READY_KNEE, drop=READY_DROP),
    key("down", 1.0, arms=1.0, raise_=-0.25, forward=1.0, elbow=0.5, lean=0.65, nod=0.6,
        knee_l=0.5, knee_r=0.5, drop=0.07),
))

CLIPS = {c.name: c for c in (READY, SIDE_STEP_LEFT, SIDE_STEP_RIGHT, DIVE_LOW_LEFT,
                             DIVE_LOW_RIGHT, DIVE_HIGH_LEFT, DIVE_HIGH_RIGHT, JUMP, GET_UP,
                             CATCH, PARRY, CELEBRATE, SLUMP)}
ARM_CHANNELS = ("arms", "raise_", "forward", "elbow")


def dive_clip(kind: str, high: bool) -> Clip:
    """The clip of a launched dive ("left", "right", "high_left", ..., "up")."""
    if kind == "up":
        return JUMP
    side = "left" if kind.endswith("left") else "right"
    return CLIPS[f"dive_{'high' if high else 'low'}_{side}"]
