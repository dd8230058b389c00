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

Files are read with the game's bounded reader (`game.safe_read`) and checked field by field
before anything is played: at most MAX_REPLAY_BYTES, MAX_MATCHES matches, MAX_KICKS kicks a match
(the longest shootout the rules allow), MAX_KICK_STEPS steps a kick (the longest a kick can
last), keeper numbers inside the physics' ranges, a wind of finite numbers of at most MAX_WIND
m/s, names without control characters. A file that breaks any of these is a ReplayError naming
the file and the field's path (exit 2), so nothing is skipped silently.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from game.match.kick import FLIGHT_TIMEOUT, LEGACY_TIMEOUTS, RUNUP_TIME, KickSetup
from game.match.rules import MAX_KICKS
from game.match.session import KickResult, MatchSession, Side
from game.safe_read import FileRefused, control_character, parse_json, read_text, shown
from game.settings import PRESETS, atomic_write_text

FORMAT = "shootout-replay"
VERSION = 1
MAX_REPLAY_BYTES = 8 * 1024 * 1024  # a 200-kick soak's file is about 1 MB
MAX_MATCHES = 100
# every phase of a kick times out, so no kick is longer than all of them (60 steps a second)
# A person may take his time (idle timeouts are off by default): an hour to aim and set the
# meter, then the run-up and the flight
MAX_AIM_SECONDS = 3600.0
MAX_KICK_STEPS = math.ceil((MAX_AIM_SECONDS + RUNUP_TIME + FLIGHT_TIMEOUT) * 60) + 60
MAX_WIND = 40.0  # m/s each way: a scene's wind is at most this (game.scene_files)
MAX_CODE = 1 << 24  # a Controls code: held bits | pressed bits << 16, eight actions each
MAX_NAME = 40
OUTCOMES = ("goal", "saved", "post", "wide", "over")  # game.physics.world.Outcome.kind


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


def replay_kicks(replay: Replay, only_last: bool = False) -> list[tuple[ReplayMatch, ReplayKick]]:
    """(match, kick record) pairs in the order they were played."""
    kicks = [(match, record) for match in replay.matches for record in match.kicks]
    return kicks[-1:] if only_last else kicks


def estimated_frames(kicks: list[tuple[ReplayMatch, ReplayKick]]) -> int:
    """A quick guess at a clip's length (the recorded steps), for a progress bar to start
    from before the exact count (game.replay_export.replay_steps) is known."""
    return sum(len(record.inputs) for _, record in kicks)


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
        tree = parse_json(read_text(path, MAX_REPLAY_BYTES, what="the replay file"))
    except FileRefused as exc:
        raise ReplayError(exc.at(shown(path))) from None
    where = shown(path)
    if _need(tree, "format", str, where) != FORMAT:
        raise ReplayError(f"{where}.format: expected {FORMAT!r}")
    if _need(tree, "version", int, where) != VERSION:
        raise ReplayError(f"{where}.version: {tree['version']} is not supported (only {VERSION})")
    replay = Replay(physics=_text(tree.get("physics", ""), f"{where}.physics", 200))
    matches = _need(tree, "matches", list, where)
    _at_most(matches, MAX_MATCHES, f"{where}.matches", "matches")
    for mi, m in enumerate(matches):
        mw = f"{where}.matches[{mi}]"
        sides = []
        for si, s in enumerate(_need(m, "sides", list, mw)[:2]):
            sw = f"{mw}.sides[{si}]"
            cpu = s.get("cpu")
            if cpu is not None:
                cpu = _text(cpu, f"{sw}.cpu", MAX_NAME)
            sides.append(Side(name=_text(_need(s, "name", str, sw), f"{sw}.name", MAX_NAME),
                              character=_text(s.get("character", "default"), f"{sw}.character",
                                              MAX_NAME),
                              keeper=_keeper(_need(s, "keeper", dict, sw), sw), cpu=cpu,
                              primary=_colour(s.get("primary", [0.85, 0.15, 0.15]),
                                              f"{sw}.primary"),
                              secondary=_colour(s.get("secondary", [0.1, 0.1, 0.1]),
                                                f"{sw}.secondary")))
        if len(sides) != 2:
            raise ReplayError(f"{mw}.sides: expected two sides")
        winner = m.get("winner")
        if winner not in (None, 0, 1) or isinstance(winner, bool):
            raise ReplayError(f"{mw}.winner: expected side 0 or 1 (or null)")
        score = _numbers(m.get("score", [0, 0]), 2, f"{mw}.score")
        if not all(isinstance(v, int) and 0 <= v <= MAX_KICKS for v in score):
            raise ReplayError(f"{mw}.score: expected two goal counts from 0 to {MAX_KICKS}")
        match = ReplayMatch(seed=_seed(m, mw), preset=_preset(m, mw),
                            sides=(sides[0], sides[1]), score=score, winner=winner)
        kicks = _need(m, "kicks", list, mw)
        _at_most(kicks, MAX_KICKS, f"{mw}.kicks", "kicks (the longest shootout)")
        for ki, k in enumerate(kicks):
            match.kicks.append(_kick(k, f"{mw}.kicks[{ki}]"))
        replay.matches.append(match)
    return replay


