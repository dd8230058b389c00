"""Helpers for the content tests: content folders built in tmp_path, a small fake world.

The fake world has exactly the hooks docs/ARCHITECTURE.md promises on `game.physics.MatchWorld`
(plus a ball that moves, so a slowed ball can be seen), so the runtime is tested on the seam it
is written against.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from game.content import DATA_DIR
from game.timestep import FRAME_DT


class FakeWorld:
    """The power hooks of a MatchWorld and a clock; the ball flies at a constant velocity."""

    def __init__(self) -> None:
        self.time = 0.0
        self.keeper_scale = 1.0
        self.keeper_speed_factor = 1.0
        self.ball_time_scale = 1.0
        self.catch_speed = 6.0
        self.wind = (1.0, 0.0, 0.5)
        self.gust = 0.25
        self.ball_position = [0.0, 0.11, 11.0]
        self.ball_velocity = (0.0, 0.0, -20.0)

    def set_wind(self, u, gust: float = 0.0) -> None:
        self.wind = tuple(float(x) for x in u)
        self.gust = float(gust)

    def step(self) -> None:
        for i in range(3):
            self.ball_position[i] += self.ball_velocity[i] * FRAME_DT * self.ball_time_scale
        self.time += FRAME_DT

    def reset(self) -> None:
        self.time = 0.0


def make_content_folder(root: Path, characters=("titan", "blitz", "frost", "gale", "velcro"),
                        powerups=("big_gloves",), media: bool = True) -> Path:
    """A content folder with copies of shipped files, stand-in media files they name and the
    real models (a stand-in .glb would be a bad model)."""
    for sub, names in (("characters", characters), ("powerups", powerups)):
        (root / sub).mkdir(parents=True, exist_ok=True)
        for name in names:
            shutil.copy(DATA_DIR / sub / f"{name}.yaml", root / sub / f"{name}.yaml")
    if media:
        (root / "videos").mkdir(exist_ok=True)
        (root / "textures").mkdir(exist_ok=True)
        for name in characters:
            (root / "videos" / f"{name}.mp4").write_bytes(b"stand-in")
            (root / "textures" / f"flag_{name}.png").write_bytes(b"stand-in")
        (root / "models").mkdir(exist_ok=True)
        for name in characters:
            shutil.copy(DATA_DIR / "models" / f"{name}.glb", root / "models" / f"{name}.glb")
    return root


def edit(path: Path, old: str, new: str) -> int:
    """Replace `old` once in a file; the 1-based line where it was (so tests know the line)."""
    text = path.read_text()
    assert text.count(old) == 1, f"{old!r} must occur once in {path}"
    line = text[: text.index(old)].count("\n") + 1
    path.write_text(text.replace(old, new))
    return line
