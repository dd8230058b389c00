"""MatchWorld: one penalty kick's physics (ball, goal, net, flags, keeper), stepped per frame.

Components are optional (`net=False`, `flags=0`) so a scene can declare what it needs; each
counts the substeps it has taken (`component_steps`). The world decides the substeps of each
frame from the springs' stability bound and the ball's speed near the goal (docs/PHYSICS.md),
calls one numba kernel for ball + net + keeper and one per flag, then reads the outcome
(game.physics.referee). The air is game.physics.wind's; `step` names each stage of a frame.
"""

from __future__ import annotations

import math
import time as clock
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from game.physics import driver, rest_cache, xpbd
from game.physics import kernels as K
from game.physics.cloth import Cloth
from game.physics.constants import (
    AIR_DENSITY,
    BALL_AREA,
    BALL_INERTIA,
    BALL_MASS,
    BALL_RADIUS,
    FRAME_DT,
    GOAL_HALF_WIDTH,
    GOAL_HEIGHT,
    GOAL_LINE_BACK,
    GRAVITY,
    PENALTY_MARK,
)
from game.physics.goal import build_flags, build_net, goal_frame
from game.physics.keeper import PART_NAMES, KeeperBody, KeeperSpec, catching_mask, length
from game.physics.presets import SOLVERS, PhysicsPreset, get_preset
from game.physics.referee import Outcome, Referee
from game.physics.sleep import ClothSchedule, SleepRule, settle_to_rest
from game.physics.wind import TURBULENCE_HZ, flag_air, gusting

EVENT_KINDS = {K.EV_POST: "post", K.EV_NET: "net", K.EV_KEEPER: "keeper", K.EV_CATCH: "catch",
               K.EV_GROUND: "ground"}


@dataclass(frozen=True)
class Shot:
    """A kick: speed (m/s), the point on the goal plane z = 0 it is aimed at, spin (rad/s).

    The launch direction is solved so that a spinless ball in still air crosses z = 0 at
    (aim_x, aim_y); spin and wind then bend it away from that point (that is the curl).
    """

    speed: float
    aim_x: float
    aim_y: float
    spin: tuple[float, float, float] = (0.0, 0.0, 0.0)


class Event(NamedTuple):
    kind: str  # kick, post, net, keeper, catch, ground
    time: float
    speed: float  # m/s (impact speed)


# rest shapes by (how, preset, cloth name, iterations): a process builds many worlds of a preset
_REST_CACHE: dict[tuple, np.ndarray] = {}
HANG_SECONDS = 1.5  # how long settled_cloth lets a cloth hang


def set_cloth_params(prm: np.ndarray, pr: PhysicsPreset) -> None:
    """The numbers every cloth frame reads: gravity, Provot's velocity fix, and when the
    constraint rounds stop."""
    prm[K.P_GRAVITY] = GRAVITY
    prm[K.P_PROVOT_VEL] = 1.0 if pr.provot_velocity else 0.0
    prm[K.P_TOLERANCE] = pr.constraint_tolerance
    prm[K.P_STRAIN_ROUNDS] = pr.strain_rounds
    prm[K.P_STRAIN_TOLERANCE] = pr.strain_tolerance
    prm[K.P_STRAIN_ROUNDS_END] = pr.strain_rounds_end


def still_air_params(preset: PhysicsPreset, iterations: int) -> np.ndarray:
    """Kernel parameters for hanging a lone cloth to rest: gravity, still air, no ball."""
    prm = np.zeros(K.N_PARAMS)
    set_cloth_params(prm, preset)
    prm[K.P_ITERATIONS] = iterations
    return prm


def _cached_rest(cloth: Cloth, key: tuple, settle: Callable[[], None]) -> None:
    """Make the shape `settle()` leaves the cloth in its rest state, settling once per key:
    once per process (_REST_CACHE), and across processes through the disk cache of
    game.physics.rest_cache (keyed by a digest of the cloth, the key and the physics code)."""
    shape = _REST_CACHE.get(key)
    if shape is None:
        digest = rest_cache.shape_digest(cloth, key)
        shape = rest_cache.load(digest, cloth.positions.shape)
        if shape is None:
            settle()
            shape = cloth.positions.copy()
            rest_cache.store(digest, shape)
        cloth.substeps = 0
        _REST_CACHE[key] = shape
    cloth.positions[:] = shape
    cloth.settle_here()


def settled_cloth(cloth: Cloth, preset: PhysicsPreset, iterations: int) -> None:
    """Let a cloth hang under gravity in still air and make that its rest state (cached).

    `iterations`: the constraint rounds the world steps this cloth with."""
    def hang() -> None:
        prm = still_air_params(preset, iterations)
        stats = np.zeros(K.N_STATS)
        n_sub = substeps_for(cloth, preset, FRAME_DT)
        arrays = xpbd.prepare(cloth, preset.compliance) if preset.solver == "xpbd" else None
        for _ in range(int(HANG_SECONDS / FRAME_DT)):
            if arrays is not None:
                xpbd.run_cloth(cloth, arrays, prm, n_sub, FRAME_DT / n_sub, iterations, stats)
            else:
                lone_frame(cloth, prm, n_sub, FRAME_DT / n_sub, stats)

    _cached_rest(cloth, ("hung", preset, cloth.name, iterations), hang)


