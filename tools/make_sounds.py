#!/usr/bin/env python3
"""Synthesise the game's sounds with numpy and write them to data/sounds/ as 16-bit mono WAVs.

`python tools/make_sounds.py` regenerates every file bit for bit (fixed seeds), so the shipped
sounds are the project's own and can be rebuilt from this script alone.
"""

from __future__ import annotations

import sys
import wave
from pathlib import Path

import numpy as np

RATE = 22050
OUT = Path(__file__).resolve().parent.parent / "data" / "sounds"


def _t(seconds: float) -> np.ndarray:
    return np.arange(int(RATE * seconds)) / RATE


def _lowpass(x: np.ndarray, cutoff: float) -> np.ndarray:
    """One-pole low-pass (the filter a leather thud or distant crowd needs, nothing fancier)."""
    a = np.exp(-2 * np.pi * cutoff / RATE)
    y = np.empty_like(x)
    acc = 0.0
    for i, v in enumerate(x):  # offline tool, a few seconds of audio: a plain loop is fine
        acc = (1 - a) * v + a * acc
        y[i] = acc
    return y


def kick(rng) -> np.ndarray:
    t = _t(0.25)
    pitch = 140 * np.exp(-t * 18) + 50  # a falling thump: boot on leather
    body = np.sin(2 * np.pi * np.cumsum(pitch) / RATE) * np.exp(-t * 22)
    slap = rng.normal(0, 1, t.size) * np.exp(-t * 90)
    return 0.9 * body + 0.35 * _lowpass(slap, 3000)


def post(rng) -> np.ndarray:
    t = _t(1.2)
    partials = [(523.0, 1.0, 3.0), (1410.0, 0.6, 4.5), (2720.0, 0.35, 6.0), (4190.0, 0.2, 8.0)]
    ring = sum(a * np.sin(2 * np.pi * f * t) * np.exp(-t * d) for f, a, d in partials)
    clank = rng.normal(0, 1, t.size) * np.exp(-t * 60)
    return 0.5 * ring + 0.3 * clank


def net(rng) -> np.ndarray:
    t = _t(0.6)
    swish = _lowpass(rng.normal(0, 1, t.size), 1800) * np.sin(np.pi * np.minimum(t / 0.6, 1))
    return 2.5 * swish * np.exp(-t * 3)


def whistle(rng) -> np.ndarray:
    t = _t(0.7)
    trill = 1 + 0.5 * (np.sin(2 * np.pi * 28 * t) > 0)  # the pea rattling in the whistle
    tone = np.sin(2 * np.pi * (2900 + 40 * np.sin(2 * np.pi * 28 * t)) * t) * trill
    envelope = np.minimum(1, t / 0.02) * np.minimum(1, (0.7 - t) / 0.05)
    return 0.35 * tone * envelope + 0.02 * rng.normal(0, 1, t.size) * envelope


def crowd(rng, seconds: float = 4.0) -> np.ndarray:
    t = _t(seconds)
    murmur = _lowpass(rng.normal(0, 1, t.size), 700)
    swell = 1 + 0.25 * np.sin(2 * np.pi * t / seconds)  # one full cycle: loops without a seam
    fade = np.minimum(1, np.minimum(t, seconds - t) / 0.05)  # no click at the loop point
    return 3.0 * murmur * swell * fade


def cheer(rng) -> np.ndarray:
    t = _t(2.0)
    roar = _lowpass(rng.normal(0, 1, t.size), 1400)
    return 4.0 * roar * np.minimum(1, t / 0.15) * np.exp(-t * 1.2)


def groan(rng) -> np.ndarray:
    t = _t(1.5)
    voices = _lowpass(rng.normal(0, 1, t.size), 400)
    moan = np.sin(2 * np.pi * (220 - 60 * t) * t) * 0.15
    return (3.5 * voices + moan) * np.minimum(1, t / 0.1) * np.exp(-t * 1.5)


def power(rng) -> np.ndarray:
    """A special power starts: a rising shimmer (two detuned sweeps)."""
    t = _t(0.5)
    sweep = 440 + 900 * t / 0.5
    tone = sum(np.sin(2 * np.pi * np.cumsum(sweep * d) / RATE) for d in (1.0, 1.5, 2.01))
    sparkle = _lowpass(rng.normal(0, 1, t.size), 6000) * 0.15
    return (0.3 * tone + sparkle) * np.minimum(1, t / 0.02) * np.exp(-t * 4)


def refused(rng) -> np.ndarray:
    """A press that does nothing (no uses left, cooling down): a short low buzz, twice."""
    t = _t(0.3)
    buzz = np.sign(np.sin(2 * np.pi * 110 * t)) * 0.3 + 0.02 * rng.normal(0, 1, t.size)
    gate = ((t % 0.15) < 0.1).astype(float)
    return _lowpass(buzz * gate, 1200) * np.exp(-t * 3)


SOUNDS = {"kick": kick, "post": post, "net": net, "whistle": whistle, "crowd": crowd,
          "crowd_cheer": cheer, "crowd_groan": groan, "power": power, "refused": refused}


def write_wav(path: Path, samples: np.ndarray) -> None:
    peak = float(np.abs(samples).max()) or 1.0
    pcm = np.round(samples / peak * 0.9 * 32767).astype("<i2")
    tmp = path.with_suffix(".wav.tmp")
    with wave.open(str(tmp), "wb") as out:
        out.setnchannels(1)
        out.setsampwidth(2)
        out.setframerate(RATE)
        out.writeframes(pcm.tobytes())
    tmp.replace(path)


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    for i, (name, make) in enumerate(SOUNDS.items()):
        write_wav(OUT / f"{name}.wav", make(np.random.default_rng(1000 + i)))
        print(f"wrote {OUT / name}.wav")
    return 0


if __name__ == "__main__":
    sys.exit(main())
