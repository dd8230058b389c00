"""CPU kickers and keepers at three levels. They play through Controls, exactly as a person does.

The CPU kicker knows its own hidden aim (it is the kicker). The CPU keeper sees only what is on
screen: the phase, the run-up, and the ball once it is struck, so it is no fairer or less fair than
a person would be. Each is seeded per kick, so a CPU kick is deterministic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from game.input.actions import Controls
from game.match.kick import Kick

LEVELS = ("easy", "normal", "hard")


@dataclass(frozen=True)
class Level:
    corner: float  # how far out the kicker aims (aim units: 1 is 3.9 m from the centre)
    aim_noise: float  # spread of the kicker's target (aim units)
    height: tuple[float, float]  # range of the kicker's target height (aim units, 0..1)
    power: float  # target meter reading
    power_noise: float
    think: float  # seconds before the kicker commits
    keeper_guesses: float  # share of kicks where the keeper guesses a side during the run-up
    guess_at: tuple[float, float]  # s into the 0.6 s run-up when a guess is made (range)
    keeper_delay: float  # s after the strike before a reading keeper commits
    keeper_error: float  # m of error in where the keeper thinks the ball crosses the line
    guess_up: float = 0.2  # share of guesses that are a jump (rarely right)


# A dive takes about 0.5 s to carry the hands to the post (docs/PHYSICS.md) and a firm shot
# 0.4 s to reach the line, so a keeper who waits to read the ball only saves what comes near
# him; real keepers guess a side and time the dive to the strike. The run-up is public (the
# strike comes RUNUP_TIME after it starts), so a good keeper's guess leaves the ground as the
# ball is struck, a poor one's too early (he is lying down when it arrives) or late. The
# kicker's aim is never read: the keeper sees the run-up, then the ball in flight.
LEVEL = {
    "easy": Level(0.38, 0.24, (0.05, 0.5), 0.6, 0.14, 1.2, 0.9, (0.0, 0.4), 0.2, 1.0, 0.3),
    "normal": Level(0.68, 0.16, (0.05, 0.7), 0.72, 0.08, 0.8, 0.65, (0.2, 0.47), 0.1, 0.6,
                    0.1),
    "hard": Level(0.78, 0.08, (0.05, 0.85), 0.8, 0.04, 0.5, 0.7, (0.34, 0.43), 0.04, 0.25, 0.0),
}


def _press(held: set[str], pressed: set[str] = frozenset()) -> Controls:
    return Controls(frozenset(held) | frozenset(pressed), frozenset(pressed))


class CpuKicker:
    def __init__(self, level: str, seed: int):
        self.level = LEVEL[level]
        rng = np.random.default_rng([seed, 1])
        lv = self.level
        side = rng.choice((-1.0, 1.0))
        self.target = (
            float(np.clip(side * lv.corner + rng.normal(0, lv.aim_noise), -1.0, 1.0)),
            float(np.clip(rng.uniform(*lv.height) + rng.normal(0, lv.aim_noise * 0.5), 0.0, 1.0)),
        )
        self.spin = float(np.clip(rng.normal(0, 0.4), -1, 1))
        self.power = float(np.clip(rng.normal(lv.power, lv.power_noise), 0.2, 1.0))
        self.think = lv.think * float(rng.uniform(0.6, 1.4))

    def controls(self, kick: Kick) -> Controls:
        held: set[str] = set()
        tol = 0.03
        if kick.phase in ("aim", "power"):
            for axis, (neg, pos) in ((0, ("left", "right")), (1, ("down", "up"))):
                gap = self.target[axis] - kick.aim[axis]
                if gap > tol:
                    held.add(pos)
                elif gap < -tol:
                    held.add(neg)
            gap = self.spin - kick.spin
            if abs(gap) > 0.05:
                held.add("spin_right" if gap > 0 else "spin_left")
        if kick.phase == "aim" and kick.phase_time >= self.think and not held:
            return _press(held, {"shoot"})
        if kick.phase == "power" and kick.power is not None and kick.power >= self.power - 0.02:
            return _press(held, {"shoot"})
        return _press(held)


class CpuKeeper:
    def __init__(self, level: str, seed: int):
        self.level = LEVEL[level]
        self.rng = np.random.default_rng([seed, 2])
        side = str(self.rng.choice(("left", "right")))
        self.guess = "up" if self.rng.uniform() < self.level.guess_up else side
        self.guesses = bool(self.rng.uniform() < self.level.keeper_guesses)
        self.guess_at = min(0.58, float(self.rng.uniform(*self.level.guess_at)))
        self.error = float(self.rng.normal(0, self.level.keeper_error))
        self.shuffle = float(self.rng.uniform(-0.5, 0.5))

    def controls(self, kick: Kick, ball_position, ball_velocity) -> Controls:
        if kick.dived:
            return Controls()
        if kick.phase in ("aim", "power"):
            # a shuffle along the line while the kicker aims, back to the middle for the meter
            # (a keeper off centre has a post too far to dive to)
            goal = self.shuffle if kick.phase == "aim" else 0.0
            x = self._keeper_x(kick)
            return _press({"left"} if x > goal + 0.1 else {"right"} if x < goal - 0.1 else set())
        if kick.phase == "runup" and kick.phase_time <= 1.5 / 60:
            return _press(set(), {"special"})  # powers up as the kicker starts the run-up
        if self.guesses:
            if kick.phase in ("runup", "flight") and (kick.phase != "runup"
                                                       or kick.phase_time >= self.guess_at):
                return self._dive(self.guess)
            return Controls()
        if kick.phase != "flight" or kick.phase_time < self.level.keeper_delay:
            return Controls()
        vz = float(ball_velocity[2])
        if vz >= -1.0:
            return Controls()
        to_line = float(ball_position[2]) / -vz
        cross_x = float(ball_position[0] + ball_velocity[0] * to_line) + self.error
        cross_y = float(ball_position[1] + ball_velocity[1] * to_line - 4.9 * to_line ** 2)
        gap = cross_x - self._keeper_x(kick)
        if abs(gap) < 0.6:  # it comes at him: stand and take it, or jump for a high one
            return self._dive("up") if cross_y > 1.7 else Controls()
        return self._dive("left" if gap < 0 else "right")

    @staticmethod
    def _keeper_x(kick: Kick) -> float:
        """Where the keeper stands along the line (his torso), as the screen shows it."""
        caps = kick.world.keeper_capsules
        return float(caps[1, 0]) if len(caps) > 1 else 0.0

    @staticmethod
    def _dive(kind: str) -> Controls:
        held = {"left"} if kind == "left" else {"right"} if kind == "right" else set()
        return _press(held, {"shoot"})
