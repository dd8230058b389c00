"""numba kernels: flat loops over contiguous float64 arrays, compiled once with cache=True.

Two entry points are called per frame: `cloth_frame` (a cloth on its own: the flags) and
game.physics.driver.match_frame (ball, net, posts, keeper together, because they touch),
which both solvers share and which is made of the pieces here. Both run all substeps of
a frame inside one call, so the Python around them never loops over particles or substeps.
No fastmath: it would delete the NaN checks and change results between machines.

Parameter vectors are float64 arrays indexed by the P_* / B_* / T_* / S_* constants below.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, uintp

from game.physics.cloth import (
    G_FORCE,
    G_INFO,
    G_LIMIT,
    G_OTHER,
    G_POS,
    G_REST,
    G_STEPS,
    G_STIFF,
    GRID_DIRECTIONS,
    INFO_OTHER,
    INFO_PATCHES,
    INFO_STEPS,
    INFO_TABLE,
)
from game.physics.kernel_cache import ensure_fresh

ensure_fresh()  # before any kernel of this module loads its cached machine code

# --- match parameters (prm) -----------------------------------------------------------------
P_GRAVITY = 0  # m/s^2 (positive number, acts along -y)
P_WIND = 1  # 3 entries: wind velocity u
P_ITERATIONS = 4
P_DELTA = 5  # the seed's contact gap delta
P_PROVOT_VEL = 6  # 1.0: the constraint also corrects velocities
P_RADIUS = 7
P_MASS = 8
P_DRAG_K = 9  # 0.5 rho Cd A
P_LIFT_K = 10  # 0.5 rho A
P_LIFT_SLOPE = 11
P_LIFT_MAX = 12
P_SPIN_TAU = 13
P_E_GROUND = 14
P_MU_GROUND = 15
P_ROLL = 16
P_E_POST = 17
P_E_KEEPER = 18
P_MU_KEEPER = 19
P_CATCH_SPEED = 20
P_BALL_TIME = 21  # ball time scale (slow-motion power)
P_BALL_ACTIVE = 22  # 1.0 once kicked
P_INERTIA = 23
P_LINE_BACK = 24  # z of the goal line's back edge
P_HALF_WIDTH = 25
P_HEIGHT = 26
P_FRAME_DT = 27
P_NET_FRICTION = 28  # share of the ball's sliding speed the taut net takes per reaction
P_PUSH_LIMIT = 29  # most the reaction may move the ball in one round (m)
P_TOLERANCE = 30  # rounds stop once no spring is over its limit by more than this share
P_DIAGNOSTICS = 31  # 1.0: measure the strain of every constrained spring at the end of a frame
P_STRAIN_ROUNDS = 32  # most extra constraint-only rounds when the rounds left it over the bound
P_STRAIN_TOLERANCE = 33  # ...which stop once no spring is over its limit by more than this share
P_STRAIN_ROUNDS_END = 34  # most of them at the last substep of a frame
P_NET_MU = 35  # Coulomb friction coefficient of the ball on the twine (net_ball_collide)
P_NET_TAUT = 36  # share of a tether's length at which a held mass is taut to the frame
P_NET_HOLD_DEPTH = 37  # a held mass deeper than this inside the ball: the net holds like a wall
N_PARAMS = 38

# --- ball state (ball) ----------------------------------------------------------------------
B_POS = 0  # 3
B_VEL = 3  # 3
B_SPIN = 6  # 3 (rad/s, world frame)
B_CAUGHT = 9  # part index holding the ball, -1 if free
B_HOLD_T = 10  # segment parameter of the hold point
B_HOLD = 11  # 3: offset of the ball centre from the hold point
B_IN_NET = 14  # time of the last ball-net contact (for the "net" event)
B_ON_KEEPER = 15
B_ON_GROUND = 16
B_ON_POST = 17
N_BALL = 18

# --- kick tracking (track) ------------------------------------------------------------------
T_CROSSED = 0  # 1.0 once the centre crossed the plane z = 0 (from the pitch side)
T_CROSS_X = 1
T_CROSS_Y = 2
T_CROSS_TIME = 3
T_GOAL_TIME = 4  # whole ball over the line between posts and under the bar (-1: not yet)
T_KEEPER_TIME = 5
T_POST_TIME = 6
T_POST_PART = 7  # 0 left post, 1 right post, 2 crossbar
T_CATCH_TIME = 8
T_IN_MOUTH = 9  # 1.0 if the crossing was inside the mouth
N_TRACK = 10

# --- per-frame stats (stats) ----------------------------------------------------------------
S_STRAIN_STRUCT = 0  # largest L / l0 of structural springs at the end of the frame
S_STRAIN_SHEAR = 1
S_PENETRATION = 2  # largest depth of a net mass inside the ball after the reaction (m)
S_CONSTRAINT_RES = 3  # largest relative over-stretch left by the last constraint pass
S_EVENTS = 4  # number of rows written to events
S_CONTACT_SUBSTEPS = 5  # substeps with ball-net contact
S_FINITE = 6  # 1.0 if every cloth position and velocity is finite after the frame
S_HELD_DEPTH = 7  # deepest mass the constraint held inside the ball before the reaction (m)
S_BOUND_ROUNDS = 8  # extra constraint-only rounds this frame took to hold the bound (hold_bound)
S_E_CONTACT = 9  # J the ball-net contact impulses dissipated this frame (net_ball_collide)
# the energy ledger (driver.match_frame, with P_DIAGNOSTICS on and the ball near the net): J of
# mechanical energy (ball and net kinetic, net elastic, both gravitational) each stage removed
S_LEDGER_DAMPING = 10  # the net's forces: viscous damping and air (cloth_forces / predict)
S_LEDGER_CONSTRAINT = 11  # Provot / tethers (springs), the position solve (XPBD)
S_LEDGER_CONTACT = 12  # ball-net impulses, and the taut net's reaction
S_LEDGER_OTHER = 13  # the ball's air, ground, posts and keeper; the net on the ground
S_LEDGER_ON = 14  # 1.0 when this frame kept the ledger
S_LEDGER_BALL0 = 15  # the ball's kinetic energy at the frame's start (J)
S_LEDGER_BALL1 = 16  # ... at its end
S_LEDGER_NET0 = 17  # the net's kinetic + elastic energy at the frame's start (J)
S_LEDGER_NET1 = 18  # ... at its end
S_LEDGER_PE0 = 19  # ball + net gravitational energy at the frame's start (J)
S_LEDGER_PE1 = 20  # ... at its end
N_STATS = 21

# event kinds (rows of events: kind, time, speed)
EV_POST = 1.0
EV_NET = 2.0
EV_KEEPER = 3.0
EV_CATCH = 4.0
EV_GROUND = 5.0


RUN_CHUNK = 256  # items per vectorised batch of a run: the batch's scratch stays in L1

# how a frame's cloth gives its springs (Cloth.spring_grid), as a constant the frame kernels
# pass down (forces_path, provot_path, hold_bound): numba prunes a branch on constants before
# typing it, so each frame compiles only its cloth's path (issue 19, the cold start; a branch
# on an argument's value, or on `grid is None` for an array, would type and compile them all)
RUNS = 0  # springs run by run (cloth_forces_integrate, provot_pass): no grid layout
ONE_PATCH = 1  # one grid patch (a flag, the bench cloth): grid_forces_integrate, grid_provot_pass
PATCHES = 2  # several grid patches (the net): grid_forces_integrate, patch_provot_pass
# the kernels here a springs game never compiles (its frames' kinds and driver.NO_LEDGER prune
# them; tests/physics/test_compiled_paths.py checks): a cold start's progress counts without them
NOT_IN_A_GAME = ("runs_frame", "patches_frame", "cloth_forces_integrate", "provot_pass", "book",
                 "mechanical_energy")


@njit(cache=True, inline="always")
def add_range(total, start, part, m):
    """total[start:start + m] += part[:m]. One array written, one read, one loop: LLVM needs a
    single overlap check to vectorise it (the three components in one loop needed more checks
    than it makes, and stayed scalar: issue 19)."""
    for t in range(m):
        total[uintp(start + t)] += part[t]


@njit(cache=True, inline="always")
def sub_range(total, start, part, m):
    """total[start:start + m] -= part[:m] (see add_range)."""
    for t in range(m):
        total[uintp(start + t)] -= part[t]


@njit(cache=True)
def grid_columns(n, tri, tri_runs):
    """The number of masses per column nv if the triangles are exactly one grid patch of
    n = nu x nv masses as cloth.patch_triangles builds it (mass i nv + j; the (a, b, c) =
    ([i,j], [i+1,j], [i+1,j+1]) triangles of every cell, then the (a, c, d) = ([i,j],
    [i+1,j+1], [i,j+1]) ones), each column of cells one run of at most RUN_CHUNK; else 0.

    A run fixes its triangles (cloth.index_runs: every corner goes up by one along it), so
    checking the runs' starts, lengths and corner offsets checks every triangle."""
    runs = tri_runs.shape[0]
    if runs == 0 or runs % 2 != 0:
        return 0
    cols = runs // 2  # nu - 1 columns of cells
    nv = tri[tri_runs[0, 0], 1] - tri[tri_runs[0, 0], 0]
    if nv < 2 or nv - 1 > RUN_CHUNK or n != (cols + 1) * nv:
        return 0
    if tri.shape[0] != 2 * cols * (nv - 1):
        return 0
    for r in range(runs):
        first = tri_runs[r, 0]
        if tri_runs[r, 1] != nv - 1 or first != r * (nv - 1):
            return 0
        a = tri[first, 0]
        ob = tri[first, 1] - a
        oc = tri[first, 2] - a
        if a != (r % cols) * nv:
            return 0
        if r < cols and (ob != nv or oc != nv + 1):
            return 0
        if r >= cols and (ob != nv + 1 or oc != 1):
            return 0
    return nv


@njit(cache=True, inline="always", error_model="numpy")
def unit_normal(nx, ny, nz):
    """A sum of cross products made a unit normal; a collapsed neighbourhood (or NaN) gets
    none (zero), hence no wind force."""
    ln = math.sqrt(nx * nx + ny * ny + nz * nz)
    inv = 1.0 / ln
    ok = ln > 1e-8
    return (nx * inv if ok else 0.0), (ny * inv if ok else 0.0), (nz * inv if ok else 0.0)


