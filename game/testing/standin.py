"""A ballistic stand-in for `game.physics.MatchWorld`: a cheap world factory for the match and
media tests and the video benchmark, which need kicks but not cloth.

It keeps the contract in docs/ARCHITECTURE.md (same constructor, methods and attributes) with the
crudest physics that decides a kick: a point ball under gravity, a keeper as a box of capsules that
slides and dives, a rigid net. It takes game.physics' own types (KeeperSpec, Shot, Outcome,
Event, FRAME_DT), so a kick set up for one runs on the other. The game itself always plays on
game.physics (`game.match.session.make_world`).
"""

from __future__ import annotations

import numpy as np

from game.physics import FRAME_DT, KeeperSpec, Outcome, Shot
from game.physics.world import Event

HALF_WIDTH, BAR = 3.66, 2.44
BALL_R = 0.11
PENALTY_MARK = 11.0


class Cloth:
    def __init__(self, positions: np.ndarray, triangles: np.ndarray, uvs=None):
        self.positions = positions
        self.triangles = triangles
        self.uvs = uvs


def _grid(nx: int, ny: int, origin, du, dv) -> Cloth:
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    pos = (np.asarray(origin, float) + i[..., None] * np.asarray(du, float) / (nx - 1)
           + j[..., None] * np.asarray(dv, float) / (ny - 1)).reshape(-1, 3)
    idx = np.arange(nx * ny).reshape(ny, nx)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, :-1], idx[1:, 1:]
    tris = np.concatenate([np.stack([a, b, d], -1).reshape(-1, 3),
                           np.stack([a, d, c], -1).reshape(-1, 3)]).astype(np.int32)
    uvs = np.stack([i / (nx - 1), j / (ny - 1)], -1).reshape(-1, 2).astype(np.float32)
    return Cloth(np.ascontiguousarray(pos), tris, uvs)


def world_for(setup) -> MatchWorld:
    """A kick's stand-in world from its KickSetup: the `world_factory` that MatchSession and
    replay_kick take in place of the real one."""
    return MatchWorld(preset=setup.preset, keeper=KeeperSpec(**setup.keeper), wind=setup.wind,
                      seed=setup.seed)


