"""Scripted input for headless runs: key events by frame number, read from a small text file.

Format: one command per line; a line starting with `#`, or ` # ...` at a line's end, is a
comment; frames count from 0, one fixed step each:

    <frame> down <key>          press a key (a pygame key name: w, left shift, return, up, [)
    <frame> up <key>            release it
    <frame> tap <key>           press at <frame>, release two frames later
    <frame> hold <n> <key>      press at <frame>, release n frames later
    <frame> quit                end the run (the JSON summary is printed)

Example: `30 tap return` picks the first menu item; `100 hold 40 d` aims right for 40 frames.
The events are posted to pygame's queue, so they take exactly the path a real keyboard's do.
A script is read with the game's bounded reader (at most MAX_SCRIPT_BYTES, a regular file), and
every frame number and hold length is below the headless run's frame limit.
"""

from __future__ import annotations

import re
from collections import defaultdict
from pathlib import Path

import pygame

from game.safe_read import FileRefused, read_text, shown
from game.settings import key_code

MAX_SCRIPT_BYTES = 1024 * 1024
HEADLESS_FRAME_LIMIT = 2_000_000  # a run that never ends is a bug: game.app stops it and says so


class ScriptError(ValueError):
    """A line of a script that cannot be run: the message starts with file:line."""


def parse(text: str, source: str = "<script>") -> dict[int, list[tuple[str, int]]]:
    """frame -> [(kind, key code)] with kind "down" | "up" | "quit" (key 0 for quit)."""
    events: dict[int, list[tuple[str, int]]] = defaultdict(list)
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        line = "" if line.startswith("#") else line.split(" #", 1)[0].strip()
        if not line:
            continue
        where = f"{source}:{number}"
        parts = line.split(None, 2)
        frame = _count(parts[0], where, "a line starts with a frame number")
        if frame < 0:
            raise ScriptError(f"{where}: frame {frame} is negative")
        if frame >= HEADLESS_FRAME_LIMIT:
            raise ScriptError(f"{where}: frame {frame} is past the last frame a headless run "
                              f"plays ({HEADLESS_FRAME_LIMIT - 1})")
        if len(parts) < 2:
            raise ScriptError(f"{where}: a command (down, up, tap, hold, quit) follows the frame")
        command = parts[1]
        if command == "quit":
            events[frame].append(("quit", 0))
            continue
        rest = parts[2] if len(parts) > 2 else ""
        length = 0
        if command == "hold":
            count, _, rest = rest.partition(" ")
            length = _count(count, where, "hold needs a frame count")
            if not 1 <= length < HEADLESS_FRAME_LIMIT:
                raise ScriptError(f"{where}: hold needs 1 to {HEADLESS_FRAME_LIMIT - 1} frames")
        elif command == "tap":
            length = 2
        elif command not in ("down", "up"):
            raise ScriptError(f"{where}: unknown command {command!r} "
                              "(expected down, up, tap, hold or quit)")
        code = key_code(rest.strip())
        if code is None:
            raise ScriptError(f"{where}: {shown(repr(rest.strip()[:40]))} is not a pygame key name")
        if command in ("down", "up"):
            events[frame].append((command, code))
        else:
            events[frame].append(("down", code))
            events[frame + length].append(("up", code))
    return dict(events)


def _count(text: str, where: str, what: str) -> int:
    """A whole number of at most 12 digits (a longer one is past every limit anyway)."""
    if re.fullmatch(r"-?[0-9]{13,}", text):
        raise ScriptError(f"{where}: {text[:12]}...: {what} of at most 12 digits (the run "
                          f"stops at frame {HEADLESS_FRAME_LIMIT} anyway)")
    if not re.fullmatch(r"-?[0-9]{1,12}", text):
        raise ScriptError(f"{where}: {what}, not {shown(repr(text[:20]))}")
    return int(text)


def load(path: Path) -> dict[int, list[tuple[str, int]]]:
    path = Path(path)
    try:
        text = read_text(path, MAX_SCRIPT_BYTES, what="the script")
    except FileRefused as exc:
        raise ScriptError(exc.at(shown(path))) from None
    return parse(text, shown(path))


class ScriptPlayer:
    """Posts each frame's scripted events to pygame's queue."""

    def __init__(self, events: dict[int, list[tuple[str, int]]]):
        self.events = events
        self.last_frame = max(events, default=0)

    def post(self, frame: int) -> None:
        for kind, code in self.events.get(frame, ()):
            if kind == "quit":
                pygame.event.post(pygame.event.Event(pygame.QUIT))
            else:
                etype = pygame.KEYDOWN if kind == "down" else pygame.KEYUP
                pygame.event.post(pygame.event.Event(etype, key=code, mod=0, unicode="",
                                                     scancode=0))

    def finished(self, frame: int) -> bool:
        return frame > self.last_frame
