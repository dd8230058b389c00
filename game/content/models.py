"""Character models: skinned glTF 2.0 binaries (.glb), read with json, written with pygltflib.

A character's `model: models/NAME.glb` (docs/MODDING.md, "Models") is one skinned mesh on the
keeper's skeleton: two joints a body part, the part's name at its first end and `NAME_tip` at
its second (SKELETON_PARTS, the physics keeper's capsules, in that order). `read_model` reads
one through safe_read's bounded reader, checks it against the skeleton and the limits below and
returns the arrays the renderer skins (game.render.skinned_model turns them into its mesh);
anything wrong is a `ModelError` whose message `python -m game.content check` prints as
`file:line: model: message`, while the game draws the generated body instead. `write_glb` is
the one writer (tools/make_characters.py): the same arrays give the same bytes.

Reading parses the file's JSON chunk with the json module (`_GltfJson`: the members read by
name, as pygltflib's classes are); pygltflib, whose decoder took ~20 ms a body at every start,
is imported only to write (issue 19: the title's content). Units and axes are glTF's and the
game's: metres, +y up, the body facing +z, his left at +x. May import numpy, pygltflib and the
standard library (and game.safe_read).
"""

from __future__ import annotations

import json
import os
import struct
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from game.safe_read import FileRefused, read_bytes

# the keeper's parts (game.physics.keeper.PART_NAMES, checked equal by tests/content/test_models)
SKELETON_PARTS = ("head", "torso", "arm_l", "arm_r", "hand_l", "hand_r", "leg_l", "leg_r")
TIP = "_tip"
MAX_BYTES = 1 << 21  # 2 MiB: a low-poly body is ~60 KB
MAX_VERTICES = 4000  # the generated bodies have ~600; every body of a frame is one draw
MAX_TRIANGLES = 8000
MIN_TORSO = 0.05  # m from the torso joint to its tip: what the model's scale is read from
GLB_MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A  # "JSON", little-endian
CHUNK_BIN = 0x004E4942  # "BIN\0"
DEFAULT_COLOUR = (0.7, 0.7, 0.7)  # a primitive with no COLOR_0 and no material colour

_COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32,
               5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def skeleton_joints() -> tuple[str, ...]:
    """Every joint name a model must have, part by part: NAME, NAME_tip."""
    return tuple(name for part in SKELETON_PARTS for name in (part, part + TIP))


class ModelError(Exception):
    """A model file the game does not draw; the message says why (no file name)."""


@dataclass(frozen=True, eq=False)  # compared and hashed by identity: it keys mesh caches
class Model:
    """A skinned mesh in its bind pose, in skeleton order.

    positions, normals, colours: (V, 3) float32, metres and 0..1; joints: (V, 4) indices into
    `joint_names` (skeleton_joints() order: pairs of NAME, NAME_tip); weights: (V, 4) float32;
    triangles: (T, 3) uint32; inverse_binds: (J, 4, 4) float32, one a joint of `joint_names`
    (row-major here; glTF stores them column-major).
    """

    positions: np.ndarray
    normals: np.ndarray
    colours: np.ndarray
    joints: np.ndarray
    weights: np.ndarray
    triangles: np.ndarray
    joint_names: tuple[str, ...]
    inverse_binds: np.ndarray

    def bind_positions(self) -> np.ndarray:
        """(J, 3) where each joint sits in the bind pose (the inverse bind's inverse)."""
        return np.linalg.inv(self.inverse_binds.astype(np.float64))[:, :3, 3]


def read_model(path: str | os.PathLike, folder: str | os.PathLike | None = None) -> Model:
    """The model in `path` (inside content `folder`), checked; ModelError says what is wrong."""
    try:
        data = read_bytes(path, MAX_BYTES, folder, what="the model file")
    except FileRefused as exc:
        raise ModelError(exc.message) from None
    return parse_glb(data)


