"""The longest strings the game ships (names, powers, power-ups, settings rows) and longer
synthetic ones, in every screen's Frame, for the text-fitting tests."""

from __future__ import annotations

from pathlib import Path

import yaml

from game.frame import MenuView, PowerBadge
from game.testing import samples

DATA = Path(__file__).resolve().parents[2] / "data"
SIZES = ((800, 600), (1280, 720), (1920, 1080), (3840, 2160))
SYNTHETIC = "Player 2: Maximilian Wolfeschlegelsteinhausenberger the Third"


def shipped() -> dict[str, list[str]]:
    """Character names, power names and descriptions, power-up names from data/."""
    out: dict[str, list[str]] = {"names": [], "powers": [], "descriptions": [], "powerups": []}
    for path in sorted((DATA / "characters").glob("*.yaml")):
        doc = yaml.safe_load(path.read_text())
        out["names"].append(doc["name"])
        power = doc.get("power") or {}
        out["powers"].append(power.get("name", ""))
        out["descriptions"].append(power.get("description", ""))
    for path in sorted((DATA / "powerups").glob("*.yaml")):
        out["powerups"].append(yaml.safe_load(path.read_text())["name"])
    return out


def longest(strings: list[str]) -> str:
    return max(strings, key=len)


def settings_rows() -> tuple[str, ...]:
    from game.settings import DECLARATIONS

    return tuple(f"{s.help}: {s.default}" for s in DECLARATIONS) + ("Save and back",)


def frames(long: bool) -> list:
    """Every screen once, filled with the longest shipped texts (or longer synthetic ones)."""
    data = shipped()
    name = longest(data["names"])
    side = SYNTHETIC if long else f"Player 2: {name}"
    power = "Extraordinarily Protracted Superpower" if long else longest(data["powers"])
    powerup = "Gigantic Magnetic Gloves of Destiny" if long else longest(data["powerups"])
    toast = f"Power-up {powerup} for {side} (keeper): on"
    names = (side.replace("2", "1"), side)
    out = []
    for scene in samples.SCENES:
        frame = samples.sample_frame(scene, 1.0)
        if frame.hud is not None:
            frame.hud.names = names
            frame.hud.turn = f"Sudden death - {side} to kick"
            frame.hud.toast = toast
        out.append(frame)
    moment = samples.moment_frame(1.0, names=names)
    moment.hud.badges = (PowerBadge(power, 3, "cooling", cooldown=2.4, flash="refused",
                                    flash_age=0.1, reason="cooling down 2.4 s - wait for it"),
                         PowerBadge(power, None, "on", flash="used"))
    moment.hud.banner, moment.hud.banner_detail = "CROSSBAR!", f"{side} hits the crossbar"
    moment.hud.banner_kind = "miss"
    moment.hud.message = "Replay (shoot to skip) - F9 saves the clip"
    out.append(moment)
    aiming = samples.moment_frame(1.0, banner_age=None, names=names)  # no banner: the toast
    aiming.hud.toast = toast
    aiming.hud.badges = moment.hud.badges
    out.append(aiming)
    select = samples.sample_frame("select", 1.0)
    select.menu.items = tuple(data["names"]) + ((SYNTHETIC,) if long else ())
    select.menu.subtitle = f"Player 1: {name} (ready)   CPU hard: {name}"
    select.menu.footer = longest(data["descriptions"])
    out.append(select)
    settings = samples.sample_frame("settings", 1.0)
    settings.menu = MenuView(title="Settings", items=settings_rows(), selected=3,
                             footer="press the new key (Esc keeps the old one)")
    out.append(settings)
    results = samples.sample_frame("results", 1.0)
    results.hud.names = names
    results.menu = MenuView(title=f"{side} wins 5-4", subtitle="decided in sudden death",
                            items=("Continue",), footer="Enter or shoot to continue")
    out.append(results)
    return out
