"""The window and the main loop. Owns the order of one frame: events, fixed steps, draw, present.

The loop drains an accumulator in fixed 1/60 s steps, at most MAX_STEPS_PER_FRAME per drawn frame
(a slow frame drops the backlog instead of spiralling), and steps only the top state of the stack.
Headless runs advance exactly one step per frame, so they are deterministic. The renderer is handed
in: GLRenderer for a window or a screenshot, NullRenderer for SDL's dummy driver; this module
never imports OpenGL (game.render.window, handed to `App.window` for F11 and the settings
screen, imports it only to read pixels).
"""

from __future__ import annotations

import json
import logging
import time
from argparse import Namespace
from pathlib import Path

import numpy as np
import pygame

from game import settings as settings_module
from game.audio import Audio
from game.input.hub import InputHub
from game.input.script import HEADLESS_FRAME_LIMIT
from game.run_record import RunRecord, memory_mb
from game.settings import PLAYERS, Settings, load_all
from game.timestep import FRAME_DT

MAX_STEPS_PER_FRAME = 4
# the parts of the start to the title's first frame (App.startup_split, `game.bench startup`)
STARTUP_PARTS = ("imports", "content", "kernels", "window", "first_frame")
MAX_FRAME_TIME = 0.25  # s: a longer gap (a debugger, a dragged window) counts as this long
WINDOW_SYNC_S = 0.25  # s between reads of the window's real drawable size
log = logging.getLogger(__name__)


def _report(messages: list[str]) -> None:
    for line in messages:
        log.warning(line)


class FixedSteps:
    """Glenn Fiedler's accumulator: real time in, a whole number of fixed steps out."""

    def __init__(self, dt: float = FRAME_DT, max_steps: int = MAX_STEPS_PER_FRAME):
        self.dt = dt
        self.max_steps = max_steps
        self.accumulator = 0.0
        self.dropped = 0.0  # seconds of backlog thrown away (a slow machine's lost time)

    def advance(self, elapsed: float) -> int:
        self.accumulator += min(max(elapsed, 0.0), MAX_FRAME_TIME)
        steps = min(int(self.accumulator / self.dt + 1e-9), self.max_steps)
        self.accumulator -= steps * self.dt
        if steps == self.max_steps and self.accumulator >= self.dt:
            self.dropped += self.accumulator
            self.accumulator = 0.0
        return steps


