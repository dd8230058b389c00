"""The characters players pick from: game.content's when it is there, else one built-in keeper."""

from __future__ import annotations

from dataclasses import dataclass, field

from game.match.session import DEFAULT_KEEPER


@dataclass(frozen=True)
class Pick:
    id: str
    name: str
    keeper: dict[str, float] = field(default_factory=lambda: dict(DEFAULT_KEEPER))
    primary: tuple[float, float, float] = (0.85, 0.15, 0.15)
    secondary: tuple[float, float, float] = (0.1, 0.1, 0.1)
    power: str = ""
    character: object | None = None  # the content Character, for its power


BUILT_IN = (
    Pick("default", "Keeper"),
    Pick("default_blue", "Keeper (blue)", primary=(0.15, 0.3, 0.85), secondary=(0.9, 0.9, 0.9)),
)


def _colour(value, fallback):
    try:
        rgb = tuple(float(v) for v in value)
        if len(rgb) == 3:
            return tuple(v / 255.0 if max(rgb) > 1.0 else v for v in rgb)
    except (TypeError, ValueError):
        pass
    return fallback


def load_roster() -> tuple[tuple[Pick, ...], list[str]]:
    """(picks, problems). Never raises: broken content leaves the built-in keepers."""
    try:
        from game.content import load_content
    except ImportError:
        return BUILT_IN, []
    content = load_content()
    picks = []
    for cid, ch in content.characters.items():
        colours = getattr(ch, "colours", None) or {}
        get = colours.get if isinstance(colours, dict) else (lambda k, d=None: d)
        power = getattr(ch, "power", None)
        picks.append(Pick(
            id=cid, name=getattr(ch, "name", cid), keeper=dict(ch.keeper_numbers()),
            primary=_colour(get("primary"), (0.85, 0.15, 0.15)),
            secondary=_colour(get("secondary"), (0.1, 0.1, 0.1)),
            power=str(getattr(power, "name", "") or ""), character=ch,
        ))
    return (tuple(picks) or BUILT_IN), list(content.problems)
