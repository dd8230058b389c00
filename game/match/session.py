"""A match: two sides, the shootout rules, and one Kick (with its own physics world) at a time.

Every kick gets a fresh world built from its KickSetup (seed, keeper numbers, wind), so a kick's
record (setup + inputs) replays bit for bit in `replay_kick` with nothing carried over from the
kicks before it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from game.input.actions import Controls
from game.match.cpu import CpuKeeper, CpuKicker
from game.match.kick import Kick, KickSetup, draw_powerup
from game.match.rules import Shootout

# what a replay file records as the physics that played it (make_world's game.physics)
PHYSICS_SOURCE = "game.physics"


def default_keeper() -> dict[str, float]:
    """The keeper a side has when no character gives one: game.physics.KeeperSpec's defaults
    (the one place they are written). game.physics is imported where it is used, here and
    below, so importing the match loads no numba."""
    from game.physics.keeper import KeeperSpec

    return asdict(KeeperSpec())


MAX_WIND = 3.0  # m/s across the pitch at most


@dataclass
class Side:
    """One player's side of the match."""

    name: str
    character: str = "default"
    keeper: dict[str, float] = field(default_factory=default_keeper)
    cpu: str | None = None  # None: a person; else "easy" | "normal" | "hard"
    primary: tuple[float, float, float] = (0.85, 0.15, 0.15)
    secondary: tuple[float, float, float] = (0.1, 0.1, 0.1)


def kick_seed(match_seed: int, index: int) -> int:
    """A kick's seed from the match seed: different for every kick, the same on every run."""
    return int(np.random.SeedSequence([match_seed, index]).generate_state(1)[0])


def make_world(setup: KickSetup, scene: str = "match"):
    """A kick's world as its scene declares it (data/scenes/, game.scene_files).

    It keeps no diagnostics: a match reads neither the energy ledger nor the strain and
    penetration maxima (F3's max_strain is measured when asked, MatchWorld.debug_stats), and
    the ledger alone doubled the physics' CPU in the frames near the net. The motion is the
    same bit for bit with them on or off (tests/match/test_session.py)."""
    from game.physics.keeper import KeeperSpec
    from game.physics.scene_world import compose_world
    from game.scene_files import default_scenes

    world = compose_world(default_scenes().get(scene), preset=setup.preset,
                          keeper=KeeperSpec(**setup.keeper), wind=setup.wind,
                          seed=setup.seed)
    world.diagnostics = False
    return world


def make_replay_world(setup: KickSetup):
    """A kick's world for its replay: the replay scene (same net, ball and keeper as the match)."""
    return make_world(setup, scene="replay")


def start_kick(setup: KickSetup, world_factory: Callable = make_world, powers=(None, None),
               powerups=None) -> Kick:
    """A kick's fresh world and state. `powerups` (id -> content PowerUp) supplies the
    power-up `setup.powerup` names; one it lacks (content changed since) is left out."""
    world = world_factory(setup)
    world.reset()
    powerup = (powerups or {}).get(setup.powerup) if setup.powerup else None
    return Kick(setup=setup, world=world, powers=tuple(powers), powerup=powerup)


def power_states(power_of: Callable | None, characters) -> tuple:
    """A fresh content PowerState per side whose character has a power (else None)."""
    out: list[Any] = []  # game.content.PowerState or None, per side
    for character in characters:
        power = power_of(character) if (power_of and character) else None
        if power is None:
            out.append(None)
            continue
        from game.content import PowerState

        out.append(PowerState(power))
    return tuple(out)


def replay_kick(setup: KickSetup, inputs: list[tuple[int, int]],
                world_factory: Callable = make_world, activations=(), power_of=None,
                powerups=None):
    """Play a recorded kick again; yields the Kick after each step.

    `activations` ((step, side) pairs) start powers where they started in the original kick;
    `power_of` maps a character id to its content Power; `powerups` (id -> PowerUp) gives the
    power-up the setup names, applied at the strike as in the match.
    """
    kick = start_kick(setup, world_factory, power_states(power_of, setup.powers), powerups)
    forced: dict[int, tuple[int, ...]] = {}
    for step, side in activations:
        forced[int(step)] = forced.get(int(step), ()) + (int(side),)
    kick.forced = forced
    from game.physics.world import Shot

    for p1, p2 in inputs:
        kick.step((Controls.from_code(p1), Controls.from_code(p2)), Shot)
        yield kick


