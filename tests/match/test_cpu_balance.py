"""CPU players measured over seeded batches of kicks on the real physics (low preset, no net:
a kick's outcome is decided at the line, so the net changes nothing counted here)."""

from collections import Counter

import pytest

from game.bench import balance as B
from game.input.actions import Controls
from game.match.cpu import LEVELS
from game.match.session import MatchSession, Side

IDLE = [Controls(), Controls()]
# The keeper these levels were measured with: a middling one (reach 0.75 m, dive 5.5 m/s; the
# default keeper, game.physics.KeeperSpec(), reaches 0.80 and dives at 6.0).
KEEPER = {"height": 1.88, "reach": 0.75, "speed": 4.0, "dive": 5.5, "reaction": 0.2}


def outcomes(kicker: str, keeper: str, kicks: int, seed: int = 0) -> Counter:
    """Outcomes of `kicks` kicks taken by a `kicker`-level CPU against a `keeper`-level one."""
    counts: Counter = Counter()
    match = 0
    while sum(counts.values()) < kicks:
        session = MatchSession((Side("A", cpu=kicker, keeper=dict(KEEPER)),
                                Side("B", cpu=keeper, keeper=dict(KEEPER))),
                               seed=seed * 1000 + match, world_factory=B.quick_world,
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


LEVEL_KICKS = 120  # seeded kicks per pair of levels: the same kicks for every level
GAP = 0.05  # the least difference between neighbouring levels asserted (the bench shows more)


@pytest.fixture(scope="module")
def levels():
    return B.cpu_levels(LEVEL_KICKS)


@pytest.mark.slow
def test_harder_cpu_keepers_save_clearly_more(levels):
    save = levels["keeper_save_rate"]
    assert save["easy"] + GAP <= save["normal"]
    assert save["normal"] + GAP <= save["hard"]
    assert save["easy"] > 0.0  # even an easy keeper saves some


@pytest.mark.slow
def test_harder_cpu_kickers_score_clearly_more(levels):
    goals = {level: levels["kicker"][level]["goal_rate"] for level in LEVELS}
    assert goals["easy"] + GAP <= goals["normal"]
    assert goals["normal"] + GAP <= goals["hard"]
    assert goals["hard"] < 1.0  # a normal keeper still saves some of the hard kicker's shots
    assert all(levels["kicker"][level]["on_target_rate"] >= 0.9 for level in LEVELS)


def test_a_cpu_level_batch_is_the_same_on_every_run():
    first = B.cpu_kicks("hard", "easy", 6, seed=3)
    assert first == B.cpu_kicks("hard", "easy", 6, seed=3)
    assert sum(first.values()) == 6
