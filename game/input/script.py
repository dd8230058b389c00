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
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import pygame

from game.settings import key_code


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
        try:
            frame = int(parts[0])
        except ValueError:
            raise ScriptError(f"{where}: a line starts with a frame number, not {parts[0]!r}") \
                from None
        if frame < 0:
            raise ScriptError(f"{where}: frame {frame} is negative")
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
            try:
                length = int(count)
            except ValueError:
                raise ScriptError(f"{where}: hold needs a frame count, not {count!r}") from None
            if length < 1:
                raise ScriptError(f"{where}: hold needs at least 1 frame")
        elif command == "tap":
            length = 2
        elif command not in ("down", "up"):
            raise ScriptError(f"{where}: unknown command {command!r} "
                              "(expected down, up, tap, hold or quit)")
        code = key_code(rest.strip())
        if code is None:
            raise ScriptError(f"{where}: {rest.strip()!r} is not a pygame key name")
        if command in ("down", "up"):
            events[frame].append((command, code))
        else:
            events[frame].append(("down", code))
            events[frame + length].append(("up", code))
    return dict(events)


def load(path: Path) -> dict[int, list[tuple[str, int]]]:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ScriptError(f"{path}: cannot be read ({exc.strerror})") from None
    except UnicodeDecodeError as exc:
        raise ScriptError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    return parse(text, str(path))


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
