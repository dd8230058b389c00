"""Replays: the kick just taken, in slow motion from behind the goal (skippable), and whole saved
replay files played back (`python main.py --replay FILE`).

A replay re-simulates the kick from its record (setup + inputs) in a fresh world, so what is shown
is the kick itself, bit for bit, not a recording of positions.
"""

from __future__ import annotations

import logging
import time
from typing import TYPE_CHECKING

from game.frame import Frame, HudView
from game.match.session import KickResult, Side, make_replay_world, replay_kick
from game.states import hud
from game.states.backdrop import watch
from game.states.base import State
from game.states.pitch import BEHIND_GOAL, BEHIND_KICKER, debug_overlay, pitch_frame

if TYPE_CHECKING:
    from game.states.host import StateHost

SLOW_MOTION = 2  # frames shown per physics step
FAST_FORWARD = 12  # steps per frame through the aim and the meter (nothing to see there)
SHOWN_AFTER_DECISION = 1.0  # s of world time after the decision (2 s on screen, slowed)
SHOWN_AFTER_STRIKE = 4.0  # s of world time after the strike at most


class ReplayShow:
    """What the kick replay shows, frame by frame, with no app behind it: the game's replay
    screen draws it live and the F9 clip (game.replay_export) encodes the same frames.

    The kick is re-simulated from its record (setup, inputs, the steps where powers started):
    fast forward through the aim and the meter, then slow motion from the run-up (about a second
    on screen before the strike) until SHOWN_AFTER_DECISION after the decision. The scoreboard
    shows the score before the kick and counts it at the crossing, with the match's banner.
    """

    def __init__(self, setup, inputs, activations, sides, rules, *, power_of=None,
                 powerups=None, content=None, world_factory=None):
        self.sides = sides
        self.rules = rules  # game.match.rules.Shootout with this kick's earlier kicks (or more)
        self.index = setup.index
        self.content = content
        self.playback = replay_kick(setup, inputs, activations=activations, power_of=power_of,
                                    world_factory=world_factory or make_replay_world,
                                    powerups=powerups)
        self.kick = next(self.playback)
        self.frames = 0
        self.over = False
        self.events: list = []  # the world's events of the steps advanced in the last frame

    def _advance(self) -> bool:
        try:
            self.kick = next(self.playback)
        except StopIteration:
            return False
        self.events.extend(getattr(self.kick.world, "events", ()))
        return True

    def advance(self) -> bool:
        """One frame on screen (1/60 s); False once the replay is over."""
        self.events = []
        if self.over:
            return False
        kick = self.kick
        if kick.phase in ("aim", "power"):
            for _ in range(FAST_FORWARD):  # spread over frames: a long aim never stalls a frame
                if self.kick.phase not in ("aim", "power") or not self._advance():
                    break
        elif self.frames % SLOW_MOTION == 0 and not self._advance():
            self.over = True
        self.frames += 1
        kick = self.kick
        since = kick.since_strike
        if (kick.decided and kick.result_age > SHOWN_AFTER_DECISION) or (
                since is not None and since > SHOWN_AFTER_STRIKE):
            self.over = True
        return not self.over

    def scoreboard(self):
        return hud.scoreboard(self.rules, self.index, self.kick)

    def frame(self, message: str = "Replay") -> Frame:
        kick = self.kick
        frame = pitch_frame("replay", kick, self.sides, BEHIND_GOAL, self.content)
        score, dots = self.scoreboard()
        word, detail, kind = hud.banner(kick, self.sides)
        frame.hud = HudView(score=score, kicks=dots, message=message, aim=kick.public_aim,
                            names=(self.sides[0].name, self.sides[1].name),
                            banner=word, banner_detail=detail, banner_kind=kind,
                            banner_age=kick.result_age / SLOW_MOTION)
        frame.effects, frame.effect_dir = hud.effects(kick.world)
        return frame


