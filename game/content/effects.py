"""Effect types, and the runtime that applies powers and power-ups to a match world.

A power is a list of effects a modder composes in YAML from the fixed types declared here
(`EFFECT_TYPES`): each type names the world hook it drives and its parameters with their ranges.
The runtime drives only the hooks that `game.physics.MatchWorld` exposes for this (see
docs/ARCHITECTURE.md): `keeper_scale`, `keeper_speed_factor`, `ball_time_scale`, `catch_speed`
and `set_wind(u, gust)` (reading `wind` and `gust` back, when the world has them).

Timing is in the world's own clock (`world.time`): an effect started at `t0` with duration `d`
is on for every step that starts at a time in [t0, t0 + d) and is undone exactly at t0 + d.
Effects that overlap on one hook combine (factors multiply, winds add); each hook is
recomputed from the value it had before the first of them started, and gets exactly that value
back when the last one ends. A world clock that runs backwards means a new kick: every effect on
that world ends.

This module imports nothing from physics: it works on any object with those hooks.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from typing import Any

from game.content.fields import Field, Variant

# One frame's float error in an accumulated clock is ~1e-15 s; 1e-6 s is far below a 1/60 s frame.
TIME_EPSILON = 1e-6

GUST_TOWARDS = ("fixed", "held", "away")
_DURATION = Field("duration", "number", "How long the effect lasts", minimum=0.1, maximum=10.0,
                  unit="s", example=3.0)


@dataclass(frozen=True)
class EffectType:
    """A kind of effect: the hook it drives, its parameters (with ranges) and an example."""

    name: str
    help: str
    hook: str  # a world attribute multiplied by `factor_param`, or "wind"
    params: tuple[Field, ...]
    factor_param: str = ""

    def variant(self) -> Variant:
        """The declaration a power's `effects` list validates this type with."""
        example = {"type": self.name} | {f.name: f.example for f in self.params}
        return Variant(self.name, self.help, self.params, example)


EFFECT_TYPES: dict[str, EffectType] = {t.name: t for t in (
    EffectType(
        "grow", "Grow (or shrink) the keeper: the collision body scales by `scale`",
        hook="keeper_scale", factor_param="scale", params=(
            Field("scale", "number", "Keeper size multiplier", minimum=0.6, maximum=1.5,
                  example=1.3),
            _DURATION)),
    EffectType(
        "speed_burst", "Faster keeper: lateral and dive speed multiplied by `factor`",
        hook="keeper_speed_factor", factor_param="factor", params=(
            Field("factor", "number", "Keeper speed multiplier", minimum=1.0, maximum=2.5,
                  example=1.6),
            _DURATION)),
    EffectType(
        "slow_ball", "Slow the ball for a moment: the ball's clock runs at `factor`",
        hook="ball_time_scale", factor_param="factor", params=(
            Field("factor", "number", "Ball time multiplier (0.5: half speed)", minimum=0.1,
                  maximum=1.0, example=0.5),
            Field("duration", "number", "How long the ball is slowed", minimum=0.1, maximum=3.0,
                  unit="s", example=1.0))),
    EffectType(
        "gust", "A gust of wind: `wind` is added to the match's wind, `gust` to its gustiness",
        hook="wind", params=(
            Field("wind", "vector", "Wind added (x along the goal line, y up, z toward the "
                  "penalty mark)", minimum=-25.0, maximum=25.0, unit="m/s",
                  example=[8.0, 0.0, 0.0]),
            Field("gust", "number", "Gustiness added: the share the wind swings by (the "
                  "total stays at most 1)", required=False, minimum=0.0, maximum=1.0,
                  example=0.3),
            Field("towards", "choice", "Which way the wind's x part blows: fixed (as "
                  "written), held (the way the player holds left / right as it starts; none "
                  "held: as away), away (away from the goal's centre line, the side the ball "
                  "is heading; straight down the middle: as written)", required=False,
                  choices=GUST_TOWARDS, example="held"),
            _DURATION)),
    EffectType(
        "sticky_gloves", "Sticky gloves: the keeper catches balls up to `factor` times faster",
        hook="catch_speed", factor_param="factor", params=(
            Field("factor", "number", "Catch speed multiplier", minimum=1.0, maximum=4.0,
                  example=2.0),
            _DURATION)),
)}


