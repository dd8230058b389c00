"""Every setting of one cloth starts from one resting shape (game.bench.scenarios.start_shapes),
the references run their rounds to convergence, and a partial report runs only what it names."""

import numpy as np

from game.bench import accuracy as A
from game.bench import scenarios as S


def test_every_stepping_of_one_mesh_starts_from_the_same_shape_and_another_mesh_does_not():
    sc = S.SCENARIOS["net_wind"]
    shapes = [S.start_shapes(sc, p)[0] for p in (
        A.BASE, A.BASE.with_changes(substeps=16), A.BASE.with_changes(solver="xpbd"),
        A.setting("iterations", 1, "springs"), A.reference_preset(A.QUICK, 32))]
    for shape in shapes[1:]:
        assert np.array_equal(shape, shapes[0])
    finer = S.start_shapes(sc, A.setting("mesh", 0.09, "springs"))[0]
    assert finer.shape[0] > shapes[0].shape[0]


def test_a_net_at_rest_stays_at_rest_until_the_ball_arrives():
    # the ball reaches the net at about 0.37 s; hung only (as the world leaves a net), its
    # bottom corners slid 0.05 m in the first 0.3 s
    for preset in (A.BASE, A.BASE.with_changes(substeps=16)):
        calm = S.run("back_net_30", preset, 0.3)
        assert calm.net_bulge < 0.01, preset.substeps
    # and a run starts from start_shapes' shape
    run = S.run("net_wind", A.BASE, 0.1)
    assert np.array_equal(run.rest, S.start_shapes(S.SCENARIOS["net_wind"], A.BASE)[0])


def test_the_references_run_every_round_and_hold_the_bound_to_convergence():
    for sweep in (A.FULL, A.QUICK):
        for n in sweep.ladder:
            ref = A.reference_preset(sweep, n)
            assert ref.constraint_tolerance == 0.0 and ref.strain_tolerance == 0.0
        for knob in A.KNOBS:
            for value in sweep.values(knob):
                p = A.setting(knob, value, "springs")
                assert p.strain_tolerance > 0.0  # the swept settings run as the game does


def test_only_and_ladders_write_a_partial_report_of_the_named_scenario(tmp_path):
    assert A.main(["--only", "spring", "--ladders", "--quick", "--out", str(tmp_path)]) == 0
    text = (tmp_path / "ACCURACY.md").read_text()
    assert "## spring: a mass on a spring" in text
    assert "## net_wind" not in text and "| springs | substeps = 4 |" not in text


def _rows(gaps):
    key = "ball_depth_error_m"
    return [{"step": {key: g}} for g in gaps] + [{"step": {key: 0.0}}], key


def test_a_ladder_settles_only_when_its_last_gap_is_the_smallest_and_says_when_it_stalls():
    rows, key = _rows([0.000714, 0.000374, 0.000223, 0.000101])  # halving: first order
    assert A.settles(rows, key)
    assert "settles: yes (gaps" in A.ladder_verdict(rows, key, "L")
    rows, key = _rows([0.0517, 0.0515, 0.0241, 0.0238])  # smallest, but 99% of the one before
    assert A.settles(rows, key)
    verdict = A.ladder_verdict(rows, key, "L")
    assert "barely" in verdict and "99%" in verdict
    rows, key = _rows([0.118, 0.0989, 0.00353, 0.0234])  # the old corner shot's ladder
    assert not A.settles(rows, key)
    assert "**no**" in A.ladder_verdict(rows, key, "L")


def test_a_ladder_converged_below_the_tolerance_settles_in_any_order_and_one_small_gap_does_not():
    tol = A.settle_tolerance("back_net_30")
    assert tol == A.SETTLE_SHARE * A.BASE.net_spacing  # 1.2 mm on the 0.12 m net
    assert A.settle_tolerance("flag_gust") == A.SETTLE_SHARE * 0.075  # the flag's 0.9 / 12 cells
    rows, key = _rows([0.0143, 0.0000427, 0.000263])  # XPBD's: flat from 32 substeps up
    assert not A.settles(rows, key)  # the order alone says no
    assert A.settles(rows, key, tol)
    assert "below the tolerance" in A.ladder_verdict(rows, key, "L", tol)
    rows, key = _rows([0.0143, 0.0000427, 0.0021])  # the last gap over the floor: no
    assert not A.settles(rows, key, tol)
    assert "**no**" in A.ladder_verdict(rows, key, "L", tol)
    rows, key = _rows([0.0517, 0.0005, 0.0238])  # one small gap is not two
    assert not A.settles(rows, key, tol)
    rows, key = _rows([0.0517, 0.0515, 0.0241, 0.0238])  # above the floor: the order decides
    assert "barely" in A.ladder_verdict(rows, key, "L", tol)


def test_the_flag_is_compared_over_its_predictable_first_second_and_the_net_over_the_whole_run():
    rest = np.zeros((4, 3))
    same = [np.full((4, 3), 0.01 * k) for k in range(20)]  # 2 s of samples, every 0.1 s
    later = [s + (0.5 if k >= 10 else 0.0) for k, s in enumerate(same)]  # apart after 1 s
    for name, expected in (("flag_gust", 0.0), ("net_wind", None)):
        a = S.Run(name, 1.0, 120, 4.0, rest=rest, samples=same)
        b = S.Run(name, 1.0, 120, 4.0, rest=rest, samples=later)
        rms = S.compare(a, b)["cloth_rms_m"]
        if expected is None:
            assert rms > 0.3  # the net in wind is deterministic: its whole run counts
        else:
            assert rms == expected
    assert S.SCENARIOS["flag_gust"].predictable == 1.0