@dataclass
class KickResult:
    setup: KickSetup
    inputs: list[tuple[int, int]]
    outcome: str
    time: float
    scored: bool
    shot: dict[str, float] | None
    ball_hex: list[str]  # final ball position, exact (float.hex), for bit-identity checks
    activations: list[tuple[int, int]] = field(default_factory=list)  # (step, side) powers on


class MatchSession:
    """Runs a shootout kick by kick. `step(controls)` once per fixed step."""

    def __init__(self, sides: tuple[Side, Side], seed: int = 0, preset: str = "medium",
                 world_factory: Callable = make_world, first: int = 0,
                 power_of: Callable | None = None, powerups=None,
                 timeouts: tuple[float | None, float | None] = (None, None)):
        self.sides = sides
        self.timeouts = timeouts  # a person's idle timeouts (aim, meter); CPU kickers need none
        self.powerups = dict(powerups or {})  # id -> content PowerUp that may appear
        self.power_of = power_of
        self.powers = power_states(power_of, [s.character for s in sides])
        self.seed = seed
        self.preset = preset
        # the coin toss that settles a sudden death still level after its last round
        toss = int(np.random.default_rng([seed, 1 << 20]).integers(2))
        self.rules = Shootout(first=first, toss=toss)
        self.world_factory = world_factory
        from game.physics.world import Shot

        self.shot_type = Shot
        self.results: list[KickResult] = []
        self.kick: Kick | None = None
        self.cpu_kicker: CpuKicker | None = None
        self.cpu_keeper: CpuKeeper | None = None
        self.next_kick()

    @property
    def finished(self) -> bool:
        return self.rules.finished

    def setup_for(self, index: int) -> KickSetup:
        seed = kick_seed(self.seed, index)
        kicker = self.rules.kicker
        wind_x = float(np.random.default_rng([seed, 0]).uniform(-MAX_WIND, MAX_WIND))
        return KickSetup(index=index, kicker=kicker, seed=seed,
                         keeper=dict(self.sides[1 - kicker].keeper), wind=(wind_x, 0.0, 0.0),
                         preset=self.preset, powers=(self._power_id(0), self._power_id(1)),
                         powerup=draw_powerup(seed, self.powerups),
                         timeouts=(None, None) if self.sides[kicker].cpu else self.timeouts)

    def _power_id(self, side: int) -> str | None:
        """The character whose power a side's keeper has this match (None: no power)."""
        return self.sides[side].character if self.powers[side] is not None else None

    def next_kick(self) -> None:
        """Set up the next kick (call after a kick is done and its replay shown)."""
        if self.finished:
            self.kick = None
            return
        setup = self.setup_for(self.rules.kicks_taken)
        self.kick = start_kick(setup, self.world_factory, self.powers, self.powerups)
        kicker, keeper = self.sides[setup.kicker], self.sides[1 - setup.kicker]
        self.cpu_kicker = CpuKicker(kicker.cpu, setup.seed) if kicker.cpu else None
        self.cpu_keeper = CpuKeeper(keeper.cpu, setup.seed) if keeper.cpu else None

    def step(self, controls: list[Controls]) -> KickResult | None:
        """Advance the current kick one step; returns the result on the step the kick ends."""
        kick = self.kick
        if kick is None or kick.phase == "done":
            return None
        controls = list(controls)
        if self.cpu_kicker:
            controls[kick.kicker] = self.cpu_kicker.controls(kick)
        if self.cpu_keeper:
            w = kick.world
            controls[kick.keeper] = self.cpu_keeper.controls(kick, w.ball_position,
                                                             w.ball_velocity)
        kick.step((controls[0], controls[1]), self.shot_type)
        # step moved the phase on; mypy still holds it to the "not done" of the test above
        if kick.phase != "done":  # type: ignore[comparison-overlap]
            return None
        outcome = kick.world.outcome
        kind = outcome.kind if outcome is not None else "wide"
        scored = kind == "goal"
        self.rules.record(scored)
        shot = kick.shot
        result = KickResult(
            setup=kick.setup, inputs=list(kick.inputs), outcome=kind,
            time=float(kick.world.time), scored=scored,
            shot=None if shot is None else {"speed": float(shot.speed), "aim_x": float(
                shot.aim_x), "aim_y": float(shot.aim_y), "spin_y": float(shot.spin[1])},
            ball_hex=[float(v).hex() for v in kick.world.ball_position],
            activations=list(kick.activations),
        )
        self.results.append(result)
        return result
