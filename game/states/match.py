"""The match screen: runs the session, plays sounds for the world's events, shows the HUD.

After each kick it pushes a short replay (when enabled), then sets up the next kick; when the
shootout is decided it goes to the results. Esc / P / a pad's start button pause it.
"""

from __future__ import annotations

from game.frame import Frame, HudView
from game.match.session import KickResult, MatchSession, Side
from game.states.backdrop import watch
from game.states.base import State
from game.states.scene import BEHIND_KICKER, debug_overlay, pitch_frame

EVENT_SOUNDS = {"kick": "kick", "post": "post", "net": "net", "keeper": "kick", "catch": "kick"}
OUTCOME_WORDS = {"goal": "GOAL!", "saved": "Saved!", "post": "Off the post!", "wide": "Wide!",
                 "over": "Over the bar!"}
PHASE_HINTS = {
    "aim": "{kicker}: aim (direction keys, spin keys), shoot to start the meter",
    "power": "{kicker}: shoot again to set the power",
    "runup": "{keeper}: dive now (direction + shoot)",
    "flight": "",
}


class MatchState(State):
    name = "match"

    def __init__(self, app, sides: tuple[Side, Side], picks=None, seed: int | None = None):
        super().__init__(app)
        self.sides = sides
        self.picks = picks
        self.session = MatchSession(
            sides, seed=app.next_match_seed() if seed is None else seed,
            preset=app.settings["physics.preset"], power_of=app.power_of,
            powerups=app.powerups)
        self.waiting = False  # a kick ended and its replay is showing
        self.last: KickResult | None = None
        self.app.begin_match(self.session)
        self.app.audio.play("whistle")

    def enter(self) -> None:
        if self.waiting:
            self.waiting = False
            self._next()

    def _next(self) -> None:
        if self.session.finished:
            from game.states.results import ResultsState

            self.app.replace(ResultsState(self.app, self.session))
            return
        self.session.next_kick()
        self.app.audio.play("whistle", 0.6)

    def update(self, controls, system) -> None:
        super().update(controls, system)
        if system & {"back", "pause"}:
            from game.states.pause import PauseState

            self.app.push(PauseState(self.app, self))
            return
        watch(self.session.kick.world, BEHIND_KICKER, self.app)
        result = self.session.step(controls)
        kick = self.session.kick
        for event in getattr(kick.world, "events", ()):
            sound = EVENT_SOUNDS.get(event.kind)
            if sound:
                self.app.audio.play(sound, min(1.0, 0.3 + float(event.speed) / 30.0))
        if result is None:
            return
        self.last = result
        self.app.record_kick(self.session, result)
        self.app.audio.play("crowd_cheer" if result.scored else "crowd_groan")
        if self.app.settings["game.replays"]:
            from game.states.replay import KickReplay

            self.waiting = True
            self.app.push(KickReplay(self.app, result, self.sides))
        else:
            self._next()

    def hud(self) -> HudView:
        rules, kick = self.session.rules, self.session.kick
        kicker, keeper = self.sides[kick.kicker].name, self.sides[kick.keeper].name
        if kick.phase == "done" and self.last is not None:
            message = OUTCOME_WORDS.get(self.last.outcome, self.last.outcome)
        else:
            message = PHASE_HINTS[kick.phase].format(kicker=kicker, keeper=keeper)
        powerup = self.powerup_text()
        if powerup and kick.phase == "aim":
            message = f"{powerup}! {message}"
        if rules.sudden_death and not rules.finished:
            message = ("Sudden death. " + message).strip()
        power = kick.power if kick.phase == "power" else (
            kick.locked_power if kick.phase == "runup" else None)
        return HudView(score=rules.score, kicks=rules.dots(), turn=f"{kicker} to kick",
                       power=power, spin=kick.spin if kick.struck else 0.0,
                       aim=kick.public_aim, message=message,
                       names=(self.sides[0].name, self.sides[1].name),
                       specials=tuple(self.special_text(side) for side in (0, 1)),
                       powerup=powerup)

    def powerup_text(self) -> str:
        """"Power-up Big Gloves for B (keeper)" while one is in the kick, ": on" while its
        effects run. Reads the kick without changing it."""
        kick = self.session.kick
        if kick.powerup is None:
            return ""
        side = kick.powerup_for
        role = "keeper" if side == kick.keeper else "kicker"
        text = f"Power-up {kick.powerup.name} for {self.sides[side].name} ({role})"
        return text + (": on" if kick.powerup_on else "")

    def special_text(self, side: int) -> str:
        """"Colossus: 2 left" for the HUD. Reads the power's state without advancing it: a view
        must never change what the next step computes."""
        power = self.session.powers[side]
        if power is None:
            return ""
        name = power.power.name
        if power.is_active(self.session.kick.world):
            return f"{name}: on"
        left = power.uses_left
        return f"{name}: {'unlimited' if left is None else f'{left} left'}"

    def view(self) -> Frame:
        kick = self.session.kick
        frame = pitch_frame("match", kick, self.sides, BEHIND_KICKER, self.app.content)
        frame.hud = self.hud()
        frame.debug = debug_overlay(self.app, kick.world, phase=kick.phase,
                                    world_time=round(kick.world.time, 3), steps=kick.steps,
                                    world=self.app.physics_source)
        return frame
