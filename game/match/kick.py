"""One kick from aim to settled ball: the phases, the kicker's hidden aim, the keeper's dive.

Phases: "aim" (the kicker steers a hidden aim point and spin; the keeper shuffles along the line),
"power" (a timed meter runs up and back; a second press of shoot locks it), "runup" (the kicker
runs in; the keeper may now dive or jump, once), "flight" (the ball is struck; the world runs until
it settles), "done".

Fair play on one screen: nothing the keeper can see depends on the aim or the spin before the ball
is struck (`public_aim` is None until then, and the kicker's body does not turn). Every step takes
the two players' Controls, so a kick is fully described by its seed, its setup and its inputs.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from game.input.actions import Controls
from game.match.world import physics

AIM_RATE = 1.1  # aim units per second while a direction is held
SPIN_RATE = 2.0
AIM_START = (0.0, 0.3)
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
OVERHIT = 0.9  # power above this lifts the shot
OVERHIT_LIFT = 7.0  # m of extra height per unit of power above OVERHIT
SPIN_RAD_S = 30.0  # rad/s of side spin at full spin
GOAL_AIM_X = 3.9  # aim_x = +-1 is this far from the centre (just outside the posts)
AIM_Y_MIN, AIM_Y_SPAN = 0.15, 2.55  # aim_y = 0..1 maps to this height range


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


@dataclass
class Kick:
    setup: KickSetup
    world: object
    phase: str = "aim"
    phase_time: float = 0.0
    aim: list[float] = field(default_factory=lambda: list(AIM_START))
    spin: float = 0.0
    power: float | None = None
    locked_power: float | None = None
    dived: bool = False
    shot: object | None = None
    steps: int = 0
    inputs: list[tuple[int, int]] = field(default_factory=list)  # (player1 code, player2 code)
    powers: tuple = (None, None)  # per side: a game.content PowerState, or None
    activations: list[tuple[int, int]] = field(default_factory=list)  # (step, side) power started
    forced: dict[int, tuple[int, ...]] | None = None  # replays: step -> sides whose power starts
    powerup: object | None = None  # the kick's power-up (game.content PowerUp), or None
    powerup_state: object | None = None  # its one-use PowerState once it has been applied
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
        return (self.shot.aim_x, self.shot.aim_y)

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
        return (self.steps - self.decided_step) * physics().FRAME_DT

    @property
    def since_strike(self) -> float | None:
        """Seconds since the ball was struck, or None before."""
        if self.strike_step is None:
            return None
        return (self.steps - self.strike_step) * physics().FRAME_DT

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
        dt = physics().FRAME_DT
        self.phase_time += dt
        self.steps += 1
        if self.phase in ("aim", "power", "runup"):
            self.aim[0] = float(np.clip(self.aim[0] + kicker.axis("left", "right") * AIM_RATE * dt,
                                        -1.0, 1.0))
            self.aim[1] = float(np.clip(self.aim[1] + kicker.axis("down", "up") * AIM_RATE * dt,
                                        0.0, 1.0))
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

    def _enter(self, phase: str) -> None:
        self.phase = phase
        self.phase_time = 0.0

    def _keeper(self, keeper: Controls) -> None:
        if not self.dived:
            self.world.keeper_move(keeper.axis("left", "right"))
        if self.dived or self.phase not in ("runup", "flight"):
            return
        if "shoot" in keeper.pressed:
            side = keeper.axis("left", "right")
            kind = "left" if side < 0 else "right" if side > 0 else "up"
            self.world.keeper_move(0.0)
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
            if self.forced is not None:
                if power.use(self.world):
                    self.activations.append((self.steps, side))
                continue
            why = power.why_not(self.world)
            started = why is None and power.use(self.world)
            self.presses.append((self.steps, side, started, "" if started else (why or "")))
            if started:
                self.activations.append((self.steps, side))

    def _strike(self, shot_type) -> None:
        power = self.locked_power if self.locked_power is not None else 0.5
        lift = max(0.0, power - OVERHIT) * OVERHIT_LIFT
        self.shot = shot_type(
            speed=SPEED_MIN + (SPEED_MAX - SPEED_MIN) * power,
            aim_x=self.aim[0] * GOAL_AIM_X,
            aim_y=AIM_Y_MIN + self.aim[1] * AIM_Y_SPAN + lift,
            spin=(0.0, -self.spin * SPIN_RAD_S, 0.0),  # +spin curls to the kicker's right
        )
        self.world.kick(self.shot)
        self.strike_step = self.steps
        self.power = None
        self._apply_powerup()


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