@lru_cache(maxsize=32)
def parse_glb(data: bytes) -> Model:
    """A .glb file's bytes as a checked Model (ModelError otherwise). Kept by its bytes: the
    content is read again on F5 and by every test that loads it; a Model is never written to,
    so one may be shared."""
    if len(data) < 12 or data[:4] != GLB_MAGIC:
        raise ModelError("not a glTF binary file (.glb): it does not start with 'glTF'")
    version, length = struct.unpack("<II", data[4:12])
    if version != 2:
        raise ModelError(f"glTF version {version}; the game reads glTF 2.0 binaries")
    if length != len(data):
        raise ModelError(f"the file is {len(data)} bytes but its header says {length}: "
                         "cut short or padded")
    try:
        text, blob = _chunks(data)
        tree = json.loads(text) if text is not None else None
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise ModelError(f"not a readable glTF binary ({type(exc).__name__})") from None
    if not isinstance(tree, dict) or not isinstance(tree.get("nodes"), list):
        raise ModelError("not a readable glTF binary (no JSON chunk)")
    try:
        return _checked(_GltfJson(tree), blob)
    except (AttributeError, TypeError, ValueError, KeyError, IndexError) as exc:
        # a member of the wrong kind (a number where an object belongs, ...)
        raise ModelError(f"not a readable glTF binary ({type(exc).__name__})") from None


def _chunks(data: bytes) -> tuple[bytes | None, bytes]:
    """The first JSON chunk and the first BIN chunk of a .glb (the header checked already)."""
    text, blob = None, b""
    at = 12
    while at + 8 <= len(data):
        size, kind = struct.unpack_from("<II", data, at)
        body = data[at + 8:at + 8 + size]
        if len(body) != size:
            raise ValueError("a chunk runs past the end of the file")
        if kind == CHUNK_JSON and text is None:
            text = body
        elif kind == CHUNK_BIN and not blob:
            blob = body
        at += 8 + size
    return text, blob


class _GltfJson:
    """A glTF JSON object whose members are read by name (`node.mesh`), as pygltflib's classes
    are read: a member the file leaves out is None, objects inside are wrapped alike."""

    __slots__ = ("_members",)

    def __init__(self, members: dict) -> None:
        self._members = members

    def __getattr__(self, name: str):
        if name.startswith("__"):
            raise AttributeError(name)
        return _wrapped(self._members.get(name))


def _wrapped(value):
    if isinstance(value, dict):
        return _GltfJson(value)
    if isinstance(value, list):
        return [_wrapped(v) for v in value]
    return value


