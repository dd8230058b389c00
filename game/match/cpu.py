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
    corner: float  # how far out the kicker aims (aim units)
    aim_noise: float  # spread of the kicker's target
    power: float  # target meter reading
    power_noise: float
    think: float  # seconds before the kicker commits
    keeper_guesses: float  # share of kicks where the keeper guesses a side during the run-up
    guess_at: float  # s into the 0.6 s run-up when a guess is made (late = unseen by the kicker)
    keeper_delay: float  # s after the strike before a reading keeper commits
    keeper_error: float  # m of error in where the keeper thinks the ball crosses the line


# A keeper who waits to read the ball is too late for a well-struck corner (reaction time plus
# the dive take longer than the ball's 0.4 s flight), so real keepers guess; a late guess gives
# the kicker no time to change the aim, an early one does.
LEVEL = {
    "easy": Level(0.5, 0.35, 0.62, 0.18, 1.2, 1.0, 0.2, 0.25, 2.0),
    "normal": Level(0.65, 0.22, 0.74, 0.1, 0.8, 0.6, 0.42, 0.1, 0.9),
    "hard": Level(0.78, 0.12, 0.8, 0.05, 0.5, 0.85, 0.5, 0.04, 0.35),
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
            float(np.clip(rng.uniform(0.1, 0.8) + rng.normal(0, lv.aim_noise * 0.5), 0.0, 1.0)),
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
        self.guess = str(self.rng.choice(("left", "right", "left", "right", "up")))
        self.guesses = bool(self.rng.uniform() < self.level.keeper_guesses)
        self.guess_at = min(0.58, self.level.guess_at * float(self.rng.uniform(0.9, 1.05)))
        self.error = float(self.rng.normal(0, self.level.keeper_error))
        self.shuffle = float(self.rng.uniform(-0.6, 0.6))

    def controls(self, kick: Kick, ball_position, ball_velocity) -> Controls:
        if kick.dived:
            return Controls()
        if kick.phase in ("aim", "power"):
            return _press({"left"} if self.shuffle < -0.3 and kick.phase_time < 0.3 else
                          {"right"} if self.shuffle > 0.3 and kick.phase_time < 0.3 else set())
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
        if abs(cross_x) < 0.5:
            return self._dive("up") if cross_y > 1.6 else Controls()
        return self._dive("left" if cross_x < 0 else "right")

    @staticmethod
    def _dive(kind: str) -> Controls:
        held = {"left"} if kind == "left" else {"right"} if kind == "right" else set()
        return _press(held, {"shoot"})