@dataclass(frozen=True)
class Effect:
    """One validated effect of a power: its type and its parameter values."""

    kind: str
    params: tuple[tuple[str, Any], ...]

    @property
    def type(self) -> EffectType:
        return EFFECT_TYPES[self.kind]

    @property
    def duration(self) -> float:
        return float(self.param("duration"))

    def param(self, name: str) -> Any:
        for key, value in self.params:
            if key == name:
                return value
        default = {"gust": 0.0, "towards": "fixed"}
        return default[name]

    def wind_sign(self, world: Any, direction: float) -> float:
        """+1 / -1 / 0: how a gust's x part is turned as it starts (`towards`). `direction` is
        the starting player's left / right (-1..1); "away" reads the ball's sideways motion
        (or where it lies, before it moves); as written when neither says a side."""
        towards = self.param("towards")
        if towards == "fixed":
            return 1.0
        if towards == "held" and direction != 0:
            return 1.0 if direction > 0 else -1.0
        velocity = getattr(world, "ball_velocity", None)
        position = getattr(world, "ball_position", None)
        for side in (velocity, position):
            if side is not None and abs(float(side[0])) > 1e-6:
                return 1.0 if float(side[0]) > 0 else -1.0
        return 1.0  # a ball going straight down the middle, or none: as written


@dataclass(frozen=True)
class Power:
    """A special power (or a power-up's pickup): effects plus the limit on using them.

    `uses`: most uses per match (None: no cap). `cooldown`: seconds of play after a use before
    the next one may start. A power cannot be used again while its effects still run.
    """

    name: str
    description: str
    effects: tuple[Effect, ...]
    uses: int | None = None
    cooldown: float = 0.0


# ----- the runtime --------------------------------------------------------------------------------

@dataclass
class _Running:
    effect: Effect
    start: float
    end: float
    owner: object
    sign: float = 1.0  # a gust's x part, turned as it started (Effect.wind_sign)


class EffectBoard:
    """Every effect running on one world, and the hook values from before they started."""

    def __init__(self) -> None:
        self.running: list[_Running] = []
        self._baseline: dict[str, Any] = {}
        self._last_now: float | None = None

    def start(self, world: Any, effect: Effect, now: float, owner: object,
              direction: float = 0.0) -> None:
        hook = effect.type.hook
        sign = effect.wind_sign(world, direction) if hook == "wind" else 1.0
        if self._last_now is None or now > self._last_now:
            self._last_now = now
        if hook not in self._baseline:
            self._baseline[hook] = _read_hook(world, hook)
        self.running.append(_Running(effect, now, now + effect.duration, owner, sign))
        self._refresh(world, hook)

    def update(self, world: Any, now: float) -> None:
        """End the effects whose time is over (all of them if the clock went back)."""
        restarted = self._last_now is not None and now < self._last_now - TIME_EPSILON
        self._last_now = now
        over = [r for r in self.running if restarted or now >= r.end - TIME_EPSILON]
        self._end(world, over)

    def end_owned_by(self, world: Any, owner: object) -> None:
        self._end(world, [r for r in self.running if r.owner is owner])

    def end_all(self, world: Any) -> None:
        self._end(world, list(self.running))

    def _end(self, world: Any, over: list[_Running]) -> None:
        if not over:
            return
        hooks = {r.effect.type.hook for r in over}
        self.running = [r for r in self.running if r not in over]
        for hook in sorted(hooks):
            self._refresh(world, hook)

    def _refresh(self, world: Any, hook: str) -> None:
        """Recompute one hook from its baseline and the effects running on it."""
        running = [r for r in self.running if r.effect.type.hook == hook]
        effects = [r.effect for r in running]
        if not effects:
            _write_hook(world, hook, self._baseline.pop(hook))
            return
        base = self._baseline[hook]
        if hook == "wind":
            (u, gust) = base
            u = tuple(u[i] + sum(r.effect.param("wind")[i] * (r.sign if i == 0 else 1.0)
                                 for r in running) for i in range(3))
            gust = min(1.0, gust + sum(e.param("gust") for e in effects))
            _write_hook(world, hook, (u, gust))
            return
        value = base
        for e in effects:
            value *= e.param(e.type.factor_param)
        _write_hook(world, hook, value)