def relaxed_cloth(cloth: Cloth, preset: PhysicsPreset, iterations: int) -> None:
    """Give a (settled) cloth a rest state that is really at rest, so it can fall asleep
    (game.physics.sleep.settle_to_rest; cached). A scene's world does this after
    settled_cloth, whose shape it starts from; it steps the springs whatever the solver.

    `iterations`: the constraint rounds the world steps this cloth with (the rest shape
    depends on them)."""
    def relax() -> None:
        prm = still_air_params(preset, iterations)
        prm[K.P_TOLERANCE] = 0.0  # as it always was here: every round runs, no early stop
        stats = np.zeros(K.N_STATS)

        def step_frame(c: Cloth) -> None:
            n = substeps_for(c, preset, FRAME_DT)
            lone_frame(c, prm, n, FRAME_DT / n, stats)

        settle_to_rest(cloth, step_frame)

    _cached_rest(cloth, ("relaxed", preset, cloth.name, iterations), relax)


def substeps_for(cloth: Cloth | None, preset: PhysicsPreset, dt: float) -> int:
    """Fewest substeps that keep a cloth inside its spring stability bound (and the preset's).

    XPBD, or no cloth at all (a world without a net), has no such bound: the preset's
    substeps."""
    springs = cloth is not None and preset.solver == "springs"
    bound = cloth.stable_dt() * preset.stability_safety if springs else math.inf
    need = math.ceil(dt / bound) if math.isfinite(bound) and bound > 0 else 1
    return max(1, math.ceil(preset.substeps * dt / FRAME_DT), need)


def run_cloth(cloth: Cloth, prm: np.ndarray, n_sub: int, dt: float, stats: np.ndarray) -> None:
    """All substeps of one frame for a lone cloth (one call of the frame kernel of its
    springs' kind, kernels.frame_kernel: a flag's is cloth_frame)."""
    a, b, _ = cloth.family_counts
    start, anchor, tether = cloth.tethers
    nv, grid = cloth.spring_grid
    frame = K.frame_kernel(nv, grid)
    frame(n_sub, dt, prm, cloth.positions, cloth.velocities, cloth.inv_mass, cloth.masses,
          cloth.springs, cloth.spring_runs, cloth.stiffness, cloth.rest_length,
          cloth.max_length, cloth.n_constrained, start, anchor, tether, a, b, cloth.triangles,
          cloth.triangle_runs, cloth.wind_coefficient, cloth.skin_coefficient, cloth.damping,
          cloth.force, cloth.normals, nv, grid, stats)
    cloth.substeps += n_sub


def lone_frame(cloth: Cloth, prm: np.ndarray, n_sub: int, dt: float, stats: np.ndarray) -> None:
    """One springs frame of a cloth hanging or relaxing alone (settled_cloth, relaxed_cloth):
    run_cloth's, but a cloth of several grid patches (the net) goes through the match frame
    it plays in, with no ball (prm's P_BALL_ACTIVE is 0: driver.match_frame's springs
    substeps are then kernels.patches_frame's, bit for bit; `stats` gets the match frame's
    numbers). So hanging the net compiles no frame kernel of its own (issue 19, the cold
    start: patches_frame would be one more big compile, besides the flags' cloth_frame)."""
    nv, grid = cloth.spring_grid
    if nv is not None or grid is None:
        run_cloth(cloth, prm, n_sub, dt, stats)
        return
    stats[K.S_EVENTS] = 0.0
    driver.match_frame(driver.SPRINGS, driver.NO_LEDGER, n_sub, dt, 0.0, prm,
                       driver.net_arrays(cloth), np.zeros(K.N_BALL), np.zeros(K.N_TRACK),
                       np.zeros((0, 7)), np.zeros((0, 7)), np.zeros((0, 7)),
                       np.zeros(0, dtype=np.int8), K.empty_events(), stats)
    cloth.substeps += n_sub


def step_cloth(cloth: Cloth, arrays: xpbd.XpbdCloth | None, prm: np.ndarray, n_sub: int,
               dt: float, iterations: int, stats: np.ndarray) -> None:
    """All substeps of one frame for a lone cloth under its solver: XPBD when given its
    arrays, else the springs (whose rounds are prm's P_ITERATIONS)."""
    if arrays is not None:
        xpbd.run_cloth(cloth, arrays, prm, n_sub, dt, iterations, stats)
    else:
        run_cloth(cloth, prm, n_sub, dt, stats)


class EnergyLedger(NamedTuple):
    """One match frame's energy ledger (J), from the kernel's S_LEDGER_* statistics: what each
    stage removed (damping, constraint, contact, other); the ball's kinetic, the net's kinetic
    + elastic and the gravitational energy at the frame's start (0) and end (1); `touching`,
    the substeps the ball touched the net."""

    damping: float
    constraint: float
    contact: float
    other: float
    ball0: float
    ball1: float
    net0: float
    net1: float
    gravity0: float
    gravity1: float
    touching: float


