#!/usr/bin/env python3
"""Make every character's intro video: `python tools/make_intros.py [--only ID ...] [--check]`.

Each intro is the character himself, drawn by the game's own renderer (game.render.gl, offscreen:
SDL offscreen + EGL, llvmpipe where there is no GPU) in a real kick of the match's physics: he
stands in his ready stance, the ball is struck, he presses his special as it leaves the boot, and
his power runs with the visual the match draws for it (game.states.hud.effects -> Frame.effects ->
the renderer's effect quads: Titan grows inside his brackets, Frost's ball trails ice, Gale's
gust streaks across, Blitz's speed lines, Velcro's glowing gloves), then he dives and reacts as
in the match. His name and power are captioned over it (pygame's bundled font).

The kick is scripted (the kicker's keys, the keeper's dive and special press, step by step), so
the same content gives the same pictures; the H.264 encode is single-threaded with fixed options,
so a rebuild is byte-identical on the same machine (FFmpeg, x264 and Mesa as here; another
llvmpipe or GPU may round a few pixels differently). The file goes where the YAML's `video:`
field says (data/videos/<id>.mp4 for the shipped five), written through game.media.ClipWriter,
so a cancelled run never leaves a broken video behind. `--check` rebuilds into a temporary
folder and compares bytes with the files there.

3 s at 30 fps, 640x360 (two physics steps a frame: real speed).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from collections import deque
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import numpy as np  # noqa: E402

from game.content import Character, load_content  # noqa: E402
from game.timestep import FRAME_DT  # noqa: E402

SIZE = (640, 360)
FPS = 30
SECONDS = 3.0
LEAD = 0.9  # s of the intro before the strike: the keeper in his ready stance
FADE = 0.4  # s of fade to black at the end, so the cut to the match is soft
CRF = 33  # the crowd and net are fine detail: at 28 an intro was ~600 KB, at 31 up to 533
PRESET = "medium"
# x264 and FFmpeg options that make the same pictures the same bytes: one thread (frame threads
# would still be deterministic in x264, but one thread leaves nothing to chance), no timestamps
# from the clock (MP4's creation time stays unset), and fixed GOP settings.
ENCODER_OPTIONS = {"threads": "1", "g": "90", "bf": "2", "sc_threshold": "0"}


@dataclass(frozen=True)
class Script:
    """The kick an intro plays: where the kicker aims (keys held), how hard (meter), which way
    the keeper dives (keys he holds as he presses shoot, late in the run-up)."""

    aim: tuple[str, ...]
    power: float
    dive: tuple[str, ...]


DEFAULT_SCRIPT = Script(aim=("left", "down"), power=0.3, dive=("left",))  # a low ball, saved
# per power (its first effect's type): a shot that shows it off, checked by the intro tests
SCRIPTS = {
    "speed_burst": Script(aim=("right",), power=0.55, dive=("right",)),  # reaches a hard one
    "gust": Script(aim=("right",), power=0.4, dive=("right",)),  # the gust blows it wide
}


def script_for(character: Character) -> Script:
    power = character.power
    kind = power.effects[0].kind if power is not None and power.effects else ""
    return SCRIPTS.get(kind, DEFAULT_SCRIPT)


def intro_path(character: Character, data_dir: Path) -> Path:
    """Where the character's YAML says its video lives (data/videos/<id>.mp4 by default)."""
    if character.video is not None:
        return Path(character.video)
    return data_dir / "videos" / f"{character.id}.mp4"