def _checked(gltf: _GltfJson, blob: bytes) -> Model:
    skinned = [n for n in gltf.nodes if n.mesh is not None and n.skin is not None]
    if not skinned:
        raise ModelError("no skinned mesh: the model needs a node with a mesh and a skin "
                         "(docs/MODDING.md, \"Models\")")
    node = skinned[0]
    skin = _item(gltf.skins, node.skin, "skin")
    names = []
    for j in skin.joints or []:
        joint = _item(gltf.nodes, j, "joint node")
        names.append(joint.name or "")
    wanted = skeleton_joints()
    missing = [name for name in wanted if name not in names]
    if missing:
        shown = ", ".join(missing[:6]) + (f" and {len(missing) - 6} more" if len(missing) > 6
                                           else "")
        raise ModelError(f"missing joints {shown} (the skeleton's joint names are in "
                         "docs/MODDING.md)")
    if skin.inverseBindMatrices is None:
        raise ModelError("the skin has no inverseBindMatrices")
    binds = _accessor(gltf, blob, skin.inverseBindMatrices, "MAT4", "inverseBindMatrices")
    if len(binds) != len(names):
        raise ModelError(f"{len(binds)} inverse bind matrices for {len(names)} joints")
    binds = binds.reshape(-1, 4, 4).transpose(0, 2, 1)  # glTF's matrices are column-major
    if not np.all(np.isfinite(binds)) or np.any(np.abs(np.linalg.det(
            binds.astype(np.float64))) < 1e-12):
        raise ModelError("an inverse bind matrix is not invertible or not finite")
    order = [names.index(name) for name in wanted]  # file joint -> skeleton joint
    at = np.linalg.inv(binds[order].astype(np.float64))[:, :3, 3]
    torso = wanted.index("torso")
    if np.linalg.norm(at[torso + 1] - at[torso]) < MIN_TORSO:
        raise ModelError(f"the joints torso and torso{TIP} are less than {MIN_TORSO} m apart: "
                         "the torso sets the body's scale")
    remap = np.full(len(names), -1, dtype=np.int64)
    remap[order] = np.arange(len(order))

    mesh = _item(gltf.meshes, node.mesh, "mesh")
    parts = []
    count = triangles = 0
    for primitive in mesh.primitives or []:
        if primitive.mode not in (None, 4):
            raise ModelError(f"a primitive of mode {primitive.mode}; only triangles (4) are "
                             "drawn")
        attributes = primitive.attributes
        for need in ("POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"):
            if getattr(attributes, need, None) is None:
                raise ModelError(f"a primitive has no {need}")
        vertices = _item(gltf.accessors, attributes.POSITION, "accessor").count or 0
        count += vertices
        if count > MAX_VERTICES:  # before a byte of them is decoded
            raise ModelError(f"at least {count} vertices; a model may have at most "
                             f"{MAX_VERTICES}")
        if primitive.indices is None:
            raise ModelError("a primitive has no indices")
        parts.append((primitive, vertices))
        triangles += (_item(gltf.accessors, primitive.indices, "accessor").count or 0) // 3
        if triangles > MAX_TRIANGLES:
            raise ModelError(f"at least {triangles} triangles; a model may have at most "
                             f"{MAX_TRIANGLES}")
    if not parts:
        raise ModelError("the skinned mesh has no primitives")
    arrays: dict[str, list[np.ndarray]] = {k: [] for k in ("p", "n", "c", "j", "w", "t")}
    base = 0
    for primitive, vertices in parts:
        a = primitive.attributes
        p = _accessor(gltf, blob, a.POSITION, "VEC3", "POSITION")
        n = _accessor(gltf, blob, a.NORMAL, "VEC3", "NORMAL", vertices)
        j = _accessor(gltf, blob, a.JOINTS_0, "VEC4", "JOINTS_0", vertices).astype(np.int64)
        w = _accessor(gltf, blob, a.WEIGHTS_0, "VEC4", "WEIGHTS_0", vertices)
        t = _accessor(gltf, blob, primitive.indices, "SCALAR", "indices").astype(np.int64)
        if len(t) % 3:
            raise ModelError(f"{len(t)} indices: not whole triangles")
        if len(t) and (t.min() < 0 or t.max() >= vertices):
            raise ModelError("an index names a vertex the primitive does not have")
        if j.size and (j.min() < 0 or j.max() >= len(names)):
            raise ModelError("JOINTS_0 names a joint the skin does not have")
        c = _colour(gltf, blob, primitive, vertices)
        arrays["p"].append(p)
        arrays["n"].append(n)
        arrays["c"].append(c)
        arrays["j"].append(j)
        arrays["w"].append(w)
        arrays["t"].append(t.reshape(-1, 3) + base)
        base += vertices
    positions = np.concatenate(arrays["p"]).astype(np.float32)
    if not np.all(np.isfinite(positions)):
        raise ModelError("a vertex position is not finite")
    joints = np.concatenate(arrays["j"])
    weights = np.concatenate(arrays["w"]).astype(np.float32)
    mapped = remap[joints]
    weights = np.where(mapped >= 0, weights, 0.0).astype(np.float32)
    if np.any(weights.sum(axis=1) <= 1e-6):
        first = int(np.argmax(weights.sum(axis=1) <= 1e-6))
        raise ModelError(f"vertex {first} has no weight on a skeleton joint")
    out = Model(positions=positions, normals=np.concatenate(arrays["n"]).astype(np.float32),
                colours=np.concatenate(arrays["c"]).astype(np.float32),
                joints=np.maximum(mapped, 0).astype(np.uint16), weights=weights,
                triangles=np.concatenate(arrays["t"]).astype(np.uint32), joint_names=wanted,
                inverse_binds=binds[order].astype(np.float32))
    for array in (out.positions, out.normals, out.colours, out.joints, out.weights,
                  out.triangles, out.inverse_binds):
        array.flags.writeable = False
    return out


