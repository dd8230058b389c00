"""The balance bench's contract (python -m game.bench balance --json): its keys and their shapes,
on a tiny plan. The numbers themselves are the bench's to print, never a test's."""

from game.bench import balance as B

TINY = B.Plan(powers=(0.7,), leads=(0.25,), reps=1, on_target_kicks=2, round_robin_matches=0)


def test_the_json_has_the_issues_keys_with_a_3x3_table_per_keeper():
    result = B.run(TINY)
    keepers = {"blitz", "frost", "gale", "titan", "velcro"}
    assert 0.0 <= result["goal_rate"] <= 1.0
    assert set(result["zone_save_rate"]) == keepers == set(result["power_gain"])
    for table in (*result["zone_save_rate"].values(), result["on_target_rate"]):
        assert len(table) == 3 and all(len(row) == 3 for row in table)
        assert all(0.0 <= v <= 1.0 for row in table for v in row)
    assert result["round_robin"] == {}  # no matches in this plan
    assert all(-100.0 <= g <= 100.0 for g in result["power_gain"].values())


def test_the_reads_dive_to_the_zone_away_from_it_or_not_at_all():
    assert B.guess_dive((1, 1), "right", 0) == "high_right"
    assert B.guess_dive((-1, -1), "right", 0) == "left"
    assert B.guess_dive((0, 1), "right", 0) == "up"
    assert B.guess_dive((0, 0), "right", 0) == "none"
    assert B.guess_dive((-1, 1), "wrong", 0) == "high_right"
    assert B.guess_dive((0, 1), "wrong", 1) in ("left", "right")
