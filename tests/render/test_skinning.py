"""The skinned bodies (game.render.skinning), without GL: what you see holds what the ball hits.

Every story poses a body with the real physics keeper or the kicker's pose, skins its mesh on
the CPU exactly as SKIN_VERT does on the GPU, and checks the mesh against the capsules.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.content import load_content
from game.frame import BodyLook, BodyView, KickerView
from game.physics import KeeperSpec
from game.physics.keeper import PART_NAMES, KeeperBody
from game.render.bodies import kicker_parts
from game.render.skinning import KEEPER_FORWARD, body_mesh, figure, figures_of, part_sizes, skin
from game.states.pitch import body_look

DT = 1.0 / 60.0


def poses(spec: KeeperSpec, dive: str, scale: float = 1.0):
    """The keeper's capsules frame by frame: standing, a side-step, then `dive` to landing."""
    body = KeeperBody(spec)
    body.scale = scale
    t = 0.0
    for intent in (0.0, 1.0, -1.0):
        body.move(intent)
        for _ in range(6):
            body.update(t, DT, None)
            t += DT
            yield body.state, body.capsules.copy()
    body.move(0.0)
    if dive != "none":
        body.dive(dive, t)
    for _ in range(70):
        ball = (np.array([2.5, 1.6, 6.0]), np.array([0.5, 2.0, -25.0]))
        body.update(t, DT, 0.0, ball=ball)
        t += DT
        yield body.state, body.capsules.copy()


def outside_parts(capsules: np.ndarray, look: BodyLook, mesh=None) -> list[str]:
    """Parts whose capsule pokes out of the bounds of its own mesh part, as drawn (by the
    mesh the game makes, or `mesh`)."""
    shape = figure(capsules, PART_NAMES, look, KEEPER_FORWARD)
    mesh = mesh or shape.mesh
    world = skin(mesh, shape.bones)
    part = mesh.bone_of_vertex
    bad = []
    for i, name in enumerate(PART_NAMES):
        a, b, r = capsules[i, 0:3], capsules[i, 3:6], capsules[i, 6]
        lo, hi = np.minimum(a, b) - r, np.maximum(a, b) + r
        v = world[part == i]
        if not (np.all(v.min(axis=0) <= lo) and np.all(v.max(axis=0) >= hi)):
            bad.append(name)
    return bad


@pytest.mark.parametrize("dive", ["none", "left", "right", "up"])
@pytest.mark.parametrize("height", [1.60, 1.88, 2.10])
def test_every_capsule_lies_inside_its_mesh_part_pose_by_pose(dive, height):
    spec = KeeperSpec(height=height, reach=0.55 + (height - 1.6))
    look = BodyLook(hair="bald", bulk=1.0)  # the slimmest body there is
    states = set()
    for state, caps in poses(spec, dive):
        states.add(state)
        assert outside_parts(caps, look) == [], state
    assert {"stand", "step_right", "step_left"} <= states
    assert dive == "none" or {"jump", "dive_left", "dive_right"} & states


def test_a_grown_keeper_keeps_his_mesh_round_his_capsules():
    look = BodyLook(bulk=1.0)
    meshes = set()
    for _, caps in poses(KeeperSpec(), "right", scale=1.3):
        assert outside_parts(caps, look) == []
        meshes.add(id(figure(caps, PART_NAMES, look, KEEPER_FORWARD).mesh))
    for _, caps in poses(KeeperSpec(), "right", scale=1.0):
        meshes.add(id(figure(caps, PART_NAMES, look, KEEPER_FORWARD).mesh))
    assert len(meshes) == 1  # made once: growing and the grass moving his ends change bones


def test_a_mesh_with_a_shorter_part_would_leave_its_capsule_out():
    """The bounds check can fail: the same capsules against a mesh made for short legs."""
    caps = KeeperBody(KeeperSpec()).capsules.copy()
    sizes = list(part_sizes(caps, PART_NAMES))
    leg = PART_NAMES.index("leg_l")
    sizes[leg] = (sizes[leg][0], sizes[leg][1] * 0.5)  # a mesh made for a thinner leg
    thin = body_mesh(BodyLook(), PART_NAMES, tuple(sizes))
    assert outside_parts(caps, BodyLook(), thin) == ["leg_l"]


def test_the_kickers_parts_keep_their_lengths_so_his_mesh_is_made_once():
    sizes = set()
    for run_up in np.linspace(0.0, 1.4, 30):
        for mood in ("", "celebrate", "slump"):
            rows, names = kicker_parts(KickerView((0.0, 0.0, 12.0), 0.3, float(run_up),
                                                  mood=mood))
            sizes.add(tuple(s[0] for s in part_sizes(rows[:, :7], names)))
    assert len(sizes) == 1


