"""Every setting the game reads, declared once: key, type, default, allowed values, help.

`config.yaml` is the documented copy of these defaults that players and packagers edit; it is
validated against the declarations at start (`load_settings`). A wrong value is reported with its
key and the allowed values, and that one setting falls back to its declared default, so the game
always starts. The settings menu, validation and `config.yaml` all read from `DECLARATIONS`.

This module imports neither OpenGL nor pygame's display: it is safe for logic, tools and tests.
"""

from __future__ import annotations

import os
import tempfile
import time
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_CONFIG = ROOT / "config.yaml"

PLAYERS = ("player1", "player2")
ACTIONS = ("up", "down", "left", "right", "shoot", "spin_left", "spin_right", "special")
PRESETS = ("low", "medium", "high")


@dataclass(frozen=True)
class Setting:
    """One declared setting. `kind` is one of: int, float, bool, choice, key."""

    key: str
    kind: str
    default: Any
    help: str
    minimum: float | None = None
    maximum: float | None = None
    choices: tuple[str, ...] = ()
    step: float | None = None  # how far one press of left/right moves it in the settings screen

    def allowed(self) -> str:
        """Human words for the values this setting accepts (used in every error message)."""
        if self.kind == "bool":
            return "true or false"
        if self.kind == "choice":
            return "one of " + ", ".join(self.choices)
        if self.kind == "key":
            return "a pygame key name such as 'w', 'left shift', 'up', '['"
        noun = "an integer" if self.kind == "int" else "a number"
        return f"{noun} from {self.minimum} to {self.maximum}"

    def check(self, value: Any) -> str | None:
        """Return None when `value` is allowed, else a message naming the allowed values."""
        if self.kind == "bool":
            ok = isinstance(value, bool)
        elif self.kind == "int":
            ok = isinstance(value, int) and not isinstance(value, bool)
            ok = ok and self.minimum <= value <= self.maximum
        elif self.kind == "float":
            ok = isinstance(value, int | float) and not isinstance(value, bool)
            ok = ok and self.minimum <= value <= self.maximum
        elif self.kind == "choice":
            ok = value in self.choices
        elif self.kind == "key":
            ok = isinstance(value, str) and key_code(value) is not None
        else:  # pragma: no cover - a declaration error, caught by the tests
            raise ValueError(f"unknown setting kind {self.kind!r}")
        if ok:
            return None
        return f"{self.key}: {value!r} is not allowed; expected {self.allowed()}"


def key_code(name: str) -> int | None:
    """The pygame key code for a key name, or None if pygame does not know the name."""
    import pygame  # local: only the key table is used, no display

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "pygame.init() has not been called": harmless here
        try:
            return pygame.key.key_code(name)
        except ValueError:
            return None


# Default keys: player 1 on the left of the keyboard, player 2 on the right; no key shared. The
# shoot and special keys are modifiers (Shift, Ctrl): keyboards wire modifiers outside the key
# matrix, so they register even while cheap keyboards drop other simultaneous presses.
_DEFAULT_KEYS = {
    "player1": {
        "up": "w", "down": "s", "left": "a", "right": "d",
        "shoot": "left shift", "spin_left": "q", "spin_right": "e", "special": "left ctrl",
    },
    "player2": {
        "up": "up", "down": "down", "left": "left", "right": "right",
        "shoot": "right shift", "spin_left": "[", "spin_right": "]", "special": "right ctrl",
    },
}


def _declare() -> tuple[Setting, ...]:
    out = [
        Setting("window.width", "int", 1280, "Window width in pixels", 320, 7680, step=160),
        Setting("window.height", "int", 720, "Window height in pixels", 240, 4320, step=90),
        Setting("window.fullscreen", "bool", False, "Start in fullscreen (F11 toggles)"),
        Setting("window.vsync", "bool", True, "Wait for the display's refresh"),
        Setting("window.frame_cap", "int", 60, "Most frames per second drawn (0: no cap)", 0, 1000,
                step=10),
        Setting("audio.master_volume", "float", 0.8, "Master volume", 0.0, 1.0),
        Setting("audio.effects_volume", "float", 1.0, "Kick, post, net, whistle", 0.0, 1.0),
        Setting("audio.crowd_volume", "float", 0.6, "Crowd ambience", 0.0, 1.0),
        Setting("physics.preset", "choice", "medium", "Physics quality preset", choices=PRESETS),
        Setting("game.replays", "bool", True, "Show a slow-motion replay after each kick"),
        Setting("game.idle_timeouts", "bool", False,
                "Take an idle player's kick for him (8 s to aim, 3 s on the meter; the last 3 s "
                "are counted down)"),
    ]
    for player in PLAYERS:
        for action in ACTIONS:
            out.append(
                Setting(
                    f"controls.{player}.{action}",
                    "key",
                    _DEFAULT_KEYS[player][action],
                    f"{player} {action.replace('_', ' ')}",
                )
            )
    return tuple(out)


