"""The kicker's clips: run-up, strike, follow-through, walk away, stand, celebrate and slump.

Channels (game.render.bodies poses his capsules from them; radians unless said): `thigh_r` /
`thigh_l` (swung forward), `knee_r` / `knee_l` (bent back), `lean` (the trunk forward), `bob`
(m the pelvis rises), `arm_r` / `arm_l` (swung forward), `spread` (the arms out for balance),
`arms_up` (0..1 of the arms thrown up in a V), `arms_hang` (0..1 of the arms hanging), `nod`
(the head dropped).

The kicker has no physics: his clock is the run-up's own number (KickerView.run_up, 0 at his
first stride, 1 when his boot meets the ball, where game.states puts the ball), so his clips'
phases are shares of that: three strides up to KICK_START, the back-swing and the swing through
to 1, the follow-through to FOLLOW_END. Walking away counts strides the same way; the moods count
seconds from when he starts (KickerView.mood_age) and lie over whatever his legs do.
"""

from __future__ import annotations

from game.anim.clips import Clip, key

KICK_START = 0.82  # run_up at which the last stride becomes the kick
STRIDES = 3
STRIDE = KICK_START / STRIDES  # run_up of one stride (two steps)
SWING = 1.0 - KICK_START  # run_up from the plant to the contact
FOLLOW_END = 1.4  # run_up at the end of the follow-through

def _gait(name: str, thigh: float, bent: float, knee: float, lean: float, bob: float,
          arm: float) -> Clip:
    """One looping stride (two steps), the right leg forward at a quarter: each thigh swings
    `thigh` rad either way, the leg passing under him bends to `bent`, the other holds `knee`;
    he bobs `bob` m at mid-step and his arms swing `arm` rad against his legs."""
    return Clip(name, (("stride", STRIDE),), (
        key("stride", 0.0, thigh_r=0.0, knee_r=knee, thigh_l=0.0, knee_l=bent, lean=lean,
            bob=0.0, arm_r=0.0, arm_l=0.0),
        key("stride", 0.25, thigh_r=thigh, knee_r=knee, thigh_l=-thigh, knee_l=knee, bob=bob,
            arm_r=-arm, arm_l=arm),
        key("stride", 0.5, thigh_r=0.0, knee_r=bent, thigh_l=0.0, knee_l=knee, bob=0.0,
            arm_r=0.0, arm_l=0.0),
        key("stride", 0.75, thigh_r=-thigh, knee_r=knee, thigh_l=thigh, knee_l=knee, bob=bob,
            arm_r=arm, arm_l=-arm),
    ), loop=True)


# the run-up's stride; ends as it starts, so it loops
RUN_UP = _gait("run_up", thigh=0.55, bent=1.2, knee=0.3, lean=0.18, bob=0.03, arm=0.6)

# the plant and the swing: it starts where a stride starts and ends at the contact
STRIKE = Clip("strike", (("back", 0.55 * SWING), ("through", 0.45 * SWING)), (
    key("back", 0.0, thigh_r=0.0, knee_r=0.3, thigh_l=0.0, knee_l=1.2, lean=0.18, bob=0.0,
        arm_r=0.0, arm_l=0.0, spread=0.0),
    key("back", 0.45, thigh_l=0.25, knee_l=0.35, lean=0.05, arm_r=0.5, arm_l=-0.4,
        spread=0.9),
    key("back", 1.0, thigh_r=-0.95, knee_r=1.8),
    key("through", 1.0, thigh_r=0.4, knee_r=0.15, thigh_l=0.25, knee_l=0.35, lean=0.05,
        arm_r=0.5, arm_l=-0.4, spread=0.9),
))

FOLLOW_THROUGH = Clip("follow_through", (("swing", 0.22), ("hold", FOLLOW_END - 1.22)), (
    key("swing", 0.0, thigh_r=0.4, knee_r=0.15, thigh_l=0.25, knee_l=0.35, lean=0.05,
        arm_r=0.5, arm_l=-0.4, spread=0.9),
    key("swing", 1.0, thigh_r=1.05, knee_r=0.1, thigh_l=0.05, lean=-0.1, spread=0.7),
))

# a jog off the pitch: shorter strides, upright
WALK_AWAY = _gait("walk_away", thigh=0.35, bent=0.8, knee=0.25, lean=0.08, bob=0.02, arm=0.4)

STAND = Clip("stand", (("still", 1.0),), (
    key("still", 0.0, knee_r=0.05, knee_l=0.05),
))

MOOD_FADE = 0.4  # s a mood takes to take over his arms and trunk
CELEBRATE = Clip("celebrate", (("pump", 0.6),), (
    key("pump", 0.0, arms_up=1.0, lean=-0.08, bob=0.0),
    key("pump", 0.5, arms_up=0.8, lean=-0.02, bob=0.04),
), loop=True)
SLUMP = Clip("slump", (("down", 0.8),), (
    key("down", 0.0, arms_hang=1.0, lean=0.2, nod=0.0),
    key("down", 1.0, arms_hang=1.0, lean=0.45, nod=0.5),
))

CLIPS = {c.name: c for c in (RUN_UP, STRIKE, FOLLOW_THROUGH, WALK_AWAY, STAND, CELEBRATE,
                             SLUMP)}


def motion(run_up: float, action: str = "") -> tuple[Clip, float]:
    """Which clip his legs play and how far into it: by the run-up number, or `action`
    ("walk_away": run_up counts his strides off the pitch; "stand": still)."""
    if action == "walk_away":
        return WALK_AWAY, run_up
    if action == "stand":
        return STAND, 0.0
    if run_up < KICK_START:
        return RUN_UP, run_up
    if run_up < 1.0:
        return STRIKE, run_up - KICK_START
    return FOLLOW_THROUGH, run_up - 1.0
