"""`python main.py --replay FILE --export CLIP [--size WxH]`, end to end on offscreen Mesa GL."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import av
import pytest
from media_helpers import one_kick_replay

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def one_kick(tmp_path_factory) -> tuple[Path, int]:
    """A saved replay of one CPU kick, and the frames its replay screen shows."""
    from game import replay as replay_files
    from game.replay_export import replay_kicks, replay_steps

    path = tmp_path_factory.mktemp("replay") / "one_kick.json"
    one_kick_replay(path)
    return path, replay_steps(replay_kicks(replay_files.load(path)))


def _main(*args: str, **popen) -> subprocess.Popen:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(ROOT / ".numba_cache"))
    env.pop("SDL_VIDEODRIVER", None)
    env.pop("PYOPENGL_PLATFORM", None)  # main.py chooses the offscreen route itself
    return subprocess.Popen([sys.executable, str(ROOT / "main.py"), *args], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **popen)


@pytest.mark.slow
@pytest.mark.gl
def test_a_replay_exports_to_a_clip_of_every_step(one_kick, tmp_path):
    replay, steps = one_kick
    clip = tmp_path / "clips" / "kick.mp4"
    run = _main("--replay", str(replay), "--export", str(clip), "--size", "320x240")
    out, err = run.communicate(timeout=300)
    assert run.returncode == 0, err
    assert f"wrote {clip}: {steps} frames, 320x240" in out
    assert f"100%  {steps}/{steps} frames" in err  # the terminal progress bar
    with av.open(str(clip)) as container:
        stream = container.streams.video[0]
        assert (stream.codec_context.name, stream.width, stream.height) == ("h264", 320, 240)
        assert container.duration / 1e6 == pytest.approx(steps / 60, abs=0.5 / 60)
        pictures = [f.to_ndarray(format="rgb24") for f in container.decode(stream)]
    assert len(pictures) == steps
    assert pictures[0].std() > 20  # a drawn stadium, not a blank screen
    assert sorted(p.name for p in clip.parent.iterdir()) == ["kick.mp4"]


@pytest.mark.gl
def test_stopping_an_export_leaves_no_clip(one_kick, tmp_path):
    replay, _ = one_kick
    clip = tmp_path / "kick.mp4"
    run = _main("--replay", str(replay), "--export", str(clip), "--size", "320x240")
    first = run.stderr.readline()  # the bar's first line: frame 1 is encoded
    assert "1/" in first, first
    run.send_signal(signal.SIGTERM)  # what the game does when it quits mid-export
    _, err = run.communicate(timeout=120)
    assert run.returncode == 130, err
    assert "export cancelled; no clip written" in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, message", [
    (("--export", "x.mp4"), "--export needs --replay FILE"),
    (("--replay", "r.json", "--export", "x.mp4", "--headless"), "not with --headless"),
])
def test_export_arguments_that_cannot_work_are_refused(args, message):
    run = _main(*args)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 2 and message in err


def test_an_odd_size_or_a_missing_replay_is_named(one_kick, tmp_path):
    replay, _ = one_kick
    run = _main("--replay", str(replay), "--export", str(tmp_path / "x.mp4"), "--size", "321x240")
    _, err = run.communicate(timeout=60)
    assert run.returncode == 2 and "even width and height, e.g. 320x240" in err
    run = _main("--replay", str(tmp_path / "none.json"), "--export", str(tmp_path / "x.mp4"))
    _, err = run.communicate(timeout=60)
    assert run.returncode == 2 and "none.json" in err
    assert list(tmp_path.iterdir()) == []