class App:
    """The state stack and everything states share: settings, input, audio, roster, summary."""

    def __init__(self, settings: Settings, base: Settings, renderer, *, autoplay: bool = False,
                 kicks: int | None = None, seed: int = 0, headless: bool = False,
                 user_settings: Path | None = None, save_replay: Path | None = None,
                 replay_file=None, started: float | None = None):
        self.settings = settings
        self.base_settings = base
        self.renderer = renderer
        self.autoplay = autoplay
        self.seed = seed
        self.headless = headless
        self.user_settings = user_settings
        self.save_replay_path = save_replay
        self.replay_file = replay_file
        self.clip_export = None  # game.media.background_export.BackgroundExport (F9 in a replay)
        self.started = time.perf_counter() if started is None else started
        self.input = InputHub({p: settings.bindings(p) for p in PLAYERS})
        self.audio = Audio(settings)
        self.stack: list = []
        self.running = True
        self.debug = False
        self.frames = 0
        self.steps = 0
        self.physics_source = ""
        self.roster: tuple = ()
        self.content = None
        self.data_dirs: list[str] = []
        self.roster_problems: list[str] = []
        self.startup_s: float | None = None  # start to the title's first frame presented
        # seconds each part of the start took (STARTUP_PARTS, mark_startup): they add up to it
        self.startup_split: dict[str, float] = dict.fromkeys(STARTUP_PARTS, 0.0)
        self._startup_mark = self.started
        self._menu_reached = False  # the title (or a replay file's playback) is on the stack
        self.startup_cpu_s: float | None = None  # this process's CPU seconds by then
        self.warmup = None  # a window's background kernels (game.states.loading.Warmup)
        self.quit_at_title = False  # --quit-at-title: report the start once the title is up
        self.matches_started = 0
        self.visited: list[str] = []
        self.entries: dict[str, int] = {}
        self.record = RunRecord(kick_target=kicks)  # the summary's kicks and matches
        self.saved_matches: list = []
        self.last_frame_ms = 0.0
        self.fullscreen = bool(settings["window.fullscreen"]) and not headless
        self.window = None  # game.render.window when there is a real window (run() sets it)
        self.keep_replays = True  # a screenshot's shootout must not replace the player's last
        self.focus_lost = False  # the window lost focus since the last step (pauses a match)
        self._window_synced = -WINDOW_SYNC_S  # when sync_window last read the drawable

    # the stack ------------------------------------------------------------------------------
    @property
    def top(self):
        return self.stack[-1]

    def _entered(self, state) -> None:
        if state.name not in self.entries:
            self.visited.append(state.name)
        self.entries[state.name] = self.entries.get(state.name, 0) + 1
        state.enter()

    def push(self, state) -> None:
        self.stack.append(state)
        self._entered(state)

    def pop(self) -> None:
        self.stack.pop()
        if not self.stack:
            self.running = False
            return
        self.top.enter()

    def replace(self, state) -> None:
        self.stack.pop()
        self.push(state)

    def pop_to_menu(self) -> None:
        from game.states.menu import TitleMenu

        while self.stack and not isinstance(self.top, TitleMenu):
            session = getattr(self.stack.pop(), "session", None)
            if session is not None and not session.finished and session.results:
                self.record.match_abandoned(session)
        if not self.stack:
            self.push(TitleMenu(self))
        else:
            self._entered(self.top)

    def quit(self) -> None:
        self.running = False

    # shared services ------------------------------------------------------------------------
    def load_roster(self) -> None:
        """Load (or, the second time, reload) the characters; report real problems on stderr.

        Warnings (a character's video or flag not shipped yet) go to the select screen only.
        """
        from game.states.roster import load_roster

        self.roster, self.content, self.roster_problems, warnings = load_roster(
            self.content, self.data_dirs)
        _report([p for p in self.roster_problems if p not in warnings])

    def power_of(self, character_id: str):
        """The content Power of a character id, or None (no content, no such character)."""
        return self.content.power_of(character_id) if self.content is not None else None

    @property
    def powerups(self) -> dict:
        """The loaded power-ups (id -> content PowerUp) that may appear in a match."""
        return dict(self.content.powerups) if self.content is not None else {}

    def after_loading(self) -> None:
        from game.states.menu import TitleMenu

        if self.replay_file is not None:
            from game.states.replay import ReplayFilePlayback

            self.mark_menu_reached()
            self.replace(ReplayFilePlayback(self, self.replay_file))
        else:
            self.replace(TitleMenu(self))

    def mark_menu_reached(self) -> None:
        """The title (or a replay file's playback) is on the stack: the start ends with the
        next frame presented (frame_presented)."""
        self._menu_reached = True

    def mark_startup(self, part: str) -> float:
        """Until the title is up: the time since the last mark was spent on `part` (one of
        STARTUP_PARTS). Returns the time of this mark."""
        now = time.perf_counter()
        if self.startup_s is not None:
            return now
        self.startup_split[part] = round(self.startup_split.get(part, 0.0)
                                         + now - self._startup_mark, 6)
        self._startup_mark = now
        return now

    def frame_presented(self) -> None:
        """After each frame is shown (flipped; headless: drawn) until the title's first: the
        time since the last mark went on drawing ("first_frame": the loading screen's frames
        and the title's first, with their text atlas and shaders). The title's first frame
        ends the start (startup_s, logged)."""
        if self.startup_s is not None:
            return
        now = self.mark_startup("first_frame")
        if not self._menu_reached:
            return
        self.startup_s = now - self.started
        self.startup_cpu_s = time.process_time()
        self.startup_split = {k: round(v, 3) for k, v in self.startup_split.items()}
        parts = ", ".join(f"{k.replace('_', ' ')} {v:.2f}" for k, v in self.startup_split.items())
        (log.debug if self.headless else log.info)(
            "startup: %.2f s to the title (%s; CPU %.2f s)", self.startup_s, parts,
            self.startup_cpu_s)

    def startup_report(self) -> dict:
        """The start as `--quit-at-title` prints it (and `game.bench startup` reads it): the
        total to the title's first frame, each part (`*_s`, adding up to the total), the CPU
        time, and when the title's kernels were in (a window loads them behind the title)."""
        out = {"total_s": None if self.startup_s is None else round(self.startup_s, 3),
               "cpu_s": None if self.startup_cpu_s is None else round(self.startup_cpu_s, 3)}
        out.update({f"{part}_s": self.startup_split.get(part, 0.0) for part in STARTUP_PARTS})
        warmup = self.warmup
        ready = getattr(warmup, "title_ready_at", None)
        out["title_kernels_s"] = out["total_s"] if warmup is None else (
            None if ready is None else round(ready - self.started, 3))
        done = getattr(warmup, "done_at", None)
        out["kernels_ready_s"] = out["title_kernels_s"] if warmup is None else (
            None if done is None else round(done - self.started, 3))
        watch = getattr(warmup, "watch", None)
        seconds = dict(watch.seconds) if watch is not None else {}
        seconds.update(getattr(warmup, "worker_compiles", {}))  # compiled by its workers
        out["kernels_compiled"] = warmup.compiled() if warmup is not None else None
        # a cold start's workers: {part: [CPU s, s waiting on the other's locks]}
        out["worker_cpu_s"] = {part: list(pair) for part, pair in getattr(
            warmup, "worker_seconds", {}).items()}
        out["slowest_compiles_s"] = dict(sorted(seconds.items(), key=lambda kv: -kv[1])[:5])
        return out

    def next_match_seed(self, peek: bool = False) -> int:
        index = self.matches_started
        if not peek:
            self.matches_started += 1
        return int(np.random.SeedSequence([self.seed, index]).generate_state(1)[0])

    def apply_settings(self, values: dict) -> None:
        """Settings from the settings screen: validated, saved atomically, applied at once."""
        settings, problems = settings_module.merge([(settings_module.nest(values), "settings")])
        _report(problems)
        before = self.settings
        self.settings = settings
        self.input.rebind({p: settings.bindings(p) for p in PLAYERS})
        self.audio.set_volumes(settings)
        self.apply_window(before, settings)
        try:
            path = settings_module.save_user_settings(settings, self.base_settings,
                                                      self.user_settings)
            _report([f"settings saved to {path}"])
        except OSError as exc:
            _report([f"settings could not be saved ({exc}); they last until you quit"])

    # the window -------------------------------------------------------------------------------
    def resize(self, width: int, height: int) -> None:
        """The window's size changed: the renderer draws at the new size from now on.

        With a real window the size drawn at is the drawable's, read back (an event or a
        request says what was asked for; without a window manager that is not what happened).
        """
        if self.window is not None and hasattr(self.window, "drawable_size"):
            width, height = self.window.drawable_size()
        if width > 0 and height > 0 and (width, height) != (
                self.renderer.width, self.renderer.height):
            self.renderer.resize(int(width), int(height))

    def sync_window(self, now: float | None = None) -> None:
        """Called each frame in a window: a few times a second, follow the drawable if it
        changed under us (a window manager finishing a resize after the event; asking GLX
        costs about 0.25 ms under Xvfb, too much for every frame)."""
        now = time.perf_counter() if now is None else now
        if now - self._window_synced < WINDOW_SYNC_S:
            return
        self._window_synced = now
        if self.window is not None and hasattr(self.window, "drawable_size"):
            self.resize(*self.window.drawable_size())

    def toggle_fullscreen(self) -> None:
        """F11: window <-> fullscreen in the same GL context, then draw at the new size."""
        if self.window is None:  # headless or a screenshot: there is no window to change
            return
        self.fullscreen = not self.fullscreen
        self.resize(*self.window.toggle_fullscreen())

    def apply_window(self, before: Settings, after: Settings) -> None:
        """Settings changed on the settings screen: size and fullscreen take effect now."""
        if self.window is None:
            return
        if bool(after["window.fullscreen"]) != self.fullscreen:
            self.toggle_fullscreen()
        size = (after["window.width"], after["window.height"])
        if not self.fullscreen and size != (before["window.width"], before["window.height"]):
            self.resize(*self.window.set_window_size(*size))

    def preview_window(self, values: dict) -> None:
        """The settings screen changed the window size or fullscreen: show it now, unsaved
        (leaving the screen saves it; see apply_settings)."""
        if self.window is None:
            return
        if bool(values["window.fullscreen"]) != self.fullscreen:
            self.toggle_fullscreen()
        if not self.fullscreen:
            self.resize(*self.window.set_window_size(values["window.width"],
                                                     values["window.height"]))

    def debug_numbers(self) -> dict[str, float]:
        stats = getattr(self.renderer, "stats", None)
        return {"frame_ms": round(self.last_frame_ms, 2), "frames": self.frames,
                "draw_calls": int(getattr(stats, "draw_calls", 0)),
                "render_cpu_ms": round(float(getattr(stats, "cpu_ms", 0.0)), 2),
                "memory_mb": round(memory_mb(), 1)}

    # the summary -----------------------------------------------------------------------------
    def end_match(self, session) -> None:
        from game import replay

        self.record.match_ended(session)
        match = replay.match_from_session(session)
        if self.save_replay_path is not None:
            self.saved_matches.append(match)
            self._save_replay(self.save_replay_path, self.saved_matches)
        elif not self.headless and self.keep_replays:
            path = settings_module.user_data_dir() / "replays" / "last.json"
            self._save_replay(path, [match])

    def _save_replay(self, path: Path, matches: list) -> None:
        from game import replay

        try:
            replay.save(replay.Replay(self.physics_source, list(matches)), path)
        except OSError as exc:
            _report([f"{path}: the replay could not be saved ({exc.strerror})"])

    def finish_replay_file(self) -> None:
        self.record.replay_file_played(self.replay_file)
        if self.headless:
            self.quit()
        else:
            self.pop_to_menu()

    def summary(self, mode: str) -> dict:
        record = self.record
        record.memory["end"] = round(memory_mb(), 1)
        out = {
            "mode": mode, "physics": self.physics_source, "states": self.visited,
            "state_entries": self.entries, "kicks": record.kicks, "matches": record.matches,
            "score": record.last_score(), "frames": self.frames, "steps": self.steps,
            "startup_s": None if self.startup_s is None else round(self.startup_s, 3),
            "startup_split": dict(self.startup_split),
            "finite": record.finite, "memory_mb": record.memory, "seed": self.seed,
            # frames on which some text would not fit its box (the renderer lays it out)
            "hud_overflow": int(getattr(self.renderer, "overflow_frames", 0)),
        }
        if record.replay_identical is not None:
            out["replay_identical"] = record.replay_identical
        return out

    # the loop ---------------------------------------------------------------------------------
    def handle(self, event) -> None:
        if event.type == pygame.VIDEORESIZE:
            self.resize(*getattr(event, "size", pygame.display.get_window_size()))
        elif event.type == pygame.WINDOWSIZECHANGED:
            self.resize(getattr(event, "x", 0), getattr(event, "y", 0))
        elif event.type == pygame.WINDOWFOCUSLOST and not self.headless:
            self.focus_lost = True  # the next step tells the top state ("focus_lost")
        self.input.handle(event)
        if self.input.messages:
            _report(self.input.messages)
            self.input.messages.clear()

    def step(self) -> None:
        controls, system = self.input.take()
        if "quit" in system:
            self.running = False
            return
        if "debug" in system:
            self.debug = not self.debug
        if "fullscreen" in system:  # no window (headless, screenshots): nothing to toggle
            self.toggle_fullscreen()
        if self.focus_lost:
            self.focus_lost = False
            system = frozenset(system) | {"focus_lost"}
        self.top.update(controls, system)
        self.steps += 1
        if self.stack:  # finite is the physics' word on every step, in matches and playback
            state = self.top
            kick = getattr(getattr(state, "session", None), "kick", None) or getattr(
                state, "kick", None)
            if not getattr(getattr(kick, "world", None), "finite", True):
                self.record.finite = False

    def frame(self, steps: int) -> None:
        """One drawn frame: the given number of fixed steps, then a draw of the top state."""
        for _ in range(steps):
            self.step()
            if not self.running or not self.stack:
                return  # quit during this frame: nothing more is drawn or counted
        began = time.perf_counter()
        frame = self.top.view()
        if frame.scene == "match" and frame.hud is not None and frame.hud.banner:
            self.record.banner_frames += 1
        self.renderer.draw(frame)
        self.last_frame_ms = (time.perf_counter() - began) * 1000
        self.frames += 1


