"""Running the real commands on hostile input: each run is a subprocess with its own time bound.

A run that hangs (a FIFO read, an alias bomb, a match that never ends) fails by its own
`timeout`, which is the test's time bound; nothing here times anything else.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
CORPUS = Path(__file__).resolve().parent / "corpus"


def run(args: list[str], home: Path, timeout: float = 120, stdin: str | None = None
        ) -> subprocess.CompletedProcess:
    """`python ARGS` from the project root with its own config and data folders; the run must
    end within `timeout` seconds and never print a traceback."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("SDL_VIDEODRIVER", "PYOPENGL_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY")}
    env["XDG_CONFIG_HOME"] = str(home / "config")
    env["XDG_DATA_HOME"] = str(home / "data")
    env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    home.mkdir(parents=True, exist_ok=True)
    result = subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True,
                            env=env, timeout=timeout, input=stdin, errors="replace")
    assert "Traceback" not in result.stderr, result.stderr[-3000:]
    return result


def quit_script(home: Path) -> Path:
    """A script that ends a headless run at once (the settings are read before it runs)."""
    path = home / "quit.txt"
    home.mkdir(parents=True, exist_ok=True)
    path.write_text("0 quit\n")
    return path


def game_with_settings(user: Path, home: Path, timeout: float = 60
                       ) -> subprocess.CompletedProcess:
    """The game started headless on the player's settings file `user`."""
    return run(["main.py", "--headless", "--script", str(quit_script(home)),
                "--user-settings", str(user)], home, timeout)
