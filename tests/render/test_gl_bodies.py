"""Skinned bodies on real Mesa GL: the YAML's kit where it belongs, and keepers that differ at a
glance in character select (their silhouettes, not only their colours)."""

from dataclasses import replace
from itertools import combinations

import numpy as np
import pytest

from game.testing import samples

from .gl_frames import H, W, render

pytestmark = pytest.mark.gl

GREEN, MAGENTA = (0.1, 0.9, 0.1), (0.95, 0.1, 0.85)



def magenta(rgb) -> bool:
    return rgb[0] > rgb[1] + 60 and rgb[2] > rgb[1] + 60


def green(px) -> np.ndarray:
    return (px[..., 1] > px[..., 0] + 50) & (px[..., 1] > px[..., 2] + 50)


def kit(shorts=MAGENTA, model=None):
    from game.frame import BodyLook

    return BodyLook(shirt=GREEN, shorts=shorts, socks=GREEN, gloves=GREEN, skin=GREEN,
                    hair_colour=GREEN, hair="bald", model=model)


@pytest.mark.parametrize("drawn_from", ["generated", "glb"])
def test_the_shorts_colour_is_on_screen_where_the_keepers_shorts_are(renderer, drawn_from):
    """The look's shorts reach the screen, from the generated body or from a shipped .glb,
    painted by its kit parts at load time (its file was built in Titan's own colours)."""
    from game.content import load_content
    from game.frame import BodyView
    from game.physics import KeeperSpec
    from game.physics.keeper import PART_NAMES, KeeperBody
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    frame.kicker, frame.ball, frame.hud = None, None, None
    model = None
    spec = KeeperSpec(height=2.0)
    if drawn_from == "glb":
        titan = load_content().characters["titan"]
        model, spec = titan.body_model, KeeperSpec(**titan.keeper_numbers())
        assert model is not None and model.kit is not None
    caps = KeeperBody(spec).capsules.copy()
    for shorts, expected in ((MAGENTA, True), (GREEN, False)):  # the same spot, other shorts
        frame.keepers = [BodyView(caps, PART_NAMES, GREEN, GREEN, look=kit(shorts, model))]
        pixels = render(renderer, frame)
        for side in ("leg_l", "leg_r"):
            hip, ankle = caps[PART_NAMES.index(side), 0:3], caps[PART_NAMES.index(side), 3:6]
            spot = hip + 0.15 * (ankle - hip) + (0.0, 0.0, 0.1)  # the thigh's front
            x, y, _ = project(frame.camera, spot, W, H)
            assert magenta(pixels[int(round(y)), int(round(x))]) == expected, side
        torso = caps[PART_NAMES.index("torso")]
        x, y, _ = project(frame.camera, 0.5 * (torso[0:3] + torso[3:6]), W, H)
        assert green(pixels[int(round(y)), int(round(x))])  # the shirt above them


def test_the_kicker_wears_his_characters_shorts(renderer):
    from game.frame import KickerView
    from game.render.camera import project

    frame = samples.sample_frame("match", 1.0)
    frame.keepers, frame.ball, frame.hud = [], None, None
    position = (0.0, 0.0, 13.0)
    frame.kicker = KickerView(position, 0.0, 0.0, primary=GREEN, mood="celebrate", look=kit())
    pixels = render(renderer, frame)
    x, y, _ = project(frame.camera, (0.0, 0.88, 13.15), W, H)  # his seat, seen from behind
    assert magenta(pixels[int(round(y)), int(round(x))])


def silhouettes(renderer, ids) -> dict[str, np.ndarray]:
    """Each character's keeper standing in character select's body box, all in one colour."""
    from game.content import load_content
    from game.frame import BodyView
    from game.physics import KeeperSpec
    from game.physics.keeper import PART_NAMES, KeeperBody
    from game.states.pitch import body_look

    content = load_content()
    masks = {}
    for cid in ids:
        ch = content.characters[cid]
        # the generated body, to be painted one colour: the shipped .glb bodies are the same
        # meshes (tests/content/test_models.py) with the kit baked in
        look = replace(body_look(ch, GREEN, GREEN), shirt=GREEN, shorts=GREEN, socks=GREEN,
                       gloves=GREEN, skin=GREEN, hair_colour=GREEN, model=None)
        caps = KeeperBody(KeeperSpec(**ch.keeper_numbers())).capsules.copy()
        frame = samples.sample_frame("select", 1.0)
        body = BodyView(caps, PART_NAMES, GREEN, GREEN, look=look)
        frame.keepers = [body, body]
        pixels = render(renderer, frame)
        x0, y0, x1, y1 = (int(v) for v in renderer.select_layout.bodies[0])
        masks[cid] = green(pixels[y0:y1, x0:x1])
    return masks


def test_any_two_shipped_keepers_differ_in_silhouette_in_character_select(renderer):
    ids = ("blitz", "frost", "gale", "titan", "velcro")
    masks = silhouettes(renderer, ids)
    for cid in ids:
        assert masks[cid].sum() > 300, cid  # a body stands there
    for a, b in combinations(ids, 2):
        iou = (masks[a] & masks[b]).sum() / (masks[a] | masks[b]).sum()
        assert iou < 0.8, (a, b, round(float(iou), 3))