class MatchWorld:
    """One kick's world: ball, keeper, a rigid net and two still flags."""

    keeper_part_names = ("head", "torso", "arm_l", "arm_r", "leg_l", "leg_r")

    def __init__(self, preset: str = "medium", keeper: KeeperSpec | None = None,
                 wind=(0.0, 0.0, 0.0), seed: int = 0):
        self.preset = preset
        self.spec = keeper or KeeperSpec()
        self.wind = tuple(float(w) for w in wind)
        self.gust = 0.0
        self.seed = seed
        self.net = _grid(16, 8, (-HALF_WIDTH, 0.0, -2.0), (2 * HALF_WIDTH, 0, 0), (0, BAR, 2.0))
        self.flags = [_grid(6, 4, (x, 3.0, 0.0), (0, 0, -1.2), (0, 0.8, 0)) for x in (-14.0, 14.0)]
        self.keeper_scale = 1.0
        self.keeper_speed_factor = 1.0
        self.ball_time_scale = 1.0
        self.catch_speed = 14.0
        self.reset()

    def reset(self) -> None:
        self.time = 0.0
        self.ball_position = np.array([0.0, BALL_R, PENALTY_MARK])
        self.ball_velocity = np.zeros(3)
        self.ball_spin = np.zeros(3)
        self.ball_orientation = np.eye(3)
        self.keeper_x = 0.0
        self.keeper_y = 0.0
        self.keeper_vx = 0.0
        self.keeper_vy = 0.0
        self.keeper_state = "stand"
        self.dive_kind: str | None = None
        self.dive_at: float | None = None
        self.intent = 0.0
        self.outcome: Outcome | None = None
        self.settled = False
        self.events: list[Event] = []
        self._kicked_at: float | None = None
        self._pending: list[Event] = []

    def set_wind(self, u, gust: float = 0.0) -> None:
        """u: the wind vector (m/s), or its x part alone."""
        v = np.broadcast_to(np.asarray(u, float), (3,)) if np.ndim(u) else (float(u), 0.0, 0.0)
        self.wind = tuple(float(w) for w in v)
        self.gust = float(gust)

    @property
    def finite(self) -> bool:
        return bool(np.isfinite(self.ball_position).all() and np.isfinite(self.keeper_x))

    def keeper_move(self, intent: float) -> None:
        self.intent = float(np.clip(intent, -1.0, 1.0))

    def keeper_dive(self, kind: str) -> None:
        if self.dive_kind is None and kind in ("left", "right", "up", "none", "high_left",
                                               "high_right"):
            self.dive_kind = kind.removeprefix("high_")  # a stand-in dives one way only
            self.dive_at = self.time + self.spec.reaction

    def kick(self, shot: Shot) -> None:
        if self._kicked_at is not None:
            return
        target = np.array([shot.aim_x, shot.aim_y, 0.0])
        d = target - self.ball_position
        flight = float(np.linalg.norm(d)) / max(shot.speed, 1.0)
        v = d / flight
        v[1] += 0.5 * 9.81 * flight  # lob so the ball reaches the aim point under gravity
        self.ball_velocity = v
        self.ball_spin = np.asarray(shot.spin, float)
        self._kicked_at = self.time
        self._pending.append(Event("kick", self.time, float(shot.speed)))

    @property
    def keeper_capsules(self) -> np.ndarray:
        s, h, x, y = self.keeper_scale, self.spec.height * self.keeper_scale, self.keeper_x, \
            self.keeper_y
        lean = {"left": -1.0, "right": 1.0}.get(self.keeper_state.removeprefix("dive_"), 0.0)
        reach = self.spec.reach * s
        rows = [
            (x, y + h - 0.12, 0.3, x, y + h - 0.12, 0.3, 0.12 * s),
            (x, y + 0.9 * s, 0.3, x + 0.3 * lean, y + h - 0.3, 0.3, 0.17 * s),
            (x - 0.2, y + h - 0.35, 0.3, x - 0.2 - reach * (1 if lean <= 0 else 0.2),
             y + h - 0.35 + reach * 0.8, 0.3, 0.06 * s),
            (x + 0.2, y + h - 0.35, 0.3, x + 0.2 + reach * (1 if lean >= 0 else 0.2),
             y + h - 0.35 + reach * 0.8, 0.3, 0.06 * s),
            (x - 0.12, y + 0.05, 0.3, x - 0.12, y + 0.9 * s, 0.3, 0.08 * s),
            (x + 0.12, y + 0.05, 0.3, x + 0.12, y + 0.9 * s, 0.3, 0.08 * s),
        ]
        return np.array(rows, dtype=np.float64)

    def _keeper_step(self, dt: float) -> None:
        if self.dive_kind and self.dive_at is not None and self.time >= self.dive_at:
            launch = self.spec.dive * self.keeper_speed_factor
            if self.dive_kind in ("left", "right"):
                self.keeper_vx = -launch if self.dive_kind == "left" else launch
                self.keeper_vy = 2.5
            elif self.dive_kind == "up":
                self.keeper_vy = launch * 0.6
            self.keeper_state = {"left": "dive_left", "right": "dive_right", "up": "jump"}.get(
                self.dive_kind, "stand")
            self.dive_at = None
            self._pending.append(Event("keeper", self.time, launch))
        if self.keeper_state == "stand":
            self.keeper_x += self.intent * self.spec.speed * self.keeper_speed_factor * dt
            self.keeper_x = float(np.clip(self.keeper_x, -HALF_WIDTH, HALF_WIDTH))
        else:
            self.keeper_x += self.keeper_vx * dt
            self.keeper_vy -= 9.81 * dt
            self.keeper_y = max(0.0, self.keeper_y + self.keeper_vy * dt)
            if self.keeper_y == 0.0:
                self.keeper_vx *= 0.8

    def _touches_keeper(self, p: np.ndarray) -> bool:
        for ax, ay, az, bx, by, bz, r in self.keeper_capsules:
            a, b = np.array([ax, ay, az]), np.array([bx, by, bz])
            ab = b - a
            t = 0.0 if not ab.any() else float(np.clip(np.dot(p - a, ab) / np.dot(ab, ab), 0, 1))
            if np.linalg.norm(p - (a + t * ab)) < r + BALL_R:
                return True
        return False

    def step(self) -> None:
        self.events = self._pending
        self._pending = []
        dt = FRAME_DT * self.ball_time_scale
        self._keeper_step(dt)
        if self._kicked_at is not None and not self.settled:
            before = self.ball_position.copy()
            v = self.ball_velocity
            magnus = 0.0006 * np.cross(self.ball_spin, v)
            v += (np.array([0.0, -9.81, 0.0]) + magnus) * dt
            self.ball_position = before + v * dt
            self._decide(before)
        self.time += FRAME_DT
        if self._kicked_at is not None and self.time - self._kicked_at > 3.0:
            self.settled = True
            if self.outcome is None:
                self.outcome = Outcome("wide", self.time, "timed out")

    def _decide(self, before: np.ndarray) -> None:
        p = self.ball_position
        if self.outcome is None and self._touches_keeper(p):
            speed = float(np.linalg.norm(self.ball_velocity))
            self.events.append(Event("catch" if speed < self.catch_speed else "keeper",
                                     self.time, speed))
            self.outcome = Outcome("saved", self.time, "keeper")
            self.ball_velocity = np.array([0.0, 0.0, 4.0]) * (1 if speed > self.catch_speed else 0)
        if self.outcome is None and before[2] > 0.0 >= p[2]:
            x, y = abs(p[0]), p[1]
            if x < HALF_WIDTH - BALL_R and y < BAR - BALL_R:
                self.outcome = Outcome("goal", self.time, "")
                self.events.append(Event("net", self.time, float(np.linalg.norm(
                    self.ball_velocity))))
            elif x < HALF_WIDTH + BALL_R + 0.12 and y < BAR + BALL_R + 0.12:
                self.outcome = Outcome("post", self.time, "woodwork")
                self.events.append(Event("post", self.time, 20.0))
                self.ball_velocity = self.ball_velocity * np.array([0.6, 0.6, -0.5])
            else:
                self.outcome = Outcome("over" if y >= BAR else "wide", self.time, "")
        if p[1] < BALL_R:
            p[1] = BALL_R
            if self.ball_velocity[1] < 0:
                self.ball_velocity[1] *= -0.5
        if p[2] < -1.8:  # in the net: stopped
            self.ball_velocity[:] = 0.0
        if self.outcome is not None and self.time - (self.outcome.time) > 1.0:
            self.settled = True
