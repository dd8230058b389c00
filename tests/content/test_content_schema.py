"""The schema is declared once: the committed JSON schemas and the modding guide's tables are
exactly what the declarations produce, the keeper numbers are the physics contract's, and the
JSON schema accepts the shipped files and refuses what the game refuses.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from game.content import DATA_DIR, load_content
from game.content.__main__ import main as content_main
from game.content.__main__ import schema_text
from game.content.safe_yaml import read_document
from game.content.schema import CHARACTER_FIELDS, reference_markdown

DOCS = Path(__file__).resolve().parents[2] / "docs"


@pytest.mark.parametrize("kind", ["character", "powerup"])
def test_the_committed_schema_is_the_generated_one(kind):
    committed = (DOCS / f"{kind}.schema.json").read_text()
    assert committed == schema_text(kind), (
        f"regenerate: python -m game.content schema --kind {kind} --output docs/{kind}.schema.json")


def test_the_schema_command_prints_it(capsys):
    assert content_main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out) == json.loads(schema_text("character"))


def test_the_modding_guide_carries_the_generated_tables():
    guide = (DOCS / "MODDING.md").read_text()
    between = guide.split("<!-- reference:begin -->\n", 1)[1].split("<!-- reference:end -->")[0]
    assert between == reference_markdown()


def test_keeper_numbers_are_the_physics_contract():
    """docs/ARCHITECTURE.md: KeeperSpec(height, reach, speed, dive, reaction) and their ranges."""
    top = {f.name: f for f in CHARACTER_FIELDS}
    numbers = top["body"].fields + top["stats"].fields
    ranges = {f.name: (f.minimum, f.maximum, f.unit) for f in numbers}
    assert ranges == {"height": (1.60, 2.10, "m"), "reach": (0.55, 1.10, "m"),
                      "speed": (1.0, 8.0, "m/s"), "dive": (2.0, 9.0, "m/s"),
                      "reaction": (0.05, 0.6, "s")}
    titan = load_content().characters["titan"]
    assert titan.keeper_numbers() == {"height": 2.04, "reach": 0.95, "speed": 3.6, "dive": 4.6,
                                      "reaction": 0.26}


# A small JSON-schema reader for the keywords our export uses, so the test needs no new package.
def schema_errors(schema: dict, value, where: str = "") -> list[str]:
    errors = []
    kind = schema.get("type")
    types = {"object": dict, "array": list, "string": str, "number": (int, float),
             "integer": int}
    if kind and (not isinstance(value, types[kind]) or isinstance(value, bool)):
        return [f"{where}: not {kind}"]
    if "const" in schema and value != schema["const"]:
        errors.append(f"{where}: not {schema['const']}")
    if "minimum" in schema and not schema["minimum"] <= value <= schema["maximum"]:
        errors.append(f"{where}: out of range")
    if "pattern" in schema and not re.search(schema["pattern"], value):
        errors.append(f"{where}: pattern")
    if "maxLength" in schema and not schema["minLength"] <= len(value) <= schema["maxLength"]:
        errors.append(f"{where}: length")
    if kind == "array":
        if not schema["minItems"] <= len(value) <= schema["maxItems"]:
            errors.append(f"{where}: items")
        for i, item in enumerate(value):
            errors += schema_errors(schema["items"], item, f"{where}[{i}]")
    if "oneOf" in schema:
        matches = [s for s in schema["oneOf"] if not schema_errors(s, value, where)]
        if len(matches) != 1:
            errors.append(f"{where}: matches {len(matches)} of oneOf")
    if kind == "object":
        for key, item in value.items():
            if key not in schema["properties"]:
                errors.append(f"{where}.{key}: unknown")
            else:
                errors += schema_errors(schema["properties"][key], item, f"{where}.{key}")
        errors += [f"{where}.{key}: missing" for key in schema["required"] if key not in value]
        if "anyOf" in schema and not any(
                all(k in value for k in option["required"]) for option in schema["anyOf"]):
            errors.append(f"{where}: anyOf")
    return errors


@pytest.mark.parametrize("kind, folder", [("character", "characters"), ("powerup", "powerups")])
def test_the_json_schema_accepts_every_shipped_file(kind, folder):
    schema = json.loads(schema_text(kind))
    files = sorted((DATA_DIR / folder).glob("*.yaml"))
    assert len(files) >= 3
    for path in files:
        assert schema_errors(schema, read_document(path).data) == [], path


@pytest.mark.parametrize("change, error", [
    (("stats", "speed", 30.0), ".stats.speed: out of range"),
    (("body", "raech", 0.9), ".body.raech: unknown"),
    (("colours", "shirt", "red"), ".colours.shirt: pattern"),
    (("video", None, "/abs/x.mp4"), ".video: pattern"),
])
def test_the_json_schema_refuses_what_the_game_refuses(change, error):
    schema = json.loads(schema_text("character"))
    data = read_document(DATA_DIR / "characters" / "titan.yaml").data
    section, key, value = change
    if key is None:
        data[section] = value
    else:
        data[section][key] = value
    assert schema_errors(schema, data) == [error]


def test_the_json_schema_knows_each_effect_type():
    schema = json.loads(schema_text("character"))
    effects = schema["properties"]["power"]["properties"]["effects"]["items"]["oneOf"]
    grow = next(e for e in effects if e["properties"]["type"]["const"] == "grow")
    assert grow["properties"]["scale"]["minimum"] == 0.6
    assert grow["properties"]["scale"]["maximum"] == 1.5
    bad = {"type": "grow", "scale": 1.2, "duration": 2.0, "colour": 1}
    assert schema_errors({"oneOf": effects}, bad) == [": matches 0 of oneOf"]
