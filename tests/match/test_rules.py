"""The shootout's rules, kick by kick, the way a referee counts them."""

import pytest

from game.match.rules import Shootout


def play(results: str, first: int = 0) -> Shootout:
    """Kicks in order as a string: 'g' goal, 'm' miss."""
    s = Shootout(first=first)
    for r in results:
        s.record(r == "g")
    return s


def test_kickers_alternate_starting_with_the_first_side():
    s = Shootout(first=1)
    sides = []
    for _ in range(4):
        sides.append(s.record(True))
    assert sides == [1, 0, 1, 0]


def test_five_each_level_goes_to_sudden_death():
    s = play("gg" * 5)
    assert not s.finished and s.sudden_death and s.score == (5, 5)


def test_early_finish_when_one_side_cannot_catch_up():
    # side 0 scores 3, side 1 misses 3: after 6 kicks side 1 has 2 left and trails by 3
    s = play("gmgmgm")
    assert s.finished and s.winner == 0 and s.ended_early
    assert s.taken == (3, 3)


def test_not_finished_while_catching_up_is_still_possible():
    s = play("gmgmg")  # 3-0 with side 1 to kick its third
    assert not s.finished  # side 1 has 3 kicks left: 0 + 3 >= 3
    s.record(False)
    assert s.finished and s.score == (3, 0)


def test_decided_after_the_fifth_kick_of_the_first_side():
    # 3-2 after four each; side 0 scores its fifth: 4-2, side 1 has one left and 2 + 1 < 4
    s = Shootout()
    for a, b in [(1, 1), (1, 0), (1, 1), (0, 0)]:
        s.record(bool(a))
        s.record(bool(b))
    assert s.score == (3, 2) and not s.finished
    s.record(True)
    assert s.finished and s.winner == 0 and s.taken == (5, 4)


def test_sudden_death_decided_when_a_round_ends_uneven():
    s = play("gg" * 5 + "gg" + "g")
    assert not s.finished  # side 1 may still equalise this round
    s.record(False)
    assert s.finished and s.winner == 0 and s.score == (7, 6) and not s.ended_early


def test_sudden_death_miss_first_then_goal():
    s = play("gg" * 5 + "m")
    assert not s.finished
    s.record(True)
    assert s.finished and s.winner == 1


def test_sudden_death_both_miss_goes_on():
    s = play("mm" * 5 + "mm" + "mm")
    assert not s.finished and s.taken == (7, 7)


def test_no_kick_after_the_end():
    s = play("gmgmgm")
    with pytest.raises(RuntimeError):
        s.record(True)


def test_dots_record_each_side():
    s = play("gmmg")
    assert s.dots() == (("goal", "miss"), ("miss", "goal"))