@njit(cache=True, error_model="numpy")
def grid_normal_sums(n, nv, x, y, z, sx, sy, sz):
    """vertex_normals' unit normals (sx, sy, sz) for one grid patch (grid_columns), their
    sums gathered from the neighbouring cells instead of scattered from the triangles (and
    normalised in the same pass, by the same unit_normal). First one loop over the cells [i, j]
    (corner a = i nv + j) computes both triangles' cross products into an array of this
    call's own (cell a at pad + a; LLVM then knows nothing else writes it and vectorises the
    loop); the j = nv - 1 entries are no cells and are set to zero, as are the pads before
    the first column and from the last one on. Then each mass adds its six triangles in the
    order the run-by-run scatter does (the (a, b, c) triangles' runs first, column after
    column, and in a run the a, b, c corners' ranges in turn): [i-1,j] as b, [i-1,j-1] as c,
    [i,j] as a, then [i-1,j-1] as c, [i,j] as a, [i,j-1] as d; a missing cell adds +0.0,
    which changes no sum (a sum from +0.0 is never -0.0). So the sums are the scatter's bit
    for bit, with no read-modify-write of the sums."""
    nu = n // nv
    pad = nv + 1
    w = n + pad
    last = (nu - 1) * nv  # the first mass of the last column: no cells from it on
    cells = np.empty(6 * w)  # rows (a, b, c) x, y, z then (a, c, d) x, y, z
    for r in range(6):
        for t in range(pad):
            cells[uintp(r * w + t)] = 0.0
        for t in range(last, n):
            cells[uintp(r * w + pad + t)] = 0.0
    for t in range(last):
        a = uintp(t)  # indices unsigned: no negative-index wraparound, so it vectorises
        b = uintp(t + nv)
        c = uintp(t + nv + 1)  # for j = nv - 1 the next column's first mass: set to 0 below
        d = uintp(t + 1)
        k = uintp(pad + t)
        e1x = x[b] - x[a]
        e1y = y[b] - y[a]
        e1z = z[b] - z[a]
        e2x = x[c] - x[a]
        e2y = y[c] - y[a]
        e2z = z[c] - z[a]
        cells[k] = e1y * e2z - e1z * e2y
        cells[k + uintp(w)] = e1z * e2x - e1x * e2z
        cells[k + uintp(2 * w)] = e1x * e2y - e1y * e2x
        e1x = x[c] - x[a]
        e1y = y[c] - y[a]
        e1z = z[c] - z[a]
        e2x = x[d] - x[a]
        e2y = y[d] - y[a]
        e2z = z[d] - z[a]
        cells[k + uintp(3 * w)] = e1y * e2z - e1z * e2y
        cells[k + uintp(4 * w)] = e1z * e2x - e1x * e2z
        cells[k + uintp(5 * w)] = e1x * e2y - e1y * e2x
    for i in range(nu - 1):
        for r in range(6):
            cells[uintp(r * w + pad + i * nv + nv - 1)] = 0.0
    for t in range(n):  # each mass's sum, made a unit normal here (one pass fewer)
        k = uintp(pad + t)
        m = uintp(t)
        b = k - uintp(nv)  # cell [i-1, j]
        c = b - uintp(1)  # cell [i-1, j-1]
        d = k - uintp(1)  # cell [i, j-1]
        w1 = uintp(w)
        w3 = uintp(3 * w)
        nx = (((((0.0 + cells[b]) + cells[c]) + cells[k]) + cells[c + w3]) + cells[k + w3]) \
            + cells[d + w3]
        b += w1
        c += w1
        d += w1
        k += w1
        ny = (((((0.0 + cells[b]) + cells[c]) + cells[k]) + cells[c + w3]) + cells[k + w3]) \
            + cells[d + w3]
        b += w1
        c += w1
        d += w1
        k += w1
        nz = (((((0.0 + cells[b]) + cells[c]) + cells[k]) + cells[c + w3]) + cells[k + w3]) \
            + cells[d + w3]
        sx[m], sy[m], sz[m] = unit_normal(nx, ny, nz)


