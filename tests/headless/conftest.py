"""Helpers for driving main.py headless the way a player's script or CI does."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent.parent


def run_headless(*args: str, env: dict | None = None, home: Path | None = None):
    """main.py --headless ARGS; returns (summary dict or None, CompletedProcess)."""
    full_env = {k: v for k, v in os.environ.items()
                if k not in ("SDL_VIDEODRIVER", "PYOPENGL_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY")}
    if home is not None:
        full_env["XDG_CONFIG_HOME"] = str(home / "config")
        full_env["XDG_DATA_HOME"] = str(home / "data")
    full_env.update(env or {})
    result = subprocess.run([sys.executable, str(ROOT / "main.py"), "--headless", *args],
                            cwd=ROOT, capture_output=True, text=True, env=full_env, timeout=600)
    summary = None
    if result.stdout.strip():
        summary = json.loads(result.stdout.strip().splitlines()[-1])
    return summary, result


@pytest.fixture
def headless(tmp_path):
    def go(*args, env=None):
        return run_headless(*args, env=env, home=tmp_path)
    return go
