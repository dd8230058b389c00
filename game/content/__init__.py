"""Moddable content: characters (keepers with a special power) and power-ups, read from YAML.

Owns the schema (`schema`, declared once from `fields.Field`s), safe bounded YAML reading with the
line of every field (`safe_yaml`), loading content folders with `file:line: field: message`
problems (`loader`), the effect types and the runtime that applies powers to a match world
through its hooks (`effects`), and `python -m game.content check|schema`.

May import: yaml and the standard library only (no physics, pygame or OpenGL); the runtime works
on any world object that has the hooks named in docs/ARCHITECTURE.md.
"""

from game.content.effects import (
    EFFECT_TYPES,
    Effect,
    EffectBoard,
    Power,
    PowerState,
    board_for,
    end_effects,
)
from game.content.fields import Problem
from game.content.loader import (
    DATA_DIR,
    Content,
    check_paths,
    load_content,
    reload_content,
)
from game.content.schema import FORMAT_VERSION, Character, PowerUp, json_schema

__all__ = [
    "DATA_DIR", "EFFECT_TYPES", "FORMAT_VERSION", "Character", "Content", "Effect", "EffectBoard",
    "Power", "PowerState", "PowerUp", "Problem", "board_for", "check_paths", "end_effects",
    "json_schema", "load_content", "reload_content",
]
