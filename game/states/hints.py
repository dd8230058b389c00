"""Keys in the words a keyboard shows, and the hint lines menus and character select draw.

Every hint is built from the bindings in force (game.settings) and the fixed menu keys
(game.input.hub.SYSTEM_KEYS), so a player who rebinds a key sees the new key named. Plain
strings only: no pygame display, no OpenGL.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from game.input.hub import SYSTEM_KEYS
from game.settings import PLAYERS, Setting

# pygame's names that read differently on a keycap
_KEYCAPS = {"return": "Enter", "escape": "Esc", "keypad enter": "Keypad Enter",
            "backspace": "Backspace", "left super": "Left Win", "right super": "Right Win"}

# what each action does, as a settings row says it ("Player 2 - move left")
ACTION_WORDS = {
    "up": "move up", "down": "move down", "left": "move left", "right": "move right",
    "shoot": "shoot / dive", "spin_left": "spin left", "spin_right": "spin right",
    "special": "special power",
}

SEPARATOR = "   "  # between the parts of a hint line
NBSP = "\u00a0"  # joins a keycap's words: Canvas.wrap breaks lines only at plain spaces


def key_label(name: str) -> str:
    """'left shift' -> 'Left Shift', 'return' -> 'Enter', '[' -> '[', 'f5' -> 'F5'."""
    name = name.strip().lower()
    if name in _KEYCAPS:
        return _KEYCAPS[name]
    return " ".join(word[:1].upper() + word[1:] for word in name.split(" ") if word)


def player_name(player: str) -> str:
    """'player2' -> 'Player 2'."""
    return f"Player {PLAYERS.index(player) + 1}"


def setting_label(setting: Setting) -> str:
    """A settings row's words: a key row names the player and what the key does, any other
    row its declaration's help text."""
    if setting.kind == "key":
        _, player, action = setting.key.split(".")
        return f"{player_name(player)} - {ACTION_WORDS[action]}"
    return setting.help


def system_key(action: str) -> str:
    """The first fixed key that does `action` ('back' -> 'Esc'), as a keycap says it."""
    for name, does in SYSTEM_KEYS.items():
        if does == action:
            return key_label(name)
    raise KeyError(f"no system key does {action!r}")


def either(labels: Iterable[str]) -> str:
    """Keys that do the same thing, joined with 'or'; 'Left Shift' and 'Right Shift' together
    read 'Shift'. Repeats are dropped."""
    labels = list(dict.fromkeys(labels))
    out = []
    for label in labels:
        bare = label.removeprefix("Left ").removeprefix("Right ")
        pair = {f"Left {bare}", f"Right {bare}"}
        out.append(bare if bare != label and pair <= set(labels) else label)
    return " or ".join(dict.fromkeys(out))


def _pair(bindings: Mapping[str, str], a: str, b: str) -> str:
    return f"{key_label(bindings[a])}/{key_label(bindings[b])}"


def _per_player(settings, a: str, b: str) -> str:
    return either(_pair(settings.bindings(p), a, b) for p in PLAYERS)


def _shoot(settings, *extra: str) -> str:
    return either([*(key_label(settings.bindings(p)["shoot"]) for p in PLAYERS), *extra])


def menu_hints(settings, side: str = "", pick: str = "select", back: str = "back") -> str:
    """The footer of a list menu: 'W/S or Up/Down: choose   Shift or Enter: select   Esc:
    back' from the bindings in force; `side` names what left/right does on this menu."""
    parts = [f"{_per_player(settings, 'up', 'down')}: choose"]
    if side:
        parts.append(f"{_per_player(settings, 'left', 'right')}: {side}")
    parts.append(f"{_shoot(settings, system_key('confirm'))}: {pick}")
    parts.append(f"{system_key('back')}: {back}")
    return SEPARATOR.join(parts)


def select_hint(settings, player: str, cpu: bool = False) -> str:
    """One player's keys in character select: 'A/D: choose   Left Shift: lock   Left Ctrl:
    change'. A CPU side picks for itself."""
    if cpu:
        return "the CPU picks its keeper"
    keys = settings.bindings(player)
    return SEPARATOR.join((f"{_pair(keys, 'left', 'right')}: choose",
                           f"{key_label(keys['shoot'])}: lock",
                           f"{key_label(keys['special'])}: unlock"))


def select_hints() -> str:
    """Character select's shared keys: back and the F5 reload."""
    return SEPARATOR.join((f"{system_key('back')}: back",
                           f"{system_key('reload')}: reload characters"))


def directions(keys: Mapping[str, str]) -> str:
    """A player's four direction keys in one word: 'W/A/S/D', or 'arrows' for the arrow keys."""
    four = [keys[a].strip().lower() for a in ("up", "left", "down", "right")]
    if four == ["up", "left", "down", "right"]:
        return "arrows"
    return "/".join(key_label(k) for k in four)


def kick_hint(settings, player: str, phase: str) -> str:
    """What the acting player presses now, with their own keys: 'aim W/A/S/D · spin Q/E · Left
    Shift: power' while aiming, 'Left Shift again: set the power' on the meter, 'dive: direction
    + Right Shift' for the keeper in the run-up. Empty for phases in which nobody acts. A keycap's
    words are joined by no-break spaces, so a wrapped line never splits 'Left | Shift'."""
    keys = settings.bindings(player)

    def cap(label: str) -> str:
        return label.replace(" ", NBSP)

    shoot = cap(key_label(keys["shoot"]))
    if phase == "aim":
        return (f"aim {cap(directions(keys))} · spin "
                f"{cap(_pair(keys, 'spin_left', 'spin_right'))} · {shoot}: power")
    if phase == "power":
        return f"{shoot} again: set the power"
    if phase == "runup":
        return f"dive: direction + {shoot}"
    return ""
