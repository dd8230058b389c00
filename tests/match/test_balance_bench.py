"""The balance bench's contract (python -m game.bench balance --json): its keys and their shapes,
on a tiny plan. The numbers themselves are the bench's to print, never a test's."""

import pytest

from game.bench import balance as B

TINY = B.Plan(powers=(0.7,), leads=(0.25,), reps=1, on_target_kicks=2, round_robin_matches=0,
              cpu_level_kicks=2)


@pytest.fixture(scope="module")
def tiny():
    return B.run(TINY)


def test_the_json_has_the_issues_keys_with_a_3x3_table_per_keeper(tiny):
    result = tiny
    keepers = {"blitz", "frost", "gale", "titan", "velcro"}
    assert 0.0 <= result["goal_rate"] <= 1.0
    assert set(result["zone_save_rate"]) == keepers == set(result["power_gain"])
    for table in (*result["zone_save_rate"].values(), result["on_target_rate"]):
        assert len(table) == 3 and all(len(row) == 3 for row in table)
        assert all(0.0 <= v <= 1.0 for row in table for v in row)
    assert result["round_robin"] == {}  # no matches in this plan
    assert all(-100.0 <= g <= 100.0 for g in result["power_gain"].values())
    levels = result["cpu_levels"]
    assert set(levels["keeper_save_rate"]) == {"easy", "normal", "hard"} == set(levels["kicker"])
    assert all(0.0 <= v <= 1.0 for v in levels["keeper_save_rate"].values())


def test_jobs_change_only_the_time_taken(tiny):
    """The bench split over processes gives the same numbers: every kick is seeded."""
    split = B.run(TINY, jobs=2)
    assert {k: v for k, v in split.items() if k != "seconds"} == \
        {k: v for k, v in tiny.items() if k != "seconds"}


def test_the_round_robin_plays_mirrored_twos_and_counts_both_keepers():
    matches = B.robin_matches(["a", "b", "c"], B.Plan((), (), 0, 0, round_robin_matches=4))
    assert len(matches) == 3 * 4
    ab = [m for m in matches if m[:2] == ("a", "b")]
    assert ab[0][2] == ab[1][2] != ab[2][2] == ab[3][2]  # one seed, each side first once
    assert [m[3] for m in ab] == [0, 1, 0, 1]
    shares, against = B.round_robin(ab[:2], [(0, [(1, True), (0, False)]),
                                             (None, [(0, True), (1, True)])])
    assert shares == {"a": 0.5, "b": 0.0}
    assert against == {"a": 0.5, "b": 1.0}


def test_the_reads_dive_to_the_zone_away_from_it_or_not_at_all():
    assert B.guess_dive((1, 1), "right", 0) == "high_right"
    assert B.guess_dive((-1, -1), "right", 0) == "left"
    assert B.guess_dive((0, 1), "right", 0) == "up"
    assert B.guess_dive((0, 0), "right", 0) == "none"
    assert B.guess_dive((-1, 1), "wrong", 0) == "high_right"
    assert B.guess_dive((0, 1), "wrong", 1) in ("left", "right")
