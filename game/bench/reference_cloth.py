"""The cloth substep's kernels as they were before issue 19 (frozen): the reference the new
ones are measured against, side by side in one run (`python -m game.bench physics`), and
checked against in tests/physics/test_substep_kernels.py (same results to rounding).

Not used by the game. Only the names differ from the kernels in game/physics/kernels.py of
that time; self-contained, so numba's per-file cache of them stays true.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, uintp

RUN_CHUNK = 256


@njit(cache=True, error_model="numpy")
def old_vertex_normals(pos, tri, tri_runs, normals, work):
    """Area-weighted unit normals from the neighbouring triangles; zero where all collapsed.

    Triangles are taken run by run (cloth.index_runs: corners at fixed index offsets), a batch
    of cross products at a time, then added to the three corner ranges: straight-line loops
    over contiguous stretches that LLVM vectorises (the per-triangle scatter did not).
    error_model="numpy": a division never raises, so the loops have no exception branches.
    `work` is the cloth's (6, N) scratch: rows 0-2 positions, rows 3-5 the sums.
    """
    n = pos.shape[0]
    if n == 0:
        return
    x = work[0]
    y = work[1]
    z = work[2]
    sx = work[3]
    sy = work[4]
    sz = work[5]
    for i in range(n):
        x[i] = pos[i, 0]
        y[i] = pos[i, 1]
        z[i] = pos[i, 2]
        sx[i] = 0.0
        sy[i] = 0.0
        sz[i] = 0.0
    tmp = np.empty((3, RUN_CHUNK))
    tx = tmp[0]
    ty = tmp[1]
    tz = tmp[2]
    for r in range(tri_runs.shape[0]):
        first = tri_runs[r, 0]
        count = tri_runs[r, 1]
        a0 = tri[first, 0]
        ob = tri[first, 1] - a0
        oc = tri[first, 2] - a0
        done = 0
        while done < count:
            m = min(RUN_CHUNK, count - done)
            ia = a0 + done
            ib = ia + ob
            ic = ia + oc
            for t in range(m):
                a = uintp(ia + t)  # unsigned: no negative-index wraparound, so it vectorises
                b = uintp(ib + t)
                c = uintp(ic + t)
                e1x = x[b] - x[a]
                e1y = y[b] - y[a]
                e1z = z[b] - z[a]
                e2x = x[c] - x[a]
                e2y = y[c] - y[a]
                e2z = z[c] - z[a]
                tx[t] = e1y * e2z - e1z * e2y
                ty[t] = e1z * e2x - e1x * e2z
                tz[t] = e1x * e2y - e1y * e2x
            for corner in range(3):
                start = ia if corner == 0 else (ib if corner == 1 else ic)
                for t in range(m):
                    a = uintp(start + t)
                    sx[a] += tx[t]
                    sy[a] += ty[t]
                    sz[a] += tz[t]
            done += m
    for i in range(n):
        nx = sx[i]
        ny = sy[i]
        nz = sz[i]
        ln = math.sqrt(nx * nx + ny * ny + nz * nz)
        inv = 1.0 / ln
        # a collapsed neighbourhood (or NaN) gets no normal, hence no wind force
        ok = ln > 1e-8
        sx[i] = nx * inv if ok else 0.0
        sy[i] = ny * inv if ok else 0.0
        sz[i] = nz * inv if ok else 0.0
    for i in range(n):
        normals[i, 0] = sx[i]
        normals[i, 1] = sy[i]
        normals[i, 2] = sz[i]


@njit(cache=True, inline="always", error_model="numpy")
def air_force(c_wind, c_skin, nx, ny, nz, rx, ry, rz):
    """The air's force on one cloth mass, from the wind relative to it (r = u - v): the seed's
    normal term C_vi (n . r) n, and skin friction along the cloth, C_skin |r_t| r_t with
    r_t = r - (n . r) n (where n = 0, a collapsed neighbourhood, all of r counts as sliding)."""
    un = nx * rx + ny * ry + nz * rz
    tx = rx - un * nx
    ty = ry - un * ny
    tz = rz - un * nz
    fs = c_skin * math.sqrt(tx * tx + ty * ty + tz * tz)
    fw = c_wind * un
    return fw * nx + fs * tx, fw * ny + fs * ty, fw * nz + fs * tz


@njit(cache=True, error_model="numpy")
def old_forces_integrate(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
                           c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals):
    """One symplectic Euler step as the seed writes it: F(t) -> v(t+dt) -> P(t+dt).

    F = spring forces - K (l - l0 l/|l|) + mu g - C_dis v + C_vi [n . (u - v)] n
        + C_skin |w_t| w_t,  w_t = (u - v) - [n . (u - v)] n  (skin friction along the cloth).
    The normals n are the caller's (refreshed once per frame: they turn slowly, and a
    per-substep refresh cost as much as the spring forces).

    Springs go run by run (cloth.index_runs: a stretch of springs whose first ends are
    consecutive masses and whose second ends sit at one index offset, which is how a grid
    patch's springs are built): a batch of spring forces from contiguous stretches of the
    (6, N) scratch `work` (rows 0-2 positions, rows 3-5 force sums), then added to the first
    ends' range and taken from the second ends'. No scatter, no exception branches
    (error_model="numpy"), so LLVM vectorises sqrt and division; a force sum only sees its
    terms in another order than a spring-by-spring loop (rounding-level differences).
    """
    n = pos.shape[0]
    if n == 0:
        return
    x = work[0]
    y = work[1]
    z = work[2]
    fx = work[3]
    fy = work[4]
    fz = work[5]
    for i in range(n):
        x[i] = pos[i, 0]
        y[i] = pos[i, 1]
        z[i] = pos[i, 2]
        vx = vel[i, 0]
        vy = vel[i, 1]
        vz = vel[i, 2]
        nx = normals[i, 0]
        ny = normals[i, 1]
        nz = normals[i, 2]
        ax, ay, az = air_force(c_wind[i], c_skin[i], nx, ny, nz, wx - vx, wy - vy, wz - vz)
        cd = c_damp[i]
        fx[i] = ax - cd * vx
        fy[i] = ay - cd * vy - mass[i] * gravity
        fz[i] = az - cd * vz
    tmp = np.empty((3, RUN_CHUNK))
    tx = tmp[0]
    ty = tmp[1]
    tz = tmp[2]
    for r in range(spring_runs.shape[0]):
        first = spring_runs[r, 0]
        count = spring_runs[r, 1]
        a0 = springs[first, 0]
        offset = springs[first, 1] - a0
        done = 0
        while done < count:
            m = min(RUN_CHUNK, count - done)
            s0 = first + done
            i0 = a0 + done
            j0 = i0 + offset
            for t in range(m):
                i = uintp(i0 + t)  # unsigned: no negative-index wraparound, so it vectorises
                j = uintp(j0 + t)
                s = uintp(s0 + t)
                dx = x[i] - x[j]
                dy = y[i] - y[j]
                dz = z[i] - z[j]
                length = math.sqrt(dx * dx + dy * dy + dz * dz)
                c = -stiffness[s] * (1.0 - rest[s] / length)
                ok = length > 1e-12  # a collapsed (or NaN) spring has no direction: no force
                tx[t] = c * dx if ok else 0.0
                ty[t] = c * dy if ok else 0.0
                tz[t] = c * dz if ok else 0.0
            for t in range(m):
                i = uintp(i0 + t)
                fx[i] += tx[t]
                fy[i] += ty[t]
                fz[i] += tz[t]
            for t in range(m):
                j = uintp(j0 + t)
                fx[j] -= tx[t]
                fy[j] -= ty[t]
                fz[j] -= tz[t]
            done += m
    for i in range(n):
        w = inv_mass[i] * dt
        vx = vel[i, 0] + w * fx[i]
        vy = vel[i, 1] + w * fy[i]
        vz = vel[i, 2] + w * fz[i]
        vel[i, 0] = vx
        vel[i, 1] = vy
        vel[i, 2] = vz
        pos[i, 0] = x[i] + dt * vx
        pos[i, 1] = y[i] + dt * vy
        pos[i, 2] = z[i] + dt * vz


@njit(cache=True)
def old_provot_pass(pos, vel, inv_mass, springs, rest, max_len, n_constrained, inv_dt, fix_vel):
    """Provot's deformation constraint over springs [0, n_constrained), Gauss-Seidel order.

    A spring longer than its limit is shortened to exactly the limit, the two ends moving by
    shares of the excess proportional to their inverse masses (equal masses: half each, as
    Provot writes it; one end fixed, only the free end moves; both fixed, untouched), so the
    velocity correction moves no momentum out of a cloth's free masses (issue 15).
    Springs are visited in build order, which runs away from the pins (a flag's pole, the
    net's frame); a symmetric (forward/backward) sweep was tried and converged slower here.
    Returns the largest relative over-stretch seen before correcting (0 when all held).
    """
    worst = 0.0
    for s in range(n_constrained):
        i = springs[s, 0]
        j = springs[s, 1]
        dx = pos[j, 0] - pos[i, 0]
        dy = pos[j, 1] - pos[i, 1]
        dz = pos[j, 2] - pos[i, 2]
        length = math.sqrt(dx * dx + dy * dy + dz * dz)
        limit = max_len[s]
        if length > limit:
            wi = inv_mass[i]
            wj = inv_mass[j]
            if wi == 0.0 and wj == 0.0:
                continue
            excess = length - limit
            over = excess / rest[s]
            if over > worst:
                worst = over
            ux = dx / length
            uy = dy / length
            uz = dz / length
            mi = excess * (wi / (wi + wj))
            mj = excess * (wj / (wi + wj))
            pos[i, 0] += mi * ux
            pos[i, 1] += mi * uy
            pos[i, 2] += mi * uz
            pos[j, 0] -= mj * ux
            pos[j, 1] -= mj * uy
            pos[j, 2] -= mj * uz
            if fix_vel:
                vel[i, 0] += mi * ux * inv_dt
                vel[i, 1] += mi * uy * inv_dt
                vel[i, 2] += mi * uz * inv_dt
                vel[j, 0] -= mj * ux * inv_dt
                vel[j, 1] -= mj * uy * inv_dt
                vel[j, 2] -= mj * uz * inv_dt
    return worst


@njit(cache=True)
def old_provot_pass_runs(pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                         n_constrained, inv_dt, fix_vel):
    """old_provot_pass under the call of today's kernels.provot_pass (which takes the springs'
    runs); the old pass has no use for them. An adapter, not a change: the pass is as frozen."""
    return old_provot_pass(pos, vel, inv_mass, springs, rest, max_len, n_constrained, inv_dt,
                           fix_vel)


@njit(cache=True)
def old_forces_integrate_grid(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
                              nv, grid, c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work,
                              normals):
    """old_forces_integrate under the call of today's kernels.cloth_forces (which also takes
    Cloth.spring_grid); the old kernel has no use for it. An adapter, as above."""
    old_forces_integrate(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, c_wind,
                         c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals)


@njit(cache=True)
def old_constraint_pass(pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained,
                        nv, grid, inv_dt, fix_vel):
    """old_provot_pass under the call of today's kernels.constraint_pass (which also takes
    Cloth.spring_grid). An adapter, as above."""
    return old_provot_pass(pos, vel, inv_mass, springs, rest, max_len, n_constrained, inv_dt,
                           fix_vel)
