"""A saved replay exported to MP4: each kick as the replay screen shows it, frame for frame."""

from __future__ import annotations

import av
import pytest
from media_helpers import frame_number, numbered_picture

from game import replay as replay_files
from game.input.actions import Controls
from game.match.session import MatchSession, Side
from game.replay_export import CLIP_FPS, export_replay, replay_kicks, replay_steps
from game.testing import standin

SIZE = (64, 48)


# The match package's quick ballistic world: the export path is the same, only faster.
standin_world = standin.world_for


@pytest.fixture(scope="module")
def saved_replay(tmp_path_factory):
    """Two CPU kicks, saved and loaded back through the replay file format."""
    session = MatchSession((Side("A", cpu="hard"), Side("B", cpu="normal")), seed=4,
                           world_factory=standin_world)
    idle = [Controls(), Controls()]
    for _ in range(60 * 120):  # at most two minutes of play
        session.step(idle)
        if session.kick.phase == "done":
            if len(session.results) == 2:
                break
            session.next_kick()
    assert len(session.results) == 2
    path = tmp_path_factory.mktemp("replays") / "two_kicks.json"
    match = replay_files.match_from_session(session)
    match.kicks = match.kicks[:2]
    replay_files.save(replay_files.Replay("standin", [match]), path)
    return replay_files.load(path)


class CountingDraw:
    """A stand-in renderer: draws each frame's number, and keeps what it was asked to draw."""

    def __init__(self) -> None:
        self.frames = []

    def __call__(self, frame):
        self.frames.append((frame.scene, frame.hud.message, tuple(frame.ball.position)))
        return numbered_picture(len(self.frames) - 1, SIZE)


def test_the_clip_has_a_frame_per_replay_screen_frame_at_60_fps(saved_replay, tmp_path):
    draw = CountingDraw()
    frames = replay_steps(replay_kicks(saved_replay), world_factory=standin_world)
    path = export_replay(saved_replay, tmp_path / "kicks.mp4", SIZE, draw,
                         world_factory=standin_world)
    assert CLIP_FPS == 60
    assert frames == len(draw.frames) > 2 * 60  # two kicks, each over a second
    with av.open(str(path)) as container:
        stream = container.streams.video[0]
        assert (stream.width, stream.height) == SIZE
        assert container.duration / 1e6 == pytest.approx(frames / 60, abs=0.5 / 60)
        numbers = [frame_number(f.to_ndarray(format="rgb24")) for f in container.decode(stream)]
    assert numbers == [n % 256 for n in range(frames)]


def test_each_kick_is_the_replay_screen_of_that_kick(saved_replay, tmp_path):
    """The clip's frames are ReplayShow's, kick after kick: the kick's own world (re-simulated
    from its record, bit for bit), with the kick's number in the HUD."""
    from game.match.session import replay_kick
    from game.replay_export import _rules_before
    from game.states.replay import ReplayShow

    draw = CountingDraw()
    export_replay(saved_replay, tmp_path / "kicks.mp4", SIZE, draw, world_factory=standin_world)
    match = saved_replay.matches[0]
    at = 0
    for number, record in enumerate(match.kicks, start=1):
        show = ReplayShow(record.setup, record.inputs, record.activations, match.sides,
                          _rules_before(match, record), world_factory=standin_world)
        balls = [tuple(show.kick.world.ball_position)]
        while show.advance():
            balls.append(tuple(show.kick.world.ball_position))
        shown = draw.frames[at:at + len(balls)]
        assert [b for _, _, b in shown] == balls
        assert {m for _, m, _ in shown} == {f"Replay: kick {number} of 2"}
        # the same number of steps of the recorded inputs, played independently
        *_, again = replay_kick(record.setup, record.inputs[:show.kick.steps],
                                world_factory=standin_world)
        assert [float(v).hex() for v in show.kick.world.ball_position] == [
            float(v).hex() for v in again.world.ball_position]
        at += len(balls)
    assert at == len(draw.frames)
    assert {scene for scene, _, _ in draw.frames} == {"replay"}


def test_only_the_last_kick(saved_replay, tmp_path):
    draw = CountingDraw()
    export_replay(saved_replay, tmp_path / "last.mp4", SIZE, draw, only_last=True,
                  world_factory=standin_world)
    assert len(draw.frames) == replay_steps(replay_kicks(saved_replay, only_last=True),
                                            world_factory=standin_world)
    assert len(draw.frames) < replay_steps(replay_kicks(saved_replay),
                                           world_factory=standin_world)


def test_a_cancelled_replay_export_leaves_no_file(saved_replay, tmp_path):
    draw = CountingDraw()
    result = export_replay(saved_replay, tmp_path / "kicks.mp4", SIZE, draw,
                           world_factory=standin_world, cancelled=lambda: len(draw.frames) >= 30)
    assert result is None
    assert list(tmp_path.iterdir()) == []


def test_an_empty_replay_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no kicks"):
        export_replay(replay_files.Replay("standin", []), tmp_path / "x.mp4", SIZE,
                      CountingDraw())