# the stats slot of each EnergyLedger field, in its order
LEDGER_SLOTS: tuple[int, ...] = (K.S_LEDGER_DAMPING, K.S_LEDGER_CONSTRAINT, K.S_LEDGER_CONTACT,
                                 K.S_LEDGER_OTHER, K.S_LEDGER_BALL0, K.S_LEDGER_BALL1,
                                 K.S_LEDGER_NET0, K.S_LEDGER_NET1, K.S_LEDGER_PE0,
                                 K.S_LEDGER_PE1, K.S_CONTACT_SUBSTEPS)


def ledger_of(stats: np.ndarray) -> EnergyLedger:
    """The frame's ledger as the kernel booked it in `stats`."""
    return EnergyLedger(*(float(stats[slot]) for slot in LEDGER_SLOTS))


def energy_report(ledgers: list[EnergyLedger | None], frame_dt: float = FRAME_DT
                  ) -> dict[str, float] | None:
    """Where the ball's energy went when it hit the net (issue 15): from the start of the
    first frame the ball touched the net to the end of the frame, within the unbroken run of
    ledger frames after it, where the net's kinetic + elastic energy peaked. The parts add up
    to the ball's kinetic loss: net gain + gravitational gain + what each stage removed
    (`unaccounted` is the remainder, rounding when every stage books). None: no contact."""
    first = next((f for f, led in enumerate(ledgers)
                  if led is not None and led.touching > 0), None)
    if first is None:
        return None
    window: list[EnergyLedger] = []
    for led in ledgers[first:]:  # the unbroken run of ledger frames from the first touch
        if led is None:
            break
        window.append(led)
    peak = max(range(len(window)), key=lambda k: window[k].net1)
    start, end = window[0], window[peak]
    run = window[:peak + 1]
    part = {"damping": sum(led.damping for led in run),
            "constraint": sum(led.constraint for led in run),
            "contact": sum(led.contact for led in run), "other": sum(led.other for led in run)}
    lost = start.ball0 - end.ball1
    net = end.net1 - start.net0
    gravity = end.gravity1 - start.gravity0
    return {"ball_kinetic_lost": lost, "net_kinetic_elastic_peak": net,
            "dissipated_damping": part["damping"],
            "dissipated_constraint": part["constraint"],
            "dissipated_contact": part["contact"], "other": part["other"],
            "gravitational_gained": gravity,
            "unaccounted": lost - net - gravity - sum(part.values()),
            "from_time": first * frame_dt, "peak_time": (first + peak + 1) * frame_dt}


def set_fixed_params(prm: np.ndarray, pr: PhysicsPreset) -> None:
    """The match kernel's numbers that never change in a world (the power hooks and the frame's
    own: MatchWorld._set_ball_params and step)."""
    set_cloth_params(prm, pr)
    prm[K.P_DELTA] = pr.net_contact_gap
    prm[K.P_RADIUS] = BALL_RADIUS
    prm[K.P_MASS] = BALL_MASS
    prm[K.P_DRAG_K] = 0.5 * AIR_DENSITY * pr.drag_coefficient * BALL_AREA
    prm[K.P_LIFT_K] = 0.5 * AIR_DENSITY * BALL_AREA
    prm[K.P_LIFT_SLOPE] = pr.lift_slope
    prm[K.P_LIFT_MAX] = pr.lift_max
    prm[K.P_SPIN_TAU] = pr.spin_decay_time
    prm[K.P_E_GROUND] = pr.ground_restitution
    prm[K.P_MU_GROUND] = pr.ground_friction
    prm[K.P_ROLL] = pr.rolling_resistance
    prm[K.P_E_POST] = pr.post_restitution
    prm[K.P_E_KEEPER] = pr.keeper_restitution
    prm[K.P_MU_KEEPER] = pr.keeper_friction
    prm[K.P_INERTIA] = BALL_INERTIA
    prm[K.P_LINE_BACK] = GOAL_LINE_BACK
    prm[K.P_HALF_WIDTH] = GOAL_HALF_WIDTH
    prm[K.P_HEIGHT] = GOAL_HEIGHT
    prm[K.P_FRAME_DT] = FRAME_DT
    prm[K.P_NET_FRICTION] = pr.net_friction
    prm[K.P_NET_MU] = pr.net_twine_friction
    prm[K.P_NET_TAUT] = pr.net_taut
    prm[K.P_NET_HOLD_DEPTH] = pr.net_hold_depth
    prm[K.P_PUSH_LIMIT] = pr.net_push_slack


