"""Every setting the game reads, declared once: key, type, default, allowed values, help.

`config.yaml` is the documented copy of these defaults that players and packagers edit; it is
validated against the declarations at start (`load_settings`). A wrong value is reported with its
key and the allowed values, and that one setting falls back to its declared default, so the game
always starts. The settings menu, validation and `config.yaml` all read from `DECLARATIONS`.

This module imports neither OpenGL nor pygame's display: it is safe for logic, tools and tests.
"""

from __future__ import annotations

import os
import re
import secrets
import stat
import tempfile
import time
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, get_args

import yaml

from game.safe_read import FileRefused, control_character, parse_yaml, read_bytes, shown

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_CONFIG = ROOT / "config.yaml"

PLAYERS = ("player1", "player2")
ACTIONS = ("up", "down", "left", "right", "shoot", "spin_left", "spin_right", "special")
PRESETS = ("low", "medium", "high")
MAX_SETTINGS_BYTES = 64 * 1024  # config.yaml is ~4 KB, a player's file far less
# Keys that belong to nobody: they drive menus and the app, and cannot be bound to a player's
# action from any file or screen (game.input.hub reads them from here).
SYSTEM_KEYS = {
    "escape": "back",
    "return": "confirm",
    "keypad enter": "confirm",
    "f3": "debug",
    "f5": "reload",
    "f9": "export",  # the replay screen: the kick just shown to an MP4 clip (game.media)
    "f11": "fullscreen",
    "p": "pause",
}


SettingKind = Literal["int", "float", "bool", "choice", "key"]
SETTING_KINDS: tuple[str, ...] = get_args(SettingKind)


@dataclass(frozen=True)
class Setting:
    """One declared setting. `kind` is one of SETTING_KINDS: int, float, bool, choice, key."""

    key: str
    kind: SettingKind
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
            if ok and is_menu_key(value):
                return (f"{self.key}: {_value_words(value)} is a menu key (Esc, P, Return, "
                        "F3, F5, F9, F11 stay with the menus); expected another key")
        else:  # pragma: no cover - a declaration error, caught by the tests
            raise ValueError(f"unknown setting kind {self.kind!r}")
        if ok:
            return None
        return f"{self.key}: {_value_words(value)} is not allowed; expected {self.allowed()}"


def _value_words(value: Any) -> str:
    """A value as a message shows it: repr, control characters escaped, at most 60 characters."""
    text = shown(repr(value))
    return text if len(text) <= 60 else text[:57] + "..."


def system_key_codes() -> set[int]:
    """The key codes of SYSTEM_KEYS (no player action may use one)."""
    return {code for name in SYSTEM_KEYS if (code := key_code(name)) is not None}


def is_menu_key(name: str) -> bool:
    """The key rule's first half: a menu key (SYSTEM_KEYS) is no player action's, from any file
    or screen."""
    return key_code(name) in system_key_codes()


def bound_elsewhere(values: Mapping[str, Any], key: str, name: str) -> Setting | None:
    """The key rule's second half: one key, one action across both players. The other key
    setting that already holds `name`'s key in `values`, or None (the settings screen refuses
    such a press; a file's clash is resolved by `resolve_clashes`)."""
    code = key_code(name)
    return next((s for s in DECLARATIONS if s.kind == "key" and s.key != key
                 and key_code(values[s.key]) == code), None)


def key_code(name: str) -> int | None:
    """The pygame key code for a key name, or None if pygame does not know the name."""
    import pygame  # local: only the key table is used, no display

    if len(name) > 40 or control_character(name):
        return None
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


