#!/usr/bin/env python3
"""Build the shipped characters' bodies from their YAML and write them as glTF: data/models/.

Run from the repository root: `python tools/make_characters.py [--output DIR]`. Each keeper in
data/characters/ is stood up as physics poses him at rest (game.physics.keeper), dressed as the
game dresses a character without a model (game.render.skinning: build, hair, headgear, kit
from the YAML) and written as models/ID.glb (game.content.models.write_glb): metres, +y up,
facing +z, one joint at each end of each body part, each vertex's kit part in `_KIT` (the game
paints shirt, shorts, socks, gloves, skin and hair from the YAML when it loads the model, so a
changed colour needs no rebuild; COLOR_0 keeps the colours it was built in). The same YAML
gives the same bytes, so tests rebuild into a temporary folder and compare. Each character's
YAML names its file (`model: models/ID.glb`); the game loads that, and the generated body stands
in when it is wrong.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

GENERATOR = "Shootout tools/make_characters.py"


def character_glb(character) -> bytes:
    """One character's generated body as .glb bytes."""
    from game.content.models import skeleton_joints, write_glb
    from game.physics import KeeperSpec
    from game.physics.keeper import PART_NAMES, KeeperBody
    from game.render.skinned_model import model_of_mesh
    from game.render.skinning import body_mesh, kit_slots, part_sizes
    from game.states.pitch import body_look

    # the bind pose: physics' bare pose, without the ready stance's clip (game.anim.keeper)
    caps = KeeperBody(KeeperSpec(**character.keeper_numbers())).pose({})
    torso = PART_NAMES.index("torso")
    for axis in (0, 2):  # stood at the origin, feet on the ground (y = 0)
        caps[:, [axis, axis + 3]] -= caps[torso, axis]
    colours = character.colours
    look = replace(body_look(character, colours["shirt"], colours["gloves"]), model=None)
    sizes = part_sizes(caps, PART_NAMES)
    mesh = body_mesh(look, PART_NAMES, sizes)
    model, nodes = model_of_mesh(mesh, caps, PART_NAMES, skeleton_joints(),
                                 [s[0] for s in sizes], kit_slots(look, PART_NAMES, sizes))
    return write_glb(model, nodes, GENERATOR)


def build(output: Path, data_dir: Path | None = None) -> list[Path]:
    """Write every character of the content folder `data_dir` (default: data/) into
    `output`; the files written."""
    from game.content import load_content
    from game.content.loader import DATA_DIR

    content = load_content(base_dir=data_dir or DATA_DIR)
    output.mkdir(parents=True, exist_ok=True)
    written = []
    for ident in sorted(content.characters):
        path = output / f"{ident}.glb"
        path.write_bytes(character_glb(content.characters[ident]))
        written.append(path)
    return written


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--output", default=str(ROOT / "data" / "models"), help="folder to write")
    args = p.parse_args(argv)
    for path in build(Path(args.output)):
        print(f"make_characters: wrote {path} ({path.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
