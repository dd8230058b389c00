"""One match frame for both cloth solvers (issue 15 part 5): a fix to the ball, the near-net
test, the contact, the events or the statistics lands once.

The frame kernel takes the net's arrays as one typed structure (`NetArrays`, a namedtuple numba
passes as one argument; issue 17 part 2) instead of thirty positional ones. The solver is an
argument: SPRINGS (the seed's mass-spring cloth, symplectic Euler + Provot, game.physics.kernels)
or XPBD (game.physics.xpbd); everything else in the frame is the same code:

    per frame   kernels.frame_begin, kernels.near_net, kernels.free_net_inverse_mass, normals
    per substep net forces (kernels.cloth_forces, the patches' grid path | xpbd.predict)
                kernels.ball_substep (held, or flight, ground, posts, keeper, goal line)
                the solver's rounds (kernels.spring_rounds | xpbd.xpbd_rounds), both with the
                one ball-net contact (kernels.contact_impulse)
                kernels.net_reaction_substep while the ball touches the net
                (XPBD: net-ground on velocities, as its cloth frame does)
    end         kernels.frame_statistics (P_DIAGNOSTICS means the same for both)

With P_DIAGNOSTICS on, the frame also keeps an energy ledger while the ball is near the net
(kernels.S_LEDGER_*): every stage books the mechanical energy it removed.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from game.physics import kernels as K
from game.physics import xpbd
from game.physics.cloth import Cloth

# the solver argument of match_frame. SPRINGS is None so numba prunes the XPBD branches (and
# XPBD's the springs') before typing them: a springs frame compiles no XPBD kernel (issue 19,
# the cold start; numba prunes a branch on `arg is None`, not on an integer's value)
SPRINGS = None
XPBD = 1


class NetArrays(NamedTuple):
    """The net's arrays for the match frame (empty ones for no net, or a sleeping net)."""

    pos: np.ndarray  # (N, 3)
    vel: np.ndarray  # (N, 3)
    inv_mass: np.ndarray  # (N,)
    mass: np.ndarray  # (N,)
    springs: np.ndarray  # (S, 2) int32
    spring_runs: np.ndarray  # (R, 2) int32 (cloth.index_runs)
    stiffness: np.ndarray  # (S,)
    rest: np.ndarray  # (S,)
    max_len: np.ndarray  # (S,) Provot's limit
    tether_start: np.ndarray  # (N + 1,) int32
    anchor: np.ndarray  # (T,) int32
    tether: np.ndarray  # (T,)
    tri: np.ndarray  # (F, 3) int32
    tri_runs: np.ndarray  # (Q, 2) int32
    c_wind: np.ndarray  # (N,)
    c_skin: np.ndarray  # (N,)
    c_damp: np.ndarray  # (N,)
    force: np.ndarray  # (6, N) scratch
    normals: np.ndarray  # (N, 3)
    prev: np.ndarray  # (N, 3) XPBD: positions at the substep's start (springs: unused)
    compliance: np.ndarray  # (S,) XPBD: m/N (springs: unused)
    lam: np.ndarray  # (S,) XPBD: Lagrange multipliers (springs: unused)
    n_con: int  # springs [0, n_con) are under Provot's limit
    n_struct: int
    n_shear: int
    grid: np.ndarray  # Cloth.spring_grid's layout: the net's patches gathered per mass


def net_arrays(cloth: Cloth | None, solver_arrays: xpbd.XpbdCloth | None = None) -> NetArrays:
    """The frame's view of a cloth (no copies), or empty arrays for no net."""
    if cloth is None:
        z3 = np.zeros((0, 3))
        i2 = np.zeros((0, 2), dtype=np.int32)
        z = np.zeros(0)
        return NetArrays(z3, z3.copy(), z, z.copy(), i2, i2.copy(), z.copy(), z.copy(),
                         z.copy(), np.zeros(1, dtype=np.int32), np.zeros(0, dtype=np.int32),
                         z.copy(), np.zeros((0, 3), dtype=np.int32), i2.copy(), z.copy(),
                         z.copy(), z.copy(), np.zeros((6, 0)), z3.copy(), z3.copy(), z.copy(),
                         z.copy(), 0, 0, 0, np.zeros((1, 0)))
    a, b, _ = cloth.family_counts
    start, anchor, tether = cloth.tethers
    if solver_arrays is None:
        prev, compliance, lam = np.zeros((0, 3)), np.zeros(0), np.zeros(0)
    else:
        prev, compliance, lam = solver_arrays.prev, solver_arrays.compliance, solver_arrays.lam
    return NetArrays(cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
                     cloth.springs, cloth.spring_runs, cloth.stiffness, cloth.rest_length,
                     cloth.max_length, start, anchor, tether, cloth.triangles,
                     cloth.triangle_runs, cloth.wind_coefficient, cloth.skin_coefficient,
                     cloth.damping, cloth.force, cloth.normals, prev, compliance, lam,
                     int(cloth.n_constrained), int(a), int(b),
                     cloth.spring_grid[1])