def validate(raw: Mapping[str, Any], source: str,
             lines: Mapping[str, int] | None = None) -> tuple[dict[str, Any], list[str]]:
    """Check a nested settings tree. Returns (accepted flat values, messages).

    Each message is `source[:line]: key: problem; using the default ...`; `lines` (dotted key ->
    line) adds the line where it is known.
    """
    accepted: dict[str, Any] = {}
    messages: list[str] = []
    for key, value in flatten(raw).items():
        where = _where(source, lines, key)
        setting = BY_KEY.get(key)
        if setting is None:
            messages.append(f"{where}: unknown setting {shown(key)!r} ignored")
            continue
        problem = setting.check(value)
        if problem:
            messages.append(f"{where}: {problem}; using the default {setting.default!r}")
            continue
        accepted[key] = value
    return accepted, messages


def _where(source: str, lines: Mapping[str, int] | None, key: str) -> str:
    line = (lines or {}).get(key)
    return f"{source}:{line}" if line else source


def resolve_clashes(values: dict[str, Any], origin: Mapping[str, str]) -> list[str]:
    """Give every key to one action only, changing as few bindings as possible (in place).

    The rule: of the bindings sharing a key, the one whose default it is keeps it, else the
    first in declaration order (player 1 before player 2, in ACTIONS order); each other one goes
    back to its own default. A binding at its default is never moved again, and defaults share no
    key, so this ends with every action bound to a key of its own. `origin` (setting key -> the
    `file:line` that set it) names where each dropped binding came from.
    """
    messages: list[str] = []
    keys = [s for s in DECLARATIONS if s.kind == "key"]
    while True:
        owners: dict[int | None, list[Setting]] = {}
        for s in keys:
            owners.setdefault(key_code(values[s.key]), []).append(s)
        clash = next((group for group in owners.values() if len(group) > 1), None)
        if clash is None:
            return messages
        keeper = next((s for s in clash if values[s.key] == s.default), clash[0])
        for s in clash:
            if s is keeper:
                continue
            where = origin.get(s.key, "controls")
            messages.append(f"{where}: {s.key}: the key {_value_words(values[s.key])} is bound "
                            f"twice (also to {keeper.key}); this binding uses its default "
                            f"{s.default!r}")
            values[s.key] = s.default


def merge(layers: Iterable[tuple]) -> tuple[Settings, list[str]]:
    """Validate each (tree, source name[, lines]) layer over the declared defaults, later layers
    winning. A binding that would give one key two actions is reported and only that binding goes
    back to its default (`resolve_clashes`), so every action stays reachable.
    """
    values = {s.key: s.default for s in DECLARATIONS}
    origin: dict[str, str] = {}
    messages: list[str] = []
    for layer in layers:
        tree, source = layer[0], layer[1]
        lines = layer[2] if len(layer) > 2 else None
        accepted, problems = validate(tree, source, lines)
        values.update(accepted)
        origin.update({k: _where(source, lines, k) for k in accepted})
        messages.extend(problems)
    messages += resolve_clashes(values, origin)
    return Settings(values), messages


@dataclass
class SettingsFile:
    """One settings file as read: its tree, the line of each dotted key, its problems.

    `unreadable`: the file could not be read at all (not a regular file, too large, not UTF-8,
    not YAML, not a mapping), so nothing of it is used. `raw`: the bytes read (None when none
    could be), for a backup.
    """

    tree: dict[str, Any]
    lines: dict[str, int]
    problems: list[str]
    unreadable: bool = False
    raw: bytes | None = None


