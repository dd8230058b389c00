"""The kick's outcome, read from what the match kernel tracked (goal, catch, crossing, contacts)
and the ball's state at each frame's end: decided once, never changed after.

Plain Python over the kernel's arrays (kernels.T_*, kernels.B_*); MatchWorld asks once a frame.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from game.physics import kernels as K
from game.physics.constants import (
    GOAL_AREA_DEPTH,
    GOAL_AREA_HALF_WIDTH,
    GOAL_HALF_WIDTH,
    GOAL_HEIGHT,
)
from game.physics.goal import POST_NAMES

STOP_SPEED = 0.02  # m/s: a ball slower than this at two frame ends in a row has stopped


class Outcome(NamedTuple):
    kind: str  # goal, saved, post, wide, over
    time: float  # s (world time of the deciding event)
    detail: str  # e.g. "caught", "parried", "crossbar", "left post", "wide right"


class Referee:
    """Decides one kick: a goal at once when the whole ball is over the line between the posts
    and under the bar; a catch at the catch; a ball that crossed the goal plane outside the
    mouth at the crossing. Anything else waits for the ball: it has stopped (under STOP_SPEED at
    two frame ends in a row: in flight the speed changes by g dt per frame, so an apex never
    counts), it was in the goal area and has left it, it is far out of play, or the kick's
    time ran out while it is still outside the goal.
    """

    def __init__(self, net_depth: float, kick_timeout: float) -> None:
        self.net_depth = net_depth  # m: the goal area reaches 1 m behind the net
        self.kick_timeout = kick_timeout  # s after the kick
        self.reset()

    def reset(self) -> None:
        self.outcome: Outcome | None = None
        self.decided_at: float | None = None  # world time the outcome was set
        self._was_slow = False  # the ball was under STOP_SPEED at the last frame's end
        self._in_area = False  # the ball has been inside the goal area this kick

    def decide(self, track: np.ndarray, ball: np.ndarray, time: float,
               kick_time: float | None) -> None:
        """Set the outcome once, at the frame the kick is decided (`time`: the frame's end)."""
        if self.outcome is not None or kick_time is None:
            return
        outcome = self._decision(track, ball, time, kick_time)
        if outcome is not None:
            self.outcome = outcome
            self.decided_at = time

    def _decision(self, tr: np.ndarray, ball: np.ndarray, time: float,
                  kick_time: float) -> Outcome | None:
        if tr[K.T_GOAL_TIME] >= 0:
            detail = "in off the post" if tr[K.T_POST_TIME] >= 0 else (
                "through the keeper" if tr[K.T_KEEPER_TIME] >= 0 else "")
            return Outcome("goal", float(tr[K.T_GOAL_TIME]), detail)
        if tr[K.T_CATCH_TIME] >= 0:
            return Outcome("saved", float(tr[K.T_CATCH_TIME]), "caught")
        if tr[K.T_CROSSED] > 0.5 and tr[K.T_IN_MOUTH] < 0.5:
            return miss_outcome(tr, ball, float(tr[K.T_CROSS_TIME]))
        pos = ball[K.B_POS:K.B_POS + 3]
        slow = float(np.linalg.norm(ball[K.B_VEL:K.B_VEL + 3])) < STOP_SPEED
        stopped = slow and self._was_slow
        self._was_slow = slow
        inside = abs(pos[0]) < GOAL_AREA_HALF_WIDTH and -self.net_depth - 1.0 < pos[2] \
            < GOAL_AREA_DEPTH
        left = self._in_area and not inside
        self._in_area = self._in_area or inside
        out = abs(pos[0]) > 20 or pos[2] > 30 or pos[2] < -10
        timed_out = time - kick_time >= self.kick_timeout
        if stopped or left or out or timed_out:
            return miss_outcome(tr, ball, time, gone=left or out)
        return None


def miss_outcome(tr: np.ndarray, ball: np.ndarray, time: float, gone: bool = False) -> Outcome:
    """A kick that is no goal: by the keeper, the woodwork, where it crossed, or (`gone`: it
    left the goal area untouched without crossing the line) wide."""
    if tr[K.T_KEEPER_TIME] >= 0:
        return Outcome("saved", float(tr[K.T_KEEPER_TIME]), "parried")
    if tr[K.T_POST_TIME] >= 0:
        return Outcome("post", float(tr[K.T_POST_TIME]), POST_NAMES[int(tr[K.T_POST_PART])])
    if tr[K.T_CROSSED] > 0.5:
        x, y = tr[K.T_CROSS_X], tr[K.T_CROSS_Y]
        if abs(x) >= GOAL_HALF_WIDTH:
            return Outcome("wide", time, "wide right" if x > 0 else "wide left")
        if y >= GOAL_HEIGHT:
            return Outcome("over", time, "over the bar")
    if gone and tr[K.T_CROSSED] < 0.5:
        side = ball[K.B_POS]
        return Outcome("wide", time, "wide right" if side > 0 else "wide left")
    return Outcome("saved", time, "stopped short")
