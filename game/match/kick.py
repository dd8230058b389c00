"""One kick from aim to settled ball: the phases, the kicker's hidden aim, the keeper's dive.

Phases: "aim" (the kicker chooses a zone and spin; the keeper shuffles along the line), "power"
(a timed meter runs up and back; a second press of shoot locks it), "runup" (the kicker runs in;
the keeper may now dive or jump, once), "flight" (the ball is struck; the world runs until it
settles), "done".

The aim (docs/BALANCE.md): the direction held at the strike chooses one of the goal mouth's 3x3
zones (left / centre / right, low / middle / high; no vertical key is the middle row). How long
each key has been held by then pushes the shot from the zone's centre toward the frame (the post,
the bar, the grass), up to EDGE_TIME; the kick's seed draws a spread that grows with power, and
power above OVERHIT adds spread and lift. Spin bends the ball's path, not where it ends up.

Fair play on one screen: nothing the keeper can see depends on the aim or the spin before the ball
is struck (`public_aim` is None until then, and the kicker's body does not turn). Every step takes
the two players' Controls, so a kick is fully described by its seed, its setup and its inputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from game.input.actions import Controls
from game.timestep import FRAME_DT

if TYPE_CHECKING:
    from game.content import PowerState, PowerUp

SPIN_RATE = 2.0
AIM_TIMEOUT = 8.0  # s: with idle timeouts on, the meter starts by itself after this long
METER_PERIOD = 1.0  # s from empty to full; then it falls back
METER_TIMEOUT = 3.0  # s: with idle timeouts on, the meter locks by itself
LEGACY_TIMEOUTS = (AIM_TIMEOUT, METER_TIMEOUT)  # what every kick had before they were a setting
COUNTDOWN = 3.0  # s: the last seconds of a timeout are counted down on screen
RESULT_BEAT = 2.0  # s the result is shown (banner, sound, camera) before the kick ends
RESULT_SKIP_AFTER = 0.5  # s into the beat from which shoot (either player) cuts it short
RUNUP_TIME = 0.6
FLIGHT_TIMEOUT = 8.0  # s of world time after the strike before the kick is called
SPEED_MIN, SPEED_MAX = 12.0, 34.0  # m/s at power 0 and 1
SPIN_RAD_S = 30.0  # rad/s of side spin at full spin
# The aim model (docs/BALANCE.md, "Aim"). Zones: columns split the 7.32 m mouth in thirds, rows
# the 2.44 m height. A zone's shot goes to its centre point when the keys were just pressed, and
# toward its edge point (near the frame) the longer they were held, reaching it at EDGE_TIME.
ZONE_EDGES_X = (-3.66, -1.22, 1.22, 3.66)  # m: left, centre, right column (the posts outside)
ZONE_EDGES_Y = (0.0, 0.81, 1.63, 2.44)  # m: low, middle, high row (the bar on top)
ZONE_CENTRE_X = 2.2  # m from the middle: a side column's shot held briefly
ZONE_EDGE_X = 3.3  # m: held EDGE_TIME or longer (the ball's edge 0.25 m inside the post's)
ZONE_CENTRE_Y = (0.35, 1.2, 1.95)  # m: each row's shot held briefly
ZONE_EDGE_Y = (0.2, 1.2, 2.2)  # m: held EDGE_TIME or longer (the bar's underside is 2.44)
EDGE_TIME = 1.2  # s of holding that takes the shot all the way to the edge point
# The spread (standard deviation at the goal line, m) grows with power, and faster above OVERHIT,
# where the shot also rises (mean lift). The kick's seed draws the two unit normals.
SPREAD_X = (0.10, 0.15)  # m: sd = a + b power, power <= OVERHIT
SPREAD_Y = (0.06, 0.08)
OVERHIT = 0.9  # power above this is riskier
OVERHIT_SPREAD = (3.0, 1.5)  # m of extra sd (x, y) per unit of power above OVERHIT
OVERHIT_LIFT = 3.0  # m of mean extra height per unit of power above OVERHIT
# A spinning ball curls sideways by about CURL m s / rad per (rad/s of spin) / (m/s of speed)
# over the 11 m (measured on the low preset, 20-32 m/s, 15-30 rad/s: 0.405-0.413): the launch
# aims that much the other way, so spin bends the path without moving the zone.
CURL = 0.41


def meter(t: float) -> float:
    """The power meter's reading t seconds after it started: up over a period, then back down."""
    phase = (t / METER_PERIOD) % 2.0
    return phase if phase <= 1.0 else 2.0 - phase