def _smooth(t: float) -> float:
    t = min(max(t, 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


def intro_camera(t: float, keeper_x: float):
    """The camera at intro time t: in front of the goal (between it and the penalty mark, so the
    ball flies past it), pushing in slowly and leaning toward the keeper's side."""
    from game.frame import Camera

    k = _smooth(t / SECONDS)
    lean = 0.45 * keeper_x
    eye = (0.6 * lean, 1.25 - 0.1 * k, 7.0 - 1.2 * k)
    return Camera(eye=eye, target=(lean, 0.95, 0.25), fov_y_deg=40.0)


def name_colour(character: Character) -> tuple[float, float, float]:
    """The first of his gloves, shirt, socks and shorts light enough to read over the pitch
    (Frost's navy gloves are not: his sky-blue shirt is), else white."""
    colours = character.colours or {}
    for key in ("gloves", "shirt", "socks", "shorts"):
        if key in colours:
            r, g, b = colours[key]
            if 0.2126 * r + 0.7152 * g + 0.0722 * b >= 0.45:
                return (r, g, b)
    return (1.0, 1.0, 1.0)


class Caption:
    """The character's name and power over the picture: the name slides in from the left, the
    power follows it. Texts are rendered once (pygame's bundled font, the same on every run)."""

    def __init__(self, character: Character, size: tuple[int, int]) -> None:
        import pygame

        pygame.font.init()
        width, height = size
        power = character.power
        self.lines = [self._text(character.name.upper(), height // 6, name_colour(character))]
        if power is not None:
            self.lines.append(self._text(f"POWER: {power.name.upper()}", height // 13,
                                         (1.0, 1.0, 1.0)))
            if power.description:
                self.lines.append(self._text(power.description, height // 18, (0.85, 0.9, 1.0)))
        self.size = size

    @staticmethod
    def _text(text: str, px: int, colour) -> np.ndarray:
        """(h, w, 4) float RGBA of `text` with a dark shadow under it."""
        import pygame

        font = pygame.font.Font(None, px)
        rgb = tuple(int(round(max(0.0, min(1.0, c)) * 255)) for c in colour)
        face = font.render(text, True, rgb)
        shadow = font.render(text, True, (0, 0, 0))
        off = max(2, px // 16)
        w, h = face.get_width() + off, face.get_height() + off
        out = np.zeros((h, w, 4))
        for surface, (dx, dy), alpha in ((shadow, (off, off), 0.8), (face, (0, 0), 1.0)):
            colours = pygame.surfarray.pixels3d(surface).transpose(1, 0, 2) / 255.0
            cover = pygame.surfarray.pixels_alpha(surface).T / 255.0 * alpha
            sh, sw = cover.shape
            region = out[dy:dy + sh, dx:dx + sw]
            region[..., :3] = colours * cover[..., None] + region[..., :3] * (1 - cover[..., None])
            region[..., 3] = cover + region[..., 3] * (1 - cover)
        return out

    def paint(self, image: np.ndarray, t: float) -> np.ndarray:
        """`image` ((h, w, 3) uint8) with the caption as it stands t s into the intro."""
        width, height = self.size
        out = image.astype(np.float64)
        y = int(height * 0.66)
        for i, text in enumerate(self.lines):
            arrive = _smooth((t - 0.15 - 0.25 * i) / 0.6)
            h, w = text.shape[:2]
            x = int(round(height * 0.05 - (1.0 - arrive) * (w + height * 0.05)))
            x0, x1 = max(0, x), min(width, x + w)
            y1 = min(height, y + h)
            if x1 > x0 and arrive > 0.0:
                part = text[:y1 - y, x0 - x:x1 - x]
                alpha = part[..., 3:4] * arrive
                region = out[y:y1, x0:x1]
                region[:] = part[..., :3] * 255.0 * alpha + region * (1.0 - alpha)
            y += h
        return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def intro_kick(character: Character, content):
    """The intro's kick: (Kick, Sides) and a generator stepping it once per physics step with
    the script's keys; the keeper presses his special on the step the ball is struck."""
    from game.input.actions import Controls
    from game.match.kick import KickSetup
    from game.match.session import Side, make_world, power_states, start_kick
    from game.physics.world import Shot

    script = script_for(character)
    colours = character.colours or {}
    keeper = Side(character.name, character.id, keeper=dict(character.keeper_numbers()),
                  primary=tuple(colours.get("shirt", (0.85, 0.15, 0.15))),
                  secondary=tuple(colours.get("gloves", (0.1, 0.1, 0.1))))
    sides = (Side("Kicker", primary=(0.92, 0.92, 0.92), secondary=(0.1, 0.1, 0.1)), keeper)
    setup = KickSetup(index=0, kicker=0, seed=1, keeper=dict(keeper.keeper),
                      powers=(None, character.id))
    kick = start_kick(setup, make_world, power_states(content.power_of, setup.powers))
    shot_type = Shot
    locks_at = 1 + round(script.power / FRAME_DT)  # the meter's second press

    def steps():
        n = 0
        while kick.phase != "done":
            kicker_pressed = frozenset({"shoot"}) if n in (0, locks_at) else frozenset()
            kicker = Controls(frozenset(script.aim) | kicker_pressed, kicker_pressed)
            pressed: set[str] = set()
            if kick.phase == "runup" and kick.phase_time > 0.45 and not kick.dived:
                pressed.add("shoot")
            if kick.strike_step is not None and kick.steps == kick.strike_step:
                pressed.add("special")
            # he holds his dive's keys only as he presses (held all along, he would side-step)
            held = frozenset(script.dive) | pressed if pressed else frozenset()
            kick.step((kicker, Controls(held, frozenset(pressed))), shot_type)
            n += 1
            yield kick

    return kick, sides, steps()


def intro_frames(character: Character, content, draw, seconds: float = SECONDS):
    """The intro's pictures, (h, w, 3) uint8 each, FPS a second: LEAD s before the strike, the
    rest after it; `draw(frame)` is the game's renderer drawing a Frame and reading it back."""
    from game.states import hud
    from game.states.pitch import pitch_frame

    kick, sides, steps = intro_kick(character, content)
    per_frame = max(1, round(1.0 / (FPS * FRAME_DT)))
    total = round(seconds * FPS)
    lead = min(total, round(LEAD * FPS))
    caption = Caption(character, SIZE)
    before: deque[np.ndarray] = deque(maxlen=lead)
    shown = 0
    n = 0

    def picture() -> np.ndarray:
        keeper_x = float(np.mean(np.asarray(kick.world.keeper_capsules)[:, [0, 3]]))
        t = shown / FPS
        frame = pitch_frame("match", kick, sides, intro_camera(t, keeper_x), content)
        frame.effects, frame.effect_dir = hud.effects(kick.world)
        image = caption.paint(draw(frame), t)
        fade = min(1.0, max(0.0, (seconds - t) / FADE))
        if fade < 1.0:
            image = np.rint(image * fade).astype(np.uint8)
        return image

    for _ in steps:
        n += 1
        if n % per_frame:
            continue
        if kick.strike_step is None:  # the stance before the strike: keep the last LEAD s
            before.append(n)
            continue
        break
    # the frames before the strike are drawn again from a fresh kick, now that it is known
    # where the intro starts (the world cannot be rewound)
    start = before[0] if before else n
    kick, sides, steps = intro_kick(character, content)
    n = 0
    for _ in steps:
        n += 1
        if n < start or (n - start) % per_frame:
            continue
        yield picture()
        shown += 1
        if shown >= total:
            return
    while shown < total:  # the kick ended early: hold its last picture
        yield picture()
        shown += 1


def make_intro(character: Character, path: Path, content, draw,
               seconds: float = SECONDS) -> Path:
    """Render and encode one intro to `path` (replaced only when the clip is complete)."""
    from game.media import ClipWriter

    frames = round(seconds * FPS)
    with ClipWriter(path, SIZE, fps=FPS, total_frames=frames, crf=CRF, preset=PRESET,
                    options=ENCODER_OPTIONS) as clip:
        for image in intro_frames(character, content, draw, seconds):
            clip.write(image)
    return path


def offscreen_draw():
    """The game's renderer in an offscreen GL window of the intro's size (the route the GL tests
    and the replay export use); OpenGL must not have been imported before."""
    from game import display_env

    if "OpenGL" not in sys.modules:
        display_env.choose("offscreen")
    from game.replay_export import gl_draw

    return gl_draw(SIZE)


def renderer_draw():
    """A fresh GLRenderer in the current context, so one intro never sees another's state (its
    effect timers, its ball trail): a rebuild of one intro is the same as a rebuild of all."""
    from game.replay_export import context_draw

    return context_draw(SIZE)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", metavar="ID", help="just these character ids")
    parser.add_argument("--data", type=Path, default=ROOT / "data",
                        help="content folder to read characters from (default: data/)")
    parser.add_argument("--check", action="store_true",
                        help="rebuild into a temporary folder and compare bytes with the files")
    args = parser.parse_args(argv)
    content = load_content(base_dir=args.data)
    wanted = args.only or sorted(content.characters)
    unknown = [cid for cid in wanted if cid not in content.characters]
    if unknown:
        print(f"no such character: {', '.join(unknown)} (have: "
              f"{', '.join(sorted(content.characters))})", file=sys.stderr)
        return 2
    offscreen_draw()
    differ = []
    with tempfile.TemporaryDirectory(prefix="intros-") as scratch:
        for cid in wanted:
            character = content.characters[cid]
            target = intro_path(character, args.data)
            path = Path(scratch) / target.name if args.check else target
            make_intro(character, path, content, renderer_draw())
            shown = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
            if args.check:
                same = target.is_file() and target.read_bytes() == path.read_bytes()
                differ += [] if same else [cid]
                print(f"{cid}: {'same bytes as' if same else 'DIFFERS from'} {target}")
            else:
                print(f"{cid}: {shown} ({path.stat().st_size / 1024:.0f} KB)")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