@njit(cache=True)
def match_frame(solver, n_sub, dt, time0, prm, net, ball, track, segs, caps0, caps1, catchable,
                events, stats):
    """All substeps of one match frame: net cloth (under `solver`), ball flight, ground,
    posts, keeper and the ball-net contact. `net` is a NetArrays (empty: no net)."""
    xp = solver is not None  # pruned at compile time: see SPRINGS
    pos = net.pos
    vel = net.vel
    n_nodes = pos.shape[0]
    gravity = prm[K.P_GRAVITY]
    fix_vel = prm[K.P_PROVOT_VEL] > 0.5
    inv_dt = 1.0 / dt
    ball_dt = dt * prm[K.P_BALL_TIME]
    K.frame_begin(stats)
    residual = 0.0
    # the net's bounds at the start of the frame decide whether contact can happen at all
    near = K.near_net(pos, ball, prm)
    w_net = K.free_net_inverse_mass(net.inv_mass, net.mass) if near else 0.0
    still = xpbd.settle_length(net.rest, prm[K.P_TOLERANCE]) if xp else 0.0
    before = np.empty((n_nodes if xp else 0, 3))
    ledger = near and prm[K.P_DIAGNOSTICS] > 0.5
    e = 0.0
    if ledger:
        b0, n0, p0 = K.mechanical_energy(pos, vel, net.mass, net.springs, net.stiffness,
                                         net.rest, ball, prm)
        stats[K.S_LEDGER_ON] = 1.0
        stats[K.S_LEDGER_BALL0] = b0
        stats[K.S_LEDGER_NET0] = n0
        stats[K.S_LEDGER_PE0] = p0
        e = b0 + n0 + p0
    if n_nodes > 0:
        K.vertex_normals(pos, net.tri, net.tri_runs, net.normals, net.force)
    for sub in range(n_sub):
        time = time0 + (sub + 1) * dt
        alpha = (sub + 1) / n_sub
        if n_nodes > 0:
            if xp:
                xpbd.predict(pos, vel, net.prev, net.inv_mass, net.mass, net.c_wind, net.c_skin,
                             net.c_damp, net.normals, prm[K.P_WIND], prm[K.P_WIND + 1],
                             prm[K.P_WIND + 2], gravity, dt)
            else:
                K.cloth_forces(pos, vel, net.inv_mass, net.mass, net.springs, net.spring_runs,
                               net.stiffness, net.rest, 0, net.grid, net.c_wind, net.c_skin,
                               net.c_damp, prm[K.P_WIND], prm[K.P_WIND + 1], prm[K.P_WIND + 2],
                               gravity, dt, net.force, net.normals)
            if ledger:
                e = K.book(stats, np.intp(K.S_LEDGER_DAMPING), e, pos, vel, net.mass, net.springs,
                           net.stiffness, net.rest, ball, prm)
        K.ball_substep(ball, prm, ball_dt, segs, caps0, caps1, alpha, catchable, time, track,
                       events, stats)
        if ledger:
            e = K.book(stats, np.intp(K.S_LEDGER_OTHER), e, pos, vel, net.mass, net.springs,
                       net.stiffness, net.rest, ball, prm)
        entry_speed = np.sqrt(ball[K.B_VEL] ** 2 + ball[K.B_VEL + 1] ** 2
                              + ball[K.B_VEL + 2] ** 2)
        if xp:
            took = stats[K.S_E_CONTACT]
            touching, residual = xpbd.xpbd_rounds(pos, vel, net.prev, net.inv_mass,
                                                  net.springs, net.spring_runs, net.rest,
                                                  net.compliance, net.lam, net.max_len,
                                                  net.n_con, net.tether_start, net.anchor,
                                                  net.tether, ball, prm, dt, near, still,
                                                  before, sub == n_sub - 1, stats)
            if ledger:
                # inside the position solve the velocities are not yet known: the contact's
                # impulses book their own loss, the solve the rest of the change
                took = stats[K.S_E_CONTACT] - took
                stats[K.S_LEDGER_CONTACT] += took
                e = K.book(stats, np.intp(K.S_LEDGER_CONSTRAINT), e - took, pos, vel, net.mass,
                           net.springs, net.stiffness, net.rest, ball, prm)
        else:
            touching, residual, e = K.spring_rounds(pos, vel, net.inv_mass, net.mass,
                                                    net.springs, net.spring_runs, net.stiffness,
                                                    net.rest, net.max_len, net.n_con,
                                                    net.tether_start, net.anchor, net.tether,
                                                    ball, prm, inv_dt, fix_vel, near,
                                                    sub == n_sub - 1, stats, ledger, e,
                                                    net.grid)
        if near and touching:
            K.net_reaction_substep(pos, vel, net.mass, net.inv_mass, net.tether_start,
                                   net.anchor, net.tether, w_net, ball, prm, ball_dt, time,
                                   entry_speed, events, stats)
            if ledger:
                e = K.book(stats, np.intp(K.S_LEDGER_CONTACT), e, pos, vel, net.mass, net.springs,
                           net.stiffness, net.rest, ball, prm)
        if xp:
            K.ground_pass(pos, vel, net.inv_mass)
            if ledger:
                e = K.book(stats, np.intp(K.S_LEDGER_OTHER), e, pos, vel, net.mass, net.springs,
                           net.stiffness, net.rest, ball, prm)
    if ledger:
        b1, n1, p1 = K.mechanical_energy(pos, vel, net.mass, net.springs, net.stiffness,
                                         net.rest, ball, prm)
        stats[K.S_LEDGER_BALL1] = b1
        stats[K.S_LEDGER_NET1] = n1
        stats[K.S_LEDGER_PE1] = p1
    K.frame_statistics(pos, vel, net.springs, net.rest, net.n_struct, net.n_shear, prm, residual,
                       stats)
