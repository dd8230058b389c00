"""CPU kickers and keepers at three levels. They play through Controls, exactly as a person does.

The CPU kicker knows its own hidden aim (it is the kicker) and uses the aim model a person uses
(game.match.kick, docs/BALANCE.md): it holds the direction of its zone at the strike, for longer
(closer to the frame) the better it is, and locks the meter near its power. The CPU keeper sees
only what is on screen: the phase, the run-up, and the ball once it is struck, so it is no fairer
or less fair than a person would be. Each is seeded per kick, so a CPU kick is deterministic.
"""

from __future__ import annotations

from collections.abc import Set as AbstractSet
from dataclasses import dataclass

import numpy as np

from game.input.actions import Controls
from game.match.kick import RUNUP_TIME, Kick

LEVELS = ("easy", "normal", "hard")


@dataclass(frozen=True)
class Level:
    side: float  # share of kicks aimed at a side column (the rest: the centre)
    rows: tuple[float, float, float]  # shares of low, middle, high
    hold: float  # s the kicker holds its zone's keys at the strike (deeper toward the frame)
    power: float  # target meter reading
    power_noise: float
    think: float  # seconds before the kicker starts the meter
    keeper_guesses: float  # share of kicks where the keeper guesses during the run-up
    guess_at: tuple[float, float]  # s into the run-up when a guess is made (range)
    guess_high: float  # share of side guesses that are the high diagonal dive
    guess_stay: float  # share of guesses that stay up the middle (a jump)
    keeper_delay: float  # s after the strike before a reading keeper commits
    keeper_error: float  # m of error in where the keeper thinks the ball crosses the line


# A dive takes about 0.5 s to carry the hands to the post (docs/PHYSICS.md) and a firm shot
# 0.4 s to reach the line, so a keeper who waits to read the ball only saves what comes near
# him; real keepers guess a side and time the dive to the strike. The run-up is public (the
# strike comes RUNUP_TIME after it starts), and a guess that leaves the ground 0.4 s before the
# strike saves most shots to its side, 0.1 s about half, at the strike a third
# (docs/BALANCE.md). No level may read the aim, so a keeper's level is his timing and his
# reading of the ball: easy keepers guess as the ball is struck (0-0.1 s before), rarely high,
# and read the ball late and badly; normal ones leave 0.13-0.33 s before the strike; hard ones
# 0.4-0.5 s before it, take the high dive more often (the top corners are where a low dive
# cannot reach) and almost always guess. Easy kickers aim nearer the middle of each zone, low
# and soft; hard ones at the corners, high, held toward the frame, hard (but under 90%).
LEVEL = {
    "easy": Level(side=0.7, rows=(0.4, 0.5, 0.1), hold=0.2, power=0.5, power_noise=0.1,
                  think=1.2, keeper_guesses=0.8, guess_at=(0.5, 0.6), guess_high=0.1,
                  guess_stay=0.05, keeper_delay=0.35, keeper_error=1.5),
    "normal": Level(side=0.75, rows=(0.45, 0.3, 0.25), hold=0.6, power=0.75, power_noise=0.08,
                    think=0.8, keeper_guesses=0.8, guess_at=(0.27, 0.47), guess_high=0.3,
                    guess_stay=0.1, keeper_delay=0.12, keeper_error=0.7),
    "hard": Level(side=0.9, rows=(0.35, 0.15, 0.5), hold=0.75, power=0.86, power_noise=0.03,
                  think=0.5, keeper_guesses=0.95, guess_at=(0.1, 0.2), guess_high=0.55,
                  guess_stay=0.05, keeper_delay=0.04, keeper_error=0.25),
}


def _press(held: AbstractSet[str], pressed: AbstractSet[str] = frozenset()) -> Controls:
    return Controls(frozenset(held) | frozenset(pressed), frozenset(pressed))