@dataclass
class KickSetup:
    """Everything a kick needs besides inputs; with the inputs it replays bit for bit."""

    index: int
    kicker: int  # side 0 or 1
    seed: int
    keeper: dict[str, float]  # KeeperSpec numbers of the keeping side's character
    wind: tuple[float, float, float] = (0.0, 0.0, 0.0)
    preset: str = "medium"
    powers: tuple[str | None, str | None] = (None, None)  # character whose power each side has
    powerup: str | None = None  # id of the power-up that appeared for this kick (content)
    # (aim, meter) seconds before an idle kicker's kick is taken for him; None: never (the
    # default for people). Part of the setup because a replay must time out where the kick did.
    timeouts: tuple[float | None, float | None] = (None, None)


# A kick's phases, in order: the kicker aims, sets the power, runs up; the ball flies; done.
KickPhase = Literal["aim", "power", "runup", "flight", "done"]


@dataclass
class Kick:
    setup: KickSetup
    world: Any  # a game.physics.MatchWorld, or anything keeping its contract (game.testing.standin)
    phase: KickPhase = "aim"
    phase_time: float = 0.0
    aim: list[int] = field(default_factory=lambda: [0, 0])  # (column, row) held now: -1, 0, 1
    held: list[float] = field(default_factory=lambda: [0.0, 0.0])  # s each axis has been held
    target: tuple[float, float] | None = None  # where the struck ball was sent (goal plane, m)
    spin: float = 0.0
    power: float | None = None
    locked_power: float | None = None
    dived: bool = False
    shot: Any = None  # the world's Shot once struck
    steps: int = 0
    inputs: list[tuple[int, int]] = field(default_factory=list)  # (player1 code, player2 code)
    powers: tuple = (None, None)  # per side: a game.content PowerState, or None
    activations: list[tuple[int, int]] = field(default_factory=list)  # (step, side) power started
    forced: dict[int, tuple[int, ...]] | None = None  # replays: step -> sides whose power starts
    powerup: PowerUp | None = None  # the kick's power-up, or None
    powerup_state: PowerState | None = None  # its one-use PowerState once it has been applied
    decided_step: int | None = None  # the step on which the world decided the outcome
    strike_step: int | None = None  # the step on which the ball was struck
    # special-key presses that reached a power: (step, side, started, why not); the HUD's
    # feedback reads the last one per side
    presses: list[tuple[int, int, bool, str]] = field(default_factory=list)

    @property
    def kicker(self) -> int:
        return self.setup.kicker

    @property
    def keeper(self) -> int:
        return 1 - self.setup.kicker

    @property
    def runup(self) -> float:
        if self.phase == "runup":
            return min(1.0, self.phase_time / RUNUP_TIME)
        return 1.0 if self.phase in ("flight", "done") else 0.0

    @property
    def struck(self) -> bool:
        return self.shot is not None

    @property
    def public_aim(self) -> tuple[float, float] | None:
        """The aim point on the goal plane, once it can no longer help the keeper."""
        if not self.struck:
            return None
        return self.target

    @property
    def outcome(self):
        return self.world.outcome

    @property
    def decided(self) -> bool:
        """The world has decided the kick (goal, save, post, wide, over): the result beat runs."""
        return self.decided_step is not None

    @property
    def result_age(self) -> float:
        """Seconds since the outcome was decided (0 before)."""
        if self.decided_step is None:
            return 0.0
        return (self.steps - self.decided_step) * FRAME_DT

    @property
    def since_strike(self) -> float | None:
        """Seconds since the ball was struck, or None before."""
        if self.strike_step is None:
            return None
        return (self.steps - self.strike_step) * FRAME_DT

    @property
    def timeout_left(self) -> float | None:
        """Seconds before an idle kicker's aim or meter is taken for him, or None (no timeout
        in this phase)."""
        limit = {"aim": self.setup.timeouts[0], "power": self.setup.timeouts[1]}.get(self.phase)
        if limit is None:
            return None
        return max(0.0, float(limit) - self.phase_time)

    def step(self, controls: tuple[Controls, Controls], shot_type) -> None:
        """One fixed step: the kicker's and keeper's inputs, then the world."""
        self.inputs.append((controls[0].code, controls[1].code))
        kicker, keeper = controls[self.kicker], controls[self.keeper]
        dt = FRAME_DT
        self.phase_time += dt
        self.steps += 1
        if self.phase in ("aim", "power", "runup"):
            for axis, (neg, pos) in enumerate((("left", "right"), ("down", "up"))):
                way = int(np.sign(kicker.axis(neg, pos)))
                if not way:
                    self.held[axis] = 0.0
                else:  # a step with the key down counts from this step
                    self.held[axis] = (self.held[axis] if way == self.aim[axis] else 0.0) + dt
                self.aim[axis] = way
            self.spin = float(np.clip(
                self.spin + kicker.axis("spin_left", "spin_right") * SPIN_RATE * dt, -1.0, 1.0))
        timed_out = self._timed_out()
        if self.phase == "aim":
            if "shoot" in kicker.pressed or timed_out:
                self._enter("power")
                self.power = 0.0
        elif self.phase == "power":
            self.power = meter(self.phase_time)
            if "shoot" in kicker.pressed or timed_out:
                self.locked_power = self.power
                self._enter("runup")
        elif self.phase == "runup" and self.phase_time >= RUNUP_TIME:
            self._strike(shot_type)
            self._enter("flight")
        self._keeper(keeper)
        self._powers(controls)
        self.world.step()
        if self.phase == "flight":
            if self.decided_step is None and self.world.outcome is not None:
                self.decided_step = self.steps
            if self._beat_over(controls) or self.phase_time >= FLIGHT_TIMEOUT \
                    or not self.world.finite:
                self._enter("done")

    def _timed_out(self) -> bool:
        left = self.timeout_left
        return left is not None and left <= 0.0

    def _beat_over(self, controls: tuple[Controls, Controls]) -> bool:
        """The result has been shown for RESULT_BEAT, or a player cut it short with shoot
        (after RESULT_SKIP_AFTER): the kick ends, and its replay or the next kick follows."""
        if self.decided_step is None:
            return False
        age = self.result_age
        if age >= RESULT_BEAT - 1e-9:
            return True
        return age >= RESULT_SKIP_AFTER - 1e-9 and any("shoot" in c.pressed for c in controls)

    def _enter(self, phase: KickPhase) -> None:
        self.phase = phase
        self.phase_time = 0.0

    def _keeper(self, keeper: Controls) -> None:
        if not self.dived:
            self.world.keeper_move(keeper.axis("left", "right"))
        if self.dived or self.phase not in ("runup", "flight"):
            return
        if "shoot" in keeper.pressed:
            self.world.keeper_move(0.0)
            kind = dive_kind(keeper.axis("left", "right"), keeper.axis("down", "up"))
            self.world.keeper_dive(kind)
            self.dived = True

    @property
    def powerup_for(self) -> int | None:
        """The side the kick's power-up is for (the side its effects help), or None."""
        if self.powerup is None:
            return None
        return self.keeper if powerup_helps_keeper(self.powerup) else self.kicker

    @property
    def powerup_on(self) -> bool:
        """The power-up's effects are running now."""
        state = self.powerup_state
        return state is not None and state.is_active(self.world)

    def _apply_powerup(self) -> None:
        """At the strike: the power-up's effects start (content runtime, the world's hooks).
        Its effects last seconds, so starting them as the ball leaves covers its flight."""
        if self.powerup is None or self.powerup_state is not None:
            return
        from game.content import PowerState

        self.powerup_state = PowerState(self.powerup.power())
        self.powerup_state.use(self.world)

    def _powers(self, controls: tuple[Controls, Controls]) -> None:
        """The keeping side's special key starts its power (content runtime, world hooks).

        A replay starts powers where the record says they started, since whether a press worked
        depended on uses and cooldown from earlier kicks, which the replay does not rerun.
        """
        if self.powerup_state is not None:
            self.powerup_state.update(self.world)
        for side, power in enumerate(self.powers):
            if power is None:
                continue
            power.update(self.world)
            if self.forced is not None:
                wanted = side in self.forced.get(self.steps, ())
            else:
                wanted = (side == self.keeper and "special" in controls[side].pressed
                          and self.phase != "done")
            if not wanted:
                continue
            way = controls[side].axis("left", "right")  # a directional power's way (Gale)
            if self.forced is not None:
                if power.use(self.world, direction=way):
                    self.activations.append((self.steps, side))
                continue
            why = power.why_not(self.world)
            started = why is None and power.use(self.world, direction=way)
            self.presses.append((self.steps, side, started, "" if started else (why or "")))
            if started:
                self.activations.append((self.steps, side))

    def _strike(self, shot_type) -> None:
        power = self.locked_power if self.locked_power is not None else 0.5
        aim = shot_aim((self.aim[0], self.aim[1]), (self.held[0], self.held[1]), power,
                       self.spin, self.setup.seed)
        self.target = aim.target
        self.shot = shot_type(speed=aim.speed, aim_x=aim.launch[0], aim_y=aim.launch[1],
                              spin=(0.0, -self.spin * SPIN_RAD_S, 0.0))
        self.world.kick(self.shot)
        self.strike_step = self.steps
        self.power = None
        self._apply_powerup()