def _read_hook(world: Any, hook: str) -> Any:
    if hook == "wind":
        wind = getattr(world, "wind", (0.0, 0.0, 0.0))
        return (tuple(float(w) for w in wind), float(getattr(world, "gust", 0.0)))
    return getattr(world, hook)


def _write_hook(world: Any, hook: str, value: Any) -> None:
    if hook == "wind":
        u, gust = value
        world.set_wind(u, gust=gust)
    else:
        setattr(world, hook, value)


_BOARDS: weakref.WeakKeyDictionary[Any, EffectBoard] = weakref.WeakKeyDictionary()


def board_for(world: Any) -> EffectBoard:
    """The one EffectBoard of a world (shared by both keepers' powers and every power-up)."""
    board = _BOARDS.get(world)
    if board is None:
        board = _BOARDS[world] = EffectBoard()
    return board


def end_effects(world: Any) -> None:
    """End every effect on a world now, restoring its hooks (call before `world.reset()`)."""
    board_for(world).end_all(world)


class PowerState:
    """One player's use of one power through a match: limit, cooldown, running effects.

    The match calls `update(world)` every step (before `world.step()`), and `use(world)` when the
    player presses the special key. `now` defaults to `world.time`. Cooldown counts seconds of
    play seen through these calls, so it carries across kicks although each kick's world clock
    starts again.
    """

    def __init__(self, power: Power) -> None:
        self.power = power
        self.uses_made = 0
        self._play_time = 0.0
        self._last_now: float | None = None
        self._ready_at = 0.0  # in play time

    @property
    def uses_left(self) -> int | None:
        """Uses left this match (None: no cap)."""
        if self.power.uses is None:
            return None
        return self.power.uses - self.uses_made

    def _advance(self, now: float) -> float:
        if self._last_now is not None:
            # a clock that went back is a new kick's clock, started at 0
            self._play_time += now - self._last_now if now >= self._last_now else now
        self._last_now = now
        return self._play_time

    def is_active(self, world: Any) -> bool:
        """True while effects of this power still run on `world`."""
        return any(r.owner is self for r in board_for(world).running)

    def cooldown_left(self, now: float) -> float:
        """Seconds of play before the cooldown allows another use."""
        return max(0.0, self._ready_at - self._advance(now))

    def why_not(self, world: Any, now: float | None = None) -> str | None:
        """Why the power cannot be used now (for the HUD), or None when it can."""
        now = world.time if now is None else now
        board_for(world).update(world, now)
        if self.uses_left is not None and self.uses_left <= 0:
            return "no uses left"
        if self.is_active(world):
            return "already on"
        wait = self.cooldown_left(now)
        if wait > TIME_EPSILON:
            return f"ready in {wait:.1f} s"
        return None

    def can_use(self, world: Any, now: float | None = None) -> bool:
        """True when `use` would start the power now."""
        return self.why_not(world, now) is None

    def use(self, world: Any, now: float | None = None, direction: float = 0.0) -> bool:
        """Start the power's effects on `world`; False (and nothing changes) past its limit.
        `direction` (-1..1) is the player's left / right as he uses it (a `held` gust)."""
        now = world.time if now is None else now
        if not self.can_use(world, now):
            return False
        self.uses_made += 1
        self._ready_at = self._advance(now) + self.power.cooldown
        board = board_for(world)
        for effect in self.power.effects:
            board.start(world, effect, now, owner=self, direction=direction)
        return True

    def update(self, world: Any, now: float | None = None) -> None:
        """End effects whose time is over; call once per step, before `world.step()`."""
        now = world.time if now is None else now
        self._advance(now)
        board_for(world).update(world, now)

    def end(self, world: Any) -> None:
        """End this power's running effects now (for example when the kick is over)."""
        board_for(world).end_owned_by(world, self)

    def new_match(self) -> None:
        """Uses and cooldown start again (a new match with the same character)."""
        self.uses_made = 0
        self._ready_at = self._play_time
