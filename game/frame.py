"""The plain description of one frame that a state hands the renderer.

This is the only thing that crosses from game logic to drawing: numbers, numpy arrays (views of the
physics buffers, not copies), strings. No OpenGL, no pygame surfaces. The GL renderer draws it, the
null renderer counts it, tests inspect it.

World coordinates (shared with game.physics): metres; x to the kicker's right along the goal line
(posts at x = +-3.66), y up (ground at y = 0), z from the goal line toward the penalty mark
(goal line z = 0, penalty mark z = 11, the net behind the goal at z < 0).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # a name for the type checker only: frame imports no game package at run time
    from game.physics.scene_world import CrowdMode


@dataclass
class Camera:
    eye: tuple[float, float, float] = (0.0, 1.7, 17.0)
    target: tuple[float, float, float] = (0.0, 1.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_y_deg: float = 40.0


@dataclass
class BallView:
    position: np.ndarray  # (3,)
    orientation: np.ndarray  # (3, 3) rotation matrix, turns with the spin
    radius: float = 0.11


@dataclass(frozen=True)
class BodyLook:
    """How a character looks, from his YAML (game.states.pitch.body_look): build and kit.

    Colours are (r, g, b) in 0..1. bulk widens the drawn body (1.0 hugs the physics capsules,
    never narrower: the ball must not pass through what you see). hair: short | long | bald |
    mohawk; headgear: none | cap | headband | beanie. model: the character's glTF body
    (game.content.models.Model: plain numpy arrays, hashed by identity), drawn instead of the
    generated one on the parts it has joints for; None: the generated body.
    """

    shirt: tuple[float, float, float] = (0.85, 0.15, 0.15)
    shorts: tuple[float, float, float] = (0.1, 0.1, 0.1)
    socks: tuple[float, float, float] = (0.85, 0.15, 0.15)
    gloves: tuple[float, float, float] = (0.1, 0.1, 0.1)
    skin: tuple[float, float, float] = (0.86, 0.66, 0.52)
    hair_colour: tuple[float, float, float] = (0.16, 0.1, 0.06)
    hair: str = "short"
    headgear: str = "none"
    bulk: float = 1.0
    model: object | None = None


@dataclass
class BodyView:
    """A posed body as the physics collides with it: capsules and spheres in world space.

    capsules: (K, 7) rows of ax, ay, az, bx, by, bz, radius (a sphere is a capsule with a == b).
    names: a part name per row, physics' names (game.physics.keeper.PART_NAMES: "head", "torso",
    "arm_l", ...), for colouring and tests.
    """

    capsules: np.ndarray
    names: tuple[str, ...]
    primary: tuple[float, float, float]  # shirt colour, 0..1
    secondary: tuple[float, float, float]  # gloves, shorts
    state: str = "stand"  # stand, step_left, step_right, dive_left, dive_right, jump
    label: str = ""
    look: BodyLook | None = None  # None: the kit from primary / secondary
    # once the kick is decided: "celebrate" (a save or a miss) or "slump" (a goal); "" before;
    # mood_age: s since the decision. The capsules already show it (physics plays the keeper's
    # clips, game.anim.keeper): this is for whoever reads the frame, not for posing
    mood: str = ""
    mood_age: float = 0.0
    # radians about y the body has been turned by (0: facing +z, the kicker, as physics poses a
    # keeper; character select turns its preview). The capsules are already turned; this tells
    # the mesh which way is his front.
    facing: float = 0.0


@dataclass
class KickerView:
    position: tuple[float, float, float]
    facing: float  # radians about y; 0 faces -z (toward the goal)
    run_up: float  # 0 at the start of the run-up, 1 when the foot meets the ball
    primary: tuple[float, float, float] = (0.8, 0.1, 0.1)
    # once the kick is decided: "celebrate" (arms up) or "slump" (head down); "" before
    mood: str = ""
    look: BodyLook | None = None  # the kicker's build and kit (None: primary, white shorts)
    # which clip his legs play (game.anim.kicker.motion): "" by run_up (run-up, strike,
    # follow-through), "walk_away" (run_up counts his strides off), "stand"; mood_age: s since
    # his mood began
    action: str = ""
    mood_age: float = 0.0


@dataclass
class ClothView:
    """A cloth's nodes this frame. positions is a view of the physics array, updated in place."""

    name: str  # "net", "flag_left", "flag_right"
    positions: np.ndarray  # (N, 3) float64
    triangles: np.ndarray  # (T, 3) int32, constant for the cloth's life
    uvs: np.ndarray | None = None  # (N, 2) float32, for textured flags
    texture: str | None = None  # path relative to data/, e.g. "textures/flag_red.png"
    colour: tuple[float, float, float] = (0.95, 0.95, 0.95)


FLASH_TIME = 0.8  # s a power badge flashes after a press (used or refused)


@dataclass
class PowerBadge:
    """One player's special power as the match HUD shows it (a badge by that side's name)."""

    name: str  # the power's name from the character's YAML
    uses_left: int | None  # None: unlimited
    status: str = "ready"  # "ready" | "cooling" | "on" | "spent" | "idle" (not this kick's keeper)
    cooldown: float = 0.0  # s until it can be used again while "cooling"
    flash: str = ""  # "used" | "refused" for a short while after a press, else ""
    flash_age: float = 0.0  # s since that press (the flash fades over FLASH_TIME)
    reason: str = ""  # why a refused press was refused ("no uses left", "cooling down 2.1 s")


