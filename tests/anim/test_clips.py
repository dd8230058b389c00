"""The clip sampler and cross-fade (game.anim): keys hit, phases follow the durations given,
loops wrap, mirrors swap sides, a switch never jumps."""

from __future__ import annotations

import pytest

from game.anim import Clip, Track, key, overlay, sample
from game.anim import keeper as keeper_clips
from game.anim import kicker as kicker_clips
from game.physics.keeper import PUSH_TIME

STEP = Clip("step", (("a", 1.0), ("b", None)), (
    key("a", 0.0, x=0.0, y=2.0),
    key("a", 1.0, x=1.0),
    key("b", 1.0, x=3.0, y=4.0),
))


def test_a_clip_passes_through_its_keys_and_eases_between_them():
    assert sample(STEP, 0.0, {"b": 2.0}) == {"x": 0.0, "y": 2.0}
    assert sample(STEP, 1.0, {"b": 2.0})["x"] == 1.0
    assert sample(STEP, 3.0, {"b": 2.0}) == {"x": 3.0, "y": 4.0}
    assert sample(STEP, 9.0, {"b": 2.0}) == {"x": 3.0, "y": 4.0}  # held after the last key
    # smoothstep: a quarter of the way in time is 0.15625 of the way in value
    assert sample(STEP, 0.25, {"b": 2.0})["x"] == pytest.approx(0.15625)
    linear = Clip("l", STEP.phases, STEP.keys, ease="linear")
    assert sample(linear, 0.25, {"b": 2.0})["x"] == pytest.approx(0.25)
    # y is keyed only at 0 and at the end: it runs through the middle key without stopping
    assert sample(linear, 1.5, {"b": 2.0})["y"] == pytest.approx(2.0 + 2.0 * 1.5 / 3.0)


def test_a_phase_lasts_as_long_as_the_caller_says():
    assert sample(STEP, 2.0, {"b": 2.0})["x"] == pytest.approx(2.0)  # halfway through b
    assert sample(STEP, 2.0, {"b": 4.0})["x"] == pytest.approx(1.0 + 2.0 * 0.15625)
    with pytest.raises(ValueError, match="phase 'b' needs a duration"):
        sample(STEP, 0.5)


def test_the_dive_clip_reaches_take_off_at_the_keepers_push_time():
    clip = keeper_clips.DIVE_LOW_RIGHT
    take_off = dict(clip.keys[1].values)
    for flight in (0.3, 0.6):
        pose = sample(clip, PUSH_TIME, {"push": PUSH_TIME, "flight": flight})
        assert pose["knee_r"] == pytest.approx(take_off["knee_r"])
    # the landing key comes at the end of the flight: later for a longer flight
    short = clip.times({"push": PUSH_TIME, "flight": 0.3})
    long = clip.times({"push": PUSH_TIME, "flight": 0.6})
    assert long[-2] - short[-2] == pytest.approx(0.3)


def test_a_loop_wraps_and_a_mirror_swaps_sides():
    ready = keeper_clips.READY
    length = ready.length()
    for t in (0.1, 0.37, 0.8):
        assert sample(ready, t) == pytest.approx(sample(ready, t + 3 * length))
    right, left = keeper_clips.DIVE_LOW_RIGHT, keeper_clips.DIVE_LOW_LEFT
    d = {"push": PUSH_TIME, "flight": 0.5}
    a, b = sample(right, 0.2, d), sample(left, 0.2, d)
    assert a["knee_r"] == b["knee_l"] != a["knee_l"] == b["knee_r"]


def test_a_clip_with_a_key_outside_its_phases_is_refused():
    with pytest.raises(ValueError, match="unknown phase 'c'"):
        Clip("bad", (("a", 1.0),), (key("c", 0.0, x=1.0),))


def test_a_switch_cross_fades_from_where_the_last_clip_was():
    track = Track(fade=0.2)
    a = Clip("a", (("p", 1.0),), (key("p", 0.0, x=1.0),))
    b = Clip("b", (("p", 1.0),), (key("p", 0.0, x=3.0, y=1.0),))
    track.play(a, 0.0, cut=True)
    assert track.pose(0.0) == {"x": 1.0}
    track.play(b, 1.0)
    assert track.pose(1.0) == {"x": 1.0}  # no jump at the switch
    mid = track.pose(1.1)
    assert 1.0 < mid["x"] < 3.0 and 0.0 < mid["y"] < 1.0
    assert track.pose(1.2) == {"x": 3.0, "y": 1.0}
    track.play(b, 1.5)  # the same clip again goes on
    assert track.start == 1.0
    track.play(None, 2.0)  # to nothing: every channel fades to 0
    assert track.pose(2.3) == {}


def test_an_overlay_moves_only_the_channels_it_names():
    out = overlay({"x": 1.0, "y": 2.0}, {"y": 4.0}, 0.5)
    assert out == {"x": 1.0, "y": 3.0}


def test_the_kickers_clips_meet_where_one_hands_over_to_the_next():
    """Run-up into strike and strike into follow-through join without a jump."""
    end_run = sample(kicker_clips.RUN_UP, kicker_clips.KICK_START)
    start_strike = sample(kicker_clips.STRIKE, 0.0)
    assert start_strike == pytest.approx({k: end_run.get(k, 0.0) for k in start_strike})
    contact = sample(kicker_clips.STRIKE, kicker_clips.SWING)
    follow = sample(kicker_clips.FOLLOW_THROUGH, 0.0)
    assert follow == pytest.approx({k: contact.get(k, 0.0) for k in follow})
