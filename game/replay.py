"""Replay files: every kick of a match as its setup (seed, keeper numbers, wind, preset) and the
two players' inputs per fixed step. Playing the inputs into a fresh world gives the same kick, bit
for bit; each kick also stores its final ball position exactly (float.hex) to prove it.

Format (JSON, UTF-8), version 1:

    {"format": "shootout-replay", "version": 1, "physics": "game.physics",
     "matches": [{"seed": 7, "preset": "medium", "score": [4, 3], "winner": 0,
                  "sides": [{"name": "...", "character": "titan", "cpu": "hard" | null,
                             "keeper": {"height": 1.9, ...}}, {...}],
                  "kicks": [{"index": 0, "kicker": 0, "seed": 123, "preset": "medium",
                             "keeper": {...}, "wind": [1.2, 0.0, 0.0],
                             "powers": ["titan", null], "powers_started": [[40, 1]],
                             "powerup": "big_gloves" | null, "timeouts": [8.0, 3.0] | [null, null],
                             "inputs": [[p1, p2, n], ...], "outcome": "goal",
                             "ball": ["0x1.2p+1", "0x1.cp-4", "-0x1.8p+0"]}]}]}

`inputs` is run-length encoded: n consecutive steps with player 1's code p1 and player 2's code p2
(`game.input.actions.Controls.code`: held action bits | pressed bits << 16, bits in the order of
game.settings.ACTIONS). `powers` names the character whose special power each side had (looked
up in the content at playback), `powers_started` the [step, side] where a power started: a replay
starts powers there rather than re-judging the special key, because whether a press worked
depended on uses and cooldown left over from earlier kicks. `powerup` names the power-up that
appeared for the kick (drawn from its seed; recorded so a replay applies the same one at the
strike; missing in older files: none). `timeouts` are the kick's idle timeouts in seconds (aim,
meter; null: none), which a replay needs to time out where the kick did; older files lack it and
had the fixed 8 s and 3 s. Sides are counted from 0 here as everywhere (`kicker`, `winner`: side 0
is player 1, who kicks first). Files are written atomically.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from game.match.kick import LEGACY_TIMEOUTS, KickSetup
from game.match.session import KickResult, MatchSession, Side
from game.settings import PRESETS, atomic_write_text

FORMAT = "shootout-replay"
VERSION = 1


class ReplayError(ValueError):
    """A replay file that cannot be played; the message names the file and the field."""


@dataclass
class ReplayKick:
    setup: KickSetup
    inputs: list[tuple[int, int]]
    outcome: str
    ball_hex: list[str]
    activations: list[tuple[int, int]] = field(default_factory=list)


@dataclass
class ReplayMatch:
    seed: int
    preset: str
    sides: tuple[Side, Side]
    kicks: list[ReplayKick] = field(default_factory=list)
    score: tuple[int, int] = (0, 0)
    winner: int | None = None


@dataclass
class Replay:
    physics: str = ""
    matches: list[ReplayMatch] = field(default_factory=list)


def run_length(inputs: list[tuple[int, int]]) -> list[list[int]]:
    out: list[list[int]] = []
    for p1, p2 in inputs:
        if out and out[-1][0] == p1 and out[-1][1] == p2:
            out[-1][2] += 1
        else:
            out.append([p1, p2, 1])
    return out


def expand(runs: list[list[int]]) -> list[tuple[int, int]]:
    return [(int(p1), int(p2)) for p1, p2, n in runs for _ in range(int(n))]


def match_from_session(session: MatchSession) -> ReplayMatch:
    kicks = [ReplayKick(r.setup, r.inputs, r.outcome, r.ball_hex, r.activations)
             for r in session.results]
    return ReplayMatch(session.seed, session.preset, session.sides, kicks, session.rules.score,
                       session.rules.winner)


def _side_json(side: Side) -> dict[str, Any]:
    return {"name": side.name, "character": side.character, "cpu": side.cpu,
            "keeper": dict(side.keeper), "primary": list(side.primary),
            "secondary": list(side.secondary)}


def _kick_json(k: ReplayKick | KickResult) -> dict[str, Any]:
    s = k.setup
    return {"index": s.index, "kicker": s.kicker, "seed": s.seed, "preset": s.preset,
            "keeper": dict(s.keeper), "wind": list(s.wind), "powers": list(s.powers),
            "powerup": s.powerup, "timeouts": list(s.timeouts),
            "inputs": run_length(k.inputs), "powers_started": [list(a) for a in k.activations],
            "outcome": k.outcome, "ball": list(k.ball_hex)}


def to_json(replay: Replay) -> str:
    matches = [{"seed": m.seed, "preset": m.preset, "score": list(m.score), "winner": m.winner,
                "sides": [_side_json(s) for s in m.sides],
                "kicks": [_kick_json(k) for k in m.kicks]} for m in replay.matches]
    return json.dumps({"format": FORMAT, "version": VERSION, "physics": replay.physics,
                       "matches": matches}, indent=1) + "\n"


def save(replay: Replay, path: Path) -> Path:
    return atomic_write_text(Path(path), to_json(replay))


def _need(tree: dict, key: str, kind, where: str):
    if not isinstance(tree, dict) or key not in tree:
        raise ReplayError(f"{where}: missing field {key!r}")
    value = tree[key]
    if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
        names = " or ".join(k.__name__ for k in (kind if isinstance(kind, tuple) else (kind,)))
        raise ReplayError(f"{where}.{key}: expected {names}, got {type(value).__name__}")
    return value


def load(path: Path) -> Replay:
    """Read and check a replay file; raises ReplayError naming the file and the field."""
    path = Path(path)
    try:
        tree = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ReplayError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ReplayError(f"{path}: cannot be read ({exc})") from None
    except json.JSONDecodeError as exc:
        raise ReplayError(f"{path}:{exc.lineno}: not valid JSON ({exc.msg})") from None
    where = str(path)
    if _need(tree, "format", str, where) != FORMAT:
        raise ReplayError(f"{where}.format: expected {FORMAT!r}")
    if _need(tree, "version", int, where) != VERSION:
        raise ReplayError(f"{where}.version: {tree['version']} is not supported (only {VERSION})")
    replay = Replay(physics=str(tree.get("physics", "")))
    for mi, m in enumerate(_need(tree, "matches", list, where)):
        mw = f"{where}.matches[{mi}]"
        sides = []
        for si, s in enumerate(_need(m, "sides", list, mw)[:2]):
            sw = f"{mw}.sides[{si}]"
            sides.append(Side(name=_need(s, "name", str, sw), character=str(s.get(
                "character", "default")), keeper=_keeper(_need(s, "keeper", dict, sw), sw),
                cpu=s.get("cpu"), primary=_numbers(s.get("primary", [0.85, 0.15, 0.15]), 3,
                                                   f"{sw}.primary"),
                secondary=_numbers(s.get("secondary", [0.1, 0.1, 0.1]), 3, f"{sw}.secondary")))
        if len(sides) != 2:
            raise ReplayError(f"{mw}.sides: expected two sides")
        match = ReplayMatch(seed=_seed(m, mw), preset=_preset(m, mw),
                            sides=(sides[0], sides[1]),
                            score=_numbers(m.get("score", [0, 0]), 2, f"{mw}.score"),
                            winner=m.get("winner"))
        for ki, k in enumerate(_need(m, "kicks", list, mw)):
            kw = f"{mw}.kicks[{ki}]"
            wind = _numbers(_need(k, "wind", list, kw), 3, f"{kw}.wind")
            setup = KickSetup(index=_need(k, "index", int, kw), kicker=_need(k, "kicker", int, kw),
                              seed=_seed(k, kw), keeper=_keeper(
                                  _need(k, "keeper", dict, kw), kw),
                              wind=tuple(float(w) for w in wind),
                              preset=_preset(k, kw),
                              powers=_powers(k.get("powers", [None, None]), kw),
                              powerup=_powerup(k.get("powerup"), kw),
                              timeouts=_timeouts(k, kw))
            if setup.kicker not in (0, 1):
                raise ReplayError(f"{kw}.kicker: expected side 0 or 1, got {setup.kicker}")
            runs = _need(k, "inputs", list, kw)
            if not all(isinstance(r, list) and len(r) == 3 and all(isinstance(v, int) for v in r)
                       for r in runs):
                raise ReplayError(f"{kw}.inputs: expected [p1, p2, count] triples of integers")
            started = k.get("powers_started", [])
            if not all(isinstance(a, list) and len(a) == 2 and all(isinstance(v, int) for v in a)
                       for a in started):
                raise ReplayError(f"{kw}.powers_started: expected [step, side] pairs of integers")
            match.kicks.append(ReplayKick(setup, expand(runs), _need(k, "outcome", str, kw),
                                          [str(v) for v in _need(k, "ball", list, kw)],
                                          [(a[0], a[1]) for a in started]))
        replay.matches.append(match)
    return replay


def _numbers(value, count: int, where: str) -> tuple:
    """`count` numbers (a wind, a colour, a score) as a tuple, or a ReplayError naming the field."""
    if not (isinstance(value, list) and len(value) == count
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)):
        raise ReplayError(f"{where}: expected a list of {count} numbers")
    return tuple(value)


def _seed(tree: dict, where: str) -> int:
    """A seed: numpy's SeedSequence (every world and CPU draw) takes no negative ones."""
    seed = _need(tree, "seed", int, where)
    if seed < 0:
        raise ReplayError(f"{where}.seed: {seed} is negative")
    return seed


