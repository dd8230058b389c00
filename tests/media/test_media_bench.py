"""The video benchmark's pieces measure what they say (the numbers themselves are not asserted)."""

from __future__ import annotations

from game.bench import video


def test_the_bench_clip_round_trips_at_720p(tmp_path, monkeypatch):
    monkeypatch.setattr(video, "SIZE", (128, 72))  # the same code path, smaller pictures
    pictures = video._pictures(6, video.SIZE)
    assert pictures[0].shape == (72, 128, 3)
    assert not (pictures[0] == pictures[1]).all()  # the stripes move
    fps = video.bench_export(pictures, tmp_path / "bench.mp4")
    times, images = video.bench_decode(tmp_path / "bench.mp4")
    assert fps > 0
    assert len(times) == len(images) == 6
    assert images[3].shape == (72, 128, 3)
