"""What the pitch screens show about a kick, in one place: the result banner, the scoreboard as it
stands at that moment, the power badges, the power-up toast, the idle countdown and the effects
whose visuals the renderer draws.

The match, the kick replay and the exported clip all build their HUD from these functions, so what
a replay (or a clip of it) shows is what the match showed. Everything here reads the kick, the
rules and the power states without changing them: a view must never alter the next step.
"""

from __future__ import annotations

from game.frame import FLASH_TIME, PowerBadge
from game.match.kick import COUNTDOWN, Kick
from game.timestep import FRAME_DT

# the banner's word per outcome kind; a crossbar is a "post" outcome whose detail says so
BANNERS = {"goal": "GOAL!", "saved": "SAVED!", "post": "POST!", "wide": "WIDE!", "over": "OVER!"}


def banner(kick: Kick, sides) -> tuple[str, str, str]:
    """(word, who did it, "goal" | "miss") once the kick is decided; empty strings before."""
    outcome = kick.outcome
    if not kick.decided or outcome is None:
        return "", "", ""
    kicker, keeper = sides[kick.kicker].name, sides[kick.keeper].name
    detail = str(getattr(outcome, "detail", "") or "")
    word = BANNERS.get(outcome.kind, outcome.kind.upper() + "!")
    if outcome.kind == "goal":
        line = f"{kicker} scores" + (" off the post" if "post" in detail else "")
    elif outcome.kind == "saved":
        line = {"caught": f"Caught by {keeper}", "parried": f"Saved by {keeper}"}.get(
            detail, f"{kicker}'s shot stops short")
    elif outcome.kind == "post":
        if detail == "crossbar":
            word, line = "CROSSBAR!", f"{kicker} hits the bar"
        else:
            line = f"{kicker} hits the {detail or 'post'}"
    elif outcome.kind == "wide":
        line = f"{kicker} misses {detail.replace('wide ', '') or 'wide'}"
    else:
        line = f"{kicker} puts it over the bar"
    return word, line, "goal" if outcome.kind == "goal" else "miss"


def scoreboard(rules, index: int, kick: Kick | None):
    """(score, dots) for the scoreboard while kick number `index` (0-based) is shown: the kicks
    before it, and this one too from the moment it is decided. So the score changes when the
    ball crosses the line, in the match and in its replay alike."""
    pending = None
    if kick is not None and kick.decided and kick.outcome is not None:
        pending = kick.outcome.kind == "goal"
    return rules.board(upto=index, pending=pending)


def badge(power, kick: Kick, side: int) -> PowerBadge | None:
    """One side's power badge: name, uses left, ready / cooling / on / spent / idle (his side
    kicks), and a flash after his last press (started, or refused and why)."""
    if power is None:
        return None
    world = kick.world
    wait = power.cooldown_left(float(world.time))
    left = power.uses_left
    if power.is_active(world):
        status = "on"
    elif left is not None and left <= 0:
        status = "spent"
    elif side != kick.keeper:
        status = "idle"
    else:
        status = "cooling" if wait > 1e-6 else "ready"
    flash, age, reason = "", 0.0, ""
    for step, who, started, why in reversed(kick.presses):
        if who != side:
            continue
        age = (kick.steps - step) * FRAME_DT
        if age < FLASH_TIME:
            flash, reason = ("used", "") if started else ("refused", why)
        break
    return PowerBadge(name=power.power.name, uses_left=left, status=status,
                      cooldown=round(wait, 1) if status == "cooling" else 0.0,
                      flash=flash, flash_age=age if flash else 0.0, reason=reason)


def powerup_line(toast_text: str) -> str:
    """The kick's power-up in words, from its toast: "Power-up Big Gloves for Frost (keeper)",
    ": on" while its effects run ("" without one)."""
    return f"Power-up {toast_text}" if toast_text else ""


def toast(kick: Kick, sides) -> str:
    """The power-up toast's text (its box says POWER-UP above it): "Big Gloves for Frost
    (keeper)", ": on" while its effects run."""
    if kick.powerup is None:
        return ""
    side = kick.powerup_for
    role = "keeper" if side == kick.keeper else "kicker"
    text = f"{kick.powerup.name} for {sides[side].name} ({role})"
    return text + (": on" if kick.powerup_on else "")


def countdown(kick: Kick) -> float | None:
    """Seconds left before an idle kicker's aim or meter is taken for him, in the last COUNTDOWN
    seconds only (None otherwise, and always when timeouts are off)."""
    left = kick.timeout_left
    if left is None or left > COUNTDOWN:
        return None
    return left


def effects(world) -> tuple[tuple[str, ...], float]:
    """The power and power-up effects running on `world` now, for their visuals, and a gust's
    direction along x (-1..1; 0 without a gust). Read from the content runtime's board."""
    from game.content.effects import board_for

    kinds: list[str] = []
    direction = 0.0
    for running in board_for(world).running:
        effect = running.effect
        kind = effect.kind
        if kind == "grow":
            kind = "grow" if float(effect.param("scale")) >= 1.0 else "shrink"
        elif kind == "gust":  # the way the wind blows now, the match's own included
            x = float(getattr(world, "wind", (0.0,))[0])
            direction = max(-1.0, min(1.0, x / 12.0))
        if kind not in kinds:
            kinds.append(kind)
    return tuple(kinds), direction
