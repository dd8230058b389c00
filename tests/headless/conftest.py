"""Helpers for driving main.py headless the way a player's script or CI does.

The runs use the "low" physics preset (same rules, same states, fewer substeps) to keep the suite
fast on a small machine; `python main.py --headless --autoplay` alone runs the default preset.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent.parent


def run_headless(*args: str, home: Path, env: dict | None = None, replays: bool = True):
    """main.py --headless ARGS with its own settings folders; returns (summary or None, result)."""
    full_env = {k: v for k, v in os.environ.items()
                if k not in ("SDL_VIDEODRIVER", "PYOPENGL_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY")}
    full_env["XDG_CONFIG_HOME"] = str(home / "config")
    full_env["XDG_DATA_HOME"] = str(home / "data")
    full_env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    full_env.update(env or {})
    config = home / ("fast.yaml" if replays else "fast_no_replays.yaml")
    home.mkdir(parents=True, exist_ok=True)
    extra = "" if replays else "game:\n  replays: false\n"
    config.write_text("physics:\n  preset: low\n" + extra)
    result = subprocess.run([sys.executable, str(ROOT / "main.py"), "--config", str(config),
                             "--headless", *args], cwd=ROOT, capture_output=True, text=True,
                            env=full_env, timeout=600)
    summary = None
    if result.stdout.strip():
        summary = json.loads(result.stdout.strip().splitlines()[-1])
    return summary, result


@pytest.fixture
def headless(tmp_path):
    def go(*args, env=None, replays=True):
        return run_headless(*args, env=env, home=tmp_path, replays=replays)
    return go
