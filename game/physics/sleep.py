"""Sleeping and culling: a cloth that is not moving, or that no camera sees, costs (almost) nothing.

The rule (docs/SCENES.md, after Box2D and Jolt): a cloth whose free nodes all stay slower than
`SleepRule.speed` (0.04 m/s) for `SleepRule.time` (0.5 s) falls asleep: its velocities are
zeroed and it is not stepped at all. It wakes, before the frame is stepped, when

- the ball's swept bounds over the coming `ball_lookahead` seconds (at least one frame, at the
  ball's own time scale, widened by the ball radius and `ball_margin`) overlap the cloth's bounds,
  so the cloth is awake the frame before any contact can happen;
- the wind the cloth feels changes (a gust power, a gusting scene);
- a power touches the world (any hook a power drives changes) or `MatchWorld.wake()` is called.

Culling: a cloth that nothing else touches (the flags) and that the current camera cannot see
steps one frame in `cull_interval`: its own clock falls behind the world's. Once it is seen
again it makes up the missed time at one extra frame per frame, at most `catch_up_limit` seconds
of it, so every drawn frame follows on from the last (no jump) and a long-unseen flag costs a
quarter. The net is never culled: the ball's path depends on it, and a replay re-simulates the
kick from another camera, bit for bit.

The camera is plain numbers (`CameraView`): physics does not import the renderer. Everything here
is deterministic: decisions depend only on the world's state and the camera given.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numba import njit

from game.physics.cloth import Cloth
from game.physics.constants import BALL_RADIUS, GRAVITY
from game.physics.kernel_cache import ensure_fresh

ensure_fresh()  # before any kernel of this module loads its cached machine code


@dataclass(frozen=True)
class SleepRule:
    """When cloths sleep and how unseen ones are stepped (one place for these numbers)."""

    sleeping: bool = True
    culling: bool = True
    speed: float = 0.04  # m/s: every free node slower than this...
    time: float = 0.5  # s: ...for this long, and the cloth falls asleep
    ball_lookahead: float = 0.1  # s of ball flight swept ahead (never less than one frame)
    ball_margin: float = 0.3  # m around the swept ball
    caught_ball_speed: float = 10.0  # m/s a held ball may be carried at (the keeper's hands)
    wind_tolerance: float = 1e-6  # m/s: a wind change above this wakes a cloth
    cull_interval: int = 4  # an unseen cloth steps one frame in this many
    catch_up_limit: float = 0.5  # s of missed time an unseen cloth makes up once seen
    view_margin: float = 0.3  # m: a cloth's bounds are widened by this before the camera test


@dataclass(frozen=True)
class CameraView:
    """The camera that draws the world, as plain numbers (game.frame.Camera plus the aspect)."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    fov_y_deg: float
    aspect: float
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    near: float = 0.05
    far: float = 500.0

    @cached_property
    def frame(self) -> np.ndarray:
        """eye, forward, right, up (unit), then tan of the half angles, near, far: one array."""
        eye = np.asarray(self.eye, dtype=np.float64)
        forward = np.asarray(self.target, dtype=np.float64) - eye
        forward /= math.sqrt(float(forward @ forward))
        u = np.asarray(self.up, dtype=np.float64)
        right = np.array([forward[1] * u[2] - forward[2] * u[1],
                          forward[2] * u[0] - forward[0] * u[2],
                          forward[0] * u[1] - forward[1] * u[0]])
        right /= math.sqrt(float(right @ right))
        up = np.array([right[1] * forward[2] - right[2] * forward[1],
                       right[2] * forward[0] - right[0] * forward[2],
                       right[0] * forward[1] - right[1] * forward[0]])
        tan_y = math.tan(math.radians(self.fov_y_deg) / 2.0)
        return np.concatenate([eye, forward, right, up,
                               [tan_y * self.aspect, tan_y, self.near, self.far]])

    def sees_box(self, lo: np.ndarray, hi: np.ndarray) -> bool:
        """False only when the box is wholly outside one plane of the view frustum."""
        return bool(box_in_view(self.frame, np.asarray(lo, dtype=np.float64),
                                np.asarray(hi, dtype=np.float64)))


