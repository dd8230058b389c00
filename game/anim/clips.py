"""Keyframed clips: plain data, a deterministic sampler and a cross-fade between two clips.

A clip is a list of keys, each a time and some channel values (a joint's angle in radians, an
offset in metres or a share). A key's time is a phase and a fraction of it: the phases run one
after the other, each as long as the caller says (`durations`: the keeper's push-off and flight
times come from physics) or as its default in seconds. A channel a key leaves out keeps to the
keys that name it; a channel no key names is 0 (every channel is an offset from the pose the
rig starts from). Between two keys a value eases (smoothstep) or runs straight ("linear");
a looping clip wraps round its whole length.

Everything here is plain Python floats in a fixed order of operations: the same clip, time and
durations give the same pose bit for bit, so physics may pose its collision bodies from it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

Pose = dict[str, float]


def smooth(u: float) -> float:
    """Smoothstep of u clamped to 0..1."""
    u = min(max(u, 0.0), 1.0)
    return u * u * (3.0 - 2.0 * u)


@dataclass(frozen=True)
class Key:
    """One keyframe: `at` of phase `phase` (0 its start, 1 its end), these channel values."""

    phase: str
    at: float
    values: tuple[tuple[str, float], ...]


def key(phase: str, at: float, **values: float) -> Key:
    return Key(phase, float(at), tuple(sorted((k, float(v)) for k, v in values.items())))


@dataclass(frozen=True)
class Clip:
    """Keys over phases (name, default seconds or None: the caller must give it)."""

    name: str
    phases: tuple[tuple[str, float | None], ...]
    keys: tuple[Key, ...]
    loop: bool = False
    ease: str = "smooth"  # or "linear"
    channels: tuple[str, ...] = field(init=False)
    # per channel: (index of a key that names it, its value) in key order
    tracks: tuple[tuple[str, tuple[tuple[int, float], ...]], ...] = field(init=False,
                                                                          repr=False)

    def __post_init__(self) -> None:
        names = {p for p, _ in self.phases}
        for k in self.keys:
            if k.phase not in names:
                raise ValueError(f"clip {self.name!r}: key in unknown phase {k.phase!r}")
        if self.ease not in ("smooth", "linear"):
            raise ValueError(f"clip {self.name!r}: ease {self.ease!r} is smooth or linear")
        channels = tuple(sorted({c for k in self.keys for c, _ in k.values}))
        object.__setattr__(self, "channels", channels)
        object.__setattr__(self, "tracks", tuple(
            (c, tuple((i, v) for i, k in enumerate(self.keys) for name, v in k.values
                      if name == c)) for c in channels))

    def phase_starts(self, durations: Mapping[str, float] | None = None
                     ) -> dict[str, tuple[float, float]]:
        """Each phase's (start, length) in seconds."""
        out, start = {}, 0.0
        for name, default in self.phases:
            length = (durations or {}).get(name, default)
            if length is None:
                raise ValueError(f"clip {self.name!r}: phase {name!r} needs a duration")
            length = max(float(length), 0.0)
            out[name] = (start, length)
            start += length
        return out

    def length(self, durations: Mapping[str, float] | None = None) -> float:
        starts = self.phase_starts(durations)
        last = self.phases[-1][0]
        return starts[last][0] + starts[last][1]

    def times(self, durations: Mapping[str, float] | None = None) -> list[float]:
        """Each key's time in seconds."""
        starts = self.phase_starts(durations)
        return [starts[k.phase][0] + k.at * starts[k.phase][1] for k in self.keys]

    def mirrored(self, name: str) -> Clip:
        """The same clip with every `_l` channel swapped for its `_r` one (a dive to the other
        side) and `side` channels negated."""
        keys = tuple(Key(k.phase, k.at, tuple(sorted((_mirror(c), -v if c.endswith("side")
                                                       else v) for c, v in k.values)))
                     for k in self.keys)
        return Clip(name, self.phases, keys, self.loop, self.ease)


def _mirror(channel: str) -> str:
    if channel.endswith("_l"):
        return channel[:-2] + "_r"
    if channel.endswith("_r"):
        return channel[:-2] + "_l"
    return channel


def sample(clip: Clip, t: float, durations: Mapping[str, float] | None = None) -> Pose:
    """The clip's channels `t` seconds after it started."""
    return sample_plan(plan(clip, durations), clip.ease, t)


Plan = tuple[tuple[tuple[str, list[tuple[float, float]]], ...], float, bool]


