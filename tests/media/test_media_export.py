"""Clip export: the MP4 holds exactly the frames written, at the size and rate asked for."""

from __future__ import annotations

import io

import av
import numpy as np
import pytest
from media_helpers import frame_number, numbered_picture

from game.media import ClipWriter, ProgressBar, export_clip

SIZE = (64, 48)


def decode_all(path):
    with av.open(str(path)) as container:
        stream = container.streams.video[0]
        facts = {"codec": stream.codec_context.name, "size": (stream.width, stream.height),
                 "fps": float(stream.average_rate), "seconds": container.duration / 1e6}
        frames = [f.to_ndarray(format="rgb24") for f in container.decode(stream)]
        return facts, frames


def test_an_export_has_the_frames_size_and_duration_asked_for(tmp_path):
    target = tmp_path / "goal.mp4"
    with ClipWriter(target, SIZE, fps=30) as clip:
        for n in range(45):
            clip.write(numbered_picture(n, SIZE))
    facts, frames = decode_all(target)
    assert facts["codec"] == "h264"
    assert facts["size"] == SIZE
    assert facts["fps"] == pytest.approx(30.0)
    assert len(frames) == 45
    assert facts["seconds"] == pytest.approx(45 / 30, abs=0.5 / 30)
    assert [frame_number(f) for f in frames] == list(range(45))


def test_nothing_but_the_clip_is_left_in_the_folder(tmp_path):
    with ClipWriter(tmp_path / "goal.mp4", SIZE, fps=60) as clip:
        clip.write(numbered_picture(1, SIZE))
        assert clip.temp_path.exists() and clip.temp_path.parent == tmp_path
        assert not (tmp_path / "goal.mp4").exists()  # not there until complete
    assert sorted(p.name for p in tmp_path.iterdir()) == ["goal.mp4"]


def test_a_cancelled_export_keeps_the_old_clip_and_leaves_no_temp_file(tmp_path):
    target = tmp_path / "goal.mp4"
    target.write_bytes(b"the clip from last time")
    with pytest.raises(KeyboardInterrupt):
        with ClipWriter(target, SIZE, fps=30) as clip:
            for n in range(10):
                clip.write(numbered_picture(n, SIZE))
            raise KeyboardInterrupt  # the player pressed Ctrl+C mid-export
    assert target.read_bytes() == b"the clip from last time"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["goal.mp4"]


def test_cancel_removes_the_temp_file(tmp_path):
    clip = ClipWriter(tmp_path / "goal.mp4", SIZE)
    clip.write(numbered_picture(0, SIZE))
    clip.cancel()
    assert list(tmp_path.iterdir()) == []


def test_an_empty_export_is_an_error_not_a_broken_file(tmp_path):
    clip = ClipWriter(tmp_path / "goal.mp4", SIZE)
    with pytest.raises(ValueError, match="no frames"):
        clip.close()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("size", [(63, 48), (64, 47), (0, 48)])
def test_h264_needs_an_even_size(tmp_path, size):
    with pytest.raises(ValueError, match="even"):
        ClipWriter(tmp_path / "goal.mp4", size)
    assert list(tmp_path.iterdir()) == []


def test_a_frame_of_the_wrong_shape_is_refused_by_name(tmp_path):
    with ClipWriter(tmp_path / "goal.mp4", SIZE) as clip:
        clip.write(numbered_picture(0, SIZE))
        with pytest.raises(ValueError, match=r"\(48, 64, 3\) uint8"):
            clip.write(np.zeros((48, 65, 3), np.uint8))


def test_progress_is_reported_for_every_frame(tmp_path):
    seen: list[tuple[int, int]] = []
    with ClipWriter(tmp_path / "goal.mp4", SIZE, total_frames=4, progress=lambda d, t:
                    seen.append((d, t))) as clip:
        for n in range(4):
            clip.write(numbered_picture(n, SIZE))
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]


def test_the_progress_bar_in_a_log_writes_a_line_per_quarter():
    log = io.StringIO()  # not a tty
    bar = ProgressBar("export goal.mp4", stream=log, width=10)
    for done in range(1, 121):
        bar(done, 120)
    lines = log.getvalue().splitlines()
    assert len(lines) == 5  # 0-24%, 25%, 50%, 75%, 100%
    assert lines[-1] == "export goal.mp4 [##########] 100%  120/120 frames"
    assert bar.line(30, 120) == "export goal.mp4 [##........]  25%  30/120 frames"


def test_export_clip_writes_a_stream_of_pictures(tmp_path):
    pictures = (numbered_picture(n, SIZE) for n in range(12))  # a generator, like a replay
    path = export_clip(pictures, tmp_path / "kick.mp4", SIZE, fps=60, total_frames=12)
    assert path == tmp_path / "kick.mp4"
    facts, frames = decode_all(path)
    assert [frame_number(f) for f in frames] == list(range(12))
    assert facts["fps"] == pytest.approx(60.0)


def test_an_export_cancelled_in_game_writes_nothing(tmp_path):
    done: list[int] = []
    path = export_clip((numbered_picture(n, SIZE) for n in range(30)), tmp_path / "kick.mp4",
                       SIZE, progress=lambda d, t: done.append(d),
                       cancelled=lambda: len(done) >= 5)  # Esc after the fifth frame
    assert path is None
    assert done[-1] == 5
    assert list(tmp_path.iterdir()) == []


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_the_progress_bar_on_a_terminal_redraws_one_line_and_ends_it():
    terminal = _Terminal()
    bar = ProgressBar("export kick.mp4", stream=terminal, width=10)
    for done in range(1, 61):
        bar(done, 60)
    text = terminal.getvalue()
    assert text.startswith("\rexport kick.mp4 [..........]   2%  1/60 frames")
    assert text.endswith("\rexport kick.mp4 [##########] 100%  60/60 frames\n")
    assert text.count("\n") == 1  # one line, redrawn in place