def read_settings_file(path: Path) -> SettingsFile:
    """Read a settings YAML file with the game's bounded reader; never raises."""
    try:
        raw = read_bytes(path, MAX_SETTINGS_BYTES)
    except FileRefused as exc:
        if not os.path.lexists(path):
            return SettingsFile({}, {}, [f"{path}: not found; using the built-in defaults"], True)
        return SettingsFile({}, {}, [f"{exc.at(str(path))}; using the built-in defaults"], True)
    try:
        document = parse_yaml(raw.decode("utf-8-sig"), strict=False)
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        return SettingsFile({}, {}, [f"{path}:{line}: not UTF-8 text (byte {exc.start}); "
                                     "using the built-in defaults"], True, raw)
    except FileRefused as exc:
        return SettingsFile({}, {}, [f"{exc.at(str(path))}; using the built-in defaults"],
                            True, raw)
    tree = document.data
    if tree is None:
        return SettingsFile({}, {}, [], False, raw)
    if not isinstance(tree, dict):
        return SettingsFile({}, {}, [f"{path}:1: expected a mapping of settings at the top; "
                                     "using the built-in defaults"], True, raw)
    lines = {dotted_key: line for dotted_key, line in (
        (".".join(str(p) for p in key), line) for key, line in document.lines.items())}
    twice = [f"{dup.at(str(path))}" for dup in document.duplicates]
    return SettingsFile(tree, lines, twice, False, raw)


def read_yaml(path: Path) -> tuple[dict[str, Any], list[str]]:
    """(tree, messages) of a settings file; a file that cannot be read at all gives {}."""
    read = read_settings_file(Path(path))
    return read.tree, read.problems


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


def _new_file_mode() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return 0o666 & ~mask


