"""Physics of a penalty kick: the seed's mass-spring cloth (net, flags), ball, goal, keeper.

Owns: cloth topology and numba kernels (symplectic Euler + Provot's deformation constraint),
ball flight and bounces, ball-net / ball-post / ball-keeper contacts, goal and net geometry, the
keeper's posed body, presets (every accuracy knob in one place) and MatchWorld, which composes
them. May import numpy and numba only: no pygame, no OpenGL. Interface: docs/ARCHITECTURE.md;
model and numbers: docs/PHYSICS.md.
"""

from game.physics.cloth import Cloth
from game.physics.constants import FRAME_DT
from game.physics.keeper import KeeperSpec
from game.physics.presets import PRESETS, PhysicsPreset, get_preset
from game.physics.world import Event, MatchWorld, Outcome, Shot

__all__ = ["FRAME_DT", "PRESETS", "Cloth", "Event", "KeeperSpec", "MatchWorld", "Outcome",
           "PhysicsPreset", "Shot", "get_preset"]
