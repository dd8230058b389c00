"""`python -m game.bench render --json` reports what issue 6 asks for, in one JSON object.

The timings themselves are not asserted (speed is the benchmark's to show); their relations
and the counts are.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.gl

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_the_render_bench_prints_fps_cpu_ms_and_draw_calls_for_the_match_scene():
    out = subprocess.run(
        [sys.executable, "-m", "game.bench", "render", "--json", "--frames", "12",
         "--moving-frames", "4", "--size", "320x180"],
        cwd=ROOT, capture_output=True, text=True, timeout=300, check=True)
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["scene"] == "match" and result["size"] == "320x180"
    assert result["frames"] == 12
    assert result["simulation"].startswith("match scene world")
    assert result["fps"] > 0
    assert 0 < result["sim_ms"] < result["cpu_ms"]
    assert result["cpu_ms_median"] <= result["cpu_ms_p95"]
    assert result["present_ms"] >= 0
    assert 0 < result["frame_ms_p50"] <= result["frame_ms_p95"] <= result["frame_ms_p99"]
    assert result["cpu_ms_moving_camera"] > 0 and result["fps_moving_camera"] > 0
    assert result["render_cpu_ms"] == pytest.approx(result["cpu_ms"] - result["sim_ms"],
                                                    abs=2e-3)
    # a still camera draws the stadium from its picture: fewer draws than a moving one
    assert 0 < result["draw_calls"] < result["draw_calls_moving_camera"] <= 50
    assert result["crowd_draws_moving_camera"] == 1
    # the keeper (8 parts) and the kicker (13 drawn parts, and his hair) skinned: two bones a part
    assert result["bones"] == 2 * (8 + 14)
    assert 500 < result["skinned_vertices"] < 3000
    assert result["spectators"] >= 2000
    assert result["targets"] == {"fps": 60.0, "cpu_ms": 4.0, "draw_calls": 50}
    assert isinstance(result["meets_targets"], bool)


def _window_bench(env: dict, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([*extra, sys.executable, "-m", "game.bench", "render", "--window",
                           "--json", "--frames", "12", "--size", "320x180", "--frame-cap", "0"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)


def test_the_window_bench_without_a_display_says_how_to_run_it_under_xvfb():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = _window_bench(env)
    assert out.returncode == 2 and out.stdout == ""
    assert "xvfb-run" in out.stderr and "--window" in out.stderr


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="no xvfb-run here")
def test_the_window_bench_times_each_part_of_a_presented_frame():
    env = {**os.environ, "SDL_AUDIODRIVER": "dummy"}
    env.pop("SDL_VIDEODRIVER", None)
    env.pop("PYOPENGL_PLATFORM", None)
    out = _window_bench(env, "xvfb-run", "-a", "-s", "-screen 0 640x360x24 -nolisten tcp")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["route"] == "window (x11, glx)" and result["frames"] == 12
    assert result["size"] == "320x180" and result["frame_cap"] == 0
    assert result["simulation"].startswith("match scene world")
    for key in ("events_ms", "submit_ms", "wait_ms", "present_ms", "cap_ms"):
        assert result[key] >= 0, key
    assert 0 < result["sim_ms"] < result["cpu_ms"]
    assert 0 < result["frame_ms_p50"] <= result["frame_ms_p95"] <= result["frame_ms_p99"]
    # a frame is at least its parts: CPU up to the draw's end, the wait and the swap
    assert result["frame_ms"] >= result["wait_ms"] + result["present_ms"]
    assert 0 < result["draw_calls"] <= 50
    assert result["targets"] == {"fps": 60.0, "frame_ms_p95": 20.0}
    assert result["meets_targets"] == (result["fps"] >= 60.0 and result["frame_ms_p95"] <= 20.0)


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="no xvfb-run here")
def test_the_window_bench_compares_partial_redraws_with_whole_copies_side_by_side():
    env = {**os.environ, "SDL_AUDIODRIVER": "dummy"}
    env.pop("SDL_VIDEODRIVER", None)
    env.pop("PYOPENGL_PLATFORM", None)
    out = subprocess.run(
        ["xvfb-run", "-a", "-s", "-screen 0 640x360x24 -nolisten tcp", sys.executable, "-m",
         "game.bench", "render", "--window", "--compare", "--json", "--frames", "16",
         "--block", "8", "--size", "320x180", "--frame-cap", "0"],
        cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout.strip().splitlines()[-1])
    partial, whole = result["compare"]["partial"], result["compare"]["full_copy"]
    assert partial["frames"] == whole["frames"] == 16  # two blocks of 8 each, alternating
    assert result["back_buffer_kept"] is True  # Mesa's GLX under Xvfb copies at a swap
    assert whole["restored_fraction"] == 1.0  # the whole still picture, every frame
    assert 0 < partial["restored_fraction"] < 1.0  # only what the last frame drew over
    assert result["compare"]["fps_ratio"] == pytest.approx(partial["fps"] / whole["fps"],
                                                           rel=1e-2)