@dataclass(frozen=True)
class Aim:
    """What the aim model makes of a strike: speed, where the ball is sent (the target on the
    goal plane, spin's curl included) and the launch aim point the physics solves for."""

    speed: float
    target: tuple[float, float]
    launch: tuple[float, float]


def zone_point(zone: tuple[int, int], held: tuple[float, float]) -> tuple[float, float]:
    """The point a zone's shot goes to before the spread: (column, row) in -1, 0, 1 (row -1 is
    low, 0 the middle), each key held `held` s (from the zone's centre toward its edge)."""
    depth = [min(max(h, 0.0), EDGE_TIME) / EDGE_TIME for h in held]
    col, row = zone
    x = col * (ZONE_CENTRE_X + (ZONE_EDGE_X - ZONE_CENTRE_X) * depth[0])
    r = row + 1
    y = ZONE_CENTRE_Y[r] + (ZONE_EDGE_Y[r] - ZONE_CENTRE_Y[r]) * depth[1]
    return x, y


def spread(power: float) -> tuple[float, float, float]:
    """(sd x, sd y, mean lift) in m at the goal line for a shot struck at `power`."""
    over = max(0.0, power - OVERHIT)
    base = min(power, OVERHIT)
    return (SPREAD_X[0] + SPREAD_X[1] * base + OVERHIT_SPREAD[0] * over,
            SPREAD_Y[0] + SPREAD_Y[1] * base + OVERHIT_SPREAD[1] * over,
            OVERHIT_LIFT * over)


