"""What one run of the game did, kick by kick: the headless summary's `kicks`, `matches`,
`finite`, `memory_mb` and `replay_identical`, and the bad input met (`refused`: exit 2).

App keeps one (`app.record`); the match, replay and results screens write into it, the loop
notes the physics' finiteness and the frames a result banner was drawn. Plain data and the
standard library: no pygame, no game package.
"""

from __future__ import annotations

import os
from typing import Any


def memory_mb() -> float:
    """This process's resident memory now (not the peak), from /proc where there is one."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20
    except (OSError, ValueError):
        import resource

        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


class RunRecord:
    """The run's kicks and matches as the summary reports them."""

    def __init__(self, kick_target: int | None = None) -> None:
        self.kick_target = kick_target  # autoplay: stop after this many kicks (None: a match)
        self.kicks: list[dict[str, Any]] = []
        self.matches: list[dict[str, Any]] = []
        self.finite = True  # the physics stayed finite on every step
        self.refused: list[str] = []  # bad input met during the run (exit 2 at the end)
        self.replay_identical: bool | None = None
        self.memory: dict[str, float] = {"start": round(memory_mb(), 1)}
        self.banner_frames = 0  # drawn match frames showing the current kick's result banner
        self._match_no = 0

    def begin_match(self) -> None:
        self._match_no = len(self.matches) + 1

    def kick(self, session: Any, result: Any) -> None:
        """A kick of the match being played ended (game.match.session's KickResult)."""
        kick = session.kick
        self.finite = self.finite and bool(kick.world.finite) and not getattr(
            kick.world, "nonfinite_frames", 0)
        side = result.setup.kicker
        self.kicks.append({
            "match": self._match_no, "kick": result.setup.index + 1,
            "kicker": session.sides[side].name, "kicker_side": side,
            "outcome": result.outcome, "scored": result.scored,
            "score": list(session.rules.score),
            "sudden_death": result.setup.index >= 2 * session.rules.regulation,
            "banner_frames": self.banner_frames,
            "replay_score": None,  # set by the kick's replay when it starts (none: no replay)
        })
        self.banner_frames = 0
        if len(self.kicks) == 10:
            self.memory["after_10_kicks"] = round(memory_mb(), 1)

    def replay_score(self, score: Any) -> None:
        """The kick replay's scoreboard as it started, into the last kick's entry."""
        if self.kicks and "replay_score" in self.kicks[-1]:
            self.kicks[-1]["replay_score"] = [int(score[0]), int(score[1])]

    def match_ended(self, session: Any) -> None:
        rules = session.rules
        self.matches.append({
            "score": list(rules.score), "winner": session.sides[rules.winner].name,
            "winner_side": rules.winner, "kicks": rules.kicks_taken,
            "ended_early": rules.ended_early, "sudden_death": rules.went_to_sudden_death,
        })

    def match_abandoned(self, session: Any) -> None:
        """A match left for the menu after some kicks."""
        self.matches.append({"score": list(session.rules.score), "winner": None,
                             "winner_side": None, "kicks": session.rules.kicks_taken,
                             "abandoned": True})

    def replayed_kick(self, match: Any, record: Any, outcome: str, identical: bool) -> None:
        """A kick of a replay file played again: its outcome now, and whether it is the one
        the file recorded."""
        side = record.setup.kicker
        self.kicks.append({"kick": record.setup.index + 1, "kicker": match.sides[side].name,
                           "kicker_side": side, "outcome": outcome,
                           "recorded_outcome": record.outcome, "identical": identical})
        self.replay_identical = identical if self.replay_identical is None else (
            self.replay_identical and identical)

    def replay_file_played(self, replay: Any) -> None:
        """A replay file ran out: its matches as the file scored them."""
        if replay is not None and replay.matches:
            self.matches = [{"score": list(m.score), "kicks": len(m.kicks)}
                            for m in replay.matches]

    def autoplay_done(self) -> bool:
        if not self.matches:
            return False
        return self.kick_target is None or len(self.kicks) >= self.kick_target

    def last_score(self) -> list[int] | None:
        """The score the summary ends on: the last match's, else the last kick's."""
        if self.matches:
            return self.matches[-1]["score"]
        return self.kicks[-1]["score"] if self.kicks and "score" in self.kicks[-1] else None
