#!/usr/bin/env python3
"""Write the bad-model corpus beside this file (tests/content/test_models.py reads it).

Run from the repository root: `python tests/content/models/make_corpus.py`. Each file is a
few hundred bytes, crafted to be wrong in exactly one way:

- missing_joints.glb: a skinned triangle whose skeleton lacks leg_l and leg_l_tip;
- too_many_vertices.glb: a whole skeleton whose POSITION accessor claims 5000 vertices;
- not_gltf.glb: text, not a glTF binary;
- truncated.glb: a good model cut off after 300 bytes;
- past_the_end.glb: a whole skeleton whose POSITION data runs past the binary chunk;
- flat_torso.glb: torso and torso_tip at the same place (no scale to read).

A good one (good.glb, the same triangle on the whole skeleton) shows the others fail for their
one fault only.
"""

from __future__ import annotations

import json
import struct
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))

from game.content.models import Model, skeleton_joints, write_glb  # noqa: E402


def triangle(joint_names: tuple[str, ...], torso_length: float = 0.45) -> bytes:
    """One triangle on the torso, every joint of `joint_names` a node up the body's middle."""
    n = len(joint_names)
    nodes = np.repeat(np.eye(4)[None], n, axis=0)
    for i, name in enumerate(joint_names):
        nodes[i, 1, 3] = 1.0 + (torso_length if name == "torso_tip" else 0.02 * i)
    torso = joint_names.index("torso") if "torso" in joint_names else 0
    model = Model(
        positions=np.array([[-0.1, 1.1, 0.1], [0.1, 1.1, 0.1], [0.0, 1.3, 0.1]], np.float32),
        normals=np.tile(np.array([0.0, 0.0, 1.0], np.float32), (3, 1)),
        colours=np.tile(np.array([0.8, 0.2, 0.2], np.float32), (3, 1)),
        joints=np.tile(np.array([torso, torso, 0, 0], np.uint16), (3, 1)),
        weights=np.tile(np.array([1.0, 0.0, 0.0, 0.0], np.float32), (3, 1)),
        triangles=np.array([[0, 1, 2]], np.uint32), joint_names=joint_names,
        inverse_binds=np.linalg.inv(nodes).astype(np.float32))
    return write_glb(model, nodes, "Shootout bad-model corpus")


def edited(data: bytes, change) -> bytes:
    """`data` with its JSON chunk passed through `change` (the binary chunk kept)."""
    size = struct.unpack("<I", data[12:16])[0]
    gltf = json.loads(data[20:20 + size])
    change(gltf)
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    rest = data[20 + size:]
    body = struct.pack("<I", len(text)) + b"JSON" + text + rest
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def corpus() -> dict[str, bytes]:
    whole = skeleton_joints()
    good = triangle(whole)

    def many(gltf):
        gltf["accessors"][0]["count"] = 5000

    def past(gltf):
        gltf["accessors"][0]["byteOffset"] = 4096

    return {
        "good.glb": good,
        "missing_joints.glb": triangle(tuple(j for j in whole if not j.startswith("leg_l"))),
        "too_many_vertices.glb": edited(good, many),
        "not_gltf.glb": b"This is a text file with a .glb name, not a model.\n",
        "truncated.glb": good[:300],
        "past_the_end.glb": edited(good, past),
        "flat_torso.glb": triangle(whole, torso_length=0.0),
    }


def main() -> int:
    for name, data in corpus().items():
        (HERE / name).write_bytes(data)
        print(f"make_corpus: wrote {HERE / name} ({len(data)} bytes)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