@njit(cache=True)
def box_in_view(frame, lo, hi):
    """The frustum test of CameraView.sees_box over the box's 8 corners (frame: see .frame)."""
    tan_x = frame[12]
    tan_y = frame[13]
    near = frame[14]
    far = frame[15]
    # per plane: are all corners outside it? (near, far, right, left, top, bottom)
    out = np.ones(6, dtype=np.bool_)
    for k in range(8):
        px = (hi[0] if k & 1 else lo[0]) - frame[0]
        py = (hi[1] if k & 2 else lo[1]) - frame[1]
        pz = (hi[2] if k & 4 else lo[2]) - frame[2]
        depth = px * frame[3] + py * frame[4] + pz * frame[5]
        across = px * frame[6] + py * frame[7] + pz * frame[8]
        high = px * frame[9] + py * frame[10] + pz * frame[11]
        if depth >= near:
            out[0] = False
        if depth <= far:
            out[1] = False
        if across <= depth * tan_x:
            out[2] = False
        if across >= -depth * tan_x:
            out[3] = False
        if high <= depth * tan_y:
            out[4] = False
        if high >= -depth * tan_y:
            out[5] = False
    for p in range(6):
        if out[p]:
            return False
    return True


@njit(cache=True)
def cloth_motion(pos, vel, inv_mass, bounds):
    """Largest speed of a free node (m/s); the cloth's bounds go to bounds[0:3] (lo), [3:6] (hi).

    A NaN speed counts as fast, so a broken cloth never falls asleep.
    """
    worst = 0.0
    for c in range(3):
        bounds[c] = 1e30
        bounds[3 + c] = -1e30
    for i in range(pos.shape[0]):
        for c in range(3):
            bounds[c] = min(bounds[c], pos[i, c])
            bounds[3 + c] = max(bounds[3 + c], pos[i, c])
        if inv_mass[i] > 0.0:
            s2 = vel[i, 0] * vel[i, 0] + vel[i, 1] * vel[i, 1] + vel[i, 2] * vel[i, 2]
            if not s2 <= worst:
                worst = s2
    return math.sqrt(worst) if worst == worst else math.inf


@dataclass
class ClothClock:
    """One cloth's sleep and culling state."""

    cloth: Cloth
    cullable: bool
    asleep: bool = False
    slow_for: float = 0.0  # s its nodes have all been slower than the rule's speed
    debt: float = 0.0  # frames of the world's time it has not stepped (culled)
    culled_frames: int = 0
    seen: bool = True
    frames: int = 1  # frames it steps in the current world frame (0: not stepped)
    wind: np.ndarray = field(default_factory=lambda: np.zeros(3))  # wind when it fell asleep
    bounds: np.ndarray = field(default_factory=lambda: np.zeros(6))
    speed: float = math.inf  # largest node speed after its last step
    sleeps: int = 0  # times it fell asleep
    wakes: int = 0  # times it was woken
    woke_by: str = ""  # why it last woke: "ball", "wind", "power", "reset"


