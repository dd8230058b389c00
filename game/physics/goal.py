"""The regulation goal: posts and crossbar as capsules, the box net, and the two flags.

The net is four patches sharing edge masses: a roof from the crossbar back to a rear top bar,
a back wall from that bar down to the ground, and two sides. It is tied on along the posts,
the crossbar, the rear bar and the two rear corner stanchions, and pegged along the ground at
the back and sides.
"""

from __future__ import annotations

import math

import numpy as np

from game.physics.cloth import Cloth, ClothMaterial, build_cloth, grid_cloth
from game.physics.constants import (
    GOAL_HALF_WIDTH,
    GOAL_HEIGHT,
    NET_FRONT_Z,
    NET_GROUND_TIE,
    POST_RADIUS,
)
from game.physics.presets import PhysicsPreset

POST_NAMES = ("left post", "right post", "crossbar")


def goal_frame() -> np.ndarray:
    """(3, 7) capsules ax ay az bx by bz radius: left post, right post, crossbar.

    Inside edges at x = +-3.66, crossbar underside at 2.44; axes on the goal line z = 0. Post and
    bar capsules meet at the corner, so the junction is a smooth sphere with no gap.
    """
    x = GOAL_HALF_WIDTH + POST_RADIUS
    top = GOAL_HEIGHT + POST_RADIUS
    r = POST_RADIUS
    return np.array([
        [-x, 0.0, 0.0, -x, top, 0.0, r],
        [x, 0.0, 0.0, x, top, 0.0, r],
        [-x, top, 0.0, x, top, 0.0, r],
    ])


def net_material(preset: PhysicsPreset) -> ClothMaterial:
    return ClothMaterial(
        ea=(preset.net_ea_structural, preset.net_ea_shear, preset.net_ea_flexion),
        tau=(preset.tau_structural, preset.tau_shear, preset.tau_flexion),
        damping=preset.net_damping, wind=preset.net_wind, slack=preset.net_slack)


def build_net(preset: PhysicsPreset) -> Cloth:
    """The box net at the preset's mesh spacing (cells no larger than net_spacing)."""
    h = preset.net_spacing
    depth = preset.net_depth
    zf = NET_FRONT_Z
    nx = math.ceil(2 * GOAL_HALF_WIDTH / h)
    n1 = math.ceil((depth + zf) / h)  # roof cells (front tie to rear bar)
    n2 = math.ceil(GOAL_HEIGHT / h)  # back / side cells top to bottom
    xs = np.linspace(-GOAL_HALF_WIDTH, GOAL_HALF_WIDTH, nx + 1)
    roof_z = zf + (-depth - zf) * np.arange(n1 + 1) / n1
    back_y = GOAL_HEIGHT - (GOAL_HEIGHT - NET_GROUND_TIE) * np.arange(n2 + 1) / n2
    prof_y = np.concatenate([np.full(n1 + 1, GOAL_HEIGHT), back_y[1:]])
    prof_z = np.concatenate([roof_z, np.full(n2, -depth)])
    n_prof = n1 + n2 + 1
    main = np.zeros((nx + 1, n_prof, 3))
    main[..., 0] = xs[:, None]
    main[..., 1] = prof_y[None, :]
    main[..., 2] = prof_z[None, :]
    main_ids = np.arange((nx + 1) * n_prof).reshape(nx + 1, n_prof)
    positions = [main.reshape(-1, 3)]
    pinned = [np.zeros((nx + 1, n_prof), dtype=bool)]
    pinned[0][:, [0, n1, n1 + n2]] = True  # crossbar, rear bar, ground at the back
    pinned[0][[0, nx], n1:] = True  # the rear stanchions at the back corners
    patches = [main_ids]
    next_id = main_ids.size
    for edge in (0, nx):  # left side at x = -3.66, right side at +3.66
        ids = np.full((n1 + 1, n2 + 1), -1)
        ids[:, 0] = main_ids[edge, : n1 + 1]  # shared with the roof
        ids[n1, :] = main_ids[edge, n1:]  # shared with the back
        fresh = ids < 0
        count = int(fresh.sum())
        ids[fresh] = np.arange(next_id, next_id + count)
        next_id += count
        a, b = np.nonzero(fresh)
        side = np.zeros((count, 3))
        side[:, 0] = xs[edge]
        side[:, 1] = GOAL_HEIGHT - (GOAL_HEIGHT - NET_GROUND_TIE) * b / n2
        side[:, 2] = zf + (-depth - zf) * a / n1
        positions.append(side)
        pin = (a == 0) | (b == n2)  # tied to the post, pegged on the ground
        pinned.append(pin)
        patches.append(ids)
    pos = np.concatenate(positions)
    pin = np.concatenate([p.ravel() for p in pinned])
    node_mass = preset.net_node_mass * h / 0.12  # twine per node scales with the mesh
    masses = np.full(len(pos), node_mass)
    areas = np.full(len(pos), h * h)
    return build_cloth("net", pos, masses, pin, patches, net_material(preset), areas)


def flag_poles() -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Tops of the two flag poles, beside the goal (left at -x, right at +x)."""
    x = GOAL_HALF_WIDTH + 2.5
    return (-x, 2.6, 0.0), (x, 2.6, 0.0)


def build_flags(preset: PhysicsPreset, count: int) -> list[Cloth]:
    """Up to two flags, fixed along their poles, flying away from the goal."""
    material = ClothMaterial(
        ea=(preset.flag_ea_structural, preset.flag_ea_shear, preset.flag_ea_flexion),
        tau=(preset.tau_structural, preset.tau_shear, preset.tau_flexion),
        damping=preset.flag_damping, wind=preset.flag_wind,
        skin_friction=preset.flag_skin_friction)
    length, drop = preset.flag_size
    flags = []
    for side, (name, top) in enumerate(zip(("flag_left", "flag_right"), flag_poles(), strict=True)):
        if side >= count:
            break
        outward = -1.0 if side == 0 else 1.0
        origin = (top[0], top[1] - 0.1, top[2])
        flags.append(grid_cloth(name, origin, (outward * length, 0.0, 0.0), (0.0, -drop, 0.0),
                                preset.flag_cells, preset.flag_density, material))
    return flags