@dataclass
class HudView:
    score: tuple[int, int] = (0, 0)
    kicks: tuple[tuple[str, ...], tuple[str, ...]] = ((), ())  # "goal" / "miss" per kick taken
    turn: str = ""  # "Player 1 to kick"
    power: float | None = None  # 0..1 while the meter runs, else None
    spin: float = 0.0  # -1..1
    aim: tuple[float, float] | None = None  # shown only once the ball is struck (fair play)
    message: str = ""
    names: tuple[str, str] = ("Player 1", "Player 2")
    specials: tuple[str, str] = ("", "")  # per side: the keeper's power and whether it is left
    powerup: str = ""  # the kick's power-up and whom it is for ("...: on" while it runs)
    progress: float | None = None  # 0..1 while a clip export runs (drawn as a bar), else None
    # the result beat after a kick (game.states.match): a large banner and who did it
    banner: str = ""  # "GOAL!" | "SAVED!" | "POST!" | "CROSSBAR!" | "WIDE!" | "OVER!" or ""
    banner_detail: str = ""  # "Titan scores" / "Saved by Frost" / ...
    banner_kind: str = ""  # "goal" | "miss": the banner's colour
    banner_age: float = 0.0  # s since the banner appeared (for its entrance animation)
    badges: tuple[PowerBadge | None, PowerBadge | None] = (None, None)  # per side
    toast: str = ""  # a power-up announcement, drawn in its own box (not in `message`)
    countdown: float | None = None  # s left before an idle player's kick is taken (last 3 s)


@dataclass
class StatBar:
    """One of a keeper's numbers as character select shows it: a bar and the number itself."""

    label: str  # "Height"
    value: float  # the number in the character's YAML (2.04)
    text: str  # the number with its unit, as drawn beside the bar ("2.04 m")
    fraction: float  # 0..1: where the value sits in game.physics.keeper.RANGES; reaction is
    #                   turned round (a quicker keeper has the fuller bar)


@dataclass
class PlayerPick:
    """One player's side of character select: his cursor, his keeper, its stats and power."""

    tag: str  # "P1" / "P2": the cursor's label, drawn in the player's colour
    who: str  # "Player 1" or "CPU normal"
    cursor: int  # index in MenuView.items of the keeper his cursor is on
    character: str  # that keeper's id (flag textures/flag_<id>.png)
    name: str
    description: str = ""  # the character's one line from the YAML
    locked: bool = False
    height: float = 1.88  # m: the preview draws the body to one fixed scale for both players
    stats: tuple[StatBar, ...] = ()
    power: str = ""  # the power's name from the YAML
    power_text: str = ""  # its description
    power_limit: str = ""  # "2 uses a match", "every 20 s", ...
    hint: str = ""  # this player's keys ("A/D: choose   Left Shift: lock   ...")


@dataclass
class MenuView:
    title: str
    items: tuple[str, ...] = ()
    selected: int = 0
    subtitle: str = ""
    footer: str = ""
    preview: str | None = None  # character id shown in a preview panel (character select)
    progress: float | None = None  # 0..1: a progress bar (the loading screen)
    picks: tuple[str, ...] = ()  # per player: the character id each has on (character select)
    players: tuple[PlayerPick, ...] = ()  # character select: each player's cursor and keeper
    hints: str = ""  # the keys this screen answers to, drawn along the bottom of the screen


@dataclass
class VideoView:
    """A video on screen this frame: the picture due now, from game.media.VideoPlayer.view().

    The renderer keeps one texture per `key` and uploads `image` only when `serial` changes
    (game.render.video_texture.VideoTexture.show_view does exactly that).
    """

    key: str  # the video's path; a title card stands in under the same key
    image: np.ndarray  # (h, w, 3) uint8, top row first; never changed in place
    serial: int  # goes up each time `image` is a new picture
    placement: str = "full"  # "full" (intro before a match) or "panel" (character select)


@dataclass
class Frame:
    """Everything drawn in one frame. Fields a scene does not use stay None / empty."""

    scene: str  # "menu", "select", "match", "replay", "results", "settings", ...
    camera: Camera = field(default_factory=Camera)
    ball: BallView | None = None
    keepers: list[BodyView] = field(default_factory=list)
    kicker: KickerView | None = None
    cloths: list[ClothView] = field(default_factory=list)
    hud: HudView | None = None
    menu: MenuView | None = None
    overlay: MenuView | None = None  # pause layer drawn over the scene
    video: str | None = None  # path of a video playing full screen or in a panel
    video_view: VideoView | None = None  # that video's current picture
    debug: dict[str, float | str] | None = None  # F3 overlay numbers
    wind: tuple[float, float, float] = (0.0, 0.0, 0.0)
    time: float = 0.0
    crowd: CrowdMode = "idle"  # the scene's crowd animation (data/scenes/)
    # power and power-up effects running now, for their visuals (one place draws them:
    # game.render): "slow_ball", "gust", "sticky_gloves", "grow", "shrink", "speed_burst"
    effects: tuple[str, ...] = ()
    effect_dir: float = 0.0  # a gust's direction along x (-1 .. 1), for its wind streaks
