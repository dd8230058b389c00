"""One player's actions: what is held and what was pressed since the last fixed step.

Several sources (keyboard, each gamepad) can hold an action at once; it stays held until every
source lets go. Presses are kept as edges so a tap shorter than one step is never lost. A step's
input packs into one int (`Controls.code`) so replays can store it.
"""

from __future__ import annotations

from dataclasses import dataclass

from game.settings import ACTIONS

BIT = {action: 1 << i for i, action in enumerate(ACTIONS)}
_SHIFT = 16


@dataclass(frozen=True)
class Controls:
    """One player's input for one fixed step."""

    held: frozenset[str] = frozenset()
    pressed: frozenset[str] = frozenset()

    @property
    def code(self) -> int:
        """held bits | pressed bits << 16: what a replay stores per player per step."""
        held = sum(BIT[a] for a in self.held)
        pressed = sum(BIT[a] for a in self.pressed)
        return held | (pressed << _SHIFT)

    @classmethod
    def from_code(cls, code: int) -> Controls:
        held = frozenset(a for a, b in BIT.items() if code & b)
        pressed = frozenset(a for a, b in BIT.items() if (code >> _SHIFT) & b)
        return cls(held, pressed)

    def axis(self, negative: str, positive: str) -> float:
        """-1, 0 or 1 from two opposite actions (both held cancel out)."""
        return float((positive in self.held) - (negative in self.held))


class PlayerInput:
    """Pressed-sets per source for one player, read once per fixed step."""

    def __init__(self) -> None:
        self._held: dict[str, set[str]] = {}
        self._pressed: set[str] = set()

    def press(self, action: str, source: str = "keyboard") -> None:
        holders = self._held.setdefault(action, set())
        if not holders:
            self._pressed.add(action)
        holders.add(source)

    def release(self, action: str, source: str = "keyboard") -> None:
        self._held.get(action, set()).discard(source)

    def release_source(self, source: str) -> None:
        """A gamepad was unplugged: everything it held lets go."""
        for holders in self._held.values():
            holders.discard(source)

    def release_all(self) -> None:
        self._held.clear()
        self._pressed.clear()

    @property
    def held(self) -> frozenset[str]:
        return frozenset(a for a, holders in self._held.items() if holders)

    def take(self) -> Controls:
        """This step's controls; presses are consumed."""
        controls = Controls(self.held | self._pressed, frozenset(self._pressed))
        self._pressed.clear()
        return controls
