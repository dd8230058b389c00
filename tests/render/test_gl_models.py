"""A character's glTF model on real Mesa GL: what is drawn is the loaded file's mesh."""

from dataclasses import replace

import numpy as np
import pytest

from game.testing import samples

from .gl_frames import H, W, render

pytestmark = pytest.mark.gl

MAGENTA = (0.95, 0.1, 0.85)


def magenta(rgb) -> bool:
    return rgb[0] > rgb[1] + 60 and rgb[2] > rgb[1] + 60


def test_a_keeper_is_drawn_in_his_models_colours_not_his_kits(renderer):
    """Titan's .glb repainted magenta and naming no kit parts (so nothing is painted from the
    YAML at load time): his trunk is magenta on screen; with the model taken away, the
    generated body in his YAML kit (no magenta in it) stands in the same place."""
    from game.content import load_content
    from game.frame import BodyView
    from game.physics import KeeperSpec
    from game.physics.keeper import PART_NAMES, KeeperBody
    from game.render.camera import project
    from game.states.pitch import body_look

    titan = load_content().characters["titan"]
    look = body_look(titan, (0.5, 0.5, 0.5), (0.5, 0.5, 0.5))
    painted = replace(look.model, colours=np.tile(np.float32(MAGENTA), (len(
        look.model.colours), 1)), kit=None)
    caps = KeeperBody(KeeperSpec(**titan.keeper_numbers())).capsules.copy()
    torso = caps[PART_NAMES.index("torso")]
    frame = samples.sample_frame("match", 1.0)
    frame.kicker, frame.ball, frame.hud = None, None, None
    x, y, _ = project(frame.camera, 0.5 * (torso[0:3] + torso[3:6]), W, H)
    for model, expected in ((painted, True), (None, False)):
        frame.keepers = [BodyView(caps, PART_NAMES, (0.5,) * 3, (0.5,) * 3,
                                  look=replace(look, model=model))]
        pixels = render(renderer, frame)
        assert magenta(pixels[int(round(y)), int(round(x))]) == expected
