"""Honest answers under hostile play: sudden death ends, `finite` is read on every step, a video
too large is a title card, and no partial clip outlives its export."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from game.match.rules import MAX_KICKS, MAX_SUDDEN_DEATH_ROUNDS, REGULATION_KICKS, Shootout
from tests.hostile.helpers import CORPUS, ROOT, quit_script, run


@pytest.mark.parametrize("toss", [0, 1])
@pytest.mark.parametrize("scored", [False, True])
def test_sudden_death_still_level_after_its_last_round_goes_to_the_coin_toss(toss, scored):
    rules = Shootout(toss=toss)
    while not rules.finished:
        rules.record(scored)  # every kick the same: the shootout stays level
    assert rules.kicks_taken == MAX_KICKS == 2 * (REGULATION_KICKS + MAX_SUDDEN_DEATH_ROUNDS)
    assert rules.decided_by_toss and rules.winner == toss
    with pytest.raises(RuntimeError):
        rules.record(True)


def test_a_sudden_death_decided_before_its_last_round_ignores_the_toss():
    rules = Shootout(toss=1)
    for _ in range(2 * (REGULATION_KICKS + MAX_SUDDEN_DEATH_ROUNDS) - 2):
        rules.record(False)
    rules.record(True)
    rules.record(False)
    assert rules.finished and not rules.decided_by_toss and rules.winner == 0


def test_the_toss_is_drawn_from_the_match_seed():
    from game.match.session import MatchSession, Side
    from game.testing.standin import world_for

    def toss(seed: int) -> int:
        sides = (Side("A", cpu="normal"), Side("B", cpu="normal"))
        return MatchSession(sides, seed=seed, world_factory=world_for).rules.toss

    tosses = {seed: toss(seed) for seed in range(12)}
    assert set(tosses.values()) == {0, 1}  # both sides can win it
    assert all(toss(seed) == side for seed, side in tosses.items())  # and a replay agrees


class _World:
    def __init__(self, finite: bool):
        self.finite = finite


class _Kick:
    def __init__(self):
        self.world = _World(True)


class _Playback:
    """A state whose world goes non-finite for one step only, between kicks' ends."""

    name = "replay"

    def __init__(self):
        self.kick = _Kick()
        self.steps = 0

    def enter(self):
        pass

    def update(self, controls, system):
        self.steps += 1
        self.kick.world.finite = self.steps != 3

    def view(self):
        from game.frame import Frame

        return Frame(scene="replay")


def test_finite_is_read_on_every_step_not_only_at_a_kick_end(tmp_path):
    from tests.play.helpers import make_app

    app = make_app(tmp_path)
    state = _Playback()
    app.push(state)
    for _ in range(2):
        app.step()
    assert app.record.finite
    for _ in range(3):
        app.step()
    assert state.kick.world.finite and not app.record.finite  # the one bad step was seen


def test_a_video_above_the_size_limit_is_a_title_card(tmp_path):
    from game.media.player import MAX_VIDEO_SIZE, VideoProblem, open_video

    with pytest.raises(VideoProblem) as refused:
        open_video(CORPUS / "too_big.mp4")
    assert refused.value.reason == (f"the video is 2048x1152; a video may be at most "
                                    f"{MAX_VIDEO_SIZE[0]}x{MAX_VIDEO_SIZE[1]} (the intros are "
                                    "640x360)")


def _dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_partial_clips_of_a_killed_export_are_swept_at_the_next_start(tmp_path):
    clips = tmp_path / "data" / "shootout" / "clips"
    clips.mkdir(parents=True)
    dead = clips / f".kick-1.{_dead_pid()}.0123abcd.part.mp4"
    alive = clips / f".kick-2.{os.getpid()}.4567cdef.part.mp4"  # still being written
    kept = clips / "kick-0.mp4"
    for path in (dead, alive, kept):
        path.write_bytes(b"\0" * 1000)
    result = run(["main.py", "--headless", "--script", str(quit_script(tmp_path))], tmp_path)
    assert result.returncode == 0
    assert sorted(p.name for p in clips.iterdir()) == sorted([alive.name, kept.name])


def test_a_clip_the_process_leaves_unfinished_is_removed_when_it_exits(tmp_path):
    code = ("import sys; from game.media.export import ClipWriter; "
            "w = ClipWriter(sys.argv[1], (64, 64)); print(w.temp_path, flush=True); "
            "sys.exit(4)")
    clip = tmp_path / "clip.mp4"
    result = subprocess.run([sys.executable, "-c", code, str(clip)], cwd=ROOT, text=True,
                            capture_output=True, timeout=60)
    assert result.returncode == 4
    partial = result.stdout.strip()
    assert partial.endswith(".part.mp4") and not os.path.exists(partial)
    assert list(tmp_path.iterdir()) == []