def atomic_write_text(path: Path, text: str) -> Path:
    """Write `text` to a temporary file beside `path`, then rename it over `path`.

    A crash or a full disk leaves either the old file or the new one, never half of one; a kill
    may leave the temporary file, which `sweep_temporary_files` removes at the next start. A path
    that is a symlink is written through it (the link stays, its target is replaced), and the
    file keeps the mode it had.
    """
    path = Path(path)
    target = Path(os.path.realpath(path))
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        mode = stat.S_IMODE(os.stat(target).st_mode)
    except OSError:
        mode = _new_file_mode()
    fd, tmp = tempfile.mkstemp(prefix=target.name + ".", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            os.fchmod(out.fileno(), mode)
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    try:  # the rename itself survives a power cut only once the folder is on disk
        folder = os.open(target.parent, os.O_RDONLY)
        try:
            os.fsync(folder)
        finally:
            os.close(folder)
    except OSError:
        pass
    return path


def sweep_temporary_files(path: Path) -> list[Path]:
    """Remove what a killed `atomic_write_text` of `path` left (`NAME.*.tmp` beside it)."""
    target = Path(os.path.realpath(path))
    removed = []
    for tmp in target.parent.glob(f"{target.name}.*.tmp"):
        try:
            tmp.unlink()
            removed.append(tmp)
        except OSError:
            pass
    return removed


# A clip being exported is written as `.NAME.PID.TOKEN.part.mp4` beside it (game.media.export).
PARTIAL_CLIP = re.compile(r"^\..+\.(\d+)\.[0-9a-f]{8}\.part\.mp4$")


def partial_clip_name(stem: str) -> str:
    """A fresh temporary name for a clip being exported by this process."""
    return f".{stem}.{os.getpid()}.{secrets.token_hex(4)}.part.mp4"


def sweep_partial_clips(folder: Path) -> list[Path]:
    """Remove the partial clips in `folder` that no running process is still writing (their
    writer was killed); called at the game's start and before each export."""
    removed: list[Path] = []
    try:
        names = os.listdir(folder)
    except OSError:
        return removed
    for name in names:
        found = PARTIAL_CLIP.match(name)
        if found is None or _alive(int(found.group(1))):
            continue
        try:
            (Path(folder) / name).unlink()
            removed.append(Path(folder) / name)
        except OSError:
            pass
    return removed


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True


USER_HEADER = ("# Your Shootout settings: only what differs from config.yaml. Written by the\n"
               "# game's settings screen; safe to edit (a wrong value is reported).\n")


def user_settings_text(values: Mapping[str, Any], base: Mapping[str, Any]) -> str:
    """The text the game writes for a player's settings: the header and what differs from base."""
    changed = {s.key: values[s.key] for s in DECLARATIONS
               if s.key in values and base.get(s.key) != values[s.key]}
    body = yaml.safe_dump(nest(changed), sort_keys=False, default_flow_style=False) \
        if changed else ""
    return USER_HEADER + body


def _backup_path(path: Path) -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    backup = path.with_name(f"{path.name}.broken-{stamp}")
    count = 1
    while os.path.lexists(backup):
        count += 1
        backup = path.with_name(f"{path.name}.broken-{stamp}-{count}")
    return backup


def back_up(path: Path, read: SettingsFile) -> Path:
    """Keep a settings file the game will not keep as it is: a copy of its bytes when they could
    be read (a symlinked file keeps its link), else the thing itself moved aside (a FIFO, a
    device link, an oversized file). Raises OSError when neither can be done."""
    backup = _backup_path(path)
    if read.raw is not None:
        fd = os.open(backup, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(fd, "wb") as out:
            out.write(read.raw)
            out.flush()
            os.fsync(out.fileno())
    else:
        os.replace(path, backup)
    return backup


def _keeps_everything(read: SettingsFile) -> bool:
    """True when rewriting the file loses nothing its author wrote: every value in it is valid
    and clash-free, no key is given twice, and its only comments are the game's own header."""
    if read.unreadable or read.problems or read.raw is None:
        return False
    accepted, problems = validate(read.tree, "")
    if problems or resolve_clashes({**{s.key: s.default for s in DECLARATIONS}, **accepted},
                                   {}):
        return False
    ours = set(USER_HEADER.splitlines())
    text = read.raw.decode("utf-8", "replace")
    return all(line.strip() in ours for line in text.splitlines() if "#" in line)


def save_user_settings(settings: Mapping[str, Any], base: Mapping[str, Any],
                       path: Path | None = None) -> Path:
    """Save the values that differ from `base` (config.yaml's merged values) atomically.

    A file that holds anything the new one would drop (a refused or unknown value, a clashing
    key, a key given twice, the player's comments) is first kept as `NAME.broken-DATE`.
    """
    path = Path(path or user_settings_path())
    if os.path.lexists(path):
        read = read_settings_file(path)
        if not _keeps_everything(read):
            back_up(path, read)
    return atomic_write_text(path, user_settings_text(settings, base))


def load_all(config_path: Path | None = None,
             user_path: Path | None = None) -> tuple[Settings, Settings, list[str]]:
    """(settings, base, messages): config.yaml merged with the player's file over it.

    `base` is config.yaml alone (what the settings screen saves differences against). The
    temporary files a killed save left are removed first. A user file that cannot be read at all
    (not a regular file, too large, not YAML, not a mapping) is reported, kept as a backup beside
    it, and replaced by an empty one (the defaults), so the next start is clean and nothing the
    player wrote is lost. In a readable file each bad value falls back alone, with a message.
    """
    config = str(config_path or DEFAULT_CONFIG)
    config_read = read_settings_file(Path(config))  # read once: merged alone and under the user's
    config_layer = (config_read.tree, config, config_read.lines)
    base, problems = merge([config_layer])
    messages = config_read.problems + problems
    user_path = Path(user_path or user_settings_path())
    sweep_temporary_files(user_path)
    if not os.path.lexists(user_path):
        return base, base, messages
    read = read_settings_file(user_path)
    if read.unreadable:
        try:
            backup = back_up(user_path, read)
        except OSError as exc:
            where = f"could not back it up ({exc.strerror}); using the defaults"
        else:
            where = f"kept it as {backup} and started from the defaults"
            try:  # a fresh file says where settings go; without one the defaults hold anyway
                atomic_write_text(user_path, USER_HEADER)
            except OSError:
                pass
        return base, base, messages + [f"{p}; {where}" for p in read.problems]
    settings, problems = merge([config_layer, (read.tree, str(user_path), read.lines)])
    problems = [p for p in problems if p not in messages]  # config.yaml's own: said once
    return settings, base, messages + read.problems + problems


if __name__ == "__main__":
    print(render_config_yaml(), end="")
