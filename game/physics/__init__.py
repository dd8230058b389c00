"""Physics of a penalty kick: the seed's mass-spring cloth (net, flags), ball, goal, keeper.

Owns: cloth topology and numba kernels (symplectic Euler + Provot's deformation constraint),
ball flight and bounces, ball-net / ball-post / ball-keeper contacts, goal and net geometry, the
keeper's posed body, presets (every accuracy knob in one place) and MatchWorld, which composes
them; a scene's effects and the world built from them (`scene`), sleeping and culling
(`sleep`). May import numpy and numba only: no pygame, no OpenGL. Interface:
docs/ARCHITECTURE.md; model and numbers: docs/PHYSICS.md; scenes and sleeping: docs/SCENES.md.
"""

from typing import TYPE_CHECKING, Any

# name -> the module it comes from: imported on first use, so that importing a light module of
# the package (constants, presets, scene_world) imports no numba (issue 19: the title menu's modules
# import them on the main thread while a thread loads the kernels). Each module with cached
# kernels clears a stale cache itself before its first kernel runs (kernel_cache.ensure_fresh).
_EXPORTS = {
    "Cloth": "cloth", "FRAME_DT": "constants", "KeeperSpec": "keeper", "PRESETS": "presets",
    "PhysicsPreset": "presets", "get_preset": "presets", "Event": "world",
    "MatchWorld": "world", "Outcome": "referee", "Shot": "world",
}

if TYPE_CHECKING:
    from game.physics.cloth import Cloth
    from game.physics.constants import FRAME_DT
    from game.physics.keeper import KeeperSpec
    from game.physics.presets import PRESETS, PhysicsPreset, get_preset
    from game.physics.referee import Outcome
    from game.physics.world import Event, MatchWorld, Shot


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'game.physics' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f"game.physics.{module}"), name)
    globals()[name] = value
    return value


__all__ = ["FRAME_DT", "PRESETS", "Cloth", "Event", "KeeperSpec", "MatchWorld", "Outcome",
           "PhysicsPreset", "Shot", "get_preset"]