def _kick(k: dict, kw: str) -> ReplayKick:
    wind = _numbers(_need(k, "wind", list, kw), 3, f"{kw}.wind")
    if not all(math.isfinite(w) and abs(w) <= MAX_WIND for w in wind):
        raise ReplayError(f"{kw}.wind: each part must be a finite number from {-MAX_WIND} to "
                          f"{MAX_WIND} m/s")
    setup = KickSetup(index=_need(k, "index", int, kw), kicker=_need(k, "kicker", int, kw),
                      seed=_seed(k, kw), keeper=_keeper(_need(k, "keeper", dict, kw), kw),
                      wind=(float(wind[0]), float(wind[1]), float(wind[2])),
                      preset=_preset(k, kw),
                      powers=_powers(k.get("powers", [None, None]), kw),
                      powerup=_powerup(k.get("powerup"), kw), timeouts=_timeouts(k, kw))
    if not 0 <= setup.index < MAX_KICKS:
        raise ReplayError(f"{kw}.index: expected 0 to {MAX_KICKS - 1}, got {setup.index}")
    if setup.kicker not in (0, 1):
        raise ReplayError(f"{kw}.kicker: expected side 0 or 1, got {setup.kicker}")
    runs = _need(k, "inputs", list, kw)
    _at_most(runs, MAX_KICK_STEPS, f"{kw}.inputs", "runs")
    steps = 0
    for ri, r in enumerate(runs):
        if not (isinstance(r, list) and len(r) == 3
                and all(isinstance(v, int) and not isinstance(v, bool) for v in r)):
            raise ReplayError(f"{kw}.inputs[{ri}]: expected a [p1, p2, count] triple of integers")
        if not (0 <= r[0] < MAX_CODE and 0 <= r[1] < MAX_CODE and r[2] >= 1):
            raise ReplayError(f"{kw}.inputs[{ri}]: codes are 0 to {MAX_CODE - 1} and the count "
                              "at least 1")
        steps += r[2]
        if steps > MAX_KICK_STEPS:
            raise ReplayError(f"{kw}.inputs[{ri}]: the kick passes {MAX_KICK_STEPS} steps, "
                              "longer than any kick can last")
    started = k.get("powers_started", [])
    if not (isinstance(started, list) and len(started) <= 2 * MAX_KICK_STEPS and all(
            isinstance(a, list) and len(a) == 2 and all(isinstance(v, int) for v in a)
            and 0 <= a[0] <= steps and a[1] in (0, 1) for a in started)):
        raise ReplayError(f"{kw}.powers_started: expected [step, side] pairs of integers (a step "
                          "of the kick, side 0 or 1)")
    outcome = _need(k, "outcome", str, kw)
    if outcome not in OUTCOMES:
        raise ReplayError(f"{kw}.outcome: {_text(outcome[:20], f'{kw}.outcome', 20)!r} is not "
                          f"one of {', '.join(OUTCOMES)}")
    ball = _need(k, "ball", list, kw)
    try:
        if len(ball) != 3 or not all(math.isfinite(float.fromhex(v)) for v in ball):
            raise ValueError
    except (TypeError, ValueError):
        raise ReplayError(f"{kw}.ball: expected 3 finite numbers written by float.hex") from None
    return ReplayKick(setup, expand(runs), outcome, list(ball), [(a[0], a[1]) for a in started])


def _at_most(items: list, limit: int, where: str, what: str) -> None:
    if len(items) > limit:
        raise ReplayError(f"{where}: {len(items)} {what}; a replay holds at most {limit}")


def _text(value, where: str, limit: int) -> str:
    """A short string without control characters (names are drawn on screen and printed)."""
    if not isinstance(value, str):
        raise ReplayError(f"{where}: expected text, got {type(value).__name__}")
    bad = control_character(value)
    if bad:
        raise ReplayError(f"{where}: holds the control character {bad}")
    if len(value) > limit:
        raise ReplayError(f"{where}: longer than {limit} characters")
    return value


def _colour(value, where: str) -> tuple:
    colour = _numbers(value, 3, where)
    if not all(0.0 <= c <= 1.0 for c in colour):
        raise ReplayError(f"{where}: each part is from 0 to 1")
    return colour


def _numbers(value, count: int, where: str) -> tuple:
    """`count` numbers (a wind, a colour, a score) as a tuple, or a ReplayError naming the field."""
    if not (isinstance(value, list) and len(value) == count
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)):
        raise ReplayError(f"{where}: expected a list of {count} numbers")
    return tuple(value)


def _seed(tree: dict, where: str) -> int:
    """A seed: numpy's SeedSequence (every world and CPU draw) takes no negative ones."""
    seed = _need(tree, "seed", int, where)
    if not 0 <= seed < 1 << 64:
        raise ReplayError(f"{where}.seed: {seed} is not from 0 to 2**64 - 1")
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
    for i, v in enumerate(value):
        if v is not None:
            _text(v, f"{where}.powers[{i}]", MAX_NAME)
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
    return value if value is None else _text(value, f"{where}.powerup", MAX_NAME)


def _keeper(tree: dict, where: str) -> dict[str, float]:
    """A keeper's numbers, each inside the range the physics accepts (KeeperSpec's)."""
    from game.physics.keeper import RANGES

    out = {}
    for key, (lo, hi) in RANGES.items():
        value = float(_need(tree, key, (int, float), f"{where}.keeper"))
        if not lo <= value <= hi:
            raise ReplayError(f"{where}.keeper.{key}: {value!r} is outside {lo} to {hi}")
        out[key] = value
    return out
