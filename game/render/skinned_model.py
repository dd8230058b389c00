"""A character's glTF model as the skinned mesh the renderer draws, and back (no GL).

The game's mesh (game.render.skinning.Mesh) keeps each vertex in its part's bone frame, in
torso radii, on that part's two bones; a model file (game.content.models.Model) keeps it in
metres in the bind pose, on glTF joints. The bridge is the bind pose itself: each part's frame
is built from where its two joints sit (NAME at the capsule's first end, NAME_tip at the end of
the part's length) exactly as `skinning.bone_matrices` builds it from a capsule every frame, so
only the joints' places count, not how a modelling tool turned them.

`mesh_from_model` is what `skinning.figure` draws for a look with a model; `model_of_mesh` is
what tools/make_characters.py writes, so a shipped .glb loads back to the generated mesh.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from game.render.skinning import VERTEX_FLOATS, Mesh, _layout, bone_matrices, kit_painted, skin

FRONT = (0.0, 0.0, 1.0)  # a model faces +z (glTF's front, and the keeper's)


class NoSkeleton(ValueError):
    """The model has no joints for one of the parts asked for (the kicker's legs, say)."""


def _joint_slots(joint_names: tuple[str, ...], names: tuple[str, ...]) -> np.ndarray:
    """(K, 2): each part's joint and its tip joint in `joint_names`, which come in pairs
    (game.content.models.skeleton_joints: NAME, NAME_tip, part by part)."""
    index = {n: 2 * i for i, n in enumerate(joint_names[0::2])}
    try:
        return np.array([(index[n], index[n] + 1) for n in names], dtype=np.int64)
    except KeyError as exc:
        raise NoSkeleton(f"the model has no joint {exc.args[0]}") from None


def bind_capsules(model, names: tuple[str, ...], sizes) -> tuple[np.ndarray, np.ndarray]:
    """The capsules the model's bind pose stands in, and each part's length in torso radii.

    The unit (metres a torso radius) is the model's torso length over the body's (`sizes`,
    skinning.part_sizes, which do not change when a keeper grows), so a model drawn on a grown
    keeper grows with him."""
    slots = _joint_slots(tuple(model.joint_names), names)
    at = model.bind_positions()
    a, b = at[slots[:, 0]], at[slots[:, 1]]
    lengths = np.sqrt(np.einsum("ij,ij->i", b - a, b - a))
    torso = _layout(names)[2]
    body_torso = float(sizes[torso][0])
    unit = lengths[torso] / body_torso if body_torso > 1e-6 else 0.0
    if not unit > 1e-6:
        raise NoSkeleton("the model's torso (or the body's) has no length")
    caps = np.zeros((len(names), 7))
    caps[:, 0:3], caps[:, 3:6], caps[:, 6] = a, b, unit
    return caps, lengths / unit


@lru_cache(maxsize=16)
def mesh_from_model(model, names: tuple[str, ...], sizes: tuple) -> tuple[Mesh, np.ndarray]:
    """The model as a skinned Mesh for parts `names` and each part's length (bone units).

    A vertex follows the part that holds most of its weight, split between that part's joint
    and tip joint; weight on other parts is dropped (docs/MODDING.md)."""
    caps, lengths = bind_capsules(model, names, sizes)
    bones = bone_matrices(caps, names, FRONT, lengths)[0::2]  # at bind, each part's two agree
    slots = _joint_slots(tuple(model.joint_names), names)
    joint_part = np.full(len(model.joint_names), -1)
    joint_part[slots[:, 0]] = np.arange(len(names))
    joint_part[slots[:, 1]] = np.arange(len(names))
    joints = np.asarray(model.joints, dtype=np.int64)
    weights = np.asarray(model.weights, dtype=np.float64)
    part_of = joint_part[joints]  # (V, 4)
    share = np.zeros((len(joints), len(names)))
    rows = np.repeat(np.arange(len(joints)), 4)
    keep = part_of.reshape(-1) >= 0
    np.add.at(share, (rows[keep], part_of.reshape(-1)[keep]), weights.reshape(-1)[keep])
    part = np.argmax(share, axis=1)
    if np.any(share[np.arange(len(part)), part] <= 0.0):
        raise NoSkeleton("a vertex has no weight on these parts")
    on_start = (joints == slots[part, 0][:, None]) & (part_of >= 0)
    start = np.where(on_start, weights, 0.0).sum(axis=1)
    w = start / share[np.arange(len(part)), part]
    inverse = np.linalg.inv(bones)[part]  # (V, 4, 4)
    p = np.c_[np.asarray(model.positions, dtype=np.float64), np.ones(len(part))]
    local = np.einsum("vij,vj->vi", inverse, p)[:, :3]
    rotation = bones[part, :3, :3] / caps[0, 6]
    normal = np.einsum("vji,vj->vi", rotation, np.asarray(model.normals, dtype=np.float64))
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    verts = np.zeros((len(part), VERTEX_FLOATS))
    verts[:, 0:3], verts[:, 3:6], verts[:, 6:9] = local, normal, model.colours
    verts[:, 9], verts[:, 10], verts[:, 11] = 2 * part, 2 * part + 1, w
    verts = verts.astype(np.float32)
    tris = np.asarray(model.triangles, dtype=np.uint32).copy()
    verts.flags.writeable = False
    tris.flags.writeable = False
    lengths.flags.writeable = False
    return Mesh(verts, tris, names), lengths


@lru_cache(maxsize=32)
def painted_model_mesh(look, names: tuple[str, ...], sizes: tuple) -> tuple[Mesh, np.ndarray]:
    """mesh_from_model for `look.model`, its kit parts painted in the look's colours (the
    character's YAML, read at run time: a changed shirt needs no rebuilt .glb); a model that
    names no kit parts keeps its own colours."""
    mesh, lengths = mesh_from_model(look.model, names, sizes)
    if look.model.kit is None:
        return mesh, lengths
    return kit_painted(mesh, look.model.kit, look), lengths


def _rigid_inverse(m: np.ndarray) -> np.ndarray:
    """Inverses of rotation-and-translation matrices, by transposing (no LAPACK, whose last
    bits may differ from machine to machine: the shipped files are compared byte for byte)."""
    out = np.zeros_like(m)
    rt = m[:, :3, :3].transpose(0, 2, 1)
    out[:, :3, :3] = rt
    out[:, :3, 3] = -np.einsum("kij,kj->ki", rt, m[:, :3, 3])
    out[:, 3, 3] = 1.0
    return out


def model_of_mesh(mesh: Mesh, capsules: np.ndarray, names: tuple[str, ...],
                  joint_names: tuple[str, ...], rest_lengths: np.ndarray,
                  kit: np.ndarray | None = None):
    """`mesh` (made for `rest_lengths`, torso radii) posed on `capsules` as a bind-pose model
    for the skeleton `joint_names`, and the (J, 4, 4) bind matrices of its joint nodes.

    Each part's second end is moved to where the mesh's length ends, so at bind a part's two
    bones agree and a vertex's place does not depend on its weights. `kit` (skinning.kit_slots)
    is written with it, so the game paints those vertices from the YAML at load time."""
    from game.content.models import Model  # the file format's arrays (no GL, no pygame)

    caps = np.asarray(capsules, dtype=np.float64)[:, :7].copy()
    torso = _layout(names)[2]
    unit = float(caps[torso, 6])
    rest = np.asarray(rest_lengths, dtype=np.float64)
    frames = bone_matrices(caps, names, FRONT, rest)[0::2]
    axis = frames[:, :3, 1] / unit
    caps[:, 3:6] = caps[:, 0:3] + axis * (rest * unit)[:, None]
    bones = bone_matrices(caps, names, FRONT, rest)
    positions = skin(mesh, bones)
    part = mesh.bone_of_vertex
    rotation = bones[0::2, :3, :3] / unit
    normals = np.einsum("vij,vj->vi", rotation[part], mesh.vertices[:, 3:6].astype(np.float64))
    slots = _joint_slots(joint_names, names)
    nodes = np.repeat(np.eye(4)[None], len(joint_names), axis=0)
    for k in range(len(names)):
        for slot, at in ((slots[k, 0], caps[k, 0:3]), (slots[k, 1], caps[k, 3:6])):
            nodes[slot, :3, :3] = rotation[k]
            nodes[slot, :3, 3] = at
    joints = np.zeros((len(part), 4), dtype=np.uint16)
    joints[:, 0], joints[:, 1] = slots[part, 0], slots[part, 1]
    weights = np.zeros((len(part), 4), dtype=np.float32)
    weights[:, 0] = mesh.vertices[:, 11]
    weights[:, 1] = 1.0 - weights[:, 0]
    model = Model(positions=positions.astype(np.float32), normals=normals.astype(np.float32),
                  colours=mesh.vertices[:, 6:9].astype(np.float32), joints=joints,
                  weights=weights, triangles=np.asarray(mesh.triangles, dtype=np.uint32),
                  joint_names=tuple(joint_names),
                  inverse_binds=_rigid_inverse(nodes).astype(np.float32),
                  kit=None if kit is None else np.asarray(kit, dtype=np.int8))
    return model, nodes