DECLARATIONS: tuple[Setting, ...] = _declare()
BY_KEY: dict[str, Setting] = {s.key: s for s in DECLARATIONS}


class Settings(Mapping[str, Any]):
    """Validated settings, read by dotted key: `settings["window.width"]`."""

    def __init__(self, values: Mapping[str, Any]):
        self._values = dict(values)

    def __getitem__(self, key: str) -> Any:
        return self._values[key]

    def __iter__(self):
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def bindings(self, player: str) -> dict[str, str]:
        """action -> key name for one player."""
        return {a: self._values[f"controls.{player}.{a}"] for a in ACTIONS}

    def replace(self, **changes: Any) -> Settings:
        """A copy with dotted keys changed (keys use '__' for '.': window__width=800)."""
        values = dict(self._values)
        for k, v in changes.items():
            values[k.replace("__", ".")] = v
        return Settings(values)


def defaults() -> Settings:
    return Settings({s.key: s.default for s in DECLARATIONS})


def flatten(tree: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """{'window': {'width': 1}} -> {'window.width': 1}."""
    flat: dict[str, Any] = {}
    for name, value in tree.items():
        key = f"{prefix}{name}"
        if isinstance(value, Mapping):
            flat.update(flatten(value, key + "."))
        else:
            flat[key] = value
    return flat


def nest(flat: Mapping[str, Any]) -> dict[str, Any]:
    tree: dict[str, Any] = {}
    for key, value in flat.items():
        node = tree
        *parents, leaf = key.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    return tree


def validate(raw: Mapping[str, Any], source: str) -> tuple[dict[str, Any], list[str]]:
    """Check a nested settings tree. Returns (accepted flat values, messages)."""
    accepted: dict[str, Any] = {}
    messages: list[str] = []
    for key, value in flatten(raw).items():
        setting = BY_KEY.get(key)
        if setting is None:
            messages.append(f"{source}: unknown setting {key!r} ignored")
            continue
        problem = setting.check(value)
        if problem:
            messages.append(f"{source}: {problem}; using the default {setting.default!r}")
            continue
        accepted[key] = value
    return accepted, messages


def _duplicate_bindings(values: dict[str, Any]) -> list[str]:
    """Keys bound to more than one action (across both players): these go back to defaults."""
    seen: dict[int, str] = {}
    clashes: list[str] = []
    for player in PLAYERS:
        for action in ACTIONS:
            key = f"controls.{player}.{action}"
            code = key_code(values[key])
            if code in seen:
                clashes.append(key)
            else:
                seen[code] = key
    return clashes


def merge(layers: Iterable[tuple[Mapping[str, Any], str]]) -> tuple[Settings, list[str]]:
    """Validate each (tree, source name) layer over the declared defaults, later layers winning.

    A binding that would give one key two actions is reported and both players' bindings go back
    to the defaults, so every action stays reachable.
    """
    values = {s.key: s.default for s in DECLARATIONS}
    messages: list[str] = []
    for tree, source in layers:
        accepted, problems = validate(tree, source)
        values.update(accepted)
        messages.extend(problems)
    clashes = _duplicate_bindings(values)
    if clashes:
        messages.append(
            "controls: the same key is bound twice ("
            + ", ".join(f"{k}={values[k]!r}" for k in clashes)
            + "); using the default bindings for both players"
        )
        for s in DECLARATIONS:
            if s.kind == "key":
                values[s.key] = s.default
    return Settings(values), messages


def read_yaml(path: Path) -> tuple[dict[str, Any], list[str]]:
    """Read a settings YAML file with the safe loader. A broken file gives ({}, [message])."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return {}, [f"{path}: not found; using the built-in defaults"]
    except OSError as exc:
        return {}, [f"{path}: cannot be read ({exc.strerror}); using the built-in defaults"]
    except UnicodeDecodeError as exc:
        return {}, [f"{path}: not UTF-8 text (byte {exc.start}); using the built-in defaults"]
    try:
        tree = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark else str(path)
        return {}, [f"{where}: not valid YAML ({getattr(exc, 'problem', exc)}); using defaults"]
    if tree is None:
        return {}, []
    if not isinstance(tree, dict):
        return {}, [f"{path}: expected a mapping of settings at the top; using defaults"]
    return tree, []


def load_settings(config_path: Path | None = None, *extra: Path) -> tuple[Settings, list[str]]:
    """config.yaml (or `config_path`), then extra files over it. Never raises for bad content."""
    layers = []
    messages: list[str] = []
    for path in (config_path or DEFAULT_CONFIG, *extra):
        tree, problems = read_yaml(Path(path))
        messages.extend(problems)
        layers.append((tree, str(path)))
    settings, problems = merge(layers)
    return settings, messages + problems


def render_config_yaml() -> str:
    """config.yaml's text, generated from the declarations (`python -m game.settings`)."""
    lines = [
        "# Shootout defaults. Every key is declared in game/settings.py (type, range, help);",
        "# a wrong value is reported at start and that setting falls back to its default.",
        "# Regenerate after changing a declaration: python -m game.settings > config.yaml",
    ]
    section = None
    player = None
    for s in DECLARATIONS:
        parts = s.key.split(".")
        if parts[0] != section:
            section = parts[0]
            player = None
            lines.append("")
            if section == "controls":
                lines.append("# Key names as pygame spells them ('w', 'left shift', 'up', '[').")
                lines.append("# One key may not serve two actions, across both players.")
            if section == "physics":
                lines.extend(_preset_reasons())
            lines.append(f"{section}:")
        if len(parts) == 3:
            if parts[1] != player:
                player = parts[1]
                lines.append(f"  {player}:")
            indent, leaf = "    ", parts[2]
        else:
            indent, leaf = "  ", parts[1]
        value = yaml.safe_dump(s.default, default_flow_style=True).strip()
        value = value.removesuffix("...").strip()
        note = s.help if s.kind == "key" else f"{s.help}; {s.allowed()}"
        lines.append(f"{indent + leaf + ': ' + value:<30} # {note}")
    return "\n".join(lines) + "\n"


def _preset_reasons() -> list[str]:
    """Comment lines saying why each physics preset is what it is (from the presets' own
    `why`, chosen on the work-precision plot in docs/ACCURACY.md)."""
    import textwrap

    from game.physics.presets import PRESETS as PHYSICS_PRESETS  # lazy: pulls in numba

    lines = ["# Physics presets (docs/ACCURACY.md: what accuracy costs in time):"]
    for name, preset in PHYSICS_PRESETS.items():
        lines.extend(textwrap.wrap(f"{name}: {preset.why}", 98, initial_indent="#   ",
                                   subsequent_indent="#     "))
    return lines


def user_settings_path() -> Path:
    """Where a player's own settings live (used by the settings screen)."""
    base = os.environ.get("XDG_CONFIG_HOME") or os.path.join(os.path.expanduser("~"), ".config")
    return Path(base) / "shootout" / "settings.yaml"


def user_data_dir() -> Path:
    """Where the game keeps what a player makes besides settings: saved replays, clips."""
    base = os.environ.get("XDG_DATA_HOME") or os.path.join(os.path.expanduser("~"), ".local",
                                                           "share")
    return Path(base) / "shootout"


def atomic_write_text(path: Path, text: str) -> Path:
    """Write `text` to a temporary file beside `path`, then rename it over `path`.

    A crash or a full disk leaves either the old file or the new one, never half of one.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


USER_HEADER = ("# Your Shootout settings: only what differs from config.yaml. Written by the\n"
               "# game's settings screen; safe to edit (a wrong value is reported).\n")


def save_user_settings(settings: Mapping[str, Any], base: Mapping[str, Any],
                       path: Path | None = None) -> Path:
    """Save the values that differ from `base` (config.yaml's merged values) atomically."""
    changed = {k: v for k, v in settings.items() if base.get(k) != v}
    body = yaml.safe_dump(nest(changed), sort_keys=False, default_flow_style=False) \
        if changed else ""
    return atomic_write_text(path or user_settings_path(), USER_HEADER + body)


def load_all(config_path: Path | None = None,
             user_path: Path | None = None) -> tuple[Settings, Settings, list[str]]:
    """(settings, base, messages): config.yaml merged with the player's file over it.

    `base` is config.yaml alone (what the settings screen saves differences against). A user file
    that is not YAML, or not a mapping, is reported, kept as a backup beside it, and replaced by an
    empty one (the defaults), so the next start is clean and nothing the player wrote is lost.
    """
    config = str(config_path or DEFAULT_CONFIG)
    config_tree, messages = read_yaml(Path(config))  # read once: merged alone and under the user's
    base, problems = merge([(config_tree, config)])
    messages = messages + problems
    user_path = Path(user_path or user_settings_path())
    if not user_path.exists():
        return base, base, messages
    tree, problems = read_yaml(user_path)
    if problems:
        stamp = time.strftime("%Y%m%d-%H%M%S")
        backup = user_path.with_name(f"{user_path.name}.broken-{stamp}")
        try:
            os.replace(user_path, backup)
        except OSError as exc:
            where = f"could not back it up ({exc.strerror}); using the defaults"
        else:
            where = f"kept it as {backup} and started from the defaults"
            try:  # a fresh file says where settings go; without one the defaults hold anyway
                atomic_write_text(user_path, USER_HEADER)
            except OSError:
                pass
        return base, base, messages + [f"{p}; {where}" for p in problems]
    settings, problems = merge([(config_tree, config), (tree, str(user_path))])
    problems = [p for p in problems if p not in messages]  # config.yaml's own: said once
    return settings, base, messages + problems


if __name__ == "__main__":
    print(render_config_yaml(), end="")
