"""The skinned bodies (game.render.skinning), without GL: what you see holds what the ball hits.

Every story poses a body with the real physics keeper or the kicker's pose, skins its mesh on
the CPU exactly as SKIN_VERT does on the GPU, and checks the mesh against the capsules.
"""

from __future__ import annotations

import numpy as np
import pytest

from game.anim import keeper as keeper_clips
from game.anim import kicker as kicker_clips
from game.anim import sample
from game.content import load_content
from game.frame import BodyLook, BodyView, KickerView
from game.physics import KeeperSpec
from game.physics.keeper import PART_NAMES, PUSH_TIME, KeeperBody
from game.render.bodies import kicker_parts
from game.render.skinning import (
    KEEPER_FORWARD,
    body_mesh,
    figure,
    figures_of,
    kicker_look,
    part_kind,
    part_sizes,
    skin,
)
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


def outside_parts(capsules: np.ndarray, look: BodyLook, mesh=None,
                  names: tuple[str, ...] = PART_NAMES) -> list[str]:
    """Parts whose capsule pokes out of the bounds of its own mesh part, as drawn (by the
    mesh the game makes, or `mesh`); parts the mesh has no shape for are skipped."""
    shape = figure(capsules, names, look, KEEPER_FORWARD)
    mesh = mesh or shape.mesh
    world = skin(mesh, shape.bones)
    part = mesh.bone_of_vertex
    bad = []
    for i, name in enumerate(names):
        if part_kind(name) in (None, "hair"):
            continue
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


def clip_poses(spec: KeeperSpec, scale: float = 1.0):
    """Every keeper clip (game.anim.keeper.CLIPS) sampled over its length, each laid over a
    standing, a flying and a lying keeper: every pose a clip can give, with his own push-off
    and flight times."""
    bases = []
    for kind, seconds in (("none", 0.0), ("right", 0.35), ("high_left", 0.3), ("left", 1.5)):
        body = KeeperBody(spec)
        body.scale = scale
        body.dive(kind, 0.0)
        t = 0.0
        while t < seconds:
            body.update(t, DT, None)
            t += DT
        bases.append(body)
    for clip in keeper_clips.CLIPS.values():
        for body in bases:
            durations = {"push": PUSH_TIME, "flight": body.flight_time or 0.5}
            for t in np.linspace(0.0, clip.length(durations), 9):
                yield clip.name, body.pose(sample(clip, float(t), durations))


def reacting_poses(spec: KeeperSpec, scale: float = 1.0):
    """A whole kick as the state picks the clips: dive, a parry, lie, get up, react."""
    for mood, kind in (("saved", "right"), ("goal", "high_left"), ("saved", "up")):
        body = KeeperBody(spec)
        body.scale = scale
        body.dive(kind, 0.0)
        t = 0.0
        for i in range(150):
            if i == 30:
                body.touched("parry", t)
            if i == 50:
                body.react(mood, t)
            body.update(t, DT, None)
            t += DT
            yield body.body_track.clip.name, body.capsules.copy()


@pytest.mark.parametrize("height", [1.60, 1.88, 2.10])
def test_every_capsule_lies_inside_its_mesh_part_in_every_clip(height):
    spec = KeeperSpec(height=height, reach=0.55 + (height - 1.6))
    look = BodyLook(hair="bald", bulk=1.0)
    seen = set()
    for name, caps in list(clip_poses(spec)) + list(reacting_poses(spec)):
        seen.add(name)
        assert outside_parts(caps, look) == [], name
    assert seen == set(keeper_clips.CLIPS)


def test_the_kickers_mesh_holds_his_capsules_in_every_clip():
    for clip in kicker_clips.CLIPS.values():
        for t in np.linspace(0.0, clip.length(), 9):
            for mood in ("", "celebrate", "slump"):
                action = {"walk_away": "walk_away", "stand": "stand"}.get(clip.name, "")
                run_up = float(t) + {"strike": kicker_clips.KICK_START,
                                     "follow_through": 1.0}.get(clip.name, 0.0)
                view = KickerView((0.0, 0.0, 12.0), 0.3, run_up, mood=mood, action=action,
                                  mood_age=float(t))
                rows, names = kicker_parts(view)
                caps = rows[:, :7].astype(np.float64)
                assert outside_parts(caps, kicker_look(view), names=names) == [], clip.name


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


def test_every_capsule_lies_inside_its_loaded_glb_part_in_every_clip():
    content = load_content()
    for character in content.characters.values():
        look = body_look(character, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
        spec = KeeperSpec(**character.keeper_numbers())
        for scale in (1.0, 1.3):
            for name, caps in list(clip_poses(spec, scale)) + list(reacting_poses(spec, scale)):
                assert outside_parts(caps, look) == [], (character.id, scale, name)
