"""F9 in the replay screen: the kick just shown becomes a clip, made while the game goes on."""

from __future__ import annotations

from pathlib import Path

import av
import pytest
from media_helpers import one_kick_replay

from game import replay as replay_files
from game.media import background_export
from game.media.background_export import BackgroundExport
from game.replay_export import replay_kicks, replay_steps
from game.run_record import RunRecord


@pytest.fixture(scope="module")
def kick(tmp_path_factory):
    path = tmp_path_factory.mktemp("replay") / "kick.json"
    result, sides = one_kick_replay(path)
    return result, sides, replay_files.load(path)


@pytest.mark.gl
def test_a_background_export_makes_the_clip_and_reports_progress(kick, tmp_path):
    _, _, replay = kick
    export = BackgroundExport(replay, tmp_path / "kick.mp4", (320, 240), terminal=False)
    assert export.wait(300)
    assert export.ok, export.error
    assert export.fraction == 1.0
    assert export.message == f"Clip saved: {tmp_path / 'kick.mp4'}"
    with av.open(str(tmp_path / "kick.mp4")) as container:
        frames = sum(1 for _ in container.decode(video=0))
    # the replay screen's frames of the file's last kick (the child plays it on real physics)
    assert frames == replay_steps(replay_kicks(replay, only_last=True)) == export.total_frames
    assert [p.name for p in tmp_path.iterdir()] == ["kick.mp4"]  # its replay file is gone too


@pytest.mark.gl
def test_quitting_mid_export_leaves_no_clip_and_no_process(kick, tmp_path):
    _, _, replay = kick
    export = BackgroundExport(replay, tmp_path / "kick.mp4", (320, 240), terminal=False)
    assert export.started.wait(300)
    background_export._cancel_live_exports()  # what atexit runs when the game quits
    assert export.done and export.returncode == 130
    assert export.message == "Export cancelled"
    assert export._process.poll() is not None
    assert list(tmp_path.iterdir()) == []


class _Audio:
    def play(self, *args) -> None:
        pass


class _App:
    """Just what the replay screen asks of the app."""

    autoplay = False
    physics_source = "game.physics"
    clip_export = None
    record = RunRecord()
    audio = _Audio()
    powerups: dict = {}

    def power_of(self, character_id):
        return None

    def pop(self) -> None:
        pass


class _Recorder:
    made: list = []

    def __init__(self, replay, clip, size=(1280, 720), *, terminal=True):
        self.replay, self.clip, self.done = replay, Path(clip), False
        self.message = "Exporting clip   0%"
        self.fraction = 0.0
        _Recorder.made.append(self)


def test_f9_in_the_replay_screen_exports_just_that_kick(kick, tmp_path, monkeypatch):
    from game.states.replay import KickReplay

    result, sides, _ = kick
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    monkeypatch.setattr(background_export, "BackgroundExport", _Recorder)
    _Recorder.made = []
    app = _App()
    screen = KickReplay(app, result, sides)
    assert screen.view().hud.message.endswith("F9 to save a clip")
    assert screen.view().hud.progress is None  # no bar until a clip is being made
    screen.update([], frozenset({"export"}))
    screen.update([], frozenset({"export"}))  # again while it runs: still one clip
    assert len(_Recorder.made) == 1
    made = _Recorder.made[0]
    assert made.clip.parent == tmp_path / "shootout" / "clips"
    assert made.clip.suffix == ".mp4"
    (match,) = made.replay.matches
    (record,) = match.kicks
    assert record.inputs == result.inputs and record.ball_hex == result.ball_hex
    assert app.clip_export is made
    assert screen.view().hud.message.endswith("Exporting clip   0%")
    made.fraction = 0.42
    assert screen.view().hud.progress == 0.42  # the in-game bar follows the child's progress
    made.done = True
    assert screen.view().hud.progress is None
