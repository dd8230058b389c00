"""main.py from the command line, the way a player or a script calls it."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pygame
import pytest

ROOT = Path(__file__).resolve().parent.parent


def run_main(*args, env=None):
    full_env = {k: v for k, v in os.environ.items()
                if k not in ("SDL_VIDEODRIVER", "PYOPENGL_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY")}
    full_env.update(env or {})
    return subprocess.run([sys.executable, str(ROOT / "main.py"), *args], cwd=ROOT,
                          capture_output=True, text=True, env=full_env, timeout=300)


def test_help_lists_the_options():
    result = run_main("--help")
    assert result.returncode == 0
    for option in ("--screenshot", "--config", "--size", "--fullscreen", "--frames"):
        assert option in result.stdout


def test_bad_size_is_a_usage_error():
    result = run_main("--size", "big", "--screenshot", "x.png")
    assert result.returncode == 2
    assert "1280x720" in result.stderr


def test_a_negative_seed_is_a_usage_error():
    result = run_main("--headless", "--autoplay", "--seed", "-1")
    assert result.returncode == 2
    assert "--seed must be 0 or more" in result.stderr


def test_no_display_says_how_to_take_a_screenshot():
    result = run_main()
    assert result.returncode == 1
    assert "--screenshot" in result.stderr


def load_png(path):
    return pygame.surfarray.array3d(pygame.image.load(str(path))).swapaxes(0, 1).astype(int)


@pytest.mark.gl
def test_screenshot_writes_a_png_with_no_display(tmp_path):
    out = tmp_path / "shot.png"
    result = run_main("--screenshot", str(out), "--size", "640x360")
    assert result.returncode == 0, result.stderr
    image = load_png(out)
    assert image.shape == (360, 640, 3)
    assert image.std() > 10  # not a blank frame
    pitch = image[-40:, :100].reshape(-1, 3).mean(axis=0)  # bottom-left: grass, lit
    assert pitch[1] > pitch[0] + 30 and pitch[1] > pitch[2] + 30
    assert not list(tmp_path.glob("shot.*.png"))  # no temporary file left behind


@pytest.mark.gl
def test_the_screenshot_shows_the_state_asked_for(tmp_path):
    """The GL renderer paints every pixel (sky, stands): its clear colour (game.render.gl's
    SKY_CLEAR) shows only outside the viewport, so the corner check of the foundations no
    longer applies. What proves the route draws the state asked for: menu and match differ."""
    shots = {}
    for state in ("menu", "match"):
        shots[state] = tmp_path / f"{state}.png"
        result = run_main("--screenshot", str(shots[state]), "--state", state,
                          "--size", "320x240")
        assert result.returncode == 0, result.stderr
    menu, match = load_png(shots["menu"]), load_png(shots["match"])
    assert np.abs(menu - match).mean() > 10


@pytest.mark.gl
def test_bad_config_value_is_reported_and_the_game_still_renders(tmp_path):
    config = tmp_path / "config.yaml"
    config.write_text("physics:\n  preset: ultra\n")
    out = tmp_path / "shot.png"
    result = run_main("--config", str(config), "--screenshot", str(out), "--size", "320x240")
    assert result.returncode == 0, result.stderr
    assert "physics.preset" in result.stderr and "low, medium, high" in result.stderr
    assert out.exists()


@pytest.mark.gl
def test_a_replay_screenshot_past_the_replays_end_keeps_its_last_picture(tmp_path):
    out = tmp_path / "replay.png"
    result = run_main("--screenshot", str(out), "--state", "replay", "--frames", "600",
                      "--size", "320x240")
    assert result.returncode == 0, result.stderr  # it was an IndexError in App.top
    image = load_png(out)
    assert image.shape == (240, 320, 3) and image.std() > 10
