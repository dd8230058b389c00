"""A scene's effects, and the physics world composed from them: what is not declared is not built.

`SceneEffects` is the checked declaration of one scene (game.scene_files reads it from
data/scenes/*.yaml): the net, how many flags, the wind (off, steady or gusting), the ball, the
keeper's body, the crowd's animation, and whether cloths may sleep or be culled.
`compose_world` builds a MatchWorld with exactly those parts: an undeclared net or flag is never
allocated, an undeclared ball or keeper is never integrated, and `scene_work` reads the world's
per-component counters as node-substeps (the work each part did), which is what tests compare.

Plain Python over game.physics: no YAML, no pygame, no OpenGL.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Literal, get_args

from game.physics.keeper import PART_NAMES, KeeperSpec
from game.physics.presets import PhysicsPreset, get_preset

if TYPE_CHECKING:  # imported where a world is built: reading scenes needs no numba (issue 19)
    from game.physics.sleep import SleepRule
    from game.physics.world import MatchWorld

WIND_MODES = ("off", "steady", "gusting")
CrowdMode = Literal["still", "idle", "cheering"]  # the crowd's animation (game.frame.Frame.crowd)
CROWD_MODES: tuple[str, ...] = get_args(CrowdMode)


@dataclass(frozen=True)
class WindSpec:
    """The scene's wind. A match gives each kick its own velocity; the mode stays the scene's."""

    mode: str = "off"  # off | steady | gusting
    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)  # m/s
    gust: float = 0.0  # gusting: the share the wind swings by (0..1)


@dataclass(frozen=True)
class SceneEffects:
    """What one scene simulates (see docs/SCENES.md for the YAML form)."""

    name: str
    net: bool = False
    flags: int = 0
    wind: WindSpec = field(default_factory=WindSpec)
    ball: bool = False
    keeper: bool = False
    crowd: CrowdMode = "still"  # drawn by the renderer
    sleeping: bool = True
    culling: bool = True
    source: str = ""  # the file it was declared in ("" for built-in)

    @property
    def has_physics(self) -> bool:
        """True when the scene needs a physics world at all."""
        return self.net or self.flags > 0 or self.ball or self.keeper

    def sleep_rule(self, rule: SleepRule | None = None) -> SleepRule | None:
        """The sleeping/culling rule for this scene (None when both are off)."""
        if not (self.sleeping or self.culling):
            return None
        from game.physics.sleep import SleepRule

        base = rule or SleepRule()
        return replace(base, sleeping=self.sleeping, culling=self.culling)

    def with_changes(self, **changes: object) -> SceneEffects:
        """The same scene with some effects changed (tests, the benchmark's on/off runs)."""
        return replace(self, **changes)


def compose_world(effects: SceneEffects, preset: str | PhysicsPreset = "medium",
                  keeper: KeeperSpec | None = None,
                  wind: tuple[float, float, float] | None = None, seed: int = 0,
                  rule: SleepRule | None = None) -> MatchWorld:
    """The MatchWorld of a scene: only its declared parts, its wind, its sleeping rule.

    `wind` (a match's per-kick wind) replaces the declared velocity, but a scene whose wind is
    "off" stays calm whatever is given: only a power (`set_wind`) turns it on there.
    """
    from game.physics.world import MatchWorld, relaxed_cloth

    preset = get_preset(preset)
    world = MatchWorld(preset=preset, keeper=keeper, seed=seed, net=effects.net,
                       flags=effects.flags, ball=effects.ball, goalkeeper=effects.keeper,
                       sleep=effects.sleep_rule(rule))
    for cloth in world.cloths:
        relaxed_cloth(cloth, preset,
                      preset.iterations if cloth is world.net else preset.flag_iterations)
    spec = effects.wind
    if spec.mode != "off":
        velocity = spec.velocity if wind is None else wind
        world.set_wind(velocity, spec.gust if spec.mode == "gusting" else 0.0)
    world.reset()
    world.component_steps.clear()
    world.scene = effects
    return world


def scene_work(world: MatchWorld) -> dict[str, int]:
    """Work done so far per component, in node-substeps (a cloth: nodes x substeps; the ball:
    its substeps; the keeper: posed parts x frames; the wind: frames it blew), and the total."""
    steps = world.component_steps
    net = steps.get("net", 0) * (len(world.net.positions) if world.net is not None else 0)
    flags = sum(steps.get(f.name, 0) * len(f.positions) for f in world.flags)
    work = {"net": net, "flags": flags, "ball": steps.get("ball", 0),
            "keeper": steps.get("keeper", 0) * len(PART_NAMES), "wind": steps.get("wind", 0)}
    work["total"] = sum(work.values())
    return work
