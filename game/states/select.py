"""Character select: each player moves his own cursor with his own left/right, locks in with
his shoot and unlocks with his special; both cursors are on screen at once.

CPU sides pick at random (seeded) at once, and their pick is shown like a player's. Each side's
panel shows its keeper's numbers as bars (scaled to game.physics.keeper.RANGES) with the numbers
themselves, his power from the YAML, and his body to one fixed scale, so heights compare: both
keepers stand side by side in their panels in the ready stance physics gives a standing keeper,
turning slowly about the vertical (TURN_RATE, the same angle for both). F5
reloads the characters from their YAML files, so a modder sees an edit without restarting.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from game.frame import BodyView, Frame, MenuView, PlayerPick, StatBar
from game.input.actions import Controls
from game.settings import PLAYERS
from game.states.backdrop import Backdrop
from game.states.base import State
from game.states.hints import select_hint, select_hints
from game.states.pitch import body_look, flag_textures
from game.timestep import FRAME_DT

if TYPE_CHECKING:
    from game.states.host import StateHost


def turned(body: BodyView, yaw: float) -> BodyView:
    """`body` turned by `yaw` radians about the vertical through his pelvis (between his hips):
    the capsules are rotated, so what is drawn is still what physics would collide with, and
    `facing` tells the mesh where his front went."""
    caps = np.array(body.capsules, dtype=np.float64)
    names = tuple(body.names)
    hips = [i for i, n in enumerate(names) if n.startswith(("leg", "hip", "thigh"))]
    centre = caps[hips, 0:3].mean(axis=0) if hips else caps[:, 0:3].mean(axis=0)
    c, s = np.cos(yaw), np.sin(yaw)
    for end in (0, 3):  # x' = x cos + z sin, z' = z cos - x sin: +z turns toward +x
        x = caps[:, end] - centre[0]
        z = caps[:, end + 2] - centre[2]
        caps[:, end] = centre[0] + x * c + z * s
        caps[:, end + 2] = centre[2] + z * c - x * s
    return replace(body, capsules=caps, facing=float(body.facing) + float(yaw))

AUTOPLAY_WAIT = 20
TURN_RATE = 0.5  # rad/s the preview keepers turn at: a full turn in about 12.6 s

# the bars in each panel: keeper number, label, unit, decimals
STATS = (("height", "Height", "m", 2), ("reach", "Reach", "m", 2), ("speed", "Speed", "m/s", 1),
         ("dive", "Dive", "m/s", 1), ("reaction", "Reaction", "s", 2))
LOWER_IS_BETTER = {"reaction"}  # a keeper who reacts sooner has the fuller bar


def stat_bars(keeper: dict[str, float]) -> tuple[StatBar, ...]:
    """A keeper's numbers as bars: each value's place in KeeperSpec's range (clamped)."""
    from game.physics.keeper import RANGES

    bars = []
    for key, label, unit, decimals in STATS:
        value = float(keeper[key])
        lo, hi = RANGES[key]
        fraction = min(1.0, max(0.0, (value - lo) / (hi - lo)))
        if key in LOWER_IS_BETTER:
            fraction = 1.0 - fraction
        bars.append(StatBar(label, value, f"{value:.{decimals}f} {unit}", fraction))
    return tuple(bars)


def power_limit(power) -> str:
    """'2 uses a match', 'every 20 s', or both: how often the power may be used."""
    parts = []
    if power.uses is not None:
        parts.append(f"{power.uses} use{'s' if power.uses != 1 else ''} a match")
    if power.cooldown:
        parts.append(f"{power.cooldown:g} s cooldown")
    return ", ".join(parts) or "no limit"


