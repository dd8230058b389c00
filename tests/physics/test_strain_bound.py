"""Provot's 10% bound held on every cloth: after the constraint, at the end of every frame, no
structural or shear spring of the net or of either flag is longer than 1.10 x its rest length
(1.105 allowed), at every preset, in calm air, in 10, 20 and 40 m/s wind and in a 45 m/s shot.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.physics import PRESETS, MatchWorld, Shot, get_preset
from game.physics.cloth import ClothMaterial, grid_cloth

BOUND = 1.105
FRAMES = 45  # the worst frames come as the wind hits a net and flags at rest


def frame_strains(world: MatchWorld, frames: int) -> tuple[float, float]:
    """Largest net and flag l / l0 at any frame's end."""
    net = 1.0
    for _ in range(frames):
        world.step()
        stats = world.frame_stats
        net = max(net, stats["strain_structural"], stats["strain_shear"])
    return net, world.max_strain_flags


def windy(preset, wind: float) -> MatchWorld:
    world = MatchWorld(preset=preset)
    world.set_wind((0.6 * wind, 0.0, 0.8 * wind))
    return world


@pytest.mark.parametrize("preset", list(PRESETS))
@pytest.mark.parametrize("wind", [0.0, 10.0, 20.0, 40.0])
def test_the_bound_holds_in_wind(preset, wind):
    net, flags = frame_strains(windy(preset, wind), FRAMES)
    assert net <= BOUND and flags <= BOUND


@pytest.mark.parametrize("preset", list(PRESETS))
def test_the_bound_holds_in_a_45_mps_shot(preset):
    world = MatchWorld(preset=preset, goalkeeper=False)
    world.kick(Shot(45.0, 1.5, 1.2))
    net, flags = frame_strains(world, 50)
    assert world.entered_goal  # the ball did hit the back net
    assert net <= BOUND and flags <= BOUND


def test_without_the_hold_the_net_and_flags_go_over():
    """The hold is what keeps it (so the tests above can fail): with no extra rounds the same
    40 m/s wind stretches both past the bound."""
    unheld = get_preset("medium", strain_rounds=0, strain_rounds_end=0)
    net, _ = frame_strains(windy(unheld, 40.0), FRAMES)
    assert net > 1.12
    seed_flag = get_preset("medium", strain_rounds=0, strain_rounds_end=0,
                           flag_ea_structural=0.5, flag_ea_shear=0.15, flag_ea_flexion=0.05)
    _, flags = frame_strains(windy(seed_flag, 40.0), FRAMES)
    assert flags > 1.2


def test_tethers_never_ask_more_than_the_bound():
    """A tether's limit is a path of springs at their longest allowed lengths, so a cloth at the
    bound everywhere already satisfies every tether; at rest each is at least its straight-line
    rest distance."""
    material = ClothMaterial(ea=(1.0, 0.3, 0.1), tau=(0.1, 0.1, None), damping=0.1, wind=1.0)
    flag = grid_cloth("f", (0.0, 2.0, 0.0), (0.9, 0.0, 0.0), (0.0, -0.6, 0.0), (12, 8), 0.13,
                      material)
    start, anchor, limit = flag.tethers
    free = np.flatnonzero(flag.inv_mass > 0)
    counts = np.diff(start)
    assert (counts[free] == 4).all() and (counts[flag.inv_mass == 0] == 0).all()
    owner = np.repeat(np.arange(len(flag.positions)), counts)
    straight = np.linalg.norm(flag.positions[owner] - flag.positions[anchor], axis=1)
    assert (limit >= 1.1 * straight - 1e-12).all()
    # the nearest pin of a mass in row j of the flag is the pole's mass in row j, 1.1 l0 per cell
    cell = 0.9 / 12 * 1.1
    nearest = limit[start[free]]
    column = free // 9
    assert nearest == pytest.approx(column * cell)


@pytest.mark.parametrize("solver", ["springs", "xpbd"])
def test_diagnostics_mean_the_same_under_both_solvers(solver):
    """diagnostics=False skips the strain pass (strain reads 1.0) under either solver; on, both
    measure it."""
    on = MatchWorld(preset=get_preset("medium", solver=solver), flags=0, goalkeeper=False)
    off = MatchWorld(preset=get_preset("medium", solver=solver), flags=0, goalkeeper=False,
                     diagnostics=False)
    for world in (on, off):
        world.set_wind((6.0, 0.0, 8.0))
        for _ in range(5):
            world.step()
    assert off.frame_stats["strain_structural"] == 1.0 == off.frame_stats["strain_shear"]
    assert on.frame_stats["strain_structural"] > 1.0