def _item(items, index, what: str):
    if not isinstance(index, int) or not isinstance(items, list) or not 0 <= index < len(items):
        raise ModelError(f"a {what} index ({index}) the file does not have")
    return items[index]


def _accessor(gltf: _GltfJson, blob: bytes, index, kind: str, what: str,
              count: int | None = None) -> np.ndarray:
    """Accessor `index` as a (count, width) array, bounds checked against the binary chunk."""
    acc = _item(gltf.accessors, index, "accessor")
    if acc.type != kind or acc.componentType not in _COMPONENTS:
        raise ModelError(f"{what} is {acc.type} of component type {acc.componentType}; "
                         f"expected {kind}")
    if count is not None and acc.count != count:
        raise ModelError(f"{what} has {acc.count} values for {count} vertices")
    if acc.bufferView is None or acc.sparse is not None:
        raise ModelError(f"{what} has no buffer view (or is sparse): not supported")
    view = _item(gltf.bufferViews, acc.bufferView, "buffer view")
    if view.buffer != 0:
        raise ModelError(f"{what} reads a buffer other than the file's binary chunk")
    dtype = np.dtype(_COMPONENTS[acc.componentType]).newbyteorder("<")
    width = _WIDTH[kind]
    item = dtype.itemsize * width
    stride = view.byteStride or item
    n = int(acc.count or 0)
    start = int(view.byteOffset or 0) + int(acc.byteOffset or 0)
    end = start + (stride * (n - 1) + item if n else 0)
    if start < 0 or stride < item or end > int(view.byteOffset or 0) + int(view.byteLength or 0) \
            or end > len(blob):
        raise ModelError(f"{what} runs past the end of its data")
    if not n:
        return np.zeros((0, width), dtype=dtype)
    raw = np.frombuffer(blob, dtype=np.uint8, count=end - start, offset=start)
    rows = np.lib.stride_tricks.as_strided(raw, shape=(n, item), strides=(stride, 1))
    out = np.ascontiguousarray(rows).view(dtype).reshape(n, width)
    if acc.normalized and dtype.kind == "u":
        return out.astype(np.float32) / float(np.iinfo(dtype).max)
    return out


def _colour(gltf: _GltfJson, blob: bytes, primitive, vertices: int) -> np.ndarray:
    """Per-vertex colours: COLOR_0, else the material's base colour, else DEFAULT_COLOUR."""
    index = getattr(primitive.attributes, "COLOR_0", None)
    if index is not None:
        kind = _item(gltf.accessors, index, "accessor").type
        c = _accessor(gltf, blob, index, kind if kind in ("VEC3", "VEC4") else "VEC3",
                      "COLOR_0", vertices).astype(np.float32)
        return np.clip(c[:, :3], 0.0, 1.0)
    colour = DEFAULT_COLOUR
    if primitive.material is not None:
        material = _item(gltf.materials, primitive.material, "material")
        factor = getattr(material.pbrMetallicRoughness, "baseColorFactor", None)
        if isinstance(factor, list) and len(factor) >= 3:
            colour = tuple(float(v) for v in factor[:3])
    return np.tile(np.clip(np.asarray(colour, dtype=np.float32), 0.0, 1.0), (vertices, 1))


# -- writing ---------------------------------------------------------------------------------

def _quaternion(r: np.ndarray) -> list[float]:
    """glTF's [x, y, z, w] of a rotation matrix (Shepperd's method: the largest of the four
    first, so no division by a small number)."""
    m = np.asarray(r, dtype=np.float64)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > max(m[0, 0], m[1, 1], m[2, 2]):
        w = 0.5 * np.sqrt(1.0 + trace)
        q = ((m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w),
             (m[1, 0] - m[0, 1]) / (4 * w), w)
    else:
        i = int(np.argmax([m[0, 0], m[1, 1], m[2, 2]]))
        j, k = (i + 1) % 3, (i + 2) % 3
        v = 0.5 * np.sqrt(max(1.0 + m[i, i] - m[j, j] - m[k, k], 0.0))
        out = [0.0, 0.0, 0.0]
        out[i], out[j], out[k] = v, (m[j, i] + m[i, j]) / (4 * v), (m[k, i] + m[i, k]) / (4 * v)
        q = (*out, (m[k, j] - m[j, k]) / (4 * v))
    q = np.asarray(q) / np.linalg.norm(q)
    return [float(c) for c in np.float32(q)]