def make_renderer(route: str, width: int, height: int):
    """NullRenderer under the dummy driver, GLRenderer otherwise (an import error is real)."""
    if route == "dummy":
        from game.render.null import NullRenderer

        return NullRenderer(width, height)
    from game.render.gl import GLRenderer

    return GLRenderer(width, height)


def screenshot_state(app: App, name: str):
    """A state to photograph: menus as they open, a match, pause or replay mid-kick, the
    results of a whole shootout (CPU players)."""
    from game.states.match import MatchState
    from game.states.menu import TitleMenu
    from game.states.replay import KickReplay
    from game.states.select import CharacterSelect

    app.load_roster()
    app.physics_source = "screenshot"
    app.keep_replays = False
    if name == "menu":
        return TitleMenu(app)
    if name == "select":
        return CharacterSelect(app, cpu=(None, "normal"))
    if name == "settings":
        from game.states.settings_menu import SettingsMenu

        return SettingsMenu(app)
    roster = app.roster
    a, b = roster[0], roster[1 % len(roster)]
    sides = (a.side(f"CPU ({a.name})", "hard"), b.side(f"CPU ({b.name})", "hard"))
    match = MatchState(app, sides, picks=(a, b), seed=app.seed)
    from game.input.actions import Controls

    idle = [Controls(), Controls()]
    if name in ("match", "pause"):
        kick = match.session.kick
        while not kick.struck and kick.steps < 60 * 20:
            match.session.step(idle)
        for _ in range(12):  # the ball in flight
            match.session.step(idle)
        if name == "pause":
            from game.states.pause import PauseState

            return PauseState(app, match)
        return match
    if name == "results":  # a whole CPU shootout, played to its end
        from game.states.results import ResultsState

        while not match.session.finished:
            if match.session.step(idle) is not None and not match.session.finished:
                match.session.next_kick()
        return ResultsState(app, match.session)
    while match.session.step(idle) is None:
        pass
    replay = KickReplay(app, match.session.results[-1], sides)
    while not replay.kick.struck and replay.show._advance():
        pass
    for _ in range(10):
        replay.show._advance()
    return replay


