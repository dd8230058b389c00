"""The shootout's rules as pure logic: alternate kickers, five each, early finish, sudden death.

Side 0 kicks first. Kicks alternate 0, 1, 0, 1, ... Regulation is five kicks each; the shootout ends
as soon as one side cannot catch up even by scoring every kick it has left in regulation. Level
after five each: sudden death, one kick each per round, decided when a round ends uneven.

Sudden death is bounded: if it is still level after MAX_SUDDEN_DEATH_ROUNDS rounds (50 kicks in
all), the shootout is decided by a coin toss, `toss`, the side the match's seed picked before
the first kick (MatchSession draws it from the seed, so a replay ends the same way). A match
whose every kick misses (a power-up gale, two walls for keepers) still ends.
"""

from __future__ import annotations

from dataclasses import dataclass, field

REGULATION_KICKS = 5
MAX_SUDDEN_DEATH_ROUNDS = 20
MAX_KICKS = 2 * (REGULATION_KICKS + MAX_SUDDEN_DEATH_ROUNDS)  # the longest shootout there is


@dataclass
class Shootout:
    """The record of a shootout. `record(scored)` is called once per kick taken, in order."""

    regulation: int = REGULATION_KICKS
    first: int = 0
    toss: int = 0  # the side that wins if sudden death is still level after its last round
    record_: tuple[list[bool], list[bool]] = field(default_factory=lambda: ([], []))

    @property
    def kicks_taken(self) -> int:
        return len(self.record_[0]) + len(self.record_[1])

    @property
    def kicker(self) -> int:
        """The side that takes the next kick."""
        return self.first if self.kicks_taken % 2 == 0 else 1 - self.first

    @property
    def keeper(self) -> int:
        return 1 - self.kicker

    @property
    def score(self) -> tuple[int, int]:
        return sum(self.record_[0]), sum(self.record_[1])

    @property
    def taken(self) -> tuple[int, int]:
        return len(self.record_[0]), len(self.record_[1])

    @property
    def sudden_death(self) -> bool:
        """Both sides have taken their regulation kicks: the next kick is sudden death."""
        return min(self.taken) >= self.regulation

    @property
    def went_to_sudden_death(self) -> bool:
        """At least one sudden-death kick has been taken."""
        return self.kicks_taken > 2 * self.regulation

    def _kicks_left(self, side: int) -> int:
        """Kicks `side` is still guaranteed before the shootout can next be decided."""
        taken = self.taken
        if max(taken) < self.regulation or taken[0] != taken[1]:
            target = max(self.regulation, max(taken))
        else:  # a sudden-death round has just ended level: one more kick each
            target = taken[0] + 1 if self.score[0] == self.score[1] else taken[0]
        return target - taken[side]

    @property
    def decided_by_toss(self) -> bool:
        """Every sudden-death round was played and the score is still level."""
        taken = self.taken
        return (taken[0] == taken[1] >= self.regulation + MAX_SUDDEN_DEATH_ROUNDS
                and self.score[0] == self.score[1])

    @property
    def finished(self) -> bool:
        a, b = self.score
        return a + self._kicks_left(0) < b or b + self._kicks_left(1) < a or self.decided_by_toss

    @property
    def winner(self) -> int | None:
        if not self.finished:
            return None
        if self.decided_by_toss:
            return self.toss
        a, b = self.score
        return 0 if a > b else 1

    @property
    def ended_early(self) -> bool:
        """Finished before both sides took all regulation kicks."""
        return self.finished and min(self.taken) < self.regulation

    def record(self, scored: bool) -> int:
        """Record the next kick's result; returns the side that took it."""
        if self.finished:
            raise RuntimeError("the shootout is already decided")
        side = self.kicker
        self.record_[side].append(bool(scored))
        return side

    def history(self) -> list[tuple[int, bool]]:
        """Every kick taken, in order: (side, scored)."""
        out = []
        for i in range(self.kicks_taken):
            side = self.first if i % 2 == 0 else 1 - self.first
            out.append((side, self.record_[side][i // 2]))
        return out

    def board(self, upto: int | None = None, pending: bool | None = None
              ) -> tuple[tuple[int, int], tuple[tuple[str, ...], tuple[str, ...]]]:
        """(score, dots) as the scoreboard shows them after the first `upto` kicks (None: all
        taken) and, when `pending` is not None, kick number `upto` already decided that way:
        the HUD counts a goal the moment the ball is in, before the kick's record is made."""
        kicks = self.history()[:upto]
        if pending is not None:
            i = len(kicks)
            kicks.append((self.first if i % 2 == 0 else 1 - self.first, bool(pending)))
        dots: tuple[list[str], list[str]] = ([], [])
        score = [0, 0]
        for side, scored in kicks:
            dots[side].append("goal" if scored else "miss")
            score[side] += int(scored)
        return (score[0], score[1]), (tuple(dots[0]), tuple(dots[1]))

    def dots(self) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """The kick record for the HUD: "goal" / "miss" per kick taken, per side."""
        return tuple(tuple("goal" if s else "miss" for s in r) for r in self.record_)  # type: ignore
