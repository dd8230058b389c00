"""The content schema, declared once: a character file and a power-up file, field by field.

Validation (`check_character`, `check_powerup`), the JSON schemas for editors (`json_schema`,
committed as docs/character.schema.json and docs/powerup.schema.json) and the modding guide's
field tables all read these declarations. The keeper numbers are exactly the fields, units and
ranges of `game.physics.KeeperSpec` (docs/ARCHITECTURE.md), so
`KeeperSpec(**character.keeper_numbers())` always gets values it accepts.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from game.content.effects import EFFECT_TYPES, Effect, Power
from game.content.fields import Checker, Field, object_schema
from game.content.models import Model, ModelError, read_model

# the drawn body's styles (game.render.skinning draws each; kept here, where content reads them)
HAIR_STYLES = ("short", "long", "bald", "mohawk")
HEADGEAR = ("none", "cap", "headband", "beanie")

FORMAT_VERSION = 1
Colour = tuple[float, float, float]  # r, g, b in 0..1

FORMAT = Field("format", "int", "Content format version (this game reads 1)", minimum=1,
               maximum=FORMAT_VERSION, example=1)
NAME = Field("name", "text", "Name shown in character select", max_length=24, example="Titan")
DESCRIPTION = Field("description", "text", "One line shown under the name", required=False,
                    max_length=160, example="Grows to fill the goal.")
EFFECTS = Field("effects", "list", "What happens when it is used, in order", min_items=1,
                max_items=4, variants=tuple(t.variant() for t in EFFECT_TYPES.values()))

CHARACTER_FIELDS: tuple[Field, ...] = (
    FORMAT,
    NAME,
    DESCRIPTION,
    Field("colours", "object", "Kit colours", fields=(
        Field("shirt", "colour", "Shirt colour", example="#c0392b"),
        Field("shorts", "colour", "Shorts colour", example="#1b1b1b"),
        Field("gloves", "colour", "Glove colour", example="#f1c40f"),
        Field("socks", "colour", "Sock colour (the shirt's if not given)", required=False,
              example="#c0392b"),
        Field("skin", "colour", "Skin colour", required=False, example="#dba883"),
        Field("hair", "colour", "Hair colour", required=False, example="#2a1a0f"),
    )),
    Field("look", "object", "How the drawn body looks beyond its kit (optional)",
          required=False, fields=(
              Field("hair", "choice", "Hair style", required=False, choices=HAIR_STYLES,
                    example="short"),
              Field("headgear", "choice", "What he wears on his head", required=False,
                    choices=HEADGEAR, example="none"),
              Field("bulk", "number", "How broad the drawn body is (1 hugs the collision "
                    "capsules; the ball hits the capsules, never less than you see)",
                    required=False, minimum=1.0, maximum=1.8, example=1.2),
          )),
    Field("body", "object", "Body size: sets the keeper's collision capsules", fields=(
        Field("height", "number", "Standing height", minimum=1.60, maximum=2.10, unit="m",
              example=1.90),
        Field("reach", "number", "Arm length", minimum=0.55, maximum=1.10, unit="m",
              example=0.80),
    )),
    Field("stats", "object", "How the keeper moves (physics and the CPU keeper use these)",
          fields=(
              Field("speed", "number", "Lateral speed along the line", minimum=1.0, maximum=8.0,
                    unit="m/s", example=4.5),
              Field("dive", "number", "Dive launch speed", minimum=2.0, maximum=9.0, unit="m/s",
                    example=5.5),
              Field("reaction", "number", "Delay before a dive starts", minimum=0.05,
                    maximum=0.6, unit="s", example=0.2),
          )),
    Field("power", "object", "The special power (special key in a match)", fields=(
        Field("name", "text", "Name of the power", max_length=24, example="Colossus"),
        DESCRIPTION,
        EFFECTS,
        Field("limit", "object", "How often it may be used: uses per match, cooldown, or both",
              at_least_one_of=("uses", "cooldown"), fields=(
                  Field("uses", "int", "Most uses per match", required=False, minimum=1,
                        maximum=10, example=2),
                  Field("cooldown", "number", "Seconds of play after a use before the next",
                        required=False, minimum=0.0, maximum=120.0, unit="s", example=20.0),
              )),
    )),
    Field("video", "path", "Intro video (a title card stands in if it is missing)",
          required=False, suffixes=(".mp4", ".webm", ".mkv"), example="videos/titan.mp4"),
    Field("flag", "path", "Flag texture flown by the goal", required=False, suffixes=(".png",),
          example="textures/flag_titan.png"),
    Field("model", "path", "Skinned glTF 2.0 body (.glb) on the keeper's skeleton; the "
          "generated body stands in without it or when it is wrong (docs/MODDING.md, Models)",
          required=False, suffixes=(".glb",), example="models/titan.glb"),
)

POWERUP_FIELDS: tuple[Field, ...] = (
    FORMAT,
    Field("name", "text", "Name shown when it appears", max_length=24, example="Big Gloves"),
    DESCRIPTION,
    Field("colour", "colour", "Colour of the pickup on the pitch", example="#2ecc71"),
    Field("chance", "number", "Chance it appears on the pitch for a kick", minimum=0.0,
          maximum=1.0, example=0.25),
    EFFECTS,
)

KINDS = {"character": CHARACTER_FIELDS, "powerup": POWERUP_FIELDS}


@dataclass(frozen=True)
class Character:
    """A keeper: looks, body, stats and power, as read from one YAML file."""

    id: str
    name: str
    description: str
    colours: dict[str, Colour]
    height: float
    reach: float
    speed: float
    dive: float
    reaction: float
    power: Power
    video: Path | None
    flag: Path | None
    source: Path
    missing_files: tuple[str, ...] = field(default=())  # named but absent (warned in the game)
    look: dict[str, Any] = field(default_factory=dict)  # hair, headgear, bulk (when given)
    model: Path | None = None  # the .glb named (None: not named)
    body_model: Model | None = None  # it, read and checked (None: the generated body)

    def keeper_numbers(self) -> dict[str, float]:
        """Keyword arguments for `game.physics.KeeperSpec`."""
        return {"height": self.height, "reach": self.reach, "speed": self.speed,
                "dive": self.dive, "reaction": self.reaction}


@dataclass(frozen=True)
class PowerUp:
    """A pickup that appears during a match; collecting it uses its effects once."""

    id: str
    name: str
    description: str
    colour: Colour
    chance: float
    effects: tuple[Effect, ...]
    source: Path

    def power(self) -> Power:
        """The pickup as a one-use power, for `effects.PowerState`."""
        return Power(self.name, self.description, self.effects, uses=1)


def _effects(checked: list) -> tuple[Effect, ...]:
    return tuple(Effect(kind, tuple(sorted(params.items()))) for kind, params in checked)


def check_character(checker: Checker, ident: str, source: Path) -> Character | None:
    """Validate a character document; None (problems in `checker`) when it is broken."""
    data = checker.check_object(CHARACTER_FIELDS, checker.document.data, ())
    body_model = _body_model(checker, data.get("model"))
    if checker.broken:
        return None
    power, limit = data["power"], data["power"]["limit"]
    missing = tuple(p.field for p in checker.problems if p.missing_file)
    return Character(
        id=ident, name=data["name"], description=data.get("description", ""),
        colours=dict(data["colours"]), **data["body"], **data["stats"],
        power=Power(power["name"], power.get("description", ""), _effects(power["effects"]),
                    uses=limit.get("uses"), cooldown=limit.get("cooldown", 0.0)),
        video=data.get("video"), flag=data.get("flag"), source=source, missing_files=missing,
        look=dict(data.get("look", {})), model=data.get("model"), body_model=body_model)


def _body_model(checker: Checker, path: Path | None) -> Model | None:
    """The character's model, read and checked; a wrong one is reported on its `model` line
    and, like a missing file, only warned about in the game, which draws the generated body."""
    # a model named wrong (outside the folder, not .glb) skips nothing either
    checker.problems = [replace(p, missing_file=True) if p.field == "model" else p
                        for p in checker.problems]
    if path is None or not path.is_file():  # not named, or missing (reported already)
        return None
    try:
        return read_model(path, checker.folder)
    except ModelError as exc:
        checker.fail(("model",), str(exc), missing_file=True)
        return None


def check_powerup(checker: Checker, ident: str, source: Path) -> PowerUp | None:
    """Validate a power-up document; None (problems in `checker`) when it is broken."""
    data = checker.check_object(POWERUP_FIELDS, checker.document.data, ())
    if checker.broken:
        return None
    return PowerUp(id=ident, name=data["name"], description=data.get("description", ""),
                   colour=data["colour"], chance=data["chance"],
                   effects=_effects(data["effects"]), source=source)


def json_schema(kind: str) -> dict[str, Any]:
    """The JSON schema editors use for one kind of content file ("character" or "powerup")."""
    title = {"character": "Shootout character", "powerup": "Shootout power-up"}[kind]
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": title,
        "description": f"A {kind} file for Shootout (format {FORMAT_VERSION}); "
                       "generated by `python -m game.content schema`. See docs/MODDING.md.",
    } | object_schema(KINDS[kind])


def reference_markdown() -> str:
    """The modding guide's tables of every field and effect type, from the declarations."""
    out = ["| field | what it is | accepted values | required |", "|---|---|---|---|"]

    def rows(fields: tuple[Field, ...], prefix: str) -> None:
        for f in fields:
            name = prefix + f.name
            out.append(f"| `{name}` | {f.help} | {f.range_words()} | "
                       f"{'yes' if f.required else 'no'} |")
            if f.kind == "object":
                rows(f.fields, name + ".")

    out.insert(0, "### Character fields\n")
    rows(CHARACTER_FIELDS, "")
    out += ["", "### Power-up fields\n", "| field | what it is | accepted values | required |",
            "|---|---|---|---|"]
    rows(POWERUP_FIELDS, "")
    out += ["", "### Effect types\n"]
    for kind in EFFECT_TYPES.values():
        out += [f"#### `{kind.name}`\n", kind.help + f" (drives `{kind.hook}`).\n",
                "| parameter | what it is | accepted values | required |", "|---|---|---|---|"]
        rows(kind.params, "")
        example = ", ".join(f"{k}: {v}" for k, v in kind.variant().example.items())
        out += ["", f"Example: `- {{{example}}}`", ""]
    return "\n".join(out).rstrip() + "\n"
