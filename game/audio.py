"""Sound: kick, post, net, whistle and the crowd, from the WAVs that tools/make_sounds.py makes.

No audio device (or a mixer that will not start) means the game plays silently and says so once;
nothing else in the game needs to know. Volumes come from the audio.* settings.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

SOUNDS_DIR = Path(__file__).resolve().parent.parent / "data" / "sounds"
NAMES = ("kick", "post", "net", "whistle", "crowd", "crowd_cheer", "crowd_groan", "power",
         "refused")


def _warn(line: str) -> None:
    logging.getLogger(__name__).warning(line)


class Audio:
    def __init__(self, settings: Mapping[str, Any], sounds_dir: Path = SOUNDS_DIR,
                 report: Callable[[str], None] = _warn):
        self.sounds_dir = Path(sounds_dir)
        self.report = report
        self.sounds: dict[str, Any] = {}
        self.silent = False
        self.loaded = False
        self.played: list[str] = []  # names asked for, also while silent (tests read it)
        self.set_volumes(settings)

    def set_volumes(self, settings: Mapping[str, Any]) -> None:
        master = float(settings["audio.master_volume"])
        self.effects = master * float(settings["audio.effects_volume"])
        self.crowd = master * float(settings["audio.crowd_volume"])
        loop = self.sounds.get("crowd")
        if loop is not None:
            loop.set_volume(self.crowd)

    def load(self) -> None:
        """Start the mixer and load every sound; on any failure, go silent with one message."""
        if self.loaded:
            return
        self.loaded = True
        import pygame

        try:
            pygame.mixer.init(frequency=22050, size=-16, channels=1, buffer=512)
        except pygame.error as exc:
            self.silent = True
            self.report(f"no audio device ({exc}); playing without sound")
            return
        missing = []
        for name in NAMES:
            path = self.sounds_dir / f"{name}.wav"
            try:
                self.sounds[name] = pygame.mixer.Sound(str(path))
            except (pygame.error, FileNotFoundError):
                missing.append(path.name)
        if missing:
            self.report(f"{self.sounds_dir}: cannot load {', '.join(missing)} "
                        "(run python tools/make_sounds.py); those stay silent")
        loop = self.sounds.get("crowd")
        if loop is not None:
            loop.set_volume(self.crowd)
            loop.play(loops=-1)

    def play(self, name: str, volume: float = 1.0) -> None:
        self.played.append(name)
        if len(self.played) > 256:  # a soak run must not grow this without bound
            del self.played[:128]
        sound = self.sounds.get(name)
        if self.silent or sound is None:
            return
        scale = self.crowd if name.startswith("crowd") else self.effects
        channel = sound.play()
        if channel is not None:
            channel.set_volume(max(0.0, min(1.0, volume * scale)))

    def close(self) -> None:
        if self.loaded and not self.silent:
            import pygame

            pygame.mixer.quit()