def _preset(tree: dict, where: str) -> str:
    """A physics preset name (game.settings.PRESETS): an unknown one would fail mid-playback."""
    preset = _need(tree, "preset", str, where)
    if preset not in PRESETS:
        raise ReplayError(f"{where}.preset: {preset!r} is not one of {', '.join(PRESETS)}")
    return preset


def _powers(value, where: str) -> tuple[str | None, str | None]:
    if not (isinstance(value, list) and len(value) == 2
            and all(v is None or isinstance(v, str) for v in value)):
        raise ReplayError(f"{where}.powers: expected two character ids (or null)")
    return (value[0], value[1])


def _timeouts(tree: dict, where: str) -> tuple[float | None, float | None]:
    """The kick's idle timeouts ([aim, meter] seconds, null: none). Files from before they were
    a setting lack the field: every kick then had the old fixed ones."""
    if "timeouts" not in tree:
        return LEGACY_TIMEOUTS
    value = tree["timeouts"]
    if not (isinstance(value, list) and len(value) == 2 and all(
            v is None or (isinstance(v, int | float) and not isinstance(v, bool)
                          and 0.0 < float(v) <= 600.0) for v in value)):
        raise ReplayError(f"{where}.timeouts: expected [aim, meter] seconds (0-600) or null")
    return (None if value[0] is None else float(value[0]),
            None if value[1] is None else float(value[1]))


def _powerup(value, where: str) -> str | None:
    if value is not None and not isinstance(value, str):
        raise ReplayError(f"{where}.powerup: expected a power-up id (or null)")
    return value


def _keeper(tree: dict, where: str) -> dict[str, float]:
    out = {}
    for key in ("height", "reach", "speed", "dive", "reaction"):
        value = _need(tree, key, (int, float), f"{where}.keeper")
        out[key] = float(value)
    return out