def write_glb(model: Model, bind_nodes: np.ndarray, generator: str) -> bytes:
    """`model` as .glb bytes: one joint node a skeleton joint at `bind_nodes` ((J, 4, 4)
    rigid bind-pose joint matrices, row-major; written as translation and rotation), the
    skinned mesh node after them. Deterministic: arrays, names and numbers alone decide the
    bytes."""
    import pygltflib

    chunks: list[bytes] = []
    views: list[pygltflib.BufferView] = []
    accessors: list[pygltflib.Accessor] = []
    offset = 0

    def add(array: np.ndarray, kind: str, component: int, target: int | None = None,
            bounds: bool = False) -> int:
        nonlocal offset
        raw = np.ascontiguousarray(array).astype(np.dtype(_COMPONENTS[component]).newbyteorder(
            "<")).tobytes()
        views.append(pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=len(raw),
                                          target=target))
        extra = {}
        if bounds:
            flat = np.asarray(array, dtype=np.float32).reshape(len(array), -1)
            extra = {"min": [float(v) for v in flat.min(axis=0)],
                     "max": [float(v) for v in flat.max(axis=0)]}
        accessors.append(pygltflib.Accessor(bufferView=len(views) - 1, componentType=component,
                                            count=len(array), type=kind, **extra))
        pad = -len(raw) % 4
        chunks.append(raw + b"\0" * pad)
        offset += len(raw) + pad
        return len(accessors) - 1

    vertex, index = pygltflib.ARRAY_BUFFER, pygltflib.ELEMENT_ARRAY_BUFFER
    attributes = pygltflib.Attributes(
        POSITION=add(model.positions, "VEC3", 5126, vertex, bounds=True),
        NORMAL=add(model.normals, "VEC3", 5126, vertex),
        COLOR_0=add(model.colours, "VEC3", 5126, vertex),
        JOINTS_0=add(model.joints, "VEC4", 5123, vertex),
        WEIGHTS_0=add(model.weights, "VEC4", 5126, vertex))
    indices = add(model.triangles.reshape(-1, 1), "SCALAR", 5125, index)
    binds = add(np.asarray(model.inverse_binds).transpose(0, 2, 1).reshape(-1, 16), "MAT4", 5126)
    joints = len(model.joint_names)
    nodes = [pygltflib.Node(name=name, translation=[float(v) for v in np.float32(m[:3, 3])],
                            rotation=_quaternion(m[:3, :3]))
             for name, m in zip(model.joint_names, bind_nodes, strict=True)]
    nodes.append(pygltflib.Node(name="body", mesh=0, skin=0))
    blob = b"".join(chunks)
    gltf = pygltflib.GLTF2(
        asset=pygltflib.Asset(version="2.0", generator=generator),
        scene=0, scenes=[pygltflib.Scene(nodes=list(range(joints + 1)))], nodes=nodes,
        meshes=[pygltflib.Mesh(name="body", primitives=[
            pygltflib.Primitive(attributes=attributes, indices=indices, mode=4)])],
        skins=[pygltflib.Skin(name="keeper", joints=list(range(joints)),
                              inverseBindMatrices=binds)],
        accessors=accessors, bufferViews=views,
        buffers=[pygltflib.Buffer(byteLength=len(blob))])
    gltf.set_binary_blob(blob)
    data = b"".join(gltf.save_to_bytes())
    json.loads(data[20:20 + struct.unpack("<I", data[12:16])[0]])  # pygltflib wrote valid JSON
    return data
