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


def edge_sideways(wind, frames: int = 360, seed: int = 0) -> np.ndarray:
    """The right flag's free edge across the wind (z), frame by frame after a 2 s settle, in
    wind along its plane (+x, pole to tip)."""
    world = MatchWorld(net=False, goalkeeper=False, seed=seed)
    world.set_wind(wind)
    flag = world.flags[1]
    edge = flag.uvs[:, 0] == 1.0
    out = []
    for i in range(frames):
        world.step()
        if i >= 120:
            out.append(flag.positions[edge, 2].mean())
    return np.array(out)


def test_a_flag_in_wind_along_it_flutters_and_in_still_air_hangs_still():
    side = edge_sideways((10.0, 0.0, 0.0))
    swing = side - side.mean()
    assert swing.std() >= 0.03  # m: the edge flaps across the wind, visibly
    crossings = int(np.count_nonzero(np.diff(np.sign(swing)) != 0))
    assert crossings >= 4  # back and forth, not blown once to one side
    assert tip_share("medium") >= 0.6  # and it still streams
    still = edge_sideways((0.0, 0.0, 0.0), frames=180)
    assert np.ptp(still) < 1e-9  # no wind, no turbulence: the flag hangs as it was


def test_the_turbulence_is_the_seeds_own():
    a = edge_sideways((10.0, 0.0, 0.0), frames=180, seed=1)
    assert np.array_equal(a, edge_sideways((10.0, 0.0, 0.0), frames=180, seed=1))
    assert not np.array_equal(a, edge_sideways((10.0, 0.0, 0.0), frames=180, seed=2))
