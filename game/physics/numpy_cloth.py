"""The cloth substep written in well-vectorised numpy (array slices, no np.add.at).

Not used by the game: it is the benchmark's comparison for the numba kernels and a cross-check
that the kernels compute the seed's forces (tests/physics/test_numpy_cloth.py). It works on a
rectangular grid (a flag made by `grid_cloth`) and does what `cloth_forces_integrate` does:
normals from the two triangles of every cell, gravity, viscous damping, viscous wind along the
normals, the three spring families, then symplectic Euler.
"""

from __future__ import annotations

import numpy as np

from game.physics.cloth import Cloth

# (offset along i, offset along j) of the second end of each family's springs, in the order
# cloth.patch_springs builds them: structural, shear, flexion
FAMILY_OFFSETS = (((1, 0), (0, 1)), ((1, 1), (-1, 1)), ((2, 0), (0, 2)))


def _ends(shape: tuple[int, int], di: int, dj: int) -> tuple[tuple[slice, slice], ...]:
    """Slices (a, b) of a grid so that b = a + (di, dj) for every spring of that direction."""
    nu, nv = shape
    if di >= 0:
        ai, bi = slice(0, nu - di), slice(di, nu)
    else:  # the shear spring [i+1, j] - [i, j+1]
        ai, bi = slice(-di, nu), slice(0, nu + di)
    return (ai, slice(0, nv - dj)), (bi, slice(dj, nv))


class NumpyCloth:
    """A grid cloth's state and per-direction spring constants as (nu, nv, ...) arrays."""

    def __init__(self, cloth: Cloth, shape: tuple[int, int]) -> None:
        self.shape = shape
        self.pos = cloth.positions.reshape(*shape, 3).copy()
        self.vel = cloth.velocities.reshape(*shape, 3).copy()
        self.mass = cloth.masses.reshape(shape)
        self.inv_mass = cloth.inv_mass.reshape(shape)[..., None]
        self.c_wind = cloth.wind_coefficient.reshape(shape)[..., None]
        self.c_damp = cloth.damping.reshape(shape)[..., None]
        self.force = np.zeros_like(self.pos)
        self.normals = np.zeros_like(self.pos)
        self.directions = []
        rest = cloth.rest_positions.reshape(*shape, 3)
        by_pair = {(int(i), int(j)): s for s, (i, j) in enumerate(cloth.springs)}
        ids = np.arange(shape[0] * shape[1]).reshape(shape)
        for family in FAMILY_OFFSETS:
            for di, dj in family:
                a, b = _ends(shape, di, dj)
                # look the springs up in the cloth so stiffness and rest length are the same
                index = np.vectorize(lambda p, q: by_pair.get((p, q), -1))(ids[a], ids[b])
                k = np.where(index >= 0, cloth.stiffness[index], 0.0)
                l0 = np.where(index >= 0, cloth.rest_length[index],
                              np.linalg.norm(rest[a] - rest[b], axis=-1))
                self.directions.append((a, b, k[..., None], l0[..., None]))

    def update_normals(self) -> None:
        p = self.pos
        a, b, c, d = p[:-1, :-1], p[1:, :-1], p[1:, 1:], p[:-1, 1:]
        n1 = np.cross(b - a, c - a)  # triangle (a, b, c)
        n2 = np.cross(c - a, d - a)  # triangle (a, c, d)
        n = self.normals
        n[:] = 0.0
        n[:-1, :-1] += n1 + n2
        n[1:, :-1] += n1
        n[1:, 1:] += n1 + n2
        n[:-1, 1:] += n2
        length = np.linalg.norm(n, axis=-1, keepdims=True)
        ok = length > 1e-8
        np.divide(n, np.where(ok, length, 1.0), out=n)
        n *= ok

    def substep(self, wind: np.ndarray, gravity: float, dt: float) -> None:
        """Forces at t, then v(t+dt) = v + dt F/m, then P(t+dt) = P + dt v(t+dt)."""
        p, v, f, n = self.pos, self.vel, self.force, self.normals
        rel = np.einsum("ijk,ijk->ij", n, wind - v)[..., None]
        np.multiply(self.c_wind * rel, n, out=f)
        f -= self.c_damp * v
        f[..., 1] -= self.mass * gravity
        for a, b, k, l0 in self.directions:
            d = p[a] - p[b]
            length = np.sqrt(np.einsum("ijk,ijk->ij", d, d))[..., None]
            force = -k * (1.0 - l0 / length) * d
            f[a] += force
            f[b] -= force
        v += (dt * self.inv_mass) * f
        p += dt * v
