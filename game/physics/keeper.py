"""The keeper's body: capsules and spheres posed from the keeper's state, sized from KeeperSpec.

The seed collided the ball with a plane that followed the keeper and named the fake collisions
as its main limitation; here the ball meets the body itself. The pose is a template in body
coordinates (pelvis at the origin, facing +z, toward the kicker) that is rolled for a dive and
moved with the pelvis; only a dozen points are transformed per frame (numpy, no loops).

Sides are world sides: "left" is -x and "right" is +x (the left and right of the screen for a
camera behind the kicker). Part names use the keeper's own body: he faces +z, so his left hand
("hand_l") is on the +x side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from game.physics.constants import GOAL_HALF_WIDTH, GRAVITY

PART_NAMES = ("head", "torso", "arm_l", "arm_r", "hand_l", "hand_r", "leg_l", "leg_r")
CATCHING_PARTS = ("torso", "arm_l", "arm_r", "hand_l", "hand_r")
DIVES = ("none", "left", "right", "up")
KEEPER_Z = 0.25  # the keeper stands just off his line (the line is at z = 0)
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
        self.scale = 1.0
        self.speed_factor = 1.0
        self.reset()

    def reset(self) -> None:
        self.x = 0.0
        self.intent = 0.0
        self.state = "stand"
        self.dive_kind: str | None = None  # chosen dive ("none" counts as the one choice)
        self.dive_called = -1.0
        self.launched = False
        self.pelvis = np.array([0.0, 0.0, KEEPER_Z])
        self.pelvis[1] = self.standing_height()
        self.velocity = np.zeros(3)
        self.roll = 0.0
        self.raise_ = 0.0
        self.launch_time = -1.0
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

    def update(self, time: float, dt: float, kick_time: float | None) -> None:
        """Advance one frame: side-step, or launch and fly a dive, then re-pose the capsules."""
        spec = self.spec
        kind = self.dive_kind
        if kind in ("left", "right", "up") and not self.launched:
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
        self.capsules = self.pose()

    def launch(self, kind: str, time: float) -> None:
        speed = self.spec.dive * self.speed_factor
        if kind == "up":
            self.velocity[:] = (0.0, 0.75 * speed, 0.0)
            self.state = "jump"
        else:
            side = -1.0 if kind == "left" else 1.0
            angle = math.radians(20.0)
            self.velocity[:] = (side * speed * math.cos(angle), speed * math.sin(angle), 0.0)
            self.state = "dive_left" if side < 0 else "dive_right"
        self.launched = True
        self.launch_time = time

    def fly(self, time: float, dt: float) -> None:
        """Ballistic pelvis, body rolling toward the dive side, arms going over the head."""
        t = time + dt - self.launch_time
        self.raise_ = min(1.0, t / 0.15)
        rest_y = 0.15 * self.scale * self.spec.height / 1.88  # lying on the side
        if self.state == "jump":
            rest_y = self.standing_height()
        else:
            self.roll = math.radians(70.0) * min(1.0, t / 0.3)
        self.velocity[1] -= GRAVITY * dt
        self.pelvis += self.velocity * dt
        if self.pelvis[1] <= rest_y and self.velocity[1] < 0:
            self.pelvis[1] = rest_y
            self.velocity[1] = 0.0
            # sliding on the grass
            v = abs(self.velocity[0])
            self.velocity[0] = math.copysign(max(0.0, v - 8.0 * dt), self.velocity[0])

    def pose(self) -> np.ndarray:
        """(8, 7) capsules in world space for the current state (spheres have a == b)."""
        t = self.template
        s = self.scale
        side = -1.0 if self.state == "dive_left" else 1.0
        roll = self.roll * side
        c, sn = math.cos(roll), math.sin(roll)
        rot = np.array([[c, sn, 0.0], [-sn, c, 0.0], [0.0, 0.0, 1.0]])  # tilts +y toward +x side
        arm_len = float(t["arm_r_len"])
        hand_r = float(t["hand_rad"])
        pts = []
        for shoulder_key, arm_side in (("shoulder_l", 1.0), ("shoulder_r", -1.0)):
            d = arm_direction(arm_side, self.raise_)
            d /= np.linalg.norm(d)
            sh = t[shoulder_key]
            pts.append((sh, sh + d * (arm_len - hand_r)))
        (sl, hl), (sr, hr) = pts
        a = np.array([
            t["head_c"], t["torso_a"], sl, sr, hl, hr, t["hip_l"], t["hip_r"],
        ])
        b = np.array([
            t["head_c"], t["torso_b"], hl, hr, hl, hr, t["ankle_l"], t["ankle_r"],
        ])
        radii = np.array([t["head_r"], t["torso_r"], t["arm_rad"], t["arm_rad"], hand_r, hand_r,
                          t["leg_r"], t["leg_r"]], dtype=np.float64)
        caps = np.empty((len(PART_NAMES), 7))
        caps[:, 0:3] = (a * s) @ rot.T + self.pelvis
        caps[:, 3:6] = (b * s) @ rot.T + self.pelvis
        caps[:, 6] = radii * s
        return caps


def catching_mask() -> np.ndarray:
    """int8 per part: 1 where a slow ball can be held."""
    return np.array([1 if n in CATCHING_PARTS else 0 for n in PART_NAMES], dtype=np.int8)
