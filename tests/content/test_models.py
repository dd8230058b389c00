"""Character models (game.content.models, game.render.skinned_model): the shipped .glb files,
a round trip through the file format, and the bad-model corpus (tests/content/models/)."""

from __future__ import annotations

import shutil
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from content_helpers import edit, make_content_folder

from game.content import load_content
from game.content.__main__ import main as content_main
from game.content.fields import shown_path
from game.content.loader import DATA_DIR
from game.content.models import (
    KIT_SLOTS,
    SKELETON_PARTS,
    ModelError,
    parse_glb,
    read_model,
    skeleton_joints,
    write_glb,
)
from game.physics import KeeperSpec
from game.physics.keeper import PART_NAMES, KeeperBody
from game.render.skinned_model import mesh_from_model, model_of_mesh, painted_model_mesh
from game.render.skinning import KEEPER_FORWARD, body_mesh, figure, kit_slots, part_sizes
from game.states.pitch import body_look

ROOT = Path(__file__).resolve().parents[2]
CORPUS = Path(__file__).resolve().parent / "models"
sys.path.insert(0, str(ROOT / "tools"))
import make_characters  # noqa: E402


def test_the_model_skeleton_is_the_physics_keepers():
    assert SKELETON_PARTS == PART_NAMES
    assert skeleton_joints()[:4] == ("head", "head_tip", "torso", "torso_tip")


def test_a_generated_mesh_comes_back_from_a_glb_as_it_went_in():
    caps = KeeperBody(KeeperSpec(height=1.95, reach=0.9)).capsules.copy()
    sizes = part_sizes(caps, PART_NAMES)
    mesh = body_mesh(body_look(load_content().characters["gale"], (1, 0, 0), (0, 1, 0)),
                     PART_NAMES, sizes)
    model, nodes = model_of_mesh(mesh, caps, PART_NAMES, skeleton_joints(),
                                 [s[0] for s in sizes])
    loaded = parse_glb(write_glb(model, nodes, "test"))
    assert loaded.joint_names == skeleton_joints()
    assert np.array_equal(loaded.inverse_binds, model.inverse_binds)
    assert np.array_equal(loaded.joints, model.joints)
    assert np.array_equal(loaded.weights, model.weights)
    assert np.array_equal(loaded.positions, model.positions)
    back, lengths = mesh_from_model(loaded, PART_NAMES, sizes)
    assert np.array_equal(back.triangles, mesh.triangles)
    v, w = back.vertices, mesh.vertices
    assert np.array_equal(v[:, 9:11], w[:, 9:11])  # joints
    assert np.allclose(v[:, 11], w[:, 11], atol=1e-6)  # weights
    assert np.allclose(v[:, 0:3], w[:, 0:3], atol=2e-5)  # positions, torso radii
    assert np.allclose(v[:, 3:9], w[:, 3:9], atol=1e-5)  # normals, colours
    assert np.allclose(lengths, [s[0] for s in sizes], atol=1e-5)


def test_the_shipped_models_rebuild_byte_for_byte(tmp_path):
    written = make_characters.build(tmp_path)
    shipped = sorted((DATA_DIR / "models").glob("*.glb"))
    assert [p.name for p in written] == [p.name for p in shipped]
    assert [p.name for p in written] == [f"{i}.glb" for i in sorted(load_content().characters)]
    for new, old in zip(written, shipped, strict=True):
        assert new.read_bytes() == old.read_bytes(), old.name


def test_every_shipped_keeper_is_drawn_from_his_glb():
    content = load_content()
    assert not content.problems
    for ident, character in content.characters.items():
        assert character.model == DATA_DIR / "models" / f"{ident}.glb"
        look = body_look(character, (1, 0, 0), (0, 1, 0))
        assert look.model is character.body_model is not None
        caps = KeeperBody(KeeperSpec(**character.keeper_numbers())).capsules.copy()
        drawn = figure(caps, PART_NAMES, look, KEEPER_FORWARD).mesh
        sizes = part_sizes(caps, PART_NAMES)
        loaded, _ = mesh_from_model(look.model, PART_NAMES, sizes)
        assert drawn is painted_model_mesh(look, PART_NAMES, sizes)[0]
        assert np.array_equal(drawn.vertices[:, :6], loaded.vertices[:, :6])
        assert np.array_equal(drawn.triangles, loaded.triangles)