def plan(clip: Clip, durations: Mapping[str, float] | None = None) -> Plan:
    """What `sample` needs of a clip and its durations, whatever the time: each channel's
    (time, value) keys, the clip's length and whether it wraps. A Track keeps its clip's plan,
    so the keeper's pose, sampled every frame, does not lay the keys out again each time."""
    starts = clip.phase_starts(durations)
    times = [starts[k.phase][0] + k.at * starts[k.phase][1] for k in clip.keys]
    last = starts[clip.phases[-1][0]]
    total = last[0] + last[1]
    wrap = clip.loop and total > 0.0
    tracks = []
    for channel, keyed in clip.tracks:
        track = [(times[i], v) for i, v in keyed]
        if wrap:  # the first key again one length later
            track.append((track[0][0] + total, track[0][1]))
        tracks.append((channel, track))
    return tuple(tracks), total, wrap


def sample_plan(laid: Plan, ease: str, t: float) -> Pose:
    """`sample` from a clip's plan (the same numbers, bit for bit)."""
    tracks, total, wrap = laid
    if wrap:
        t = math.fmod(t, total)
        if t < 0.0:
            t += total
    return {channel: _at(track, t, ease) for channel, track in tracks}


def _at(track: list[tuple[float, float]], t: float, ease: str) -> float:
    if t <= track[0][0]:
        return track[0][1]
    for k in range(1, len(track)):  # the first key at or after t, and the one before it
        t1, v1 = track[k]
        if t <= t1:
            t0, v0 = track[k - 1]
            if t1 - t0 <= 1e-12:
                return v1
            u = (t - t0) / (t1 - t0)
            w = smooth(u) if ease == "smooth" else u
            return v0 + (v1 - v0) * w
    return track[-1][1]


def blend(a: Mapping[str, float], b: Mapping[str, float], w: float) -> Pose:
    """(1 - w) a + w b over both clips' channels (a missing one is 0)."""
    if w <= 0.0:
        return dict(a)
    if w >= 1.0:
        return dict(b)
    out: Pose = {}
    for c in sorted(set(a) | set(b)):
        x, y = a.get(c, 0.0), b.get(c, 0.0)
        out[c] = x + (y - x) * w
    return out


@dataclass
class Track:
    """What one layer of a body plays: the clip now, from when, for how long its phases last,
    and the pose it left when it took over from the one before (cross-faded over `fade` s)."""

    fade: float = 0.12
    clip: Clip | None = None
    start: float = 0.0  # the clip's time 0
    switched: float = 0.0  # when it took over (the cross-fade runs from here)
    durations: dict[str, float] = field(default_factory=dict)
    was: Pose = field(default_factory=dict)
    # the clip's plan for its durations, and what it was made for (clip, durations' items)
    _plan: Plan | None = field(default=None, init=False, repr=False, compare=False)
    _plan_of: tuple = field(default=(), init=False, repr=False, compare=False)

    def play(self, clip: Clip | None, time: float,
             durations: Mapping[str, float] | None = None, start: float | None = None,
             cut: bool = False) -> None:
        """Switch to `clip` at `time`, its own time 0 at `start` (default `time`: a dive's
        clip starts at the launch even when it is first asked for a frame later). The same clip
        again goes on; None is no clip, a pose of zeros, faded to. `cut`: no cross-fade (a body
        that starts in this clip)."""
        same = clip is self.clip or (clip is not None and self.clip is not None
                                     and clip.name == self.clip.name)
        if same:
            return
        self.was = self.pose(time)
        self.clip = clip
        self.switched = float(time)
        self.start = float(time if start is None else start)
        self.durations = dict(durations or {})
        if cut:
            self.switched = self.start - self.fade

    def pose(self, time: float) -> Pose:
        now: Pose = {}
        if self.clip is not None:
            made_for = (self.clip, tuple(self.durations.items()))
            if (self._plan is None or made_for[0] is not self._plan_of[0]
                    or made_for[1] != self._plan_of[1]):
                self._plan = plan(self.clip, self.durations)
                self._plan_of = made_for
            now = sample_plan(self._plan, self.clip.ease, time - self.start)
        if self.fade > 0.0 and time - self.switched < self.fade:
            return blend(self.was, now, smooth((time - self.switched) / self.fade))
        return now


def overlay(base: Mapping[str, float], top: Mapping[str, float], w: float) -> Pose:
    """`base` with each channel `top` names moved toward it by w (0: base, 1: top's): a layer
    over part of the body, the rest of it left as `base` has it."""
    out = dict(base)
    for c in sorted(top):
        x = out.get(c, 0.0)
        out[c] = x + (top[c] - x) * min(max(w, 0.0), 1.0)
    return out
