"""Physics of a penalty kick: the seed's mass-spring cloth (net, flags), ball, goal, keeper.

Owns: cloth topology and numba kernels (symplectic Euler + Provot's deformation constraint),
ball flight and bounces, ball-net / ball-post / ball-keeper contacts, goal and net geometry, the
keeper's posed body, presets (every accuracy knob in one place) and MatchWorld, which composes
them; a scene's effects and the world built from them (`scene`), sleeping and culling
(`sleep`). May import numpy and numba only: no pygame, no OpenGL. Interface:
docs/ARCHITECTURE.md; model and numbers: docs/PHYSICS.md; scenes and sleeping: docs/SCENES.md.
"""

from game.physics.kernel_cache import clear_if_sources_changed

clear_if_sources_changed()  # before any kernel module loads its cached machine code

from game.physics.cloth import Cloth  # noqa: E402
from game.physics.constants import FRAME_DT  # noqa: E402
from game.physics.keeper import KeeperSpec  # noqa: E402
from game.physics.presets import PRESETS, PhysicsPreset, get_preset  # noqa: E402
from game.physics.referee import Outcome  # noqa: E402
from game.physics.world import Event, MatchWorld, Shot  # noqa: E402

__all__ = ["FRAME_DT", "PRESETS", "Cloth", "Event", "KeeperSpec", "MatchWorld", "Outcome",
           "PhysicsPreset", "Shot", "get_preset"]