def test_a_glb_carries_each_vertexs_kit_part_and_reads_it_back():
    content = load_content()
    gale = content.characters["gale"]
    look = body_look(gale, (1, 0, 0), (0, 1, 0))
    assert look.model.kit is not None
    caps = KeeperBody(KeeperSpec(**gale.keeper_numbers())).pose({})
    sizes = part_sizes(caps, PART_NAMES)
    generated = kit_slots(replace(look, model=None), PART_NAMES, sizes)
    assert np.array_equal(look.model.kit, generated)  # what make_characters wrote
    counts = np.bincount(generated + 1, minlength=len(KIT_SLOTS) + 1)
    assert counts[0] > 0 and np.all(counts[1:5] > 20)  # boots; shirt, shorts, socks, gloves
    # the slots name what the generated body painted there
    mesh = body_mesh(replace(look, model=None), PART_NAMES, sizes)
    for i, slot in enumerate(KIT_SLOTS[:4]):
        assert np.allclose(mesh.vertices[generated == i, 6:9], getattr(look, slot))


def test_a_modder_recolours_a_shipped_glb_from_his_yaml_without_rebuilding_it(tmp_path):
    """The shorts (and gloves) in a character's YAML reach the .glb body at load time."""
    folder = make_content_folder(tmp_path / "mod", characters=("titan",), powerups=())
    yaml_file = folder / "characters" / "titan.yaml"
    old = load_content(base_dir=folder).characters["titan"].colours
    text = yaml_file.read_text()
    assert text.count('shorts: "#1c1c1c"') == 1
    yaml_file.write_text(text.replace('shorts: "#1c1c1c"', 'shorts: "#ff00cc"'))
    titan = load_content(base_dir=folder).characters["titan"]
    assert titan.body_model is not None and titan.colours["shorts"] != old["shorts"]
    look = body_look(titan, (1, 0, 0), (0, 1, 0))
    caps = KeeperBody(KeeperSpec(**titan.keeper_numbers())).capsules.copy()
    drawn = figure(caps, PART_NAMES, look, KEEPER_FORWARD).mesh
    kit = titan.body_model.kit
    shorts = kit == KIT_SLOTS.index("shorts")
    assert np.allclose(drawn.vertices[shorts, 6:9], titan.colours["shorts"], atol=1e-6)
    assert np.allclose(drawn.vertices[kit == 0, 6:9], titan.colours["shirt"], atol=1e-6)
    boots = kit < 0  # no kit part: the file's own colour
    assert np.array_equal(drawn.vertices[boots, 6:9], titan.body_model.colours[boots])


def test_a_model_without_kit_parts_keeps_its_colours_and_material_names_give_them():
    import pygltflib

    model = load_content().characters["titan"].body_model
    data = write_glb(replace(model, kit=None), np.linalg.inv(
        model.inverse_binds.astype(np.float64)), "test")
    plain = parse_glb(data)
    assert plain.kit is None
    gltf = pygltflib.GLTF2.load_from_bytes(data)
    gltf.materials = [pygltflib.Material(name="Shorts")]
    gltf.meshes[0].primitives[0].material = 0
    named = parse_glb(b"".join(gltf.save_to_bytes()))
    assert named.kit is not None and np.all(named.kit == KIT_SLOTS.index("shorts"))


def test_a_kit_value_that_names_no_part_is_refused():
    model = load_content().characters["titan"].body_model
    kit = np.array(model.kit).copy()
    kit[3] = 9
    data = write_glb(replace(model, kit=kit), np.linalg.inv(
        model.inverse_binds.astype(np.float64)), "test")
    with pytest.raises(ModelError, match="_KIT value 9 names no kit part"):
        parse_glb(data)


# -- the bad-model corpus --------------------------------------------------------------------

def mod_with_model(tmp_path: Path, model: str, source: str | None) -> tuple[Path, int]:
    """A content folder whose titan names `model` (a copy of corpus file `source` put there);
    the folder and the line of `model:` in titan.yaml."""
    folder = make_content_folder(tmp_path / "mod", characters=("titan",), powerups=())
    if source is not None:
        shutil.copy(CORPUS / source, folder / model)
    line = edit(folder / "characters" / "titan.yaml", "model: models/titan.glb",
                f"model: {model}")
    return folder, line


def check_output(folder: Path, capsys) -> tuple[int, list[str]]:
    code = content_main(["check", str(folder)])
    return code, capsys.readouterr().out.splitlines()


def assert_bad_model(tmp_path, capsys, model, source, message):
    """`check` prints `file:line: model: message` and exits 1; the game still loads the
    keeper, warns once, and draws the generated body."""
    folder, line = mod_with_model(tmp_path, model, source)
    code, lines = check_output(folder, capsys)
    yaml_file = folder / "characters" / "titan.yaml"
    assert code == 1
    assert len(lines) == 1
    assert lines[0].startswith(f"{shown_path(yaml_file)}:{line}: model: "), lines[0]
    assert message in lines[0]
    content = load_content(base_dir=folder)
    titan = content.characters["titan"]
    assert titan.body_model is None
    assert len(content.warnings) == 1 and "model: " in content.warnings[0]
    look = body_look(titan, (1, 0, 0), (0, 1, 0))
    caps = KeeperBody(KeeperSpec(**titan.keeper_numbers())).capsules.copy()
    drawn = figure(caps, PART_NAMES, look, KEEPER_FORWARD).mesh
    assert drawn is body_mesh(look, PART_NAMES, part_sizes(caps, PART_NAMES))