class ClothSchedule:
    """Decides each frame which of a world's cloths step, and for how many frames.

    `plan(dt)` runs before the world steps (wake-ups, culling); `after(dt)` after it (who fell
    asleep). The world reads `frames_for(name)`: 0 (asleep or culled this frame), 1, or 2 (making
    up culled time).
    """

    def __init__(self, world, rule: SleepRule) -> None:
        self._world = weakref.ref(world)  # the world owns its schedule: no reference cycle
        self.rule = rule
        net = world.net
        self.clocks: dict[str, ClothClock] = {
            c.name: ClothClock(c, cullable=c is not net) for c in world.cloths}
        self.camera: CameraView | None = None
        self.reset()  # the cloths' bounds and the hooks as they are now

    @property
    def world(self):
        return self._world()

    def reset(self) -> None:
        """A new kick: every cloth awake, timers and debts cleared."""
        for clock in self.clocks.values():
            if clock.asleep:
                clock.wakes += 1
                clock.woke_by = "reset"
            clock.asleep = False
            clock.slow_for = 0.0
            clock.debt = 0.0
            clock.culled_frames = 0
            clock.speed = math.inf
            clock.frames = 1
            cloth_motion(clock.cloth.positions, clock.cloth.velocities, clock.cloth.inv_mass,
                         clock.bounds)
        self._hooks = self._hook_values()

    def wake(self, name: str | None = None, why: str = "power") -> None:
        """Wake one cloth (or all): a power that touches it calls this."""
        for clock in self.clocks.values():
            if name is None or clock.cloth.name == name:
                self._wake(clock, why)

    def frames_for(self, name: str) -> int:
        return self.clocks[name].frames

    def asleep(self, name: str) -> bool:
        return self.clocks[name].asleep

    # --- before the step ------------------------------------------------------------------

    def _hook_values(self) -> tuple:
        w = self.world
        return (tuple(float(v) for v in w.wind), float(w.gust), float(w.keeper_scale),
                float(w.keeper_speed_factor), float(w.ball_time_scale), float(w.catch_speed))

    def _wake(self, clock: ClothClock, why: str) -> None:
        if clock.asleep:
            clock.asleep = False
            clock.wakes += 1
            clock.woke_by = why
        clock.slow_for = 0.0

    def ball_box(self, dt: float) -> tuple[np.ndarray, np.ndarray] | None:
        """Bounds the ball can reach over the coming lookahead (None: no ball in play)."""
        w = self.world
        if not w.has_ball or w.kick_time is None:
            return None
        rule = self.rule
        ahead = max(dt, rule.ball_lookahead) * max(float(w.ball_time_scale), 1e-9)
        pos = w.ball_position
        if w.ball_caught:
            reach = rule.caught_ball_speed * ahead
            lo, hi = pos - reach, pos + reach
        else:
            end = pos + w.ball_velocity * ahead
            lo, hi = np.minimum(pos, end), np.maximum(pos, end)
            lo[1] -= 0.5 * GRAVITY * ahead * ahead
        pad = BALL_RADIUS + rule.ball_margin
        return lo - pad, hi + pad

    @staticmethod
    def _overlap(box: tuple[np.ndarray, np.ndarray] | None, bounds: np.ndarray) -> bool:
        if box is None:
            return False
        lo, hi = box
        return bool((lo <= bounds[3:]).all() and (hi >= bounds[:3]).all())

    def plan(self, dt: float) -> None:
        """Wake what must wake, then choose how many frames each cloth steps this frame."""
        rule = self.rule
        hooks = self._hook_values()
        powered = hooks[2:] != self._hooks[2:]
        self._hooks = hooks
        wind = self.world.wind_at(self.world.time)
        ball = self.ball_box(dt)
        frame_debt_cap = rule.catch_up_limit / dt
        for clock in self.clocks.values():
            if clock.asleep:
                if powered:
                    self._wake(clock, "power")
                elif float(np.abs(wind - clock.wind).max()) > rule.wind_tolerance:
                    self._wake(clock, "wind")
                elif self._overlap(ball, clock.bounds):
                    self._wake(clock, "ball")
            if clock.asleep:
                clock.frames = 0
                continue
            seen = True
            if rule.culling and clock.cullable and self.camera is not None:
                lo = clock.bounds[:3] - rule.view_margin
                hi = clock.bounds[3:] + rule.view_margin
                seen = self.camera.sees_box(lo, hi)
            clock.seen = seen
            if not seen:
                clock.culled_frames += 1
                clock.frames = 1 if clock.culled_frames % rule.cull_interval == 0 else 0
                clock.debt = min(frame_debt_cap, clock.debt + 1 - clock.frames)
            else:
                clock.culled_frames = 0
                extra = 1 if clock.debt >= 1.0 else 0
                clock.debt -= extra
                clock.frames = 1 + extra

    # --- after the step -------------------------------------------------------------------

    def after(self, dt: float) -> None:
        """Measure the cloths that stepped; put to sleep those that stayed slow long enough."""
        rule = self.rule
        ball = self.ball_box(dt)
        wind = self.world.wind_at(self.world.time)
        for clock in self.clocks.values():
            if clock.frames == 0:
                continue
            cloth = clock.cloth
            clock.speed = cloth_motion(cloth.positions, cloth.velocities, cloth.inv_mass,
                                       clock.bounds)
            if clock.speed < rule.speed:
                clock.slow_for += dt * clock.frames
            else:
                clock.slow_for = 0.0
            # never fall asleep under a ball that is near (it may be resting in the net)
            if (rule.sleeping and clock.slow_for >= rule.time - 1e-9
                    and not self._overlap(ball, clock.bounds)):
                clock.asleep = True
                clock.sleeps += 1
                clock.debt = 0.0
                cloth.velocities[:] = 0.0
                clock.wind = np.array(wind, dtype=np.float64)


def settle_to_rest(cloth: Cloth, step_frame, frames: int = 480, boost: float = 8.0) -> float:
    """Relax a cloth to its resting shape in still air, then make that its rest state.

    A cloth built on its frame and hung for a moment still creeps toward equilibrium at about
    0.5 m/s, so it could never fall asleep. Stepping it `frames` frames with its damping raised
    `boost` times (near critical for its slow modes; far above that it only creeps) reaches a
    shape that moves below ~0.025 m/s afterwards (measured on the medium net). `step_frame(cloth)`
    steps it one frame. Returns the largest node speed one normal frame from the rest state.
    """
    saved = cloth.damping.copy()
    bounds = np.zeros(6)
    cloth.damping[:] = saved * boost
    try:
        for _ in range(frames):
            step_frame(cloth)
    finally:
        cloth.damping[:] = saved
    cloth.settle_here()
    step_frame(cloth)
    moved = cloth_motion(cloth.positions, cloth.velocities, cloth.inv_mass, bounds)
    cloth.reset()
    return moved