@njit(cache=True, error_model="numpy")
def vertex_normals(pos, tri, tri_runs, normals, work):
    """Area-weighted unit normals from the neighbouring triangles; zero where all collapsed.

    The sums of the triangles' cross products come from grid_normal_sums when the triangles
    are one grid patch (grid_columns: a flag, the bench cloth), else they are scattered from
    the triangles run by run (the net's patches); both give the same sums bit for bit.
    error_model="numpy": a division never raises, so the loops have no exception branches.
    `work` is the cloth's (6, N) scratch: rows 0-2 positions, rows 3-5 the sums.
    Positions and normals are read and written through flat views (element 3 i + c): the
    stride is then a constant and the copy loops vectorise (an (N, 3) row stride is a
    run-time number to LLVM, so `pos[i, 0]` loops stayed scalar; issue 19).
    """
    n = pos.shape[0]
    if n == 0:
        return
    p = pos.reshape(-1)
    out = normals.reshape(-1)
    x = work[0]
    y = work[1]
    z = work[2]
    sx = work[3]
    sy = work[4]
    sz = work[5]
    for i in range(n):
        k = uintp(3 * i)
        x[i] = p[k]
        y[i] = p[k + 1]
        z[i] = p[k + 2]
    nv = grid_columns(n, tri, tri_runs)
    if nv > 0:
        grid_normal_sums(n, nv, x, y, z, sx, sy, sz)
    else:
        # any triangles: run by run (cloth.index_runs: corners at fixed index offsets), a
        # batch of cross products at a time, then added to the three corner ranges:
        # straight-line loops over contiguous stretches that LLVM vectorises (a per-triangle
        # scatter did not; the same loops in a function of their own ran 1.5x slower)
        for i in range(n):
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
                for start in (ia, ib, ic):
                    add_range(sx, start, tx, m)
                    add_range(sy, start, ty, m)
                    add_range(sz, start, tz, m)
                done += m
        for i in range(n):
            sx[i], sy[i], sz[i] = unit_normal(sx[i], sy[i], sz[i])
    for i in range(n):  # a loop of its own: with the selects above it stayed scalar
        k = uintp(3 * i)
        out[k] = sx[i]
        out[k + 1] = sy[i]
        out[k + 2] = sz[i]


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
def cloth_forces_integrate(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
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
    The per-mass loops read and write positions, velocities and normals through flat views
    (element 3 i + c, a constant stride), so they vectorise too (issue 19: they were scalar
    and cost a third of the step).
    """
    n = pos.shape[0]
    if n == 0:
        return
    p = pos.reshape(-1)
    v = vel.reshape(-1)
    nr = normals.reshape(-1)
    x = work[0]
    y = work[1]
    z = work[2]
    fx = work[3]
    fy = work[4]
    fz = work[5]
    for i in range(n):
        k = uintp(3 * i)
        x[i] = p[k]
        y[i] = p[k + 1]
        z[i] = p[k + 2]
        vx = v[k]
        vy = v[k + 1]
        vz = v[k + 2]
        ax, ay, az = air_force(c_wind[i], c_skin[i], nr[k], nr[k + 1], nr[k + 2],
                               wx - vx, wy - vy, wz - vz)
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
            add_range(fx, i0, tx, m)
            sub_range(fx, j0, tx, m)
            add_range(fy, i0, ty, m)
            sub_range(fy, j0, ty, m)
            add_range(fz, i0, tz, m)
            sub_range(fz, j0, tz, m)
            done += m
    for i in range(n):
        w = inv_mass[i] * dt
        k = uintp(3 * i)
        vx = v[k] + w * fx[i]
        vy = v[k + 1] + w * fy[i]
        vz = v[k + 2] + w * fz[i]
        v[k] = vx
        v[k + 1] = vy
        v[k + 2] = vz
        p[k] = x[i] + dt * vx
        p[k + 1] = y[i] + dt * vy
        p[k + 2] = z[i] + dt * vz


GRID_BLOCK = 256  # masses per block of grid_patch_step: its springs' forces stay in L1


@njit(cache=True, error_model="numpy")
def grid_forces_integrate(pos, vel, inv_mass, mass, grid, c_wind, c_skin, c_damp, wx, wy, wz,
                          gravity, dt, work, normals):
    """cloth_forces_integrate for a cloth made of grid patches (a flag or the bench cloth: one;
    the net: four, joined at seams), its springs in cloth.patch_layout's layout `grid`: the
    same forces and the same symplectic Euler step, each patch's springs gathered per mass
    (grid_patch_step) instead of scattered per spring.

    First the springs in no patch's grid (the net's seams: rows G_OTHER..) add their forces
    spring by spring into work rows 0-2 (zero elsewhere), from the positions before any mass
    moves; then grid_patch_step gives each patch's masses (in index order) their air,
    damping, gravity, seam and spring forces and their step. A patch's gather reads only its
    own masses' copied positions, so a patch moving its masses leaves the next one's forces as
    they were. Each spring's force on a mass is the very number cloth_forces_integrate adds;
    only the order of a mass's terms differs, so the results differ from it by rounding only
    (tests/physics/test_substep_kernels.py bounds it).
    """
    n = pos.shape[0]
    if n == 0:
        return
    p = pos.reshape(-1)
    v = vel.reshape(-1)
    nr = normals.reshape(-1)
    info = grid[G_INFO]
    others = int(info[INFO_OTHER])
    ex = work[0]  # the seams' spring forces per mass
    ey = work[1]
    ez = work[2]
    if others > 0:
        for i in range(n):
            ex[i] = 0.0
            ey[i] = 0.0
            ez[i] = 0.0
        ends_i = grid[G_OTHER]
        ends_j = grid[G_OTHER + 1]
        other_k = grid[G_OTHER + 2]
        other_l = grid[G_OTHER + 3]
        for e in range(others):
            i = int(ends_i[e])
            j = int(ends_j[e])
            k = 3 * i
            m = 3 * j
            dx = p[k] - p[m]
            dy = p[k + 1] - p[m + 1]
            dz = p[k + 2] - p[m + 2]
            length = math.sqrt(dx * dx + dy * dy + dz * dz)
            if length > 1e-12:  # a collapsed (or NaN) spring has no direction: no force
                c = -other_k[e] * (1.0 - other_l[e] / length)
                ex[i] += c * dx
                ex[j] -= c * dx
                ey[i] += c * dy
                ey[j] -= c * dy
                ez[i] += c * dz
                ez[j] -= c * dz
    fx = work[3]
    fy = work[4]
    fz = work[5]
    for q in range(int(info[INFO_PATCHES])):
        # the patch's own stretch of each per-mass array: its masses then count from 0
        a = int(info[INFO_TABLE + 4 * q])
        b = a + int(info[INFO_TABLE + 4 * q + 1])
        grid_patch_step(p[3 * a:3 * b], v[3 * a:3 * b], nr[3 * a:3 * b], inv_mass[a:b],
                        mass[a:b], c_wind[a:b], c_skin[a:b], c_damp[a:b], wx, wy, wz, gravity,
                        dt, int(info[INFO_TABLE + 4 * q + 2]), int(info[INFO_TABLE + 4 * q + 3]),
                        grid, fx[a:b], fy[a:b], fz[a:b], others > 0, ex[a:b], ey[a:b],
                        ez[a:b])


@njit(cache=True, error_model="numpy")
def grid_patch_step(p, v, nr, inv_mass, mass, c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt,
                    nv, column, grid, fx, fy, fz, seams, ex, ey, ez):
    """The forces and the step of one grid patch's masses (grid_forces_integrate; the arrays
    are the patch's stretches: its mass m is element m of the per-mass arrays and elements
    3 m + c of the flat p, v and nr, and sits in layout column `column` + m).

    The positions are copied to the layout's rows G_POS and the air, damping and gravity
    (plus, with `seams`, the seams' forces ex, ey, ez) go to fx, fy, fz; a patch with no skin
    friction takes a loop without it (no square root per mass; the same force, bar the sign
    of a zero). Then block by block of GRID_BLOCK masses (in index order): each spring's force
    on its lower end, c d with c = -k (1 - l0 / l), goes to the rows G_FORCE at that end (one
    unit-stride loop per direction, sqrt and division vectorised); each mass adds, component
    by component, the forces of the six springs it starts and, negated, of the six that end at
    it (their lower ends sit behind it in index order: in this block or an earlier one): -(c d)
    is exactly c (-d), so the sum is the per-spring one bit for bit. Then, over the whole patch
    from its first mass (per block the interleaved stores stayed scalar), the step. A missing
    spring (the patch's edge, the pins' own springs, the pads before and after the patch) has
    stiffness 0 and adds a zero; the pads' force rows are never written and stay zero.
    """
    count = inv_mass.shape[0]
    w = grid.shape[1]
    stiff = grid[G_STIFF:G_STIFF + 6].reshape(-1)  # [d w + column]: the spring along d
    rest = grid[G_REST:G_REST + 6].reshape(-1)
    force = grid[G_FORCE:G_FORCE + 18].reshape(-1)  # [(6 c + d) w + column]: component c
    x = grid[G_POS]
    y = grid[G_POS + 1]
    z = grid[G_POS + 2]
    skin = False  # any skin friction (a flag's)? The net and the bench cloth have none
    for i in range(count):
        skin |= c_skin[i] != 0.0
    # two whole loops on purpose: a branch on the skin inside one loop kept it scalar (forces
    # 74 against 66 us on the bench cloth), and a function for the shared lines would pass
    # numba's reference-counted arrays (see provot_runs)
    if skin:
        for i in range(count):
            k = uintp(3 * i)
            a = uintp(column + i)
            x[a] = p[k]
            y[a] = p[k + 1]
            z[a] = p[k + 2]
            vx = v[k]
            vy = v[k + 1]
            vz = v[k + 2]
            ax, ay, az = air_force(c_wind[i], c_skin[i], nr[k], nr[k + 1], nr[k + 2],
                                   wx - vx, wy - vy, wz - vz)
            cd = c_damp[i]
            fx[i] = ax - cd * vx
            fy[i] = ay - cd * vy - mass[i] * gravity
            fz[i] = az - cd * vz
    else:
        for i in range(count):
            k = uintp(3 * i)
            a = uintp(column + i)
            x[a] = p[k]
            y[a] = p[k + 1]
            z[a] = p[k + 2]
            vx = v[k]
            vy = v[k + 1]
            vz = v[k + 2]
            nx = nr[k]
            ny = nr[k + 1]
            nz = nr[k + 2]
            fw = c_wind[i] * (nx * (wx - vx) + ny * (wy - vy) + nz * (wz - vz))
            cd = c_damp[i]
            fx[i] = fw * nx - cd * vx
            fy[i] = fw * ny - cd * vy - mass[i] * gravity
            fz[i] = fw * nz - cd * vz
    if seams:
        for i in range(count):
            fx[i] += ex[i]
            fy[i] += ey[i]
            fz[i] += ez[i]
    o0 = GRID_DIRECTIONS[0][0] * nv + GRID_DIRECTIONS[0][1]
    o1 = GRID_DIRECTIONS[1][0] * nv + GRID_DIRECTIONS[1][1]
    o2 = GRID_DIRECTIONS[2][0] * nv + GRID_DIRECTIONS[2][1]
    o3 = GRID_DIRECTIONS[3][0] * nv + GRID_DIRECTIONS[3][1]
    o4 = GRID_DIRECTIONS[4][0] * nv + GRID_DIRECTIONS[4][1]
    o5 = GRID_DIRECTIONS[5][0] * nv + GRID_DIRECTIONS[5][1]
    w6 = 6 * w
    for m0 in range(0, count, GRID_BLOCK):
        m1 = min(count, m0 + GRID_BLOCK)
        for d in range(len(GRID_DIRECTIONS)):
            o = GRID_DIRECTIONS[d][0] * nv + GRID_DIRECTIONS[d][1]
            row = d * w + column
            for i in range(m0, m1):
                a = uintp(column + i)
                b = uintp(column + i + o)  # past the patch's last mass: the pad (stiffness 0)
                s = uintp(row + i)
                dx = x[a] - x[b]
                dy = y[a] - y[b]
                dz = z[a] - z[b]
                length = math.sqrt(dx * dx + dy * dy + dz * dz)
                c = -stiff[s] * (1.0 - rest[s] / length)
                ok = length > 1e-12  # a collapsed (or NaN) spring has no direction: no force
                c = c if ok else 0.0
                force[s] = c * dx
                force[s + uintp(w6)] = c * dy
                force[s + uintp(2 * w6)] = c * dz
        for r in range(3):  # component by component: x, y, z
            f = fx if r == 0 else (fy if r == 1 else fz)
            base = r * w6 + column
            for i in range(m0, m1):
                t = uintp(base + i)
                # the springs mass i starts (their force on it as stored), then the ones that
                # end at it (their lower ends behind it: this block or an earlier one; before
                # the patch's first mass the pad's zeros), whose force on it is the stored
                # one negated: -(c dx) is exactly c (-dx), so the sum is the per-spring one's
                own = (((force[t] + force[t + uintp(w)])
                        + (force[t + uintp(2 * w)] + force[t + uintp(3 * w)]))
                       + (force[t + uintp(4 * w)] + force[t + uintp(5 * w)]))
                end = (((force[t - uintp(o0)] + force[t + uintp(w - o1)])
                        + (force[t + uintp(2 * w - o2)] + force[t + uintp(3 * w - o3)]))
                       + (force[t + uintp(4 * w - o4)] + force[t + uintp(5 * w - o5)]))
                m = uintp(i)
                f[m] = f[m] + (own - end)
    # the step, once every block's sums are in: one loop over the patch from its first mass
    # (per block, from m0, the interleaved stores stayed scalar)
    for i in range(count):
        k = uintp(3 * i)
        a = uintp(column + i)
        step = inv_mass[i] * dt
        vx = v[k] + step * fx[i]
        vy = v[k + 1] + step * fy[i]
        vz = v[k + 2] + step * fz[i]
        v[k] = vx
        v[k + 1] = vy
        v[k + 2] = vz
        p[k] = x[a] + dt * vx
        p[k + 1] = y[a] + dt * vy
        p[k + 2] = z[a] + dt * vz


@njit(cache=True, inline="always")
def forces_path(kind, pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, grid,
                c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals):
    """One symplectic Euler step of a cloth whose springs come as `kind` (a constant: RUNS,
    ONE_PATCH, PATCHES): cloth_forces_integrate run by run, else grid_forces_integrate over
    the layout `grid` (Cloth.spring_grid: a flag, the net)."""
    if kind == RUNS:
        cloth_forces_integrate(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
                               c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals)
    else:
        grid_forces_integrate(pos, vel, inv_mass, mass, grid, c_wind, c_skin, c_damp, wx, wy,
                              wz, gravity, dt, work, normals)


@njit(cache=True, inline="always")
def cloth_forces(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, nv, grid,
                 c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals):
    """forces_path chosen at run time from Cloth.spring_grid's (nv, grid): run by run when
    `grid` is None (for the tests and benches that call the paths from Python; the frames
    pass their constant kind). (nv, the one patch's nv, is constraint_pass's.)"""
    if grid is None:
        forces_path(RUNS, pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, grid,
                    c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals)
    else:
        forces_path(PATCHES, pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
                    grid, c_wind, c_skin, c_damp, wx, wy, wz, gravity, dt, work, normals)


NEAR_LIMIT = 1.0 - 1e-12  # the squared-length pre-check's margin (far above its rounding)


CHECK_CHUNK = 128  # springs per vectorised search of provot_pass (32 to 256 measured alike)


@njit(cache=True, inline="always", error_model="numpy")
def provot_share(dx, dy, dz, limit, wi, wj):
    """Provot's correction of one spring (d its second end minus its first, the ends' inverse
    masses wi, wj): (whether it is corrected, the excess over the limit, the shares mi, mj
    of the excess the two ends move by, the unit direction u). Corrected when longer than
    the limit (tested on the squared length first) and not pinned at both ends. Scalars
    only: numba passes no arrays, so the call costs nothing once inlined."""
    d2 = dx * dx + dy * dy + dz * dz
    if not d2 > limit * limit * NEAR_LIMIT:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    length = math.sqrt(d2)
    if not length > limit or (wi == 0.0 and wj == 0.0):
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    excess = length - limit
    if wi == wj:  # equal masses: x / (x + x) is 0.5 exactly, no division
        mi = 0.5 * excess
        mj = mi
    elif wi == 0.0:  # a pinned end: the free one takes it all (wj / wj is 1)
        mi = 0.0
        mj = excess
    elif wj == 0.0:
        mi = excess
        mj = 0.0
    else:
        mi = excess * (wi / (wi + wj))
        mj = excess * (wj / (wi + wj))
    return True, excess, mi, mj, dx / length, dy / length, dz / length


@njit(cache=True, error_model="numpy")
def provot_pass(pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained, inv_dt,
                fix_vel):
    """Provot's deformation constraint over springs [0, n_constrained), Gauss-Seidel order.

    A spring longer than its limit is shortened to exactly the limit, the two ends moving by
    shares of the excess proportional to their inverse masses (equal masses: half each, as
    Provot writes it; one end fixed, only the free end moves; both fixed, untouched), so the
    velocity correction moves no momentum out of a cloth's free masses (issue 15).
    Springs are visited in build order, which runs away from the pins (a flag's pole, the
    net's frame); a symmetric (forward/backward) sweep was tried and converged slower here.

    Issue 19: most springs hold, and they are let go on their squared length against the
    squared limit (a margin wide of its rounding); only the rest take the square root and the
    exact test; equal or pinned ends share the excess without a division. The springs go run
    by run (cloth.index_runs), CHECK_CHUNK at a time: one vectorised loop finds the first
    spring of the chunk whose squared length passes that first test, from the positions as
    they are now; the springs before it hold (the spring-by-spring pass would let them go
    untouched), that one is tested and corrected as the spring-by-spring pass did, and the
    search starts again after it, from the positions as that spring left them. So every
    spring is tested on exactly the positions the spring-by-spring pass showed it, by the
    same code: the same result bit for bit. (Giving the whole chunk to the scalar loop on a
    hit cost more than it saved: a correction pushes neighbours in later chunks over their
    limits too.) Positions and velocities go through flat views (element 3 i + c).
    Returns the largest relative over-stretch seen before correcting (0 when all held).
    """
    # np.intp(0), not 0: a literal would compile provot_runs a second time (issue 19)
    return provot_runs(pos.reshape(-1), vel.reshape(-1), inv_mass, springs, spring_runs, rest,
                       max_len, np.intp(0), np.intp(0), n_constrained, inv_dt, fix_vel)


@njit(cache=True, error_model="numpy")
def provot_runs(p, v, inv_mass, springs, spring_runs, rest, max_len, run, start, stop, inv_dt,
                fix_vel):
    """provot_pass's search and corrections over springs [start, stop) only, from run `run`
    (the one holding spring `start`) on; p and v flat. Returns the largest relative
    over-stretch seen before correcting (0 when all held)."""
    worst = 0.0
    for r in range(run, spring_runs.shape[0]):
        first = spring_runs[r, 0]
        if first >= stop:
            break
        count = min(spring_runs[r, 1], stop - first)
        a0 = springs[first, 0]
        offset = springs[first, 1] - a0
        done = max(0, start - first)
        while done < count:
            m = min(CHECK_CHUNK, count - done)
            s0 = first + done
            i0 = 3 * (a0 + done)
            j0 = i0 + 3 * offset
            t0 = 0
            while t0 < m:
                hit = m  # the first spring from t0 on that passes the first test
                for t in range(t0, m):
                    i = i0 + 3 * t
                    j = j0 + 3 * t
                    # unsigned indices: no negative-index wraparound, so the loads vectorise
                    dx = p[uintp(j)] - p[uintp(i)]
                    dy = p[uintp(j + 1)] - p[uintp(i + 1)]
                    dz = p[uintp(j + 2)] - p[uintp(i + 2)]
                    limit = max_len[uintp(s0 + t)]
                    near = dx * dx + dy * dy + dz * dz > limit * limit * NEAR_LIMIT
                    hit = min(hit, t if near else m)
                if hit == m:
                    break
                t0 = hit + 1
                # spring s is tested and corrected exactly as the spring-by-spring pass did
                # (written out here: a function call per spring costs numba's reference
                # counting of its six arrays, 10x the pass, even when inlined)
                s = s0 + hit
                a = springs[s, 0]
                b = springs[s, 1]
                i = 3 * a
                j = 3 * b
                dx = p[j] - p[i]
                dy = p[j + 1] - p[i + 1]
                dz = p[j + 2] - p[i + 2]
                fixes, excess, mi, mj, ux, uy, uz = provot_share(dx, dy, dz, max_len[s],
                                                                 inv_mass[a], inv_mass[b])
                if not fixes:
                    continue
                over = excess / rest[s]
                if over > worst:
                    worst = over
                p[i] += mi * ux
                p[i + 1] += mi * uy
                p[i + 2] += mi * uz
                p[j] -= mj * ux
                p[j + 1] -= mj * uy
                p[j + 2] -= mj * uz
                if fix_vel:
                    v[i] += mi * ux * inv_dt
                    v[i + 1] += mi * uy * inv_dt
                    v[i + 2] += mi * uz * inv_dt
                    v[j] -= mj * ux * inv_dt
                    v[j + 1] -= mj * uy * inv_dt
                    v[j + 2] -= mj * uz * inv_dt
            done += m
    return worst


@njit(cache=True, error_model="numpy")
def grid_provot_pass(pos, vel, inv_mass, nv, grid, inv_dt, fix_vel):
    """provot_pass for a cloth that is one grid patch (Cloth.spring_grid): the same springs in
    the same Gauss-Seidel order, tested and corrected by the same code, so the same result
    bit for bit; but the search runs over the layout's rows, direction by direction over all
    masses in CHECK_CHUNK stretches (the run-by-run pass had a short run per column, and its
    loops' scalar remainders cost as much as the search). A place with no spring, or one
    not constrained, has limit inf and never passes the first test. Which end of a spring
    comes first changes no bit: the correction only changes the signs of exact products."""
    worst = 0.0
    n = pos.shape[0]
    w = grid.shape[1]
    pad = (w - n) // 2
    limits = grid[G_LIMIT:G_LIMIT + len(GRID_DIRECTIONS)].reshape(-1)
    rests = grid[G_REST:G_REST + len(GRID_DIRECTIONS)].reshape(-1)
    x = grid[G_POS, pad:pad + n]
    y = grid[G_POS + 1, pad:pad + n]
    z = grid[G_POS + 2, pad:pad + n]
    for d in range(int(grid[G_INFO, 0])):
        o = GRID_DIRECTIONS[d][0] * nv + GRID_DIRECTIONS[d][1]
        # from n - o on the other end is off the grid: no spring; the positions by component
        # are copied for the first direction, and kept by the corrections from then on
        worst = max(worst, grid_provot_row(pos.reshape(-1), vel.reshape(-1), inv_mass, limits,
                                           rests, d * w + pad, n - o, o, inv_dt, fix_vel, x,
                                           y, z, d > 0))
    return worst


@njit(cache=True, error_model="numpy")
def grid_provot_row(p, v, inv_mass, limits, rests, row, end, o, inv_dt, fix_vel, x, y, z,
                    fresh):
    """grid_provot_pass's search and corrections along one direction (offset o) of one grid
    patch: the springs from its masses 0 .. end - 1 (p, v flat and inv_mass: the patch's
    stretches), their limits and rest lengths at limits[row + mass]. x, y, z: the patch's
    positions by component (the layout's scratch rows G_POS), which the search reads at unit
    stride; copied from p first unless `fresh` says they already are p's (a pass's earlier
    direction left them so: every correction writes them too). Returns the largest relative
    over-stretch seen before correcting (0 when all held)."""
    if not fresh:
        for i in range(end + o):
            k = uintp(3 * i)
            x[i] = p[k]
            y[i] = p[k + 1]
            z[i] = p[k + 2]
    worst = 0.0
    done = 0
    while done < end:
        m = min(CHECK_CHUNK, end - done)
        s0 = row + done
        b0 = done + o
        t0 = 0
        while t0 < m:
            hit = m  # the first spring from t0 on that passes the first test
            for t in range(t0, m):
                a = uintp(done + t)  # unsigned: no negative-index wraparound, so it vectorises
                b = uintp(b0 + t)
                dx = x[b] - x[a]
                dy = y[b] - y[a]
                dz = z[b] - z[a]
                limit = limits[uintp(s0 + t)]
                near = dx * dx + dy * dy + dz * dz > limit * limit * NEAR_LIMIT
                hit = min(hit, t if near else m)
            if hit == m:
                break
            t0 = hit + 1
            s = s0 + hit
            a = done + hit
            b = a + o
            i = 3 * a
            j = 3 * b
            dx = p[j] - p[i]
            dy = p[j + 1] - p[i + 1]
            dz = p[j + 2] - p[i + 2]
            fixes, excess, mi, mj, ux, uy, uz = provot_share(dx, dy, dz, limits[s],
                                                             inv_mass[a], inv_mass[b])
            if not fixes:
                continue
            over = excess / rests[s]
            if over > worst:
                worst = over
            p[i] += mi * ux
            p[i + 1] += mi * uy
            p[i + 2] += mi * uz
            p[j] -= mj * ux
            p[j + 1] -= mj * uy
            p[j + 2] -= mj * uz
            x[a] = p[i]
            y[a] = p[i + 1]
            z[a] = p[i + 2]
            x[b] = p[j]
            y[b] = p[j + 1]
            z[b] = p[j + 2]
            if fix_vel:
                v[i] += mi * ux * inv_dt
                v[i + 1] += mi * uy * inv_dt
                v[i + 2] += mi * uz * inv_dt
                v[j] -= mj * ux * inv_dt
                v[j + 1] -= mj * uy * inv_dt
                v[j + 2] -= mj * uz * inv_dt
        done += m
    return worst


@njit(cache=True, inline="always")
def provot_path(kind, pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained, nv,
                grid, inv_dt, fix_vel):
    """Provot's pass for a cloth whose springs come as `kind` (a constant, see forces_path):
    provot_pass run by run, grid_provot_pass over one grid patch (nv, grid), patch_provot_pass
    over several (the net); the same result every way."""
    if kind == ONE_PATCH:
        return grid_provot_pass(pos, vel, inv_mass, nv, grid, inv_dt, fix_vel)
    if kind == PATCHES:
        return patch_provot_pass(pos, vel, inv_mass, springs, spring_runs, rest, max_len, grid,
                                 inv_dt, fix_vel)
    return provot_pass(pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained,
                       inv_dt, fix_vel)


@njit(cache=True, inline="always")
def constraint_pass(pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained, nv,
                    grid, inv_dt, fix_vel):
    """provot_path chosen at run time from Cloth.spring_grid's (nv, grid), as cloth_forces:
    run by run when `grid` is None, over several patches when nv is None, else one patch."""
    if grid is None:
        return provot_path(RUNS, pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                           n_constrained, nv, grid, inv_dt, fix_vel)
    if nv is None:
        return provot_path(PATCHES, pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                           n_constrained, nv, grid, inv_dt, fix_vel)
    return provot_path(ONE_PATCH, pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                       n_constrained, nv, grid, inv_dt, fix_vel)


@njit(cache=True, error_model="numpy")
def patch_provot_pass(pos, vel, inv_mass, springs, spring_runs, rest, max_len, grid, inv_dt,
                      fix_vel):
    """provot_pass for a cloth of several grid patches (the net), step by step of the layout's
    schedule (cloth.constraint_steps: the springs' own Gauss-Seidel order): a patch's whole
    direction searched over its layout row (grid_provot_row, on the patch's stretches of the
    arrays), the springs between (the sides' rows, which their seams interleave) run by run
    (provot_runs). Every spring is tested and corrected where provot_pass does it, by the same
    code: the same result bit for bit."""
    p = pos.reshape(-1)
    v = vel.reshape(-1)
    w = grid.shape[1]
    info = grid[G_INFO]
    steps = grid[G_STEPS]
    limits = grid[G_LIMIT:G_LIMIT + len(GRID_DIRECTIONS)].reshape(-1)
    rests = grid[G_REST:G_REST + len(GRID_DIRECTIONS)].reshape(-1)
    worst = 0.0
    for k in range(int(info[INFO_STEPS])):
        q = int(steps[4 * k])
        if q < 0:
            part = provot_runs(p, v, inv_mass, springs, spring_runs, rest, max_len,
                               int(steps[4 * k + 1]), int(steps[4 * k + 2]),
                               int(steps[4 * k + 3]), inv_dt, fix_vel)
        else:
            d = int(steps[4 * k + 1])
            a = int(info[INFO_TABLE + 4 * q])
            b = a + int(info[INFO_TABLE + 4 * q + 1])
            nv = int(info[INFO_TABLE + 4 * q + 2])
            o = GRID_DIRECTIONS[d][0] * nv + GRID_DIRECTIONS[d][1]
            column = int(info[INFO_TABLE + 4 * q + 3])
            # a fresh copy of the patch's positions each time: the runs between move them
            # (np.bool_(False), not False: a literal would compile grid_provot_row twice)
            part = grid_provot_row(p[3 * a:3 * b], v[3 * a:3 * b], inv_mass[a:b], limits, rests,
                                   d * w + column, b - a - o, o, inv_dt, fix_vel,
                                   grid[G_POS, column:column + b - a],
                                   grid[G_POS + 1, column:column + b - a],
                                   grid[G_POS + 2, column:column + b - a], np.bool_(False))
        worst = max(worst, part)
    return worst


@njit(cache=True, error_model="numpy")
def tether_pass(pos, vel, tether_start, anchor, tether, inv_dt, fix_vel):
    """Long-range attachments (Cloth.tethers): a mass farther than a tether's limit from its
    pinned anchor moves straight back to that distance (its velocity follows, as in Provot's
    pass). Mass i's tethers are rows tether_start[i]:tether_start[i + 1]. Like provot_pass,
    a tether is let go on its squared length (same result bit for bit), flat views."""
    p = pos.reshape(-1)
    v = vel.reshape(-1)
    for i in range(tether_start.shape[0] - 1):
        k = 3 * i
        for t in range(tether_start[i], tether_start[i + 1]):
            a = 3 * anchor[t]
            dx = p[k] - p[a]
            dy = p[k + 1] - p[a + 1]
            dz = p[k + 2] - p[a + 2]
            d2 = dx * dx + dy * dy + dz * dz
            limit = tether[t]
            if not d2 > limit * limit * NEAR_LIMIT:
                continue
            d = math.sqrt(d2)
            if d > limit:
                f = (limit - d) / d
                p[k] += f * dx
                p[k + 1] += f * dy
                p[k + 2] += f * dz
                if fix_vel:
                    v[k] += f * dx * inv_dt
                    v[k + 1] += f * dy * inv_dt
                    v[k + 2] += f * dz * inv_dt


@njit(cache=True, inline="always")
def hold_bound(pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained,
               tether_start, anchor, tether, inv_dt, fix_vel, residual, prm, stats, frame_end,
               nv=0, grid=None, kind=RUNS):
    """Extra constraint-only rounds (tethers, then Provot: provot_path of `kind`, a constant,
    over (nv, grid); run by run when left out, as XPBD's) while the last pass still found a
    spring over its limit by more than P_STRAIN_TOLERANCE: at most P_STRAIN_ROUNDS of them, or
    P_STRAIN_ROUNDS_END at the frame's last substep (`frame_end`: the shape that is drawn and
    measured). Returns the last pass's residual. Inlined: the kind prunes the other paths."""
    cap = prm[P_STRAIN_ROUNDS_END] if frame_end else prm[P_STRAIN_ROUNDS]
    for _ in range(int(cap)):
        if residual <= prm[P_STRAIN_TOLERANCE]:
            break
        tether_pass(pos, vel, tether_start, anchor, tether, inv_dt, fix_vel)
        residual = provot_path(kind, pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                               n_constrained, nv, grid, inv_dt, fix_vel)
        stats[S_BOUND_ROUNDS] += 1.0
    return residual


@njit(cache=True)
def max_strain(pos, springs, rest, start, stop):
    """Largest length / rest length over springs [start, stop) (1.0 for none). Callers pass a
    constant `start` as np.intp(0): a literal 0 would compile it a second time (issue 19)."""
    worst = 1.0
    for s in range(start, stop):
        i = springs[s, 0]
        j = springs[s, 1]
        dx = pos[j, 0] - pos[i, 0]
        dy = pos[j, 1] - pos[i, 1]
        dz = pos[j, 2] - pos[i, 2]
        r = math.sqrt(dx * dx + dy * dy + dz * dz) / rest[s]
        if r > worst:
            worst = r
    return worst


@njit(cache=True)
def ground_pass(pos, vel, inv_mass):
    """Cloth masses stay above the ground; touching ones lose their downward speed and slide."""
    for i in range(pos.shape[0]):
        if pos[i, 1] < 0.0 and inv_mass[i] > 0.0:
            pos[i, 1] = 0.0
            if vel[i, 1] < 0.0:
                vel[i, 1] = 0.0
            vel[i, 0] *= 0.8
            vel[i, 2] *= 0.8


@njit(cache=True)
def all_finite(pos, vel):
    """True when every position and velocity component is finite: x - x is 0 for a finite x
    and NaN for an infinite or NaN one, so four running sums of it stay 0 exactly when all
    are (no branch per number, every frame over the whole net)."""
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    for i in range(pos.shape[0]):
        s0 += pos[i, 0] - pos[i, 0]
        s1 += (pos[i, 1] - pos[i, 1]) + (pos[i, 2] - pos[i, 2])
        s2 += vel[i, 0] - vel[i, 0]
        s3 += (vel[i, 1] - vel[i, 1]) + (vel[i, 2] - vel[i, 2])
    return s0 + s1 + s2 + s3 == 0.0


@njit(cache=True, inline="always")
def lone_frame(kind, n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs, stiffness,
               rest, max_len, n_constrained, tether_start, anchor, tether, n_structural, n_shear,
               tri, tri_runs, c_wind, c_skin, c_damp, force, normals, nv, grid, stats):
    """All substeps of one frame for a cloth that nothing else touches (a flag), whose springs
    come as `kind` (a constant: forces_path) in Cloth.spring_grid's (nv, grid). Inlined into
    one entry kernel per kind (cloth_frame, patches_frame, runs_frame), each compiled only
    where a cloth of its kind is stepped."""
    gravity = prm[P_GRAVITY]
    iterations = int(prm[P_ITERATIONS])
    fix_vel = prm[P_PROVOT_VEL] > 0.5
    inv_dt = 1.0 / dt
    residual = 0.0
    stats[S_BOUND_ROUNDS] = 0.0
    vertex_normals(pos, tri, tri_runs, normals, force)
    for sub in range(n_sub):
        forces_path(kind, pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, grid,
                    c_wind, c_skin, c_damp, prm[P_WIND], prm[P_WIND + 1], prm[P_WIND + 2],
                    gravity, dt, force, normals)
        residual = 0.0
        for _it in range(iterations):
            ground_pass(pos, vel, inv_mass)
            residual = provot_path(kind, pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                                   n_constrained, nv, grid, inv_dt, fix_vel)
            if residual <= prm[P_TOLERANCE]:
                break
        residual = hold_bound(pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                              n_constrained, tether_start, anchor, tether, inv_dt, fix_vel,
                              residual, prm, stats, sub == n_sub - 1, nv, grid, kind)
    stats[S_STRAIN_STRUCT] = max_strain(pos, springs, rest, np.intp(0), n_structural)
    stats[S_STRAIN_SHEAR] = max_strain(pos, springs, rest, n_structural, n_structural + n_shear)
    stats[S_CONSTRAINT_RES] = residual
    stats[S_FINITE] = 1.0 if all_finite(pos, vel) else 0.0


@njit(cache=True)
def cloth_frame(n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
                max_len, n_constrained, tether_start, anchor, tether, n_structural, n_shear,
                tri, tri_runs, c_wind, c_skin, c_damp, force, normals, nv, grid, stats):
    """lone_frame for a cloth that is one grid patch (a flag: Cloth.spring_grid's nv and
    layout, its springs gathered per mass: grid_forces_integrate, grid_provot_pass)."""
    lone_frame(ONE_PATCH, n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs,
               stiffness, rest, max_len, n_constrained, tether_start, anchor, tether,
               n_structural, n_shear, tri, tri_runs, c_wind, c_skin, c_damp, force, normals,
               nv, grid, stats)


@njit(cache=True)
def patches_frame(n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs, stiffness,
                  rest, max_len, n_constrained, tether_start, anchor, tether, n_structural,
                  n_shear, tri, tri_runs, c_wind, c_skin, c_damp, force, normals, nv, grid,
                  stats):
    """lone_frame for a cloth of several grid patches alone (the net outside a match: tests,
    benches; a world hangs it in the match frame, world.lone_frame)."""
    lone_frame(PATCHES, n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs,
               stiffness, rest, max_len, n_constrained, tether_start, anchor, tether,
               n_structural, n_shear, tri, tri_runs, c_wind, c_skin, c_damp, force, normals,
               nv, grid, stats)


@njit(cache=True)
def runs_frame(n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest,
               max_len, n_constrained, tether_start, anchor, tether, n_structural, n_shear,
               tri, tri_runs, c_wind, c_skin, c_damp, force, normals, nv, grid, stats):
    """lone_frame for a cloth with no grid layout (its springs run by run: a chain, a single
    spring)."""
    lone_frame(RUNS, n_sub, dt, prm, pos, vel, inv_mass, mass, springs, spring_runs, stiffness,
               rest, max_len, n_constrained, tether_start, anchor, tether, n_structural,
               n_shear, tri, tri_runs, c_wind, c_skin, c_damp, force, normals, nv, grid, stats)


def frame_kernel(nv: int | None, grid: np.ndarray | None):
    """The lone cloth's frame kernel for Cloth.spring_grid's (nv, grid)."""
    if grid is None:
        return runs_frame
    return patches_frame if nv is None else cloth_frame


# --- ball -----------------------------------------------------------------------------------

@njit(cache=True)
def ball_flight(ball, prm, dt):
    """Gravity, quadratic drag and Magnus lift on the ball (relative to the wind); spin decays."""
    vx = ball[B_VEL]
    vy = ball[B_VEL + 1]
    vz = ball[B_VEL + 2]
    rx = vx - prm[P_WIND]
    ry = vy - prm[P_WIND + 1]
    rz = vz - prm[P_WIND + 2]
    speed = math.sqrt(rx * rx + ry * ry + rz * rz)
    mass = prm[P_MASS]
    ax = -prm[P_DRAG_K] * speed * rx / mass
    ay = -prm[P_DRAG_K] * speed * ry / mass - prm[P_GRAVITY]
    az = -prm[P_DRAG_K] * speed * rz / mass
    wx = ball[B_SPIN]
    wy = ball[B_SPIN + 1]
    wz = ball[B_SPIN + 2]
    w = math.sqrt(wx * wx + wy * wy + wz * wz)
    if w > 1e-9 and speed > 1e-6:
        lift = min(prm[P_LIFT_MAX], prm[P_LIFT_SLOPE] * prm[P_RADIUS] * w / speed)
        # F = 0.5 rho A C_L |v| (w_hat x v)
        scale = prm[P_LIFT_K] * lift * speed / (w * mass)
        ax += scale * (wy * rz - wz * ry)
        ay += scale * (wz * rx - wx * rz)
        az += scale * (wx * ry - wy * rx)
    ball[B_VEL] = vx + dt * ax
    ball[B_VEL + 1] = vy + dt * ay
    ball[B_VEL + 2] = vz + dt * az
    for c in range(3):
        ball[B_POS + c] += dt * ball[B_VEL + c]
    decay = math.exp(-dt / prm[P_SPIN_TAU])
    for c in range(3):
        ball[B_SPIN + c] *= decay


@njit(cache=True)
def ball_ground(ball, prm, dt, time, events, stats):
    """Bounce with restitution and Coulomb friction at the contact point; roll with resistance."""
    r = prm[P_RADIUS]
    if ball[B_POS + 1] > r + 1e-4:
        ball[B_ON_GROUND] = 0.0
        return
    if ball[B_POS + 1] < r:
        ball[B_POS + 1] = r
    vy = ball[B_VEL + 1]
    mass = prm[P_MASS]
    if vy < 0.0:
        e = prm[P_E_GROUND] if vy < -0.5 else 0.0
        if vy < -1.0 and ball[B_ON_GROUND] < 0.5:
            add_event(events, stats, EV_GROUND, time, -vy)
        normal_impulse = -(1.0 + e) * vy * mass
        ball[B_VEL + 1] = -e * vy
    else:
        normal_impulse = 0.0
    ball[B_ON_GROUND] = 1.0
    # slip velocity of the contact point c = centre - r y: v + w x (-r y)
    wx = ball[B_SPIN]
    wz = ball[B_SPIN + 2]
    sx = ball[B_VEL] + wz * r
    sz = ball[B_VEL + 2] - wx * r
    slip = math.sqrt(sx * sx + sz * sz)
    inertia = prm[P_INERTIA]
    if slip > 1e-9:
        # impulse that would make it roll, limited by friction (bounce impulse or weight * dt)
        needed = slip / (1.0 / mass + r * r / inertia)
        limit = prm[P_MU_GROUND] * (normal_impulse + mass * prm[P_GRAVITY] * dt)
        j = min(needed, limit)
        jx = -j * sx / slip
        jz = -j * sz / slip
        ball[B_VEL] += jx / mass
        ball[B_VEL + 2] += jz / mass
        # torque of J at r_c = (0, -r, 0): r_c x J = (-r jz, 0, r jx)
        ball[B_SPIN] += -r * jz / inertia
        ball[B_SPIN + 2] += r * jx / inertia
    # rolling resistance slows the rolling ball
    hx = ball[B_VEL]
    hz = ball[B_VEL + 2]
    h = math.sqrt(hx * hx + hz * hz)
    if h > 1e-9 and abs(ball[B_VEL + 1]) < 0.5:
        scale = max(0.0, 1.0 - prm[P_ROLL] * dt / h)
        ball[B_VEL] *= scale
        ball[B_VEL + 2] *= scale
        if h < 0.05:
            ball[B_SPIN] *= 0.5
            ball[B_SPIN + 2] *= 0.5


@njit(cache=True, inline="always")
def add_event(events, stats, kind, time, speed):
    """Append one event row if there is room (the buffer is sized well above one frame's)."""
    n = int(stats[S_EVENTS])
    if n < events.shape[0]:
        events[n, 0] = kind
        events[n, 1] = time
        events[n, 2] = speed
        stats[S_EVENTS] = n + 1


@njit(cache=True, inline="always")
def closest_on_segment(px, py, pz, ax, ay, az, bx, by, bz):
    """Parameter t in [0, 1] of the point of segment ab closest to p."""
    ex = bx - ax
    ey = by - ay
    ez = bz - az
    ee = ex * ex + ey * ey + ez * ez
    if ee < 1e-18:
        return 0.0
    t = ((px - ax) * ex + (py - ay) * ey + (pz - az) * ez) / ee
    return min(1.0, max(0.0, t))


@njit(cache=True)
def ball_posts(ball, prm, segs, time, track, events, stats):
    """Bounce off posts and crossbar: capsules around their axes (union, so corners are round)."""
    r = prm[P_RADIUS]
    touched = False
    for g in range(segs.shape[0]):
        px = ball[B_POS]
        py = ball[B_POS + 1]
        pz = ball[B_POS + 2]
        t = closest_on_segment(px, py, pz, segs[g, 0], segs[g, 1], segs[g, 2], segs[g, 3],
                               segs[g, 4], segs[g, 5])
        qx = segs[g, 0] + t * (segs[g, 3] - segs[g, 0])
        qy = segs[g, 1] + t * (segs[g, 4] - segs[g, 1])
        qz = segs[g, 2] + t * (segs[g, 5] - segs[g, 2])
        dx = px - qx
        dy = py - qy
        dz = pz - qz
        reach = r + segs[g, 6]
        d2 = dx * dx + dy * dy + dz * dz
        if d2 >= reach * reach:
            continue
        d = math.sqrt(d2)
        if d > 1e-9:
            nx = dx / d
            ny = dy / d
            nz = dz / d
        else:  # centre on the axis: back out the way it came
            nx, ny, nz = unit_or(-ball[B_VEL], -ball[B_VEL + 1], -ball[B_VEL + 2], 0.0, 0.0, 1.0)
        ball[B_POS] = qx + reach * nx
        ball[B_POS + 1] = qy + reach * ny
        ball[B_POS + 2] = qz + reach * nz
        vn = ball[B_VEL] * nx + ball[B_VEL + 1] * ny + ball[B_VEL + 2] * nz
        if vn < 0.0:
            e = prm[P_E_POST]
            ball[B_VEL] -= (1.0 + e) * vn * nx
            ball[B_VEL + 1] -= (1.0 + e) * vn * ny
            ball[B_VEL + 2] -= (1.0 + e) * vn * nz
            if ball[B_ON_POST] < 0.5 and vn < -0.3:
                add_event(events, stats, EV_POST, time, -vn)
                if track[T_POST_TIME] < 0.0:
                    track[T_POST_TIME] = time
                    track[T_POST_PART] = g
        touched = True
    ball[B_ON_POST] = 1.0 if touched else 0.0


@njit(cache=True, inline="always")
def unit_or(x, y, z, fx, fy, fz):
    """(x, y, z) normalised, or the fallback direction when it has no length."""
    n = math.sqrt(x * x + y * y + z * z)
    if n > 1e-9:
        return x / n, y / n, z / n
    return fx, fy, fz


@njit(cache=True)
def ball_keeper(ball, prm, caps0, caps1, alpha, catchable, time, track, events, stats):
    """Collide the ball with the keeper's posed capsules at substep fraction alpha of the frame.

    The capsule's own velocity goes into the bounce (a parry); a ball slower than the catch
    speed relative to a catching part is held.
    """
    r = prm[P_RADIUS]
    touched = False
    inv_frame = 1.0 / prm[P_FRAME_DT]
    for k in range(caps0.shape[0]):
        ax = caps0[k, 0] + alpha * (caps1[k, 0] - caps0[k, 0])
        ay = caps0[k, 1] + alpha * (caps1[k, 1] - caps0[k, 1])
        az = caps0[k, 2] + alpha * (caps1[k, 2] - caps0[k, 2])
        bx = caps0[k, 3] + alpha * (caps1[k, 3] - caps0[k, 3])
        by = caps0[k, 4] + alpha * (caps1[k, 4] - caps0[k, 4])
        bz = caps0[k, 5] + alpha * (caps1[k, 5] - caps0[k, 5])
        rad = caps0[k, 6] + alpha * (caps1[k, 6] - caps0[k, 6])
        px = ball[B_POS]
        py = ball[B_POS + 1]
        pz = ball[B_POS + 2]
        t = closest_on_segment(px, py, pz, ax, ay, az, bx, by, bz)
        qx = ax + t * (bx - ax)
        qy = ay + t * (by - ay)
        qz = az + t * (bz - az)
        dx = px - qx
        dy = py - qy
        dz = pz - qz
        reach = r + rad
        d2 = dx * dx + dy * dy + dz * dz
        if d2 >= reach * reach:
            continue
        touched = True
        # velocity of the touched point of the part (frame-linear motion of its ends)
        ux = ((1 - t) * (caps1[k, 0] - caps0[k, 0]) + t * (caps1[k, 3] - caps0[k, 3])) * inv_frame
        uy = ((1 - t) * (caps1[k, 1] - caps0[k, 1]) + t * (caps1[k, 4] - caps0[k, 4])) * inv_frame
        uz = ((1 - t) * (caps1[k, 2] - caps0[k, 2]) + t * (caps1[k, 5] - caps0[k, 5])) * inv_frame
        d = math.sqrt(d2)
        if d > 1e-9:
            nx = dx / d
            ny = dy / d
            nz = dz / d
        else:
            nx, ny, nz = unit_or(-ball[B_VEL], -ball[B_VEL + 1], -ball[B_VEL + 2], 0.0, 0.0, 1.0)
        ball[B_POS] = qx + reach * nx
        ball[B_POS + 1] = qy + reach * ny
        ball[B_POS + 2] = qz + reach * nz
        rvx = ball[B_VEL] - ux
        rvy = ball[B_VEL + 1] - uy
        rvz = ball[B_VEL + 2] - uz
        vn = rvx * nx + rvy * ny + rvz * nz
        if vn >= 0.0:
            continue
        rel = math.sqrt(rvx * rvx + rvy * rvy + rvz * rvz)
        if ball[B_ON_KEEPER] < 0.5:
            add_event(events, stats, EV_KEEPER, time, rel)
            if track[T_KEEPER_TIME] < 0.0:
                track[T_KEEPER_TIME] = time
        if catchable[k] != 0 and rel < prm[P_CATCH_SPEED]:
            ball[B_CAUGHT] = k
            ball[B_HOLD_T] = t
            ball[B_HOLD] = reach * nx
            ball[B_HOLD + 1] = reach * ny
            ball[B_HOLD + 2] = reach * nz
            ball[B_VEL] = ux
            ball[B_VEL + 1] = uy
            ball[B_VEL + 2] = uz
            for c in range(3):
                ball[B_SPIN + c] = 0.0
            add_event(events, stats, EV_CATCH, time, rel)
            if track[T_CATCH_TIME] < 0.0:
                track[T_CATCH_TIME] = time
            break
        e = prm[P_E_KEEPER]
        # normal part bounces with restitution; the tangential part loses a share to friction
        tx = rvx - vn * nx
        ty = rvy - vn * ny
        tz = rvz - vn * nz
        keep = 1.0 - prm[P_MU_KEEPER]
        ball[B_VEL] = ux - e * vn * nx + keep * tx
        ball[B_VEL + 1] = uy - e * vn * ny + keep * ty
        ball[B_VEL + 2] = uz - e * vn * nz + keep * tz
    ball[B_ON_KEEPER] = 1.0 if touched else 0.0


@njit(cache=True, inline="always")
def ball_held(ball, caps1, alpha, caps0):
    """A caught ball rides with the part that holds it."""
    k = int(ball[B_CAUGHT])
    t = ball[B_HOLD_T]
    for c in range(3):
        a = caps0[k, c] + alpha * (caps1[k, c] - caps0[k, c])
        b = caps0[k, 3 + c] + alpha * (caps1[k, 3 + c] - caps0[k, 3 + c])
        ball[B_POS + c] = a + t * (b - a) + ball[B_HOLD + c]


@njit(cache=True, inline="always")
def contact_impulse(bx, by, bz, vx, vy, vz, nx, ny, nz, w, w_ball, mu):
    """The impulses of one ball-mass contact along n (ball toward mass), on the ball's velocity
    b and the mass's v (inverse masses w_ball, w): a perfectly inelastic normal impulse
    j = max(0, (b - v) . n) / (w + W), then Coulomb friction jt = min(|v_t| / (w + W), mu j)
    against the sliding velocity. Returns the new b, the new v and the kinetic energy taken,
    j vn / 2 + jt |v_t| - jt^2 (w + W) / 2 >= 0. Momentum is kept to rounding. The springs
    (net_ball_collide) and XPBD (xpbd.net_ball_collide_positions) both use it."""
    lost = 0.0
    vn = (bx - vx) * nx + (by - vy) * ny + (bz - vz) * nz
    if vn > 0.0:
        j = vn / (w + w_ball)
        vx += w * j * nx
        vy += w * j * ny
        vz += w * j * nz
        bx -= w_ball * j * nx
        by -= w_ball * j * ny
        bz -= w_ball * j * nz
        lost += 0.5 * j * vn
        # Coulomb friction of the twine: a tangential impulse toward sticking, at most
        # mu j; it too is shared by the masses, and it only takes kinetic energy
        tx = bx - vx
        ty = by - vy
        tz = bz - vz
        vt = math.sqrt(tx * tx + ty * ty + tz * tz)
        if vt > 1e-12:
            jt = min(vt / (w + w_ball), mu * j)
            k = jt / vt
            vx += w * k * tx
            vy += w * k * ty
            vz += w * k * tz
            bx -= w_ball * k * tx
            by -= w_ball * k * ty
            bz -= w_ball * k * tz
            lost += jt * vt - 0.5 * jt * jt * (w + w_ball)
    return bx, by, bz, vx, vy, vz, lost


# the springs' contact skin in g dt^2 (net_ball_collide): the seed's gap delta, bounded so
# that it vanishes with the time step (a ball resting on the net sinks g dt^2 a substep, so
# the skin keeps it clear of the masses the constraint pulls back; 4 left the roof's ball
# rocking at 0.3 m/s, fa4a1fc)
CONTACT_SKIN = 16.0


@njit(cache=True)
def net_ball_collide(pos, vel, inv_mass, mass, ball, prm, lo, hi, inv_dt, stats):
    """Ball-net contact that exchanges momentum (issue 15): for each free net mass inside the
    ball, along the normal n from the ball's centre to the mass,

        overlap  p = r + s - d, split by inverse mass: the mass moves w / (w + W) p along n,
                 the ball W / (w + W) p against it (W = 1 / M; positions only, no momentum),
                 s = min(delta, CONTACT_SKIN g dt^2) (dt = 1 / inv_dt, the substep): the
                 seed's fixed gap delta was a push the next Provot pass turned into speed
                 toward the ball, m (depth + delta) / dt a round, which the next impulse
                 handed to the ball; it grew as the step shrank and threw a ball that finer
                 steps resolved back out of the goal (80 x 2: 12 of 25 play shots kept);
                 bounded so, it vanishes like dt (docs/PHYSICS.md, "The net keeps the ball");
        impulse  j = max(0, (v_ball - v_i) . n) / (w + W): v_i += w j n, v_ball -= W j n,

    a perfectly inelastic normal impulse, then Coulomb friction: a tangential impulse
    jt = min(|v_t| / (w + W), mu j) against the sliding velocity v_t (P_NET_MU). Total
    momentum is unchanged to rounding and the kinetic energy drops by exactly
    j vn / 2 + jt |v_t| - jt^2 (w + W) / 2 >= 0 (summed into stats[S_E_CONTACT]). The net then
    slows the ball through its own springs, mass and damping; nothing is taken from the ball
    that a mass does not receive. A mass exactly at the centre goes along the ball's motion.
    Tied masses (inv_mass 0) are counted but left to the reaction (the frame holds them).
    Only masses with index in [lo, hi) are looked at. Returns how many masses were inside.
    """
    r = prm[P_RADIUS]
    gap = r + min(prm[P_DELTA], CONTACT_SKIN * prm[P_GRAVITY] / (inv_dt * inv_dt))
    w_ball = 1.0 / prm[P_MASS]
    r2 = r * r
    pushed = 0
    lost = 0.0
    for i in range(lo, hi):
        cx = ball[B_POS]
        cy = ball[B_POS + 1]
        cz = ball[B_POS + 2]
        dx = pos[i, 0] - cx
        dy = pos[i, 1] - cy
        dz = pos[i, 2] - cz
        d2 = dx * dx + dy * dy + dz * dz
        if not d2 < r2:
            continue
        pushed += 1
        w = inv_mass[i]
        if w == 0.0:
            continue  # a tied mass does not move: the reaction will push the ball instead
        d = math.sqrt(d2)
        if d > 1e-9:
            nx = dx / d
            ny = dy / d
            nz = dz / d
        else:
            nx, ny, nz = unit_or(ball[B_VEL], ball[B_VEL + 1], ball[B_VEL + 2], 0.0, 0.0, -1.0)
        share = (gap - d) / (w + w_ball)
        pos[i, 0] += w * share * nx
        pos[i, 1] += w * share * ny
        pos[i, 2] += w * share * nz
        ball[B_POS] -= w_ball * share * nx
        ball[B_POS + 1] -= w_ball * share * ny
        ball[B_POS + 2] -= w_ball * share * nz
        (ball[B_VEL], ball[B_VEL + 1], ball[B_VEL + 2], vel[i, 0], vel[i, 1], vel[i, 2],
         took) = contact_impulse(ball[B_VEL], ball[B_VEL + 1], ball[B_VEL + 2], vel[i, 0],
                                 vel[i, 1], vel[i, 2], nx, ny, nz, w, w_ball, prm[P_NET_MU])
        lost += took
    stats[S_E_CONTACT] += lost
    return pushed


@njit(cache=True)
def free_net_inverse_mass(inv_mass, mass):
    """1 / (total mass) of a net with no tied mass, 0 when anything ties it to the frame.

    What takes the momentum the taut-net reaction removes from the ball (issue 15): a net tied
    to the goal frame hands it on to the frame (the Earth: infinite mass); a free net, nothing
    outside it, takes it as a whole (net_ball_reaction_within)."""
    total = 0.0
    for i in range(inv_mass.shape[0]):
        if inv_mass[i] == 0.0:
            return 0.0
        total += mass[i]
    return 1.0 / total if total > 0.0 else 0.0


@njit(cache=True)
def net_ball_reaction_within(pos, vel, mass, inv_mass, w_net, ball, prm, dt, lo, hi, stats,
                             shell, tether_start, anchor, tether):
    """Push the ball out of net masses the constraint holds inside it (the seed's reaction).

    The push is along the depth-weighted mean direction n from the masses within `shell` of
    the centre (r or more) to the centre, by the depth needed to clear those inside r but at
    most the ball's own motion into them this substep (positions only: no momentum).
    Then an impulse along n takes the ball's normal speed relative to what holds those masses,
    and a share P_NET_FRICTION of its sliding speed (friction of the twine): a taut net stops
    the ball like a wall with no bounce, never speeding it up. Where that wall stop takes
    normal speed u, its friction is Coulomb's, as in contact_impulse: the sliding speed drops
    by up to P_NET_MU u (at least by the share); with the share alone a 45 m/s ball kept
    12 m/s along the rear corner's netting and came back out of the goal. Who takes that momentum
    (issue 15: nothing is taken that nobody receives):
      * a net tied to the frame (w_net = 0, free_net_inverse_mass) that is taut to it where it
        holds the ball: a held mass is tied (a pin: post, bar, peg), or one is at TAUT of a
        tether's length (Cloth.tethers: the longest its path of springs to a pin may be;
        TAUT is prm[P_NET_TAUT], the preset's net_taut), or one is held deeper than
        prm[P_NET_HOLD_DEPTH] inside the ball (the masses cannot keep ahead of it):
        the frame, through the pins; the ball keeps the held masses' mean normal speed, and
        its sliding speed is measured against the frame, at rest;
      * a net tied to the frame but not yet taut to it there (held by springs at their limit
        near the ball only): the held masses, as one body of their mass (the same impulses as
        a free net's, with their mass-weighted mean velocity for V and the frame's rest for
        the net's centre of mass); the constraint carries what they got on through the net.
        (Handing it to the frame here too stopped a 30 m/s ball within 0.3 m of net motion,
        97% of its loss, where the net could give 0.6 m: docs/PHYSICS.md, "The net the game
        plays".)
      * a free net (w_net = 1 / its mass): the whole net, as one body of its mass: the normal
        impulse j = x / (W + w_net), x the smaller of the ball's normal speed relative to the
        held masses' mean and relative to the net's centre of mass V, and a tangential one of
        P_NET_FRICTION x the sliding speed relative to V over (W + w_net); every free mass gets
        the same velocity change. Momentum is kept to rounding, the kinetic energy drops.
    The kinetic energy the impulses take is added to stats[S_E_CONTACT].
    Returns the largest depth of a mass still inside the ball afterwards (the residual).
    """
    r = prm[P_RADIUS]
    r2 = r * r
    shell2 = shell * shell
    w_ball = 1.0 / prm[P_MASS]
    m_ball = prm[P_MASS]
    free = w_net > 0.0
    taut2 = prm[P_NET_TAUT] * prm[P_NET_TAUT]
    n_all = pos.shape[0]
    # the free net's momentum, and the velocity change every one of its masses gets
    px = 0.0
    py = 0.0
    pz = 0.0
    if free:
        for i in range(n_all):
            px += mass[i] * vel[i, 0]
            py += mass[i] * vel[i, 1]
            pz += mass[i] * vel[i, 2]
    gx = 0.0
    gy = 0.0
    gz = 0.0
    ke0 = 0.5 * m_ball * (ball[B_VEL] ** 2 + ball[B_VEL + 1] ** 2 + ball[B_VEL + 2] ** 2)
    held_gain = 0.0  # kinetic energy the held masses gained as one body
    for _round in range(2):
        cx = ball[B_POS]
        cy = ball[B_POS + 1]
        cz = ball[B_POS + 2]
        sx = 0.0
        sy = 0.0
        sz = 0.0
        ux = 0.0
        uy = 0.0
        uz = 0.0
        held = 0
        found = False
        tied = False
        deepest = 0.0
        m_held = 0.0
        hx = 0.0  # the held masses' momentum (the group's, when no pin is held)
        hy = 0.0
        hz = 0.0
        for i in range(lo, hi):
            dx = pos[i, 0] - cx
            dy = pos[i, 1] - cy
            dz = pos[i, 2] - cz
            d2 = dx * dx + dy * dy + dz * dz
            if not d2 < shell2:
                continue
            found = True
            held += 1
            ux += vel[i, 0] + gx
            uy += vel[i, 1] + gy
            uz += vel[i, 2] + gz
            if inv_mass[i] > 0.0:
                m_held += mass[i]
                hx += mass[i] * vel[i, 0]
                hy += mass[i] * vel[i, 1]
                hz += mass[i] * vel[i, 2]
                for t in range(tether_start[i], tether_start[i + 1]):
                    a = anchor[t]
                    ax = pos[i, 0] - pos[a, 0]
                    ay = pos[i, 1] - pos[a, 1]
                    az = pos[i, 2] - pos[a, 2]
                    if ax * ax + ay * ay + az * az >= taut2 * tether[t] * tether[t]:
                        tied = True
            else:
                tied = True
            d = math.sqrt(d2)
            deepest = max(deepest, r - d)
            if d > 1e-9:
                w = (shell - d) / d
                sx += w * dx
                sy += w * dy
                sz += w * dz
            else:
                fx, fy, fz = unit_or(ball[B_VEL], ball[B_VEL + 1], ball[B_VEL + 2],
                                     0.0, 0.0, -1.0)
                sx += r * fx
                sy += r * fy
                sz += r * fz
        if not found:
            break
        nx, ny, nz = unit_or(sx, sy, sz, 0.0, 0.0, -1.0)  # from the ball toward the masses
        if _round == 0:
            stats[S_HELD_DEPTH] = max(stats[S_HELD_DEPTH], deepest)
        push = 0.0
        for i in range(lo, hi):
            dx = pos[i, 0] - cx
            dy = pos[i, 1] - cy
            dz = pos[i, 2] - cz
            d2 = dx * dx + dy * dy + dz * dz
            if not d2 < r2:
                continue
            d = math.sqrt(d2)
            along = dx * nx + dy * ny + dz * nz
            # moving the centre by -s n clears the mass when |p - c + s n| >= r
            perp2 = max(0.0, d2 - along * along)
            need = math.sqrt(max(0.0, r2 - perp2)) + along
            if need > push:
                push = need
        # undo at most this substep's own motion into the net (plus a hair): a bigger push
        # would lift the ball, i.e. add energy, and make a ball at rest in the net hop about
        vn = ball[B_VEL] * nx + ball[B_VEL + 1] * ny + ball[B_VEL + 2] * nz
        push = min(push, prm[P_PUSH_LIMIT] + max(vn, 0.0) * dt)
        ball[B_POS] -= push * nx
        ball[B_POS + 1] -= push * ny
        ball[B_POS + 2] -= push * nz
        if not free and not tied and m_held > 0.0 and deepest <= prm[P_NET_HOLD_DEPTH]:
            # the held masses as one body: ball and group exchange the impulses, momentum kept
            w_h = 1.0 / m_held
            vhx = hx * w_h
            vhy = hy * w_h
            vhz = hz * w_h
            rx = ball[B_VEL] - vhx
            ry = ball[B_VEL + 1] - vhy
            rz = ball[B_VEL + 2] - vhz
            rn = rx * nx + ry * ny + rz * nz
            # as on a free net, at most the ball's own speed into the net (against the frame,
            # at rest) is taken: masses the constraint throws back at the ball stop it, they
            # never throw it out (that spat a 30 m/s ball back out of the goal)
            k = max(0.0, min(rn, vn)) / (w_ball + w_h)
            f = prm[P_NET_FRICTION] / (w_ball + w_h)
            jx = k * nx + f * (rx - rn * nx)
            jy = k * ny + f * (ry - rn * ny)
            jz = k * nz + f * (rz - rn * nz)
            ball[B_VEL] -= w_ball * jx
            ball[B_VEL + 1] -= w_ball * jy
            ball[B_VEL + 2] -= w_ball * jz
            ex = w_h * jx
            ey = w_h * jy
            ez = w_h * jz
            # what the group's kinetic energy gained: P . e + M |e|^2 / 2
            held_gain += hx * ex + hy * ey + hz * ez + 0.5 * m_held * (ex * ex + ey * ey
                                                                        + ez * ez)
            for i in range(lo, hi):
                dx = pos[i, 0] - cx
                dy = pos[i, 1] - cy
                dz = pos[i, 2] - cz
                if dx * dx + dy * dy + dz * dz < shell2 and inv_mass[i] > 0.0:
                    vel[i, 0] += ex
                    vel[i, 1] += ey
                    vel[i, 2] += ez
            continue
        if not free:
            vn -= max(0.0, (ux * nx + uy * ny + uz * nz) / held)
            stopped = 0.0
            if vn > 0.0:
                stopped = vn
                ball[B_VEL] -= vn * nx
                ball[B_VEL + 1] -= vn * ny
                ball[B_VEL + 2] -= vn * nz
            vn = ball[B_VEL] * nx + ball[B_VEL + 1] * ny + ball[B_VEL + 2] * nz
            # friction of the twine: the sliding part of the velocity shrinks (never grows):
            # Coulomb's mu x the normal speed the stop took, at least the share P_NET_FRICTION
            tx = ball[B_VEL] - vn * nx
            ty = ball[B_VEL + 1] - vn * ny
            tz = ball[B_VEL + 2] - vn * nz
            vt = math.sqrt(tx * tx + ty * ty + tz * tz)
            keep = 1.0 - prm[P_NET_FRICTION]
            if vt > 1e-12:
                keep = min(keep, max(0.0, 1.0 - prm[P_NET_MU] * stopped / vt))
            for c in range(3):
                normal = vn * (nx, ny, nz)[c]
                ball[B_VEL + c] = normal + keep * (ball[B_VEL + c] - normal)
            continue
        # a free net: impulses between the ball and the net as one body (mass 1 / w_net)
        vx_net = px * w_net + gx
        vy_net = py * w_net + gy
        vz_net = pz * w_net + gz
        rx = ball[B_VEL] - vx_net
        ry = ball[B_VEL + 1] - vy_net
        rz = ball[B_VEL + 2] - vz_net
        x = min(vn - (ux * nx + uy * ny + uz * nz) / held, rx * nx + ry * ny + rz * nz)
        k = max(0.0, x) / (w_ball + w_net)
        rn = rx * nx + ry * ny + rz * nz
        f = prm[P_NET_FRICTION] / (w_ball + w_net)
        for c in range(3):
            nc = (nx, ny, nz)[c]
            slide = (rx, ry, rz)[c] - rn * nc
            j = k * nc + f * slide  # the impulse the ball gives the net
            ball[B_VEL + c] -= w_ball * j
            if c == 0:
                gx += w_net * j
            elif c == 1:
                gy += w_net * j
            else:
                gz += w_net * j
    ke_ball = 0.5 * m_ball * (ball[B_VEL] ** 2 + ball[B_VEL + 1] ** 2 + ball[B_VEL + 2] ** 2)
    if free and (gx != 0.0 or gy != 0.0 or gz != 0.0):
        # what the net's kinetic energy gained: P . g + M |g|^2 / 2
        gained = px * gx + py * gy + pz * gz + 0.5 * (gx * gx + gy * gy + gz * gz) / w_net
        stats[S_E_CONTACT] += ke0 - ke_ball - gained
        for i in range(n_all):
            if mass[i] > 0.0:
                vel[i, 0] += gx
                vel[i, 1] += gy
                vel[i, 2] += gz
    elif not free:
        stats[S_E_CONTACT] += ke0 - ke_ball - held_gain
    depth = 0.0
    cx = ball[B_POS]
    cy = ball[B_POS + 1]
    cz = ball[B_POS + 2]
    for i in range(lo, hi):
        dx = pos[i, 0] - cx
        dy = pos[i, 1] - cy
        dz = pos[i, 2] - cz
        d2 = dx * dx + dy * dy + dz * dz
        if d2 < r2:
            depth = max(depth, r - math.sqrt(d2))
    return depth


@njit(cache=True, inline="always")
def track_line(ball, prev_z, prm, time, track):
    """Goal-line bookkeeping: where the centre crossed z = 0, and when the whole ball was over."""
    z = ball[B_POS + 2]
    x = ball[B_POS]
    y = ball[B_POS + 1]
    if track[T_CROSSED] < 0.5 and prev_z >= 0.0 and z < 0.0:
        track[T_CROSSED] = 1.0
        track[T_CROSS_X] = x
        track[T_CROSS_Y] = y
        track[T_CROSS_TIME] = time
        inside = abs(x) < prm[P_HALF_WIDTH] and y < prm[P_HEIGHT]
        track[T_IN_MOUTH] = 1.0 if inside else 0.0
    if (track[T_GOAL_TIME] < 0.0 and track[T_IN_MOUTH] > 0.5
            and z < prm[P_LINE_BACK] - prm[P_RADIUS]
            and abs(x) < prm[P_HALF_WIDTH] and y < prm[P_HEIGHT]):
        track[T_GOAL_TIME] = time


# --- the pieces of a match frame both solvers share (game.physics.driver.match_frame) --------

@njit(cache=True)
def frame_begin(stats):
    """Zero the per-frame statistics a match frame accumulates."""
    stats[S_PENETRATION] = 0.0
    stats[S_HELD_DEPTH] = 0.0
    stats[S_CONTACT_SUBSTEPS] = 0.0
    stats[S_BOUND_ROUNDS] = 0.0
    stats[S_E_CONTACT] = 0.0
    for k in range(S_LEDGER_DAMPING, N_STATS):
        stats[k] = 0.0


@njit(cache=True)
def mechanical_energy(pos, vel, mass, springs, stiffness, rest, ball, prm):
    """The ledger's energies: the ball's kinetic, the net's kinetic + elastic (k (l - l0)^2 / 2
    per spring), and the gravitational energy of both (J)."""
    g = prm[P_GRAVITY]
    m_ball = prm[P_MASS]
    ball_ke = 0.5 * m_ball * (ball[B_VEL] ** 2 + ball[B_VEL + 1] ** 2 + ball[B_VEL + 2] ** 2)
    pe = m_ball * g * ball[B_POS + 1]
    net = 0.0
    for i in range(pos.shape[0]):
        net += 0.5 * mass[i] * (vel[i, 0] ** 2 + vel[i, 1] ** 2 + vel[i, 2] ** 2)
        pe += mass[i] * g * pos[i, 1]
    for s in range(springs.shape[0]):
        i = springs[s, 0]
        j = springs[s, 1]
        dx = pos[j, 0] - pos[i, 0]
        dy = pos[j, 1] - pos[i, 1]
        dz = pos[j, 2] - pos[i, 2]
        stretch = math.sqrt(dx * dx + dy * dy + dz * dz) - rest[s]
        net += 0.5 * stiffness[s] * stretch * stretch
    return ball_ke, net, pe


@njit(cache=True)
def book(stats, slot, before, pos, vel, mass, springs, stiffness, rest, ball, prm):
    """Ledger: what the stage just run removed (`before` - now) goes to stats[slot]; returns
    the energy now. Callers pass `slot` as np.intp(S_LEDGER_...): a module constant is typed
    as a literal, and each literal would compile this kernel once more (issue 19)."""
    b, n, p = mechanical_energy(pos, vel, mass, springs, stiffness, rest, ball, prm)
    now = b + n + p
    stats[slot] += before - now
    return now


@njit(cache=True)
def near_net(pos, ball, prm):
    """Whether the kicked ball can reach the net this frame: inside the net's bounds at the
    frame's start, widened by r + 0.5 m and the ball's travel in one frame."""
    n = pos.shape[0]
    if n == 0 or prm[P_BALL_ACTIVE] <= 0.5:
        return False
    speed0 = math.sqrt(ball[B_VEL] ** 2 + ball[B_VEL + 1] ** 2 + ball[B_VEL + 2] ** 2)
    margin = prm[P_RADIUS] + 0.5 + speed0 * prm[P_FRAME_DT] * prm[P_BALL_TIME]
    for c in range(3):
        lo = 1e30
        hi = -1e30
        for i in range(n):
            lo = min(lo, pos[i, c])
            hi = max(hi, pos[i, c])
        if not lo - margin < ball[B_POS + c] < hi + margin:
            return False
    return True


@njit(cache=True, inline="always")
def ball_substep(ball, prm, ball_dt, segs, caps0, caps1, alpha, catchable, time, track, events,
                 stats):
    """One substep of the kicked ball: carried by the keeper's hand, or flight, ground,
    posts, keeper and the goal line."""
    if prm[P_BALL_ACTIVE] <= 0.5:
        return
    if ball[B_CAUGHT] >= 0.0:
        ball_held(ball, caps1, alpha, caps0)
        return
    prev_z = ball[B_POS + 2]
    ball_flight(ball, prm, ball_dt)
    ball_ground(ball, prm, ball_dt, time, events, stats)
    ball_posts(ball, prm, segs, time, track, events, stats)
    ball_keeper(ball, prm, caps0, caps1, alpha, catchable, time, track, events, stats)
    track_line(ball, prev_z, prm, time, track)


@njit(cache=True, inline="always")
def spring_rounds(pos, vel, inv_mass, mass, springs, spring_runs, stiffness, rest, max_len,
                  n_constrained, tether_start, anchor, tether, ball, prm, inv_dt, fix_vel, near,
                  frame_end, stats, ledger, booking, energy, grid):
    """The springs' rounds of one substep: up to P_ITERATIONS of (ball-net contact impulses,
    net-ground, Provot: patch_provot_pass over the net's layout `grid`, driver.net_arrays),
    stopping once both hold, then hold_bound's extra rounds. With `booking` (the frame keeps
    the energy ledger; never with `ledger` None, which compiles no ledger: driver.NO_LEDGER),
    each stage books what it removed from `energy` (book). Returns whether the ball touched
    the net, the constraint's residual, and the energy after."""
    touching = False
    residual = 0.0
    n = pos.shape[0]
    e = energy
    for _it in range(int(prm[P_ITERATIONS])):
        pushed = 0
        if near:
            pushed = net_ball_collide(pos, vel, inv_mass, mass, ball, prm, 0, n, inv_dt, stats)
            if pushed > 0:
                touching = True
            if ledger is not None and booking:
                e = book(stats, np.intp(S_LEDGER_CONTACT), e, pos, vel, mass, springs, stiffness,
                         rest, ball, prm)
        ground_pass(pos, vel, inv_mass)
        if ledger is not None and booking:
            e = book(stats, np.intp(S_LEDGER_OTHER), e, pos, vel, mass, springs, stiffness,
                     rest, ball, prm)
        # the constraint goes last, so the strain bound holds when the substep ends
        residual = provot_path(PATCHES, pos, vel, inv_mass, springs, spring_runs, rest, max_len,
                               n_constrained, np.intp(0), grid, inv_dt, fix_vel)
        if ledger is not None and booking:
            e = book(stats, np.intp(S_LEDGER_CONSTRAINT), e, pos, vel, mass, springs, stiffness,
                     rest, ball, prm)
        if residual <= prm[P_TOLERANCE] and pushed == 0:
            break
    residual = hold_bound(pos, vel, inv_mass, springs, spring_runs, rest, max_len, n_constrained,
                          tether_start, anchor, tether, inv_dt, fix_vel, residual, prm, stats,
                          frame_end, np.intp(0), grid, PATCHES)
    if ledger is not None and booking:
        e = book(stats, np.intp(S_LEDGER_CONSTRAINT), e, pos, vel, mass, springs, stiffness,
                 rest, ball, prm)
    return touching, residual, e


@njit(cache=True, inline="always")
def net_reaction_substep(pos, vel, mass, inv_mass, tether_start, anchor, tether, w_net, ball,
                         prm, ball_dt, time, entry_speed, events, stats):
    """The end of a substep in which the ball touched the net (both solvers): the taut net's
    reaction on the masses still inside the ball (only those inside r: the seed's r + delta/2
    shell stopped the ball on masses the impulses had already given its speed), the ball
    kept above the ground, the statistics, and one "net" event per impact (not while it
    keeps touching, not for a ball at rest)."""
    r = prm[P_RADIUS]
    depth = net_ball_reaction_within(pos, vel, mass, inv_mass, w_net, ball, prm, ball_dt, 0,
                                     pos.shape[0], stats, r, tether_start, anchor, tether)
    if ball[B_POS + 1] < r:
        ball[B_POS + 1] = r
    stats[S_PENETRATION] = max(stats[S_PENETRATION], depth)
    stats[S_CONTACT_SUBSTEPS] += 1.0
    if time - ball[B_IN_NET] > 0.15 and entry_speed > 1.0:
        add_event(events, stats, EV_NET, time, entry_speed)
    ball[B_IN_NET] = time


@njit(cache=True)
def frame_statistics(pos, vel, springs, rest, n_structural, n_shear, prm, residual, stats):
    """The end of a match frame's statistics, the same for both solvers: the net's largest
    structural and shear l / l0 when P_DIAGNOSTICS is on (1.0 when off, or with no net),
    whether it is finite, and the constraint's residual."""
    measure = pos.shape[0] > 0 and prm[P_DIAGNOSTICS] > 0.5
    stats[S_STRAIN_STRUCT] = (max_strain(pos, springs, rest, np.intp(0), n_structural)
                              if measure else 1.0)
    stats[S_STRAIN_SHEAR] = (max_strain(pos, springs, rest, n_structural, n_structural + n_shear)
                             if measure else 1.0)
    stats[S_FINITE] = 1.0 if all_finite(pos, vel) else 0.0
    stats[S_CONSTRAINT_RES] = residual


@njit(cache=True)
def aim_height(speed, elevation, distance, height0, prm, dt):
    """Height of a spinless ball (drag, gravity, no wind) when it has flown `distance` on flat."""
    h = speed * math.cos(elevation)
    v = speed * math.sin(elevation)
    x = 0.0
    y = height0
    k = prm[P_DRAG_K] / prm[P_MASS]
    g = prm[P_GRAVITY]
    for _ in range(200000):
        s = math.sqrt(h * h + v * v)
        h_new = h - dt * k * s * h
        v_new = v - dt * (k * s * v + g)
        x_new = x + dt * h_new
        y_new = y + dt * v_new
        if x_new >= distance:
            f = (distance - x) / (x_new - x)
            return y + f * (y_new - y)
        if h_new <= 1e-6:
            return -1e9
        h = h_new
        v = v_new
        x = x_new
        y = y_new
    return -1e9


def empty_events(capacity: int = 64) -> np.ndarray:
    """The per-frame event buffer (rows of kind, time, speed)."""
    return np.zeros((capacity, 3))
