"""The keeper's body: capsules and spheres posed from the keeper's state, sized from KeeperSpec.

The seed collided the ball with a plane that followed the keeper and named the fake collisions
as its main limitation; here the ball meets the body itself. The pose is a template in body
coordinates (pelvis at the origin, facing +z, toward the kicker) that is rolled for a dive and
moved with the pelvis; only a dozen points are transformed per frame (numpy, no loops). The
template is articulated first by the keeper's animation clips (game.anim.keeper: a ready
stance, side-steps, the dives' legs timed by PUSH_TIME and his flight time, a get-up, a catch,
a parry, celebrating and slumping), chosen by his state in `animate`; so the capsules the ball
meets are the pose that is drawn.

Sides are world sides: "left" is -x and "right" is +x (the left and right of the screen for a
camera behind the kicker). Part names use the keeper's own body: he faces +z, so his left hand
("hand_l") is on the +x side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from game.anim import Track, sample
from game.anim import keeper as clips
from game.physics.constants import GOAL_HALF_WIDTH, GRAVITY

PART_NAMES = ("head", "torso", "arm_l", "arm_r", "hand_l", "hand_r", "leg_l", "leg_r")
CATCHING_PARTS = ("torso", "arm_l", "arm_r", "hand_l", "hand_r")
DIVES = ("none", "left", "right", "up", "high_left", "high_right")
KEEPER_Z = 0.25  # the keeper stands just off his line (the line is at z = 0)
# The dive (docs/PHYSICS.md, "Keeper"): a push-off of PUSH_TIME in which the pelvis accelerates
# from rest to the take-off velocity (`dive` m/s, DIVE_ANGLE_DEG above the horizontal) and drops
# to a crouch; then a ballistic flight, the body rolling from PUSH_ROLL_DEG to LYING_ROLL_DEG as it
# lands on its side, arms over the head within ARMS_TIME; on landing the body keeps LANDING_KEEP
# of its lateral speed and slides to rest at SLIDE_DECEL. A jump pushes off straight up at
# JUMP_SHARE of the dive speed. The high diagonal dive ("high_left" / "high_right", for a top
# corner) pushes off from a shallower crouch (HIGH_CROUCH) at HIGH_DIVE_ANGLE_DEG with
# HIGH_BODY_SHARE of the dive speed (the arms are already going up, so less of it is their
# swing), the body rolling only to HIGH_ROLL_DEG on the way up (hands toward the corner), then
# on to lying by the landing: it reaches higher and less far than a low dive.
PUSH_TIME = 0.15  # s
DIVE_ANGLE_DEG = 30.0
BODY_SHARE = 0.65  # of the dive speed the pelvis takes off with; the rest is the arms' swing
CROUCH = 0.42  # pelvis height at take-off, share of the standing height
PUSH_ROLL_DEG = 25.0
LYING_ROLL_DEG = 80.0
ARMS_TIME = 0.25  # s
LANDING_KEEP = 0.15
SLIDE_DECEL = 8.0  # m/s^2
JUMP_SHARE = 0.5
HIGH_DIVE_ANGLE_DEG = 52.0
HIGH_BODY_SHARE = 0.8
HIGH_CROUCH = 0.5
HIGH_ROLL_DEG = 50.0
ROLL_RATE = 8.0  # rad/s: how fast a diver turns his trunk toward the ball he sees
MAX_ROLL_DEG = 100.0
ARM_RATE = 20.0  # rad/s: how fast an arm swings toward the ball
ARM_LUNGE = 0.4  # m beyond the arm's length within which the hand still goes for the ball
# The clips (game.anim.keeper) articulate the body around these numbers: the capsules are posed
# from the state above plus the clip's joint offsets, so what is drawn is what the ball meets.
CLIP_FADE = 0.12  # s a clip takes to cross-fade into the next
LIE_TIME = 0.5  # s a diver lies after landing before he may get up (once the kick is decided)
RANGES = {
    "height": (1.60, 2.10),
    "reach": (0.55, 1.10),
    "speed": (1.0, 8.0),
    "dive": (2.0, 9.0),
    "reaction": (0.05, 0.6),
}


@dataclass(frozen=True)
class KeeperSpec:
    """The numbers a character gives its keeper (content validates them, this re-checks).

    height (m), reach = arm length (m), speed = lateral speed (m/s), dive = dive launch speed
    (m/s), reaction = delay from the kick until a dive can launch (s).
    """

    height: float = 1.88
    reach: float = 0.80
    speed: float = 4.0
    dive: float = 6.0
    reaction: float = 0.20

    def __post_init__(self) -> None:
        for name, (lo, hi) in RANGES.items():
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not lo <= float(value) <= hi:
                raise ValueError(f"KeeperSpec.{name} = {value!r}: must be from {lo} to {hi}")


def body_template(spec: KeeperSpec) -> dict[str, np.ndarray]:
    """Body-frame points and radii for the keeper's build (pelvis at the origin, y up).

    Proportions of an adult: pelvis at 0.53 H, shoulders at 0.82 H, head centre at 0.93 H.
    """
    h = spec.height
    s = h / 1.88
    shoulder_y = 0.29 * h
    return {
        "head_c": np.array([0.0, 0.40 * h, 0.0]),
        "head_r": np.array(0.11 * s),
        "torso_a": np.array([0.0, 0.08 * s, 0.0]),
        "torso_b": np.array([0.0, shoulder_y - 0.06 * s, 0.0]),
        "torso_r": np.array(0.15 * s),
        "shoulder_l": np.array([0.20 * s, shoulder_y, 0.0]),
        "shoulder_r": np.array([-0.20 * s, shoulder_y, 0.0]),
        "arm_r_len": np.array(spec.reach),
        "arm_rad": np.array(0.055 * s),
        "hand_rad": np.array(0.075 * s),
        "hip_l": np.array([0.10 * s, 0.0, 0.0]),
        "hip_r": np.array([-0.10 * s, 0.0, 0.0]),
        "ankle_l": np.array([0.16 * s, -0.53 * h + 0.08 * s, 0.0]),
        "ankle_r": np.array([-0.16 * s, -0.53 * h + 0.08 * s, 0.0]),
        "leg_r": np.array(0.08 * s),
        "pelvis_h": np.array(0.53 * h),
    }


def length(v: np.ndarray) -> float:
    """|v| of a 3-vector, as np.linalg.norm computes it (sqrt of v . v, bit for bit) without
    its checks: the pose runs this a few times a frame."""
    return math.sqrt(float(v.dot(v)))


def arm_direction(side: float, raise_: float) -> np.ndarray:
    """Unit arm direction in the body frame: raise_ 0 is the ready stance (hands low and out),
    1 is straight over the head (a full-stretch dive or a jump)."""
    angle = math.radians(130.0 - 115.0 * raise_)  # from straight up
    return np.array([side * math.sin(angle), math.cos(angle), 0.15 * (1 - raise_)])


class KeeperBody:
    """The keeper's state and posed capsules; stepped by the world once per frame."""

    def __init__(self, spec: KeeperSpec) -> None:
        self.spec = spec
        self.template = body_template(spec)
        t = self.template
        # pose()'s rows in body coordinates and radii, stacked once (the template never
        # changes; each frame copies them instead of building them again from the dict)
        self._rows_a = np.array([t["head_c"], t["torso_a"], t["shoulder_l"], t["shoulder_r"],
                                 t["shoulder_l"], t["shoulder_r"], t["hip_l"], t["hip_r"]])
        self._rows_b = np.array([t["head_c"], t["torso_b"], t["shoulder_l"], t["shoulder_r"],
                                 t["shoulder_l"], t["shoulder_r"], t["ankle_l"], t["ankle_r"]])
        self._radii = np.array([t["head_r"], t["torso_r"], t["arm_rad"], t["arm_rad"],
                                t["hand_rad"], t["hand_rad"], t["leg_r"], t["leg_r"]],
                               dtype=np.float64)
        self._arm_len = float(t["arm_r_len"])
        self._hand_r = float(t["hand_rad"])
        self._arm_kept: dict[float, tuple] = {}  # default_arm's last answer per side
        self._rot_kept: tuple = ((), None)  # rotation's last (roll, side) and matrix
        self.scale = 1.0
        self.speed_factor = 1.0
        self.reset()

    def reset(self) -> None:
        self.x = 0.0
        self.intent = 0.0
        self.state = "stand"
        self.dive_kind: str | None = None  # chosen dive ("none" counts as the one choice)
        self.dive_called = -1.0
        self.high = False  # the dive is the high diagonal one
        self.launched = False
        self.pelvis = np.array([0.0, 0.0, KEEPER_Z])
        self.pelvis[1] = self.standing_height()
        self.velocity = np.zeros(3)
        self.roll = 0.0
        self.raise_ = 0.0
        self.launch_time = -1.0
        self.push_from = self.pelvis.copy()
        self.takeoff = np.zeros(3)
        self.flight_time = 0.0
        self.in_air = False
        self.grounded = False
        self.target: tuple[float, float] | None = None
        self.arm_dirs = np.array([self.default_arm(1.0), self.default_arm(-1.0)])
        self.side = 1.0  # +1: the roll tilts him toward +x (a dive right), -1 toward -x
        self.landed_at = -1.0  # when a diver hit the grass
        self.getting_up = -1.0  # when he started to get up (-1: not yet)
        self.get_up_from = (0.0, 0.0)  # the roll and pelvis height he gets up from
        self.up = False  # back on his feet after a dive
        self.mood = ""  # "celebrate" / "slump" once the kick is decided (react)
        self.mood_time = -1.0
        self.touch = ""  # "catch" / "parry": the ball met him (touched)
        self.touch_time = -1.0
        self.body_track = Track(fade=CLIP_FADE)
        self.touch_track = Track(fade=CLIP_FADE)
        self.clip_pose: dict[str, float] = {}
        self.body_track.play(clips.READY, 0.0, cut=True)  # he starts in his ready stance
        self.animate(0.0)
        self.capsules = self.pose()

    def standing_height(self) -> float:
        return float(self.template["pelvis_h"]) * self.scale

    def move(self, intent: float) -> None:
        value = float(intent)
        self.intent = max(-1.0, min(1.0, value)) if math.isfinite(value) else 0.0

    def dive(self, kind: str, time: float) -> bool:
        """Choose the dive once per kick; returns False when refused (already chosen)."""
        if kind not in DIVES:
            raise ValueError(f"keeper dive {kind!r}: one of {', '.join(DIVES)}")
        if self.dive_kind is not None:
            return False
        self.dive_kind = kind
        self.dive_called = time
        return True

    def react(self, outcome_kind: str, time: float) -> None:
        """The kick is decided (the world's Outcome kind): a goal slumps him, anything else
        sets him celebrating, once he is on his feet (a diver gets up first)."""
        if not self.mood:
            self.mood = "slump" if outcome_kind == "goal" else "celebrate"
            self.mood_time = float(time)

    def touched(self, kind: str, time: float) -> None:
        """The ball met him ("parry") or stuck in his hands ("catch", which a parry in the same
        frame never undoes): the arm layer plays it from `time`."""
        if kind == "catch" and self.touch != "catch" or not self.touch:
            self.touch, self.touch_time = kind, float(time)

    def update(self, time: float, dt: float, kick_time: float | None,
               ball: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        """Advance one frame: side-step, or launch and fly a dive, then re-pose the capsules.

        `ball` (position, velocity) lets a diver turn his body toward the ball, once his
        reaction time after the kick has passed (he sees it as a person would).
        """
        spec = self.spec
        self.target = None
        if ball is not None and kick_time is not None and time >= kick_time + spec.reaction:
            self.target = crossing_point(ball[0], ball[1], float(self.pelvis[2]))
        kind = self.dive_kind
        if kind is not None and kind != "none" and not self.launched:
            earliest = self.dive_called
            if kick_time is not None and kick_time <= self.dive_called:
                earliest = max(earliest, kick_time + spec.reaction)
            if time + dt >= earliest:
                self.launch(kind, time)
        if not self.launched:
            vx = self.intent * spec.speed * self.speed_factor
            limit = GOAL_HALF_WIDTH - 0.3
            self.x = max(-limit, min(limit, self.x + vx * dt))
            self.pelvis[0] = self.x
            self.pelvis[1] = self.standing_height()
            self.velocity[:] = (vx, 0.0, 0.0)
            self.state = "stand" if abs(vx) < 1e-6 else ("step_right" if vx > 0 else "step_left")
        else:
            self.fly(time, dt)
        self.steer_arms(dt)
        self.animate(time + dt)
        self.capsules = self.pose()

    def standing(self) -> bool:
        """On his feet: never launched, a jumper back down, or a diver who got up."""
        return (not self.launched or self.up
                or (self.state == "jump" and self.grounded))

    def animate(self, now: float) -> None:
        """Choose each layer's clip for the state at `now` and sample the pose they make."""
        body, touch = self.body_track, self.touch_track
        if self.mood and self.standing():
            body.play(clips.CELEBRATE if self.mood == "celebrate" else clips.SLUMP, now)
            touch.play(None, now)
        elif not self.launched:
            body.play({"stand": clips.READY, "step_right": clips.SIDE_STEP_RIGHT,
                       "step_left": clips.SIDE_STEP_LEFT}.get(self.state, clips.READY), now)
        elif self.getting_up >= 0.0:
            body.play(clips.GET_UP, now, start=self.getting_up)
        elif (self.state == "jump" and self.grounded
              and now >= self.landed_at + clips.LAND_TIME):
            body.play(clips.READY, now)
        else:
            body.play(clips.dive_clip(self.dive_kind or "up", self.high), now,
                      {"push": PUSH_TIME, "flight": self.flight_time}, start=self.launch_time)
        if self.touch and not (self.mood and self.standing()):
            touch.play(clips.CATCH if self.touch == "catch" else clips.PARRY, now,
                       start=self.touch_time)
        pose = body.pose(now)
        for channel, value in touch.pose(now).items():
            pose[channel] = pose.get(channel, 0.0) + value
        self.clip_pose = pose

    def default_arm(self, side: float) -> np.ndarray:
        """The unit arm of the stance / dive pose for this raise_ (kept for the last raise_
        each side was asked at: steer_arms asks every frame; callers never write to it)."""
        key = (side, self.raise_)
        kept = self._arm_kept.get(side)
        if kept is not None and kept[0] == key:
            return kept[1]
        d = arm_direction(side, self.raise_)
        arm = d / length(d)
        self._arm_kept[side] = (key, arm)
        return arm

    def rotation(self) -> np.ndarray:
        """Body to world rotation for the current roll (tilts +y toward the dive side); kept
        for the last (roll, side), as steer_arms and pose both ask for it each frame (callers
        never write to it)."""
        key = (self.roll, self.side)
        if self._rot_kept[0] == key:
            return self._rot_kept[1]
        side = self.side
        c, sn = math.cos(self.roll * side), math.sin(self.roll * side)
        rot = np.array([[c, sn, 0.0], [-sn, c, 0.0], [0.0, 0.0, 1.0]])
        self._rot_kept = (key, rot)
        return rot

    def steer_arms(self, dt: float) -> None:
        """Each arm swings (at most ARM_RATE) toward the ball the keeper sees, when it will pass
        within reach of that shoulder; otherwise toward its stance / dive pose."""
        t = self.template
        s = self.scale
        rot = self.rotation()
        target = None
        if self.target is not None:
            world = np.array([self.target[0], self.target[1], self.pelvis[2]])
            target = rot.T @ ((world - self.pelvis) / s)
        reach = float(t["arm_r_len"])
        for i, (key, side) in enumerate((("shoulder_l", 1.0), ("shoulder_r", -1.0))):
            want = self.default_arm(side)
            if target is not None:
                d = target - t[key]
                dist = length(d)
                if 1e-6 < dist < reach + ARM_LUNGE:
                    want = d / dist
            now = self.arm_dirs[i]
            cos_a = max(-1.0, min(1.0, float(now @ want)))
            angle = math.acos(cos_a)
            step = ARM_RATE * dt
            if angle <= step or angle < 1e-9:
                self.arm_dirs[i] = want
            else:  # turn by `step` toward `want` in their common plane
                perp = want - cos_a * now
                perp /= length(perp)
                self.arm_dirs[i] = math.cos(step) * now + math.sin(step) * perp

    def launch(self, kind: str, time: float) -> None:
        """Start the push-off: the body leaves the ground PUSH_TIME later at `dive` m/s."""
        speed = self.spec.dive * self.speed_factor
        self.push_from = self.pelvis.copy()
        if kind == "up":
            self.takeoff = np.array([0.0, JUMP_SHARE * speed, 0.0])
            self.state = "jump"
            self.flight_time = 2.0 * float(self.takeoff[1]) / GRAVITY  # the clip's flight
        else:
            self.high = kind.startswith("high_")
            side = -1.0 if kind.endswith("left") else 1.0
            angle = math.radians(HIGH_DIVE_ANGLE_DEG if self.high else DIVE_ANGLE_DEG)
            body = (HIGH_BODY_SHARE if self.high else BODY_SHARE) * speed
            self.takeoff = np.array([side * body * math.cos(angle), body * math.sin(angle), 0.0])
            self.state = "dive_left" if side < 0 else "dive_right"
            self.side = side
            # the roll reaches LYING_ROLL as the body lands: flight time from take-off height
            y0 = self.crouch_height()
            vy = float(self.takeoff[1])
            drop = max(0.0, y0 - self.lying_height())
            self.flight_time = (vy + math.sqrt(vy * vy + 2.0 * GRAVITY * drop)) / GRAVITY
        self.launched = True
        self.launch_time = time
        self.grounded = False

    def crouch_height(self) -> float:
        """Pelvis height at take-off: the keeper loads his legs as he pushes (CROUCH H, less
        deep for the high dive)."""
        return (HIGH_CROUCH if self.high else CROUCH) * self.spec.height * self.scale

    def lying_height(self) -> float:
        """Pelvis height of a keeper lying on his side (the torso's radius)."""
        return float(self.template["torso_r"]) * self.scale

    def fly(self, time: float, dt: float) -> None:
        """Push-off, then a ballistic pelvis, the body rolling toward the dive side, arms going
        over the head; a diver lands on his side and slides a little; a jumper lands on his feet.
        """
        if self.up:  # got up after his dive: he stands where he rose
            self.raise_ = 0.0
            return
        t = time + dt - self.launch_time
        self.raise_ = min(1.0, t / ARMS_TIME)
        jump = self.state == "jump"
        if t < PUSH_TIME:
            # the legs load, then drive: velocity grows as u^2 from rest to the take-off
            # velocity (so the pelvis moves v T u^3 / 3); a diver drops to his crouch
            u = t / PUSH_TIME
            before = self.pelvis.copy()
            self.pelvis[0] = self.push_from[0] + self.takeoff[0] * PUSH_TIME * u ** 3 / 3.0
            base = self.push_from[1]
            if not jump:
                base += (self.crouch_height() - self.push_from[1]) * u * (2.0 - u)
            self.pelvis[1] = base + self.takeoff[1] * PUSH_TIME * u ** 3 / 3.0
            self.velocity[:] = (self.pelvis - before) / dt
            if not jump:
                self.roll = math.radians(PUSH_ROLL_DEG) * u
            return
        if not self.in_air:
            self.in_air = True
            self.velocity[:] = self.takeoff
        if jump:
            rest_y = self.standing_height()
        else:
            rest_y = self.lying_height()
            self.roll = self.steer_roll(t, dt)
        if not self.grounded:
            self.velocity[1] -= GRAVITY * dt
        self.pelvis += self.velocity * dt
        if self.pelvis[1] <= rest_y and self.velocity[1] <= 0:
            self.pelvis[1] = rest_y
            self.velocity[1] = 0.0
            if not self.grounded:
                self.grounded = True
                self.landed_at = time + dt
                self.velocity[0] *= 0.0 if jump else LANDING_KEEP
            # sliding on the grass
            v = abs(self.velocity[0])
            self.velocity[0] = math.copysign(max(0.0, v - SLIDE_DECEL * dt), self.velocity[0])
        if not jump and self.grounded and not self.up:
            self.get_up(time + dt)

    def get_up(self, now: float) -> None:
        """A diver on the grass gets up once the kick is decided and he has lain LIE_TIME: the
        get-up clip's `rise` turns him upright and lifts his pelvis to standing, his arms come
        down to the ready stance; then he stands where he got up."""
        if self.getting_up < 0.0:
            if not self.mood or now < self.landed_at + LIE_TIME:
                return
            self.getting_up = now
            self.get_up_from = (self.roll, float(self.pelvis[1]))
        rise = sample(clips.GET_UP, now - self.getting_up).get("rise", 0.0)
        roll, y = self.get_up_from
        self.roll = roll * (1.0 - rise)
        self.pelvis[1] = y + (self.standing_height() - y) * rise
        self.velocity[:] = 0.0
        self.raise_ = 1.0 - rise
        if now - self.getting_up >= clips.GET_UP_TIME:
            self.up = True
            self.getting_up = -1.0
            self.roll = 0.0
            self.pelvis[1] = self.standing_height()

    def steer_roll(self, t: float, dt: float) -> float:
        """The body's roll this frame: on its own it goes from PUSH_ROLL_DEG to LYING_ROLL_DEG
        over the flight; a keeper who sees the ball turns his trunk toward where it will cross
        (at most ROLL_RATE), so his hands go up for a high ball and down for a low one."""
        flight = min(1.0, max(t - PUSH_TIME, 0.0) / max(self.flight_time, 1e-6))
        if self.high:  # up to HIGH_ROLL at the top of the flight, lying by the landing
            apex = float(self.takeoff[1]) / GRAVITY / max(self.flight_time, 1e-6)
            if flight < apex:
                planned = math.radians(PUSH_ROLL_DEG + (HIGH_ROLL_DEG - PUSH_ROLL_DEG)
                                       * flight / apex)
            else:
                planned = math.radians(HIGH_ROLL_DEG + (LYING_ROLL_DEG - HIGH_ROLL_DEG)
                                       * (flight - apex) / max(1.0 - apex, 1e-6))
        else:
            planned = math.radians(PUSH_ROLL_DEG + (LYING_ROLL_DEG - PUSH_ROLL_DEG) * flight)
        if self.grounded:
            want = math.radians(LYING_ROLL_DEG)
        elif self.target is None:
            want = planned
        else:
            side = -1.0 if self.state == "dive_left" else 1.0
            shoulders = self.pelvis[1] + float(self.template["shoulder_l"][1]) * self.scale * 0.5
            dx = side * (self.target[0] - self.pelvis[0])
            dy = self.target[1] - shoulders
            want = min(math.radians(MAX_ROLL_DEG), max(0.0, math.atan2(dx, dy)))
        step = ROLL_RATE * dt
        return self.roll + max(-step, min(step, want - self.roll))

    def pose(self, clip_pose: dict[str, float] | None = None) -> np.ndarray:
        """(8, 7) capsules in world space for the current state (spheres have a == b), with
        the joint offsets of `clip_pose` (default: the clips' pose this frame, `clip_pose`;
        game.anim.keeper names the channels; all 0 is the bare physics pose, bit for bit)."""
        c = self.clip_pose if clip_pose is None else clip_pose
        s = self.scale
        rot = self.rotation()
        arm_len = self._arm_len
        hand_r = self._hand_r
        # rows: head, torso, arm_l, arm_r, hand_l, hand_r, leg_l, leg_r (arms filled below)
        a = self._rows_a.copy()
        b = self._rows_b.copy()
        if c:
            self._articulate(c, a, b)
        span = (arm_len - hand_r) * math.cos(0.5 * c.get("elbow", 0.0)) if c else \
            arm_len - hand_r
        dirs = self.arm_dirs
        arms = c.get("arms", 0.0) if c else 0.0
        if arms != 0.0:  # the clip's arms over the ones physics steers
            want = np.array([arm_direction(1.0, c.get("raise_", 0.0)),
                             arm_direction(-1.0, c.get("raise_", 0.0))])
            want[:, 2] += c.get("forward", 0.0)
            want /= np.sqrt(np.einsum("ij,ij->i", want, want))[:, None]
            dirs = (1.0 - arms) * dirs + arms * want
            dirs = dirs / np.maximum(np.sqrt(np.einsum("ij,ij->i", dirs, dirs)), 1e-9)[:, None]
        hands = a[2:4] + dirs * span
        b[2:4] = hands
        a[4:6] = hands
        b[4:6] = hands
        radii = self._radii
        pelvis = self.pelvis
        drop = c.get("drop", 0.0) if c else 0.0
        if drop != 0.0:  # the clips' metres are a 1.88 m keeper's
            pelvis = pelvis - np.array([0.0, drop * self.spec.height / 1.88 * s, 0.0])
        caps = np.empty((len(PART_NAMES), 7))
        caps[:, 0:3] = (a * s) @ rot.T + pelvis
        caps[:, 3:6] = (b * s) @ rot.T + pelvis
        caps[:, 6] = radii * s
        # no part sinks into the grass: a crouching or lying keeper bends his knees and arms
        np.maximum(caps[:, 1], caps[:, 6], out=caps[:, 1])
        np.maximum(caps[:, 4], caps[:, 6], out=caps[:, 4])
        return caps

    def _articulate(self, c: dict[str, float], a: np.ndarray, b: np.ndarray) -> None:
        """The clip's trunk, head and legs on the body-frame rows of `pose` (in place): the
        trunk pitches about the pelvis with the head nodding on it, each leg swings out and
        forward from its hip and its knee bend shortens it."""
        lean, nod = c.get("lean", 0.0), c.get("nod", 0.0)
        if lean != 0.0 or nod != 0.0:
            top = b[1].copy()
            head = top + (a[0] - top) @ _pitch(nod).T
            a[0] = b[0] = head
            pitched = _pitch(lean).T
            a[:4] = a[:4] @ pitched  # head, torso's foot, the shoulders
            b[:2] = b[:2] @ pitched
        for row, side in ((6, "l"), (7, "r")):
            out, fwd = c.get("hip_out_" + side, 0.0), c.get("hip_fwd_" + side, 0.0)
            knee = c.get("knee_" + side, 0.0)
            if out == 0.0 and fwd == 0.0 and knee == 0.0:
                continue
            a0, a1, a2 = a[row].tolist()  # plain floats: the same arithmetic, cheaper
            b0, b1, b2 = b[row].tolist()
            lx, ly, lz = b0 - a0, b1 - a1, b2 - a2
            turn = out if side == "l" else -out  # outward: his left leg toward +x
            co, so = math.cos(turn), math.sin(turn)
            x, y = lx * co - ly * so, lx * so + ly * co
            cf, sf = math.cos(fwd), math.sin(fwd)
            y, z = y * cf + lz * sf, -y * sf + lz * cf  # forward: toward +z
            k = math.cos(0.5 * knee)
            b[row] = (a0 + x * k, a1 + y * k, a2 + z * k)


def _pitch(angle: float) -> np.ndarray:
    """The rotation by `angle` about the body's x axis that tips +y toward +z (the kicker)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def crossing_point(position: np.ndarray, velocity: np.ndarray, z: float
                   ) -> tuple[float, float] | None:
    """Where a ball in flight will pass the plane at depth z (straight line, gravity), or None
    when it is not coming toward that plane."""
    vz = float(velocity[2])
    if vz > -1.0 or float(position[2]) < z:
        return None
    t = (float(position[2]) - z) / -vz
    return (float(position[0] + velocity[0] * t),
            float(position[1] + velocity[1] * t - 0.5 * GRAVITY * t * t))


def catching_mask() -> np.ndarray:
    """int8 per part: 1 where a slow ball can be held."""
    return np.array([1 if n in CATCHING_PARTS else 0 for n in PART_NAMES], dtype=np.int8)
