"""The air's tangential pull on cloth (skin friction) beside the seed's normal term."""

from __future__ import annotations

import numpy as np
import pytest

from game.physics import MatchWorld, get_preset
from game.physics import kernels as K
from game.physics.constants import AIR_DENSITY


def test_wind_along_the_cloth_pulls_it_along_quadratically():
    n = (0.0, 0.0, 1.0)
    c_skin = 0.01
    fx, fy, fz = K.air_force(3.0, c_skin, *n, 10.0, 0.0, 0.0)  # wind in the cloth's plane
    assert (fx, fy, fz) == pytest.approx((c_skin * 100.0, 0.0, 0.0))
    assert K.air_force(3.0, 0.0, *n, 10.0, 0.0, 0.0) == (0.0, 0.0, 0.0)  # the seed's: nothing
    # across the cloth only the seed's linear normal term acts
    assert K.air_force(3.0, c_skin, *n, 0.0, 0.0, 10.0) == pytest.approx((0.0, 0.0, 30.0))


def test_the_flags_coefficient_is_two_sides_of_a_flat_plate():
    world = MatchWorld(net=False, goalkeeper=False)
    flag = world.flags[0]
    area = 0.9 * 0.6 / len(flag.positions)
    c_f = world.preset.flag_skin_friction
    assert c_f == pytest.approx(0.074 * (10.0 * 0.9 / 1.5e-5) ** -0.2, rel=0.01)
    assert flag.skin_coefficient == pytest.approx(2 * 0.5 * AIR_DENSITY * c_f * area)


def tip_share(preset, frames: int = 240) -> float:
    """Mean over the last second of how far the right flag's free edge is downwind of its
    pole, as a share of the flag's length, in 10 m/s wind from pole to tip (+x)."""
    world = MatchWorld(preset=preset, net=False, goalkeeper=False)
    world.set_wind((10.0, 0.0, 0.0))
    flag = world.flags[1]
    pole_x = flag.rest_positions[flag.pinned, 0].mean()
    edge = flag.uvs[:, 0] == 1.0
    shares = []
    for _ in range(frames):
        world.step()
        shares.append((flag.positions[edge, 0].mean() - pole_x) / world.preset.flag_size[0])
    return float(np.mean(shares[-60:]))


def test_a_flag_streams_in_wind_along_it():
    streaming = tip_share("medium")
    assert streaming >= 0.6
    # and skin friction is what pulls it further out than the normal term alone would
    assert streaming > tip_share(get_preset("medium", flag_skin_friction=0.0)) + 0.002
