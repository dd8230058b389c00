"""Keyframed animation clips (plain data) and their sampler and cross-fade, for physics and the
renderer alike: the keeper's clips pose his collision capsules (game.physics.keeper), the
kicker's his drawn body (game.render.bodies). No pygame, no OpenGL, no numpy."""

from game.anim.clips import Clip, Key, Pose, Track, blend, key, overlay, sample, smooth

__all__ = ["Clip", "Key", "Pose", "Track", "blend", "key", "overlay", "sample", "smooth"]
