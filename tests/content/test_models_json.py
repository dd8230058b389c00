"""The .glb reader parses the JSON chunk itself (no pygltflib at start-up): it reads what
pygltflib reads, and a file whose members are of the wrong kind is a ModelError, not a crash."""

from __future__ import annotations

import json
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from game.content.loader import DATA_DIR
from game.content.models import ModelError, parse_glb

ROOT = Path(__file__).resolve().parents[2]
GALE = DATA_DIR / "models" / "gale.glb"


def glb(tree: dict, blob: bytes = b"") -> bytes:
    """A .glb of a JSON tree and a binary chunk (each padded to 4 bytes as the format says)."""
    text = json.dumps(tree).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob:
        body += struct.pack("<II", len(blob), 0x004E4942) + blob
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def split(data: bytes) -> tuple[dict, bytes]:
    size = struct.unpack_from("<I", data, 12)[0]
    tree = json.loads(data[20:20 + size])
    rest = data[20 + size:]
    return tree, rest[8:8 + struct.unpack_from("<I", rest, 0)[0]]


def test_a_shipped_model_reads_as_pygltflib_reads_it():
    import pygltflib

    model = parse_glb(GALE.read_bytes())
    gltf = pygltflib.GLTF2.load_from_bytes(GALE.read_bytes())
    blob = gltf.binary_blob()
    position = gltf.meshes[0].primitives[0].attributes.POSITION
    acc = gltf.accessors[position]
    view = gltf.bufferViews[acc.bufferView]
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    first = np.frombuffer(blob, dtype="<f4", count=3 * acc.count, offset=start).reshape(-1, 3)
    assert np.array_equal(model.positions[:acc.count], first)
    assert len(model.positions) == sum(gltf.accessors[p.attributes.POSITION].count
                                       for p in gltf.meshes[0].primitives)


def test_the_json_chunk_rebuilt_reads_the_same():
    tree, blob = split(GALE.read_bytes())
    again = parse_glb(glb(tree, blob))
    model = parse_glb(GALE.read_bytes())
    assert again is not model  # not the cached one: parsed afresh
    assert np.array_equal(again.triangles, model.triangles)
    assert np.array_equal(again.inverse_binds, model.inverse_binds)


@pytest.mark.parametrize("change", [
    lambda t: t.update(nodes=[1, 2, 3]),  # a number where a node belongs
    lambda t: t["meshes"][0].update(primitives={"POSITION": 0}),  # an object for a list
    lambda t: t["accessors"][0].update(count="many"),  # text for a count
    lambda t: t["skins"][0].update(joints=[0.5]),  # a joint index that is not whole
])
def test_members_of_the_wrong_kind_are_a_model_error(change):
    tree, blob = split(GALE.read_bytes())
    change(tree)
    with pytest.raises(ModelError, match="glTF|index|accessor|joint|POSITION|primitive"):
        parse_glb(glb(tree, blob))


def test_a_chunk_running_past_the_file_is_a_model_error():
    data = bytearray(GALE.read_bytes())
    struct.pack_into("<I", data, 12, len(data))  # the JSON chunk claims the whole file
    with pytest.raises(ModelError, match="not a readable glTF binary"):
        parse_glb(bytes(data))


def test_no_json_chunk_is_a_model_error():
    with pytest.raises(ModelError, match="no JSON chunk"):
        parse_glb(b"glTF" + struct.pack("<II", 2, 12))


def test_reading_the_content_does_not_import_pygltflib():
    code = ("import sys; from game.content import load_content; load_content(); "
            "print('pygltflib' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["False"]
