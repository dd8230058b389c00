"""The match screen: runs the session, plays sounds for the world's events, shows the HUD.

The moment a kick is decided (the ball over the line, saved, off the post, wide or over) the
result beat starts: the banner, the score on the scoreboard, the crowd, the camera closing in,
the kicker celebrating or slumped. It lasts game.match.kick.RESULT_BEAT (shoot cuts it short
after RESULT_SKIP_AFTER); then the kick ends, its replay plays (when enabled) and the next kick is
set up; when the shootout is decided it goes to the results. Esc / P / a pad's start button, or
the window losing focus, pause it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from game.frame import Frame, HudView
from game.match.session import KickResult, MatchSession, Side
from game.settings import PLAYERS
from game.states import hud
from game.states.backdrop import watch
from game.states.base import State
from game.states.hints import kick_hint
from game.states.pitch import BEHIND_KICKER, debug_overlay, pitch_frame, result_camera

if TYPE_CHECKING:
    from game.states.host import StateHost

EVENT_SOUNDS = {"kick": "kick", "post": "post", "net": "net", "keeper": "kick", "catch": "kick"}
# the crowd at the moment of the decision (the post's clang and the net's swish come with their
# own events, at the moment the ball meets them)
DECISION_SOUNDS = {"goal": "crowd_cheer", "saved": "crowd_groan", "post": "crowd_groan",
                   "wide": "crowd_groan", "over": "crowd_groan"}
# who acts in each phase (the kicker aims and sets the power, the keeper dives in the run-up);
# the hint names that player's own keys (game.states.hints.kick_hint)
PHASE_ACTOR = {"aim": "kicker", "power": "kicker", "runup": "keeper"}


class MatchState(State):
    name = "match"

    def __init__(self, app: StateHost, sides: tuple[Side, Side], picks=None,
                 seed: int | None = None):
        super().__init__(app)
        self.sides = sides
        self.picks = picks
        timeouts = ((8.0, 3.0) if app.settings["game.idle_timeouts"] else (None, None))
        self.session = MatchSession(
            sides, seed=app.next_match_seed() if seed is None else seed,
            preset=app.settings["physics.preset"], power_of=app.power_of,
            powerups=app.powerups, timeouts=timeouts)
        self.waiting = False  # a kick ended and its replay is showing
        self.last: KickResult | None = None
        self.announced = None  # the kick whose decision has been heard
        self.pressed = 0  # special-key presses of this kick already given their sound
        self.app.record.begin_match()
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
        if system & {"back", "pause", "focus_lost"}:
            from game.states.pause import PauseState

            self.app.push(PauseState(self.app, self))
            return
        watch(self.session.kick.world, BEHIND_KICKER, self.app)
        result = self.session.step(controls)
        kick = self.session.kick
        self._sounds(kick)
        if result is None:
            return
        self.last = result
        self.app.record.kick(self.session, result)
        if self.app.settings["game.replays"]:
            from game.states.replay import KickReplay

            self.waiting = True
            self.app.push(KickReplay(self.app, result, self.sides, self.session.rules,
                                     earlier=self.session.results[:-1]))
        else:
            self._next()

    def _sounds(self, kick) -> None:
        """The world's events as they happen, the crowd at the decision, and the special key's
        answer (a shimmer when the power starts, a buzz when it is refused)."""
        for event in getattr(kick.world, "events", ()):
            sound = EVENT_SOUNDS.get(event.kind)
            if sound:
                self.app.audio.play(sound, min(1.0, 0.3 + float(event.speed) / 30.0))
        if kick.decided and self.announced is not kick:
            self.announced = kick
            self.app.audio.play(DECISION_SOUNDS.get(kick.outcome.kind, "crowd_groan"))
        if self.pressed > len(kick.presses):  # a new kick's list
            self.pressed = 0
        for _, _, started, _ in kick.presses[self.pressed:]:
            self.app.audio.play("power" if started else "refused", 0.8)
        self.pressed = len(kick.presses)

    def hud(self) -> HudView:
        rules, kick = self.session.rules, self.session.kick
        kicker = self.sides[kick.kicker].name
        score, dots = hud.scoreboard(rules, kick.setup.index, kick)
        word, detail, kind = hud.banner(kick, self.sides)
        message = "" if word else self.phase_hint(kick)
        turn = f"{kicker} to kick"
        if rules.sudden_death and not rules.finished:
            turn = f"Sudden death: {turn}"
        power = kick.power if kick.phase == "power" else (
            kick.locked_power if kick.phase == "runup" else None)
        countdown = hud.countdown(kick) if self.sides[kick.kicker].cpu is None else None
        toast = hud.toast(kick, self.sides)
        return HudView(score=score, kicks=dots, turn=turn,
                       power=power, spin=kick.spin if kick.struck else 0.0,
                       aim=kick.public_aim, message=message,
                       names=(self.sides[0].name, self.sides[1].name),
                       specials=tuple(self.special_text(side) for side in (0, 1)),
                       powerup=hud.powerup_line(toast),
                       banner=word, banner_detail=detail, banner_kind=kind,
                       banner_age=kick.result_age,
                       badges=tuple(hud.badge(self.session.powers[side], kick, side)
                                    for side in (0, 1)),
                       toast=toast, countdown=countdown)

    def phase_hint(self, kick) -> str:
        """'Player 2: Frost: aim with arrows   spin [/]   Right Shift: start the power': who acts
        now and with which keys. A CPU side acts for itself and gets no hint."""
        actor = PHASE_ACTOR.get(kick.phase)
        if actor is None:
            return ""
        side = kick.kicker if actor == "kicker" else kick.keeper
        if self.sides[side].cpu is not None:
            return ""
        keys = kick_hint(self.app.settings, PLAYERS[side], kick.phase)
        return f"{self.sides[side].name}: {keys}"

    def powerup_text(self) -> str:
        """"Power-up Big Gloves for B (keeper)" while one is in the kick, ": on" while its
        effects run. Reads the kick without changing it."""
        return hud.powerup_line(hud.toast(self.session.kick, self.sides))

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
        camera = result_camera(BEHIND_KICKER, kick)
        frame = pitch_frame("match", kick, self.sides, camera, self.app.content)
        frame.hud = self.hud()
        frame.effects, frame.effect_dir = hud.effects(kick.world)
        frame.debug = debug_overlay(self.app, kick.world, phase=kick.phase,
                                    world_time=round(kick.world.time, 3), steps=kick.steps,
                                    world=self.app.physics_source)
        return frame