class CpuKicker:
    def __init__(self, level: str, seed: int):
        self.level = lv = LEVEL[level]
        rng = np.random.default_rng([seed, 1])
        col = int(rng.choice((-1, 1))) if rng.uniform() < lv.side else 0
        row = int(rng.choice((-1, 0, 1), p=lv.rows))
        self.zone = (col, row)
        self.spin = float(np.clip(rng.normal(0, 0.4), -1, 1))
        self.power = float(np.clip(rng.normal(lv.power, lv.power_noise), 0.2, 1.0))
        self.think = lv.think * float(rng.uniform(0.6, 1.4))
        self.hold = lv.hold * float(rng.uniform(0.8, 1.2))

    def holding(self, kick: Kick) -> bool:
        """The zone's keys are down: from `hold` s before the strike (the meter rises one
        power unit a second, so a hold longer than the run-up starts while it runs)."""
        if kick.phase == "runup":
            return kick.phase_time >= RUNUP_TIME - self.hold
        if kick.phase == "power":
            return kick.phase_time >= self.power - (self.hold - RUNUP_TIME)
        return False

    def controls(self, kick: Kick) -> Controls:
        held: set[str] = set()
        if self.holding(kick):
            col, row = self.zone
            held |= {"left"} if col < 0 else {"right"} if col > 0 else set()
            held |= {"down"} if row < 0 else {"up"} if row > 0 else set()
        if kick.phase in ("aim", "power") and abs(self.spin - kick.spin) > 0.05:
            held.add("spin_right" if self.spin > kick.spin else "spin_left")
        if kick.phase == "aim" and kick.phase_time >= self.think:
            return _press(held, {"shoot"})
        if kick.phase == "power" and kick.power is not None and kick.power >= self.power - 0.02:
            return _press(held, {"shoot"})
        return _press(held)


class CpuKeeper:
    def __init__(self, level: str, seed: int):
        self.level = lv = LEVEL[level]
        self.rng = np.random.default_rng([seed, 2])
        side = str(self.rng.choice(("left", "right")))
        high = self.rng.uniform() < lv.guess_high
        self.guess = "up" if self.rng.uniform() < lv.guess_stay else (
            f"high_{side}" if high else side)
        self.guesses = bool(self.rng.uniform() < lv.keeper_guesses)
        self.guess_at = min(0.58, float(self.rng.uniform(*lv.guess_at)))
        self.error = float(self.rng.normal(0, lv.keeper_error))
        self.shuffle = float(self.rng.uniform(-0.5, 0.5))
        self.dive_side = ""

    def controls(self, kick: Kick, ball_position, ball_velocity) -> Controls:
        if kick.dived:
            # start the power at the strike, holding the way back across the goal (a `held`
            # gust blows a shot he read back into his dive, one he misread on wide)
            special = kick.phase == "flight" and kick.phase_time <= 1.5 / 60
            back = {"left": {"right"}, "right": {"left"}}.get(self.dive_side, set())
            return _press(back, {"special"} if special else set())
        if kick.phase in ("aim", "power"):
            # a shuffle along the line while the kicker aims, back to the middle for the meter
            # (a keeper off centre has a post too far to dive to)
            goal = self.shuffle if kick.phase == "aim" else 0.0
            x = self._keeper_x(kick)
            return _press({"left"} if x > goal + 0.1 else {"right"} if x < goal - 0.1 else set())
        if self.guesses:
            if kick.phase in ("runup", "flight") and (kick.phase != "runup"
                                                       or kick.phase_time >= self.guess_at):
                return self._dive(self.guess, False)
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
            return self._dive("up", True) if cross_y > 1.7 else Controls()
        side = "left" if gap < 0 else "right"
        return self._dive(f"high_{side}" if cross_y > 1.5 else side, True)

    @staticmethod
    def _keeper_x(kick: Kick) -> float:
        """Where the keeper stands along the line (his torso), as the screen shows it."""
        caps = kick.world.keeper_capsules
        return float(caps[1, 0]) if len(caps) > 1 else 0.0

    def _dive(self, kind: str, special: bool) -> Controls:
        side = kind.removeprefix("high_")
        self.dive_side = side if side in ("left", "right") else ""
        held = ({side} if self.dive_side else set()) | ({"up"} if kind.startswith("high_")
                                                         else set())
        return _press(held, {"shoot", "special"} if special else {"shoot"})
