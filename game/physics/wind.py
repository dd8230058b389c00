"""The air the world's parts feel: the mean wind with its gusts (ball, net), and the flags' own
across-wind turbulence on top. Pure functions of the wind, the time and phases a world draws
from its seed once, so the same seed blows the same air, bit for bit.
"""

from __future__ import annotations

import math

import numpy as np

from game.physics.constants import CROSS_TURBULENCE

# the across-wind turbulence's frequencies (Hz): a flag's flapping range, no two in a simple ratio
TURBULENCE_HZ = (0.9, 1.3, 2.1, 3.4)


def gusting(wind: np.ndarray, gust: float, phase: np.ndarray, t: float) -> np.ndarray:
    """Wind with gusts: u (1 + g (0.6 sin(2 pi 0.31 t + a) + 0.4 sin(2 pi 0.83 t + b)));
    `wind` itself when there are none."""
    if gust == 0.0:
        return wind
    g = 0.6 * math.sin(2 * math.pi * 0.31 * t + phase[0]) + 0.4 * math.sin(
        2 * math.pi * 0.83 * t + phase[1])
    return wind * (1.0 + gust * g)


def flag_air(wind: np.ndarray, gusted: np.ndarray, phase: np.ndarray, t: float) -> np.ndarray:
    """The air a flag feels: the gusted wind plus its across-wind turbulence, CROSS_TURBULENCE
    x the mean speed, half sideways (horizontal, across the wind) and half up, each a sum of
    incommensurate sines (TURBULENCE_HZ, one `phase` each): deterministic, never the same
    twice in a match, and zero when the air is still."""
    speed = float(np.sqrt(wind @ wind))
    if speed == 0.0:
        return gusted
    w0, w2 = float(wind[0]), float(wind[2])
    horizontal = math.hypot(w0, w2)
    # plain floats, in the order numpy's elementwise ops take them (the same bits, a tenth of
    # the time: this runs every frame)
    if horizontal > 0.0:
        s0, s1, s2 = -w2 / horizontal, 0.0, w0 / horizontal
    else:
        s0, s1, s2 = 1.0, 0.0, 0.0
    waves = [math.sin(2 * math.pi * f * t + phase[i]) for i, f in enumerate(TURBULENCE_HZ)]
    across = (waves[0] + waves[2]) / math.sqrt(2.0)  # unit RMS each
    up = (waves[1] + waves[3]) / math.sqrt(2.0)
    share = CROSS_TURBULENCE * speed / math.sqrt(2.0)
    g0, g1, g2 = (float(v) for v in gusted)
    return np.array([g0 + share * (across * s0 + up * 0.0), g1 + share * (across * s1 + up),
                     g2 + share * (across * s2 + up * 0.0)])