def test_a_good_corpus_model_checks_clean(tmp_path, capsys):
    folder, _ = mod_with_model(tmp_path, "models/good.glb", "good.glb")
    assert check_output(folder, capsys) == (0, ["ok: 1 file(s) checked"])
    assert load_content(base_dir=folder).characters["titan"].body_model is not None


def test_a_model_missing_joints(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/bad.glb", "missing_joints.glb",
                     "missing joints leg_l, leg_l_tip (the skeleton's joint names are in "
                     "docs/MODDING.md)")


def test_a_model_with_too_many_vertices(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/bad.glb", "too_many_vertices.glb",
                     "at least 5000 vertices; a model may have at most 4000")


def test_a_model_that_is_not_gltf(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/bad.glb", "not_gltf.glb",
                     "not a glTF binary file (.glb): it does not start with 'glTF'")


def test_a_truncated_model(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/bad.glb", "truncated.glb",
                     "the file is 300 bytes but its header says")


def test_a_model_whose_data_runs_past_the_file(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/bad.glb", "past_the_end.glb",
                     "POSITION runs past the end of its data")


def test_a_model_whose_torso_has_no_length(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/bad.glb", "flat_torso.glb",
                     "the joints torso and torso_tip are less than 0.05 m apart")


def test_a_model_outside_the_content_folder(tmp_path, capsys):
    shutil.copy(CORPUS / "good.glb", tmp_path / "outside.glb")
    assert_bad_model(tmp_path, capsys, "../outside.glb", None,
                     "'../outside.glb' points outside its content folder")


def test_a_model_linked_from_outside_the_content_folder(tmp_path, capsys):
    shutil.copy(CORPUS / "good.glb", tmp_path / "outside.glb")
    folder = make_content_folder(tmp_path / "mod", characters=("titan",), powerups=())
    (folder / "models" / "linked.glb").symlink_to(tmp_path / "outside.glb")
    assert_bad_model(tmp_path, capsys, "models/linked.glb", None,
                     "'models/linked.glb' points outside its content folder")


def test_a_missing_model(tmp_path, capsys):
    assert_bad_model(tmp_path, capsys, "models/nobody.glb", None,
                     "'models/nobody.glb' does not exist")


@pytest.mark.parametrize("name", ["missing_joints.glb", "not_gltf.glb", "truncated.glb",
                                  "too_many_vertices.glb", "past_the_end.glb", "flat_torso.glb"])
def test_the_corpus_files_are_what_their_script_writes(name):
    sys.path.insert(0, str(CORPUS))
    import make_corpus

    assert (CORPUS / name).read_bytes() == make_corpus.corpus()[name]
    with pytest.raises(Exception) as caught:
        read_model(CORPUS / name)
    assert type(caught.value).__name__ == "ModelError"


def test_a_joint_nodes_rotation_is_its_bind_matrixs():
    """write_glb writes each joint node as translation and rotation: the quaternion read back
    is the bind frame's rotation."""
    import pygltflib

    gltf = pygltflib.GLTF2.load_from_bytes((DATA_DIR / "models" / "gale.glb").read_bytes())
    model = read_model(DATA_DIR / "models" / "gale.glb")
    binds = np.linalg.inv(model.inverse_binds.astype(np.float64))
    for node, bind in zip(gltf.nodes, binds, strict=False):
        x, y, z, w = node.rotation
        r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        assert np.allclose(r, bind[:3, :3], atol=1e-5), node.name
        assert np.allclose(node.translation, bind[:3, 3], atol=1e-5), node.name
    assert [n.name for n in gltf.nodes[:-1]] == list(skeleton_joints())


@pytest.mark.parametrize("diagonal", [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)])
def test_half_turns_make_unit_quaternions_of_their_axis(diagonal):
    from game.content.models import _quaternion

    q = np.array(_quaternion(np.diag(np.array(diagonal, dtype=float))))
    axis = [i for i, d in enumerate(diagonal) if d == 1]
    expected = np.zeros(4)
    expected[axis[0] if len(axis) == 1 else 3] = 1.0  # a half turn about the kept axis
    assert np.allclose(np.abs(q), expected)