def run(args: Namespace, route: str) -> int:
    started = getattr(args, "started", None)
    entered = time.perf_counter()  # everything before this was imports
    user_path = Path(args.user_settings) if getattr(args, "user_settings", None) else None
    settings, base, messages = load_all(Path(args.config) if args.config else None, user_path)
    _report(messages)
    settings_read = time.perf_counter()
    data = settings_module.user_data_dir()  # what killed writers left: F9 clips, the last replay
    settings_module.sweep_partial_clips(data / "clips")
    settings_module.sweep_temporary_files(data / "replays" / "last.json")
    width, height = args.size or (settings["window.width"], settings["window.height"])
    fullscreen = settings["window.fullscreen"] if args.fullscreen is None else args.fullscreen
    headless = route == "dummy"
    if args.screenshot or headless:
        fullscreen = False

    replay_file = None
    if getattr(args, "replay", None):
        from game import replay

        try:
            replay_file = replay.load(Path(args.replay))
        except replay.ReplayError as exc:
            _report([str(exc)])
            return 2
    script = None
    if getattr(args, "script", None):
        from game.input import script as script_module

        try:
            script = script_module.ScriptPlayer(script_module.load(Path(args.script)))
        except script_module.ScriptError as exc:
            _report([str(exc)])
            return 2

    pygame.init()
    try:
        if headless:
            pygame.display.set_mode((width, height))
        else:
            from game.render.window import open_window

            try:
                open_window(width, height, fullscreen=fullscreen, vsync=settings["window.vsync"])
            except pygame.error as exc:
                log.error("cannot open an OpenGL 3.3 window: %s", exc)
                return 1
            width, height = pygame.display.get_window_size()
        renderer = make_renderer(route, width, height)
        app = App(settings, base, renderer, autoplay=bool(getattr(args, "autoplay", False)),
                  kicks=getattr(args, "kicks", None), seed=getattr(args, "seed", 0) or 0,
                  headless=headless, user_settings=user_path,
                  save_replay=Path(args.save_replay) if getattr(args, "save_replay", None)
                  else None, replay_file=replay_file, started=started)
        app.data_dirs = list(getattr(args, "data", None) or [])
        app.quit_at_title = bool(getattr(args, "quit_at_title", False))
        app.startup_split["imports"] = round(entered - app.started, 6)
        app.startup_split["content"] = round(settings_read - entered, 6)  # the settings
        app._startup_mark = settings_read
        app.mark_startup("window")  # pygame, the window, its GL context and the renderer
        if route == "window":
            from game.render import window

            app.window = window
            app.fullscreen = bool(fullscreen)
            # a swap that keeps the back buffer lets a still camera redraw only what moved
            renderer.kept_back_buffer = window.back_buffer_kept()
        if args.screenshot:
            return _screenshot(app, args, width, height)
        from game.states.loading import LoadingState

        app.push(LoadingState(app))
        if headless:
            return _run_headless(app, script, args)
        return _run_window(app)
    finally:
        pygame.quit()