class KickReplay(State):
    """The last kick again (ReplayShow), skippable with shoot; F9 saves it as a clip."""

    name = "replay"

    def __init__(self, app: StateHost, result: KickResult, sides: tuple[Side, Side], rules=None,
                 earlier=()):
        super().__init__(app)
        self.result = result
        self.earlier = tuple(earlier)  # the match's KickResults before this one (for F9)
        self.sides = sides
        if rules is None:  # no match behind it: count only this kick
            from game.match.rules import Shootout

            rules = Shootout(first=result.setup.kicker)
        self.show = ReplayShow(result.setup, result.inputs, result.activations, sides, rules,
                               power_of=app.power_of, powerups=app.powerups,
                               content=getattr(app, "content", None))
        watch(self.kick.world, BEHIND_GOAL, app)
        self.export_problem = ""
        app.record.replay_score(self.show.scoreboard()[0])

    @property
    def kick(self):
        return self.show.kick

    def update(self, controls, system) -> None:
        super().update(controls, system)
        skip = any("shoot" in c.pressed for c in controls) or system & {"confirm", "back"}
        if skip and not self.app.autoplay:
            self.app.pop()
            return
        if "export" in system and not self.app.autoplay:
            self.export()
        going = self.show.advance()
        for event in self.show.events:
            if event.kind in ("post", "net"):
                self.app.audio.play(event.kind, 0.5)
        if not going:
            self.app.pop()

    def export(self) -> None:
        """F9: this kick to an MP4 clip, made by a child process while the game goes on: the
        same frames as this screen (ReplayShow), from the match's kicks so far."""
        running = getattr(self.app, "clip_export", None)
        if running is not None and not running.done:
            return  # one clip at a time; the HUD shows its progress
        from game.media.background_export import BackgroundExport, clips_folder, one_kick_replay

        clip = clips_folder() / time.strftime("kick-%Y%m%d-%H%M%S.mp4")
        replay = one_kick_replay(self.result, self.sides, getattr(self.app, "physics_source", ""),
                                 earlier=self.earlier)
        try:
            self.app.clip_export = BackgroundExport(replay, clip)
        except OSError as exc:
            self.export_problem = f"Export failed: {exc.strerror or exc}"

    def export_status(self) -> str:
        running = getattr(self.app, "clip_export", None)
        if self.export_problem:
            return self.export_problem
        return running.message if running is not None else "F9 to save a clip"

    def view(self) -> Frame:
        running = getattr(self.app, "clip_export", None)
        exporting = running is not None and not running.done
        frame = self.show.frame(f"Replay (shoot to skip) - {self.export_status()}")
        frame.hud.progress = running.fraction if exporting else None
        frame.debug = debug_overlay(self.app, self.kick.world)
        return frame


class ReplayFilePlayback(State):
    """Every kick of a replay file, each from its first input; checks each ends bit-identical."""

    name = "replay"

    def __init__(self, app: StateHost, replay):
        super().__init__(app)
        self.replay = replay
        self.queue = [(m, k) for m in replay.matches for k in m.kicks]
        self.current = -1
        self.kick = None
        self.playback = None
        self._start_next()

    def _start_next(self) -> None:
        """The next kick that can be played. One whose numbers the physics refuses (a keeper
        outside game.physics.keeper.RANGES, say, which `game.replay.load` refuses first) is said
        once, counted as not identical and skipped: the file's other kicks still play, and the
        run ends with exit 2."""
        while True:
            self.current += 1
            if self.current >= len(self.queue):
                self.playback = None
                return
            match, record = self.queue[self.current]
            try:
                self.playback = replay_kick(record.setup, record.inputs,
                                            activations=record.activations,
                                            power_of=self.app.power_of,
                                            powerups=self.app.powerups)
                self.kick = next(self.playback, None)
                return
            except ValueError as exc:  # bad input: the run ends with exit 2 (RunRecord.refused)
                run = self.app.record
                run.refused.append(f"replay kick {self.current + 1} of {len(self.queue)} "
                                   f"cannot be played ({exc}); skipped")
                logging.getLogger(__name__).warning(run.refused[-1])
                run.replayed_kick(match, record, "unplayable", False)

    def update(self, controls, system) -> None:
        super().update(controls, system)
        if "back" in system or self.playback is None:
            self.app.finish_replay_file()
            return
        nxt = next(self.playback, None)
        if nxt is not None:
            self.kick = nxt
            return
        match, record = self.queue[self.current]
        ball = [float(v).hex() for v in self.kick.world.ball_position]
        outcome = self.kick.world.outcome
        kind = outcome.kind if outcome else "wide"
        self.app.record.replayed_kick(match, record, kind,
                                      ball == record.ball_hex and kind == record.outcome)
        self._start_next()

    def view(self) -> Frame:
        if self.kick is None:
            return Frame(scene="replay")
        match, _ = self.queue[min(self.current, len(self.queue) - 1)]
        frame = pitch_frame("replay", self.kick, match.sides, BEHIND_KICKER,
                             getattr(self.app, "content", None))
        frame.hud = HudView(message=f"Replay: kick {self.current + 1} of {len(self.queue)}",
                            aim=self.kick.public_aim,
                            names=(match.sides[0].name, match.sides[1].name))
        frame.debug = debug_overlay(self.app, self.kick.world)
        return frame