def test_a_shipped_keepers_shorts_and_socks_come_from_his_yaml():
    content = load_content()
    titan = content.characters["titan"]
    look = body_look(titan, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    assert look.shorts == titan.colours["shorts"] != titan.colours["gloves"]
    assert look.socks == titan.colours["socks"]
    assert (look.hair, look.bulk) == (titan.look["hair"], titan.look["bulk"])
    plain = body_look(None, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))  # no character: the side's kit
    assert plain.shirt == plain.socks == (1.0, 0.0, 0.0) and plain.shorts == (0.0, 1.0, 0.0)


def test_every_vertex_of_the_shorts_wears_the_shorts_colour_and_sits_at_the_hips():
    shorts = (0.9, 0.1, 0.8)
    look = BodyLook(shirt=(0.1, 0.8, 0.1), shorts=shorts, socks=(0.1, 0.1, 0.9))
    caps = KeeperBody(KeeperSpec()).capsules.copy()
    body = BodyView(caps, PART_NAMES, (0, 0, 0), (0, 0, 0), look=look)
    (shape,) = figures_of([body], None)
    world = skin(shape.mesh, shape.bones)
    colours = shape.mesh.vertices[:, 6:9]
    wearing = np.all(np.isclose(colours, shorts, atol=1e-6), axis=1)
    assert wearing.sum() > 20
    hips = caps[PART_NAMES.index("leg_l"), 1]
    heights = world[wearing, 1]
    assert heights.max() < hips + 0.25 and heights.min() > hips - 0.45


def test_every_part_is_wound_outward_so_culling_drops_its_far_side():
    """Back-face culling keeps triangles wound counter-clockwise on screen: a part wound
    inward would show its inside (the back of a head seen from the front)."""
    caps = KeeperBody(KeeperSpec()).capsules.copy()
    look = BodyLook(hair="long", headgear="cap")
    shape = figure(caps, PART_NAMES, look, KEEPER_FORWARD)
    world = skin(shape.mesh, shape.bones)
    tri = shape.mesh.triangles.astype(int)
    a, b, c = world[tri[:, 0]], world[tri[:, 1]], world[tri[:, 2]]
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0  # signed, per triangle
    part = shape.mesh.bone_of_vertex[tri[:, 0]]
    for i, name in enumerate(PART_NAMES):
        assert volume[part == i].sum() > 0, name


def test_a_keeper_throws_his_arms_up_after_a_save_and_drops_them_after_a_goal():
    from dataclasses import replace as with_

    from game.render.bodies import MOOD_TIME, mood_posed

    caps = KeeperBody(KeeperSpec()).capsules.copy()
    body = BodyView(caps, PART_NAMES, (0, 0, 0), (0, 0, 0))
    assert mood_posed(body) is body  # before the decision: physics' pose, untouched
    assert mood_posed(with_(body, mood="celebrate", mood_age=0.0)).capsules is caps
    head = caps[PART_NAMES.index("head"), 1]
    shoulders = caps[PART_NAMES.index("torso"), 4]
    hands = [PART_NAMES.index("hand_l"), PART_NAMES.index("hand_r")]
    assert np.all(caps[hands, 1] < shoulders)  # the ready stance: hands low
    up = mood_posed(with_(body, mood="celebrate", mood_age=MOOD_TIME)).capsules
    assert np.all(up[hands, 1] > head) and np.all(up[hands, 4] > head)
    assert up[hands[0], 0] > up[hands[1], 0]  # a V: his left hand on his left (+x)
    halfway = mood_posed(with_(body, mood="celebrate", mood_age=MOOD_TIME / 2)).capsules
    assert np.all(caps[hands, 1] < halfway[hands, 1]) and np.all(halfway[hands, 1] < up[hands, 1])
    down = mood_posed(with_(body, mood="slump", mood_age=2 * MOOD_TIME)).capsules
    assert np.all(down[hands, 1] < caps[hands, 1])  # hanging lower than in his stance
    assert down[PART_NAMES.index("head"), 1] < head
    look = BodyLook(bulk=1.0)
    assert outside_parts(up, look) == [] and outside_parts(down, look) == []


@pytest.mark.parametrize("dive", ["none", "left", "up"])
def test_every_capsule_lies_inside_its_loaded_glb_part_pose_by_pose(dive):
    """The shipped keepers are drawn from their .glb files (data/models/): the same bones hold
    those meshes round the capsules too, growing included."""
    content = load_content()
    for character in content.characters.values():
        look = body_look(character, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
        assert look.model is not None, character.id
        for scale in (1.0, 1.3):
            for _, caps in poses(KeeperSpec(**character.keeper_numbers()), dive, scale):
                assert outside_parts(caps, look) == [], (character.id, scale)
