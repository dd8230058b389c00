"""CPU players measured over seeded batches of kicks on the real physics (low preset, no net:
a kick's outcome is decided at the line, so the net changes nothing counted here)."""

from collections import Counter

import pytest

from game.input.actions import Controls
from game.match.session import MatchSession, Side
from game.physics import KeeperSpec, MatchWorld

IDLE = [Controls(), Controls()]
# The keeper these levels were measured with: a middling one (reach 0.75 m, dive 5.5 m/s; the
# default keeper, game.physics.KeeperSpec(), reaches 0.80 and dives at 6.0).
KEEPER = {"height": 1.88, "reach": 0.75, "speed": 4.0, "dive": 5.5, "reaction": 0.2}


def quick_world(setup):
    return MatchWorld(preset="low", keeper=KeeperSpec(**setup.keeper), wind=setup.wind,
                      seed=setup.seed, net=False, flags=0, diagnostics=False)


def outcomes(kicker: str, keeper: str, kicks: int, seed: int = 0) -> Counter:
    """Outcomes of `kicks` kicks taken by a `kicker`-level CPU against a `keeper`-level one."""
    counts: Counter = Counter()
    match = 0
    while sum(counts.values()) < kicks:
        session = MatchSession((Side("A", cpu=kicker, keeper=dict(KEEPER)),
                                Side("B", cpu=keeper, keeper=dict(KEEPER))),
                               seed=seed * 1000 + match, world_factory=quick_world,
                               preset="low")
        match += 1
        while not session.finished and sum(counts.values()) < kicks:
            result = session.step(IDLE)
            if result is None:
                continue
            if result.setup.kicker == 0:
                counts[result.outcome] += 1
            session.next_kick()
    return counts


@pytest.mark.slow
def test_normal_against_normal_scores_like_a_real_shootout():
    counts = outcomes("normal", "normal", 100)
    assert 0.65 <= counts["goal"] / 100 <= 0.85
    assert counts["saved"] / 100 >= 0.12


@pytest.mark.slow
def test_harder_keepers_save_more():
    saves = {level: outcomes("normal", level, 80, seed=1)["saved"] / 80
             for level in ("easy", "hard")}
    assert saves["hard"] > saves["easy"] + 0.05