def shot_aim(zone: tuple[int, int], held: tuple[float, float], power: float, spin: float,
             seed: int) -> Aim:
    """The shot for a strike: the zone point, the seeded spread, and the launch aim that lets
    spin (-1..1) curl the ball onto the target instead of off it."""
    x, y = zone_point(zone, held)
    sd_x, sd_y, lift = spread(power)
    nx, ny = np.random.default_rng([seed, 5]).standard_normal(2)
    target = (float(x + sd_x * nx), float(y + lift + sd_y * ny))
    speed = SPEED_MIN + (SPEED_MAX - SPEED_MIN) * power
    curl = CURL * spin * SPIN_RAD_S / speed  # +spin curls to the kicker's right (+x)
    return Aim(speed, target, (target[0] - curl, target[1]))


def zone_of(x: float, y: float) -> tuple[int, int] | None:
    """The zone (column, row) a ball crossing the goal plane at (x, y) is in; None when it is
    not cleanly inside the mouth (it would touch or miss the posts or the bar)."""
    from game.physics.constants import BALL_RADIUS

    if abs(x) > ZONE_EDGES_X[-1] - BALL_RADIUS or y > ZONE_EDGES_Y[-1] - BALL_RADIUS:
        return None
    col = int(np.searchsorted(ZONE_EDGES_X, x)) - 2
    row = int(np.searchsorted(ZONE_EDGES_Y, y)) - 2
    return max(-1, min(1, col)), max(-1, min(1, row))


def dive_kind(side: float, up: float) -> str:
    """The dive the keeper's keys ask for as he presses shoot: a side (with up: the high
    diagonal dive to that top corner), or no side: a jump."""
    if side == 0:
        return "up"
    name = "left" if side < 0 else "right"
    return f"high_{name}" if up > 0 else name


KEEPER_EFFECTS = ("speed_burst", "slow_ball", "sticky_gloves")


def powerup_helps_keeper(powerup) -> bool:
    """Whose side a power-up is on, read from its effects: a keeper who grows, speeds up,
    slows the ball or catches better is helped; anything else (a shrunk keeper, wind alone)
    is the kicker's."""
    for effect in powerup.effects:
        if effect.kind in KEEPER_EFFECTS:
            return True
        if effect.kind == "grow" and float(effect.param("scale")) > 1.0:
            return True
    return False


def draw_powerup(seed: int, powerups) -> str | None:
    """The power-up that appears for a kick, from the kick's seed: each power-up in id order is
    tried with its `chance`; the first that comes up appears (at most one a kick). The same seed
    and content always give the same answer; the replay records the id as well."""
    if not powerups:
        return None
    rng = np.random.default_rng([seed, 4])
    for ident in sorted(powerups):
        if rng.uniform() < float(powerups[ident].chance):
            return ident
    return None
