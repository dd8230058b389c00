"""Each screen simulates only what its scene declares, and powers can switch an effect on."""

from __future__ import annotations

import pytest

from game.content import Power, PowerState
from game.content.effects import Effect
from game.physics import Shot
from game.physics.scene_world import SceneEffects, compose_world, scene_work
from game.scene_files import load_scenes

SCENES = load_scenes()
FRAMES = 120


def run(effects: SceneEffects, frames: int = FRAMES):
    world = compose_world(effects)
    for _ in range(frames):
        world.step()
    return world


@pytest.mark.parametrize("name", ["menu", "select", "results", "match", "replay"])
def test_an_undeclared_effect_is_never_built_nor_stepped(name):
    effects = SCENES.get(name)
    world = run(effects)
    work = scene_work(world)
    steps = world.component_steps
    assert (world.net is not None) == effects.net
    assert len(world.flags) == effects.flags
    if not effects.net:
        assert work["net"] == 0 and "net" not in steps
    if not effects.keeper:
        assert work["keeper"] == 0 and world.keeper_capsules.shape == (0, 7)
    else:
        assert steps["keeper"] == FRAMES
    if not effects.ball:
        assert work["ball"] == 0
        with pytest.raises(RuntimeError, match="no ball"):
            world.kick(Shot(20.0, 0.0, 1.0))
    if effects.wind.mode == "off" or effects.wind.velocity == (0.0, 0.0, 0.0):
        assert work["wind"] == 0
    else:
        assert work["wind"] == FRAMES
    # every declared cloth did step at first (before it could fall asleep)
    for cloth in world.cloths:
        assert cloth.substeps > 0


def test_the_menu_costs_a_small_fraction_of_the_match():
    menu = scene_work(run(SCENES.get("menu")))
    awake = scene_work(run(SCENES.get("match").with_changes(sleeping=False)))
    resting = scene_work(run(SCENES.get("match")))
    # measured over 2 s (medium preset): the menu's one gusting flag never sleeps, 84,360
    # node-substeps; the match with its cloths awake (during a kick, or in any wind)
    # 1,439,520; the calm match whose net and flags fall asleep after 0.5 s, 360,600.
    # (Before issue 15 made the flag material 4x stiffer, a flag took 4 substeps a frame, not
    # 6: 56,280 / 1,383,360 / 346,560.)
    assert menu["net"] == menu["ball"] == menu["keeper"] == 0
    assert menu["total"] < 0.07 * awake["total"]
    assert menu["total"] < 0.3 * resting["total"]
    assert resting["total"] < 0.3 * awake["total"]


def test_a_gust_power_turns_the_wind_on_where_the_scene_has_none():
    world = run(SCENES.get("results"), 60)  # calm: net and flags fall asleep
    assert world.component_steps.get("wind", 0) == 0
    assert all(world.schedule.asleep(c.name) for c in world.cloths)
    gust = Power("Gale", "gust", (Effect("gust", (("wind", (8.0, 0.0, 0.0)),
                                                  ("duration", 1.0))),), uses=1, cooldown=0.0)
    state = PowerState(gust)
    assert state.use(world)
    before = {c.name: c.substeps for c in world.cloths}
    for _ in range(30):
        state.update(world)
        world.step()
    assert tuple(world.wind) == (8.0, 0.0, 0.0)
    assert world.component_steps["wind"] == 30
    for cloth in world.cloths:
        assert world.schedule.clocks[cloth.name].woke_by == "wind"
        assert cloth.substeps > before[cloth.name]
    for _ in range(60):  # the power ends after 1 s: calm again, nothing blows
        state.update(world)
        world.step()
    assert tuple(world.wind) == (0.0, 0.0, 0.0)
    assert world.component_steps["wind"] == 60  # frames [t0, t0 + 1 s)