def _screenshot(app: App, args: Namespace, width: int, height: int) -> int:
    from game.render.window import read_pixels, save_png

    state = screenshot_state(app, getattr(args, "state", None) or "match")
    app.push(state)
    for _ in range(args.frames):
        if not app.stack or app.top is not state:  # it ended (a replay runs out): keep its
            break  # last picture rather than photograph whatever came after it
        app.frame(1)
    if not app.stack or app.top is not state:
        app.renderer.draw(state.view())
    path = save_png(read_pixels(width, height), args.screenshot)
    print(f"shootout: wrote {path} ({width}x{height})")
    return 0


def _run_headless(app: App, script, args: Namespace) -> int:
    clock = FixedSteps()
    mode = "replay" if app.replay_file else "script" if script else "autoplay" if app.autoplay \
        else "idle"
    if mode == "idle" and not app.quit_at_title:
        _report(["--headless needs --autoplay, --script FILE or --replay FILE"])
        return 2
    while app.running and app.stack:
        if script is not None:
            if script.finished(app.frames):
                break
            script.post(app.frames)
        for event in pygame.event.get():
            app.handle(event)
        app.frame(clock.advance(FRAME_DT))
        app.frame_presented()
        if app.quit_at_title and app.startup_s is not None:
            break
        if app.frames >= HEADLESS_FRAME_LIMIT:
            _report([f"stopped after {app.frames} frames: the run did not end by itself"])
            break
    app.audio.close()
    print(json.dumps(app.startup_report() if app.quit_at_title else app.summary(mode)))
    return 3 if not app.record.finite else 2 if app.record.refused else 0


def _run_window(app: App) -> int:
    clock = FixedSteps()
    cap = pygame.time.Clock()
    last = time.perf_counter()
    while app.running and app.stack:
        for event in pygame.event.get():
            app.handle(event)
        now = time.perf_counter()
        app.sync_window(now)
        app.frame(clock.advance(now - last))
        last = now
        pygame.display.flip()
        app.frame_presented()
        if app.quit_at_title and app.startup_s is not None and (
                app.warmup is None or app.warmup.done):
            break  # the title is up and every kernel is in: what `game.bench startup` times
        fps = app.settings["window.frame_cap"]
        if app.warmup is not None:  # a cold start's workers get the cores the frames spare
            fps = app.warmup.frame_cap(fps)
        if fps:
            cap.tick(fps)
    if app.warmup is not None:
        app.warmup.stop_workers()  # quitting during a cold start: no compiler outlives the game
    app.audio.close()
    if app.quit_at_title:
        print(json.dumps(app.startup_report()))
    return 0
