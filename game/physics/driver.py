"""One match frame for both cloth solvers (issue 15 part 5): a fix to the ball, the near-net
test, the contact, the events or the statistics lands once.

The frame kernel takes the net's arrays as one typed structure (`NetArrays`, a namedtuple numba
passes as one argument; issue 17 part 2) instead of thirty positional ones. The solver is an
argument: SPRINGS (the seed's mass-spring cloth, symplectic Euler + Provot, game.physics.kernels)
or XPBD (game.physics.xpbd); everything else in the frame is the same code:

    per frame   kernels.frame_begin, kernels.near_net, kernels.free_net_inverse_mass, normals
    per substep net forces (kernels.forces_path, the patches' grid path | xpbd.predict)
                kernels.ball_substep (held, or flight, ground, posts, keeper, goal line)
                the solver's rounds (kernels.spring_rounds | xpbd.xpbd_rounds), both with the
                one ball-net contact (kernels.contact_impulse)
                kernels.net_reaction_substep while the ball touches the net
                (XPBD: net-ground on velocities, as its cloth frame does)
    end         kernels.frame_statistics (P_DIAGNOSTICS means the same for both)

With P_DIAGNOSTICS on, the frame also keeps an energy ledger while the ball is near the net
(kernels.S_LEDGER_*): every stage books the mechanical energy it removed.

A match frame compiles only the paths it takes (issue 19, the cold start): numba prunes a
branch on an argument that is None before typing it, so the solver (SPRINGS) and the ledger
(NO_LEDGER: a match reads none) leave the XPBD and ledger code out; the net's springs always
come as a layout of grid patches (net_arrays: kernels.PATCHES), so no run-by-run or one-patch
path is compiled in.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from game.physics import kernels as K
from game.physics import xpbd
from game.physics.cloth import Cloth, empty_layout, patch_layout
from game.physics.kernels import PATCHES  # a name: numba prunes on a global, not K.PATCHES

# the solver argument of match_frame. SPRINGS is None so numba prunes the XPBD branches (and
# XPBD's the springs') before typing them: a springs frame compiles no XPBD kernel (issue 19,
# the cold start; numba prunes a branch on `arg is None`, not on an integer's value)
SPRINGS = None
XPBD = 1
# the ledger argument: NO_LEDGER compiles a frame without the energy ledger (game.match's worlds
# keep no diagnostics); LEDGER keeps it in the frames with P_DIAGNOSTICS on and the ball near
NO_LEDGER = None
LEDGER = 1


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
    grid: np.ndarray  # the net's springs laid out by patch (patch_grid; kernels.PATCHES)


def net_arrays(cloth: Cloth | None, solver_arrays: xpbd.XpbdCloth | None = None) -> NetArrays:
    """The frame's view of a cloth (no copies), or empty arrays for no net (of the same types,
    so a frame with no net, or a sleeping one, runs the kernel the net's frames compiled)."""
    if cloth is None:
        z3 = np.zeros((0, 3))
        i2 = np.zeros((0, 2), dtype=np.int32)
        z = np.zeros(0)
        return NetArrays(z3, z3.copy(), z, z.copy(), i2, i2.copy(), z.copy(), z.copy(),
                         z.copy(), np.zeros(1, dtype=np.int32), np.zeros(0, dtype=np.int32),
                         z.copy(), np.zeros((0, 3), dtype=np.int32), i2.copy(), z.copy(),
                         z.copy(), z.copy(), np.zeros((6, 0)), z3.copy(), z3.copy(), z.copy(),
                         z.copy(), 0, 0, 0, empty_layout())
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
                     int(cloth.n_constrained), int(a), int(b), patch_grid(cloth))


def patch_grid(cloth: Cloth) -> np.ndarray:
    """The net's springs as the match frame takes them (kernels.PATCHES: grid_forces_integrate
    and patch_provot_pass over cloth.patch_layout): Cloth.spring_grid's layout for a cloth of
    several grid patches; a cloth that is one grid patch gets the same layout with its
    constraint's steps (patch_provot_pass then does what grid_provot_pass does, bit for bit).
    A cloth of no grid patches cannot be a match's net (its frame would need the run-by-run
    path, which a match frame leaves out)."""
    nv, grid = cloth.spring_grid
    if grid is not None:
        if nv is None:
            return grid
        layout = patch_layout(len(cloth.positions), cloth.springs, cloth.stiffness,
                              cloth.rest_length, cloth.max_length, cloth.n_constrained,
                              np.array([[0, len(cloth.positions) // nv, nv]]))
        if layout is not None:
            return layout
    raise ValueError(f"cloth {cloth.name!r}: a match frame steps a net made of grid patches "
                     "only (Cloth.spring_grid found none)")


@njit(cache=True)
def match_frame(solver, ledger, n_sub, dt, time0, prm, net, ball, track, segs, caps0, caps1,
                catchable, events, stats):
    """All substeps of one match frame: net cloth (under `solver`), ball flight, ground,
    posts, keeper and the ball-net contact. `net` is a NetArrays (empty: no net); `ledger`
    LEDGER or NO_LEDGER."""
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
    booking = near and prm[K.P_DIAGNOSTICS] > 0.5  # every `ledger is not None` is pruned
    e = 0.0
    if ledger is not None and booking:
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
                K.forces_path(PATCHES, pos, vel, net.inv_mass, net.mass, net.springs,
                              net.spring_runs, net.stiffness, net.rest, net.grid, net.c_wind,
                              net.c_skin, net.c_damp, prm[K.P_WIND], prm[K.P_WIND + 1],
                              prm[K.P_WIND + 2], gravity, dt, net.force, net.normals)
            if ledger is not None and booking:
                e = K.book(stats, np.intp(K.S_LEDGER_DAMPING), e, pos, vel, net.mass, net.springs,
                           net.stiffness, net.rest, ball, prm)
        K.ball_substep(ball, prm, ball_dt, segs, caps0, caps1, alpha, catchable, time, track,
                       events, stats)
        if ledger is not None and booking:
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
            if ledger is not None and booking:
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
                                                    sub == n_sub - 1, stats, ledger, booking,
                                                    e, net.grid)
        if near and touching:
            K.net_reaction_substep(pos, vel, net.mass, net.inv_mass, net.tether_start,
                                   net.anchor, net.tether, w_net, ball, prm, ball_dt, time,
                                   entry_speed, events, stats)
            if ledger is not None and booking:
                e = K.book(stats, np.intp(K.S_LEDGER_CONTACT), e, pos, vel, net.mass, net.springs,
                           net.stiffness, net.rest, ball, prm)
        if xp:
            K.ground_pass(pos, vel, net.inv_mass)
            if ledger is not None and booking:
                e = K.book(stats, np.intp(K.S_LEDGER_OTHER), e, pos, vel, net.mass, net.springs,
                           net.stiffness, net.rest, ball, prm)
    if ledger is not None and booking:
        b1, n1, p1 = K.mechanical_energy(pos, vel, net.mass, net.springs, net.stiffness,
                                         net.rest, ball, prm)
        stats[K.S_LEDGER_BALL1] = b1
        stats[K.S_LEDGER_NET1] = n1
        stats[K.S_LEDGER_PE1] = p1
    K.frame_statistics(pos, vel, net.springs, net.rest, net.n_struct, net.n_shear, prm, residual,
                       stats)