class MatchWorld:
    """The physics of one penalty kick, stepped in fixed 1/60 s frames (see ARCHITECTURE.md)."""

    def __init__(self, preset: str | PhysicsPreset = "medium", keeper: KeeperSpec | None = None,
                 wind: tuple[float, float, float] = (0.0, 0.0, 0.0), seed: int = 0,
                 net: bool | None = None, flags: int | None = None,
                 goalkeeper: bool = True, diagnostics: bool = True, ball: bool = True,
                 sleep: SleepRule | None = None) -> None:
        self.preset = get_preset(preset)
        if self.preset.solver not in SOLVERS:
            raise ValueError(f"physics solver {self.preset.solver!r}: one of {', '.join(SOLVERS)}")
        self.seed = int(seed)
        # strain statistics cost a pass over the springs per frame: tools and tests want them,
        # a match may turn them off (max_strain_* then stay at 1.0)
        self.diagnostics = bool(diagnostics)
        rng = np.random.default_rng(self.seed)
        self._gust_phase = rng.uniform(0.0, 2.0 * math.pi, size=3)
        self._turbulence_phase = rng.uniform(0.0, 2.0 * math.pi, size=len(TURBULENCE_HZ))
        want_net = self.preset.net if net is None else bool(net)
        n_flags = self.preset.flags if flags is None else int(flags)
        if not 0 <= n_flags <= 2:
            raise ValueError(f"flags = {n_flags}: the goal has room for 0 to 2 flags")
        self.net: Cloth | None = None
        if want_net:
            self.net = build_net(self.preset)
            settled_cloth(self.net, self.preset, self.preset.iterations)
        self.flags: list[Cloth] = build_flags(self.preset, n_flags)
        for flag in self.flags:
            settled_cloth(flag, self.preset, self.preset.flag_iterations)
        # a scene without a ball never integrates it (game.physics.scene_world)
        self.has_ball = bool(ball)
        self.keeper = KeeperBody(keeper or KeeperSpec())
        self.has_keeper = bool(goalkeeper)
        self.keeper_part_names: tuple[str, ...] = PART_NAMES if self.has_keeper else ()
        self._catchable = catching_mask() if self.has_keeper else np.zeros(0, dtype=np.int8)
        self._segs = goal_frame()
        self._prm = np.zeros(K.N_PARAMS)
        self._ball = np.zeros(K.N_BALL)
        self._track = np.zeros(K.N_TRACK)
        self._stats = np.zeros(K.N_STATS)
        self._flag_stats = np.zeros(K.N_STATS)
        self._events_buf = K.empty_events()
        self._substeps_kept: dict[tuple, int] = {}  # _substeps_for
        # XPBD's own arrays per cloth (compliance, multipliers, previous positions)
        self._xpbd: dict[str, xpbd.XpbdCloth] = {}
        if self.preset.solver == "xpbd":
            self._xpbd = {c.name: xpbd.prepare(c, self.preset.compliance) for c in self.cloths}
        # the match frame's view of the net (game.physics.driver), and of no net
        self._solver = driver.XPBD if self._xpbd else driver.SPRINGS
        self._net_arrays = driver.net_arrays(
            self.net, self._xpbd.get(self.net.name) if self.net is not None else None)
        self._no_net_arrays = driver.net_arrays(None)
        self.last_step_ms = 0.0
        self.mean_step_ms = 0.0
        self._timed_steps = 0
        # hooks for powers (defaults per ARCHITECTURE.md)
        self.keeper_scale = 1.0
        self.keeper_speed_factor = 1.0
        self.ball_time_scale = 1.0
        self.catch_speed = self.preset.catch_speed
        self.wind = np.asarray(wind, dtype=np.float64).copy()
        self.gust = 0.0
        self.warnings: list[str] = []
        self.component_steps: dict[str, int] = {}
        # sleeping and culling (game.physics.sleep); None steps every cloth every frame
        self.schedule = ClothSchedule(self, sleep) if sleep is not None else None
        self._referee = Referee(self.preset.net_depth, self.preset.kick_timeout)
        self.reset()

    # --- setup ----------------------------------------------------------------------------

    def reset(self) -> None:
        """Ball on the penalty mark, keeper standing at x = 0, nets at rest, clock at zero."""
        self.time = 0.0
        self.kick_time: float | None = None
        self.shot: Shot | None = None
        self._referee.reset()
        self.events: list[Event] = []
        self._ball[:] = 0.0
        self._ball[K.B_POS:K.B_POS + 3] = (PENALTY_MARK[0], BALL_RADIUS, PENALTY_MARK[1])
        self._ball[K.B_CAUGHT] = -1.0
        self._ball[K.B_IN_NET] = -1e9
        self._prm[K.P_BALL_ACTIVE] = 0.0
        self._track[:] = -1.0
        self._track[K.T_CROSSED] = 0.0
        self._track[K.T_IN_MOUTH] = 0.0
        self.ball_orientation = np.eye(3)
        self._turns = 0
        self.max_strain_structural = 1.0
        self.max_strain_shear = 1.0
        self.max_strain_flags = 1.0  # largest structural or shear l / l0 on either flag
        self.max_penetration = 0.0
        self.max_held_depth = 0.0
        self.nonfinite_frames = 0
        self.finite = True
        self.last_substeps = 0
        self.last_ledger: EnergyLedger | None = None
        for cloth in self.cloths:
            cloth.reset()
        if self.schedule is not None:
            self.schedule.reset()
        self.keeper.scale = self.keeper_scale
        self.keeper.reset()
        self._caps_prev = self.keeper_capsules.copy()

    @property
    def cloths(self) -> list[Cloth]:
        return ([self.net] if self.net is not None else []) + self.flags

    # --- inputs -----------------------------------------------------------------------------

    def keeper_move(self, intent: float) -> None:
        """Lateral intent -1..1 along the line (+1 toward +x); ignored once a dive launched."""
        self.keeper.move(intent)

    def keeper_dive(self, kind: str) -> bool:
        """"left" (-x) | "right" (+x) | "up" | "none"; at most once per kick (False if refused).

        A dive chosen before the kick launches at once; one chosen after it launches no sooner
        than the keeper's reaction time after the kick.
        """
        return self.keeper.dive(kind, self.time)

    def kick(self, shot: Shot) -> None:
        """Strike the ball from where it lies (the mark after reset)."""
        if not self.has_ball:
            raise RuntimeError("this world has no ball: its scene does not declare one")
        if self.kick_time is not None:
            raise RuntimeError("the ball was already kicked: reset() first")
        if not (math.isfinite(shot.speed) and shot.speed > 0):
            raise ValueError(f"shot speed {shot.speed!r} must be a positive number")
        numbers = (shot.aim_x, shot.aim_y, *shot.spin)
        if len(shot.spin) != 3 or not all(math.isfinite(float(v)) for v in numbers):
            raise ValueError(f"shot aim and spin must be finite numbers (spin: 3 of them): {shot}")
        self.shot = shot
        self.kick_time = self.time
        pos = self._ball[K.B_POS:K.B_POS + 3]
        self._set_ball_params()
        self._ball[K.B_VEL:K.B_VEL + 3] = launch_velocity(shot, pos, self._prm)
        self._ball[K.B_SPIN:K.B_SPIN + 3] = shot.spin
        self._prm[K.P_BALL_ACTIVE] = 1.0
        self.events.append(Event("kick", self.time, float(shot.speed)))

    def set_wind(self, u: tuple[float, float, float], gust: float = 0.0) -> None:
        """Mean wind velocity (m/s) and gust strength (0..1: the wind swings by that share)."""
        wind = np.asarray(u, dtype=np.float64).copy()
        if wind.shape != (3,) or not np.isfinite(wind).all() or not math.isfinite(gust):
            raise ValueError(f"wind {u!r} (gust {gust!r}) must be 3 finite numbers and one more")
        self.wind = wind
        self.gust = float(gust)

    # --- stepping ---------------------------------------------------------------------------

    def wind_at(self, t: float) -> np.ndarray:
        """The wind with its gusts at time t (game.physics.wind.gusting)."""
        return gusting(self.wind, self.gust, self._gust_phase, t)

    def flag_wind(self, t: float, gusted: np.ndarray | None = None) -> np.ndarray:
        """The air a flag feels at time t: wind_at(t) (or `gusted`, when the caller has it
        already) and its across-wind turbulence, with phases from the world's seed
        (game.physics.wind.flag_air)."""
        return flag_air(self.wind, self.wind_at(t) if gusted is None else gusted,
                        self._turbulence_phase, t)

    def _set_ball_params(self) -> None:
        """The numbers the kernels read: fixed ones once, the power hooks every frame."""
        prm = self._prm
        if prm[K.P_MASS] == 0.0:
            set_fixed_params(prm, self.preset)
        prm[K.P_CATCH_SPEED] = self.catch_speed
        prm[K.P_BALL_TIME] = self.ball_time_scale
        prm[K.P_DIAGNOSTICS] = 1.0 if self.diagnostics else 0.0
        prm[K.P_ITERATIONS] = self.preset.iterations

    def match_substeps(self, dt: float) -> int:
        """Substeps for ball + net this frame: the stability bound, and near the goal the ball
        may move at most `ball_travel` radii per substep (no tunnelling through net or posts)."""
        pr = self.preset
        n = self._substeps_for(self.net, dt)
        if self.kick_time is not None and self._ball[K.B_CAUGHT] < 0:
            pos = self._ball[K.B_POS:K.B_POS + 3]
            speed = length(self._ball[K.B_VEL:K.B_VEL + 3])
            travel = speed * dt * self.ball_time_scale
            near = (pos[2] < 2.5 + travel and pos[2] > -pr.net_depth - 1.0 - travel
                    and abs(pos[0]) < GOAL_HALF_WIDTH + 2.0 + travel)
            if near:
                n = max(n, math.ceil(travel / (pr.ball_travel * BALL_RADIUS)))
        if n > pr.max_substeps:
            self._warn(f"{n} substeps needed this frame, capped at {pr.max_substeps}: "
                       "stiffness or time step too large for this preset")
            n = pr.max_substeps
        return n

    def _substeps_for(self, cloth: Cloth | None, dt: float) -> int:
        """substeps_for this world's preset, kept per (cloth, dt): a cloth's stability bound
        is fixed once it is built, and every frame asks again for the same dt."""
        key = (None if cloth is None else cloth.name, dt)
        n = self._substeps_kept.get(key)
        if n is None:
            n = self._substeps_kept[key] = substeps_for(cloth, self.preset, dt)
        return n

    def _warn(self, message: str) -> None:
        if message not in self.warnings:
            self.warnings.append(message)
            warnings.warn(message, RuntimeWarning, stacklevel=3)

    def step(self, dt: float = FRAME_DT) -> None:
        """Advance one frame (FRAME_DT; a longer dt, e.g. a hiccup, takes more substeps).

        The stages, in order: the frame's parameters and wind, the keeper's pose, the match
        frame (ball, net and their contact: one kernel call), what that frame counted and
        met, the flags, the ball's finiteness, then the clock and the outcome."""
        started = clock.perf_counter()
        wind = self._begin_frame(dt)
        caps0, caps1 = self._pose_keeper(dt)
        net_on = self._net_awake()
        ball_before = self._ball.copy()
        n_sub = self._match_frame(dt, net_on, caps0, caps1)
        finite = self._book_match_frame(n_sub, net_on, wind)
        finite = self._step_flags(dt, wind) and finite
        finite = self._ball_finite(ball_before) and finite
        self._end_frame(dt, finite)
        self._time_step(started)

    def _begin_frame(self, dt: float) -> np.ndarray:
        """Drop the last frame's events (a kick struck this instant stays), set the frame's
        parameters and the wind, plan the cloths' frames; the wind blowing now."""
        self.events = [e for e in self.events if e.kind == "kick" and e.time == self.time]
        self._set_ball_params()
        wind = self.wind_at(self.time)
        self._prm[K.P_WIND:K.P_WIND + 3] = wind
        self._prm[K.P_FRAME_DT] = dt
        if self.schedule is not None:
            self.schedule.plan(dt)
        return wind

    def _pose_keeper(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Move the keeper through the frame (he sees the ball once it is kicked and free):
        his capsules at the frame's start and end, between which the kernel sweeps them."""
        caps0 = self._caps_prev
        self.keeper.scale = self.keeper_scale
        self.keeper.speed_factor = self.keeper_speed_factor
        if self.has_keeper:  # a world without a keeper never poses one
            ball = None
            if self.kick_time is not None and self._ball[K.B_CAUGHT] < 0:
                ball = (self._ball[K.B_POS:K.B_POS + 3], self._ball[K.B_VEL:K.B_VEL + 3])
            self.keeper.update(self.time, dt, self.kick_time, ball)
        return caps0, self.keeper_capsules

    def _net_awake(self) -> bool:
        """The net steps this frame (a sleeping net is handed to the kernel as no net at all:
        it costs nothing)."""
        return self.net is not None and (
            self.schedule is None or self.schedule.frames_for(self.net.name) > 0)

    def _match_frame(self, dt: float, net_on: bool, caps0: np.ndarray,
                     caps1: np.ndarray) -> int:
        """Ball, net and their contact through the frame: one call of the frame driver under
        the preset's solver, and its energy ledger; the substeps it took (0: nothing moved)."""
        a = self._net_arrays if net_on else self._no_net_arrays
        n_sub = self.match_substeps(dt) if net_on or self.kick_time is not None else 0
        self.last_substeps = n_sub
        st = self._stats
        st[K.S_EVENTS] = 0.0
        st[K.S_FINITE] = 1.0
        if n_sub > 0:
            # the ledger is compiled in only where diagnostics are on (driver.NO_LEDGER)
            driver.match_frame(self._solver, driver.LEDGER if self.diagnostics
                               else driver.NO_LEDGER, n_sub, dt / n_sub, self.time, self._prm,
                               a, self._ball, self._track, self._segs, caps0, caps1,
                               self._catchable, self._events_buf, st)
        self._caps_prev = caps1.copy()
        # the frame's energy ledger (kernels.S_LEDGER_*): kept with diagnostics near the net
        self.last_ledger = (ledger_of(st) if n_sub > 0 and st[K.S_LEDGER_ON] > 0.5 else None)
        return n_sub

    def _book_match_frame(self, n_sub: int, net_on: bool, wind: np.ndarray) -> bool:
        """Count each part's substeps, keep the net's worst strain and penetration (or reset a
        net that went non-finite), and take the frame's events; False: the net was reset."""
        st = self._stats
        self._count("ball", n_sub if self.kick_time is not None else 0)
        if self.has_keeper:
            self._count("keeper", 1)
        if wind.any():
            self._count("wind", 1)  # frames the wind blew (a scene may declare it off)
        finite = True
        if net_on:
            self.net.substeps += n_sub
            self._count("net", n_sub)
            if st[K.S_FINITE] < 0.5:
                finite = False
                self._recover(self.net)
            else:
                self.max_strain_structural = max(self.max_strain_structural,
                                                 float(st[K.S_STRAIN_STRUCT]))
                self.max_strain_shear = max(self.max_strain_shear, float(st[K.S_STRAIN_SHEAR]))
                self.max_penetration = max(self.max_penetration, float(st[K.S_PENETRATION]))
                self.max_held_depth = max(self.max_held_depth, float(st[K.S_HELD_DEPTH]))
        for i in range(int(st[K.S_EVENTS])):
            kind, t, speed = self._events_buf[i]
            event = Event(EVENT_KINDS[float(kind)], float(t), float(speed))
            self.events.append(event)
            if event.kind in ("keeper", "catch") and self.has_keeper:  # his arms answer it
                self.keeper.touched("parry" if event.kind == "keeper" else "catch", event.time)
        return finite

    def _step_flags(self, dt: float, wind: np.ndarray) -> bool:
        """Each flag's frame (one kernel call each) in the flags' own air (from `wind`, the
        frame's wind_at) and rounds, unless asleep; False: a flag went non-finite and was
        reset."""
        fs = self._flag_stats
        self._prm[K.P_ITERATIONS] = self.preset.flag_iterations
        if self.flags:
            self._prm[K.P_WIND:K.P_WIND + 3] = self.flag_wind(self.time, wind)
        finite = True
        for flag in self.flags:
            # asleep: 0 frames; unseen: 0 or 1; making up unseen time: 2 (game.physics.sleep)
            frames = 1 if self.schedule is None else self.schedule.frames_for(flag.name)
            if frames == 0:
                continue
            n_flag = self._substeps_for(flag, dt * frames)
            step_cloth(flag, self._xpbd.get(flag.name), self._prm, n_flag, dt * frames / n_flag,
                       self.preset.flag_iterations, fs)
            self._count(flag.name, n_flag)
            if fs[K.S_FINITE] < 0.5:
                finite = False
                self._recover(flag)
            elif self.diagnostics:
                self.max_strain_flags = max(self.max_strain_flags, float(fs[K.S_STRAIN_STRUCT]),
                                            float(fs[K.S_STRAIN_SHEAR]))
        return finite

    def _ball_finite(self, before: np.ndarray) -> bool:
        """A ball that went non-finite is stopped where it last was finite (False)."""
        # the sum of its 18 numbers is finite exactly when each is (none is near 1e307: a sum
        # cannot overflow), and costs a third of np.isfinite(...).all()
        if math.isfinite(self._ball.sum()):
            return True
        self._ball[:] = before
        self._ball[K.B_VEL:K.B_VEL + 3] = 0.0
        self._warn("the ball went non-finite: it was stopped where it last was finite")
        return False

    def _end_frame(self, dt: float, finite: bool) -> None:
        """Note a non-finite frame, turn the ball, advance the clock, let the cloths' schedule
        see the frame, and decide the kick if it is decided now."""
        if not finite:
            self.nonfinite_frames += 1
        self.finite = finite
        self._turn_ball(dt)
        self.time += dt
        if self.schedule is not None:
            self.schedule.after(dt)
        referee = self._referee
        if referee.outcome is None:
            referee.decide(self._track, self._ball, self.time, self.kick_time)
            if referee.outcome is not None and self.has_keeper:
                # he gets up, then celebrates or slumps (game.anim.keeper)
                self.keeper.react(referee.outcome.kind, self.time)

    def _time_step(self, started: float) -> None:
        """The step's wall time, and its mean for the F3 overlay."""
        self.last_step_ms = (clock.perf_counter() - started) * 1e3
        self._timed_steps += 1
        if self._timed_steps == 2:  # a world's first step may hold numba's compile: not in the mean
            self.mean_step_ms = self.last_step_ms
        elif self._timed_steps > 2:
            self.mean_step_ms += 0.05 * (self.last_step_ms - self.mean_step_ms)

    def wake(self, cloth: str | None = None) -> None:
        """A power touches a cloth (or all of them): it steps again from the next frame."""
        if self.schedule is not None:
            self.schedule.wake(cloth)

    def _count(self, name: str, n: int) -> None:
        self.component_steps[name] = self.component_steps.get(name, 0) + n

    def _recover(self, cloth: Cloth) -> None:
        """A cloth went non-finite: put it back at rest so the NaN cannot spread; play on."""
        cloth.reset()
        cloth.resets += 1
        self._warn(f"{cloth.name} went non-finite and was reset")

    def _turn_ball(self, dt: float) -> None:
        w = self._ball[K.B_SPIN:K.B_SPIN + 3]
        rate = length(w)
        angle = rate * dt * self.ball_time_scale
        if angle < 1e-12:
            return
        k = w / rate
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        rot = np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx
        m = rot @ self.ball_orientation
        self._turns += 1
        if self._turns % 120 == 0:  # now and then, wash out rounding so it stays a rotation
            u, _, vt = np.linalg.svd(m)
            m = u @ vt
        self.ball_orientation = m

    # --- outcome ----------------------------------------------------------------------------

    @property
    def outcome(self) -> Outcome | None:
        return self._referee.outcome

    @property
    def settled(self) -> bool:
        """The kick is over: decided `settle_after` s ago (the banner has been shown), or the
        kick's time and that are both spent."""
        if self.kick_time is None:
            return False
        if self.time - self.kick_time >= self.preset.kick_timeout + self.preset.settle_after:
            return True
        decided_at = self._referee.decided_at
        return decided_at is not None and self.time - decided_at >= self.preset.settle_after

    # --- state for the frame description and tools -----------------------------------------

    @property
    def ball_position(self) -> np.ndarray:
        return self._ball[K.B_POS:K.B_POS + 3].copy()

    @property
    def ball_velocity(self) -> np.ndarray:
        return self._ball[K.B_VEL:K.B_VEL + 3].copy()

    @property
    def ball_spin(self) -> np.ndarray:
        return self._ball[K.B_SPIN:K.B_SPIN + 3].copy()

    @property
    def ball_caught(self) -> bool:
        return self._ball[K.B_CAUGHT] >= 0

    @property
    def keeper_capsules(self) -> np.ndarray:
        """(K, 7) posed capsules (K = 0 in a world without a keeper)."""
        return self.keeper.capsules if self.has_keeper else np.zeros((0, 7))

    @property
    def keeper_state(self) -> str:
        return self.keeper.state

    @property
    def crossing(self) -> tuple[float, float] | None:
        """(x, y) where the ball centre crossed the goal plane z = 0, once it has."""
        if self._track[K.T_CROSSED] < 0.5:
            return None
        return float(self._track[K.T_CROSS_X]), float(self._track[K.T_CROSS_Y])

    @property
    def entered_goal(self) -> bool:
        """The ball centre crossed the goal plane inside the mouth."""
        return self._track[K.T_IN_MOUTH] > 0.5

    @property
    def frame_stats(self) -> dict[str, float]:
        """Numbers of the last frame's match kernel (strain, penetration, residual)."""
        st = self._stats
        return {"strain_structural": float(st[K.S_STRAIN_STRUCT]),
                "strain_shear": float(st[K.S_STRAIN_SHEAR]),
                "penetration": float(st[K.S_PENETRATION]),
                "constraint_residual": float(st[K.S_CONSTRAINT_RES]),
                "contact_substeps": float(st[K.S_CONTACT_SUBSTEPS]),
                "held_depth": float(st[K.S_HELD_DEPTH]),
                "bound_rounds": float(st[K.S_BOUND_ROUNDS]),
                "substeps": float(self.last_substeps)}

    def debug_stats(self) -> dict[str, float | int | str]:
        """Plain numbers for the debug overlay (F3): the preset and what this frame cost.

        preset, solver, substeps (ball + net, last frame), iterations, physics_ms (last
        frame's step), physics_ms_mean (smoothed over about 20 frames), max_strain (largest
        length / rest length of any structural or shear spring of any cloth now).
        """
        strain = 1.0
        for cloth in self.cloths:
            a, b, _ = cloth.family_counts
            strain = max(strain, float(K.max_strain(cloth.positions, cloth.springs,
                                                    cloth.rest_length, 0, a + b)))
        return {"preset": self.preset.name, "solver": self.preset.solver,
                "substeps": int(self.last_substeps), "iterations": int(self.preset.iterations),
                "physics_ms": float(self.last_step_ms),
                "physics_ms_mean": float(self.mean_step_ms), "max_strain": strain}

    def place_ball(self, position: tuple[float, float, float],
                   velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> None:
        """Put the ball somewhere in play (tools and tests: a ball at rest in the net)."""
        if not self.has_ball:
            raise RuntimeError("this world has no ball: its scene does not declare one")
        self._ball[K.B_POS:K.B_POS + 3] = position
        self._ball[K.B_VEL:K.B_VEL + 3] = velocity
        self._ball[K.B_CAUGHT] = -1.0
        self._set_ball_params()
        self._prm[K.P_BALL_ACTIVE] = 1.0
        if self.kick_time is None:
            self.kick_time = self.time


def launch_velocity(shot: Shot, start: np.ndarray, prm: np.ndarray) -> np.ndarray:
    """Velocity that sends a spinless ball in still air through (aim_x, aim_y) on z = 0.

    The path of such a ball stays in the vertical plane through start and the aim point, so
    only the elevation is solved (bisection on the height at the goal line); an aim the speed
    cannot reach gets the best elevation there is (the ball falls short or low).
    """
    dx = shot.aim_x - float(start[0])
    dz = 0.0 - float(start[2])
    distance = math.hypot(dx, dz)
    target = max(float(shot.aim_y), BALL_RADIUS)
    h0 = float(start[1])
    lo, hi = math.radians(-20.0), math.radians(45.0)
    dt = 1.0 / 2000.0

    def height(elev: float) -> float:
        return K.aim_height(float(shot.speed), elev, distance, h0, prm, dt)

    if height(hi) < target:
        elev = hi
    elif height(lo) > target:
        elev = lo
    else:
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            if height(mid) < target:
                lo = mid
            else:
                hi = mid
        elev = 0.5 * (lo + hi)
    horizontal = shot.speed * math.cos(elev)
    return np.array([horizontal * dx / distance, shot.speed * math.sin(elev),
                     horizontal * dz / distance])
