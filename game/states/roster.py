"""The characters players pick from: game.content's when it is there, else one built-in keeper."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

from game.match.session import Side, default_keeper


@dataclass(frozen=True)
class Pick:
    id: str
    name: str
    keeper: dict[str, float] = field(default_factory=default_keeper)
    primary: tuple[float, float, float] = (0.85, 0.15, 0.15)
    secondary: tuple[float, float, float] = (0.1, 0.1, 0.1)
    power: str = ""
    character: object | None = None  # the content Character, for its power

    def side(self, name: str, cpu: str | None = None) -> Side:
        """This pick on one side of a match: his keeper numbers (a copy) and his colours."""
        return Side(name=name, character=self.id, keeper=dict(self.keeper), cpu=cpu,
                    primary=self.primary, secondary=self.secondary)


@cache
def built_in() -> tuple[Pick, ...]:
    """The two keepers offered when no character loads (made on first use: their numbers are
    game.physics.KeeperSpec's defaults)."""
    return (
        Pick("default", "Keeper"),
        Pick("default_blue", "Keeper (blue)", primary=(0.15, 0.3, 0.85),
             secondary=(0.9, 0.9, 0.9)),
    )


def picks_from(content) -> tuple[Pick, ...]:
    """One Pick per loaded character, in id order (the order of the files)."""
    picks = []
    for cid, ch in sorted(content.characters.items()):
        colours = ch.colours or {}
        picks.append(Pick(
            id=cid, name=ch.name, keeper=dict(ch.keeper_numbers()),
            primary=tuple(colours.get("shirt", (0.85, 0.15, 0.15))),
            secondary=tuple(colours.get("gloves", (0.1, 0.1, 0.1))),
            power=ch.power.name if ch.power else "", character=ch,
        ))
    return tuple(picks) or built_in()


def load_roster(previous=None, extra_dirs=()):
    """(picks, content, problems, warnings). Never raises: bad content leaves the built-ins.

    `previous`: the Content loaded before (F5 reloads the same folders); `extra_dirs`: mod
    folders (`--data DIR`) for the first load.
    """
    from game.content import load_content, reload_content

    content = reload_content(previous) if previous is not None else load_content(extra_dirs)
    return picks_from(content), content, list(content.problems), list(content.warnings)