class CharacterSelect(State):
    name = "select"

    def __init__(self, app: StateHost, cpu: tuple[str | None, str | None]):
        super().__init__(app)
        self.cpu = cpu
        roster = app.roster
        rng = np.random.default_rng([app.next_match_seed(peek=True), 7])
        self.choice = [int(rng.integers(len(roster))) if cpu[i] else i % len(roster)
                       for i in range(2)]
        self.locked = [cpu[0] is not None, cpu[1] is not None]
        self.focus = 0 if cpu[0] is None or cpu[1] is not None else 1  # whose pick the intro shows
        self.message = ""
        self.waiting: float | None = None  # how far the match's kernels are, while it waits
        self.backdrop = Backdrop("select", preset=app.settings["physics.preset"])
        self.panel = None  # game.media VideoPlayer looping the highlighted keeper's intro
        self.panel_id = ""
        self._bodies: dict[str, BodyView] = {}  # character id -> its standing keeper

    def update(self, controls: list[Controls], system: frozenset[str]) -> None:
        super().update(controls, system)
        self.backdrop.step(self.app)
        roster = self.app.roster
        if "reload" in system:
            self.app.load_roster()
            roster = self.app.roster
            self.choice = [c % len(roster) for c in self.choice]
            self._bodies.clear()  # a keeper's numbers may have been edited
            self.message = "; ".join(self.app.roster_problems[:3]) or "characters reloaded"
        if "back" in system:
            self.close_panel()
            self.app.pop()
            return
        for i, c in enumerate(controls):
            if self.locked[i]:
                if "special" in c.pressed and self.cpu[i] is None:
                    self.locked[i] = False
                continue
            if "left" in c.pressed:
                self.choice[i] = (self.choice[i] - 1) % len(roster)
                self.focus = i
            if "right" in c.pressed:
                self.choice[i] = (self.choice[i] + 1) % len(roster)
                self.focus = i
            if "shoot" in c.pressed:
                self.locked[i] = True
                self.app.audio.play("kick", 0.5)
                open_ = [j for j in range(2) if not self.locked[j]]
                if open_:  # the intro follows the player still choosing
                    self.focus = open_[0]
        if self.app.autoplay and self.steps >= AUTOPLAY_WAIT:
            self.locked = [True, True]
        if all(self.locked):
            warmup = getattr(self.app, "warmup", None)  # a window's (game.states.loading)
            if warmup is not None and not warmup.done:
                # the match's kernels are still coming: wait here with the progress shown,
                # not frozen inside the match's first step (issue 19)
                self.waiting = warmup.progress()[0]
                self.message = warmup.status()
                return
            if self.waiting is not None:
                self.waiting, self.message = None, ""
            self._start()

    def _start(self) -> None:
        from game.states.match import MatchState

        roster = self.app.roster
        sides = []
        for i in range(2):
            pick = roster[self.choice[i]]
            who = f"Player {i + 1}" + (f" (CPU {self.cpu[i]})" if self.cpu[i] else "")
            sides.append(pick.side(f"{who}: {pick.name}", self.cpu[i]))
        picks = (roster[self.choice[0]], roster[self.choice[1]])

        def match() -> MatchState:
            return MatchState(self.app, (sides[0], sides[1]), picks=picks)

        self.close_panel()
        if self.app.headless or self.app.autoplay:
            self.app.replace(match())  # nobody watching: straight to the kick
            return
        from game.states.intro import IntroState

        self.app.replace(IntroState(self.app, picks, then=match))

    def close_panel(self) -> None:
        if self.panel is not None:
            self.panel.close()
        self.panel, self.panel_id = None, ""

    def panel_view(self, shown):
        """The highlighted keeper's intro, looping in the preview panel (not in headless runs)."""
        if self.app.headless:
            return None
        if shown.id != self.panel_id:
            from game.states.intro import player_for

            self.close_panel()
            self.panel = player_for(shown, lambda: self.steps * FRAME_DT, loop=True)
            self.panel_id = shown.id
        if self.panel is None:
            return None
        self.panel.update()
        return self.panel.view("panel")

    def preview_body(self, pick) -> BodyView | None:
        """The highlighted keeper standing, as physics poses him (game.physics.keeper), sized
        from his character's numbers and in his colours: the preview panel's 3D figure."""
        body = self._bodies.get(pick.id)
        if body is None:
            from game.physics import KeeperSpec
            from game.physics.keeper import PART_NAMES, KeeperBody

            try:
                capsules = KeeperBody(KeeperSpec(**pick.keeper)).capsules.copy()
            except (TypeError, ValueError):  # numbers the physics refuses: no figure, no crash
                return None
            body = BodyView(capsules=capsules, names=PART_NAMES, primary=pick.primary,
                            secondary=pick.secondary, state="stand", label=pick.name,
                            look=body_look(pick.character, pick.primary, pick.secondary))
            self._bodies[pick.id] = body
        return body

    def player_pick(self, i: int) -> PlayerPick:
        """Player i's side of the screen: his cursor, his keeper's numbers and power."""
        pick = self.app.roster[self.choice[i]]
        power = getattr(pick.character, "power", None)
        cpu = self.cpu[i]
        return PlayerPick(
            tag=f"P{i + 1}", who=f"CPU {cpu}" if cpu else f"Player {i + 1}",
            cursor=self.choice[i], character=pick.id, name=pick.name,
            description=getattr(pick.character, "description", ""), locked=self.locked[i],
            height=float(pick.keeper["height"]), stats=stat_bars(pick.keeper),
            power=power.name if power else pick.power,
            power_text=power.description if power else "",
            power_limit=power_limit(power) if power else "",
            hint=select_hint(self.app.settings, PLAYERS[i], cpu=cpu is not None))

    def view(self) -> Frame:
        roster = self.app.roster
        players = tuple(self.player_pick(i) for i in range(2))
        shown = roster[self.choice[self.focus]]
        picks = tuple(roster[c].id for c in self.choice)
        bodies = [self.preview_body(roster[c]) for c in self.choice]  # per player, or none
        yaw = TURN_RATE * self.steps * FRAME_DT
        bodies = [turned(b, yaw) if b is not None else None for b in bodies]
        menu = MenuView(
            title="Choose your keeper", items=tuple(p.name for p in roster),
            selected=self.choice[self.focus], footer=self.message, preview=shown.id,
            progress=self.waiting, picks=picks, players=players, hints=select_hints())
        frame = self.backdrop.dress(Frame(scene="select", keepers=bodies if all(bodies) else [],
                                          menu=menu), flag_textures(self.app.content, picks))
        frame.video_view = self.panel_view(shown)
        if frame.video_view is not None:
            frame.video = frame.video_view.key
        return frame
